<?xml version="1.0" encoding="UTF-8"?>
<Lab Name="crowd_world" Width="200" Height="200">
  <Wall Height="2.5">
    <Corner X="9.7000" Y="9.7000"/>
    <Corner X="10.3000" Y="9.7000"/>
    <Corner X="10.3000" Y="10.3000"/>
    <Corner X="9.7000" Y="10.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="9.7000" Y="29.7000"/>
    <Corner X="10.3000" Y="29.7000"/>
    <Corner X="10.3000" Y="30.3000"/>
    <Corner X="9.7000" Y="30.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="9.7000" Y="39.7000"/>
    <Corner X="10.3000" Y="39.7000"/>
    <Corner X="10.3000" Y="40.3000"/>
    <Corner X="9.7000" Y="40.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="9.7000" Y="59.7000"/>
    <Corner X="10.3000" Y="59.7000"/>
    <Corner X="10.3000" Y="60.3000"/>
    <Corner X="9.7000" Y="60.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="9.7000" Y="69.7000"/>
    <Corner X="10.3000" Y="69.7000"/>
    <Corner X="10.3000" Y="70.3000"/>
    <Corner X="9.7000" Y="70.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="9.7000" Y="89.7000"/>
    <Corner X="10.3000" Y="89.7000"/>
    <Corner X="10.3000" Y="90.3000"/>
    <Corner X="9.7000" Y="90.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="9.7000" Y="99.7000"/>
    <Corner X="10.3000" Y="99.7000"/>
    <Corner X="10.3000" Y="100.3000"/>
    <Corner X="9.7000" Y="100.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="9.7000" Y="119.7000"/>
    <Corner X="10.3000" Y="119.7000"/>
    <Corner X="10.3000" Y="120.3000"/>
    <Corner X="9.7000" Y="120.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="9.7000" Y="129.7000"/>
    <Corner X="10.3000" Y="129.7000"/>
    <Corner X="10.3000" Y="130.3000"/>
    <Corner X="9.7000" Y="130.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="9.7000" Y="149.7000"/>
    <Corner X="10.3000" Y="149.7000"/>
    <Corner X="10.3000" Y="150.3000"/>
    <Corner X="9.7000" Y="150.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="9.7000" Y="159.7000"/>
    <Corner X="10.3000" Y="159.7000"/>
    <Corner X="10.3000" Y="160.3000"/>
    <Corner X="9.7000" Y="160.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="9.7000" Y="179.7000"/>
    <Corner X="10.3000" Y="179.7000"/>
    <Corner X="10.3000" Y="180.3000"/>
    <Corner X="9.7000" Y="180.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="9.7000" Y="189.7000"/>
    <Corner X="10.3000" Y="189.7000"/>
    <Corner X="10.3000" Y="190.3000"/>
    <Corner X="9.7000" Y="190.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="19.7000" Y="19.7000"/>
    <Corner X="20.3000" Y="19.7000"/>
    <Corner X="20.3000" Y="20.3000"/>
    <Corner X="19.7000" Y="20.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="19.7000" Y="29.7000"/>
    <Corner X="20.3000" Y="29.7000"/>
    <Corner X="20.3000" Y="30.3000"/>
    <Corner X="19.7000" Y="30.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="19.7000" Y="49.7000"/>
    <Corner X="20.3000" Y="49.7000"/>
    <Corner X="20.3000" Y="50.3000"/>
    <Corner X="19.7000" Y="50.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="19.7000" Y="59.7000"/>
    <Corner X="20.3000" Y="59.7000"/>
    <Corner X="20.3000" Y="60.3000"/>
    <Corner X="19.7000" Y="60.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="19.7000" Y="79.7000"/>
    <Corner X="20.3000" Y="79.7000"/>
    <Corner X="20.3000" Y="80.3000"/>
    <Corner X="19.7000" Y="80.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="19.7000" Y="89.7000"/>
    <Corner X="20.3000" Y="89.7000"/>
    <Corner X="20.3000" Y="90.3000"/>
    <Corner X="19.7000" Y="90.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="19.7000" Y="109.7000"/>
    <Corner X="20.3000" Y="109.7000"/>
    <Corner X="20.3000" Y="110.3000"/>
    <Corner X="19.7000" Y="110.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="19.7000" Y="119.7000"/>
    <Corner X="20.3000" Y="119.7000"/>
    <Corner X="20.3000" Y="120.3000"/>
    <Corner X="19.7000" Y="120.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="19.7000" Y="139.7000"/>
    <Corner X="20.3000" Y="139.7000"/>
    <Corner X="20.3000" Y="140.3000"/>
    <Corner X="19.7000" Y="140.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="19.7000" Y="149.7000"/>
    <Corner X="20.3000" Y="149.7000"/>
    <Corner X="20.3000" Y="150.3000"/>
    <Corner X="19.7000" Y="150.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="19.7000" Y="169.7000"/>
    <Corner X="20.3000" Y="169.7000"/>
    <Corner X="20.3000" Y="170.3000"/>
    <Corner X="19.7000" Y="170.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="19.7000" Y="179.7000"/>
    <Corner X="20.3000" Y="179.7000"/>
    <Corner X="20.3000" Y="180.3000"/>
    <Corner X="19.7000" Y="180.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="29.7000" Y="9.7000"/>
    <Corner X="30.3000" Y="9.7000"/>
    <Corner X="30.3000" Y="10.3000"/>
    <Corner X="29.7000" Y="10.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="29.7000" Y="19.7000"/>
    <Corner X="30.3000" Y="19.7000"/>
    <Corner X="30.3000" Y="20.3000"/>
    <Corner X="29.7000" Y="20.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="29.7000" Y="39.7000"/>
    <Corner X="30.3000" Y="39.7000"/>
    <Corner X="30.3000" Y="40.3000"/>
    <Corner X="29.7000" Y="40.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="29.7000" Y="49.7000"/>
    <Corner X="30.3000" Y="49.7000"/>
    <Corner X="30.3000" Y="50.3000"/>
    <Corner X="29.7000" Y="50.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="29.7000" Y="69.7000"/>
    <Corner X="30.3000" Y="69.7000"/>
    <Corner X="30.3000" Y="70.3000"/>
    <Corner X="29.7000" Y="70.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="29.7000" Y="79.7000"/>
    <Corner X="30.3000" Y="79.7000"/>
    <Corner X="30.3000" Y="80.3000"/>
    <Corner X="29.7000" Y="80.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="29.7000" Y="99.7000"/>
    <Corner X="30.3000" Y="99.7000"/>
    <Corner X="30.3000" Y="100.3000"/>
    <Corner X="29.7000" Y="100.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="29.7000" Y="109.7000"/>
    <Corner X="30.3000" Y="109.7000"/>
    <Corner X="30.3000" Y="110.3000"/>
    <Corner X="29.7000" Y="110.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="29.7000" Y="129.7000"/>
    <Corner X="30.3000" Y="129.7000"/>
    <Corner X="30.3000" Y="130.3000"/>
    <Corner X="29.7000" Y="130.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="29.7000" Y="139.7000"/>
    <Corner X="30.3000" Y="139.7000"/>
    <Corner X="30.3000" Y="140.3000"/>
    <Corner X="29.7000" Y="140.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="29.7000" Y="159.7000"/>
    <Corner X="30.3000" Y="159.7000"/>
    <Corner X="30.3000" Y="160.3000"/>
    <Corner X="29.7000" Y="160.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="29.7000" Y="169.7000"/>
    <Corner X="30.3000" Y="169.7000"/>
    <Corner X="30.3000" Y="170.3000"/>
    <Corner X="29.7000" Y="170.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="29.7000" Y="189.7000"/>
    <Corner X="30.3000" Y="189.7000"/>
    <Corner X="30.3000" Y="190.3000"/>
    <Corner X="29.7000" Y="190.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="39.7000" Y="9.7000"/>
    <Corner X="40.3000" Y="9.7000"/>
    <Corner X="40.3000" Y="10.3000"/>
    <Corner X="39.7000" Y="10.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="39.7000" Y="29.7000"/>
    <Corner X="40.3000" Y="29.7000"/>
    <Corner X="40.3000" Y="30.3000"/>
    <Corner X="39.7000" Y="30.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="39.7000" Y="39.7000"/>
    <Corner X="40.3000" Y="39.7000"/>
    <Corner X="40.3000" Y="40.3000"/>
    <Corner X="39.7000" Y="40.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="39.7000" Y="59.7000"/>
    <Corner X="40.3000" Y="59.7000"/>
    <Corner X="40.3000" Y="60.3000"/>
    <Corner X="39.7000" Y="60.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="39.7000" Y="69.7000"/>
    <Corner X="40.3000" Y="69.7000"/>
    <Corner X="40.3000" Y="70.3000"/>
    <Corner X="39.7000" Y="70.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="39.7000" Y="89.7000"/>
    <Corner X="40.3000" Y="89.7000"/>
    <Corner X="40.3000" Y="90.3000"/>
    <Corner X="39.7000" Y="90.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="39.7000" Y="99.7000"/>
    <Corner X="40.3000" Y="99.7000"/>
    <Corner X="40.3000" Y="100.3000"/>
    <Corner X="39.7000" Y="100.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="39.7000" Y="119.7000"/>
    <Corner X="40.3000" Y="119.7000"/>
    <Corner X="40.3000" Y="120.3000"/>
    <Corner X="39.7000" Y="120.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="39.7000" Y="129.7000"/>
    <Corner X="40.3000" Y="129.7000"/>
    <Corner X="40.3000" Y="130.3000"/>
    <Corner X="39.7000" Y="130.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="39.7000" Y="149.7000"/>
    <Corner X="40.3000" Y="149.7000"/>
    <Corner X="40.3000" Y="150.3000"/>
    <Corner X="39.7000" Y="150.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="39.7000" Y="159.7000"/>
    <Corner X="40.3000" Y="159.7000"/>
    <Corner X="40.3000" Y="160.3000"/>
    <Corner X="39.7000" Y="160.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="39.7000" Y="179.7000"/>
    <Corner X="40.3000" Y="179.7000"/>
    <Corner X="40.3000" Y="180.3000"/>
    <Corner X="39.7000" Y="180.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="39.7000" Y="189.7000"/>
    <Corner X="40.3000" Y="189.7000"/>
    <Corner X="40.3000" Y="190.3000"/>
    <Corner X="39.7000" Y="190.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="49.7000" Y="19.7000"/>
    <Corner X="50.3000" Y="19.7000"/>
    <Corner X="50.3000" Y="20.3000"/>
    <Corner X="49.7000" Y="20.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="49.7000" Y="29.7000"/>
    <Corner X="50.3000" Y="29.7000"/>
    <Corner X="50.3000" Y="30.3000"/>
    <Corner X="49.7000" Y="30.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="49.7000" Y="49.7000"/>
    <Corner X="50.3000" Y="49.7000"/>
    <Corner X="50.3000" Y="50.3000"/>
    <Corner X="49.7000" Y="50.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="49.7000" Y="59.7000"/>
    <Corner X="50.3000" Y="59.7000"/>
    <Corner X="50.3000" Y="60.3000"/>
    <Corner X="49.7000" Y="60.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="49.7000" Y="79.7000"/>
    <Corner X="50.3000" Y="79.7000"/>
    <Corner X="50.3000" Y="80.3000"/>
    <Corner X="49.7000" Y="80.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="49.7000" Y="89.7000"/>
    <Corner X="50.3000" Y="89.7000"/>
    <Corner X="50.3000" Y="90.3000"/>
    <Corner X="49.7000" Y="90.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="49.7000" Y="109.7000"/>
    <Corner X="50.3000" Y="109.7000"/>
    <Corner X="50.3000" Y="110.3000"/>
    <Corner X="49.7000" Y="110.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="49.7000" Y="119.7000"/>
    <Corner X="50.3000" Y="119.7000"/>
    <Corner X="50.3000" Y="120.3000"/>
    <Corner X="49.7000" Y="120.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="49.7000" Y="139.7000"/>
    <Corner X="50.3000" Y="139.7000"/>
    <Corner X="50.3000" Y="140.3000"/>
    <Corner X="49.7000" Y="140.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="49.7000" Y="149.7000"/>
    <Corner X="50.3000" Y="149.7000"/>
    <Corner X="50.3000" Y="150.3000"/>
    <Corner X="49.7000" Y="150.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="49.7000" Y="169.7000"/>
    <Corner X="50.3000" Y="169.7000"/>
    <Corner X="50.3000" Y="170.3000"/>
    <Corner X="49.7000" Y="170.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="49.7000" Y="179.7000"/>
    <Corner X="50.3000" Y="179.7000"/>
    <Corner X="50.3000" Y="180.3000"/>
    <Corner X="49.7000" Y="180.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="59.7000" Y="9.7000"/>
    <Corner X="60.3000" Y="9.7000"/>
    <Corner X="60.3000" Y="10.3000"/>
    <Corner X="59.7000" Y="10.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="59.7000" Y="19.7000"/>
    <Corner X="60.3000" Y="19.7000"/>
    <Corner X="60.3000" Y="20.3000"/>
    <Corner X="59.7000" Y="20.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="59.7000" Y="39.7000"/>
    <Corner X="60.3000" Y="39.7000"/>
    <Corner X="60.3000" Y="40.3000"/>
    <Corner X="59.7000" Y="40.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="59.7000" Y="49.7000"/>
    <Corner X="60.3000" Y="49.7000"/>
    <Corner X="60.3000" Y="50.3000"/>
    <Corner X="59.7000" Y="50.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="59.7000" Y="69.7000"/>
    <Corner X="60.3000" Y="69.7000"/>
    <Corner X="60.3000" Y="70.3000"/>
    <Corner X="59.7000" Y="70.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="59.7000" Y="79.7000"/>
    <Corner X="60.3000" Y="79.7000"/>
    <Corner X="60.3000" Y="80.3000"/>
    <Corner X="59.7000" Y="80.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="59.7000" Y="99.7000"/>
    <Corner X="60.3000" Y="99.7000"/>
    <Corner X="60.3000" Y="100.3000"/>
    <Corner X="59.7000" Y="100.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="59.7000" Y="109.7000"/>
    <Corner X="60.3000" Y="109.7000"/>
    <Corner X="60.3000" Y="110.3000"/>
    <Corner X="59.7000" Y="110.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="59.7000" Y="129.7000"/>
    <Corner X="60.3000" Y="129.7000"/>
    <Corner X="60.3000" Y="130.3000"/>
    <Corner X="59.7000" Y="130.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="59.7000" Y="139.7000"/>
    <Corner X="60.3000" Y="139.7000"/>
    <Corner X="60.3000" Y="140.3000"/>
    <Corner X="59.7000" Y="140.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="59.7000" Y="159.7000"/>
    <Corner X="60.3000" Y="159.7000"/>
    <Corner X="60.3000" Y="160.3000"/>
    <Corner X="59.7000" Y="160.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="59.7000" Y="169.7000"/>
    <Corner X="60.3000" Y="169.7000"/>
    <Corner X="60.3000" Y="170.3000"/>
    <Corner X="59.7000" Y="170.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="59.7000" Y="189.7000"/>
    <Corner X="60.3000" Y="189.7000"/>
    <Corner X="60.3000" Y="190.3000"/>
    <Corner X="59.7000" Y="190.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="69.7000" Y="9.7000"/>
    <Corner X="70.3000" Y="9.7000"/>
    <Corner X="70.3000" Y="10.3000"/>
    <Corner X="69.7000" Y="10.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="69.7000" Y="29.7000"/>
    <Corner X="70.3000" Y="29.7000"/>
    <Corner X="70.3000" Y="30.3000"/>
    <Corner X="69.7000" Y="30.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="69.7000" Y="39.7000"/>
    <Corner X="70.3000" Y="39.7000"/>
    <Corner X="70.3000" Y="40.3000"/>
    <Corner X="69.7000" Y="40.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="69.7000" Y="59.7000"/>
    <Corner X="70.3000" Y="59.7000"/>
    <Corner X="70.3000" Y="60.3000"/>
    <Corner X="69.7000" Y="60.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="69.7000" Y="69.7000"/>
    <Corner X="70.3000" Y="69.7000"/>
    <Corner X="70.3000" Y="70.3000"/>
    <Corner X="69.7000" Y="70.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="69.7000" Y="89.7000"/>
    <Corner X="70.3000" Y="89.7000"/>
    <Corner X="70.3000" Y="90.3000"/>
    <Corner X="69.7000" Y="90.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="69.7000" Y="99.7000"/>
    <Corner X="70.3000" Y="99.7000"/>
    <Corner X="70.3000" Y="100.3000"/>
    <Corner X="69.7000" Y="100.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="69.7000" Y="119.7000"/>
    <Corner X="70.3000" Y="119.7000"/>
    <Corner X="70.3000" Y="120.3000"/>
    <Corner X="69.7000" Y="120.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="69.7000" Y="129.7000"/>
    <Corner X="70.3000" Y="129.7000"/>
    <Corner X="70.3000" Y="130.3000"/>
    <Corner X="69.7000" Y="130.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="69.7000" Y="149.7000"/>
    <Corner X="70.3000" Y="149.7000"/>
    <Corner X="70.3000" Y="150.3000"/>
    <Corner X="69.7000" Y="150.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="69.7000" Y="159.7000"/>
    <Corner X="70.3000" Y="159.7000"/>
    <Corner X="70.3000" Y="160.3000"/>
    <Corner X="69.7000" Y="160.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="69.7000" Y="179.7000"/>
    <Corner X="70.3000" Y="179.7000"/>
    <Corner X="70.3000" Y="180.3000"/>
    <Corner X="69.7000" Y="180.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="69.7000" Y="189.7000"/>
    <Corner X="70.3000" Y="189.7000"/>
    <Corner X="70.3000" Y="190.3000"/>
    <Corner X="69.7000" Y="190.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="79.7000" Y="19.7000"/>
    <Corner X="80.3000" Y="19.7000"/>
    <Corner X="80.3000" Y="20.3000"/>
    <Corner X="79.7000" Y="20.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="79.7000" Y="29.7000"/>
    <Corner X="80.3000" Y="29.7000"/>
    <Corner X="80.3000" Y="30.3000"/>
    <Corner X="79.7000" Y="30.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="79.7000" Y="49.7000"/>
    <Corner X="80.3000" Y="49.7000"/>
    <Corner X="80.3000" Y="50.3000"/>
    <Corner X="79.7000" Y="50.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="79.7000" Y="59.7000"/>
    <Corner X="80.3000" Y="59.7000"/>
    <Corner X="80.3000" Y="60.3000"/>
    <Corner X="79.7000" Y="60.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="79.7000" Y="79.7000"/>
    <Corner X="80.3000" Y="79.7000"/>
    <Corner X="80.3000" Y="80.3000"/>
    <Corner X="79.7000" Y="80.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="79.7000" Y="89.7000"/>
    <Corner X="80.3000" Y="89.7000"/>
    <Corner X="80.3000" Y="90.3000"/>
    <Corner X="79.7000" Y="90.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="79.7000" Y="109.7000"/>
    <Corner X="80.3000" Y="109.7000"/>
    <Corner X="80.3000" Y="110.3000"/>
    <Corner X="79.7000" Y="110.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="79.7000" Y="119.7000"/>
    <Corner X="80.3000" Y="119.7000"/>
    <Corner X="80.3000" Y="120.3000"/>
    <Corner X="79.7000" Y="120.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="79.7000" Y="139.7000"/>
    <Corner X="80.3000" Y="139.7000"/>
    <Corner X="80.3000" Y="140.3000"/>
    <Corner X="79.7000" Y="140.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="79.7000" Y="149.7000"/>
    <Corner X="80.3000" Y="149.7000"/>
    <Corner X="80.3000" Y="150.3000"/>
    <Corner X="79.7000" Y="150.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="79.7000" Y="169.7000"/>
    <Corner X="80.3000" Y="169.7000"/>
    <Corner X="80.3000" Y="170.3000"/>
    <Corner X="79.7000" Y="170.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="79.7000" Y="179.7000"/>
    <Corner X="80.3000" Y="179.7000"/>
    <Corner X="80.3000" Y="180.3000"/>
    <Corner X="79.7000" Y="180.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="89.7000" Y="9.7000"/>
    <Corner X="90.3000" Y="9.7000"/>
    <Corner X="90.3000" Y="10.3000"/>
    <Corner X="89.7000" Y="10.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="89.7000" Y="19.7000"/>
    <Corner X="90.3000" Y="19.7000"/>
    <Corner X="90.3000" Y="20.3000"/>
    <Corner X="89.7000" Y="20.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="89.7000" Y="39.7000"/>
    <Corner X="90.3000" Y="39.7000"/>
    <Corner X="90.3000" Y="40.3000"/>
    <Corner X="89.7000" Y="40.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="89.7000" Y="49.7000"/>
    <Corner X="90.3000" Y="49.7000"/>
    <Corner X="90.3000" Y="50.3000"/>
    <Corner X="89.7000" Y="50.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="89.7000" Y="69.7000"/>
    <Corner X="90.3000" Y="69.7000"/>
    <Corner X="90.3000" Y="70.3000"/>
    <Corner X="89.7000" Y="70.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="89.7000" Y="79.7000"/>
    <Corner X="90.3000" Y="79.7000"/>
    <Corner X="90.3000" Y="80.3000"/>
    <Corner X="89.7000" Y="80.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="89.7000" Y="99.7000"/>
    <Corner X="90.3000" Y="99.7000"/>
    <Corner X="90.3000" Y="100.3000"/>
    <Corner X="89.7000" Y="100.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="89.7000" Y="109.7000"/>
    <Corner X="90.3000" Y="109.7000"/>
    <Corner X="90.3000" Y="110.3000"/>
    <Corner X="89.7000" Y="110.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="89.7000" Y="129.7000"/>
    <Corner X="90.3000" Y="129.7000"/>
    <Corner X="90.3000" Y="130.3000"/>
    <Corner X="89.7000" Y="130.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="89.7000" Y="139.7000"/>
    <Corner X="90.3000" Y="139.7000"/>
    <Corner X="90.3000" Y="140.3000"/>
    <Corner X="89.7000" Y="140.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="89.7000" Y="159.7000"/>
    <Corner X="90.3000" Y="159.7000"/>
    <Corner X="90.3000" Y="160.3000"/>
    <Corner X="89.7000" Y="160.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="89.7000" Y="169.7000"/>
    <Corner X="90.3000" Y="169.7000"/>
    <Corner X="90.3000" Y="170.3000"/>
    <Corner X="89.7000" Y="170.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="89.7000" Y="189.7000"/>
    <Corner X="90.3000" Y="189.7000"/>
    <Corner X="90.3000" Y="190.3000"/>
    <Corner X="89.7000" Y="190.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="99.7000" Y="9.7000"/>
    <Corner X="100.3000" Y="9.7000"/>
    <Corner X="100.3000" Y="10.3000"/>
    <Corner X="99.7000" Y="10.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="99.7000" Y="29.7000"/>
    <Corner X="100.3000" Y="29.7000"/>
    <Corner X="100.3000" Y="30.3000"/>
    <Corner X="99.7000" Y="30.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="99.7000" Y="39.7000"/>
    <Corner X="100.3000" Y="39.7000"/>
    <Corner X="100.3000" Y="40.3000"/>
    <Corner X="99.7000" Y="40.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="99.7000" Y="59.7000"/>
    <Corner X="100.3000" Y="59.7000"/>
    <Corner X="100.3000" Y="60.3000"/>
    <Corner X="99.7000" Y="60.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="99.7000" Y="69.7000"/>
    <Corner X="100.3000" Y="69.7000"/>
    <Corner X="100.3000" Y="70.3000"/>
    <Corner X="99.7000" Y="70.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="99.7000" Y="89.7000"/>
    <Corner X="100.3000" Y="89.7000"/>
    <Corner X="100.3000" Y="90.3000"/>
    <Corner X="99.7000" Y="90.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="99.7000" Y="99.7000"/>
    <Corner X="100.3000" Y="99.7000"/>
    <Corner X="100.3000" Y="100.3000"/>
    <Corner X="99.7000" Y="100.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="99.7000" Y="119.7000"/>
    <Corner X="100.3000" Y="119.7000"/>
    <Corner X="100.3000" Y="120.3000"/>
    <Corner X="99.7000" Y="120.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="99.7000" Y="129.7000"/>
    <Corner X="100.3000" Y="129.7000"/>
    <Corner X="100.3000" Y="130.3000"/>
    <Corner X="99.7000" Y="130.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="99.7000" Y="149.7000"/>
    <Corner X="100.3000" Y="149.7000"/>
    <Corner X="100.3000" Y="150.3000"/>
    <Corner X="99.7000" Y="150.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="99.7000" Y="159.7000"/>
    <Corner X="100.3000" Y="159.7000"/>
    <Corner X="100.3000" Y="160.3000"/>
    <Corner X="99.7000" Y="160.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="99.7000" Y="179.7000"/>
    <Corner X="100.3000" Y="179.7000"/>
    <Corner X="100.3000" Y="180.3000"/>
    <Corner X="99.7000" Y="180.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="99.7000" Y="189.7000"/>
    <Corner X="100.3000" Y="189.7000"/>
    <Corner X="100.3000" Y="190.3000"/>
    <Corner X="99.7000" Y="190.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="109.7000" Y="19.7000"/>
    <Corner X="110.3000" Y="19.7000"/>
    <Corner X="110.3000" Y="20.3000"/>
    <Corner X="109.7000" Y="20.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="109.7000" Y="29.7000"/>
    <Corner X="110.3000" Y="29.7000"/>
    <Corner X="110.3000" Y="30.3000"/>
    <Corner X="109.7000" Y="30.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="109.7000" Y="49.7000"/>
    <Corner X="110.3000" Y="49.7000"/>
    <Corner X="110.3000" Y="50.3000"/>
    <Corner X="109.7000" Y="50.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="109.7000" Y="59.7000"/>
    <Corner X="110.3000" Y="59.7000"/>
    <Corner X="110.3000" Y="60.3000"/>
    <Corner X="109.7000" Y="60.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="109.7000" Y="79.7000"/>
    <Corner X="110.3000" Y="79.7000"/>
    <Corner X="110.3000" Y="80.3000"/>
    <Corner X="109.7000" Y="80.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="109.7000" Y="89.7000"/>
    <Corner X="110.3000" Y="89.7000"/>
    <Corner X="110.3000" Y="90.3000"/>
    <Corner X="109.7000" Y="90.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="109.7000" Y="109.7000"/>
    <Corner X="110.3000" Y="109.7000"/>
    <Corner X="110.3000" Y="110.3000"/>
    <Corner X="109.7000" Y="110.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="109.7000" Y="119.7000"/>
    <Corner X="110.3000" Y="119.7000"/>
    <Corner X="110.3000" Y="120.3000"/>
    <Corner X="109.7000" Y="120.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="109.7000" Y="139.7000"/>
    <Corner X="110.3000" Y="139.7000"/>
    <Corner X="110.3000" Y="140.3000"/>
    <Corner X="109.7000" Y="140.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="109.7000" Y="149.7000"/>
    <Corner X="110.3000" Y="149.7000"/>
    <Corner X="110.3000" Y="150.3000"/>
    <Corner X="109.7000" Y="150.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="109.7000" Y="169.7000"/>
    <Corner X="110.3000" Y="169.7000"/>
    <Corner X="110.3000" Y="170.3000"/>
    <Corner X="109.7000" Y="170.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="109.7000" Y="179.7000"/>
    <Corner X="110.3000" Y="179.7000"/>
    <Corner X="110.3000" Y="180.3000"/>
    <Corner X="109.7000" Y="180.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="119.7000" Y="9.7000"/>
    <Corner X="120.3000" Y="9.7000"/>
    <Corner X="120.3000" Y="10.3000"/>
    <Corner X="119.7000" Y="10.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="119.7000" Y="19.7000"/>
    <Corner X="120.3000" Y="19.7000"/>
    <Corner X="120.3000" Y="20.3000"/>
    <Corner X="119.7000" Y="20.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="119.7000" Y="39.7000"/>
    <Corner X="120.3000" Y="39.7000"/>
    <Corner X="120.3000" Y="40.3000"/>
    <Corner X="119.7000" Y="40.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="119.7000" Y="49.7000"/>
    <Corner X="120.3000" Y="49.7000"/>
    <Corner X="120.3000" Y="50.3000"/>
    <Corner X="119.7000" Y="50.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="119.7000" Y="69.7000"/>
    <Corner X="120.3000" Y="69.7000"/>
    <Corner X="120.3000" Y="70.3000"/>
    <Corner X="119.7000" Y="70.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="119.7000" Y="79.7000"/>
    <Corner X="120.3000" Y="79.7000"/>
    <Corner X="120.3000" Y="80.3000"/>
    <Corner X="119.7000" Y="80.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="119.7000" Y="99.7000"/>
    <Corner X="120.3000" Y="99.7000"/>
    <Corner X="120.3000" Y="100.3000"/>
    <Corner X="119.7000" Y="100.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="119.7000" Y="109.7000"/>
    <Corner X="120.3000" Y="109.7000"/>
    <Corner X="120.3000" Y="110.3000"/>
    <Corner X="119.7000" Y="110.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="119.7000" Y="129.7000"/>
    <Corner X="120.3000" Y="129.7000"/>
    <Corner X="120.3000" Y="130.3000"/>
    <Corner X="119.7000" Y="130.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="119.7000" Y="139.7000"/>
    <Corner X="120.3000" Y="139.7000"/>
    <Corner X="120.3000" Y="140.3000"/>
    <Corner X="119.7000" Y="140.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="119.7000" Y="159.7000"/>
    <Corner X="120.3000" Y="159.7000"/>
    <Corner X="120.3000" Y="160.3000"/>
    <Corner X="119.7000" Y="160.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="119.7000" Y="169.7000"/>
    <Corner X="120.3000" Y="169.7000"/>
    <Corner X="120.3000" Y="170.3000"/>
    <Corner X="119.7000" Y="170.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="119.7000" Y="189.7000"/>
    <Corner X="120.3000" Y="189.7000"/>
    <Corner X="120.3000" Y="190.3000"/>
    <Corner X="119.7000" Y="190.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="129.7000" Y="9.7000"/>
    <Corner X="130.3000" Y="9.7000"/>
    <Corner X="130.3000" Y="10.3000"/>
    <Corner X="129.7000" Y="10.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="129.7000" Y="29.7000"/>
    <Corner X="130.3000" Y="29.7000"/>
    <Corner X="130.3000" Y="30.3000"/>
    <Corner X="129.7000" Y="30.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="129.7000" Y="39.7000"/>
    <Corner X="130.3000" Y="39.7000"/>
    <Corner X="130.3000" Y="40.3000"/>
    <Corner X="129.7000" Y="40.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="129.7000" Y="59.7000"/>
    <Corner X="130.3000" Y="59.7000"/>
    <Corner X="130.3000" Y="60.3000"/>
    <Corner X="129.7000" Y="60.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="129.7000" Y="69.7000"/>
    <Corner X="130.3000" Y="69.7000"/>
    <Corner X="130.3000" Y="70.3000"/>
    <Corner X="129.7000" Y="70.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="129.7000" Y="89.7000"/>
    <Corner X="130.3000" Y="89.7000"/>
    <Corner X="130.3000" Y="90.3000"/>
    <Corner X="129.7000" Y="90.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="129.7000" Y="99.7000"/>
    <Corner X="130.3000" Y="99.7000"/>
    <Corner X="130.3000" Y="100.3000"/>
    <Corner X="129.7000" Y="100.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="129.7000" Y="119.7000"/>
    <Corner X="130.3000" Y="119.7000"/>
    <Corner X="130.3000" Y="120.3000"/>
    <Corner X="129.7000" Y="120.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="129.7000" Y="129.7000"/>
    <Corner X="130.3000" Y="129.7000"/>
    <Corner X="130.3000" Y="130.3000"/>
    <Corner X="129.7000" Y="130.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="129.7000" Y="149.7000"/>
    <Corner X="130.3000" Y="149.7000"/>
    <Corner X="130.3000" Y="150.3000"/>
    <Corner X="129.7000" Y="150.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="129.7000" Y="159.7000"/>
    <Corner X="130.3000" Y="159.7000"/>
    <Corner X="130.3000" Y="160.3000"/>
    <Corner X="129.7000" Y="160.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="129.7000" Y="179.7000"/>
    <Corner X="130.3000" Y="179.7000"/>
    <Corner X="130.3000" Y="180.3000"/>
    <Corner X="129.7000" Y="180.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="129.7000" Y="189.7000"/>
    <Corner X="130.3000" Y="189.7000"/>
    <Corner X="130.3000" Y="190.3000"/>
    <Corner X="129.7000" Y="190.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="139.7000" Y="19.7000"/>
    <Corner X="140.3000" Y="19.7000"/>
    <Corner X="140.3000" Y="20.3000"/>
    <Corner X="139.7000" Y="20.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="139.7000" Y="29.7000"/>
    <Corner X="140.3000" Y="29.7000"/>
    <Corner X="140.3000" Y="30.3000"/>
    <Corner X="139.7000" Y="30.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="139.7000" Y="49.7000"/>
    <Corner X="140.3000" Y="49.7000"/>
    <Corner X="140.3000" Y="50.3000"/>
    <Corner X="139.7000" Y="50.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="139.7000" Y="59.7000"/>
    <Corner X="140.3000" Y="59.7000"/>
    <Corner X="140.3000" Y="60.3000"/>
    <Corner X="139.7000" Y="60.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="139.7000" Y="79.7000"/>
    <Corner X="140.3000" Y="79.7000"/>
    <Corner X="140.3000" Y="80.3000"/>
    <Corner X="139.7000" Y="80.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="139.7000" Y="89.7000"/>
    <Corner X="140.3000" Y="89.7000"/>
    <Corner X="140.3000" Y="90.3000"/>
    <Corner X="139.7000" Y="90.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="139.7000" Y="109.7000"/>
    <Corner X="140.3000" Y="109.7000"/>
    <Corner X="140.3000" Y="110.3000"/>
    <Corner X="139.7000" Y="110.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="139.7000" Y="119.7000"/>
    <Corner X="140.3000" Y="119.7000"/>
    <Corner X="140.3000" Y="120.3000"/>
    <Corner X="139.7000" Y="120.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="139.7000" Y="139.7000"/>
    <Corner X="140.3000" Y="139.7000"/>
    <Corner X="140.3000" Y="140.3000"/>
    <Corner X="139.7000" Y="140.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="139.7000" Y="149.7000"/>
    <Corner X="140.3000" Y="149.7000"/>
    <Corner X="140.3000" Y="150.3000"/>
    <Corner X="139.7000" Y="150.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="139.7000" Y="169.7000"/>
    <Corner X="140.3000" Y="169.7000"/>
    <Corner X="140.3000" Y="170.3000"/>
    <Corner X="139.7000" Y="170.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="139.7000" Y="179.7000"/>
    <Corner X="140.3000" Y="179.7000"/>
    <Corner X="140.3000" Y="180.3000"/>
    <Corner X="139.7000" Y="180.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="149.7000" Y="9.7000"/>
    <Corner X="150.3000" Y="9.7000"/>
    <Corner X="150.3000" Y="10.3000"/>
    <Corner X="149.7000" Y="10.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="149.7000" Y="19.7000"/>
    <Corner X="150.3000" Y="19.7000"/>
    <Corner X="150.3000" Y="20.3000"/>
    <Corner X="149.7000" Y="20.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="149.7000" Y="39.7000"/>
    <Corner X="150.3000" Y="39.7000"/>
    <Corner X="150.3000" Y="40.3000"/>
    <Corner X="149.7000" Y="40.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="149.7000" Y="49.7000"/>
    <Corner X="150.3000" Y="49.7000"/>
    <Corner X="150.3000" Y="50.3000"/>
    <Corner X="149.7000" Y="50.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="149.7000" Y="69.7000"/>
    <Corner X="150.3000" Y="69.7000"/>
    <Corner X="150.3000" Y="70.3000"/>
    <Corner X="149.7000" Y="70.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="149.7000" Y="79.7000"/>
    <Corner X="150.3000" Y="79.7000"/>
    <Corner X="150.3000" Y="80.3000"/>
    <Corner X="149.7000" Y="80.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="149.7000" Y="99.7000"/>
    <Corner X="150.3000" Y="99.7000"/>
    <Corner X="150.3000" Y="100.3000"/>
    <Corner X="149.7000" Y="100.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="149.7000" Y="109.7000"/>
    <Corner X="150.3000" Y="109.7000"/>
    <Corner X="150.3000" Y="110.3000"/>
    <Corner X="149.7000" Y="110.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="149.7000" Y="129.7000"/>
    <Corner X="150.3000" Y="129.7000"/>
    <Corner X="150.3000" Y="130.3000"/>
    <Corner X="149.7000" Y="130.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="149.7000" Y="139.7000"/>
    <Corner X="150.3000" Y="139.7000"/>
    <Corner X="150.3000" Y="140.3000"/>
    <Corner X="149.7000" Y="140.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="149.7000" Y="159.7000"/>
    <Corner X="150.3000" Y="159.7000"/>
    <Corner X="150.3000" Y="160.3000"/>
    <Corner X="149.7000" Y="160.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="149.7000" Y="169.7000"/>
    <Corner X="150.3000" Y="169.7000"/>
    <Corner X="150.3000" Y="170.3000"/>
    <Corner X="149.7000" Y="170.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="149.7000" Y="189.7000"/>
    <Corner X="150.3000" Y="189.7000"/>
    <Corner X="150.3000" Y="190.3000"/>
    <Corner X="149.7000" Y="190.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="159.7000" Y="9.7000"/>
    <Corner X="160.3000" Y="9.7000"/>
    <Corner X="160.3000" Y="10.3000"/>
    <Corner X="159.7000" Y="10.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="159.7000" Y="29.7000"/>
    <Corner X="160.3000" Y="29.7000"/>
    <Corner X="160.3000" Y="30.3000"/>
    <Corner X="159.7000" Y="30.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="159.7000" Y="39.7000"/>
    <Corner X="160.3000" Y="39.7000"/>
    <Corner X="160.3000" Y="40.3000"/>
    <Corner X="159.7000" Y="40.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="159.7000" Y="59.7000"/>
    <Corner X="160.3000" Y="59.7000"/>
    <Corner X="160.3000" Y="60.3000"/>
    <Corner X="159.7000" Y="60.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="159.7000" Y="69.7000"/>
    <Corner X="160.3000" Y="69.7000"/>
    <Corner X="160.3000" Y="70.3000"/>
    <Corner X="159.7000" Y="70.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="159.7000" Y="89.7000"/>
    <Corner X="160.3000" Y="89.7000"/>
    <Corner X="160.3000" Y="90.3000"/>
    <Corner X="159.7000" Y="90.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="159.7000" Y="99.7000"/>
    <Corner X="160.3000" Y="99.7000"/>
    <Corner X="160.3000" Y="100.3000"/>
    <Corner X="159.7000" Y="100.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="159.7000" Y="119.7000"/>
    <Corner X="160.3000" Y="119.7000"/>
    <Corner X="160.3000" Y="120.3000"/>
    <Corner X="159.7000" Y="120.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="159.7000" Y="129.7000"/>
    <Corner X="160.3000" Y="129.7000"/>
    <Corner X="160.3000" Y="130.3000"/>
    <Corner X="159.7000" Y="130.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="159.7000" Y="149.7000"/>
    <Corner X="160.3000" Y="149.7000"/>
    <Corner X="160.3000" Y="150.3000"/>
    <Corner X="159.7000" Y="150.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="159.7000" Y="159.7000"/>
    <Corner X="160.3000" Y="159.7000"/>
    <Corner X="160.3000" Y="160.3000"/>
    <Corner X="159.7000" Y="160.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="159.7000" Y="179.7000"/>
    <Corner X="160.3000" Y="179.7000"/>
    <Corner X="160.3000" Y="180.3000"/>
    <Corner X="159.7000" Y="180.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="159.7000" Y="189.7000"/>
    <Corner X="160.3000" Y="189.7000"/>
    <Corner X="160.3000" Y="190.3000"/>
    <Corner X="159.7000" Y="190.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="169.7000" Y="19.7000"/>
    <Corner X="170.3000" Y="19.7000"/>
    <Corner X="170.3000" Y="20.3000"/>
    <Corner X="169.7000" Y="20.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="169.7000" Y="29.7000"/>
    <Corner X="170.3000" Y="29.7000"/>
    <Corner X="170.3000" Y="30.3000"/>
    <Corner X="169.7000" Y="30.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="169.7000" Y="49.7000"/>
    <Corner X="170.3000" Y="49.7000"/>
    <Corner X="170.3000" Y="50.3000"/>
    <Corner X="169.7000" Y="50.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="169.7000" Y="59.7000"/>
    <Corner X="170.3000" Y="59.7000"/>
    <Corner X="170.3000" Y="60.3000"/>
    <Corner X="169.7000" Y="60.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="169.7000" Y="79.7000"/>
    <Corner X="170.3000" Y="79.7000"/>
    <Corner X="170.3000" Y="80.3000"/>
    <Corner X="169.7000" Y="80.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="169.7000" Y="89.7000"/>
    <Corner X="170.3000" Y="89.7000"/>
    <Corner X="170.3000" Y="90.3000"/>
    <Corner X="169.7000" Y="90.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="169.7000" Y="109.7000"/>
    <Corner X="170.3000" Y="109.7000"/>
    <Corner X="170.3000" Y="110.3000"/>
    <Corner X="169.7000" Y="110.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="169.7000" Y="119.7000"/>
    <Corner X="170.3000" Y="119.7000"/>
    <Corner X="170.3000" Y="120.3000"/>
    <Corner X="169.7000" Y="120.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="169.7000" Y="139.7000"/>
    <Corner X="170.3000" Y="139.7000"/>
    <Corner X="170.3000" Y="140.3000"/>
    <Corner X="169.7000" Y="140.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="169.7000" Y="149.7000"/>
    <Corner X="170.3000" Y="149.7000"/>
    <Corner X="170.3000" Y="150.3000"/>
    <Corner X="169.7000" Y="150.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="169.7000" Y="169.7000"/>
    <Corner X="170.3000" Y="169.7000"/>
    <Corner X="170.3000" Y="170.3000"/>
    <Corner X="169.7000" Y="170.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="169.7000" Y="179.7000"/>
    <Corner X="170.3000" Y="179.7000"/>
    <Corner X="170.3000" Y="180.3000"/>
    <Corner X="169.7000" Y="180.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="179.7000" Y="9.7000"/>
    <Corner X="180.3000" Y="9.7000"/>
    <Corner X="180.3000" Y="10.3000"/>
    <Corner X="179.7000" Y="10.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="179.7000" Y="19.7000"/>
    <Corner X="180.3000" Y="19.7000"/>
    <Corner X="180.3000" Y="20.3000"/>
    <Corner X="179.7000" Y="20.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="179.7000" Y="39.7000"/>
    <Corner X="180.3000" Y="39.7000"/>
    <Corner X="180.3000" Y="40.3000"/>
    <Corner X="179.7000" Y="40.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="179.7000" Y="49.7000"/>
    <Corner X="180.3000" Y="49.7000"/>
    <Corner X="180.3000" Y="50.3000"/>
    <Corner X="179.7000" Y="50.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="179.7000" Y="69.7000"/>
    <Corner X="180.3000" Y="69.7000"/>
    <Corner X="180.3000" Y="70.3000"/>
    <Corner X="179.7000" Y="70.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="179.7000" Y="79.7000"/>
    <Corner X="180.3000" Y="79.7000"/>
    <Corner X="180.3000" Y="80.3000"/>
    <Corner X="179.7000" Y="80.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="179.7000" Y="99.7000"/>
    <Corner X="180.3000" Y="99.7000"/>
    <Corner X="180.3000" Y="100.3000"/>
    <Corner X="179.7000" Y="100.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="179.7000" Y="109.7000"/>
    <Corner X="180.3000" Y="109.7000"/>
    <Corner X="180.3000" Y="110.3000"/>
    <Corner X="179.7000" Y="110.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="179.7000" Y="129.7000"/>
    <Corner X="180.3000" Y="129.7000"/>
    <Corner X="180.3000" Y="130.3000"/>
    <Corner X="179.7000" Y="130.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="179.7000" Y="139.7000"/>
    <Corner X="180.3000" Y="139.7000"/>
    <Corner X="180.3000" Y="140.3000"/>
    <Corner X="179.7000" Y="140.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="179.7000" Y="159.7000"/>
    <Corner X="180.3000" Y="159.7000"/>
    <Corner X="180.3000" Y="160.3000"/>
    <Corner X="179.7000" Y="160.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="179.7000" Y="169.7000"/>
    <Corner X="180.3000" Y="169.7000"/>
    <Corner X="180.3000" Y="170.3000"/>
    <Corner X="179.7000" Y="170.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="179.7000" Y="189.7000"/>
    <Corner X="180.3000" Y="189.7000"/>
    <Corner X="180.3000" Y="190.3000"/>
    <Corner X="179.7000" Y="190.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="189.7000" Y="9.7000"/>
    <Corner X="190.3000" Y="9.7000"/>
    <Corner X="190.3000" Y="10.3000"/>
    <Corner X="189.7000" Y="10.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="189.7000" Y="29.7000"/>
    <Corner X="190.3000" Y="29.7000"/>
    <Corner X="190.3000" Y="30.3000"/>
    <Corner X="189.7000" Y="30.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="189.7000" Y="39.7000"/>
    <Corner X="190.3000" Y="39.7000"/>
    <Corner X="190.3000" Y="40.3000"/>
    <Corner X="189.7000" Y="40.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="189.7000" Y="59.7000"/>
    <Corner X="190.3000" Y="59.7000"/>
    <Corner X="190.3000" Y="60.3000"/>
    <Corner X="189.7000" Y="60.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="189.7000" Y="69.7000"/>
    <Corner X="190.3000" Y="69.7000"/>
    <Corner X="190.3000" Y="70.3000"/>
    <Corner X="189.7000" Y="70.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="189.7000" Y="89.7000"/>
    <Corner X="190.3000" Y="89.7000"/>
    <Corner X="190.3000" Y="90.3000"/>
    <Corner X="189.7000" Y="90.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="189.7000" Y="99.7000"/>
    <Corner X="190.3000" Y="99.7000"/>
    <Corner X="190.3000" Y="100.3000"/>
    <Corner X="189.7000" Y="100.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="189.7000" Y="119.7000"/>
    <Corner X="190.3000" Y="119.7000"/>
    <Corner X="190.3000" Y="120.3000"/>
    <Corner X="189.7000" Y="120.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="189.7000" Y="129.7000"/>
    <Corner X="190.3000" Y="129.7000"/>
    <Corner X="190.3000" Y="130.3000"/>
    <Corner X="189.7000" Y="130.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="189.7000" Y="149.7000"/>
    <Corner X="190.3000" Y="149.7000"/>
    <Corner X="190.3000" Y="150.3000"/>
    <Corner X="189.7000" Y="150.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="189.7000" Y="159.7000"/>
    <Corner X="190.3000" Y="159.7000"/>
    <Corner X="190.3000" Y="160.3000"/>
    <Corner X="189.7000" Y="160.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="189.7000" Y="179.7000"/>
    <Corner X="190.3000" Y="179.7000"/>
    <Corner X="190.3000" Y="180.3000"/>
    <Corner X="189.7000" Y="180.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="189.7000" Y="189.7000"/>
    <Corner X="190.3000" Y="189.7000"/>
    <Corner X="190.3000" Y="190.3000"/>
    <Corner X="189.7000" Y="190.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="2.0000" Y="54.9000"/>
    <Corner X="11.0000" Y="54.9000"/>
    <Corner X="11.0000" Y="55.1000"/>
    <Corner X="2.0000" Y="55.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="14.0000" Y="54.9000"/>
    <Corner X="23.0000" Y="54.9000"/>
    <Corner X="23.0000" Y="55.1000"/>
    <Corner X="14.0000" Y="55.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="26.0000" Y="54.9000"/>
    <Corner X="35.0000" Y="54.9000"/>
    <Corner X="35.0000" Y="55.1000"/>
    <Corner X="26.0000" Y="55.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="38.0000" Y="54.9000"/>
    <Corner X="47.0000" Y="54.9000"/>
    <Corner X="47.0000" Y="55.1000"/>
    <Corner X="38.0000" Y="55.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="50.0000" Y="54.9000"/>
    <Corner X="59.0000" Y="54.9000"/>
    <Corner X="59.0000" Y="55.1000"/>
    <Corner X="50.0000" Y="55.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="62.0000" Y="54.9000"/>
    <Corner X="71.0000" Y="54.9000"/>
    <Corner X="71.0000" Y="55.1000"/>
    <Corner X="62.0000" Y="55.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="74.0000" Y="54.9000"/>
    <Corner X="83.0000" Y="54.9000"/>
    <Corner X="83.0000" Y="55.1000"/>
    <Corner X="74.0000" Y="55.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="86.0000" Y="54.9000"/>
    <Corner X="95.0000" Y="54.9000"/>
    <Corner X="95.0000" Y="55.1000"/>
    <Corner X="86.0000" Y="55.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="98.0000" Y="54.9000"/>
    <Corner X="107.0000" Y="54.9000"/>
    <Corner X="107.0000" Y="55.1000"/>
    <Corner X="98.0000" Y="55.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="110.0000" Y="54.9000"/>
    <Corner X="119.0000" Y="54.9000"/>
    <Corner X="119.0000" Y="55.1000"/>
    <Corner X="110.0000" Y="55.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="122.0000" Y="54.9000"/>
    <Corner X="131.0000" Y="54.9000"/>
    <Corner X="131.0000" Y="55.1000"/>
    <Corner X="122.0000" Y="55.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="134.0000" Y="54.9000"/>
    <Corner X="143.0000" Y="54.9000"/>
    <Corner X="143.0000" Y="55.1000"/>
    <Corner X="134.0000" Y="55.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="146.0000" Y="54.9000"/>
    <Corner X="155.0000" Y="54.9000"/>
    <Corner X="155.0000" Y="55.1000"/>
    <Corner X="146.0000" Y="55.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="158.0000" Y="54.9000"/>
    <Corner X="167.0000" Y="54.9000"/>
    <Corner X="167.0000" Y="55.1000"/>
    <Corner X="158.0000" Y="55.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="170.0000" Y="54.9000"/>
    <Corner X="179.0000" Y="54.9000"/>
    <Corner X="179.0000" Y="55.1000"/>
    <Corner X="170.0000" Y="55.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="182.0000" Y="54.9000"/>
    <Corner X="191.0000" Y="54.9000"/>
    <Corner X="191.0000" Y="55.1000"/>
    <Corner X="182.0000" Y="55.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="194.0000" Y="54.9000"/>
    <Corner X="198.0000" Y="54.9000"/>
    <Corner X="198.0000" Y="55.1000"/>
    <Corner X="194.0000" Y="55.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="54.9000" Y="2.0000"/>
    <Corner X="55.1000" Y="2.0000"/>
    <Corner X="55.1000" Y="11.0000"/>
    <Corner X="54.9000" Y="11.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="54.9000" Y="14.0000"/>
    <Corner X="55.1000" Y="14.0000"/>
    <Corner X="55.1000" Y="23.0000"/>
    <Corner X="54.9000" Y="23.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="54.9000" Y="26.0000"/>
    <Corner X="55.1000" Y="26.0000"/>
    <Corner X="55.1000" Y="35.0000"/>
    <Corner X="54.9000" Y="35.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="54.9000" Y="38.0000"/>
    <Corner X="55.1000" Y="38.0000"/>
    <Corner X="55.1000" Y="47.0000"/>
    <Corner X="54.9000" Y="47.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="54.9000" Y="62.0000"/>
    <Corner X="55.1000" Y="62.0000"/>
    <Corner X="55.1000" Y="71.0000"/>
    <Corner X="54.9000" Y="71.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="54.9000" Y="74.0000"/>
    <Corner X="55.1000" Y="74.0000"/>
    <Corner X="55.1000" Y="83.0000"/>
    <Corner X="54.9000" Y="83.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="54.9000" Y="86.0000"/>
    <Corner X="55.1000" Y="86.0000"/>
    <Corner X="55.1000" Y="95.0000"/>
    <Corner X="54.9000" Y="95.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="54.9000" Y="110.0000"/>
    <Corner X="55.1000" Y="110.0000"/>
    <Corner X="55.1000" Y="119.0000"/>
    <Corner X="54.9000" Y="119.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="54.9000" Y="122.0000"/>
    <Corner X="55.1000" Y="122.0000"/>
    <Corner X="55.1000" Y="131.0000"/>
    <Corner X="54.9000" Y="131.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="54.9000" Y="134.0000"/>
    <Corner X="55.1000" Y="134.0000"/>
    <Corner X="55.1000" Y="143.0000"/>
    <Corner X="54.9000" Y="143.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="54.9000" Y="158.0000"/>
    <Corner X="55.1000" Y="158.0000"/>
    <Corner X="55.1000" Y="167.0000"/>
    <Corner X="54.9000" Y="167.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="54.9000" Y="170.0000"/>
    <Corner X="55.1000" Y="170.0000"/>
    <Corner X="55.1000" Y="179.0000"/>
    <Corner X="54.9000" Y="179.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="54.9000" Y="182.0000"/>
    <Corner X="55.1000" Y="182.0000"/>
    <Corner X="55.1000" Y="191.0000"/>
    <Corner X="54.9000" Y="191.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="54.9000" Y="194.0000"/>
    <Corner X="55.1000" Y="194.0000"/>
    <Corner X="55.1000" Y="198.0000"/>
    <Corner X="54.9000" Y="198.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="2.0000" Y="104.9000"/>
    <Corner X="11.0000" Y="104.9000"/>
    <Corner X="11.0000" Y="105.1000"/>
    <Corner X="2.0000" Y="105.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="14.0000" Y="104.9000"/>
    <Corner X="23.0000" Y="104.9000"/>
    <Corner X="23.0000" Y="105.1000"/>
    <Corner X="14.0000" Y="105.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="26.0000" Y="104.9000"/>
    <Corner X="35.0000" Y="104.9000"/>
    <Corner X="35.0000" Y="105.1000"/>
    <Corner X="26.0000" Y="105.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="38.0000" Y="104.9000"/>
    <Corner X="47.0000" Y="104.9000"/>
    <Corner X="47.0000" Y="105.1000"/>
    <Corner X="38.0000" Y="105.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="50.0000" Y="104.9000"/>
    <Corner X="59.0000" Y="104.9000"/>
    <Corner X="59.0000" Y="105.1000"/>
    <Corner X="50.0000" Y="105.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="62.0000" Y="104.9000"/>
    <Corner X="71.0000" Y="104.9000"/>
    <Corner X="71.0000" Y="105.1000"/>
    <Corner X="62.0000" Y="105.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="74.0000" Y="104.9000"/>
    <Corner X="83.0000" Y="104.9000"/>
    <Corner X="83.0000" Y="105.1000"/>
    <Corner X="74.0000" Y="105.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="86.0000" Y="104.9000"/>
    <Corner X="95.0000" Y="104.9000"/>
    <Corner X="95.0000" Y="105.1000"/>
    <Corner X="86.0000" Y="105.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="98.0000" Y="104.9000"/>
    <Corner X="107.0000" Y="104.9000"/>
    <Corner X="107.0000" Y="105.1000"/>
    <Corner X="98.0000" Y="105.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="110.0000" Y="104.9000"/>
    <Corner X="119.0000" Y="104.9000"/>
    <Corner X="119.0000" Y="105.1000"/>
    <Corner X="110.0000" Y="105.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="122.0000" Y="104.9000"/>
    <Corner X="131.0000" Y="104.9000"/>
    <Corner X="131.0000" Y="105.1000"/>
    <Corner X="122.0000" Y="105.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="134.0000" Y="104.9000"/>
    <Corner X="143.0000" Y="104.9000"/>
    <Corner X="143.0000" Y="105.1000"/>
    <Corner X="134.0000" Y="105.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="146.0000" Y="104.9000"/>
    <Corner X="155.0000" Y="104.9000"/>
    <Corner X="155.0000" Y="105.1000"/>
    <Corner X="146.0000" Y="105.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="158.0000" Y="104.9000"/>
    <Corner X="167.0000" Y="104.9000"/>
    <Corner X="167.0000" Y="105.1000"/>
    <Corner X="158.0000" Y="105.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="170.0000" Y="104.9000"/>
    <Corner X="179.0000" Y="104.9000"/>
    <Corner X="179.0000" Y="105.1000"/>
    <Corner X="170.0000" Y="105.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="182.0000" Y="104.9000"/>
    <Corner X="191.0000" Y="104.9000"/>
    <Corner X="191.0000" Y="105.1000"/>
    <Corner X="182.0000" Y="105.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="194.0000" Y="104.9000"/>
    <Corner X="198.0000" Y="104.9000"/>
    <Corner X="198.0000" Y="105.1000"/>
    <Corner X="194.0000" Y="105.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="104.9000" Y="2.0000"/>
    <Corner X="105.1000" Y="2.0000"/>
    <Corner X="105.1000" Y="11.0000"/>
    <Corner X="104.9000" Y="11.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="104.9000" Y="14.0000"/>
    <Corner X="105.1000" Y="14.0000"/>
    <Corner X="105.1000" Y="23.0000"/>
    <Corner X="104.9000" Y="23.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="104.9000" Y="26.0000"/>
    <Corner X="105.1000" Y="26.0000"/>
    <Corner X="105.1000" Y="35.0000"/>
    <Corner X="104.9000" Y="35.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="104.9000" Y="38.0000"/>
    <Corner X="105.1000" Y="38.0000"/>
    <Corner X="105.1000" Y="47.0000"/>
    <Corner X="104.9000" Y="47.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="104.9000" Y="62.0000"/>
    <Corner X="105.1000" Y="62.0000"/>
    <Corner X="105.1000" Y="71.0000"/>
    <Corner X="104.9000" Y="71.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="104.9000" Y="74.0000"/>
    <Corner X="105.1000" Y="74.0000"/>
    <Corner X="105.1000" Y="83.0000"/>
    <Corner X="104.9000" Y="83.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="104.9000" Y="86.0000"/>
    <Corner X="105.1000" Y="86.0000"/>
    <Corner X="105.1000" Y="95.0000"/>
    <Corner X="104.9000" Y="95.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="104.9000" Y="110.0000"/>
    <Corner X="105.1000" Y="110.0000"/>
    <Corner X="105.1000" Y="119.0000"/>
    <Corner X="104.9000" Y="119.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="104.9000" Y="122.0000"/>
    <Corner X="105.1000" Y="122.0000"/>
    <Corner X="105.1000" Y="131.0000"/>
    <Corner X="104.9000" Y="131.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="104.9000" Y="134.0000"/>
    <Corner X="105.1000" Y="134.0000"/>
    <Corner X="105.1000" Y="143.0000"/>
    <Corner X="104.9000" Y="143.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="104.9000" Y="158.0000"/>
    <Corner X="105.1000" Y="158.0000"/>
    <Corner X="105.1000" Y="167.0000"/>
    <Corner X="104.9000" Y="167.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="104.9000" Y="170.0000"/>
    <Corner X="105.1000" Y="170.0000"/>
    <Corner X="105.1000" Y="179.0000"/>
    <Corner X="104.9000" Y="179.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="104.9000" Y="182.0000"/>
    <Corner X="105.1000" Y="182.0000"/>
    <Corner X="105.1000" Y="191.0000"/>
    <Corner X="104.9000" Y="191.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="104.9000" Y="194.0000"/>
    <Corner X="105.1000" Y="194.0000"/>
    <Corner X="105.1000" Y="198.0000"/>
    <Corner X="104.9000" Y="198.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="2.0000" Y="154.9000"/>
    <Corner X="11.0000" Y="154.9000"/>
    <Corner X="11.0000" Y="155.1000"/>
    <Corner X="2.0000" Y="155.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="14.0000" Y="154.9000"/>
    <Corner X="23.0000" Y="154.9000"/>
    <Corner X="23.0000" Y="155.1000"/>
    <Corner X="14.0000" Y="155.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="26.0000" Y="154.9000"/>
    <Corner X="35.0000" Y="154.9000"/>
    <Corner X="35.0000" Y="155.1000"/>
    <Corner X="26.0000" Y="155.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="38.0000" Y="154.9000"/>
    <Corner X="47.0000" Y="154.9000"/>
    <Corner X="47.0000" Y="155.1000"/>
    <Corner X="38.0000" Y="155.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="50.0000" Y="154.9000"/>
    <Corner X="59.0000" Y="154.9000"/>
    <Corner X="59.0000" Y="155.1000"/>
    <Corner X="50.0000" Y="155.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="62.0000" Y="154.9000"/>
    <Corner X="71.0000" Y="154.9000"/>
    <Corner X="71.0000" Y="155.1000"/>
    <Corner X="62.0000" Y="155.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="74.0000" Y="154.9000"/>
    <Corner X="83.0000" Y="154.9000"/>
    <Corner X="83.0000" Y="155.1000"/>
    <Corner X="74.0000" Y="155.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="86.0000" Y="154.9000"/>
    <Corner X="95.0000" Y="154.9000"/>
    <Corner X="95.0000" Y="155.1000"/>
    <Corner X="86.0000" Y="155.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="98.0000" Y="154.9000"/>
    <Corner X="107.0000" Y="154.9000"/>
    <Corner X="107.0000" Y="155.1000"/>
    <Corner X="98.0000" Y="155.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="110.0000" Y="154.9000"/>
    <Corner X="119.0000" Y="154.9000"/>
    <Corner X="119.0000" Y="155.1000"/>
    <Corner X="110.0000" Y="155.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="122.0000" Y="154.9000"/>
    <Corner X="131.0000" Y="154.9000"/>
    <Corner X="131.0000" Y="155.1000"/>
    <Corner X="122.0000" Y="155.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="134.0000" Y="154.9000"/>
    <Corner X="143.0000" Y="154.9000"/>
    <Corner X="143.0000" Y="155.1000"/>
    <Corner X="134.0000" Y="155.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="146.0000" Y="154.9000"/>
    <Corner X="155.0000" Y="154.9000"/>
    <Corner X="155.0000" Y="155.1000"/>
    <Corner X="146.0000" Y="155.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="158.0000" Y="154.9000"/>
    <Corner X="167.0000" Y="154.9000"/>
    <Corner X="167.0000" Y="155.1000"/>
    <Corner X="158.0000" Y="155.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="170.0000" Y="154.9000"/>
    <Corner X="179.0000" Y="154.9000"/>
    <Corner X="179.0000" Y="155.1000"/>
    <Corner X="170.0000" Y="155.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="182.0000" Y="154.9000"/>
    <Corner X="191.0000" Y="154.9000"/>
    <Corner X="191.0000" Y="155.1000"/>
    <Corner X="182.0000" Y="155.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="194.0000" Y="154.9000"/>
    <Corner X="198.0000" Y="154.9000"/>
    <Corner X="198.0000" Y="155.1000"/>
    <Corner X="194.0000" Y="155.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="154.9000" Y="2.0000"/>
    <Corner X="155.1000" Y="2.0000"/>
    <Corner X="155.1000" Y="11.0000"/>
    <Corner X="154.9000" Y="11.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="154.9000" Y="14.0000"/>
    <Corner X="155.1000" Y="14.0000"/>
    <Corner X="155.1000" Y="23.0000"/>
    <Corner X="154.9000" Y="23.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="154.9000" Y="26.0000"/>
    <Corner X="155.1000" Y="26.0000"/>
    <Corner X="155.1000" Y="35.0000"/>
    <Corner X="154.9000" Y="35.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="154.9000" Y="38.0000"/>
    <Corner X="155.1000" Y="38.0000"/>
    <Corner X="155.1000" Y="47.0000"/>
    <Corner X="154.9000" Y="47.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="154.9000" Y="62.0000"/>
    <Corner X="155.1000" Y="62.0000"/>
    <Corner X="155.1000" Y="71.0000"/>
    <Corner X="154.9000" Y="71.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="154.9000" Y="74.0000"/>
    <Corner X="155.1000" Y="74.0000"/>
    <Corner X="155.1000" Y="83.0000"/>
    <Corner X="154.9000" Y="83.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="154.9000" Y="86.0000"/>
    <Corner X="155.1000" Y="86.0000"/>
    <Corner X="155.1000" Y="95.0000"/>
    <Corner X="154.9000" Y="95.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="154.9000" Y="110.0000"/>
    <Corner X="155.1000" Y="110.0000"/>
    <Corner X="155.1000" Y="119.0000"/>
    <Corner X="154.9000" Y="119.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="154.9000" Y="122.0000"/>
    <Corner X="155.1000" Y="122.0000"/>
    <Corner X="155.1000" Y="131.0000"/>
    <Corner X="154.9000" Y="131.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="154.9000" Y="134.0000"/>
    <Corner X="155.1000" Y="134.0000"/>
    <Corner X="155.1000" Y="143.0000"/>
    <Corner X="154.9000" Y="143.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="154.9000" Y="158.0000"/>
    <Corner X="155.1000" Y="158.0000"/>
    <Corner X="155.1000" Y="167.0000"/>
    <Corner X="154.9000" Y="167.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="154.9000" Y="170.0000"/>
    <Corner X="155.1000" Y="170.0000"/>
    <Corner X="155.1000" Y="179.0000"/>
    <Corner X="154.9000" Y="179.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="154.9000" Y="182.0000"/>
    <Corner X="155.1000" Y="182.0000"/>
    <Corner X="155.1000" Y="191.0000"/>
    <Corner X="154.9000" Y="191.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="154.9000" Y="194.0000"/>
    <Corner X="155.1000" Y="194.0000"/>
    <Corner X="155.1000" Y="198.0000"/>
    <Corner X="154.9000" Y="198.0000"/>
  </Wall>
  <Wall Height="1">
    <Corner X="20.8130" Y="59.0894"/>
    <Corner X="22.9498" Y="59.0894"/>
    <Corner X="22.9498" Y="59.2894"/>
    <Corner X="21.0130" Y="59.2894"/>
    <Corner X="21.0130" Y="61.1090"/>
    <Corner X="20.8130" Y="61.1090"/>
  </Wall>
  <Wall Height="1">
    <Corner X="112.9991" Y="22.3216"/>
    <Corner X="116.3625" Y="22.3216"/>
    <Corner X="116.3625" Y="22.5216"/>
    <Corner X="113.1991" Y="22.5216"/>
    <Corner X="113.1991" Y="25.6782"/>
    <Corner X="112.9991" Y="25.6782"/>
  </Wall>
  <Wall Height="1">
    <Corner X="30.5359" Y="88.8550"/>
    <Corner X="33.9776" Y="88.8550"/>
    <Corner X="33.9776" Y="89.0550"/>
    <Corner X="30.7359" Y="89.0550"/>
    <Corner X="30.7359" Y="90.9826"/>
    <Corner X="30.5359" Y="90.9826"/>
  </Wall>
  <Wall Height="1">
    <Corner X="48.2369" Y="142.8221"/>
    <Corner X="50.4290" Y="142.8221"/>
    <Corner X="50.4290" Y="143.0221"/>
    <Corner X="48.4369" Y="143.0221"/>
    <Corner X="48.4369" Y="145.0952"/>
    <Corner X="48.2369" Y="145.0952"/>
  </Wall>
  <Wall Height="1">
    <Corner X="98.8342" Y="139.1353"/>
    <Corner X="100.9125" Y="139.1353"/>
    <Corner X="100.9125" Y="139.3353"/>
    <Corner X="99.0342" Y="139.3353"/>
    <Corner X="99.0342" Y="142.6033"/>
    <Corner X="98.8342" Y="142.6033"/>
  </Wall>
  <Wall Height="1">
    <Corner X="137.9854" Y="171.2625"/>
    <Corner X="141.6095" Y="171.2625"/>
    <Corner X="141.6095" Y="171.4625"/>
    <Corner X="138.1854" Y="171.4625"/>
    <Corner X="138.1854" Y="174.0934"/>
    <Corner X="137.9854" Y="174.0934"/>
  </Wall>
  <Wall Height="1">
    <Corner X="80.2808" Y="17.1174"/>
    <Corner X="82.7628" Y="17.1174"/>
    <Corner X="82.7628" Y="17.3174"/>
    <Corner X="80.4808" Y="17.3174"/>
    <Corner X="80.4808" Y="19.3531"/>
    <Corner X="80.2808" Y="19.3531"/>
  </Wall>
  <Wall Height="1">
    <Corner X="43.4318" Y="151.0344"/>
    <Corner X="45.5684" Y="151.0344"/>
    <Corner X="45.5684" Y="151.2344"/>
    <Corner X="43.6318" Y="151.2344"/>
    <Corner X="43.6318" Y="154.5284"/>
    <Corner X="43.4318" Y="154.5284"/>
  </Wall>
  <Wall Height="1">
    <Corner X="147.8553" Y="78.4226"/>
    <Corner X="150.3384" Y="78.4226"/>
    <Corner X="150.3384" Y="78.6226"/>
    <Corner X="148.0553" Y="78.6226"/>
    <Corner X="148.0553" Y="80.5949"/>
    <Corner X="147.8553" Y="80.5949"/>
  </Wall>
  <Wall Height="1">
    <Corner X="85.7545" Y="39.4257"/>
    <Corner X="87.9756" Y="39.4257"/>
    <Corner X="87.9756" Y="39.6257"/>
    <Corner X="85.9545" Y="39.6257"/>
    <Corner X="85.9545" Y="42.3293"/>
    <Corner X="85.7545" Y="42.3293"/>
  </Wall>
  <Wall Height="1">
    <Corner X="169.0779" Y="78.7753"/>
    <Corner X="171.2965" Y="78.7753"/>
    <Corner X="171.2965" Y="78.9753"/>
    <Corner X="169.2779" Y="78.9753"/>
    <Corner X="169.2779" Y="81.2083"/>
    <Corner X="169.0779" Y="81.2083"/>
  </Wall>
  <Wall Height="1">
    <Corner X="138.1169" Y="99.3784"/>
    <Corner X="141.0501" Y="99.3784"/>
    <Corner X="141.0501" Y="99.5784"/>
    <Corner X="138.3169" Y="99.5784"/>
    <Corner X="138.3169" Y="102.1032"/>
    <Corner X="138.1169" Y="102.1032"/>
  </Wall>
  <Wall Height="1">
    <Corner X="34.8067" Y="56.4522"/>
    <Corner X="37.4859" Y="56.4522"/>
    <Corner X="37.4859" Y="56.6522"/>
    <Corner X="35.0067" Y="56.6522"/>
    <Corner X="35.0067" Y="59.0660"/>
    <Corner X="34.8067" Y="59.0660"/>
  </Wall>
  <Wall Height="1">
    <Corner X="108.7612" Y="46.0977"/>
    <Corner X="112.0432" Y="46.0977"/>
    <Corner X="112.0432" Y="46.2977"/>
    <Corner X="108.9612" Y="46.2977"/>
    <Corner X="108.9612" Y="49.7996"/>
    <Corner X="108.7612" Y="49.7996"/>
  </Wall>
  <Wall Height="1">
    <Corner X="187.4743" Y="88.7808"/>
    <Corner X="189.6553" Y="88.7808"/>
    <Corner X="189.6553" Y="88.9808"/>
    <Corner X="187.6743" Y="88.9808"/>
    <Corner X="187.6743" Y="91.9399"/>
    <Corner X="187.4743" Y="91.9399"/>
  </Wall>
  <Wall Height="1">
    <Corner X="184.7696" Y="27.1433"/>
    <Corner X="187.9213" Y="27.1433"/>
    <Corner X="187.9213" Y="27.3433"/>
    <Corner X="184.9696" Y="27.3433"/>
    <Corner X="184.9696" Y="30.5389"/>
    <Corner X="184.7696" Y="30.5389"/>
  </Wall>
  <Wall Height="1">
    <Corner X="166.7251" Y="29.5553"/>
    <Corner X="169.7298" Y="29.5553"/>
    <Corner X="169.7298" Y="29.7553"/>
    <Corner X="166.9251" Y="29.7553"/>
    <Corner X="166.9251" Y="33.2521"/>
    <Corner X="166.7251" Y="33.2521"/>
  </Wall>
  <Wall Height="1">
    <Corner X="115.4142" Y="75.5742"/>
    <Corner X="118.5002" Y="75.5742"/>
    <Corner X="118.5002" Y="75.7742"/>
    <Corner X="115.6142" Y="75.7742"/>
    <Corner X="115.6142" Y="79.4561"/>
    <Corner X="115.4142" Y="79.4561"/>
  </Wall>
  <Wall Height="1">
    <Corner X="31.8201" Y="125.9048"/>
    <Corner X="34.4561" Y="125.9048"/>
    <Corner X="34.4561" Y="126.1048"/>
    <Corner X="32.0201" Y="126.1048"/>
    <Corner X="32.0201" Y="128.1636"/>
    <Corner X="31.8201" Y="128.1636"/>
  </Wall>
  <Wall Height="1">
    <Corner X="42.5307" Y="59.1889"/>
    <Corner X="44.8820" Y="59.1889"/>
    <Corner X="44.8820" Y="59.3889"/>
    <Corner X="42.7307" Y="59.3889"/>
    <Corner X="42.7307" Y="62.4771"/>
    <Corner X="42.5307" Y="62.4771"/>
  </Wall>
  <Wall Height="1">
    <Corner X="185.1373" Y="164.7119"/>
    <Corner X="187.3134" Y="164.7119"/>
    <Corner X="187.3134" Y="164.9119"/>
    <Corner X="185.3373" Y="164.9119"/>
    <Corner X="185.3373" Y="168.2423"/>
    <Corner X="185.1373" Y="168.2423"/>
  </Wall>
  <Wall Height="1">
    <Corner X="180.6185" Y="83.5185"/>
    <Corner X="183.1229" Y="83.5185"/>
    <Corner X="183.1229" Y="83.7185"/>
    <Corner X="180.8185" Y="83.7185"/>
    <Corner X="180.8185" Y="87.2814"/>
    <Corner X="180.6185" Y="87.2814"/>
  </Wall>
  <Wall Height="1">
    <Corner X="84.8229" Y="37.6096"/>
    <Corner X="88.7096" Y="37.6096"/>
    <Corner X="88.7096" Y="37.8096"/>
    <Corner X="85.0229" Y="37.8096"/>
    <Corner X="85.0229" Y="41.4391"/>
    <Corner X="84.8229" Y="41.4391"/>
  </Wall>
  <Wall Height="1">
    <Corner X="182.2509" Y="112.5642"/>
    <Corner X="185.6647" Y="112.5642"/>
    <Corner X="185.6647" Y="112.7642"/>
    <Corner X="182.4509" Y="112.7642"/>
    <Corner X="182.4509" Y="115.2991"/>
    <Corner X="182.2509" Y="115.2991"/>
  </Wall>
  <Wall Height="1">
    <Corner X="115.5160" Y="114.3748"/>
    <Corner X="118.7041" Y="114.3748"/>
    <Corner X="118.7041" Y="114.5748"/>
    <Corner X="115.7160" Y="114.5748"/>
    <Corner X="115.7160" Y="117.7093"/>
    <Corner X="115.5160" Y="117.7093"/>
  </Wall>
  <Wall Height="1">
    <Corner X="116.8369" Y="30.5856"/>
    <Corner X="120.6123" Y="30.5856"/>
    <Corner X="120.6123" Y="30.7856"/>
    <Corner X="117.0369" Y="30.7856"/>
    <Corner X="117.0369" Y="33.0694"/>
    <Corner X="116.8369" Y="33.0694"/>
  </Wall>
  <Wall Height="1">
    <Corner X="47.9990" Y="73.4118"/>
    <Corner X="50.0719" Y="73.4118"/>
    <Corner X="50.0719" Y="73.6118"/>
    <Corner X="48.1990" Y="73.6118"/>
    <Corner X="48.1990" Y="75.5554"/>
    <Corner X="47.9990" Y="75.5554"/>
  </Wall>
  <Wall Height="1">
    <Corner X="122.7562" Y="78.4700"/>
    <Corner X="126.2702" Y="78.4700"/>
    <Corner X="126.2702" Y="78.6700"/>
    <Corner X="122.9562" Y="78.6700"/>
    <Corner X="122.9562" Y="82.1921"/>
    <Corner X="122.7562" Y="82.1921"/>
  </Wall>
  <Wall Height="1">
    <Corner X="107.0302" Y="109.1363"/>
    <Corner X="109.6044" Y="109.1363"/>
    <Corner X="109.6044" Y="109.3363"/>
    <Corner X="107.2302" Y="109.3363"/>
    <Corner X="107.2302" Y="112.5993"/>
    <Corner X="107.0302" Y="112.5993"/>
  </Wall>
  <Wall Height="1">
    <Corner X="24.9011" Y="154.3188"/>
    <Corner X="27.8108" Y="154.3188"/>
    <Corner X="27.8108" Y="154.5188"/>
    <Corner X="25.1011" Y="154.5188"/>
    <Corner X="25.1011" Y="156.9355"/>
    <Corner X="24.9011" Y="156.9355"/>
  </Wall>
  <Wall Height="1">
    <Corner X="171.5468" Y="14.5541"/>
    <Corner X="175.2516" Y="14.5541"/>
    <Corner X="175.2516" Y="14.7541"/>
    <Corner X="171.7468" Y="14.7541"/>
    <Corner X="171.7468" Y="18.0586"/>
    <Corner X="171.5468" Y="18.0586"/>
  </Wall>
  <Wall Height="1">
    <Corner X="110.2530" Y="23.5098"/>
    <Corner X="113.9559" Y="23.5098"/>
    <Corner X="113.9559" Y="23.7098"/>
    <Corner X="110.4530" Y="23.7098"/>
    <Corner X="110.4530" Y="27.2640"/>
    <Corner X="110.2530" Y="27.2640"/>
  </Wall>
  <Wall Height="1">
    <Corner X="153.5784" Y="29.1115"/>
    <Corner X="156.9296" Y="29.1115"/>
    <Corner X="156.9296" Y="29.3115"/>
    <Corner X="153.7784" Y="29.3115"/>
    <Corner X="153.7784" Y="32.5764"/>
    <Corner X="153.5784" Y="32.5764"/>
  </Wall>
  <Wall Height="1">
    <Corner X="158.8023" Y="46.5241"/>
    <Corner X="162.0926" Y="46.5241"/>
    <Corner X="162.0926" Y="46.7241"/>
    <Corner X="159.0023" Y="46.7241"/>
    <Corner X="159.0023" Y="49.7884"/>
    <Corner X="158.8023" Y="49.7884"/>
  </Wall>
  <Wall Height="1">
    <Corner X="127.1939" Y="127.0938"/>
    <Corner X="130.4049" Y="127.0938"/>
    <Corner X="130.4049" Y="127.2938"/>
    <Corner X="127.3939" Y="127.2938"/>
    <Corner X="127.3939" Y="130.6299"/>
    <Corner X="127.1939" Y="130.6299"/>
  </Wall>
  <Wall Height="1">
    <Corner X="54.4071" Y="175.4211"/>
    <Corner X="57.8416" Y="175.4211"/>
    <Corner X="57.8416" Y="175.6211"/>
    <Corner X="54.6071" Y="175.6211"/>
    <Corner X="54.6071" Y="178.2129"/>
    <Corner X="54.4071" Y="178.2129"/>
  </Wall>
  <Wall Height="1">
    <Corner X="162.1928" Y="45.9957"/>
    <Corner X="166.1845" Y="45.9957"/>
    <Corner X="166.1845" Y="46.1957"/>
    <Corner X="162.3928" Y="46.1957"/>
    <Corner X="162.3928" Y="48.9972"/>
    <Corner X="162.1928" Y="48.9972"/>
  </Wall>
  <Wall Height="1">
    <Corner X="113.1019" Y="173.2304"/>
    <Corner X="115.5741" Y="173.2304"/>
    <Corner X="115.5741" Y="173.4304"/>
    <Corner X="113.3019" Y="173.4304"/>
    <Corner X="113.3019" Y="176.1131"/>
    <Corner X="113.1019" Y="176.1131"/>
  </Wall>
  <Wall Height="1">
    <Corner X="85.1378" Y="104.7600"/>
    <Corner X="88.3172" Y="104.7600"/>
    <Corner X="88.3172" Y="104.9600"/>
    <Corner X="85.3378" Y="104.9600"/>
    <Corner X="85.3378" Y="106.9473"/>
    <Corner X="85.1378" Y="106.9473"/>
  </Wall>
  <Wall Height="1">
    <Corner X="144.5977" Y="11.9276"/>
    <Corner X="147.1123" Y="11.9276"/>
    <Corner X="147.1123" Y="12.1276"/>
    <Corner X="144.7977" Y="12.1276"/>
    <Corner X="144.7977" Y="15.5627"/>
    <Corner X="144.5977" Y="15.5627"/>
  </Wall>
  <Wall Height="1">
    <Corner X="124.3858" Y="178.8680"/>
    <Corner X="128.2113" Y="178.8680"/>
    <Corner X="128.2113" Y="179.0680"/>
    <Corner X="124.5858" Y="179.0680"/>
    <Corner X="124.5858" Y="182.1694"/>
    <Corner X="124.3858" Y="182.1694"/>
  </Wall>
  <Wall Height="1">
    <Corner X="55.8609" Y="136.8996"/>
    <Corner X="58.0025" Y="136.8996"/>
    <Corner X="58.0025" Y="137.0996"/>
    <Corner X="56.0609" Y="137.0996"/>
    <Corner X="56.0609" Y="140.4643"/>
    <Corner X="55.8609" Y="140.4643"/>
  </Wall>
  <Wall Height="1">
    <Corner X="106.6321" Y="158.5257"/>
    <Corner X="108.7473" Y="158.5257"/>
    <Corner X="108.7473" Y="158.7257"/>
    <Corner X="106.8321" Y="158.7257"/>
    <Corner X="106.8321" Y="161.4706"/>
    <Corner X="106.6321" Y="161.4706"/>
  </Wall>
  <Wall Height="1">
    <Corner X="165.9503" Y="42.3270"/>
    <Corner X="169.8027" Y="42.3270"/>
    <Corner X="169.8027" Y="42.5270"/>
    <Corner X="166.1503" Y="42.5270"/>
    <Corner X="166.1503" Y="44.8942"/>
    <Corner X="165.9503" Y="44.8942"/>
  </Wall>
  <Wall Height="1">
    <Corner X="39.7933" Y="106.8768"/>
    <Corner X="43.4455" Y="106.8768"/>
    <Corner X="43.4455" Y="107.0768"/>
    <Corner X="39.9933" Y="107.0768"/>
    <Corner X="39.9933" Y="109.3514"/>
    <Corner X="39.7933" Y="109.3514"/>
  </Wall>
  <Wall Height="1">
    <Corner X="67.7948" Y="169.5730"/>
    <Corner X="69.8607" Y="169.5730"/>
    <Corner X="69.8607" Y="169.7730"/>
    <Corner X="67.9948" Y="169.7730"/>
    <Corner X="67.9948" Y="172.1658"/>
    <Corner X="67.7948" Y="172.1658"/>
  </Wall>
  <Wall Height="1">
    <Corner X="25.9370" Y="183.7978"/>
    <Corner X="29.6167" Y="183.7978"/>
    <Corner X="29.6167" Y="183.9978"/>
    <Corner X="26.1370" Y="183.9978"/>
    <Corner X="26.1370" Y="187.0501"/>
    <Corner X="25.9370" Y="187.0501"/>
  </Wall>
  <Wall Height="1">
    <Corner X="89.7536" Y="90.4355"/>
    <Corner X="91.7757" Y="90.4355"/>
    <Corner X="91.7757" Y="90.6355"/>
    <Corner X="89.9536" Y="90.6355"/>
    <Corner X="89.9536" Y="92.7356"/>
    <Corner X="89.7536" Y="92.7356"/>
  </Wall>
  <Wall Height="1">
    <Corner X="78.8692" Y="161.4177"/>
    <Corner X="82.4093" Y="161.4177"/>
    <Corner X="82.4093" Y="161.6177"/>
    <Corner X="79.0692" Y="161.6177"/>
    <Corner X="79.0692" Y="164.3424"/>
    <Corner X="78.8692" Y="164.3424"/>
  </Wall>
  <Wall Height="1">
    <Corner X="180.7637" Y="14.8942"/>
    <Corner X="183.3103" Y="14.8942"/>
    <Corner X="183.3103" Y="15.0942"/>
    <Corner X="180.9637" Y="15.0942"/>
    <Corner X="180.9637" Y="17.7648"/>
    <Corner X="180.7637" Y="17.7648"/>
  </Wall>
  <Wall Height="1">
    <Corner X="177.6363" Y="105.9298"/>
    <Corner X="179.6667" Y="105.9298"/>
    <Corner X="179.6667" Y="106.1298"/>
    <Corner X="177.8363" Y="106.1298"/>
    <Corner X="177.8363" Y="109.7648"/>
    <Corner X="177.6363" Y="109.7648"/>
  </Wall>
  <Wall Height="1">
    <Corner X="17.3016" Y="163.1890"/>
    <Corner X="20.7656" Y="163.1890"/>
    <Corner X="20.7656" Y="163.3890"/>
    <Corner X="17.5016" Y="163.3890"/>
    <Corner X="17.5016" Y="165.7455"/>
    <Corner X="17.3016" Y="165.7455"/>
  </Wall>
  <Wall Height="1">
    <Corner X="188.7747" Y="177.5548"/>
    <Corner X="192.7462" Y="177.5548"/>
    <Corner X="192.7462" Y="177.7548"/>
    <Corner X="188.9747" Y="177.7548"/>
    <Corner X="188.9747" Y="181.3908"/>
    <Corner X="188.7747" Y="181.3908"/>
  </Wall>
  <Wall Height="1">
    <Corner X="143.9440" Y="57.2005"/>
    <Corner X="147.7141" Y="57.2005"/>
    <Corner X="147.7141" Y="57.4005"/>
    <Corner X="144.1440" Y="57.4005"/>
    <Corner X="144.1440" Y="60.3464"/>
    <Corner X="143.9440" Y="60.3464"/>
  </Wall>
  <Wall Height="1">
    <Corner X="166.3286" Y="148.8945"/>
    <Corner X="170.1503" Y="148.8945"/>
    <Corner X="170.1503" Y="149.0945"/>
    <Corner X="166.5286" Y="149.0945"/>
    <Corner X="166.5286" Y="151.7788"/>
    <Corner X="166.3286" Y="151.7788"/>
  </Wall>
  <Wall Height="1">
    <Corner X="10.0779" Y="50.2700"/>
    <Corner X="13.5502" Y="50.2700"/>
    <Corner X="13.5502" Y="50.4700"/>
    <Corner X="10.2779" Y="50.4700"/>
    <Corner X="10.2779" Y="53.7799"/>
    <Corner X="10.0779" Y="53.7799"/>
  </Wall>
  <Wall Height="1">
    <Corner X="183.1275" Y="58.2431"/>
    <Corner X="186.0772" Y="58.2431"/>
    <Corner X="186.0772" Y="58.4431"/>
    <Corner X="183.3275" Y="58.4431"/>
    <Corner X="183.3275" Y="61.0108"/>
    <Corner X="183.1275" Y="61.0108"/>
  </Wall>
  <Wall Height="1">
    <Corner X="186.2528" Y="59.0260"/>
    <Corner X="190.0815" Y="59.0260"/>
    <Corner X="190.0815" Y="59.2260"/>
    <Corner X="186.4528" Y="59.2260"/>
    <Corner X="186.4528" Y="62.2855"/>
    <Corner X="186.2528" Y="62.2855"/>
  </Wall>
  <Wall Height="1">
    <Corner X="133.5822" Y="20.7263"/>
    <Corner X="137.1326" Y="20.7263"/>
    <Corner X="137.1326" Y="20.9263"/>
    <Corner X="133.7822" Y="20.9263"/>
    <Corner X="133.7822" Y="23.3224"/>
    <Corner X="133.5822" Y="23.3224"/>
  </Wall>
  <Wall Height="1">
    <Corner X="47.9005" Y="31.7532"/>
    <Corner X="50.3054" Y="31.7532"/>
    <Corner X="50.3054" Y="31.9532"/>
    <Corner X="48.1005" Y="31.9532"/>
    <Corner X="48.1005" Y="35.1827"/>
    <Corner X="47.9005" Y="35.1827"/>
  </Wall>
</Lab>
