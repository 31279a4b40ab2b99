<!-- The seed's slalom (thesis 7.3, Table 7.3, virtual manual): the course of liacc_slalom.xml with
     no chair of its own. A person drives one from the web viewer (keyboard or gamepad), watching
     the first-person view:
       build/bin/iwsimd --scenario maps/scenarios/manual_slalom.xml --realtime --autostart &
       tools/viewer --server 127.0.0.1:6000 --scenario maps/scenarios/manual_slalom.xml \
         --drive 10,6.1,0 --drive-log out/manual_slalom.csv
     then open http://127.0.0.1:8080/?view=3d&camera=first. -->
<Scenario Name="manual_slalom" Map="../IW_LIACC.xml" Seed="1" Noise="On" TimeLimit="120">
  <Obstacle Name="A" X0="17.0" Y0="6.1" X1="17.6" Y1="6.4" Height="1.0"/>
  <Obstacle Name="B" X0="19.4" Y0="5.5" X1="20.0" Y1="5.9" Height="1.0"/>
  <Checkpoint X="10.0" Y="6.1" Radius="0.5"/>
  <Checkpoint X="20.0" Y="6.1" Radius="0.5"/>
</Scenario>
