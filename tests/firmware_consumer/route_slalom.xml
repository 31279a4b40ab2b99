<!-- The seed slalom (thesis 7.3) driven by a firmware from outside iwsim: a route of waypoints
     below box A and above box B, by odometry. The map is iwsim's, two folders up. -->
<Scenario Name="route_slalom" Map="../../maps/IW_LIACC.xml" Seed="1" Noise="On" TimeLimit="120">
  <Pass MaxCollisions="0" ReachAll="Yes" Within="90"/>
  <Obstacle Name="A" X0="17.0" Y0="6.1" X1="17.6" Y1="6.4" Height="1.0"/>
  <Obstacle Name="B" X0="19.4" Y0="5.5" X1="20.0" Y1="5.9" Height="1.0"/>
  <Checkpoint X="10.0" Y="6.1" Radius="0.5"/>
  <Checkpoint X="20.0" Y="6.1" Radius="0.5"/>
  <Robot Name="WheelChair1" Id="1" Type="Simulated" Height="0.66" Width="1.04" COM="0.81"
         MaxSpeed="0.5" AccelerationCurve="0.2" X="10.0" Y="6.1" DIR="0" Firmware="route">
    <IRSensor Id="0" X="0.72" Y="0.24" Angle="0" Cone="60" Model="srf08"/>
    <IRSensor Id="1" X="0.72" Y="-0.24" Angle="0" Cone="60" Model="srf08"/>
    <IRSensor Id="2" X="0.54" Y="0.24" Angle="90" Cone="60" Model="srf08"/>
    <IRSensor Id="3" X="0.54" Y="-0.24" Angle="-90" Cone="60" Model="srf08"/>
    <IRSensor Id="4" X="0.05" Y="0.28" Angle="90" Cone="60" Model="srf08"/>
    <IRSensor Id="5" X="0.05" Y="-0.28" Angle="-90" Cone="60" Model="srf08"/>
    <IRSensor Id="6" X="-0.03" Y="0.28" Angle="180" Cone="60" Model="srf08"/>
    <IRSensor Id="7" X="-0.03" Y="-0.28" Angle="180" Cone="60" Model="srf08"/>
    <Encoder WheelRadius="0.17" TicksPerRev="1024"/>
    <Waypoint X="15.0" Y="5.75"/>
    <Waypoint X="17.85" Y="5.75"/>
    <Waypoint X="19.0" Y="6.3"/>
    <Waypoint X="20.0" Y="6.3"/>
    <Param Name="stop_m" Value="0.12"/>
  </Robot>
</Scenario>
