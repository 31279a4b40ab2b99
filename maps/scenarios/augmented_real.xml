<!-- Augmented mode (thesis 5.4.3, Fig 7.8), the real side: the chair emulator's ground truth. The
     real corridor holds only obstacle A; the chair's sonars have the SRF08's noise and its wheels
     slip 1%. Played by `iwbridge --mode virtual` as the real boards. -->
<Scenario Name="augmented_real" Map="../IW_LIACC.xml" Seed="1" Noise="On" TimeLimit="120">
  <Obstacle Name="A" X0="17.0" Y0="6.1" X1="17.6" Y1="6.4" Height="1.0"/>
  <Checkpoint X="10.0" Y="6.1" Radius="0.5"/>
  <Checkpoint X="20.0" Y="6.1" Radius="0.5"/>
  <Robot Name="WheelChair1" Id="1" Type="Simulated" Height="0.66" Width="1.04" COM="0.81"
         MaxSpeed="0.5" AccelerationCurve="0.2" X="10.0" Y="6.1" DIR="0">
    <IRSensor Id="0" X="0.72" Y="0.24" Angle="0" Cone="60" Model="srf08"/>
    <IRSensor Id="1" X="0.72" Y="-0.24" Angle="0" Cone="60" Model="srf08"/>
    <IRSensor Id="2" X="0.54" Y="0.24" Angle="90" Cone="60" Model="srf08"/>
    <IRSensor Id="3" X="0.54" Y="-0.24" Angle="-90" Cone="60" Model="srf08"/>
    <IRSensor Id="4" X="0.05" Y="0.28" Angle="90" Cone="60" Model="srf08"/>
    <IRSensor Id="5" X="0.05" Y="-0.28" Angle="-90" Cone="60" Model="srf08"/>
    <IRSensor Id="6" X="-0.03" Y="0.28" Angle="180" Cone="60" Model="srf08"/>
    <IRSensor Id="7" X="-0.03" Y="-0.28" Angle="180" Cone="60" Model="srf08"/>
    <Encoder WheelRadius="0.17" TicksPerRev="1024" Slip="0.01"/>
  </Robot>
</Scenario>
