<?xml version="1.0" encoding="utf-8"?>
<!-- Run 9 of maps/campaigns/random_slalom.toml (campaign seed 2026), kept for tests/python/test_avoid.py:
     avoid finds no manoeuvre in the gap above box1, backs off and gets round. -->
<Scenario Name="liacc_slalom" Map="../../../maps/IW_LIACC.xml" Seed="4967994804404049" Noise="On" TimeLimit="120">
  <Obstacle Name="box1" X0="20.108090768476103" Y0="5.141800397363299" X1="20.580703632797256" Y1="5.867364607866949" Height="1" /><Obstacle Name="box2" X0="18.549835407996746" Y0="6.104771730998056" X1="18.88521320574949" Y1="6.778746465440283" Height="1" /><Checkpoint X="12.451981515902059" Y="6.1" Radius="0.5" />
  <Checkpoint X="22.45198151590206" Y="6.1" Radius="0.5" />
  <Robot Name="WheelChair1" Id="1" Type="Simulated" Height="0.66" Width="1.04" COM="0.81" MaxSpeed="0.5" AccelerationCurve="0.2" X="12.451981515902059" Y="6.1" DIR="-9.749140619528987" Firmware="avoid">
    <IRSensor Id="0" X="0.72" Y="0.24" Angle="0" Cone="60" Model="srf08" />
    <IRSensor Id="1" X="0.72" Y="-0.24" Angle="0" Cone="60" Model="srf08" />
    <IRSensor Id="2" X="0.54" Y="0.24" Angle="90" Cone="60" Model="srf08" />
    <IRSensor Id="3" X="0.54" Y="-0.24" Angle="-90" Cone="60" Model="srf08" />
    <IRSensor Id="4" X="0.05" Y="0.28" Angle="90" Cone="60" Model="srf08" />
    <IRSensor Id="5" X="0.05" Y="-0.28" Angle="-90" Cone="60" Model="srf08" />
    <IRSensor Id="6" X="-0.03" Y="0.28" Angle="180" Cone="60" Model="srf08" />
    <IRSensor Id="7" X="-0.03" Y="-0.28" Angle="180" Cone="60" Model="srf08" />
    <Encoder WheelRadius="0.17" TicksPerRev="1024" />
    <Waypoint X="22.45198151590206" Y="6.1" />
  </Robot>
</Scenario>