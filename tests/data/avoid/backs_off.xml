<?xml version="1.0" encoding="utf-8"?>
<!-- Run 15 of maps/campaigns/random_slalom.toml (campaign seed 2026), kept for tests/python/test_avoid.py:
     avoid finds no manoeuvre into the 0.87 m gap below the first box from where it sees it, backs off
     and gets through. -->
<Scenario Name="liacc_slalom" Map="../../../maps/IW_LIACC.xml" Seed="3213359817645701" Noise="On" TimeLimit="120">
  <Obstacle Name="box1" X0="23.789469724643773" Y0="5.292072018525644" X1="24.559412811033543" Y1="5.964266898525186" Height="1" /><Obstacle Name="box2" X0="22.17036048888739" Y0="5.299886490042087" X1="22.91121396558724" Y1="5.619293479661552" Height="1" /><Obstacle Name="box3" X0="17.995130491180916" Y0="5.995870503286475" X1="18.38093086508944" Y1="6.333686130534456" Height="1" /><Checkpoint X="15.813289975703341" Y="6.1" Radius="0.5" />
  <Checkpoint X="25.81328997570334" Y="6.1" Radius="0.5" />
  <Robot Name="WheelChair1" Id="1" Type="Simulated" Height="0.66" Width="1.04" COM="0.81" MaxSpeed="0.5" AccelerationCurve="0.2" X="15.813289975703341" Y="6.1" DIR="2.709273091158181" Firmware="avoid">
    <IRSensor Id="0" X="0.72" Y="0.24" Angle="0" Cone="60" Model="srf08" />
    <IRSensor Id="1" X="0.72" Y="-0.24" Angle="0" Cone="60" Model="srf08" />
    <IRSensor Id="2" X="0.54" Y="0.24" Angle="90" Cone="60" Model="srf08" />
    <IRSensor Id="3" X="0.54" Y="-0.24" Angle="-90" Cone="60" Model="srf08" />
    <IRSensor Id="4" X="0.05" Y="0.28" Angle="90" Cone="60" Model="srf08" />
    <IRSensor Id="5" X="0.05" Y="-0.28" Angle="-90" Cone="60" Model="srf08" />
    <IRSensor Id="6" X="-0.03" Y="0.28" Angle="180" Cone="60" Model="srf08" />
    <IRSensor Id="7" X="-0.03" Y="-0.28" Angle="180" Cone="60" Model="srf08" />
    <Encoder WheelRadius="0.17" TicksPerRev="1024" />
    <Waypoint X="25.81328997570334" Y="6.1" />
  </Robot>
</Scenario>