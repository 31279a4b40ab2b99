<?xml version="1.0" encoding="utf-8"?>
<!-- Run 6 of maps/campaigns/random_slalom.toml (campaign seed 2026), kept for tests/python/test_avoid.py:
     avoid meets a box it cannot pass from where it first sees it, backs off and gets round. -->
<Scenario Name="liacc_slalom" Map="../../../maps/IW_LIACC.xml" Seed="2157847181677068" Noise="On" TimeLimit="120">
  <Obstacle Name="box1" X0="19.088687570895708" Y0="5.169001354173506" X1="19.79215693654415" Y1="5.6541767867556025" Height="1" /><Obstacle Name="box2" X0="24.582413619004186" Y0="5.2425479913037085" X1="25.251962214870797" Y1="5.88129480743716" Height="1" /><Checkpoint X="16.25701537337672" Y="6.1" Radius="0.5" />
  <Checkpoint X="26.25701537337672" Y="6.1" Radius="0.5" />
  <Robot Name="WheelChair1" Id="1" Type="Simulated" Height="0.66" Width="1.04" COM="0.81" MaxSpeed="0.5" AccelerationCurve="0.2" X="16.25701537337672" Y="6.1" DIR="-0.4873268500555348" Firmware="avoid">
    <IRSensor Id="0" X="0.72" Y="0.24" Angle="0" Cone="60" Model="srf08" />
    <IRSensor Id="1" X="0.72" Y="-0.24" Angle="0" Cone="60" Model="srf08" />
    <IRSensor Id="2" X="0.54" Y="0.24" Angle="90" Cone="60" Model="srf08" />
    <IRSensor Id="3" X="0.54" Y="-0.24" Angle="-90" Cone="60" Model="srf08" />
    <IRSensor Id="4" X="0.05" Y="0.28" Angle="90" Cone="60" Model="srf08" />
    <IRSensor Id="5" X="0.05" Y="-0.28" Angle="-90" Cone="60" Model="srf08" />
    <IRSensor Id="6" X="-0.03" Y="0.28" Angle="180" Cone="60" Model="srf08" />
    <IRSensor Id="7" X="-0.03" Y="-0.28" Angle="180" Cone="60" Model="srf08" />
    <Encoder WheelRadius="0.17" TicksPerRev="1024" />
    <Waypoint X="26.25701537337672" Y="6.1" />
  </Robot>
</Scenario>