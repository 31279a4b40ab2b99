<!-- The chair of maps/scenarios/augmented_virtual.xml as a registration: a Real robot whose pose
     comes from the real chair's odometry (iwbridge --mode augmented --server). -->
<Robot Name="WheelChair1" Type="Real" Height="0.66" Width="1.04" COM="0.81" MaxSpeed="0.5" AccelerationCurve="0.2">
  <IRSensor Id="0" X="0.72" Y="0.24" Angle="0" Cone="60" Model="srf08"/>
  <IRSensor Id="1" X="0.72" Y="-0.24" Angle="0" Cone="60" Model="srf08"/>
  <IRSensor Id="2" X="0.54" Y="0.24" Angle="90" Cone="60" Model="srf08"/>
  <IRSensor Id="3" X="0.54" Y="-0.24" Angle="-90" Cone="60" Model="srf08"/>
  <IRSensor Id="4" X="0.05" Y="0.28" Angle="90" Cone="60" Model="srf08"/>
  <IRSensor Id="5" X="0.05" Y="-0.28" Angle="-90" Cone="60" Model="srf08"/>
  <IRSensor Id="6" X="-0.03" Y="0.28" Angle="180" Cone="60" Model="srf08"/>
  <IRSensor Id="7" X="-0.03" Y="-0.28" Angle="180" Cone="60" Model="srf08"/>
  <Encoder WheelRadius="0.17" TicksPerRev="1024"/>
</Robot>
