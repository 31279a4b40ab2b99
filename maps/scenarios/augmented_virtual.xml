<!-- Augmented mode (thesis 5.4.3, Fig 7.8), the virtual side: obstacle B exists only here. The chair
     is a Real robot placed by its odometry; the bridge merges these virtual sonar readings with the
     real ones. Its Firmware and Waypoint give the control software's parameters (iwsim params). -->
<Scenario Name="augmented_virtual" Map="../IW_LIACC.xml" Seed="1" Noise="Off" TimeLimit="120">
  <Obstacle Name="B" X0="19.4" Y0="5.5" X1="20.0" Y1="5.9" Height="1.0"/>
  <Checkpoint X="10.0" Y="6.1" Radius="0.5"/>
  <Checkpoint X="20.0" Y="6.1" Radius="0.5"/>
  <Robot Name="WheelChair1" Id="1" Type="Real" Height="0.66" Width="1.04" COM="0.81"
         MaxSpeed="0.5" AccelerationCurve="0.2" X="10.0" Y="6.1" DIR="0" Firmware="avoid">
    <IRSensor Id="0" X="0.72" Y="0.24" Angle="0" Cone="60" Model="srf08"/>
    <IRSensor Id="1" X="0.72" Y="-0.24" Angle="0" Cone="60" Model="srf08"/>
    <IRSensor Id="2" X="0.54" Y="0.24" Angle="90" Cone="60" Model="srf08"/>
    <IRSensor Id="3" X="0.54" Y="-0.24" Angle="-90" Cone="60" Model="srf08"/>
    <IRSensor Id="4" X="0.05" Y="0.28" Angle="90" Cone="60" Model="srf08"/>
    <IRSensor Id="5" X="0.05" Y="-0.28" Angle="-90" Cone="60" Model="srf08"/>
    <IRSensor Id="6" X="-0.03" Y="0.28" Angle="180" Cone="60" Model="srf08"/>
    <IRSensor Id="7" X="-0.03" Y="-0.28" Angle="180" Cone="60" Model="srf08"/>
    <Encoder WheelRadius="0.17" TicksPerRev="1024"/>
    <Waypoint X="20.0" Y="6.1"/>
  </Robot>
</Scenario>
