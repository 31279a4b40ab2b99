<?xml version="1.0" encoding="utf-8"?>
<!-- Run 62 of maps/campaigns/random_slalom.toml (campaign seed 2026), kept for tests/python/test_avoid.py:
     a plan made from an older view turns the chair towards the lower wall; without the guard
     (guard=0) a front corner meets the wall, with it the chair stops that plan and gets through. -->
<Scenario Name="liacc_slalom" Map="../../../maps/IW_LIACC.xml" Seed="3265359637901996" Noise="On" TimeLimit="120">
  <Obstacle Name="box1" X0="19.504426562937997" Y0="6.1663445923650215" X1="20.075976440904792" Y1="6.7216883614512115" Height="1" /><Obstacle Name="box2" X0="24.834343089179253" Y0="6.120767045131402" X1="25.239296607921908" Y1="6.461284338445948" Height="1" /><Obstacle Name="box3" X0="22.65642855674096" Y0="5.511256292727156" X1="22.997644816543197" Y1="6.021114055980256" Height="1" /><Checkpoint X="28.39852985489226" Y="6.1" Radius="0.5" />
  <Checkpoint X="18.39852985489226" Y="6.1" Radius="0.5" />
  <Robot Name="WheelChair1" Id="1" Type="Simulated" Height="0.66" Width="1.04" COM="0.81" MaxSpeed="0.5" AccelerationCurve="0.2" X="28.39852985489226" Y="6.1" DIR="-165.6639170023184" Firmware="avoid">
    <IRSensor Id="0" X="0.72" Y="0.24" Angle="0" Cone="60" Model="srf08" />
    <IRSensor Id="1" X="0.72" Y="-0.24" Angle="0" Cone="60" Model="srf08" />
    <IRSensor Id="2" X="0.54" Y="0.24" Angle="90" Cone="60" Model="srf08" />
    <IRSensor Id="3" X="0.54" Y="-0.24" Angle="-90" Cone="60" Model="srf08" />
    <IRSensor Id="4" X="0.05" Y="0.28" Angle="90" Cone="60" Model="srf08" />
    <IRSensor Id="5" X="0.05" Y="-0.28" Angle="-90" Cone="60" Model="srf08" />
    <IRSensor Id="6" X="-0.03" Y="0.28" Angle="180" Cone="60" Model="srf08" />
    <IRSensor Id="7" X="-0.03" Y="-0.28" Angle="180" Cone="60" Model="srf08" />
    <Encoder WheelRadius="0.17" TicksPerRev="1024" />
    <Waypoint X="18.39852985489226" Y="6.1" />
  </Robot>
</Scenario>