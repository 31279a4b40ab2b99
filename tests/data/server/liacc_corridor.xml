<!-- The world iwsimd serves in tests/python/test_server_link.py, as an in-process scenario: the
     IW_LIACC corridor, no obstacles, no noise, the prototype chair (tests/data/robots/prototype.xml)
     at grid position 1 (tests/data/server/liacc_grid.xml), with the avoid firmware driving it to
     the slalom's checkpoint 2. -->
<Scenario Name="liacc_corridor" Map="../../../maps/IW_LIACC.xml" Seed="0" Noise="Off" TimeLimit="60">
  <Robot Name="WheelChair1" Id="1" Type="Simulated" Height="0.66" Width="1.04" COM="0.81"
         MaxSpeed="0.5" AccelerationCurve="0.2" X="10.0" Y="6.1" DIR="0" Firmware="avoid">
    <IRSensor Id="0" X="0.72" Y="0.24" Angle="0.0" Cone="60" Model="srf08"/>
    <IRSensor Id="1" X="0.72" Y="-0.24" Angle="0.0" Cone="60" Model="srf08"/>
    <IRSensor Id="2" X="0.54" Y="0.24" Angle="90" Cone="60" Model="srf08"/>
    <IRSensor Id="3" X="0.54" Y="-0.24" Angle="-90" Cone="60" Model="srf08"/>
    <IRSensor Id="4" X="0.05" Y="0.28" Angle="90" Cone="60" Model="srf08"/>
    <IRSensor Id="5" X="0.05" Y="-0.28" Angle="-90" Cone="60" Model="srf08"/>
    <IRSensor Id="6" X="-0.03" Y="0.28" Angle="180" Cone="60" Model="srf08"/>
    <IRSensor Id="7" X="-0.03" Y="-0.28" Angle="180" Cone="60" Model="srf08"/>
    <Encoder WheelRadius="0.17" TicksPerRev="1024" Slip="0.01"/>
    <Waypoint X="20.0" Y="6.1"/>
  </Robot>
</Scenario>
