<!-- The seed's 7.2 dynamic test: the chair drives at full power from rest down a long straight,
     logged every 100 ms, so tools/fit_dynamics.py can recover MaxSpeed and the acceleration curve
     (the thesis measured 0.49 m/s and a 1.4 s rise time; its simulated chair used curve 0.83). -->
<Scenario Name="dynamic_7_2" Map="../IW_LIACC.xml" Seed="1" Noise="Off" TimeLimit="8">
  <Robot Name="WheelChair1" Id="1" Type="Simulated" Height="0.66" Width="1.04" COM="0.81"
         MaxSpeed="0.49" AccelerationCurve="0.83" X="10.8" Y="6.1" DIR="0" Firmware="joystick">
    <IRSensor Id="0" X="0.72" Y="0" Angle="0" Cone="60" Model="srf08"/>
    <Param Name="max" Value="1"/>
    <Param Name="accel" Value="1000"/>
  </Robot>
  <Joystick Robot="1" Time="0" X="0" Y="1"/>
</Scenario>
