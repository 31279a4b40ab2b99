<!-- Manual driving (thesis Table 7.3, manual runs): a scripted joystick drives the prototype chair
     down the IW_LIACC corridor with the joystick firmware (speed and acceleration limits), weaving
     once, to the corridor's far end. -->
<Scenario Name="manual_corridor" Map="../IW_LIACC.xml" Seed="1" Noise="On" TimeLimit="120">
  <Checkpoint X="10.0" Y="6.1" Radius="0.5"/>
  <Checkpoint X="31.0" Y="6.1" Radius="0.6"/>
  <Robot Name="WheelChair1" Id="1" Type="Simulated" Height="0.66" Width="1.04" COM="0.81"
         MaxSpeed="0.5" AccelerationCurve="0.2" X="10.0" Y="6.1" DIR="0" Firmware="joystick">
    <IRSensor Id="0" X="0.72" Y="0.24" Angle="0" Cone="60" Model="srf08"/>
    <IRSensor Id="1" X="0.72" Y="-0.24" Angle="0" Cone="60" Model="srf08"/>
    <Encoder WheelRadius="0.17" TicksPerRev="1024"/>
    <Param Name="max" Value="0.7"/>
    <Param Name="accel" Value="0.8"/>
  </Robot>
  <Joystick Robot="1" Time="0" X="0" Y="1"/>
  <Joystick Robot="1" Time="20" X="0.1" Y="1"/>
  <Joystick Robot="1" Time="22" X="-0.1" Y="1"/>
  <Joystick Robot="1" Time="24" X="0" Y="1"/>
</Scenario>
