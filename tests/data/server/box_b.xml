<!-- The augmented test's virtual world served by iwsimd (tests/python/test_server_link.py): the
     IW_LIACC corridor with obstacle B of maps/scenarios/augmented_virtual.xml, no robots of its own;
     the chair (tests/data/robots/real_chair.xml) joins it over LCM at grid position 1. -->
<Scenario Name="box_b" Map="../../../maps/IW_LIACC.xml" Seed="1" Noise="Off" TimeLimit="120">
  <Obstacle Name="B" X0="19.4" Y0="5.5" X1="20.0" Y1="5.9" Height="1.0"/>
</Scenario>
