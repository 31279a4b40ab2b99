<!-- The thesis's 7.4: a door of width 1.0, height 0.1 and COM 0.99, with two sensors at its sides
     (angles 90 and -90, cone 40), opens for a chair driving straight at it and closes after it. The
     door's hinge (its centre of movement) is at the doorway's left edge; it swings into the far side. -->
<Scenario Name="door" Map="../door_hall.xml" Seed="1" Noise="On" TimeLimit="40">
  <Robot Name="Door" Id="1" Type="Door" Width="1.0" Height="0.1" COM="0.99" MaxSpeed="0.5"
         AccelerationCurve="0.2" X="5.08" Y="4.0" DIR="0" Firmware="door">
    <IRSensor Id="0" X="0.9" Y="0.05" Angle="90" Cone="40" Model="srf08" MaxRange="2.5"/>
    <IRSensor Id="1" X="0.9" Y="-0.05" Angle="-90" Cone="40" Model="srf08" MaxRange="2.5"/>
    <Encoder WheelRadius="0.05" TicksPerRev="2048"/>
    <Param Name="detect" Value="1.6"/>
    <Param Name="hold" Value="8"/>
  </Robot>
  <Robot Name="WheelChair1" Id="2" Type="Simulated" Height="0.66" Width="1.04" COM="0.81"
         MaxSpeed="0.5" AccelerationCurve="0.2" X="5.65" Y="0.9" DIR="90" Firmware="joystick">
    <IRSensor Id="0" X="0.72" Y="0" Angle="0" Cone="60" Model="srf08"/>
    <Param Name="max" Value="0.6"/>
  </Robot>
  <Checkpoint X="5.65" Y="6.5" Radius="0.5"/>
  <Joystick Robot="2" Time="0" X="0" Y="1"/>
  <Joystick Robot="2" Time="18" X="0" Y="0"/>
</Scenario>
