<?xml version="1.0" encoding="UTF-8"?>
<Lab Name="crowd_world_640" Width="640" Height="640">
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
    <Corner X="9.7000" Y="209.7000"/>
    <Corner X="10.3000" Y="209.7000"/>
    <Corner X="10.3000" Y="210.3000"/>
    <Corner X="9.7000" Y="210.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="9.7000" Y="219.7000"/>
    <Corner X="10.3000" Y="219.7000"/>
    <Corner X="10.3000" Y="220.3000"/>
    <Corner X="9.7000" Y="220.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="9.7000" Y="239.7000"/>
    <Corner X="10.3000" Y="239.7000"/>
    <Corner X="10.3000" Y="240.3000"/>
    <Corner X="9.7000" Y="240.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="9.7000" Y="249.7000"/>
    <Corner X="10.3000" Y="249.7000"/>
    <Corner X="10.3000" Y="250.3000"/>
    <Corner X="9.7000" Y="250.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="9.7000" Y="269.7000"/>
    <Corner X="10.3000" Y="269.7000"/>
    <Corner X="10.3000" Y="270.3000"/>
    <Corner X="9.7000" Y="270.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="9.7000" Y="279.7000"/>
    <Corner X="10.3000" Y="279.7000"/>
    <Corner X="10.3000" Y="280.3000"/>
    <Corner X="9.7000" Y="280.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="9.7000" Y="299.7000"/>
    <Corner X="10.3000" Y="299.7000"/>
    <Corner X="10.3000" Y="300.3000"/>
    <Corner X="9.7000" Y="300.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="9.7000" Y="309.7000"/>
    <Corner X="10.3000" Y="309.7000"/>
    <Corner X="10.3000" Y="310.3000"/>
    <Corner X="9.7000" Y="310.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="9.7000" Y="329.7000"/>
    <Corner X="10.3000" Y="329.7000"/>
    <Corner X="10.3000" Y="330.3000"/>
    <Corner X="9.7000" Y="330.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="9.7000" Y="339.7000"/>
    <Corner X="10.3000" Y="339.7000"/>
    <Corner X="10.3000" Y="340.3000"/>
    <Corner X="9.7000" Y="340.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="9.7000" Y="359.7000"/>
    <Corner X="10.3000" Y="359.7000"/>
    <Corner X="10.3000" Y="360.3000"/>
    <Corner X="9.7000" Y="360.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="9.7000" Y="369.7000"/>
    <Corner X="10.3000" Y="369.7000"/>
    <Corner X="10.3000" Y="370.3000"/>
    <Corner X="9.7000" Y="370.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="9.7000" Y="389.7000"/>
    <Corner X="10.3000" Y="389.7000"/>
    <Corner X="10.3000" Y="390.3000"/>
    <Corner X="9.7000" Y="390.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="9.7000" Y="399.7000"/>
    <Corner X="10.3000" Y="399.7000"/>
    <Corner X="10.3000" Y="400.3000"/>
    <Corner X="9.7000" Y="400.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="9.7000" Y="419.7000"/>
    <Corner X="10.3000" Y="419.7000"/>
    <Corner X="10.3000" Y="420.3000"/>
    <Corner X="9.7000" Y="420.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="9.7000" Y="429.7000"/>
    <Corner X="10.3000" Y="429.7000"/>
    <Corner X="10.3000" Y="430.3000"/>
    <Corner X="9.7000" Y="430.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="9.7000" Y="449.7000"/>
    <Corner X="10.3000" Y="449.7000"/>
    <Corner X="10.3000" Y="450.3000"/>
    <Corner X="9.7000" Y="450.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="9.7000" Y="459.7000"/>
    <Corner X="10.3000" Y="459.7000"/>
    <Corner X="10.3000" Y="460.3000"/>
    <Corner X="9.7000" Y="460.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="9.7000" Y="479.7000"/>
    <Corner X="10.3000" Y="479.7000"/>
    <Corner X="10.3000" Y="480.3000"/>
    <Corner X="9.7000" Y="480.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="9.7000" Y="489.7000"/>
    <Corner X="10.3000" Y="489.7000"/>
    <Corner X="10.3000" Y="490.3000"/>
    <Corner X="9.7000" Y="490.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="9.7000" Y="509.7000"/>
    <Corner X="10.3000" Y="509.7000"/>
    <Corner X="10.3000" Y="510.3000"/>
    <Corner X="9.7000" Y="510.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="9.7000" Y="519.7000"/>
    <Corner X="10.3000" Y="519.7000"/>
    <Corner X="10.3000" Y="520.3000"/>
    <Corner X="9.7000" Y="520.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="9.7000" Y="539.7000"/>
    <Corner X="10.3000" Y="539.7000"/>
    <Corner X="10.3000" Y="540.3000"/>
    <Corner X="9.7000" Y="540.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="9.7000" Y="549.7000"/>
    <Corner X="10.3000" Y="549.7000"/>
    <Corner X="10.3000" Y="550.3000"/>
    <Corner X="9.7000" Y="550.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="9.7000" Y="569.7000"/>
    <Corner X="10.3000" Y="569.7000"/>
    <Corner X="10.3000" Y="570.3000"/>
    <Corner X="9.7000" Y="570.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="9.7000" Y="579.7000"/>
    <Corner X="10.3000" Y="579.7000"/>
    <Corner X="10.3000" Y="580.3000"/>
    <Corner X="9.7000" Y="580.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="9.7000" Y="599.7000"/>
    <Corner X="10.3000" Y="599.7000"/>
    <Corner X="10.3000" Y="600.3000"/>
    <Corner X="9.7000" Y="600.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="9.7000" Y="609.7000"/>
    <Corner X="10.3000" Y="609.7000"/>
    <Corner X="10.3000" Y="610.3000"/>
    <Corner X="9.7000" Y="610.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="9.7000" Y="629.7000"/>
    <Corner X="10.3000" Y="629.7000"/>
    <Corner X="10.3000" Y="630.3000"/>
    <Corner X="9.7000" Y="630.3000"/>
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
    <Corner X="19.7000" Y="199.7000"/>
    <Corner X="20.3000" Y="199.7000"/>
    <Corner X="20.3000" Y="200.3000"/>
    <Corner X="19.7000" Y="200.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="19.7000" Y="209.7000"/>
    <Corner X="20.3000" Y="209.7000"/>
    <Corner X="20.3000" Y="210.3000"/>
    <Corner X="19.7000" Y="210.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="19.7000" Y="229.7000"/>
    <Corner X="20.3000" Y="229.7000"/>
    <Corner X="20.3000" Y="230.3000"/>
    <Corner X="19.7000" Y="230.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="19.7000" Y="239.7000"/>
    <Corner X="20.3000" Y="239.7000"/>
    <Corner X="20.3000" Y="240.3000"/>
    <Corner X="19.7000" Y="240.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="19.7000" Y="259.7000"/>
    <Corner X="20.3000" Y="259.7000"/>
    <Corner X="20.3000" Y="260.3000"/>
    <Corner X="19.7000" Y="260.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="19.7000" Y="269.7000"/>
    <Corner X="20.3000" Y="269.7000"/>
    <Corner X="20.3000" Y="270.3000"/>
    <Corner X="19.7000" Y="270.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="19.7000" Y="289.7000"/>
    <Corner X="20.3000" Y="289.7000"/>
    <Corner X="20.3000" Y="290.3000"/>
    <Corner X="19.7000" Y="290.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="19.7000" Y="299.7000"/>
    <Corner X="20.3000" Y="299.7000"/>
    <Corner X="20.3000" Y="300.3000"/>
    <Corner X="19.7000" Y="300.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="19.7000" Y="319.7000"/>
    <Corner X="20.3000" Y="319.7000"/>
    <Corner X="20.3000" Y="320.3000"/>
    <Corner X="19.7000" Y="320.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="19.7000" Y="329.7000"/>
    <Corner X="20.3000" Y="329.7000"/>
    <Corner X="20.3000" Y="330.3000"/>
    <Corner X="19.7000" Y="330.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="19.7000" Y="349.7000"/>
    <Corner X="20.3000" Y="349.7000"/>
    <Corner X="20.3000" Y="350.3000"/>
    <Corner X="19.7000" Y="350.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="19.7000" Y="359.7000"/>
    <Corner X="20.3000" Y="359.7000"/>
    <Corner X="20.3000" Y="360.3000"/>
    <Corner X="19.7000" Y="360.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="19.7000" Y="379.7000"/>
    <Corner X="20.3000" Y="379.7000"/>
    <Corner X="20.3000" Y="380.3000"/>
    <Corner X="19.7000" Y="380.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="19.7000" Y="389.7000"/>
    <Corner X="20.3000" Y="389.7000"/>
    <Corner X="20.3000" Y="390.3000"/>
    <Corner X="19.7000" Y="390.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="19.7000" Y="409.7000"/>
    <Corner X="20.3000" Y="409.7000"/>
    <Corner X="20.3000" Y="410.3000"/>
    <Corner X="19.7000" Y="410.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="19.7000" Y="419.7000"/>
    <Corner X="20.3000" Y="419.7000"/>
    <Corner X="20.3000" Y="420.3000"/>
    <Corner X="19.7000" Y="420.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="19.7000" Y="439.7000"/>
    <Corner X="20.3000" Y="439.7000"/>
    <Corner X="20.3000" Y="440.3000"/>
    <Corner X="19.7000" Y="440.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="19.7000" Y="449.7000"/>
    <Corner X="20.3000" Y="449.7000"/>
    <Corner X="20.3000" Y="450.3000"/>
    <Corner X="19.7000" Y="450.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="19.7000" Y="469.7000"/>
    <Corner X="20.3000" Y="469.7000"/>
    <Corner X="20.3000" Y="470.3000"/>
    <Corner X="19.7000" Y="470.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="19.7000" Y="479.7000"/>
    <Corner X="20.3000" Y="479.7000"/>
    <Corner X="20.3000" Y="480.3000"/>
    <Corner X="19.7000" Y="480.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="19.7000" Y="499.7000"/>
    <Corner X="20.3000" Y="499.7000"/>
    <Corner X="20.3000" Y="500.3000"/>
    <Corner X="19.7000" Y="500.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="19.7000" Y="509.7000"/>
    <Corner X="20.3000" Y="509.7000"/>
    <Corner X="20.3000" Y="510.3000"/>
    <Corner X="19.7000" Y="510.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="19.7000" Y="529.7000"/>
    <Corner X="20.3000" Y="529.7000"/>
    <Corner X="20.3000" Y="530.3000"/>
    <Corner X="19.7000" Y="530.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="19.7000" Y="539.7000"/>
    <Corner X="20.3000" Y="539.7000"/>
    <Corner X="20.3000" Y="540.3000"/>
    <Corner X="19.7000" Y="540.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="19.7000" Y="559.7000"/>
    <Corner X="20.3000" Y="559.7000"/>
    <Corner X="20.3000" Y="560.3000"/>
    <Corner X="19.7000" Y="560.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="19.7000" Y="569.7000"/>
    <Corner X="20.3000" Y="569.7000"/>
    <Corner X="20.3000" Y="570.3000"/>
    <Corner X="19.7000" Y="570.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="19.7000" Y="589.7000"/>
    <Corner X="20.3000" Y="589.7000"/>
    <Corner X="20.3000" Y="590.3000"/>
    <Corner X="19.7000" Y="590.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="19.7000" Y="599.7000"/>
    <Corner X="20.3000" Y="599.7000"/>
    <Corner X="20.3000" Y="600.3000"/>
    <Corner X="19.7000" Y="600.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="19.7000" Y="619.7000"/>
    <Corner X="20.3000" Y="619.7000"/>
    <Corner X="20.3000" Y="620.3000"/>
    <Corner X="19.7000" Y="620.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="19.7000" Y="629.7000"/>
    <Corner X="20.3000" Y="629.7000"/>
    <Corner X="20.3000" Y="630.3000"/>
    <Corner X="19.7000" Y="630.3000"/>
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
    <Corner X="29.7000" Y="199.7000"/>
    <Corner X="30.3000" Y="199.7000"/>
    <Corner X="30.3000" Y="200.3000"/>
    <Corner X="29.7000" Y="200.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="29.7000" Y="219.7000"/>
    <Corner X="30.3000" Y="219.7000"/>
    <Corner X="30.3000" Y="220.3000"/>
    <Corner X="29.7000" Y="220.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="29.7000" Y="229.7000"/>
    <Corner X="30.3000" Y="229.7000"/>
    <Corner X="30.3000" Y="230.3000"/>
    <Corner X="29.7000" Y="230.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="29.7000" Y="249.7000"/>
    <Corner X="30.3000" Y="249.7000"/>
    <Corner X="30.3000" Y="250.3000"/>
    <Corner X="29.7000" Y="250.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="29.7000" Y="259.7000"/>
    <Corner X="30.3000" Y="259.7000"/>
    <Corner X="30.3000" Y="260.3000"/>
    <Corner X="29.7000" Y="260.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="29.7000" Y="279.7000"/>
    <Corner X="30.3000" Y="279.7000"/>
    <Corner X="30.3000" Y="280.3000"/>
    <Corner X="29.7000" Y="280.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="29.7000" Y="289.7000"/>
    <Corner X="30.3000" Y="289.7000"/>
    <Corner X="30.3000" Y="290.3000"/>
    <Corner X="29.7000" Y="290.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="29.7000" Y="309.7000"/>
    <Corner X="30.3000" Y="309.7000"/>
    <Corner X="30.3000" Y="310.3000"/>
    <Corner X="29.7000" Y="310.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="29.7000" Y="319.7000"/>
    <Corner X="30.3000" Y="319.7000"/>
    <Corner X="30.3000" Y="320.3000"/>
    <Corner X="29.7000" Y="320.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="29.7000" Y="339.7000"/>
    <Corner X="30.3000" Y="339.7000"/>
    <Corner X="30.3000" Y="340.3000"/>
    <Corner X="29.7000" Y="340.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="29.7000" Y="349.7000"/>
    <Corner X="30.3000" Y="349.7000"/>
    <Corner X="30.3000" Y="350.3000"/>
    <Corner X="29.7000" Y="350.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="29.7000" Y="369.7000"/>
    <Corner X="30.3000" Y="369.7000"/>
    <Corner X="30.3000" Y="370.3000"/>
    <Corner X="29.7000" Y="370.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="29.7000" Y="379.7000"/>
    <Corner X="30.3000" Y="379.7000"/>
    <Corner X="30.3000" Y="380.3000"/>
    <Corner X="29.7000" Y="380.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="29.7000" Y="399.7000"/>
    <Corner X="30.3000" Y="399.7000"/>
    <Corner X="30.3000" Y="400.3000"/>
    <Corner X="29.7000" Y="400.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="29.7000" Y="409.7000"/>
    <Corner X="30.3000" Y="409.7000"/>
    <Corner X="30.3000" Y="410.3000"/>
    <Corner X="29.7000" Y="410.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="29.7000" Y="429.7000"/>
    <Corner X="30.3000" Y="429.7000"/>
    <Corner X="30.3000" Y="430.3000"/>
    <Corner X="29.7000" Y="430.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="29.7000" Y="439.7000"/>
    <Corner X="30.3000" Y="439.7000"/>
    <Corner X="30.3000" Y="440.3000"/>
    <Corner X="29.7000" Y="440.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="29.7000" Y="459.7000"/>
    <Corner X="30.3000" Y="459.7000"/>
    <Corner X="30.3000" Y="460.3000"/>
    <Corner X="29.7000" Y="460.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="29.7000" Y="469.7000"/>
    <Corner X="30.3000" Y="469.7000"/>
    <Corner X="30.3000" Y="470.3000"/>
    <Corner X="29.7000" Y="470.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="29.7000" Y="489.7000"/>
    <Corner X="30.3000" Y="489.7000"/>
    <Corner X="30.3000" Y="490.3000"/>
    <Corner X="29.7000" Y="490.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="29.7000" Y="499.7000"/>
    <Corner X="30.3000" Y="499.7000"/>
    <Corner X="30.3000" Y="500.3000"/>
    <Corner X="29.7000" Y="500.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="29.7000" Y="519.7000"/>
    <Corner X="30.3000" Y="519.7000"/>
    <Corner X="30.3000" Y="520.3000"/>
    <Corner X="29.7000" Y="520.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="29.7000" Y="529.7000"/>
    <Corner X="30.3000" Y="529.7000"/>
    <Corner X="30.3000" Y="530.3000"/>
    <Corner X="29.7000" Y="530.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="29.7000" Y="549.7000"/>
    <Corner X="30.3000" Y="549.7000"/>
    <Corner X="30.3000" Y="550.3000"/>
    <Corner X="29.7000" Y="550.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="29.7000" Y="559.7000"/>
    <Corner X="30.3000" Y="559.7000"/>
    <Corner X="30.3000" Y="560.3000"/>
    <Corner X="29.7000" Y="560.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="29.7000" Y="579.7000"/>
    <Corner X="30.3000" Y="579.7000"/>
    <Corner X="30.3000" Y="580.3000"/>
    <Corner X="29.7000" Y="580.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="29.7000" Y="589.7000"/>
    <Corner X="30.3000" Y="589.7000"/>
    <Corner X="30.3000" Y="590.3000"/>
    <Corner X="29.7000" Y="590.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="29.7000" Y="609.7000"/>
    <Corner X="30.3000" Y="609.7000"/>
    <Corner X="30.3000" Y="610.3000"/>
    <Corner X="29.7000" Y="610.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="29.7000" Y="619.7000"/>
    <Corner X="30.3000" Y="619.7000"/>
    <Corner X="30.3000" Y="620.3000"/>
    <Corner X="29.7000" Y="620.3000"/>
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
    <Corner X="39.7000" Y="209.7000"/>
    <Corner X="40.3000" Y="209.7000"/>
    <Corner X="40.3000" Y="210.3000"/>
    <Corner X="39.7000" Y="210.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="39.7000" Y="219.7000"/>
    <Corner X="40.3000" Y="219.7000"/>
    <Corner X="40.3000" Y="220.3000"/>
    <Corner X="39.7000" Y="220.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="39.7000" Y="239.7000"/>
    <Corner X="40.3000" Y="239.7000"/>
    <Corner X="40.3000" Y="240.3000"/>
    <Corner X="39.7000" Y="240.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="39.7000" Y="249.7000"/>
    <Corner X="40.3000" Y="249.7000"/>
    <Corner X="40.3000" Y="250.3000"/>
    <Corner X="39.7000" Y="250.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="39.7000" Y="269.7000"/>
    <Corner X="40.3000" Y="269.7000"/>
    <Corner X="40.3000" Y="270.3000"/>
    <Corner X="39.7000" Y="270.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="39.7000" Y="279.7000"/>
    <Corner X="40.3000" Y="279.7000"/>
    <Corner X="40.3000" Y="280.3000"/>
    <Corner X="39.7000" Y="280.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="39.7000" Y="299.7000"/>
    <Corner X="40.3000" Y="299.7000"/>
    <Corner X="40.3000" Y="300.3000"/>
    <Corner X="39.7000" Y="300.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="39.7000" Y="309.7000"/>
    <Corner X="40.3000" Y="309.7000"/>
    <Corner X="40.3000" Y="310.3000"/>
    <Corner X="39.7000" Y="310.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="39.7000" Y="329.7000"/>
    <Corner X="40.3000" Y="329.7000"/>
    <Corner X="40.3000" Y="330.3000"/>
    <Corner X="39.7000" Y="330.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="39.7000" Y="339.7000"/>
    <Corner X="40.3000" Y="339.7000"/>
    <Corner X="40.3000" Y="340.3000"/>
    <Corner X="39.7000" Y="340.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="39.7000" Y="359.7000"/>
    <Corner X="40.3000" Y="359.7000"/>
    <Corner X="40.3000" Y="360.3000"/>
    <Corner X="39.7000" Y="360.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="39.7000" Y="369.7000"/>
    <Corner X="40.3000" Y="369.7000"/>
    <Corner X="40.3000" Y="370.3000"/>
    <Corner X="39.7000" Y="370.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="39.7000" Y="389.7000"/>
    <Corner X="40.3000" Y="389.7000"/>
    <Corner X="40.3000" Y="390.3000"/>
    <Corner X="39.7000" Y="390.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="39.7000" Y="399.7000"/>
    <Corner X="40.3000" Y="399.7000"/>
    <Corner X="40.3000" Y="400.3000"/>
    <Corner X="39.7000" Y="400.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="39.7000" Y="419.7000"/>
    <Corner X="40.3000" Y="419.7000"/>
    <Corner X="40.3000" Y="420.3000"/>
    <Corner X="39.7000" Y="420.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="39.7000" Y="429.7000"/>
    <Corner X="40.3000" Y="429.7000"/>
    <Corner X="40.3000" Y="430.3000"/>
    <Corner X="39.7000" Y="430.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="39.7000" Y="449.7000"/>
    <Corner X="40.3000" Y="449.7000"/>
    <Corner X="40.3000" Y="450.3000"/>
    <Corner X="39.7000" Y="450.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="39.7000" Y="459.7000"/>
    <Corner X="40.3000" Y="459.7000"/>
    <Corner X="40.3000" Y="460.3000"/>
    <Corner X="39.7000" Y="460.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="39.7000" Y="479.7000"/>
    <Corner X="40.3000" Y="479.7000"/>
    <Corner X="40.3000" Y="480.3000"/>
    <Corner X="39.7000" Y="480.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="39.7000" Y="489.7000"/>
    <Corner X="40.3000" Y="489.7000"/>
    <Corner X="40.3000" Y="490.3000"/>
    <Corner X="39.7000" Y="490.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="39.7000" Y="509.7000"/>
    <Corner X="40.3000" Y="509.7000"/>
    <Corner X="40.3000" Y="510.3000"/>
    <Corner X="39.7000" Y="510.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="39.7000" Y="519.7000"/>
    <Corner X="40.3000" Y="519.7000"/>
    <Corner X="40.3000" Y="520.3000"/>
    <Corner X="39.7000" Y="520.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="39.7000" Y="539.7000"/>
    <Corner X="40.3000" Y="539.7000"/>
    <Corner X="40.3000" Y="540.3000"/>
    <Corner X="39.7000" Y="540.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="39.7000" Y="549.7000"/>
    <Corner X="40.3000" Y="549.7000"/>
    <Corner X="40.3000" Y="550.3000"/>
    <Corner X="39.7000" Y="550.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="39.7000" Y="569.7000"/>
    <Corner X="40.3000" Y="569.7000"/>
    <Corner X="40.3000" Y="570.3000"/>
    <Corner X="39.7000" Y="570.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="39.7000" Y="579.7000"/>
    <Corner X="40.3000" Y="579.7000"/>
    <Corner X="40.3000" Y="580.3000"/>
    <Corner X="39.7000" Y="580.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="39.7000" Y="599.7000"/>
    <Corner X="40.3000" Y="599.7000"/>
    <Corner X="40.3000" Y="600.3000"/>
    <Corner X="39.7000" Y="600.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="39.7000" Y="609.7000"/>
    <Corner X="40.3000" Y="609.7000"/>
    <Corner X="40.3000" Y="610.3000"/>
    <Corner X="39.7000" Y="610.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="39.7000" Y="629.7000"/>
    <Corner X="40.3000" Y="629.7000"/>
    <Corner X="40.3000" Y="630.3000"/>
    <Corner X="39.7000" Y="630.3000"/>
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
    <Corner X="49.7000" Y="199.7000"/>
    <Corner X="50.3000" Y="199.7000"/>
    <Corner X="50.3000" Y="200.3000"/>
    <Corner X="49.7000" Y="200.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="49.7000" Y="209.7000"/>
    <Corner X="50.3000" Y="209.7000"/>
    <Corner X="50.3000" Y="210.3000"/>
    <Corner X="49.7000" Y="210.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="49.7000" Y="229.7000"/>
    <Corner X="50.3000" Y="229.7000"/>
    <Corner X="50.3000" Y="230.3000"/>
    <Corner X="49.7000" Y="230.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="49.7000" Y="239.7000"/>
    <Corner X="50.3000" Y="239.7000"/>
    <Corner X="50.3000" Y="240.3000"/>
    <Corner X="49.7000" Y="240.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="49.7000" Y="259.7000"/>
    <Corner X="50.3000" Y="259.7000"/>
    <Corner X="50.3000" Y="260.3000"/>
    <Corner X="49.7000" Y="260.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="49.7000" Y="269.7000"/>
    <Corner X="50.3000" Y="269.7000"/>
    <Corner X="50.3000" Y="270.3000"/>
    <Corner X="49.7000" Y="270.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="49.7000" Y="289.7000"/>
    <Corner X="50.3000" Y="289.7000"/>
    <Corner X="50.3000" Y="290.3000"/>
    <Corner X="49.7000" Y="290.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="49.7000" Y="299.7000"/>
    <Corner X="50.3000" Y="299.7000"/>
    <Corner X="50.3000" Y="300.3000"/>
    <Corner X="49.7000" Y="300.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="49.7000" Y="319.7000"/>
    <Corner X="50.3000" Y="319.7000"/>
    <Corner X="50.3000" Y="320.3000"/>
    <Corner X="49.7000" Y="320.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="49.7000" Y="329.7000"/>
    <Corner X="50.3000" Y="329.7000"/>
    <Corner X="50.3000" Y="330.3000"/>
    <Corner X="49.7000" Y="330.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="49.7000" Y="349.7000"/>
    <Corner X="50.3000" Y="349.7000"/>
    <Corner X="50.3000" Y="350.3000"/>
    <Corner X="49.7000" Y="350.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="49.7000" Y="359.7000"/>
    <Corner X="50.3000" Y="359.7000"/>
    <Corner X="50.3000" Y="360.3000"/>
    <Corner X="49.7000" Y="360.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="49.7000" Y="379.7000"/>
    <Corner X="50.3000" Y="379.7000"/>
    <Corner X="50.3000" Y="380.3000"/>
    <Corner X="49.7000" Y="380.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="49.7000" Y="389.7000"/>
    <Corner X="50.3000" Y="389.7000"/>
    <Corner X="50.3000" Y="390.3000"/>
    <Corner X="49.7000" Y="390.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="49.7000" Y="409.7000"/>
    <Corner X="50.3000" Y="409.7000"/>
    <Corner X="50.3000" Y="410.3000"/>
    <Corner X="49.7000" Y="410.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="49.7000" Y="419.7000"/>
    <Corner X="50.3000" Y="419.7000"/>
    <Corner X="50.3000" Y="420.3000"/>
    <Corner X="49.7000" Y="420.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="49.7000" Y="439.7000"/>
    <Corner X="50.3000" Y="439.7000"/>
    <Corner X="50.3000" Y="440.3000"/>
    <Corner X="49.7000" Y="440.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="49.7000" Y="449.7000"/>
    <Corner X="50.3000" Y="449.7000"/>
    <Corner X="50.3000" Y="450.3000"/>
    <Corner X="49.7000" Y="450.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="49.7000" Y="469.7000"/>
    <Corner X="50.3000" Y="469.7000"/>
    <Corner X="50.3000" Y="470.3000"/>
    <Corner X="49.7000" Y="470.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="49.7000" Y="479.7000"/>
    <Corner X="50.3000" Y="479.7000"/>
    <Corner X="50.3000" Y="480.3000"/>
    <Corner X="49.7000" Y="480.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="49.7000" Y="499.7000"/>
    <Corner X="50.3000" Y="499.7000"/>
    <Corner X="50.3000" Y="500.3000"/>
    <Corner X="49.7000" Y="500.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="49.7000" Y="509.7000"/>
    <Corner X="50.3000" Y="509.7000"/>
    <Corner X="50.3000" Y="510.3000"/>
    <Corner X="49.7000" Y="510.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="49.7000" Y="529.7000"/>
    <Corner X="50.3000" Y="529.7000"/>
    <Corner X="50.3000" Y="530.3000"/>
    <Corner X="49.7000" Y="530.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="49.7000" Y="539.7000"/>
    <Corner X="50.3000" Y="539.7000"/>
    <Corner X="50.3000" Y="540.3000"/>
    <Corner X="49.7000" Y="540.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="49.7000" Y="559.7000"/>
    <Corner X="50.3000" Y="559.7000"/>
    <Corner X="50.3000" Y="560.3000"/>
    <Corner X="49.7000" Y="560.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="49.7000" Y="569.7000"/>
    <Corner X="50.3000" Y="569.7000"/>
    <Corner X="50.3000" Y="570.3000"/>
    <Corner X="49.7000" Y="570.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="49.7000" Y="589.7000"/>
    <Corner X="50.3000" Y="589.7000"/>
    <Corner X="50.3000" Y="590.3000"/>
    <Corner X="49.7000" Y="590.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="49.7000" Y="599.7000"/>
    <Corner X="50.3000" Y="599.7000"/>
    <Corner X="50.3000" Y="600.3000"/>
    <Corner X="49.7000" Y="600.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="49.7000" Y="619.7000"/>
    <Corner X="50.3000" Y="619.7000"/>
    <Corner X="50.3000" Y="620.3000"/>
    <Corner X="49.7000" Y="620.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="49.7000" Y="629.7000"/>
    <Corner X="50.3000" Y="629.7000"/>
    <Corner X="50.3000" Y="630.3000"/>
    <Corner X="49.7000" Y="630.3000"/>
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
    <Corner X="59.7000" Y="199.7000"/>
    <Corner X="60.3000" Y="199.7000"/>
    <Corner X="60.3000" Y="200.3000"/>
    <Corner X="59.7000" Y="200.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="59.7000" Y="219.7000"/>
    <Corner X="60.3000" Y="219.7000"/>
    <Corner X="60.3000" Y="220.3000"/>
    <Corner X="59.7000" Y="220.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="59.7000" Y="229.7000"/>
    <Corner X="60.3000" Y="229.7000"/>
    <Corner X="60.3000" Y="230.3000"/>
    <Corner X="59.7000" Y="230.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="59.7000" Y="249.7000"/>
    <Corner X="60.3000" Y="249.7000"/>
    <Corner X="60.3000" Y="250.3000"/>
    <Corner X="59.7000" Y="250.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="59.7000" Y="259.7000"/>
    <Corner X="60.3000" Y="259.7000"/>
    <Corner X="60.3000" Y="260.3000"/>
    <Corner X="59.7000" Y="260.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="59.7000" Y="279.7000"/>
    <Corner X="60.3000" Y="279.7000"/>
    <Corner X="60.3000" Y="280.3000"/>
    <Corner X="59.7000" Y="280.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="59.7000" Y="289.7000"/>
    <Corner X="60.3000" Y="289.7000"/>
    <Corner X="60.3000" Y="290.3000"/>
    <Corner X="59.7000" Y="290.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="59.7000" Y="309.7000"/>
    <Corner X="60.3000" Y="309.7000"/>
    <Corner X="60.3000" Y="310.3000"/>
    <Corner X="59.7000" Y="310.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="59.7000" Y="319.7000"/>
    <Corner X="60.3000" Y="319.7000"/>
    <Corner X="60.3000" Y="320.3000"/>
    <Corner X="59.7000" Y="320.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="59.7000" Y="339.7000"/>
    <Corner X="60.3000" Y="339.7000"/>
    <Corner X="60.3000" Y="340.3000"/>
    <Corner X="59.7000" Y="340.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="59.7000" Y="349.7000"/>
    <Corner X="60.3000" Y="349.7000"/>
    <Corner X="60.3000" Y="350.3000"/>
    <Corner X="59.7000" Y="350.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="59.7000" Y="369.7000"/>
    <Corner X="60.3000" Y="369.7000"/>
    <Corner X="60.3000" Y="370.3000"/>
    <Corner X="59.7000" Y="370.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="59.7000" Y="379.7000"/>
    <Corner X="60.3000" Y="379.7000"/>
    <Corner X="60.3000" Y="380.3000"/>
    <Corner X="59.7000" Y="380.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="59.7000" Y="399.7000"/>
    <Corner X="60.3000" Y="399.7000"/>
    <Corner X="60.3000" Y="400.3000"/>
    <Corner X="59.7000" Y="400.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="59.7000" Y="409.7000"/>
    <Corner X="60.3000" Y="409.7000"/>
    <Corner X="60.3000" Y="410.3000"/>
    <Corner X="59.7000" Y="410.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="59.7000" Y="429.7000"/>
    <Corner X="60.3000" Y="429.7000"/>
    <Corner X="60.3000" Y="430.3000"/>
    <Corner X="59.7000" Y="430.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="59.7000" Y="439.7000"/>
    <Corner X="60.3000" Y="439.7000"/>
    <Corner X="60.3000" Y="440.3000"/>
    <Corner X="59.7000" Y="440.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="59.7000" Y="459.7000"/>
    <Corner X="60.3000" Y="459.7000"/>
    <Corner X="60.3000" Y="460.3000"/>
    <Corner X="59.7000" Y="460.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="59.7000" Y="469.7000"/>
    <Corner X="60.3000" Y="469.7000"/>
    <Corner X="60.3000" Y="470.3000"/>
    <Corner X="59.7000" Y="470.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="59.7000" Y="489.7000"/>
    <Corner X="60.3000" Y="489.7000"/>
    <Corner X="60.3000" Y="490.3000"/>
    <Corner X="59.7000" Y="490.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="59.7000" Y="499.7000"/>
    <Corner X="60.3000" Y="499.7000"/>
    <Corner X="60.3000" Y="500.3000"/>
    <Corner X="59.7000" Y="500.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="59.7000" Y="519.7000"/>
    <Corner X="60.3000" Y="519.7000"/>
    <Corner X="60.3000" Y="520.3000"/>
    <Corner X="59.7000" Y="520.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="59.7000" Y="529.7000"/>
    <Corner X="60.3000" Y="529.7000"/>
    <Corner X="60.3000" Y="530.3000"/>
    <Corner X="59.7000" Y="530.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="59.7000" Y="549.7000"/>
    <Corner X="60.3000" Y="549.7000"/>
    <Corner X="60.3000" Y="550.3000"/>
    <Corner X="59.7000" Y="550.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="59.7000" Y="559.7000"/>
    <Corner X="60.3000" Y="559.7000"/>
    <Corner X="60.3000" Y="560.3000"/>
    <Corner X="59.7000" Y="560.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="59.7000" Y="579.7000"/>
    <Corner X="60.3000" Y="579.7000"/>
    <Corner X="60.3000" Y="580.3000"/>
    <Corner X="59.7000" Y="580.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="59.7000" Y="589.7000"/>
    <Corner X="60.3000" Y="589.7000"/>
    <Corner X="60.3000" Y="590.3000"/>
    <Corner X="59.7000" Y="590.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="59.7000" Y="609.7000"/>
    <Corner X="60.3000" Y="609.7000"/>
    <Corner X="60.3000" Y="610.3000"/>
    <Corner X="59.7000" Y="610.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="59.7000" Y="619.7000"/>
    <Corner X="60.3000" Y="619.7000"/>
    <Corner X="60.3000" Y="620.3000"/>
    <Corner X="59.7000" Y="620.3000"/>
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
    <Corner X="69.7000" Y="209.7000"/>
    <Corner X="70.3000" Y="209.7000"/>
    <Corner X="70.3000" Y="210.3000"/>
    <Corner X="69.7000" Y="210.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="69.7000" Y="219.7000"/>
    <Corner X="70.3000" Y="219.7000"/>
    <Corner X="70.3000" Y="220.3000"/>
    <Corner X="69.7000" Y="220.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="69.7000" Y="239.7000"/>
    <Corner X="70.3000" Y="239.7000"/>
    <Corner X="70.3000" Y="240.3000"/>
    <Corner X="69.7000" Y="240.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="69.7000" Y="249.7000"/>
    <Corner X="70.3000" Y="249.7000"/>
    <Corner X="70.3000" Y="250.3000"/>
    <Corner X="69.7000" Y="250.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="69.7000" Y="269.7000"/>
    <Corner X="70.3000" Y="269.7000"/>
    <Corner X="70.3000" Y="270.3000"/>
    <Corner X="69.7000" Y="270.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="69.7000" Y="279.7000"/>
    <Corner X="70.3000" Y="279.7000"/>
    <Corner X="70.3000" Y="280.3000"/>
    <Corner X="69.7000" Y="280.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="69.7000" Y="299.7000"/>
    <Corner X="70.3000" Y="299.7000"/>
    <Corner X="70.3000" Y="300.3000"/>
    <Corner X="69.7000" Y="300.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="69.7000" Y="309.7000"/>
    <Corner X="70.3000" Y="309.7000"/>
    <Corner X="70.3000" Y="310.3000"/>
    <Corner X="69.7000" Y="310.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="69.7000" Y="329.7000"/>
    <Corner X="70.3000" Y="329.7000"/>
    <Corner X="70.3000" Y="330.3000"/>
    <Corner X="69.7000" Y="330.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="69.7000" Y="339.7000"/>
    <Corner X="70.3000" Y="339.7000"/>
    <Corner X="70.3000" Y="340.3000"/>
    <Corner X="69.7000" Y="340.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="69.7000" Y="359.7000"/>
    <Corner X="70.3000" Y="359.7000"/>
    <Corner X="70.3000" Y="360.3000"/>
    <Corner X="69.7000" Y="360.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="69.7000" Y="369.7000"/>
    <Corner X="70.3000" Y="369.7000"/>
    <Corner X="70.3000" Y="370.3000"/>
    <Corner X="69.7000" Y="370.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="69.7000" Y="389.7000"/>
    <Corner X="70.3000" Y="389.7000"/>
    <Corner X="70.3000" Y="390.3000"/>
    <Corner X="69.7000" Y="390.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="69.7000" Y="399.7000"/>
    <Corner X="70.3000" Y="399.7000"/>
    <Corner X="70.3000" Y="400.3000"/>
    <Corner X="69.7000" Y="400.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="69.7000" Y="419.7000"/>
    <Corner X="70.3000" Y="419.7000"/>
    <Corner X="70.3000" Y="420.3000"/>
    <Corner X="69.7000" Y="420.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="69.7000" Y="429.7000"/>
    <Corner X="70.3000" Y="429.7000"/>
    <Corner X="70.3000" Y="430.3000"/>
    <Corner X="69.7000" Y="430.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="69.7000" Y="449.7000"/>
    <Corner X="70.3000" Y="449.7000"/>
    <Corner X="70.3000" Y="450.3000"/>
    <Corner X="69.7000" Y="450.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="69.7000" Y="459.7000"/>
    <Corner X="70.3000" Y="459.7000"/>
    <Corner X="70.3000" Y="460.3000"/>
    <Corner X="69.7000" Y="460.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="69.7000" Y="479.7000"/>
    <Corner X="70.3000" Y="479.7000"/>
    <Corner X="70.3000" Y="480.3000"/>
    <Corner X="69.7000" Y="480.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="69.7000" Y="489.7000"/>
    <Corner X="70.3000" Y="489.7000"/>
    <Corner X="70.3000" Y="490.3000"/>
    <Corner X="69.7000" Y="490.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="69.7000" Y="509.7000"/>
    <Corner X="70.3000" Y="509.7000"/>
    <Corner X="70.3000" Y="510.3000"/>
    <Corner X="69.7000" Y="510.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="69.7000" Y="519.7000"/>
    <Corner X="70.3000" Y="519.7000"/>
    <Corner X="70.3000" Y="520.3000"/>
    <Corner X="69.7000" Y="520.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="69.7000" Y="539.7000"/>
    <Corner X="70.3000" Y="539.7000"/>
    <Corner X="70.3000" Y="540.3000"/>
    <Corner X="69.7000" Y="540.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="69.7000" Y="549.7000"/>
    <Corner X="70.3000" Y="549.7000"/>
    <Corner X="70.3000" Y="550.3000"/>
    <Corner X="69.7000" Y="550.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="69.7000" Y="569.7000"/>
    <Corner X="70.3000" Y="569.7000"/>
    <Corner X="70.3000" Y="570.3000"/>
    <Corner X="69.7000" Y="570.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="69.7000" Y="579.7000"/>
    <Corner X="70.3000" Y="579.7000"/>
    <Corner X="70.3000" Y="580.3000"/>
    <Corner X="69.7000" Y="580.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="69.7000" Y="599.7000"/>
    <Corner X="70.3000" Y="599.7000"/>
    <Corner X="70.3000" Y="600.3000"/>
    <Corner X="69.7000" Y="600.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="69.7000" Y="609.7000"/>
    <Corner X="70.3000" Y="609.7000"/>
    <Corner X="70.3000" Y="610.3000"/>
    <Corner X="69.7000" Y="610.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="69.7000" Y="629.7000"/>
    <Corner X="70.3000" Y="629.7000"/>
    <Corner X="70.3000" Y="630.3000"/>
    <Corner X="69.7000" Y="630.3000"/>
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
    <Corner X="79.7000" Y="199.7000"/>
    <Corner X="80.3000" Y="199.7000"/>
    <Corner X="80.3000" Y="200.3000"/>
    <Corner X="79.7000" Y="200.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="79.7000" Y="209.7000"/>
    <Corner X="80.3000" Y="209.7000"/>
    <Corner X="80.3000" Y="210.3000"/>
    <Corner X="79.7000" Y="210.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="79.7000" Y="229.7000"/>
    <Corner X="80.3000" Y="229.7000"/>
    <Corner X="80.3000" Y="230.3000"/>
    <Corner X="79.7000" Y="230.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="79.7000" Y="239.7000"/>
    <Corner X="80.3000" Y="239.7000"/>
    <Corner X="80.3000" Y="240.3000"/>
    <Corner X="79.7000" Y="240.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="79.7000" Y="259.7000"/>
    <Corner X="80.3000" Y="259.7000"/>
    <Corner X="80.3000" Y="260.3000"/>
    <Corner X="79.7000" Y="260.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="79.7000" Y="269.7000"/>
    <Corner X="80.3000" Y="269.7000"/>
    <Corner X="80.3000" Y="270.3000"/>
    <Corner X="79.7000" Y="270.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="79.7000" Y="289.7000"/>
    <Corner X="80.3000" Y="289.7000"/>
    <Corner X="80.3000" Y="290.3000"/>
    <Corner X="79.7000" Y="290.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="79.7000" Y="299.7000"/>
    <Corner X="80.3000" Y="299.7000"/>
    <Corner X="80.3000" Y="300.3000"/>
    <Corner X="79.7000" Y="300.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="79.7000" Y="319.7000"/>
    <Corner X="80.3000" Y="319.7000"/>
    <Corner X="80.3000" Y="320.3000"/>
    <Corner X="79.7000" Y="320.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="79.7000" Y="329.7000"/>
    <Corner X="80.3000" Y="329.7000"/>
    <Corner X="80.3000" Y="330.3000"/>
    <Corner X="79.7000" Y="330.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="79.7000" Y="349.7000"/>
    <Corner X="80.3000" Y="349.7000"/>
    <Corner X="80.3000" Y="350.3000"/>
    <Corner X="79.7000" Y="350.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="79.7000" Y="359.7000"/>
    <Corner X="80.3000" Y="359.7000"/>
    <Corner X="80.3000" Y="360.3000"/>
    <Corner X="79.7000" Y="360.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="79.7000" Y="379.7000"/>
    <Corner X="80.3000" Y="379.7000"/>
    <Corner X="80.3000" Y="380.3000"/>
    <Corner X="79.7000" Y="380.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="79.7000" Y="389.7000"/>
    <Corner X="80.3000" Y="389.7000"/>
    <Corner X="80.3000" Y="390.3000"/>
    <Corner X="79.7000" Y="390.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="79.7000" Y="409.7000"/>
    <Corner X="80.3000" Y="409.7000"/>
    <Corner X="80.3000" Y="410.3000"/>
    <Corner X="79.7000" Y="410.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="79.7000" Y="419.7000"/>
    <Corner X="80.3000" Y="419.7000"/>
    <Corner X="80.3000" Y="420.3000"/>
    <Corner X="79.7000" Y="420.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="79.7000" Y="439.7000"/>
    <Corner X="80.3000" Y="439.7000"/>
    <Corner X="80.3000" Y="440.3000"/>
    <Corner X="79.7000" Y="440.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="79.7000" Y="449.7000"/>
    <Corner X="80.3000" Y="449.7000"/>
    <Corner X="80.3000" Y="450.3000"/>
    <Corner X="79.7000" Y="450.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="79.7000" Y="469.7000"/>
    <Corner X="80.3000" Y="469.7000"/>
    <Corner X="80.3000" Y="470.3000"/>
    <Corner X="79.7000" Y="470.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="79.7000" Y="479.7000"/>
    <Corner X="80.3000" Y="479.7000"/>
    <Corner X="80.3000" Y="480.3000"/>
    <Corner X="79.7000" Y="480.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="79.7000" Y="499.7000"/>
    <Corner X="80.3000" Y="499.7000"/>
    <Corner X="80.3000" Y="500.3000"/>
    <Corner X="79.7000" Y="500.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="79.7000" Y="509.7000"/>
    <Corner X="80.3000" Y="509.7000"/>
    <Corner X="80.3000" Y="510.3000"/>
    <Corner X="79.7000" Y="510.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="79.7000" Y="529.7000"/>
    <Corner X="80.3000" Y="529.7000"/>
    <Corner X="80.3000" Y="530.3000"/>
    <Corner X="79.7000" Y="530.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="79.7000" Y="539.7000"/>
    <Corner X="80.3000" Y="539.7000"/>
    <Corner X="80.3000" Y="540.3000"/>
    <Corner X="79.7000" Y="540.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="79.7000" Y="559.7000"/>
    <Corner X="80.3000" Y="559.7000"/>
    <Corner X="80.3000" Y="560.3000"/>
    <Corner X="79.7000" Y="560.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="79.7000" Y="569.7000"/>
    <Corner X="80.3000" Y="569.7000"/>
    <Corner X="80.3000" Y="570.3000"/>
    <Corner X="79.7000" Y="570.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="79.7000" Y="589.7000"/>
    <Corner X="80.3000" Y="589.7000"/>
    <Corner X="80.3000" Y="590.3000"/>
    <Corner X="79.7000" Y="590.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="79.7000" Y="599.7000"/>
    <Corner X="80.3000" Y="599.7000"/>
    <Corner X="80.3000" Y="600.3000"/>
    <Corner X="79.7000" Y="600.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="79.7000" Y="619.7000"/>
    <Corner X="80.3000" Y="619.7000"/>
    <Corner X="80.3000" Y="620.3000"/>
    <Corner X="79.7000" Y="620.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="79.7000" Y="629.7000"/>
    <Corner X="80.3000" Y="629.7000"/>
    <Corner X="80.3000" Y="630.3000"/>
    <Corner X="79.7000" Y="630.3000"/>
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
    <Corner X="89.7000" Y="199.7000"/>
    <Corner X="90.3000" Y="199.7000"/>
    <Corner X="90.3000" Y="200.3000"/>
    <Corner X="89.7000" Y="200.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="89.7000" Y="219.7000"/>
    <Corner X="90.3000" Y="219.7000"/>
    <Corner X="90.3000" Y="220.3000"/>
    <Corner X="89.7000" Y="220.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="89.7000" Y="229.7000"/>
    <Corner X="90.3000" Y="229.7000"/>
    <Corner X="90.3000" Y="230.3000"/>
    <Corner X="89.7000" Y="230.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="89.7000" Y="249.7000"/>
    <Corner X="90.3000" Y="249.7000"/>
    <Corner X="90.3000" Y="250.3000"/>
    <Corner X="89.7000" Y="250.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="89.7000" Y="259.7000"/>
    <Corner X="90.3000" Y="259.7000"/>
    <Corner X="90.3000" Y="260.3000"/>
    <Corner X="89.7000" Y="260.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="89.7000" Y="279.7000"/>
    <Corner X="90.3000" Y="279.7000"/>
    <Corner X="90.3000" Y="280.3000"/>
    <Corner X="89.7000" Y="280.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="89.7000" Y="289.7000"/>
    <Corner X="90.3000" Y="289.7000"/>
    <Corner X="90.3000" Y="290.3000"/>
    <Corner X="89.7000" Y="290.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="89.7000" Y="309.7000"/>
    <Corner X="90.3000" Y="309.7000"/>
    <Corner X="90.3000" Y="310.3000"/>
    <Corner X="89.7000" Y="310.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="89.7000" Y="319.7000"/>
    <Corner X="90.3000" Y="319.7000"/>
    <Corner X="90.3000" Y="320.3000"/>
    <Corner X="89.7000" Y="320.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="89.7000" Y="339.7000"/>
    <Corner X="90.3000" Y="339.7000"/>
    <Corner X="90.3000" Y="340.3000"/>
    <Corner X="89.7000" Y="340.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="89.7000" Y="349.7000"/>
    <Corner X="90.3000" Y="349.7000"/>
    <Corner X="90.3000" Y="350.3000"/>
    <Corner X="89.7000" Y="350.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="89.7000" Y="369.7000"/>
    <Corner X="90.3000" Y="369.7000"/>
    <Corner X="90.3000" Y="370.3000"/>
    <Corner X="89.7000" Y="370.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="89.7000" Y="379.7000"/>
    <Corner X="90.3000" Y="379.7000"/>
    <Corner X="90.3000" Y="380.3000"/>
    <Corner X="89.7000" Y="380.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="89.7000" Y="399.7000"/>
    <Corner X="90.3000" Y="399.7000"/>
    <Corner X="90.3000" Y="400.3000"/>
    <Corner X="89.7000" Y="400.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="89.7000" Y="409.7000"/>
    <Corner X="90.3000" Y="409.7000"/>
    <Corner X="90.3000" Y="410.3000"/>
    <Corner X="89.7000" Y="410.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="89.7000" Y="429.7000"/>
    <Corner X="90.3000" Y="429.7000"/>
    <Corner X="90.3000" Y="430.3000"/>
    <Corner X="89.7000" Y="430.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="89.7000" Y="439.7000"/>
    <Corner X="90.3000" Y="439.7000"/>
    <Corner X="90.3000" Y="440.3000"/>
    <Corner X="89.7000" Y="440.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="89.7000" Y="459.7000"/>
    <Corner X="90.3000" Y="459.7000"/>
    <Corner X="90.3000" Y="460.3000"/>
    <Corner X="89.7000" Y="460.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="89.7000" Y="469.7000"/>
    <Corner X="90.3000" Y="469.7000"/>
    <Corner X="90.3000" Y="470.3000"/>
    <Corner X="89.7000" Y="470.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="89.7000" Y="489.7000"/>
    <Corner X="90.3000" Y="489.7000"/>
    <Corner X="90.3000" Y="490.3000"/>
    <Corner X="89.7000" Y="490.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="89.7000" Y="499.7000"/>
    <Corner X="90.3000" Y="499.7000"/>
    <Corner X="90.3000" Y="500.3000"/>
    <Corner X="89.7000" Y="500.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="89.7000" Y="519.7000"/>
    <Corner X="90.3000" Y="519.7000"/>
    <Corner X="90.3000" Y="520.3000"/>
    <Corner X="89.7000" Y="520.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="89.7000" Y="529.7000"/>
    <Corner X="90.3000" Y="529.7000"/>
    <Corner X="90.3000" Y="530.3000"/>
    <Corner X="89.7000" Y="530.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="89.7000" Y="549.7000"/>
    <Corner X="90.3000" Y="549.7000"/>
    <Corner X="90.3000" Y="550.3000"/>
    <Corner X="89.7000" Y="550.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="89.7000" Y="559.7000"/>
    <Corner X="90.3000" Y="559.7000"/>
    <Corner X="90.3000" Y="560.3000"/>
    <Corner X="89.7000" Y="560.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="89.7000" Y="579.7000"/>
    <Corner X="90.3000" Y="579.7000"/>
    <Corner X="90.3000" Y="580.3000"/>
    <Corner X="89.7000" Y="580.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="89.7000" Y="589.7000"/>
    <Corner X="90.3000" Y="589.7000"/>
    <Corner X="90.3000" Y="590.3000"/>
    <Corner X="89.7000" Y="590.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="89.7000" Y="609.7000"/>
    <Corner X="90.3000" Y="609.7000"/>
    <Corner X="90.3000" Y="610.3000"/>
    <Corner X="89.7000" Y="610.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="89.7000" Y="619.7000"/>
    <Corner X="90.3000" Y="619.7000"/>
    <Corner X="90.3000" Y="620.3000"/>
    <Corner X="89.7000" Y="620.3000"/>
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
    <Corner X="99.7000" Y="209.7000"/>
    <Corner X="100.3000" Y="209.7000"/>
    <Corner X="100.3000" Y="210.3000"/>
    <Corner X="99.7000" Y="210.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="99.7000" Y="219.7000"/>
    <Corner X="100.3000" Y="219.7000"/>
    <Corner X="100.3000" Y="220.3000"/>
    <Corner X="99.7000" Y="220.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="99.7000" Y="239.7000"/>
    <Corner X="100.3000" Y="239.7000"/>
    <Corner X="100.3000" Y="240.3000"/>
    <Corner X="99.7000" Y="240.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="99.7000" Y="249.7000"/>
    <Corner X="100.3000" Y="249.7000"/>
    <Corner X="100.3000" Y="250.3000"/>
    <Corner X="99.7000" Y="250.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="99.7000" Y="269.7000"/>
    <Corner X="100.3000" Y="269.7000"/>
    <Corner X="100.3000" Y="270.3000"/>
    <Corner X="99.7000" Y="270.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="99.7000" Y="279.7000"/>
    <Corner X="100.3000" Y="279.7000"/>
    <Corner X="100.3000" Y="280.3000"/>
    <Corner X="99.7000" Y="280.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="99.7000" Y="299.7000"/>
    <Corner X="100.3000" Y="299.7000"/>
    <Corner X="100.3000" Y="300.3000"/>
    <Corner X="99.7000" Y="300.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="99.7000" Y="309.7000"/>
    <Corner X="100.3000" Y="309.7000"/>
    <Corner X="100.3000" Y="310.3000"/>
    <Corner X="99.7000" Y="310.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="99.7000" Y="329.7000"/>
    <Corner X="100.3000" Y="329.7000"/>
    <Corner X="100.3000" Y="330.3000"/>
    <Corner X="99.7000" Y="330.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="99.7000" Y="339.7000"/>
    <Corner X="100.3000" Y="339.7000"/>
    <Corner X="100.3000" Y="340.3000"/>
    <Corner X="99.7000" Y="340.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="99.7000" Y="359.7000"/>
    <Corner X="100.3000" Y="359.7000"/>
    <Corner X="100.3000" Y="360.3000"/>
    <Corner X="99.7000" Y="360.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="99.7000" Y="369.7000"/>
    <Corner X="100.3000" Y="369.7000"/>
    <Corner X="100.3000" Y="370.3000"/>
    <Corner X="99.7000" Y="370.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="99.7000" Y="389.7000"/>
    <Corner X="100.3000" Y="389.7000"/>
    <Corner X="100.3000" Y="390.3000"/>
    <Corner X="99.7000" Y="390.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="99.7000" Y="399.7000"/>
    <Corner X="100.3000" Y="399.7000"/>
    <Corner X="100.3000" Y="400.3000"/>
    <Corner X="99.7000" Y="400.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="99.7000" Y="419.7000"/>
    <Corner X="100.3000" Y="419.7000"/>
    <Corner X="100.3000" Y="420.3000"/>
    <Corner X="99.7000" Y="420.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="99.7000" Y="429.7000"/>
    <Corner X="100.3000" Y="429.7000"/>
    <Corner X="100.3000" Y="430.3000"/>
    <Corner X="99.7000" Y="430.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="99.7000" Y="449.7000"/>
    <Corner X="100.3000" Y="449.7000"/>
    <Corner X="100.3000" Y="450.3000"/>
    <Corner X="99.7000" Y="450.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="99.7000" Y="459.7000"/>
    <Corner X="100.3000" Y="459.7000"/>
    <Corner X="100.3000" Y="460.3000"/>
    <Corner X="99.7000" Y="460.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="99.7000" Y="479.7000"/>
    <Corner X="100.3000" Y="479.7000"/>
    <Corner X="100.3000" Y="480.3000"/>
    <Corner X="99.7000" Y="480.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="99.7000" Y="489.7000"/>
    <Corner X="100.3000" Y="489.7000"/>
    <Corner X="100.3000" Y="490.3000"/>
    <Corner X="99.7000" Y="490.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="99.7000" Y="509.7000"/>
    <Corner X="100.3000" Y="509.7000"/>
    <Corner X="100.3000" Y="510.3000"/>
    <Corner X="99.7000" Y="510.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="99.7000" Y="519.7000"/>
    <Corner X="100.3000" Y="519.7000"/>
    <Corner X="100.3000" Y="520.3000"/>
    <Corner X="99.7000" Y="520.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="99.7000" Y="539.7000"/>
    <Corner X="100.3000" Y="539.7000"/>
    <Corner X="100.3000" Y="540.3000"/>
    <Corner X="99.7000" Y="540.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="99.7000" Y="549.7000"/>
    <Corner X="100.3000" Y="549.7000"/>
    <Corner X="100.3000" Y="550.3000"/>
    <Corner X="99.7000" Y="550.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="99.7000" Y="569.7000"/>
    <Corner X="100.3000" Y="569.7000"/>
    <Corner X="100.3000" Y="570.3000"/>
    <Corner X="99.7000" Y="570.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="99.7000" Y="579.7000"/>
    <Corner X="100.3000" Y="579.7000"/>
    <Corner X="100.3000" Y="580.3000"/>
    <Corner X="99.7000" Y="580.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="99.7000" Y="599.7000"/>
    <Corner X="100.3000" Y="599.7000"/>
    <Corner X="100.3000" Y="600.3000"/>
    <Corner X="99.7000" Y="600.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="99.7000" Y="609.7000"/>
    <Corner X="100.3000" Y="609.7000"/>
    <Corner X="100.3000" Y="610.3000"/>
    <Corner X="99.7000" Y="610.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="99.7000" Y="629.7000"/>
    <Corner X="100.3000" Y="629.7000"/>
    <Corner X="100.3000" Y="630.3000"/>
    <Corner X="99.7000" Y="630.3000"/>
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
    <Corner X="109.7000" Y="199.7000"/>
    <Corner X="110.3000" Y="199.7000"/>
    <Corner X="110.3000" Y="200.3000"/>
    <Corner X="109.7000" Y="200.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="109.7000" Y="209.7000"/>
    <Corner X="110.3000" Y="209.7000"/>
    <Corner X="110.3000" Y="210.3000"/>
    <Corner X="109.7000" Y="210.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="109.7000" Y="229.7000"/>
    <Corner X="110.3000" Y="229.7000"/>
    <Corner X="110.3000" Y="230.3000"/>
    <Corner X="109.7000" Y="230.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="109.7000" Y="239.7000"/>
    <Corner X="110.3000" Y="239.7000"/>
    <Corner X="110.3000" Y="240.3000"/>
    <Corner X="109.7000" Y="240.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="109.7000" Y="259.7000"/>
    <Corner X="110.3000" Y="259.7000"/>
    <Corner X="110.3000" Y="260.3000"/>
    <Corner X="109.7000" Y="260.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="109.7000" Y="269.7000"/>
    <Corner X="110.3000" Y="269.7000"/>
    <Corner X="110.3000" Y="270.3000"/>
    <Corner X="109.7000" Y="270.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="109.7000" Y="289.7000"/>
    <Corner X="110.3000" Y="289.7000"/>
    <Corner X="110.3000" Y="290.3000"/>
    <Corner X="109.7000" Y="290.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="109.7000" Y="299.7000"/>
    <Corner X="110.3000" Y="299.7000"/>
    <Corner X="110.3000" Y="300.3000"/>
    <Corner X="109.7000" Y="300.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="109.7000" Y="319.7000"/>
    <Corner X="110.3000" Y="319.7000"/>
    <Corner X="110.3000" Y="320.3000"/>
    <Corner X="109.7000" Y="320.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="109.7000" Y="329.7000"/>
    <Corner X="110.3000" Y="329.7000"/>
    <Corner X="110.3000" Y="330.3000"/>
    <Corner X="109.7000" Y="330.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="109.7000" Y="349.7000"/>
    <Corner X="110.3000" Y="349.7000"/>
    <Corner X="110.3000" Y="350.3000"/>
    <Corner X="109.7000" Y="350.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="109.7000" Y="359.7000"/>
    <Corner X="110.3000" Y="359.7000"/>
    <Corner X="110.3000" Y="360.3000"/>
    <Corner X="109.7000" Y="360.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="109.7000" Y="379.7000"/>
    <Corner X="110.3000" Y="379.7000"/>
    <Corner X="110.3000" Y="380.3000"/>
    <Corner X="109.7000" Y="380.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="109.7000" Y="389.7000"/>
    <Corner X="110.3000" Y="389.7000"/>
    <Corner X="110.3000" Y="390.3000"/>
    <Corner X="109.7000" Y="390.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="109.7000" Y="409.7000"/>
    <Corner X="110.3000" Y="409.7000"/>
    <Corner X="110.3000" Y="410.3000"/>
    <Corner X="109.7000" Y="410.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="109.7000" Y="419.7000"/>
    <Corner X="110.3000" Y="419.7000"/>
    <Corner X="110.3000" Y="420.3000"/>
    <Corner X="109.7000" Y="420.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="109.7000" Y="439.7000"/>
    <Corner X="110.3000" Y="439.7000"/>
    <Corner X="110.3000" Y="440.3000"/>
    <Corner X="109.7000" Y="440.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="109.7000" Y="449.7000"/>
    <Corner X="110.3000" Y="449.7000"/>
    <Corner X="110.3000" Y="450.3000"/>
    <Corner X="109.7000" Y="450.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="109.7000" Y="469.7000"/>
    <Corner X="110.3000" Y="469.7000"/>
    <Corner X="110.3000" Y="470.3000"/>
    <Corner X="109.7000" Y="470.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="109.7000" Y="479.7000"/>
    <Corner X="110.3000" Y="479.7000"/>
    <Corner X="110.3000" Y="480.3000"/>
    <Corner X="109.7000" Y="480.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="109.7000" Y="499.7000"/>
    <Corner X="110.3000" Y="499.7000"/>
    <Corner X="110.3000" Y="500.3000"/>
    <Corner X="109.7000" Y="500.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="109.7000" Y="509.7000"/>
    <Corner X="110.3000" Y="509.7000"/>
    <Corner X="110.3000" Y="510.3000"/>
    <Corner X="109.7000" Y="510.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="109.7000" Y="529.7000"/>
    <Corner X="110.3000" Y="529.7000"/>
    <Corner X="110.3000" Y="530.3000"/>
    <Corner X="109.7000" Y="530.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="109.7000" Y="539.7000"/>
    <Corner X="110.3000" Y="539.7000"/>
    <Corner X="110.3000" Y="540.3000"/>
    <Corner X="109.7000" Y="540.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="109.7000" Y="559.7000"/>
    <Corner X="110.3000" Y="559.7000"/>
    <Corner X="110.3000" Y="560.3000"/>
    <Corner X="109.7000" Y="560.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="109.7000" Y="569.7000"/>
    <Corner X="110.3000" Y="569.7000"/>
    <Corner X="110.3000" Y="570.3000"/>
    <Corner X="109.7000" Y="570.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="109.7000" Y="589.7000"/>
    <Corner X="110.3000" Y="589.7000"/>
    <Corner X="110.3000" Y="590.3000"/>
    <Corner X="109.7000" Y="590.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="109.7000" Y="599.7000"/>
    <Corner X="110.3000" Y="599.7000"/>
    <Corner X="110.3000" Y="600.3000"/>
    <Corner X="109.7000" Y="600.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="109.7000" Y="619.7000"/>
    <Corner X="110.3000" Y="619.7000"/>
    <Corner X="110.3000" Y="620.3000"/>
    <Corner X="109.7000" Y="620.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="109.7000" Y="629.7000"/>
    <Corner X="110.3000" Y="629.7000"/>
    <Corner X="110.3000" Y="630.3000"/>
    <Corner X="109.7000" Y="630.3000"/>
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
    <Corner X="119.7000" Y="199.7000"/>
    <Corner X="120.3000" Y="199.7000"/>
    <Corner X="120.3000" Y="200.3000"/>
    <Corner X="119.7000" Y="200.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="119.7000" Y="219.7000"/>
    <Corner X="120.3000" Y="219.7000"/>
    <Corner X="120.3000" Y="220.3000"/>
    <Corner X="119.7000" Y="220.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="119.7000" Y="229.7000"/>
    <Corner X="120.3000" Y="229.7000"/>
    <Corner X="120.3000" Y="230.3000"/>
    <Corner X="119.7000" Y="230.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="119.7000" Y="249.7000"/>
    <Corner X="120.3000" Y="249.7000"/>
    <Corner X="120.3000" Y="250.3000"/>
    <Corner X="119.7000" Y="250.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="119.7000" Y="259.7000"/>
    <Corner X="120.3000" Y="259.7000"/>
    <Corner X="120.3000" Y="260.3000"/>
    <Corner X="119.7000" Y="260.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="119.7000" Y="279.7000"/>
    <Corner X="120.3000" Y="279.7000"/>
    <Corner X="120.3000" Y="280.3000"/>
    <Corner X="119.7000" Y="280.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="119.7000" Y="289.7000"/>
    <Corner X="120.3000" Y="289.7000"/>
    <Corner X="120.3000" Y="290.3000"/>
    <Corner X="119.7000" Y="290.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="119.7000" Y="309.7000"/>
    <Corner X="120.3000" Y="309.7000"/>
    <Corner X="120.3000" Y="310.3000"/>
    <Corner X="119.7000" Y="310.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="119.7000" Y="319.7000"/>
    <Corner X="120.3000" Y="319.7000"/>
    <Corner X="120.3000" Y="320.3000"/>
    <Corner X="119.7000" Y="320.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="119.7000" Y="339.7000"/>
    <Corner X="120.3000" Y="339.7000"/>
    <Corner X="120.3000" Y="340.3000"/>
    <Corner X="119.7000" Y="340.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="119.7000" Y="349.7000"/>
    <Corner X="120.3000" Y="349.7000"/>
    <Corner X="120.3000" Y="350.3000"/>
    <Corner X="119.7000" Y="350.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="119.7000" Y="369.7000"/>
    <Corner X="120.3000" Y="369.7000"/>
    <Corner X="120.3000" Y="370.3000"/>
    <Corner X="119.7000" Y="370.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="119.7000" Y="379.7000"/>
    <Corner X="120.3000" Y="379.7000"/>
    <Corner X="120.3000" Y="380.3000"/>
    <Corner X="119.7000" Y="380.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="119.7000" Y="399.7000"/>
    <Corner X="120.3000" Y="399.7000"/>
    <Corner X="120.3000" Y="400.3000"/>
    <Corner X="119.7000" Y="400.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="119.7000" Y="409.7000"/>
    <Corner X="120.3000" Y="409.7000"/>
    <Corner X="120.3000" Y="410.3000"/>
    <Corner X="119.7000" Y="410.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="119.7000" Y="429.7000"/>
    <Corner X="120.3000" Y="429.7000"/>
    <Corner X="120.3000" Y="430.3000"/>
    <Corner X="119.7000" Y="430.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="119.7000" Y="439.7000"/>
    <Corner X="120.3000" Y="439.7000"/>
    <Corner X="120.3000" Y="440.3000"/>
    <Corner X="119.7000" Y="440.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="119.7000" Y="459.7000"/>
    <Corner X="120.3000" Y="459.7000"/>
    <Corner X="120.3000" Y="460.3000"/>
    <Corner X="119.7000" Y="460.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="119.7000" Y="469.7000"/>
    <Corner X="120.3000" Y="469.7000"/>
    <Corner X="120.3000" Y="470.3000"/>
    <Corner X="119.7000" Y="470.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="119.7000" Y="489.7000"/>
    <Corner X="120.3000" Y="489.7000"/>
    <Corner X="120.3000" Y="490.3000"/>
    <Corner X="119.7000" Y="490.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="119.7000" Y="499.7000"/>
    <Corner X="120.3000" Y="499.7000"/>
    <Corner X="120.3000" Y="500.3000"/>
    <Corner X="119.7000" Y="500.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="119.7000" Y="519.7000"/>
    <Corner X="120.3000" Y="519.7000"/>
    <Corner X="120.3000" Y="520.3000"/>
    <Corner X="119.7000" Y="520.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="119.7000" Y="529.7000"/>
    <Corner X="120.3000" Y="529.7000"/>
    <Corner X="120.3000" Y="530.3000"/>
    <Corner X="119.7000" Y="530.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="119.7000" Y="549.7000"/>
    <Corner X="120.3000" Y="549.7000"/>
    <Corner X="120.3000" Y="550.3000"/>
    <Corner X="119.7000" Y="550.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="119.7000" Y="559.7000"/>
    <Corner X="120.3000" Y="559.7000"/>
    <Corner X="120.3000" Y="560.3000"/>
    <Corner X="119.7000" Y="560.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="119.7000" Y="579.7000"/>
    <Corner X="120.3000" Y="579.7000"/>
    <Corner X="120.3000" Y="580.3000"/>
    <Corner X="119.7000" Y="580.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="119.7000" Y="589.7000"/>
    <Corner X="120.3000" Y="589.7000"/>
    <Corner X="120.3000" Y="590.3000"/>
    <Corner X="119.7000" Y="590.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="119.7000" Y="609.7000"/>
    <Corner X="120.3000" Y="609.7000"/>
    <Corner X="120.3000" Y="610.3000"/>
    <Corner X="119.7000" Y="610.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="119.7000" Y="619.7000"/>
    <Corner X="120.3000" Y="619.7000"/>
    <Corner X="120.3000" Y="620.3000"/>
    <Corner X="119.7000" Y="620.3000"/>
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
    <Corner X="129.7000" Y="209.7000"/>
    <Corner X="130.3000" Y="209.7000"/>
    <Corner X="130.3000" Y="210.3000"/>
    <Corner X="129.7000" Y="210.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="129.7000" Y="219.7000"/>
    <Corner X="130.3000" Y="219.7000"/>
    <Corner X="130.3000" Y="220.3000"/>
    <Corner X="129.7000" Y="220.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="129.7000" Y="239.7000"/>
    <Corner X="130.3000" Y="239.7000"/>
    <Corner X="130.3000" Y="240.3000"/>
    <Corner X="129.7000" Y="240.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="129.7000" Y="249.7000"/>
    <Corner X="130.3000" Y="249.7000"/>
    <Corner X="130.3000" Y="250.3000"/>
    <Corner X="129.7000" Y="250.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="129.7000" Y="269.7000"/>
    <Corner X="130.3000" Y="269.7000"/>
    <Corner X="130.3000" Y="270.3000"/>
    <Corner X="129.7000" Y="270.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="129.7000" Y="279.7000"/>
    <Corner X="130.3000" Y="279.7000"/>
    <Corner X="130.3000" Y="280.3000"/>
    <Corner X="129.7000" Y="280.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="129.7000" Y="299.7000"/>
    <Corner X="130.3000" Y="299.7000"/>
    <Corner X="130.3000" Y="300.3000"/>
    <Corner X="129.7000" Y="300.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="129.7000" Y="309.7000"/>
    <Corner X="130.3000" Y="309.7000"/>
    <Corner X="130.3000" Y="310.3000"/>
    <Corner X="129.7000" Y="310.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="129.7000" Y="329.7000"/>
    <Corner X="130.3000" Y="329.7000"/>
    <Corner X="130.3000" Y="330.3000"/>
    <Corner X="129.7000" Y="330.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="129.7000" Y="339.7000"/>
    <Corner X="130.3000" Y="339.7000"/>
    <Corner X="130.3000" Y="340.3000"/>
    <Corner X="129.7000" Y="340.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="129.7000" Y="359.7000"/>
    <Corner X="130.3000" Y="359.7000"/>
    <Corner X="130.3000" Y="360.3000"/>
    <Corner X="129.7000" Y="360.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="129.7000" Y="369.7000"/>
    <Corner X="130.3000" Y="369.7000"/>
    <Corner X="130.3000" Y="370.3000"/>
    <Corner X="129.7000" Y="370.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="129.7000" Y="389.7000"/>
    <Corner X="130.3000" Y="389.7000"/>
    <Corner X="130.3000" Y="390.3000"/>
    <Corner X="129.7000" Y="390.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="129.7000" Y="399.7000"/>
    <Corner X="130.3000" Y="399.7000"/>
    <Corner X="130.3000" Y="400.3000"/>
    <Corner X="129.7000" Y="400.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="129.7000" Y="419.7000"/>
    <Corner X="130.3000" Y="419.7000"/>
    <Corner X="130.3000" Y="420.3000"/>
    <Corner X="129.7000" Y="420.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="129.7000" Y="429.7000"/>
    <Corner X="130.3000" Y="429.7000"/>
    <Corner X="130.3000" Y="430.3000"/>
    <Corner X="129.7000" Y="430.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="129.7000" Y="449.7000"/>
    <Corner X="130.3000" Y="449.7000"/>
    <Corner X="130.3000" Y="450.3000"/>
    <Corner X="129.7000" Y="450.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="129.7000" Y="459.7000"/>
    <Corner X="130.3000" Y="459.7000"/>
    <Corner X="130.3000" Y="460.3000"/>
    <Corner X="129.7000" Y="460.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="129.7000" Y="479.7000"/>
    <Corner X="130.3000" Y="479.7000"/>
    <Corner X="130.3000" Y="480.3000"/>
    <Corner X="129.7000" Y="480.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="129.7000" Y="489.7000"/>
    <Corner X="130.3000" Y="489.7000"/>
    <Corner X="130.3000" Y="490.3000"/>
    <Corner X="129.7000" Y="490.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="129.7000" Y="509.7000"/>
    <Corner X="130.3000" Y="509.7000"/>
    <Corner X="130.3000" Y="510.3000"/>
    <Corner X="129.7000" Y="510.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="129.7000" Y="519.7000"/>
    <Corner X="130.3000" Y="519.7000"/>
    <Corner X="130.3000" Y="520.3000"/>
    <Corner X="129.7000" Y="520.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="129.7000" Y="539.7000"/>
    <Corner X="130.3000" Y="539.7000"/>
    <Corner X="130.3000" Y="540.3000"/>
    <Corner X="129.7000" Y="540.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="129.7000" Y="549.7000"/>
    <Corner X="130.3000" Y="549.7000"/>
    <Corner X="130.3000" Y="550.3000"/>
    <Corner X="129.7000" Y="550.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="129.7000" Y="569.7000"/>
    <Corner X="130.3000" Y="569.7000"/>
    <Corner X="130.3000" Y="570.3000"/>
    <Corner X="129.7000" Y="570.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="129.7000" Y="579.7000"/>
    <Corner X="130.3000" Y="579.7000"/>
    <Corner X="130.3000" Y="580.3000"/>
    <Corner X="129.7000" Y="580.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="129.7000" Y="599.7000"/>
    <Corner X="130.3000" Y="599.7000"/>
    <Corner X="130.3000" Y="600.3000"/>
    <Corner X="129.7000" Y="600.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="129.7000" Y="609.7000"/>
    <Corner X="130.3000" Y="609.7000"/>
    <Corner X="130.3000" Y="610.3000"/>
    <Corner X="129.7000" Y="610.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="129.7000" Y="629.7000"/>
    <Corner X="130.3000" Y="629.7000"/>
    <Corner X="130.3000" Y="630.3000"/>
    <Corner X="129.7000" Y="630.3000"/>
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
    <Corner X="139.7000" Y="199.7000"/>
    <Corner X="140.3000" Y="199.7000"/>
    <Corner X="140.3000" Y="200.3000"/>
    <Corner X="139.7000" Y="200.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="139.7000" Y="209.7000"/>
    <Corner X="140.3000" Y="209.7000"/>
    <Corner X="140.3000" Y="210.3000"/>
    <Corner X="139.7000" Y="210.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="139.7000" Y="229.7000"/>
    <Corner X="140.3000" Y="229.7000"/>
    <Corner X="140.3000" Y="230.3000"/>
    <Corner X="139.7000" Y="230.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="139.7000" Y="239.7000"/>
    <Corner X="140.3000" Y="239.7000"/>
    <Corner X="140.3000" Y="240.3000"/>
    <Corner X="139.7000" Y="240.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="139.7000" Y="259.7000"/>
    <Corner X="140.3000" Y="259.7000"/>
    <Corner X="140.3000" Y="260.3000"/>
    <Corner X="139.7000" Y="260.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="139.7000" Y="269.7000"/>
    <Corner X="140.3000" Y="269.7000"/>
    <Corner X="140.3000" Y="270.3000"/>
    <Corner X="139.7000" Y="270.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="139.7000" Y="289.7000"/>
    <Corner X="140.3000" Y="289.7000"/>
    <Corner X="140.3000" Y="290.3000"/>
    <Corner X="139.7000" Y="290.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="139.7000" Y="299.7000"/>
    <Corner X="140.3000" Y="299.7000"/>
    <Corner X="140.3000" Y="300.3000"/>
    <Corner X="139.7000" Y="300.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="139.7000" Y="319.7000"/>
    <Corner X="140.3000" Y="319.7000"/>
    <Corner X="140.3000" Y="320.3000"/>
    <Corner X="139.7000" Y="320.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="139.7000" Y="329.7000"/>
    <Corner X="140.3000" Y="329.7000"/>
    <Corner X="140.3000" Y="330.3000"/>
    <Corner X="139.7000" Y="330.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="139.7000" Y="349.7000"/>
    <Corner X="140.3000" Y="349.7000"/>
    <Corner X="140.3000" Y="350.3000"/>
    <Corner X="139.7000" Y="350.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="139.7000" Y="359.7000"/>
    <Corner X="140.3000" Y="359.7000"/>
    <Corner X="140.3000" Y="360.3000"/>
    <Corner X="139.7000" Y="360.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="139.7000" Y="379.7000"/>
    <Corner X="140.3000" Y="379.7000"/>
    <Corner X="140.3000" Y="380.3000"/>
    <Corner X="139.7000" Y="380.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="139.7000" Y="389.7000"/>
    <Corner X="140.3000" Y="389.7000"/>
    <Corner X="140.3000" Y="390.3000"/>
    <Corner X="139.7000" Y="390.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="139.7000" Y="409.7000"/>
    <Corner X="140.3000" Y="409.7000"/>
    <Corner X="140.3000" Y="410.3000"/>
    <Corner X="139.7000" Y="410.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="139.7000" Y="419.7000"/>
    <Corner X="140.3000" Y="419.7000"/>
    <Corner X="140.3000" Y="420.3000"/>
    <Corner X="139.7000" Y="420.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="139.7000" Y="439.7000"/>
    <Corner X="140.3000" Y="439.7000"/>
    <Corner X="140.3000" Y="440.3000"/>
    <Corner X="139.7000" Y="440.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="139.7000" Y="449.7000"/>
    <Corner X="140.3000" Y="449.7000"/>
    <Corner X="140.3000" Y="450.3000"/>
    <Corner X="139.7000" Y="450.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="139.7000" Y="469.7000"/>
    <Corner X="140.3000" Y="469.7000"/>
    <Corner X="140.3000" Y="470.3000"/>
    <Corner X="139.7000" Y="470.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="139.7000" Y="479.7000"/>
    <Corner X="140.3000" Y="479.7000"/>
    <Corner X="140.3000" Y="480.3000"/>
    <Corner X="139.7000" Y="480.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="139.7000" Y="499.7000"/>
    <Corner X="140.3000" Y="499.7000"/>
    <Corner X="140.3000" Y="500.3000"/>
    <Corner X="139.7000" Y="500.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="139.7000" Y="509.7000"/>
    <Corner X="140.3000" Y="509.7000"/>
    <Corner X="140.3000" Y="510.3000"/>
    <Corner X="139.7000" Y="510.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="139.7000" Y="529.7000"/>
    <Corner X="140.3000" Y="529.7000"/>
    <Corner X="140.3000" Y="530.3000"/>
    <Corner X="139.7000" Y="530.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="139.7000" Y="539.7000"/>
    <Corner X="140.3000" Y="539.7000"/>
    <Corner X="140.3000" Y="540.3000"/>
    <Corner X="139.7000" Y="540.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="139.7000" Y="559.7000"/>
    <Corner X="140.3000" Y="559.7000"/>
    <Corner X="140.3000" Y="560.3000"/>
    <Corner X="139.7000" Y="560.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="139.7000" Y="569.7000"/>
    <Corner X="140.3000" Y="569.7000"/>
    <Corner X="140.3000" Y="570.3000"/>
    <Corner X="139.7000" Y="570.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="139.7000" Y="589.7000"/>
    <Corner X="140.3000" Y="589.7000"/>
    <Corner X="140.3000" Y="590.3000"/>
    <Corner X="139.7000" Y="590.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="139.7000" Y="599.7000"/>
    <Corner X="140.3000" Y="599.7000"/>
    <Corner X="140.3000" Y="600.3000"/>
    <Corner X="139.7000" Y="600.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="139.7000" Y="619.7000"/>
    <Corner X="140.3000" Y="619.7000"/>
    <Corner X="140.3000" Y="620.3000"/>
    <Corner X="139.7000" Y="620.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="139.7000" Y="629.7000"/>
    <Corner X="140.3000" Y="629.7000"/>
    <Corner X="140.3000" Y="630.3000"/>
    <Corner X="139.7000" Y="630.3000"/>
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
    <Corner X="149.7000" Y="199.7000"/>
    <Corner X="150.3000" Y="199.7000"/>
    <Corner X="150.3000" Y="200.3000"/>
    <Corner X="149.7000" Y="200.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="149.7000" Y="219.7000"/>
    <Corner X="150.3000" Y="219.7000"/>
    <Corner X="150.3000" Y="220.3000"/>
    <Corner X="149.7000" Y="220.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="149.7000" Y="229.7000"/>
    <Corner X="150.3000" Y="229.7000"/>
    <Corner X="150.3000" Y="230.3000"/>
    <Corner X="149.7000" Y="230.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="149.7000" Y="249.7000"/>
    <Corner X="150.3000" Y="249.7000"/>
    <Corner X="150.3000" Y="250.3000"/>
    <Corner X="149.7000" Y="250.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="149.7000" Y="259.7000"/>
    <Corner X="150.3000" Y="259.7000"/>
    <Corner X="150.3000" Y="260.3000"/>
    <Corner X="149.7000" Y="260.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="149.7000" Y="279.7000"/>
    <Corner X="150.3000" Y="279.7000"/>
    <Corner X="150.3000" Y="280.3000"/>
    <Corner X="149.7000" Y="280.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="149.7000" Y="289.7000"/>
    <Corner X="150.3000" Y="289.7000"/>
    <Corner X="150.3000" Y="290.3000"/>
    <Corner X="149.7000" Y="290.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="149.7000" Y="309.7000"/>
    <Corner X="150.3000" Y="309.7000"/>
    <Corner X="150.3000" Y="310.3000"/>
    <Corner X="149.7000" Y="310.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="149.7000" Y="319.7000"/>
    <Corner X="150.3000" Y="319.7000"/>
    <Corner X="150.3000" Y="320.3000"/>
    <Corner X="149.7000" Y="320.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="149.7000" Y="339.7000"/>
    <Corner X="150.3000" Y="339.7000"/>
    <Corner X="150.3000" Y="340.3000"/>
    <Corner X="149.7000" Y="340.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="149.7000" Y="349.7000"/>
    <Corner X="150.3000" Y="349.7000"/>
    <Corner X="150.3000" Y="350.3000"/>
    <Corner X="149.7000" Y="350.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="149.7000" Y="369.7000"/>
    <Corner X="150.3000" Y="369.7000"/>
    <Corner X="150.3000" Y="370.3000"/>
    <Corner X="149.7000" Y="370.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="149.7000" Y="379.7000"/>
    <Corner X="150.3000" Y="379.7000"/>
    <Corner X="150.3000" Y="380.3000"/>
    <Corner X="149.7000" Y="380.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="149.7000" Y="399.7000"/>
    <Corner X="150.3000" Y="399.7000"/>
    <Corner X="150.3000" Y="400.3000"/>
    <Corner X="149.7000" Y="400.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="149.7000" Y="409.7000"/>
    <Corner X="150.3000" Y="409.7000"/>
    <Corner X="150.3000" Y="410.3000"/>
    <Corner X="149.7000" Y="410.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="149.7000" Y="429.7000"/>
    <Corner X="150.3000" Y="429.7000"/>
    <Corner X="150.3000" Y="430.3000"/>
    <Corner X="149.7000" Y="430.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="149.7000" Y="439.7000"/>
    <Corner X="150.3000" Y="439.7000"/>
    <Corner X="150.3000" Y="440.3000"/>
    <Corner X="149.7000" Y="440.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="149.7000" Y="459.7000"/>
    <Corner X="150.3000" Y="459.7000"/>
    <Corner X="150.3000" Y="460.3000"/>
    <Corner X="149.7000" Y="460.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="149.7000" Y="469.7000"/>
    <Corner X="150.3000" Y="469.7000"/>
    <Corner X="150.3000" Y="470.3000"/>
    <Corner X="149.7000" Y="470.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="149.7000" Y="489.7000"/>
    <Corner X="150.3000" Y="489.7000"/>
    <Corner X="150.3000" Y="490.3000"/>
    <Corner X="149.7000" Y="490.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="149.7000" Y="499.7000"/>
    <Corner X="150.3000" Y="499.7000"/>
    <Corner X="150.3000" Y="500.3000"/>
    <Corner X="149.7000" Y="500.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="149.7000" Y="519.7000"/>
    <Corner X="150.3000" Y="519.7000"/>
    <Corner X="150.3000" Y="520.3000"/>
    <Corner X="149.7000" Y="520.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="149.7000" Y="529.7000"/>
    <Corner X="150.3000" Y="529.7000"/>
    <Corner X="150.3000" Y="530.3000"/>
    <Corner X="149.7000" Y="530.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="149.7000" Y="549.7000"/>
    <Corner X="150.3000" Y="549.7000"/>
    <Corner X="150.3000" Y="550.3000"/>
    <Corner X="149.7000" Y="550.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="149.7000" Y="559.7000"/>
    <Corner X="150.3000" Y="559.7000"/>
    <Corner X="150.3000" Y="560.3000"/>
    <Corner X="149.7000" Y="560.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="149.7000" Y="579.7000"/>
    <Corner X="150.3000" Y="579.7000"/>
    <Corner X="150.3000" Y="580.3000"/>
    <Corner X="149.7000" Y="580.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="149.7000" Y="589.7000"/>
    <Corner X="150.3000" Y="589.7000"/>
    <Corner X="150.3000" Y="590.3000"/>
    <Corner X="149.7000" Y="590.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="149.7000" Y="609.7000"/>
    <Corner X="150.3000" Y="609.7000"/>
    <Corner X="150.3000" Y="610.3000"/>
    <Corner X="149.7000" Y="610.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="149.7000" Y="619.7000"/>
    <Corner X="150.3000" Y="619.7000"/>
    <Corner X="150.3000" Y="620.3000"/>
    <Corner X="149.7000" Y="620.3000"/>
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
    <Corner X="159.7000" Y="209.7000"/>
    <Corner X="160.3000" Y="209.7000"/>
    <Corner X="160.3000" Y="210.3000"/>
    <Corner X="159.7000" Y="210.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="159.7000" Y="219.7000"/>
    <Corner X="160.3000" Y="219.7000"/>
    <Corner X="160.3000" Y="220.3000"/>
    <Corner X="159.7000" Y="220.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="159.7000" Y="239.7000"/>
    <Corner X="160.3000" Y="239.7000"/>
    <Corner X="160.3000" Y="240.3000"/>
    <Corner X="159.7000" Y="240.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="159.7000" Y="249.7000"/>
    <Corner X="160.3000" Y="249.7000"/>
    <Corner X="160.3000" Y="250.3000"/>
    <Corner X="159.7000" Y="250.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="159.7000" Y="269.7000"/>
    <Corner X="160.3000" Y="269.7000"/>
    <Corner X="160.3000" Y="270.3000"/>
    <Corner X="159.7000" Y="270.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="159.7000" Y="279.7000"/>
    <Corner X="160.3000" Y="279.7000"/>
    <Corner X="160.3000" Y="280.3000"/>
    <Corner X="159.7000" Y="280.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="159.7000" Y="299.7000"/>
    <Corner X="160.3000" Y="299.7000"/>
    <Corner X="160.3000" Y="300.3000"/>
    <Corner X="159.7000" Y="300.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="159.7000" Y="309.7000"/>
    <Corner X="160.3000" Y="309.7000"/>
    <Corner X="160.3000" Y="310.3000"/>
    <Corner X="159.7000" Y="310.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="159.7000" Y="329.7000"/>
    <Corner X="160.3000" Y="329.7000"/>
    <Corner X="160.3000" Y="330.3000"/>
    <Corner X="159.7000" Y="330.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="159.7000" Y="339.7000"/>
    <Corner X="160.3000" Y="339.7000"/>
    <Corner X="160.3000" Y="340.3000"/>
    <Corner X="159.7000" Y="340.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="159.7000" Y="359.7000"/>
    <Corner X="160.3000" Y="359.7000"/>
    <Corner X="160.3000" Y="360.3000"/>
    <Corner X="159.7000" Y="360.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="159.7000" Y="369.7000"/>
    <Corner X="160.3000" Y="369.7000"/>
    <Corner X="160.3000" Y="370.3000"/>
    <Corner X="159.7000" Y="370.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="159.7000" Y="389.7000"/>
    <Corner X="160.3000" Y="389.7000"/>
    <Corner X="160.3000" Y="390.3000"/>
    <Corner X="159.7000" Y="390.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="159.7000" Y="399.7000"/>
    <Corner X="160.3000" Y="399.7000"/>
    <Corner X="160.3000" Y="400.3000"/>
    <Corner X="159.7000" Y="400.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="159.7000" Y="419.7000"/>
    <Corner X="160.3000" Y="419.7000"/>
    <Corner X="160.3000" Y="420.3000"/>
    <Corner X="159.7000" Y="420.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="159.7000" Y="429.7000"/>
    <Corner X="160.3000" Y="429.7000"/>
    <Corner X="160.3000" Y="430.3000"/>
    <Corner X="159.7000" Y="430.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="159.7000" Y="449.7000"/>
    <Corner X="160.3000" Y="449.7000"/>
    <Corner X="160.3000" Y="450.3000"/>
    <Corner X="159.7000" Y="450.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="159.7000" Y="459.7000"/>
    <Corner X="160.3000" Y="459.7000"/>
    <Corner X="160.3000" Y="460.3000"/>
    <Corner X="159.7000" Y="460.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="159.7000" Y="479.7000"/>
    <Corner X="160.3000" Y="479.7000"/>
    <Corner X="160.3000" Y="480.3000"/>
    <Corner X="159.7000" Y="480.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="159.7000" Y="489.7000"/>
    <Corner X="160.3000" Y="489.7000"/>
    <Corner X="160.3000" Y="490.3000"/>
    <Corner X="159.7000" Y="490.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="159.7000" Y="509.7000"/>
    <Corner X="160.3000" Y="509.7000"/>
    <Corner X="160.3000" Y="510.3000"/>
    <Corner X="159.7000" Y="510.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="159.7000" Y="519.7000"/>
    <Corner X="160.3000" Y="519.7000"/>
    <Corner X="160.3000" Y="520.3000"/>
    <Corner X="159.7000" Y="520.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="159.7000" Y="539.7000"/>
    <Corner X="160.3000" Y="539.7000"/>
    <Corner X="160.3000" Y="540.3000"/>
    <Corner X="159.7000" Y="540.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="159.7000" Y="549.7000"/>
    <Corner X="160.3000" Y="549.7000"/>
    <Corner X="160.3000" Y="550.3000"/>
    <Corner X="159.7000" Y="550.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="159.7000" Y="569.7000"/>
    <Corner X="160.3000" Y="569.7000"/>
    <Corner X="160.3000" Y="570.3000"/>
    <Corner X="159.7000" Y="570.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="159.7000" Y="579.7000"/>
    <Corner X="160.3000" Y="579.7000"/>
    <Corner X="160.3000" Y="580.3000"/>
    <Corner X="159.7000" Y="580.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="159.7000" Y="599.7000"/>
    <Corner X="160.3000" Y="599.7000"/>
    <Corner X="160.3000" Y="600.3000"/>
    <Corner X="159.7000" Y="600.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="159.7000" Y="609.7000"/>
    <Corner X="160.3000" Y="609.7000"/>
    <Corner X="160.3000" Y="610.3000"/>
    <Corner X="159.7000" Y="610.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="159.7000" Y="629.7000"/>
    <Corner X="160.3000" Y="629.7000"/>
    <Corner X="160.3000" Y="630.3000"/>
    <Corner X="159.7000" Y="630.3000"/>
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
    <Corner X="169.7000" Y="199.7000"/>
    <Corner X="170.3000" Y="199.7000"/>
    <Corner X="170.3000" Y="200.3000"/>
    <Corner X="169.7000" Y="200.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="169.7000" Y="209.7000"/>
    <Corner X="170.3000" Y="209.7000"/>
    <Corner X="170.3000" Y="210.3000"/>
    <Corner X="169.7000" Y="210.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="169.7000" Y="229.7000"/>
    <Corner X="170.3000" Y="229.7000"/>
    <Corner X="170.3000" Y="230.3000"/>
    <Corner X="169.7000" Y="230.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="169.7000" Y="239.7000"/>
    <Corner X="170.3000" Y="239.7000"/>
    <Corner X="170.3000" Y="240.3000"/>
    <Corner X="169.7000" Y="240.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="169.7000" Y="259.7000"/>
    <Corner X="170.3000" Y="259.7000"/>
    <Corner X="170.3000" Y="260.3000"/>
    <Corner X="169.7000" Y="260.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="169.7000" Y="269.7000"/>
    <Corner X="170.3000" Y="269.7000"/>
    <Corner X="170.3000" Y="270.3000"/>
    <Corner X="169.7000" Y="270.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="169.7000" Y="289.7000"/>
    <Corner X="170.3000" Y="289.7000"/>
    <Corner X="170.3000" Y="290.3000"/>
    <Corner X="169.7000" Y="290.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="169.7000" Y="299.7000"/>
    <Corner X="170.3000" Y="299.7000"/>
    <Corner X="170.3000" Y="300.3000"/>
    <Corner X="169.7000" Y="300.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="169.7000" Y="319.7000"/>
    <Corner X="170.3000" Y="319.7000"/>
    <Corner X="170.3000" Y="320.3000"/>
    <Corner X="169.7000" Y="320.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="169.7000" Y="329.7000"/>
    <Corner X="170.3000" Y="329.7000"/>
    <Corner X="170.3000" Y="330.3000"/>
    <Corner X="169.7000" Y="330.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="169.7000" Y="349.7000"/>
    <Corner X="170.3000" Y="349.7000"/>
    <Corner X="170.3000" Y="350.3000"/>
    <Corner X="169.7000" Y="350.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="169.7000" Y="359.7000"/>
    <Corner X="170.3000" Y="359.7000"/>
    <Corner X="170.3000" Y="360.3000"/>
    <Corner X="169.7000" Y="360.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="169.7000" Y="379.7000"/>
    <Corner X="170.3000" Y="379.7000"/>
    <Corner X="170.3000" Y="380.3000"/>
    <Corner X="169.7000" Y="380.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="169.7000" Y="389.7000"/>
    <Corner X="170.3000" Y="389.7000"/>
    <Corner X="170.3000" Y="390.3000"/>
    <Corner X="169.7000" Y="390.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="169.7000" Y="409.7000"/>
    <Corner X="170.3000" Y="409.7000"/>
    <Corner X="170.3000" Y="410.3000"/>
    <Corner X="169.7000" Y="410.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="169.7000" Y="419.7000"/>
    <Corner X="170.3000" Y="419.7000"/>
    <Corner X="170.3000" Y="420.3000"/>
    <Corner X="169.7000" Y="420.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="169.7000" Y="439.7000"/>
    <Corner X="170.3000" Y="439.7000"/>
    <Corner X="170.3000" Y="440.3000"/>
    <Corner X="169.7000" Y="440.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="169.7000" Y="449.7000"/>
    <Corner X="170.3000" Y="449.7000"/>
    <Corner X="170.3000" Y="450.3000"/>
    <Corner X="169.7000" Y="450.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="169.7000" Y="469.7000"/>
    <Corner X="170.3000" Y="469.7000"/>
    <Corner X="170.3000" Y="470.3000"/>
    <Corner X="169.7000" Y="470.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="169.7000" Y="479.7000"/>
    <Corner X="170.3000" Y="479.7000"/>
    <Corner X="170.3000" Y="480.3000"/>
    <Corner X="169.7000" Y="480.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="169.7000" Y="499.7000"/>
    <Corner X="170.3000" Y="499.7000"/>
    <Corner X="170.3000" Y="500.3000"/>
    <Corner X="169.7000" Y="500.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="169.7000" Y="509.7000"/>
    <Corner X="170.3000" Y="509.7000"/>
    <Corner X="170.3000" Y="510.3000"/>
    <Corner X="169.7000" Y="510.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="169.7000" Y="529.7000"/>
    <Corner X="170.3000" Y="529.7000"/>
    <Corner X="170.3000" Y="530.3000"/>
    <Corner X="169.7000" Y="530.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="169.7000" Y="539.7000"/>
    <Corner X="170.3000" Y="539.7000"/>
    <Corner X="170.3000" Y="540.3000"/>
    <Corner X="169.7000" Y="540.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="169.7000" Y="559.7000"/>
    <Corner X="170.3000" Y="559.7000"/>
    <Corner X="170.3000" Y="560.3000"/>
    <Corner X="169.7000" Y="560.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="169.7000" Y="569.7000"/>
    <Corner X="170.3000" Y="569.7000"/>
    <Corner X="170.3000" Y="570.3000"/>
    <Corner X="169.7000" Y="570.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="169.7000" Y="589.7000"/>
    <Corner X="170.3000" Y="589.7000"/>
    <Corner X="170.3000" Y="590.3000"/>
    <Corner X="169.7000" Y="590.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="169.7000" Y="599.7000"/>
    <Corner X="170.3000" Y="599.7000"/>
    <Corner X="170.3000" Y="600.3000"/>
    <Corner X="169.7000" Y="600.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="169.7000" Y="619.7000"/>
    <Corner X="170.3000" Y="619.7000"/>
    <Corner X="170.3000" Y="620.3000"/>
    <Corner X="169.7000" Y="620.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="169.7000" Y="629.7000"/>
    <Corner X="170.3000" Y="629.7000"/>
    <Corner X="170.3000" Y="630.3000"/>
    <Corner X="169.7000" Y="630.3000"/>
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
    <Corner X="179.7000" Y="199.7000"/>
    <Corner X="180.3000" Y="199.7000"/>
    <Corner X="180.3000" Y="200.3000"/>
    <Corner X="179.7000" Y="200.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="179.7000" Y="219.7000"/>
    <Corner X="180.3000" Y="219.7000"/>
    <Corner X="180.3000" Y="220.3000"/>
    <Corner X="179.7000" Y="220.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="179.7000" Y="229.7000"/>
    <Corner X="180.3000" Y="229.7000"/>
    <Corner X="180.3000" Y="230.3000"/>
    <Corner X="179.7000" Y="230.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="179.7000" Y="249.7000"/>
    <Corner X="180.3000" Y="249.7000"/>
    <Corner X="180.3000" Y="250.3000"/>
    <Corner X="179.7000" Y="250.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="179.7000" Y="259.7000"/>
    <Corner X="180.3000" Y="259.7000"/>
    <Corner X="180.3000" Y="260.3000"/>
    <Corner X="179.7000" Y="260.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="179.7000" Y="279.7000"/>
    <Corner X="180.3000" Y="279.7000"/>
    <Corner X="180.3000" Y="280.3000"/>
    <Corner X="179.7000" Y="280.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="179.7000" Y="289.7000"/>
    <Corner X="180.3000" Y="289.7000"/>
    <Corner X="180.3000" Y="290.3000"/>
    <Corner X="179.7000" Y="290.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="179.7000" Y="309.7000"/>
    <Corner X="180.3000" Y="309.7000"/>
    <Corner X="180.3000" Y="310.3000"/>
    <Corner X="179.7000" Y="310.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="179.7000" Y="319.7000"/>
    <Corner X="180.3000" Y="319.7000"/>
    <Corner X="180.3000" Y="320.3000"/>
    <Corner X="179.7000" Y="320.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="179.7000" Y="339.7000"/>
    <Corner X="180.3000" Y="339.7000"/>
    <Corner X="180.3000" Y="340.3000"/>
    <Corner X="179.7000" Y="340.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="179.7000" Y="349.7000"/>
    <Corner X="180.3000" Y="349.7000"/>
    <Corner X="180.3000" Y="350.3000"/>
    <Corner X="179.7000" Y="350.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="179.7000" Y="369.7000"/>
    <Corner X="180.3000" Y="369.7000"/>
    <Corner X="180.3000" Y="370.3000"/>
    <Corner X="179.7000" Y="370.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="179.7000" Y="379.7000"/>
    <Corner X="180.3000" Y="379.7000"/>
    <Corner X="180.3000" Y="380.3000"/>
    <Corner X="179.7000" Y="380.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="179.7000" Y="399.7000"/>
    <Corner X="180.3000" Y="399.7000"/>
    <Corner X="180.3000" Y="400.3000"/>
    <Corner X="179.7000" Y="400.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="179.7000" Y="409.7000"/>
    <Corner X="180.3000" Y="409.7000"/>
    <Corner X="180.3000" Y="410.3000"/>
    <Corner X="179.7000" Y="410.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="179.7000" Y="429.7000"/>
    <Corner X="180.3000" Y="429.7000"/>
    <Corner X="180.3000" Y="430.3000"/>
    <Corner X="179.7000" Y="430.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="179.7000" Y="439.7000"/>
    <Corner X="180.3000" Y="439.7000"/>
    <Corner X="180.3000" Y="440.3000"/>
    <Corner X="179.7000" Y="440.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="179.7000" Y="459.7000"/>
    <Corner X="180.3000" Y="459.7000"/>
    <Corner X="180.3000" Y="460.3000"/>
    <Corner X="179.7000" Y="460.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="179.7000" Y="469.7000"/>
    <Corner X="180.3000" Y="469.7000"/>
    <Corner X="180.3000" Y="470.3000"/>
    <Corner X="179.7000" Y="470.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="179.7000" Y="489.7000"/>
    <Corner X="180.3000" Y="489.7000"/>
    <Corner X="180.3000" Y="490.3000"/>
    <Corner X="179.7000" Y="490.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="179.7000" Y="499.7000"/>
    <Corner X="180.3000" Y="499.7000"/>
    <Corner X="180.3000" Y="500.3000"/>
    <Corner X="179.7000" Y="500.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="179.7000" Y="519.7000"/>
    <Corner X="180.3000" Y="519.7000"/>
    <Corner X="180.3000" Y="520.3000"/>
    <Corner X="179.7000" Y="520.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="179.7000" Y="529.7000"/>
    <Corner X="180.3000" Y="529.7000"/>
    <Corner X="180.3000" Y="530.3000"/>
    <Corner X="179.7000" Y="530.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="179.7000" Y="549.7000"/>
    <Corner X="180.3000" Y="549.7000"/>
    <Corner X="180.3000" Y="550.3000"/>
    <Corner X="179.7000" Y="550.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="179.7000" Y="559.7000"/>
    <Corner X="180.3000" Y="559.7000"/>
    <Corner X="180.3000" Y="560.3000"/>
    <Corner X="179.7000" Y="560.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="179.7000" Y="579.7000"/>
    <Corner X="180.3000" Y="579.7000"/>
    <Corner X="180.3000" Y="580.3000"/>
    <Corner X="179.7000" Y="580.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="179.7000" Y="589.7000"/>
    <Corner X="180.3000" Y="589.7000"/>
    <Corner X="180.3000" Y="590.3000"/>
    <Corner X="179.7000" Y="590.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="179.7000" Y="609.7000"/>
    <Corner X="180.3000" Y="609.7000"/>
    <Corner X="180.3000" Y="610.3000"/>
    <Corner X="179.7000" Y="610.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="179.7000" Y="619.7000"/>
    <Corner X="180.3000" Y="619.7000"/>
    <Corner X="180.3000" Y="620.3000"/>
    <Corner X="179.7000" Y="620.3000"/>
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
    <Corner X="189.7000" Y="209.7000"/>
    <Corner X="190.3000" Y="209.7000"/>
    <Corner X="190.3000" Y="210.3000"/>
    <Corner X="189.7000" Y="210.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="189.7000" Y="219.7000"/>
    <Corner X="190.3000" Y="219.7000"/>
    <Corner X="190.3000" Y="220.3000"/>
    <Corner X="189.7000" Y="220.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="189.7000" Y="239.7000"/>
    <Corner X="190.3000" Y="239.7000"/>
    <Corner X="190.3000" Y="240.3000"/>
    <Corner X="189.7000" Y="240.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="189.7000" Y="249.7000"/>
    <Corner X="190.3000" Y="249.7000"/>
    <Corner X="190.3000" Y="250.3000"/>
    <Corner X="189.7000" Y="250.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="189.7000" Y="269.7000"/>
    <Corner X="190.3000" Y="269.7000"/>
    <Corner X="190.3000" Y="270.3000"/>
    <Corner X="189.7000" Y="270.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="189.7000" Y="279.7000"/>
    <Corner X="190.3000" Y="279.7000"/>
    <Corner X="190.3000" Y="280.3000"/>
    <Corner X="189.7000" Y="280.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="189.7000" Y="299.7000"/>
    <Corner X="190.3000" Y="299.7000"/>
    <Corner X="190.3000" Y="300.3000"/>
    <Corner X="189.7000" Y="300.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="189.7000" Y="309.7000"/>
    <Corner X="190.3000" Y="309.7000"/>
    <Corner X="190.3000" Y="310.3000"/>
    <Corner X="189.7000" Y="310.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="189.7000" Y="329.7000"/>
    <Corner X="190.3000" Y="329.7000"/>
    <Corner X="190.3000" Y="330.3000"/>
    <Corner X="189.7000" Y="330.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="189.7000" Y="339.7000"/>
    <Corner X="190.3000" Y="339.7000"/>
    <Corner X="190.3000" Y="340.3000"/>
    <Corner X="189.7000" Y="340.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="189.7000" Y="359.7000"/>
    <Corner X="190.3000" Y="359.7000"/>
    <Corner X="190.3000" Y="360.3000"/>
    <Corner X="189.7000" Y="360.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="189.7000" Y="369.7000"/>
    <Corner X="190.3000" Y="369.7000"/>
    <Corner X="190.3000" Y="370.3000"/>
    <Corner X="189.7000" Y="370.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="189.7000" Y="389.7000"/>
    <Corner X="190.3000" Y="389.7000"/>
    <Corner X="190.3000" Y="390.3000"/>
    <Corner X="189.7000" Y="390.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="189.7000" Y="399.7000"/>
    <Corner X="190.3000" Y="399.7000"/>
    <Corner X="190.3000" Y="400.3000"/>
    <Corner X="189.7000" Y="400.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="189.7000" Y="419.7000"/>
    <Corner X="190.3000" Y="419.7000"/>
    <Corner X="190.3000" Y="420.3000"/>
    <Corner X="189.7000" Y="420.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="189.7000" Y="429.7000"/>
    <Corner X="190.3000" Y="429.7000"/>
    <Corner X="190.3000" Y="430.3000"/>
    <Corner X="189.7000" Y="430.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="189.7000" Y="449.7000"/>
    <Corner X="190.3000" Y="449.7000"/>
    <Corner X="190.3000" Y="450.3000"/>
    <Corner X="189.7000" Y="450.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="189.7000" Y="459.7000"/>
    <Corner X="190.3000" Y="459.7000"/>
    <Corner X="190.3000" Y="460.3000"/>
    <Corner X="189.7000" Y="460.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="189.7000" Y="479.7000"/>
    <Corner X="190.3000" Y="479.7000"/>
    <Corner X="190.3000" Y="480.3000"/>
    <Corner X="189.7000" Y="480.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="189.7000" Y="489.7000"/>
    <Corner X="190.3000" Y="489.7000"/>
    <Corner X="190.3000" Y="490.3000"/>
    <Corner X="189.7000" Y="490.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="189.7000" Y="509.7000"/>
    <Corner X="190.3000" Y="509.7000"/>
    <Corner X="190.3000" Y="510.3000"/>
    <Corner X="189.7000" Y="510.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="189.7000" Y="519.7000"/>
    <Corner X="190.3000" Y="519.7000"/>
    <Corner X="190.3000" Y="520.3000"/>
    <Corner X="189.7000" Y="520.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="189.7000" Y="539.7000"/>
    <Corner X="190.3000" Y="539.7000"/>
    <Corner X="190.3000" Y="540.3000"/>
    <Corner X="189.7000" Y="540.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="189.7000" Y="549.7000"/>
    <Corner X="190.3000" Y="549.7000"/>
    <Corner X="190.3000" Y="550.3000"/>
    <Corner X="189.7000" Y="550.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="189.7000" Y="569.7000"/>
    <Corner X="190.3000" Y="569.7000"/>
    <Corner X="190.3000" Y="570.3000"/>
    <Corner X="189.7000" Y="570.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="189.7000" Y="579.7000"/>
    <Corner X="190.3000" Y="579.7000"/>
    <Corner X="190.3000" Y="580.3000"/>
    <Corner X="189.7000" Y="580.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="189.7000" Y="599.7000"/>
    <Corner X="190.3000" Y="599.7000"/>
    <Corner X="190.3000" Y="600.3000"/>
    <Corner X="189.7000" Y="600.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="189.7000" Y="609.7000"/>
    <Corner X="190.3000" Y="609.7000"/>
    <Corner X="190.3000" Y="610.3000"/>
    <Corner X="189.7000" Y="610.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="189.7000" Y="629.7000"/>
    <Corner X="190.3000" Y="629.7000"/>
    <Corner X="190.3000" Y="630.3000"/>
    <Corner X="189.7000" Y="630.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="199.7000" Y="19.7000"/>
    <Corner X="200.3000" Y="19.7000"/>
    <Corner X="200.3000" Y="20.3000"/>
    <Corner X="199.7000" Y="20.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="199.7000" Y="29.7000"/>
    <Corner X="200.3000" Y="29.7000"/>
    <Corner X="200.3000" Y="30.3000"/>
    <Corner X="199.7000" Y="30.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="199.7000" Y="49.7000"/>
    <Corner X="200.3000" Y="49.7000"/>
    <Corner X="200.3000" Y="50.3000"/>
    <Corner X="199.7000" Y="50.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="199.7000" Y="59.7000"/>
    <Corner X="200.3000" Y="59.7000"/>
    <Corner X="200.3000" Y="60.3000"/>
    <Corner X="199.7000" Y="60.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="199.7000" Y="79.7000"/>
    <Corner X="200.3000" Y="79.7000"/>
    <Corner X="200.3000" Y="80.3000"/>
    <Corner X="199.7000" Y="80.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="199.7000" Y="89.7000"/>
    <Corner X="200.3000" Y="89.7000"/>
    <Corner X="200.3000" Y="90.3000"/>
    <Corner X="199.7000" Y="90.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="199.7000" Y="109.7000"/>
    <Corner X="200.3000" Y="109.7000"/>
    <Corner X="200.3000" Y="110.3000"/>
    <Corner X="199.7000" Y="110.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="199.7000" Y="119.7000"/>
    <Corner X="200.3000" Y="119.7000"/>
    <Corner X="200.3000" Y="120.3000"/>
    <Corner X="199.7000" Y="120.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="199.7000" Y="139.7000"/>
    <Corner X="200.3000" Y="139.7000"/>
    <Corner X="200.3000" Y="140.3000"/>
    <Corner X="199.7000" Y="140.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="199.7000" Y="149.7000"/>
    <Corner X="200.3000" Y="149.7000"/>
    <Corner X="200.3000" Y="150.3000"/>
    <Corner X="199.7000" Y="150.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="199.7000" Y="169.7000"/>
    <Corner X="200.3000" Y="169.7000"/>
    <Corner X="200.3000" Y="170.3000"/>
    <Corner X="199.7000" Y="170.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="199.7000" Y="179.7000"/>
    <Corner X="200.3000" Y="179.7000"/>
    <Corner X="200.3000" Y="180.3000"/>
    <Corner X="199.7000" Y="180.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="199.7000" Y="199.7000"/>
    <Corner X="200.3000" Y="199.7000"/>
    <Corner X="200.3000" Y="200.3000"/>
    <Corner X="199.7000" Y="200.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="199.7000" Y="209.7000"/>
    <Corner X="200.3000" Y="209.7000"/>
    <Corner X="200.3000" Y="210.3000"/>
    <Corner X="199.7000" Y="210.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="199.7000" Y="229.7000"/>
    <Corner X="200.3000" Y="229.7000"/>
    <Corner X="200.3000" Y="230.3000"/>
    <Corner X="199.7000" Y="230.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="199.7000" Y="239.7000"/>
    <Corner X="200.3000" Y="239.7000"/>
    <Corner X="200.3000" Y="240.3000"/>
    <Corner X="199.7000" Y="240.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="199.7000" Y="259.7000"/>
    <Corner X="200.3000" Y="259.7000"/>
    <Corner X="200.3000" Y="260.3000"/>
    <Corner X="199.7000" Y="260.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="199.7000" Y="269.7000"/>
    <Corner X="200.3000" Y="269.7000"/>
    <Corner X="200.3000" Y="270.3000"/>
    <Corner X="199.7000" Y="270.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="199.7000" Y="289.7000"/>
    <Corner X="200.3000" Y="289.7000"/>
    <Corner X="200.3000" Y="290.3000"/>
    <Corner X="199.7000" Y="290.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="199.7000" Y="299.7000"/>
    <Corner X="200.3000" Y="299.7000"/>
    <Corner X="200.3000" Y="300.3000"/>
    <Corner X="199.7000" Y="300.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="199.7000" Y="319.7000"/>
    <Corner X="200.3000" Y="319.7000"/>
    <Corner X="200.3000" Y="320.3000"/>
    <Corner X="199.7000" Y="320.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="199.7000" Y="329.7000"/>
    <Corner X="200.3000" Y="329.7000"/>
    <Corner X="200.3000" Y="330.3000"/>
    <Corner X="199.7000" Y="330.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="199.7000" Y="349.7000"/>
    <Corner X="200.3000" Y="349.7000"/>
    <Corner X="200.3000" Y="350.3000"/>
    <Corner X="199.7000" Y="350.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="199.7000" Y="359.7000"/>
    <Corner X="200.3000" Y="359.7000"/>
    <Corner X="200.3000" Y="360.3000"/>
    <Corner X="199.7000" Y="360.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="199.7000" Y="379.7000"/>
    <Corner X="200.3000" Y="379.7000"/>
    <Corner X="200.3000" Y="380.3000"/>
    <Corner X="199.7000" Y="380.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="199.7000" Y="389.7000"/>
    <Corner X="200.3000" Y="389.7000"/>
    <Corner X="200.3000" Y="390.3000"/>
    <Corner X="199.7000" Y="390.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="199.7000" Y="409.7000"/>
    <Corner X="200.3000" Y="409.7000"/>
    <Corner X="200.3000" Y="410.3000"/>
    <Corner X="199.7000" Y="410.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="199.7000" Y="419.7000"/>
    <Corner X="200.3000" Y="419.7000"/>
    <Corner X="200.3000" Y="420.3000"/>
    <Corner X="199.7000" Y="420.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="199.7000" Y="439.7000"/>
    <Corner X="200.3000" Y="439.7000"/>
    <Corner X="200.3000" Y="440.3000"/>
    <Corner X="199.7000" Y="440.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="199.7000" Y="449.7000"/>
    <Corner X="200.3000" Y="449.7000"/>
    <Corner X="200.3000" Y="450.3000"/>
    <Corner X="199.7000" Y="450.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="199.7000" Y="469.7000"/>
    <Corner X="200.3000" Y="469.7000"/>
    <Corner X="200.3000" Y="470.3000"/>
    <Corner X="199.7000" Y="470.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="199.7000" Y="479.7000"/>
    <Corner X="200.3000" Y="479.7000"/>
    <Corner X="200.3000" Y="480.3000"/>
    <Corner X="199.7000" Y="480.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="199.7000" Y="499.7000"/>
    <Corner X="200.3000" Y="499.7000"/>
    <Corner X="200.3000" Y="500.3000"/>
    <Corner X="199.7000" Y="500.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="199.7000" Y="509.7000"/>
    <Corner X="200.3000" Y="509.7000"/>
    <Corner X="200.3000" Y="510.3000"/>
    <Corner X="199.7000" Y="510.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="199.7000" Y="529.7000"/>
    <Corner X="200.3000" Y="529.7000"/>
    <Corner X="200.3000" Y="530.3000"/>
    <Corner X="199.7000" Y="530.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="199.7000" Y="539.7000"/>
    <Corner X="200.3000" Y="539.7000"/>
    <Corner X="200.3000" Y="540.3000"/>
    <Corner X="199.7000" Y="540.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="199.7000" Y="559.7000"/>
    <Corner X="200.3000" Y="559.7000"/>
    <Corner X="200.3000" Y="560.3000"/>
    <Corner X="199.7000" Y="560.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="199.7000" Y="569.7000"/>
    <Corner X="200.3000" Y="569.7000"/>
    <Corner X="200.3000" Y="570.3000"/>
    <Corner X="199.7000" Y="570.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="199.7000" Y="589.7000"/>
    <Corner X="200.3000" Y="589.7000"/>
    <Corner X="200.3000" Y="590.3000"/>
    <Corner X="199.7000" Y="590.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="199.7000" Y="599.7000"/>
    <Corner X="200.3000" Y="599.7000"/>
    <Corner X="200.3000" Y="600.3000"/>
    <Corner X="199.7000" Y="600.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="199.7000" Y="619.7000"/>
    <Corner X="200.3000" Y="619.7000"/>
    <Corner X="200.3000" Y="620.3000"/>
    <Corner X="199.7000" Y="620.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="199.7000" Y="629.7000"/>
    <Corner X="200.3000" Y="629.7000"/>
    <Corner X="200.3000" Y="630.3000"/>
    <Corner X="199.7000" Y="630.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="209.7000" Y="9.7000"/>
    <Corner X="210.3000" Y="9.7000"/>
    <Corner X="210.3000" Y="10.3000"/>
    <Corner X="209.7000" Y="10.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="209.7000" Y="19.7000"/>
    <Corner X="210.3000" Y="19.7000"/>
    <Corner X="210.3000" Y="20.3000"/>
    <Corner X="209.7000" Y="20.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="209.7000" Y="39.7000"/>
    <Corner X="210.3000" Y="39.7000"/>
    <Corner X="210.3000" Y="40.3000"/>
    <Corner X="209.7000" Y="40.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="209.7000" Y="49.7000"/>
    <Corner X="210.3000" Y="49.7000"/>
    <Corner X="210.3000" Y="50.3000"/>
    <Corner X="209.7000" Y="50.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="209.7000" Y="69.7000"/>
    <Corner X="210.3000" Y="69.7000"/>
    <Corner X="210.3000" Y="70.3000"/>
    <Corner X="209.7000" Y="70.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="209.7000" Y="79.7000"/>
    <Corner X="210.3000" Y="79.7000"/>
    <Corner X="210.3000" Y="80.3000"/>
    <Corner X="209.7000" Y="80.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="209.7000" Y="99.7000"/>
    <Corner X="210.3000" Y="99.7000"/>
    <Corner X="210.3000" Y="100.3000"/>
    <Corner X="209.7000" Y="100.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="209.7000" Y="109.7000"/>
    <Corner X="210.3000" Y="109.7000"/>
    <Corner X="210.3000" Y="110.3000"/>
    <Corner X="209.7000" Y="110.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="209.7000" Y="129.7000"/>
    <Corner X="210.3000" Y="129.7000"/>
    <Corner X="210.3000" Y="130.3000"/>
    <Corner X="209.7000" Y="130.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="209.7000" Y="139.7000"/>
    <Corner X="210.3000" Y="139.7000"/>
    <Corner X="210.3000" Y="140.3000"/>
    <Corner X="209.7000" Y="140.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="209.7000" Y="159.7000"/>
    <Corner X="210.3000" Y="159.7000"/>
    <Corner X="210.3000" Y="160.3000"/>
    <Corner X="209.7000" Y="160.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="209.7000" Y="169.7000"/>
    <Corner X="210.3000" Y="169.7000"/>
    <Corner X="210.3000" Y="170.3000"/>
    <Corner X="209.7000" Y="170.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="209.7000" Y="189.7000"/>
    <Corner X="210.3000" Y="189.7000"/>
    <Corner X="210.3000" Y="190.3000"/>
    <Corner X="209.7000" Y="190.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="209.7000" Y="199.7000"/>
    <Corner X="210.3000" Y="199.7000"/>
    <Corner X="210.3000" Y="200.3000"/>
    <Corner X="209.7000" Y="200.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="209.7000" Y="219.7000"/>
    <Corner X="210.3000" Y="219.7000"/>
    <Corner X="210.3000" Y="220.3000"/>
    <Corner X="209.7000" Y="220.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="209.7000" Y="229.7000"/>
    <Corner X="210.3000" Y="229.7000"/>
    <Corner X="210.3000" Y="230.3000"/>
    <Corner X="209.7000" Y="230.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="209.7000" Y="249.7000"/>
    <Corner X="210.3000" Y="249.7000"/>
    <Corner X="210.3000" Y="250.3000"/>
    <Corner X="209.7000" Y="250.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="209.7000" Y="259.7000"/>
    <Corner X="210.3000" Y="259.7000"/>
    <Corner X="210.3000" Y="260.3000"/>
    <Corner X="209.7000" Y="260.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="209.7000" Y="279.7000"/>
    <Corner X="210.3000" Y="279.7000"/>
    <Corner X="210.3000" Y="280.3000"/>
    <Corner X="209.7000" Y="280.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="209.7000" Y="289.7000"/>
    <Corner X="210.3000" Y="289.7000"/>
    <Corner X="210.3000" Y="290.3000"/>
    <Corner X="209.7000" Y="290.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="209.7000" Y="309.7000"/>
    <Corner X="210.3000" Y="309.7000"/>
    <Corner X="210.3000" Y="310.3000"/>
    <Corner X="209.7000" Y="310.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="209.7000" Y="319.7000"/>
    <Corner X="210.3000" Y="319.7000"/>
    <Corner X="210.3000" Y="320.3000"/>
    <Corner X="209.7000" Y="320.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="209.7000" Y="339.7000"/>
    <Corner X="210.3000" Y="339.7000"/>
    <Corner X="210.3000" Y="340.3000"/>
    <Corner X="209.7000" Y="340.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="209.7000" Y="349.7000"/>
    <Corner X="210.3000" Y="349.7000"/>
    <Corner X="210.3000" Y="350.3000"/>
    <Corner X="209.7000" Y="350.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="209.7000" Y="369.7000"/>
    <Corner X="210.3000" Y="369.7000"/>
    <Corner X="210.3000" Y="370.3000"/>
    <Corner X="209.7000" Y="370.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="209.7000" Y="379.7000"/>
    <Corner X="210.3000" Y="379.7000"/>
    <Corner X="210.3000" Y="380.3000"/>
    <Corner X="209.7000" Y="380.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="209.7000" Y="399.7000"/>
    <Corner X="210.3000" Y="399.7000"/>
    <Corner X="210.3000" Y="400.3000"/>
    <Corner X="209.7000" Y="400.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="209.7000" Y="409.7000"/>
    <Corner X="210.3000" Y="409.7000"/>
    <Corner X="210.3000" Y="410.3000"/>
    <Corner X="209.7000" Y="410.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="209.7000" Y="429.7000"/>
    <Corner X="210.3000" Y="429.7000"/>
    <Corner X="210.3000" Y="430.3000"/>
    <Corner X="209.7000" Y="430.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="209.7000" Y="439.7000"/>
    <Corner X="210.3000" Y="439.7000"/>
    <Corner X="210.3000" Y="440.3000"/>
    <Corner X="209.7000" Y="440.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="209.7000" Y="459.7000"/>
    <Corner X="210.3000" Y="459.7000"/>
    <Corner X="210.3000" Y="460.3000"/>
    <Corner X="209.7000" Y="460.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="209.7000" Y="469.7000"/>
    <Corner X="210.3000" Y="469.7000"/>
    <Corner X="210.3000" Y="470.3000"/>
    <Corner X="209.7000" Y="470.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="209.7000" Y="489.7000"/>
    <Corner X="210.3000" Y="489.7000"/>
    <Corner X="210.3000" Y="490.3000"/>
    <Corner X="209.7000" Y="490.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="209.7000" Y="499.7000"/>
    <Corner X="210.3000" Y="499.7000"/>
    <Corner X="210.3000" Y="500.3000"/>
    <Corner X="209.7000" Y="500.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="209.7000" Y="519.7000"/>
    <Corner X="210.3000" Y="519.7000"/>
    <Corner X="210.3000" Y="520.3000"/>
    <Corner X="209.7000" Y="520.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="209.7000" Y="529.7000"/>
    <Corner X="210.3000" Y="529.7000"/>
    <Corner X="210.3000" Y="530.3000"/>
    <Corner X="209.7000" Y="530.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="209.7000" Y="549.7000"/>
    <Corner X="210.3000" Y="549.7000"/>
    <Corner X="210.3000" Y="550.3000"/>
    <Corner X="209.7000" Y="550.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="209.7000" Y="559.7000"/>
    <Corner X="210.3000" Y="559.7000"/>
    <Corner X="210.3000" Y="560.3000"/>
    <Corner X="209.7000" Y="560.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="209.7000" Y="579.7000"/>
    <Corner X="210.3000" Y="579.7000"/>
    <Corner X="210.3000" Y="580.3000"/>
    <Corner X="209.7000" Y="580.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="209.7000" Y="589.7000"/>
    <Corner X="210.3000" Y="589.7000"/>
    <Corner X="210.3000" Y="590.3000"/>
    <Corner X="209.7000" Y="590.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="209.7000" Y="609.7000"/>
    <Corner X="210.3000" Y="609.7000"/>
    <Corner X="210.3000" Y="610.3000"/>
    <Corner X="209.7000" Y="610.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="209.7000" Y="619.7000"/>
    <Corner X="210.3000" Y="619.7000"/>
    <Corner X="210.3000" Y="620.3000"/>
    <Corner X="209.7000" Y="620.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="219.7000" Y="9.7000"/>
    <Corner X="220.3000" Y="9.7000"/>
    <Corner X="220.3000" Y="10.3000"/>
    <Corner X="219.7000" Y="10.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="219.7000" Y="29.7000"/>
    <Corner X="220.3000" Y="29.7000"/>
    <Corner X="220.3000" Y="30.3000"/>
    <Corner X="219.7000" Y="30.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="219.7000" Y="39.7000"/>
    <Corner X="220.3000" Y="39.7000"/>
    <Corner X="220.3000" Y="40.3000"/>
    <Corner X="219.7000" Y="40.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="219.7000" Y="59.7000"/>
    <Corner X="220.3000" Y="59.7000"/>
    <Corner X="220.3000" Y="60.3000"/>
    <Corner X="219.7000" Y="60.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="219.7000" Y="69.7000"/>
    <Corner X="220.3000" Y="69.7000"/>
    <Corner X="220.3000" Y="70.3000"/>
    <Corner X="219.7000" Y="70.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="219.7000" Y="89.7000"/>
    <Corner X="220.3000" Y="89.7000"/>
    <Corner X="220.3000" Y="90.3000"/>
    <Corner X="219.7000" Y="90.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="219.7000" Y="99.7000"/>
    <Corner X="220.3000" Y="99.7000"/>
    <Corner X="220.3000" Y="100.3000"/>
    <Corner X="219.7000" Y="100.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="219.7000" Y="119.7000"/>
    <Corner X="220.3000" Y="119.7000"/>
    <Corner X="220.3000" Y="120.3000"/>
    <Corner X="219.7000" Y="120.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="219.7000" Y="129.7000"/>
    <Corner X="220.3000" Y="129.7000"/>
    <Corner X="220.3000" Y="130.3000"/>
    <Corner X="219.7000" Y="130.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="219.7000" Y="149.7000"/>
    <Corner X="220.3000" Y="149.7000"/>
    <Corner X="220.3000" Y="150.3000"/>
    <Corner X="219.7000" Y="150.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="219.7000" Y="159.7000"/>
    <Corner X="220.3000" Y="159.7000"/>
    <Corner X="220.3000" Y="160.3000"/>
    <Corner X="219.7000" Y="160.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="219.7000" Y="179.7000"/>
    <Corner X="220.3000" Y="179.7000"/>
    <Corner X="220.3000" Y="180.3000"/>
    <Corner X="219.7000" Y="180.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="219.7000" Y="189.7000"/>
    <Corner X="220.3000" Y="189.7000"/>
    <Corner X="220.3000" Y="190.3000"/>
    <Corner X="219.7000" Y="190.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="219.7000" Y="209.7000"/>
    <Corner X="220.3000" Y="209.7000"/>
    <Corner X="220.3000" Y="210.3000"/>
    <Corner X="219.7000" Y="210.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="219.7000" Y="219.7000"/>
    <Corner X="220.3000" Y="219.7000"/>
    <Corner X="220.3000" Y="220.3000"/>
    <Corner X="219.7000" Y="220.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="219.7000" Y="239.7000"/>
    <Corner X="220.3000" Y="239.7000"/>
    <Corner X="220.3000" Y="240.3000"/>
    <Corner X="219.7000" Y="240.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="219.7000" Y="249.7000"/>
    <Corner X="220.3000" Y="249.7000"/>
    <Corner X="220.3000" Y="250.3000"/>
    <Corner X="219.7000" Y="250.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="219.7000" Y="269.7000"/>
    <Corner X="220.3000" Y="269.7000"/>
    <Corner X="220.3000" Y="270.3000"/>
    <Corner X="219.7000" Y="270.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="219.7000" Y="279.7000"/>
    <Corner X="220.3000" Y="279.7000"/>
    <Corner X="220.3000" Y="280.3000"/>
    <Corner X="219.7000" Y="280.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="219.7000" Y="299.7000"/>
    <Corner X="220.3000" Y="299.7000"/>
    <Corner X="220.3000" Y="300.3000"/>
    <Corner X="219.7000" Y="300.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="219.7000" Y="309.7000"/>
    <Corner X="220.3000" Y="309.7000"/>
    <Corner X="220.3000" Y="310.3000"/>
    <Corner X="219.7000" Y="310.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="219.7000" Y="329.7000"/>
    <Corner X="220.3000" Y="329.7000"/>
    <Corner X="220.3000" Y="330.3000"/>
    <Corner X="219.7000" Y="330.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="219.7000" Y="339.7000"/>
    <Corner X="220.3000" Y="339.7000"/>
    <Corner X="220.3000" Y="340.3000"/>
    <Corner X="219.7000" Y="340.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="219.7000" Y="359.7000"/>
    <Corner X="220.3000" Y="359.7000"/>
    <Corner X="220.3000" Y="360.3000"/>
    <Corner X="219.7000" Y="360.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="219.7000" Y="369.7000"/>
    <Corner X="220.3000" Y="369.7000"/>
    <Corner X="220.3000" Y="370.3000"/>
    <Corner X="219.7000" Y="370.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="219.7000" Y="389.7000"/>
    <Corner X="220.3000" Y="389.7000"/>
    <Corner X="220.3000" Y="390.3000"/>
    <Corner X="219.7000" Y="390.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="219.7000" Y="399.7000"/>
    <Corner X="220.3000" Y="399.7000"/>
    <Corner X="220.3000" Y="400.3000"/>
    <Corner X="219.7000" Y="400.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="219.7000" Y="419.7000"/>
    <Corner X="220.3000" Y="419.7000"/>
    <Corner X="220.3000" Y="420.3000"/>
    <Corner X="219.7000" Y="420.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="219.7000" Y="429.7000"/>
    <Corner X="220.3000" Y="429.7000"/>
    <Corner X="220.3000" Y="430.3000"/>
    <Corner X="219.7000" Y="430.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="219.7000" Y="449.7000"/>
    <Corner X="220.3000" Y="449.7000"/>
    <Corner X="220.3000" Y="450.3000"/>
    <Corner X="219.7000" Y="450.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="219.7000" Y="459.7000"/>
    <Corner X="220.3000" Y="459.7000"/>
    <Corner X="220.3000" Y="460.3000"/>
    <Corner X="219.7000" Y="460.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="219.7000" Y="479.7000"/>
    <Corner X="220.3000" Y="479.7000"/>
    <Corner X="220.3000" Y="480.3000"/>
    <Corner X="219.7000" Y="480.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="219.7000" Y="489.7000"/>
    <Corner X="220.3000" Y="489.7000"/>
    <Corner X="220.3000" Y="490.3000"/>
    <Corner X="219.7000" Y="490.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="219.7000" Y="509.7000"/>
    <Corner X="220.3000" Y="509.7000"/>
    <Corner X="220.3000" Y="510.3000"/>
    <Corner X="219.7000" Y="510.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="219.7000" Y="519.7000"/>
    <Corner X="220.3000" Y="519.7000"/>
    <Corner X="220.3000" Y="520.3000"/>
    <Corner X="219.7000" Y="520.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="219.7000" Y="539.7000"/>
    <Corner X="220.3000" Y="539.7000"/>
    <Corner X="220.3000" Y="540.3000"/>
    <Corner X="219.7000" Y="540.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="219.7000" Y="549.7000"/>
    <Corner X="220.3000" Y="549.7000"/>
    <Corner X="220.3000" Y="550.3000"/>
    <Corner X="219.7000" Y="550.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="219.7000" Y="569.7000"/>
    <Corner X="220.3000" Y="569.7000"/>
    <Corner X="220.3000" Y="570.3000"/>
    <Corner X="219.7000" Y="570.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="219.7000" Y="579.7000"/>
    <Corner X="220.3000" Y="579.7000"/>
    <Corner X="220.3000" Y="580.3000"/>
    <Corner X="219.7000" Y="580.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="219.7000" Y="599.7000"/>
    <Corner X="220.3000" Y="599.7000"/>
    <Corner X="220.3000" Y="600.3000"/>
    <Corner X="219.7000" Y="600.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="219.7000" Y="609.7000"/>
    <Corner X="220.3000" Y="609.7000"/>
    <Corner X="220.3000" Y="610.3000"/>
    <Corner X="219.7000" Y="610.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="219.7000" Y="629.7000"/>
    <Corner X="220.3000" Y="629.7000"/>
    <Corner X="220.3000" Y="630.3000"/>
    <Corner X="219.7000" Y="630.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="229.7000" Y="19.7000"/>
    <Corner X="230.3000" Y="19.7000"/>
    <Corner X="230.3000" Y="20.3000"/>
    <Corner X="229.7000" Y="20.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="229.7000" Y="29.7000"/>
    <Corner X="230.3000" Y="29.7000"/>
    <Corner X="230.3000" Y="30.3000"/>
    <Corner X="229.7000" Y="30.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="229.7000" Y="49.7000"/>
    <Corner X="230.3000" Y="49.7000"/>
    <Corner X="230.3000" Y="50.3000"/>
    <Corner X="229.7000" Y="50.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="229.7000" Y="59.7000"/>
    <Corner X="230.3000" Y="59.7000"/>
    <Corner X="230.3000" Y="60.3000"/>
    <Corner X="229.7000" Y="60.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="229.7000" Y="79.7000"/>
    <Corner X="230.3000" Y="79.7000"/>
    <Corner X="230.3000" Y="80.3000"/>
    <Corner X="229.7000" Y="80.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="229.7000" Y="89.7000"/>
    <Corner X="230.3000" Y="89.7000"/>
    <Corner X="230.3000" Y="90.3000"/>
    <Corner X="229.7000" Y="90.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="229.7000" Y="109.7000"/>
    <Corner X="230.3000" Y="109.7000"/>
    <Corner X="230.3000" Y="110.3000"/>
    <Corner X="229.7000" Y="110.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="229.7000" Y="119.7000"/>
    <Corner X="230.3000" Y="119.7000"/>
    <Corner X="230.3000" Y="120.3000"/>
    <Corner X="229.7000" Y="120.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="229.7000" Y="139.7000"/>
    <Corner X="230.3000" Y="139.7000"/>
    <Corner X="230.3000" Y="140.3000"/>
    <Corner X="229.7000" Y="140.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="229.7000" Y="149.7000"/>
    <Corner X="230.3000" Y="149.7000"/>
    <Corner X="230.3000" Y="150.3000"/>
    <Corner X="229.7000" Y="150.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="229.7000" Y="169.7000"/>
    <Corner X="230.3000" Y="169.7000"/>
    <Corner X="230.3000" Y="170.3000"/>
    <Corner X="229.7000" Y="170.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="229.7000" Y="179.7000"/>
    <Corner X="230.3000" Y="179.7000"/>
    <Corner X="230.3000" Y="180.3000"/>
    <Corner X="229.7000" Y="180.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="229.7000" Y="199.7000"/>
    <Corner X="230.3000" Y="199.7000"/>
    <Corner X="230.3000" Y="200.3000"/>
    <Corner X="229.7000" Y="200.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="229.7000" Y="209.7000"/>
    <Corner X="230.3000" Y="209.7000"/>
    <Corner X="230.3000" Y="210.3000"/>
    <Corner X="229.7000" Y="210.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="229.7000" Y="229.7000"/>
    <Corner X="230.3000" Y="229.7000"/>
    <Corner X="230.3000" Y="230.3000"/>
    <Corner X="229.7000" Y="230.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="229.7000" Y="239.7000"/>
    <Corner X="230.3000" Y="239.7000"/>
    <Corner X="230.3000" Y="240.3000"/>
    <Corner X="229.7000" Y="240.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="229.7000" Y="259.7000"/>
    <Corner X="230.3000" Y="259.7000"/>
    <Corner X="230.3000" Y="260.3000"/>
    <Corner X="229.7000" Y="260.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="229.7000" Y="269.7000"/>
    <Corner X="230.3000" Y="269.7000"/>
    <Corner X="230.3000" Y="270.3000"/>
    <Corner X="229.7000" Y="270.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="229.7000" Y="289.7000"/>
    <Corner X="230.3000" Y="289.7000"/>
    <Corner X="230.3000" Y="290.3000"/>
    <Corner X="229.7000" Y="290.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="229.7000" Y="299.7000"/>
    <Corner X="230.3000" Y="299.7000"/>
    <Corner X="230.3000" Y="300.3000"/>
    <Corner X="229.7000" Y="300.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="229.7000" Y="319.7000"/>
    <Corner X="230.3000" Y="319.7000"/>
    <Corner X="230.3000" Y="320.3000"/>
    <Corner X="229.7000" Y="320.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="229.7000" Y="329.7000"/>
    <Corner X="230.3000" Y="329.7000"/>
    <Corner X="230.3000" Y="330.3000"/>
    <Corner X="229.7000" Y="330.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="229.7000" Y="349.7000"/>
    <Corner X="230.3000" Y="349.7000"/>
    <Corner X="230.3000" Y="350.3000"/>
    <Corner X="229.7000" Y="350.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="229.7000" Y="359.7000"/>
    <Corner X="230.3000" Y="359.7000"/>
    <Corner X="230.3000" Y="360.3000"/>
    <Corner X="229.7000" Y="360.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="229.7000" Y="379.7000"/>
    <Corner X="230.3000" Y="379.7000"/>
    <Corner X="230.3000" Y="380.3000"/>
    <Corner X="229.7000" Y="380.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="229.7000" Y="389.7000"/>
    <Corner X="230.3000" Y="389.7000"/>
    <Corner X="230.3000" Y="390.3000"/>
    <Corner X="229.7000" Y="390.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="229.7000" Y="409.7000"/>
    <Corner X="230.3000" Y="409.7000"/>
    <Corner X="230.3000" Y="410.3000"/>
    <Corner X="229.7000" Y="410.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="229.7000" Y="419.7000"/>
    <Corner X="230.3000" Y="419.7000"/>
    <Corner X="230.3000" Y="420.3000"/>
    <Corner X="229.7000" Y="420.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="229.7000" Y="439.7000"/>
    <Corner X="230.3000" Y="439.7000"/>
    <Corner X="230.3000" Y="440.3000"/>
    <Corner X="229.7000" Y="440.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="229.7000" Y="449.7000"/>
    <Corner X="230.3000" Y="449.7000"/>
    <Corner X="230.3000" Y="450.3000"/>
    <Corner X="229.7000" Y="450.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="229.7000" Y="469.7000"/>
    <Corner X="230.3000" Y="469.7000"/>
    <Corner X="230.3000" Y="470.3000"/>
    <Corner X="229.7000" Y="470.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="229.7000" Y="479.7000"/>
    <Corner X="230.3000" Y="479.7000"/>
    <Corner X="230.3000" Y="480.3000"/>
    <Corner X="229.7000" Y="480.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="229.7000" Y="499.7000"/>
    <Corner X="230.3000" Y="499.7000"/>
    <Corner X="230.3000" Y="500.3000"/>
    <Corner X="229.7000" Y="500.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="229.7000" Y="509.7000"/>
    <Corner X="230.3000" Y="509.7000"/>
    <Corner X="230.3000" Y="510.3000"/>
    <Corner X="229.7000" Y="510.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="229.7000" Y="529.7000"/>
    <Corner X="230.3000" Y="529.7000"/>
    <Corner X="230.3000" Y="530.3000"/>
    <Corner X="229.7000" Y="530.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="229.7000" Y="539.7000"/>
    <Corner X="230.3000" Y="539.7000"/>
    <Corner X="230.3000" Y="540.3000"/>
    <Corner X="229.7000" Y="540.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="229.7000" Y="559.7000"/>
    <Corner X="230.3000" Y="559.7000"/>
    <Corner X="230.3000" Y="560.3000"/>
    <Corner X="229.7000" Y="560.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="229.7000" Y="569.7000"/>
    <Corner X="230.3000" Y="569.7000"/>
    <Corner X="230.3000" Y="570.3000"/>
    <Corner X="229.7000" Y="570.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="229.7000" Y="589.7000"/>
    <Corner X="230.3000" Y="589.7000"/>
    <Corner X="230.3000" Y="590.3000"/>
    <Corner X="229.7000" Y="590.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="229.7000" Y="599.7000"/>
    <Corner X="230.3000" Y="599.7000"/>
    <Corner X="230.3000" Y="600.3000"/>
    <Corner X="229.7000" Y="600.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="229.7000" Y="619.7000"/>
    <Corner X="230.3000" Y="619.7000"/>
    <Corner X="230.3000" Y="620.3000"/>
    <Corner X="229.7000" Y="620.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="229.7000" Y="629.7000"/>
    <Corner X="230.3000" Y="629.7000"/>
    <Corner X="230.3000" Y="630.3000"/>
    <Corner X="229.7000" Y="630.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="239.7000" Y="9.7000"/>
    <Corner X="240.3000" Y="9.7000"/>
    <Corner X="240.3000" Y="10.3000"/>
    <Corner X="239.7000" Y="10.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="239.7000" Y="19.7000"/>
    <Corner X="240.3000" Y="19.7000"/>
    <Corner X="240.3000" Y="20.3000"/>
    <Corner X="239.7000" Y="20.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="239.7000" Y="39.7000"/>
    <Corner X="240.3000" Y="39.7000"/>
    <Corner X="240.3000" Y="40.3000"/>
    <Corner X="239.7000" Y="40.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="239.7000" Y="49.7000"/>
    <Corner X="240.3000" Y="49.7000"/>
    <Corner X="240.3000" Y="50.3000"/>
    <Corner X="239.7000" Y="50.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="239.7000" Y="69.7000"/>
    <Corner X="240.3000" Y="69.7000"/>
    <Corner X="240.3000" Y="70.3000"/>
    <Corner X="239.7000" Y="70.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="239.7000" Y="79.7000"/>
    <Corner X="240.3000" Y="79.7000"/>
    <Corner X="240.3000" Y="80.3000"/>
    <Corner X="239.7000" Y="80.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="239.7000" Y="99.7000"/>
    <Corner X="240.3000" Y="99.7000"/>
    <Corner X="240.3000" Y="100.3000"/>
    <Corner X="239.7000" Y="100.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="239.7000" Y="109.7000"/>
    <Corner X="240.3000" Y="109.7000"/>
    <Corner X="240.3000" Y="110.3000"/>
    <Corner X="239.7000" Y="110.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="239.7000" Y="129.7000"/>
    <Corner X="240.3000" Y="129.7000"/>
    <Corner X="240.3000" Y="130.3000"/>
    <Corner X="239.7000" Y="130.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="239.7000" Y="139.7000"/>
    <Corner X="240.3000" Y="139.7000"/>
    <Corner X="240.3000" Y="140.3000"/>
    <Corner X="239.7000" Y="140.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="239.7000" Y="159.7000"/>
    <Corner X="240.3000" Y="159.7000"/>
    <Corner X="240.3000" Y="160.3000"/>
    <Corner X="239.7000" Y="160.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="239.7000" Y="169.7000"/>
    <Corner X="240.3000" Y="169.7000"/>
    <Corner X="240.3000" Y="170.3000"/>
    <Corner X="239.7000" Y="170.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="239.7000" Y="189.7000"/>
    <Corner X="240.3000" Y="189.7000"/>
    <Corner X="240.3000" Y="190.3000"/>
    <Corner X="239.7000" Y="190.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="239.7000" Y="199.7000"/>
    <Corner X="240.3000" Y="199.7000"/>
    <Corner X="240.3000" Y="200.3000"/>
    <Corner X="239.7000" Y="200.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="239.7000" Y="219.7000"/>
    <Corner X="240.3000" Y="219.7000"/>
    <Corner X="240.3000" Y="220.3000"/>
    <Corner X="239.7000" Y="220.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="239.7000" Y="229.7000"/>
    <Corner X="240.3000" Y="229.7000"/>
    <Corner X="240.3000" Y="230.3000"/>
    <Corner X="239.7000" Y="230.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="239.7000" Y="249.7000"/>
    <Corner X="240.3000" Y="249.7000"/>
    <Corner X="240.3000" Y="250.3000"/>
    <Corner X="239.7000" Y="250.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="239.7000" Y="259.7000"/>
    <Corner X="240.3000" Y="259.7000"/>
    <Corner X="240.3000" Y="260.3000"/>
    <Corner X="239.7000" Y="260.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="239.7000" Y="279.7000"/>
    <Corner X="240.3000" Y="279.7000"/>
    <Corner X="240.3000" Y="280.3000"/>
    <Corner X="239.7000" Y="280.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="239.7000" Y="289.7000"/>
    <Corner X="240.3000" Y="289.7000"/>
    <Corner X="240.3000" Y="290.3000"/>
    <Corner X="239.7000" Y="290.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="239.7000" Y="309.7000"/>
    <Corner X="240.3000" Y="309.7000"/>
    <Corner X="240.3000" Y="310.3000"/>
    <Corner X="239.7000" Y="310.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="239.7000" Y="319.7000"/>
    <Corner X="240.3000" Y="319.7000"/>
    <Corner X="240.3000" Y="320.3000"/>
    <Corner X="239.7000" Y="320.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="239.7000" Y="339.7000"/>
    <Corner X="240.3000" Y="339.7000"/>
    <Corner X="240.3000" Y="340.3000"/>
    <Corner X="239.7000" Y="340.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="239.7000" Y="349.7000"/>
    <Corner X="240.3000" Y="349.7000"/>
    <Corner X="240.3000" Y="350.3000"/>
    <Corner X="239.7000" Y="350.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="239.7000" Y="369.7000"/>
    <Corner X="240.3000" Y="369.7000"/>
    <Corner X="240.3000" Y="370.3000"/>
    <Corner X="239.7000" Y="370.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="239.7000" Y="379.7000"/>
    <Corner X="240.3000" Y="379.7000"/>
    <Corner X="240.3000" Y="380.3000"/>
    <Corner X="239.7000" Y="380.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="239.7000" Y="399.7000"/>
    <Corner X="240.3000" Y="399.7000"/>
    <Corner X="240.3000" Y="400.3000"/>
    <Corner X="239.7000" Y="400.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="239.7000" Y="409.7000"/>
    <Corner X="240.3000" Y="409.7000"/>
    <Corner X="240.3000" Y="410.3000"/>
    <Corner X="239.7000" Y="410.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="239.7000" Y="429.7000"/>
    <Corner X="240.3000" Y="429.7000"/>
    <Corner X="240.3000" Y="430.3000"/>
    <Corner X="239.7000" Y="430.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="239.7000" Y="439.7000"/>
    <Corner X="240.3000" Y="439.7000"/>
    <Corner X="240.3000" Y="440.3000"/>
    <Corner X="239.7000" Y="440.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="239.7000" Y="459.7000"/>
    <Corner X="240.3000" Y="459.7000"/>
    <Corner X="240.3000" Y="460.3000"/>
    <Corner X="239.7000" Y="460.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="239.7000" Y="469.7000"/>
    <Corner X="240.3000" Y="469.7000"/>
    <Corner X="240.3000" Y="470.3000"/>
    <Corner X="239.7000" Y="470.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="239.7000" Y="489.7000"/>
    <Corner X="240.3000" Y="489.7000"/>
    <Corner X="240.3000" Y="490.3000"/>
    <Corner X="239.7000" Y="490.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="239.7000" Y="499.7000"/>
    <Corner X="240.3000" Y="499.7000"/>
    <Corner X="240.3000" Y="500.3000"/>
    <Corner X="239.7000" Y="500.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="239.7000" Y="519.7000"/>
    <Corner X="240.3000" Y="519.7000"/>
    <Corner X="240.3000" Y="520.3000"/>
    <Corner X="239.7000" Y="520.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="239.7000" Y="529.7000"/>
    <Corner X="240.3000" Y="529.7000"/>
    <Corner X="240.3000" Y="530.3000"/>
    <Corner X="239.7000" Y="530.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="239.7000" Y="549.7000"/>
    <Corner X="240.3000" Y="549.7000"/>
    <Corner X="240.3000" Y="550.3000"/>
    <Corner X="239.7000" Y="550.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="239.7000" Y="559.7000"/>
    <Corner X="240.3000" Y="559.7000"/>
    <Corner X="240.3000" Y="560.3000"/>
    <Corner X="239.7000" Y="560.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="239.7000" Y="579.7000"/>
    <Corner X="240.3000" Y="579.7000"/>
    <Corner X="240.3000" Y="580.3000"/>
    <Corner X="239.7000" Y="580.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="239.7000" Y="589.7000"/>
    <Corner X="240.3000" Y="589.7000"/>
    <Corner X="240.3000" Y="590.3000"/>
    <Corner X="239.7000" Y="590.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="239.7000" Y="609.7000"/>
    <Corner X="240.3000" Y="609.7000"/>
    <Corner X="240.3000" Y="610.3000"/>
    <Corner X="239.7000" Y="610.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="239.7000" Y="619.7000"/>
    <Corner X="240.3000" Y="619.7000"/>
    <Corner X="240.3000" Y="620.3000"/>
    <Corner X="239.7000" Y="620.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="249.7000" Y="9.7000"/>
    <Corner X="250.3000" Y="9.7000"/>
    <Corner X="250.3000" Y="10.3000"/>
    <Corner X="249.7000" Y="10.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="249.7000" Y="29.7000"/>
    <Corner X="250.3000" Y="29.7000"/>
    <Corner X="250.3000" Y="30.3000"/>
    <Corner X="249.7000" Y="30.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="249.7000" Y="39.7000"/>
    <Corner X="250.3000" Y="39.7000"/>
    <Corner X="250.3000" Y="40.3000"/>
    <Corner X="249.7000" Y="40.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="249.7000" Y="59.7000"/>
    <Corner X="250.3000" Y="59.7000"/>
    <Corner X="250.3000" Y="60.3000"/>
    <Corner X="249.7000" Y="60.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="249.7000" Y="69.7000"/>
    <Corner X="250.3000" Y="69.7000"/>
    <Corner X="250.3000" Y="70.3000"/>
    <Corner X="249.7000" Y="70.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="249.7000" Y="89.7000"/>
    <Corner X="250.3000" Y="89.7000"/>
    <Corner X="250.3000" Y="90.3000"/>
    <Corner X="249.7000" Y="90.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="249.7000" Y="99.7000"/>
    <Corner X="250.3000" Y="99.7000"/>
    <Corner X="250.3000" Y="100.3000"/>
    <Corner X="249.7000" Y="100.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="249.7000" Y="119.7000"/>
    <Corner X="250.3000" Y="119.7000"/>
    <Corner X="250.3000" Y="120.3000"/>
    <Corner X="249.7000" Y="120.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="249.7000" Y="129.7000"/>
    <Corner X="250.3000" Y="129.7000"/>
    <Corner X="250.3000" Y="130.3000"/>
    <Corner X="249.7000" Y="130.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="249.7000" Y="149.7000"/>
    <Corner X="250.3000" Y="149.7000"/>
    <Corner X="250.3000" Y="150.3000"/>
    <Corner X="249.7000" Y="150.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="249.7000" Y="159.7000"/>
    <Corner X="250.3000" Y="159.7000"/>
    <Corner X="250.3000" Y="160.3000"/>
    <Corner X="249.7000" Y="160.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="249.7000" Y="179.7000"/>
    <Corner X="250.3000" Y="179.7000"/>
    <Corner X="250.3000" Y="180.3000"/>
    <Corner X="249.7000" Y="180.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="249.7000" Y="189.7000"/>
    <Corner X="250.3000" Y="189.7000"/>
    <Corner X="250.3000" Y="190.3000"/>
    <Corner X="249.7000" Y="190.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="249.7000" Y="209.7000"/>
    <Corner X="250.3000" Y="209.7000"/>
    <Corner X="250.3000" Y="210.3000"/>
    <Corner X="249.7000" Y="210.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="249.7000" Y="219.7000"/>
    <Corner X="250.3000" Y="219.7000"/>
    <Corner X="250.3000" Y="220.3000"/>
    <Corner X="249.7000" Y="220.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="249.7000" Y="239.7000"/>
    <Corner X="250.3000" Y="239.7000"/>
    <Corner X="250.3000" Y="240.3000"/>
    <Corner X="249.7000" Y="240.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="249.7000" Y="249.7000"/>
    <Corner X="250.3000" Y="249.7000"/>
    <Corner X="250.3000" Y="250.3000"/>
    <Corner X="249.7000" Y="250.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="249.7000" Y="269.7000"/>
    <Corner X="250.3000" Y="269.7000"/>
    <Corner X="250.3000" Y="270.3000"/>
    <Corner X="249.7000" Y="270.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="249.7000" Y="279.7000"/>
    <Corner X="250.3000" Y="279.7000"/>
    <Corner X="250.3000" Y="280.3000"/>
    <Corner X="249.7000" Y="280.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="249.7000" Y="299.7000"/>
    <Corner X="250.3000" Y="299.7000"/>
    <Corner X="250.3000" Y="300.3000"/>
    <Corner X="249.7000" Y="300.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="249.7000" Y="309.7000"/>
    <Corner X="250.3000" Y="309.7000"/>
    <Corner X="250.3000" Y="310.3000"/>
    <Corner X="249.7000" Y="310.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="249.7000" Y="329.7000"/>
    <Corner X="250.3000" Y="329.7000"/>
    <Corner X="250.3000" Y="330.3000"/>
    <Corner X="249.7000" Y="330.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="249.7000" Y="339.7000"/>
    <Corner X="250.3000" Y="339.7000"/>
    <Corner X="250.3000" Y="340.3000"/>
    <Corner X="249.7000" Y="340.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="249.7000" Y="359.7000"/>
    <Corner X="250.3000" Y="359.7000"/>
    <Corner X="250.3000" Y="360.3000"/>
    <Corner X="249.7000" Y="360.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="249.7000" Y="369.7000"/>
    <Corner X="250.3000" Y="369.7000"/>
    <Corner X="250.3000" Y="370.3000"/>
    <Corner X="249.7000" Y="370.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="249.7000" Y="389.7000"/>
    <Corner X="250.3000" Y="389.7000"/>
    <Corner X="250.3000" Y="390.3000"/>
    <Corner X="249.7000" Y="390.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="249.7000" Y="399.7000"/>
    <Corner X="250.3000" Y="399.7000"/>
    <Corner X="250.3000" Y="400.3000"/>
    <Corner X="249.7000" Y="400.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="249.7000" Y="419.7000"/>
    <Corner X="250.3000" Y="419.7000"/>
    <Corner X="250.3000" Y="420.3000"/>
    <Corner X="249.7000" Y="420.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="249.7000" Y="429.7000"/>
    <Corner X="250.3000" Y="429.7000"/>
    <Corner X="250.3000" Y="430.3000"/>
    <Corner X="249.7000" Y="430.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="249.7000" Y="449.7000"/>
    <Corner X="250.3000" Y="449.7000"/>
    <Corner X="250.3000" Y="450.3000"/>
    <Corner X="249.7000" Y="450.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="249.7000" Y="459.7000"/>
    <Corner X="250.3000" Y="459.7000"/>
    <Corner X="250.3000" Y="460.3000"/>
    <Corner X="249.7000" Y="460.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="249.7000" Y="479.7000"/>
    <Corner X="250.3000" Y="479.7000"/>
    <Corner X="250.3000" Y="480.3000"/>
    <Corner X="249.7000" Y="480.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="249.7000" Y="489.7000"/>
    <Corner X="250.3000" Y="489.7000"/>
    <Corner X="250.3000" Y="490.3000"/>
    <Corner X="249.7000" Y="490.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="249.7000" Y="509.7000"/>
    <Corner X="250.3000" Y="509.7000"/>
    <Corner X="250.3000" Y="510.3000"/>
    <Corner X="249.7000" Y="510.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="249.7000" Y="519.7000"/>
    <Corner X="250.3000" Y="519.7000"/>
    <Corner X="250.3000" Y="520.3000"/>
    <Corner X="249.7000" Y="520.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="249.7000" Y="539.7000"/>
    <Corner X="250.3000" Y="539.7000"/>
    <Corner X="250.3000" Y="540.3000"/>
    <Corner X="249.7000" Y="540.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="249.7000" Y="549.7000"/>
    <Corner X="250.3000" Y="549.7000"/>
    <Corner X="250.3000" Y="550.3000"/>
    <Corner X="249.7000" Y="550.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="249.7000" Y="569.7000"/>
    <Corner X="250.3000" Y="569.7000"/>
    <Corner X="250.3000" Y="570.3000"/>
    <Corner X="249.7000" Y="570.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="249.7000" Y="579.7000"/>
    <Corner X="250.3000" Y="579.7000"/>
    <Corner X="250.3000" Y="580.3000"/>
    <Corner X="249.7000" Y="580.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="249.7000" Y="599.7000"/>
    <Corner X="250.3000" Y="599.7000"/>
    <Corner X="250.3000" Y="600.3000"/>
    <Corner X="249.7000" Y="600.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="249.7000" Y="609.7000"/>
    <Corner X="250.3000" Y="609.7000"/>
    <Corner X="250.3000" Y="610.3000"/>
    <Corner X="249.7000" Y="610.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="249.7000" Y="629.7000"/>
    <Corner X="250.3000" Y="629.7000"/>
    <Corner X="250.3000" Y="630.3000"/>
    <Corner X="249.7000" Y="630.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="259.7000" Y="19.7000"/>
    <Corner X="260.3000" Y="19.7000"/>
    <Corner X="260.3000" Y="20.3000"/>
    <Corner X="259.7000" Y="20.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="259.7000" Y="29.7000"/>
    <Corner X="260.3000" Y="29.7000"/>
    <Corner X="260.3000" Y="30.3000"/>
    <Corner X="259.7000" Y="30.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="259.7000" Y="49.7000"/>
    <Corner X="260.3000" Y="49.7000"/>
    <Corner X="260.3000" Y="50.3000"/>
    <Corner X="259.7000" Y="50.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="259.7000" Y="59.7000"/>
    <Corner X="260.3000" Y="59.7000"/>
    <Corner X="260.3000" Y="60.3000"/>
    <Corner X="259.7000" Y="60.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="259.7000" Y="79.7000"/>
    <Corner X="260.3000" Y="79.7000"/>
    <Corner X="260.3000" Y="80.3000"/>
    <Corner X="259.7000" Y="80.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="259.7000" Y="89.7000"/>
    <Corner X="260.3000" Y="89.7000"/>
    <Corner X="260.3000" Y="90.3000"/>
    <Corner X="259.7000" Y="90.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="259.7000" Y="109.7000"/>
    <Corner X="260.3000" Y="109.7000"/>
    <Corner X="260.3000" Y="110.3000"/>
    <Corner X="259.7000" Y="110.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="259.7000" Y="119.7000"/>
    <Corner X="260.3000" Y="119.7000"/>
    <Corner X="260.3000" Y="120.3000"/>
    <Corner X="259.7000" Y="120.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="259.7000" Y="139.7000"/>
    <Corner X="260.3000" Y="139.7000"/>
    <Corner X="260.3000" Y="140.3000"/>
    <Corner X="259.7000" Y="140.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="259.7000" Y="149.7000"/>
    <Corner X="260.3000" Y="149.7000"/>
    <Corner X="260.3000" Y="150.3000"/>
    <Corner X="259.7000" Y="150.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="259.7000" Y="169.7000"/>
    <Corner X="260.3000" Y="169.7000"/>
    <Corner X="260.3000" Y="170.3000"/>
    <Corner X="259.7000" Y="170.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="259.7000" Y="179.7000"/>
    <Corner X="260.3000" Y="179.7000"/>
    <Corner X="260.3000" Y="180.3000"/>
    <Corner X="259.7000" Y="180.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="259.7000" Y="199.7000"/>
    <Corner X="260.3000" Y="199.7000"/>
    <Corner X="260.3000" Y="200.3000"/>
    <Corner X="259.7000" Y="200.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="259.7000" Y="209.7000"/>
    <Corner X="260.3000" Y="209.7000"/>
    <Corner X="260.3000" Y="210.3000"/>
    <Corner X="259.7000" Y="210.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="259.7000" Y="229.7000"/>
    <Corner X="260.3000" Y="229.7000"/>
    <Corner X="260.3000" Y="230.3000"/>
    <Corner X="259.7000" Y="230.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="259.7000" Y="239.7000"/>
    <Corner X="260.3000" Y="239.7000"/>
    <Corner X="260.3000" Y="240.3000"/>
    <Corner X="259.7000" Y="240.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="259.7000" Y="259.7000"/>
    <Corner X="260.3000" Y="259.7000"/>
    <Corner X="260.3000" Y="260.3000"/>
    <Corner X="259.7000" Y="260.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="259.7000" Y="269.7000"/>
    <Corner X="260.3000" Y="269.7000"/>
    <Corner X="260.3000" Y="270.3000"/>
    <Corner X="259.7000" Y="270.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="259.7000" Y="289.7000"/>
    <Corner X="260.3000" Y="289.7000"/>
    <Corner X="260.3000" Y="290.3000"/>
    <Corner X="259.7000" Y="290.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="259.7000" Y="299.7000"/>
    <Corner X="260.3000" Y="299.7000"/>
    <Corner X="260.3000" Y="300.3000"/>
    <Corner X="259.7000" Y="300.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="259.7000" Y="319.7000"/>
    <Corner X="260.3000" Y="319.7000"/>
    <Corner X="260.3000" Y="320.3000"/>
    <Corner X="259.7000" Y="320.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="259.7000" Y="329.7000"/>
    <Corner X="260.3000" Y="329.7000"/>
    <Corner X="260.3000" Y="330.3000"/>
    <Corner X="259.7000" Y="330.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="259.7000" Y="349.7000"/>
    <Corner X="260.3000" Y="349.7000"/>
    <Corner X="260.3000" Y="350.3000"/>
    <Corner X="259.7000" Y="350.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="259.7000" Y="359.7000"/>
    <Corner X="260.3000" Y="359.7000"/>
    <Corner X="260.3000" Y="360.3000"/>
    <Corner X="259.7000" Y="360.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="259.7000" Y="379.7000"/>
    <Corner X="260.3000" Y="379.7000"/>
    <Corner X="260.3000" Y="380.3000"/>
    <Corner X="259.7000" Y="380.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="259.7000" Y="389.7000"/>
    <Corner X="260.3000" Y="389.7000"/>
    <Corner X="260.3000" Y="390.3000"/>
    <Corner X="259.7000" Y="390.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="259.7000" Y="409.7000"/>
    <Corner X="260.3000" Y="409.7000"/>
    <Corner X="260.3000" Y="410.3000"/>
    <Corner X="259.7000" Y="410.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="259.7000" Y="419.7000"/>
    <Corner X="260.3000" Y="419.7000"/>
    <Corner X="260.3000" Y="420.3000"/>
    <Corner X="259.7000" Y="420.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="259.7000" Y="439.7000"/>
    <Corner X="260.3000" Y="439.7000"/>
    <Corner X="260.3000" Y="440.3000"/>
    <Corner X="259.7000" Y="440.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="259.7000" Y="449.7000"/>
    <Corner X="260.3000" Y="449.7000"/>
    <Corner X="260.3000" Y="450.3000"/>
    <Corner X="259.7000" Y="450.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="259.7000" Y="469.7000"/>
    <Corner X="260.3000" Y="469.7000"/>
    <Corner X="260.3000" Y="470.3000"/>
    <Corner X="259.7000" Y="470.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="259.7000" Y="479.7000"/>
    <Corner X="260.3000" Y="479.7000"/>
    <Corner X="260.3000" Y="480.3000"/>
    <Corner X="259.7000" Y="480.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="259.7000" Y="499.7000"/>
    <Corner X="260.3000" Y="499.7000"/>
    <Corner X="260.3000" Y="500.3000"/>
    <Corner X="259.7000" Y="500.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="259.7000" Y="509.7000"/>
    <Corner X="260.3000" Y="509.7000"/>
    <Corner X="260.3000" Y="510.3000"/>
    <Corner X="259.7000" Y="510.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="259.7000" Y="529.7000"/>
    <Corner X="260.3000" Y="529.7000"/>
    <Corner X="260.3000" Y="530.3000"/>
    <Corner X="259.7000" Y="530.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="259.7000" Y="539.7000"/>
    <Corner X="260.3000" Y="539.7000"/>
    <Corner X="260.3000" Y="540.3000"/>
    <Corner X="259.7000" Y="540.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="259.7000" Y="559.7000"/>
    <Corner X="260.3000" Y="559.7000"/>
    <Corner X="260.3000" Y="560.3000"/>
    <Corner X="259.7000" Y="560.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="259.7000" Y="569.7000"/>
    <Corner X="260.3000" Y="569.7000"/>
    <Corner X="260.3000" Y="570.3000"/>
    <Corner X="259.7000" Y="570.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="259.7000" Y="589.7000"/>
    <Corner X="260.3000" Y="589.7000"/>
    <Corner X="260.3000" Y="590.3000"/>
    <Corner X="259.7000" Y="590.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="259.7000" Y="599.7000"/>
    <Corner X="260.3000" Y="599.7000"/>
    <Corner X="260.3000" Y="600.3000"/>
    <Corner X="259.7000" Y="600.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="259.7000" Y="619.7000"/>
    <Corner X="260.3000" Y="619.7000"/>
    <Corner X="260.3000" Y="620.3000"/>
    <Corner X="259.7000" Y="620.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="259.7000" Y="629.7000"/>
    <Corner X="260.3000" Y="629.7000"/>
    <Corner X="260.3000" Y="630.3000"/>
    <Corner X="259.7000" Y="630.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="269.7000" Y="9.7000"/>
    <Corner X="270.3000" Y="9.7000"/>
    <Corner X="270.3000" Y="10.3000"/>
    <Corner X="269.7000" Y="10.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="269.7000" Y="19.7000"/>
    <Corner X="270.3000" Y="19.7000"/>
    <Corner X="270.3000" Y="20.3000"/>
    <Corner X="269.7000" Y="20.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="269.7000" Y="39.7000"/>
    <Corner X="270.3000" Y="39.7000"/>
    <Corner X="270.3000" Y="40.3000"/>
    <Corner X="269.7000" Y="40.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="269.7000" Y="49.7000"/>
    <Corner X="270.3000" Y="49.7000"/>
    <Corner X="270.3000" Y="50.3000"/>
    <Corner X="269.7000" Y="50.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="269.7000" Y="69.7000"/>
    <Corner X="270.3000" Y="69.7000"/>
    <Corner X="270.3000" Y="70.3000"/>
    <Corner X="269.7000" Y="70.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="269.7000" Y="79.7000"/>
    <Corner X="270.3000" Y="79.7000"/>
    <Corner X="270.3000" Y="80.3000"/>
    <Corner X="269.7000" Y="80.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="269.7000" Y="99.7000"/>
    <Corner X="270.3000" Y="99.7000"/>
    <Corner X="270.3000" Y="100.3000"/>
    <Corner X="269.7000" Y="100.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="269.7000" Y="109.7000"/>
    <Corner X="270.3000" Y="109.7000"/>
    <Corner X="270.3000" Y="110.3000"/>
    <Corner X="269.7000" Y="110.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="269.7000" Y="129.7000"/>
    <Corner X="270.3000" Y="129.7000"/>
    <Corner X="270.3000" Y="130.3000"/>
    <Corner X="269.7000" Y="130.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="269.7000" Y="139.7000"/>
    <Corner X="270.3000" Y="139.7000"/>
    <Corner X="270.3000" Y="140.3000"/>
    <Corner X="269.7000" Y="140.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="269.7000" Y="159.7000"/>
    <Corner X="270.3000" Y="159.7000"/>
    <Corner X="270.3000" Y="160.3000"/>
    <Corner X="269.7000" Y="160.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="269.7000" Y="169.7000"/>
    <Corner X="270.3000" Y="169.7000"/>
    <Corner X="270.3000" Y="170.3000"/>
    <Corner X="269.7000" Y="170.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="269.7000" Y="189.7000"/>
    <Corner X="270.3000" Y="189.7000"/>
    <Corner X="270.3000" Y="190.3000"/>
    <Corner X="269.7000" Y="190.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="269.7000" Y="199.7000"/>
    <Corner X="270.3000" Y="199.7000"/>
    <Corner X="270.3000" Y="200.3000"/>
    <Corner X="269.7000" Y="200.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="269.7000" Y="219.7000"/>
    <Corner X="270.3000" Y="219.7000"/>
    <Corner X="270.3000" Y="220.3000"/>
    <Corner X="269.7000" Y="220.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="269.7000" Y="229.7000"/>
    <Corner X="270.3000" Y="229.7000"/>
    <Corner X="270.3000" Y="230.3000"/>
    <Corner X="269.7000" Y="230.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="269.7000" Y="249.7000"/>
    <Corner X="270.3000" Y="249.7000"/>
    <Corner X="270.3000" Y="250.3000"/>
    <Corner X="269.7000" Y="250.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="269.7000" Y="259.7000"/>
    <Corner X="270.3000" Y="259.7000"/>
    <Corner X="270.3000" Y="260.3000"/>
    <Corner X="269.7000" Y="260.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="269.7000" Y="279.7000"/>
    <Corner X="270.3000" Y="279.7000"/>
    <Corner X="270.3000" Y="280.3000"/>
    <Corner X="269.7000" Y="280.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="269.7000" Y="289.7000"/>
    <Corner X="270.3000" Y="289.7000"/>
    <Corner X="270.3000" Y="290.3000"/>
    <Corner X="269.7000" Y="290.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="269.7000" Y="309.7000"/>
    <Corner X="270.3000" Y="309.7000"/>
    <Corner X="270.3000" Y="310.3000"/>
    <Corner X="269.7000" Y="310.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="269.7000" Y="319.7000"/>
    <Corner X="270.3000" Y="319.7000"/>
    <Corner X="270.3000" Y="320.3000"/>
    <Corner X="269.7000" Y="320.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="269.7000" Y="339.7000"/>
    <Corner X="270.3000" Y="339.7000"/>
    <Corner X="270.3000" Y="340.3000"/>
    <Corner X="269.7000" Y="340.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="269.7000" Y="349.7000"/>
    <Corner X="270.3000" Y="349.7000"/>
    <Corner X="270.3000" Y="350.3000"/>
    <Corner X="269.7000" Y="350.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="269.7000" Y="369.7000"/>
    <Corner X="270.3000" Y="369.7000"/>
    <Corner X="270.3000" Y="370.3000"/>
    <Corner X="269.7000" Y="370.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="269.7000" Y="379.7000"/>
    <Corner X="270.3000" Y="379.7000"/>
    <Corner X="270.3000" Y="380.3000"/>
    <Corner X="269.7000" Y="380.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="269.7000" Y="399.7000"/>
    <Corner X="270.3000" Y="399.7000"/>
    <Corner X="270.3000" Y="400.3000"/>
    <Corner X="269.7000" Y="400.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="269.7000" Y="409.7000"/>
    <Corner X="270.3000" Y="409.7000"/>
    <Corner X="270.3000" Y="410.3000"/>
    <Corner X="269.7000" Y="410.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="269.7000" Y="429.7000"/>
    <Corner X="270.3000" Y="429.7000"/>
    <Corner X="270.3000" Y="430.3000"/>
    <Corner X="269.7000" Y="430.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="269.7000" Y="439.7000"/>
    <Corner X="270.3000" Y="439.7000"/>
    <Corner X="270.3000" Y="440.3000"/>
    <Corner X="269.7000" Y="440.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="269.7000" Y="459.7000"/>
    <Corner X="270.3000" Y="459.7000"/>
    <Corner X="270.3000" Y="460.3000"/>
    <Corner X="269.7000" Y="460.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="269.7000" Y="469.7000"/>
    <Corner X="270.3000" Y="469.7000"/>
    <Corner X="270.3000" Y="470.3000"/>
    <Corner X="269.7000" Y="470.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="269.7000" Y="489.7000"/>
    <Corner X="270.3000" Y="489.7000"/>
    <Corner X="270.3000" Y="490.3000"/>
    <Corner X="269.7000" Y="490.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="269.7000" Y="499.7000"/>
    <Corner X="270.3000" Y="499.7000"/>
    <Corner X="270.3000" Y="500.3000"/>
    <Corner X="269.7000" Y="500.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="269.7000" Y="519.7000"/>
    <Corner X="270.3000" Y="519.7000"/>
    <Corner X="270.3000" Y="520.3000"/>
    <Corner X="269.7000" Y="520.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="269.7000" Y="529.7000"/>
    <Corner X="270.3000" Y="529.7000"/>
    <Corner X="270.3000" Y="530.3000"/>
    <Corner X="269.7000" Y="530.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="269.7000" Y="549.7000"/>
    <Corner X="270.3000" Y="549.7000"/>
    <Corner X="270.3000" Y="550.3000"/>
    <Corner X="269.7000" Y="550.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="269.7000" Y="559.7000"/>
    <Corner X="270.3000" Y="559.7000"/>
    <Corner X="270.3000" Y="560.3000"/>
    <Corner X="269.7000" Y="560.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="269.7000" Y="579.7000"/>
    <Corner X="270.3000" Y="579.7000"/>
    <Corner X="270.3000" Y="580.3000"/>
    <Corner X="269.7000" Y="580.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="269.7000" Y="589.7000"/>
    <Corner X="270.3000" Y="589.7000"/>
    <Corner X="270.3000" Y="590.3000"/>
    <Corner X="269.7000" Y="590.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="269.7000" Y="609.7000"/>
    <Corner X="270.3000" Y="609.7000"/>
    <Corner X="270.3000" Y="610.3000"/>
    <Corner X="269.7000" Y="610.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="269.7000" Y="619.7000"/>
    <Corner X="270.3000" Y="619.7000"/>
    <Corner X="270.3000" Y="620.3000"/>
    <Corner X="269.7000" Y="620.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="279.7000" Y="9.7000"/>
    <Corner X="280.3000" Y="9.7000"/>
    <Corner X="280.3000" Y="10.3000"/>
    <Corner X="279.7000" Y="10.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="279.7000" Y="29.7000"/>
    <Corner X="280.3000" Y="29.7000"/>
    <Corner X="280.3000" Y="30.3000"/>
    <Corner X="279.7000" Y="30.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="279.7000" Y="39.7000"/>
    <Corner X="280.3000" Y="39.7000"/>
    <Corner X="280.3000" Y="40.3000"/>
    <Corner X="279.7000" Y="40.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="279.7000" Y="59.7000"/>
    <Corner X="280.3000" Y="59.7000"/>
    <Corner X="280.3000" Y="60.3000"/>
    <Corner X="279.7000" Y="60.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="279.7000" Y="69.7000"/>
    <Corner X="280.3000" Y="69.7000"/>
    <Corner X="280.3000" Y="70.3000"/>
    <Corner X="279.7000" Y="70.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="279.7000" Y="89.7000"/>
    <Corner X="280.3000" Y="89.7000"/>
    <Corner X="280.3000" Y="90.3000"/>
    <Corner X="279.7000" Y="90.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="279.7000" Y="99.7000"/>
    <Corner X="280.3000" Y="99.7000"/>
    <Corner X="280.3000" Y="100.3000"/>
    <Corner X="279.7000" Y="100.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="279.7000" Y="119.7000"/>
    <Corner X="280.3000" Y="119.7000"/>
    <Corner X="280.3000" Y="120.3000"/>
    <Corner X="279.7000" Y="120.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="279.7000" Y="129.7000"/>
    <Corner X="280.3000" Y="129.7000"/>
    <Corner X="280.3000" Y="130.3000"/>
    <Corner X="279.7000" Y="130.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="279.7000" Y="149.7000"/>
    <Corner X="280.3000" Y="149.7000"/>
    <Corner X="280.3000" Y="150.3000"/>
    <Corner X="279.7000" Y="150.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="279.7000" Y="159.7000"/>
    <Corner X="280.3000" Y="159.7000"/>
    <Corner X="280.3000" Y="160.3000"/>
    <Corner X="279.7000" Y="160.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="279.7000" Y="179.7000"/>
    <Corner X="280.3000" Y="179.7000"/>
    <Corner X="280.3000" Y="180.3000"/>
    <Corner X="279.7000" Y="180.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="279.7000" Y="189.7000"/>
    <Corner X="280.3000" Y="189.7000"/>
    <Corner X="280.3000" Y="190.3000"/>
    <Corner X="279.7000" Y="190.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="279.7000" Y="209.7000"/>
    <Corner X="280.3000" Y="209.7000"/>
    <Corner X="280.3000" Y="210.3000"/>
    <Corner X="279.7000" Y="210.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="279.7000" Y="219.7000"/>
    <Corner X="280.3000" Y="219.7000"/>
    <Corner X="280.3000" Y="220.3000"/>
    <Corner X="279.7000" Y="220.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="279.7000" Y="239.7000"/>
    <Corner X="280.3000" Y="239.7000"/>
    <Corner X="280.3000" Y="240.3000"/>
    <Corner X="279.7000" Y="240.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="279.7000" Y="249.7000"/>
    <Corner X="280.3000" Y="249.7000"/>
    <Corner X="280.3000" Y="250.3000"/>
    <Corner X="279.7000" Y="250.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="279.7000" Y="269.7000"/>
    <Corner X="280.3000" Y="269.7000"/>
    <Corner X="280.3000" Y="270.3000"/>
    <Corner X="279.7000" Y="270.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="279.7000" Y="279.7000"/>
    <Corner X="280.3000" Y="279.7000"/>
    <Corner X="280.3000" Y="280.3000"/>
    <Corner X="279.7000" Y="280.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="279.7000" Y="299.7000"/>
    <Corner X="280.3000" Y="299.7000"/>
    <Corner X="280.3000" Y="300.3000"/>
    <Corner X="279.7000" Y="300.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="279.7000" Y="309.7000"/>
    <Corner X="280.3000" Y="309.7000"/>
    <Corner X="280.3000" Y="310.3000"/>
    <Corner X="279.7000" Y="310.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="279.7000" Y="329.7000"/>
    <Corner X="280.3000" Y="329.7000"/>
    <Corner X="280.3000" Y="330.3000"/>
    <Corner X="279.7000" Y="330.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="279.7000" Y="339.7000"/>
    <Corner X="280.3000" Y="339.7000"/>
    <Corner X="280.3000" Y="340.3000"/>
    <Corner X="279.7000" Y="340.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="279.7000" Y="359.7000"/>
    <Corner X="280.3000" Y="359.7000"/>
    <Corner X="280.3000" Y="360.3000"/>
    <Corner X="279.7000" Y="360.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="279.7000" Y="369.7000"/>
    <Corner X="280.3000" Y="369.7000"/>
    <Corner X="280.3000" Y="370.3000"/>
    <Corner X="279.7000" Y="370.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="279.7000" Y="389.7000"/>
    <Corner X="280.3000" Y="389.7000"/>
    <Corner X="280.3000" Y="390.3000"/>
    <Corner X="279.7000" Y="390.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="279.7000" Y="399.7000"/>
    <Corner X="280.3000" Y="399.7000"/>
    <Corner X="280.3000" Y="400.3000"/>
    <Corner X="279.7000" Y="400.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="279.7000" Y="419.7000"/>
    <Corner X="280.3000" Y="419.7000"/>
    <Corner X="280.3000" Y="420.3000"/>
    <Corner X="279.7000" Y="420.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="279.7000" Y="429.7000"/>
    <Corner X="280.3000" Y="429.7000"/>
    <Corner X="280.3000" Y="430.3000"/>
    <Corner X="279.7000" Y="430.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="279.7000" Y="449.7000"/>
    <Corner X="280.3000" Y="449.7000"/>
    <Corner X="280.3000" Y="450.3000"/>
    <Corner X="279.7000" Y="450.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="279.7000" Y="459.7000"/>
    <Corner X="280.3000" Y="459.7000"/>
    <Corner X="280.3000" Y="460.3000"/>
    <Corner X="279.7000" Y="460.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="279.7000" Y="479.7000"/>
    <Corner X="280.3000" Y="479.7000"/>
    <Corner X="280.3000" Y="480.3000"/>
    <Corner X="279.7000" Y="480.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="279.7000" Y="489.7000"/>
    <Corner X="280.3000" Y="489.7000"/>
    <Corner X="280.3000" Y="490.3000"/>
    <Corner X="279.7000" Y="490.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="279.7000" Y="509.7000"/>
    <Corner X="280.3000" Y="509.7000"/>
    <Corner X="280.3000" Y="510.3000"/>
    <Corner X="279.7000" Y="510.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="279.7000" Y="519.7000"/>
    <Corner X="280.3000" Y="519.7000"/>
    <Corner X="280.3000" Y="520.3000"/>
    <Corner X="279.7000" Y="520.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="279.7000" Y="539.7000"/>
    <Corner X="280.3000" Y="539.7000"/>
    <Corner X="280.3000" Y="540.3000"/>
    <Corner X="279.7000" Y="540.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="279.7000" Y="549.7000"/>
    <Corner X="280.3000" Y="549.7000"/>
    <Corner X="280.3000" Y="550.3000"/>
    <Corner X="279.7000" Y="550.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="279.7000" Y="569.7000"/>
    <Corner X="280.3000" Y="569.7000"/>
    <Corner X="280.3000" Y="570.3000"/>
    <Corner X="279.7000" Y="570.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="279.7000" Y="579.7000"/>
    <Corner X="280.3000" Y="579.7000"/>
    <Corner X="280.3000" Y="580.3000"/>
    <Corner X="279.7000" Y="580.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="279.7000" Y="599.7000"/>
    <Corner X="280.3000" Y="599.7000"/>
    <Corner X="280.3000" Y="600.3000"/>
    <Corner X="279.7000" Y="600.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="279.7000" Y="609.7000"/>
    <Corner X="280.3000" Y="609.7000"/>
    <Corner X="280.3000" Y="610.3000"/>
    <Corner X="279.7000" Y="610.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="279.7000" Y="629.7000"/>
    <Corner X="280.3000" Y="629.7000"/>
    <Corner X="280.3000" Y="630.3000"/>
    <Corner X="279.7000" Y="630.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="289.7000" Y="19.7000"/>
    <Corner X="290.3000" Y="19.7000"/>
    <Corner X="290.3000" Y="20.3000"/>
    <Corner X="289.7000" Y="20.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="289.7000" Y="29.7000"/>
    <Corner X="290.3000" Y="29.7000"/>
    <Corner X="290.3000" Y="30.3000"/>
    <Corner X="289.7000" Y="30.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="289.7000" Y="49.7000"/>
    <Corner X="290.3000" Y="49.7000"/>
    <Corner X="290.3000" Y="50.3000"/>
    <Corner X="289.7000" Y="50.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="289.7000" Y="59.7000"/>
    <Corner X="290.3000" Y="59.7000"/>
    <Corner X="290.3000" Y="60.3000"/>
    <Corner X="289.7000" Y="60.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="289.7000" Y="79.7000"/>
    <Corner X="290.3000" Y="79.7000"/>
    <Corner X="290.3000" Y="80.3000"/>
    <Corner X="289.7000" Y="80.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="289.7000" Y="89.7000"/>
    <Corner X="290.3000" Y="89.7000"/>
    <Corner X="290.3000" Y="90.3000"/>
    <Corner X="289.7000" Y="90.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="289.7000" Y="109.7000"/>
    <Corner X="290.3000" Y="109.7000"/>
    <Corner X="290.3000" Y="110.3000"/>
    <Corner X="289.7000" Y="110.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="289.7000" Y="119.7000"/>
    <Corner X="290.3000" Y="119.7000"/>
    <Corner X="290.3000" Y="120.3000"/>
    <Corner X="289.7000" Y="120.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="289.7000" Y="139.7000"/>
    <Corner X="290.3000" Y="139.7000"/>
    <Corner X="290.3000" Y="140.3000"/>
    <Corner X="289.7000" Y="140.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="289.7000" Y="149.7000"/>
    <Corner X="290.3000" Y="149.7000"/>
    <Corner X="290.3000" Y="150.3000"/>
    <Corner X="289.7000" Y="150.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="289.7000" Y="169.7000"/>
    <Corner X="290.3000" Y="169.7000"/>
    <Corner X="290.3000" Y="170.3000"/>
    <Corner X="289.7000" Y="170.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="289.7000" Y="179.7000"/>
    <Corner X="290.3000" Y="179.7000"/>
    <Corner X="290.3000" Y="180.3000"/>
    <Corner X="289.7000" Y="180.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="289.7000" Y="199.7000"/>
    <Corner X="290.3000" Y="199.7000"/>
    <Corner X="290.3000" Y="200.3000"/>
    <Corner X="289.7000" Y="200.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="289.7000" Y="209.7000"/>
    <Corner X="290.3000" Y="209.7000"/>
    <Corner X="290.3000" Y="210.3000"/>
    <Corner X="289.7000" Y="210.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="289.7000" Y="229.7000"/>
    <Corner X="290.3000" Y="229.7000"/>
    <Corner X="290.3000" Y="230.3000"/>
    <Corner X="289.7000" Y="230.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="289.7000" Y="239.7000"/>
    <Corner X="290.3000" Y="239.7000"/>
    <Corner X="290.3000" Y="240.3000"/>
    <Corner X="289.7000" Y="240.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="289.7000" Y="259.7000"/>
    <Corner X="290.3000" Y="259.7000"/>
    <Corner X="290.3000" Y="260.3000"/>
    <Corner X="289.7000" Y="260.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="289.7000" Y="269.7000"/>
    <Corner X="290.3000" Y="269.7000"/>
    <Corner X="290.3000" Y="270.3000"/>
    <Corner X="289.7000" Y="270.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="289.7000" Y="289.7000"/>
    <Corner X="290.3000" Y="289.7000"/>
    <Corner X="290.3000" Y="290.3000"/>
    <Corner X="289.7000" Y="290.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="289.7000" Y="299.7000"/>
    <Corner X="290.3000" Y="299.7000"/>
    <Corner X="290.3000" Y="300.3000"/>
    <Corner X="289.7000" Y="300.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="289.7000" Y="319.7000"/>
    <Corner X="290.3000" Y="319.7000"/>
    <Corner X="290.3000" Y="320.3000"/>
    <Corner X="289.7000" Y="320.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="289.7000" Y="329.7000"/>
    <Corner X="290.3000" Y="329.7000"/>
    <Corner X="290.3000" Y="330.3000"/>
    <Corner X="289.7000" Y="330.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="289.7000" Y="349.7000"/>
    <Corner X="290.3000" Y="349.7000"/>
    <Corner X="290.3000" Y="350.3000"/>
    <Corner X="289.7000" Y="350.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="289.7000" Y="359.7000"/>
    <Corner X="290.3000" Y="359.7000"/>
    <Corner X="290.3000" Y="360.3000"/>
    <Corner X="289.7000" Y="360.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="289.7000" Y="379.7000"/>
    <Corner X="290.3000" Y="379.7000"/>
    <Corner X="290.3000" Y="380.3000"/>
    <Corner X="289.7000" Y="380.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="289.7000" Y="389.7000"/>
    <Corner X="290.3000" Y="389.7000"/>
    <Corner X="290.3000" Y="390.3000"/>
    <Corner X="289.7000" Y="390.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="289.7000" Y="409.7000"/>
    <Corner X="290.3000" Y="409.7000"/>
    <Corner X="290.3000" Y="410.3000"/>
    <Corner X="289.7000" Y="410.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="289.7000" Y="419.7000"/>
    <Corner X="290.3000" Y="419.7000"/>
    <Corner X="290.3000" Y="420.3000"/>
    <Corner X="289.7000" Y="420.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="289.7000" Y="439.7000"/>
    <Corner X="290.3000" Y="439.7000"/>
    <Corner X="290.3000" Y="440.3000"/>
    <Corner X="289.7000" Y="440.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="289.7000" Y="449.7000"/>
    <Corner X="290.3000" Y="449.7000"/>
    <Corner X="290.3000" Y="450.3000"/>
    <Corner X="289.7000" Y="450.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="289.7000" Y="469.7000"/>
    <Corner X="290.3000" Y="469.7000"/>
    <Corner X="290.3000" Y="470.3000"/>
    <Corner X="289.7000" Y="470.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="289.7000" Y="479.7000"/>
    <Corner X="290.3000" Y="479.7000"/>
    <Corner X="290.3000" Y="480.3000"/>
    <Corner X="289.7000" Y="480.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="289.7000" Y="499.7000"/>
    <Corner X="290.3000" Y="499.7000"/>
    <Corner X="290.3000" Y="500.3000"/>
    <Corner X="289.7000" Y="500.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="289.7000" Y="509.7000"/>
    <Corner X="290.3000" Y="509.7000"/>
    <Corner X="290.3000" Y="510.3000"/>
    <Corner X="289.7000" Y="510.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="289.7000" Y="529.7000"/>
    <Corner X="290.3000" Y="529.7000"/>
    <Corner X="290.3000" Y="530.3000"/>
    <Corner X="289.7000" Y="530.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="289.7000" Y="539.7000"/>
    <Corner X="290.3000" Y="539.7000"/>
    <Corner X="290.3000" Y="540.3000"/>
    <Corner X="289.7000" Y="540.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="289.7000" Y="559.7000"/>
    <Corner X="290.3000" Y="559.7000"/>
    <Corner X="290.3000" Y="560.3000"/>
    <Corner X="289.7000" Y="560.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="289.7000" Y="569.7000"/>
    <Corner X="290.3000" Y="569.7000"/>
    <Corner X="290.3000" Y="570.3000"/>
    <Corner X="289.7000" Y="570.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="289.7000" Y="589.7000"/>
    <Corner X="290.3000" Y="589.7000"/>
    <Corner X="290.3000" Y="590.3000"/>
    <Corner X="289.7000" Y="590.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="289.7000" Y="599.7000"/>
    <Corner X="290.3000" Y="599.7000"/>
    <Corner X="290.3000" Y="600.3000"/>
    <Corner X="289.7000" Y="600.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="289.7000" Y="619.7000"/>
    <Corner X="290.3000" Y="619.7000"/>
    <Corner X="290.3000" Y="620.3000"/>
    <Corner X="289.7000" Y="620.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="289.7000" Y="629.7000"/>
    <Corner X="290.3000" Y="629.7000"/>
    <Corner X="290.3000" Y="630.3000"/>
    <Corner X="289.7000" Y="630.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="299.7000" Y="9.7000"/>
    <Corner X="300.3000" Y="9.7000"/>
    <Corner X="300.3000" Y="10.3000"/>
    <Corner X="299.7000" Y="10.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="299.7000" Y="19.7000"/>
    <Corner X="300.3000" Y="19.7000"/>
    <Corner X="300.3000" Y="20.3000"/>
    <Corner X="299.7000" Y="20.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="299.7000" Y="39.7000"/>
    <Corner X="300.3000" Y="39.7000"/>
    <Corner X="300.3000" Y="40.3000"/>
    <Corner X="299.7000" Y="40.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="299.7000" Y="49.7000"/>
    <Corner X="300.3000" Y="49.7000"/>
    <Corner X="300.3000" Y="50.3000"/>
    <Corner X="299.7000" Y="50.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="299.7000" Y="69.7000"/>
    <Corner X="300.3000" Y="69.7000"/>
    <Corner X="300.3000" Y="70.3000"/>
    <Corner X="299.7000" Y="70.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="299.7000" Y="79.7000"/>
    <Corner X="300.3000" Y="79.7000"/>
    <Corner X="300.3000" Y="80.3000"/>
    <Corner X="299.7000" Y="80.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="299.7000" Y="99.7000"/>
    <Corner X="300.3000" Y="99.7000"/>
    <Corner X="300.3000" Y="100.3000"/>
    <Corner X="299.7000" Y="100.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="299.7000" Y="109.7000"/>
    <Corner X="300.3000" Y="109.7000"/>
    <Corner X="300.3000" Y="110.3000"/>
    <Corner X="299.7000" Y="110.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="299.7000" Y="129.7000"/>
    <Corner X="300.3000" Y="129.7000"/>
    <Corner X="300.3000" Y="130.3000"/>
    <Corner X="299.7000" Y="130.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="299.7000" Y="139.7000"/>
    <Corner X="300.3000" Y="139.7000"/>
    <Corner X="300.3000" Y="140.3000"/>
    <Corner X="299.7000" Y="140.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="299.7000" Y="159.7000"/>
    <Corner X="300.3000" Y="159.7000"/>
    <Corner X="300.3000" Y="160.3000"/>
    <Corner X="299.7000" Y="160.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="299.7000" Y="169.7000"/>
    <Corner X="300.3000" Y="169.7000"/>
    <Corner X="300.3000" Y="170.3000"/>
    <Corner X="299.7000" Y="170.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="299.7000" Y="189.7000"/>
    <Corner X="300.3000" Y="189.7000"/>
    <Corner X="300.3000" Y="190.3000"/>
    <Corner X="299.7000" Y="190.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="299.7000" Y="199.7000"/>
    <Corner X="300.3000" Y="199.7000"/>
    <Corner X="300.3000" Y="200.3000"/>
    <Corner X="299.7000" Y="200.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="299.7000" Y="219.7000"/>
    <Corner X="300.3000" Y="219.7000"/>
    <Corner X="300.3000" Y="220.3000"/>
    <Corner X="299.7000" Y="220.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="299.7000" Y="229.7000"/>
    <Corner X="300.3000" Y="229.7000"/>
    <Corner X="300.3000" Y="230.3000"/>
    <Corner X="299.7000" Y="230.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="299.7000" Y="249.7000"/>
    <Corner X="300.3000" Y="249.7000"/>
    <Corner X="300.3000" Y="250.3000"/>
    <Corner X="299.7000" Y="250.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="299.7000" Y="259.7000"/>
    <Corner X="300.3000" Y="259.7000"/>
    <Corner X="300.3000" Y="260.3000"/>
    <Corner X="299.7000" Y="260.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="299.7000" Y="279.7000"/>
    <Corner X="300.3000" Y="279.7000"/>
    <Corner X="300.3000" Y="280.3000"/>
    <Corner X="299.7000" Y="280.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="299.7000" Y="289.7000"/>
    <Corner X="300.3000" Y="289.7000"/>
    <Corner X="300.3000" Y="290.3000"/>
    <Corner X="299.7000" Y="290.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="299.7000" Y="309.7000"/>
    <Corner X="300.3000" Y="309.7000"/>
    <Corner X="300.3000" Y="310.3000"/>
    <Corner X="299.7000" Y="310.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="299.7000" Y="319.7000"/>
    <Corner X="300.3000" Y="319.7000"/>
    <Corner X="300.3000" Y="320.3000"/>
    <Corner X="299.7000" Y="320.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="299.7000" Y="339.7000"/>
    <Corner X="300.3000" Y="339.7000"/>
    <Corner X="300.3000" Y="340.3000"/>
    <Corner X="299.7000" Y="340.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="299.7000" Y="349.7000"/>
    <Corner X="300.3000" Y="349.7000"/>
    <Corner X="300.3000" Y="350.3000"/>
    <Corner X="299.7000" Y="350.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="299.7000" Y="369.7000"/>
    <Corner X="300.3000" Y="369.7000"/>
    <Corner X="300.3000" Y="370.3000"/>
    <Corner X="299.7000" Y="370.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="299.7000" Y="379.7000"/>
    <Corner X="300.3000" Y="379.7000"/>
    <Corner X="300.3000" Y="380.3000"/>
    <Corner X="299.7000" Y="380.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="299.7000" Y="399.7000"/>
    <Corner X="300.3000" Y="399.7000"/>
    <Corner X="300.3000" Y="400.3000"/>
    <Corner X="299.7000" Y="400.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="299.7000" Y="409.7000"/>
    <Corner X="300.3000" Y="409.7000"/>
    <Corner X="300.3000" Y="410.3000"/>
    <Corner X="299.7000" Y="410.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="299.7000" Y="429.7000"/>
    <Corner X="300.3000" Y="429.7000"/>
    <Corner X="300.3000" Y="430.3000"/>
    <Corner X="299.7000" Y="430.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="299.7000" Y="439.7000"/>
    <Corner X="300.3000" Y="439.7000"/>
    <Corner X="300.3000" Y="440.3000"/>
    <Corner X="299.7000" Y="440.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="299.7000" Y="459.7000"/>
    <Corner X="300.3000" Y="459.7000"/>
    <Corner X="300.3000" Y="460.3000"/>
    <Corner X="299.7000" Y="460.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="299.7000" Y="469.7000"/>
    <Corner X="300.3000" Y="469.7000"/>
    <Corner X="300.3000" Y="470.3000"/>
    <Corner X="299.7000" Y="470.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="299.7000" Y="489.7000"/>
    <Corner X="300.3000" Y="489.7000"/>
    <Corner X="300.3000" Y="490.3000"/>
    <Corner X="299.7000" Y="490.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="299.7000" Y="499.7000"/>
    <Corner X="300.3000" Y="499.7000"/>
    <Corner X="300.3000" Y="500.3000"/>
    <Corner X="299.7000" Y="500.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="299.7000" Y="519.7000"/>
    <Corner X="300.3000" Y="519.7000"/>
    <Corner X="300.3000" Y="520.3000"/>
    <Corner X="299.7000" Y="520.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="299.7000" Y="529.7000"/>
    <Corner X="300.3000" Y="529.7000"/>
    <Corner X="300.3000" Y="530.3000"/>
    <Corner X="299.7000" Y="530.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="299.7000" Y="549.7000"/>
    <Corner X="300.3000" Y="549.7000"/>
    <Corner X="300.3000" Y="550.3000"/>
    <Corner X="299.7000" Y="550.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="299.7000" Y="559.7000"/>
    <Corner X="300.3000" Y="559.7000"/>
    <Corner X="300.3000" Y="560.3000"/>
    <Corner X="299.7000" Y="560.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="299.7000" Y="579.7000"/>
    <Corner X="300.3000" Y="579.7000"/>
    <Corner X="300.3000" Y="580.3000"/>
    <Corner X="299.7000" Y="580.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="299.7000" Y="589.7000"/>
    <Corner X="300.3000" Y="589.7000"/>
    <Corner X="300.3000" Y="590.3000"/>
    <Corner X="299.7000" Y="590.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="299.7000" Y="609.7000"/>
    <Corner X="300.3000" Y="609.7000"/>
    <Corner X="300.3000" Y="610.3000"/>
    <Corner X="299.7000" Y="610.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="299.7000" Y="619.7000"/>
    <Corner X="300.3000" Y="619.7000"/>
    <Corner X="300.3000" Y="620.3000"/>
    <Corner X="299.7000" Y="620.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="309.7000" Y="9.7000"/>
    <Corner X="310.3000" Y="9.7000"/>
    <Corner X="310.3000" Y="10.3000"/>
    <Corner X="309.7000" Y="10.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="309.7000" Y="29.7000"/>
    <Corner X="310.3000" Y="29.7000"/>
    <Corner X="310.3000" Y="30.3000"/>
    <Corner X="309.7000" Y="30.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="309.7000" Y="39.7000"/>
    <Corner X="310.3000" Y="39.7000"/>
    <Corner X="310.3000" Y="40.3000"/>
    <Corner X="309.7000" Y="40.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="309.7000" Y="59.7000"/>
    <Corner X="310.3000" Y="59.7000"/>
    <Corner X="310.3000" Y="60.3000"/>
    <Corner X="309.7000" Y="60.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="309.7000" Y="69.7000"/>
    <Corner X="310.3000" Y="69.7000"/>
    <Corner X="310.3000" Y="70.3000"/>
    <Corner X="309.7000" Y="70.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="309.7000" Y="89.7000"/>
    <Corner X="310.3000" Y="89.7000"/>
    <Corner X="310.3000" Y="90.3000"/>
    <Corner X="309.7000" Y="90.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="309.7000" Y="99.7000"/>
    <Corner X="310.3000" Y="99.7000"/>
    <Corner X="310.3000" Y="100.3000"/>
    <Corner X="309.7000" Y="100.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="309.7000" Y="119.7000"/>
    <Corner X="310.3000" Y="119.7000"/>
    <Corner X="310.3000" Y="120.3000"/>
    <Corner X="309.7000" Y="120.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="309.7000" Y="129.7000"/>
    <Corner X="310.3000" Y="129.7000"/>
    <Corner X="310.3000" Y="130.3000"/>
    <Corner X="309.7000" Y="130.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="309.7000" Y="149.7000"/>
    <Corner X="310.3000" Y="149.7000"/>
    <Corner X="310.3000" Y="150.3000"/>
    <Corner X="309.7000" Y="150.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="309.7000" Y="159.7000"/>
    <Corner X="310.3000" Y="159.7000"/>
    <Corner X="310.3000" Y="160.3000"/>
    <Corner X="309.7000" Y="160.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="309.7000" Y="179.7000"/>
    <Corner X="310.3000" Y="179.7000"/>
    <Corner X="310.3000" Y="180.3000"/>
    <Corner X="309.7000" Y="180.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="309.7000" Y="189.7000"/>
    <Corner X="310.3000" Y="189.7000"/>
    <Corner X="310.3000" Y="190.3000"/>
    <Corner X="309.7000" Y="190.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="309.7000" Y="209.7000"/>
    <Corner X="310.3000" Y="209.7000"/>
    <Corner X="310.3000" Y="210.3000"/>
    <Corner X="309.7000" Y="210.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="309.7000" Y="219.7000"/>
    <Corner X="310.3000" Y="219.7000"/>
    <Corner X="310.3000" Y="220.3000"/>
    <Corner X="309.7000" Y="220.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="309.7000" Y="239.7000"/>
    <Corner X="310.3000" Y="239.7000"/>
    <Corner X="310.3000" Y="240.3000"/>
    <Corner X="309.7000" Y="240.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="309.7000" Y="249.7000"/>
    <Corner X="310.3000" Y="249.7000"/>
    <Corner X="310.3000" Y="250.3000"/>
    <Corner X="309.7000" Y="250.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="309.7000" Y="269.7000"/>
    <Corner X="310.3000" Y="269.7000"/>
    <Corner X="310.3000" Y="270.3000"/>
    <Corner X="309.7000" Y="270.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="309.7000" Y="279.7000"/>
    <Corner X="310.3000" Y="279.7000"/>
    <Corner X="310.3000" Y="280.3000"/>
    <Corner X="309.7000" Y="280.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="309.7000" Y="299.7000"/>
    <Corner X="310.3000" Y="299.7000"/>
    <Corner X="310.3000" Y="300.3000"/>
    <Corner X="309.7000" Y="300.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="309.7000" Y="309.7000"/>
    <Corner X="310.3000" Y="309.7000"/>
    <Corner X="310.3000" Y="310.3000"/>
    <Corner X="309.7000" Y="310.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="309.7000" Y="329.7000"/>
    <Corner X="310.3000" Y="329.7000"/>
    <Corner X="310.3000" Y="330.3000"/>
    <Corner X="309.7000" Y="330.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="309.7000" Y="339.7000"/>
    <Corner X="310.3000" Y="339.7000"/>
    <Corner X="310.3000" Y="340.3000"/>
    <Corner X="309.7000" Y="340.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="309.7000" Y="359.7000"/>
    <Corner X="310.3000" Y="359.7000"/>
    <Corner X="310.3000" Y="360.3000"/>
    <Corner X="309.7000" Y="360.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="309.7000" Y="369.7000"/>
    <Corner X="310.3000" Y="369.7000"/>
    <Corner X="310.3000" Y="370.3000"/>
    <Corner X="309.7000" Y="370.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="309.7000" Y="389.7000"/>
    <Corner X="310.3000" Y="389.7000"/>
    <Corner X="310.3000" Y="390.3000"/>
    <Corner X="309.7000" Y="390.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="309.7000" Y="399.7000"/>
    <Corner X="310.3000" Y="399.7000"/>
    <Corner X="310.3000" Y="400.3000"/>
    <Corner X="309.7000" Y="400.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="309.7000" Y="419.7000"/>
    <Corner X="310.3000" Y="419.7000"/>
    <Corner X="310.3000" Y="420.3000"/>
    <Corner X="309.7000" Y="420.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="309.7000" Y="429.7000"/>
    <Corner X="310.3000" Y="429.7000"/>
    <Corner X="310.3000" Y="430.3000"/>
    <Corner X="309.7000" Y="430.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="309.7000" Y="449.7000"/>
    <Corner X="310.3000" Y="449.7000"/>
    <Corner X="310.3000" Y="450.3000"/>
    <Corner X="309.7000" Y="450.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="309.7000" Y="459.7000"/>
    <Corner X="310.3000" Y="459.7000"/>
    <Corner X="310.3000" Y="460.3000"/>
    <Corner X="309.7000" Y="460.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="309.7000" Y="479.7000"/>
    <Corner X="310.3000" Y="479.7000"/>
    <Corner X="310.3000" Y="480.3000"/>
    <Corner X="309.7000" Y="480.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="309.7000" Y="489.7000"/>
    <Corner X="310.3000" Y="489.7000"/>
    <Corner X="310.3000" Y="490.3000"/>
    <Corner X="309.7000" Y="490.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="309.7000" Y="509.7000"/>
    <Corner X="310.3000" Y="509.7000"/>
    <Corner X="310.3000" Y="510.3000"/>
    <Corner X="309.7000" Y="510.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="309.7000" Y="519.7000"/>
    <Corner X="310.3000" Y="519.7000"/>
    <Corner X="310.3000" Y="520.3000"/>
    <Corner X="309.7000" Y="520.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="309.7000" Y="539.7000"/>
    <Corner X="310.3000" Y="539.7000"/>
    <Corner X="310.3000" Y="540.3000"/>
    <Corner X="309.7000" Y="540.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="309.7000" Y="549.7000"/>
    <Corner X="310.3000" Y="549.7000"/>
    <Corner X="310.3000" Y="550.3000"/>
    <Corner X="309.7000" Y="550.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="309.7000" Y="569.7000"/>
    <Corner X="310.3000" Y="569.7000"/>
    <Corner X="310.3000" Y="570.3000"/>
    <Corner X="309.7000" Y="570.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="309.7000" Y="579.7000"/>
    <Corner X="310.3000" Y="579.7000"/>
    <Corner X="310.3000" Y="580.3000"/>
    <Corner X="309.7000" Y="580.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="309.7000" Y="599.7000"/>
    <Corner X="310.3000" Y="599.7000"/>
    <Corner X="310.3000" Y="600.3000"/>
    <Corner X="309.7000" Y="600.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="309.7000" Y="609.7000"/>
    <Corner X="310.3000" Y="609.7000"/>
    <Corner X="310.3000" Y="610.3000"/>
    <Corner X="309.7000" Y="610.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="309.7000" Y="629.7000"/>
    <Corner X="310.3000" Y="629.7000"/>
    <Corner X="310.3000" Y="630.3000"/>
    <Corner X="309.7000" Y="630.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="319.7000" Y="19.7000"/>
    <Corner X="320.3000" Y="19.7000"/>
    <Corner X="320.3000" Y="20.3000"/>
    <Corner X="319.7000" Y="20.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="319.7000" Y="29.7000"/>
    <Corner X="320.3000" Y="29.7000"/>
    <Corner X="320.3000" Y="30.3000"/>
    <Corner X="319.7000" Y="30.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="319.7000" Y="49.7000"/>
    <Corner X="320.3000" Y="49.7000"/>
    <Corner X="320.3000" Y="50.3000"/>
    <Corner X="319.7000" Y="50.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="319.7000" Y="59.7000"/>
    <Corner X="320.3000" Y="59.7000"/>
    <Corner X="320.3000" Y="60.3000"/>
    <Corner X="319.7000" Y="60.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="319.7000" Y="79.7000"/>
    <Corner X="320.3000" Y="79.7000"/>
    <Corner X="320.3000" Y="80.3000"/>
    <Corner X="319.7000" Y="80.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="319.7000" Y="89.7000"/>
    <Corner X="320.3000" Y="89.7000"/>
    <Corner X="320.3000" Y="90.3000"/>
    <Corner X="319.7000" Y="90.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="319.7000" Y="109.7000"/>
    <Corner X="320.3000" Y="109.7000"/>
    <Corner X="320.3000" Y="110.3000"/>
    <Corner X="319.7000" Y="110.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="319.7000" Y="119.7000"/>
    <Corner X="320.3000" Y="119.7000"/>
    <Corner X="320.3000" Y="120.3000"/>
    <Corner X="319.7000" Y="120.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="319.7000" Y="139.7000"/>
    <Corner X="320.3000" Y="139.7000"/>
    <Corner X="320.3000" Y="140.3000"/>
    <Corner X="319.7000" Y="140.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="319.7000" Y="149.7000"/>
    <Corner X="320.3000" Y="149.7000"/>
    <Corner X="320.3000" Y="150.3000"/>
    <Corner X="319.7000" Y="150.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="319.7000" Y="169.7000"/>
    <Corner X="320.3000" Y="169.7000"/>
    <Corner X="320.3000" Y="170.3000"/>
    <Corner X="319.7000" Y="170.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="319.7000" Y="179.7000"/>
    <Corner X="320.3000" Y="179.7000"/>
    <Corner X="320.3000" Y="180.3000"/>
    <Corner X="319.7000" Y="180.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="319.7000" Y="199.7000"/>
    <Corner X="320.3000" Y="199.7000"/>
    <Corner X="320.3000" Y="200.3000"/>
    <Corner X="319.7000" Y="200.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="319.7000" Y="209.7000"/>
    <Corner X="320.3000" Y="209.7000"/>
    <Corner X="320.3000" Y="210.3000"/>
    <Corner X="319.7000" Y="210.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="319.7000" Y="229.7000"/>
    <Corner X="320.3000" Y="229.7000"/>
    <Corner X="320.3000" Y="230.3000"/>
    <Corner X="319.7000" Y="230.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="319.7000" Y="239.7000"/>
    <Corner X="320.3000" Y="239.7000"/>
    <Corner X="320.3000" Y="240.3000"/>
    <Corner X="319.7000" Y="240.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="319.7000" Y="259.7000"/>
    <Corner X="320.3000" Y="259.7000"/>
    <Corner X="320.3000" Y="260.3000"/>
    <Corner X="319.7000" Y="260.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="319.7000" Y="269.7000"/>
    <Corner X="320.3000" Y="269.7000"/>
    <Corner X="320.3000" Y="270.3000"/>
    <Corner X="319.7000" Y="270.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="319.7000" Y="289.7000"/>
    <Corner X="320.3000" Y="289.7000"/>
    <Corner X="320.3000" Y="290.3000"/>
    <Corner X="319.7000" Y="290.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="319.7000" Y="299.7000"/>
    <Corner X="320.3000" Y="299.7000"/>
    <Corner X="320.3000" Y="300.3000"/>
    <Corner X="319.7000" Y="300.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="319.7000" Y="319.7000"/>
    <Corner X="320.3000" Y="319.7000"/>
    <Corner X="320.3000" Y="320.3000"/>
    <Corner X="319.7000" Y="320.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="319.7000" Y="329.7000"/>
    <Corner X="320.3000" Y="329.7000"/>
    <Corner X="320.3000" Y="330.3000"/>
    <Corner X="319.7000" Y="330.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="319.7000" Y="349.7000"/>
    <Corner X="320.3000" Y="349.7000"/>
    <Corner X="320.3000" Y="350.3000"/>
    <Corner X="319.7000" Y="350.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="319.7000" Y="359.7000"/>
    <Corner X="320.3000" Y="359.7000"/>
    <Corner X="320.3000" Y="360.3000"/>
    <Corner X="319.7000" Y="360.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="319.7000" Y="379.7000"/>
    <Corner X="320.3000" Y="379.7000"/>
    <Corner X="320.3000" Y="380.3000"/>
    <Corner X="319.7000" Y="380.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="319.7000" Y="389.7000"/>
    <Corner X="320.3000" Y="389.7000"/>
    <Corner X="320.3000" Y="390.3000"/>
    <Corner X="319.7000" Y="390.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="319.7000" Y="409.7000"/>
    <Corner X="320.3000" Y="409.7000"/>
    <Corner X="320.3000" Y="410.3000"/>
    <Corner X="319.7000" Y="410.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="319.7000" Y="419.7000"/>
    <Corner X="320.3000" Y="419.7000"/>
    <Corner X="320.3000" Y="420.3000"/>
    <Corner X="319.7000" Y="420.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="319.7000" Y="439.7000"/>
    <Corner X="320.3000" Y="439.7000"/>
    <Corner X="320.3000" Y="440.3000"/>
    <Corner X="319.7000" Y="440.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="319.7000" Y="449.7000"/>
    <Corner X="320.3000" Y="449.7000"/>
    <Corner X="320.3000" Y="450.3000"/>
    <Corner X="319.7000" Y="450.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="319.7000" Y="469.7000"/>
    <Corner X="320.3000" Y="469.7000"/>
    <Corner X="320.3000" Y="470.3000"/>
    <Corner X="319.7000" Y="470.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="319.7000" Y="479.7000"/>
    <Corner X="320.3000" Y="479.7000"/>
    <Corner X="320.3000" Y="480.3000"/>
    <Corner X="319.7000" Y="480.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="319.7000" Y="499.7000"/>
    <Corner X="320.3000" Y="499.7000"/>
    <Corner X="320.3000" Y="500.3000"/>
    <Corner X="319.7000" Y="500.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="319.7000" Y="509.7000"/>
    <Corner X="320.3000" Y="509.7000"/>
    <Corner X="320.3000" Y="510.3000"/>
    <Corner X="319.7000" Y="510.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="319.7000" Y="529.7000"/>
    <Corner X="320.3000" Y="529.7000"/>
    <Corner X="320.3000" Y="530.3000"/>
    <Corner X="319.7000" Y="530.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="319.7000" Y="539.7000"/>
    <Corner X="320.3000" Y="539.7000"/>
    <Corner X="320.3000" Y="540.3000"/>
    <Corner X="319.7000" Y="540.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="319.7000" Y="559.7000"/>
    <Corner X="320.3000" Y="559.7000"/>
    <Corner X="320.3000" Y="560.3000"/>
    <Corner X="319.7000" Y="560.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="319.7000" Y="569.7000"/>
    <Corner X="320.3000" Y="569.7000"/>
    <Corner X="320.3000" Y="570.3000"/>
    <Corner X="319.7000" Y="570.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="319.7000" Y="589.7000"/>
    <Corner X="320.3000" Y="589.7000"/>
    <Corner X="320.3000" Y="590.3000"/>
    <Corner X="319.7000" Y="590.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="319.7000" Y="599.7000"/>
    <Corner X="320.3000" Y="599.7000"/>
    <Corner X="320.3000" Y="600.3000"/>
    <Corner X="319.7000" Y="600.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="319.7000" Y="619.7000"/>
    <Corner X="320.3000" Y="619.7000"/>
    <Corner X="320.3000" Y="620.3000"/>
    <Corner X="319.7000" Y="620.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="319.7000" Y="629.7000"/>
    <Corner X="320.3000" Y="629.7000"/>
    <Corner X="320.3000" Y="630.3000"/>
    <Corner X="319.7000" Y="630.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="329.7000" Y="9.7000"/>
    <Corner X="330.3000" Y="9.7000"/>
    <Corner X="330.3000" Y="10.3000"/>
    <Corner X="329.7000" Y="10.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="329.7000" Y="19.7000"/>
    <Corner X="330.3000" Y="19.7000"/>
    <Corner X="330.3000" Y="20.3000"/>
    <Corner X="329.7000" Y="20.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="329.7000" Y="39.7000"/>
    <Corner X="330.3000" Y="39.7000"/>
    <Corner X="330.3000" Y="40.3000"/>
    <Corner X="329.7000" Y="40.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="329.7000" Y="49.7000"/>
    <Corner X="330.3000" Y="49.7000"/>
    <Corner X="330.3000" Y="50.3000"/>
    <Corner X="329.7000" Y="50.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="329.7000" Y="69.7000"/>
    <Corner X="330.3000" Y="69.7000"/>
    <Corner X="330.3000" Y="70.3000"/>
    <Corner X="329.7000" Y="70.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="329.7000" Y="79.7000"/>
    <Corner X="330.3000" Y="79.7000"/>
    <Corner X="330.3000" Y="80.3000"/>
    <Corner X="329.7000" Y="80.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="329.7000" Y="99.7000"/>
    <Corner X="330.3000" Y="99.7000"/>
    <Corner X="330.3000" Y="100.3000"/>
    <Corner X="329.7000" Y="100.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="329.7000" Y="109.7000"/>
    <Corner X="330.3000" Y="109.7000"/>
    <Corner X="330.3000" Y="110.3000"/>
    <Corner X="329.7000" Y="110.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="329.7000" Y="129.7000"/>
    <Corner X="330.3000" Y="129.7000"/>
    <Corner X="330.3000" Y="130.3000"/>
    <Corner X="329.7000" Y="130.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="329.7000" Y="139.7000"/>
    <Corner X="330.3000" Y="139.7000"/>
    <Corner X="330.3000" Y="140.3000"/>
    <Corner X="329.7000" Y="140.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="329.7000" Y="159.7000"/>
    <Corner X="330.3000" Y="159.7000"/>
    <Corner X="330.3000" Y="160.3000"/>
    <Corner X="329.7000" Y="160.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="329.7000" Y="169.7000"/>
    <Corner X="330.3000" Y="169.7000"/>
    <Corner X="330.3000" Y="170.3000"/>
    <Corner X="329.7000" Y="170.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="329.7000" Y="189.7000"/>
    <Corner X="330.3000" Y="189.7000"/>
    <Corner X="330.3000" Y="190.3000"/>
    <Corner X="329.7000" Y="190.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="329.7000" Y="199.7000"/>
    <Corner X="330.3000" Y="199.7000"/>
    <Corner X="330.3000" Y="200.3000"/>
    <Corner X="329.7000" Y="200.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="329.7000" Y="219.7000"/>
    <Corner X="330.3000" Y="219.7000"/>
    <Corner X="330.3000" Y="220.3000"/>
    <Corner X="329.7000" Y="220.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="329.7000" Y="229.7000"/>
    <Corner X="330.3000" Y="229.7000"/>
    <Corner X="330.3000" Y="230.3000"/>
    <Corner X="329.7000" Y="230.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="329.7000" Y="249.7000"/>
    <Corner X="330.3000" Y="249.7000"/>
    <Corner X="330.3000" Y="250.3000"/>
    <Corner X="329.7000" Y="250.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="329.7000" Y="259.7000"/>
    <Corner X="330.3000" Y="259.7000"/>
    <Corner X="330.3000" Y="260.3000"/>
    <Corner X="329.7000" Y="260.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="329.7000" Y="279.7000"/>
    <Corner X="330.3000" Y="279.7000"/>
    <Corner X="330.3000" Y="280.3000"/>
    <Corner X="329.7000" Y="280.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="329.7000" Y="289.7000"/>
    <Corner X="330.3000" Y="289.7000"/>
    <Corner X="330.3000" Y="290.3000"/>
    <Corner X="329.7000" Y="290.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="329.7000" Y="309.7000"/>
    <Corner X="330.3000" Y="309.7000"/>
    <Corner X="330.3000" Y="310.3000"/>
    <Corner X="329.7000" Y="310.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="329.7000" Y="319.7000"/>
    <Corner X="330.3000" Y="319.7000"/>
    <Corner X="330.3000" Y="320.3000"/>
    <Corner X="329.7000" Y="320.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="329.7000" Y="339.7000"/>
    <Corner X="330.3000" Y="339.7000"/>
    <Corner X="330.3000" Y="340.3000"/>
    <Corner X="329.7000" Y="340.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="329.7000" Y="349.7000"/>
    <Corner X="330.3000" Y="349.7000"/>
    <Corner X="330.3000" Y="350.3000"/>
    <Corner X="329.7000" Y="350.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="329.7000" Y="369.7000"/>
    <Corner X="330.3000" Y="369.7000"/>
    <Corner X="330.3000" Y="370.3000"/>
    <Corner X="329.7000" Y="370.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="329.7000" Y="379.7000"/>
    <Corner X="330.3000" Y="379.7000"/>
    <Corner X="330.3000" Y="380.3000"/>
    <Corner X="329.7000" Y="380.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="329.7000" Y="399.7000"/>
    <Corner X="330.3000" Y="399.7000"/>
    <Corner X="330.3000" Y="400.3000"/>
    <Corner X="329.7000" Y="400.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="329.7000" Y="409.7000"/>
    <Corner X="330.3000" Y="409.7000"/>
    <Corner X="330.3000" Y="410.3000"/>
    <Corner X="329.7000" Y="410.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="329.7000" Y="429.7000"/>
    <Corner X="330.3000" Y="429.7000"/>
    <Corner X="330.3000" Y="430.3000"/>
    <Corner X="329.7000" Y="430.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="329.7000" Y="439.7000"/>
    <Corner X="330.3000" Y="439.7000"/>
    <Corner X="330.3000" Y="440.3000"/>
    <Corner X="329.7000" Y="440.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="329.7000" Y="459.7000"/>
    <Corner X="330.3000" Y="459.7000"/>
    <Corner X="330.3000" Y="460.3000"/>
    <Corner X="329.7000" Y="460.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="329.7000" Y="469.7000"/>
    <Corner X="330.3000" Y="469.7000"/>
    <Corner X="330.3000" Y="470.3000"/>
    <Corner X="329.7000" Y="470.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="329.7000" Y="489.7000"/>
    <Corner X="330.3000" Y="489.7000"/>
    <Corner X="330.3000" Y="490.3000"/>
    <Corner X="329.7000" Y="490.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="329.7000" Y="499.7000"/>
    <Corner X="330.3000" Y="499.7000"/>
    <Corner X="330.3000" Y="500.3000"/>
    <Corner X="329.7000" Y="500.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="329.7000" Y="519.7000"/>
    <Corner X="330.3000" Y="519.7000"/>
    <Corner X="330.3000" Y="520.3000"/>
    <Corner X="329.7000" Y="520.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="329.7000" Y="529.7000"/>
    <Corner X="330.3000" Y="529.7000"/>
    <Corner X="330.3000" Y="530.3000"/>
    <Corner X="329.7000" Y="530.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="329.7000" Y="549.7000"/>
    <Corner X="330.3000" Y="549.7000"/>
    <Corner X="330.3000" Y="550.3000"/>
    <Corner X="329.7000" Y="550.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="329.7000" Y="559.7000"/>
    <Corner X="330.3000" Y="559.7000"/>
    <Corner X="330.3000" Y="560.3000"/>
    <Corner X="329.7000" Y="560.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="329.7000" Y="579.7000"/>
    <Corner X="330.3000" Y="579.7000"/>
    <Corner X="330.3000" Y="580.3000"/>
    <Corner X="329.7000" Y="580.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="329.7000" Y="589.7000"/>
    <Corner X="330.3000" Y="589.7000"/>
    <Corner X="330.3000" Y="590.3000"/>
    <Corner X="329.7000" Y="590.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="329.7000" Y="609.7000"/>
    <Corner X="330.3000" Y="609.7000"/>
    <Corner X="330.3000" Y="610.3000"/>
    <Corner X="329.7000" Y="610.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="329.7000" Y="619.7000"/>
    <Corner X="330.3000" Y="619.7000"/>
    <Corner X="330.3000" Y="620.3000"/>
    <Corner X="329.7000" Y="620.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="339.7000" Y="9.7000"/>
    <Corner X="340.3000" Y="9.7000"/>
    <Corner X="340.3000" Y="10.3000"/>
    <Corner X="339.7000" Y="10.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="339.7000" Y="29.7000"/>
    <Corner X="340.3000" Y="29.7000"/>
    <Corner X="340.3000" Y="30.3000"/>
    <Corner X="339.7000" Y="30.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="339.7000" Y="39.7000"/>
    <Corner X="340.3000" Y="39.7000"/>
    <Corner X="340.3000" Y="40.3000"/>
    <Corner X="339.7000" Y="40.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="339.7000" Y="59.7000"/>
    <Corner X="340.3000" Y="59.7000"/>
    <Corner X="340.3000" Y="60.3000"/>
    <Corner X="339.7000" Y="60.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="339.7000" Y="69.7000"/>
    <Corner X="340.3000" Y="69.7000"/>
    <Corner X="340.3000" Y="70.3000"/>
    <Corner X="339.7000" Y="70.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="339.7000" Y="89.7000"/>
    <Corner X="340.3000" Y="89.7000"/>
    <Corner X="340.3000" Y="90.3000"/>
    <Corner X="339.7000" Y="90.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="339.7000" Y="99.7000"/>
    <Corner X="340.3000" Y="99.7000"/>
    <Corner X="340.3000" Y="100.3000"/>
    <Corner X="339.7000" Y="100.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="339.7000" Y="119.7000"/>
    <Corner X="340.3000" Y="119.7000"/>
    <Corner X="340.3000" Y="120.3000"/>
    <Corner X="339.7000" Y="120.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="339.7000" Y="129.7000"/>
    <Corner X="340.3000" Y="129.7000"/>
    <Corner X="340.3000" Y="130.3000"/>
    <Corner X="339.7000" Y="130.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="339.7000" Y="149.7000"/>
    <Corner X="340.3000" Y="149.7000"/>
    <Corner X="340.3000" Y="150.3000"/>
    <Corner X="339.7000" Y="150.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="339.7000" Y="159.7000"/>
    <Corner X="340.3000" Y="159.7000"/>
    <Corner X="340.3000" Y="160.3000"/>
    <Corner X="339.7000" Y="160.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="339.7000" Y="179.7000"/>
    <Corner X="340.3000" Y="179.7000"/>
    <Corner X="340.3000" Y="180.3000"/>
    <Corner X="339.7000" Y="180.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="339.7000" Y="189.7000"/>
    <Corner X="340.3000" Y="189.7000"/>
    <Corner X="340.3000" Y="190.3000"/>
    <Corner X="339.7000" Y="190.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="339.7000" Y="209.7000"/>
    <Corner X="340.3000" Y="209.7000"/>
    <Corner X="340.3000" Y="210.3000"/>
    <Corner X="339.7000" Y="210.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="339.7000" Y="219.7000"/>
    <Corner X="340.3000" Y="219.7000"/>
    <Corner X="340.3000" Y="220.3000"/>
    <Corner X="339.7000" Y="220.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="339.7000" Y="239.7000"/>
    <Corner X="340.3000" Y="239.7000"/>
    <Corner X="340.3000" Y="240.3000"/>
    <Corner X="339.7000" Y="240.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="339.7000" Y="249.7000"/>
    <Corner X="340.3000" Y="249.7000"/>
    <Corner X="340.3000" Y="250.3000"/>
    <Corner X="339.7000" Y="250.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="339.7000" Y="269.7000"/>
    <Corner X="340.3000" Y="269.7000"/>
    <Corner X="340.3000" Y="270.3000"/>
    <Corner X="339.7000" Y="270.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="339.7000" Y="279.7000"/>
    <Corner X="340.3000" Y="279.7000"/>
    <Corner X="340.3000" Y="280.3000"/>
    <Corner X="339.7000" Y="280.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="339.7000" Y="299.7000"/>
    <Corner X="340.3000" Y="299.7000"/>
    <Corner X="340.3000" Y="300.3000"/>
    <Corner X="339.7000" Y="300.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="339.7000" Y="309.7000"/>
    <Corner X="340.3000" Y="309.7000"/>
    <Corner X="340.3000" Y="310.3000"/>
    <Corner X="339.7000" Y="310.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="339.7000" Y="329.7000"/>
    <Corner X="340.3000" Y="329.7000"/>
    <Corner X="340.3000" Y="330.3000"/>
    <Corner X="339.7000" Y="330.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="339.7000" Y="339.7000"/>
    <Corner X="340.3000" Y="339.7000"/>
    <Corner X="340.3000" Y="340.3000"/>
    <Corner X="339.7000" Y="340.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="339.7000" Y="359.7000"/>
    <Corner X="340.3000" Y="359.7000"/>
    <Corner X="340.3000" Y="360.3000"/>
    <Corner X="339.7000" Y="360.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="339.7000" Y="369.7000"/>
    <Corner X="340.3000" Y="369.7000"/>
    <Corner X="340.3000" Y="370.3000"/>
    <Corner X="339.7000" Y="370.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="339.7000" Y="389.7000"/>
    <Corner X="340.3000" Y="389.7000"/>
    <Corner X="340.3000" Y="390.3000"/>
    <Corner X="339.7000" Y="390.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="339.7000" Y="399.7000"/>
    <Corner X="340.3000" Y="399.7000"/>
    <Corner X="340.3000" Y="400.3000"/>
    <Corner X="339.7000" Y="400.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="339.7000" Y="419.7000"/>
    <Corner X="340.3000" Y="419.7000"/>
    <Corner X="340.3000" Y="420.3000"/>
    <Corner X="339.7000" Y="420.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="339.7000" Y="429.7000"/>
    <Corner X="340.3000" Y="429.7000"/>
    <Corner X="340.3000" Y="430.3000"/>
    <Corner X="339.7000" Y="430.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="339.7000" Y="449.7000"/>
    <Corner X="340.3000" Y="449.7000"/>
    <Corner X="340.3000" Y="450.3000"/>
    <Corner X="339.7000" Y="450.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="339.7000" Y="459.7000"/>
    <Corner X="340.3000" Y="459.7000"/>
    <Corner X="340.3000" Y="460.3000"/>
    <Corner X="339.7000" Y="460.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="339.7000" Y="479.7000"/>
    <Corner X="340.3000" Y="479.7000"/>
    <Corner X="340.3000" Y="480.3000"/>
    <Corner X="339.7000" Y="480.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="339.7000" Y="489.7000"/>
    <Corner X="340.3000" Y="489.7000"/>
    <Corner X="340.3000" Y="490.3000"/>
    <Corner X="339.7000" Y="490.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="339.7000" Y="509.7000"/>
    <Corner X="340.3000" Y="509.7000"/>
    <Corner X="340.3000" Y="510.3000"/>
    <Corner X="339.7000" Y="510.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="339.7000" Y="519.7000"/>
    <Corner X="340.3000" Y="519.7000"/>
    <Corner X="340.3000" Y="520.3000"/>
    <Corner X="339.7000" Y="520.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="339.7000" Y="539.7000"/>
    <Corner X="340.3000" Y="539.7000"/>
    <Corner X="340.3000" Y="540.3000"/>
    <Corner X="339.7000" Y="540.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="339.7000" Y="549.7000"/>
    <Corner X="340.3000" Y="549.7000"/>
    <Corner X="340.3000" Y="550.3000"/>
    <Corner X="339.7000" Y="550.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="339.7000" Y="569.7000"/>
    <Corner X="340.3000" Y="569.7000"/>
    <Corner X="340.3000" Y="570.3000"/>
    <Corner X="339.7000" Y="570.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="339.7000" Y="579.7000"/>
    <Corner X="340.3000" Y="579.7000"/>
    <Corner X="340.3000" Y="580.3000"/>
    <Corner X="339.7000" Y="580.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="339.7000" Y="599.7000"/>
    <Corner X="340.3000" Y="599.7000"/>
    <Corner X="340.3000" Y="600.3000"/>
    <Corner X="339.7000" Y="600.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="339.7000" Y="609.7000"/>
    <Corner X="340.3000" Y="609.7000"/>
    <Corner X="340.3000" Y="610.3000"/>
    <Corner X="339.7000" Y="610.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="339.7000" Y="629.7000"/>
    <Corner X="340.3000" Y="629.7000"/>
    <Corner X="340.3000" Y="630.3000"/>
    <Corner X="339.7000" Y="630.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="349.7000" Y="19.7000"/>
    <Corner X="350.3000" Y="19.7000"/>
    <Corner X="350.3000" Y="20.3000"/>
    <Corner X="349.7000" Y="20.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="349.7000" Y="29.7000"/>
    <Corner X="350.3000" Y="29.7000"/>
    <Corner X="350.3000" Y="30.3000"/>
    <Corner X="349.7000" Y="30.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="349.7000" Y="49.7000"/>
    <Corner X="350.3000" Y="49.7000"/>
    <Corner X="350.3000" Y="50.3000"/>
    <Corner X="349.7000" Y="50.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="349.7000" Y="59.7000"/>
    <Corner X="350.3000" Y="59.7000"/>
    <Corner X="350.3000" Y="60.3000"/>
    <Corner X="349.7000" Y="60.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="349.7000" Y="79.7000"/>
    <Corner X="350.3000" Y="79.7000"/>
    <Corner X="350.3000" Y="80.3000"/>
    <Corner X="349.7000" Y="80.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="349.7000" Y="89.7000"/>
    <Corner X="350.3000" Y="89.7000"/>
    <Corner X="350.3000" Y="90.3000"/>
    <Corner X="349.7000" Y="90.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="349.7000" Y="109.7000"/>
    <Corner X="350.3000" Y="109.7000"/>
    <Corner X="350.3000" Y="110.3000"/>
    <Corner X="349.7000" Y="110.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="349.7000" Y="119.7000"/>
    <Corner X="350.3000" Y="119.7000"/>
    <Corner X="350.3000" Y="120.3000"/>
    <Corner X="349.7000" Y="120.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="349.7000" Y="139.7000"/>
    <Corner X="350.3000" Y="139.7000"/>
    <Corner X="350.3000" Y="140.3000"/>
    <Corner X="349.7000" Y="140.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="349.7000" Y="149.7000"/>
    <Corner X="350.3000" Y="149.7000"/>
    <Corner X="350.3000" Y="150.3000"/>
    <Corner X="349.7000" Y="150.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="349.7000" Y="169.7000"/>
    <Corner X="350.3000" Y="169.7000"/>
    <Corner X="350.3000" Y="170.3000"/>
    <Corner X="349.7000" Y="170.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="349.7000" Y="179.7000"/>
    <Corner X="350.3000" Y="179.7000"/>
    <Corner X="350.3000" Y="180.3000"/>
    <Corner X="349.7000" Y="180.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="349.7000" Y="199.7000"/>
    <Corner X="350.3000" Y="199.7000"/>
    <Corner X="350.3000" Y="200.3000"/>
    <Corner X="349.7000" Y="200.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="349.7000" Y="209.7000"/>
    <Corner X="350.3000" Y="209.7000"/>
    <Corner X="350.3000" Y="210.3000"/>
    <Corner X="349.7000" Y="210.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="349.7000" Y="229.7000"/>
    <Corner X="350.3000" Y="229.7000"/>
    <Corner X="350.3000" Y="230.3000"/>
    <Corner X="349.7000" Y="230.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="349.7000" Y="239.7000"/>
    <Corner X="350.3000" Y="239.7000"/>
    <Corner X="350.3000" Y="240.3000"/>
    <Corner X="349.7000" Y="240.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="349.7000" Y="259.7000"/>
    <Corner X="350.3000" Y="259.7000"/>
    <Corner X="350.3000" Y="260.3000"/>
    <Corner X="349.7000" Y="260.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="349.7000" Y="269.7000"/>
    <Corner X="350.3000" Y="269.7000"/>
    <Corner X="350.3000" Y="270.3000"/>
    <Corner X="349.7000" Y="270.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="349.7000" Y="289.7000"/>
    <Corner X="350.3000" Y="289.7000"/>
    <Corner X="350.3000" Y="290.3000"/>
    <Corner X="349.7000" Y="290.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="349.7000" Y="299.7000"/>
    <Corner X="350.3000" Y="299.7000"/>
    <Corner X="350.3000" Y="300.3000"/>
    <Corner X="349.7000" Y="300.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="349.7000" Y="319.7000"/>
    <Corner X="350.3000" Y="319.7000"/>
    <Corner X="350.3000" Y="320.3000"/>
    <Corner X="349.7000" Y="320.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="349.7000" Y="329.7000"/>
    <Corner X="350.3000" Y="329.7000"/>
    <Corner X="350.3000" Y="330.3000"/>
    <Corner X="349.7000" Y="330.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="349.7000" Y="349.7000"/>
    <Corner X="350.3000" Y="349.7000"/>
    <Corner X="350.3000" Y="350.3000"/>
    <Corner X="349.7000" Y="350.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="349.7000" Y="359.7000"/>
    <Corner X="350.3000" Y="359.7000"/>
    <Corner X="350.3000" Y="360.3000"/>
    <Corner X="349.7000" Y="360.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="349.7000" Y="379.7000"/>
    <Corner X="350.3000" Y="379.7000"/>
    <Corner X="350.3000" Y="380.3000"/>
    <Corner X="349.7000" Y="380.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="349.7000" Y="389.7000"/>
    <Corner X="350.3000" Y="389.7000"/>
    <Corner X="350.3000" Y="390.3000"/>
    <Corner X="349.7000" Y="390.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="349.7000" Y="409.7000"/>
    <Corner X="350.3000" Y="409.7000"/>
    <Corner X="350.3000" Y="410.3000"/>
    <Corner X="349.7000" Y="410.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="349.7000" Y="419.7000"/>
    <Corner X="350.3000" Y="419.7000"/>
    <Corner X="350.3000" Y="420.3000"/>
    <Corner X="349.7000" Y="420.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="349.7000" Y="439.7000"/>
    <Corner X="350.3000" Y="439.7000"/>
    <Corner X="350.3000" Y="440.3000"/>
    <Corner X="349.7000" Y="440.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="349.7000" Y="449.7000"/>
    <Corner X="350.3000" Y="449.7000"/>
    <Corner X="350.3000" Y="450.3000"/>
    <Corner X="349.7000" Y="450.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="349.7000" Y="469.7000"/>
    <Corner X="350.3000" Y="469.7000"/>
    <Corner X="350.3000" Y="470.3000"/>
    <Corner X="349.7000" Y="470.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="349.7000" Y="479.7000"/>
    <Corner X="350.3000" Y="479.7000"/>
    <Corner X="350.3000" Y="480.3000"/>
    <Corner X="349.7000" Y="480.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="349.7000" Y="499.7000"/>
    <Corner X="350.3000" Y="499.7000"/>
    <Corner X="350.3000" Y="500.3000"/>
    <Corner X="349.7000" Y="500.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="349.7000" Y="509.7000"/>
    <Corner X="350.3000" Y="509.7000"/>
    <Corner X="350.3000" Y="510.3000"/>
    <Corner X="349.7000" Y="510.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="349.7000" Y="529.7000"/>
    <Corner X="350.3000" Y="529.7000"/>
    <Corner X="350.3000" Y="530.3000"/>
    <Corner X="349.7000" Y="530.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="349.7000" Y="539.7000"/>
    <Corner X="350.3000" Y="539.7000"/>
    <Corner X="350.3000" Y="540.3000"/>
    <Corner X="349.7000" Y="540.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="349.7000" Y="559.7000"/>
    <Corner X="350.3000" Y="559.7000"/>
    <Corner X="350.3000" Y="560.3000"/>
    <Corner X="349.7000" Y="560.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="349.7000" Y="569.7000"/>
    <Corner X="350.3000" Y="569.7000"/>
    <Corner X="350.3000" Y="570.3000"/>
    <Corner X="349.7000" Y="570.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="349.7000" Y="589.7000"/>
    <Corner X="350.3000" Y="589.7000"/>
    <Corner X="350.3000" Y="590.3000"/>
    <Corner X="349.7000" Y="590.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="349.7000" Y="599.7000"/>
    <Corner X="350.3000" Y="599.7000"/>
    <Corner X="350.3000" Y="600.3000"/>
    <Corner X="349.7000" Y="600.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="349.7000" Y="619.7000"/>
    <Corner X="350.3000" Y="619.7000"/>
    <Corner X="350.3000" Y="620.3000"/>
    <Corner X="349.7000" Y="620.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="349.7000" Y="629.7000"/>
    <Corner X="350.3000" Y="629.7000"/>
    <Corner X="350.3000" Y="630.3000"/>
    <Corner X="349.7000" Y="630.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="359.7000" Y="9.7000"/>
    <Corner X="360.3000" Y="9.7000"/>
    <Corner X="360.3000" Y="10.3000"/>
    <Corner X="359.7000" Y="10.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="359.7000" Y="19.7000"/>
    <Corner X="360.3000" Y="19.7000"/>
    <Corner X="360.3000" Y="20.3000"/>
    <Corner X="359.7000" Y="20.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="359.7000" Y="39.7000"/>
    <Corner X="360.3000" Y="39.7000"/>
    <Corner X="360.3000" Y="40.3000"/>
    <Corner X="359.7000" Y="40.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="359.7000" Y="49.7000"/>
    <Corner X="360.3000" Y="49.7000"/>
    <Corner X="360.3000" Y="50.3000"/>
    <Corner X="359.7000" Y="50.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="359.7000" Y="69.7000"/>
    <Corner X="360.3000" Y="69.7000"/>
    <Corner X="360.3000" Y="70.3000"/>
    <Corner X="359.7000" Y="70.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="359.7000" Y="79.7000"/>
    <Corner X="360.3000" Y="79.7000"/>
    <Corner X="360.3000" Y="80.3000"/>
    <Corner X="359.7000" Y="80.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="359.7000" Y="99.7000"/>
    <Corner X="360.3000" Y="99.7000"/>
    <Corner X="360.3000" Y="100.3000"/>
    <Corner X="359.7000" Y="100.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="359.7000" Y="109.7000"/>
    <Corner X="360.3000" Y="109.7000"/>
    <Corner X="360.3000" Y="110.3000"/>
    <Corner X="359.7000" Y="110.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="359.7000" Y="129.7000"/>
    <Corner X="360.3000" Y="129.7000"/>
    <Corner X="360.3000" Y="130.3000"/>
    <Corner X="359.7000" Y="130.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="359.7000" Y="139.7000"/>
    <Corner X="360.3000" Y="139.7000"/>
    <Corner X="360.3000" Y="140.3000"/>
    <Corner X="359.7000" Y="140.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="359.7000" Y="159.7000"/>
    <Corner X="360.3000" Y="159.7000"/>
    <Corner X="360.3000" Y="160.3000"/>
    <Corner X="359.7000" Y="160.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="359.7000" Y="169.7000"/>
    <Corner X="360.3000" Y="169.7000"/>
    <Corner X="360.3000" Y="170.3000"/>
    <Corner X="359.7000" Y="170.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="359.7000" Y="189.7000"/>
    <Corner X="360.3000" Y="189.7000"/>
    <Corner X="360.3000" Y="190.3000"/>
    <Corner X="359.7000" Y="190.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="359.7000" Y="199.7000"/>
    <Corner X="360.3000" Y="199.7000"/>
    <Corner X="360.3000" Y="200.3000"/>
    <Corner X="359.7000" Y="200.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="359.7000" Y="219.7000"/>
    <Corner X="360.3000" Y="219.7000"/>
    <Corner X="360.3000" Y="220.3000"/>
    <Corner X="359.7000" Y="220.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="359.7000" Y="229.7000"/>
    <Corner X="360.3000" Y="229.7000"/>
    <Corner X="360.3000" Y="230.3000"/>
    <Corner X="359.7000" Y="230.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="359.7000" Y="249.7000"/>
    <Corner X="360.3000" Y="249.7000"/>
    <Corner X="360.3000" Y="250.3000"/>
    <Corner X="359.7000" Y="250.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="359.7000" Y="259.7000"/>
    <Corner X="360.3000" Y="259.7000"/>
    <Corner X="360.3000" Y="260.3000"/>
    <Corner X="359.7000" Y="260.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="359.7000" Y="279.7000"/>
    <Corner X="360.3000" Y="279.7000"/>
    <Corner X="360.3000" Y="280.3000"/>
    <Corner X="359.7000" Y="280.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="359.7000" Y="289.7000"/>
    <Corner X="360.3000" Y="289.7000"/>
    <Corner X="360.3000" Y="290.3000"/>
    <Corner X="359.7000" Y="290.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="359.7000" Y="309.7000"/>
    <Corner X="360.3000" Y="309.7000"/>
    <Corner X="360.3000" Y="310.3000"/>
    <Corner X="359.7000" Y="310.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="359.7000" Y="319.7000"/>
    <Corner X="360.3000" Y="319.7000"/>
    <Corner X="360.3000" Y="320.3000"/>
    <Corner X="359.7000" Y="320.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="359.7000" Y="339.7000"/>
    <Corner X="360.3000" Y="339.7000"/>
    <Corner X="360.3000" Y="340.3000"/>
    <Corner X="359.7000" Y="340.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="359.7000" Y="349.7000"/>
    <Corner X="360.3000" Y="349.7000"/>
    <Corner X="360.3000" Y="350.3000"/>
    <Corner X="359.7000" Y="350.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="359.7000" Y="369.7000"/>
    <Corner X="360.3000" Y="369.7000"/>
    <Corner X="360.3000" Y="370.3000"/>
    <Corner X="359.7000" Y="370.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="359.7000" Y="379.7000"/>
    <Corner X="360.3000" Y="379.7000"/>
    <Corner X="360.3000" Y="380.3000"/>
    <Corner X="359.7000" Y="380.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="359.7000" Y="399.7000"/>
    <Corner X="360.3000" Y="399.7000"/>
    <Corner X="360.3000" Y="400.3000"/>
    <Corner X="359.7000" Y="400.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="359.7000" Y="409.7000"/>
    <Corner X="360.3000" Y="409.7000"/>
    <Corner X="360.3000" Y="410.3000"/>
    <Corner X="359.7000" Y="410.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="359.7000" Y="429.7000"/>
    <Corner X="360.3000" Y="429.7000"/>
    <Corner X="360.3000" Y="430.3000"/>
    <Corner X="359.7000" Y="430.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="359.7000" Y="439.7000"/>
    <Corner X="360.3000" Y="439.7000"/>
    <Corner X="360.3000" Y="440.3000"/>
    <Corner X="359.7000" Y="440.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="359.7000" Y="459.7000"/>
    <Corner X="360.3000" Y="459.7000"/>
    <Corner X="360.3000" Y="460.3000"/>
    <Corner X="359.7000" Y="460.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="359.7000" Y="469.7000"/>
    <Corner X="360.3000" Y="469.7000"/>
    <Corner X="360.3000" Y="470.3000"/>
    <Corner X="359.7000" Y="470.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="359.7000" Y="489.7000"/>
    <Corner X="360.3000" Y="489.7000"/>
    <Corner X="360.3000" Y="490.3000"/>
    <Corner X="359.7000" Y="490.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="359.7000" Y="499.7000"/>
    <Corner X="360.3000" Y="499.7000"/>
    <Corner X="360.3000" Y="500.3000"/>
    <Corner X="359.7000" Y="500.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="359.7000" Y="519.7000"/>
    <Corner X="360.3000" Y="519.7000"/>
    <Corner X="360.3000" Y="520.3000"/>
    <Corner X="359.7000" Y="520.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="359.7000" Y="529.7000"/>
    <Corner X="360.3000" Y="529.7000"/>
    <Corner X="360.3000" Y="530.3000"/>
    <Corner X="359.7000" Y="530.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="359.7000" Y="549.7000"/>
    <Corner X="360.3000" Y="549.7000"/>
    <Corner X="360.3000" Y="550.3000"/>
    <Corner X="359.7000" Y="550.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="359.7000" Y="559.7000"/>
    <Corner X="360.3000" Y="559.7000"/>
    <Corner X="360.3000" Y="560.3000"/>
    <Corner X="359.7000" Y="560.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="359.7000" Y="579.7000"/>
    <Corner X="360.3000" Y="579.7000"/>
    <Corner X="360.3000" Y="580.3000"/>
    <Corner X="359.7000" Y="580.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="359.7000" Y="589.7000"/>
    <Corner X="360.3000" Y="589.7000"/>
    <Corner X="360.3000" Y="590.3000"/>
    <Corner X="359.7000" Y="590.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="359.7000" Y="609.7000"/>
    <Corner X="360.3000" Y="609.7000"/>
    <Corner X="360.3000" Y="610.3000"/>
    <Corner X="359.7000" Y="610.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="359.7000" Y="619.7000"/>
    <Corner X="360.3000" Y="619.7000"/>
    <Corner X="360.3000" Y="620.3000"/>
    <Corner X="359.7000" Y="620.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="369.7000" Y="9.7000"/>
    <Corner X="370.3000" Y="9.7000"/>
    <Corner X="370.3000" Y="10.3000"/>
    <Corner X="369.7000" Y="10.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="369.7000" Y="29.7000"/>
    <Corner X="370.3000" Y="29.7000"/>
    <Corner X="370.3000" Y="30.3000"/>
    <Corner X="369.7000" Y="30.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="369.7000" Y="39.7000"/>
    <Corner X="370.3000" Y="39.7000"/>
    <Corner X="370.3000" Y="40.3000"/>
    <Corner X="369.7000" Y="40.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="369.7000" Y="59.7000"/>
    <Corner X="370.3000" Y="59.7000"/>
    <Corner X="370.3000" Y="60.3000"/>
    <Corner X="369.7000" Y="60.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="369.7000" Y="69.7000"/>
    <Corner X="370.3000" Y="69.7000"/>
    <Corner X="370.3000" Y="70.3000"/>
    <Corner X="369.7000" Y="70.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="369.7000" Y="89.7000"/>
    <Corner X="370.3000" Y="89.7000"/>
    <Corner X="370.3000" Y="90.3000"/>
    <Corner X="369.7000" Y="90.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="369.7000" Y="99.7000"/>
    <Corner X="370.3000" Y="99.7000"/>
    <Corner X="370.3000" Y="100.3000"/>
    <Corner X="369.7000" Y="100.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="369.7000" Y="119.7000"/>
    <Corner X="370.3000" Y="119.7000"/>
    <Corner X="370.3000" Y="120.3000"/>
    <Corner X="369.7000" Y="120.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="369.7000" Y="129.7000"/>
    <Corner X="370.3000" Y="129.7000"/>
    <Corner X="370.3000" Y="130.3000"/>
    <Corner X="369.7000" Y="130.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="369.7000" Y="149.7000"/>
    <Corner X="370.3000" Y="149.7000"/>
    <Corner X="370.3000" Y="150.3000"/>
    <Corner X="369.7000" Y="150.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="369.7000" Y="159.7000"/>
    <Corner X="370.3000" Y="159.7000"/>
    <Corner X="370.3000" Y="160.3000"/>
    <Corner X="369.7000" Y="160.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="369.7000" Y="179.7000"/>
    <Corner X="370.3000" Y="179.7000"/>
    <Corner X="370.3000" Y="180.3000"/>
    <Corner X="369.7000" Y="180.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="369.7000" Y="189.7000"/>
    <Corner X="370.3000" Y="189.7000"/>
    <Corner X="370.3000" Y="190.3000"/>
    <Corner X="369.7000" Y="190.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="369.7000" Y="209.7000"/>
    <Corner X="370.3000" Y="209.7000"/>
    <Corner X="370.3000" Y="210.3000"/>
    <Corner X="369.7000" Y="210.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="369.7000" Y="219.7000"/>
    <Corner X="370.3000" Y="219.7000"/>
    <Corner X="370.3000" Y="220.3000"/>
    <Corner X="369.7000" Y="220.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="369.7000" Y="239.7000"/>
    <Corner X="370.3000" Y="239.7000"/>
    <Corner X="370.3000" Y="240.3000"/>
    <Corner X="369.7000" Y="240.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="369.7000" Y="249.7000"/>
    <Corner X="370.3000" Y="249.7000"/>
    <Corner X="370.3000" Y="250.3000"/>
    <Corner X="369.7000" Y="250.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="369.7000" Y="269.7000"/>
    <Corner X="370.3000" Y="269.7000"/>
    <Corner X="370.3000" Y="270.3000"/>
    <Corner X="369.7000" Y="270.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="369.7000" Y="279.7000"/>
    <Corner X="370.3000" Y="279.7000"/>
    <Corner X="370.3000" Y="280.3000"/>
    <Corner X="369.7000" Y="280.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="369.7000" Y="299.7000"/>
    <Corner X="370.3000" Y="299.7000"/>
    <Corner X="370.3000" Y="300.3000"/>
    <Corner X="369.7000" Y="300.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="369.7000" Y="309.7000"/>
    <Corner X="370.3000" Y="309.7000"/>
    <Corner X="370.3000" Y="310.3000"/>
    <Corner X="369.7000" Y="310.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="369.7000" Y="329.7000"/>
    <Corner X="370.3000" Y="329.7000"/>
    <Corner X="370.3000" Y="330.3000"/>
    <Corner X="369.7000" Y="330.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="369.7000" Y="339.7000"/>
    <Corner X="370.3000" Y="339.7000"/>
    <Corner X="370.3000" Y="340.3000"/>
    <Corner X="369.7000" Y="340.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="369.7000" Y="359.7000"/>
    <Corner X="370.3000" Y="359.7000"/>
    <Corner X="370.3000" Y="360.3000"/>
    <Corner X="369.7000" Y="360.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="369.7000" Y="369.7000"/>
    <Corner X="370.3000" Y="369.7000"/>
    <Corner X="370.3000" Y="370.3000"/>
    <Corner X="369.7000" Y="370.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="369.7000" Y="389.7000"/>
    <Corner X="370.3000" Y="389.7000"/>
    <Corner X="370.3000" Y="390.3000"/>
    <Corner X="369.7000" Y="390.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="369.7000" Y="399.7000"/>
    <Corner X="370.3000" Y="399.7000"/>
    <Corner X="370.3000" Y="400.3000"/>
    <Corner X="369.7000" Y="400.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="369.7000" Y="419.7000"/>
    <Corner X="370.3000" Y="419.7000"/>
    <Corner X="370.3000" Y="420.3000"/>
    <Corner X="369.7000" Y="420.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="369.7000" Y="429.7000"/>
    <Corner X="370.3000" Y="429.7000"/>
    <Corner X="370.3000" Y="430.3000"/>
    <Corner X="369.7000" Y="430.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="369.7000" Y="449.7000"/>
    <Corner X="370.3000" Y="449.7000"/>
    <Corner X="370.3000" Y="450.3000"/>
    <Corner X="369.7000" Y="450.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="369.7000" Y="459.7000"/>
    <Corner X="370.3000" Y="459.7000"/>
    <Corner X="370.3000" Y="460.3000"/>
    <Corner X="369.7000" Y="460.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="369.7000" Y="479.7000"/>
    <Corner X="370.3000" Y="479.7000"/>
    <Corner X="370.3000" Y="480.3000"/>
    <Corner X="369.7000" Y="480.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="369.7000" Y="489.7000"/>
    <Corner X="370.3000" Y="489.7000"/>
    <Corner X="370.3000" Y="490.3000"/>
    <Corner X="369.7000" Y="490.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="369.7000" Y="509.7000"/>
    <Corner X="370.3000" Y="509.7000"/>
    <Corner X="370.3000" Y="510.3000"/>
    <Corner X="369.7000" Y="510.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="369.7000" Y="519.7000"/>
    <Corner X="370.3000" Y="519.7000"/>
    <Corner X="370.3000" Y="520.3000"/>
    <Corner X="369.7000" Y="520.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="369.7000" Y="539.7000"/>
    <Corner X="370.3000" Y="539.7000"/>
    <Corner X="370.3000" Y="540.3000"/>
    <Corner X="369.7000" Y="540.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="369.7000" Y="549.7000"/>
    <Corner X="370.3000" Y="549.7000"/>
    <Corner X="370.3000" Y="550.3000"/>
    <Corner X="369.7000" Y="550.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="369.7000" Y="569.7000"/>
    <Corner X="370.3000" Y="569.7000"/>
    <Corner X="370.3000" Y="570.3000"/>
    <Corner X="369.7000" Y="570.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="369.7000" Y="579.7000"/>
    <Corner X="370.3000" Y="579.7000"/>
    <Corner X="370.3000" Y="580.3000"/>
    <Corner X="369.7000" Y="580.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="369.7000" Y="599.7000"/>
    <Corner X="370.3000" Y="599.7000"/>
    <Corner X="370.3000" Y="600.3000"/>
    <Corner X="369.7000" Y="600.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="369.7000" Y="609.7000"/>
    <Corner X="370.3000" Y="609.7000"/>
    <Corner X="370.3000" Y="610.3000"/>
    <Corner X="369.7000" Y="610.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="369.7000" Y="629.7000"/>
    <Corner X="370.3000" Y="629.7000"/>
    <Corner X="370.3000" Y="630.3000"/>
    <Corner X="369.7000" Y="630.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="379.7000" Y="19.7000"/>
    <Corner X="380.3000" Y="19.7000"/>
    <Corner X="380.3000" Y="20.3000"/>
    <Corner X="379.7000" Y="20.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="379.7000" Y="29.7000"/>
    <Corner X="380.3000" Y="29.7000"/>
    <Corner X="380.3000" Y="30.3000"/>
    <Corner X="379.7000" Y="30.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="379.7000" Y="49.7000"/>
    <Corner X="380.3000" Y="49.7000"/>
    <Corner X="380.3000" Y="50.3000"/>
    <Corner X="379.7000" Y="50.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="379.7000" Y="59.7000"/>
    <Corner X="380.3000" Y="59.7000"/>
    <Corner X="380.3000" Y="60.3000"/>
    <Corner X="379.7000" Y="60.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="379.7000" Y="79.7000"/>
    <Corner X="380.3000" Y="79.7000"/>
    <Corner X="380.3000" Y="80.3000"/>
    <Corner X="379.7000" Y="80.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="379.7000" Y="89.7000"/>
    <Corner X="380.3000" Y="89.7000"/>
    <Corner X="380.3000" Y="90.3000"/>
    <Corner X="379.7000" Y="90.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="379.7000" Y="109.7000"/>
    <Corner X="380.3000" Y="109.7000"/>
    <Corner X="380.3000" Y="110.3000"/>
    <Corner X="379.7000" Y="110.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="379.7000" Y="119.7000"/>
    <Corner X="380.3000" Y="119.7000"/>
    <Corner X="380.3000" Y="120.3000"/>
    <Corner X="379.7000" Y="120.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="379.7000" Y="139.7000"/>
    <Corner X="380.3000" Y="139.7000"/>
    <Corner X="380.3000" Y="140.3000"/>
    <Corner X="379.7000" Y="140.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="379.7000" Y="149.7000"/>
    <Corner X="380.3000" Y="149.7000"/>
    <Corner X="380.3000" Y="150.3000"/>
    <Corner X="379.7000" Y="150.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="379.7000" Y="169.7000"/>
    <Corner X="380.3000" Y="169.7000"/>
    <Corner X="380.3000" Y="170.3000"/>
    <Corner X="379.7000" Y="170.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="379.7000" Y="179.7000"/>
    <Corner X="380.3000" Y="179.7000"/>
    <Corner X="380.3000" Y="180.3000"/>
    <Corner X="379.7000" Y="180.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="379.7000" Y="199.7000"/>
    <Corner X="380.3000" Y="199.7000"/>
    <Corner X="380.3000" Y="200.3000"/>
    <Corner X="379.7000" Y="200.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="379.7000" Y="209.7000"/>
    <Corner X="380.3000" Y="209.7000"/>
    <Corner X="380.3000" Y="210.3000"/>
    <Corner X="379.7000" Y="210.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="379.7000" Y="229.7000"/>
    <Corner X="380.3000" Y="229.7000"/>
    <Corner X="380.3000" Y="230.3000"/>
    <Corner X="379.7000" Y="230.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="379.7000" Y="239.7000"/>
    <Corner X="380.3000" Y="239.7000"/>
    <Corner X="380.3000" Y="240.3000"/>
    <Corner X="379.7000" Y="240.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="379.7000" Y="259.7000"/>
    <Corner X="380.3000" Y="259.7000"/>
    <Corner X="380.3000" Y="260.3000"/>
    <Corner X="379.7000" Y="260.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="379.7000" Y="269.7000"/>
    <Corner X="380.3000" Y="269.7000"/>
    <Corner X="380.3000" Y="270.3000"/>
    <Corner X="379.7000" Y="270.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="379.7000" Y="289.7000"/>
    <Corner X="380.3000" Y="289.7000"/>
    <Corner X="380.3000" Y="290.3000"/>
    <Corner X="379.7000" Y="290.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="379.7000" Y="299.7000"/>
    <Corner X="380.3000" Y="299.7000"/>
    <Corner X="380.3000" Y="300.3000"/>
    <Corner X="379.7000" Y="300.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="379.7000" Y="319.7000"/>
    <Corner X="380.3000" Y="319.7000"/>
    <Corner X="380.3000" Y="320.3000"/>
    <Corner X="379.7000" Y="320.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="379.7000" Y="329.7000"/>
    <Corner X="380.3000" Y="329.7000"/>
    <Corner X="380.3000" Y="330.3000"/>
    <Corner X="379.7000" Y="330.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="379.7000" Y="349.7000"/>
    <Corner X="380.3000" Y="349.7000"/>
    <Corner X="380.3000" Y="350.3000"/>
    <Corner X="379.7000" Y="350.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="379.7000" Y="359.7000"/>
    <Corner X="380.3000" Y="359.7000"/>
    <Corner X="380.3000" Y="360.3000"/>
    <Corner X="379.7000" Y="360.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="379.7000" Y="379.7000"/>
    <Corner X="380.3000" Y="379.7000"/>
    <Corner X="380.3000" Y="380.3000"/>
    <Corner X="379.7000" Y="380.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="379.7000" Y="389.7000"/>
    <Corner X="380.3000" Y="389.7000"/>
    <Corner X="380.3000" Y="390.3000"/>
    <Corner X="379.7000" Y="390.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="379.7000" Y="409.7000"/>
    <Corner X="380.3000" Y="409.7000"/>
    <Corner X="380.3000" Y="410.3000"/>
    <Corner X="379.7000" Y="410.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="379.7000" Y="419.7000"/>
    <Corner X="380.3000" Y="419.7000"/>
    <Corner X="380.3000" Y="420.3000"/>
    <Corner X="379.7000" Y="420.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="379.7000" Y="439.7000"/>
    <Corner X="380.3000" Y="439.7000"/>
    <Corner X="380.3000" Y="440.3000"/>
    <Corner X="379.7000" Y="440.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="379.7000" Y="449.7000"/>
    <Corner X="380.3000" Y="449.7000"/>
    <Corner X="380.3000" Y="450.3000"/>
    <Corner X="379.7000" Y="450.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="379.7000" Y="469.7000"/>
    <Corner X="380.3000" Y="469.7000"/>
    <Corner X="380.3000" Y="470.3000"/>
    <Corner X="379.7000" Y="470.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="379.7000" Y="479.7000"/>
    <Corner X="380.3000" Y="479.7000"/>
    <Corner X="380.3000" Y="480.3000"/>
    <Corner X="379.7000" Y="480.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="379.7000" Y="499.7000"/>
    <Corner X="380.3000" Y="499.7000"/>
    <Corner X="380.3000" Y="500.3000"/>
    <Corner X="379.7000" Y="500.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="379.7000" Y="509.7000"/>
    <Corner X="380.3000" Y="509.7000"/>
    <Corner X="380.3000" Y="510.3000"/>
    <Corner X="379.7000" Y="510.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="379.7000" Y="529.7000"/>
    <Corner X="380.3000" Y="529.7000"/>
    <Corner X="380.3000" Y="530.3000"/>
    <Corner X="379.7000" Y="530.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="379.7000" Y="539.7000"/>
    <Corner X="380.3000" Y="539.7000"/>
    <Corner X="380.3000" Y="540.3000"/>
    <Corner X="379.7000" Y="540.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="379.7000" Y="559.7000"/>
    <Corner X="380.3000" Y="559.7000"/>
    <Corner X="380.3000" Y="560.3000"/>
    <Corner X="379.7000" Y="560.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="379.7000" Y="569.7000"/>
    <Corner X="380.3000" Y="569.7000"/>
    <Corner X="380.3000" Y="570.3000"/>
    <Corner X="379.7000" Y="570.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="379.7000" Y="589.7000"/>
    <Corner X="380.3000" Y="589.7000"/>
    <Corner X="380.3000" Y="590.3000"/>
    <Corner X="379.7000" Y="590.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="379.7000" Y="599.7000"/>
    <Corner X="380.3000" Y="599.7000"/>
    <Corner X="380.3000" Y="600.3000"/>
    <Corner X="379.7000" Y="600.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="379.7000" Y="619.7000"/>
    <Corner X="380.3000" Y="619.7000"/>
    <Corner X="380.3000" Y="620.3000"/>
    <Corner X="379.7000" Y="620.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="379.7000" Y="629.7000"/>
    <Corner X="380.3000" Y="629.7000"/>
    <Corner X="380.3000" Y="630.3000"/>
    <Corner X="379.7000" Y="630.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="389.7000" Y="9.7000"/>
    <Corner X="390.3000" Y="9.7000"/>
    <Corner X="390.3000" Y="10.3000"/>
    <Corner X="389.7000" Y="10.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="389.7000" Y="19.7000"/>
    <Corner X="390.3000" Y="19.7000"/>
    <Corner X="390.3000" Y="20.3000"/>
    <Corner X="389.7000" Y="20.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="389.7000" Y="39.7000"/>
    <Corner X="390.3000" Y="39.7000"/>
    <Corner X="390.3000" Y="40.3000"/>
    <Corner X="389.7000" Y="40.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="389.7000" Y="49.7000"/>
    <Corner X="390.3000" Y="49.7000"/>
    <Corner X="390.3000" Y="50.3000"/>
    <Corner X="389.7000" Y="50.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="389.7000" Y="69.7000"/>
    <Corner X="390.3000" Y="69.7000"/>
    <Corner X="390.3000" Y="70.3000"/>
    <Corner X="389.7000" Y="70.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="389.7000" Y="79.7000"/>
    <Corner X="390.3000" Y="79.7000"/>
    <Corner X="390.3000" Y="80.3000"/>
    <Corner X="389.7000" Y="80.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="389.7000" Y="99.7000"/>
    <Corner X="390.3000" Y="99.7000"/>
    <Corner X="390.3000" Y="100.3000"/>
    <Corner X="389.7000" Y="100.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="389.7000" Y="109.7000"/>
    <Corner X="390.3000" Y="109.7000"/>
    <Corner X="390.3000" Y="110.3000"/>
    <Corner X="389.7000" Y="110.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="389.7000" Y="129.7000"/>
    <Corner X="390.3000" Y="129.7000"/>
    <Corner X="390.3000" Y="130.3000"/>
    <Corner X="389.7000" Y="130.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="389.7000" Y="139.7000"/>
    <Corner X="390.3000" Y="139.7000"/>
    <Corner X="390.3000" Y="140.3000"/>
    <Corner X="389.7000" Y="140.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="389.7000" Y="159.7000"/>
    <Corner X="390.3000" Y="159.7000"/>
    <Corner X="390.3000" Y="160.3000"/>
    <Corner X="389.7000" Y="160.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="389.7000" Y="169.7000"/>
    <Corner X="390.3000" Y="169.7000"/>
    <Corner X="390.3000" Y="170.3000"/>
    <Corner X="389.7000" Y="170.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="389.7000" Y="189.7000"/>
    <Corner X="390.3000" Y="189.7000"/>
    <Corner X="390.3000" Y="190.3000"/>
    <Corner X="389.7000" Y="190.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="389.7000" Y="199.7000"/>
    <Corner X="390.3000" Y="199.7000"/>
    <Corner X="390.3000" Y="200.3000"/>
    <Corner X="389.7000" Y="200.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="389.7000" Y="219.7000"/>
    <Corner X="390.3000" Y="219.7000"/>
    <Corner X="390.3000" Y="220.3000"/>
    <Corner X="389.7000" Y="220.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="389.7000" Y="229.7000"/>
    <Corner X="390.3000" Y="229.7000"/>
    <Corner X="390.3000" Y="230.3000"/>
    <Corner X="389.7000" Y="230.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="389.7000" Y="249.7000"/>
    <Corner X="390.3000" Y="249.7000"/>
    <Corner X="390.3000" Y="250.3000"/>
    <Corner X="389.7000" Y="250.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="389.7000" Y="259.7000"/>
    <Corner X="390.3000" Y="259.7000"/>
    <Corner X="390.3000" Y="260.3000"/>
    <Corner X="389.7000" Y="260.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="389.7000" Y="279.7000"/>
    <Corner X="390.3000" Y="279.7000"/>
    <Corner X="390.3000" Y="280.3000"/>
    <Corner X="389.7000" Y="280.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="389.7000" Y="289.7000"/>
    <Corner X="390.3000" Y="289.7000"/>
    <Corner X="390.3000" Y="290.3000"/>
    <Corner X="389.7000" Y="290.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="389.7000" Y="309.7000"/>
    <Corner X="390.3000" Y="309.7000"/>
    <Corner X="390.3000" Y="310.3000"/>
    <Corner X="389.7000" Y="310.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="389.7000" Y="319.7000"/>
    <Corner X="390.3000" Y="319.7000"/>
    <Corner X="390.3000" Y="320.3000"/>
    <Corner X="389.7000" Y="320.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="389.7000" Y="339.7000"/>
    <Corner X="390.3000" Y="339.7000"/>
    <Corner X="390.3000" Y="340.3000"/>
    <Corner X="389.7000" Y="340.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="389.7000" Y="349.7000"/>
    <Corner X="390.3000" Y="349.7000"/>
    <Corner X="390.3000" Y="350.3000"/>
    <Corner X="389.7000" Y="350.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="389.7000" Y="369.7000"/>
    <Corner X="390.3000" Y="369.7000"/>
    <Corner X="390.3000" Y="370.3000"/>
    <Corner X="389.7000" Y="370.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="389.7000" Y="379.7000"/>
    <Corner X="390.3000" Y="379.7000"/>
    <Corner X="390.3000" Y="380.3000"/>
    <Corner X="389.7000" Y="380.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="389.7000" Y="399.7000"/>
    <Corner X="390.3000" Y="399.7000"/>
    <Corner X="390.3000" Y="400.3000"/>
    <Corner X="389.7000" Y="400.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="389.7000" Y="409.7000"/>
    <Corner X="390.3000" Y="409.7000"/>
    <Corner X="390.3000" Y="410.3000"/>
    <Corner X="389.7000" Y="410.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="389.7000" Y="429.7000"/>
    <Corner X="390.3000" Y="429.7000"/>
    <Corner X="390.3000" Y="430.3000"/>
    <Corner X="389.7000" Y="430.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="389.7000" Y="439.7000"/>
    <Corner X="390.3000" Y="439.7000"/>
    <Corner X="390.3000" Y="440.3000"/>
    <Corner X="389.7000" Y="440.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="389.7000" Y="459.7000"/>
    <Corner X="390.3000" Y="459.7000"/>
    <Corner X="390.3000" Y="460.3000"/>
    <Corner X="389.7000" Y="460.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="389.7000" Y="469.7000"/>
    <Corner X="390.3000" Y="469.7000"/>
    <Corner X="390.3000" Y="470.3000"/>
    <Corner X="389.7000" Y="470.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="389.7000" Y="489.7000"/>
    <Corner X="390.3000" Y="489.7000"/>
    <Corner X="390.3000" Y="490.3000"/>
    <Corner X="389.7000" Y="490.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="389.7000" Y="499.7000"/>
    <Corner X="390.3000" Y="499.7000"/>
    <Corner X="390.3000" Y="500.3000"/>
    <Corner X="389.7000" Y="500.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="389.7000" Y="519.7000"/>
    <Corner X="390.3000" Y="519.7000"/>
    <Corner X="390.3000" Y="520.3000"/>
    <Corner X="389.7000" Y="520.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="389.7000" Y="529.7000"/>
    <Corner X="390.3000" Y="529.7000"/>
    <Corner X="390.3000" Y="530.3000"/>
    <Corner X="389.7000" Y="530.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="389.7000" Y="549.7000"/>
    <Corner X="390.3000" Y="549.7000"/>
    <Corner X="390.3000" Y="550.3000"/>
    <Corner X="389.7000" Y="550.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="389.7000" Y="559.7000"/>
    <Corner X="390.3000" Y="559.7000"/>
    <Corner X="390.3000" Y="560.3000"/>
    <Corner X="389.7000" Y="560.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="389.7000" Y="579.7000"/>
    <Corner X="390.3000" Y="579.7000"/>
    <Corner X="390.3000" Y="580.3000"/>
    <Corner X="389.7000" Y="580.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="389.7000" Y="589.7000"/>
    <Corner X="390.3000" Y="589.7000"/>
    <Corner X="390.3000" Y="590.3000"/>
    <Corner X="389.7000" Y="590.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="389.7000" Y="609.7000"/>
    <Corner X="390.3000" Y="609.7000"/>
    <Corner X="390.3000" Y="610.3000"/>
    <Corner X="389.7000" Y="610.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="389.7000" Y="619.7000"/>
    <Corner X="390.3000" Y="619.7000"/>
    <Corner X="390.3000" Y="620.3000"/>
    <Corner X="389.7000" Y="620.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="399.7000" Y="9.7000"/>
    <Corner X="400.3000" Y="9.7000"/>
    <Corner X="400.3000" Y="10.3000"/>
    <Corner X="399.7000" Y="10.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="399.7000" Y="29.7000"/>
    <Corner X="400.3000" Y="29.7000"/>
    <Corner X="400.3000" Y="30.3000"/>
    <Corner X="399.7000" Y="30.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="399.7000" Y="39.7000"/>
    <Corner X="400.3000" Y="39.7000"/>
    <Corner X="400.3000" Y="40.3000"/>
    <Corner X="399.7000" Y="40.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="399.7000" Y="59.7000"/>
    <Corner X="400.3000" Y="59.7000"/>
    <Corner X="400.3000" Y="60.3000"/>
    <Corner X="399.7000" Y="60.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="399.7000" Y="69.7000"/>
    <Corner X="400.3000" Y="69.7000"/>
    <Corner X="400.3000" Y="70.3000"/>
    <Corner X="399.7000" Y="70.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="399.7000" Y="89.7000"/>
    <Corner X="400.3000" Y="89.7000"/>
    <Corner X="400.3000" Y="90.3000"/>
    <Corner X="399.7000" Y="90.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="399.7000" Y="99.7000"/>
    <Corner X="400.3000" Y="99.7000"/>
    <Corner X="400.3000" Y="100.3000"/>
    <Corner X="399.7000" Y="100.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="399.7000" Y="119.7000"/>
    <Corner X="400.3000" Y="119.7000"/>
    <Corner X="400.3000" Y="120.3000"/>
    <Corner X="399.7000" Y="120.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="399.7000" Y="129.7000"/>
    <Corner X="400.3000" Y="129.7000"/>
    <Corner X="400.3000" Y="130.3000"/>
    <Corner X="399.7000" Y="130.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="399.7000" Y="149.7000"/>
    <Corner X="400.3000" Y="149.7000"/>
    <Corner X="400.3000" Y="150.3000"/>
    <Corner X="399.7000" Y="150.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="399.7000" Y="159.7000"/>
    <Corner X="400.3000" Y="159.7000"/>
    <Corner X="400.3000" Y="160.3000"/>
    <Corner X="399.7000" Y="160.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="399.7000" Y="179.7000"/>
    <Corner X="400.3000" Y="179.7000"/>
    <Corner X="400.3000" Y="180.3000"/>
    <Corner X="399.7000" Y="180.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="399.7000" Y="189.7000"/>
    <Corner X="400.3000" Y="189.7000"/>
    <Corner X="400.3000" Y="190.3000"/>
    <Corner X="399.7000" Y="190.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="399.7000" Y="209.7000"/>
    <Corner X="400.3000" Y="209.7000"/>
    <Corner X="400.3000" Y="210.3000"/>
    <Corner X="399.7000" Y="210.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="399.7000" Y="219.7000"/>
    <Corner X="400.3000" Y="219.7000"/>
    <Corner X="400.3000" Y="220.3000"/>
    <Corner X="399.7000" Y="220.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="399.7000" Y="239.7000"/>
    <Corner X="400.3000" Y="239.7000"/>
    <Corner X="400.3000" Y="240.3000"/>
    <Corner X="399.7000" Y="240.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="399.7000" Y="249.7000"/>
    <Corner X="400.3000" Y="249.7000"/>
    <Corner X="400.3000" Y="250.3000"/>
    <Corner X="399.7000" Y="250.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="399.7000" Y="269.7000"/>
    <Corner X="400.3000" Y="269.7000"/>
    <Corner X="400.3000" Y="270.3000"/>
    <Corner X="399.7000" Y="270.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="399.7000" Y="279.7000"/>
    <Corner X="400.3000" Y="279.7000"/>
    <Corner X="400.3000" Y="280.3000"/>
    <Corner X="399.7000" Y="280.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="399.7000" Y="299.7000"/>
    <Corner X="400.3000" Y="299.7000"/>
    <Corner X="400.3000" Y="300.3000"/>
    <Corner X="399.7000" Y="300.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="399.7000" Y="309.7000"/>
    <Corner X="400.3000" Y="309.7000"/>
    <Corner X="400.3000" Y="310.3000"/>
    <Corner X="399.7000" Y="310.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="399.7000" Y="329.7000"/>
    <Corner X="400.3000" Y="329.7000"/>
    <Corner X="400.3000" Y="330.3000"/>
    <Corner X="399.7000" Y="330.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="399.7000" Y="339.7000"/>
    <Corner X="400.3000" Y="339.7000"/>
    <Corner X="400.3000" Y="340.3000"/>
    <Corner X="399.7000" Y="340.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="399.7000" Y="359.7000"/>
    <Corner X="400.3000" Y="359.7000"/>
    <Corner X="400.3000" Y="360.3000"/>
    <Corner X="399.7000" Y="360.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="399.7000" Y="369.7000"/>
    <Corner X="400.3000" Y="369.7000"/>
    <Corner X="400.3000" Y="370.3000"/>
    <Corner X="399.7000" Y="370.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="399.7000" Y="389.7000"/>
    <Corner X="400.3000" Y="389.7000"/>
    <Corner X="400.3000" Y="390.3000"/>
    <Corner X="399.7000" Y="390.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="399.7000" Y="399.7000"/>
    <Corner X="400.3000" Y="399.7000"/>
    <Corner X="400.3000" Y="400.3000"/>
    <Corner X="399.7000" Y="400.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="399.7000" Y="419.7000"/>
    <Corner X="400.3000" Y="419.7000"/>
    <Corner X="400.3000" Y="420.3000"/>
    <Corner X="399.7000" Y="420.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="399.7000" Y="429.7000"/>
    <Corner X="400.3000" Y="429.7000"/>
    <Corner X="400.3000" Y="430.3000"/>
    <Corner X="399.7000" Y="430.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="399.7000" Y="449.7000"/>
    <Corner X="400.3000" Y="449.7000"/>
    <Corner X="400.3000" Y="450.3000"/>
    <Corner X="399.7000" Y="450.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="399.7000" Y="459.7000"/>
    <Corner X="400.3000" Y="459.7000"/>
    <Corner X="400.3000" Y="460.3000"/>
    <Corner X="399.7000" Y="460.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="399.7000" Y="479.7000"/>
    <Corner X="400.3000" Y="479.7000"/>
    <Corner X="400.3000" Y="480.3000"/>
    <Corner X="399.7000" Y="480.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="399.7000" Y="489.7000"/>
    <Corner X="400.3000" Y="489.7000"/>
    <Corner X="400.3000" Y="490.3000"/>
    <Corner X="399.7000" Y="490.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="399.7000" Y="509.7000"/>
    <Corner X="400.3000" Y="509.7000"/>
    <Corner X="400.3000" Y="510.3000"/>
    <Corner X="399.7000" Y="510.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="399.7000" Y="519.7000"/>
    <Corner X="400.3000" Y="519.7000"/>
    <Corner X="400.3000" Y="520.3000"/>
    <Corner X="399.7000" Y="520.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="399.7000" Y="539.7000"/>
    <Corner X="400.3000" Y="539.7000"/>
    <Corner X="400.3000" Y="540.3000"/>
    <Corner X="399.7000" Y="540.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="399.7000" Y="549.7000"/>
    <Corner X="400.3000" Y="549.7000"/>
    <Corner X="400.3000" Y="550.3000"/>
    <Corner X="399.7000" Y="550.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="399.7000" Y="569.7000"/>
    <Corner X="400.3000" Y="569.7000"/>
    <Corner X="400.3000" Y="570.3000"/>
    <Corner X="399.7000" Y="570.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="399.7000" Y="579.7000"/>
    <Corner X="400.3000" Y="579.7000"/>
    <Corner X="400.3000" Y="580.3000"/>
    <Corner X="399.7000" Y="580.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="399.7000" Y="599.7000"/>
    <Corner X="400.3000" Y="599.7000"/>
    <Corner X="400.3000" Y="600.3000"/>
    <Corner X="399.7000" Y="600.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="399.7000" Y="609.7000"/>
    <Corner X="400.3000" Y="609.7000"/>
    <Corner X="400.3000" Y="610.3000"/>
    <Corner X="399.7000" Y="610.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="399.7000" Y="629.7000"/>
    <Corner X="400.3000" Y="629.7000"/>
    <Corner X="400.3000" Y="630.3000"/>
    <Corner X="399.7000" Y="630.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="409.7000" Y="19.7000"/>
    <Corner X="410.3000" Y="19.7000"/>
    <Corner X="410.3000" Y="20.3000"/>
    <Corner X="409.7000" Y="20.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="409.7000" Y="29.7000"/>
    <Corner X="410.3000" Y="29.7000"/>
    <Corner X="410.3000" Y="30.3000"/>
    <Corner X="409.7000" Y="30.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="409.7000" Y="49.7000"/>
    <Corner X="410.3000" Y="49.7000"/>
    <Corner X="410.3000" Y="50.3000"/>
    <Corner X="409.7000" Y="50.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="409.7000" Y="59.7000"/>
    <Corner X="410.3000" Y="59.7000"/>
    <Corner X="410.3000" Y="60.3000"/>
    <Corner X="409.7000" Y="60.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="409.7000" Y="79.7000"/>
    <Corner X="410.3000" Y="79.7000"/>
    <Corner X="410.3000" Y="80.3000"/>
    <Corner X="409.7000" Y="80.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="409.7000" Y="89.7000"/>
    <Corner X="410.3000" Y="89.7000"/>
    <Corner X="410.3000" Y="90.3000"/>
    <Corner X="409.7000" Y="90.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="409.7000" Y="109.7000"/>
    <Corner X="410.3000" Y="109.7000"/>
    <Corner X="410.3000" Y="110.3000"/>
    <Corner X="409.7000" Y="110.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="409.7000" Y="119.7000"/>
    <Corner X="410.3000" Y="119.7000"/>
    <Corner X="410.3000" Y="120.3000"/>
    <Corner X="409.7000" Y="120.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="409.7000" Y="139.7000"/>
    <Corner X="410.3000" Y="139.7000"/>
    <Corner X="410.3000" Y="140.3000"/>
    <Corner X="409.7000" Y="140.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="409.7000" Y="149.7000"/>
    <Corner X="410.3000" Y="149.7000"/>
    <Corner X="410.3000" Y="150.3000"/>
    <Corner X="409.7000" Y="150.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="409.7000" Y="169.7000"/>
    <Corner X="410.3000" Y="169.7000"/>
    <Corner X="410.3000" Y="170.3000"/>
    <Corner X="409.7000" Y="170.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="409.7000" Y="179.7000"/>
    <Corner X="410.3000" Y="179.7000"/>
    <Corner X="410.3000" Y="180.3000"/>
    <Corner X="409.7000" Y="180.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="409.7000" Y="199.7000"/>
    <Corner X="410.3000" Y="199.7000"/>
    <Corner X="410.3000" Y="200.3000"/>
    <Corner X="409.7000" Y="200.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="409.7000" Y="209.7000"/>
    <Corner X="410.3000" Y="209.7000"/>
    <Corner X="410.3000" Y="210.3000"/>
    <Corner X="409.7000" Y="210.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="409.7000" Y="229.7000"/>
    <Corner X="410.3000" Y="229.7000"/>
    <Corner X="410.3000" Y="230.3000"/>
    <Corner X="409.7000" Y="230.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="409.7000" Y="239.7000"/>
    <Corner X="410.3000" Y="239.7000"/>
    <Corner X="410.3000" Y="240.3000"/>
    <Corner X="409.7000" Y="240.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="409.7000" Y="259.7000"/>
    <Corner X="410.3000" Y="259.7000"/>
    <Corner X="410.3000" Y="260.3000"/>
    <Corner X="409.7000" Y="260.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="409.7000" Y="269.7000"/>
    <Corner X="410.3000" Y="269.7000"/>
    <Corner X="410.3000" Y="270.3000"/>
    <Corner X="409.7000" Y="270.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="409.7000" Y="289.7000"/>
    <Corner X="410.3000" Y="289.7000"/>
    <Corner X="410.3000" Y="290.3000"/>
    <Corner X="409.7000" Y="290.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="409.7000" Y="299.7000"/>
    <Corner X="410.3000" Y="299.7000"/>
    <Corner X="410.3000" Y="300.3000"/>
    <Corner X="409.7000" Y="300.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="409.7000" Y="319.7000"/>
    <Corner X="410.3000" Y="319.7000"/>
    <Corner X="410.3000" Y="320.3000"/>
    <Corner X="409.7000" Y="320.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="409.7000" Y="329.7000"/>
    <Corner X="410.3000" Y="329.7000"/>
    <Corner X="410.3000" Y="330.3000"/>
    <Corner X="409.7000" Y="330.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="409.7000" Y="349.7000"/>
    <Corner X="410.3000" Y="349.7000"/>
    <Corner X="410.3000" Y="350.3000"/>
    <Corner X="409.7000" Y="350.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="409.7000" Y="359.7000"/>
    <Corner X="410.3000" Y="359.7000"/>
    <Corner X="410.3000" Y="360.3000"/>
    <Corner X="409.7000" Y="360.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="409.7000" Y="379.7000"/>
    <Corner X="410.3000" Y="379.7000"/>
    <Corner X="410.3000" Y="380.3000"/>
    <Corner X="409.7000" Y="380.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="409.7000" Y="389.7000"/>
    <Corner X="410.3000" Y="389.7000"/>
    <Corner X="410.3000" Y="390.3000"/>
    <Corner X="409.7000" Y="390.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="409.7000" Y="409.7000"/>
    <Corner X="410.3000" Y="409.7000"/>
    <Corner X="410.3000" Y="410.3000"/>
    <Corner X="409.7000" Y="410.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="409.7000" Y="419.7000"/>
    <Corner X="410.3000" Y="419.7000"/>
    <Corner X="410.3000" Y="420.3000"/>
    <Corner X="409.7000" Y="420.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="409.7000" Y="439.7000"/>
    <Corner X="410.3000" Y="439.7000"/>
    <Corner X="410.3000" Y="440.3000"/>
    <Corner X="409.7000" Y="440.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="409.7000" Y="449.7000"/>
    <Corner X="410.3000" Y="449.7000"/>
    <Corner X="410.3000" Y="450.3000"/>
    <Corner X="409.7000" Y="450.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="409.7000" Y="469.7000"/>
    <Corner X="410.3000" Y="469.7000"/>
    <Corner X="410.3000" Y="470.3000"/>
    <Corner X="409.7000" Y="470.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="409.7000" Y="479.7000"/>
    <Corner X="410.3000" Y="479.7000"/>
    <Corner X="410.3000" Y="480.3000"/>
    <Corner X="409.7000" Y="480.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="409.7000" Y="499.7000"/>
    <Corner X="410.3000" Y="499.7000"/>
    <Corner X="410.3000" Y="500.3000"/>
    <Corner X="409.7000" Y="500.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="409.7000" Y="509.7000"/>
    <Corner X="410.3000" Y="509.7000"/>
    <Corner X="410.3000" Y="510.3000"/>
    <Corner X="409.7000" Y="510.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="409.7000" Y="529.7000"/>
    <Corner X="410.3000" Y="529.7000"/>
    <Corner X="410.3000" Y="530.3000"/>
    <Corner X="409.7000" Y="530.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="409.7000" Y="539.7000"/>
    <Corner X="410.3000" Y="539.7000"/>
    <Corner X="410.3000" Y="540.3000"/>
    <Corner X="409.7000" Y="540.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="409.7000" Y="559.7000"/>
    <Corner X="410.3000" Y="559.7000"/>
    <Corner X="410.3000" Y="560.3000"/>
    <Corner X="409.7000" Y="560.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="409.7000" Y="569.7000"/>
    <Corner X="410.3000" Y="569.7000"/>
    <Corner X="410.3000" Y="570.3000"/>
    <Corner X="409.7000" Y="570.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="409.7000" Y="589.7000"/>
    <Corner X="410.3000" Y="589.7000"/>
    <Corner X="410.3000" Y="590.3000"/>
    <Corner X="409.7000" Y="590.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="409.7000" Y="599.7000"/>
    <Corner X="410.3000" Y="599.7000"/>
    <Corner X="410.3000" Y="600.3000"/>
    <Corner X="409.7000" Y="600.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="409.7000" Y="619.7000"/>
    <Corner X="410.3000" Y="619.7000"/>
    <Corner X="410.3000" Y="620.3000"/>
    <Corner X="409.7000" Y="620.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="409.7000" Y="629.7000"/>
    <Corner X="410.3000" Y="629.7000"/>
    <Corner X="410.3000" Y="630.3000"/>
    <Corner X="409.7000" Y="630.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="419.7000" Y="9.7000"/>
    <Corner X="420.3000" Y="9.7000"/>
    <Corner X="420.3000" Y="10.3000"/>
    <Corner X="419.7000" Y="10.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="419.7000" Y="19.7000"/>
    <Corner X="420.3000" Y="19.7000"/>
    <Corner X="420.3000" Y="20.3000"/>
    <Corner X="419.7000" Y="20.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="419.7000" Y="39.7000"/>
    <Corner X="420.3000" Y="39.7000"/>
    <Corner X="420.3000" Y="40.3000"/>
    <Corner X="419.7000" Y="40.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="419.7000" Y="49.7000"/>
    <Corner X="420.3000" Y="49.7000"/>
    <Corner X="420.3000" Y="50.3000"/>
    <Corner X="419.7000" Y="50.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="419.7000" Y="69.7000"/>
    <Corner X="420.3000" Y="69.7000"/>
    <Corner X="420.3000" Y="70.3000"/>
    <Corner X="419.7000" Y="70.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="419.7000" Y="79.7000"/>
    <Corner X="420.3000" Y="79.7000"/>
    <Corner X="420.3000" Y="80.3000"/>
    <Corner X="419.7000" Y="80.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="419.7000" Y="99.7000"/>
    <Corner X="420.3000" Y="99.7000"/>
    <Corner X="420.3000" Y="100.3000"/>
    <Corner X="419.7000" Y="100.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="419.7000" Y="109.7000"/>
    <Corner X="420.3000" Y="109.7000"/>
    <Corner X="420.3000" Y="110.3000"/>
    <Corner X="419.7000" Y="110.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="419.7000" Y="129.7000"/>
    <Corner X="420.3000" Y="129.7000"/>
    <Corner X="420.3000" Y="130.3000"/>
    <Corner X="419.7000" Y="130.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="419.7000" Y="139.7000"/>
    <Corner X="420.3000" Y="139.7000"/>
    <Corner X="420.3000" Y="140.3000"/>
    <Corner X="419.7000" Y="140.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="419.7000" Y="159.7000"/>
    <Corner X="420.3000" Y="159.7000"/>
    <Corner X="420.3000" Y="160.3000"/>
    <Corner X="419.7000" Y="160.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="419.7000" Y="169.7000"/>
    <Corner X="420.3000" Y="169.7000"/>
    <Corner X="420.3000" Y="170.3000"/>
    <Corner X="419.7000" Y="170.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="419.7000" Y="189.7000"/>
    <Corner X="420.3000" Y="189.7000"/>
    <Corner X="420.3000" Y="190.3000"/>
    <Corner X="419.7000" Y="190.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="419.7000" Y="199.7000"/>
    <Corner X="420.3000" Y="199.7000"/>
    <Corner X="420.3000" Y="200.3000"/>
    <Corner X="419.7000" Y="200.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="419.7000" Y="219.7000"/>
    <Corner X="420.3000" Y="219.7000"/>
    <Corner X="420.3000" Y="220.3000"/>
    <Corner X="419.7000" Y="220.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="419.7000" Y="229.7000"/>
    <Corner X="420.3000" Y="229.7000"/>
    <Corner X="420.3000" Y="230.3000"/>
    <Corner X="419.7000" Y="230.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="419.7000" Y="249.7000"/>
    <Corner X="420.3000" Y="249.7000"/>
    <Corner X="420.3000" Y="250.3000"/>
    <Corner X="419.7000" Y="250.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="419.7000" Y="259.7000"/>
    <Corner X="420.3000" Y="259.7000"/>
    <Corner X="420.3000" Y="260.3000"/>
    <Corner X="419.7000" Y="260.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="419.7000" Y="279.7000"/>
    <Corner X="420.3000" Y="279.7000"/>
    <Corner X="420.3000" Y="280.3000"/>
    <Corner X="419.7000" Y="280.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="419.7000" Y="289.7000"/>
    <Corner X="420.3000" Y="289.7000"/>
    <Corner X="420.3000" Y="290.3000"/>
    <Corner X="419.7000" Y="290.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="419.7000" Y="309.7000"/>
    <Corner X="420.3000" Y="309.7000"/>
    <Corner X="420.3000" Y="310.3000"/>
    <Corner X="419.7000" Y="310.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="419.7000" Y="319.7000"/>
    <Corner X="420.3000" Y="319.7000"/>
    <Corner X="420.3000" Y="320.3000"/>
    <Corner X="419.7000" Y="320.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="419.7000" Y="339.7000"/>
    <Corner X="420.3000" Y="339.7000"/>
    <Corner X="420.3000" Y="340.3000"/>
    <Corner X="419.7000" Y="340.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="419.7000" Y="349.7000"/>
    <Corner X="420.3000" Y="349.7000"/>
    <Corner X="420.3000" Y="350.3000"/>
    <Corner X="419.7000" Y="350.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="419.7000" Y="369.7000"/>
    <Corner X="420.3000" Y="369.7000"/>
    <Corner X="420.3000" Y="370.3000"/>
    <Corner X="419.7000" Y="370.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="419.7000" Y="379.7000"/>
    <Corner X="420.3000" Y="379.7000"/>
    <Corner X="420.3000" Y="380.3000"/>
    <Corner X="419.7000" Y="380.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="419.7000" Y="399.7000"/>
    <Corner X="420.3000" Y="399.7000"/>
    <Corner X="420.3000" Y="400.3000"/>
    <Corner X="419.7000" Y="400.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="419.7000" Y="409.7000"/>
    <Corner X="420.3000" Y="409.7000"/>
    <Corner X="420.3000" Y="410.3000"/>
    <Corner X="419.7000" Y="410.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="419.7000" Y="429.7000"/>
    <Corner X="420.3000" Y="429.7000"/>
    <Corner X="420.3000" Y="430.3000"/>
    <Corner X="419.7000" Y="430.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="419.7000" Y="439.7000"/>
    <Corner X="420.3000" Y="439.7000"/>
    <Corner X="420.3000" Y="440.3000"/>
    <Corner X="419.7000" Y="440.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="419.7000" Y="459.7000"/>
    <Corner X="420.3000" Y="459.7000"/>
    <Corner X="420.3000" Y="460.3000"/>
    <Corner X="419.7000" Y="460.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="419.7000" Y="469.7000"/>
    <Corner X="420.3000" Y="469.7000"/>
    <Corner X="420.3000" Y="470.3000"/>
    <Corner X="419.7000" Y="470.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="419.7000" Y="489.7000"/>
    <Corner X="420.3000" Y="489.7000"/>
    <Corner X="420.3000" Y="490.3000"/>
    <Corner X="419.7000" Y="490.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="419.7000" Y="499.7000"/>
    <Corner X="420.3000" Y="499.7000"/>
    <Corner X="420.3000" Y="500.3000"/>
    <Corner X="419.7000" Y="500.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="419.7000" Y="519.7000"/>
    <Corner X="420.3000" Y="519.7000"/>
    <Corner X="420.3000" Y="520.3000"/>
    <Corner X="419.7000" Y="520.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="419.7000" Y="529.7000"/>
    <Corner X="420.3000" Y="529.7000"/>
    <Corner X="420.3000" Y="530.3000"/>
    <Corner X="419.7000" Y="530.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="419.7000" Y="549.7000"/>
    <Corner X="420.3000" Y="549.7000"/>
    <Corner X="420.3000" Y="550.3000"/>
    <Corner X="419.7000" Y="550.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="419.7000" Y="559.7000"/>
    <Corner X="420.3000" Y="559.7000"/>
    <Corner X="420.3000" Y="560.3000"/>
    <Corner X="419.7000" Y="560.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="419.7000" Y="579.7000"/>
    <Corner X="420.3000" Y="579.7000"/>
    <Corner X="420.3000" Y="580.3000"/>
    <Corner X="419.7000" Y="580.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="419.7000" Y="589.7000"/>
    <Corner X="420.3000" Y="589.7000"/>
    <Corner X="420.3000" Y="590.3000"/>
    <Corner X="419.7000" Y="590.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="419.7000" Y="609.7000"/>
    <Corner X="420.3000" Y="609.7000"/>
    <Corner X="420.3000" Y="610.3000"/>
    <Corner X="419.7000" Y="610.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="419.7000" Y="619.7000"/>
    <Corner X="420.3000" Y="619.7000"/>
    <Corner X="420.3000" Y="620.3000"/>
    <Corner X="419.7000" Y="620.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="429.7000" Y="9.7000"/>
    <Corner X="430.3000" Y="9.7000"/>
    <Corner X="430.3000" Y="10.3000"/>
    <Corner X="429.7000" Y="10.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="429.7000" Y="29.7000"/>
    <Corner X="430.3000" Y="29.7000"/>
    <Corner X="430.3000" Y="30.3000"/>
    <Corner X="429.7000" Y="30.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="429.7000" Y="39.7000"/>
    <Corner X="430.3000" Y="39.7000"/>
    <Corner X="430.3000" Y="40.3000"/>
    <Corner X="429.7000" Y="40.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="429.7000" Y="59.7000"/>
    <Corner X="430.3000" Y="59.7000"/>
    <Corner X="430.3000" Y="60.3000"/>
    <Corner X="429.7000" Y="60.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="429.7000" Y="69.7000"/>
    <Corner X="430.3000" Y="69.7000"/>
    <Corner X="430.3000" Y="70.3000"/>
    <Corner X="429.7000" Y="70.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="429.7000" Y="89.7000"/>
    <Corner X="430.3000" Y="89.7000"/>
    <Corner X="430.3000" Y="90.3000"/>
    <Corner X="429.7000" Y="90.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="429.7000" Y="99.7000"/>
    <Corner X="430.3000" Y="99.7000"/>
    <Corner X="430.3000" Y="100.3000"/>
    <Corner X="429.7000" Y="100.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="429.7000" Y="119.7000"/>
    <Corner X="430.3000" Y="119.7000"/>
    <Corner X="430.3000" Y="120.3000"/>
    <Corner X="429.7000" Y="120.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="429.7000" Y="129.7000"/>
    <Corner X="430.3000" Y="129.7000"/>
    <Corner X="430.3000" Y="130.3000"/>
    <Corner X="429.7000" Y="130.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="429.7000" Y="149.7000"/>
    <Corner X="430.3000" Y="149.7000"/>
    <Corner X="430.3000" Y="150.3000"/>
    <Corner X="429.7000" Y="150.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="429.7000" Y="159.7000"/>
    <Corner X="430.3000" Y="159.7000"/>
    <Corner X="430.3000" Y="160.3000"/>
    <Corner X="429.7000" Y="160.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="429.7000" Y="179.7000"/>
    <Corner X="430.3000" Y="179.7000"/>
    <Corner X="430.3000" Y="180.3000"/>
    <Corner X="429.7000" Y="180.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="429.7000" Y="189.7000"/>
    <Corner X="430.3000" Y="189.7000"/>
    <Corner X="430.3000" Y="190.3000"/>
    <Corner X="429.7000" Y="190.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="429.7000" Y="209.7000"/>
    <Corner X="430.3000" Y="209.7000"/>
    <Corner X="430.3000" Y="210.3000"/>
    <Corner X="429.7000" Y="210.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="429.7000" Y="219.7000"/>
    <Corner X="430.3000" Y="219.7000"/>
    <Corner X="430.3000" Y="220.3000"/>
    <Corner X="429.7000" Y="220.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="429.7000" Y="239.7000"/>
    <Corner X="430.3000" Y="239.7000"/>
    <Corner X="430.3000" Y="240.3000"/>
    <Corner X="429.7000" Y="240.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="429.7000" Y="249.7000"/>
    <Corner X="430.3000" Y="249.7000"/>
    <Corner X="430.3000" Y="250.3000"/>
    <Corner X="429.7000" Y="250.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="429.7000" Y="269.7000"/>
    <Corner X="430.3000" Y="269.7000"/>
    <Corner X="430.3000" Y="270.3000"/>
    <Corner X="429.7000" Y="270.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="429.7000" Y="279.7000"/>
    <Corner X="430.3000" Y="279.7000"/>
    <Corner X="430.3000" Y="280.3000"/>
    <Corner X="429.7000" Y="280.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="429.7000" Y="299.7000"/>
    <Corner X="430.3000" Y="299.7000"/>
    <Corner X="430.3000" Y="300.3000"/>
    <Corner X="429.7000" Y="300.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="429.7000" Y="309.7000"/>
    <Corner X="430.3000" Y="309.7000"/>
    <Corner X="430.3000" Y="310.3000"/>
    <Corner X="429.7000" Y="310.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="429.7000" Y="329.7000"/>
    <Corner X="430.3000" Y="329.7000"/>
    <Corner X="430.3000" Y="330.3000"/>
    <Corner X="429.7000" Y="330.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="429.7000" Y="339.7000"/>
    <Corner X="430.3000" Y="339.7000"/>
    <Corner X="430.3000" Y="340.3000"/>
    <Corner X="429.7000" Y="340.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="429.7000" Y="359.7000"/>
    <Corner X="430.3000" Y="359.7000"/>
    <Corner X="430.3000" Y="360.3000"/>
    <Corner X="429.7000" Y="360.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="429.7000" Y="369.7000"/>
    <Corner X="430.3000" Y="369.7000"/>
    <Corner X="430.3000" Y="370.3000"/>
    <Corner X="429.7000" Y="370.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="429.7000" Y="389.7000"/>
    <Corner X="430.3000" Y="389.7000"/>
    <Corner X="430.3000" Y="390.3000"/>
    <Corner X="429.7000" Y="390.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="429.7000" Y="399.7000"/>
    <Corner X="430.3000" Y="399.7000"/>
    <Corner X="430.3000" Y="400.3000"/>
    <Corner X="429.7000" Y="400.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="429.7000" Y="419.7000"/>
    <Corner X="430.3000" Y="419.7000"/>
    <Corner X="430.3000" Y="420.3000"/>
    <Corner X="429.7000" Y="420.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="429.7000" Y="429.7000"/>
    <Corner X="430.3000" Y="429.7000"/>
    <Corner X="430.3000" Y="430.3000"/>
    <Corner X="429.7000" Y="430.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="429.7000" Y="449.7000"/>
    <Corner X="430.3000" Y="449.7000"/>
    <Corner X="430.3000" Y="450.3000"/>
    <Corner X="429.7000" Y="450.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="429.7000" Y="459.7000"/>
    <Corner X="430.3000" Y="459.7000"/>
    <Corner X="430.3000" Y="460.3000"/>
    <Corner X="429.7000" Y="460.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="429.7000" Y="479.7000"/>
    <Corner X="430.3000" Y="479.7000"/>
    <Corner X="430.3000" Y="480.3000"/>
    <Corner X="429.7000" Y="480.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="429.7000" Y="489.7000"/>
    <Corner X="430.3000" Y="489.7000"/>
    <Corner X="430.3000" Y="490.3000"/>
    <Corner X="429.7000" Y="490.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="429.7000" Y="509.7000"/>
    <Corner X="430.3000" Y="509.7000"/>
    <Corner X="430.3000" Y="510.3000"/>
    <Corner X="429.7000" Y="510.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="429.7000" Y="519.7000"/>
    <Corner X="430.3000" Y="519.7000"/>
    <Corner X="430.3000" Y="520.3000"/>
    <Corner X="429.7000" Y="520.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="429.7000" Y="539.7000"/>
    <Corner X="430.3000" Y="539.7000"/>
    <Corner X="430.3000" Y="540.3000"/>
    <Corner X="429.7000" Y="540.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="429.7000" Y="549.7000"/>
    <Corner X="430.3000" Y="549.7000"/>
    <Corner X="430.3000" Y="550.3000"/>
    <Corner X="429.7000" Y="550.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="429.7000" Y="569.7000"/>
    <Corner X="430.3000" Y="569.7000"/>
    <Corner X="430.3000" Y="570.3000"/>
    <Corner X="429.7000" Y="570.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="429.7000" Y="579.7000"/>
    <Corner X="430.3000" Y="579.7000"/>
    <Corner X="430.3000" Y="580.3000"/>
    <Corner X="429.7000" Y="580.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="429.7000" Y="599.7000"/>
    <Corner X="430.3000" Y="599.7000"/>
    <Corner X="430.3000" Y="600.3000"/>
    <Corner X="429.7000" Y="600.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="429.7000" Y="609.7000"/>
    <Corner X="430.3000" Y="609.7000"/>
    <Corner X="430.3000" Y="610.3000"/>
    <Corner X="429.7000" Y="610.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="429.7000" Y="629.7000"/>
    <Corner X="430.3000" Y="629.7000"/>
    <Corner X="430.3000" Y="630.3000"/>
    <Corner X="429.7000" Y="630.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="439.7000" Y="19.7000"/>
    <Corner X="440.3000" Y="19.7000"/>
    <Corner X="440.3000" Y="20.3000"/>
    <Corner X="439.7000" Y="20.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="439.7000" Y="29.7000"/>
    <Corner X="440.3000" Y="29.7000"/>
    <Corner X="440.3000" Y="30.3000"/>
    <Corner X="439.7000" Y="30.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="439.7000" Y="49.7000"/>
    <Corner X="440.3000" Y="49.7000"/>
    <Corner X="440.3000" Y="50.3000"/>
    <Corner X="439.7000" Y="50.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="439.7000" Y="59.7000"/>
    <Corner X="440.3000" Y="59.7000"/>
    <Corner X="440.3000" Y="60.3000"/>
    <Corner X="439.7000" Y="60.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="439.7000" Y="79.7000"/>
    <Corner X="440.3000" Y="79.7000"/>
    <Corner X="440.3000" Y="80.3000"/>
    <Corner X="439.7000" Y="80.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="439.7000" Y="89.7000"/>
    <Corner X="440.3000" Y="89.7000"/>
    <Corner X="440.3000" Y="90.3000"/>
    <Corner X="439.7000" Y="90.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="439.7000" Y="109.7000"/>
    <Corner X="440.3000" Y="109.7000"/>
    <Corner X="440.3000" Y="110.3000"/>
    <Corner X="439.7000" Y="110.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="439.7000" Y="119.7000"/>
    <Corner X="440.3000" Y="119.7000"/>
    <Corner X="440.3000" Y="120.3000"/>
    <Corner X="439.7000" Y="120.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="439.7000" Y="139.7000"/>
    <Corner X="440.3000" Y="139.7000"/>
    <Corner X="440.3000" Y="140.3000"/>
    <Corner X="439.7000" Y="140.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="439.7000" Y="149.7000"/>
    <Corner X="440.3000" Y="149.7000"/>
    <Corner X="440.3000" Y="150.3000"/>
    <Corner X="439.7000" Y="150.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="439.7000" Y="169.7000"/>
    <Corner X="440.3000" Y="169.7000"/>
    <Corner X="440.3000" Y="170.3000"/>
    <Corner X="439.7000" Y="170.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="439.7000" Y="179.7000"/>
    <Corner X="440.3000" Y="179.7000"/>
    <Corner X="440.3000" Y="180.3000"/>
    <Corner X="439.7000" Y="180.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="439.7000" Y="199.7000"/>
    <Corner X="440.3000" Y="199.7000"/>
    <Corner X="440.3000" Y="200.3000"/>
    <Corner X="439.7000" Y="200.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="439.7000" Y="209.7000"/>
    <Corner X="440.3000" Y="209.7000"/>
    <Corner X="440.3000" Y="210.3000"/>
    <Corner X="439.7000" Y="210.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="439.7000" Y="229.7000"/>
    <Corner X="440.3000" Y="229.7000"/>
    <Corner X="440.3000" Y="230.3000"/>
    <Corner X="439.7000" Y="230.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="439.7000" Y="239.7000"/>
    <Corner X="440.3000" Y="239.7000"/>
    <Corner X="440.3000" Y="240.3000"/>
    <Corner X="439.7000" Y="240.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="439.7000" Y="259.7000"/>
    <Corner X="440.3000" Y="259.7000"/>
    <Corner X="440.3000" Y="260.3000"/>
    <Corner X="439.7000" Y="260.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="439.7000" Y="269.7000"/>
    <Corner X="440.3000" Y="269.7000"/>
    <Corner X="440.3000" Y="270.3000"/>
    <Corner X="439.7000" Y="270.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="439.7000" Y="289.7000"/>
    <Corner X="440.3000" Y="289.7000"/>
    <Corner X="440.3000" Y="290.3000"/>
    <Corner X="439.7000" Y="290.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="439.7000" Y="299.7000"/>
    <Corner X="440.3000" Y="299.7000"/>
    <Corner X="440.3000" Y="300.3000"/>
    <Corner X="439.7000" Y="300.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="439.7000" Y="319.7000"/>
    <Corner X="440.3000" Y="319.7000"/>
    <Corner X="440.3000" Y="320.3000"/>
    <Corner X="439.7000" Y="320.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="439.7000" Y="329.7000"/>
    <Corner X="440.3000" Y="329.7000"/>
    <Corner X="440.3000" Y="330.3000"/>
    <Corner X="439.7000" Y="330.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="439.7000" Y="349.7000"/>
    <Corner X="440.3000" Y="349.7000"/>
    <Corner X="440.3000" Y="350.3000"/>
    <Corner X="439.7000" Y="350.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="439.7000" Y="359.7000"/>
    <Corner X="440.3000" Y="359.7000"/>
    <Corner X="440.3000" Y="360.3000"/>
    <Corner X="439.7000" Y="360.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="439.7000" Y="379.7000"/>
    <Corner X="440.3000" Y="379.7000"/>
    <Corner X="440.3000" Y="380.3000"/>
    <Corner X="439.7000" Y="380.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="439.7000" Y="389.7000"/>
    <Corner X="440.3000" Y="389.7000"/>
    <Corner X="440.3000" Y="390.3000"/>
    <Corner X="439.7000" Y="390.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="439.7000" Y="409.7000"/>
    <Corner X="440.3000" Y="409.7000"/>
    <Corner X="440.3000" Y="410.3000"/>
    <Corner X="439.7000" Y="410.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="439.7000" Y="419.7000"/>
    <Corner X="440.3000" Y="419.7000"/>
    <Corner X="440.3000" Y="420.3000"/>
    <Corner X="439.7000" Y="420.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="439.7000" Y="439.7000"/>
    <Corner X="440.3000" Y="439.7000"/>
    <Corner X="440.3000" Y="440.3000"/>
    <Corner X="439.7000" Y="440.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="439.7000" Y="449.7000"/>
    <Corner X="440.3000" Y="449.7000"/>
    <Corner X="440.3000" Y="450.3000"/>
    <Corner X="439.7000" Y="450.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="439.7000" Y="469.7000"/>
    <Corner X="440.3000" Y="469.7000"/>
    <Corner X="440.3000" Y="470.3000"/>
    <Corner X="439.7000" Y="470.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="439.7000" Y="479.7000"/>
    <Corner X="440.3000" Y="479.7000"/>
    <Corner X="440.3000" Y="480.3000"/>
    <Corner X="439.7000" Y="480.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="439.7000" Y="499.7000"/>
    <Corner X="440.3000" Y="499.7000"/>
    <Corner X="440.3000" Y="500.3000"/>
    <Corner X="439.7000" Y="500.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="439.7000" Y="509.7000"/>
    <Corner X="440.3000" Y="509.7000"/>
    <Corner X="440.3000" Y="510.3000"/>
    <Corner X="439.7000" Y="510.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="439.7000" Y="529.7000"/>
    <Corner X="440.3000" Y="529.7000"/>
    <Corner X="440.3000" Y="530.3000"/>
    <Corner X="439.7000" Y="530.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="439.7000" Y="539.7000"/>
    <Corner X="440.3000" Y="539.7000"/>
    <Corner X="440.3000" Y="540.3000"/>
    <Corner X="439.7000" Y="540.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="439.7000" Y="559.7000"/>
    <Corner X="440.3000" Y="559.7000"/>
    <Corner X="440.3000" Y="560.3000"/>
    <Corner X="439.7000" Y="560.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="439.7000" Y="569.7000"/>
    <Corner X="440.3000" Y="569.7000"/>
    <Corner X="440.3000" Y="570.3000"/>
    <Corner X="439.7000" Y="570.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="439.7000" Y="589.7000"/>
    <Corner X="440.3000" Y="589.7000"/>
    <Corner X="440.3000" Y="590.3000"/>
    <Corner X="439.7000" Y="590.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="439.7000" Y="599.7000"/>
    <Corner X="440.3000" Y="599.7000"/>
    <Corner X="440.3000" Y="600.3000"/>
    <Corner X="439.7000" Y="600.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="439.7000" Y="619.7000"/>
    <Corner X="440.3000" Y="619.7000"/>
    <Corner X="440.3000" Y="620.3000"/>
    <Corner X="439.7000" Y="620.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="439.7000" Y="629.7000"/>
    <Corner X="440.3000" Y="629.7000"/>
    <Corner X="440.3000" Y="630.3000"/>
    <Corner X="439.7000" Y="630.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="449.7000" Y="9.7000"/>
    <Corner X="450.3000" Y="9.7000"/>
    <Corner X="450.3000" Y="10.3000"/>
    <Corner X="449.7000" Y="10.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="449.7000" Y="19.7000"/>
    <Corner X="450.3000" Y="19.7000"/>
    <Corner X="450.3000" Y="20.3000"/>
    <Corner X="449.7000" Y="20.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="449.7000" Y="39.7000"/>
    <Corner X="450.3000" Y="39.7000"/>
    <Corner X="450.3000" Y="40.3000"/>
    <Corner X="449.7000" Y="40.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="449.7000" Y="49.7000"/>
    <Corner X="450.3000" Y="49.7000"/>
    <Corner X="450.3000" Y="50.3000"/>
    <Corner X="449.7000" Y="50.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="449.7000" Y="69.7000"/>
    <Corner X="450.3000" Y="69.7000"/>
    <Corner X="450.3000" Y="70.3000"/>
    <Corner X="449.7000" Y="70.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="449.7000" Y="79.7000"/>
    <Corner X="450.3000" Y="79.7000"/>
    <Corner X="450.3000" Y="80.3000"/>
    <Corner X="449.7000" Y="80.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="449.7000" Y="99.7000"/>
    <Corner X="450.3000" Y="99.7000"/>
    <Corner X="450.3000" Y="100.3000"/>
    <Corner X="449.7000" Y="100.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="449.7000" Y="109.7000"/>
    <Corner X="450.3000" Y="109.7000"/>
    <Corner X="450.3000" Y="110.3000"/>
    <Corner X="449.7000" Y="110.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="449.7000" Y="129.7000"/>
    <Corner X="450.3000" Y="129.7000"/>
    <Corner X="450.3000" Y="130.3000"/>
    <Corner X="449.7000" Y="130.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="449.7000" Y="139.7000"/>
    <Corner X="450.3000" Y="139.7000"/>
    <Corner X="450.3000" Y="140.3000"/>
    <Corner X="449.7000" Y="140.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="449.7000" Y="159.7000"/>
    <Corner X="450.3000" Y="159.7000"/>
    <Corner X="450.3000" Y="160.3000"/>
    <Corner X="449.7000" Y="160.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="449.7000" Y="169.7000"/>
    <Corner X="450.3000" Y="169.7000"/>
    <Corner X="450.3000" Y="170.3000"/>
    <Corner X="449.7000" Y="170.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="449.7000" Y="189.7000"/>
    <Corner X="450.3000" Y="189.7000"/>
    <Corner X="450.3000" Y="190.3000"/>
    <Corner X="449.7000" Y="190.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="449.7000" Y="199.7000"/>
    <Corner X="450.3000" Y="199.7000"/>
    <Corner X="450.3000" Y="200.3000"/>
    <Corner X="449.7000" Y="200.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="449.7000" Y="219.7000"/>
    <Corner X="450.3000" Y="219.7000"/>
    <Corner X="450.3000" Y="220.3000"/>
    <Corner X="449.7000" Y="220.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="449.7000" Y="229.7000"/>
    <Corner X="450.3000" Y="229.7000"/>
    <Corner X="450.3000" Y="230.3000"/>
    <Corner X="449.7000" Y="230.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="449.7000" Y="249.7000"/>
    <Corner X="450.3000" Y="249.7000"/>
    <Corner X="450.3000" Y="250.3000"/>
    <Corner X="449.7000" Y="250.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="449.7000" Y="259.7000"/>
    <Corner X="450.3000" Y="259.7000"/>
    <Corner X="450.3000" Y="260.3000"/>
    <Corner X="449.7000" Y="260.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="449.7000" Y="279.7000"/>
    <Corner X="450.3000" Y="279.7000"/>
    <Corner X="450.3000" Y="280.3000"/>
    <Corner X="449.7000" Y="280.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="449.7000" Y="289.7000"/>
    <Corner X="450.3000" Y="289.7000"/>
    <Corner X="450.3000" Y="290.3000"/>
    <Corner X="449.7000" Y="290.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="449.7000" Y="309.7000"/>
    <Corner X="450.3000" Y="309.7000"/>
    <Corner X="450.3000" Y="310.3000"/>
    <Corner X="449.7000" Y="310.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="449.7000" Y="319.7000"/>
    <Corner X="450.3000" Y="319.7000"/>
    <Corner X="450.3000" Y="320.3000"/>
    <Corner X="449.7000" Y="320.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="449.7000" Y="339.7000"/>
    <Corner X="450.3000" Y="339.7000"/>
    <Corner X="450.3000" Y="340.3000"/>
    <Corner X="449.7000" Y="340.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="449.7000" Y="349.7000"/>
    <Corner X="450.3000" Y="349.7000"/>
    <Corner X="450.3000" Y="350.3000"/>
    <Corner X="449.7000" Y="350.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="449.7000" Y="369.7000"/>
    <Corner X="450.3000" Y="369.7000"/>
    <Corner X="450.3000" Y="370.3000"/>
    <Corner X="449.7000" Y="370.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="449.7000" Y="379.7000"/>
    <Corner X="450.3000" Y="379.7000"/>
    <Corner X="450.3000" Y="380.3000"/>
    <Corner X="449.7000" Y="380.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="449.7000" Y="399.7000"/>
    <Corner X="450.3000" Y="399.7000"/>
    <Corner X="450.3000" Y="400.3000"/>
    <Corner X="449.7000" Y="400.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="449.7000" Y="409.7000"/>
    <Corner X="450.3000" Y="409.7000"/>
    <Corner X="450.3000" Y="410.3000"/>
    <Corner X="449.7000" Y="410.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="449.7000" Y="429.7000"/>
    <Corner X="450.3000" Y="429.7000"/>
    <Corner X="450.3000" Y="430.3000"/>
    <Corner X="449.7000" Y="430.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="449.7000" Y="439.7000"/>
    <Corner X="450.3000" Y="439.7000"/>
    <Corner X="450.3000" Y="440.3000"/>
    <Corner X="449.7000" Y="440.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="449.7000" Y="459.7000"/>
    <Corner X="450.3000" Y="459.7000"/>
    <Corner X="450.3000" Y="460.3000"/>
    <Corner X="449.7000" Y="460.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="449.7000" Y="469.7000"/>
    <Corner X="450.3000" Y="469.7000"/>
    <Corner X="450.3000" Y="470.3000"/>
    <Corner X="449.7000" Y="470.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="449.7000" Y="489.7000"/>
    <Corner X="450.3000" Y="489.7000"/>
    <Corner X="450.3000" Y="490.3000"/>
    <Corner X="449.7000" Y="490.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="449.7000" Y="499.7000"/>
    <Corner X="450.3000" Y="499.7000"/>
    <Corner X="450.3000" Y="500.3000"/>
    <Corner X="449.7000" Y="500.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="449.7000" Y="519.7000"/>
    <Corner X="450.3000" Y="519.7000"/>
    <Corner X="450.3000" Y="520.3000"/>
    <Corner X="449.7000" Y="520.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="449.7000" Y="529.7000"/>
    <Corner X="450.3000" Y="529.7000"/>
    <Corner X="450.3000" Y="530.3000"/>
    <Corner X="449.7000" Y="530.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="449.7000" Y="549.7000"/>
    <Corner X="450.3000" Y="549.7000"/>
    <Corner X="450.3000" Y="550.3000"/>
    <Corner X="449.7000" Y="550.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="449.7000" Y="559.7000"/>
    <Corner X="450.3000" Y="559.7000"/>
    <Corner X="450.3000" Y="560.3000"/>
    <Corner X="449.7000" Y="560.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="449.7000" Y="579.7000"/>
    <Corner X="450.3000" Y="579.7000"/>
    <Corner X="450.3000" Y="580.3000"/>
    <Corner X="449.7000" Y="580.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="449.7000" Y="589.7000"/>
    <Corner X="450.3000" Y="589.7000"/>
    <Corner X="450.3000" Y="590.3000"/>
    <Corner X="449.7000" Y="590.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="449.7000" Y="609.7000"/>
    <Corner X="450.3000" Y="609.7000"/>
    <Corner X="450.3000" Y="610.3000"/>
    <Corner X="449.7000" Y="610.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="449.7000" Y="619.7000"/>
    <Corner X="450.3000" Y="619.7000"/>
    <Corner X="450.3000" Y="620.3000"/>
    <Corner X="449.7000" Y="620.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="459.7000" Y="9.7000"/>
    <Corner X="460.3000" Y="9.7000"/>
    <Corner X="460.3000" Y="10.3000"/>
    <Corner X="459.7000" Y="10.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="459.7000" Y="29.7000"/>
    <Corner X="460.3000" Y="29.7000"/>
    <Corner X="460.3000" Y="30.3000"/>
    <Corner X="459.7000" Y="30.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="459.7000" Y="39.7000"/>
    <Corner X="460.3000" Y="39.7000"/>
    <Corner X="460.3000" Y="40.3000"/>
    <Corner X="459.7000" Y="40.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="459.7000" Y="59.7000"/>
    <Corner X="460.3000" Y="59.7000"/>
    <Corner X="460.3000" Y="60.3000"/>
    <Corner X="459.7000" Y="60.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="459.7000" Y="69.7000"/>
    <Corner X="460.3000" Y="69.7000"/>
    <Corner X="460.3000" Y="70.3000"/>
    <Corner X="459.7000" Y="70.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="459.7000" Y="89.7000"/>
    <Corner X="460.3000" Y="89.7000"/>
    <Corner X="460.3000" Y="90.3000"/>
    <Corner X="459.7000" Y="90.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="459.7000" Y="99.7000"/>
    <Corner X="460.3000" Y="99.7000"/>
    <Corner X="460.3000" Y="100.3000"/>
    <Corner X="459.7000" Y="100.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="459.7000" Y="119.7000"/>
    <Corner X="460.3000" Y="119.7000"/>
    <Corner X="460.3000" Y="120.3000"/>
    <Corner X="459.7000" Y="120.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="459.7000" Y="129.7000"/>
    <Corner X="460.3000" Y="129.7000"/>
    <Corner X="460.3000" Y="130.3000"/>
    <Corner X="459.7000" Y="130.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="459.7000" Y="149.7000"/>
    <Corner X="460.3000" Y="149.7000"/>
    <Corner X="460.3000" Y="150.3000"/>
    <Corner X="459.7000" Y="150.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="459.7000" Y="159.7000"/>
    <Corner X="460.3000" Y="159.7000"/>
    <Corner X="460.3000" Y="160.3000"/>
    <Corner X="459.7000" Y="160.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="459.7000" Y="179.7000"/>
    <Corner X="460.3000" Y="179.7000"/>
    <Corner X="460.3000" Y="180.3000"/>
    <Corner X="459.7000" Y="180.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="459.7000" Y="189.7000"/>
    <Corner X="460.3000" Y="189.7000"/>
    <Corner X="460.3000" Y="190.3000"/>
    <Corner X="459.7000" Y="190.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="459.7000" Y="209.7000"/>
    <Corner X="460.3000" Y="209.7000"/>
    <Corner X="460.3000" Y="210.3000"/>
    <Corner X="459.7000" Y="210.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="459.7000" Y="219.7000"/>
    <Corner X="460.3000" Y="219.7000"/>
    <Corner X="460.3000" Y="220.3000"/>
    <Corner X="459.7000" Y="220.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="459.7000" Y="239.7000"/>
    <Corner X="460.3000" Y="239.7000"/>
    <Corner X="460.3000" Y="240.3000"/>
    <Corner X="459.7000" Y="240.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="459.7000" Y="249.7000"/>
    <Corner X="460.3000" Y="249.7000"/>
    <Corner X="460.3000" Y="250.3000"/>
    <Corner X="459.7000" Y="250.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="459.7000" Y="269.7000"/>
    <Corner X="460.3000" Y="269.7000"/>
    <Corner X="460.3000" Y="270.3000"/>
    <Corner X="459.7000" Y="270.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="459.7000" Y="279.7000"/>
    <Corner X="460.3000" Y="279.7000"/>
    <Corner X="460.3000" Y="280.3000"/>
    <Corner X="459.7000" Y="280.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="459.7000" Y="299.7000"/>
    <Corner X="460.3000" Y="299.7000"/>
    <Corner X="460.3000" Y="300.3000"/>
    <Corner X="459.7000" Y="300.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="459.7000" Y="309.7000"/>
    <Corner X="460.3000" Y="309.7000"/>
    <Corner X="460.3000" Y="310.3000"/>
    <Corner X="459.7000" Y="310.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="459.7000" Y="329.7000"/>
    <Corner X="460.3000" Y="329.7000"/>
    <Corner X="460.3000" Y="330.3000"/>
    <Corner X="459.7000" Y="330.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="459.7000" Y="339.7000"/>
    <Corner X="460.3000" Y="339.7000"/>
    <Corner X="460.3000" Y="340.3000"/>
    <Corner X="459.7000" Y="340.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="459.7000" Y="359.7000"/>
    <Corner X="460.3000" Y="359.7000"/>
    <Corner X="460.3000" Y="360.3000"/>
    <Corner X="459.7000" Y="360.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="459.7000" Y="369.7000"/>
    <Corner X="460.3000" Y="369.7000"/>
    <Corner X="460.3000" Y="370.3000"/>
    <Corner X="459.7000" Y="370.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="459.7000" Y="389.7000"/>
    <Corner X="460.3000" Y="389.7000"/>
    <Corner X="460.3000" Y="390.3000"/>
    <Corner X="459.7000" Y="390.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="459.7000" Y="399.7000"/>
    <Corner X="460.3000" Y="399.7000"/>
    <Corner X="460.3000" Y="400.3000"/>
    <Corner X="459.7000" Y="400.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="459.7000" Y="419.7000"/>
    <Corner X="460.3000" Y="419.7000"/>
    <Corner X="460.3000" Y="420.3000"/>
    <Corner X="459.7000" Y="420.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="459.7000" Y="429.7000"/>
    <Corner X="460.3000" Y="429.7000"/>
    <Corner X="460.3000" Y="430.3000"/>
    <Corner X="459.7000" Y="430.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="459.7000" Y="449.7000"/>
    <Corner X="460.3000" Y="449.7000"/>
    <Corner X="460.3000" Y="450.3000"/>
    <Corner X="459.7000" Y="450.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="459.7000" Y="459.7000"/>
    <Corner X="460.3000" Y="459.7000"/>
    <Corner X="460.3000" Y="460.3000"/>
    <Corner X="459.7000" Y="460.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="459.7000" Y="479.7000"/>
    <Corner X="460.3000" Y="479.7000"/>
    <Corner X="460.3000" Y="480.3000"/>
    <Corner X="459.7000" Y="480.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="459.7000" Y="489.7000"/>
    <Corner X="460.3000" Y="489.7000"/>
    <Corner X="460.3000" Y="490.3000"/>
    <Corner X="459.7000" Y="490.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="459.7000" Y="509.7000"/>
    <Corner X="460.3000" Y="509.7000"/>
    <Corner X="460.3000" Y="510.3000"/>
    <Corner X="459.7000" Y="510.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="459.7000" Y="519.7000"/>
    <Corner X="460.3000" Y="519.7000"/>
    <Corner X="460.3000" Y="520.3000"/>
    <Corner X="459.7000" Y="520.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="459.7000" Y="539.7000"/>
    <Corner X="460.3000" Y="539.7000"/>
    <Corner X="460.3000" Y="540.3000"/>
    <Corner X="459.7000" Y="540.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="459.7000" Y="549.7000"/>
    <Corner X="460.3000" Y="549.7000"/>
    <Corner X="460.3000" Y="550.3000"/>
    <Corner X="459.7000" Y="550.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="459.7000" Y="569.7000"/>
    <Corner X="460.3000" Y="569.7000"/>
    <Corner X="460.3000" Y="570.3000"/>
    <Corner X="459.7000" Y="570.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="459.7000" Y="579.7000"/>
    <Corner X="460.3000" Y="579.7000"/>
    <Corner X="460.3000" Y="580.3000"/>
    <Corner X="459.7000" Y="580.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="459.7000" Y="599.7000"/>
    <Corner X="460.3000" Y="599.7000"/>
    <Corner X="460.3000" Y="600.3000"/>
    <Corner X="459.7000" Y="600.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="459.7000" Y="609.7000"/>
    <Corner X="460.3000" Y="609.7000"/>
    <Corner X="460.3000" Y="610.3000"/>
    <Corner X="459.7000" Y="610.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="459.7000" Y="629.7000"/>
    <Corner X="460.3000" Y="629.7000"/>
    <Corner X="460.3000" Y="630.3000"/>
    <Corner X="459.7000" Y="630.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="469.7000" Y="19.7000"/>
    <Corner X="470.3000" Y="19.7000"/>
    <Corner X="470.3000" Y="20.3000"/>
    <Corner X="469.7000" Y="20.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="469.7000" Y="29.7000"/>
    <Corner X="470.3000" Y="29.7000"/>
    <Corner X="470.3000" Y="30.3000"/>
    <Corner X="469.7000" Y="30.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="469.7000" Y="49.7000"/>
    <Corner X="470.3000" Y="49.7000"/>
    <Corner X="470.3000" Y="50.3000"/>
    <Corner X="469.7000" Y="50.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="469.7000" Y="59.7000"/>
    <Corner X="470.3000" Y="59.7000"/>
    <Corner X="470.3000" Y="60.3000"/>
    <Corner X="469.7000" Y="60.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="469.7000" Y="79.7000"/>
    <Corner X="470.3000" Y="79.7000"/>
    <Corner X="470.3000" Y="80.3000"/>
    <Corner X="469.7000" Y="80.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="469.7000" Y="89.7000"/>
    <Corner X="470.3000" Y="89.7000"/>
    <Corner X="470.3000" Y="90.3000"/>
    <Corner X="469.7000" Y="90.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="469.7000" Y="109.7000"/>
    <Corner X="470.3000" Y="109.7000"/>
    <Corner X="470.3000" Y="110.3000"/>
    <Corner X="469.7000" Y="110.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="469.7000" Y="119.7000"/>
    <Corner X="470.3000" Y="119.7000"/>
    <Corner X="470.3000" Y="120.3000"/>
    <Corner X="469.7000" Y="120.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="469.7000" Y="139.7000"/>
    <Corner X="470.3000" Y="139.7000"/>
    <Corner X="470.3000" Y="140.3000"/>
    <Corner X="469.7000" Y="140.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="469.7000" Y="149.7000"/>
    <Corner X="470.3000" Y="149.7000"/>
    <Corner X="470.3000" Y="150.3000"/>
    <Corner X="469.7000" Y="150.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="469.7000" Y="169.7000"/>
    <Corner X="470.3000" Y="169.7000"/>
    <Corner X="470.3000" Y="170.3000"/>
    <Corner X="469.7000" Y="170.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="469.7000" Y="179.7000"/>
    <Corner X="470.3000" Y="179.7000"/>
    <Corner X="470.3000" Y="180.3000"/>
    <Corner X="469.7000" Y="180.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="469.7000" Y="199.7000"/>
    <Corner X="470.3000" Y="199.7000"/>
    <Corner X="470.3000" Y="200.3000"/>
    <Corner X="469.7000" Y="200.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="469.7000" Y="209.7000"/>
    <Corner X="470.3000" Y="209.7000"/>
    <Corner X="470.3000" Y="210.3000"/>
    <Corner X="469.7000" Y="210.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="469.7000" Y="229.7000"/>
    <Corner X="470.3000" Y="229.7000"/>
    <Corner X="470.3000" Y="230.3000"/>
    <Corner X="469.7000" Y="230.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="469.7000" Y="239.7000"/>
    <Corner X="470.3000" Y="239.7000"/>
    <Corner X="470.3000" Y="240.3000"/>
    <Corner X="469.7000" Y="240.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="469.7000" Y="259.7000"/>
    <Corner X="470.3000" Y="259.7000"/>
    <Corner X="470.3000" Y="260.3000"/>
    <Corner X="469.7000" Y="260.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="469.7000" Y="269.7000"/>
    <Corner X="470.3000" Y="269.7000"/>
    <Corner X="470.3000" Y="270.3000"/>
    <Corner X="469.7000" Y="270.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="469.7000" Y="289.7000"/>
    <Corner X="470.3000" Y="289.7000"/>
    <Corner X="470.3000" Y="290.3000"/>
    <Corner X="469.7000" Y="290.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="469.7000" Y="299.7000"/>
    <Corner X="470.3000" Y="299.7000"/>
    <Corner X="470.3000" Y="300.3000"/>
    <Corner X="469.7000" Y="300.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="469.7000" Y="319.7000"/>
    <Corner X="470.3000" Y="319.7000"/>
    <Corner X="470.3000" Y="320.3000"/>
    <Corner X="469.7000" Y="320.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="469.7000" Y="329.7000"/>
    <Corner X="470.3000" Y="329.7000"/>
    <Corner X="470.3000" Y="330.3000"/>
    <Corner X="469.7000" Y="330.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="469.7000" Y="349.7000"/>
    <Corner X="470.3000" Y="349.7000"/>
    <Corner X="470.3000" Y="350.3000"/>
    <Corner X="469.7000" Y="350.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="469.7000" Y="359.7000"/>
    <Corner X="470.3000" Y="359.7000"/>
    <Corner X="470.3000" Y="360.3000"/>
    <Corner X="469.7000" Y="360.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="469.7000" Y="379.7000"/>
    <Corner X="470.3000" Y="379.7000"/>
    <Corner X="470.3000" Y="380.3000"/>
    <Corner X="469.7000" Y="380.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="469.7000" Y="389.7000"/>
    <Corner X="470.3000" Y="389.7000"/>
    <Corner X="470.3000" Y="390.3000"/>
    <Corner X="469.7000" Y="390.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="469.7000" Y="409.7000"/>
    <Corner X="470.3000" Y="409.7000"/>
    <Corner X="470.3000" Y="410.3000"/>
    <Corner X="469.7000" Y="410.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="469.7000" Y="419.7000"/>
    <Corner X="470.3000" Y="419.7000"/>
    <Corner X="470.3000" Y="420.3000"/>
    <Corner X="469.7000" Y="420.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="469.7000" Y="439.7000"/>
    <Corner X="470.3000" Y="439.7000"/>
    <Corner X="470.3000" Y="440.3000"/>
    <Corner X="469.7000" Y="440.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="469.7000" Y="449.7000"/>
    <Corner X="470.3000" Y="449.7000"/>
    <Corner X="470.3000" Y="450.3000"/>
    <Corner X="469.7000" Y="450.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="469.7000" Y="469.7000"/>
    <Corner X="470.3000" Y="469.7000"/>
    <Corner X="470.3000" Y="470.3000"/>
    <Corner X="469.7000" Y="470.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="469.7000" Y="479.7000"/>
    <Corner X="470.3000" Y="479.7000"/>
    <Corner X="470.3000" Y="480.3000"/>
    <Corner X="469.7000" Y="480.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="469.7000" Y="499.7000"/>
    <Corner X="470.3000" Y="499.7000"/>
    <Corner X="470.3000" Y="500.3000"/>
    <Corner X="469.7000" Y="500.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="469.7000" Y="509.7000"/>
    <Corner X="470.3000" Y="509.7000"/>
    <Corner X="470.3000" Y="510.3000"/>
    <Corner X="469.7000" Y="510.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="469.7000" Y="529.7000"/>
    <Corner X="470.3000" Y="529.7000"/>
    <Corner X="470.3000" Y="530.3000"/>
    <Corner X="469.7000" Y="530.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="469.7000" Y="539.7000"/>
    <Corner X="470.3000" Y="539.7000"/>
    <Corner X="470.3000" Y="540.3000"/>
    <Corner X="469.7000" Y="540.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="469.7000" Y="559.7000"/>
    <Corner X="470.3000" Y="559.7000"/>
    <Corner X="470.3000" Y="560.3000"/>
    <Corner X="469.7000" Y="560.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="469.7000" Y="569.7000"/>
    <Corner X="470.3000" Y="569.7000"/>
    <Corner X="470.3000" Y="570.3000"/>
    <Corner X="469.7000" Y="570.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="469.7000" Y="589.7000"/>
    <Corner X="470.3000" Y="589.7000"/>
    <Corner X="470.3000" Y="590.3000"/>
    <Corner X="469.7000" Y="590.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="469.7000" Y="599.7000"/>
    <Corner X="470.3000" Y="599.7000"/>
    <Corner X="470.3000" Y="600.3000"/>
    <Corner X="469.7000" Y="600.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="469.7000" Y="619.7000"/>
    <Corner X="470.3000" Y="619.7000"/>
    <Corner X="470.3000" Y="620.3000"/>
    <Corner X="469.7000" Y="620.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="469.7000" Y="629.7000"/>
    <Corner X="470.3000" Y="629.7000"/>
    <Corner X="470.3000" Y="630.3000"/>
    <Corner X="469.7000" Y="630.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="479.7000" Y="9.7000"/>
    <Corner X="480.3000" Y="9.7000"/>
    <Corner X="480.3000" Y="10.3000"/>
    <Corner X="479.7000" Y="10.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="479.7000" Y="19.7000"/>
    <Corner X="480.3000" Y="19.7000"/>
    <Corner X="480.3000" Y="20.3000"/>
    <Corner X="479.7000" Y="20.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="479.7000" Y="39.7000"/>
    <Corner X="480.3000" Y="39.7000"/>
    <Corner X="480.3000" Y="40.3000"/>
    <Corner X="479.7000" Y="40.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="479.7000" Y="49.7000"/>
    <Corner X="480.3000" Y="49.7000"/>
    <Corner X="480.3000" Y="50.3000"/>
    <Corner X="479.7000" Y="50.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="479.7000" Y="69.7000"/>
    <Corner X="480.3000" Y="69.7000"/>
    <Corner X="480.3000" Y="70.3000"/>
    <Corner X="479.7000" Y="70.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="479.7000" Y="79.7000"/>
    <Corner X="480.3000" Y="79.7000"/>
    <Corner X="480.3000" Y="80.3000"/>
    <Corner X="479.7000" Y="80.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="479.7000" Y="99.7000"/>
    <Corner X="480.3000" Y="99.7000"/>
    <Corner X="480.3000" Y="100.3000"/>
    <Corner X="479.7000" Y="100.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="479.7000" Y="109.7000"/>
    <Corner X="480.3000" Y="109.7000"/>
    <Corner X="480.3000" Y="110.3000"/>
    <Corner X="479.7000" Y="110.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="479.7000" Y="129.7000"/>
    <Corner X="480.3000" Y="129.7000"/>
    <Corner X="480.3000" Y="130.3000"/>
    <Corner X="479.7000" Y="130.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="479.7000" Y="139.7000"/>
    <Corner X="480.3000" Y="139.7000"/>
    <Corner X="480.3000" Y="140.3000"/>
    <Corner X="479.7000" Y="140.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="479.7000" Y="159.7000"/>
    <Corner X="480.3000" Y="159.7000"/>
    <Corner X="480.3000" Y="160.3000"/>
    <Corner X="479.7000" Y="160.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="479.7000" Y="169.7000"/>
    <Corner X="480.3000" Y="169.7000"/>
    <Corner X="480.3000" Y="170.3000"/>
    <Corner X="479.7000" Y="170.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="479.7000" Y="189.7000"/>
    <Corner X="480.3000" Y="189.7000"/>
    <Corner X="480.3000" Y="190.3000"/>
    <Corner X="479.7000" Y="190.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="479.7000" Y="199.7000"/>
    <Corner X="480.3000" Y="199.7000"/>
    <Corner X="480.3000" Y="200.3000"/>
    <Corner X="479.7000" Y="200.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="479.7000" Y="219.7000"/>
    <Corner X="480.3000" Y="219.7000"/>
    <Corner X="480.3000" Y="220.3000"/>
    <Corner X="479.7000" Y="220.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="479.7000" Y="229.7000"/>
    <Corner X="480.3000" Y="229.7000"/>
    <Corner X="480.3000" Y="230.3000"/>
    <Corner X="479.7000" Y="230.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="479.7000" Y="249.7000"/>
    <Corner X="480.3000" Y="249.7000"/>
    <Corner X="480.3000" Y="250.3000"/>
    <Corner X="479.7000" Y="250.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="479.7000" Y="259.7000"/>
    <Corner X="480.3000" Y="259.7000"/>
    <Corner X="480.3000" Y="260.3000"/>
    <Corner X="479.7000" Y="260.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="479.7000" Y="279.7000"/>
    <Corner X="480.3000" Y="279.7000"/>
    <Corner X="480.3000" Y="280.3000"/>
    <Corner X="479.7000" Y="280.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="479.7000" Y="289.7000"/>
    <Corner X="480.3000" Y="289.7000"/>
    <Corner X="480.3000" Y="290.3000"/>
    <Corner X="479.7000" Y="290.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="479.7000" Y="309.7000"/>
    <Corner X="480.3000" Y="309.7000"/>
    <Corner X="480.3000" Y="310.3000"/>
    <Corner X="479.7000" Y="310.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="479.7000" Y="319.7000"/>
    <Corner X="480.3000" Y="319.7000"/>
    <Corner X="480.3000" Y="320.3000"/>
    <Corner X="479.7000" Y="320.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="479.7000" Y="339.7000"/>
    <Corner X="480.3000" Y="339.7000"/>
    <Corner X="480.3000" Y="340.3000"/>
    <Corner X="479.7000" Y="340.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="479.7000" Y="349.7000"/>
    <Corner X="480.3000" Y="349.7000"/>
    <Corner X="480.3000" Y="350.3000"/>
    <Corner X="479.7000" Y="350.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="479.7000" Y="369.7000"/>
    <Corner X="480.3000" Y="369.7000"/>
    <Corner X="480.3000" Y="370.3000"/>
    <Corner X="479.7000" Y="370.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="479.7000" Y="379.7000"/>
    <Corner X="480.3000" Y="379.7000"/>
    <Corner X="480.3000" Y="380.3000"/>
    <Corner X="479.7000" Y="380.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="479.7000" Y="399.7000"/>
    <Corner X="480.3000" Y="399.7000"/>
    <Corner X="480.3000" Y="400.3000"/>
    <Corner X="479.7000" Y="400.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="479.7000" Y="409.7000"/>
    <Corner X="480.3000" Y="409.7000"/>
    <Corner X="480.3000" Y="410.3000"/>
    <Corner X="479.7000" Y="410.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="479.7000" Y="429.7000"/>
    <Corner X="480.3000" Y="429.7000"/>
    <Corner X="480.3000" Y="430.3000"/>
    <Corner X="479.7000" Y="430.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="479.7000" Y="439.7000"/>
    <Corner X="480.3000" Y="439.7000"/>
    <Corner X="480.3000" Y="440.3000"/>
    <Corner X="479.7000" Y="440.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="479.7000" Y="459.7000"/>
    <Corner X="480.3000" Y="459.7000"/>
    <Corner X="480.3000" Y="460.3000"/>
    <Corner X="479.7000" Y="460.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="479.7000" Y="469.7000"/>
    <Corner X="480.3000" Y="469.7000"/>
    <Corner X="480.3000" Y="470.3000"/>
    <Corner X="479.7000" Y="470.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="479.7000" Y="489.7000"/>
    <Corner X="480.3000" Y="489.7000"/>
    <Corner X="480.3000" Y="490.3000"/>
    <Corner X="479.7000" Y="490.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="479.7000" Y="499.7000"/>
    <Corner X="480.3000" Y="499.7000"/>
    <Corner X="480.3000" Y="500.3000"/>
    <Corner X="479.7000" Y="500.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="479.7000" Y="519.7000"/>
    <Corner X="480.3000" Y="519.7000"/>
    <Corner X="480.3000" Y="520.3000"/>
    <Corner X="479.7000" Y="520.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="479.7000" Y="529.7000"/>
    <Corner X="480.3000" Y="529.7000"/>
    <Corner X="480.3000" Y="530.3000"/>
    <Corner X="479.7000" Y="530.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="479.7000" Y="549.7000"/>
    <Corner X="480.3000" Y="549.7000"/>
    <Corner X="480.3000" Y="550.3000"/>
    <Corner X="479.7000" Y="550.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="479.7000" Y="559.7000"/>
    <Corner X="480.3000" Y="559.7000"/>
    <Corner X="480.3000" Y="560.3000"/>
    <Corner X="479.7000" Y="560.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="479.7000" Y="579.7000"/>
    <Corner X="480.3000" Y="579.7000"/>
    <Corner X="480.3000" Y="580.3000"/>
    <Corner X="479.7000" Y="580.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="479.7000" Y="589.7000"/>
    <Corner X="480.3000" Y="589.7000"/>
    <Corner X="480.3000" Y="590.3000"/>
    <Corner X="479.7000" Y="590.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="479.7000" Y="609.7000"/>
    <Corner X="480.3000" Y="609.7000"/>
    <Corner X="480.3000" Y="610.3000"/>
    <Corner X="479.7000" Y="610.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="479.7000" Y="619.7000"/>
    <Corner X="480.3000" Y="619.7000"/>
    <Corner X="480.3000" Y="620.3000"/>
    <Corner X="479.7000" Y="620.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="489.7000" Y="9.7000"/>
    <Corner X="490.3000" Y="9.7000"/>
    <Corner X="490.3000" Y="10.3000"/>
    <Corner X="489.7000" Y="10.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="489.7000" Y="29.7000"/>
    <Corner X="490.3000" Y="29.7000"/>
    <Corner X="490.3000" Y="30.3000"/>
    <Corner X="489.7000" Y="30.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="489.7000" Y="39.7000"/>
    <Corner X="490.3000" Y="39.7000"/>
    <Corner X="490.3000" Y="40.3000"/>
    <Corner X="489.7000" Y="40.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="489.7000" Y="59.7000"/>
    <Corner X="490.3000" Y="59.7000"/>
    <Corner X="490.3000" Y="60.3000"/>
    <Corner X="489.7000" Y="60.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="489.7000" Y="69.7000"/>
    <Corner X="490.3000" Y="69.7000"/>
    <Corner X="490.3000" Y="70.3000"/>
    <Corner X="489.7000" Y="70.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="489.7000" Y="89.7000"/>
    <Corner X="490.3000" Y="89.7000"/>
    <Corner X="490.3000" Y="90.3000"/>
    <Corner X="489.7000" Y="90.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="489.7000" Y="99.7000"/>
    <Corner X="490.3000" Y="99.7000"/>
    <Corner X="490.3000" Y="100.3000"/>
    <Corner X="489.7000" Y="100.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="489.7000" Y="119.7000"/>
    <Corner X="490.3000" Y="119.7000"/>
    <Corner X="490.3000" Y="120.3000"/>
    <Corner X="489.7000" Y="120.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="489.7000" Y="129.7000"/>
    <Corner X="490.3000" Y="129.7000"/>
    <Corner X="490.3000" Y="130.3000"/>
    <Corner X="489.7000" Y="130.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="489.7000" Y="149.7000"/>
    <Corner X="490.3000" Y="149.7000"/>
    <Corner X="490.3000" Y="150.3000"/>
    <Corner X="489.7000" Y="150.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="489.7000" Y="159.7000"/>
    <Corner X="490.3000" Y="159.7000"/>
    <Corner X="490.3000" Y="160.3000"/>
    <Corner X="489.7000" Y="160.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="489.7000" Y="179.7000"/>
    <Corner X="490.3000" Y="179.7000"/>
    <Corner X="490.3000" Y="180.3000"/>
    <Corner X="489.7000" Y="180.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="489.7000" Y="189.7000"/>
    <Corner X="490.3000" Y="189.7000"/>
    <Corner X="490.3000" Y="190.3000"/>
    <Corner X="489.7000" Y="190.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="489.7000" Y="209.7000"/>
    <Corner X="490.3000" Y="209.7000"/>
    <Corner X="490.3000" Y="210.3000"/>
    <Corner X="489.7000" Y="210.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="489.7000" Y="219.7000"/>
    <Corner X="490.3000" Y="219.7000"/>
    <Corner X="490.3000" Y="220.3000"/>
    <Corner X="489.7000" Y="220.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="489.7000" Y="239.7000"/>
    <Corner X="490.3000" Y="239.7000"/>
    <Corner X="490.3000" Y="240.3000"/>
    <Corner X="489.7000" Y="240.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="489.7000" Y="249.7000"/>
    <Corner X="490.3000" Y="249.7000"/>
    <Corner X="490.3000" Y="250.3000"/>
    <Corner X="489.7000" Y="250.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="489.7000" Y="269.7000"/>
    <Corner X="490.3000" Y="269.7000"/>
    <Corner X="490.3000" Y="270.3000"/>
    <Corner X="489.7000" Y="270.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="489.7000" Y="279.7000"/>
    <Corner X="490.3000" Y="279.7000"/>
    <Corner X="490.3000" Y="280.3000"/>
    <Corner X="489.7000" Y="280.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="489.7000" Y="299.7000"/>
    <Corner X="490.3000" Y="299.7000"/>
    <Corner X="490.3000" Y="300.3000"/>
    <Corner X="489.7000" Y="300.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="489.7000" Y="309.7000"/>
    <Corner X="490.3000" Y="309.7000"/>
    <Corner X="490.3000" Y="310.3000"/>
    <Corner X="489.7000" Y="310.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="489.7000" Y="329.7000"/>
    <Corner X="490.3000" Y="329.7000"/>
    <Corner X="490.3000" Y="330.3000"/>
    <Corner X="489.7000" Y="330.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="489.7000" Y="339.7000"/>
    <Corner X="490.3000" Y="339.7000"/>
    <Corner X="490.3000" Y="340.3000"/>
    <Corner X="489.7000" Y="340.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="489.7000" Y="359.7000"/>
    <Corner X="490.3000" Y="359.7000"/>
    <Corner X="490.3000" Y="360.3000"/>
    <Corner X="489.7000" Y="360.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="489.7000" Y="369.7000"/>
    <Corner X="490.3000" Y="369.7000"/>
    <Corner X="490.3000" Y="370.3000"/>
    <Corner X="489.7000" Y="370.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="489.7000" Y="389.7000"/>
    <Corner X="490.3000" Y="389.7000"/>
    <Corner X="490.3000" Y="390.3000"/>
    <Corner X="489.7000" Y="390.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="489.7000" Y="399.7000"/>
    <Corner X="490.3000" Y="399.7000"/>
    <Corner X="490.3000" Y="400.3000"/>
    <Corner X="489.7000" Y="400.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="489.7000" Y="419.7000"/>
    <Corner X="490.3000" Y="419.7000"/>
    <Corner X="490.3000" Y="420.3000"/>
    <Corner X="489.7000" Y="420.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="489.7000" Y="429.7000"/>
    <Corner X="490.3000" Y="429.7000"/>
    <Corner X="490.3000" Y="430.3000"/>
    <Corner X="489.7000" Y="430.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="489.7000" Y="449.7000"/>
    <Corner X="490.3000" Y="449.7000"/>
    <Corner X="490.3000" Y="450.3000"/>
    <Corner X="489.7000" Y="450.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="489.7000" Y="459.7000"/>
    <Corner X="490.3000" Y="459.7000"/>
    <Corner X="490.3000" Y="460.3000"/>
    <Corner X="489.7000" Y="460.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="489.7000" Y="479.7000"/>
    <Corner X="490.3000" Y="479.7000"/>
    <Corner X="490.3000" Y="480.3000"/>
    <Corner X="489.7000" Y="480.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="489.7000" Y="489.7000"/>
    <Corner X="490.3000" Y="489.7000"/>
    <Corner X="490.3000" Y="490.3000"/>
    <Corner X="489.7000" Y="490.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="489.7000" Y="509.7000"/>
    <Corner X="490.3000" Y="509.7000"/>
    <Corner X="490.3000" Y="510.3000"/>
    <Corner X="489.7000" Y="510.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="489.7000" Y="519.7000"/>
    <Corner X="490.3000" Y="519.7000"/>
    <Corner X="490.3000" Y="520.3000"/>
    <Corner X="489.7000" Y="520.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="489.7000" Y="539.7000"/>
    <Corner X="490.3000" Y="539.7000"/>
    <Corner X="490.3000" Y="540.3000"/>
    <Corner X="489.7000" Y="540.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="489.7000" Y="549.7000"/>
    <Corner X="490.3000" Y="549.7000"/>
    <Corner X="490.3000" Y="550.3000"/>
    <Corner X="489.7000" Y="550.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="489.7000" Y="569.7000"/>
    <Corner X="490.3000" Y="569.7000"/>
    <Corner X="490.3000" Y="570.3000"/>
    <Corner X="489.7000" Y="570.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="489.7000" Y="579.7000"/>
    <Corner X="490.3000" Y="579.7000"/>
    <Corner X="490.3000" Y="580.3000"/>
    <Corner X="489.7000" Y="580.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="489.7000" Y="599.7000"/>
    <Corner X="490.3000" Y="599.7000"/>
    <Corner X="490.3000" Y="600.3000"/>
    <Corner X="489.7000" Y="600.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="489.7000" Y="609.7000"/>
    <Corner X="490.3000" Y="609.7000"/>
    <Corner X="490.3000" Y="610.3000"/>
    <Corner X="489.7000" Y="610.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="489.7000" Y="629.7000"/>
    <Corner X="490.3000" Y="629.7000"/>
    <Corner X="490.3000" Y="630.3000"/>
    <Corner X="489.7000" Y="630.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="499.7000" Y="19.7000"/>
    <Corner X="500.3000" Y="19.7000"/>
    <Corner X="500.3000" Y="20.3000"/>
    <Corner X="499.7000" Y="20.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="499.7000" Y="29.7000"/>
    <Corner X="500.3000" Y="29.7000"/>
    <Corner X="500.3000" Y="30.3000"/>
    <Corner X="499.7000" Y="30.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="499.7000" Y="49.7000"/>
    <Corner X="500.3000" Y="49.7000"/>
    <Corner X="500.3000" Y="50.3000"/>
    <Corner X="499.7000" Y="50.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="499.7000" Y="59.7000"/>
    <Corner X="500.3000" Y="59.7000"/>
    <Corner X="500.3000" Y="60.3000"/>
    <Corner X="499.7000" Y="60.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="499.7000" Y="79.7000"/>
    <Corner X="500.3000" Y="79.7000"/>
    <Corner X="500.3000" Y="80.3000"/>
    <Corner X="499.7000" Y="80.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="499.7000" Y="89.7000"/>
    <Corner X="500.3000" Y="89.7000"/>
    <Corner X="500.3000" Y="90.3000"/>
    <Corner X="499.7000" Y="90.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="499.7000" Y="109.7000"/>
    <Corner X="500.3000" Y="109.7000"/>
    <Corner X="500.3000" Y="110.3000"/>
    <Corner X="499.7000" Y="110.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="499.7000" Y="119.7000"/>
    <Corner X="500.3000" Y="119.7000"/>
    <Corner X="500.3000" Y="120.3000"/>
    <Corner X="499.7000" Y="120.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="499.7000" Y="139.7000"/>
    <Corner X="500.3000" Y="139.7000"/>
    <Corner X="500.3000" Y="140.3000"/>
    <Corner X="499.7000" Y="140.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="499.7000" Y="149.7000"/>
    <Corner X="500.3000" Y="149.7000"/>
    <Corner X="500.3000" Y="150.3000"/>
    <Corner X="499.7000" Y="150.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="499.7000" Y="169.7000"/>
    <Corner X="500.3000" Y="169.7000"/>
    <Corner X="500.3000" Y="170.3000"/>
    <Corner X="499.7000" Y="170.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="499.7000" Y="179.7000"/>
    <Corner X="500.3000" Y="179.7000"/>
    <Corner X="500.3000" Y="180.3000"/>
    <Corner X="499.7000" Y="180.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="499.7000" Y="199.7000"/>
    <Corner X="500.3000" Y="199.7000"/>
    <Corner X="500.3000" Y="200.3000"/>
    <Corner X="499.7000" Y="200.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="499.7000" Y="209.7000"/>
    <Corner X="500.3000" Y="209.7000"/>
    <Corner X="500.3000" Y="210.3000"/>
    <Corner X="499.7000" Y="210.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="499.7000" Y="229.7000"/>
    <Corner X="500.3000" Y="229.7000"/>
    <Corner X="500.3000" Y="230.3000"/>
    <Corner X="499.7000" Y="230.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="499.7000" Y="239.7000"/>
    <Corner X="500.3000" Y="239.7000"/>
    <Corner X="500.3000" Y="240.3000"/>
    <Corner X="499.7000" Y="240.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="499.7000" Y="259.7000"/>
    <Corner X="500.3000" Y="259.7000"/>
    <Corner X="500.3000" Y="260.3000"/>
    <Corner X="499.7000" Y="260.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="499.7000" Y="269.7000"/>
    <Corner X="500.3000" Y="269.7000"/>
    <Corner X="500.3000" Y="270.3000"/>
    <Corner X="499.7000" Y="270.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="499.7000" Y="289.7000"/>
    <Corner X="500.3000" Y="289.7000"/>
    <Corner X="500.3000" Y="290.3000"/>
    <Corner X="499.7000" Y="290.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="499.7000" Y="299.7000"/>
    <Corner X="500.3000" Y="299.7000"/>
    <Corner X="500.3000" Y="300.3000"/>
    <Corner X="499.7000" Y="300.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="499.7000" Y="319.7000"/>
    <Corner X="500.3000" Y="319.7000"/>
    <Corner X="500.3000" Y="320.3000"/>
    <Corner X="499.7000" Y="320.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="499.7000" Y="329.7000"/>
    <Corner X="500.3000" Y="329.7000"/>
    <Corner X="500.3000" Y="330.3000"/>
    <Corner X="499.7000" Y="330.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="499.7000" Y="349.7000"/>
    <Corner X="500.3000" Y="349.7000"/>
    <Corner X="500.3000" Y="350.3000"/>
    <Corner X="499.7000" Y="350.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="499.7000" Y="359.7000"/>
    <Corner X="500.3000" Y="359.7000"/>
    <Corner X="500.3000" Y="360.3000"/>
    <Corner X="499.7000" Y="360.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="499.7000" Y="379.7000"/>
    <Corner X="500.3000" Y="379.7000"/>
    <Corner X="500.3000" Y="380.3000"/>
    <Corner X="499.7000" Y="380.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="499.7000" Y="389.7000"/>
    <Corner X="500.3000" Y="389.7000"/>
    <Corner X="500.3000" Y="390.3000"/>
    <Corner X="499.7000" Y="390.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="499.7000" Y="409.7000"/>
    <Corner X="500.3000" Y="409.7000"/>
    <Corner X="500.3000" Y="410.3000"/>
    <Corner X="499.7000" Y="410.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="499.7000" Y="419.7000"/>
    <Corner X="500.3000" Y="419.7000"/>
    <Corner X="500.3000" Y="420.3000"/>
    <Corner X="499.7000" Y="420.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="499.7000" Y="439.7000"/>
    <Corner X="500.3000" Y="439.7000"/>
    <Corner X="500.3000" Y="440.3000"/>
    <Corner X="499.7000" Y="440.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="499.7000" Y="449.7000"/>
    <Corner X="500.3000" Y="449.7000"/>
    <Corner X="500.3000" Y="450.3000"/>
    <Corner X="499.7000" Y="450.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="499.7000" Y="469.7000"/>
    <Corner X="500.3000" Y="469.7000"/>
    <Corner X="500.3000" Y="470.3000"/>
    <Corner X="499.7000" Y="470.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="499.7000" Y="479.7000"/>
    <Corner X="500.3000" Y="479.7000"/>
    <Corner X="500.3000" Y="480.3000"/>
    <Corner X="499.7000" Y="480.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="499.7000" Y="499.7000"/>
    <Corner X="500.3000" Y="499.7000"/>
    <Corner X="500.3000" Y="500.3000"/>
    <Corner X="499.7000" Y="500.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="499.7000" Y="509.7000"/>
    <Corner X="500.3000" Y="509.7000"/>
    <Corner X="500.3000" Y="510.3000"/>
    <Corner X="499.7000" Y="510.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="499.7000" Y="529.7000"/>
    <Corner X="500.3000" Y="529.7000"/>
    <Corner X="500.3000" Y="530.3000"/>
    <Corner X="499.7000" Y="530.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="499.7000" Y="539.7000"/>
    <Corner X="500.3000" Y="539.7000"/>
    <Corner X="500.3000" Y="540.3000"/>
    <Corner X="499.7000" Y="540.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="499.7000" Y="559.7000"/>
    <Corner X="500.3000" Y="559.7000"/>
    <Corner X="500.3000" Y="560.3000"/>
    <Corner X="499.7000" Y="560.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="499.7000" Y="569.7000"/>
    <Corner X="500.3000" Y="569.7000"/>
    <Corner X="500.3000" Y="570.3000"/>
    <Corner X="499.7000" Y="570.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="499.7000" Y="589.7000"/>
    <Corner X="500.3000" Y="589.7000"/>
    <Corner X="500.3000" Y="590.3000"/>
    <Corner X="499.7000" Y="590.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="499.7000" Y="599.7000"/>
    <Corner X="500.3000" Y="599.7000"/>
    <Corner X="500.3000" Y="600.3000"/>
    <Corner X="499.7000" Y="600.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="499.7000" Y="619.7000"/>
    <Corner X="500.3000" Y="619.7000"/>
    <Corner X="500.3000" Y="620.3000"/>
    <Corner X="499.7000" Y="620.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="499.7000" Y="629.7000"/>
    <Corner X="500.3000" Y="629.7000"/>
    <Corner X="500.3000" Y="630.3000"/>
    <Corner X="499.7000" Y="630.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="509.7000" Y="9.7000"/>
    <Corner X="510.3000" Y="9.7000"/>
    <Corner X="510.3000" Y="10.3000"/>
    <Corner X="509.7000" Y="10.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="509.7000" Y="19.7000"/>
    <Corner X="510.3000" Y="19.7000"/>
    <Corner X="510.3000" Y="20.3000"/>
    <Corner X="509.7000" Y="20.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="509.7000" Y="39.7000"/>
    <Corner X="510.3000" Y="39.7000"/>
    <Corner X="510.3000" Y="40.3000"/>
    <Corner X="509.7000" Y="40.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="509.7000" Y="49.7000"/>
    <Corner X="510.3000" Y="49.7000"/>
    <Corner X="510.3000" Y="50.3000"/>
    <Corner X="509.7000" Y="50.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="509.7000" Y="69.7000"/>
    <Corner X="510.3000" Y="69.7000"/>
    <Corner X="510.3000" Y="70.3000"/>
    <Corner X="509.7000" Y="70.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="509.7000" Y="79.7000"/>
    <Corner X="510.3000" Y="79.7000"/>
    <Corner X="510.3000" Y="80.3000"/>
    <Corner X="509.7000" Y="80.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="509.7000" Y="99.7000"/>
    <Corner X="510.3000" Y="99.7000"/>
    <Corner X="510.3000" Y="100.3000"/>
    <Corner X="509.7000" Y="100.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="509.7000" Y="109.7000"/>
    <Corner X="510.3000" Y="109.7000"/>
    <Corner X="510.3000" Y="110.3000"/>
    <Corner X="509.7000" Y="110.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="509.7000" Y="129.7000"/>
    <Corner X="510.3000" Y="129.7000"/>
    <Corner X="510.3000" Y="130.3000"/>
    <Corner X="509.7000" Y="130.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="509.7000" Y="139.7000"/>
    <Corner X="510.3000" Y="139.7000"/>
    <Corner X="510.3000" Y="140.3000"/>
    <Corner X="509.7000" Y="140.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="509.7000" Y="159.7000"/>
    <Corner X="510.3000" Y="159.7000"/>
    <Corner X="510.3000" Y="160.3000"/>
    <Corner X="509.7000" Y="160.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="509.7000" Y="169.7000"/>
    <Corner X="510.3000" Y="169.7000"/>
    <Corner X="510.3000" Y="170.3000"/>
    <Corner X="509.7000" Y="170.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="509.7000" Y="189.7000"/>
    <Corner X="510.3000" Y="189.7000"/>
    <Corner X="510.3000" Y="190.3000"/>
    <Corner X="509.7000" Y="190.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="509.7000" Y="199.7000"/>
    <Corner X="510.3000" Y="199.7000"/>
    <Corner X="510.3000" Y="200.3000"/>
    <Corner X="509.7000" Y="200.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="509.7000" Y="219.7000"/>
    <Corner X="510.3000" Y="219.7000"/>
    <Corner X="510.3000" Y="220.3000"/>
    <Corner X="509.7000" Y="220.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="509.7000" Y="229.7000"/>
    <Corner X="510.3000" Y="229.7000"/>
    <Corner X="510.3000" Y="230.3000"/>
    <Corner X="509.7000" Y="230.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="509.7000" Y="249.7000"/>
    <Corner X="510.3000" Y="249.7000"/>
    <Corner X="510.3000" Y="250.3000"/>
    <Corner X="509.7000" Y="250.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="509.7000" Y="259.7000"/>
    <Corner X="510.3000" Y="259.7000"/>
    <Corner X="510.3000" Y="260.3000"/>
    <Corner X="509.7000" Y="260.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="509.7000" Y="279.7000"/>
    <Corner X="510.3000" Y="279.7000"/>
    <Corner X="510.3000" Y="280.3000"/>
    <Corner X="509.7000" Y="280.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="509.7000" Y="289.7000"/>
    <Corner X="510.3000" Y="289.7000"/>
    <Corner X="510.3000" Y="290.3000"/>
    <Corner X="509.7000" Y="290.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="509.7000" Y="309.7000"/>
    <Corner X="510.3000" Y="309.7000"/>
    <Corner X="510.3000" Y="310.3000"/>
    <Corner X="509.7000" Y="310.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="509.7000" Y="319.7000"/>
    <Corner X="510.3000" Y="319.7000"/>
    <Corner X="510.3000" Y="320.3000"/>
    <Corner X="509.7000" Y="320.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="509.7000" Y="339.7000"/>
    <Corner X="510.3000" Y="339.7000"/>
    <Corner X="510.3000" Y="340.3000"/>
    <Corner X="509.7000" Y="340.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="509.7000" Y="349.7000"/>
    <Corner X="510.3000" Y="349.7000"/>
    <Corner X="510.3000" Y="350.3000"/>
    <Corner X="509.7000" Y="350.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="509.7000" Y="369.7000"/>
    <Corner X="510.3000" Y="369.7000"/>
    <Corner X="510.3000" Y="370.3000"/>
    <Corner X="509.7000" Y="370.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="509.7000" Y="379.7000"/>
    <Corner X="510.3000" Y="379.7000"/>
    <Corner X="510.3000" Y="380.3000"/>
    <Corner X="509.7000" Y="380.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="509.7000" Y="399.7000"/>
    <Corner X="510.3000" Y="399.7000"/>
    <Corner X="510.3000" Y="400.3000"/>
    <Corner X="509.7000" Y="400.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="509.7000" Y="409.7000"/>
    <Corner X="510.3000" Y="409.7000"/>
    <Corner X="510.3000" Y="410.3000"/>
    <Corner X="509.7000" Y="410.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="509.7000" Y="429.7000"/>
    <Corner X="510.3000" Y="429.7000"/>
    <Corner X="510.3000" Y="430.3000"/>
    <Corner X="509.7000" Y="430.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="509.7000" Y="439.7000"/>
    <Corner X="510.3000" Y="439.7000"/>
    <Corner X="510.3000" Y="440.3000"/>
    <Corner X="509.7000" Y="440.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="509.7000" Y="459.7000"/>
    <Corner X="510.3000" Y="459.7000"/>
    <Corner X="510.3000" Y="460.3000"/>
    <Corner X="509.7000" Y="460.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="509.7000" Y="469.7000"/>
    <Corner X="510.3000" Y="469.7000"/>
    <Corner X="510.3000" Y="470.3000"/>
    <Corner X="509.7000" Y="470.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="509.7000" Y="489.7000"/>
    <Corner X="510.3000" Y="489.7000"/>
    <Corner X="510.3000" Y="490.3000"/>
    <Corner X="509.7000" Y="490.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="509.7000" Y="499.7000"/>
    <Corner X="510.3000" Y="499.7000"/>
    <Corner X="510.3000" Y="500.3000"/>
    <Corner X="509.7000" Y="500.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="509.7000" Y="519.7000"/>
    <Corner X="510.3000" Y="519.7000"/>
    <Corner X="510.3000" Y="520.3000"/>
    <Corner X="509.7000" Y="520.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="509.7000" Y="529.7000"/>
    <Corner X="510.3000" Y="529.7000"/>
    <Corner X="510.3000" Y="530.3000"/>
    <Corner X="509.7000" Y="530.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="509.7000" Y="549.7000"/>
    <Corner X="510.3000" Y="549.7000"/>
    <Corner X="510.3000" Y="550.3000"/>
    <Corner X="509.7000" Y="550.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="509.7000" Y="559.7000"/>
    <Corner X="510.3000" Y="559.7000"/>
    <Corner X="510.3000" Y="560.3000"/>
    <Corner X="509.7000" Y="560.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="509.7000" Y="579.7000"/>
    <Corner X="510.3000" Y="579.7000"/>
    <Corner X="510.3000" Y="580.3000"/>
    <Corner X="509.7000" Y="580.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="509.7000" Y="589.7000"/>
    <Corner X="510.3000" Y="589.7000"/>
    <Corner X="510.3000" Y="590.3000"/>
    <Corner X="509.7000" Y="590.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="509.7000" Y="609.7000"/>
    <Corner X="510.3000" Y="609.7000"/>
    <Corner X="510.3000" Y="610.3000"/>
    <Corner X="509.7000" Y="610.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="509.7000" Y="619.7000"/>
    <Corner X="510.3000" Y="619.7000"/>
    <Corner X="510.3000" Y="620.3000"/>
    <Corner X="509.7000" Y="620.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="519.7000" Y="9.7000"/>
    <Corner X="520.3000" Y="9.7000"/>
    <Corner X="520.3000" Y="10.3000"/>
    <Corner X="519.7000" Y="10.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="519.7000" Y="29.7000"/>
    <Corner X="520.3000" Y="29.7000"/>
    <Corner X="520.3000" Y="30.3000"/>
    <Corner X="519.7000" Y="30.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="519.7000" Y="39.7000"/>
    <Corner X="520.3000" Y="39.7000"/>
    <Corner X="520.3000" Y="40.3000"/>
    <Corner X="519.7000" Y="40.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="519.7000" Y="59.7000"/>
    <Corner X="520.3000" Y="59.7000"/>
    <Corner X="520.3000" Y="60.3000"/>
    <Corner X="519.7000" Y="60.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="519.7000" Y="69.7000"/>
    <Corner X="520.3000" Y="69.7000"/>
    <Corner X="520.3000" Y="70.3000"/>
    <Corner X="519.7000" Y="70.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="519.7000" Y="89.7000"/>
    <Corner X="520.3000" Y="89.7000"/>
    <Corner X="520.3000" Y="90.3000"/>
    <Corner X="519.7000" Y="90.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="519.7000" Y="99.7000"/>
    <Corner X="520.3000" Y="99.7000"/>
    <Corner X="520.3000" Y="100.3000"/>
    <Corner X="519.7000" Y="100.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="519.7000" Y="119.7000"/>
    <Corner X="520.3000" Y="119.7000"/>
    <Corner X="520.3000" Y="120.3000"/>
    <Corner X="519.7000" Y="120.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="519.7000" Y="129.7000"/>
    <Corner X="520.3000" Y="129.7000"/>
    <Corner X="520.3000" Y="130.3000"/>
    <Corner X="519.7000" Y="130.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="519.7000" Y="149.7000"/>
    <Corner X="520.3000" Y="149.7000"/>
    <Corner X="520.3000" Y="150.3000"/>
    <Corner X="519.7000" Y="150.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="519.7000" Y="159.7000"/>
    <Corner X="520.3000" Y="159.7000"/>
    <Corner X="520.3000" Y="160.3000"/>
    <Corner X="519.7000" Y="160.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="519.7000" Y="179.7000"/>
    <Corner X="520.3000" Y="179.7000"/>
    <Corner X="520.3000" Y="180.3000"/>
    <Corner X="519.7000" Y="180.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="519.7000" Y="189.7000"/>
    <Corner X="520.3000" Y="189.7000"/>
    <Corner X="520.3000" Y="190.3000"/>
    <Corner X="519.7000" Y="190.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="519.7000" Y="209.7000"/>
    <Corner X="520.3000" Y="209.7000"/>
    <Corner X="520.3000" Y="210.3000"/>
    <Corner X="519.7000" Y="210.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="519.7000" Y="219.7000"/>
    <Corner X="520.3000" Y="219.7000"/>
    <Corner X="520.3000" Y="220.3000"/>
    <Corner X="519.7000" Y="220.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="519.7000" Y="239.7000"/>
    <Corner X="520.3000" Y="239.7000"/>
    <Corner X="520.3000" Y="240.3000"/>
    <Corner X="519.7000" Y="240.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="519.7000" Y="249.7000"/>
    <Corner X="520.3000" Y="249.7000"/>
    <Corner X="520.3000" Y="250.3000"/>
    <Corner X="519.7000" Y="250.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="519.7000" Y="269.7000"/>
    <Corner X="520.3000" Y="269.7000"/>
    <Corner X="520.3000" Y="270.3000"/>
    <Corner X="519.7000" Y="270.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="519.7000" Y="279.7000"/>
    <Corner X="520.3000" Y="279.7000"/>
    <Corner X="520.3000" Y="280.3000"/>
    <Corner X="519.7000" Y="280.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="519.7000" Y="299.7000"/>
    <Corner X="520.3000" Y="299.7000"/>
    <Corner X="520.3000" Y="300.3000"/>
    <Corner X="519.7000" Y="300.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="519.7000" Y="309.7000"/>
    <Corner X="520.3000" Y="309.7000"/>
    <Corner X="520.3000" Y="310.3000"/>
    <Corner X="519.7000" Y="310.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="519.7000" Y="329.7000"/>
    <Corner X="520.3000" Y="329.7000"/>
    <Corner X="520.3000" Y="330.3000"/>
    <Corner X="519.7000" Y="330.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="519.7000" Y="339.7000"/>
    <Corner X="520.3000" Y="339.7000"/>
    <Corner X="520.3000" Y="340.3000"/>
    <Corner X="519.7000" Y="340.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="519.7000" Y="359.7000"/>
    <Corner X="520.3000" Y="359.7000"/>
    <Corner X="520.3000" Y="360.3000"/>
    <Corner X="519.7000" Y="360.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="519.7000" Y="369.7000"/>
    <Corner X="520.3000" Y="369.7000"/>
    <Corner X="520.3000" Y="370.3000"/>
    <Corner X="519.7000" Y="370.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="519.7000" Y="389.7000"/>
    <Corner X="520.3000" Y="389.7000"/>
    <Corner X="520.3000" Y="390.3000"/>
    <Corner X="519.7000" Y="390.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="519.7000" Y="399.7000"/>
    <Corner X="520.3000" Y="399.7000"/>
    <Corner X="520.3000" Y="400.3000"/>
    <Corner X="519.7000" Y="400.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="519.7000" Y="419.7000"/>
    <Corner X="520.3000" Y="419.7000"/>
    <Corner X="520.3000" Y="420.3000"/>
    <Corner X="519.7000" Y="420.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="519.7000" Y="429.7000"/>
    <Corner X="520.3000" Y="429.7000"/>
    <Corner X="520.3000" Y="430.3000"/>
    <Corner X="519.7000" Y="430.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="519.7000" Y="449.7000"/>
    <Corner X="520.3000" Y="449.7000"/>
    <Corner X="520.3000" Y="450.3000"/>
    <Corner X="519.7000" Y="450.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="519.7000" Y="459.7000"/>
    <Corner X="520.3000" Y="459.7000"/>
    <Corner X="520.3000" Y="460.3000"/>
    <Corner X="519.7000" Y="460.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="519.7000" Y="479.7000"/>
    <Corner X="520.3000" Y="479.7000"/>
    <Corner X="520.3000" Y="480.3000"/>
    <Corner X="519.7000" Y="480.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="519.7000" Y="489.7000"/>
    <Corner X="520.3000" Y="489.7000"/>
    <Corner X="520.3000" Y="490.3000"/>
    <Corner X="519.7000" Y="490.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="519.7000" Y="509.7000"/>
    <Corner X="520.3000" Y="509.7000"/>
    <Corner X="520.3000" Y="510.3000"/>
    <Corner X="519.7000" Y="510.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="519.7000" Y="519.7000"/>
    <Corner X="520.3000" Y="519.7000"/>
    <Corner X="520.3000" Y="520.3000"/>
    <Corner X="519.7000" Y="520.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="519.7000" Y="539.7000"/>
    <Corner X="520.3000" Y="539.7000"/>
    <Corner X="520.3000" Y="540.3000"/>
    <Corner X="519.7000" Y="540.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="519.7000" Y="549.7000"/>
    <Corner X="520.3000" Y="549.7000"/>
    <Corner X="520.3000" Y="550.3000"/>
    <Corner X="519.7000" Y="550.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="519.7000" Y="569.7000"/>
    <Corner X="520.3000" Y="569.7000"/>
    <Corner X="520.3000" Y="570.3000"/>
    <Corner X="519.7000" Y="570.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="519.7000" Y="579.7000"/>
    <Corner X="520.3000" Y="579.7000"/>
    <Corner X="520.3000" Y="580.3000"/>
    <Corner X="519.7000" Y="580.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="519.7000" Y="599.7000"/>
    <Corner X="520.3000" Y="599.7000"/>
    <Corner X="520.3000" Y="600.3000"/>
    <Corner X="519.7000" Y="600.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="519.7000" Y="609.7000"/>
    <Corner X="520.3000" Y="609.7000"/>
    <Corner X="520.3000" Y="610.3000"/>
    <Corner X="519.7000" Y="610.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="519.7000" Y="629.7000"/>
    <Corner X="520.3000" Y="629.7000"/>
    <Corner X="520.3000" Y="630.3000"/>
    <Corner X="519.7000" Y="630.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="529.7000" Y="19.7000"/>
    <Corner X="530.3000" Y="19.7000"/>
    <Corner X="530.3000" Y="20.3000"/>
    <Corner X="529.7000" Y="20.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="529.7000" Y="29.7000"/>
    <Corner X="530.3000" Y="29.7000"/>
    <Corner X="530.3000" Y="30.3000"/>
    <Corner X="529.7000" Y="30.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="529.7000" Y="49.7000"/>
    <Corner X="530.3000" Y="49.7000"/>
    <Corner X="530.3000" Y="50.3000"/>
    <Corner X="529.7000" Y="50.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="529.7000" Y="59.7000"/>
    <Corner X="530.3000" Y="59.7000"/>
    <Corner X="530.3000" Y="60.3000"/>
    <Corner X="529.7000" Y="60.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="529.7000" Y="79.7000"/>
    <Corner X="530.3000" Y="79.7000"/>
    <Corner X="530.3000" Y="80.3000"/>
    <Corner X="529.7000" Y="80.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="529.7000" Y="89.7000"/>
    <Corner X="530.3000" Y="89.7000"/>
    <Corner X="530.3000" Y="90.3000"/>
    <Corner X="529.7000" Y="90.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="529.7000" Y="109.7000"/>
    <Corner X="530.3000" Y="109.7000"/>
    <Corner X="530.3000" Y="110.3000"/>
    <Corner X="529.7000" Y="110.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="529.7000" Y="119.7000"/>
    <Corner X="530.3000" Y="119.7000"/>
    <Corner X="530.3000" Y="120.3000"/>
    <Corner X="529.7000" Y="120.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="529.7000" Y="139.7000"/>
    <Corner X="530.3000" Y="139.7000"/>
    <Corner X="530.3000" Y="140.3000"/>
    <Corner X="529.7000" Y="140.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="529.7000" Y="149.7000"/>
    <Corner X="530.3000" Y="149.7000"/>
    <Corner X="530.3000" Y="150.3000"/>
    <Corner X="529.7000" Y="150.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="529.7000" Y="169.7000"/>
    <Corner X="530.3000" Y="169.7000"/>
    <Corner X="530.3000" Y="170.3000"/>
    <Corner X="529.7000" Y="170.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="529.7000" Y="179.7000"/>
    <Corner X="530.3000" Y="179.7000"/>
    <Corner X="530.3000" Y="180.3000"/>
    <Corner X="529.7000" Y="180.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="529.7000" Y="199.7000"/>
    <Corner X="530.3000" Y="199.7000"/>
    <Corner X="530.3000" Y="200.3000"/>
    <Corner X="529.7000" Y="200.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="529.7000" Y="209.7000"/>
    <Corner X="530.3000" Y="209.7000"/>
    <Corner X="530.3000" Y="210.3000"/>
    <Corner X="529.7000" Y="210.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="529.7000" Y="229.7000"/>
    <Corner X="530.3000" Y="229.7000"/>
    <Corner X="530.3000" Y="230.3000"/>
    <Corner X="529.7000" Y="230.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="529.7000" Y="239.7000"/>
    <Corner X="530.3000" Y="239.7000"/>
    <Corner X="530.3000" Y="240.3000"/>
    <Corner X="529.7000" Y="240.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="529.7000" Y="259.7000"/>
    <Corner X="530.3000" Y="259.7000"/>
    <Corner X="530.3000" Y="260.3000"/>
    <Corner X="529.7000" Y="260.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="529.7000" Y="269.7000"/>
    <Corner X="530.3000" Y="269.7000"/>
    <Corner X="530.3000" Y="270.3000"/>
    <Corner X="529.7000" Y="270.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="529.7000" Y="289.7000"/>
    <Corner X="530.3000" Y="289.7000"/>
    <Corner X="530.3000" Y="290.3000"/>
    <Corner X="529.7000" Y="290.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="529.7000" Y="299.7000"/>
    <Corner X="530.3000" Y="299.7000"/>
    <Corner X="530.3000" Y="300.3000"/>
    <Corner X="529.7000" Y="300.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="529.7000" Y="319.7000"/>
    <Corner X="530.3000" Y="319.7000"/>
    <Corner X="530.3000" Y="320.3000"/>
    <Corner X="529.7000" Y="320.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="529.7000" Y="329.7000"/>
    <Corner X="530.3000" Y="329.7000"/>
    <Corner X="530.3000" Y="330.3000"/>
    <Corner X="529.7000" Y="330.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="529.7000" Y="349.7000"/>
    <Corner X="530.3000" Y="349.7000"/>
    <Corner X="530.3000" Y="350.3000"/>
    <Corner X="529.7000" Y="350.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="529.7000" Y="359.7000"/>
    <Corner X="530.3000" Y="359.7000"/>
    <Corner X="530.3000" Y="360.3000"/>
    <Corner X="529.7000" Y="360.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="529.7000" Y="379.7000"/>
    <Corner X="530.3000" Y="379.7000"/>
    <Corner X="530.3000" Y="380.3000"/>
    <Corner X="529.7000" Y="380.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="529.7000" Y="389.7000"/>
    <Corner X="530.3000" Y="389.7000"/>
    <Corner X="530.3000" Y="390.3000"/>
    <Corner X="529.7000" Y="390.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="529.7000" Y="409.7000"/>
    <Corner X="530.3000" Y="409.7000"/>
    <Corner X="530.3000" Y="410.3000"/>
    <Corner X="529.7000" Y="410.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="529.7000" Y="419.7000"/>
    <Corner X="530.3000" Y="419.7000"/>
    <Corner X="530.3000" Y="420.3000"/>
    <Corner X="529.7000" Y="420.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="529.7000" Y="439.7000"/>
    <Corner X="530.3000" Y="439.7000"/>
    <Corner X="530.3000" Y="440.3000"/>
    <Corner X="529.7000" Y="440.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="529.7000" Y="449.7000"/>
    <Corner X="530.3000" Y="449.7000"/>
    <Corner X="530.3000" Y="450.3000"/>
    <Corner X="529.7000" Y="450.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="529.7000" Y="469.7000"/>
    <Corner X="530.3000" Y="469.7000"/>
    <Corner X="530.3000" Y="470.3000"/>
    <Corner X="529.7000" Y="470.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="529.7000" Y="479.7000"/>
    <Corner X="530.3000" Y="479.7000"/>
    <Corner X="530.3000" Y="480.3000"/>
    <Corner X="529.7000" Y="480.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="529.7000" Y="499.7000"/>
    <Corner X="530.3000" Y="499.7000"/>
    <Corner X="530.3000" Y="500.3000"/>
    <Corner X="529.7000" Y="500.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="529.7000" Y="509.7000"/>
    <Corner X="530.3000" Y="509.7000"/>
    <Corner X="530.3000" Y="510.3000"/>
    <Corner X="529.7000" Y="510.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="529.7000" Y="529.7000"/>
    <Corner X="530.3000" Y="529.7000"/>
    <Corner X="530.3000" Y="530.3000"/>
    <Corner X="529.7000" Y="530.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="529.7000" Y="539.7000"/>
    <Corner X="530.3000" Y="539.7000"/>
    <Corner X="530.3000" Y="540.3000"/>
    <Corner X="529.7000" Y="540.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="529.7000" Y="559.7000"/>
    <Corner X="530.3000" Y="559.7000"/>
    <Corner X="530.3000" Y="560.3000"/>
    <Corner X="529.7000" Y="560.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="529.7000" Y="569.7000"/>
    <Corner X="530.3000" Y="569.7000"/>
    <Corner X="530.3000" Y="570.3000"/>
    <Corner X="529.7000" Y="570.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="529.7000" Y="589.7000"/>
    <Corner X="530.3000" Y="589.7000"/>
    <Corner X="530.3000" Y="590.3000"/>
    <Corner X="529.7000" Y="590.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="529.7000" Y="599.7000"/>
    <Corner X="530.3000" Y="599.7000"/>
    <Corner X="530.3000" Y="600.3000"/>
    <Corner X="529.7000" Y="600.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="529.7000" Y="619.7000"/>
    <Corner X="530.3000" Y="619.7000"/>
    <Corner X="530.3000" Y="620.3000"/>
    <Corner X="529.7000" Y="620.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="529.7000" Y="629.7000"/>
    <Corner X="530.3000" Y="629.7000"/>
    <Corner X="530.3000" Y="630.3000"/>
    <Corner X="529.7000" Y="630.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="539.7000" Y="9.7000"/>
    <Corner X="540.3000" Y="9.7000"/>
    <Corner X="540.3000" Y="10.3000"/>
    <Corner X="539.7000" Y="10.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="539.7000" Y="19.7000"/>
    <Corner X="540.3000" Y="19.7000"/>
    <Corner X="540.3000" Y="20.3000"/>
    <Corner X="539.7000" Y="20.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="539.7000" Y="39.7000"/>
    <Corner X="540.3000" Y="39.7000"/>
    <Corner X="540.3000" Y="40.3000"/>
    <Corner X="539.7000" Y="40.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="539.7000" Y="49.7000"/>
    <Corner X="540.3000" Y="49.7000"/>
    <Corner X="540.3000" Y="50.3000"/>
    <Corner X="539.7000" Y="50.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="539.7000" Y="69.7000"/>
    <Corner X="540.3000" Y="69.7000"/>
    <Corner X="540.3000" Y="70.3000"/>
    <Corner X="539.7000" Y="70.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="539.7000" Y="79.7000"/>
    <Corner X="540.3000" Y="79.7000"/>
    <Corner X="540.3000" Y="80.3000"/>
    <Corner X="539.7000" Y="80.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="539.7000" Y="99.7000"/>
    <Corner X="540.3000" Y="99.7000"/>
    <Corner X="540.3000" Y="100.3000"/>
    <Corner X="539.7000" Y="100.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="539.7000" Y="109.7000"/>
    <Corner X="540.3000" Y="109.7000"/>
    <Corner X="540.3000" Y="110.3000"/>
    <Corner X="539.7000" Y="110.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="539.7000" Y="129.7000"/>
    <Corner X="540.3000" Y="129.7000"/>
    <Corner X="540.3000" Y="130.3000"/>
    <Corner X="539.7000" Y="130.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="539.7000" Y="139.7000"/>
    <Corner X="540.3000" Y="139.7000"/>
    <Corner X="540.3000" Y="140.3000"/>
    <Corner X="539.7000" Y="140.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="539.7000" Y="159.7000"/>
    <Corner X="540.3000" Y="159.7000"/>
    <Corner X="540.3000" Y="160.3000"/>
    <Corner X="539.7000" Y="160.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="539.7000" Y="169.7000"/>
    <Corner X="540.3000" Y="169.7000"/>
    <Corner X="540.3000" Y="170.3000"/>
    <Corner X="539.7000" Y="170.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="539.7000" Y="189.7000"/>
    <Corner X="540.3000" Y="189.7000"/>
    <Corner X="540.3000" Y="190.3000"/>
    <Corner X="539.7000" Y="190.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="539.7000" Y="199.7000"/>
    <Corner X="540.3000" Y="199.7000"/>
    <Corner X="540.3000" Y="200.3000"/>
    <Corner X="539.7000" Y="200.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="539.7000" Y="219.7000"/>
    <Corner X="540.3000" Y="219.7000"/>
    <Corner X="540.3000" Y="220.3000"/>
    <Corner X="539.7000" Y="220.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="539.7000" Y="229.7000"/>
    <Corner X="540.3000" Y="229.7000"/>
    <Corner X="540.3000" Y="230.3000"/>
    <Corner X="539.7000" Y="230.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="539.7000" Y="249.7000"/>
    <Corner X="540.3000" Y="249.7000"/>
    <Corner X="540.3000" Y="250.3000"/>
    <Corner X="539.7000" Y="250.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="539.7000" Y="259.7000"/>
    <Corner X="540.3000" Y="259.7000"/>
    <Corner X="540.3000" Y="260.3000"/>
    <Corner X="539.7000" Y="260.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="539.7000" Y="279.7000"/>
    <Corner X="540.3000" Y="279.7000"/>
    <Corner X="540.3000" Y="280.3000"/>
    <Corner X="539.7000" Y="280.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="539.7000" Y="289.7000"/>
    <Corner X="540.3000" Y="289.7000"/>
    <Corner X="540.3000" Y="290.3000"/>
    <Corner X="539.7000" Y="290.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="539.7000" Y="309.7000"/>
    <Corner X="540.3000" Y="309.7000"/>
    <Corner X="540.3000" Y="310.3000"/>
    <Corner X="539.7000" Y="310.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="539.7000" Y="319.7000"/>
    <Corner X="540.3000" Y="319.7000"/>
    <Corner X="540.3000" Y="320.3000"/>
    <Corner X="539.7000" Y="320.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="539.7000" Y="339.7000"/>
    <Corner X="540.3000" Y="339.7000"/>
    <Corner X="540.3000" Y="340.3000"/>
    <Corner X="539.7000" Y="340.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="539.7000" Y="349.7000"/>
    <Corner X="540.3000" Y="349.7000"/>
    <Corner X="540.3000" Y="350.3000"/>
    <Corner X="539.7000" Y="350.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="539.7000" Y="369.7000"/>
    <Corner X="540.3000" Y="369.7000"/>
    <Corner X="540.3000" Y="370.3000"/>
    <Corner X="539.7000" Y="370.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="539.7000" Y="379.7000"/>
    <Corner X="540.3000" Y="379.7000"/>
    <Corner X="540.3000" Y="380.3000"/>
    <Corner X="539.7000" Y="380.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="539.7000" Y="399.7000"/>
    <Corner X="540.3000" Y="399.7000"/>
    <Corner X="540.3000" Y="400.3000"/>
    <Corner X="539.7000" Y="400.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="539.7000" Y="409.7000"/>
    <Corner X="540.3000" Y="409.7000"/>
    <Corner X="540.3000" Y="410.3000"/>
    <Corner X="539.7000" Y="410.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="539.7000" Y="429.7000"/>
    <Corner X="540.3000" Y="429.7000"/>
    <Corner X="540.3000" Y="430.3000"/>
    <Corner X="539.7000" Y="430.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="539.7000" Y="439.7000"/>
    <Corner X="540.3000" Y="439.7000"/>
    <Corner X="540.3000" Y="440.3000"/>
    <Corner X="539.7000" Y="440.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="539.7000" Y="459.7000"/>
    <Corner X="540.3000" Y="459.7000"/>
    <Corner X="540.3000" Y="460.3000"/>
    <Corner X="539.7000" Y="460.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="539.7000" Y="469.7000"/>
    <Corner X="540.3000" Y="469.7000"/>
    <Corner X="540.3000" Y="470.3000"/>
    <Corner X="539.7000" Y="470.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="539.7000" Y="489.7000"/>
    <Corner X="540.3000" Y="489.7000"/>
    <Corner X="540.3000" Y="490.3000"/>
    <Corner X="539.7000" Y="490.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="539.7000" Y="499.7000"/>
    <Corner X="540.3000" Y="499.7000"/>
    <Corner X="540.3000" Y="500.3000"/>
    <Corner X="539.7000" Y="500.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="539.7000" Y="519.7000"/>
    <Corner X="540.3000" Y="519.7000"/>
    <Corner X="540.3000" Y="520.3000"/>
    <Corner X="539.7000" Y="520.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="539.7000" Y="529.7000"/>
    <Corner X="540.3000" Y="529.7000"/>
    <Corner X="540.3000" Y="530.3000"/>
    <Corner X="539.7000" Y="530.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="539.7000" Y="549.7000"/>
    <Corner X="540.3000" Y="549.7000"/>
    <Corner X="540.3000" Y="550.3000"/>
    <Corner X="539.7000" Y="550.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="539.7000" Y="559.7000"/>
    <Corner X="540.3000" Y="559.7000"/>
    <Corner X="540.3000" Y="560.3000"/>
    <Corner X="539.7000" Y="560.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="539.7000" Y="579.7000"/>
    <Corner X="540.3000" Y="579.7000"/>
    <Corner X="540.3000" Y="580.3000"/>
    <Corner X="539.7000" Y="580.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="539.7000" Y="589.7000"/>
    <Corner X="540.3000" Y="589.7000"/>
    <Corner X="540.3000" Y="590.3000"/>
    <Corner X="539.7000" Y="590.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="539.7000" Y="609.7000"/>
    <Corner X="540.3000" Y="609.7000"/>
    <Corner X="540.3000" Y="610.3000"/>
    <Corner X="539.7000" Y="610.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="539.7000" Y="619.7000"/>
    <Corner X="540.3000" Y="619.7000"/>
    <Corner X="540.3000" Y="620.3000"/>
    <Corner X="539.7000" Y="620.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="549.7000" Y="9.7000"/>
    <Corner X="550.3000" Y="9.7000"/>
    <Corner X="550.3000" Y="10.3000"/>
    <Corner X="549.7000" Y="10.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="549.7000" Y="29.7000"/>
    <Corner X="550.3000" Y="29.7000"/>
    <Corner X="550.3000" Y="30.3000"/>
    <Corner X="549.7000" Y="30.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="549.7000" Y="39.7000"/>
    <Corner X="550.3000" Y="39.7000"/>
    <Corner X="550.3000" Y="40.3000"/>
    <Corner X="549.7000" Y="40.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="549.7000" Y="59.7000"/>
    <Corner X="550.3000" Y="59.7000"/>
    <Corner X="550.3000" Y="60.3000"/>
    <Corner X="549.7000" Y="60.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="549.7000" Y="69.7000"/>
    <Corner X="550.3000" Y="69.7000"/>
    <Corner X="550.3000" Y="70.3000"/>
    <Corner X="549.7000" Y="70.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="549.7000" Y="89.7000"/>
    <Corner X="550.3000" Y="89.7000"/>
    <Corner X="550.3000" Y="90.3000"/>
    <Corner X="549.7000" Y="90.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="549.7000" Y="99.7000"/>
    <Corner X="550.3000" Y="99.7000"/>
    <Corner X="550.3000" Y="100.3000"/>
    <Corner X="549.7000" Y="100.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="549.7000" Y="119.7000"/>
    <Corner X="550.3000" Y="119.7000"/>
    <Corner X="550.3000" Y="120.3000"/>
    <Corner X="549.7000" Y="120.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="549.7000" Y="129.7000"/>
    <Corner X="550.3000" Y="129.7000"/>
    <Corner X="550.3000" Y="130.3000"/>
    <Corner X="549.7000" Y="130.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="549.7000" Y="149.7000"/>
    <Corner X="550.3000" Y="149.7000"/>
    <Corner X="550.3000" Y="150.3000"/>
    <Corner X="549.7000" Y="150.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="549.7000" Y="159.7000"/>
    <Corner X="550.3000" Y="159.7000"/>
    <Corner X="550.3000" Y="160.3000"/>
    <Corner X="549.7000" Y="160.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="549.7000" Y="179.7000"/>
    <Corner X="550.3000" Y="179.7000"/>
    <Corner X="550.3000" Y="180.3000"/>
    <Corner X="549.7000" Y="180.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="549.7000" Y="189.7000"/>
    <Corner X="550.3000" Y="189.7000"/>
    <Corner X="550.3000" Y="190.3000"/>
    <Corner X="549.7000" Y="190.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="549.7000" Y="209.7000"/>
    <Corner X="550.3000" Y="209.7000"/>
    <Corner X="550.3000" Y="210.3000"/>
    <Corner X="549.7000" Y="210.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="549.7000" Y="219.7000"/>
    <Corner X="550.3000" Y="219.7000"/>
    <Corner X="550.3000" Y="220.3000"/>
    <Corner X="549.7000" Y="220.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="549.7000" Y="239.7000"/>
    <Corner X="550.3000" Y="239.7000"/>
    <Corner X="550.3000" Y="240.3000"/>
    <Corner X="549.7000" Y="240.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="549.7000" Y="249.7000"/>
    <Corner X="550.3000" Y="249.7000"/>
    <Corner X="550.3000" Y="250.3000"/>
    <Corner X="549.7000" Y="250.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="549.7000" Y="269.7000"/>
    <Corner X="550.3000" Y="269.7000"/>
    <Corner X="550.3000" Y="270.3000"/>
    <Corner X="549.7000" Y="270.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="549.7000" Y="279.7000"/>
    <Corner X="550.3000" Y="279.7000"/>
    <Corner X="550.3000" Y="280.3000"/>
    <Corner X="549.7000" Y="280.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="549.7000" Y="299.7000"/>
    <Corner X="550.3000" Y="299.7000"/>
    <Corner X="550.3000" Y="300.3000"/>
    <Corner X="549.7000" Y="300.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="549.7000" Y="309.7000"/>
    <Corner X="550.3000" Y="309.7000"/>
    <Corner X="550.3000" Y="310.3000"/>
    <Corner X="549.7000" Y="310.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="549.7000" Y="329.7000"/>
    <Corner X="550.3000" Y="329.7000"/>
    <Corner X="550.3000" Y="330.3000"/>
    <Corner X="549.7000" Y="330.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="549.7000" Y="339.7000"/>
    <Corner X="550.3000" Y="339.7000"/>
    <Corner X="550.3000" Y="340.3000"/>
    <Corner X="549.7000" Y="340.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="549.7000" Y="359.7000"/>
    <Corner X="550.3000" Y="359.7000"/>
    <Corner X="550.3000" Y="360.3000"/>
    <Corner X="549.7000" Y="360.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="549.7000" Y="369.7000"/>
    <Corner X="550.3000" Y="369.7000"/>
    <Corner X="550.3000" Y="370.3000"/>
    <Corner X="549.7000" Y="370.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="549.7000" Y="389.7000"/>
    <Corner X="550.3000" Y="389.7000"/>
    <Corner X="550.3000" Y="390.3000"/>
    <Corner X="549.7000" Y="390.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="549.7000" Y="399.7000"/>
    <Corner X="550.3000" Y="399.7000"/>
    <Corner X="550.3000" Y="400.3000"/>
    <Corner X="549.7000" Y="400.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="549.7000" Y="419.7000"/>
    <Corner X="550.3000" Y="419.7000"/>
    <Corner X="550.3000" Y="420.3000"/>
    <Corner X="549.7000" Y="420.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="549.7000" Y="429.7000"/>
    <Corner X="550.3000" Y="429.7000"/>
    <Corner X="550.3000" Y="430.3000"/>
    <Corner X="549.7000" Y="430.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="549.7000" Y="449.7000"/>
    <Corner X="550.3000" Y="449.7000"/>
    <Corner X="550.3000" Y="450.3000"/>
    <Corner X="549.7000" Y="450.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="549.7000" Y="459.7000"/>
    <Corner X="550.3000" Y="459.7000"/>
    <Corner X="550.3000" Y="460.3000"/>
    <Corner X="549.7000" Y="460.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="549.7000" Y="479.7000"/>
    <Corner X="550.3000" Y="479.7000"/>
    <Corner X="550.3000" Y="480.3000"/>
    <Corner X="549.7000" Y="480.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="549.7000" Y="489.7000"/>
    <Corner X="550.3000" Y="489.7000"/>
    <Corner X="550.3000" Y="490.3000"/>
    <Corner X="549.7000" Y="490.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="549.7000" Y="509.7000"/>
    <Corner X="550.3000" Y="509.7000"/>
    <Corner X="550.3000" Y="510.3000"/>
    <Corner X="549.7000" Y="510.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="549.7000" Y="519.7000"/>
    <Corner X="550.3000" Y="519.7000"/>
    <Corner X="550.3000" Y="520.3000"/>
    <Corner X="549.7000" Y="520.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="549.7000" Y="539.7000"/>
    <Corner X="550.3000" Y="539.7000"/>
    <Corner X="550.3000" Y="540.3000"/>
    <Corner X="549.7000" Y="540.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="549.7000" Y="549.7000"/>
    <Corner X="550.3000" Y="549.7000"/>
    <Corner X="550.3000" Y="550.3000"/>
    <Corner X="549.7000" Y="550.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="549.7000" Y="569.7000"/>
    <Corner X="550.3000" Y="569.7000"/>
    <Corner X="550.3000" Y="570.3000"/>
    <Corner X="549.7000" Y="570.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="549.7000" Y="579.7000"/>
    <Corner X="550.3000" Y="579.7000"/>
    <Corner X="550.3000" Y="580.3000"/>
    <Corner X="549.7000" Y="580.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="549.7000" Y="599.7000"/>
    <Corner X="550.3000" Y="599.7000"/>
    <Corner X="550.3000" Y="600.3000"/>
    <Corner X="549.7000" Y="600.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="549.7000" Y="609.7000"/>
    <Corner X="550.3000" Y="609.7000"/>
    <Corner X="550.3000" Y="610.3000"/>
    <Corner X="549.7000" Y="610.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="549.7000" Y="629.7000"/>
    <Corner X="550.3000" Y="629.7000"/>
    <Corner X="550.3000" Y="630.3000"/>
    <Corner X="549.7000" Y="630.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="559.7000" Y="19.7000"/>
    <Corner X="560.3000" Y="19.7000"/>
    <Corner X="560.3000" Y="20.3000"/>
    <Corner X="559.7000" Y="20.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="559.7000" Y="29.7000"/>
    <Corner X="560.3000" Y="29.7000"/>
    <Corner X="560.3000" Y="30.3000"/>
    <Corner X="559.7000" Y="30.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="559.7000" Y="49.7000"/>
    <Corner X="560.3000" Y="49.7000"/>
    <Corner X="560.3000" Y="50.3000"/>
    <Corner X="559.7000" Y="50.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="559.7000" Y="59.7000"/>
    <Corner X="560.3000" Y="59.7000"/>
    <Corner X="560.3000" Y="60.3000"/>
    <Corner X="559.7000" Y="60.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="559.7000" Y="79.7000"/>
    <Corner X="560.3000" Y="79.7000"/>
    <Corner X="560.3000" Y="80.3000"/>
    <Corner X="559.7000" Y="80.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="559.7000" Y="89.7000"/>
    <Corner X="560.3000" Y="89.7000"/>
    <Corner X="560.3000" Y="90.3000"/>
    <Corner X="559.7000" Y="90.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="559.7000" Y="109.7000"/>
    <Corner X="560.3000" Y="109.7000"/>
    <Corner X="560.3000" Y="110.3000"/>
    <Corner X="559.7000" Y="110.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="559.7000" Y="119.7000"/>
    <Corner X="560.3000" Y="119.7000"/>
    <Corner X="560.3000" Y="120.3000"/>
    <Corner X="559.7000" Y="120.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="559.7000" Y="139.7000"/>
    <Corner X="560.3000" Y="139.7000"/>
    <Corner X="560.3000" Y="140.3000"/>
    <Corner X="559.7000" Y="140.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="559.7000" Y="149.7000"/>
    <Corner X="560.3000" Y="149.7000"/>
    <Corner X="560.3000" Y="150.3000"/>
    <Corner X="559.7000" Y="150.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="559.7000" Y="169.7000"/>
    <Corner X="560.3000" Y="169.7000"/>
    <Corner X="560.3000" Y="170.3000"/>
    <Corner X="559.7000" Y="170.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="559.7000" Y="179.7000"/>
    <Corner X="560.3000" Y="179.7000"/>
    <Corner X="560.3000" Y="180.3000"/>
    <Corner X="559.7000" Y="180.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="559.7000" Y="199.7000"/>
    <Corner X="560.3000" Y="199.7000"/>
    <Corner X="560.3000" Y="200.3000"/>
    <Corner X="559.7000" Y="200.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="559.7000" Y="209.7000"/>
    <Corner X="560.3000" Y="209.7000"/>
    <Corner X="560.3000" Y="210.3000"/>
    <Corner X="559.7000" Y="210.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="559.7000" Y="229.7000"/>
    <Corner X="560.3000" Y="229.7000"/>
    <Corner X="560.3000" Y="230.3000"/>
    <Corner X="559.7000" Y="230.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="559.7000" Y="239.7000"/>
    <Corner X="560.3000" Y="239.7000"/>
    <Corner X="560.3000" Y="240.3000"/>
    <Corner X="559.7000" Y="240.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="559.7000" Y="259.7000"/>
    <Corner X="560.3000" Y="259.7000"/>
    <Corner X="560.3000" Y="260.3000"/>
    <Corner X="559.7000" Y="260.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="559.7000" Y="269.7000"/>
    <Corner X="560.3000" Y="269.7000"/>
    <Corner X="560.3000" Y="270.3000"/>
    <Corner X="559.7000" Y="270.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="559.7000" Y="289.7000"/>
    <Corner X="560.3000" Y="289.7000"/>
    <Corner X="560.3000" Y="290.3000"/>
    <Corner X="559.7000" Y="290.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="559.7000" Y="299.7000"/>
    <Corner X="560.3000" Y="299.7000"/>
    <Corner X="560.3000" Y="300.3000"/>
    <Corner X="559.7000" Y="300.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="559.7000" Y="319.7000"/>
    <Corner X="560.3000" Y="319.7000"/>
    <Corner X="560.3000" Y="320.3000"/>
    <Corner X="559.7000" Y="320.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="559.7000" Y="329.7000"/>
    <Corner X="560.3000" Y="329.7000"/>
    <Corner X="560.3000" Y="330.3000"/>
    <Corner X="559.7000" Y="330.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="559.7000" Y="349.7000"/>
    <Corner X="560.3000" Y="349.7000"/>
    <Corner X="560.3000" Y="350.3000"/>
    <Corner X="559.7000" Y="350.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="559.7000" Y="359.7000"/>
    <Corner X="560.3000" Y="359.7000"/>
    <Corner X="560.3000" Y="360.3000"/>
    <Corner X="559.7000" Y="360.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="559.7000" Y="379.7000"/>
    <Corner X="560.3000" Y="379.7000"/>
    <Corner X="560.3000" Y="380.3000"/>
    <Corner X="559.7000" Y="380.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="559.7000" Y="389.7000"/>
    <Corner X="560.3000" Y="389.7000"/>
    <Corner X="560.3000" Y="390.3000"/>
    <Corner X="559.7000" Y="390.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="559.7000" Y="409.7000"/>
    <Corner X="560.3000" Y="409.7000"/>
    <Corner X="560.3000" Y="410.3000"/>
    <Corner X="559.7000" Y="410.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="559.7000" Y="419.7000"/>
    <Corner X="560.3000" Y="419.7000"/>
    <Corner X="560.3000" Y="420.3000"/>
    <Corner X="559.7000" Y="420.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="559.7000" Y="439.7000"/>
    <Corner X="560.3000" Y="439.7000"/>
    <Corner X="560.3000" Y="440.3000"/>
    <Corner X="559.7000" Y="440.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="559.7000" Y="449.7000"/>
    <Corner X="560.3000" Y="449.7000"/>
    <Corner X="560.3000" Y="450.3000"/>
    <Corner X="559.7000" Y="450.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="559.7000" Y="469.7000"/>
    <Corner X="560.3000" Y="469.7000"/>
    <Corner X="560.3000" Y="470.3000"/>
    <Corner X="559.7000" Y="470.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="559.7000" Y="479.7000"/>
    <Corner X="560.3000" Y="479.7000"/>
    <Corner X="560.3000" Y="480.3000"/>
    <Corner X="559.7000" Y="480.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="559.7000" Y="499.7000"/>
    <Corner X="560.3000" Y="499.7000"/>
    <Corner X="560.3000" Y="500.3000"/>
    <Corner X="559.7000" Y="500.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="559.7000" Y="509.7000"/>
    <Corner X="560.3000" Y="509.7000"/>
    <Corner X="560.3000" Y="510.3000"/>
    <Corner X="559.7000" Y="510.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="559.7000" Y="529.7000"/>
    <Corner X="560.3000" Y="529.7000"/>
    <Corner X="560.3000" Y="530.3000"/>
    <Corner X="559.7000" Y="530.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="559.7000" Y="539.7000"/>
    <Corner X="560.3000" Y="539.7000"/>
    <Corner X="560.3000" Y="540.3000"/>
    <Corner X="559.7000" Y="540.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="559.7000" Y="559.7000"/>
    <Corner X="560.3000" Y="559.7000"/>
    <Corner X="560.3000" Y="560.3000"/>
    <Corner X="559.7000" Y="560.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="559.7000" Y="569.7000"/>
    <Corner X="560.3000" Y="569.7000"/>
    <Corner X="560.3000" Y="570.3000"/>
    <Corner X="559.7000" Y="570.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="559.7000" Y="589.7000"/>
    <Corner X="560.3000" Y="589.7000"/>
    <Corner X="560.3000" Y="590.3000"/>
    <Corner X="559.7000" Y="590.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="559.7000" Y="599.7000"/>
    <Corner X="560.3000" Y="599.7000"/>
    <Corner X="560.3000" Y="600.3000"/>
    <Corner X="559.7000" Y="600.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="559.7000" Y="619.7000"/>
    <Corner X="560.3000" Y="619.7000"/>
    <Corner X="560.3000" Y="620.3000"/>
    <Corner X="559.7000" Y="620.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="559.7000" Y="629.7000"/>
    <Corner X="560.3000" Y="629.7000"/>
    <Corner X="560.3000" Y="630.3000"/>
    <Corner X="559.7000" Y="630.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="569.7000" Y="9.7000"/>
    <Corner X="570.3000" Y="9.7000"/>
    <Corner X="570.3000" Y="10.3000"/>
    <Corner X="569.7000" Y="10.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="569.7000" Y="19.7000"/>
    <Corner X="570.3000" Y="19.7000"/>
    <Corner X="570.3000" Y="20.3000"/>
    <Corner X="569.7000" Y="20.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="569.7000" Y="39.7000"/>
    <Corner X="570.3000" Y="39.7000"/>
    <Corner X="570.3000" Y="40.3000"/>
    <Corner X="569.7000" Y="40.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="569.7000" Y="49.7000"/>
    <Corner X="570.3000" Y="49.7000"/>
    <Corner X="570.3000" Y="50.3000"/>
    <Corner X="569.7000" Y="50.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="569.7000" Y="69.7000"/>
    <Corner X="570.3000" Y="69.7000"/>
    <Corner X="570.3000" Y="70.3000"/>
    <Corner X="569.7000" Y="70.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="569.7000" Y="79.7000"/>
    <Corner X="570.3000" Y="79.7000"/>
    <Corner X="570.3000" Y="80.3000"/>
    <Corner X="569.7000" Y="80.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="569.7000" Y="99.7000"/>
    <Corner X="570.3000" Y="99.7000"/>
    <Corner X="570.3000" Y="100.3000"/>
    <Corner X="569.7000" Y="100.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="569.7000" Y="109.7000"/>
    <Corner X="570.3000" Y="109.7000"/>
    <Corner X="570.3000" Y="110.3000"/>
    <Corner X="569.7000" Y="110.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="569.7000" Y="129.7000"/>
    <Corner X="570.3000" Y="129.7000"/>
    <Corner X="570.3000" Y="130.3000"/>
    <Corner X="569.7000" Y="130.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="569.7000" Y="139.7000"/>
    <Corner X="570.3000" Y="139.7000"/>
    <Corner X="570.3000" Y="140.3000"/>
    <Corner X="569.7000" Y="140.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="569.7000" Y="159.7000"/>
    <Corner X="570.3000" Y="159.7000"/>
    <Corner X="570.3000" Y="160.3000"/>
    <Corner X="569.7000" Y="160.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="569.7000" Y="169.7000"/>
    <Corner X="570.3000" Y="169.7000"/>
    <Corner X="570.3000" Y="170.3000"/>
    <Corner X="569.7000" Y="170.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="569.7000" Y="189.7000"/>
    <Corner X="570.3000" Y="189.7000"/>
    <Corner X="570.3000" Y="190.3000"/>
    <Corner X="569.7000" Y="190.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="569.7000" Y="199.7000"/>
    <Corner X="570.3000" Y="199.7000"/>
    <Corner X="570.3000" Y="200.3000"/>
    <Corner X="569.7000" Y="200.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="569.7000" Y="219.7000"/>
    <Corner X="570.3000" Y="219.7000"/>
    <Corner X="570.3000" Y="220.3000"/>
    <Corner X="569.7000" Y="220.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="569.7000" Y="229.7000"/>
    <Corner X="570.3000" Y="229.7000"/>
    <Corner X="570.3000" Y="230.3000"/>
    <Corner X="569.7000" Y="230.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="569.7000" Y="249.7000"/>
    <Corner X="570.3000" Y="249.7000"/>
    <Corner X="570.3000" Y="250.3000"/>
    <Corner X="569.7000" Y="250.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="569.7000" Y="259.7000"/>
    <Corner X="570.3000" Y="259.7000"/>
    <Corner X="570.3000" Y="260.3000"/>
    <Corner X="569.7000" Y="260.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="569.7000" Y="279.7000"/>
    <Corner X="570.3000" Y="279.7000"/>
    <Corner X="570.3000" Y="280.3000"/>
    <Corner X="569.7000" Y="280.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="569.7000" Y="289.7000"/>
    <Corner X="570.3000" Y="289.7000"/>
    <Corner X="570.3000" Y="290.3000"/>
    <Corner X="569.7000" Y="290.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="569.7000" Y="309.7000"/>
    <Corner X="570.3000" Y="309.7000"/>
    <Corner X="570.3000" Y="310.3000"/>
    <Corner X="569.7000" Y="310.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="569.7000" Y="319.7000"/>
    <Corner X="570.3000" Y="319.7000"/>
    <Corner X="570.3000" Y="320.3000"/>
    <Corner X="569.7000" Y="320.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="569.7000" Y="339.7000"/>
    <Corner X="570.3000" Y="339.7000"/>
    <Corner X="570.3000" Y="340.3000"/>
    <Corner X="569.7000" Y="340.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="569.7000" Y="349.7000"/>
    <Corner X="570.3000" Y="349.7000"/>
    <Corner X="570.3000" Y="350.3000"/>
    <Corner X="569.7000" Y="350.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="569.7000" Y="369.7000"/>
    <Corner X="570.3000" Y="369.7000"/>
    <Corner X="570.3000" Y="370.3000"/>
    <Corner X="569.7000" Y="370.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="569.7000" Y="379.7000"/>
    <Corner X="570.3000" Y="379.7000"/>
    <Corner X="570.3000" Y="380.3000"/>
    <Corner X="569.7000" Y="380.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="569.7000" Y="399.7000"/>
    <Corner X="570.3000" Y="399.7000"/>
    <Corner X="570.3000" Y="400.3000"/>
    <Corner X="569.7000" Y="400.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="569.7000" Y="409.7000"/>
    <Corner X="570.3000" Y="409.7000"/>
    <Corner X="570.3000" Y="410.3000"/>
    <Corner X="569.7000" Y="410.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="569.7000" Y="429.7000"/>
    <Corner X="570.3000" Y="429.7000"/>
    <Corner X="570.3000" Y="430.3000"/>
    <Corner X="569.7000" Y="430.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="569.7000" Y="439.7000"/>
    <Corner X="570.3000" Y="439.7000"/>
    <Corner X="570.3000" Y="440.3000"/>
    <Corner X="569.7000" Y="440.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="569.7000" Y="459.7000"/>
    <Corner X="570.3000" Y="459.7000"/>
    <Corner X="570.3000" Y="460.3000"/>
    <Corner X="569.7000" Y="460.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="569.7000" Y="469.7000"/>
    <Corner X="570.3000" Y="469.7000"/>
    <Corner X="570.3000" Y="470.3000"/>
    <Corner X="569.7000" Y="470.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="569.7000" Y="489.7000"/>
    <Corner X="570.3000" Y="489.7000"/>
    <Corner X="570.3000" Y="490.3000"/>
    <Corner X="569.7000" Y="490.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="569.7000" Y="499.7000"/>
    <Corner X="570.3000" Y="499.7000"/>
    <Corner X="570.3000" Y="500.3000"/>
    <Corner X="569.7000" Y="500.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="569.7000" Y="519.7000"/>
    <Corner X="570.3000" Y="519.7000"/>
    <Corner X="570.3000" Y="520.3000"/>
    <Corner X="569.7000" Y="520.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="569.7000" Y="529.7000"/>
    <Corner X="570.3000" Y="529.7000"/>
    <Corner X="570.3000" Y="530.3000"/>
    <Corner X="569.7000" Y="530.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="569.7000" Y="549.7000"/>
    <Corner X="570.3000" Y="549.7000"/>
    <Corner X="570.3000" Y="550.3000"/>
    <Corner X="569.7000" Y="550.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="569.7000" Y="559.7000"/>
    <Corner X="570.3000" Y="559.7000"/>
    <Corner X="570.3000" Y="560.3000"/>
    <Corner X="569.7000" Y="560.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="569.7000" Y="579.7000"/>
    <Corner X="570.3000" Y="579.7000"/>
    <Corner X="570.3000" Y="580.3000"/>
    <Corner X="569.7000" Y="580.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="569.7000" Y="589.7000"/>
    <Corner X="570.3000" Y="589.7000"/>
    <Corner X="570.3000" Y="590.3000"/>
    <Corner X="569.7000" Y="590.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="569.7000" Y="609.7000"/>
    <Corner X="570.3000" Y="609.7000"/>
    <Corner X="570.3000" Y="610.3000"/>
    <Corner X="569.7000" Y="610.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="569.7000" Y="619.7000"/>
    <Corner X="570.3000" Y="619.7000"/>
    <Corner X="570.3000" Y="620.3000"/>
    <Corner X="569.7000" Y="620.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="579.7000" Y="9.7000"/>
    <Corner X="580.3000" Y="9.7000"/>
    <Corner X="580.3000" Y="10.3000"/>
    <Corner X="579.7000" Y="10.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="579.7000" Y="29.7000"/>
    <Corner X="580.3000" Y="29.7000"/>
    <Corner X="580.3000" Y="30.3000"/>
    <Corner X="579.7000" Y="30.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="579.7000" Y="39.7000"/>
    <Corner X="580.3000" Y="39.7000"/>
    <Corner X="580.3000" Y="40.3000"/>
    <Corner X="579.7000" Y="40.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="579.7000" Y="59.7000"/>
    <Corner X="580.3000" Y="59.7000"/>
    <Corner X="580.3000" Y="60.3000"/>
    <Corner X="579.7000" Y="60.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="579.7000" Y="69.7000"/>
    <Corner X="580.3000" Y="69.7000"/>
    <Corner X="580.3000" Y="70.3000"/>
    <Corner X="579.7000" Y="70.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="579.7000" Y="89.7000"/>
    <Corner X="580.3000" Y="89.7000"/>
    <Corner X="580.3000" Y="90.3000"/>
    <Corner X="579.7000" Y="90.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="579.7000" Y="99.7000"/>
    <Corner X="580.3000" Y="99.7000"/>
    <Corner X="580.3000" Y="100.3000"/>
    <Corner X="579.7000" Y="100.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="579.7000" Y="119.7000"/>
    <Corner X="580.3000" Y="119.7000"/>
    <Corner X="580.3000" Y="120.3000"/>
    <Corner X="579.7000" Y="120.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="579.7000" Y="129.7000"/>
    <Corner X="580.3000" Y="129.7000"/>
    <Corner X="580.3000" Y="130.3000"/>
    <Corner X="579.7000" Y="130.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="579.7000" Y="149.7000"/>
    <Corner X="580.3000" Y="149.7000"/>
    <Corner X="580.3000" Y="150.3000"/>
    <Corner X="579.7000" Y="150.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="579.7000" Y="159.7000"/>
    <Corner X="580.3000" Y="159.7000"/>
    <Corner X="580.3000" Y="160.3000"/>
    <Corner X="579.7000" Y="160.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="579.7000" Y="179.7000"/>
    <Corner X="580.3000" Y="179.7000"/>
    <Corner X="580.3000" Y="180.3000"/>
    <Corner X="579.7000" Y="180.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="579.7000" Y="189.7000"/>
    <Corner X="580.3000" Y="189.7000"/>
    <Corner X="580.3000" Y="190.3000"/>
    <Corner X="579.7000" Y="190.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="579.7000" Y="209.7000"/>
    <Corner X="580.3000" Y="209.7000"/>
    <Corner X="580.3000" Y="210.3000"/>
    <Corner X="579.7000" Y="210.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="579.7000" Y="219.7000"/>
    <Corner X="580.3000" Y="219.7000"/>
    <Corner X="580.3000" Y="220.3000"/>
    <Corner X="579.7000" Y="220.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="579.7000" Y="239.7000"/>
    <Corner X="580.3000" Y="239.7000"/>
    <Corner X="580.3000" Y="240.3000"/>
    <Corner X="579.7000" Y="240.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="579.7000" Y="249.7000"/>
    <Corner X="580.3000" Y="249.7000"/>
    <Corner X="580.3000" Y="250.3000"/>
    <Corner X="579.7000" Y="250.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="579.7000" Y="269.7000"/>
    <Corner X="580.3000" Y="269.7000"/>
    <Corner X="580.3000" Y="270.3000"/>
    <Corner X="579.7000" Y="270.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="579.7000" Y="279.7000"/>
    <Corner X="580.3000" Y="279.7000"/>
    <Corner X="580.3000" Y="280.3000"/>
    <Corner X="579.7000" Y="280.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="579.7000" Y="299.7000"/>
    <Corner X="580.3000" Y="299.7000"/>
    <Corner X="580.3000" Y="300.3000"/>
    <Corner X="579.7000" Y="300.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="579.7000" Y="309.7000"/>
    <Corner X="580.3000" Y="309.7000"/>
    <Corner X="580.3000" Y="310.3000"/>
    <Corner X="579.7000" Y="310.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="579.7000" Y="329.7000"/>
    <Corner X="580.3000" Y="329.7000"/>
    <Corner X="580.3000" Y="330.3000"/>
    <Corner X="579.7000" Y="330.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="579.7000" Y="339.7000"/>
    <Corner X="580.3000" Y="339.7000"/>
    <Corner X="580.3000" Y="340.3000"/>
    <Corner X="579.7000" Y="340.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="579.7000" Y="359.7000"/>
    <Corner X="580.3000" Y="359.7000"/>
    <Corner X="580.3000" Y="360.3000"/>
    <Corner X="579.7000" Y="360.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="579.7000" Y="369.7000"/>
    <Corner X="580.3000" Y="369.7000"/>
    <Corner X="580.3000" Y="370.3000"/>
    <Corner X="579.7000" Y="370.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="579.7000" Y="389.7000"/>
    <Corner X="580.3000" Y="389.7000"/>
    <Corner X="580.3000" Y="390.3000"/>
    <Corner X="579.7000" Y="390.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="579.7000" Y="399.7000"/>
    <Corner X="580.3000" Y="399.7000"/>
    <Corner X="580.3000" Y="400.3000"/>
    <Corner X="579.7000" Y="400.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="579.7000" Y="419.7000"/>
    <Corner X="580.3000" Y="419.7000"/>
    <Corner X="580.3000" Y="420.3000"/>
    <Corner X="579.7000" Y="420.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="579.7000" Y="429.7000"/>
    <Corner X="580.3000" Y="429.7000"/>
    <Corner X="580.3000" Y="430.3000"/>
    <Corner X="579.7000" Y="430.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="579.7000" Y="449.7000"/>
    <Corner X="580.3000" Y="449.7000"/>
    <Corner X="580.3000" Y="450.3000"/>
    <Corner X="579.7000" Y="450.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="579.7000" Y="459.7000"/>
    <Corner X="580.3000" Y="459.7000"/>
    <Corner X="580.3000" Y="460.3000"/>
    <Corner X="579.7000" Y="460.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="579.7000" Y="479.7000"/>
    <Corner X="580.3000" Y="479.7000"/>
    <Corner X="580.3000" Y="480.3000"/>
    <Corner X="579.7000" Y="480.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="579.7000" Y="489.7000"/>
    <Corner X="580.3000" Y="489.7000"/>
    <Corner X="580.3000" Y="490.3000"/>
    <Corner X="579.7000" Y="490.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="579.7000" Y="509.7000"/>
    <Corner X="580.3000" Y="509.7000"/>
    <Corner X="580.3000" Y="510.3000"/>
    <Corner X="579.7000" Y="510.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="579.7000" Y="519.7000"/>
    <Corner X="580.3000" Y="519.7000"/>
    <Corner X="580.3000" Y="520.3000"/>
    <Corner X="579.7000" Y="520.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="579.7000" Y="539.7000"/>
    <Corner X="580.3000" Y="539.7000"/>
    <Corner X="580.3000" Y="540.3000"/>
    <Corner X="579.7000" Y="540.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="579.7000" Y="549.7000"/>
    <Corner X="580.3000" Y="549.7000"/>
    <Corner X="580.3000" Y="550.3000"/>
    <Corner X="579.7000" Y="550.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="579.7000" Y="569.7000"/>
    <Corner X="580.3000" Y="569.7000"/>
    <Corner X="580.3000" Y="570.3000"/>
    <Corner X="579.7000" Y="570.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="579.7000" Y="579.7000"/>
    <Corner X="580.3000" Y="579.7000"/>
    <Corner X="580.3000" Y="580.3000"/>
    <Corner X="579.7000" Y="580.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="579.7000" Y="599.7000"/>
    <Corner X="580.3000" Y="599.7000"/>
    <Corner X="580.3000" Y="600.3000"/>
    <Corner X="579.7000" Y="600.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="579.7000" Y="609.7000"/>
    <Corner X="580.3000" Y="609.7000"/>
    <Corner X="580.3000" Y="610.3000"/>
    <Corner X="579.7000" Y="610.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="579.7000" Y="629.7000"/>
    <Corner X="580.3000" Y="629.7000"/>
    <Corner X="580.3000" Y="630.3000"/>
    <Corner X="579.7000" Y="630.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="589.7000" Y="19.7000"/>
    <Corner X="590.3000" Y="19.7000"/>
    <Corner X="590.3000" Y="20.3000"/>
    <Corner X="589.7000" Y="20.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="589.7000" Y="29.7000"/>
    <Corner X="590.3000" Y="29.7000"/>
    <Corner X="590.3000" Y="30.3000"/>
    <Corner X="589.7000" Y="30.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="589.7000" Y="49.7000"/>
    <Corner X="590.3000" Y="49.7000"/>
    <Corner X="590.3000" Y="50.3000"/>
    <Corner X="589.7000" Y="50.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="589.7000" Y="59.7000"/>
    <Corner X="590.3000" Y="59.7000"/>
    <Corner X="590.3000" Y="60.3000"/>
    <Corner X="589.7000" Y="60.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="589.7000" Y="79.7000"/>
    <Corner X="590.3000" Y="79.7000"/>
    <Corner X="590.3000" Y="80.3000"/>
    <Corner X="589.7000" Y="80.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="589.7000" Y="89.7000"/>
    <Corner X="590.3000" Y="89.7000"/>
    <Corner X="590.3000" Y="90.3000"/>
    <Corner X="589.7000" Y="90.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="589.7000" Y="109.7000"/>
    <Corner X="590.3000" Y="109.7000"/>
    <Corner X="590.3000" Y="110.3000"/>
    <Corner X="589.7000" Y="110.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="589.7000" Y="119.7000"/>
    <Corner X="590.3000" Y="119.7000"/>
    <Corner X="590.3000" Y="120.3000"/>
    <Corner X="589.7000" Y="120.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="589.7000" Y="139.7000"/>
    <Corner X="590.3000" Y="139.7000"/>
    <Corner X="590.3000" Y="140.3000"/>
    <Corner X="589.7000" Y="140.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="589.7000" Y="149.7000"/>
    <Corner X="590.3000" Y="149.7000"/>
    <Corner X="590.3000" Y="150.3000"/>
    <Corner X="589.7000" Y="150.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="589.7000" Y="169.7000"/>
    <Corner X="590.3000" Y="169.7000"/>
    <Corner X="590.3000" Y="170.3000"/>
    <Corner X="589.7000" Y="170.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="589.7000" Y="179.7000"/>
    <Corner X="590.3000" Y="179.7000"/>
    <Corner X="590.3000" Y="180.3000"/>
    <Corner X="589.7000" Y="180.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="589.7000" Y="199.7000"/>
    <Corner X="590.3000" Y="199.7000"/>
    <Corner X="590.3000" Y="200.3000"/>
    <Corner X="589.7000" Y="200.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="589.7000" Y="209.7000"/>
    <Corner X="590.3000" Y="209.7000"/>
    <Corner X="590.3000" Y="210.3000"/>
    <Corner X="589.7000" Y="210.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="589.7000" Y="229.7000"/>
    <Corner X="590.3000" Y="229.7000"/>
    <Corner X="590.3000" Y="230.3000"/>
    <Corner X="589.7000" Y="230.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="589.7000" Y="239.7000"/>
    <Corner X="590.3000" Y="239.7000"/>
    <Corner X="590.3000" Y="240.3000"/>
    <Corner X="589.7000" Y="240.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="589.7000" Y="259.7000"/>
    <Corner X="590.3000" Y="259.7000"/>
    <Corner X="590.3000" Y="260.3000"/>
    <Corner X="589.7000" Y="260.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="589.7000" Y="269.7000"/>
    <Corner X="590.3000" Y="269.7000"/>
    <Corner X="590.3000" Y="270.3000"/>
    <Corner X="589.7000" Y="270.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="589.7000" Y="289.7000"/>
    <Corner X="590.3000" Y="289.7000"/>
    <Corner X="590.3000" Y="290.3000"/>
    <Corner X="589.7000" Y="290.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="589.7000" Y="299.7000"/>
    <Corner X="590.3000" Y="299.7000"/>
    <Corner X="590.3000" Y="300.3000"/>
    <Corner X="589.7000" Y="300.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="589.7000" Y="319.7000"/>
    <Corner X="590.3000" Y="319.7000"/>
    <Corner X="590.3000" Y="320.3000"/>
    <Corner X="589.7000" Y="320.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="589.7000" Y="329.7000"/>
    <Corner X="590.3000" Y="329.7000"/>
    <Corner X="590.3000" Y="330.3000"/>
    <Corner X="589.7000" Y="330.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="589.7000" Y="349.7000"/>
    <Corner X="590.3000" Y="349.7000"/>
    <Corner X="590.3000" Y="350.3000"/>
    <Corner X="589.7000" Y="350.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="589.7000" Y="359.7000"/>
    <Corner X="590.3000" Y="359.7000"/>
    <Corner X="590.3000" Y="360.3000"/>
    <Corner X="589.7000" Y="360.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="589.7000" Y="379.7000"/>
    <Corner X="590.3000" Y="379.7000"/>
    <Corner X="590.3000" Y="380.3000"/>
    <Corner X="589.7000" Y="380.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="589.7000" Y="389.7000"/>
    <Corner X="590.3000" Y="389.7000"/>
    <Corner X="590.3000" Y="390.3000"/>
    <Corner X="589.7000" Y="390.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="589.7000" Y="409.7000"/>
    <Corner X="590.3000" Y="409.7000"/>
    <Corner X="590.3000" Y="410.3000"/>
    <Corner X="589.7000" Y="410.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="589.7000" Y="419.7000"/>
    <Corner X="590.3000" Y="419.7000"/>
    <Corner X="590.3000" Y="420.3000"/>
    <Corner X="589.7000" Y="420.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="589.7000" Y="439.7000"/>
    <Corner X="590.3000" Y="439.7000"/>
    <Corner X="590.3000" Y="440.3000"/>
    <Corner X="589.7000" Y="440.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="589.7000" Y="449.7000"/>
    <Corner X="590.3000" Y="449.7000"/>
    <Corner X="590.3000" Y="450.3000"/>
    <Corner X="589.7000" Y="450.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="589.7000" Y="469.7000"/>
    <Corner X="590.3000" Y="469.7000"/>
    <Corner X="590.3000" Y="470.3000"/>
    <Corner X="589.7000" Y="470.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="589.7000" Y="479.7000"/>
    <Corner X="590.3000" Y="479.7000"/>
    <Corner X="590.3000" Y="480.3000"/>
    <Corner X="589.7000" Y="480.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="589.7000" Y="499.7000"/>
    <Corner X="590.3000" Y="499.7000"/>
    <Corner X="590.3000" Y="500.3000"/>
    <Corner X="589.7000" Y="500.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="589.7000" Y="509.7000"/>
    <Corner X="590.3000" Y="509.7000"/>
    <Corner X="590.3000" Y="510.3000"/>
    <Corner X="589.7000" Y="510.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="589.7000" Y="529.7000"/>
    <Corner X="590.3000" Y="529.7000"/>
    <Corner X="590.3000" Y="530.3000"/>
    <Corner X="589.7000" Y="530.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="589.7000" Y="539.7000"/>
    <Corner X="590.3000" Y="539.7000"/>
    <Corner X="590.3000" Y="540.3000"/>
    <Corner X="589.7000" Y="540.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="589.7000" Y="559.7000"/>
    <Corner X="590.3000" Y="559.7000"/>
    <Corner X="590.3000" Y="560.3000"/>
    <Corner X="589.7000" Y="560.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="589.7000" Y="569.7000"/>
    <Corner X="590.3000" Y="569.7000"/>
    <Corner X="590.3000" Y="570.3000"/>
    <Corner X="589.7000" Y="570.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="589.7000" Y="589.7000"/>
    <Corner X="590.3000" Y="589.7000"/>
    <Corner X="590.3000" Y="590.3000"/>
    <Corner X="589.7000" Y="590.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="589.7000" Y="599.7000"/>
    <Corner X="590.3000" Y="599.7000"/>
    <Corner X="590.3000" Y="600.3000"/>
    <Corner X="589.7000" Y="600.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="589.7000" Y="619.7000"/>
    <Corner X="590.3000" Y="619.7000"/>
    <Corner X="590.3000" Y="620.3000"/>
    <Corner X="589.7000" Y="620.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="589.7000" Y="629.7000"/>
    <Corner X="590.3000" Y="629.7000"/>
    <Corner X="590.3000" Y="630.3000"/>
    <Corner X="589.7000" Y="630.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="599.7000" Y="9.7000"/>
    <Corner X="600.3000" Y="9.7000"/>
    <Corner X="600.3000" Y="10.3000"/>
    <Corner X="599.7000" Y="10.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="599.7000" Y="19.7000"/>
    <Corner X="600.3000" Y="19.7000"/>
    <Corner X="600.3000" Y="20.3000"/>
    <Corner X="599.7000" Y="20.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="599.7000" Y="39.7000"/>
    <Corner X="600.3000" Y="39.7000"/>
    <Corner X="600.3000" Y="40.3000"/>
    <Corner X="599.7000" Y="40.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="599.7000" Y="49.7000"/>
    <Corner X="600.3000" Y="49.7000"/>
    <Corner X="600.3000" Y="50.3000"/>
    <Corner X="599.7000" Y="50.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="599.7000" Y="69.7000"/>
    <Corner X="600.3000" Y="69.7000"/>
    <Corner X="600.3000" Y="70.3000"/>
    <Corner X="599.7000" Y="70.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="599.7000" Y="79.7000"/>
    <Corner X="600.3000" Y="79.7000"/>
    <Corner X="600.3000" Y="80.3000"/>
    <Corner X="599.7000" Y="80.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="599.7000" Y="99.7000"/>
    <Corner X="600.3000" Y="99.7000"/>
    <Corner X="600.3000" Y="100.3000"/>
    <Corner X="599.7000" Y="100.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="599.7000" Y="109.7000"/>
    <Corner X="600.3000" Y="109.7000"/>
    <Corner X="600.3000" Y="110.3000"/>
    <Corner X="599.7000" Y="110.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="599.7000" Y="129.7000"/>
    <Corner X="600.3000" Y="129.7000"/>
    <Corner X="600.3000" Y="130.3000"/>
    <Corner X="599.7000" Y="130.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="599.7000" Y="139.7000"/>
    <Corner X="600.3000" Y="139.7000"/>
    <Corner X="600.3000" Y="140.3000"/>
    <Corner X="599.7000" Y="140.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="599.7000" Y="159.7000"/>
    <Corner X="600.3000" Y="159.7000"/>
    <Corner X="600.3000" Y="160.3000"/>
    <Corner X="599.7000" Y="160.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="599.7000" Y="169.7000"/>
    <Corner X="600.3000" Y="169.7000"/>
    <Corner X="600.3000" Y="170.3000"/>
    <Corner X="599.7000" Y="170.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="599.7000" Y="189.7000"/>
    <Corner X="600.3000" Y="189.7000"/>
    <Corner X="600.3000" Y="190.3000"/>
    <Corner X="599.7000" Y="190.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="599.7000" Y="199.7000"/>
    <Corner X="600.3000" Y="199.7000"/>
    <Corner X="600.3000" Y="200.3000"/>
    <Corner X="599.7000" Y="200.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="599.7000" Y="219.7000"/>
    <Corner X="600.3000" Y="219.7000"/>
    <Corner X="600.3000" Y="220.3000"/>
    <Corner X="599.7000" Y="220.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="599.7000" Y="229.7000"/>
    <Corner X="600.3000" Y="229.7000"/>
    <Corner X="600.3000" Y="230.3000"/>
    <Corner X="599.7000" Y="230.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="599.7000" Y="249.7000"/>
    <Corner X="600.3000" Y="249.7000"/>
    <Corner X="600.3000" Y="250.3000"/>
    <Corner X="599.7000" Y="250.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="599.7000" Y="259.7000"/>
    <Corner X="600.3000" Y="259.7000"/>
    <Corner X="600.3000" Y="260.3000"/>
    <Corner X="599.7000" Y="260.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="599.7000" Y="279.7000"/>
    <Corner X="600.3000" Y="279.7000"/>
    <Corner X="600.3000" Y="280.3000"/>
    <Corner X="599.7000" Y="280.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="599.7000" Y="289.7000"/>
    <Corner X="600.3000" Y="289.7000"/>
    <Corner X="600.3000" Y="290.3000"/>
    <Corner X="599.7000" Y="290.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="599.7000" Y="309.7000"/>
    <Corner X="600.3000" Y="309.7000"/>
    <Corner X="600.3000" Y="310.3000"/>
    <Corner X="599.7000" Y="310.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="599.7000" Y="319.7000"/>
    <Corner X="600.3000" Y="319.7000"/>
    <Corner X="600.3000" Y="320.3000"/>
    <Corner X="599.7000" Y="320.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="599.7000" Y="339.7000"/>
    <Corner X="600.3000" Y="339.7000"/>
    <Corner X="600.3000" Y="340.3000"/>
    <Corner X="599.7000" Y="340.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="599.7000" Y="349.7000"/>
    <Corner X="600.3000" Y="349.7000"/>
    <Corner X="600.3000" Y="350.3000"/>
    <Corner X="599.7000" Y="350.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="599.7000" Y="369.7000"/>
    <Corner X="600.3000" Y="369.7000"/>
    <Corner X="600.3000" Y="370.3000"/>
    <Corner X="599.7000" Y="370.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="599.7000" Y="379.7000"/>
    <Corner X="600.3000" Y="379.7000"/>
    <Corner X="600.3000" Y="380.3000"/>
    <Corner X="599.7000" Y="380.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="599.7000" Y="399.7000"/>
    <Corner X="600.3000" Y="399.7000"/>
    <Corner X="600.3000" Y="400.3000"/>
    <Corner X="599.7000" Y="400.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="599.7000" Y="409.7000"/>
    <Corner X="600.3000" Y="409.7000"/>
    <Corner X="600.3000" Y="410.3000"/>
    <Corner X="599.7000" Y="410.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="599.7000" Y="429.7000"/>
    <Corner X="600.3000" Y="429.7000"/>
    <Corner X="600.3000" Y="430.3000"/>
    <Corner X="599.7000" Y="430.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="599.7000" Y="439.7000"/>
    <Corner X="600.3000" Y="439.7000"/>
    <Corner X="600.3000" Y="440.3000"/>
    <Corner X="599.7000" Y="440.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="599.7000" Y="459.7000"/>
    <Corner X="600.3000" Y="459.7000"/>
    <Corner X="600.3000" Y="460.3000"/>
    <Corner X="599.7000" Y="460.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="599.7000" Y="469.7000"/>
    <Corner X="600.3000" Y="469.7000"/>
    <Corner X="600.3000" Y="470.3000"/>
    <Corner X="599.7000" Y="470.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="599.7000" Y="489.7000"/>
    <Corner X="600.3000" Y="489.7000"/>
    <Corner X="600.3000" Y="490.3000"/>
    <Corner X="599.7000" Y="490.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="599.7000" Y="499.7000"/>
    <Corner X="600.3000" Y="499.7000"/>
    <Corner X="600.3000" Y="500.3000"/>
    <Corner X="599.7000" Y="500.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="599.7000" Y="519.7000"/>
    <Corner X="600.3000" Y="519.7000"/>
    <Corner X="600.3000" Y="520.3000"/>
    <Corner X="599.7000" Y="520.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="599.7000" Y="529.7000"/>
    <Corner X="600.3000" Y="529.7000"/>
    <Corner X="600.3000" Y="530.3000"/>
    <Corner X="599.7000" Y="530.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="599.7000" Y="549.7000"/>
    <Corner X="600.3000" Y="549.7000"/>
    <Corner X="600.3000" Y="550.3000"/>
    <Corner X="599.7000" Y="550.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="599.7000" Y="559.7000"/>
    <Corner X="600.3000" Y="559.7000"/>
    <Corner X="600.3000" Y="560.3000"/>
    <Corner X="599.7000" Y="560.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="599.7000" Y="579.7000"/>
    <Corner X="600.3000" Y="579.7000"/>
    <Corner X="600.3000" Y="580.3000"/>
    <Corner X="599.7000" Y="580.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="599.7000" Y="589.7000"/>
    <Corner X="600.3000" Y="589.7000"/>
    <Corner X="600.3000" Y="590.3000"/>
    <Corner X="599.7000" Y="590.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="599.7000" Y="609.7000"/>
    <Corner X="600.3000" Y="609.7000"/>
    <Corner X="600.3000" Y="610.3000"/>
    <Corner X="599.7000" Y="610.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="599.7000" Y="619.7000"/>
    <Corner X="600.3000" Y="619.7000"/>
    <Corner X="600.3000" Y="620.3000"/>
    <Corner X="599.7000" Y="620.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="609.7000" Y="9.7000"/>
    <Corner X="610.3000" Y="9.7000"/>
    <Corner X="610.3000" Y="10.3000"/>
    <Corner X="609.7000" Y="10.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="609.7000" Y="29.7000"/>
    <Corner X="610.3000" Y="29.7000"/>
    <Corner X="610.3000" Y="30.3000"/>
    <Corner X="609.7000" Y="30.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="609.7000" Y="39.7000"/>
    <Corner X="610.3000" Y="39.7000"/>
    <Corner X="610.3000" Y="40.3000"/>
    <Corner X="609.7000" Y="40.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="609.7000" Y="59.7000"/>
    <Corner X="610.3000" Y="59.7000"/>
    <Corner X="610.3000" Y="60.3000"/>
    <Corner X="609.7000" Y="60.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="609.7000" Y="69.7000"/>
    <Corner X="610.3000" Y="69.7000"/>
    <Corner X="610.3000" Y="70.3000"/>
    <Corner X="609.7000" Y="70.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="609.7000" Y="89.7000"/>
    <Corner X="610.3000" Y="89.7000"/>
    <Corner X="610.3000" Y="90.3000"/>
    <Corner X="609.7000" Y="90.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="609.7000" Y="99.7000"/>
    <Corner X="610.3000" Y="99.7000"/>
    <Corner X="610.3000" Y="100.3000"/>
    <Corner X="609.7000" Y="100.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="609.7000" Y="119.7000"/>
    <Corner X="610.3000" Y="119.7000"/>
    <Corner X="610.3000" Y="120.3000"/>
    <Corner X="609.7000" Y="120.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="609.7000" Y="129.7000"/>
    <Corner X="610.3000" Y="129.7000"/>
    <Corner X="610.3000" Y="130.3000"/>
    <Corner X="609.7000" Y="130.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="609.7000" Y="149.7000"/>
    <Corner X="610.3000" Y="149.7000"/>
    <Corner X="610.3000" Y="150.3000"/>
    <Corner X="609.7000" Y="150.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="609.7000" Y="159.7000"/>
    <Corner X="610.3000" Y="159.7000"/>
    <Corner X="610.3000" Y="160.3000"/>
    <Corner X="609.7000" Y="160.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="609.7000" Y="179.7000"/>
    <Corner X="610.3000" Y="179.7000"/>
    <Corner X="610.3000" Y="180.3000"/>
    <Corner X="609.7000" Y="180.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="609.7000" Y="189.7000"/>
    <Corner X="610.3000" Y="189.7000"/>
    <Corner X="610.3000" Y="190.3000"/>
    <Corner X="609.7000" Y="190.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="609.7000" Y="209.7000"/>
    <Corner X="610.3000" Y="209.7000"/>
    <Corner X="610.3000" Y="210.3000"/>
    <Corner X="609.7000" Y="210.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="609.7000" Y="219.7000"/>
    <Corner X="610.3000" Y="219.7000"/>
    <Corner X="610.3000" Y="220.3000"/>
    <Corner X="609.7000" Y="220.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="609.7000" Y="239.7000"/>
    <Corner X="610.3000" Y="239.7000"/>
    <Corner X="610.3000" Y="240.3000"/>
    <Corner X="609.7000" Y="240.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="609.7000" Y="249.7000"/>
    <Corner X="610.3000" Y="249.7000"/>
    <Corner X="610.3000" Y="250.3000"/>
    <Corner X="609.7000" Y="250.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="609.7000" Y="269.7000"/>
    <Corner X="610.3000" Y="269.7000"/>
    <Corner X="610.3000" Y="270.3000"/>
    <Corner X="609.7000" Y="270.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="609.7000" Y="279.7000"/>
    <Corner X="610.3000" Y="279.7000"/>
    <Corner X="610.3000" Y="280.3000"/>
    <Corner X="609.7000" Y="280.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="609.7000" Y="299.7000"/>
    <Corner X="610.3000" Y="299.7000"/>
    <Corner X="610.3000" Y="300.3000"/>
    <Corner X="609.7000" Y="300.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="609.7000" Y="309.7000"/>
    <Corner X="610.3000" Y="309.7000"/>
    <Corner X="610.3000" Y="310.3000"/>
    <Corner X="609.7000" Y="310.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="609.7000" Y="329.7000"/>
    <Corner X="610.3000" Y="329.7000"/>
    <Corner X="610.3000" Y="330.3000"/>
    <Corner X="609.7000" Y="330.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="609.7000" Y="339.7000"/>
    <Corner X="610.3000" Y="339.7000"/>
    <Corner X="610.3000" Y="340.3000"/>
    <Corner X="609.7000" Y="340.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="609.7000" Y="359.7000"/>
    <Corner X="610.3000" Y="359.7000"/>
    <Corner X="610.3000" Y="360.3000"/>
    <Corner X="609.7000" Y="360.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="609.7000" Y="369.7000"/>
    <Corner X="610.3000" Y="369.7000"/>
    <Corner X="610.3000" Y="370.3000"/>
    <Corner X="609.7000" Y="370.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="609.7000" Y="389.7000"/>
    <Corner X="610.3000" Y="389.7000"/>
    <Corner X="610.3000" Y="390.3000"/>
    <Corner X="609.7000" Y="390.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="609.7000" Y="399.7000"/>
    <Corner X="610.3000" Y="399.7000"/>
    <Corner X="610.3000" Y="400.3000"/>
    <Corner X="609.7000" Y="400.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="609.7000" Y="419.7000"/>
    <Corner X="610.3000" Y="419.7000"/>
    <Corner X="610.3000" Y="420.3000"/>
    <Corner X="609.7000" Y="420.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="609.7000" Y="429.7000"/>
    <Corner X="610.3000" Y="429.7000"/>
    <Corner X="610.3000" Y="430.3000"/>
    <Corner X="609.7000" Y="430.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="609.7000" Y="449.7000"/>
    <Corner X="610.3000" Y="449.7000"/>
    <Corner X="610.3000" Y="450.3000"/>
    <Corner X="609.7000" Y="450.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="609.7000" Y="459.7000"/>
    <Corner X="610.3000" Y="459.7000"/>
    <Corner X="610.3000" Y="460.3000"/>
    <Corner X="609.7000" Y="460.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="609.7000" Y="479.7000"/>
    <Corner X="610.3000" Y="479.7000"/>
    <Corner X="610.3000" Y="480.3000"/>
    <Corner X="609.7000" Y="480.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="609.7000" Y="489.7000"/>
    <Corner X="610.3000" Y="489.7000"/>
    <Corner X="610.3000" Y="490.3000"/>
    <Corner X="609.7000" Y="490.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="609.7000" Y="509.7000"/>
    <Corner X="610.3000" Y="509.7000"/>
    <Corner X="610.3000" Y="510.3000"/>
    <Corner X="609.7000" Y="510.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="609.7000" Y="519.7000"/>
    <Corner X="610.3000" Y="519.7000"/>
    <Corner X="610.3000" Y="520.3000"/>
    <Corner X="609.7000" Y="520.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="609.7000" Y="539.7000"/>
    <Corner X="610.3000" Y="539.7000"/>
    <Corner X="610.3000" Y="540.3000"/>
    <Corner X="609.7000" Y="540.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="609.7000" Y="549.7000"/>
    <Corner X="610.3000" Y="549.7000"/>
    <Corner X="610.3000" Y="550.3000"/>
    <Corner X="609.7000" Y="550.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="609.7000" Y="569.7000"/>
    <Corner X="610.3000" Y="569.7000"/>
    <Corner X="610.3000" Y="570.3000"/>
    <Corner X="609.7000" Y="570.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="609.7000" Y="579.7000"/>
    <Corner X="610.3000" Y="579.7000"/>
    <Corner X="610.3000" Y="580.3000"/>
    <Corner X="609.7000" Y="580.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="609.7000" Y="599.7000"/>
    <Corner X="610.3000" Y="599.7000"/>
    <Corner X="610.3000" Y="600.3000"/>
    <Corner X="609.7000" Y="600.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="609.7000" Y="609.7000"/>
    <Corner X="610.3000" Y="609.7000"/>
    <Corner X="610.3000" Y="610.3000"/>
    <Corner X="609.7000" Y="610.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="609.7000" Y="629.7000"/>
    <Corner X="610.3000" Y="629.7000"/>
    <Corner X="610.3000" Y="630.3000"/>
    <Corner X="609.7000" Y="630.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="619.7000" Y="19.7000"/>
    <Corner X="620.3000" Y="19.7000"/>
    <Corner X="620.3000" Y="20.3000"/>
    <Corner X="619.7000" Y="20.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="619.7000" Y="29.7000"/>
    <Corner X="620.3000" Y="29.7000"/>
    <Corner X="620.3000" Y="30.3000"/>
    <Corner X="619.7000" Y="30.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="619.7000" Y="49.7000"/>
    <Corner X="620.3000" Y="49.7000"/>
    <Corner X="620.3000" Y="50.3000"/>
    <Corner X="619.7000" Y="50.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="619.7000" Y="59.7000"/>
    <Corner X="620.3000" Y="59.7000"/>
    <Corner X="620.3000" Y="60.3000"/>
    <Corner X="619.7000" Y="60.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="619.7000" Y="79.7000"/>
    <Corner X="620.3000" Y="79.7000"/>
    <Corner X="620.3000" Y="80.3000"/>
    <Corner X="619.7000" Y="80.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="619.7000" Y="89.7000"/>
    <Corner X="620.3000" Y="89.7000"/>
    <Corner X="620.3000" Y="90.3000"/>
    <Corner X="619.7000" Y="90.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="619.7000" Y="109.7000"/>
    <Corner X="620.3000" Y="109.7000"/>
    <Corner X="620.3000" Y="110.3000"/>
    <Corner X="619.7000" Y="110.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="619.7000" Y="119.7000"/>
    <Corner X="620.3000" Y="119.7000"/>
    <Corner X="620.3000" Y="120.3000"/>
    <Corner X="619.7000" Y="120.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="619.7000" Y="139.7000"/>
    <Corner X="620.3000" Y="139.7000"/>
    <Corner X="620.3000" Y="140.3000"/>
    <Corner X="619.7000" Y="140.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="619.7000" Y="149.7000"/>
    <Corner X="620.3000" Y="149.7000"/>
    <Corner X="620.3000" Y="150.3000"/>
    <Corner X="619.7000" Y="150.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="619.7000" Y="169.7000"/>
    <Corner X="620.3000" Y="169.7000"/>
    <Corner X="620.3000" Y="170.3000"/>
    <Corner X="619.7000" Y="170.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="619.7000" Y="179.7000"/>
    <Corner X="620.3000" Y="179.7000"/>
    <Corner X="620.3000" Y="180.3000"/>
    <Corner X="619.7000" Y="180.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="619.7000" Y="199.7000"/>
    <Corner X="620.3000" Y="199.7000"/>
    <Corner X="620.3000" Y="200.3000"/>
    <Corner X="619.7000" Y="200.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="619.7000" Y="209.7000"/>
    <Corner X="620.3000" Y="209.7000"/>
    <Corner X="620.3000" Y="210.3000"/>
    <Corner X="619.7000" Y="210.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="619.7000" Y="229.7000"/>
    <Corner X="620.3000" Y="229.7000"/>
    <Corner X="620.3000" Y="230.3000"/>
    <Corner X="619.7000" Y="230.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="619.7000" Y="239.7000"/>
    <Corner X="620.3000" Y="239.7000"/>
    <Corner X="620.3000" Y="240.3000"/>
    <Corner X="619.7000" Y="240.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="619.7000" Y="259.7000"/>
    <Corner X="620.3000" Y="259.7000"/>
    <Corner X="620.3000" Y="260.3000"/>
    <Corner X="619.7000" Y="260.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="619.7000" Y="269.7000"/>
    <Corner X="620.3000" Y="269.7000"/>
    <Corner X="620.3000" Y="270.3000"/>
    <Corner X="619.7000" Y="270.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="619.7000" Y="289.7000"/>
    <Corner X="620.3000" Y="289.7000"/>
    <Corner X="620.3000" Y="290.3000"/>
    <Corner X="619.7000" Y="290.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="619.7000" Y="299.7000"/>
    <Corner X="620.3000" Y="299.7000"/>
    <Corner X="620.3000" Y="300.3000"/>
    <Corner X="619.7000" Y="300.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="619.7000" Y="319.7000"/>
    <Corner X="620.3000" Y="319.7000"/>
    <Corner X="620.3000" Y="320.3000"/>
    <Corner X="619.7000" Y="320.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="619.7000" Y="329.7000"/>
    <Corner X="620.3000" Y="329.7000"/>
    <Corner X="620.3000" Y="330.3000"/>
    <Corner X="619.7000" Y="330.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="619.7000" Y="349.7000"/>
    <Corner X="620.3000" Y="349.7000"/>
    <Corner X="620.3000" Y="350.3000"/>
    <Corner X="619.7000" Y="350.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="619.7000" Y="359.7000"/>
    <Corner X="620.3000" Y="359.7000"/>
    <Corner X="620.3000" Y="360.3000"/>
    <Corner X="619.7000" Y="360.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="619.7000" Y="379.7000"/>
    <Corner X="620.3000" Y="379.7000"/>
    <Corner X="620.3000" Y="380.3000"/>
    <Corner X="619.7000" Y="380.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="619.7000" Y="389.7000"/>
    <Corner X="620.3000" Y="389.7000"/>
    <Corner X="620.3000" Y="390.3000"/>
    <Corner X="619.7000" Y="390.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="619.7000" Y="409.7000"/>
    <Corner X="620.3000" Y="409.7000"/>
    <Corner X="620.3000" Y="410.3000"/>
    <Corner X="619.7000" Y="410.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="619.7000" Y="419.7000"/>
    <Corner X="620.3000" Y="419.7000"/>
    <Corner X="620.3000" Y="420.3000"/>
    <Corner X="619.7000" Y="420.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="619.7000" Y="439.7000"/>
    <Corner X="620.3000" Y="439.7000"/>
    <Corner X="620.3000" Y="440.3000"/>
    <Corner X="619.7000" Y="440.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="619.7000" Y="449.7000"/>
    <Corner X="620.3000" Y="449.7000"/>
    <Corner X="620.3000" Y="450.3000"/>
    <Corner X="619.7000" Y="450.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="619.7000" Y="469.7000"/>
    <Corner X="620.3000" Y="469.7000"/>
    <Corner X="620.3000" Y="470.3000"/>
    <Corner X="619.7000" Y="470.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="619.7000" Y="479.7000"/>
    <Corner X="620.3000" Y="479.7000"/>
    <Corner X="620.3000" Y="480.3000"/>
    <Corner X="619.7000" Y="480.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="619.7000" Y="499.7000"/>
    <Corner X="620.3000" Y="499.7000"/>
    <Corner X="620.3000" Y="500.3000"/>
    <Corner X="619.7000" Y="500.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="619.7000" Y="509.7000"/>
    <Corner X="620.3000" Y="509.7000"/>
    <Corner X="620.3000" Y="510.3000"/>
    <Corner X="619.7000" Y="510.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="619.7000" Y="529.7000"/>
    <Corner X="620.3000" Y="529.7000"/>
    <Corner X="620.3000" Y="530.3000"/>
    <Corner X="619.7000" Y="530.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="619.7000" Y="539.7000"/>
    <Corner X="620.3000" Y="539.7000"/>
    <Corner X="620.3000" Y="540.3000"/>
    <Corner X="619.7000" Y="540.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="619.7000" Y="559.7000"/>
    <Corner X="620.3000" Y="559.7000"/>
    <Corner X="620.3000" Y="560.3000"/>
    <Corner X="619.7000" Y="560.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="619.7000" Y="569.7000"/>
    <Corner X="620.3000" Y="569.7000"/>
    <Corner X="620.3000" Y="570.3000"/>
    <Corner X="619.7000" Y="570.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="619.7000" Y="589.7000"/>
    <Corner X="620.3000" Y="589.7000"/>
    <Corner X="620.3000" Y="590.3000"/>
    <Corner X="619.7000" Y="590.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="619.7000" Y="599.7000"/>
    <Corner X="620.3000" Y="599.7000"/>
    <Corner X="620.3000" Y="600.3000"/>
    <Corner X="619.7000" Y="600.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="619.7000" Y="619.7000"/>
    <Corner X="620.3000" Y="619.7000"/>
    <Corner X="620.3000" Y="620.3000"/>
    <Corner X="619.7000" Y="620.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="619.7000" Y="629.7000"/>
    <Corner X="620.3000" Y="629.7000"/>
    <Corner X="620.3000" Y="630.3000"/>
    <Corner X="619.7000" Y="630.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="629.7000" Y="9.7000"/>
    <Corner X="630.3000" Y="9.7000"/>
    <Corner X="630.3000" Y="10.3000"/>
    <Corner X="629.7000" Y="10.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="629.7000" Y="19.7000"/>
    <Corner X="630.3000" Y="19.7000"/>
    <Corner X="630.3000" Y="20.3000"/>
    <Corner X="629.7000" Y="20.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="629.7000" Y="39.7000"/>
    <Corner X="630.3000" Y="39.7000"/>
    <Corner X="630.3000" Y="40.3000"/>
    <Corner X="629.7000" Y="40.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="629.7000" Y="49.7000"/>
    <Corner X="630.3000" Y="49.7000"/>
    <Corner X="630.3000" Y="50.3000"/>
    <Corner X="629.7000" Y="50.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="629.7000" Y="69.7000"/>
    <Corner X="630.3000" Y="69.7000"/>
    <Corner X="630.3000" Y="70.3000"/>
    <Corner X="629.7000" Y="70.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="629.7000" Y="79.7000"/>
    <Corner X="630.3000" Y="79.7000"/>
    <Corner X="630.3000" Y="80.3000"/>
    <Corner X="629.7000" Y="80.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="629.7000" Y="99.7000"/>
    <Corner X="630.3000" Y="99.7000"/>
    <Corner X="630.3000" Y="100.3000"/>
    <Corner X="629.7000" Y="100.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="629.7000" Y="109.7000"/>
    <Corner X="630.3000" Y="109.7000"/>
    <Corner X="630.3000" Y="110.3000"/>
    <Corner X="629.7000" Y="110.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="629.7000" Y="129.7000"/>
    <Corner X="630.3000" Y="129.7000"/>
    <Corner X="630.3000" Y="130.3000"/>
    <Corner X="629.7000" Y="130.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="629.7000" Y="139.7000"/>
    <Corner X="630.3000" Y="139.7000"/>
    <Corner X="630.3000" Y="140.3000"/>
    <Corner X="629.7000" Y="140.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="629.7000" Y="159.7000"/>
    <Corner X="630.3000" Y="159.7000"/>
    <Corner X="630.3000" Y="160.3000"/>
    <Corner X="629.7000" Y="160.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="629.7000" Y="169.7000"/>
    <Corner X="630.3000" Y="169.7000"/>
    <Corner X="630.3000" Y="170.3000"/>
    <Corner X="629.7000" Y="170.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="629.7000" Y="189.7000"/>
    <Corner X="630.3000" Y="189.7000"/>
    <Corner X="630.3000" Y="190.3000"/>
    <Corner X="629.7000" Y="190.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="629.7000" Y="199.7000"/>
    <Corner X="630.3000" Y="199.7000"/>
    <Corner X="630.3000" Y="200.3000"/>
    <Corner X="629.7000" Y="200.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="629.7000" Y="219.7000"/>
    <Corner X="630.3000" Y="219.7000"/>
    <Corner X="630.3000" Y="220.3000"/>
    <Corner X="629.7000" Y="220.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="629.7000" Y="229.7000"/>
    <Corner X="630.3000" Y="229.7000"/>
    <Corner X="630.3000" Y="230.3000"/>
    <Corner X="629.7000" Y="230.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="629.7000" Y="249.7000"/>
    <Corner X="630.3000" Y="249.7000"/>
    <Corner X="630.3000" Y="250.3000"/>
    <Corner X="629.7000" Y="250.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="629.7000" Y="259.7000"/>
    <Corner X="630.3000" Y="259.7000"/>
    <Corner X="630.3000" Y="260.3000"/>
    <Corner X="629.7000" Y="260.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="629.7000" Y="279.7000"/>
    <Corner X="630.3000" Y="279.7000"/>
    <Corner X="630.3000" Y="280.3000"/>
    <Corner X="629.7000" Y="280.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="629.7000" Y="289.7000"/>
    <Corner X="630.3000" Y="289.7000"/>
    <Corner X="630.3000" Y="290.3000"/>
    <Corner X="629.7000" Y="290.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="629.7000" Y="309.7000"/>
    <Corner X="630.3000" Y="309.7000"/>
    <Corner X="630.3000" Y="310.3000"/>
    <Corner X="629.7000" Y="310.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="629.7000" Y="319.7000"/>
    <Corner X="630.3000" Y="319.7000"/>
    <Corner X="630.3000" Y="320.3000"/>
    <Corner X="629.7000" Y="320.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="629.7000" Y="339.7000"/>
    <Corner X="630.3000" Y="339.7000"/>
    <Corner X="630.3000" Y="340.3000"/>
    <Corner X="629.7000" Y="340.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="629.7000" Y="349.7000"/>
    <Corner X="630.3000" Y="349.7000"/>
    <Corner X="630.3000" Y="350.3000"/>
    <Corner X="629.7000" Y="350.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="629.7000" Y="369.7000"/>
    <Corner X="630.3000" Y="369.7000"/>
    <Corner X="630.3000" Y="370.3000"/>
    <Corner X="629.7000" Y="370.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="629.7000" Y="379.7000"/>
    <Corner X="630.3000" Y="379.7000"/>
    <Corner X="630.3000" Y="380.3000"/>
    <Corner X="629.7000" Y="380.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="629.7000" Y="399.7000"/>
    <Corner X="630.3000" Y="399.7000"/>
    <Corner X="630.3000" Y="400.3000"/>
    <Corner X="629.7000" Y="400.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="629.7000" Y="409.7000"/>
    <Corner X="630.3000" Y="409.7000"/>
    <Corner X="630.3000" Y="410.3000"/>
    <Corner X="629.7000" Y="410.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="629.7000" Y="429.7000"/>
    <Corner X="630.3000" Y="429.7000"/>
    <Corner X="630.3000" Y="430.3000"/>
    <Corner X="629.7000" Y="430.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="629.7000" Y="439.7000"/>
    <Corner X="630.3000" Y="439.7000"/>
    <Corner X="630.3000" Y="440.3000"/>
    <Corner X="629.7000" Y="440.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="629.7000" Y="459.7000"/>
    <Corner X="630.3000" Y="459.7000"/>
    <Corner X="630.3000" Y="460.3000"/>
    <Corner X="629.7000" Y="460.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="629.7000" Y="469.7000"/>
    <Corner X="630.3000" Y="469.7000"/>
    <Corner X="630.3000" Y="470.3000"/>
    <Corner X="629.7000" Y="470.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="629.7000" Y="489.7000"/>
    <Corner X="630.3000" Y="489.7000"/>
    <Corner X="630.3000" Y="490.3000"/>
    <Corner X="629.7000" Y="490.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="629.7000" Y="499.7000"/>
    <Corner X="630.3000" Y="499.7000"/>
    <Corner X="630.3000" Y="500.3000"/>
    <Corner X="629.7000" Y="500.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="629.7000" Y="519.7000"/>
    <Corner X="630.3000" Y="519.7000"/>
    <Corner X="630.3000" Y="520.3000"/>
    <Corner X="629.7000" Y="520.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="629.7000" Y="529.7000"/>
    <Corner X="630.3000" Y="529.7000"/>
    <Corner X="630.3000" Y="530.3000"/>
    <Corner X="629.7000" Y="530.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="629.7000" Y="549.7000"/>
    <Corner X="630.3000" Y="549.7000"/>
    <Corner X="630.3000" Y="550.3000"/>
    <Corner X="629.7000" Y="550.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="629.7000" Y="559.7000"/>
    <Corner X="630.3000" Y="559.7000"/>
    <Corner X="630.3000" Y="560.3000"/>
    <Corner X="629.7000" Y="560.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="629.7000" Y="579.7000"/>
    <Corner X="630.3000" Y="579.7000"/>
    <Corner X="630.3000" Y="580.3000"/>
    <Corner X="629.7000" Y="580.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="629.7000" Y="589.7000"/>
    <Corner X="630.3000" Y="589.7000"/>
    <Corner X="630.3000" Y="590.3000"/>
    <Corner X="629.7000" Y="590.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="629.7000" Y="609.7000"/>
    <Corner X="630.3000" Y="609.7000"/>
    <Corner X="630.3000" Y="610.3000"/>
    <Corner X="629.7000" Y="610.3000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="629.7000" Y="619.7000"/>
    <Corner X="630.3000" Y="619.7000"/>
    <Corner X="630.3000" Y="620.3000"/>
    <Corner X="629.7000" Y="620.3000"/>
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
    <Corner X="203.0000" Y="54.9000"/>
    <Corner X="203.0000" Y="55.1000"/>
    <Corner X="194.0000" Y="55.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="206.0000" Y="54.9000"/>
    <Corner X="215.0000" Y="54.9000"/>
    <Corner X="215.0000" Y="55.1000"/>
    <Corner X="206.0000" Y="55.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="218.0000" Y="54.9000"/>
    <Corner X="227.0000" Y="54.9000"/>
    <Corner X="227.0000" Y="55.1000"/>
    <Corner X="218.0000" Y="55.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="230.0000" Y="54.9000"/>
    <Corner X="239.0000" Y="54.9000"/>
    <Corner X="239.0000" Y="55.1000"/>
    <Corner X="230.0000" Y="55.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="242.0000" Y="54.9000"/>
    <Corner X="251.0000" Y="54.9000"/>
    <Corner X="251.0000" Y="55.1000"/>
    <Corner X="242.0000" Y="55.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="254.0000" Y="54.9000"/>
    <Corner X="263.0000" Y="54.9000"/>
    <Corner X="263.0000" Y="55.1000"/>
    <Corner X="254.0000" Y="55.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="266.0000" Y="54.9000"/>
    <Corner X="275.0000" Y="54.9000"/>
    <Corner X="275.0000" Y="55.1000"/>
    <Corner X="266.0000" Y="55.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="278.0000" Y="54.9000"/>
    <Corner X="287.0000" Y="54.9000"/>
    <Corner X="287.0000" Y="55.1000"/>
    <Corner X="278.0000" Y="55.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="290.0000" Y="54.9000"/>
    <Corner X="299.0000" Y="54.9000"/>
    <Corner X="299.0000" Y="55.1000"/>
    <Corner X="290.0000" Y="55.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="302.0000" Y="54.9000"/>
    <Corner X="311.0000" Y="54.9000"/>
    <Corner X="311.0000" Y="55.1000"/>
    <Corner X="302.0000" Y="55.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="314.0000" Y="54.9000"/>
    <Corner X="323.0000" Y="54.9000"/>
    <Corner X="323.0000" Y="55.1000"/>
    <Corner X="314.0000" Y="55.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="326.0000" Y="54.9000"/>
    <Corner X="335.0000" Y="54.9000"/>
    <Corner X="335.0000" Y="55.1000"/>
    <Corner X="326.0000" Y="55.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="338.0000" Y="54.9000"/>
    <Corner X="347.0000" Y="54.9000"/>
    <Corner X="347.0000" Y="55.1000"/>
    <Corner X="338.0000" Y="55.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="350.0000" Y="54.9000"/>
    <Corner X="359.0000" Y="54.9000"/>
    <Corner X="359.0000" Y="55.1000"/>
    <Corner X="350.0000" Y="55.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="362.0000" Y="54.9000"/>
    <Corner X="371.0000" Y="54.9000"/>
    <Corner X="371.0000" Y="55.1000"/>
    <Corner X="362.0000" Y="55.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="374.0000" Y="54.9000"/>
    <Corner X="383.0000" Y="54.9000"/>
    <Corner X="383.0000" Y="55.1000"/>
    <Corner X="374.0000" Y="55.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="386.0000" Y="54.9000"/>
    <Corner X="395.0000" Y="54.9000"/>
    <Corner X="395.0000" Y="55.1000"/>
    <Corner X="386.0000" Y="55.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="398.0000" Y="54.9000"/>
    <Corner X="407.0000" Y="54.9000"/>
    <Corner X="407.0000" Y="55.1000"/>
    <Corner X="398.0000" Y="55.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="410.0000" Y="54.9000"/>
    <Corner X="419.0000" Y="54.9000"/>
    <Corner X="419.0000" Y="55.1000"/>
    <Corner X="410.0000" Y="55.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="422.0000" Y="54.9000"/>
    <Corner X="431.0000" Y="54.9000"/>
    <Corner X="431.0000" Y="55.1000"/>
    <Corner X="422.0000" Y="55.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="434.0000" Y="54.9000"/>
    <Corner X="443.0000" Y="54.9000"/>
    <Corner X="443.0000" Y="55.1000"/>
    <Corner X="434.0000" Y="55.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="446.0000" Y="54.9000"/>
    <Corner X="455.0000" Y="54.9000"/>
    <Corner X="455.0000" Y="55.1000"/>
    <Corner X="446.0000" Y="55.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="458.0000" Y="54.9000"/>
    <Corner X="467.0000" Y="54.9000"/>
    <Corner X="467.0000" Y="55.1000"/>
    <Corner X="458.0000" Y="55.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="470.0000" Y="54.9000"/>
    <Corner X="479.0000" Y="54.9000"/>
    <Corner X="479.0000" Y="55.1000"/>
    <Corner X="470.0000" Y="55.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="482.0000" Y="54.9000"/>
    <Corner X="491.0000" Y="54.9000"/>
    <Corner X="491.0000" Y="55.1000"/>
    <Corner X="482.0000" Y="55.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="494.0000" Y="54.9000"/>
    <Corner X="503.0000" Y="54.9000"/>
    <Corner X="503.0000" Y="55.1000"/>
    <Corner X="494.0000" Y="55.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="506.0000" Y="54.9000"/>
    <Corner X="515.0000" Y="54.9000"/>
    <Corner X="515.0000" Y="55.1000"/>
    <Corner X="506.0000" Y="55.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="518.0000" Y="54.9000"/>
    <Corner X="527.0000" Y="54.9000"/>
    <Corner X="527.0000" Y="55.1000"/>
    <Corner X="518.0000" Y="55.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="530.0000" Y="54.9000"/>
    <Corner X="539.0000" Y="54.9000"/>
    <Corner X="539.0000" Y="55.1000"/>
    <Corner X="530.0000" Y="55.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="542.0000" Y="54.9000"/>
    <Corner X="551.0000" Y="54.9000"/>
    <Corner X="551.0000" Y="55.1000"/>
    <Corner X="542.0000" Y="55.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="554.0000" Y="54.9000"/>
    <Corner X="563.0000" Y="54.9000"/>
    <Corner X="563.0000" Y="55.1000"/>
    <Corner X="554.0000" Y="55.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="566.0000" Y="54.9000"/>
    <Corner X="575.0000" Y="54.9000"/>
    <Corner X="575.0000" Y="55.1000"/>
    <Corner X="566.0000" Y="55.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="578.0000" Y="54.9000"/>
    <Corner X="587.0000" Y="54.9000"/>
    <Corner X="587.0000" Y="55.1000"/>
    <Corner X="578.0000" Y="55.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="590.0000" Y="54.9000"/>
    <Corner X="599.0000" Y="54.9000"/>
    <Corner X="599.0000" Y="55.1000"/>
    <Corner X="590.0000" Y="55.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="602.0000" Y="54.9000"/>
    <Corner X="611.0000" Y="54.9000"/>
    <Corner X="611.0000" Y="55.1000"/>
    <Corner X="602.0000" Y="55.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="614.0000" Y="54.9000"/>
    <Corner X="623.0000" Y="54.9000"/>
    <Corner X="623.0000" Y="55.1000"/>
    <Corner X="614.0000" Y="55.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="626.0000" Y="54.9000"/>
    <Corner X="635.0000" Y="54.9000"/>
    <Corner X="635.0000" Y="55.1000"/>
    <Corner X="626.0000" Y="55.1000"/>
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
    <Corner X="55.1000" Y="203.0000"/>
    <Corner X="54.9000" Y="203.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="54.9000" Y="206.0000"/>
    <Corner X="55.1000" Y="206.0000"/>
    <Corner X="55.1000" Y="215.0000"/>
    <Corner X="54.9000" Y="215.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="54.9000" Y="218.0000"/>
    <Corner X="55.1000" Y="218.0000"/>
    <Corner X="55.1000" Y="227.0000"/>
    <Corner X="54.9000" Y="227.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="54.9000" Y="230.0000"/>
    <Corner X="55.1000" Y="230.0000"/>
    <Corner X="55.1000" Y="239.0000"/>
    <Corner X="54.9000" Y="239.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="54.9000" Y="242.0000"/>
    <Corner X="55.1000" Y="242.0000"/>
    <Corner X="55.1000" Y="251.0000"/>
    <Corner X="54.9000" Y="251.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="54.9000" Y="266.0000"/>
    <Corner X="55.1000" Y="266.0000"/>
    <Corner X="55.1000" Y="275.0000"/>
    <Corner X="54.9000" Y="275.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="54.9000" Y="278.0000"/>
    <Corner X="55.1000" Y="278.0000"/>
    <Corner X="55.1000" Y="287.0000"/>
    <Corner X="54.9000" Y="287.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="54.9000" Y="290.0000"/>
    <Corner X="55.1000" Y="290.0000"/>
    <Corner X="55.1000" Y="299.0000"/>
    <Corner X="54.9000" Y="299.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="54.9000" Y="314.0000"/>
    <Corner X="55.1000" Y="314.0000"/>
    <Corner X="55.1000" Y="323.0000"/>
    <Corner X="54.9000" Y="323.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="54.9000" Y="326.0000"/>
    <Corner X="55.1000" Y="326.0000"/>
    <Corner X="55.1000" Y="335.0000"/>
    <Corner X="54.9000" Y="335.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="54.9000" Y="338.0000"/>
    <Corner X="55.1000" Y="338.0000"/>
    <Corner X="55.1000" Y="347.0000"/>
    <Corner X="54.9000" Y="347.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="54.9000" Y="362.0000"/>
    <Corner X="55.1000" Y="362.0000"/>
    <Corner X="55.1000" Y="371.0000"/>
    <Corner X="54.9000" Y="371.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="54.9000" Y="374.0000"/>
    <Corner X="55.1000" Y="374.0000"/>
    <Corner X="55.1000" Y="383.0000"/>
    <Corner X="54.9000" Y="383.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="54.9000" Y="386.0000"/>
    <Corner X="55.1000" Y="386.0000"/>
    <Corner X="55.1000" Y="395.0000"/>
    <Corner X="54.9000" Y="395.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="54.9000" Y="410.0000"/>
    <Corner X="55.1000" Y="410.0000"/>
    <Corner X="55.1000" Y="419.0000"/>
    <Corner X="54.9000" Y="419.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="54.9000" Y="422.0000"/>
    <Corner X="55.1000" Y="422.0000"/>
    <Corner X="55.1000" Y="431.0000"/>
    <Corner X="54.9000" Y="431.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="54.9000" Y="434.0000"/>
    <Corner X="55.1000" Y="434.0000"/>
    <Corner X="55.1000" Y="443.0000"/>
    <Corner X="54.9000" Y="443.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="54.9000" Y="458.0000"/>
    <Corner X="55.1000" Y="458.0000"/>
    <Corner X="55.1000" Y="467.0000"/>
    <Corner X="54.9000" Y="467.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="54.9000" Y="470.0000"/>
    <Corner X="55.1000" Y="470.0000"/>
    <Corner X="55.1000" Y="479.0000"/>
    <Corner X="54.9000" Y="479.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="54.9000" Y="482.0000"/>
    <Corner X="55.1000" Y="482.0000"/>
    <Corner X="55.1000" Y="491.0000"/>
    <Corner X="54.9000" Y="491.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="54.9000" Y="494.0000"/>
    <Corner X="55.1000" Y="494.0000"/>
    <Corner X="55.1000" Y="503.0000"/>
    <Corner X="54.9000" Y="503.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="54.9000" Y="506.0000"/>
    <Corner X="55.1000" Y="506.0000"/>
    <Corner X="55.1000" Y="515.0000"/>
    <Corner X="54.9000" Y="515.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="54.9000" Y="518.0000"/>
    <Corner X="55.1000" Y="518.0000"/>
    <Corner X="55.1000" Y="527.0000"/>
    <Corner X="54.9000" Y="527.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="54.9000" Y="530.0000"/>
    <Corner X="55.1000" Y="530.0000"/>
    <Corner X="55.1000" Y="539.0000"/>
    <Corner X="54.9000" Y="539.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="54.9000" Y="542.0000"/>
    <Corner X="55.1000" Y="542.0000"/>
    <Corner X="55.1000" Y="551.0000"/>
    <Corner X="54.9000" Y="551.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="54.9000" Y="566.0000"/>
    <Corner X="55.1000" Y="566.0000"/>
    <Corner X="55.1000" Y="575.0000"/>
    <Corner X="54.9000" Y="575.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="54.9000" Y="578.0000"/>
    <Corner X="55.1000" Y="578.0000"/>
    <Corner X="55.1000" Y="587.0000"/>
    <Corner X="54.9000" Y="587.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="54.9000" Y="590.0000"/>
    <Corner X="55.1000" Y="590.0000"/>
    <Corner X="55.1000" Y="599.0000"/>
    <Corner X="54.9000" Y="599.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="54.9000" Y="602.0000"/>
    <Corner X="55.1000" Y="602.0000"/>
    <Corner X="55.1000" Y="611.0000"/>
    <Corner X="54.9000" Y="611.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="54.9000" Y="614.0000"/>
    <Corner X="55.1000" Y="614.0000"/>
    <Corner X="55.1000" Y="623.0000"/>
    <Corner X="54.9000" Y="623.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="54.9000" Y="626.0000"/>
    <Corner X="55.1000" Y="626.0000"/>
    <Corner X="55.1000" Y="635.0000"/>
    <Corner X="54.9000" Y="635.0000"/>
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
    <Corner X="203.0000" Y="104.9000"/>
    <Corner X="203.0000" Y="105.1000"/>
    <Corner X="194.0000" Y="105.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="206.0000" Y="104.9000"/>
    <Corner X="215.0000" Y="104.9000"/>
    <Corner X="215.0000" Y="105.1000"/>
    <Corner X="206.0000" Y="105.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="218.0000" Y="104.9000"/>
    <Corner X="227.0000" Y="104.9000"/>
    <Corner X="227.0000" Y="105.1000"/>
    <Corner X="218.0000" Y="105.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="230.0000" Y="104.9000"/>
    <Corner X="239.0000" Y="104.9000"/>
    <Corner X="239.0000" Y="105.1000"/>
    <Corner X="230.0000" Y="105.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="242.0000" Y="104.9000"/>
    <Corner X="251.0000" Y="104.9000"/>
    <Corner X="251.0000" Y="105.1000"/>
    <Corner X="242.0000" Y="105.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="254.0000" Y="104.9000"/>
    <Corner X="263.0000" Y="104.9000"/>
    <Corner X="263.0000" Y="105.1000"/>
    <Corner X="254.0000" Y="105.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="266.0000" Y="104.9000"/>
    <Corner X="275.0000" Y="104.9000"/>
    <Corner X="275.0000" Y="105.1000"/>
    <Corner X="266.0000" Y="105.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="278.0000" Y="104.9000"/>
    <Corner X="287.0000" Y="104.9000"/>
    <Corner X="287.0000" Y="105.1000"/>
    <Corner X="278.0000" Y="105.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="290.0000" Y="104.9000"/>
    <Corner X="299.0000" Y="104.9000"/>
    <Corner X="299.0000" Y="105.1000"/>
    <Corner X="290.0000" Y="105.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="302.0000" Y="104.9000"/>
    <Corner X="311.0000" Y="104.9000"/>
    <Corner X="311.0000" Y="105.1000"/>
    <Corner X="302.0000" Y="105.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="314.0000" Y="104.9000"/>
    <Corner X="323.0000" Y="104.9000"/>
    <Corner X="323.0000" Y="105.1000"/>
    <Corner X="314.0000" Y="105.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="326.0000" Y="104.9000"/>
    <Corner X="335.0000" Y="104.9000"/>
    <Corner X="335.0000" Y="105.1000"/>
    <Corner X="326.0000" Y="105.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="338.0000" Y="104.9000"/>
    <Corner X="347.0000" Y="104.9000"/>
    <Corner X="347.0000" Y="105.1000"/>
    <Corner X="338.0000" Y="105.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="350.0000" Y="104.9000"/>
    <Corner X="359.0000" Y="104.9000"/>
    <Corner X="359.0000" Y="105.1000"/>
    <Corner X="350.0000" Y="105.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="362.0000" Y="104.9000"/>
    <Corner X="371.0000" Y="104.9000"/>
    <Corner X="371.0000" Y="105.1000"/>
    <Corner X="362.0000" Y="105.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="374.0000" Y="104.9000"/>
    <Corner X="383.0000" Y="104.9000"/>
    <Corner X="383.0000" Y="105.1000"/>
    <Corner X="374.0000" Y="105.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="386.0000" Y="104.9000"/>
    <Corner X="395.0000" Y="104.9000"/>
    <Corner X="395.0000" Y="105.1000"/>
    <Corner X="386.0000" Y="105.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="398.0000" Y="104.9000"/>
    <Corner X="407.0000" Y="104.9000"/>
    <Corner X="407.0000" Y="105.1000"/>
    <Corner X="398.0000" Y="105.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="410.0000" Y="104.9000"/>
    <Corner X="419.0000" Y="104.9000"/>
    <Corner X="419.0000" Y="105.1000"/>
    <Corner X="410.0000" Y="105.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="422.0000" Y="104.9000"/>
    <Corner X="431.0000" Y="104.9000"/>
    <Corner X="431.0000" Y="105.1000"/>
    <Corner X="422.0000" Y="105.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="434.0000" Y="104.9000"/>
    <Corner X="443.0000" Y="104.9000"/>
    <Corner X="443.0000" Y="105.1000"/>
    <Corner X="434.0000" Y="105.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="446.0000" Y="104.9000"/>
    <Corner X="455.0000" Y="104.9000"/>
    <Corner X="455.0000" Y="105.1000"/>
    <Corner X="446.0000" Y="105.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="458.0000" Y="104.9000"/>
    <Corner X="467.0000" Y="104.9000"/>
    <Corner X="467.0000" Y="105.1000"/>
    <Corner X="458.0000" Y="105.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="470.0000" Y="104.9000"/>
    <Corner X="479.0000" Y="104.9000"/>
    <Corner X="479.0000" Y="105.1000"/>
    <Corner X="470.0000" Y="105.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="482.0000" Y="104.9000"/>
    <Corner X="491.0000" Y="104.9000"/>
    <Corner X="491.0000" Y="105.1000"/>
    <Corner X="482.0000" Y="105.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="494.0000" Y="104.9000"/>
    <Corner X="503.0000" Y="104.9000"/>
    <Corner X="503.0000" Y="105.1000"/>
    <Corner X="494.0000" Y="105.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="506.0000" Y="104.9000"/>
    <Corner X="515.0000" Y="104.9000"/>
    <Corner X="515.0000" Y="105.1000"/>
    <Corner X="506.0000" Y="105.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="518.0000" Y="104.9000"/>
    <Corner X="527.0000" Y="104.9000"/>
    <Corner X="527.0000" Y="105.1000"/>
    <Corner X="518.0000" Y="105.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="530.0000" Y="104.9000"/>
    <Corner X="539.0000" Y="104.9000"/>
    <Corner X="539.0000" Y="105.1000"/>
    <Corner X="530.0000" Y="105.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="542.0000" Y="104.9000"/>
    <Corner X="551.0000" Y="104.9000"/>
    <Corner X="551.0000" Y="105.1000"/>
    <Corner X="542.0000" Y="105.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="554.0000" Y="104.9000"/>
    <Corner X="563.0000" Y="104.9000"/>
    <Corner X="563.0000" Y="105.1000"/>
    <Corner X="554.0000" Y="105.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="566.0000" Y="104.9000"/>
    <Corner X="575.0000" Y="104.9000"/>
    <Corner X="575.0000" Y="105.1000"/>
    <Corner X="566.0000" Y="105.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="578.0000" Y="104.9000"/>
    <Corner X="587.0000" Y="104.9000"/>
    <Corner X="587.0000" Y="105.1000"/>
    <Corner X="578.0000" Y="105.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="590.0000" Y="104.9000"/>
    <Corner X="599.0000" Y="104.9000"/>
    <Corner X="599.0000" Y="105.1000"/>
    <Corner X="590.0000" Y="105.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="602.0000" Y="104.9000"/>
    <Corner X="611.0000" Y="104.9000"/>
    <Corner X="611.0000" Y="105.1000"/>
    <Corner X="602.0000" Y="105.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="614.0000" Y="104.9000"/>
    <Corner X="623.0000" Y="104.9000"/>
    <Corner X="623.0000" Y="105.1000"/>
    <Corner X="614.0000" Y="105.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="626.0000" Y="104.9000"/>
    <Corner X="635.0000" Y="104.9000"/>
    <Corner X="635.0000" Y="105.1000"/>
    <Corner X="626.0000" Y="105.1000"/>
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
    <Corner X="105.1000" Y="203.0000"/>
    <Corner X="104.9000" Y="203.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="104.9000" Y="206.0000"/>
    <Corner X="105.1000" Y="206.0000"/>
    <Corner X="105.1000" Y="215.0000"/>
    <Corner X="104.9000" Y="215.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="104.9000" Y="218.0000"/>
    <Corner X="105.1000" Y="218.0000"/>
    <Corner X="105.1000" Y="227.0000"/>
    <Corner X="104.9000" Y="227.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="104.9000" Y="230.0000"/>
    <Corner X="105.1000" Y="230.0000"/>
    <Corner X="105.1000" Y="239.0000"/>
    <Corner X="104.9000" Y="239.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="104.9000" Y="242.0000"/>
    <Corner X="105.1000" Y="242.0000"/>
    <Corner X="105.1000" Y="251.0000"/>
    <Corner X="104.9000" Y="251.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="104.9000" Y="266.0000"/>
    <Corner X="105.1000" Y="266.0000"/>
    <Corner X="105.1000" Y="275.0000"/>
    <Corner X="104.9000" Y="275.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="104.9000" Y="278.0000"/>
    <Corner X="105.1000" Y="278.0000"/>
    <Corner X="105.1000" Y="287.0000"/>
    <Corner X="104.9000" Y="287.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="104.9000" Y="290.0000"/>
    <Corner X="105.1000" Y="290.0000"/>
    <Corner X="105.1000" Y="299.0000"/>
    <Corner X="104.9000" Y="299.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="104.9000" Y="314.0000"/>
    <Corner X="105.1000" Y="314.0000"/>
    <Corner X="105.1000" Y="323.0000"/>
    <Corner X="104.9000" Y="323.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="104.9000" Y="326.0000"/>
    <Corner X="105.1000" Y="326.0000"/>
    <Corner X="105.1000" Y="335.0000"/>
    <Corner X="104.9000" Y="335.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="104.9000" Y="338.0000"/>
    <Corner X="105.1000" Y="338.0000"/>
    <Corner X="105.1000" Y="347.0000"/>
    <Corner X="104.9000" Y="347.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="104.9000" Y="362.0000"/>
    <Corner X="105.1000" Y="362.0000"/>
    <Corner X="105.1000" Y="371.0000"/>
    <Corner X="104.9000" Y="371.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="104.9000" Y="374.0000"/>
    <Corner X="105.1000" Y="374.0000"/>
    <Corner X="105.1000" Y="383.0000"/>
    <Corner X="104.9000" Y="383.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="104.9000" Y="386.0000"/>
    <Corner X="105.1000" Y="386.0000"/>
    <Corner X="105.1000" Y="395.0000"/>
    <Corner X="104.9000" Y="395.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="104.9000" Y="410.0000"/>
    <Corner X="105.1000" Y="410.0000"/>
    <Corner X="105.1000" Y="419.0000"/>
    <Corner X="104.9000" Y="419.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="104.9000" Y="422.0000"/>
    <Corner X="105.1000" Y="422.0000"/>
    <Corner X="105.1000" Y="431.0000"/>
    <Corner X="104.9000" Y="431.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="104.9000" Y="434.0000"/>
    <Corner X="105.1000" Y="434.0000"/>
    <Corner X="105.1000" Y="443.0000"/>
    <Corner X="104.9000" Y="443.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="104.9000" Y="458.0000"/>
    <Corner X="105.1000" Y="458.0000"/>
    <Corner X="105.1000" Y="467.0000"/>
    <Corner X="104.9000" Y="467.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="104.9000" Y="470.0000"/>
    <Corner X="105.1000" Y="470.0000"/>
    <Corner X="105.1000" Y="479.0000"/>
    <Corner X="104.9000" Y="479.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="104.9000" Y="482.0000"/>
    <Corner X="105.1000" Y="482.0000"/>
    <Corner X="105.1000" Y="491.0000"/>
    <Corner X="104.9000" Y="491.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="104.9000" Y="494.0000"/>
    <Corner X="105.1000" Y="494.0000"/>
    <Corner X="105.1000" Y="503.0000"/>
    <Corner X="104.9000" Y="503.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="104.9000" Y="506.0000"/>
    <Corner X="105.1000" Y="506.0000"/>
    <Corner X="105.1000" Y="515.0000"/>
    <Corner X="104.9000" Y="515.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="104.9000" Y="518.0000"/>
    <Corner X="105.1000" Y="518.0000"/>
    <Corner X="105.1000" Y="527.0000"/>
    <Corner X="104.9000" Y="527.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="104.9000" Y="530.0000"/>
    <Corner X="105.1000" Y="530.0000"/>
    <Corner X="105.1000" Y="539.0000"/>
    <Corner X="104.9000" Y="539.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="104.9000" Y="542.0000"/>
    <Corner X="105.1000" Y="542.0000"/>
    <Corner X="105.1000" Y="551.0000"/>
    <Corner X="104.9000" Y="551.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="104.9000" Y="566.0000"/>
    <Corner X="105.1000" Y="566.0000"/>
    <Corner X="105.1000" Y="575.0000"/>
    <Corner X="104.9000" Y="575.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="104.9000" Y="578.0000"/>
    <Corner X="105.1000" Y="578.0000"/>
    <Corner X="105.1000" Y="587.0000"/>
    <Corner X="104.9000" Y="587.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="104.9000" Y="590.0000"/>
    <Corner X="105.1000" Y="590.0000"/>
    <Corner X="105.1000" Y="599.0000"/>
    <Corner X="104.9000" Y="599.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="104.9000" Y="602.0000"/>
    <Corner X="105.1000" Y="602.0000"/>
    <Corner X="105.1000" Y="611.0000"/>
    <Corner X="104.9000" Y="611.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="104.9000" Y="614.0000"/>
    <Corner X="105.1000" Y="614.0000"/>
    <Corner X="105.1000" Y="623.0000"/>
    <Corner X="104.9000" Y="623.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="104.9000" Y="626.0000"/>
    <Corner X="105.1000" Y="626.0000"/>
    <Corner X="105.1000" Y="635.0000"/>
    <Corner X="104.9000" Y="635.0000"/>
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
    <Corner X="203.0000" Y="154.9000"/>
    <Corner X="203.0000" Y="155.1000"/>
    <Corner X="194.0000" Y="155.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="206.0000" Y="154.9000"/>
    <Corner X="215.0000" Y="154.9000"/>
    <Corner X="215.0000" Y="155.1000"/>
    <Corner X="206.0000" Y="155.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="218.0000" Y="154.9000"/>
    <Corner X="227.0000" Y="154.9000"/>
    <Corner X="227.0000" Y="155.1000"/>
    <Corner X="218.0000" Y="155.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="230.0000" Y="154.9000"/>
    <Corner X="239.0000" Y="154.9000"/>
    <Corner X="239.0000" Y="155.1000"/>
    <Corner X="230.0000" Y="155.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="242.0000" Y="154.9000"/>
    <Corner X="251.0000" Y="154.9000"/>
    <Corner X="251.0000" Y="155.1000"/>
    <Corner X="242.0000" Y="155.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="254.0000" Y="154.9000"/>
    <Corner X="263.0000" Y="154.9000"/>
    <Corner X="263.0000" Y="155.1000"/>
    <Corner X="254.0000" Y="155.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="266.0000" Y="154.9000"/>
    <Corner X="275.0000" Y="154.9000"/>
    <Corner X="275.0000" Y="155.1000"/>
    <Corner X="266.0000" Y="155.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="278.0000" Y="154.9000"/>
    <Corner X="287.0000" Y="154.9000"/>
    <Corner X="287.0000" Y="155.1000"/>
    <Corner X="278.0000" Y="155.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="290.0000" Y="154.9000"/>
    <Corner X="299.0000" Y="154.9000"/>
    <Corner X="299.0000" Y="155.1000"/>
    <Corner X="290.0000" Y="155.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="302.0000" Y="154.9000"/>
    <Corner X="311.0000" Y="154.9000"/>
    <Corner X="311.0000" Y="155.1000"/>
    <Corner X="302.0000" Y="155.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="314.0000" Y="154.9000"/>
    <Corner X="323.0000" Y="154.9000"/>
    <Corner X="323.0000" Y="155.1000"/>
    <Corner X="314.0000" Y="155.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="326.0000" Y="154.9000"/>
    <Corner X="335.0000" Y="154.9000"/>
    <Corner X="335.0000" Y="155.1000"/>
    <Corner X="326.0000" Y="155.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="338.0000" Y="154.9000"/>
    <Corner X="347.0000" Y="154.9000"/>
    <Corner X="347.0000" Y="155.1000"/>
    <Corner X="338.0000" Y="155.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="350.0000" Y="154.9000"/>
    <Corner X="359.0000" Y="154.9000"/>
    <Corner X="359.0000" Y="155.1000"/>
    <Corner X="350.0000" Y="155.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="362.0000" Y="154.9000"/>
    <Corner X="371.0000" Y="154.9000"/>
    <Corner X="371.0000" Y="155.1000"/>
    <Corner X="362.0000" Y="155.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="374.0000" Y="154.9000"/>
    <Corner X="383.0000" Y="154.9000"/>
    <Corner X="383.0000" Y="155.1000"/>
    <Corner X="374.0000" Y="155.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="386.0000" Y="154.9000"/>
    <Corner X="395.0000" Y="154.9000"/>
    <Corner X="395.0000" Y="155.1000"/>
    <Corner X="386.0000" Y="155.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="398.0000" Y="154.9000"/>
    <Corner X="407.0000" Y="154.9000"/>
    <Corner X="407.0000" Y="155.1000"/>
    <Corner X="398.0000" Y="155.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="410.0000" Y="154.9000"/>
    <Corner X="419.0000" Y="154.9000"/>
    <Corner X="419.0000" Y="155.1000"/>
    <Corner X="410.0000" Y="155.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="422.0000" Y="154.9000"/>
    <Corner X="431.0000" Y="154.9000"/>
    <Corner X="431.0000" Y="155.1000"/>
    <Corner X="422.0000" Y="155.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="434.0000" Y="154.9000"/>
    <Corner X="443.0000" Y="154.9000"/>
    <Corner X="443.0000" Y="155.1000"/>
    <Corner X="434.0000" Y="155.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="446.0000" Y="154.9000"/>
    <Corner X="455.0000" Y="154.9000"/>
    <Corner X="455.0000" Y="155.1000"/>
    <Corner X="446.0000" Y="155.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="458.0000" Y="154.9000"/>
    <Corner X="467.0000" Y="154.9000"/>
    <Corner X="467.0000" Y="155.1000"/>
    <Corner X="458.0000" Y="155.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="470.0000" Y="154.9000"/>
    <Corner X="479.0000" Y="154.9000"/>
    <Corner X="479.0000" Y="155.1000"/>
    <Corner X="470.0000" Y="155.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="482.0000" Y="154.9000"/>
    <Corner X="491.0000" Y="154.9000"/>
    <Corner X="491.0000" Y="155.1000"/>
    <Corner X="482.0000" Y="155.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="494.0000" Y="154.9000"/>
    <Corner X="503.0000" Y="154.9000"/>
    <Corner X="503.0000" Y="155.1000"/>
    <Corner X="494.0000" Y="155.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="506.0000" Y="154.9000"/>
    <Corner X="515.0000" Y="154.9000"/>
    <Corner X="515.0000" Y="155.1000"/>
    <Corner X="506.0000" Y="155.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="518.0000" Y="154.9000"/>
    <Corner X="527.0000" Y="154.9000"/>
    <Corner X="527.0000" Y="155.1000"/>
    <Corner X="518.0000" Y="155.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="530.0000" Y="154.9000"/>
    <Corner X="539.0000" Y="154.9000"/>
    <Corner X="539.0000" Y="155.1000"/>
    <Corner X="530.0000" Y="155.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="542.0000" Y="154.9000"/>
    <Corner X="551.0000" Y="154.9000"/>
    <Corner X="551.0000" Y="155.1000"/>
    <Corner X="542.0000" Y="155.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="554.0000" Y="154.9000"/>
    <Corner X="563.0000" Y="154.9000"/>
    <Corner X="563.0000" Y="155.1000"/>
    <Corner X="554.0000" Y="155.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="566.0000" Y="154.9000"/>
    <Corner X="575.0000" Y="154.9000"/>
    <Corner X="575.0000" Y="155.1000"/>
    <Corner X="566.0000" Y="155.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="578.0000" Y="154.9000"/>
    <Corner X="587.0000" Y="154.9000"/>
    <Corner X="587.0000" Y="155.1000"/>
    <Corner X="578.0000" Y="155.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="590.0000" Y="154.9000"/>
    <Corner X="599.0000" Y="154.9000"/>
    <Corner X="599.0000" Y="155.1000"/>
    <Corner X="590.0000" Y="155.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="602.0000" Y="154.9000"/>
    <Corner X="611.0000" Y="154.9000"/>
    <Corner X="611.0000" Y="155.1000"/>
    <Corner X="602.0000" Y="155.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="614.0000" Y="154.9000"/>
    <Corner X="623.0000" Y="154.9000"/>
    <Corner X="623.0000" Y="155.1000"/>
    <Corner X="614.0000" Y="155.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="626.0000" Y="154.9000"/>
    <Corner X="635.0000" Y="154.9000"/>
    <Corner X="635.0000" Y="155.1000"/>
    <Corner X="626.0000" Y="155.1000"/>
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
    <Corner X="155.1000" Y="203.0000"/>
    <Corner X="154.9000" Y="203.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="154.9000" Y="206.0000"/>
    <Corner X="155.1000" Y="206.0000"/>
    <Corner X="155.1000" Y="215.0000"/>
    <Corner X="154.9000" Y="215.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="154.9000" Y="218.0000"/>
    <Corner X="155.1000" Y="218.0000"/>
    <Corner X="155.1000" Y="227.0000"/>
    <Corner X="154.9000" Y="227.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="154.9000" Y="230.0000"/>
    <Corner X="155.1000" Y="230.0000"/>
    <Corner X="155.1000" Y="239.0000"/>
    <Corner X="154.9000" Y="239.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="154.9000" Y="242.0000"/>
    <Corner X="155.1000" Y="242.0000"/>
    <Corner X="155.1000" Y="251.0000"/>
    <Corner X="154.9000" Y="251.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="154.9000" Y="266.0000"/>
    <Corner X="155.1000" Y="266.0000"/>
    <Corner X="155.1000" Y="275.0000"/>
    <Corner X="154.9000" Y="275.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="154.9000" Y="278.0000"/>
    <Corner X="155.1000" Y="278.0000"/>
    <Corner X="155.1000" Y="287.0000"/>
    <Corner X="154.9000" Y="287.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="154.9000" Y="290.0000"/>
    <Corner X="155.1000" Y="290.0000"/>
    <Corner X="155.1000" Y="299.0000"/>
    <Corner X="154.9000" Y="299.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="154.9000" Y="314.0000"/>
    <Corner X="155.1000" Y="314.0000"/>
    <Corner X="155.1000" Y="323.0000"/>
    <Corner X="154.9000" Y="323.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="154.9000" Y="326.0000"/>
    <Corner X="155.1000" Y="326.0000"/>
    <Corner X="155.1000" Y="335.0000"/>
    <Corner X="154.9000" Y="335.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="154.9000" Y="338.0000"/>
    <Corner X="155.1000" Y="338.0000"/>
    <Corner X="155.1000" Y="347.0000"/>
    <Corner X="154.9000" Y="347.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="154.9000" Y="362.0000"/>
    <Corner X="155.1000" Y="362.0000"/>
    <Corner X="155.1000" Y="371.0000"/>
    <Corner X="154.9000" Y="371.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="154.9000" Y="374.0000"/>
    <Corner X="155.1000" Y="374.0000"/>
    <Corner X="155.1000" Y="383.0000"/>
    <Corner X="154.9000" Y="383.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="154.9000" Y="386.0000"/>
    <Corner X="155.1000" Y="386.0000"/>
    <Corner X="155.1000" Y="395.0000"/>
    <Corner X="154.9000" Y="395.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="154.9000" Y="410.0000"/>
    <Corner X="155.1000" Y="410.0000"/>
    <Corner X="155.1000" Y="419.0000"/>
    <Corner X="154.9000" Y="419.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="154.9000" Y="422.0000"/>
    <Corner X="155.1000" Y="422.0000"/>
    <Corner X="155.1000" Y="431.0000"/>
    <Corner X="154.9000" Y="431.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="154.9000" Y="434.0000"/>
    <Corner X="155.1000" Y="434.0000"/>
    <Corner X="155.1000" Y="443.0000"/>
    <Corner X="154.9000" Y="443.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="154.9000" Y="458.0000"/>
    <Corner X="155.1000" Y="458.0000"/>
    <Corner X="155.1000" Y="467.0000"/>
    <Corner X="154.9000" Y="467.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="154.9000" Y="470.0000"/>
    <Corner X="155.1000" Y="470.0000"/>
    <Corner X="155.1000" Y="479.0000"/>
    <Corner X="154.9000" Y="479.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="154.9000" Y="482.0000"/>
    <Corner X="155.1000" Y="482.0000"/>
    <Corner X="155.1000" Y="491.0000"/>
    <Corner X="154.9000" Y="491.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="154.9000" Y="494.0000"/>
    <Corner X="155.1000" Y="494.0000"/>
    <Corner X="155.1000" Y="503.0000"/>
    <Corner X="154.9000" Y="503.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="154.9000" Y="506.0000"/>
    <Corner X="155.1000" Y="506.0000"/>
    <Corner X="155.1000" Y="515.0000"/>
    <Corner X="154.9000" Y="515.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="154.9000" Y="518.0000"/>
    <Corner X="155.1000" Y="518.0000"/>
    <Corner X="155.1000" Y="527.0000"/>
    <Corner X="154.9000" Y="527.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="154.9000" Y="530.0000"/>
    <Corner X="155.1000" Y="530.0000"/>
    <Corner X="155.1000" Y="539.0000"/>
    <Corner X="154.9000" Y="539.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="154.9000" Y="542.0000"/>
    <Corner X="155.1000" Y="542.0000"/>
    <Corner X="155.1000" Y="551.0000"/>
    <Corner X="154.9000" Y="551.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="154.9000" Y="566.0000"/>
    <Corner X="155.1000" Y="566.0000"/>
    <Corner X="155.1000" Y="575.0000"/>
    <Corner X="154.9000" Y="575.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="154.9000" Y="578.0000"/>
    <Corner X="155.1000" Y="578.0000"/>
    <Corner X="155.1000" Y="587.0000"/>
    <Corner X="154.9000" Y="587.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="154.9000" Y="590.0000"/>
    <Corner X="155.1000" Y="590.0000"/>
    <Corner X="155.1000" Y="599.0000"/>
    <Corner X="154.9000" Y="599.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="154.9000" Y="602.0000"/>
    <Corner X="155.1000" Y="602.0000"/>
    <Corner X="155.1000" Y="611.0000"/>
    <Corner X="154.9000" Y="611.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="154.9000" Y="614.0000"/>
    <Corner X="155.1000" Y="614.0000"/>
    <Corner X="155.1000" Y="623.0000"/>
    <Corner X="154.9000" Y="623.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="154.9000" Y="626.0000"/>
    <Corner X="155.1000" Y="626.0000"/>
    <Corner X="155.1000" Y="635.0000"/>
    <Corner X="154.9000" Y="635.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="2.0000" Y="204.9000"/>
    <Corner X="11.0000" Y="204.9000"/>
    <Corner X="11.0000" Y="205.1000"/>
    <Corner X="2.0000" Y="205.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="14.0000" Y="204.9000"/>
    <Corner X="23.0000" Y="204.9000"/>
    <Corner X="23.0000" Y="205.1000"/>
    <Corner X="14.0000" Y="205.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="26.0000" Y="204.9000"/>
    <Corner X="35.0000" Y="204.9000"/>
    <Corner X="35.0000" Y="205.1000"/>
    <Corner X="26.0000" Y="205.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="38.0000" Y="204.9000"/>
    <Corner X="47.0000" Y="204.9000"/>
    <Corner X="47.0000" Y="205.1000"/>
    <Corner X="38.0000" Y="205.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="50.0000" Y="204.9000"/>
    <Corner X="59.0000" Y="204.9000"/>
    <Corner X="59.0000" Y="205.1000"/>
    <Corner X="50.0000" Y="205.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="62.0000" Y="204.9000"/>
    <Corner X="71.0000" Y="204.9000"/>
    <Corner X="71.0000" Y="205.1000"/>
    <Corner X="62.0000" Y="205.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="74.0000" Y="204.9000"/>
    <Corner X="83.0000" Y="204.9000"/>
    <Corner X="83.0000" Y="205.1000"/>
    <Corner X="74.0000" Y="205.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="86.0000" Y="204.9000"/>
    <Corner X="95.0000" Y="204.9000"/>
    <Corner X="95.0000" Y="205.1000"/>
    <Corner X="86.0000" Y="205.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="98.0000" Y="204.9000"/>
    <Corner X="107.0000" Y="204.9000"/>
    <Corner X="107.0000" Y="205.1000"/>
    <Corner X="98.0000" Y="205.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="110.0000" Y="204.9000"/>
    <Corner X="119.0000" Y="204.9000"/>
    <Corner X="119.0000" Y="205.1000"/>
    <Corner X="110.0000" Y="205.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="122.0000" Y="204.9000"/>
    <Corner X="131.0000" Y="204.9000"/>
    <Corner X="131.0000" Y="205.1000"/>
    <Corner X="122.0000" Y="205.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="134.0000" Y="204.9000"/>
    <Corner X="143.0000" Y="204.9000"/>
    <Corner X="143.0000" Y="205.1000"/>
    <Corner X="134.0000" Y="205.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="146.0000" Y="204.9000"/>
    <Corner X="155.0000" Y="204.9000"/>
    <Corner X="155.0000" Y="205.1000"/>
    <Corner X="146.0000" Y="205.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="158.0000" Y="204.9000"/>
    <Corner X="167.0000" Y="204.9000"/>
    <Corner X="167.0000" Y="205.1000"/>
    <Corner X="158.0000" Y="205.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="170.0000" Y="204.9000"/>
    <Corner X="179.0000" Y="204.9000"/>
    <Corner X="179.0000" Y="205.1000"/>
    <Corner X="170.0000" Y="205.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="182.0000" Y="204.9000"/>
    <Corner X="191.0000" Y="204.9000"/>
    <Corner X="191.0000" Y="205.1000"/>
    <Corner X="182.0000" Y="205.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="194.0000" Y="204.9000"/>
    <Corner X="203.0000" Y="204.9000"/>
    <Corner X="203.0000" Y="205.1000"/>
    <Corner X="194.0000" Y="205.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="206.0000" Y="204.9000"/>
    <Corner X="215.0000" Y="204.9000"/>
    <Corner X="215.0000" Y="205.1000"/>
    <Corner X="206.0000" Y="205.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="218.0000" Y="204.9000"/>
    <Corner X="227.0000" Y="204.9000"/>
    <Corner X="227.0000" Y="205.1000"/>
    <Corner X="218.0000" Y="205.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="230.0000" Y="204.9000"/>
    <Corner X="239.0000" Y="204.9000"/>
    <Corner X="239.0000" Y="205.1000"/>
    <Corner X="230.0000" Y="205.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="242.0000" Y="204.9000"/>
    <Corner X="251.0000" Y="204.9000"/>
    <Corner X="251.0000" Y="205.1000"/>
    <Corner X="242.0000" Y="205.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="254.0000" Y="204.9000"/>
    <Corner X="263.0000" Y="204.9000"/>
    <Corner X="263.0000" Y="205.1000"/>
    <Corner X="254.0000" Y="205.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="266.0000" Y="204.9000"/>
    <Corner X="275.0000" Y="204.9000"/>
    <Corner X="275.0000" Y="205.1000"/>
    <Corner X="266.0000" Y="205.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="278.0000" Y="204.9000"/>
    <Corner X="287.0000" Y="204.9000"/>
    <Corner X="287.0000" Y="205.1000"/>
    <Corner X="278.0000" Y="205.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="290.0000" Y="204.9000"/>
    <Corner X="299.0000" Y="204.9000"/>
    <Corner X="299.0000" Y="205.1000"/>
    <Corner X="290.0000" Y="205.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="302.0000" Y="204.9000"/>
    <Corner X="311.0000" Y="204.9000"/>
    <Corner X="311.0000" Y="205.1000"/>
    <Corner X="302.0000" Y="205.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="314.0000" Y="204.9000"/>
    <Corner X="323.0000" Y="204.9000"/>
    <Corner X="323.0000" Y="205.1000"/>
    <Corner X="314.0000" Y="205.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="326.0000" Y="204.9000"/>
    <Corner X="335.0000" Y="204.9000"/>
    <Corner X="335.0000" Y="205.1000"/>
    <Corner X="326.0000" Y="205.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="338.0000" Y="204.9000"/>
    <Corner X="347.0000" Y="204.9000"/>
    <Corner X="347.0000" Y="205.1000"/>
    <Corner X="338.0000" Y="205.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="350.0000" Y="204.9000"/>
    <Corner X="359.0000" Y="204.9000"/>
    <Corner X="359.0000" Y="205.1000"/>
    <Corner X="350.0000" Y="205.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="362.0000" Y="204.9000"/>
    <Corner X="371.0000" Y="204.9000"/>
    <Corner X="371.0000" Y="205.1000"/>
    <Corner X="362.0000" Y="205.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="374.0000" Y="204.9000"/>
    <Corner X="383.0000" Y="204.9000"/>
    <Corner X="383.0000" Y="205.1000"/>
    <Corner X="374.0000" Y="205.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="386.0000" Y="204.9000"/>
    <Corner X="395.0000" Y="204.9000"/>
    <Corner X="395.0000" Y="205.1000"/>
    <Corner X="386.0000" Y="205.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="398.0000" Y="204.9000"/>
    <Corner X="407.0000" Y="204.9000"/>
    <Corner X="407.0000" Y="205.1000"/>
    <Corner X="398.0000" Y="205.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="410.0000" Y="204.9000"/>
    <Corner X="419.0000" Y="204.9000"/>
    <Corner X="419.0000" Y="205.1000"/>
    <Corner X="410.0000" Y="205.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="422.0000" Y="204.9000"/>
    <Corner X="431.0000" Y="204.9000"/>
    <Corner X="431.0000" Y="205.1000"/>
    <Corner X="422.0000" Y="205.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="434.0000" Y="204.9000"/>
    <Corner X="443.0000" Y="204.9000"/>
    <Corner X="443.0000" Y="205.1000"/>
    <Corner X="434.0000" Y="205.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="446.0000" Y="204.9000"/>
    <Corner X="455.0000" Y="204.9000"/>
    <Corner X="455.0000" Y="205.1000"/>
    <Corner X="446.0000" Y="205.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="458.0000" Y="204.9000"/>
    <Corner X="467.0000" Y="204.9000"/>
    <Corner X="467.0000" Y="205.1000"/>
    <Corner X="458.0000" Y="205.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="470.0000" Y="204.9000"/>
    <Corner X="479.0000" Y="204.9000"/>
    <Corner X="479.0000" Y="205.1000"/>
    <Corner X="470.0000" Y="205.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="482.0000" Y="204.9000"/>
    <Corner X="491.0000" Y="204.9000"/>
    <Corner X="491.0000" Y="205.1000"/>
    <Corner X="482.0000" Y="205.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="494.0000" Y="204.9000"/>
    <Corner X="503.0000" Y="204.9000"/>
    <Corner X="503.0000" Y="205.1000"/>
    <Corner X="494.0000" Y="205.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="506.0000" Y="204.9000"/>
    <Corner X="515.0000" Y="204.9000"/>
    <Corner X="515.0000" Y="205.1000"/>
    <Corner X="506.0000" Y="205.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="518.0000" Y="204.9000"/>
    <Corner X="527.0000" Y="204.9000"/>
    <Corner X="527.0000" Y="205.1000"/>
    <Corner X="518.0000" Y="205.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="530.0000" Y="204.9000"/>
    <Corner X="539.0000" Y="204.9000"/>
    <Corner X="539.0000" Y="205.1000"/>
    <Corner X="530.0000" Y="205.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="542.0000" Y="204.9000"/>
    <Corner X="551.0000" Y="204.9000"/>
    <Corner X="551.0000" Y="205.1000"/>
    <Corner X="542.0000" Y="205.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="554.0000" Y="204.9000"/>
    <Corner X="563.0000" Y="204.9000"/>
    <Corner X="563.0000" Y="205.1000"/>
    <Corner X="554.0000" Y="205.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="566.0000" Y="204.9000"/>
    <Corner X="575.0000" Y="204.9000"/>
    <Corner X="575.0000" Y="205.1000"/>
    <Corner X="566.0000" Y="205.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="578.0000" Y="204.9000"/>
    <Corner X="587.0000" Y="204.9000"/>
    <Corner X="587.0000" Y="205.1000"/>
    <Corner X="578.0000" Y="205.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="590.0000" Y="204.9000"/>
    <Corner X="599.0000" Y="204.9000"/>
    <Corner X="599.0000" Y="205.1000"/>
    <Corner X="590.0000" Y="205.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="602.0000" Y="204.9000"/>
    <Corner X="611.0000" Y="204.9000"/>
    <Corner X="611.0000" Y="205.1000"/>
    <Corner X="602.0000" Y="205.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="614.0000" Y="204.9000"/>
    <Corner X="623.0000" Y="204.9000"/>
    <Corner X="623.0000" Y="205.1000"/>
    <Corner X="614.0000" Y="205.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="626.0000" Y="204.9000"/>
    <Corner X="635.0000" Y="204.9000"/>
    <Corner X="635.0000" Y="205.1000"/>
    <Corner X="626.0000" Y="205.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="204.9000" Y="2.0000"/>
    <Corner X="205.1000" Y="2.0000"/>
    <Corner X="205.1000" Y="11.0000"/>
    <Corner X="204.9000" Y="11.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="204.9000" Y="14.0000"/>
    <Corner X="205.1000" Y="14.0000"/>
    <Corner X="205.1000" Y="23.0000"/>
    <Corner X="204.9000" Y="23.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="204.9000" Y="26.0000"/>
    <Corner X="205.1000" Y="26.0000"/>
    <Corner X="205.1000" Y="35.0000"/>
    <Corner X="204.9000" Y="35.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="204.9000" Y="38.0000"/>
    <Corner X="205.1000" Y="38.0000"/>
    <Corner X="205.1000" Y="47.0000"/>
    <Corner X="204.9000" Y="47.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="204.9000" Y="62.0000"/>
    <Corner X="205.1000" Y="62.0000"/>
    <Corner X="205.1000" Y="71.0000"/>
    <Corner X="204.9000" Y="71.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="204.9000" Y="74.0000"/>
    <Corner X="205.1000" Y="74.0000"/>
    <Corner X="205.1000" Y="83.0000"/>
    <Corner X="204.9000" Y="83.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="204.9000" Y="86.0000"/>
    <Corner X="205.1000" Y="86.0000"/>
    <Corner X="205.1000" Y="95.0000"/>
    <Corner X="204.9000" Y="95.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="204.9000" Y="110.0000"/>
    <Corner X="205.1000" Y="110.0000"/>
    <Corner X="205.1000" Y="119.0000"/>
    <Corner X="204.9000" Y="119.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="204.9000" Y="122.0000"/>
    <Corner X="205.1000" Y="122.0000"/>
    <Corner X="205.1000" Y="131.0000"/>
    <Corner X="204.9000" Y="131.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="204.9000" Y="134.0000"/>
    <Corner X="205.1000" Y="134.0000"/>
    <Corner X="205.1000" Y="143.0000"/>
    <Corner X="204.9000" Y="143.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="204.9000" Y="158.0000"/>
    <Corner X="205.1000" Y="158.0000"/>
    <Corner X="205.1000" Y="167.0000"/>
    <Corner X="204.9000" Y="167.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="204.9000" Y="170.0000"/>
    <Corner X="205.1000" Y="170.0000"/>
    <Corner X="205.1000" Y="179.0000"/>
    <Corner X="204.9000" Y="179.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="204.9000" Y="182.0000"/>
    <Corner X="205.1000" Y="182.0000"/>
    <Corner X="205.1000" Y="191.0000"/>
    <Corner X="204.9000" Y="191.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="204.9000" Y="194.0000"/>
    <Corner X="205.1000" Y="194.0000"/>
    <Corner X="205.1000" Y="203.0000"/>
    <Corner X="204.9000" Y="203.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="204.9000" Y="206.0000"/>
    <Corner X="205.1000" Y="206.0000"/>
    <Corner X="205.1000" Y="215.0000"/>
    <Corner X="204.9000" Y="215.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="204.9000" Y="218.0000"/>
    <Corner X="205.1000" Y="218.0000"/>
    <Corner X="205.1000" Y="227.0000"/>
    <Corner X="204.9000" Y="227.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="204.9000" Y="230.0000"/>
    <Corner X="205.1000" Y="230.0000"/>
    <Corner X="205.1000" Y="239.0000"/>
    <Corner X="204.9000" Y="239.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="204.9000" Y="242.0000"/>
    <Corner X="205.1000" Y="242.0000"/>
    <Corner X="205.1000" Y="251.0000"/>
    <Corner X="204.9000" Y="251.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="204.9000" Y="266.0000"/>
    <Corner X="205.1000" Y="266.0000"/>
    <Corner X="205.1000" Y="275.0000"/>
    <Corner X="204.9000" Y="275.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="204.9000" Y="278.0000"/>
    <Corner X="205.1000" Y="278.0000"/>
    <Corner X="205.1000" Y="287.0000"/>
    <Corner X="204.9000" Y="287.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="204.9000" Y="290.0000"/>
    <Corner X="205.1000" Y="290.0000"/>
    <Corner X="205.1000" Y="299.0000"/>
    <Corner X="204.9000" Y="299.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="204.9000" Y="314.0000"/>
    <Corner X="205.1000" Y="314.0000"/>
    <Corner X="205.1000" Y="323.0000"/>
    <Corner X="204.9000" Y="323.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="204.9000" Y="326.0000"/>
    <Corner X="205.1000" Y="326.0000"/>
    <Corner X="205.1000" Y="335.0000"/>
    <Corner X="204.9000" Y="335.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="204.9000" Y="338.0000"/>
    <Corner X="205.1000" Y="338.0000"/>
    <Corner X="205.1000" Y="347.0000"/>
    <Corner X="204.9000" Y="347.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="204.9000" Y="362.0000"/>
    <Corner X="205.1000" Y="362.0000"/>
    <Corner X="205.1000" Y="371.0000"/>
    <Corner X="204.9000" Y="371.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="204.9000" Y="374.0000"/>
    <Corner X="205.1000" Y="374.0000"/>
    <Corner X="205.1000" Y="383.0000"/>
    <Corner X="204.9000" Y="383.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="204.9000" Y="386.0000"/>
    <Corner X="205.1000" Y="386.0000"/>
    <Corner X="205.1000" Y="395.0000"/>
    <Corner X="204.9000" Y="395.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="204.9000" Y="410.0000"/>
    <Corner X="205.1000" Y="410.0000"/>
    <Corner X="205.1000" Y="419.0000"/>
    <Corner X="204.9000" Y="419.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="204.9000" Y="422.0000"/>
    <Corner X="205.1000" Y="422.0000"/>
    <Corner X="205.1000" Y="431.0000"/>
    <Corner X="204.9000" Y="431.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="204.9000" Y="434.0000"/>
    <Corner X="205.1000" Y="434.0000"/>
    <Corner X="205.1000" Y="443.0000"/>
    <Corner X="204.9000" Y="443.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="204.9000" Y="458.0000"/>
    <Corner X="205.1000" Y="458.0000"/>
    <Corner X="205.1000" Y="467.0000"/>
    <Corner X="204.9000" Y="467.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="204.9000" Y="470.0000"/>
    <Corner X="205.1000" Y="470.0000"/>
    <Corner X="205.1000" Y="479.0000"/>
    <Corner X="204.9000" Y="479.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="204.9000" Y="482.0000"/>
    <Corner X="205.1000" Y="482.0000"/>
    <Corner X="205.1000" Y="491.0000"/>
    <Corner X="204.9000" Y="491.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="204.9000" Y="494.0000"/>
    <Corner X="205.1000" Y="494.0000"/>
    <Corner X="205.1000" Y="503.0000"/>
    <Corner X="204.9000" Y="503.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="204.9000" Y="506.0000"/>
    <Corner X="205.1000" Y="506.0000"/>
    <Corner X="205.1000" Y="515.0000"/>
    <Corner X="204.9000" Y="515.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="204.9000" Y="518.0000"/>
    <Corner X="205.1000" Y="518.0000"/>
    <Corner X="205.1000" Y="527.0000"/>
    <Corner X="204.9000" Y="527.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="204.9000" Y="530.0000"/>
    <Corner X="205.1000" Y="530.0000"/>
    <Corner X="205.1000" Y="539.0000"/>
    <Corner X="204.9000" Y="539.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="204.9000" Y="542.0000"/>
    <Corner X="205.1000" Y="542.0000"/>
    <Corner X="205.1000" Y="551.0000"/>
    <Corner X="204.9000" Y="551.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="204.9000" Y="566.0000"/>
    <Corner X="205.1000" Y="566.0000"/>
    <Corner X="205.1000" Y="575.0000"/>
    <Corner X="204.9000" Y="575.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="204.9000" Y="578.0000"/>
    <Corner X="205.1000" Y="578.0000"/>
    <Corner X="205.1000" Y="587.0000"/>
    <Corner X="204.9000" Y="587.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="204.9000" Y="590.0000"/>
    <Corner X="205.1000" Y="590.0000"/>
    <Corner X="205.1000" Y="599.0000"/>
    <Corner X="204.9000" Y="599.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="204.9000" Y="602.0000"/>
    <Corner X="205.1000" Y="602.0000"/>
    <Corner X="205.1000" Y="611.0000"/>
    <Corner X="204.9000" Y="611.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="204.9000" Y="614.0000"/>
    <Corner X="205.1000" Y="614.0000"/>
    <Corner X="205.1000" Y="623.0000"/>
    <Corner X="204.9000" Y="623.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="204.9000" Y="626.0000"/>
    <Corner X="205.1000" Y="626.0000"/>
    <Corner X="205.1000" Y="635.0000"/>
    <Corner X="204.9000" Y="635.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="2.0000" Y="254.9000"/>
    <Corner X="11.0000" Y="254.9000"/>
    <Corner X="11.0000" Y="255.1000"/>
    <Corner X="2.0000" Y="255.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="14.0000" Y="254.9000"/>
    <Corner X="23.0000" Y="254.9000"/>
    <Corner X="23.0000" Y="255.1000"/>
    <Corner X="14.0000" Y="255.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="26.0000" Y="254.9000"/>
    <Corner X="35.0000" Y="254.9000"/>
    <Corner X="35.0000" Y="255.1000"/>
    <Corner X="26.0000" Y="255.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="38.0000" Y="254.9000"/>
    <Corner X="47.0000" Y="254.9000"/>
    <Corner X="47.0000" Y="255.1000"/>
    <Corner X="38.0000" Y="255.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="50.0000" Y="254.9000"/>
    <Corner X="59.0000" Y="254.9000"/>
    <Corner X="59.0000" Y="255.1000"/>
    <Corner X="50.0000" Y="255.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="62.0000" Y="254.9000"/>
    <Corner X="71.0000" Y="254.9000"/>
    <Corner X="71.0000" Y="255.1000"/>
    <Corner X="62.0000" Y="255.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="74.0000" Y="254.9000"/>
    <Corner X="83.0000" Y="254.9000"/>
    <Corner X="83.0000" Y="255.1000"/>
    <Corner X="74.0000" Y="255.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="86.0000" Y="254.9000"/>
    <Corner X="95.0000" Y="254.9000"/>
    <Corner X="95.0000" Y="255.1000"/>
    <Corner X="86.0000" Y="255.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="98.0000" Y="254.9000"/>
    <Corner X="107.0000" Y="254.9000"/>
    <Corner X="107.0000" Y="255.1000"/>
    <Corner X="98.0000" Y="255.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="110.0000" Y="254.9000"/>
    <Corner X="119.0000" Y="254.9000"/>
    <Corner X="119.0000" Y="255.1000"/>
    <Corner X="110.0000" Y="255.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="122.0000" Y="254.9000"/>
    <Corner X="131.0000" Y="254.9000"/>
    <Corner X="131.0000" Y="255.1000"/>
    <Corner X="122.0000" Y="255.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="134.0000" Y="254.9000"/>
    <Corner X="143.0000" Y="254.9000"/>
    <Corner X="143.0000" Y="255.1000"/>
    <Corner X="134.0000" Y="255.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="146.0000" Y="254.9000"/>
    <Corner X="155.0000" Y="254.9000"/>
    <Corner X="155.0000" Y="255.1000"/>
    <Corner X="146.0000" Y="255.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="158.0000" Y="254.9000"/>
    <Corner X="167.0000" Y="254.9000"/>
    <Corner X="167.0000" Y="255.1000"/>
    <Corner X="158.0000" Y="255.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="170.0000" Y="254.9000"/>
    <Corner X="179.0000" Y="254.9000"/>
    <Corner X="179.0000" Y="255.1000"/>
    <Corner X="170.0000" Y="255.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="182.0000" Y="254.9000"/>
    <Corner X="191.0000" Y="254.9000"/>
    <Corner X="191.0000" Y="255.1000"/>
    <Corner X="182.0000" Y="255.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="194.0000" Y="254.9000"/>
    <Corner X="203.0000" Y="254.9000"/>
    <Corner X="203.0000" Y="255.1000"/>
    <Corner X="194.0000" Y="255.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="206.0000" Y="254.9000"/>
    <Corner X="215.0000" Y="254.9000"/>
    <Corner X="215.0000" Y="255.1000"/>
    <Corner X="206.0000" Y="255.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="218.0000" Y="254.9000"/>
    <Corner X="227.0000" Y="254.9000"/>
    <Corner X="227.0000" Y="255.1000"/>
    <Corner X="218.0000" Y="255.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="230.0000" Y="254.9000"/>
    <Corner X="239.0000" Y="254.9000"/>
    <Corner X="239.0000" Y="255.1000"/>
    <Corner X="230.0000" Y="255.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="242.0000" Y="254.9000"/>
    <Corner X="251.0000" Y="254.9000"/>
    <Corner X="251.0000" Y="255.1000"/>
    <Corner X="242.0000" Y="255.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="254.0000" Y="254.9000"/>
    <Corner X="263.0000" Y="254.9000"/>
    <Corner X="263.0000" Y="255.1000"/>
    <Corner X="254.0000" Y="255.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="266.0000" Y="254.9000"/>
    <Corner X="275.0000" Y="254.9000"/>
    <Corner X="275.0000" Y="255.1000"/>
    <Corner X="266.0000" Y="255.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="278.0000" Y="254.9000"/>
    <Corner X="287.0000" Y="254.9000"/>
    <Corner X="287.0000" Y="255.1000"/>
    <Corner X="278.0000" Y="255.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="290.0000" Y="254.9000"/>
    <Corner X="299.0000" Y="254.9000"/>
    <Corner X="299.0000" Y="255.1000"/>
    <Corner X="290.0000" Y="255.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="302.0000" Y="254.9000"/>
    <Corner X="311.0000" Y="254.9000"/>
    <Corner X="311.0000" Y="255.1000"/>
    <Corner X="302.0000" Y="255.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="314.0000" Y="254.9000"/>
    <Corner X="323.0000" Y="254.9000"/>
    <Corner X="323.0000" Y="255.1000"/>
    <Corner X="314.0000" Y="255.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="326.0000" Y="254.9000"/>
    <Corner X="335.0000" Y="254.9000"/>
    <Corner X="335.0000" Y="255.1000"/>
    <Corner X="326.0000" Y="255.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="338.0000" Y="254.9000"/>
    <Corner X="347.0000" Y="254.9000"/>
    <Corner X="347.0000" Y="255.1000"/>
    <Corner X="338.0000" Y="255.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="350.0000" Y="254.9000"/>
    <Corner X="359.0000" Y="254.9000"/>
    <Corner X="359.0000" Y="255.1000"/>
    <Corner X="350.0000" Y="255.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="362.0000" Y="254.9000"/>
    <Corner X="371.0000" Y="254.9000"/>
    <Corner X="371.0000" Y="255.1000"/>
    <Corner X="362.0000" Y="255.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="374.0000" Y="254.9000"/>
    <Corner X="383.0000" Y="254.9000"/>
    <Corner X="383.0000" Y="255.1000"/>
    <Corner X="374.0000" Y="255.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="386.0000" Y="254.9000"/>
    <Corner X="395.0000" Y="254.9000"/>
    <Corner X="395.0000" Y="255.1000"/>
    <Corner X="386.0000" Y="255.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="398.0000" Y="254.9000"/>
    <Corner X="407.0000" Y="254.9000"/>
    <Corner X="407.0000" Y="255.1000"/>
    <Corner X="398.0000" Y="255.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="410.0000" Y="254.9000"/>
    <Corner X="419.0000" Y="254.9000"/>
    <Corner X="419.0000" Y="255.1000"/>
    <Corner X="410.0000" Y="255.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="422.0000" Y="254.9000"/>
    <Corner X="431.0000" Y="254.9000"/>
    <Corner X="431.0000" Y="255.1000"/>
    <Corner X="422.0000" Y="255.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="434.0000" Y="254.9000"/>
    <Corner X="443.0000" Y="254.9000"/>
    <Corner X="443.0000" Y="255.1000"/>
    <Corner X="434.0000" Y="255.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="446.0000" Y="254.9000"/>
    <Corner X="455.0000" Y="254.9000"/>
    <Corner X="455.0000" Y="255.1000"/>
    <Corner X="446.0000" Y="255.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="458.0000" Y="254.9000"/>
    <Corner X="467.0000" Y="254.9000"/>
    <Corner X="467.0000" Y="255.1000"/>
    <Corner X="458.0000" Y="255.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="470.0000" Y="254.9000"/>
    <Corner X="479.0000" Y="254.9000"/>
    <Corner X="479.0000" Y="255.1000"/>
    <Corner X="470.0000" Y="255.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="482.0000" Y="254.9000"/>
    <Corner X="491.0000" Y="254.9000"/>
    <Corner X="491.0000" Y="255.1000"/>
    <Corner X="482.0000" Y="255.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="494.0000" Y="254.9000"/>
    <Corner X="503.0000" Y="254.9000"/>
    <Corner X="503.0000" Y="255.1000"/>
    <Corner X="494.0000" Y="255.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="506.0000" Y="254.9000"/>
    <Corner X="515.0000" Y="254.9000"/>
    <Corner X="515.0000" Y="255.1000"/>
    <Corner X="506.0000" Y="255.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="518.0000" Y="254.9000"/>
    <Corner X="527.0000" Y="254.9000"/>
    <Corner X="527.0000" Y="255.1000"/>
    <Corner X="518.0000" Y="255.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="530.0000" Y="254.9000"/>
    <Corner X="539.0000" Y="254.9000"/>
    <Corner X="539.0000" Y="255.1000"/>
    <Corner X="530.0000" Y="255.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="542.0000" Y="254.9000"/>
    <Corner X="551.0000" Y="254.9000"/>
    <Corner X="551.0000" Y="255.1000"/>
    <Corner X="542.0000" Y="255.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="554.0000" Y="254.9000"/>
    <Corner X="563.0000" Y="254.9000"/>
    <Corner X="563.0000" Y="255.1000"/>
    <Corner X="554.0000" Y="255.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="566.0000" Y="254.9000"/>
    <Corner X="575.0000" Y="254.9000"/>
    <Corner X="575.0000" Y="255.1000"/>
    <Corner X="566.0000" Y="255.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="578.0000" Y="254.9000"/>
    <Corner X="587.0000" Y="254.9000"/>
    <Corner X="587.0000" Y="255.1000"/>
    <Corner X="578.0000" Y="255.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="590.0000" Y="254.9000"/>
    <Corner X="599.0000" Y="254.9000"/>
    <Corner X="599.0000" Y="255.1000"/>
    <Corner X="590.0000" Y="255.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="602.0000" Y="254.9000"/>
    <Corner X="611.0000" Y="254.9000"/>
    <Corner X="611.0000" Y="255.1000"/>
    <Corner X="602.0000" Y="255.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="614.0000" Y="254.9000"/>
    <Corner X="623.0000" Y="254.9000"/>
    <Corner X="623.0000" Y="255.1000"/>
    <Corner X="614.0000" Y="255.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="626.0000" Y="254.9000"/>
    <Corner X="635.0000" Y="254.9000"/>
    <Corner X="635.0000" Y="255.1000"/>
    <Corner X="626.0000" Y="255.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="254.9000" Y="2.0000"/>
    <Corner X="255.1000" Y="2.0000"/>
    <Corner X="255.1000" Y="11.0000"/>
    <Corner X="254.9000" Y="11.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="254.9000" Y="14.0000"/>
    <Corner X="255.1000" Y="14.0000"/>
    <Corner X="255.1000" Y="23.0000"/>
    <Corner X="254.9000" Y="23.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="254.9000" Y="26.0000"/>
    <Corner X="255.1000" Y="26.0000"/>
    <Corner X="255.1000" Y="35.0000"/>
    <Corner X="254.9000" Y="35.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="254.9000" Y="38.0000"/>
    <Corner X="255.1000" Y="38.0000"/>
    <Corner X="255.1000" Y="47.0000"/>
    <Corner X="254.9000" Y="47.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="254.9000" Y="62.0000"/>
    <Corner X="255.1000" Y="62.0000"/>
    <Corner X="255.1000" Y="71.0000"/>
    <Corner X="254.9000" Y="71.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="254.9000" Y="74.0000"/>
    <Corner X="255.1000" Y="74.0000"/>
    <Corner X="255.1000" Y="83.0000"/>
    <Corner X="254.9000" Y="83.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="254.9000" Y="86.0000"/>
    <Corner X="255.1000" Y="86.0000"/>
    <Corner X="255.1000" Y="95.0000"/>
    <Corner X="254.9000" Y="95.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="254.9000" Y="110.0000"/>
    <Corner X="255.1000" Y="110.0000"/>
    <Corner X="255.1000" Y="119.0000"/>
    <Corner X="254.9000" Y="119.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="254.9000" Y="122.0000"/>
    <Corner X="255.1000" Y="122.0000"/>
    <Corner X="255.1000" Y="131.0000"/>
    <Corner X="254.9000" Y="131.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="254.9000" Y="134.0000"/>
    <Corner X="255.1000" Y="134.0000"/>
    <Corner X="255.1000" Y="143.0000"/>
    <Corner X="254.9000" Y="143.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="254.9000" Y="158.0000"/>
    <Corner X="255.1000" Y="158.0000"/>
    <Corner X="255.1000" Y="167.0000"/>
    <Corner X="254.9000" Y="167.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="254.9000" Y="170.0000"/>
    <Corner X="255.1000" Y="170.0000"/>
    <Corner X="255.1000" Y="179.0000"/>
    <Corner X="254.9000" Y="179.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="254.9000" Y="182.0000"/>
    <Corner X="255.1000" Y="182.0000"/>
    <Corner X="255.1000" Y="191.0000"/>
    <Corner X="254.9000" Y="191.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="254.9000" Y="194.0000"/>
    <Corner X="255.1000" Y="194.0000"/>
    <Corner X="255.1000" Y="203.0000"/>
    <Corner X="254.9000" Y="203.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="254.9000" Y="206.0000"/>
    <Corner X="255.1000" Y="206.0000"/>
    <Corner X="255.1000" Y="215.0000"/>
    <Corner X="254.9000" Y="215.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="254.9000" Y="218.0000"/>
    <Corner X="255.1000" Y="218.0000"/>
    <Corner X="255.1000" Y="227.0000"/>
    <Corner X="254.9000" Y="227.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="254.9000" Y="230.0000"/>
    <Corner X="255.1000" Y="230.0000"/>
    <Corner X="255.1000" Y="239.0000"/>
    <Corner X="254.9000" Y="239.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="254.9000" Y="242.0000"/>
    <Corner X="255.1000" Y="242.0000"/>
    <Corner X="255.1000" Y="251.0000"/>
    <Corner X="254.9000" Y="251.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="254.9000" Y="266.0000"/>
    <Corner X="255.1000" Y="266.0000"/>
    <Corner X="255.1000" Y="275.0000"/>
    <Corner X="254.9000" Y="275.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="254.9000" Y="278.0000"/>
    <Corner X="255.1000" Y="278.0000"/>
    <Corner X="255.1000" Y="287.0000"/>
    <Corner X="254.9000" Y="287.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="254.9000" Y="290.0000"/>
    <Corner X="255.1000" Y="290.0000"/>
    <Corner X="255.1000" Y="299.0000"/>
    <Corner X="254.9000" Y="299.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="254.9000" Y="314.0000"/>
    <Corner X="255.1000" Y="314.0000"/>
    <Corner X="255.1000" Y="323.0000"/>
    <Corner X="254.9000" Y="323.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="254.9000" Y="326.0000"/>
    <Corner X="255.1000" Y="326.0000"/>
    <Corner X="255.1000" Y="335.0000"/>
    <Corner X="254.9000" Y="335.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="254.9000" Y="338.0000"/>
    <Corner X="255.1000" Y="338.0000"/>
    <Corner X="255.1000" Y="347.0000"/>
    <Corner X="254.9000" Y="347.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="254.9000" Y="362.0000"/>
    <Corner X="255.1000" Y="362.0000"/>
    <Corner X="255.1000" Y="371.0000"/>
    <Corner X="254.9000" Y="371.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="254.9000" Y="374.0000"/>
    <Corner X="255.1000" Y="374.0000"/>
    <Corner X="255.1000" Y="383.0000"/>
    <Corner X="254.9000" Y="383.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="254.9000" Y="386.0000"/>
    <Corner X="255.1000" Y="386.0000"/>
    <Corner X="255.1000" Y="395.0000"/>
    <Corner X="254.9000" Y="395.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="254.9000" Y="410.0000"/>
    <Corner X="255.1000" Y="410.0000"/>
    <Corner X="255.1000" Y="419.0000"/>
    <Corner X="254.9000" Y="419.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="254.9000" Y="422.0000"/>
    <Corner X="255.1000" Y="422.0000"/>
    <Corner X="255.1000" Y="431.0000"/>
    <Corner X="254.9000" Y="431.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="254.9000" Y="434.0000"/>
    <Corner X="255.1000" Y="434.0000"/>
    <Corner X="255.1000" Y="443.0000"/>
    <Corner X="254.9000" Y="443.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="254.9000" Y="458.0000"/>
    <Corner X="255.1000" Y="458.0000"/>
    <Corner X="255.1000" Y="467.0000"/>
    <Corner X="254.9000" Y="467.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="254.9000" Y="470.0000"/>
    <Corner X="255.1000" Y="470.0000"/>
    <Corner X="255.1000" Y="479.0000"/>
    <Corner X="254.9000" Y="479.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="254.9000" Y="482.0000"/>
    <Corner X="255.1000" Y="482.0000"/>
    <Corner X="255.1000" Y="491.0000"/>
    <Corner X="254.9000" Y="491.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="254.9000" Y="494.0000"/>
    <Corner X="255.1000" Y="494.0000"/>
    <Corner X="255.1000" Y="503.0000"/>
    <Corner X="254.9000" Y="503.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="254.9000" Y="506.0000"/>
    <Corner X="255.1000" Y="506.0000"/>
    <Corner X="255.1000" Y="515.0000"/>
    <Corner X="254.9000" Y="515.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="254.9000" Y="518.0000"/>
    <Corner X="255.1000" Y="518.0000"/>
    <Corner X="255.1000" Y="527.0000"/>
    <Corner X="254.9000" Y="527.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="254.9000" Y="530.0000"/>
    <Corner X="255.1000" Y="530.0000"/>
    <Corner X="255.1000" Y="539.0000"/>
    <Corner X="254.9000" Y="539.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="254.9000" Y="542.0000"/>
    <Corner X="255.1000" Y="542.0000"/>
    <Corner X="255.1000" Y="551.0000"/>
    <Corner X="254.9000" Y="551.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="254.9000" Y="566.0000"/>
    <Corner X="255.1000" Y="566.0000"/>
    <Corner X="255.1000" Y="575.0000"/>
    <Corner X="254.9000" Y="575.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="254.9000" Y="578.0000"/>
    <Corner X="255.1000" Y="578.0000"/>
    <Corner X="255.1000" Y="587.0000"/>
    <Corner X="254.9000" Y="587.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="254.9000" Y="590.0000"/>
    <Corner X="255.1000" Y="590.0000"/>
    <Corner X="255.1000" Y="599.0000"/>
    <Corner X="254.9000" Y="599.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="254.9000" Y="602.0000"/>
    <Corner X="255.1000" Y="602.0000"/>
    <Corner X="255.1000" Y="611.0000"/>
    <Corner X="254.9000" Y="611.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="254.9000" Y="614.0000"/>
    <Corner X="255.1000" Y="614.0000"/>
    <Corner X="255.1000" Y="623.0000"/>
    <Corner X="254.9000" Y="623.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="254.9000" Y="626.0000"/>
    <Corner X="255.1000" Y="626.0000"/>
    <Corner X="255.1000" Y="635.0000"/>
    <Corner X="254.9000" Y="635.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="2.0000" Y="304.9000"/>
    <Corner X="11.0000" Y="304.9000"/>
    <Corner X="11.0000" Y="305.1000"/>
    <Corner X="2.0000" Y="305.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="14.0000" Y="304.9000"/>
    <Corner X="23.0000" Y="304.9000"/>
    <Corner X="23.0000" Y="305.1000"/>
    <Corner X="14.0000" Y="305.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="26.0000" Y="304.9000"/>
    <Corner X="35.0000" Y="304.9000"/>
    <Corner X="35.0000" Y="305.1000"/>
    <Corner X="26.0000" Y="305.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="38.0000" Y="304.9000"/>
    <Corner X="47.0000" Y="304.9000"/>
    <Corner X="47.0000" Y="305.1000"/>
    <Corner X="38.0000" Y="305.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="50.0000" Y="304.9000"/>
    <Corner X="59.0000" Y="304.9000"/>
    <Corner X="59.0000" Y="305.1000"/>
    <Corner X="50.0000" Y="305.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="62.0000" Y="304.9000"/>
    <Corner X="71.0000" Y="304.9000"/>
    <Corner X="71.0000" Y="305.1000"/>
    <Corner X="62.0000" Y="305.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="74.0000" Y="304.9000"/>
    <Corner X="83.0000" Y="304.9000"/>
    <Corner X="83.0000" Y="305.1000"/>
    <Corner X="74.0000" Y="305.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="86.0000" Y="304.9000"/>
    <Corner X="95.0000" Y="304.9000"/>
    <Corner X="95.0000" Y="305.1000"/>
    <Corner X="86.0000" Y="305.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="98.0000" Y="304.9000"/>
    <Corner X="107.0000" Y="304.9000"/>
    <Corner X="107.0000" Y="305.1000"/>
    <Corner X="98.0000" Y="305.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="110.0000" Y="304.9000"/>
    <Corner X="119.0000" Y="304.9000"/>
    <Corner X="119.0000" Y="305.1000"/>
    <Corner X="110.0000" Y="305.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="122.0000" Y="304.9000"/>
    <Corner X="131.0000" Y="304.9000"/>
    <Corner X="131.0000" Y="305.1000"/>
    <Corner X="122.0000" Y="305.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="134.0000" Y="304.9000"/>
    <Corner X="143.0000" Y="304.9000"/>
    <Corner X="143.0000" Y="305.1000"/>
    <Corner X="134.0000" Y="305.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="146.0000" Y="304.9000"/>
    <Corner X="155.0000" Y="304.9000"/>
    <Corner X="155.0000" Y="305.1000"/>
    <Corner X="146.0000" Y="305.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="158.0000" Y="304.9000"/>
    <Corner X="167.0000" Y="304.9000"/>
    <Corner X="167.0000" Y="305.1000"/>
    <Corner X="158.0000" Y="305.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="170.0000" Y="304.9000"/>
    <Corner X="179.0000" Y="304.9000"/>
    <Corner X="179.0000" Y="305.1000"/>
    <Corner X="170.0000" Y="305.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="182.0000" Y="304.9000"/>
    <Corner X="191.0000" Y="304.9000"/>
    <Corner X="191.0000" Y="305.1000"/>
    <Corner X="182.0000" Y="305.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="194.0000" Y="304.9000"/>
    <Corner X="203.0000" Y="304.9000"/>
    <Corner X="203.0000" Y="305.1000"/>
    <Corner X="194.0000" Y="305.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="206.0000" Y="304.9000"/>
    <Corner X="215.0000" Y="304.9000"/>
    <Corner X="215.0000" Y="305.1000"/>
    <Corner X="206.0000" Y="305.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="218.0000" Y="304.9000"/>
    <Corner X="227.0000" Y="304.9000"/>
    <Corner X="227.0000" Y="305.1000"/>
    <Corner X="218.0000" Y="305.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="230.0000" Y="304.9000"/>
    <Corner X="239.0000" Y="304.9000"/>
    <Corner X="239.0000" Y="305.1000"/>
    <Corner X="230.0000" Y="305.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="242.0000" Y="304.9000"/>
    <Corner X="251.0000" Y="304.9000"/>
    <Corner X="251.0000" Y="305.1000"/>
    <Corner X="242.0000" Y="305.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="254.0000" Y="304.9000"/>
    <Corner X="263.0000" Y="304.9000"/>
    <Corner X="263.0000" Y="305.1000"/>
    <Corner X="254.0000" Y="305.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="266.0000" Y="304.9000"/>
    <Corner X="275.0000" Y="304.9000"/>
    <Corner X="275.0000" Y="305.1000"/>
    <Corner X="266.0000" Y="305.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="278.0000" Y="304.9000"/>
    <Corner X="287.0000" Y="304.9000"/>
    <Corner X="287.0000" Y="305.1000"/>
    <Corner X="278.0000" Y="305.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="290.0000" Y="304.9000"/>
    <Corner X="299.0000" Y="304.9000"/>
    <Corner X="299.0000" Y="305.1000"/>
    <Corner X="290.0000" Y="305.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="302.0000" Y="304.9000"/>
    <Corner X="311.0000" Y="304.9000"/>
    <Corner X="311.0000" Y="305.1000"/>
    <Corner X="302.0000" Y="305.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="314.0000" Y="304.9000"/>
    <Corner X="323.0000" Y="304.9000"/>
    <Corner X="323.0000" Y="305.1000"/>
    <Corner X="314.0000" Y="305.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="326.0000" Y="304.9000"/>
    <Corner X="335.0000" Y="304.9000"/>
    <Corner X="335.0000" Y="305.1000"/>
    <Corner X="326.0000" Y="305.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="338.0000" Y="304.9000"/>
    <Corner X="347.0000" Y="304.9000"/>
    <Corner X="347.0000" Y="305.1000"/>
    <Corner X="338.0000" Y="305.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="350.0000" Y="304.9000"/>
    <Corner X="359.0000" Y="304.9000"/>
    <Corner X="359.0000" Y="305.1000"/>
    <Corner X="350.0000" Y="305.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="362.0000" Y="304.9000"/>
    <Corner X="371.0000" Y="304.9000"/>
    <Corner X="371.0000" Y="305.1000"/>
    <Corner X="362.0000" Y="305.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="374.0000" Y="304.9000"/>
    <Corner X="383.0000" Y="304.9000"/>
    <Corner X="383.0000" Y="305.1000"/>
    <Corner X="374.0000" Y="305.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="386.0000" Y="304.9000"/>
    <Corner X="395.0000" Y="304.9000"/>
    <Corner X="395.0000" Y="305.1000"/>
    <Corner X="386.0000" Y="305.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="398.0000" Y="304.9000"/>
    <Corner X="407.0000" Y="304.9000"/>
    <Corner X="407.0000" Y="305.1000"/>
    <Corner X="398.0000" Y="305.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="410.0000" Y="304.9000"/>
    <Corner X="419.0000" Y="304.9000"/>
    <Corner X="419.0000" Y="305.1000"/>
    <Corner X="410.0000" Y="305.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="422.0000" Y="304.9000"/>
    <Corner X="431.0000" Y="304.9000"/>
    <Corner X="431.0000" Y="305.1000"/>
    <Corner X="422.0000" Y="305.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="434.0000" Y="304.9000"/>
    <Corner X="443.0000" Y="304.9000"/>
    <Corner X="443.0000" Y="305.1000"/>
    <Corner X="434.0000" Y="305.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="446.0000" Y="304.9000"/>
    <Corner X="455.0000" Y="304.9000"/>
    <Corner X="455.0000" Y="305.1000"/>
    <Corner X="446.0000" Y="305.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="458.0000" Y="304.9000"/>
    <Corner X="467.0000" Y="304.9000"/>
    <Corner X="467.0000" Y="305.1000"/>
    <Corner X="458.0000" Y="305.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="470.0000" Y="304.9000"/>
    <Corner X="479.0000" Y="304.9000"/>
    <Corner X="479.0000" Y="305.1000"/>
    <Corner X="470.0000" Y="305.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="482.0000" Y="304.9000"/>
    <Corner X="491.0000" Y="304.9000"/>
    <Corner X="491.0000" Y="305.1000"/>
    <Corner X="482.0000" Y="305.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="494.0000" Y="304.9000"/>
    <Corner X="503.0000" Y="304.9000"/>
    <Corner X="503.0000" Y="305.1000"/>
    <Corner X="494.0000" Y="305.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="506.0000" Y="304.9000"/>
    <Corner X="515.0000" Y="304.9000"/>
    <Corner X="515.0000" Y="305.1000"/>
    <Corner X="506.0000" Y="305.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="518.0000" Y="304.9000"/>
    <Corner X="527.0000" Y="304.9000"/>
    <Corner X="527.0000" Y="305.1000"/>
    <Corner X="518.0000" Y="305.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="530.0000" Y="304.9000"/>
    <Corner X="539.0000" Y="304.9000"/>
    <Corner X="539.0000" Y="305.1000"/>
    <Corner X="530.0000" Y="305.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="542.0000" Y="304.9000"/>
    <Corner X="551.0000" Y="304.9000"/>
    <Corner X="551.0000" Y="305.1000"/>
    <Corner X="542.0000" Y="305.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="554.0000" Y="304.9000"/>
    <Corner X="563.0000" Y="304.9000"/>
    <Corner X="563.0000" Y="305.1000"/>
    <Corner X="554.0000" Y="305.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="566.0000" Y="304.9000"/>
    <Corner X="575.0000" Y="304.9000"/>
    <Corner X="575.0000" Y="305.1000"/>
    <Corner X="566.0000" Y="305.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="578.0000" Y="304.9000"/>
    <Corner X="587.0000" Y="304.9000"/>
    <Corner X="587.0000" Y="305.1000"/>
    <Corner X="578.0000" Y="305.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="590.0000" Y="304.9000"/>
    <Corner X="599.0000" Y="304.9000"/>
    <Corner X="599.0000" Y="305.1000"/>
    <Corner X="590.0000" Y="305.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="602.0000" Y="304.9000"/>
    <Corner X="611.0000" Y="304.9000"/>
    <Corner X="611.0000" Y="305.1000"/>
    <Corner X="602.0000" Y="305.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="614.0000" Y="304.9000"/>
    <Corner X="623.0000" Y="304.9000"/>
    <Corner X="623.0000" Y="305.1000"/>
    <Corner X="614.0000" Y="305.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="626.0000" Y="304.9000"/>
    <Corner X="635.0000" Y="304.9000"/>
    <Corner X="635.0000" Y="305.1000"/>
    <Corner X="626.0000" Y="305.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="304.9000" Y="2.0000"/>
    <Corner X="305.1000" Y="2.0000"/>
    <Corner X="305.1000" Y="11.0000"/>
    <Corner X="304.9000" Y="11.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="304.9000" Y="14.0000"/>
    <Corner X="305.1000" Y="14.0000"/>
    <Corner X="305.1000" Y="23.0000"/>
    <Corner X="304.9000" Y="23.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="304.9000" Y="26.0000"/>
    <Corner X="305.1000" Y="26.0000"/>
    <Corner X="305.1000" Y="35.0000"/>
    <Corner X="304.9000" Y="35.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="304.9000" Y="38.0000"/>
    <Corner X="305.1000" Y="38.0000"/>
    <Corner X="305.1000" Y="47.0000"/>
    <Corner X="304.9000" Y="47.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="304.9000" Y="62.0000"/>
    <Corner X="305.1000" Y="62.0000"/>
    <Corner X="305.1000" Y="71.0000"/>
    <Corner X="304.9000" Y="71.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="304.9000" Y="74.0000"/>
    <Corner X="305.1000" Y="74.0000"/>
    <Corner X="305.1000" Y="83.0000"/>
    <Corner X="304.9000" Y="83.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="304.9000" Y="86.0000"/>
    <Corner X="305.1000" Y="86.0000"/>
    <Corner X="305.1000" Y="95.0000"/>
    <Corner X="304.9000" Y="95.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="304.9000" Y="110.0000"/>
    <Corner X="305.1000" Y="110.0000"/>
    <Corner X="305.1000" Y="119.0000"/>
    <Corner X="304.9000" Y="119.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="304.9000" Y="122.0000"/>
    <Corner X="305.1000" Y="122.0000"/>
    <Corner X="305.1000" Y="131.0000"/>
    <Corner X="304.9000" Y="131.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="304.9000" Y="134.0000"/>
    <Corner X="305.1000" Y="134.0000"/>
    <Corner X="305.1000" Y="143.0000"/>
    <Corner X="304.9000" Y="143.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="304.9000" Y="158.0000"/>
    <Corner X="305.1000" Y="158.0000"/>
    <Corner X="305.1000" Y="167.0000"/>
    <Corner X="304.9000" Y="167.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="304.9000" Y="170.0000"/>
    <Corner X="305.1000" Y="170.0000"/>
    <Corner X="305.1000" Y="179.0000"/>
    <Corner X="304.9000" Y="179.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="304.9000" Y="182.0000"/>
    <Corner X="305.1000" Y="182.0000"/>
    <Corner X="305.1000" Y="191.0000"/>
    <Corner X="304.9000" Y="191.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="304.9000" Y="194.0000"/>
    <Corner X="305.1000" Y="194.0000"/>
    <Corner X="305.1000" Y="203.0000"/>
    <Corner X="304.9000" Y="203.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="304.9000" Y="206.0000"/>
    <Corner X="305.1000" Y="206.0000"/>
    <Corner X="305.1000" Y="215.0000"/>
    <Corner X="304.9000" Y="215.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="304.9000" Y="218.0000"/>
    <Corner X="305.1000" Y="218.0000"/>
    <Corner X="305.1000" Y="227.0000"/>
    <Corner X="304.9000" Y="227.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="304.9000" Y="230.0000"/>
    <Corner X="305.1000" Y="230.0000"/>
    <Corner X="305.1000" Y="239.0000"/>
    <Corner X="304.9000" Y="239.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="304.9000" Y="242.0000"/>
    <Corner X="305.1000" Y="242.0000"/>
    <Corner X="305.1000" Y="251.0000"/>
    <Corner X="304.9000" Y="251.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="304.9000" Y="266.0000"/>
    <Corner X="305.1000" Y="266.0000"/>
    <Corner X="305.1000" Y="275.0000"/>
    <Corner X="304.9000" Y="275.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="304.9000" Y="278.0000"/>
    <Corner X="305.1000" Y="278.0000"/>
    <Corner X="305.1000" Y="287.0000"/>
    <Corner X="304.9000" Y="287.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="304.9000" Y="290.0000"/>
    <Corner X="305.1000" Y="290.0000"/>
    <Corner X="305.1000" Y="299.0000"/>
    <Corner X="304.9000" Y="299.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="304.9000" Y="314.0000"/>
    <Corner X="305.1000" Y="314.0000"/>
    <Corner X="305.1000" Y="323.0000"/>
    <Corner X="304.9000" Y="323.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="304.9000" Y="326.0000"/>
    <Corner X="305.1000" Y="326.0000"/>
    <Corner X="305.1000" Y="335.0000"/>
    <Corner X="304.9000" Y="335.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="304.9000" Y="338.0000"/>
    <Corner X="305.1000" Y="338.0000"/>
    <Corner X="305.1000" Y="347.0000"/>
    <Corner X="304.9000" Y="347.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="304.9000" Y="362.0000"/>
    <Corner X="305.1000" Y="362.0000"/>
    <Corner X="305.1000" Y="371.0000"/>
    <Corner X="304.9000" Y="371.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="304.9000" Y="374.0000"/>
    <Corner X="305.1000" Y="374.0000"/>
    <Corner X="305.1000" Y="383.0000"/>
    <Corner X="304.9000" Y="383.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="304.9000" Y="386.0000"/>
    <Corner X="305.1000" Y="386.0000"/>
    <Corner X="305.1000" Y="395.0000"/>
    <Corner X="304.9000" Y="395.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="304.9000" Y="410.0000"/>
    <Corner X="305.1000" Y="410.0000"/>
    <Corner X="305.1000" Y="419.0000"/>
    <Corner X="304.9000" Y="419.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="304.9000" Y="422.0000"/>
    <Corner X="305.1000" Y="422.0000"/>
    <Corner X="305.1000" Y="431.0000"/>
    <Corner X="304.9000" Y="431.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="304.9000" Y="434.0000"/>
    <Corner X="305.1000" Y="434.0000"/>
    <Corner X="305.1000" Y="443.0000"/>
    <Corner X="304.9000" Y="443.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="304.9000" Y="458.0000"/>
    <Corner X="305.1000" Y="458.0000"/>
    <Corner X="305.1000" Y="467.0000"/>
    <Corner X="304.9000" Y="467.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="304.9000" Y="470.0000"/>
    <Corner X="305.1000" Y="470.0000"/>
    <Corner X="305.1000" Y="479.0000"/>
    <Corner X="304.9000" Y="479.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="304.9000" Y="482.0000"/>
    <Corner X="305.1000" Y="482.0000"/>
    <Corner X="305.1000" Y="491.0000"/>
    <Corner X="304.9000" Y="491.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="304.9000" Y="494.0000"/>
    <Corner X="305.1000" Y="494.0000"/>
    <Corner X="305.1000" Y="503.0000"/>
    <Corner X="304.9000" Y="503.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="304.9000" Y="506.0000"/>
    <Corner X="305.1000" Y="506.0000"/>
    <Corner X="305.1000" Y="515.0000"/>
    <Corner X="304.9000" Y="515.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="304.9000" Y="518.0000"/>
    <Corner X="305.1000" Y="518.0000"/>
    <Corner X="305.1000" Y="527.0000"/>
    <Corner X="304.9000" Y="527.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="304.9000" Y="530.0000"/>
    <Corner X="305.1000" Y="530.0000"/>
    <Corner X="305.1000" Y="539.0000"/>
    <Corner X="304.9000" Y="539.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="304.9000" Y="542.0000"/>
    <Corner X="305.1000" Y="542.0000"/>
    <Corner X="305.1000" Y="551.0000"/>
    <Corner X="304.9000" Y="551.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="304.9000" Y="566.0000"/>
    <Corner X="305.1000" Y="566.0000"/>
    <Corner X="305.1000" Y="575.0000"/>
    <Corner X="304.9000" Y="575.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="304.9000" Y="578.0000"/>
    <Corner X="305.1000" Y="578.0000"/>
    <Corner X="305.1000" Y="587.0000"/>
    <Corner X="304.9000" Y="587.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="304.9000" Y="590.0000"/>
    <Corner X="305.1000" Y="590.0000"/>
    <Corner X="305.1000" Y="599.0000"/>
    <Corner X="304.9000" Y="599.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="304.9000" Y="602.0000"/>
    <Corner X="305.1000" Y="602.0000"/>
    <Corner X="305.1000" Y="611.0000"/>
    <Corner X="304.9000" Y="611.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="304.9000" Y="614.0000"/>
    <Corner X="305.1000" Y="614.0000"/>
    <Corner X="305.1000" Y="623.0000"/>
    <Corner X="304.9000" Y="623.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="304.9000" Y="626.0000"/>
    <Corner X="305.1000" Y="626.0000"/>
    <Corner X="305.1000" Y="635.0000"/>
    <Corner X="304.9000" Y="635.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="2.0000" Y="354.9000"/>
    <Corner X="11.0000" Y="354.9000"/>
    <Corner X="11.0000" Y="355.1000"/>
    <Corner X="2.0000" Y="355.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="14.0000" Y="354.9000"/>
    <Corner X="23.0000" Y="354.9000"/>
    <Corner X="23.0000" Y="355.1000"/>
    <Corner X="14.0000" Y="355.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="26.0000" Y="354.9000"/>
    <Corner X="35.0000" Y="354.9000"/>
    <Corner X="35.0000" Y="355.1000"/>
    <Corner X="26.0000" Y="355.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="38.0000" Y="354.9000"/>
    <Corner X="47.0000" Y="354.9000"/>
    <Corner X="47.0000" Y="355.1000"/>
    <Corner X="38.0000" Y="355.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="50.0000" Y="354.9000"/>
    <Corner X="59.0000" Y="354.9000"/>
    <Corner X="59.0000" Y="355.1000"/>
    <Corner X="50.0000" Y="355.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="62.0000" Y="354.9000"/>
    <Corner X="71.0000" Y="354.9000"/>
    <Corner X="71.0000" Y="355.1000"/>
    <Corner X="62.0000" Y="355.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="74.0000" Y="354.9000"/>
    <Corner X="83.0000" Y="354.9000"/>
    <Corner X="83.0000" Y="355.1000"/>
    <Corner X="74.0000" Y="355.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="86.0000" Y="354.9000"/>
    <Corner X="95.0000" Y="354.9000"/>
    <Corner X="95.0000" Y="355.1000"/>
    <Corner X="86.0000" Y="355.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="98.0000" Y="354.9000"/>
    <Corner X="107.0000" Y="354.9000"/>
    <Corner X="107.0000" Y="355.1000"/>
    <Corner X="98.0000" Y="355.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="110.0000" Y="354.9000"/>
    <Corner X="119.0000" Y="354.9000"/>
    <Corner X="119.0000" Y="355.1000"/>
    <Corner X="110.0000" Y="355.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="122.0000" Y="354.9000"/>
    <Corner X="131.0000" Y="354.9000"/>
    <Corner X="131.0000" Y="355.1000"/>
    <Corner X="122.0000" Y="355.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="134.0000" Y="354.9000"/>
    <Corner X="143.0000" Y="354.9000"/>
    <Corner X="143.0000" Y="355.1000"/>
    <Corner X="134.0000" Y="355.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="146.0000" Y="354.9000"/>
    <Corner X="155.0000" Y="354.9000"/>
    <Corner X="155.0000" Y="355.1000"/>
    <Corner X="146.0000" Y="355.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="158.0000" Y="354.9000"/>
    <Corner X="167.0000" Y="354.9000"/>
    <Corner X="167.0000" Y="355.1000"/>
    <Corner X="158.0000" Y="355.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="170.0000" Y="354.9000"/>
    <Corner X="179.0000" Y="354.9000"/>
    <Corner X="179.0000" Y="355.1000"/>
    <Corner X="170.0000" Y="355.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="182.0000" Y="354.9000"/>
    <Corner X="191.0000" Y="354.9000"/>
    <Corner X="191.0000" Y="355.1000"/>
    <Corner X="182.0000" Y="355.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="194.0000" Y="354.9000"/>
    <Corner X="203.0000" Y="354.9000"/>
    <Corner X="203.0000" Y="355.1000"/>
    <Corner X="194.0000" Y="355.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="206.0000" Y="354.9000"/>
    <Corner X="215.0000" Y="354.9000"/>
    <Corner X="215.0000" Y="355.1000"/>
    <Corner X="206.0000" Y="355.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="218.0000" Y="354.9000"/>
    <Corner X="227.0000" Y="354.9000"/>
    <Corner X="227.0000" Y="355.1000"/>
    <Corner X="218.0000" Y="355.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="230.0000" Y="354.9000"/>
    <Corner X="239.0000" Y="354.9000"/>
    <Corner X="239.0000" Y="355.1000"/>
    <Corner X="230.0000" Y="355.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="242.0000" Y="354.9000"/>
    <Corner X="251.0000" Y="354.9000"/>
    <Corner X="251.0000" Y="355.1000"/>
    <Corner X="242.0000" Y="355.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="254.0000" Y="354.9000"/>
    <Corner X="263.0000" Y="354.9000"/>
    <Corner X="263.0000" Y="355.1000"/>
    <Corner X="254.0000" Y="355.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="266.0000" Y="354.9000"/>
    <Corner X="275.0000" Y="354.9000"/>
    <Corner X="275.0000" Y="355.1000"/>
    <Corner X="266.0000" Y="355.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="278.0000" Y="354.9000"/>
    <Corner X="287.0000" Y="354.9000"/>
    <Corner X="287.0000" Y="355.1000"/>
    <Corner X="278.0000" Y="355.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="290.0000" Y="354.9000"/>
    <Corner X="299.0000" Y="354.9000"/>
    <Corner X="299.0000" Y="355.1000"/>
    <Corner X="290.0000" Y="355.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="302.0000" Y="354.9000"/>
    <Corner X="311.0000" Y="354.9000"/>
    <Corner X="311.0000" Y="355.1000"/>
    <Corner X="302.0000" Y="355.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="314.0000" Y="354.9000"/>
    <Corner X="323.0000" Y="354.9000"/>
    <Corner X="323.0000" Y="355.1000"/>
    <Corner X="314.0000" Y="355.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="326.0000" Y="354.9000"/>
    <Corner X="335.0000" Y="354.9000"/>
    <Corner X="335.0000" Y="355.1000"/>
    <Corner X="326.0000" Y="355.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="338.0000" Y="354.9000"/>
    <Corner X="347.0000" Y="354.9000"/>
    <Corner X="347.0000" Y="355.1000"/>
    <Corner X="338.0000" Y="355.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="350.0000" Y="354.9000"/>
    <Corner X="359.0000" Y="354.9000"/>
    <Corner X="359.0000" Y="355.1000"/>
    <Corner X="350.0000" Y="355.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="362.0000" Y="354.9000"/>
    <Corner X="371.0000" Y="354.9000"/>
    <Corner X="371.0000" Y="355.1000"/>
    <Corner X="362.0000" Y="355.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="374.0000" Y="354.9000"/>
    <Corner X="383.0000" Y="354.9000"/>
    <Corner X="383.0000" Y="355.1000"/>
    <Corner X="374.0000" Y="355.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="386.0000" Y="354.9000"/>
    <Corner X="395.0000" Y="354.9000"/>
    <Corner X="395.0000" Y="355.1000"/>
    <Corner X="386.0000" Y="355.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="398.0000" Y="354.9000"/>
    <Corner X="407.0000" Y="354.9000"/>
    <Corner X="407.0000" Y="355.1000"/>
    <Corner X="398.0000" Y="355.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="410.0000" Y="354.9000"/>
    <Corner X="419.0000" Y="354.9000"/>
    <Corner X="419.0000" Y="355.1000"/>
    <Corner X="410.0000" Y="355.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="422.0000" Y="354.9000"/>
    <Corner X="431.0000" Y="354.9000"/>
    <Corner X="431.0000" Y="355.1000"/>
    <Corner X="422.0000" Y="355.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="434.0000" Y="354.9000"/>
    <Corner X="443.0000" Y="354.9000"/>
    <Corner X="443.0000" Y="355.1000"/>
    <Corner X="434.0000" Y="355.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="446.0000" Y="354.9000"/>
    <Corner X="455.0000" Y="354.9000"/>
    <Corner X="455.0000" Y="355.1000"/>
    <Corner X="446.0000" Y="355.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="458.0000" Y="354.9000"/>
    <Corner X="467.0000" Y="354.9000"/>
    <Corner X="467.0000" Y="355.1000"/>
    <Corner X="458.0000" Y="355.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="470.0000" Y="354.9000"/>
    <Corner X="479.0000" Y="354.9000"/>
    <Corner X="479.0000" Y="355.1000"/>
    <Corner X="470.0000" Y="355.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="482.0000" Y="354.9000"/>
    <Corner X="491.0000" Y="354.9000"/>
    <Corner X="491.0000" Y="355.1000"/>
    <Corner X="482.0000" Y="355.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="494.0000" Y="354.9000"/>
    <Corner X="503.0000" Y="354.9000"/>
    <Corner X="503.0000" Y="355.1000"/>
    <Corner X="494.0000" Y="355.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="506.0000" Y="354.9000"/>
    <Corner X="515.0000" Y="354.9000"/>
    <Corner X="515.0000" Y="355.1000"/>
    <Corner X="506.0000" Y="355.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="518.0000" Y="354.9000"/>
    <Corner X="527.0000" Y="354.9000"/>
    <Corner X="527.0000" Y="355.1000"/>
    <Corner X="518.0000" Y="355.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="530.0000" Y="354.9000"/>
    <Corner X="539.0000" Y="354.9000"/>
    <Corner X="539.0000" Y="355.1000"/>
    <Corner X="530.0000" Y="355.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="542.0000" Y="354.9000"/>
    <Corner X="551.0000" Y="354.9000"/>
    <Corner X="551.0000" Y="355.1000"/>
    <Corner X="542.0000" Y="355.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="554.0000" Y="354.9000"/>
    <Corner X="563.0000" Y="354.9000"/>
    <Corner X="563.0000" Y="355.1000"/>
    <Corner X="554.0000" Y="355.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="566.0000" Y="354.9000"/>
    <Corner X="575.0000" Y="354.9000"/>
    <Corner X="575.0000" Y="355.1000"/>
    <Corner X="566.0000" Y="355.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="578.0000" Y="354.9000"/>
    <Corner X="587.0000" Y="354.9000"/>
    <Corner X="587.0000" Y="355.1000"/>
    <Corner X="578.0000" Y="355.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="590.0000" Y="354.9000"/>
    <Corner X="599.0000" Y="354.9000"/>
    <Corner X="599.0000" Y="355.1000"/>
    <Corner X="590.0000" Y="355.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="602.0000" Y="354.9000"/>
    <Corner X="611.0000" Y="354.9000"/>
    <Corner X="611.0000" Y="355.1000"/>
    <Corner X="602.0000" Y="355.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="614.0000" Y="354.9000"/>
    <Corner X="623.0000" Y="354.9000"/>
    <Corner X="623.0000" Y="355.1000"/>
    <Corner X="614.0000" Y="355.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="626.0000" Y="354.9000"/>
    <Corner X="635.0000" Y="354.9000"/>
    <Corner X="635.0000" Y="355.1000"/>
    <Corner X="626.0000" Y="355.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="354.9000" Y="2.0000"/>
    <Corner X="355.1000" Y="2.0000"/>
    <Corner X="355.1000" Y="11.0000"/>
    <Corner X="354.9000" Y="11.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="354.9000" Y="14.0000"/>
    <Corner X="355.1000" Y="14.0000"/>
    <Corner X="355.1000" Y="23.0000"/>
    <Corner X="354.9000" Y="23.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="354.9000" Y="26.0000"/>
    <Corner X="355.1000" Y="26.0000"/>
    <Corner X="355.1000" Y="35.0000"/>
    <Corner X="354.9000" Y="35.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="354.9000" Y="38.0000"/>
    <Corner X="355.1000" Y="38.0000"/>
    <Corner X="355.1000" Y="47.0000"/>
    <Corner X="354.9000" Y="47.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="354.9000" Y="62.0000"/>
    <Corner X="355.1000" Y="62.0000"/>
    <Corner X="355.1000" Y="71.0000"/>
    <Corner X="354.9000" Y="71.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="354.9000" Y="74.0000"/>
    <Corner X="355.1000" Y="74.0000"/>
    <Corner X="355.1000" Y="83.0000"/>
    <Corner X="354.9000" Y="83.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="354.9000" Y="86.0000"/>
    <Corner X="355.1000" Y="86.0000"/>
    <Corner X="355.1000" Y="95.0000"/>
    <Corner X="354.9000" Y="95.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="354.9000" Y="110.0000"/>
    <Corner X="355.1000" Y="110.0000"/>
    <Corner X="355.1000" Y="119.0000"/>
    <Corner X="354.9000" Y="119.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="354.9000" Y="122.0000"/>
    <Corner X="355.1000" Y="122.0000"/>
    <Corner X="355.1000" Y="131.0000"/>
    <Corner X="354.9000" Y="131.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="354.9000" Y="134.0000"/>
    <Corner X="355.1000" Y="134.0000"/>
    <Corner X="355.1000" Y="143.0000"/>
    <Corner X="354.9000" Y="143.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="354.9000" Y="158.0000"/>
    <Corner X="355.1000" Y="158.0000"/>
    <Corner X="355.1000" Y="167.0000"/>
    <Corner X="354.9000" Y="167.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="354.9000" Y="170.0000"/>
    <Corner X="355.1000" Y="170.0000"/>
    <Corner X="355.1000" Y="179.0000"/>
    <Corner X="354.9000" Y="179.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="354.9000" Y="182.0000"/>
    <Corner X="355.1000" Y="182.0000"/>
    <Corner X="355.1000" Y="191.0000"/>
    <Corner X="354.9000" Y="191.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="354.9000" Y="194.0000"/>
    <Corner X="355.1000" Y="194.0000"/>
    <Corner X="355.1000" Y="203.0000"/>
    <Corner X="354.9000" Y="203.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="354.9000" Y="206.0000"/>
    <Corner X="355.1000" Y="206.0000"/>
    <Corner X="355.1000" Y="215.0000"/>
    <Corner X="354.9000" Y="215.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="354.9000" Y="218.0000"/>
    <Corner X="355.1000" Y="218.0000"/>
    <Corner X="355.1000" Y="227.0000"/>
    <Corner X="354.9000" Y="227.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="354.9000" Y="230.0000"/>
    <Corner X="355.1000" Y="230.0000"/>
    <Corner X="355.1000" Y="239.0000"/>
    <Corner X="354.9000" Y="239.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="354.9000" Y="242.0000"/>
    <Corner X="355.1000" Y="242.0000"/>
    <Corner X="355.1000" Y="251.0000"/>
    <Corner X="354.9000" Y="251.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="354.9000" Y="266.0000"/>
    <Corner X="355.1000" Y="266.0000"/>
    <Corner X="355.1000" Y="275.0000"/>
    <Corner X="354.9000" Y="275.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="354.9000" Y="278.0000"/>
    <Corner X="355.1000" Y="278.0000"/>
    <Corner X="355.1000" Y="287.0000"/>
    <Corner X="354.9000" Y="287.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="354.9000" Y="290.0000"/>
    <Corner X="355.1000" Y="290.0000"/>
    <Corner X="355.1000" Y="299.0000"/>
    <Corner X="354.9000" Y="299.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="354.9000" Y="314.0000"/>
    <Corner X="355.1000" Y="314.0000"/>
    <Corner X="355.1000" Y="323.0000"/>
    <Corner X="354.9000" Y="323.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="354.9000" Y="326.0000"/>
    <Corner X="355.1000" Y="326.0000"/>
    <Corner X="355.1000" Y="335.0000"/>
    <Corner X="354.9000" Y="335.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="354.9000" Y="338.0000"/>
    <Corner X="355.1000" Y="338.0000"/>
    <Corner X="355.1000" Y="347.0000"/>
    <Corner X="354.9000" Y="347.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="354.9000" Y="362.0000"/>
    <Corner X="355.1000" Y="362.0000"/>
    <Corner X="355.1000" Y="371.0000"/>
    <Corner X="354.9000" Y="371.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="354.9000" Y="374.0000"/>
    <Corner X="355.1000" Y="374.0000"/>
    <Corner X="355.1000" Y="383.0000"/>
    <Corner X="354.9000" Y="383.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="354.9000" Y="386.0000"/>
    <Corner X="355.1000" Y="386.0000"/>
    <Corner X="355.1000" Y="395.0000"/>
    <Corner X="354.9000" Y="395.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="354.9000" Y="410.0000"/>
    <Corner X="355.1000" Y="410.0000"/>
    <Corner X="355.1000" Y="419.0000"/>
    <Corner X="354.9000" Y="419.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="354.9000" Y="422.0000"/>
    <Corner X="355.1000" Y="422.0000"/>
    <Corner X="355.1000" Y="431.0000"/>
    <Corner X="354.9000" Y="431.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="354.9000" Y="434.0000"/>
    <Corner X="355.1000" Y="434.0000"/>
    <Corner X="355.1000" Y="443.0000"/>
    <Corner X="354.9000" Y="443.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="354.9000" Y="458.0000"/>
    <Corner X="355.1000" Y="458.0000"/>
    <Corner X="355.1000" Y="467.0000"/>
    <Corner X="354.9000" Y="467.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="354.9000" Y="470.0000"/>
    <Corner X="355.1000" Y="470.0000"/>
    <Corner X="355.1000" Y="479.0000"/>
    <Corner X="354.9000" Y="479.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="354.9000" Y="482.0000"/>
    <Corner X="355.1000" Y="482.0000"/>
    <Corner X="355.1000" Y="491.0000"/>
    <Corner X="354.9000" Y="491.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="354.9000" Y="494.0000"/>
    <Corner X="355.1000" Y="494.0000"/>
    <Corner X="355.1000" Y="503.0000"/>
    <Corner X="354.9000" Y="503.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="354.9000" Y="506.0000"/>
    <Corner X="355.1000" Y="506.0000"/>
    <Corner X="355.1000" Y="515.0000"/>
    <Corner X="354.9000" Y="515.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="354.9000" Y="518.0000"/>
    <Corner X="355.1000" Y="518.0000"/>
    <Corner X="355.1000" Y="527.0000"/>
    <Corner X="354.9000" Y="527.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="354.9000" Y="530.0000"/>
    <Corner X="355.1000" Y="530.0000"/>
    <Corner X="355.1000" Y="539.0000"/>
    <Corner X="354.9000" Y="539.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="354.9000" Y="542.0000"/>
    <Corner X="355.1000" Y="542.0000"/>
    <Corner X="355.1000" Y="551.0000"/>
    <Corner X="354.9000" Y="551.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="354.9000" Y="566.0000"/>
    <Corner X="355.1000" Y="566.0000"/>
    <Corner X="355.1000" Y="575.0000"/>
    <Corner X="354.9000" Y="575.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="354.9000" Y="578.0000"/>
    <Corner X="355.1000" Y="578.0000"/>
    <Corner X="355.1000" Y="587.0000"/>
    <Corner X="354.9000" Y="587.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="354.9000" Y="590.0000"/>
    <Corner X="355.1000" Y="590.0000"/>
    <Corner X="355.1000" Y="599.0000"/>
    <Corner X="354.9000" Y="599.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="354.9000" Y="602.0000"/>
    <Corner X="355.1000" Y="602.0000"/>
    <Corner X="355.1000" Y="611.0000"/>
    <Corner X="354.9000" Y="611.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="354.9000" Y="614.0000"/>
    <Corner X="355.1000" Y="614.0000"/>
    <Corner X="355.1000" Y="623.0000"/>
    <Corner X="354.9000" Y="623.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="354.9000" Y="626.0000"/>
    <Corner X="355.1000" Y="626.0000"/>
    <Corner X="355.1000" Y="635.0000"/>
    <Corner X="354.9000" Y="635.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="2.0000" Y="404.9000"/>
    <Corner X="11.0000" Y="404.9000"/>
    <Corner X="11.0000" Y="405.1000"/>
    <Corner X="2.0000" Y="405.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="14.0000" Y="404.9000"/>
    <Corner X="23.0000" Y="404.9000"/>
    <Corner X="23.0000" Y="405.1000"/>
    <Corner X="14.0000" Y="405.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="26.0000" Y="404.9000"/>
    <Corner X="35.0000" Y="404.9000"/>
    <Corner X="35.0000" Y="405.1000"/>
    <Corner X="26.0000" Y="405.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="38.0000" Y="404.9000"/>
    <Corner X="47.0000" Y="404.9000"/>
    <Corner X="47.0000" Y="405.1000"/>
    <Corner X="38.0000" Y="405.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="50.0000" Y="404.9000"/>
    <Corner X="59.0000" Y="404.9000"/>
    <Corner X="59.0000" Y="405.1000"/>
    <Corner X="50.0000" Y="405.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="62.0000" Y="404.9000"/>
    <Corner X="71.0000" Y="404.9000"/>
    <Corner X="71.0000" Y="405.1000"/>
    <Corner X="62.0000" Y="405.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="74.0000" Y="404.9000"/>
    <Corner X="83.0000" Y="404.9000"/>
    <Corner X="83.0000" Y="405.1000"/>
    <Corner X="74.0000" Y="405.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="86.0000" Y="404.9000"/>
    <Corner X="95.0000" Y="404.9000"/>
    <Corner X="95.0000" Y="405.1000"/>
    <Corner X="86.0000" Y="405.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="98.0000" Y="404.9000"/>
    <Corner X="107.0000" Y="404.9000"/>
    <Corner X="107.0000" Y="405.1000"/>
    <Corner X="98.0000" Y="405.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="110.0000" Y="404.9000"/>
    <Corner X="119.0000" Y="404.9000"/>
    <Corner X="119.0000" Y="405.1000"/>
    <Corner X="110.0000" Y="405.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="122.0000" Y="404.9000"/>
    <Corner X="131.0000" Y="404.9000"/>
    <Corner X="131.0000" Y="405.1000"/>
    <Corner X="122.0000" Y="405.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="134.0000" Y="404.9000"/>
    <Corner X="143.0000" Y="404.9000"/>
    <Corner X="143.0000" Y="405.1000"/>
    <Corner X="134.0000" Y="405.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="146.0000" Y="404.9000"/>
    <Corner X="155.0000" Y="404.9000"/>
    <Corner X="155.0000" Y="405.1000"/>
    <Corner X="146.0000" Y="405.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="158.0000" Y="404.9000"/>
    <Corner X="167.0000" Y="404.9000"/>
    <Corner X="167.0000" Y="405.1000"/>
    <Corner X="158.0000" Y="405.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="170.0000" Y="404.9000"/>
    <Corner X="179.0000" Y="404.9000"/>
    <Corner X="179.0000" Y="405.1000"/>
    <Corner X="170.0000" Y="405.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="182.0000" Y="404.9000"/>
    <Corner X="191.0000" Y="404.9000"/>
    <Corner X="191.0000" Y="405.1000"/>
    <Corner X="182.0000" Y="405.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="194.0000" Y="404.9000"/>
    <Corner X="203.0000" Y="404.9000"/>
    <Corner X="203.0000" Y="405.1000"/>
    <Corner X="194.0000" Y="405.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="206.0000" Y="404.9000"/>
    <Corner X="215.0000" Y="404.9000"/>
    <Corner X="215.0000" Y="405.1000"/>
    <Corner X="206.0000" Y="405.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="218.0000" Y="404.9000"/>
    <Corner X="227.0000" Y="404.9000"/>
    <Corner X="227.0000" Y="405.1000"/>
    <Corner X="218.0000" Y="405.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="230.0000" Y="404.9000"/>
    <Corner X="239.0000" Y="404.9000"/>
    <Corner X="239.0000" Y="405.1000"/>
    <Corner X="230.0000" Y="405.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="242.0000" Y="404.9000"/>
    <Corner X="251.0000" Y="404.9000"/>
    <Corner X="251.0000" Y="405.1000"/>
    <Corner X="242.0000" Y="405.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="254.0000" Y="404.9000"/>
    <Corner X="263.0000" Y="404.9000"/>
    <Corner X="263.0000" Y="405.1000"/>
    <Corner X="254.0000" Y="405.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="266.0000" Y="404.9000"/>
    <Corner X="275.0000" Y="404.9000"/>
    <Corner X="275.0000" Y="405.1000"/>
    <Corner X="266.0000" Y="405.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="278.0000" Y="404.9000"/>
    <Corner X="287.0000" Y="404.9000"/>
    <Corner X="287.0000" Y="405.1000"/>
    <Corner X="278.0000" Y="405.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="290.0000" Y="404.9000"/>
    <Corner X="299.0000" Y="404.9000"/>
    <Corner X="299.0000" Y="405.1000"/>
    <Corner X="290.0000" Y="405.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="302.0000" Y="404.9000"/>
    <Corner X="311.0000" Y="404.9000"/>
    <Corner X="311.0000" Y="405.1000"/>
    <Corner X="302.0000" Y="405.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="314.0000" Y="404.9000"/>
    <Corner X="323.0000" Y="404.9000"/>
    <Corner X="323.0000" Y="405.1000"/>
    <Corner X="314.0000" Y="405.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="326.0000" Y="404.9000"/>
    <Corner X="335.0000" Y="404.9000"/>
    <Corner X="335.0000" Y="405.1000"/>
    <Corner X="326.0000" Y="405.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="338.0000" Y="404.9000"/>
    <Corner X="347.0000" Y="404.9000"/>
    <Corner X="347.0000" Y="405.1000"/>
    <Corner X="338.0000" Y="405.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="350.0000" Y="404.9000"/>
    <Corner X="359.0000" Y="404.9000"/>
    <Corner X="359.0000" Y="405.1000"/>
    <Corner X="350.0000" Y="405.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="362.0000" Y="404.9000"/>
    <Corner X="371.0000" Y="404.9000"/>
    <Corner X="371.0000" Y="405.1000"/>
    <Corner X="362.0000" Y="405.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="374.0000" Y="404.9000"/>
    <Corner X="383.0000" Y="404.9000"/>
    <Corner X="383.0000" Y="405.1000"/>
    <Corner X="374.0000" Y="405.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="386.0000" Y="404.9000"/>
    <Corner X="395.0000" Y="404.9000"/>
    <Corner X="395.0000" Y="405.1000"/>
    <Corner X="386.0000" Y="405.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="398.0000" Y="404.9000"/>
    <Corner X="407.0000" Y="404.9000"/>
    <Corner X="407.0000" Y="405.1000"/>
    <Corner X="398.0000" Y="405.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="410.0000" Y="404.9000"/>
    <Corner X="419.0000" Y="404.9000"/>
    <Corner X="419.0000" Y="405.1000"/>
    <Corner X="410.0000" Y="405.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="422.0000" Y="404.9000"/>
    <Corner X="431.0000" Y="404.9000"/>
    <Corner X="431.0000" Y="405.1000"/>
    <Corner X="422.0000" Y="405.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="434.0000" Y="404.9000"/>
    <Corner X="443.0000" Y="404.9000"/>
    <Corner X="443.0000" Y="405.1000"/>
    <Corner X="434.0000" Y="405.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="446.0000" Y="404.9000"/>
    <Corner X="455.0000" Y="404.9000"/>
    <Corner X="455.0000" Y="405.1000"/>
    <Corner X="446.0000" Y="405.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="458.0000" Y="404.9000"/>
    <Corner X="467.0000" Y="404.9000"/>
    <Corner X="467.0000" Y="405.1000"/>
    <Corner X="458.0000" Y="405.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="470.0000" Y="404.9000"/>
    <Corner X="479.0000" Y="404.9000"/>
    <Corner X="479.0000" Y="405.1000"/>
    <Corner X="470.0000" Y="405.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="482.0000" Y="404.9000"/>
    <Corner X="491.0000" Y="404.9000"/>
    <Corner X="491.0000" Y="405.1000"/>
    <Corner X="482.0000" Y="405.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="494.0000" Y="404.9000"/>
    <Corner X="503.0000" Y="404.9000"/>
    <Corner X="503.0000" Y="405.1000"/>
    <Corner X="494.0000" Y="405.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="506.0000" Y="404.9000"/>
    <Corner X="515.0000" Y="404.9000"/>
    <Corner X="515.0000" Y="405.1000"/>
    <Corner X="506.0000" Y="405.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="518.0000" Y="404.9000"/>
    <Corner X="527.0000" Y="404.9000"/>
    <Corner X="527.0000" Y="405.1000"/>
    <Corner X="518.0000" Y="405.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="530.0000" Y="404.9000"/>
    <Corner X="539.0000" Y="404.9000"/>
    <Corner X="539.0000" Y="405.1000"/>
    <Corner X="530.0000" Y="405.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="542.0000" Y="404.9000"/>
    <Corner X="551.0000" Y="404.9000"/>
    <Corner X="551.0000" Y="405.1000"/>
    <Corner X="542.0000" Y="405.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="554.0000" Y="404.9000"/>
    <Corner X="563.0000" Y="404.9000"/>
    <Corner X="563.0000" Y="405.1000"/>
    <Corner X="554.0000" Y="405.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="566.0000" Y="404.9000"/>
    <Corner X="575.0000" Y="404.9000"/>
    <Corner X="575.0000" Y="405.1000"/>
    <Corner X="566.0000" Y="405.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="578.0000" Y="404.9000"/>
    <Corner X="587.0000" Y="404.9000"/>
    <Corner X="587.0000" Y="405.1000"/>
    <Corner X="578.0000" Y="405.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="590.0000" Y="404.9000"/>
    <Corner X="599.0000" Y="404.9000"/>
    <Corner X="599.0000" Y="405.1000"/>
    <Corner X="590.0000" Y="405.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="602.0000" Y="404.9000"/>
    <Corner X="611.0000" Y="404.9000"/>
    <Corner X="611.0000" Y="405.1000"/>
    <Corner X="602.0000" Y="405.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="614.0000" Y="404.9000"/>
    <Corner X="623.0000" Y="404.9000"/>
    <Corner X="623.0000" Y="405.1000"/>
    <Corner X="614.0000" Y="405.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="626.0000" Y="404.9000"/>
    <Corner X="635.0000" Y="404.9000"/>
    <Corner X="635.0000" Y="405.1000"/>
    <Corner X="626.0000" Y="405.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="404.9000" Y="2.0000"/>
    <Corner X="405.1000" Y="2.0000"/>
    <Corner X="405.1000" Y="11.0000"/>
    <Corner X="404.9000" Y="11.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="404.9000" Y="14.0000"/>
    <Corner X="405.1000" Y="14.0000"/>
    <Corner X="405.1000" Y="23.0000"/>
    <Corner X="404.9000" Y="23.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="404.9000" Y="26.0000"/>
    <Corner X="405.1000" Y="26.0000"/>
    <Corner X="405.1000" Y="35.0000"/>
    <Corner X="404.9000" Y="35.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="404.9000" Y="38.0000"/>
    <Corner X="405.1000" Y="38.0000"/>
    <Corner X="405.1000" Y="47.0000"/>
    <Corner X="404.9000" Y="47.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="404.9000" Y="62.0000"/>
    <Corner X="405.1000" Y="62.0000"/>
    <Corner X="405.1000" Y="71.0000"/>
    <Corner X="404.9000" Y="71.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="404.9000" Y="74.0000"/>
    <Corner X="405.1000" Y="74.0000"/>
    <Corner X="405.1000" Y="83.0000"/>
    <Corner X="404.9000" Y="83.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="404.9000" Y="86.0000"/>
    <Corner X="405.1000" Y="86.0000"/>
    <Corner X="405.1000" Y="95.0000"/>
    <Corner X="404.9000" Y="95.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="404.9000" Y="110.0000"/>
    <Corner X="405.1000" Y="110.0000"/>
    <Corner X="405.1000" Y="119.0000"/>
    <Corner X="404.9000" Y="119.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="404.9000" Y="122.0000"/>
    <Corner X="405.1000" Y="122.0000"/>
    <Corner X="405.1000" Y="131.0000"/>
    <Corner X="404.9000" Y="131.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="404.9000" Y="134.0000"/>
    <Corner X="405.1000" Y="134.0000"/>
    <Corner X="405.1000" Y="143.0000"/>
    <Corner X="404.9000" Y="143.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="404.9000" Y="158.0000"/>
    <Corner X="405.1000" Y="158.0000"/>
    <Corner X="405.1000" Y="167.0000"/>
    <Corner X="404.9000" Y="167.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="404.9000" Y="170.0000"/>
    <Corner X="405.1000" Y="170.0000"/>
    <Corner X="405.1000" Y="179.0000"/>
    <Corner X="404.9000" Y="179.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="404.9000" Y="182.0000"/>
    <Corner X="405.1000" Y="182.0000"/>
    <Corner X="405.1000" Y="191.0000"/>
    <Corner X="404.9000" Y="191.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="404.9000" Y="194.0000"/>
    <Corner X="405.1000" Y="194.0000"/>
    <Corner X="405.1000" Y="203.0000"/>
    <Corner X="404.9000" Y="203.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="404.9000" Y="206.0000"/>
    <Corner X="405.1000" Y="206.0000"/>
    <Corner X="405.1000" Y="215.0000"/>
    <Corner X="404.9000" Y="215.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="404.9000" Y="218.0000"/>
    <Corner X="405.1000" Y="218.0000"/>
    <Corner X="405.1000" Y="227.0000"/>
    <Corner X="404.9000" Y="227.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="404.9000" Y="230.0000"/>
    <Corner X="405.1000" Y="230.0000"/>
    <Corner X="405.1000" Y="239.0000"/>
    <Corner X="404.9000" Y="239.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="404.9000" Y="242.0000"/>
    <Corner X="405.1000" Y="242.0000"/>
    <Corner X="405.1000" Y="251.0000"/>
    <Corner X="404.9000" Y="251.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="404.9000" Y="266.0000"/>
    <Corner X="405.1000" Y="266.0000"/>
    <Corner X="405.1000" Y="275.0000"/>
    <Corner X="404.9000" Y="275.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="404.9000" Y="278.0000"/>
    <Corner X="405.1000" Y="278.0000"/>
    <Corner X="405.1000" Y="287.0000"/>
    <Corner X="404.9000" Y="287.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="404.9000" Y="290.0000"/>
    <Corner X="405.1000" Y="290.0000"/>
    <Corner X="405.1000" Y="299.0000"/>
    <Corner X="404.9000" Y="299.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="404.9000" Y="314.0000"/>
    <Corner X="405.1000" Y="314.0000"/>
    <Corner X="405.1000" Y="323.0000"/>
    <Corner X="404.9000" Y="323.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="404.9000" Y="326.0000"/>
    <Corner X="405.1000" Y="326.0000"/>
    <Corner X="405.1000" Y="335.0000"/>
    <Corner X="404.9000" Y="335.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="404.9000" Y="338.0000"/>
    <Corner X="405.1000" Y="338.0000"/>
    <Corner X="405.1000" Y="347.0000"/>
    <Corner X="404.9000" Y="347.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="404.9000" Y="362.0000"/>
    <Corner X="405.1000" Y="362.0000"/>
    <Corner X="405.1000" Y="371.0000"/>
    <Corner X="404.9000" Y="371.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="404.9000" Y="374.0000"/>
    <Corner X="405.1000" Y="374.0000"/>
    <Corner X="405.1000" Y="383.0000"/>
    <Corner X="404.9000" Y="383.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="404.9000" Y="386.0000"/>
    <Corner X="405.1000" Y="386.0000"/>
    <Corner X="405.1000" Y="395.0000"/>
    <Corner X="404.9000" Y="395.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="404.9000" Y="410.0000"/>
    <Corner X="405.1000" Y="410.0000"/>
    <Corner X="405.1000" Y="419.0000"/>
    <Corner X="404.9000" Y="419.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="404.9000" Y="422.0000"/>
    <Corner X="405.1000" Y="422.0000"/>
    <Corner X="405.1000" Y="431.0000"/>
    <Corner X="404.9000" Y="431.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="404.9000" Y="434.0000"/>
    <Corner X="405.1000" Y="434.0000"/>
    <Corner X="405.1000" Y="443.0000"/>
    <Corner X="404.9000" Y="443.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="404.9000" Y="458.0000"/>
    <Corner X="405.1000" Y="458.0000"/>
    <Corner X="405.1000" Y="467.0000"/>
    <Corner X="404.9000" Y="467.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="404.9000" Y="470.0000"/>
    <Corner X="405.1000" Y="470.0000"/>
    <Corner X="405.1000" Y="479.0000"/>
    <Corner X="404.9000" Y="479.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="404.9000" Y="482.0000"/>
    <Corner X="405.1000" Y="482.0000"/>
    <Corner X="405.1000" Y="491.0000"/>
    <Corner X="404.9000" Y="491.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="404.9000" Y="494.0000"/>
    <Corner X="405.1000" Y="494.0000"/>
    <Corner X="405.1000" Y="503.0000"/>
    <Corner X="404.9000" Y="503.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="404.9000" Y="506.0000"/>
    <Corner X="405.1000" Y="506.0000"/>
    <Corner X="405.1000" Y="515.0000"/>
    <Corner X="404.9000" Y="515.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="404.9000" Y="518.0000"/>
    <Corner X="405.1000" Y="518.0000"/>
    <Corner X="405.1000" Y="527.0000"/>
    <Corner X="404.9000" Y="527.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="404.9000" Y="530.0000"/>
    <Corner X="405.1000" Y="530.0000"/>
    <Corner X="405.1000" Y="539.0000"/>
    <Corner X="404.9000" Y="539.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="404.9000" Y="542.0000"/>
    <Corner X="405.1000" Y="542.0000"/>
    <Corner X="405.1000" Y="551.0000"/>
    <Corner X="404.9000" Y="551.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="404.9000" Y="566.0000"/>
    <Corner X="405.1000" Y="566.0000"/>
    <Corner X="405.1000" Y="575.0000"/>
    <Corner X="404.9000" Y="575.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="404.9000" Y="578.0000"/>
    <Corner X="405.1000" Y="578.0000"/>
    <Corner X="405.1000" Y="587.0000"/>
    <Corner X="404.9000" Y="587.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="404.9000" Y="590.0000"/>
    <Corner X="405.1000" Y="590.0000"/>
    <Corner X="405.1000" Y="599.0000"/>
    <Corner X="404.9000" Y="599.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="404.9000" Y="602.0000"/>
    <Corner X="405.1000" Y="602.0000"/>
    <Corner X="405.1000" Y="611.0000"/>
    <Corner X="404.9000" Y="611.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="404.9000" Y="614.0000"/>
    <Corner X="405.1000" Y="614.0000"/>
    <Corner X="405.1000" Y="623.0000"/>
    <Corner X="404.9000" Y="623.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="404.9000" Y="626.0000"/>
    <Corner X="405.1000" Y="626.0000"/>
    <Corner X="405.1000" Y="635.0000"/>
    <Corner X="404.9000" Y="635.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="2.0000" Y="454.9000"/>
    <Corner X="11.0000" Y="454.9000"/>
    <Corner X="11.0000" Y="455.1000"/>
    <Corner X="2.0000" Y="455.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="14.0000" Y="454.9000"/>
    <Corner X="23.0000" Y="454.9000"/>
    <Corner X="23.0000" Y="455.1000"/>
    <Corner X="14.0000" Y="455.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="26.0000" Y="454.9000"/>
    <Corner X="35.0000" Y="454.9000"/>
    <Corner X="35.0000" Y="455.1000"/>
    <Corner X="26.0000" Y="455.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="38.0000" Y="454.9000"/>
    <Corner X="47.0000" Y="454.9000"/>
    <Corner X="47.0000" Y="455.1000"/>
    <Corner X="38.0000" Y="455.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="50.0000" Y="454.9000"/>
    <Corner X="59.0000" Y="454.9000"/>
    <Corner X="59.0000" Y="455.1000"/>
    <Corner X="50.0000" Y="455.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="62.0000" Y="454.9000"/>
    <Corner X="71.0000" Y="454.9000"/>
    <Corner X="71.0000" Y="455.1000"/>
    <Corner X="62.0000" Y="455.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="74.0000" Y="454.9000"/>
    <Corner X="83.0000" Y="454.9000"/>
    <Corner X="83.0000" Y="455.1000"/>
    <Corner X="74.0000" Y="455.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="86.0000" Y="454.9000"/>
    <Corner X="95.0000" Y="454.9000"/>
    <Corner X="95.0000" Y="455.1000"/>
    <Corner X="86.0000" Y="455.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="98.0000" Y="454.9000"/>
    <Corner X="107.0000" Y="454.9000"/>
    <Corner X="107.0000" Y="455.1000"/>
    <Corner X="98.0000" Y="455.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="110.0000" Y="454.9000"/>
    <Corner X="119.0000" Y="454.9000"/>
    <Corner X="119.0000" Y="455.1000"/>
    <Corner X="110.0000" Y="455.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="122.0000" Y="454.9000"/>
    <Corner X="131.0000" Y="454.9000"/>
    <Corner X="131.0000" Y="455.1000"/>
    <Corner X="122.0000" Y="455.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="134.0000" Y="454.9000"/>
    <Corner X="143.0000" Y="454.9000"/>
    <Corner X="143.0000" Y="455.1000"/>
    <Corner X="134.0000" Y="455.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="146.0000" Y="454.9000"/>
    <Corner X="155.0000" Y="454.9000"/>
    <Corner X="155.0000" Y="455.1000"/>
    <Corner X="146.0000" Y="455.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="158.0000" Y="454.9000"/>
    <Corner X="167.0000" Y="454.9000"/>
    <Corner X="167.0000" Y="455.1000"/>
    <Corner X="158.0000" Y="455.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="170.0000" Y="454.9000"/>
    <Corner X="179.0000" Y="454.9000"/>
    <Corner X="179.0000" Y="455.1000"/>
    <Corner X="170.0000" Y="455.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="182.0000" Y="454.9000"/>
    <Corner X="191.0000" Y="454.9000"/>
    <Corner X="191.0000" Y="455.1000"/>
    <Corner X="182.0000" Y="455.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="194.0000" Y="454.9000"/>
    <Corner X="203.0000" Y="454.9000"/>
    <Corner X="203.0000" Y="455.1000"/>
    <Corner X="194.0000" Y="455.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="206.0000" Y="454.9000"/>
    <Corner X="215.0000" Y="454.9000"/>
    <Corner X="215.0000" Y="455.1000"/>
    <Corner X="206.0000" Y="455.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="218.0000" Y="454.9000"/>
    <Corner X="227.0000" Y="454.9000"/>
    <Corner X="227.0000" Y="455.1000"/>
    <Corner X="218.0000" Y="455.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="230.0000" Y="454.9000"/>
    <Corner X="239.0000" Y="454.9000"/>
    <Corner X="239.0000" Y="455.1000"/>
    <Corner X="230.0000" Y="455.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="242.0000" Y="454.9000"/>
    <Corner X="251.0000" Y="454.9000"/>
    <Corner X="251.0000" Y="455.1000"/>
    <Corner X="242.0000" Y="455.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="254.0000" Y="454.9000"/>
    <Corner X="263.0000" Y="454.9000"/>
    <Corner X="263.0000" Y="455.1000"/>
    <Corner X="254.0000" Y="455.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="266.0000" Y="454.9000"/>
    <Corner X="275.0000" Y="454.9000"/>
    <Corner X="275.0000" Y="455.1000"/>
    <Corner X="266.0000" Y="455.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="278.0000" Y="454.9000"/>
    <Corner X="287.0000" Y="454.9000"/>
    <Corner X="287.0000" Y="455.1000"/>
    <Corner X="278.0000" Y="455.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="290.0000" Y="454.9000"/>
    <Corner X="299.0000" Y="454.9000"/>
    <Corner X="299.0000" Y="455.1000"/>
    <Corner X="290.0000" Y="455.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="302.0000" Y="454.9000"/>
    <Corner X="311.0000" Y="454.9000"/>
    <Corner X="311.0000" Y="455.1000"/>
    <Corner X="302.0000" Y="455.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="314.0000" Y="454.9000"/>
    <Corner X="323.0000" Y="454.9000"/>
    <Corner X="323.0000" Y="455.1000"/>
    <Corner X="314.0000" Y="455.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="326.0000" Y="454.9000"/>
    <Corner X="335.0000" Y="454.9000"/>
    <Corner X="335.0000" Y="455.1000"/>
    <Corner X="326.0000" Y="455.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="338.0000" Y="454.9000"/>
    <Corner X="347.0000" Y="454.9000"/>
    <Corner X="347.0000" Y="455.1000"/>
    <Corner X="338.0000" Y="455.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="350.0000" Y="454.9000"/>
    <Corner X="359.0000" Y="454.9000"/>
    <Corner X="359.0000" Y="455.1000"/>
    <Corner X="350.0000" Y="455.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="362.0000" Y="454.9000"/>
    <Corner X="371.0000" Y="454.9000"/>
    <Corner X="371.0000" Y="455.1000"/>
    <Corner X="362.0000" Y="455.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="374.0000" Y="454.9000"/>
    <Corner X="383.0000" Y="454.9000"/>
    <Corner X="383.0000" Y="455.1000"/>
    <Corner X="374.0000" Y="455.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="386.0000" Y="454.9000"/>
    <Corner X="395.0000" Y="454.9000"/>
    <Corner X="395.0000" Y="455.1000"/>
    <Corner X="386.0000" Y="455.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="398.0000" Y="454.9000"/>
    <Corner X="407.0000" Y="454.9000"/>
    <Corner X="407.0000" Y="455.1000"/>
    <Corner X="398.0000" Y="455.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="410.0000" Y="454.9000"/>
    <Corner X="419.0000" Y="454.9000"/>
    <Corner X="419.0000" Y="455.1000"/>
    <Corner X="410.0000" Y="455.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="422.0000" Y="454.9000"/>
    <Corner X="431.0000" Y="454.9000"/>
    <Corner X="431.0000" Y="455.1000"/>
    <Corner X="422.0000" Y="455.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="434.0000" Y="454.9000"/>
    <Corner X="443.0000" Y="454.9000"/>
    <Corner X="443.0000" Y="455.1000"/>
    <Corner X="434.0000" Y="455.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="446.0000" Y="454.9000"/>
    <Corner X="455.0000" Y="454.9000"/>
    <Corner X="455.0000" Y="455.1000"/>
    <Corner X="446.0000" Y="455.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="458.0000" Y="454.9000"/>
    <Corner X="467.0000" Y="454.9000"/>
    <Corner X="467.0000" Y="455.1000"/>
    <Corner X="458.0000" Y="455.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="470.0000" Y="454.9000"/>
    <Corner X="479.0000" Y="454.9000"/>
    <Corner X="479.0000" Y="455.1000"/>
    <Corner X="470.0000" Y="455.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="482.0000" Y="454.9000"/>
    <Corner X="491.0000" Y="454.9000"/>
    <Corner X="491.0000" Y="455.1000"/>
    <Corner X="482.0000" Y="455.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="494.0000" Y="454.9000"/>
    <Corner X="503.0000" Y="454.9000"/>
    <Corner X="503.0000" Y="455.1000"/>
    <Corner X="494.0000" Y="455.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="506.0000" Y="454.9000"/>
    <Corner X="515.0000" Y="454.9000"/>
    <Corner X="515.0000" Y="455.1000"/>
    <Corner X="506.0000" Y="455.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="518.0000" Y="454.9000"/>
    <Corner X="527.0000" Y="454.9000"/>
    <Corner X="527.0000" Y="455.1000"/>
    <Corner X="518.0000" Y="455.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="530.0000" Y="454.9000"/>
    <Corner X="539.0000" Y="454.9000"/>
    <Corner X="539.0000" Y="455.1000"/>
    <Corner X="530.0000" Y="455.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="542.0000" Y="454.9000"/>
    <Corner X="551.0000" Y="454.9000"/>
    <Corner X="551.0000" Y="455.1000"/>
    <Corner X="542.0000" Y="455.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="554.0000" Y="454.9000"/>
    <Corner X="563.0000" Y="454.9000"/>
    <Corner X="563.0000" Y="455.1000"/>
    <Corner X="554.0000" Y="455.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="566.0000" Y="454.9000"/>
    <Corner X="575.0000" Y="454.9000"/>
    <Corner X="575.0000" Y="455.1000"/>
    <Corner X="566.0000" Y="455.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="578.0000" Y="454.9000"/>
    <Corner X="587.0000" Y="454.9000"/>
    <Corner X="587.0000" Y="455.1000"/>
    <Corner X="578.0000" Y="455.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="590.0000" Y="454.9000"/>
    <Corner X="599.0000" Y="454.9000"/>
    <Corner X="599.0000" Y="455.1000"/>
    <Corner X="590.0000" Y="455.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="602.0000" Y="454.9000"/>
    <Corner X="611.0000" Y="454.9000"/>
    <Corner X="611.0000" Y="455.1000"/>
    <Corner X="602.0000" Y="455.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="614.0000" Y="454.9000"/>
    <Corner X="623.0000" Y="454.9000"/>
    <Corner X="623.0000" Y="455.1000"/>
    <Corner X="614.0000" Y="455.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="626.0000" Y="454.9000"/>
    <Corner X="635.0000" Y="454.9000"/>
    <Corner X="635.0000" Y="455.1000"/>
    <Corner X="626.0000" Y="455.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="454.9000" Y="2.0000"/>
    <Corner X="455.1000" Y="2.0000"/>
    <Corner X="455.1000" Y="11.0000"/>
    <Corner X="454.9000" Y="11.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="454.9000" Y="14.0000"/>
    <Corner X="455.1000" Y="14.0000"/>
    <Corner X="455.1000" Y="23.0000"/>
    <Corner X="454.9000" Y="23.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="454.9000" Y="26.0000"/>
    <Corner X="455.1000" Y="26.0000"/>
    <Corner X="455.1000" Y="35.0000"/>
    <Corner X="454.9000" Y="35.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="454.9000" Y="38.0000"/>
    <Corner X="455.1000" Y="38.0000"/>
    <Corner X="455.1000" Y="47.0000"/>
    <Corner X="454.9000" Y="47.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="454.9000" Y="62.0000"/>
    <Corner X="455.1000" Y="62.0000"/>
    <Corner X="455.1000" Y="71.0000"/>
    <Corner X="454.9000" Y="71.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="454.9000" Y="74.0000"/>
    <Corner X="455.1000" Y="74.0000"/>
    <Corner X="455.1000" Y="83.0000"/>
    <Corner X="454.9000" Y="83.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="454.9000" Y="86.0000"/>
    <Corner X="455.1000" Y="86.0000"/>
    <Corner X="455.1000" Y="95.0000"/>
    <Corner X="454.9000" Y="95.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="454.9000" Y="110.0000"/>
    <Corner X="455.1000" Y="110.0000"/>
    <Corner X="455.1000" Y="119.0000"/>
    <Corner X="454.9000" Y="119.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="454.9000" Y="122.0000"/>
    <Corner X="455.1000" Y="122.0000"/>
    <Corner X="455.1000" Y="131.0000"/>
    <Corner X="454.9000" Y="131.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="454.9000" Y="134.0000"/>
    <Corner X="455.1000" Y="134.0000"/>
    <Corner X="455.1000" Y="143.0000"/>
    <Corner X="454.9000" Y="143.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="454.9000" Y="158.0000"/>
    <Corner X="455.1000" Y="158.0000"/>
    <Corner X="455.1000" Y="167.0000"/>
    <Corner X="454.9000" Y="167.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="454.9000" Y="170.0000"/>
    <Corner X="455.1000" Y="170.0000"/>
    <Corner X="455.1000" Y="179.0000"/>
    <Corner X="454.9000" Y="179.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="454.9000" Y="182.0000"/>
    <Corner X="455.1000" Y="182.0000"/>
    <Corner X="455.1000" Y="191.0000"/>
    <Corner X="454.9000" Y="191.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="454.9000" Y="194.0000"/>
    <Corner X="455.1000" Y="194.0000"/>
    <Corner X="455.1000" Y="203.0000"/>
    <Corner X="454.9000" Y="203.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="454.9000" Y="206.0000"/>
    <Corner X="455.1000" Y="206.0000"/>
    <Corner X="455.1000" Y="215.0000"/>
    <Corner X="454.9000" Y="215.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="454.9000" Y="218.0000"/>
    <Corner X="455.1000" Y="218.0000"/>
    <Corner X="455.1000" Y="227.0000"/>
    <Corner X="454.9000" Y="227.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="454.9000" Y="230.0000"/>
    <Corner X="455.1000" Y="230.0000"/>
    <Corner X="455.1000" Y="239.0000"/>
    <Corner X="454.9000" Y="239.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="454.9000" Y="242.0000"/>
    <Corner X="455.1000" Y="242.0000"/>
    <Corner X="455.1000" Y="251.0000"/>
    <Corner X="454.9000" Y="251.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="454.9000" Y="266.0000"/>
    <Corner X="455.1000" Y="266.0000"/>
    <Corner X="455.1000" Y="275.0000"/>
    <Corner X="454.9000" Y="275.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="454.9000" Y="278.0000"/>
    <Corner X="455.1000" Y="278.0000"/>
    <Corner X="455.1000" Y="287.0000"/>
    <Corner X="454.9000" Y="287.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="454.9000" Y="290.0000"/>
    <Corner X="455.1000" Y="290.0000"/>
    <Corner X="455.1000" Y="299.0000"/>
    <Corner X="454.9000" Y="299.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="454.9000" Y="314.0000"/>
    <Corner X="455.1000" Y="314.0000"/>
    <Corner X="455.1000" Y="323.0000"/>
    <Corner X="454.9000" Y="323.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="454.9000" Y="326.0000"/>
    <Corner X="455.1000" Y="326.0000"/>
    <Corner X="455.1000" Y="335.0000"/>
    <Corner X="454.9000" Y="335.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="454.9000" Y="338.0000"/>
    <Corner X="455.1000" Y="338.0000"/>
    <Corner X="455.1000" Y="347.0000"/>
    <Corner X="454.9000" Y="347.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="454.9000" Y="362.0000"/>
    <Corner X="455.1000" Y="362.0000"/>
    <Corner X="455.1000" Y="371.0000"/>
    <Corner X="454.9000" Y="371.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="454.9000" Y="374.0000"/>
    <Corner X="455.1000" Y="374.0000"/>
    <Corner X="455.1000" Y="383.0000"/>
    <Corner X="454.9000" Y="383.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="454.9000" Y="386.0000"/>
    <Corner X="455.1000" Y="386.0000"/>
    <Corner X="455.1000" Y="395.0000"/>
    <Corner X="454.9000" Y="395.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="454.9000" Y="410.0000"/>
    <Corner X="455.1000" Y="410.0000"/>
    <Corner X="455.1000" Y="419.0000"/>
    <Corner X="454.9000" Y="419.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="454.9000" Y="422.0000"/>
    <Corner X="455.1000" Y="422.0000"/>
    <Corner X="455.1000" Y="431.0000"/>
    <Corner X="454.9000" Y="431.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="454.9000" Y="434.0000"/>
    <Corner X="455.1000" Y="434.0000"/>
    <Corner X="455.1000" Y="443.0000"/>
    <Corner X="454.9000" Y="443.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="454.9000" Y="458.0000"/>
    <Corner X="455.1000" Y="458.0000"/>
    <Corner X="455.1000" Y="467.0000"/>
    <Corner X="454.9000" Y="467.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="454.9000" Y="470.0000"/>
    <Corner X="455.1000" Y="470.0000"/>
    <Corner X="455.1000" Y="479.0000"/>
    <Corner X="454.9000" Y="479.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="454.9000" Y="482.0000"/>
    <Corner X="455.1000" Y="482.0000"/>
    <Corner X="455.1000" Y="491.0000"/>
    <Corner X="454.9000" Y="491.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="454.9000" Y="494.0000"/>
    <Corner X="455.1000" Y="494.0000"/>
    <Corner X="455.1000" Y="503.0000"/>
    <Corner X="454.9000" Y="503.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="454.9000" Y="506.0000"/>
    <Corner X="455.1000" Y="506.0000"/>
    <Corner X="455.1000" Y="515.0000"/>
    <Corner X="454.9000" Y="515.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="454.9000" Y="518.0000"/>
    <Corner X="455.1000" Y="518.0000"/>
    <Corner X="455.1000" Y="527.0000"/>
    <Corner X="454.9000" Y="527.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="454.9000" Y="530.0000"/>
    <Corner X="455.1000" Y="530.0000"/>
    <Corner X="455.1000" Y="539.0000"/>
    <Corner X="454.9000" Y="539.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="454.9000" Y="542.0000"/>
    <Corner X="455.1000" Y="542.0000"/>
    <Corner X="455.1000" Y="551.0000"/>
    <Corner X="454.9000" Y="551.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="454.9000" Y="566.0000"/>
    <Corner X="455.1000" Y="566.0000"/>
    <Corner X="455.1000" Y="575.0000"/>
    <Corner X="454.9000" Y="575.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="454.9000" Y="578.0000"/>
    <Corner X="455.1000" Y="578.0000"/>
    <Corner X="455.1000" Y="587.0000"/>
    <Corner X="454.9000" Y="587.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="454.9000" Y="590.0000"/>
    <Corner X="455.1000" Y="590.0000"/>
    <Corner X="455.1000" Y="599.0000"/>
    <Corner X="454.9000" Y="599.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="454.9000" Y="602.0000"/>
    <Corner X="455.1000" Y="602.0000"/>
    <Corner X="455.1000" Y="611.0000"/>
    <Corner X="454.9000" Y="611.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="454.9000" Y="614.0000"/>
    <Corner X="455.1000" Y="614.0000"/>
    <Corner X="455.1000" Y="623.0000"/>
    <Corner X="454.9000" Y="623.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="454.9000" Y="626.0000"/>
    <Corner X="455.1000" Y="626.0000"/>
    <Corner X="455.1000" Y="635.0000"/>
    <Corner X="454.9000" Y="635.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="2.0000" Y="504.9000"/>
    <Corner X="11.0000" Y="504.9000"/>
    <Corner X="11.0000" Y="505.1000"/>
    <Corner X="2.0000" Y="505.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="14.0000" Y="504.9000"/>
    <Corner X="23.0000" Y="504.9000"/>
    <Corner X="23.0000" Y="505.1000"/>
    <Corner X="14.0000" Y="505.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="26.0000" Y="504.9000"/>
    <Corner X="35.0000" Y="504.9000"/>
    <Corner X="35.0000" Y="505.1000"/>
    <Corner X="26.0000" Y="505.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="38.0000" Y="504.9000"/>
    <Corner X="47.0000" Y="504.9000"/>
    <Corner X="47.0000" Y="505.1000"/>
    <Corner X="38.0000" Y="505.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="50.0000" Y="504.9000"/>
    <Corner X="59.0000" Y="504.9000"/>
    <Corner X="59.0000" Y="505.1000"/>
    <Corner X="50.0000" Y="505.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="62.0000" Y="504.9000"/>
    <Corner X="71.0000" Y="504.9000"/>
    <Corner X="71.0000" Y="505.1000"/>
    <Corner X="62.0000" Y="505.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="74.0000" Y="504.9000"/>
    <Corner X="83.0000" Y="504.9000"/>
    <Corner X="83.0000" Y="505.1000"/>
    <Corner X="74.0000" Y="505.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="86.0000" Y="504.9000"/>
    <Corner X="95.0000" Y="504.9000"/>
    <Corner X="95.0000" Y="505.1000"/>
    <Corner X="86.0000" Y="505.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="98.0000" Y="504.9000"/>
    <Corner X="107.0000" Y="504.9000"/>
    <Corner X="107.0000" Y="505.1000"/>
    <Corner X="98.0000" Y="505.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="110.0000" Y="504.9000"/>
    <Corner X="119.0000" Y="504.9000"/>
    <Corner X="119.0000" Y="505.1000"/>
    <Corner X="110.0000" Y="505.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="122.0000" Y="504.9000"/>
    <Corner X="131.0000" Y="504.9000"/>
    <Corner X="131.0000" Y="505.1000"/>
    <Corner X="122.0000" Y="505.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="134.0000" Y="504.9000"/>
    <Corner X="143.0000" Y="504.9000"/>
    <Corner X="143.0000" Y="505.1000"/>
    <Corner X="134.0000" Y="505.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="146.0000" Y="504.9000"/>
    <Corner X="155.0000" Y="504.9000"/>
    <Corner X="155.0000" Y="505.1000"/>
    <Corner X="146.0000" Y="505.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="158.0000" Y="504.9000"/>
    <Corner X="167.0000" Y="504.9000"/>
    <Corner X="167.0000" Y="505.1000"/>
    <Corner X="158.0000" Y="505.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="170.0000" Y="504.9000"/>
    <Corner X="179.0000" Y="504.9000"/>
    <Corner X="179.0000" Y="505.1000"/>
    <Corner X="170.0000" Y="505.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="182.0000" Y="504.9000"/>
    <Corner X="191.0000" Y="504.9000"/>
    <Corner X="191.0000" Y="505.1000"/>
    <Corner X="182.0000" Y="505.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="194.0000" Y="504.9000"/>
    <Corner X="203.0000" Y="504.9000"/>
    <Corner X="203.0000" Y="505.1000"/>
    <Corner X="194.0000" Y="505.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="206.0000" Y="504.9000"/>
    <Corner X="215.0000" Y="504.9000"/>
    <Corner X="215.0000" Y="505.1000"/>
    <Corner X="206.0000" Y="505.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="218.0000" Y="504.9000"/>
    <Corner X="227.0000" Y="504.9000"/>
    <Corner X="227.0000" Y="505.1000"/>
    <Corner X="218.0000" Y="505.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="230.0000" Y="504.9000"/>
    <Corner X="239.0000" Y="504.9000"/>
    <Corner X="239.0000" Y="505.1000"/>
    <Corner X="230.0000" Y="505.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="242.0000" Y="504.9000"/>
    <Corner X="251.0000" Y="504.9000"/>
    <Corner X="251.0000" Y="505.1000"/>
    <Corner X="242.0000" Y="505.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="254.0000" Y="504.9000"/>
    <Corner X="263.0000" Y="504.9000"/>
    <Corner X="263.0000" Y="505.1000"/>
    <Corner X="254.0000" Y="505.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="266.0000" Y="504.9000"/>
    <Corner X="275.0000" Y="504.9000"/>
    <Corner X="275.0000" Y="505.1000"/>
    <Corner X="266.0000" Y="505.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="278.0000" Y="504.9000"/>
    <Corner X="287.0000" Y="504.9000"/>
    <Corner X="287.0000" Y="505.1000"/>
    <Corner X="278.0000" Y="505.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="290.0000" Y="504.9000"/>
    <Corner X="299.0000" Y="504.9000"/>
    <Corner X="299.0000" Y="505.1000"/>
    <Corner X="290.0000" Y="505.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="302.0000" Y="504.9000"/>
    <Corner X="311.0000" Y="504.9000"/>
    <Corner X="311.0000" Y="505.1000"/>
    <Corner X="302.0000" Y="505.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="314.0000" Y="504.9000"/>
    <Corner X="323.0000" Y="504.9000"/>
    <Corner X="323.0000" Y="505.1000"/>
    <Corner X="314.0000" Y="505.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="326.0000" Y="504.9000"/>
    <Corner X="335.0000" Y="504.9000"/>
    <Corner X="335.0000" Y="505.1000"/>
    <Corner X="326.0000" Y="505.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="338.0000" Y="504.9000"/>
    <Corner X="347.0000" Y="504.9000"/>
    <Corner X="347.0000" Y="505.1000"/>
    <Corner X="338.0000" Y="505.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="350.0000" Y="504.9000"/>
    <Corner X="359.0000" Y="504.9000"/>
    <Corner X="359.0000" Y="505.1000"/>
    <Corner X="350.0000" Y="505.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="362.0000" Y="504.9000"/>
    <Corner X="371.0000" Y="504.9000"/>
    <Corner X="371.0000" Y="505.1000"/>
    <Corner X="362.0000" Y="505.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="374.0000" Y="504.9000"/>
    <Corner X="383.0000" Y="504.9000"/>
    <Corner X="383.0000" Y="505.1000"/>
    <Corner X="374.0000" Y="505.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="386.0000" Y="504.9000"/>
    <Corner X="395.0000" Y="504.9000"/>
    <Corner X="395.0000" Y="505.1000"/>
    <Corner X="386.0000" Y="505.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="398.0000" Y="504.9000"/>
    <Corner X="407.0000" Y="504.9000"/>
    <Corner X="407.0000" Y="505.1000"/>
    <Corner X="398.0000" Y="505.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="410.0000" Y="504.9000"/>
    <Corner X="419.0000" Y="504.9000"/>
    <Corner X="419.0000" Y="505.1000"/>
    <Corner X="410.0000" Y="505.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="422.0000" Y="504.9000"/>
    <Corner X="431.0000" Y="504.9000"/>
    <Corner X="431.0000" Y="505.1000"/>
    <Corner X="422.0000" Y="505.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="434.0000" Y="504.9000"/>
    <Corner X="443.0000" Y="504.9000"/>
    <Corner X="443.0000" Y="505.1000"/>
    <Corner X="434.0000" Y="505.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="446.0000" Y="504.9000"/>
    <Corner X="455.0000" Y="504.9000"/>
    <Corner X="455.0000" Y="505.1000"/>
    <Corner X="446.0000" Y="505.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="458.0000" Y="504.9000"/>
    <Corner X="467.0000" Y="504.9000"/>
    <Corner X="467.0000" Y="505.1000"/>
    <Corner X="458.0000" Y="505.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="470.0000" Y="504.9000"/>
    <Corner X="479.0000" Y="504.9000"/>
    <Corner X="479.0000" Y="505.1000"/>
    <Corner X="470.0000" Y="505.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="482.0000" Y="504.9000"/>
    <Corner X="491.0000" Y="504.9000"/>
    <Corner X="491.0000" Y="505.1000"/>
    <Corner X="482.0000" Y="505.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="494.0000" Y="504.9000"/>
    <Corner X="503.0000" Y="504.9000"/>
    <Corner X="503.0000" Y="505.1000"/>
    <Corner X="494.0000" Y="505.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="506.0000" Y="504.9000"/>
    <Corner X="515.0000" Y="504.9000"/>
    <Corner X="515.0000" Y="505.1000"/>
    <Corner X="506.0000" Y="505.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="518.0000" Y="504.9000"/>
    <Corner X="527.0000" Y="504.9000"/>
    <Corner X="527.0000" Y="505.1000"/>
    <Corner X="518.0000" Y="505.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="530.0000" Y="504.9000"/>
    <Corner X="539.0000" Y="504.9000"/>
    <Corner X="539.0000" Y="505.1000"/>
    <Corner X="530.0000" Y="505.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="542.0000" Y="504.9000"/>
    <Corner X="551.0000" Y="504.9000"/>
    <Corner X="551.0000" Y="505.1000"/>
    <Corner X="542.0000" Y="505.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="554.0000" Y="504.9000"/>
    <Corner X="563.0000" Y="504.9000"/>
    <Corner X="563.0000" Y="505.1000"/>
    <Corner X="554.0000" Y="505.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="566.0000" Y="504.9000"/>
    <Corner X="575.0000" Y="504.9000"/>
    <Corner X="575.0000" Y="505.1000"/>
    <Corner X="566.0000" Y="505.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="578.0000" Y="504.9000"/>
    <Corner X="587.0000" Y="504.9000"/>
    <Corner X="587.0000" Y="505.1000"/>
    <Corner X="578.0000" Y="505.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="590.0000" Y="504.9000"/>
    <Corner X="599.0000" Y="504.9000"/>
    <Corner X="599.0000" Y="505.1000"/>
    <Corner X="590.0000" Y="505.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="602.0000" Y="504.9000"/>
    <Corner X="611.0000" Y="504.9000"/>
    <Corner X="611.0000" Y="505.1000"/>
    <Corner X="602.0000" Y="505.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="614.0000" Y="504.9000"/>
    <Corner X="623.0000" Y="504.9000"/>
    <Corner X="623.0000" Y="505.1000"/>
    <Corner X="614.0000" Y="505.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="626.0000" Y="504.9000"/>
    <Corner X="635.0000" Y="504.9000"/>
    <Corner X="635.0000" Y="505.1000"/>
    <Corner X="626.0000" Y="505.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="504.9000" Y="2.0000"/>
    <Corner X="505.1000" Y="2.0000"/>
    <Corner X="505.1000" Y="11.0000"/>
    <Corner X="504.9000" Y="11.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="504.9000" Y="14.0000"/>
    <Corner X="505.1000" Y="14.0000"/>
    <Corner X="505.1000" Y="23.0000"/>
    <Corner X="504.9000" Y="23.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="504.9000" Y="26.0000"/>
    <Corner X="505.1000" Y="26.0000"/>
    <Corner X="505.1000" Y="35.0000"/>
    <Corner X="504.9000" Y="35.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="504.9000" Y="38.0000"/>
    <Corner X="505.1000" Y="38.0000"/>
    <Corner X="505.1000" Y="47.0000"/>
    <Corner X="504.9000" Y="47.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="504.9000" Y="62.0000"/>
    <Corner X="505.1000" Y="62.0000"/>
    <Corner X="505.1000" Y="71.0000"/>
    <Corner X="504.9000" Y="71.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="504.9000" Y="74.0000"/>
    <Corner X="505.1000" Y="74.0000"/>
    <Corner X="505.1000" Y="83.0000"/>
    <Corner X="504.9000" Y="83.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="504.9000" Y="86.0000"/>
    <Corner X="505.1000" Y="86.0000"/>
    <Corner X="505.1000" Y="95.0000"/>
    <Corner X="504.9000" Y="95.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="504.9000" Y="110.0000"/>
    <Corner X="505.1000" Y="110.0000"/>
    <Corner X="505.1000" Y="119.0000"/>
    <Corner X="504.9000" Y="119.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="504.9000" Y="122.0000"/>
    <Corner X="505.1000" Y="122.0000"/>
    <Corner X="505.1000" Y="131.0000"/>
    <Corner X="504.9000" Y="131.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="504.9000" Y="134.0000"/>
    <Corner X="505.1000" Y="134.0000"/>
    <Corner X="505.1000" Y="143.0000"/>
    <Corner X="504.9000" Y="143.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="504.9000" Y="158.0000"/>
    <Corner X="505.1000" Y="158.0000"/>
    <Corner X="505.1000" Y="167.0000"/>
    <Corner X="504.9000" Y="167.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="504.9000" Y="170.0000"/>
    <Corner X="505.1000" Y="170.0000"/>
    <Corner X="505.1000" Y="179.0000"/>
    <Corner X="504.9000" Y="179.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="504.9000" Y="182.0000"/>
    <Corner X="505.1000" Y="182.0000"/>
    <Corner X="505.1000" Y="191.0000"/>
    <Corner X="504.9000" Y="191.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="504.9000" Y="194.0000"/>
    <Corner X="505.1000" Y="194.0000"/>
    <Corner X="505.1000" Y="203.0000"/>
    <Corner X="504.9000" Y="203.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="504.9000" Y="206.0000"/>
    <Corner X="505.1000" Y="206.0000"/>
    <Corner X="505.1000" Y="215.0000"/>
    <Corner X="504.9000" Y="215.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="504.9000" Y="218.0000"/>
    <Corner X="505.1000" Y="218.0000"/>
    <Corner X="505.1000" Y="227.0000"/>
    <Corner X="504.9000" Y="227.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="504.9000" Y="230.0000"/>
    <Corner X="505.1000" Y="230.0000"/>
    <Corner X="505.1000" Y="239.0000"/>
    <Corner X="504.9000" Y="239.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="504.9000" Y="242.0000"/>
    <Corner X="505.1000" Y="242.0000"/>
    <Corner X="505.1000" Y="251.0000"/>
    <Corner X="504.9000" Y="251.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="504.9000" Y="266.0000"/>
    <Corner X="505.1000" Y="266.0000"/>
    <Corner X="505.1000" Y="275.0000"/>
    <Corner X="504.9000" Y="275.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="504.9000" Y="278.0000"/>
    <Corner X="505.1000" Y="278.0000"/>
    <Corner X="505.1000" Y="287.0000"/>
    <Corner X="504.9000" Y="287.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="504.9000" Y="290.0000"/>
    <Corner X="505.1000" Y="290.0000"/>
    <Corner X="505.1000" Y="299.0000"/>
    <Corner X="504.9000" Y="299.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="504.9000" Y="314.0000"/>
    <Corner X="505.1000" Y="314.0000"/>
    <Corner X="505.1000" Y="323.0000"/>
    <Corner X="504.9000" Y="323.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="504.9000" Y="326.0000"/>
    <Corner X="505.1000" Y="326.0000"/>
    <Corner X="505.1000" Y="335.0000"/>
    <Corner X="504.9000" Y="335.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="504.9000" Y="338.0000"/>
    <Corner X="505.1000" Y="338.0000"/>
    <Corner X="505.1000" Y="347.0000"/>
    <Corner X="504.9000" Y="347.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="504.9000" Y="362.0000"/>
    <Corner X="505.1000" Y="362.0000"/>
    <Corner X="505.1000" Y="371.0000"/>
    <Corner X="504.9000" Y="371.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="504.9000" Y="374.0000"/>
    <Corner X="505.1000" Y="374.0000"/>
    <Corner X="505.1000" Y="383.0000"/>
    <Corner X="504.9000" Y="383.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="504.9000" Y="386.0000"/>
    <Corner X="505.1000" Y="386.0000"/>
    <Corner X="505.1000" Y="395.0000"/>
    <Corner X="504.9000" Y="395.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="504.9000" Y="410.0000"/>
    <Corner X="505.1000" Y="410.0000"/>
    <Corner X="505.1000" Y="419.0000"/>
    <Corner X="504.9000" Y="419.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="504.9000" Y="422.0000"/>
    <Corner X="505.1000" Y="422.0000"/>
    <Corner X="505.1000" Y="431.0000"/>
    <Corner X="504.9000" Y="431.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="504.9000" Y="434.0000"/>
    <Corner X="505.1000" Y="434.0000"/>
    <Corner X="505.1000" Y="443.0000"/>
    <Corner X="504.9000" Y="443.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="504.9000" Y="458.0000"/>
    <Corner X="505.1000" Y="458.0000"/>
    <Corner X="505.1000" Y="467.0000"/>
    <Corner X="504.9000" Y="467.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="504.9000" Y="470.0000"/>
    <Corner X="505.1000" Y="470.0000"/>
    <Corner X="505.1000" Y="479.0000"/>
    <Corner X="504.9000" Y="479.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="504.9000" Y="482.0000"/>
    <Corner X="505.1000" Y="482.0000"/>
    <Corner X="505.1000" Y="491.0000"/>
    <Corner X="504.9000" Y="491.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="504.9000" Y="494.0000"/>
    <Corner X="505.1000" Y="494.0000"/>
    <Corner X="505.1000" Y="503.0000"/>
    <Corner X="504.9000" Y="503.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="504.9000" Y="506.0000"/>
    <Corner X="505.1000" Y="506.0000"/>
    <Corner X="505.1000" Y="515.0000"/>
    <Corner X="504.9000" Y="515.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="504.9000" Y="518.0000"/>
    <Corner X="505.1000" Y="518.0000"/>
    <Corner X="505.1000" Y="527.0000"/>
    <Corner X="504.9000" Y="527.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="504.9000" Y="530.0000"/>
    <Corner X="505.1000" Y="530.0000"/>
    <Corner X="505.1000" Y="539.0000"/>
    <Corner X="504.9000" Y="539.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="504.9000" Y="542.0000"/>
    <Corner X="505.1000" Y="542.0000"/>
    <Corner X="505.1000" Y="551.0000"/>
    <Corner X="504.9000" Y="551.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="504.9000" Y="566.0000"/>
    <Corner X="505.1000" Y="566.0000"/>
    <Corner X="505.1000" Y="575.0000"/>
    <Corner X="504.9000" Y="575.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="504.9000" Y="578.0000"/>
    <Corner X="505.1000" Y="578.0000"/>
    <Corner X="505.1000" Y="587.0000"/>
    <Corner X="504.9000" Y="587.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="504.9000" Y="590.0000"/>
    <Corner X="505.1000" Y="590.0000"/>
    <Corner X="505.1000" Y="599.0000"/>
    <Corner X="504.9000" Y="599.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="504.9000" Y="602.0000"/>
    <Corner X="505.1000" Y="602.0000"/>
    <Corner X="505.1000" Y="611.0000"/>
    <Corner X="504.9000" Y="611.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="504.9000" Y="614.0000"/>
    <Corner X="505.1000" Y="614.0000"/>
    <Corner X="505.1000" Y="623.0000"/>
    <Corner X="504.9000" Y="623.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="504.9000" Y="626.0000"/>
    <Corner X="505.1000" Y="626.0000"/>
    <Corner X="505.1000" Y="635.0000"/>
    <Corner X="504.9000" Y="635.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="2.0000" Y="554.9000"/>
    <Corner X="11.0000" Y="554.9000"/>
    <Corner X="11.0000" Y="555.1000"/>
    <Corner X="2.0000" Y="555.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="14.0000" Y="554.9000"/>
    <Corner X="23.0000" Y="554.9000"/>
    <Corner X="23.0000" Y="555.1000"/>
    <Corner X="14.0000" Y="555.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="26.0000" Y="554.9000"/>
    <Corner X="35.0000" Y="554.9000"/>
    <Corner X="35.0000" Y="555.1000"/>
    <Corner X="26.0000" Y="555.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="38.0000" Y="554.9000"/>
    <Corner X="47.0000" Y="554.9000"/>
    <Corner X="47.0000" Y="555.1000"/>
    <Corner X="38.0000" Y="555.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="50.0000" Y="554.9000"/>
    <Corner X="59.0000" Y="554.9000"/>
    <Corner X="59.0000" Y="555.1000"/>
    <Corner X="50.0000" Y="555.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="62.0000" Y="554.9000"/>
    <Corner X="71.0000" Y="554.9000"/>
    <Corner X="71.0000" Y="555.1000"/>
    <Corner X="62.0000" Y="555.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="74.0000" Y="554.9000"/>
    <Corner X="83.0000" Y="554.9000"/>
    <Corner X="83.0000" Y="555.1000"/>
    <Corner X="74.0000" Y="555.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="86.0000" Y="554.9000"/>
    <Corner X="95.0000" Y="554.9000"/>
    <Corner X="95.0000" Y="555.1000"/>
    <Corner X="86.0000" Y="555.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="98.0000" Y="554.9000"/>
    <Corner X="107.0000" Y="554.9000"/>
    <Corner X="107.0000" Y="555.1000"/>
    <Corner X="98.0000" Y="555.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="110.0000" Y="554.9000"/>
    <Corner X="119.0000" Y="554.9000"/>
    <Corner X="119.0000" Y="555.1000"/>
    <Corner X="110.0000" Y="555.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="122.0000" Y="554.9000"/>
    <Corner X="131.0000" Y="554.9000"/>
    <Corner X="131.0000" Y="555.1000"/>
    <Corner X="122.0000" Y="555.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="134.0000" Y="554.9000"/>
    <Corner X="143.0000" Y="554.9000"/>
    <Corner X="143.0000" Y="555.1000"/>
    <Corner X="134.0000" Y="555.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="146.0000" Y="554.9000"/>
    <Corner X="155.0000" Y="554.9000"/>
    <Corner X="155.0000" Y="555.1000"/>
    <Corner X="146.0000" Y="555.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="158.0000" Y="554.9000"/>
    <Corner X="167.0000" Y="554.9000"/>
    <Corner X="167.0000" Y="555.1000"/>
    <Corner X="158.0000" Y="555.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="170.0000" Y="554.9000"/>
    <Corner X="179.0000" Y="554.9000"/>
    <Corner X="179.0000" Y="555.1000"/>
    <Corner X="170.0000" Y="555.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="182.0000" Y="554.9000"/>
    <Corner X="191.0000" Y="554.9000"/>
    <Corner X="191.0000" Y="555.1000"/>
    <Corner X="182.0000" Y="555.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="194.0000" Y="554.9000"/>
    <Corner X="203.0000" Y="554.9000"/>
    <Corner X="203.0000" Y="555.1000"/>
    <Corner X="194.0000" Y="555.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="206.0000" Y="554.9000"/>
    <Corner X="215.0000" Y="554.9000"/>
    <Corner X="215.0000" Y="555.1000"/>
    <Corner X="206.0000" Y="555.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="218.0000" Y="554.9000"/>
    <Corner X="227.0000" Y="554.9000"/>
    <Corner X="227.0000" Y="555.1000"/>
    <Corner X="218.0000" Y="555.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="230.0000" Y="554.9000"/>
    <Corner X="239.0000" Y="554.9000"/>
    <Corner X="239.0000" Y="555.1000"/>
    <Corner X="230.0000" Y="555.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="242.0000" Y="554.9000"/>
    <Corner X="251.0000" Y="554.9000"/>
    <Corner X="251.0000" Y="555.1000"/>
    <Corner X="242.0000" Y="555.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="254.0000" Y="554.9000"/>
    <Corner X="263.0000" Y="554.9000"/>
    <Corner X="263.0000" Y="555.1000"/>
    <Corner X="254.0000" Y="555.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="266.0000" Y="554.9000"/>
    <Corner X="275.0000" Y="554.9000"/>
    <Corner X="275.0000" Y="555.1000"/>
    <Corner X="266.0000" Y="555.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="278.0000" Y="554.9000"/>
    <Corner X="287.0000" Y="554.9000"/>
    <Corner X="287.0000" Y="555.1000"/>
    <Corner X="278.0000" Y="555.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="290.0000" Y="554.9000"/>
    <Corner X="299.0000" Y="554.9000"/>
    <Corner X="299.0000" Y="555.1000"/>
    <Corner X="290.0000" Y="555.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="302.0000" Y="554.9000"/>
    <Corner X="311.0000" Y="554.9000"/>
    <Corner X="311.0000" Y="555.1000"/>
    <Corner X="302.0000" Y="555.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="314.0000" Y="554.9000"/>
    <Corner X="323.0000" Y="554.9000"/>
    <Corner X="323.0000" Y="555.1000"/>
    <Corner X="314.0000" Y="555.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="326.0000" Y="554.9000"/>
    <Corner X="335.0000" Y="554.9000"/>
    <Corner X="335.0000" Y="555.1000"/>
    <Corner X="326.0000" Y="555.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="338.0000" Y="554.9000"/>
    <Corner X="347.0000" Y="554.9000"/>
    <Corner X="347.0000" Y="555.1000"/>
    <Corner X="338.0000" Y="555.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="350.0000" Y="554.9000"/>
    <Corner X="359.0000" Y="554.9000"/>
    <Corner X="359.0000" Y="555.1000"/>
    <Corner X="350.0000" Y="555.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="362.0000" Y="554.9000"/>
    <Corner X="371.0000" Y="554.9000"/>
    <Corner X="371.0000" Y="555.1000"/>
    <Corner X="362.0000" Y="555.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="374.0000" Y="554.9000"/>
    <Corner X="383.0000" Y="554.9000"/>
    <Corner X="383.0000" Y="555.1000"/>
    <Corner X="374.0000" Y="555.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="386.0000" Y="554.9000"/>
    <Corner X="395.0000" Y="554.9000"/>
    <Corner X="395.0000" Y="555.1000"/>
    <Corner X="386.0000" Y="555.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="398.0000" Y="554.9000"/>
    <Corner X="407.0000" Y="554.9000"/>
    <Corner X="407.0000" Y="555.1000"/>
    <Corner X="398.0000" Y="555.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="410.0000" Y="554.9000"/>
    <Corner X="419.0000" Y="554.9000"/>
    <Corner X="419.0000" Y="555.1000"/>
    <Corner X="410.0000" Y="555.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="422.0000" Y="554.9000"/>
    <Corner X="431.0000" Y="554.9000"/>
    <Corner X="431.0000" Y="555.1000"/>
    <Corner X="422.0000" Y="555.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="434.0000" Y="554.9000"/>
    <Corner X="443.0000" Y="554.9000"/>
    <Corner X="443.0000" Y="555.1000"/>
    <Corner X="434.0000" Y="555.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="446.0000" Y="554.9000"/>
    <Corner X="455.0000" Y="554.9000"/>
    <Corner X="455.0000" Y="555.1000"/>
    <Corner X="446.0000" Y="555.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="458.0000" Y="554.9000"/>
    <Corner X="467.0000" Y="554.9000"/>
    <Corner X="467.0000" Y="555.1000"/>
    <Corner X="458.0000" Y="555.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="470.0000" Y="554.9000"/>
    <Corner X="479.0000" Y="554.9000"/>
    <Corner X="479.0000" Y="555.1000"/>
    <Corner X="470.0000" Y="555.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="482.0000" Y="554.9000"/>
    <Corner X="491.0000" Y="554.9000"/>
    <Corner X="491.0000" Y="555.1000"/>
    <Corner X="482.0000" Y="555.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="494.0000" Y="554.9000"/>
    <Corner X="503.0000" Y="554.9000"/>
    <Corner X="503.0000" Y="555.1000"/>
    <Corner X="494.0000" Y="555.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="506.0000" Y="554.9000"/>
    <Corner X="515.0000" Y="554.9000"/>
    <Corner X="515.0000" Y="555.1000"/>
    <Corner X="506.0000" Y="555.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="518.0000" Y="554.9000"/>
    <Corner X="527.0000" Y="554.9000"/>
    <Corner X="527.0000" Y="555.1000"/>
    <Corner X="518.0000" Y="555.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="530.0000" Y="554.9000"/>
    <Corner X="539.0000" Y="554.9000"/>
    <Corner X="539.0000" Y="555.1000"/>
    <Corner X="530.0000" Y="555.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="542.0000" Y="554.9000"/>
    <Corner X="551.0000" Y="554.9000"/>
    <Corner X="551.0000" Y="555.1000"/>
    <Corner X="542.0000" Y="555.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="554.0000" Y="554.9000"/>
    <Corner X="563.0000" Y="554.9000"/>
    <Corner X="563.0000" Y="555.1000"/>
    <Corner X="554.0000" Y="555.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="566.0000" Y="554.9000"/>
    <Corner X="575.0000" Y="554.9000"/>
    <Corner X="575.0000" Y="555.1000"/>
    <Corner X="566.0000" Y="555.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="578.0000" Y="554.9000"/>
    <Corner X="587.0000" Y="554.9000"/>
    <Corner X="587.0000" Y="555.1000"/>
    <Corner X="578.0000" Y="555.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="590.0000" Y="554.9000"/>
    <Corner X="599.0000" Y="554.9000"/>
    <Corner X="599.0000" Y="555.1000"/>
    <Corner X="590.0000" Y="555.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="602.0000" Y="554.9000"/>
    <Corner X="611.0000" Y="554.9000"/>
    <Corner X="611.0000" Y="555.1000"/>
    <Corner X="602.0000" Y="555.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="614.0000" Y="554.9000"/>
    <Corner X="623.0000" Y="554.9000"/>
    <Corner X="623.0000" Y="555.1000"/>
    <Corner X="614.0000" Y="555.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="626.0000" Y="554.9000"/>
    <Corner X="635.0000" Y="554.9000"/>
    <Corner X="635.0000" Y="555.1000"/>
    <Corner X="626.0000" Y="555.1000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="554.9000" Y="2.0000"/>
    <Corner X="555.1000" Y="2.0000"/>
    <Corner X="555.1000" Y="11.0000"/>
    <Corner X="554.9000" Y="11.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="554.9000" Y="14.0000"/>
    <Corner X="555.1000" Y="14.0000"/>
    <Corner X="555.1000" Y="23.0000"/>
    <Corner X="554.9000" Y="23.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="554.9000" Y="26.0000"/>
    <Corner X="555.1000" Y="26.0000"/>
    <Corner X="555.1000" Y="35.0000"/>
    <Corner X="554.9000" Y="35.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="554.9000" Y="38.0000"/>
    <Corner X="555.1000" Y="38.0000"/>
    <Corner X="555.1000" Y="47.0000"/>
    <Corner X="554.9000" Y="47.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="554.9000" Y="62.0000"/>
    <Corner X="555.1000" Y="62.0000"/>
    <Corner X="555.1000" Y="71.0000"/>
    <Corner X="554.9000" Y="71.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="554.9000" Y="74.0000"/>
    <Corner X="555.1000" Y="74.0000"/>
    <Corner X="555.1000" Y="83.0000"/>
    <Corner X="554.9000" Y="83.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="554.9000" Y="86.0000"/>
    <Corner X="555.1000" Y="86.0000"/>
    <Corner X="555.1000" Y="95.0000"/>
    <Corner X="554.9000" Y="95.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="554.9000" Y="110.0000"/>
    <Corner X="555.1000" Y="110.0000"/>
    <Corner X="555.1000" Y="119.0000"/>
    <Corner X="554.9000" Y="119.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="554.9000" Y="122.0000"/>
    <Corner X="555.1000" Y="122.0000"/>
    <Corner X="555.1000" Y="131.0000"/>
    <Corner X="554.9000" Y="131.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="554.9000" Y="134.0000"/>
    <Corner X="555.1000" Y="134.0000"/>
    <Corner X="555.1000" Y="143.0000"/>
    <Corner X="554.9000" Y="143.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="554.9000" Y="158.0000"/>
    <Corner X="555.1000" Y="158.0000"/>
    <Corner X="555.1000" Y="167.0000"/>
    <Corner X="554.9000" Y="167.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="554.9000" Y="170.0000"/>
    <Corner X="555.1000" Y="170.0000"/>
    <Corner X="555.1000" Y="179.0000"/>
    <Corner X="554.9000" Y="179.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="554.9000" Y="182.0000"/>
    <Corner X="555.1000" Y="182.0000"/>
    <Corner X="555.1000" Y="191.0000"/>
    <Corner X="554.9000" Y="191.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="554.9000" Y="194.0000"/>
    <Corner X="555.1000" Y="194.0000"/>
    <Corner X="555.1000" Y="203.0000"/>
    <Corner X="554.9000" Y="203.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="554.9000" Y="206.0000"/>
    <Corner X="555.1000" Y="206.0000"/>
    <Corner X="555.1000" Y="215.0000"/>
    <Corner X="554.9000" Y="215.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="554.9000" Y="218.0000"/>
    <Corner X="555.1000" Y="218.0000"/>
    <Corner X="555.1000" Y="227.0000"/>
    <Corner X="554.9000" Y="227.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="554.9000" Y="230.0000"/>
    <Corner X="555.1000" Y="230.0000"/>
    <Corner X="555.1000" Y="239.0000"/>
    <Corner X="554.9000" Y="239.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="554.9000" Y="242.0000"/>
    <Corner X="555.1000" Y="242.0000"/>
    <Corner X="555.1000" Y="251.0000"/>
    <Corner X="554.9000" Y="251.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="554.9000" Y="266.0000"/>
    <Corner X="555.1000" Y="266.0000"/>
    <Corner X="555.1000" Y="275.0000"/>
    <Corner X="554.9000" Y="275.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="554.9000" Y="278.0000"/>
    <Corner X="555.1000" Y="278.0000"/>
    <Corner X="555.1000" Y="287.0000"/>
    <Corner X="554.9000" Y="287.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="554.9000" Y="290.0000"/>
    <Corner X="555.1000" Y="290.0000"/>
    <Corner X="555.1000" Y="299.0000"/>
    <Corner X="554.9000" Y="299.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="554.9000" Y="314.0000"/>
    <Corner X="555.1000" Y="314.0000"/>
    <Corner X="555.1000" Y="323.0000"/>
    <Corner X="554.9000" Y="323.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="554.9000" Y="326.0000"/>
    <Corner X="555.1000" Y="326.0000"/>
    <Corner X="555.1000" Y="335.0000"/>
    <Corner X="554.9000" Y="335.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="554.9000" Y="338.0000"/>
    <Corner X="555.1000" Y="338.0000"/>
    <Corner X="555.1000" Y="347.0000"/>
    <Corner X="554.9000" Y="347.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="554.9000" Y="362.0000"/>
    <Corner X="555.1000" Y="362.0000"/>
    <Corner X="555.1000" Y="371.0000"/>
    <Corner X="554.9000" Y="371.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="554.9000" Y="374.0000"/>
    <Corner X="555.1000" Y="374.0000"/>
    <Corner X="555.1000" Y="383.0000"/>
    <Corner X="554.9000" Y="383.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="554.9000" Y="386.0000"/>
    <Corner X="555.1000" Y="386.0000"/>
    <Corner X="555.1000" Y="395.0000"/>
    <Corner X="554.9000" Y="395.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="554.9000" Y="410.0000"/>
    <Corner X="555.1000" Y="410.0000"/>
    <Corner X="555.1000" Y="419.0000"/>
    <Corner X="554.9000" Y="419.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="554.9000" Y="422.0000"/>
    <Corner X="555.1000" Y="422.0000"/>
    <Corner X="555.1000" Y="431.0000"/>
    <Corner X="554.9000" Y="431.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="554.9000" Y="434.0000"/>
    <Corner X="555.1000" Y="434.0000"/>
    <Corner X="555.1000" Y="443.0000"/>
    <Corner X="554.9000" Y="443.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="554.9000" Y="458.0000"/>
    <Corner X="555.1000" Y="458.0000"/>
    <Corner X="555.1000" Y="467.0000"/>
    <Corner X="554.9000" Y="467.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="554.9000" Y="470.0000"/>
    <Corner X="555.1000" Y="470.0000"/>
    <Corner X="555.1000" Y="479.0000"/>
    <Corner X="554.9000" Y="479.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="554.9000" Y="482.0000"/>
    <Corner X="555.1000" Y="482.0000"/>
    <Corner X="555.1000" Y="491.0000"/>
    <Corner X="554.9000" Y="491.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="554.9000" Y="494.0000"/>
    <Corner X="555.1000" Y="494.0000"/>
    <Corner X="555.1000" Y="503.0000"/>
    <Corner X="554.9000" Y="503.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="554.9000" Y="506.0000"/>
    <Corner X="555.1000" Y="506.0000"/>
    <Corner X="555.1000" Y="515.0000"/>
    <Corner X="554.9000" Y="515.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="554.9000" Y="518.0000"/>
    <Corner X="555.1000" Y="518.0000"/>
    <Corner X="555.1000" Y="527.0000"/>
    <Corner X="554.9000" Y="527.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="554.9000" Y="530.0000"/>
    <Corner X="555.1000" Y="530.0000"/>
    <Corner X="555.1000" Y="539.0000"/>
    <Corner X="554.9000" Y="539.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="554.9000" Y="542.0000"/>
    <Corner X="555.1000" Y="542.0000"/>
    <Corner X="555.1000" Y="551.0000"/>
    <Corner X="554.9000" Y="551.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="554.9000" Y="566.0000"/>
    <Corner X="555.1000" Y="566.0000"/>
    <Corner X="555.1000" Y="575.0000"/>
    <Corner X="554.9000" Y="575.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="554.9000" Y="578.0000"/>
    <Corner X="555.1000" Y="578.0000"/>
    <Corner X="555.1000" Y="587.0000"/>
    <Corner X="554.9000" Y="587.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="554.9000" Y="590.0000"/>
    <Corner X="555.1000" Y="590.0000"/>
    <Corner X="555.1000" Y="599.0000"/>
    <Corner X="554.9000" Y="599.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="554.9000" Y="602.0000"/>
    <Corner X="555.1000" Y="602.0000"/>
    <Corner X="555.1000" Y="611.0000"/>
    <Corner X="554.9000" Y="611.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="554.9000" Y="614.0000"/>
    <Corner X="555.1000" Y="614.0000"/>
    <Corner X="555.1000" Y="623.0000"/>
    <Corner X="554.9000" Y="623.0000"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="554.9000" Y="626.0000"/>
    <Corner X="555.1000" Y="626.0000"/>
    <Corner X="555.1000" Y="635.0000"/>
    <Corner X="554.9000" Y="635.0000"/>
  </Wall>
  <Wall Height="1">
    <Corner X="58.4224" Y="187.7343"/>
    <Corner X="60.5592" Y="187.7343"/>
    <Corner X="60.5592" Y="187.9343"/>
    <Corner X="58.6224" Y="187.9343"/>
    <Corner X="58.6224" Y="189.7540"/>
    <Corner X="58.4224" Y="189.7540"/>
  </Wall>
  <Wall Height="1">
    <Corner X="369.8617" Y="63.5188"/>
    <Corner X="373.2252" Y="63.5188"/>
    <Corner X="373.2252" Y="63.7188"/>
    <Corner X="370.0617" Y="63.7188"/>
    <Corner X="370.0617" Y="66.8754"/>
    <Corner X="369.8617" Y="66.8754"/>
  </Wall>
  <Wall Height="1">
    <Corner X="91.2699" Y="288.2939"/>
    <Corner X="94.7116" Y="288.2939"/>
    <Corner X="94.7116" Y="288.4939"/>
    <Corner X="91.4699" Y="288.4939"/>
    <Corner X="91.4699" Y="290.4215"/>
    <Corner X="91.2699" Y="290.4215"/>
  </Wall>
  <Wall Height="1">
    <Corner X="151.0707" Y="470.6153"/>
    <Corner X="153.2628" Y="470.6153"/>
    <Corner X="153.2628" Y="470.8153"/>
    <Corner X="151.2707" Y="470.8153"/>
    <Corner X="151.2707" Y="472.8884"/>
    <Corner X="151.0707" Y="472.8884"/>
  </Wall>
  <Wall Height="1">
    <Corner X="322.0075" Y="458.1597"/>
    <Corner X="324.0857" Y="458.1597"/>
    <Corner X="324.0857" Y="458.3597"/>
    <Corner X="322.2075" Y="458.3597"/>
    <Corner X="322.2075" Y="461.6277"/>
    <Corner X="322.0075" Y="461.6277"/>
  </Wall>
  <Wall Height="1">
    <Corner X="454.2750" Y="566.6975"/>
    <Corner X="457.8991" Y="566.6975"/>
    <Corner X="457.8991" Y="566.8975"/>
    <Corner X="454.4750" Y="566.8975"/>
    <Corner X="454.4750" Y="569.5284"/>
    <Corner X="454.2750" Y="569.5284"/>
  </Wall>
  <Wall Height="1">
    <Corner X="259.3270" Y="45.9370"/>
    <Corner X="261.8090" Y="45.9370"/>
    <Corner X="261.8090" Y="46.1370"/>
    <Corner X="259.5270" Y="46.1370"/>
    <Corner X="259.5270" Y="48.1728"/>
    <Corner X="259.3270" Y="48.1728"/>
  </Wall>
  <Wall Height="1">
    <Corner X="134.8370" Y="498.3594"/>
    <Corner X="136.9737" Y="498.3594"/>
    <Corner X="136.9737" Y="498.5594"/>
    <Corner X="135.0370" Y="498.5594"/>
    <Corner X="135.0370" Y="501.8534"/>
    <Corner X="134.8370" Y="501.8534"/>
  </Wall>
  <Wall Height="1">
    <Corner X="487.6193" Y="253.0493"/>
    <Corner X="490.1024" Y="253.0493"/>
    <Corner X="490.1024" Y="253.2493"/>
    <Corner X="487.8193" Y="253.2493"/>
    <Corner X="487.8193" Y="255.2216"/>
    <Corner X="487.6193" Y="255.2216"/>
  </Wall>
  <Wall Height="1">
    <Corner X="277.8193" Y="121.3030"/>
    <Corner X="280.0404" Y="121.3030"/>
    <Corner X="280.0404" Y="121.5030"/>
    <Corner X="278.0193" Y="121.5030"/>
    <Corner X="278.0193" Y="124.2066"/>
    <Corner X="277.8193" Y="124.2066"/>
  </Wall>
  <Wall Height="1">
    <Corner X="559.3172" Y="254.2409"/>
    <Corner X="561.5358" Y="254.2409"/>
    <Corner X="561.5358" Y="254.4409"/>
    <Corner X="559.5172" Y="254.4409"/>
    <Corner X="559.5172" Y="256.6739"/>
    <Corner X="559.3172" Y="256.6739"/>
  </Wall>
  <Wall Height="1">
    <Corner X="454.7194" Y="323.8459"/>
    <Corner X="457.6525" Y="323.8459"/>
    <Corner X="457.6525" Y="324.0459"/>
    <Corner X="454.9194" Y="324.0459"/>
    <Corner X="454.9194" Y="326.5707"/>
    <Corner X="454.7194" Y="326.5707"/>
  </Wall>
  <Wall Height="1">
    <Corner X="105.6983" Y="178.8250"/>
    <Corner X="108.3775" Y="178.8250"/>
    <Corner X="108.3775" Y="179.0250"/>
    <Corner X="105.8983" Y="179.0250"/>
    <Corner X="105.8983" Y="181.4388"/>
    <Corner X="105.6983" Y="181.4388"/>
  </Wall>
  <Wall Height="1">
    <Corner X="355.5445" Y="143.8436"/>
    <Corner X="358.8266" Y="143.8436"/>
    <Corner X="358.8266" Y="144.0436"/>
    <Corner X="355.7445" Y="144.0436"/>
    <Corner X="355.7445" Y="147.5455"/>
    <Corner X="355.5445" Y="147.5455"/>
  </Wall>
  <Wall Height="1">
    <Corner X="621.4673" Y="288.0432"/>
    <Corner X="623.6483" Y="288.0432"/>
    <Corner X="623.6483" Y="288.2432"/>
    <Corner X="621.6673" Y="288.2432"/>
    <Corner X="621.6673" Y="291.2023"/>
    <Corner X="621.4673" Y="291.2023"/>
  </Wall>
  <Wall Height="1">
    <Corner X="612.3296" Y="79.8084"/>
    <Corner X="615.4814" Y="79.8084"/>
    <Corner X="615.4814" Y="80.0084"/>
    <Corner X="612.5296" Y="80.0084"/>
    <Corner X="612.5296" Y="83.2040"/>
    <Corner X="612.3296" Y="83.2040"/>
  </Wall>
  <Wall Height="1">
    <Corner X="551.3687" Y="87.9571"/>
    <Corner X="554.3734" Y="87.9571"/>
    <Corner X="554.3734" Y="88.1571"/>
    <Corner X="551.5687" Y="88.1571"/>
    <Corner X="551.5687" Y="91.6539"/>
    <Corner X="551.3687" Y="91.6539"/>
  </Wall>
  <Wall Height="1">
    <Corner X="378.0208" Y="243.4264"/>
    <Corner X="381.1068" Y="243.4264"/>
    <Corner X="381.1068" Y="243.6264"/>
    <Corner X="378.2208" Y="243.6264"/>
    <Corner X="378.2208" Y="247.3083"/>
    <Corner X="378.0208" Y="247.3083"/>
  </Wall>
  <Wall Height="1">
    <Corner X="95.6083" Y="413.4620"/>
    <Corner X="98.2443" Y="413.4620"/>
    <Corner X="98.2443" Y="413.6620"/>
    <Corner X="95.8083" Y="413.6620"/>
    <Corner X="95.8083" Y="415.7209"/>
    <Corner X="95.6083" Y="415.7209"/>
  </Wall>
  <Wall Height="1">
    <Corner X="131.7929" Y="188.0705"/>
    <Corner X="134.1442" Y="188.0705"/>
    <Corner X="134.1442" Y="188.2705"/>
    <Corner X="131.9929" Y="188.2705"/>
    <Corner X="131.9929" Y="191.3588"/>
    <Corner X="131.7929" Y="191.3588"/>
  </Wall>
  <Wall Height="1">
    <Corner X="613.5719" Y="544.5673"/>
    <Corner X="615.7480" Y="544.5673"/>
    <Corner X="615.7480" Y="544.7673"/>
    <Corner X="613.7719" Y="544.7673"/>
    <Corner X="613.7719" Y="548.0976"/>
    <Corner X="613.5719" Y="548.0976"/>
  </Wall>
  <Wall Height="1">
    <Corner X="598.3057" Y="270.2652"/>
    <Corner X="600.8101" Y="270.2652"/>
    <Corner X="600.8101" Y="270.4652"/>
    <Corner X="598.5057" Y="270.4652"/>
    <Corner X="598.5057" Y="274.0281"/>
    <Corner X="598.3057" Y="274.0281"/>
  </Wall>
  <Wall Height="1">
    <Corner X="274.6719" Y="115.1677"/>
    <Corner X="278.5585" Y="115.1677"/>
    <Corner X="278.5585" Y="115.3677"/>
    <Corner X="274.8719" Y="115.3677"/>
    <Corner X="274.8719" Y="118.9972"/>
    <Corner X="274.6719" Y="118.9972"/>
  </Wall>
  <Wall Height="1">
    <Corner X="603.8207" Y="368.3927"/>
    <Corner X="607.2345" Y="368.3927"/>
    <Corner X="607.2345" Y="368.5927"/>
    <Corner X="604.0207" Y="368.5927"/>
    <Corner X="604.0207" Y="371.1275"/>
    <Corner X="603.8207" Y="371.1275"/>
  </Wall>
  <Wall Height="1">
    <Corner X="378.3648" Y="374.5096"/>
    <Corner X="381.5529" Y="374.5096"/>
    <Corner X="381.5529" Y="374.7096"/>
    <Corner X="378.5648" Y="374.7096"/>
    <Corner X="378.5648" Y="377.8441"/>
    <Corner X="378.3648" Y="377.8441"/>
  </Wall>
  <Wall Height="1">
    <Corner X="382.8275" Y="91.4379"/>
    <Corner X="386.6029" Y="91.4379"/>
    <Corner X="386.6029" Y="91.6379"/>
    <Corner X="383.0275" Y="91.6379"/>
    <Corner X="383.0275" Y="93.9217"/>
    <Corner X="382.8275" Y="93.9217"/>
  </Wall>
  <Wall Height="1">
    <Corner X="150.2670" Y="236.1211"/>
    <Corner X="152.3398" Y="236.1211"/>
    <Corner X="152.3398" Y="236.3211"/>
    <Corner X="150.4670" Y="236.3211"/>
    <Corner X="150.4670" Y="238.2647"/>
    <Corner X="150.2670" Y="238.2647"/>
  </Wall>
  <Wall Height="1">
    <Corner X="402.8250" Y="253.2094"/>
    <Corner X="406.3389" Y="253.2094"/>
    <Corner X="406.3389" Y="253.4094"/>
    <Corner X="403.0250" Y="253.4094"/>
    <Corner X="403.0250" Y="256.9315"/>
    <Corner X="402.8250" Y="256.9315"/>
  </Wall>
  <Wall Height="1">
    <Corner X="349.6966" Y="356.8119"/>
    <Corner X="352.2708" Y="356.8119"/>
    <Corner X="352.2708" Y="357.0119"/>
    <Corner X="349.8966" Y="357.0119"/>
    <Corner X="349.8966" Y="360.2749"/>
    <Corner X="349.6966" Y="360.2749"/>
  </Wall>
  <Wall Height="1">
    <Corner X="72.2336" Y="509.4554"/>
    <Corner X="75.1433" Y="509.4554"/>
    <Corner X="75.1433" Y="509.6554"/>
    <Corner X="72.4336" Y="509.6554"/>
    <Corner X="72.4336" Y="512.0721"/>
    <Corner X="72.2336" Y="512.0721"/>
  </Wall>
  <Wall Height="1">
    <Corner X="567.6580" Y="37.2775"/>
    <Corner X="571.3628" Y="37.2775"/>
    <Corner X="571.3628" Y="37.4775"/>
    <Corner X="567.8580" Y="37.4775"/>
    <Corner X="567.8580" Y="40.7820"/>
    <Corner X="567.6580" Y="40.7820"/>
  </Wall>
  <Wall Height="1">
    <Corner X="360.5846" Y="67.5330"/>
    <Corner X="364.2874" Y="67.5330"/>
    <Corner X="364.2874" Y="67.7330"/>
    <Corner X="360.7846" Y="67.7330"/>
    <Corner X="360.7846" Y="71.2872"/>
    <Corner X="360.5846" Y="71.2872"/>
  </Wall>
  <Wall Height="1">
    <Corner X="506.9540" Y="86.4578"/>
    <Corner X="510.3053" Y="86.4578"/>
    <Corner X="510.3053" Y="86.6578"/>
    <Corner X="507.1540" Y="86.6578"/>
    <Corner X="507.1540" Y="89.9227"/>
    <Corner X="506.9540" Y="89.9227"/>
  </Wall>
  <Wall Height="1">
    <Corner X="524.6023" Y="145.2842"/>
    <Corner X="527.8926" Y="145.2842"/>
    <Corner X="527.8926" Y="145.4842"/>
    <Corner X="524.8023" Y="145.4842"/>
    <Corner X="524.8023" Y="148.5485"/>
    <Corner X="524.6023" Y="148.5485"/>
  </Wall>
  <Wall Height="1">
    <Corner X="417.8174" Y="417.4790"/>
    <Corner X="421.0283" Y="417.4790"/>
    <Corner X="421.0283" Y="417.6790"/>
    <Corner X="418.0174" Y="417.6790"/>
    <Corner X="418.0174" Y="421.0152"/>
    <Corner X="417.8174" Y="421.0152"/>
  </Wall>
  <Wall Height="1">
    <Corner X="171.9159" Y="580.7469"/>
    <Corner X="175.3504" Y="580.7469"/>
    <Corner X="175.3504" Y="580.9469"/>
    <Corner X="172.1159" Y="580.9469"/>
    <Corner X="172.1159" Y="583.5388"/>
    <Corner X="171.9159" Y="583.5388"/>
  </Wall>
  <Wall Height="1">
    <Corner X="536.0568" Y="143.4990"/>
    <Corner X="540.0484" Y="143.4990"/>
    <Corner X="540.0484" Y="143.6990"/>
    <Corner X="536.2568" Y="143.6990"/>
    <Corner X="536.2568" Y="146.5005"/>
    <Corner X="536.0568" Y="146.5005"/>
  </Wall>
  <Wall Height="1">
    <Corner X="370.2092" Y="573.3460"/>
    <Corner X="372.6814" Y="573.3460"/>
    <Corner X="372.6814" Y="573.5460"/>
    <Corner X="370.4092" Y="573.5460"/>
    <Corner X="370.4092" Y="576.2287"/>
    <Corner X="370.2092" Y="576.2287"/>
  </Wall>
  <Wall Height="1">
    <Corner X="275.7359" Y="342.0271"/>
    <Corner X="278.9153" Y="342.0271"/>
    <Corner X="278.9153" Y="342.2271"/>
    <Corner X="275.9359" Y="342.2271"/>
    <Corner X="275.9359" Y="344.2144"/>
    <Corner X="275.7359" Y="344.2144"/>
  </Wall>
  <Wall Height="1">
    <Corner X="476.6138" Y="28.4040"/>
    <Corner X="479.1284" Y="28.4040"/>
    <Corner X="479.1284" Y="28.6040"/>
    <Corner X="476.8138" Y="28.6040"/>
    <Corner X="476.8138" Y="32.0391"/>
    <Corner X="476.6138" Y="32.0391"/>
  </Wall>
  <Wall Height="1">
    <Corner X="408.3303" Y="592.3919"/>
    <Corner X="412.1558" Y="592.3919"/>
    <Corner X="412.1558" Y="592.5919"/>
    <Corner X="408.5303" Y="592.5919"/>
    <Corner X="408.5303" Y="595.6934"/>
    <Corner X="408.3303" Y="595.6934"/>
  </Wall>
  <Wall Height="1">
    <Corner X="176.8275" Y="450.6066"/>
    <Corner X="178.9691" Y="450.6066"/>
    <Corner X="178.9691" Y="450.8066"/>
    <Corner X="177.0275" Y="450.8066"/>
    <Corner X="177.0275" Y="454.1714"/>
    <Corner X="176.8275" Y="454.1714"/>
  </Wall>
  <Wall Height="1">
    <Corner X="348.3517" Y="523.6678"/>
    <Corner X="350.4669" Y="523.6678"/>
    <Corner X="350.4669" Y="523.8678"/>
    <Corner X="348.5517" Y="523.8678"/>
    <Corner X="348.5517" Y="526.6128"/>
    <Corner X="348.3517" Y="526.6128"/>
  </Wall>
  <Wall Height="1">
    <Corner X="548.7511" Y="131.1048"/>
    <Corner X="552.6035" Y="131.1048"/>
    <Corner X="552.6035" Y="131.3048"/>
    <Corner X="548.9511" Y="131.3048"/>
    <Corner X="548.9511" Y="133.6720"/>
    <Corner X="548.7511" Y="133.6720"/>
  </Wall>
  <Wall Height="1">
    <Corner X="122.5449" Y="349.1784"/>
    <Corner X="126.1971" Y="349.1784"/>
    <Corner X="126.1971" Y="349.3784"/>
    <Corner X="122.7449" Y="349.3784"/>
    <Corner X="122.7449" Y="351.6530"/>
    <Corner X="122.5449" Y="351.6530"/>
  </Wall>
  <Wall Height="1">
    <Corner X="217.1446" Y="560.9900"/>
    <Corner X="219.2104" Y="560.9900"/>
    <Corner X="219.2104" Y="561.1900"/>
    <Corner X="217.3446" Y="561.1900"/>
    <Corner X="217.3446" Y="563.5828"/>
    <Corner X="217.1446" Y="563.5828"/>
  </Wall>
  <Wall Height="1">
    <Corner X="75.7331" Y="609.0466"/>
    <Corner X="79.4128" Y="609.0466"/>
    <Corner X="79.4128" Y="609.2466"/>
    <Corner X="75.9331" Y="609.2466"/>
    <Corner X="75.9331" Y="612.2989"/>
    <Corner X="75.7331" Y="612.2989"/>
  </Wall>
  <Wall Height="1">
    <Corner X="291.3296" Y="293.6334"/>
    <Corner X="293.3517" Y="293.6334"/>
    <Corner X="293.3517" Y="293.8334"/>
    <Corner X="291.5296" Y="293.8334"/>
    <Corner X="291.5296" Y="295.9336"/>
    <Corner X="291.3296" Y="295.9336"/>
  </Wall>
  <Wall Height="1">
    <Corner X="254.5582" Y="533.4383"/>
    <Corner X="258.0982" Y="533.4383"/>
    <Corner X="258.0982" Y="533.6383"/>
    <Corner X="254.7582" Y="533.6383"/>
    <Corner X="254.7582" Y="536.3630"/>
    <Corner X="254.5582" Y="536.3630"/>
  </Wall>
  <Wall Height="1">
    <Corner X="598.7961" Y="38.4264"/>
    <Corner X="601.3428" Y="38.4264"/>
    <Corner X="601.3428" Y="38.6264"/>
    <Corner X="598.9961" Y="38.6264"/>
    <Corner X="598.9961" Y="41.2970"/>
    <Corner X="598.7961" Y="41.2970"/>
  </Wall>
  <Wall Height="1">
    <Corner X="588.2308" Y="345.9790"/>
    <Corner X="590.2612" Y="345.9790"/>
    <Corner X="590.2612" Y="346.1790"/>
    <Corner X="588.4308" Y="346.1790"/>
    <Corner X="588.4308" Y="349.8140"/>
    <Corner X="588.2308" Y="349.8140"/>
  </Wall>
  <Wall Height="1">
    <Corner X="46.5595" Y="539.4223"/>
    <Corner X="50.0234" Y="539.4223"/>
    <Corner X="50.0234" Y="539.6223"/>
    <Corner X="46.7595" Y="539.6223"/>
    <Corner X="46.7595" Y="541.9788"/>
    <Corner X="46.5595" Y="541.9788"/>
  </Wall>
  <Wall Height="1">
    <Corner X="625.8606" Y="587.9552"/>
    <Corner X="629.8321" Y="587.9552"/>
    <Corner X="629.8321" Y="588.1552"/>
    <Corner X="626.0606" Y="588.1552"/>
    <Corner X="626.0606" Y="591.7913"/>
    <Corner X="625.8606" Y="591.7913"/>
  </Wall>
  <Wall Height="1">
    <Corner X="474.4054" Y="181.3531"/>
    <Corner X="478.1755" Y="181.3531"/>
    <Corner X="478.1755" Y="181.5531"/>
    <Corner X="474.6054" Y="181.5531"/>
    <Corner X="474.6054" Y="184.4989"/>
    <Corner X="474.4054" Y="184.4989"/>
  </Wall>
  <Wall Height="1">
    <Corner X="550.0290" Y="491.1302"/>
    <Corner X="553.8507" Y="491.1302"/>
    <Corner X="553.8507" Y="491.3302"/>
    <Corner X="550.2290" Y="491.3302"/>
    <Corner X="550.2290" Y="494.0145"/>
    <Corner X="550.0290" Y="494.0145"/>
  </Wall>
  <Wall Height="1">
    <Corner X="22.1550" Y="157.9393"/>
    <Corner X="25.6273" Y="157.9393"/>
    <Corner X="25.6273" Y="158.1393"/>
    <Corner X="22.3550" Y="158.1393"/>
    <Corner X="22.3550" Y="161.4492"/>
    <Corner X="22.1550" Y="161.4492"/>
  </Wall>
  <Wall Height="1">
    <Corner X="606.7820" Y="184.8752"/>
    <Corner X="609.7318" Y="184.8752"/>
    <Corner X="609.7318" Y="185.0752"/>
    <Corner X="606.9820" Y="185.0752"/>
    <Corner X="606.9820" Y="187.6429"/>
    <Corner X="606.7820" Y="187.6429"/>
  </Wall>
  <Wall Height="1">
    <Corner X="617.3406" Y="187.5202"/>
    <Corner X="621.1692" Y="187.5202"/>
    <Corner X="621.1692" Y="187.7202"/>
    <Corner X="617.5406" Y="187.7202"/>
    <Corner X="617.5406" Y="190.7798"/>
    <Corner X="617.3406" Y="190.7798"/>
  </Wall>
  <Wall Height="1">
    <Corner X="439.3994" Y="58.1293"/>
    <Corner X="442.9497" Y="58.1293"/>
    <Corner X="442.9497" Y="58.3293"/>
    <Corner X="439.5994" Y="58.3293"/>
    <Corner X="439.5994" Y="60.7255"/>
    <Corner X="439.3994" Y="60.7255"/>
  </Wall>
  <Wall Height="1">
    <Corner X="149.9341" Y="95.3823"/>
    <Corner X="152.3390" Y="95.3823"/>
    <Corner X="152.3390" Y="95.5823"/>
    <Corner X="150.1341" Y="95.5823"/>
    <Corner X="150.1341" Y="98.8119"/>
    <Corner X="149.9341" Y="98.8119"/>
  </Wall>
  <Wall Height="1">
    <Corner X="473.9611" Y="241.3982"/>
    <Corner X="477.8038" Y="241.3982"/>
    <Corner X="477.8038" Y="241.5982"/>
    <Corner X="474.1611" Y="241.5982"/>
    <Corner X="474.1611" Y="244.7878"/>
    <Corner X="473.9611" Y="244.7878"/>
  </Wall>
  <Wall Height="1">
    <Corner X="578.2368" Y="516.2677"/>
    <Corner X="581.0059" Y="516.2677"/>
    <Corner X="581.0059" Y="516.4677"/>
    <Corner X="578.4368" Y="516.4677"/>
    <Corner X="578.4368" Y="519.6789"/>
    <Corner X="578.2368" Y="519.6789"/>
  </Wall>
  <Wall Height="1">
    <Corner X="412.2872" Y="249.0929"/>
    <Corner X="414.7257" Y="249.0929"/>
    <Corner X="414.7257" Y="249.2929"/>
    <Corner X="412.4872" Y="249.2929"/>
    <Corner X="412.4872" Y="252.8797"/>
    <Corner X="412.2872" Y="252.8797"/>
  </Wall>
  <Wall Height="1">
    <Corner X="568.2696" Y="46.5266"/>
    <Corner X="571.5877" Y="46.5266"/>
    <Corner X="571.5877" Y="46.7266"/>
    <Corner X="568.4696" Y="46.7266"/>
    <Corner X="568.4696" Y="49.1225"/>
    <Corner X="568.2696" Y="49.1225"/>
  </Wall>
  <Wall Height="1">
    <Corner X="494.5022" Y="141.6655"/>
    <Corner X="498.3258" Y="141.6655"/>
    <Corner X="498.3258" Y="141.8655"/>
    <Corner X="494.7022" Y="141.8655"/>
    <Corner X="494.7022" Y="144.6796"/>
    <Corner X="494.5022" Y="144.6796"/>
  </Wall>
  <Wall Height="1">
    <Corner X="173.4971" Y="219.6985"/>
    <Corner X="176.1901" Y="219.6985"/>
    <Corner X="176.1901" Y="219.8985"/>
    <Corner X="173.6971" Y="219.8985"/>
    <Corner X="173.6971" Y="221.8052"/>
    <Corner X="173.4971" Y="221.8052"/>
  </Wall>
  <Wall Height="1">
    <Corner X="118.9063" Y="533.6796"/>
    <Corner X="121.8969" Y="533.6796"/>
    <Corner X="121.8969" Y="533.8796"/>
    <Corner X="119.1063" Y="533.8796"/>
    <Corner X="119.1063" Y="536.7828"/>
    <Corner X="118.9063" Y="536.7828"/>
  </Wall>
  <Wall Height="1">
    <Corner X="314.3861" Y="289.3322"/>
    <Corner X="317.8832" Y="289.3322"/>
    <Corner X="317.8832" Y="289.5322"/>
    <Corner X="314.5861" Y="289.5322"/>
    <Corner X="314.5861" Y="291.3939"/>
    <Corner X="314.3861" Y="291.3939"/>
  </Wall>
  <Wall Height="1">
    <Corner X="513.2937" Y="364.0644"/>
    <Corner X="517.1958" Y="364.0644"/>
    <Corner X="517.1958" Y="364.2644"/>
    <Corner X="513.4937" Y="364.2644"/>
    <Corner X="513.4937" Y="367.7799"/>
    <Corner X="513.2937" Y="367.7799"/>
  </Wall>
  <Wall Height="1">
    <Corner X="568.6781" Y="495.2318"/>
    <Corner X="570.8108" Y="495.2318"/>
    <Corner X="570.8108" Y="495.4318"/>
    <Corner X="568.8781" Y="495.4318"/>
    <Corner X="568.8781" Y="498.3618"/>
    <Corner X="568.6781" Y="498.3618"/>
  </Wall>
  <Wall Height="1">
    <Corner X="434.2081" Y="188.6977"/>
    <Corner X="436.5209" Y="188.6977"/>
    <Corner X="436.5209" Y="188.8977"/>
    <Corner X="434.4081" Y="188.8977"/>
    <Corner X="434.4081" Y="192.4196"/>
    <Corner X="434.2081" Y="192.4196"/>
  </Wall>
  <Wall Height="1">
    <Corner X="82.9768" Y="279.6720"/>
    <Corner X="86.5300" Y="279.6720"/>
    <Corner X="86.5300" Y="279.8720"/>
    <Corner X="83.1768" Y="279.8720"/>
    <Corner X="83.1768" Y="282.1952"/>
    <Corner X="82.9768" Y="282.1952"/>
  </Wall>
  <Wall Height="1">
    <Corner X="66.2283" Y="30.1776"/>
    <Corner X="68.9527" Y="30.1776"/>
    <Corner X="68.9527" Y="30.3776"/>
    <Corner X="66.4283" Y="30.3776"/>
    <Corner X="66.4283" Y="32.5782"/>
    <Corner X="66.2283" Y="32.5782"/>
  </Wall>
  <Wall Height="1">
    <Corner X="16.4891" Y="361.5821"/>
    <Corner X="18.5954" Y="361.5821"/>
    <Corner X="18.5954" Y="361.7821"/>
    <Corner X="16.6891" Y="361.7821"/>
    <Corner X="16.6891" Y="365.5728"/>
    <Corner X="16.4891" Y="365.5728"/>
  </Wall>
  <Wall Height="1">
    <Corner X="317.3905" Y="624.9863"/>
    <Corner X="320.5862" Y="624.9863"/>
    <Corner X="320.5862" Y="625.1863"/>
    <Corner X="317.5905" Y="625.1863"/>
    <Corner X="317.5905" Y="627.9378"/>
    <Corner X="317.3905" Y="627.9378"/>
  </Wall>
  <Wall Height="1">
    <Corner X="411.7139" Y="443.7040"/>
    <Corner X="414.5685" Y="443.7040"/>
    <Corner X="414.5685" Y="443.9040"/>
    <Corner X="411.9139" Y="443.9040"/>
    <Corner X="411.9139" Y="445.7508"/>
    <Corner X="411.7139" Y="445.7508"/>
  </Wall>
  <Wall Height="1">
    <Corner X="604.6048" Y="25.8475"/>
    <Corner X="607.3240" Y="25.8475"/>
    <Corner X="607.3240" Y="26.0475"/>
    <Corner X="604.8048" Y="26.0475"/>
    <Corner X="604.8048" Y="29.5903"/>
    <Corner X="604.6048" Y="29.5903"/>
  </Wall>
  <Wall Height="1">
    <Corner X="508.8542" Y="38.6162"/>
    <Corner X="512.4439" Y="38.6162"/>
    <Corner X="512.4439" Y="38.8162"/>
    <Corner X="509.0542" Y="38.8162"/>
    <Corner X="509.0542" Y="40.7554"/>
    <Corner X="508.8542" Y="40.7554"/>
  </Wall>
  <Wall Height="1">
    <Corner X="310.8350" Y="62.0803"/>
    <Corner X="313.9241" Y="62.0803"/>
    <Corner X="313.9241" Y="62.2803"/>
    <Corner X="311.0350" Y="62.2803"/>
    <Corner X="311.0350" Y="65.8362"/>
    <Corner X="310.8350" Y="65.8362"/>
  </Wall>
  <Wall Height="1">
    <Corner X="221.9166" Y="133.7611"/>
    <Corner X="224.9472" Y="133.7611"/>
    <Corner X="224.9472" Y="133.9611"/>
    <Corner X="222.1166" Y="133.9611"/>
    <Corner X="222.1166" Y="136.7708"/>
    <Corner X="221.9166" Y="136.7708"/>
  </Wall>
  <Wall Height="1">
    <Corner X="592.8450" Y="234.7537"/>
    <Corner X="596.6708" Y="234.7537"/>
    <Corner X="596.6708" Y="234.9537"/>
    <Corner X="593.0450" Y="234.9537"/>
    <Corner X="593.0450" Y="237.4123"/>
    <Corner X="592.8450" Y="237.4123"/>
  </Wall>
  <Wall Height="1">
    <Corner X="219.3908" Y="603.0149"/>
    <Corner X="222.1167" Y="603.0149"/>
    <Corner X="222.1167" Y="603.2149"/>
    <Corner X="219.5908" Y="603.2149"/>
    <Corner X="219.5908" Y="605.9770"/>
    <Corner X="219.3908" Y="605.9770"/>
  </Wall>
  <Wall Height="1">
    <Corner X="23.1406" Y="622.8381"/>
    <Corner X="26.6905" Y="622.8381"/>
    <Corner X="26.6905" Y="623.0381"/>
    <Corner X="23.3406" Y="623.0381"/>
    <Corner X="23.3406" Y="626.1111"/>
    <Corner X="23.1406" Y="626.1111"/>
  </Wall>
  <Wall Height="1">
    <Corner X="482.3861" Y="552.6127"/>
    <Corner X="484.4715" Y="552.6127"/>
    <Corner X="484.4715" Y="552.8127"/>
    <Corner X="482.5861" Y="552.8127"/>
    <Corner X="482.5861" Y="555.0379"/>
    <Corner X="482.3861" Y="555.0379"/>
  </Wall>
  <Wall Height="1">
    <Corner X="89.9295" Y="606.0552"/>
    <Corner X="92.7889" Y="606.0552"/>
    <Corner X="92.7889" Y="606.2552"/>
    <Corner X="90.1295" Y="606.2552"/>
    <Corner X="90.1295" Y="609.4521"/>
    <Corner X="89.9295" Y="609.4521"/>
  </Wall>
  <Wall Height="1">
    <Corner X="60.3434" Y="255.5467"/>
    <Corner X="63.7041" Y="255.5467"/>
    <Corner X="63.7041" Y="255.7467"/>
    <Corner X="60.5434" Y="255.7467"/>
    <Corner X="60.5434" Y="259.2613"/>
    <Corner X="60.3434" Y="259.2613"/>
  </Wall>
  <Wall Height="1">
    <Corner X="185.2150" Y="148.1034"/>
    <Corner X="187.8927" Y="148.1034"/>
    <Corner X="187.8927" Y="148.3034"/>
    <Corner X="185.4150" Y="148.3034"/>
    <Corner X="185.4150" Y="152.0517"/>
    <Corner X="185.2150" Y="152.0517"/>
  </Wall>
  <Wall Height="1">
    <Corner X="11.0023" Y="188.1597"/>
    <Corner X="13.5818" Y="188.1597"/>
    <Corner X="13.5818" Y="188.3597"/>
    <Corner X="11.2023" Y="188.3597"/>
    <Corner X="11.2023" Y="190.7851"/>
    <Corner X="11.0023" Y="190.7851"/>
  </Wall>
  <Wall Height="1">
    <Corner X="195.5757" Y="545.2607"/>
    <Corner X="198.6173" Y="545.2607"/>
    <Corner X="198.6173" Y="545.4607"/>
    <Corner X="195.7757" Y="545.4607"/>
    <Corner X="195.7757" Y="547.7375"/>
    <Corner X="195.5757" Y="547.7375"/>
  </Wall>
  <Wall Height="1">
    <Corner X="165.0281" Y="32.7193"/>
    <Corner X="167.7411" Y="32.7193"/>
    <Corner X="167.7411" Y="32.9193"/>
    <Corner X="165.2281" Y="32.9193"/>
    <Corner X="165.2281" Y="35.0056"/>
    <Corner X="165.0281" Y="35.0056"/>
  </Wall>
  <Wall Height="1">
    <Corner X="520.1259" Y="278.7206"/>
    <Corner X="523.2126" Y="278.7206"/>
    <Corner X="523.2126" Y="278.9206"/>
    <Corner X="520.3259" Y="278.9206"/>
    <Corner X="520.3259" Y="281.0670"/>
    <Corner X="520.1259" Y="281.0670"/>
  </Wall>
  <Wall Height="1">
    <Corner X="589.0193" Y="366.8272"/>
    <Corner X="592.3673" Y="366.8272"/>
    <Corner X="592.3673" Y="367.0272"/>
    <Corner X="589.2193" Y="367.0272"/>
    <Corner X="589.2193" Y="369.9603"/>
    <Corner X="589.0193" Y="369.9603"/>
  </Wall>
  <Wall Height="1">
    <Corner X="166.8009" Y="69.1433"/>
    <Corner X="169.0172" Y="69.1433"/>
    <Corner X="169.0172" Y="69.3433"/>
    <Corner X="167.0009" Y="69.3433"/>
    <Corner X="167.0009" Y="71.7485"/>
    <Corner X="166.8009" Y="71.7485"/>
  </Wall>
  <Wall Height="1">
    <Corner X="30.5925" Y="580.8388"/>
    <Corner X="33.8171" Y="580.8388"/>
    <Corner X="33.8171" Y="581.0388"/>
    <Corner X="30.7925" Y="581.0388"/>
    <Corner X="30.7925" Y="584.4167"/>
    <Corner X="30.5925" Y="584.4167"/>
  </Wall>
  <Wall Height="1">
    <Corner X="479.8023" Y="297.1473"/>
    <Corner X="482.2936" Y="297.1473"/>
    <Corner X="482.2936" Y="297.3473"/>
    <Corner X="480.0023" Y="297.3473"/>
    <Corner X="480.0023" Y="299.7883"/>
    <Corner X="479.8023" Y="299.7883"/>
  </Wall>
  <Wall Height="1">
    <Corner X="432.6891" Y="371.2546"/>
    <Corner X="435.5395" Y="371.2546"/>
    <Corner X="435.5395" Y="371.4546"/>
    <Corner X="432.8891" Y="371.4546"/>
    <Corner X="432.8891" Y="373.7681"/>
    <Corner X="432.6891" Y="373.7681"/>
  </Wall>
  <Wall Height="1">
    <Corner X="497.5184" Y="151.7465"/>
    <Corner X="501.3686" Y="151.7465"/>
    <Corner X="501.3686" Y="151.9465"/>
    <Corner X="497.7184" Y="151.9465"/>
    <Corner X="497.7184" Y="154.0933"/>
    <Corner X="497.5184" Y="154.0933"/>
  </Wall>
  <Wall Height="1">
    <Corner X="523.4322" Y="9.8502"/>
    <Corner X="526.1632" Y="9.8502"/>
    <Corner X="526.1632" Y="10.0502"/>
    <Corner X="523.6322" Y="10.0502"/>
    <Corner X="523.6322" Y="12.6736"/>
    <Corner X="523.4322" Y="12.6736"/>
  </Wall>
  <Wall Height="1">
    <Corner X="433.3118" Y="32.4665"/>
    <Corner X="436.8823" Y="32.4665"/>
    <Corner X="436.8823" Y="32.6665"/>
    <Corner X="433.5118" Y="32.6665"/>
    <Corner X="433.5118" Y="36.3067"/>
    <Corner X="433.3118" Y="36.3067"/>
  </Wall>
  <Wall Height="1">
    <Corner X="28.3926" Y="303.1734"/>
    <Corner X="31.8263" Y="303.1734"/>
    <Corner X="31.8263" Y="303.3734"/>
    <Corner X="28.5926" Y="303.3734"/>
    <Corner X="28.5926" Y="306.3988"/>
    <Corner X="28.3926" Y="306.3988"/>
  </Wall>
  <Wall Height="1">
    <Corner X="265.1723" Y="214.7731"/>
    <Corner X="268.7473" Y="214.7731"/>
    <Corner X="268.7473" Y="214.9731"/>
    <Corner X="265.3723" Y="214.9731"/>
    <Corner X="265.3723" Y="218.5690"/>
    <Corner X="265.1723" Y="218.5690"/>
  </Wall>
  <Wall Height="1">
    <Corner X="14.2200" Y="321.5332"/>
    <Corner X="18.1406" Y="321.5332"/>
    <Corner X="18.1406" Y="321.7332"/>
    <Corner X="14.4200" Y="321.7332"/>
    <Corner X="14.4200" Y="324.7289"/>
    <Corner X="14.2200" Y="324.7289"/>
  </Wall>
  <Wall Height="1">
    <Corner X="91.0171" Y="207.7656"/>
    <Corner X="93.9196" Y="207.7656"/>
    <Corner X="93.9196" Y="207.9656"/>
    <Corner X="91.2171" Y="207.9656"/>
    <Corner X="91.2171" Y="209.8425"/>
    <Corner X="91.0171" Y="209.8425"/>
  </Wall>
  <Wall Height="1">
    <Corner X="176.8352" Y="345.1602"/>
    <Corner X="180.6761" Y="345.1602"/>
    <Corner X="180.6761" Y="345.3602"/>
    <Corner X="177.0352" Y="345.3602"/>
    <Corner X="177.0352" Y="348.2294"/>
    <Corner X="176.8352" Y="348.2294"/>
  </Wall>
  <Wall Height="1">
    <Corner X="606.4829" Y="350.7783"/>
    <Corner X="610.3944" Y="350.7783"/>
    <Corner X="610.3944" Y="350.9783"/>
    <Corner X="606.6829" Y="350.9783"/>
    <Corner X="606.6829" Y="353.1613"/>
    <Corner X="606.4829" Y="353.1613"/>
  </Wall>
  <Wall Height="1">
    <Corner X="327.4134" Y="72.9297"/>
    <Corner X="329.5796" Y="72.9297"/>
    <Corner X="329.5796" Y="73.1297"/>
    <Corner X="327.6134" Y="73.1297"/>
    <Corner X="327.6134" Y="76.7751"/>
    <Corner X="327.4134" Y="76.7751"/>
  </Wall>
  <Wall Height="1">
    <Corner X="552.0929" Y="486.2310"/>
    <Corner X="555.4758" Y="486.2310"/>
    <Corner X="555.4758" Y="486.4310"/>
    <Corner X="552.2929" Y="486.4310"/>
    <Corner X="552.2929" Y="489.7166"/>
    <Corner X="552.0929" Y="489.7166"/>
  </Wall>
  <Wall Height="1">
    <Corner X="249.4757" Y="7.7147"/>
    <Corner X="252.0417" Y="7.7147"/>
    <Corner X="252.0417" Y="7.9147"/>
    <Corner X="249.6757" Y="7.9147"/>
    <Corner X="249.6757" Y="10.3652"/>
    <Corner X="249.4757" Y="10.3652"/>
  </Wall>
  <Wall Height="1">
    <Corner X="403.5930" Y="619.1322"/>
    <Corner X="406.4989" Y="619.1322"/>
    <Corner X="406.4989" Y="619.3322"/>
    <Corner X="403.7930" Y="619.3322"/>
    <Corner X="403.7930" Y="622.6502"/>
    <Corner X="403.5930" Y="622.6502"/>
  </Wall>
  <Wall Height="1">
    <Corner X="426.5839" Y="17.0521"/>
    <Corner X="430.5440" Y="17.0521"/>
    <Corner X="430.5440" Y="17.2521"/>
    <Corner X="426.7839" Y="17.2521"/>
    <Corner X="426.7839" Y="19.3010"/>
    <Corner X="426.5839" Y="19.3010"/>
  </Wall>
  <Wall Height="1">
    <Corner X="167.6840" Y="384.0017"/>
    <Corner X="170.3789" Y="384.0017"/>
    <Corner X="170.3789" Y="384.2017"/>
    <Corner X="167.8840" Y="384.2017"/>
    <Corner X="167.8840" Y="387.1180"/>
    <Corner X="167.6840" Y="387.1180"/>
  </Wall>
  <Wall Height="1">
    <Corner X="628.9552" Y="300.1533"/>
    <Corner X="631.9913" Y="300.1533"/>
    <Corner X="631.9913" Y="300.3533"/>
    <Corner X="629.1552" Y="300.3533"/>
    <Corner X="629.1552" Y="302.9715"/>
    <Corner X="628.9552" Y="302.9715"/>
  </Wall>
  <Wall Height="1">
    <Corner X="539.1450" Y="614.2814"/>
    <Corner X="542.2398" Y="614.2814"/>
    <Corner X="542.2398" Y="614.4814"/>
    <Corner X="539.3450" Y="614.4814"/>
    <Corner X="539.3450" Y="616.2815"/>
    <Corner X="539.1450" Y="616.2815"/>
  </Wall>
  <Wall Height="1">
    <Corner X="273.9870" Y="590.0532"/>
    <Corner X="276.7808" Y="590.0532"/>
    <Corner X="276.7808" Y="590.2532"/>
    <Corner X="274.1870" Y="590.2532"/>
    <Corner X="274.1870" Y="593.7113"/>
    <Corner X="273.9870" Y="593.7113"/>
  </Wall>
  <Wall Height="1">
    <Corner X="190.1117" Y="467.0012"/>
    <Corner X="192.2498" Y="467.0012"/>
    <Corner X="192.2498" Y="467.2012"/>
    <Corner X="190.3117" Y="467.2012"/>
    <Corner X="190.3117" Y="470.3925"/>
    <Corner X="190.1117" Y="470.3925"/>
  </Wall>
  <Wall Height="1">
    <Corner X="172.6163" Y="192.0173"/>
    <Corner X="176.5528" Y="192.0173"/>
    <Corner X="176.5528" Y="192.2173"/>
    <Corner X="172.8163" Y="192.2173"/>
    <Corner X="172.8163" Y="194.9253"/>
    <Corner X="172.6163" Y="194.9253"/>
  </Wall>
  <Wall Height="1">
    <Corner X="561.1308" Y="330.1115"/>
    <Corner X="563.9456" Y="330.1115"/>
    <Corner X="563.9456" Y="330.3115"/>
    <Corner X="561.3308" Y="330.3115"/>
    <Corner X="561.3308" Y="332.8009"/>
    <Corner X="561.1308" Y="332.8009"/>
  </Wall>
  <Wall Height="1">
    <Corner X="407.9648" Y="626.1958"/>
    <Corner X="411.8822" Y="626.1958"/>
    <Corner X="411.8822" Y="626.3958"/>
    <Corner X="408.1648" Y="626.3958"/>
    <Corner X="408.1648" Y="628.8619"/>
    <Corner X="407.9648" Y="628.8619"/>
  </Wall>
  <Wall Height="1">
    <Corner X="480.4450" Y="13.6028"/>
    <Corner X="483.4563" Y="13.6028"/>
    <Corner X="483.4563" Y="13.8028"/>
    <Corner X="480.6450" Y="13.8028"/>
    <Corner X="480.6450" Y="15.6254"/>
    <Corner X="480.4450" Y="15.6254"/>
  </Wall>
  <Wall Height="1">
    <Corner X="499.2980" Y="341.7005"/>
    <Corner X="502.5623" Y="341.7005"/>
    <Corner X="502.5623" Y="341.9005"/>
    <Corner X="499.4980" Y="341.9005"/>
    <Corner X="499.4980" Y="344.4230"/>
    <Corner X="499.2980" Y="344.4230"/>
  </Wall>
  <Wall Height="1">
    <Corner X="7.1564" Y="52.1934"/>
    <Corner X="11.1462" Y="52.1934"/>
    <Corner X="11.1462" Y="52.3934"/>
    <Corner X="7.3564" Y="52.3934"/>
    <Corner X="7.3564" Y="56.1680"/>
    <Corner X="7.1564" Y="56.1680"/>
  </Wall>
  <Wall Height="1">
    <Corner X="435.6228" Y="516.8328"/>
    <Corner X="439.3600" Y="516.8328"/>
    <Corner X="439.3600" Y="517.0328"/>
    <Corner X="435.8228" Y="517.0328"/>
    <Corner X="435.8228" Y="519.2677"/>
    <Corner X="435.6228" Y="519.2677"/>
  </Wall>
  <Wall Height="1">
    <Corner X="8.3957" Y="556.0913"/>
    <Corner X="12.2935" Y="556.0913"/>
    <Corner X="12.2935" Y="556.2913"/>
    <Corner X="8.5957" Y="556.2913"/>
    <Corner X="8.5957" Y="559.1356"/>
    <Corner X="8.3957" Y="559.1356"/>
  </Wall>
  <Wall Height="1">
    <Corner X="320.1906" Y="305.7774"/>
    <Corner X="322.6388" Y="305.7774"/>
    <Corner X="322.6388" Y="305.9774"/>
    <Corner X="320.3906" Y="305.9774"/>
    <Corner X="320.3906" Y="308.5160"/>
    <Corner X="320.1906" Y="308.5160"/>
  </Wall>
  <Wall Height="1">
    <Corner X="193.7467" Y="614.6543"/>
    <Corner X="195.7849" Y="614.6543"/>
    <Corner X="195.7849" Y="614.8543"/>
    <Corner X="193.9467" Y="614.8543"/>
    <Corner X="193.9467" Y="616.9675"/>
    <Corner X="193.7467" Y="616.9675"/>
  </Wall>
  <Wall Height="1">
    <Corner X="414.1769" Y="183.4542"/>
    <Corner X="417.0602" Y="183.4542"/>
    <Corner X="417.0602" Y="183.6542"/>
    <Corner X="414.3769" Y="183.6542"/>
    <Corner X="414.3769" Y="186.3641"/>
    <Corner X="414.1769" Y="186.3641"/>
  </Wall>
  <Wall Height="1">
    <Corner X="25.6372" Y="297.5694"/>
    <Corner X="29.2389" Y="297.5694"/>
    <Corner X="29.2389" Y="297.7694"/>
    <Corner X="25.8372" Y="297.7694"/>
    <Corner X="25.8372" Y="299.6218"/>
    <Corner X="25.6372" Y="299.6218"/>
  </Wall>
  <Wall Height="1">
    <Corner X="558.7805" Y="357.2356"/>
    <Corner X="562.4029" Y="357.2356"/>
    <Corner X="562.4029" Y="357.4356"/>
    <Corner X="558.9805" Y="357.4356"/>
    <Corner X="558.9805" Y="359.8276"/>
    <Corner X="558.7805" Y="359.8276"/>
  </Wall>
  <Wall Height="1">
    <Corner X="384.9582" Y="340.1265"/>
    <Corner X="388.8774" Y="340.1265"/>
    <Corner X="388.8774" Y="340.3265"/>
    <Corner X="385.1582" Y="340.3265"/>
    <Corner X="385.1582" Y="342.8352"/>
    <Corner X="384.9582" Y="342.8352"/>
  </Wall>
  <Wall Height="1">
    <Corner X="240.3093" Y="42.2000"/>
    <Corner X="242.4543" Y="42.2000"/>
    <Corner X="242.4543" Y="42.4000"/>
    <Corner X="240.5093" Y="42.4000"/>
    <Corner X="240.5093" Y="45.3615"/>
    <Corner X="240.3093" Y="45.3615"/>
  </Wall>
  <Wall Height="1">
    <Corner X="382.2725" Y="400.1821"/>
    <Corner X="384.7759" Y="400.1821"/>
    <Corner X="384.7759" Y="400.3821"/>
    <Corner X="382.4725" Y="400.3821"/>
    <Corner X="382.4725" Y="403.8086"/>
    <Corner X="382.2725" Y="403.8086"/>
  </Wall>
  <Wall Height="1">
    <Corner X="438.5275" Y="110.4165"/>
    <Corner X="441.2036" Y="110.4165"/>
    <Corner X="441.2036" Y="110.6165"/>
    <Corner X="438.7275" Y="110.6165"/>
    <Corner X="438.7275" Y="113.2399"/>
    <Corner X="438.5275" Y="113.2399"/>
  </Wall>
  <Wall Height="1">
    <Corner X="603.1400" Y="379.7652"/>
    <Corner X="606.8042" Y="379.7652"/>
    <Corner X="606.8042" Y="379.9652"/>
    <Corner X="603.3400" Y="379.9652"/>
    <Corner X="603.3400" Y="383.1746"/>
    <Corner X="603.1400" Y="383.1746"/>
  </Wall>
  <Wall Height="1">
    <Corner X="87.4636" Y="503.6515"/>
    <Corner X="91.4597" Y="503.6515"/>
    <Corner X="91.4597" Y="503.8515"/>
    <Corner X="87.6636" Y="503.8515"/>
    <Corner X="87.6636" Y="506.9510"/>
    <Corner X="87.4636" Y="506.9510"/>
  </Wall>
  <Wall Height="1">
    <Corner X="163.3599" Y="501.2403"/>
    <Corner X="166.6102" Y="501.2403"/>
    <Corner X="166.6102" Y="501.4403"/>
    <Corner X="163.5599" Y="501.4403"/>
    <Corner X="163.5599" Y="503.3381"/>
    <Corner X="163.3599" Y="503.3381"/>
  </Wall>
  <Wall Height="1">
    <Corner X="555.9150" Y="604.3661"/>
    <Corner X="558.4680" Y="604.3661"/>
    <Corner X="558.4680" Y="604.5661"/>
    <Corner X="556.1150" Y="604.5661"/>
    <Corner X="556.1150" Y="607.2763"/>
    <Corner X="555.9150" Y="607.2763"/>
  </Wall>
  <Wall Height="1">
    <Corner X="323.8549" Y="619.4324"/>
    <Corner X="326.1501" Y="619.4324"/>
    <Corner X="326.1501" Y="619.6324"/>
    <Corner X="324.0549" Y="619.6324"/>
    <Corner X="324.0549" Y="622.7181"/>
    <Corner X="323.8549" Y="622.7181"/>
  </Wall>
  <Wall Height="1">
    <Corner X="486.9763" Y="276.3718"/>
    <Corner X="490.3868" Y="276.3718"/>
    <Corner X="490.3868" Y="276.5718"/>
    <Corner X="487.1763" Y="276.5718"/>
    <Corner X="487.1763" Y="280.0239"/>
    <Corner X="486.9763" Y="280.0239"/>
  </Wall>
  <Wall Height="1">
    <Corner X="207.0271" Y="356.3526"/>
    <Corner X="209.7710" Y="356.3526"/>
    <Corner X="209.7710" Y="356.5526"/>
    <Corner X="207.2271" Y="356.5526"/>
    <Corner X="207.2271" Y="360.2618"/>
    <Corner X="207.0271" Y="360.2618"/>
  </Wall>
  <Wall Height="1">
    <Corner X="270.8700" Y="139.9620"/>
    <Corner X="273.1316" Y="139.9620"/>
    <Corner X="273.1316" Y="140.1620"/>
    <Corner X="271.0700" Y="140.1620"/>
    <Corner X="271.0700" Y="143.0622"/>
    <Corner X="270.8700" Y="143.0622"/>
  </Wall>
  <Wall Height="1">
    <Corner X="443.8266" Y="570.4241"/>
    <Corner X="445.8844" Y="570.4241"/>
    <Corner X="445.8844" Y="570.6241"/>
    <Corner X="444.0266" Y="570.6241"/>
    <Corner X="444.0266" Y="572.8488"/>
    <Corner X="443.8266" Y="572.8488"/>
  </Wall>
  <Wall Height="1">
    <Corner X="291.5894" Y="187.6900"/>
    <Corner X="294.5721" Y="187.6900"/>
    <Corner X="294.5721" Y="187.8900"/>
    <Corner X="291.7894" Y="187.8900"/>
    <Corner X="291.7894" Y="190.2447"/>
    <Corner X="291.5894" Y="190.2447"/>
  </Wall>
  <Wall Height="1">
    <Corner X="562.1816" Y="419.7645"/>
    <Corner X="565.1575" Y="419.7645"/>
    <Corner X="565.1575" Y="419.9645"/>
    <Corner X="562.3816" Y="419.9645"/>
    <Corner X="562.3816" Y="422.8559"/>
    <Corner X="562.1816" Y="422.8559"/>
  </Wall>
  <Wall Height="1">
    <Corner X="509.5566" Y="91.1639"/>
    <Corner X="513.0169" Y="91.1639"/>
    <Corner X="513.0169" Y="91.3639"/>
    <Corner X="509.7566" Y="91.3639"/>
    <Corner X="509.7566" Y="94.9967"/>
    <Corner X="509.5566" Y="94.9967"/>
  </Wall>
  <Wall Height="1">
    <Corner X="512.8502" Y="144.3927"/>
    <Corner X="515.1250" Y="144.3927"/>
    <Corner X="515.1250" Y="144.5927"/>
    <Corner X="513.0502" Y="144.5927"/>
    <Corner X="513.0502" Y="147.6563"/>
    <Corner X="512.8502" Y="147.6563"/>
  </Wall>
  <Wall Height="1">
    <Corner X="226.1817" Y="14.3914"/>
    <Corner X="229.6283" Y="14.3914"/>
    <Corner X="229.6283" Y="14.5914"/>
    <Corner X="226.3817" Y="14.5914"/>
    <Corner X="226.3817" Y="17.2881"/>
    <Corner X="226.1817" Y="17.2881"/>
  </Wall>
  <Wall Height="1">
    <Corner X="425.6862" Y="113.3126"/>
    <Corner X="429.6786" Y="113.3126"/>
    <Corner X="429.6786" Y="113.5126"/>
    <Corner X="425.8862" Y="113.5126"/>
    <Corner X="425.8862" Y="116.7386"/>
    <Corner X="425.6862" Y="116.7386"/>
  </Wall>
  <Wall Height="1">
    <Corner X="424.7682" Y="587.7357"/>
    <Corner X="427.8503" Y="587.7357"/>
    <Corner X="427.8503" Y="587.9357"/>
    <Corner X="424.9682" Y="587.9357"/>
    <Corner X="424.9682" Y="590.6479"/>
    <Corner X="424.7682" Y="590.6479"/>
  </Wall>
  <Wall Height="1">
    <Corner X="579.4093" Y="297.7496"/>
    <Corner X="582.2125" Y="297.7496"/>
    <Corner X="582.2125" Y="297.9496"/>
    <Corner X="579.6093" Y="297.9496"/>
    <Corner X="579.6093" Y="300.2103"/>
    <Corner X="579.4093" Y="300.2103"/>
  </Wall>
  <Wall Height="1">
    <Corner X="44.5124" Y="145.4025"/>
    <Corner X="48.1598" Y="145.4025"/>
    <Corner X="48.1598" Y="145.6025"/>
    <Corner X="44.7124" Y="145.6025"/>
    <Corner X="44.7124" Y="147.9748"/>
    <Corner X="44.5124" Y="147.9748"/>
  </Wall>
  <Wall Height="1">
    <Corner X="153.8599" Y="60.6547"/>
    <Corner X="157.3804" Y="60.6547"/>
    <Corner X="157.3804" Y="60.8547"/>
    <Corner X="154.0599" Y="60.8547"/>
    <Corner X="154.0599" Y="63.6919"/>
    <Corner X="153.8599" Y="63.6919"/>
  </Wall>
  <Wall Height="1">
    <Corner X="250.4906" Y="520.2749"/>
    <Corner X="253.0731" Y="520.2749"/>
    <Corner X="253.0731" Y="520.4749"/>
    <Corner X="250.6906" Y="520.4749"/>
    <Corner X="250.6906" Y="523.1177"/>
    <Corner X="250.4906" Y="523.1177"/>
  </Wall>
  <Wall Height="1">
    <Corner X="39.6554" Y="482.1231"/>
    <Corner X="41.7682" Y="482.1231"/>
    <Corner X="41.7682" Y="482.3231"/>
    <Corner X="39.8554" Y="482.3231"/>
    <Corner X="39.8554" Y="485.5680"/>
    <Corner X="39.6554" Y="485.5680"/>
  </Wall>
  <Wall Height="1">
    <Corner X="262.5755" Y="338.5426"/>
    <Corner X="264.7905" Y="338.5426"/>
    <Corner X="264.7905" Y="338.7426"/>
    <Corner X="262.7755" Y="338.7426"/>
    <Corner X="262.7755" Y="341.1842"/>
    <Corner X="262.5755" Y="341.1842"/>
  </Wall>
  <Wall Height="1">
    <Corner X="113.9684" Y="315.3553"/>
    <Corner X="117.9537" Y="315.3553"/>
    <Corner X="117.9537" Y="315.5553"/>
    <Corner X="114.1684" Y="315.5553"/>
    <Corner X="114.1684" Y="318.8210"/>
    <Corner X="113.9684" Y="318.8210"/>
  </Wall>
  <Wall Height="1">
    <Corner X="13.0050" Y="324.6815"/>
    <Corner X="15.8026" Y="324.6815"/>
    <Corner X="15.8026" Y="324.8815"/>
    <Corner X="13.2050" Y="324.8815"/>
    <Corner X="13.2050" Y="327.2576"/>
    <Corner X="13.0050" Y="327.2576"/>
  </Wall>
  <Wall Height="1">
    <Corner X="248.4147" Y="437.4536"/>
    <Corner X="250.4484" Y="437.4536"/>
    <Corner X="250.4484" Y="437.6536"/>
    <Corner X="248.6147" Y="437.6536"/>
    <Corner X="248.6147" Y="439.7026"/>
    <Corner X="248.4147" Y="439.7026"/>
  </Wall>
  <Wall Height="1">
    <Corner X="15.4558" Y="30.6426"/>
    <Corner X="18.5464" Y="30.6426"/>
    <Corner X="18.5464" Y="30.8426"/>
    <Corner X="15.6558" Y="30.8426"/>
    <Corner X="15.6558" Y="32.8839"/>
    <Corner X="15.4558" Y="32.8839"/>
  </Wall>
  <Wall Height="1">
    <Corner X="424.9459" Y="382.1346"/>
    <Corner X="428.9080" Y="382.1346"/>
    <Corner X="428.9080" Y="382.3346"/>
    <Corner X="425.1459" Y="382.3346"/>
    <Corner X="425.1459" Y="384.2243"/>
    <Corner X="424.9459" Y="384.2243"/>
  </Wall>
  <Wall Height="1">
    <Corner X="205.6875" Y="132.0162"/>
    <Corner X="209.4470" Y="132.0162"/>
    <Corner X="209.4470" Y="132.2162"/>
    <Corner X="205.8875" Y="132.2162"/>
    <Corner X="205.8875" Y="134.6963"/>
    <Corner X="205.6875" Y="134.6963"/>
  </Wall>
  <Wall Height="1">
    <Corner X="196.3819" Y="557.8839"/>
    <Corner X="200.1715" Y="557.8839"/>
    <Corner X="200.1715" Y="558.0839"/>
    <Corner X="196.5819" Y="558.0839"/>
    <Corner X="196.5819" Y="560.6280"/>
    <Corner X="196.3819" Y="560.6280"/>
  </Wall>
  <Wall Height="1">
    <Corner X="373.6633" Y="247.6174"/>
    <Corner X="377.5595" Y="247.6174"/>
    <Corner X="377.5595" Y="247.8174"/>
    <Corner X="373.8633" Y="247.8174"/>
    <Corner X="373.8633" Y="251.4300"/>
    <Corner X="373.6633" Y="251.4300"/>
  </Wall>
  <Wall Height="1">
    <Corner X="90.5957" Y="26.1884"/>
    <Corner X="93.8976" Y="26.1884"/>
    <Corner X="93.8976" Y="26.3884"/>
    <Corner X="90.7957" Y="26.3884"/>
    <Corner X="90.7957" Y="29.3124"/>
    <Corner X="90.5957" Y="29.3124"/>
  </Wall>
  <Wall Height="1">
    <Corner X="481.9872" Y="13.8615"/>
    <Corner X="484.1152" Y="13.8615"/>
    <Corner X="484.1152" Y="14.0615"/>
    <Corner X="482.1872" Y="14.0615"/>
    <Corner X="482.1872" Y="17.7010"/>
    <Corner X="481.9872" Y="17.7010"/>
  </Wall>
  <Wall Height="1">
    <Corner X="628.6933" Y="111.2673"/>
    <Corner X="631.9453" Y="111.2673"/>
    <Corner X="631.9453" Y="111.4673"/>
    <Corner X="628.8933" Y="111.4673"/>
    <Corner X="628.8933" Y="114.0929"/>
    <Corner X="628.6933" Y="114.0929"/>
  </Wall>
  <Wall Height="1">
    <Corner X="480.8729" Y="271.7571"/>
    <Corner X="483.6914" Y="271.7571"/>
    <Corner X="483.6914" Y="271.9571"/>
    <Corner X="481.0729" Y="271.9571"/>
    <Corner X="481.0729" Y="275.6813"/>
    <Corner X="480.8729" Y="275.6813"/>
  </Wall>
  <Wall Height="1">
    <Corner X="80.2229" Y="625.7997"/>
    <Corner X="83.0853" Y="625.7997"/>
    <Corner X="83.0853" Y="625.9997"/>
    <Corner X="80.4229" Y="625.9997"/>
    <Corner X="80.4229" Y="629.1543"/>
    <Corner X="80.2229" Y="629.1543"/>
  </Wall>
  <Wall Height="1">
    <Corner X="624.0895" Y="209.4123"/>
    <Corner X="626.4948" Y="209.4123"/>
    <Corner X="626.4948" Y="209.6123"/>
    <Corner X="624.2895" Y="209.6123"/>
    <Corner X="624.2895" Y="211.9394"/>
    <Corner X="624.0895" Y="211.9394"/>
  </Wall>
  <Wall Height="1">
    <Corner X="265.4245" Y="63.1364"/>
    <Corner X="267.5482" Y="63.1364"/>
    <Corner X="267.5482" Y="63.3364"/>
    <Corner X="265.6245" Y="63.3364"/>
    <Corner X="265.6245" Y="66.5462"/>
    <Corner X="265.4245" Y="66.5462"/>
  </Wall>
  <Wall Height="1">
    <Corner X="45.6314" Y="290.7012"/>
    <Corner X="49.0123" Y="290.7012"/>
    <Corner X="49.0123" Y="290.9012"/>
    <Corner X="45.8314" Y="290.9012"/>
    <Corner X="45.8314" Y="292.9720"/>
    <Corner X="45.6314" Y="292.9720"/>
  </Wall>
  <Wall Height="1">
    <Corner X="419.9778" Y="380.0863"/>
    <Corner X="421.9963" Y="380.0863"/>
    <Corner X="421.9963" Y="380.2863"/>
    <Corner X="420.1778" Y="380.2863"/>
    <Corner X="420.1778" Y="383.6201"/>
    <Corner X="419.9778" Y="383.6201"/>
  </Wall>
  <Wall Height="1">
    <Corner X="218.0506" Y="523.6206"/>
    <Corner X="221.7741" Y="523.6206"/>
    <Corner X="221.7741" Y="523.8206"/>
    <Corner X="218.2506" Y="523.8206"/>
    <Corner X="218.2506" Y="526.9838"/>
    <Corner X="218.0506" Y="526.9838"/>
  </Wall>
  <Wall Height="1">
    <Corner X="288.7287" Y="529.8251"/>
    <Corner X="292.3923" Y="529.8251"/>
    <Corner X="292.3923" Y="530.0251"/>
    <Corner X="288.9287" Y="530.0251"/>
    <Corner X="288.9287" Y="532.1803"/>
    <Corner X="288.7287" Y="532.1803"/>
  </Wall>
  <Wall Height="1">
    <Corner X="323.7947" Y="613.6398"/>
    <Corner X="326.4547" Y="613.6398"/>
    <Corner X="326.4547" Y="613.8398"/>
    <Corner X="323.9947" Y="613.8398"/>
    <Corner X="323.9947" Y="616.2663"/>
    <Corner X="323.7947" Y="616.2663"/>
  </Wall>
  <Wall Height="1">
    <Corner X="350.8267" Y="550.9575"/>
    <Corner X="353.5574" Y="550.9575"/>
    <Corner X="353.5574" Y="551.1575"/>
    <Corner X="351.0267" Y="551.1575"/>
    <Corner X="351.0267" Y="553.9666"/>
    <Corner X="350.8267" Y="553.9666"/>
  </Wall>
  <Wall Height="1">
    <Corner X="82.7294" Y="152.8843"/>
    <Corner X="85.7053" Y="152.8843"/>
    <Corner X="85.7053" Y="153.0843"/>
    <Corner X="82.9294" Y="153.0843"/>
    <Corner X="82.9294" Y="154.9349"/>
    <Corner X="82.7294" Y="154.9349"/>
  </Wall>
  <Wall Height="1">
    <Corner X="218.2924" Y="493.5916"/>
    <Corner X="222.2734" Y="493.5916"/>
    <Corner X="222.2734" Y="493.7916"/>
    <Corner X="218.4924" Y="493.7916"/>
    <Corner X="218.4924" Y="496.5799"/>
    <Corner X="218.2924" Y="496.5799"/>
  </Wall>
  <Wall Height="1">
    <Corner X="12.9372" Y="386.3478"/>
    <Corner X="16.4669" Y="386.3478"/>
    <Corner X="16.4669" Y="386.5478"/>
    <Corner X="13.1372" Y="386.5478"/>
    <Corner X="13.1372" Y="390.1968"/>
    <Corner X="12.9372" Y="390.1968"/>
  </Wall>
  <Wall Height="1">
    <Corner X="455.2480" Y="358.3786"/>
    <Corner X="458.7080" Y="358.3786"/>
    <Corner X="458.7080" Y="358.5786"/>
    <Corner X="455.4480" Y="358.5786"/>
    <Corner X="455.4480" Y="361.0325"/>
    <Corner X="455.2480" Y="361.0325"/>
  </Wall>
  <Wall Height="1">
    <Corner X="277.3069" Y="212.0907"/>
    <Corner X="280.7988" Y="212.0907"/>
    <Corner X="280.7988" Y="212.2907"/>
    <Corner X="277.5069" Y="212.2907"/>
    <Corner X="277.5069" Y="214.4008"/>
    <Corner X="277.3069" Y="214.4008"/>
  </Wall>
  <Wall Height="1">
    <Corner X="266.7256" Y="461.1049"/>
    <Corner X="269.4942" Y="461.1049"/>
    <Corner X="269.4942" Y="461.3049"/>
    <Corner X="266.9256" Y="461.3049"/>
    <Corner X="266.9256" Y="464.8761"/>
    <Corner X="266.7256" Y="464.8761"/>
  </Wall>
  <Wall Height="1">
    <Corner X="576.7239" Y="595.6816"/>
    <Corner X="579.7463" Y="595.6816"/>
    <Corner X="579.7463" Y="595.8816"/>
    <Corner X="576.9239" Y="595.8816"/>
    <Corner X="576.9239" Y="598.1298"/>
    <Corner X="576.7239" Y="598.1298"/>
  </Wall>
  <Wall Height="1">
    <Corner X="527.7884" Y="498.9742"/>
    <Corner X="531.5115" Y="498.9742"/>
    <Corner X="531.5115" Y="499.1742"/>
    <Corner X="527.9884" Y="499.1742"/>
    <Corner X="527.9884" Y="501.9452"/>
    <Corner X="527.7884" Y="501.9452"/>
  </Wall>
  <Wall Height="1">
    <Corner X="248.0671" Y="387.8399"/>
    <Corner X="250.6661" Y="387.8399"/>
    <Corner X="250.6661" Y="388.0399"/>
    <Corner X="248.2671" Y="388.0399"/>
    <Corner X="248.2671" Y="391.0843"/>
    <Corner X="248.0671" Y="391.0843"/>
  </Wall>
  <Wall Height="1">
    <Corner X="37.8967" Y="123.9825"/>
    <Corner X="39.9136" Y="123.9825"/>
    <Corner X="39.9136" Y="124.1825"/>
    <Corner X="38.0967" Y="124.1825"/>
    <Corner X="38.0967" Y="126.2773"/>
    <Corner X="37.8967" Y="126.2773"/>
  </Wall>
  <Wall Height="1">
    <Corner X="440.7638" Y="500.1330"/>
    <Corner X="443.8429" Y="500.1330"/>
    <Corner X="443.8429" Y="500.3330"/>
    <Corner X="440.9638" Y="500.3330"/>
    <Corner X="440.9638" Y="502.6884"/>
    <Corner X="440.7638" Y="502.6884"/>
  </Wall>
  <Wall Height="1">
    <Corner X="20.3311" Y="215.1655"/>
    <Corner X="23.5241" Y="215.1655"/>
    <Corner X="23.5241" Y="215.3655"/>
    <Corner X="20.5311" Y="215.3655"/>
    <Corner X="20.5311" Y="218.8756"/>
    <Corner X="20.3311" Y="218.8756"/>
  </Wall>
  <Wall Height="1">
    <Corner X="261.4138" Y="228.4354"/>
    <Corner X="264.0643" Y="228.4354"/>
    <Corner X="264.0643" Y="228.6354"/>
    <Corner X="261.6138" Y="228.6354"/>
    <Corner X="261.6138" Y="230.9025"/>
    <Corner X="261.4138" Y="230.9025"/>
  </Wall>
  <Wall Height="1">
    <Corner X="499.3589" Y="400.7851"/>
    <Corner X="501.8409" Y="400.7851"/>
    <Corner X="501.8409" Y="400.9851"/>
    <Corner X="499.5589" Y="400.9851"/>
    <Corner X="499.5589" Y="404.7782"/>
    <Corner X="499.3589" Y="404.7782"/>
  </Wall>
  <Wall Height="1">
    <Corner X="548.4020" Y="46.7671"/>
    <Corner X="551.1920" Y="46.7671"/>
    <Corner X="551.1920" Y="46.9671"/>
    <Corner X="548.6020" Y="46.9671"/>
    <Corner X="548.6020" Y="49.0859"/>
    <Corner X="548.4020" Y="49.0859"/>
  </Wall>
  <Wall Height="1">
    <Corner X="316.0262" Y="468.9840"/>
    <Corner X="319.3014" Y="468.9840"/>
    <Corner X="319.3014" Y="469.1840"/>
    <Corner X="316.2262" Y="469.1840"/>
    <Corner X="316.2262" Y="471.4616"/>
    <Corner X="316.0262" Y="471.4616"/>
  </Wall>
  <Wall Height="1">
    <Corner X="291.6043" Y="608.5871"/>
    <Corner X="293.8211" Y="608.5871"/>
    <Corner X="293.8211" Y="608.7871"/>
    <Corner X="291.8043" Y="608.7871"/>
    <Corner X="291.8043" Y="612.3143"/>
    <Corner X="291.6043" Y="612.3143"/>
  </Wall>
  <Wall Height="1">
    <Corner X="182.6201" Y="413.8348"/>
    <Corner X="184.8919" Y="413.8348"/>
    <Corner X="184.8919" Y="414.0348"/>
    <Corner X="182.8201" Y="414.0348"/>
    <Corner X="182.8201" Y="417.6001"/>
    <Corner X="182.6201" Y="417.6001"/>
  </Wall>
  <Wall Height="1">
    <Corner X="264.2779" Y="197.9855"/>
    <Corner X="266.7445" Y="197.9855"/>
    <Corner X="266.7445" Y="198.1855"/>
    <Corner X="264.4779" Y="198.1855"/>
    <Corner X="264.4779" Y="201.0823"/>
    <Corner X="264.2779" Y="201.0823"/>
  </Wall>
  <Wall Height="1">
    <Corner X="471.6302" Y="109.6027"/>
    <Corner X="475.2815" Y="109.6027"/>
    <Corner X="475.2815" Y="109.8027"/>
    <Corner X="471.8302" Y="109.8027"/>
    <Corner X="471.8302" Y="112.0529"/>
    <Corner X="471.6302" Y="112.0529"/>
  </Wall>
  <Wall Height="1">
    <Corner X="366.4921" Y="458.7641"/>
    <Corner X="368.8434" Y="458.7641"/>
    <Corner X="368.8434" Y="458.9641"/>
    <Corner X="366.6921" Y="458.9641"/>
    <Corner X="366.6921" Y="460.8391"/>
    <Corner X="366.4921" Y="460.8391"/>
  </Wall>
  <Wall Height="1">
    <Corner X="520.0537" Y="358.1831"/>
    <Corner X="523.4024" Y="358.1831"/>
    <Corner X="523.4024" Y="358.3831"/>
    <Corner X="520.2537" Y="358.3831"/>
    <Corner X="520.2537" Y="362.0495"/>
    <Corner X="520.0537" Y="362.0495"/>
  </Wall>
  <Wall Height="1">
    <Corner X="550.2589" Y="219.0404"/>
    <Corner X="553.0981" Y="219.0404"/>
    <Corner X="553.0981" Y="219.2404"/>
    <Corner X="550.4589" Y="219.2404"/>
    <Corner X="550.4589" Y="222.8976"/>
    <Corner X="550.2589" Y="222.8976"/>
  </Wall>
  <Wall Height="1">
    <Corner X="511.8424" Y="515.7783"/>
    <Corner X="514.6475" Y="515.7783"/>
    <Corner X="514.6475" Y="515.9783"/>
    <Corner X="512.0424" Y="515.9783"/>
    <Corner X="512.0424" Y="519.4491"/>
    <Corner X="511.8424" Y="519.4491"/>
  </Wall>
  <Wall Height="1">
    <Corner X="441.5100" Y="71.7057"/>
    <Corner X="443.7002" Y="71.7057"/>
    <Corner X="443.7002" Y="71.9057"/>
    <Corner X="441.7100" Y="71.9057"/>
    <Corner X="441.7100" Y="73.8215"/>
    <Corner X="441.5100" Y="73.8215"/>
  </Wall>
  <Wall Height="1">
    <Corner X="92.9631" Y="507.9475"/>
    <Corner X="96.6508" Y="507.9475"/>
    <Corner X="96.6508" Y="508.1475"/>
    <Corner X="93.1631" Y="508.1475"/>
    <Corner X="93.1631" Y="511.5478"/>
    <Corner X="92.9631" Y="511.5478"/>
  </Wall>
  <Wall Height="1">
    <Corner X="121.9325" Y="283.3478"/>
    <Corner X="124.1971" Y="283.3478"/>
    <Corner X="124.1971" Y="283.5478"/>
    <Corner X="122.1325" Y="283.5478"/>
    <Corner X="122.1325" Y="285.5583"/>
    <Corner X="121.9325" Y="285.5583"/>
  </Wall>
  <Wall Height="1">
    <Corner X="577.3605" Y="167.9544"/>
    <Corner X="580.1848" Y="167.9544"/>
    <Corner X="580.1848" Y="168.1544"/>
    <Corner X="577.5605" Y="168.1544"/>
    <Corner X="577.5605" Y="170.8732"/>
    <Corner X="577.3605" Y="170.8732"/>
  </Wall>
  <Wall Height="1">
    <Corner X="61.9266" Y="540.1236"/>
    <Corner X="64.1882" Y="540.1236"/>
    <Corner X="64.1882" Y="540.3236"/>
    <Corner X="62.1266" Y="540.3236"/>
    <Corner X="62.1266" Y="543.5242"/>
    <Corner X="61.9266" Y="543.5242"/>
  </Wall>
  <Wall Height="1">
    <Corner X="268.8964" Y="34.4466"/>
    <Corner X="271.4892" Y="34.4466"/>
    <Corner X="271.4892" Y="34.6466"/>
    <Corner X="269.0964" Y="34.6466"/>
    <Corner X="269.0964" Y="36.4567"/>
    <Corner X="268.8964" Y="36.4567"/>
  </Wall>
  <Wall Height="1">
    <Corner X="175.0952" Y="568.2035"/>
    <Corner X="177.8376" Y="568.2035"/>
    <Corner X="177.8376" Y="568.4035"/>
    <Corner X="175.2952" Y="568.4035"/>
    <Corner X="175.2952" Y="570.9564"/>
    <Corner X="175.0952" Y="570.9564"/>
  </Wall>
  <Wall Height="1">
    <Corner X="137.0411" Y="146.0690"/>
    <Corner X="139.5441" Y="146.0690"/>
    <Corner X="139.5441" Y="146.2690"/>
    <Corner X="137.2411" Y="146.2690"/>
    <Corner X="137.2411" Y="148.1515"/>
    <Corner X="137.0411" Y="148.1515"/>
  </Wall>
  <Wall Height="1">
    <Corner X="101.8031" Y="330.7488"/>
    <Corner X="105.7114" Y="330.7488"/>
    <Corner X="105.7114" Y="330.9488"/>
    <Corner X="102.0031" Y="330.9488"/>
    <Corner X="102.0031" Y="334.4196"/>
    <Corner X="101.8031" Y="334.4196"/>
  </Wall>
  <Wall Height="1">
    <Corner X="367.4788" Y="337.5833"/>
    <Corner X="370.7477" Y="337.5833"/>
    <Corner X="370.7477" Y="337.7833"/>
    <Corner X="367.6788" Y="337.7833"/>
    <Corner X="367.6788" Y="340.6129"/>
    <Corner X="367.4788" Y="340.6129"/>
  </Wall>
  <Wall Height="1">
    <Corner X="617.1472" Y="216.2317"/>
    <Corner X="621.0603" Y="216.2317"/>
    <Corner X="621.0603" Y="216.4317"/>
    <Corner X="617.3472" Y="216.4317"/>
    <Corner X="617.3472" Y="218.6180"/>
    <Corner X="617.1472" Y="218.6180"/>
  </Wall>
  <Wall Height="1">
    <Corner X="291.6698" Y="258.0594"/>
    <Corner X="294.4472" Y="258.0594"/>
    <Corner X="294.4472" Y="258.2594"/>
    <Corner X="291.8698" Y="258.2594"/>
    <Corner X="291.8698" Y="260.8790"/>
    <Corner X="291.6698" Y="260.8790"/>
  </Wall>
  <Wall Height="1">
    <Corner X="418.2259" Y="103.6838"/>
    <Corner X="421.3436" Y="103.6838"/>
    <Corner X="421.3436" Y="103.8838"/>
    <Corner X="418.4259" Y="103.8838"/>
    <Corner X="418.4259" Y="107.2148"/>
    <Corner X="418.2259" Y="107.2148"/>
  </Wall>
  <Wall Height="1">
    <Corner X="316.6795" Y="447.0183"/>
    <Corner X="320.5303" Y="447.0183"/>
    <Corner X="320.5303" Y="447.2183"/>
    <Corner X="316.8795" Y="447.2183"/>
    <Corner X="316.8795" Y="450.3786"/>
    <Corner X="316.6795" Y="450.3786"/>
  </Wall>
  <Wall Height="1">
    <Corner X="38.2501" Y="102.5256"/>
    <Corner X="41.4642" Y="102.5256"/>
    <Corner X="41.4642" Y="102.7256"/>
    <Corner X="38.4501" Y="102.7256"/>
    <Corner X="38.4501" Y="105.2711"/>
    <Corner X="38.2501" Y="105.2711"/>
  </Wall>
  <Wall Height="1">
    <Corner X="581.2838" Y="161.6707"/>
    <Corner X="583.9280" Y="161.6707"/>
    <Corner X="583.9280" Y="161.8707"/>
    <Corner X="581.4838" Y="161.8707"/>
    <Corner X="581.4838" Y="164.9008"/>
    <Corner X="581.2838" Y="164.9008"/>
  </Wall>
  <Wall Height="1">
    <Corner X="576.0261" Y="196.5841"/>
    <Corner X="579.0938" Y="196.5841"/>
    <Corner X="579.0938" Y="196.7841"/>
    <Corner X="576.2261" Y="196.7841"/>
    <Corner X="576.2261" Y="200.5344"/>
    <Corner X="576.0261" Y="200.5344"/>
  </Wall>
  <Wall Height="1">
    <Corner X="395.4268" Y="399.7266"/>
    <Corner X="398.8242" Y="399.7266"/>
    <Corner X="398.8242" Y="399.9266"/>
    <Corner X="395.6268" Y="399.9266"/>
    <Corner X="395.6268" Y="403.4518"/>
    <Corner X="395.4268" Y="403.4518"/>
  </Wall>
  <Wall Height="1">
    <Corner X="125.7084" Y="531.5790"/>
    <Corner X="128.6057" Y="531.5790"/>
    <Corner X="128.6057" Y="531.7790"/>
    <Corner X="125.9084" Y="531.7790"/>
    <Corner X="125.9084" Y="534.8368"/>
    <Corner X="125.7084" Y="534.8368"/>
  </Wall>
  <Wall Height="1">
    <Corner X="31.0247" Y="274.6998"/>
    <Corner X="33.0948" Y="274.6998"/>
    <Corner X="33.0948" Y="274.8998"/>
    <Corner X="31.2247" Y="274.8998"/>
    <Corner X="31.2247" Y="278.3537"/>
    <Corner X="31.0247" Y="278.3537"/>
  </Wall>
  <Wall Height="1">
    <Corner X="84.2941" Y="363.4528"/>
    <Corner X="87.3100" Y="363.4528"/>
    <Corner X="87.3100" Y="363.6528"/>
    <Corner X="84.4941" Y="363.6528"/>
    <Corner X="84.4941" Y="366.8879"/>
    <Corner X="84.2941" Y="366.8879"/>
  </Wall>
  <Wall Height="1">
    <Corner X="505.2032" Y="599.9711"/>
    <Corner X="507.9169" Y="599.9711"/>
    <Corner X="507.9169" Y="600.1711"/>
    <Corner X="505.4032" Y="600.1711"/>
    <Corner X="505.4032" Y="602.8460"/>
    <Corner X="505.2032" Y="602.8460"/>
  </Wall>
  <Wall Height="1">
    <Corner X="436.4150" Y="76.6735"/>
    <Corner X="438.7696" Y="76.6735"/>
    <Corner X="438.7696" Y="76.8735"/>
    <Corner X="436.6150" Y="76.8735"/>
    <Corner X="436.6150" Y="79.7683"/>
    <Corner X="436.4150" Y="79.7683"/>
  </Wall>
  <Wall Height="1">
    <Corner X="116.5212" Y="275.6097"/>
    <Corner X="119.4788" Y="275.6097"/>
    <Corner X="119.4788" Y="275.8097"/>
    <Corner X="116.7212" Y="275.8097"/>
    <Corner X="116.7212" Y="278.3953"/>
    <Corner X="116.5212" Y="278.3953"/>
  </Wall>
  <Wall Height="1">
    <Corner X="424.8652" Y="562.9426"/>
    <Corner X="426.9275" Y="562.9426"/>
    <Corner X="426.9275" Y="563.1426"/>
    <Corner X="425.0652" Y="563.1426"/>
    <Corner X="425.0652" Y="566.9153"/>
    <Corner X="424.8652" Y="566.9153"/>
  </Wall>
  <Wall Height="1">
    <Corner X="388.4222" Y="81.5208"/>
    <Corner X="391.3255" Y="81.5208"/>
    <Corner X="391.3255" Y="81.7208"/>
    <Corner X="388.6222" Y="81.7208"/>
    <Corner X="388.6222" Y="85.4203"/>
    <Corner X="388.4222" Y="85.4203"/>
  </Wall>
  <Wall Height="1">
    <Corner X="588.2442" Y="529.7300"/>
    <Corner X="591.9437" Y="529.7300"/>
    <Corner X="591.9437" Y="529.9300"/>
    <Corner X="588.4442" Y="529.9300"/>
    <Corner X="588.4442" Y="533.7019"/>
    <Corner X="588.2442" Y="533.7019"/>
  </Wall>
  <Wall Height="1">
    <Corner X="570.8660" Y="279.0410"/>
    <Corner X="573.7967" Y="279.0410"/>
    <Corner X="573.7967" Y="279.2410"/>
    <Corner X="571.0660" Y="279.2410"/>
    <Corner X="571.0660" Y="281.4800"/>
    <Corner X="570.8660" Y="281.4800"/>
  </Wall>
  <Wall Height="1">
    <Corner X="40.3104" Y="357.6888"/>
    <Corner X="44.0520" Y="357.6888"/>
    <Corner X="44.0520" Y="357.8888"/>
    <Corner X="40.5104" Y="357.8888"/>
    <Corner X="40.5104" Y="361.5626"/>
    <Corner X="40.3104" Y="361.5626"/>
  </Wall>
  <Wall Height="1">
    <Corner X="302.0956" Y="267.3500"/>
    <Corner X="305.9515" Y="267.3500"/>
    <Corner X="305.9515" Y="267.5500"/>
    <Corner X="302.2956" Y="267.5500"/>
    <Corner X="302.2956" Y="269.9835"/>
    <Corner X="302.0956" Y="269.9835"/>
  </Wall>
  <Wall Height="1">
    <Corner X="531.9016" Y="203.2672"/>
    <Corner X="535.2583" Y="203.2672"/>
    <Corner X="535.2583" Y="203.4672"/>
    <Corner X="532.1016" Y="203.4672"/>
    <Corner X="532.1016" Y="205.4682"/>
    <Corner X="531.9016" Y="205.4682"/>
  </Wall>
  <Wall Height="1">
    <Corner X="431.2354" Y="618.4758"/>
    <Corner X="434.6211" Y="618.4758"/>
    <Corner X="434.6211" Y="618.6758"/>
    <Corner X="431.4354" Y="618.6758"/>
    <Corner X="431.4354" Y="622.3200"/>
    <Corner X="431.2354" Y="622.3200"/>
  </Wall>
  <Wall Height="1">
    <Corner X="396.0861" Y="189.8619"/>
    <Corner X="398.9074" Y="189.8619"/>
    <Corner X="398.9074" Y="190.0619"/>
    <Corner X="396.2861" Y="190.0619"/>
    <Corner X="396.2861" Y="192.8365"/>
    <Corner X="396.0861" Y="192.8365"/>
  </Wall>
  <Wall Height="1">
    <Corner X="33.9570" Y="283.5989"/>
    <Corner X="37.2004" Y="283.5989"/>
    <Corner X="37.2004" Y="283.7989"/>
    <Corner X="34.1570" Y="283.7989"/>
    <Corner X="34.1570" Y="286.6425"/>
    <Corner X="33.9570" Y="286.6425"/>
  </Wall>
  <Wall Height="1">
    <Corner X="327.2654" Y="253.8411"/>
    <Corner X="330.2761" Y="253.8411"/>
    <Corner X="330.2761" Y="254.0411"/>
    <Corner X="327.4654" Y="254.0411"/>
    <Corner X="327.4654" Y="257.2984"/>
    <Corner X="327.2654" Y="257.2984"/>
  </Wall>
  <Wall Height="1">
    <Corner X="139.7289" Y="14.8964"/>
    <Corner X="142.1771" Y="14.8964"/>
    <Corner X="142.1771" Y="15.0964"/>
    <Corner X="139.9289" Y="15.0964"/>
    <Corner X="139.9289" Y="17.0053"/>
    <Corner X="139.7289" Y="17.0053"/>
  </Wall>
  <Wall Height="1">
    <Corner X="376.9055" Y="577.8491"/>
    <Corner X="380.8600" Y="577.8491"/>
    <Corner X="380.8600" Y="578.0491"/>
    <Corner X="377.1055" Y="578.0491"/>
    <Corner X="377.1055" Y="580.9909"/>
    <Corner X="376.9055" Y="580.9909"/>
  </Wall>
  <Wall Height="1">
    <Corner X="237.6449" Y="616.6395"/>
    <Corner X="241.1043" Y="616.6395"/>
    <Corner X="241.1043" Y="616.8395"/>
    <Corner X="237.8449" Y="616.8395"/>
    <Corner X="237.8449" Y="618.8746"/>
    <Corner X="237.6449" Y="618.8746"/>
  </Wall>
  <Wall Height="1">
    <Corner X="489.7840" Y="134.4868"/>
    <Corner X="492.7650" Y="134.4868"/>
    <Corner X="492.7650" Y="134.6868"/>
    <Corner X="489.9840" Y="134.6868"/>
    <Corner X="489.9840" Y="136.8732"/>
    <Corner X="489.7840" Y="136.8732"/>
  </Wall>
  <Wall Height="1">
    <Corner X="154.1673" Y="434.3896"/>
    <Corner X="157.2653" Y="434.3896"/>
    <Corner X="157.2653" Y="434.5896"/>
    <Corner X="154.3673" Y="434.5896"/>
    <Corner X="154.3673" Y="437.9072"/>
    <Corner X="154.1673" Y="437.9072"/>
  </Wall>
  <Wall Height="1">
    <Corner X="448.6967" Y="301.7575"/>
    <Corner X="451.2689" Y="301.7575"/>
    <Corner X="451.2689" Y="301.9575"/>
    <Corner X="448.8967" Y="301.9575"/>
    <Corner X="448.8967" Y="305.3170"/>
    <Corner X="448.6967" Y="305.3170"/>
  </Wall>
  <Wall Height="1">
    <Corner X="210.7489" Y="588.7544"/>
    <Corner X="214.3079" Y="588.7544"/>
    <Corner X="214.3079" Y="588.9544"/>
    <Corner X="210.9489" Y="588.9544"/>
    <Corner X="210.9489" Y="592.2081"/>
    <Corner X="210.7489" Y="592.2081"/>
  </Wall>
  <Wall Height="1">
    <Corner X="278.3877" Y="217.4015"/>
    <Corner X="281.6550" Y="217.4015"/>
    <Corner X="281.6550" Y="217.6015"/>
    <Corner X="278.5877" Y="217.6015"/>
    <Corner X="278.5877" Y="220.4285"/>
    <Corner X="278.3877" Y="220.4285"/>
  </Wall>
  <Wall Height="1">
    <Corner X="356.5954" Y="350.9252"/>
    <Corner X="359.8041" Y="350.9252"/>
    <Corner X="359.8041" Y="351.1252"/>
    <Corner X="356.7954" Y="351.1252"/>
    <Corner X="356.7954" Y="353.1348"/>
    <Corner X="356.5954" Y="353.1348"/>
  </Wall>
  <Wall Height="1">
    <Corner X="273.9173" Y="91.4085"/>
    <Corner X="276.7387" Y="91.4085"/>
    <Corner X="276.7387" Y="91.6085"/>
    <Corner X="274.1173" Y="91.6085"/>
    <Corner X="274.1173" Y="93.5221"/>
    <Corner X="273.9173" Y="93.5221"/>
  </Wall>
  <Wall Height="1">
    <Corner X="480.0693" Y="425.2201"/>
    <Corner X="482.7986" Y="425.2201"/>
    <Corner X="482.7986" Y="425.4201"/>
    <Corner X="480.2693" Y="425.4201"/>
    <Corner X="480.2693" Y="427.5994"/>
    <Corner X="480.0693" Y="427.5994"/>
  </Wall>
  <Wall Height="1">
    <Corner X="284.8439" Y="289.5368"/>
    <Corner X="287.2497" Y="289.5368"/>
    <Corner X="287.2497" Y="289.7368"/>
    <Corner X="285.0439" Y="289.7368"/>
    <Corner X="285.0439" Y="292.5368"/>
    <Corner X="284.8439" Y="292.5368"/>
  </Wall>
  <Wall Height="1">
    <Corner X="600.4867" Y="202.6964"/>
    <Corner X="604.4464" Y="202.6964"/>
    <Corner X="604.4464" Y="202.8964"/>
    <Corner X="600.6867" Y="202.8964"/>
    <Corner X="600.6867" Y="205.8763"/>
    <Corner X="600.4867" Y="205.8763"/>
  </Wall>
  <Wall Height="1">
    <Corner X="601.5395" Y="602.6495"/>
    <Corner X="605.5268" Y="602.6495"/>
    <Corner X="605.5268" Y="602.8495"/>
    <Corner X="601.7395" Y="602.8495"/>
    <Corner X="601.7395" Y="605.1025"/>
    <Corner X="601.5395" Y="605.1025"/>
  </Wall>
  <Wall Height="1">
    <Corner X="301.3391" Y="138.3924"/>
    <Corner X="303.7951" Y="138.3924"/>
    <Corner X="303.7951" Y="138.5924"/>
    <Corner X="301.5391" Y="138.5924"/>
    <Corner X="301.5391" Y="141.3118"/>
    <Corner X="301.3391" Y="141.3118"/>
  </Wall>
  <Wall Height="1">
    <Corner X="623.1619" Y="267.4327"/>
    <Corner X="626.5991" Y="267.4327"/>
    <Corner X="626.5991" Y="267.6327"/>
    <Corner X="623.3619" Y="267.6327"/>
    <Corner X="623.3619" Y="271.1363"/>
    <Corner X="623.1619" Y="271.1363"/>
  </Wall>
  <Wall Height="1">
    <Corner X="277.4778" Y="499.1753"/>
    <Corner X="279.5217" Y="499.1753"/>
    <Corner X="279.5217" Y="499.3753"/>
    <Corner X="277.6778" Y="499.3753"/>
    <Corner X="277.6778" Y="501.8930"/>
    <Corner X="277.4778" Y="501.8930"/>
  </Wall>
  <Wall Height="1">
    <Corner X="49.6606" Y="419.3038"/>
    <Corner X="52.4982" Y="419.3038"/>
    <Corner X="52.4982" Y="419.5038"/>
    <Corner X="49.8606" Y="419.5038"/>
    <Corner X="49.8606" Y="422.3435"/>
    <Corner X="49.6606" Y="422.3435"/>
  </Wall>
  <Wall Height="1">
    <Corner X="114.9124" Y="77.6427"/>
    <Corner X="117.4975" Y="77.6427"/>
    <Corner X="117.4975" Y="77.8427"/>
    <Corner X="115.1124" Y="77.8427"/>
    <Corner X="115.1124" Y="80.6281"/>
    <Corner X="114.9124" Y="80.6281"/>
  </Wall>
  <Wall Height="1">
    <Corner X="93.2117" Y="219.4041"/>
    <Corner X="96.8006" Y="219.4041"/>
    <Corner X="96.8006" Y="219.6041"/>
    <Corner X="93.4117" Y="219.6041"/>
    <Corner X="93.4117" Y="221.4882"/>
    <Corner X="93.2117" Y="221.4882"/>
  </Wall>
  <Wall Height="1">
    <Corner X="322.1031" Y="255.4721"/>
    <Corner X="325.7454" Y="255.4721"/>
    <Corner X="325.7454" Y="255.6721"/>
    <Corner X="322.3031" Y="255.6721"/>
    <Corner X="322.3031" Y="259.2119"/>
    <Corner X="322.1031" Y="259.2119"/>
  </Wall>
  <Wall Height="1">
    <Corner X="525.7788" Y="242.4190"/>
    <Corner X="528.8894" Y="242.4190"/>
    <Corner X="528.8894" Y="242.6190"/>
    <Corner X="525.9788" Y="242.6190"/>
    <Corner X="525.9788" Y="245.0732"/>
    <Corner X="525.7788" Y="245.0732"/>
  </Wall>
  <Wall Height="1">
    <Corner X="549.1203" Y="623.2754"/>
    <Corner X="551.4801" Y="623.2754"/>
    <Corner X="551.4801" Y="623.4754"/>
    <Corner X="549.3203" Y="623.4754"/>
    <Corner X="549.3203" Y="625.7896"/>
    <Corner X="549.1203" Y="625.7896"/>
  </Wall>
  <Wall Height="1">
    <Corner X="180.4077" Y="60.9553"/>
    <Corner X="184.0860" Y="60.9553"/>
    <Corner X="184.0860" Y="61.1553"/>
    <Corner X="180.6077" Y="61.1553"/>
    <Corner X="180.6077" Y="63.0652"/>
    <Corner X="180.4077" Y="63.0652"/>
  </Wall>
  <Wall Height="1">
    <Corner X="70.8976" Y="601.4181"/>
    <Corner X="73.6713" Y="601.4181"/>
    <Corner X="73.6713" Y="601.6181"/>
    <Corner X="71.0976" Y="601.6181"/>
    <Corner X="71.0976" Y="603.4367"/>
    <Corner X="70.8976" Y="603.4367"/>
  </Wall>
  <Wall Height="1">
    <Corner X="555.1430" Y="558.9730"/>
    <Corner X="557.1837" Y="558.9730"/>
    <Corner X="557.1837" Y="559.1730"/>
    <Corner X="555.3430" Y="559.1730"/>
    <Corner X="555.3430" Y="562.6421"/>
    <Corner X="555.1430" Y="562.6421"/>
  </Wall>
  <Wall Height="1">
    <Corner X="242.6261" Y="249.8869"/>
    <Corner X="245.6154" Y="249.8869"/>
    <Corner X="245.6154" Y="250.0869"/>
    <Corner X="242.8261" Y="250.0869"/>
    <Corner X="242.8261" Y="252.2091"/>
    <Corner X="242.6261" Y="252.2091"/>
  </Wall>
  <Wall Height="1">
    <Corner X="40.1525" Y="442.5686"/>
    <Corner X="43.7821" Y="442.5686"/>
    <Corner X="43.7821" Y="442.7686"/>
    <Corner X="40.3525" Y="442.7686"/>
    <Corner X="40.3525" Y="445.7383"/>
    <Corner X="40.1525" Y="445.7383"/>
  </Wall>
  <Wall Height="1">
    <Corner X="42.9219" Y="473.0093"/>
    <Corner X="46.0204" Y="473.0093"/>
    <Corner X="46.0204" Y="473.2093"/>
    <Corner X="43.1219" Y="473.2093"/>
    <Corner X="43.1219" Y="476.8072"/>
    <Corner X="42.9219" Y="476.8072"/>
  </Wall>
  <Wall Height="1">
    <Corner X="176.8122" Y="119.9287"/>
    <Corner X="180.0153" Y="119.9287"/>
    <Corner X="180.0153" Y="120.1287"/>
    <Corner X="177.0122" Y="120.1287"/>
    <Corner X="177.0122" Y="123.3336"/>
    <Corner X="176.8122" Y="123.3336"/>
  </Wall>
  <Wall Height="1">
    <Corner X="487.4157" Y="196.1136"/>
    <Corner X="490.5417" Y="196.1136"/>
    <Corner X="490.5417" Y="196.3136"/>
    <Corner X="487.6157" Y="196.3136"/>
    <Corner X="487.6157" Y="199.2366"/>
    <Corner X="487.4157" Y="199.2366"/>
  </Wall>
  <Wall Height="1">
    <Corner X="361.8269" Y="618.7333"/>
    <Corner X="363.9499" Y="618.7333"/>
    <Corner X="363.9499" Y="618.9333"/>
    <Corner X="362.0269" Y="618.9333"/>
    <Corner X="362.0269" Y="621.2552"/>
    <Corner X="361.8269" Y="621.2552"/>
  </Wall>
  <Wall Height="1">
    <Corner X="496.4920" Y="375.6083"/>
    <Corner X="499.8688" Y="375.6083"/>
    <Corner X="499.8688" Y="375.8083"/>
    <Corner X="496.6920" Y="375.8083"/>
    <Corner X="496.6920" Y="378.2797"/>
    <Corner X="496.4920" Y="378.2797"/>
  </Wall>
  <Wall Height="1">
    <Corner X="65.5767" Y="358.2379"/>
    <Corner X="69.2715" Y="358.2379"/>
    <Corner X="69.2715" Y="358.4379"/>
    <Corner X="65.7767" Y="358.4379"/>
    <Corner X="65.7767" Y="361.3752"/>
    <Corner X="65.5767" Y="361.3752"/>
  </Wall>
  <Wall Height="1">
    <Corner X="32.4140" Y="423.3447"/>
    <Corner X="35.2433" Y="423.3447"/>
    <Corner X="35.2433" Y="423.5447"/>
    <Corner X="32.6140" Y="423.5447"/>
    <Corner X="32.6140" Y="426.8597"/>
    <Corner X="32.4140" Y="426.8597"/>
  </Wall>
  <Wall Height="1">
    <Corner X="480.3420" Y="66.5644"/>
    <Corner X="483.2368" Y="66.5644"/>
    <Corner X="483.2368" Y="66.7644"/>
    <Corner X="480.5420" Y="66.7644"/>
    <Corner X="480.5420" Y="69.9391"/>
    <Corner X="480.3420" Y="69.9391"/>
  </Wall>
  <Wall Height="1">
    <Corner X="532.6289" Y="621.8583"/>
    <Corner X="535.4996" Y="621.8583"/>
    <Corner X="535.4996" Y="622.0583"/>
    <Corner X="532.8289" Y="622.0583"/>
    <Corner X="532.8289" Y="623.8709"/>
    <Corner X="532.6289" Y="623.8709"/>
  </Wall>
  <Wall Height="1">
    <Corner X="377.5076" Y="407.5427"/>
    <Corner X="381.3005" Y="407.5427"/>
    <Corner X="381.3005" Y="407.7427"/>
    <Corner X="377.7076" Y="407.7427"/>
    <Corner X="377.7076" Y="410.4039"/>
    <Corner X="377.5076" Y="410.4039"/>
  </Wall>
  <Wall Height="1">
    <Corner X="122.0876" Y="388.2355"/>
    <Corner X="125.5314" Y="388.2355"/>
    <Corner X="125.5314" Y="388.4355"/>
    <Corner X="122.2876" Y="388.4355"/>
    <Corner X="122.2876" Y="391.6577"/>
    <Corner X="122.0876" Y="391.6577"/>
  </Wall>
  <Wall Height="1">
    <Corner X="486.5127" Y="55.7276"/>
    <Corner X="489.2125" Y="55.7276"/>
    <Corner X="489.2125" Y="55.9276"/>
    <Corner X="486.7127" Y="55.9276"/>
    <Corner X="486.7127" Y="58.1782"/>
    <Corner X="486.5127" Y="58.1782"/>
  </Wall>
  <Wall Height="1">
    <Corner X="524.7455" Y="571.3061"/>
    <Corner X="527.4578" Y="571.3061"/>
    <Corner X="527.4578" Y="571.5061"/>
    <Corner X="524.9455" Y="571.5061"/>
    <Corner X="524.9455" Y="573.9276"/>
    <Corner X="524.7455" Y="573.9276"/>
  </Wall>
  <Wall Height="1">
    <Corner X="80.8546" Y="322.5705"/>
    <Corner X="83.5607" Y="322.5705"/>
    <Corner X="83.5607" Y="322.7705"/>
    <Corner X="81.0546" Y="322.7705"/>
    <Corner X="81.0546" Y="326.5505"/>
    <Corner X="80.8546" Y="326.5505"/>
  </Wall>
  <Wall Height="1">
    <Corner X="185.7201" Y="335.0793"/>
    <Corner X="188.2650" Y="335.0793"/>
    <Corner X="188.2650" Y="335.2793"/>
    <Corner X="185.9201" Y="335.2793"/>
    <Corner X="185.9201" Y="337.7418"/>
    <Corner X="185.7201" Y="337.7418"/>
  </Wall>
  <Wall Height="1">
    <Corner X="407.5061" Y="98.7012"/>
    <Corner X="409.8424" Y="98.7012"/>
    <Corner X="409.8424" Y="98.9012"/>
    <Corner X="407.7061" Y="98.9012"/>
    <Corner X="407.7061" Y="101.1711"/>
    <Corner X="407.5061" Y="101.1711"/>
  </Wall>
  <Wall Height="1">
    <Corner X="292.0371" Y="496.3278"/>
    <Corner X="294.3153" Y="496.3278"/>
    <Corner X="294.3153" Y="496.5278"/>
    <Corner X="292.2371" Y="496.5278"/>
    <Corner X="292.2371" Y="499.4405"/>
    <Corner X="292.0371" Y="499.4405"/>
  </Wall>
  <Wall Height="1">
    <Corner X="486.8480" Y="286.0580"/>
    <Corner X="489.8213" Y="286.0580"/>
    <Corner X="489.8213" Y="286.2580"/>
    <Corner X="487.0480" Y="286.2580"/>
    <Corner X="487.0480" Y="289.8295"/>
    <Corner X="486.8480" Y="289.8295"/>
  </Wall>
  <Wall Height="1">
    <Corner X="96.1881" Y="408.0032"/>
    <Corner X="99.6726" Y="408.0032"/>
    <Corner X="99.6726" Y="408.2032"/>
    <Corner X="96.3881" Y="408.2032"/>
    <Corner X="96.3881" Y="410.6190"/>
    <Corner X="96.1881" Y="410.6190"/>
  </Wall>
  <Wall Height="1">
    <Corner X="423.3693" Y="319.0968"/>
    <Corner X="425.7379" Y="319.0968"/>
    <Corner X="425.7379" Y="319.2968"/>
    <Corner X="423.5693" Y="319.2968"/>
    <Corner X="423.5693" Y="322.7180"/>
    <Corner X="423.3693" Y="322.7180"/>
  </Wall>
  <Wall Height="1">
    <Corner X="33.7228" Y="121.6057"/>
    <Corner X="36.7722" Y="121.6057"/>
    <Corner X="36.7722" Y="121.8057"/>
    <Corner X="33.9228" Y="121.8057"/>
    <Corner X="33.9228" Y="124.0432"/>
    <Corner X="33.7228" Y="124.0432"/>
  </Wall>
  <Wall Height="1">
    <Corner X="77.0357" Y="440.6161"/>
    <Corner X="80.4588" Y="440.6161"/>
    <Corner X="80.4588" Y="440.8161"/>
    <Corner X="77.2357" Y="440.8161"/>
    <Corner X="77.2357" Y="443.4124"/>
    <Corner X="77.0357" Y="443.4124"/>
  </Wall>
  <Wall Height="1">
    <Corner X="65.7970" Y="65.3247"/>
    <Corner X="68.9149" Y="65.3247"/>
    <Corner X="68.9149" Y="65.5247"/>
    <Corner X="65.9970" Y="65.5247"/>
    <Corner X="65.9970" Y="68.3381"/>
    <Corner X="65.7970" Y="68.3381"/>
  </Wall>
  <Wall Height="1">
    <Corner X="456.0182" Y="545.7783"/>
    <Corner X="458.1988" Y="545.7783"/>
    <Corner X="458.1988" Y="545.9783"/>
    <Corner X="456.2182" Y="545.9783"/>
    <Corner X="456.2182" Y="547.9736"/>
    <Corner X="456.0182" Y="547.9736"/>
  </Wall>
  <Wall Height="1">
    <Corner X="240.9172" Y="133.7800"/>
    <Corner X="243.1447" Y="133.7800"/>
    <Corner X="243.1447" Y="133.9800"/>
    <Corner X="241.1172" Y="133.9800"/>
    <Corner X="241.1172" Y="136.6841"/>
    <Corner X="240.9172" Y="136.6841"/>
  </Wall>
  <Wall Height="1">
    <Corner X="75.7253" Y="93.5718"/>
    <Corner X="78.3776" Y="93.5718"/>
    <Corner X="78.3776" Y="93.7718"/>
    <Corner X="75.9253" Y="93.7718"/>
    <Corner X="75.9253" Y="96.4774"/>
    <Corner X="75.7253" Y="96.4774"/>
  </Wall>
  <Wall Height="1">
    <Corner X="108.4431" Y="222.4537"/>
    <Corner X="112.2946" Y="222.4537"/>
    <Corner X="112.2946" Y="222.6537"/>
    <Corner X="108.6431" Y="222.6537"/>
    <Corner X="108.6431" Y="226.2208"/>
    <Corner X="108.4431" Y="226.2208"/>
  </Wall>
  <Wall Height="1">
    <Corner X="422.2096" Y="541.0686"/>
    <Corner X="425.6074" Y="541.0686"/>
    <Corner X="425.6074" Y="541.2686"/>
    <Corner X="422.4096" Y="541.2686"/>
    <Corner X="422.4096" Y="543.5483"/>
    <Corner X="422.2096" Y="543.5483"/>
  </Wall>
  <Wall Height="1">
    <Corner X="458.7196" Y="426.3525"/>
    <Corner X="462.0716" Y="426.3525"/>
    <Corner X="462.0716" Y="426.5525"/>
    <Corner X="458.9196" Y="426.5525"/>
    <Corner X="458.9196" Y="429.9602"/>
    <Corner X="458.7196" Y="429.9602"/>
  </Wall>
  <Wall Height="1">
    <Corner X="397.0108" Y="534.6900"/>
    <Corner X="400.9645" Y="534.6900"/>
    <Corner X="400.9645" Y="534.8900"/>
    <Corner X="397.2108" Y="534.8900"/>
    <Corner X="397.2108" Y="537.4499"/>
    <Corner X="397.0108" Y="537.4499"/>
  </Wall>
  <Wall Height="1">
    <Corner X="590.9970" Y="358.4824"/>
    <Corner X="594.2423" Y="358.4824"/>
    <Corner X="594.2423" Y="358.6824"/>
    <Corner X="591.1970" Y="358.6824"/>
    <Corner X="591.1970" Y="361.2693"/>
    <Corner X="590.9970" Y="361.2693"/>
  </Wall>
  <Wall Height="1">
    <Corner X="334.9070" Y="466.6696"/>
    <Corner X="337.0790" Y="466.6696"/>
    <Corner X="337.0790" Y="466.8696"/>
    <Corner X="335.1070" Y="466.8696"/>
    <Corner X="335.1070" Y="469.5504"/>
    <Corner X="334.9070" Y="469.5504"/>
  </Wall>
  <Wall Height="1">
    <Corner X="254.0338" Y="282.8041"/>
    <Corner X="257.3676" Y="282.8041"/>
    <Corner X="257.3676" Y="283.0041"/>
    <Corner X="254.2338" Y="283.0041"/>
    <Corner X="254.2338" Y="286.7846"/>
    <Corner X="254.0338" Y="286.7846"/>
  </Wall>
  <Wall Height="1">
    <Corner X="438.7921" Y="176.9144"/>
    <Corner X="441.0221" Y="176.9144"/>
    <Corner X="441.0221" Y="177.1144"/>
    <Corner X="438.9921" Y="177.1144"/>
    <Corner X="438.9921" Y="179.9558"/>
    <Corner X="438.7921" Y="179.9558"/>
  </Wall>
  <Wall Height="1">
    <Corner X="246.7071" Y="105.0297"/>
    <Corner X="248.7803" Y="105.0297"/>
    <Corner X="248.7803" Y="105.2297"/>
    <Corner X="246.9071" Y="105.2297"/>
    <Corner X="246.9071" Y="107.1394"/>
    <Corner X="246.7071" Y="107.1394"/>
  </Wall>
  <Wall Height="1">
    <Corner X="626.2290" Y="17.0550"/>
    <Corner X="629.7603" Y="17.0550"/>
    <Corner X="629.7603" Y="17.2550"/>
    <Corner X="626.4290" Y="17.2550"/>
    <Corner X="626.4290" Y="20.2574"/>
    <Corner X="626.2290" Y="20.2574"/>
  </Wall>
  <Wall Height="1">
    <Corner X="103.2447" Y="68.6923"/>
    <Corner X="106.7482" Y="68.6923"/>
    <Corner X="106.7482" Y="68.8923"/>
    <Corner X="103.4447" Y="68.8923"/>
    <Corner X="103.4447" Y="72.3044"/>
    <Corner X="103.2447" Y="72.3044"/>
  </Wall>
  <Wall Height="1">
    <Corner X="92.5304" Y="496.0409"/>
    <Corner X="94.9588" Y="496.0409"/>
    <Corner X="94.9588" Y="496.2409"/>
    <Corner X="92.7304" Y="496.2409"/>
    <Corner X="92.7304" Y="498.9904"/>
    <Corner X="92.5304" Y="498.9904"/>
  </Wall>
  <Wall Height="1">
    <Corner X="509.2546" Y="438.0993"/>
    <Corner X="511.5077" Y="438.0993"/>
    <Corner X="511.5077" Y="438.2993"/>
    <Corner X="509.4546" Y="438.2993"/>
    <Corner X="509.4546" Y="440.7692"/>
    <Corner X="509.2546" Y="440.7692"/>
  </Wall>
  <Wall Height="1">
    <Corner X="358.2141" Y="601.2664"/>
    <Corner X="360.8787" Y="601.2664"/>
    <Corner X="360.8787" Y="601.4664"/>
    <Corner X="358.4141" Y="601.4664"/>
    <Corner X="358.4141" Y="604.5093"/>
    <Corner X="358.2141" Y="604.5093"/>
  </Wall>
  <Wall Height="1">
    <Corner X="157.7336" Y="525.5150"/>
    <Corner X="161.2775" Y="525.5150"/>
    <Corner X="161.2775" Y="525.7150"/>
    <Corner X="157.9336" Y="525.7150"/>
    <Corner X="157.9336" Y="528.0113"/>
    <Corner X="157.7336" Y="528.0113"/>
  </Wall>
  <Wall Height="1">
    <Corner X="185.8807" Y="94.5220"/>
    <Corner X="189.3182" Y="94.5220"/>
    <Corner X="189.3182" Y="94.7220"/>
    <Corner X="186.0807" Y="94.7220"/>
    <Corner X="186.0807" Y="97.0653"/>
    <Corner X="185.8807" Y="97.0653"/>
  </Wall>
  <Wall Height="1">
    <Corner X="487.1383" Y="530.2169"/>
    <Corner X="489.1673" Y="530.2169"/>
    <Corner X="489.1673" Y="530.4169"/>
    <Corner X="487.3383" Y="530.4169"/>
    <Corner X="487.3383" Y="532.4048"/>
    <Corner X="487.1383" Y="532.4048"/>
  </Wall>
  <Wall Height="1">
    <Corner X="590.6779" Y="414.8685"/>
    <Corner X="593.8231" Y="414.8685"/>
    <Corner X="593.8231" Y="415.0685"/>
    <Corner X="590.8779" Y="415.0685"/>
    <Corner X="590.8779" Y="418.4430"/>
    <Corner X="590.6779" Y="418.4430"/>
  </Wall>
  <Wall Height="1">
    <Corner X="60.3201" Y="569.5686"/>
    <Corner X="63.6677" Y="569.5686"/>
    <Corner X="63.6677" Y="569.7686"/>
    <Corner X="60.5201" Y="569.7686"/>
    <Corner X="60.5201" Y="572.2168"/>
    <Corner X="60.3201" Y="572.2168"/>
  </Wall>
  <Wall Height="1">
    <Corner X="232.1048" Y="614.2776"/>
    <Corner X="234.6214" Y="614.2776"/>
    <Corner X="234.6214" Y="614.4776"/>
    <Corner X="232.3048" Y="614.4776"/>
    <Corner X="232.3048" Y="617.4563"/>
    <Corner X="232.1048" Y="617.4563"/>
  </Wall>
  <Wall Height="1">
    <Corner X="182.3017" Y="469.6520"/>
    <Corner X="184.3604" Y="469.6520"/>
    <Corner X="184.3604" Y="469.8520"/>
    <Corner X="182.5017" Y="469.8520"/>
    <Corner X="182.5017" Y="473.5230"/>
    <Corner X="182.3017" Y="473.5230"/>
  </Wall>
  <Wall Height="1">
    <Corner X="349.0030" Y="33.4184"/>
    <Corner X="351.5498" Y="33.4184"/>
    <Corner X="351.5498" Y="33.6184"/>
    <Corner X="349.2030" Y="33.6184"/>
    <Corner X="349.2030" Y="35.9505"/>
    <Corner X="349.0030" Y="35.9505"/>
  </Wall>
  <Wall Height="1">
    <Corner X="6.0203" Y="533.6575"/>
    <Corner X="9.6156" Y="533.6575"/>
    <Corner X="9.6156" Y="533.8575"/>
    <Corner X="6.2203" Y="533.8575"/>
    <Corner X="6.2203" Y="536.8129"/>
    <Corner X="6.0203" Y="536.8129"/>
  </Wall>
  <Wall Height="1">
    <Corner X="216.1502" Y="152.5555"/>
    <Corner X="218.1604" Y="152.5555"/>
    <Corner X="218.1604" Y="152.7555"/>
    <Corner X="216.3502" Y="152.7555"/>
    <Corner X="216.3502" Y="155.3431"/>
    <Corner X="216.1502" Y="155.3431"/>
  </Wall>
  <Wall Height="1">
    <Corner X="430.5844" Y="276.6590"/>
    <Corner X="433.8637" Y="276.6590"/>
    <Corner X="433.8637" Y="276.8590"/>
    <Corner X="430.7844" Y="276.8590"/>
    <Corner X="430.7844" Y="279.9231"/>
    <Corner X="430.5844" Y="279.9231"/>
  </Wall>
  <Wall Height="1">
    <Corner X="193.1902" Y="548.3092"/>
    <Corner X="196.9493" Y="548.3092"/>
    <Corner X="196.9493" Y="548.5092"/>
    <Corner X="193.3902" Y="548.5092"/>
    <Corner X="193.3902" Y="551.0614"/>
    <Corner X="193.1902" Y="551.0614"/>
  </Wall>
  <Wall Height="1">
    <Corner X="374.0600" Y="380.4073"/>
    <Corner X="377.7865" Y="380.4073"/>
    <Corner X="377.7865" Y="380.6073"/>
    <Corner X="374.2600" Y="380.6073"/>
    <Corner X="374.2600" Y="384.1434"/>
    <Corner X="374.0600" Y="384.1434"/>
  </Wall>
  <Wall Height="1">
    <Corner X="169.3704" Y="95.5320"/>
    <Corner X="171.3883" Y="95.5320"/>
    <Corner X="171.3883" Y="95.7320"/>
    <Corner X="169.5704" Y="95.7320"/>
    <Corner X="169.5704" Y="99.1892"/>
    <Corner X="169.3704" Y="99.1892"/>
  </Wall>
  <Wall Height="1">
    <Corner X="155.5086" Y="410.8974"/>
    <Corner X="157.9917" Y="410.8974"/>
    <Corner X="157.9917" Y="411.0974"/>
    <Corner X="155.7086" Y="411.0974"/>
    <Corner X="155.7086" Y="413.7461"/>
    <Corner X="155.5086" Y="413.7461"/>
  </Wall>
  <Wall Height="1">
    <Corner X="480.6776" Y="151.3459"/>
    <Corner X="483.3298" Y="151.3459"/>
    <Corner X="483.3298" Y="151.5459"/>
    <Corner X="480.8776" Y="151.5459"/>
    <Corner X="480.8776" Y="155.0163"/>
    <Corner X="480.6776" Y="155.0163"/>
  </Wall>
  <Wall Height="1">
    <Corner X="423.8239" Y="244.0273"/>
    <Corner X="426.9797" Y="244.0273"/>
    <Corner X="426.9797" Y="244.2273"/>
    <Corner X="424.0239" Y="244.2273"/>
    <Corner X="424.0239" Y="246.8211"/>
    <Corner X="423.8239" Y="246.8211"/>
  </Wall>
  <Wall Height="1">
    <Corner X="274.6436" Y="503.2872"/>
    <Corner X="277.0430" Y="503.2872"/>
    <Corner X="277.0430" Y="503.4872"/>
    <Corner X="274.8436" Y="503.4872"/>
    <Corner X="274.8436" Y="506.5725"/>
    <Corner X="274.6436" Y="506.5725"/>
  </Wall>
  <Wall Height="1">
    <Corner X="216.0941" Y="243.2924"/>
    <Corner X="219.4467" Y="243.2924"/>
    <Corner X="219.4467" Y="243.4924"/>
    <Corner X="216.2941" Y="243.4924"/>
    <Corner X="216.2941" Y="245.8843"/>
    <Corner X="216.0941" Y="245.8843"/>
  </Wall>
  <Wall Height="1">
    <Corner X="466.0008" Y="293.4498"/>
    <Corner X="468.0694" Y="293.4498"/>
    <Corner X="468.0694" Y="293.6498"/>
    <Corner X="466.2008" Y="293.6498"/>
    <Corner X="466.2008" Y="296.1180"/>
    <Corner X="466.0008" Y="296.1180"/>
  </Wall>
  <Wall Height="1">
    <Corner X="408.5544" Y="352.6271"/>
    <Corner X="410.6739" Y="352.6271"/>
    <Corner X="410.6739" Y="352.8271"/>
    <Corner X="408.7544" Y="352.8271"/>
    <Corner X="408.7544" Y="355.2712"/>
    <Corner X="408.5544" Y="355.2712"/>
  </Wall>
  <Wall Height="1">
    <Corner X="499.8792" Y="246.4187"/>
    <Corner X="503.4792" Y="246.4187"/>
    <Corner X="503.4792" Y="246.6187"/>
    <Corner X="500.0792" Y="246.6187"/>
    <Corner X="500.0792" Y="250.1616"/>
    <Corner X="499.8792" Y="250.1616"/>
  </Wall>
  <Wall Height="1">
    <Corner X="59.7485" Y="444.8672"/>
    <Corner X="62.8875" Y="444.8672"/>
    <Corner X="62.8875" Y="445.0672"/>
    <Corner X="59.9485" Y="445.0672"/>
    <Corner X="59.9485" Y="447.1872"/>
    <Corner X="59.7485" Y="447.1872"/>
  </Wall>
  <Wall Height="1">
    <Corner X="569.1238" Y="269.4962"/>
    <Corner X="572.1133" Y="269.4962"/>
    <Corner X="572.1133" Y="269.6962"/>
    <Corner X="569.3238" Y="269.6962"/>
    <Corner X="569.3238" Y="273.4133"/>
    <Corner X="569.1238" Y="273.4133"/>
  </Wall>
  <Wall Height="1">
    <Corner X="140.0315" Y="37.5368"/>
    <Corner X="143.4684" Y="37.5368"/>
    <Corner X="143.4684" Y="37.7368"/>
    <Corner X="140.2315" Y="37.7368"/>
    <Corner X="140.2315" Y="40.2900"/>
    <Corner X="140.0315" Y="40.2900"/>
  </Wall>
  <Wall Height="1">
    <Corner X="492.6117" Y="442.3871"/>
    <Corner X="495.2779" Y="442.3871"/>
    <Corner X="495.2779" Y="442.5871"/>
    <Corner X="492.8117" Y="442.5871"/>
    <Corner X="492.8117" Y="445.0619"/>
    <Corner X="492.6117" Y="445.0619"/>
  </Wall>
  <Wall Height="1">
    <Corner X="293.7435" Y="359.2734"/>
    <Corner X="296.4334" Y="359.2734"/>
    <Corner X="296.4334" Y="359.4734"/>
    <Corner X="293.9435" Y="359.4734"/>
    <Corner X="293.9435" Y="362.0608"/>
    <Corner X="293.7435" Y="362.0608"/>
  </Wall>
  <Wall Height="1">
    <Corner X="503.7175" Y="103.0009"/>
    <Corner X="507.2517" Y="103.0009"/>
    <Corner X="507.2517" Y="103.2009"/>
    <Corner X="503.9175" Y="103.2009"/>
    <Corner X="503.9175" Y="106.3226"/>
    <Corner X="503.7175" Y="106.3226"/>
  </Wall>
  <Wall Height="1">
    <Corner X="335.8938" Y="531.7896"/>
    <Corner X="339.0564" Y="531.7896"/>
    <Corner X="339.0564" Y="531.9896"/>
    <Corner X="336.0938" Y="531.9896"/>
    <Corner X="336.0938" Y="533.8193"/>
    <Corner X="335.8938" Y="533.8193"/>
  </Wall>
  <Wall Height="1">
    <Corner X="144.7184" Y="479.0556"/>
    <Corner X="147.5372" Y="479.0556"/>
    <Corner X="147.5372" Y="479.2556"/>
    <Corner X="144.9184" Y="479.2556"/>
    <Corner X="144.9184" Y="482.1037"/>
    <Corner X="144.7184" Y="482.1037"/>
  </Wall>
  <Wall Height="1">
    <Corner X="397.6591" Y="403.0676"/>
    <Corner X="401.5471" Y="403.0676"/>
    <Corner X="401.5471" Y="403.2676"/>
    <Corner X="397.8591" Y="403.2676"/>
    <Corner X="397.8591" Y="406.0563"/>
    <Corner X="397.6591" Y="406.0563"/>
  </Wall>
  <Wall Height="1">
    <Corner X="45.8077" Y="332.8374"/>
    <Corner X="49.4854" Y="332.8374"/>
    <Corner X="49.4854" Y="333.0374"/>
    <Corner X="46.0077" Y="333.0374"/>
    <Corner X="46.0077" Y="336.6110"/>
    <Corner X="45.8077" Y="336.6110"/>
  </Wall>
  <Wall Height="1">
    <Corner X="576.7768" Y="44.7956"/>
    <Corner X="580.4535" Y="44.7956"/>
    <Corner X="580.4535" Y="44.9956"/>
    <Corner X="576.9768" Y="44.9956"/>
    <Corner X="576.9768" Y="48.5357"/>
    <Corner X="576.7768" Y="48.5357"/>
  </Wall>
  <Wall Height="1">
    <Corner X="332.8898" Y="49.6751"/>
    <Corner X="336.6014" Y="49.6751"/>
    <Corner X="336.6014" Y="49.8751"/>
    <Corner X="333.0898" Y="49.8751"/>
    <Corner X="333.0898" Y="52.4740"/>
    <Corner X="332.8898" Y="52.4740"/>
  </Wall>
  <Wall Height="1">
    <Corner X="86.1991" Y="591.7448"/>
    <Corner X="88.9646" Y="591.7448"/>
    <Corner X="88.9646" Y="591.9448"/>
    <Corner X="86.3991" Y="591.9448"/>
    <Corner X="86.3991" Y="594.2539"/>
    <Corner X="86.1991" Y="594.2539"/>
  </Wall>
  <Wall Height="1">
    <Corner X="625.9438" Y="313.3708"/>
    <Corner X="629.3853" Y="313.3708"/>
    <Corner X="629.3853" Y="313.5708"/>
    <Corner X="626.1438" Y="313.5708"/>
    <Corner X="626.1438" Y="316.9288"/>
    <Corner X="625.9438" Y="316.9288"/>
  </Wall>
  <Wall Height="1">
    <Corner X="312.0019" Y="183.0341"/>
    <Corner X="315.6693" Y="183.0341"/>
    <Corner X="315.6693" Y="183.2341"/>
    <Corner X="312.2019" Y="183.2341"/>
    <Corner X="312.2019" Y="185.9658"/>
    <Corner X="312.0019" Y="185.9658"/>
  </Wall>
  <Wall Height="1">
    <Corner X="485.9260" Y="170.2719"/>
    <Corner X="488.9094" Y="170.2719"/>
    <Corner X="488.9094" Y="170.4719"/>
    <Corner X="486.1260" Y="170.4719"/>
    <Corner X="486.1260" Y="172.8358"/>
    <Corner X="485.9260" Y="172.8358"/>
  </Wall>
  <Wall Height="1">
    <Corner X="528.2660" Y="230.8231"/>
    <Corner X="530.3444" Y="230.8231"/>
    <Corner X="530.3444" Y="231.0231"/>
    <Corner X="528.4660" Y="231.0231"/>
    <Corner X="528.4660" Y="233.8691"/>
    <Corner X="528.2660" Y="233.8691"/>
  </Wall>
  <Wall Height="1">
    <Corner X="122.1815" Y="183.2179"/>
    <Corner X="124.9261" Y="183.2179"/>
    <Corner X="124.9261" Y="183.4179"/>
    <Corner X="122.3815" Y="183.4179"/>
    <Corner X="122.3815" Y="187.0278"/>
    <Corner X="122.1815" Y="187.0278"/>
  </Wall>
  <Wall Height="1">
    <Corner X="198.2314" Y="185.1597"/>
    <Corner X="201.9878" Y="185.1597"/>
    <Corner X="201.9878" Y="185.3597"/>
    <Corner X="198.4314" Y="185.3597"/>
    <Corner X="198.4314" Y="187.4950"/>
    <Corner X="198.2314" Y="187.4950"/>
  </Wall>
  <Wall Height="1">
    <Corner X="149.4073" Y="531.4636"/>
    <Corner X="152.9475" Y="531.4636"/>
    <Corner X="152.9475" Y="531.6636"/>
    <Corner X="149.6073" Y="531.6636"/>
    <Corner X="149.6073" Y="534.2519"/>
    <Corner X="149.4073" Y="534.2519"/>
  </Wall>
  <Wall Height="1">
    <Corner X="482.8060" Y="308.4974"/>
    <Corner X="486.1591" Y="308.4974"/>
    <Corner X="486.1591" Y="308.6974"/>
    <Corner X="483.0060" Y="308.6974"/>
    <Corner X="483.0060" Y="312.2474"/>
    <Corner X="482.8060" Y="312.2474"/>
  </Wall>
  <Wall Height="1">
    <Corner X="589.3258" Y="318.0413"/>
    <Corner X="592.2854" Y="318.0413"/>
    <Corner X="592.2854" Y="318.2413"/>
    <Corner X="589.5258" Y="318.2413"/>
    <Corner X="589.5258" Y="321.5068"/>
    <Corner X="589.3258" Y="321.5068"/>
  </Wall>
  <Wall Height="1">
    <Corner X="258.2431" Y="571.8203"/>
    <Corner X="262.0762" Y="571.8203"/>
    <Corner X="262.0762" Y="572.0203"/>
    <Corner X="258.4431" Y="572.0203"/>
    <Corner X="258.4431" Y="574.4520"/>
    <Corner X="258.2431" Y="574.4520"/>
  </Wall>
  <Wall Height="1">
    <Corner X="324.7881" Y="547.6720"/>
    <Corner X="327.4856" Y="547.6720"/>
    <Corner X="327.4856" Y="547.8720"/>
    <Corner X="324.9881" Y="547.8720"/>
    <Corner X="324.9881" Y="550.7146"/>
    <Corner X="324.7881" Y="550.7146"/>
  </Wall>
  <Wall Height="1">
    <Corner X="151.9111" Y="364.9935"/>
    <Corner X="154.9177" Y="364.9935"/>
    <Corner X="154.9177" Y="365.1935"/>
    <Corner X="152.1111" Y="365.1935"/>
    <Corner X="152.1111" Y="367.0012"/>
    <Corner X="151.9111" Y="367.0012"/>
  </Wall>
  <Wall Height="1">
    <Corner X="569.9847" Y="25.9495"/>
    <Corner X="573.7302" Y="25.9495"/>
    <Corner X="573.7302" Y="26.1495"/>
    <Corner X="570.1847" Y="26.1495"/>
    <Corner X="570.1847" Y="28.5830"/>
    <Corner X="569.9847" Y="28.5830"/>
  </Wall>
  <Wall Height="1">
    <Corner X="12.5097" Y="318.4701"/>
    <Corner X="15.3795" Y="318.4701"/>
    <Corner X="15.3795" Y="318.6701"/>
    <Corner X="12.7097" Y="318.6701"/>
    <Corner X="12.7097" Y="321.4318"/>
    <Corner X="12.5097" Y="321.4318"/>
  </Wall>
  <Wall Height="1">
    <Corner X="282.6975" Y="101.0899"/>
    <Corner X="286.0097" Y="101.0899"/>
    <Corner X="286.0097" Y="101.2899"/>
    <Corner X="282.8975" Y="101.2899"/>
    <Corner X="282.8975" Y="103.8140"/>
    <Corner X="282.6975" Y="103.8140"/>
  </Wall>
  <Wall Height="1">
    <Corner X="535.6728" Y="616.2949"/>
    <Corner X="537.7283" Y="616.2949"/>
    <Corner X="537.7283" Y="616.4949"/>
    <Corner X="535.8728" Y="616.4949"/>
    <Corner X="535.8728" Y="618.3070"/>
    <Corner X="535.6728" Y="618.3070"/>
  </Wall>
  <Wall Height="1">
    <Corner X="153.1969" Y="354.4518"/>
    <Corner X="157.0532" Y="354.4518"/>
    <Corner X="157.0532" Y="354.6518"/>
    <Corner X="153.3969" Y="354.6518"/>
    <Corner X="153.3969" Y="356.7380"/>
    <Corner X="153.1969" Y="356.7380"/>
  </Wall>
  <Wall Height="1">
    <Corner X="217.5852" Y="372.3238"/>
    <Corner X="221.2086" Y="372.3238"/>
    <Corner X="221.2086" Y="372.5238"/>
    <Corner X="217.7852" Y="372.5238"/>
    <Corner X="217.7852" Y="375.1243"/>
    <Corner X="217.5852" Y="375.1243"/>
  </Wall>
  <Wall Height="1">
    <Corner X="334.3035" Y="328.1385"/>
    <Corner X="336.4747" Y="328.1385"/>
    <Corner X="336.4747" Y="328.3385"/>
    <Corner X="334.5035" Y="328.3385"/>
    <Corner X="334.5035" Y="332.0176"/>
    <Corner X="334.3035" Y="332.0176"/>
  </Wall>
  <Wall Height="1">
    <Corner X="310.5909" Y="239.8581"/>
    <Corner X="313.9459" Y="239.8581"/>
    <Corner X="313.9459" Y="240.0581"/>
    <Corner X="310.7909" Y="240.0581"/>
    <Corner X="310.7909" Y="243.5544"/>
    <Corner X="310.5909" Y="243.5544"/>
  </Wall>
  <Wall Height="1">
    <Corner X="262.9314" Y="84.8902"/>
    <Corner X="265.8509" Y="84.8902"/>
    <Corner X="265.8509" Y="85.0902"/>
    <Corner X="263.1314" Y="85.0902"/>
    <Corner X="263.1314" Y="87.3718"/>
    <Corner X="262.9314" Y="87.3718"/>
  </Wall>
  <Wall Height="1">
    <Corner X="9.1842" Y="241.6466"/>
    <Corner X="11.5349" Y="241.6466"/>
    <Corner X="11.5349" Y="241.8466"/>
    <Corner X="9.3842" Y="241.8466"/>
    <Corner X="9.3842" Y="244.3861"/>
    <Corner X="9.1842" Y="244.3861"/>
  </Wall>
  <Wall Height="1">
    <Corner X="233.8833" Y="323.1446"/>
    <Corner X="237.6135" Y="323.1446"/>
    <Corner X="237.6135" Y="323.3446"/>
    <Corner X="234.0833" Y="323.3446"/>
    <Corner X="234.0833" Y="326.5713"/>
    <Corner X="233.8833" Y="326.5713"/>
  </Wall>
  <Wall Height="1">
    <Corner X="307.6838" Y="51.6164"/>
    <Corner X="309.9162" Y="51.6164"/>
    <Corner X="309.9162" Y="51.8164"/>
    <Corner X="307.8838" Y="51.8164"/>
    <Corner X="307.8838" Y="54.3391"/>
    <Corner X="307.6838" Y="54.3391"/>
  </Wall>
  <Wall Height="1">
    <Corner X="39.8054" Y="30.6799"/>
    <Corner X="43.2236" Y="30.6799"/>
    <Corner X="43.2236" Y="30.8799"/>
    <Corner X="40.0054" Y="30.8799"/>
    <Corner X="40.0054" Y="32.7639"/>
    <Corner X="39.8054" Y="32.7639"/>
  </Wall>
  <Wall Height="1">
    <Corner X="69.4102" Y="405.8622"/>
    <Corner X="72.0866" Y="405.8622"/>
    <Corner X="72.0866" Y="406.0622"/>
    <Corner X="69.6102" Y="406.0622"/>
    <Corner X="69.6102" Y="408.5804"/>
    <Corner X="69.4102" Y="408.5804"/>
  </Wall>
  <Wall Height="1">
    <Corner X="502.2706" Y="511.0966"/>
    <Corner X="505.6379" Y="511.0966"/>
    <Corner X="505.6379" Y="511.2966"/>
    <Corner X="502.4706" Y="511.2966"/>
    <Corner X="502.4706" Y="514.3108"/>
    <Corner X="502.2706" Y="514.3108"/>
  </Wall>
  <Wall Height="1">
    <Corner X="333.8985" Y="148.3710"/>
    <Corner X="336.2482" Y="148.3710"/>
    <Corner X="336.2482" Y="148.5710"/>
    <Corner X="334.0985" Y="148.5710"/>
    <Corner X="334.0985" Y="152.1551"/>
    <Corner X="333.8985" Y="152.1551"/>
  </Wall>
  <Wall Height="1">
    <Corner X="332.5950" Y="345.3471"/>
    <Corner X="335.9034" Y="345.3471"/>
    <Corner X="335.9034" Y="345.5471"/>
    <Corner X="332.7950" Y="345.5471"/>
    <Corner X="332.7950" Y="348.3553"/>
    <Corner X="332.5950" Y="348.3553"/>
  </Wall>
  <Wall Height="1">
    <Corner X="321.3015" Y="618.9937"/>
    <Corner X="325.0959" Y="618.9937"/>
    <Corner X="325.0959" Y="619.1937"/>
    <Corner X="321.5015" Y="619.1937"/>
    <Corner X="321.5015" Y="622.9685"/>
    <Corner X="321.3015" Y="622.9685"/>
  </Wall>
  <Wall Height="1">
    <Corner X="427.3609" Y="106.8299"/>
    <Corner X="429.9845" Y="106.8299"/>
    <Corner X="429.9845" Y="107.0299"/>
    <Corner X="427.5609" Y="107.0299"/>
    <Corner X="427.5609" Y="109.4582"/>
    <Corner X="427.3609" Y="109.4582"/>
  </Wall>
  <Wall Height="1">
    <Corner X="509.1963" Y="189.1282"/>
    <Corner X="512.8664" Y="189.1282"/>
    <Corner X="512.8664" Y="189.3282"/>
    <Corner X="509.3963" Y="189.3282"/>
    <Corner X="509.3963" Y="191.8575"/>
    <Corner X="509.1963" Y="191.8575"/>
  </Wall>
  <Wall Height="1">
    <Corner X="378.6969" Y="112.8107"/>
    <Corner X="381.0492" Y="112.8107"/>
    <Corner X="381.0492" Y="113.0107"/>
    <Corner X="378.8969" Y="113.0107"/>
    <Corner X="378.8969" Y="114.8361"/>
    <Corner X="378.6969" Y="114.8361"/>
  </Wall>
  <Wall Height="1">
    <Corner X="623.0917" Y="621.9270"/>
    <Corner X="625.6931" Y="621.9270"/>
    <Corner X="625.6931" Y="622.1270"/>
    <Corner X="623.2917" Y="622.1270"/>
    <Corner X="623.2917" Y="625.6925"/>
    <Corner X="623.0917" Y="625.6925"/>
  </Wall>
  <Wall Height="1">
    <Corner X="339.2466" Y="300.3994"/>
    <Corner X="343.2167" Y="300.3994"/>
    <Corner X="343.2167" Y="300.5994"/>
    <Corner X="339.4466" Y="300.5994"/>
    <Corner X="339.4466" Y="304.3586"/>
    <Corner X="339.2466" Y="304.3586"/>
  </Wall>
  <Wall Height="1">
    <Corner X="545.3191" Y="350.7760"/>
    <Corner X="548.9013" Y="350.7760"/>
    <Corner X="548.9013" Y="350.9760"/>
    <Corner X="545.5191" Y="350.9760"/>
    <Corner X="545.5191" Y="353.9342"/>
    <Corner X="545.3191" Y="353.9342"/>
  </Wall>
  <Wall Height="1">
    <Corner X="263.9653" Y="589.7762"/>
    <Corner X="267.7294" Y="589.7762"/>
    <Corner X="267.7294" Y="589.9762"/>
    <Corner X="264.1653" Y="589.9762"/>
    <Corner X="264.1653" Y="592.6349"/>
    <Corner X="263.9653" Y="592.6349"/>
  </Wall>
  <Wall Height="1">
    <Corner X="429.0329" Y="339.8945"/>
    <Corner X="432.1060" Y="339.8945"/>
    <Corner X="432.1060" Y="340.0945"/>
    <Corner X="429.2329" Y="340.0945"/>
    <Corner X="429.2329" Y="343.1682"/>
    <Corner X="429.0329" Y="343.1682"/>
  </Wall>
  <Wall Height="1">
    <Corner X="73.6128" Y="466.7363"/>
    <Corner X="77.4809" Y="466.7363"/>
    <Corner X="77.4809" Y="466.9363"/>
    <Corner X="73.8128" Y="466.9363"/>
    <Corner X="73.8128" Y="470.4125"/>
    <Corner X="73.6128" Y="470.4125"/>
  </Wall>
  <Wall Height="1">
    <Corner X="480.9353" Y="364.0660"/>
    <Corner X="483.6826" Y="364.0660"/>
    <Corner X="483.6826" Y="364.2660"/>
    <Corner X="481.1353" Y="364.2660"/>
    <Corner X="481.1353" Y="366.4869"/>
    <Corner X="480.9353" Y="366.4869"/>
  </Wall>
  <Wall Height="1">
    <Corner X="584.6777" Y="315.0589"/>
    <Corner X="587.3522" Y="315.0589"/>
    <Corner X="587.3522" Y="315.2589"/>
    <Corner X="584.8777" Y="315.2589"/>
    <Corner X="584.8777" Y="318.2767"/>
    <Corner X="584.6777" Y="318.2767"/>
  </Wall>
  <Wall Height="1">
    <Corner X="193.9243" Y="238.1044"/>
    <Corner X="196.9385" Y="238.1044"/>
    <Corner X="196.9385" Y="238.3044"/>
    <Corner X="194.1243" Y="238.3044"/>
    <Corner X="194.1243" Y="241.8777"/>
    <Corner X="193.9243" Y="241.8777"/>
  </Wall>
  <Wall Height="1">
    <Corner X="432.4812" Y="57.9921"/>
    <Corner X="434.6763" Y="57.9921"/>
    <Corner X="434.6763" Y="58.1921"/>
    <Corner X="432.6812" Y="58.1921"/>
    <Corner X="432.6812" Y="60.6368"/>
    <Corner X="432.4812" Y="60.6368"/>
  </Wall>
  <Wall Height="1">
    <Corner X="335.5470" Y="514.0419"/>
    <Corner X="338.3626" Y="514.0419"/>
    <Corner X="338.3626" Y="514.2419"/>
    <Corner X="335.7470" Y="514.2419"/>
    <Corner X="335.7470" Y="517.7057"/>
    <Corner X="335.5470" Y="517.7057"/>
  </Wall>
  <Wall Height="1">
    <Corner X="579.8942" Y="213.4903"/>
    <Corner X="583.4409" Y="213.4903"/>
    <Corner X="583.4409" Y="213.6903"/>
    <Corner X="580.0942" Y="213.6903"/>
    <Corner X="580.0942" Y="217.3841"/>
    <Corner X="579.8942" Y="217.3841"/>
  </Wall>
  <Wall Height="1">
    <Corner X="80.4020" Y="530.9242"/>
    <Corner X="83.0145" Y="530.9242"/>
    <Corner X="83.0145" Y="531.1242"/>
    <Corner X="80.6020" Y="531.1242"/>
    <Corner X="80.6020" Y="533.0916"/>
    <Corner X="80.4020" Y="533.0916"/>
  </Wall>
  <Wall Height="1">
    <Corner X="102.4551" Y="516.3120"/>
    <Corner X="106.4524" Y="516.3120"/>
    <Corner X="106.4524" Y="516.5120"/>
    <Corner X="102.6551" Y="516.5120"/>
    <Corner X="102.6551" Y="520.1252"/>
    <Corner X="102.4551" Y="520.1252"/>
  </Wall>
  <Wall Height="1">
    <Corner X="360.5238" Y="561.2969"/>
    <Corner X="364.0462" Y="561.2969"/>
    <Corner X="364.0462" Y="561.4969"/>
    <Corner X="360.7238" Y="561.4969"/>
    <Corner X="360.7238" Y="563.8019"/>
    <Corner X="360.5238" Y="563.8019"/>
  </Wall>
  <Wall Height="1">
    <Corner X="515.1460" Y="294.9984"/>
    <Corner X="518.8238" Y="294.9984"/>
    <Corner X="518.8238" Y="295.1984"/>
    <Corner X="515.3460" Y="295.1984"/>
    <Corner X="515.3460" Y="298.7002"/>
    <Corner X="515.1460" Y="298.7002"/>
  </Wall>
  <Wall Height="1">
    <Corner X="324.2273" Y="146.9935"/>
    <Corner X="327.3671" Y="146.9935"/>
    <Corner X="327.3671" Y="147.1935"/>
    <Corner X="324.4273" Y="147.1935"/>
    <Corner X="324.4273" Y="149.1137"/>
    <Corner X="324.2273" Y="149.1137"/>
  </Wall>
  <Wall Height="1">
    <Corner X="421.2424" Y="568.1141"/>
    <Corner X="423.4800" Y="568.1141"/>
    <Corner X="423.4800" Y="568.3141"/>
    <Corner X="421.4424" Y="568.3141"/>
    <Corner X="421.4424" Y="570.1910"/>
    <Corner X="421.2424" Y="570.1910"/>
  </Wall>
  <Wall Height="1">
    <Corner X="303.1724" Y="120.1659"/>
    <Corner X="306.1793" Y="120.1659"/>
    <Corner X="306.1793" Y="120.3659"/>
    <Corner X="303.3724" Y="120.3659"/>
    <Corner X="303.3724" Y="123.6970"/>
    <Corner X="303.1724" Y="123.6970"/>
  </Wall>
  <Wall Height="1">
    <Corner X="66.3995" Y="421.1730"/>
    <Corner X="68.6809" Y="421.1730"/>
    <Corner X="68.6809" Y="421.3730"/>
    <Corner X="66.5995" Y="421.3730"/>
    <Corner X="66.5995" Y="423.2145"/>
    <Corner X="66.3995" Y="423.2145"/>
  </Wall>
  <Wall Height="1">
    <Corner X="70.9009" Y="613.7157"/>
    <Corner X="73.1470" Y="613.7157"/>
    <Corner X="73.1470" Y="613.9157"/>
    <Corner X="71.1009" Y="613.9157"/>
    <Corner X="71.1009" Y="616.8889"/>
    <Corner X="70.9009" Y="616.8889"/>
  </Wall>
  <Wall Height="1">
    <Corner X="588.5561" Y="499.6398"/>
    <Corner X="592.1670" Y="499.6398"/>
    <Corner X="592.1670" Y="499.8398"/>
    <Corner X="588.7561" Y="499.8398"/>
    <Corner X="588.7561" Y="503.3543"/>
    <Corner X="588.5561" Y="503.3543"/>
  </Wall>
  <Wall Height="1">
    <Corner X="479.0972" Y="540.6532"/>
    <Corner X="482.6414" Y="540.6532"/>
    <Corner X="482.6414" Y="540.8532"/>
    <Corner X="479.2972" Y="540.8532"/>
    <Corner X="479.2972" Y="544.3216"/>
    <Corner X="479.0972" Y="544.3216"/>
  </Wall>
  <Wall Height="1">
    <Corner X="116.6942" Y="271.9491"/>
    <Corner X="120.2339" Y="271.9491"/>
    <Corner X="120.2339" Y="272.1491"/>
    <Corner X="116.8942" Y="272.1491"/>
    <Corner X="116.8942" Y="274.2585"/>
    <Corner X="116.6942" Y="274.2585"/>
  </Wall>
  <Wall Height="1">
    <Corner X="235.3255" Y="285.6538"/>
    <Corner X="237.8977" Y="285.6538"/>
    <Corner X="237.8977" Y="285.8538"/>
    <Corner X="235.5255" Y="285.8538"/>
    <Corner X="235.5255" Y="289.5325"/>
    <Corner X="235.3255" Y="289.5325"/>
  </Wall>
  <Wall Height="1">
    <Corner X="531.2212" Y="17.8289"/>
    <Corner X="533.8129" Y="17.8289"/>
    <Corner X="533.8129" Y="18.0289"/>
    <Corner X="531.4212" Y="18.0289"/>
    <Corner X="531.4212" Y="20.8262"/>
    <Corner X="531.2212" Y="20.8262"/>
  </Wall>
  <Wall Height="1">
    <Corner X="282.1573" Y="213.6979"/>
    <Corner X="285.6218" Y="213.6979"/>
    <Corner X="285.6218" Y="213.8979"/>
    <Corner X="282.3573" Y="213.8979"/>
    <Corner X="282.3573" Y="216.8060"/>
    <Corner X="282.1573" Y="216.8060"/>
  </Wall>
  <Wall Height="1">
    <Corner X="72.1049" Y="93.6530"/>
    <Corner X="75.4117" Y="93.6530"/>
    <Corner X="75.4117" Y="93.8530"/>
    <Corner X="72.3049" Y="93.8530"/>
    <Corner X="72.3049" Y="96.6551"/>
    <Corner X="72.1049" Y="96.6551"/>
  </Wall>
  <Wall Height="1">
    <Corner X="330.1348" Y="374.1137"/>
    <Corner X="333.7096" Y="374.1137"/>
    <Corner X="333.7096" Y="374.3137"/>
    <Corner X="330.3348" Y="374.3137"/>
    <Corner X="330.3348" Y="377.7275"/>
    <Corner X="330.1348" Y="377.7275"/>
  </Wall>
  <Wall Height="1">
    <Corner X="491.4626" Y="222.2125"/>
    <Corner X="495.2279" Y="222.2125"/>
    <Corner X="495.2279" Y="222.4125"/>
    <Corner X="491.6626" Y="222.4125"/>
    <Corner X="491.6626" Y="225.0859"/>
    <Corner X="491.4626" Y="225.0859"/>
  </Wall>
  <Wall Height="1">
    <Corner X="275.5130" Y="541.4095"/>
    <Corner X="278.1721" Y="541.4095"/>
    <Corner X="278.1721" Y="541.6095"/>
    <Corner X="275.7130" Y="541.6095"/>
    <Corner X="275.7130" Y="544.7569"/>
    <Corner X="275.5130" Y="544.7569"/>
  </Wall>
  <Wall Height="1">
    <Corner X="439.8119" Y="152.0414"/>
    <Corner X="442.7446" Y="152.0414"/>
    <Corner X="442.7446" Y="152.2414"/>
    <Corner X="440.0119" Y="152.2414"/>
    <Corner X="440.0119" Y="154.3911"/>
    <Corner X="439.8119" Y="154.3911"/>
  </Wall>
  <Wall Height="1">
    <Corner X="245.0781" Y="368.6431"/>
    <Corner X="248.9601" Y="368.6431"/>
    <Corner X="248.9601" Y="368.8431"/>
    <Corner X="245.2781" Y="368.8431"/>
    <Corner X="245.2781" Y="371.4758"/>
    <Corner X="245.0781" Y="371.4758"/>
  </Wall>
  <Wall Height="1">
    <Corner X="138.5010" Y="484.4146"/>
    <Corner X="140.6198" Y="484.4146"/>
    <Corner X="140.6198" Y="484.6146"/>
    <Corner X="138.7010" Y="484.6146"/>
    <Corner X="138.7010" Y="488.1174"/>
    <Corner X="138.5010" Y="488.1174"/>
  </Wall>
  <Wall Height="1">
    <Corner X="17.5827" Y="235.0290"/>
    <Corner X="21.0166" Y="235.0290"/>
    <Corner X="21.0166" Y="235.2290"/>
    <Corner X="17.7827" Y="235.2290"/>
    <Corner X="17.7827" Y="239.0084"/>
    <Corner X="17.5827" Y="239.0084"/>
  </Wall>
  <Wall Height="1">
    <Corner X="218.9390" Y="161.9335"/>
    <Corner X="222.6462" Y="161.9335"/>
    <Corner X="222.6462" Y="162.1335"/>
    <Corner X="219.1390" Y="162.1335"/>
    <Corner X="219.1390" Y="164.5146"/>
    <Corner X="218.9390" Y="164.5146"/>
  </Wall>
  <Wall Height="1">
    <Corner X="8.1440" Y="620.3862"/>
    <Corner X="10.5265" Y="620.3862"/>
    <Corner X="10.5265" Y="620.5862"/>
    <Corner X="8.3440" Y="620.5862"/>
    <Corner X="8.3440" Y="623.3366"/>
    <Corner X="8.1440" Y="623.3366"/>
  </Wall>
  <Wall Height="1">
    <Corner X="458.0108" Y="300.7680"/>
    <Corner X="460.4132" Y="300.7680"/>
    <Corner X="460.4132" Y="300.9680"/>
    <Corner X="458.2108" Y="300.9680"/>
    <Corner X="458.2108" Y="302.9585"/>
    <Corner X="458.0108" Y="302.9585"/>
  </Wall>
  <Wall Height="1">
    <Corner X="71.6192" Y="489.5676"/>
    <Corner X="75.3481" Y="489.5676"/>
    <Corner X="75.3481" Y="489.7676"/>
    <Corner X="71.8192" Y="489.7676"/>
    <Corner X="71.8192" Y="493.2634"/>
    <Corner X="71.6192" Y="493.2634"/>
  </Wall>
  <Wall Height="1">
    <Corner X="355.6663" Y="589.8526"/>
    <Corner X="358.3500" Y="589.8526"/>
    <Corner X="358.3500" Y="590.0526"/>
    <Corner X="355.8663" Y="590.0526"/>
    <Corner X="355.8663" Y="593.5545"/>
    <Corner X="355.6663" Y="593.5545"/>
  </Wall>
  <Wall Height="1">
    <Corner X="166.8355" Y="437.1769"/>
    <Corner X="168.9937" Y="437.1769"/>
    <Corner X="168.9937" Y="437.3769"/>
    <Corner X="167.0355" Y="437.3769"/>
    <Corner X="167.0355" Y="441.0861"/>
    <Corner X="166.8355" Y="441.0861"/>
  </Wall>
  <Wall Height="1">
    <Corner X="167.9688" Y="437.3340"/>
    <Corner X="170.4938" Y="437.3340"/>
    <Corner X="170.4938" Y="437.5340"/>
    <Corner X="168.1688" Y="437.5340"/>
    <Corner X="168.1688" Y="439.7860"/>
    <Corner X="167.9688" Y="439.7860"/>
  </Wall>
  <Wall Height="1">
    <Corner X="483.3507" Y="482.5303"/>
    <Corner X="485.9511" Y="482.5303"/>
    <Corner X="485.9511" Y="482.7303"/>
    <Corner X="483.5507" Y="482.7303"/>
    <Corner X="483.5507" Y="484.8023"/>
    <Corner X="483.3507" Y="484.8023"/>
  </Wall>
  <Wall Height="1">
    <Corner X="238.5214" Y="428.6313"/>
    <Corner X="242.0443" Y="428.6313"/>
    <Corner X="242.0443" Y="428.8313"/>
    <Corner X="238.7214" Y="428.8313"/>
    <Corner X="238.7214" Y="430.9557"/>
    <Corner X="238.5214" Y="430.9557"/>
  </Wall>
  <Wall Height="1">
    <Corner X="441.8337" Y="219.3177"/>
    <Corner X="444.0133" Y="219.3177"/>
    <Corner X="444.0133" Y="219.5177"/>
    <Corner X="442.0337" Y="219.5177"/>
    <Corner X="442.0337" Y="222.5119"/>
    <Corner X="441.8337" Y="222.5119"/>
  </Wall>
  <Wall Height="1">
    <Corner X="453.6021" Y="20.7365"/>
    <Corner X="456.7798" Y="20.7365"/>
    <Corner X="456.7798" Y="20.9365"/>
    <Corner X="453.8021" Y="20.9365"/>
    <Corner X="453.8021" Y="23.9213"/>
    <Corner X="453.6021" Y="23.9213"/>
  </Wall>
  <Wall Height="1">
    <Corner X="91.6090" Y="333.6330"/>
    <Corner X="95.5617" Y="333.6330"/>
    <Corner X="95.5617" Y="333.8330"/>
    <Corner X="91.8090" Y="333.8330"/>
    <Corner X="91.8090" Y="335.9508"/>
    <Corner X="91.6090" Y="335.9508"/>
  </Wall>
  <Wall Height="1">
    <Corner X="408.4443" Y="297.7891"/>
    <Corner X="412.3280" Y="297.7891"/>
    <Corner X="412.3280" Y="297.9891"/>
    <Corner X="408.6443" Y="297.9891"/>
    <Corner X="408.6443" Y="300.3445"/>
    <Corner X="408.4443" Y="300.3445"/>
  </Wall>
  <Wall Height="1">
    <Corner X="446.1199" Y="88.6768"/>
    <Corner X="449.8998" Y="88.6768"/>
    <Corner X="449.8998" Y="88.8768"/>
    <Corner X="446.3199" Y="88.8768"/>
    <Corner X="446.3199" Y="92.2592"/>
    <Corner X="446.1199" Y="92.2592"/>
  </Wall>
  <Wall Height="1">
    <Corner X="323.1242" Y="504.0055"/>
    <Corner X="327.0532" Y="504.0055"/>
    <Corner X="327.0532" Y="504.2055"/>
    <Corner X="323.3242" Y="504.2055"/>
    <Corner X="323.3242" Y="506.9320"/>
    <Corner X="323.1242" Y="506.9320"/>
  </Wall>
  <Wall Height="1">
    <Corner X="120.4407" Y="538.8164"/>
    <Corner X="124.2788" Y="538.8164"/>
    <Corner X="124.2788" Y="539.0164"/>
    <Corner X="120.6407" Y="539.0164"/>
    <Corner X="120.6407" Y="541.4133"/>
    <Corner X="120.4407" Y="541.4133"/>
  </Wall>
  <Wall Height="1">
    <Corner X="246.9470" Y="587.8366"/>
    <Corner X="249.6176" Y="587.8366"/>
    <Corner X="249.6176" Y="588.0366"/>
    <Corner X="247.1470" Y="588.0366"/>
    <Corner X="247.1470" Y="590.2198"/>
    <Corner X="246.9470" Y="590.2198"/>
  </Wall>
  <Wall Height="1">
    <Corner X="426.7977" Y="24.0689"/>
    <Corner X="430.2406" Y="24.0689"/>
    <Corner X="430.2406" Y="24.2689"/>
    <Corner X="426.9977" Y="24.2689"/>
    <Corner X="426.9977" Y="26.6970"/>
    <Corner X="426.7977" Y="26.6970"/>
  </Wall>
  <Wall Height="1">
    <Corner X="514.0794" Y="90.2675"/>
    <Corner X="516.7974" Y="90.2675"/>
    <Corner X="516.7974" Y="90.4675"/>
    <Corner X="514.2794" Y="90.4675"/>
    <Corner X="514.2794" Y="94.0126"/>
    <Corner X="514.0794" Y="94.0126"/>
  </Wall>
  <Wall Height="1">
    <Corner X="339.8872" Y="268.9974"/>
    <Corner X="343.5233" Y="268.9974"/>
    <Corner X="343.5233" Y="269.1974"/>
    <Corner X="340.0872" Y="269.1974"/>
    <Corner X="340.0872" Y="272.3149"/>
    <Corner X="339.8872" Y="272.3149"/>
  </Wall>
  <Wall Height="1">
    <Corner X="58.9725" Y="130.9680"/>
    <Corner X="62.3380" Y="130.9680"/>
    <Corner X="62.3380" Y="131.1680"/>
    <Corner X="59.1725" Y="131.1680"/>
    <Corner X="59.1725" Y="133.3531"/>
    <Corner X="58.9725" Y="133.3531"/>
  </Wall>
  <Wall Height="1">
    <Corner X="596.2679" Y="325.9950"/>
    <Corner X="598.6218" Y="325.9950"/>
    <Corner X="598.6218" Y="326.1950"/>
    <Corner X="596.4679" Y="326.1950"/>
    <Corner X="596.4679" Y="329.2149"/>
    <Corner X="596.2679" Y="329.2149"/>
  </Wall>
  <Wall Height="1">
    <Corner X="330.5536" Y="337.0778"/>
    <Corner X="332.6972" Y="337.0778"/>
    <Corner X="332.6972" Y="337.2778"/>
    <Corner X="330.7536" Y="337.2778"/>
    <Corner X="330.7536" Y="340.1608"/>
    <Corner X="330.5536" Y="340.1608"/>
  </Wall>
  <Wall Height="1">
    <Corner X="334.7015" Y="385.1574"/>
    <Corner X="337.7981" Y="385.1574"/>
    <Corner X="337.7981" Y="385.3574"/>
    <Corner X="334.9015" Y="385.3574"/>
    <Corner X="334.9015" Y="389.1124"/>
    <Corner X="334.7015" Y="389.1124"/>
  </Wall>
  <Wall Height="1">
    <Corner X="176.7595" Y="273.9523"/>
    <Corner X="180.0945" Y="273.9523"/>
    <Corner X="180.0945" Y="274.1523"/>
    <Corner X="176.9595" Y="274.1523"/>
    <Corner X="176.9595" Y="276.6650"/>
    <Corner X="176.7595" Y="276.6650"/>
  </Wall>
  <Wall Height="1">
    <Corner X="294.3948" Y="201.6401"/>
    <Corner X="297.9596" Y="201.6401"/>
    <Corner X="297.9596" Y="201.8401"/>
    <Corner X="294.5948" Y="201.8401"/>
    <Corner X="294.5948" Y="205.1160"/>
    <Corner X="294.3948" Y="205.1160"/>
  </Wall>
  <Wall Height="1">
    <Corner X="507.9709" Y="221.3333"/>
    <Corner X="510.2585" Y="221.3333"/>
    <Corner X="510.2585" Y="221.5333"/>
    <Corner X="508.1709" Y="221.5333"/>
    <Corner X="508.1709" Y="225.0940"/>
    <Corner X="507.9709" Y="225.0940"/>
  </Wall>
  <Wall Height="1">
    <Corner X="55.3413" Y="518.3948"/>
    <Corner X="59.1512" Y="518.3948"/>
    <Corner X="59.1512" Y="518.5948"/>
    <Corner X="55.5413" Y="518.5948"/>
    <Corner X="55.5413" Y="521.3230"/>
    <Corner X="55.3413" Y="521.3230"/>
  </Wall>
  <Wall Height="1">
    <Corner X="384.9320" Y="31.2401"/>
    <Corner X="388.9109" Y="31.2401"/>
    <Corner X="388.9109" Y="31.4401"/>
    <Corner X="385.1320" Y="31.4401"/>
    <Corner X="385.1320" Y="34.8811"/>
    <Corner X="384.9320" Y="34.8811"/>
  </Wall>
  <Wall Height="1">
    <Corner X="412.9983" Y="153.7913"/>
    <Corner X="416.2970" Y="153.7913"/>
    <Corner X="416.2970" Y="153.9913"/>
    <Corner X="413.1983" Y="153.9913"/>
    <Corner X="413.1983" Y="157.2938"/>
    <Corner X="412.9983" Y="157.2938"/>
  </Wall>
  <Wall Height="1">
    <Corner X="622.1079" Y="453.7517"/>
    <Corner X="625.4079" Y="453.7517"/>
    <Corner X="625.4079" Y="453.9517"/>
    <Corner X="622.3079" Y="453.9517"/>
    <Corner X="622.3079" Y="457.5130"/>
    <Corner X="622.1079" Y="457.5130"/>
  </Wall>
  <Wall Height="1">
    <Corner X="614.0365" Y="92.8653"/>
    <Corner X="616.7250" Y="92.8653"/>
    <Corner X="616.7250" Y="93.0653"/>
    <Corner X="614.2365" Y="93.0653"/>
    <Corner X="614.2365" Y="95.7831"/>
    <Corner X="614.0365" Y="95.7831"/>
  </Wall>
  <Wall Height="1">
    <Corner X="128.9642" Y="266.5025"/>
    <Corner X="132.6038" Y="266.5025"/>
    <Corner X="132.6038" Y="266.7025"/>
    <Corner X="129.1642" Y="266.7025"/>
    <Corner X="129.1642" Y="268.7916"/>
    <Corner X="128.9642" Y="268.7916"/>
  </Wall>
  <Wall Height="1">
    <Corner X="385.3184" Y="384.0887"/>
    <Corner X="387.5975" Y="384.0887"/>
    <Corner X="387.5975" Y="384.2887"/>
    <Corner X="385.5184" Y="384.2887"/>
    <Corner X="385.5184" Y="386.6924"/>
    <Corner X="385.3184" Y="386.6924"/>
  </Wall>
  <Wall Height="1">
    <Corner X="37.4248" Y="545.6561"/>
    <Corner X="41.0020" Y="545.6561"/>
    <Corner X="41.0020" Y="545.8561"/>
    <Corner X="37.6248" Y="545.8561"/>
    <Corner X="37.6248" Y="548.9540"/>
    <Corner X="37.4248" Y="548.9540"/>
  </Wall>
  <Wall Height="1">
    <Corner X="13.2511" Y="381.3551"/>
    <Corner X="15.7542" Y="381.3551"/>
    <Corner X="15.7542" Y="381.5551"/>
    <Corner X="13.4511" Y="381.5551"/>
    <Corner X="13.4511" Y="384.7153"/>
    <Corner X="13.2511" Y="384.7153"/>
  </Wall>
  <Wall Height="1">
    <Corner X="33.5266" Y="80.4514"/>
    <Corner X="36.7382" Y="80.4514"/>
    <Corner X="36.7382" Y="80.6514"/>
    <Corner X="33.7266" Y="80.6514"/>
    <Corner X="33.7266" Y="83.6662"/>
    <Corner X="33.5266" Y="83.6662"/>
  </Wall>
  <Wall Height="1">
    <Corner X="197.9183" Y="278.8784"/>
    <Corner X="201.5248" Y="278.8784"/>
    <Corner X="201.5248" Y="279.0784"/>
    <Corner X="198.1183" Y="279.0784"/>
    <Corner X="198.1183" Y="281.6577"/>
    <Corner X="197.9183" Y="281.6577"/>
  </Wall>
  <Wall Height="1">
    <Corner X="331.3057" Y="488.7578"/>
    <Corner X="335.0913" Y="488.7578"/>
    <Corner X="335.0913" Y="488.9578"/>
    <Corner X="331.5057" Y="488.9578"/>
    <Corner X="331.5057" Y="491.3322"/>
    <Corner X="331.3057" Y="491.3322"/>
  </Wall>
  <Wall Height="1">
    <Corner X="73.5960" Y="313.1610"/>
    <Corner X="76.7492" Y="313.1610"/>
    <Corner X="76.7492" Y="313.3610"/>
    <Corner X="73.7960" Y="313.3610"/>
    <Corner X="73.7960" Y="316.4858"/>
    <Corner X="73.5960" Y="316.4858"/>
  </Wall>
  <Wall Height="1">
    <Corner X="186.5810" Y="467.6573"/>
    <Corner X="189.7897" Y="467.6573"/>
    <Corner X="189.7897" Y="467.8573"/>
    <Corner X="186.7810" Y="467.8573"/>
    <Corner X="186.7810" Y="470.6695"/>
    <Corner X="186.5810" Y="470.6695"/>
  </Wall>
  <Wall Height="1">
    <Corner X="490.1456" Y="156.7650"/>
    <Corner X="493.0315" Y="156.7650"/>
    <Corner X="493.0315" Y="156.9650"/>
    <Corner X="490.3456" Y="156.9650"/>
    <Corner X="490.3456" Y="159.4386"/>
    <Corner X="490.1456" Y="159.4386"/>
  </Wall>
  <Wall Height="1">
    <Corner X="152.5814" Y="13.5342"/>
    <Corner X="155.5465" Y="13.5342"/>
    <Corner X="155.5465" Y="13.7342"/>
    <Corner X="152.7814" Y="13.7342"/>
    <Corner X="152.7814" Y="15.7024"/>
    <Corner X="152.5814" Y="15.7024"/>
  </Wall>
  <Wall Height="1">
    <Corner X="357.2015" Y="485.7852"/>
    <Corner X="359.2897" Y="485.7852"/>
    <Corner X="359.2897" Y="485.9852"/>
    <Corner X="357.4015" Y="485.9852"/>
    <Corner X="357.4015" Y="489.4227"/>
    <Corner X="357.2015" Y="489.4227"/>
  </Wall>
  <Wall Height="1">
    <Corner X="534.1551" Y="109.2522"/>
    <Corner X="536.8209" Y="109.2522"/>
    <Corner X="536.8209" Y="109.4522"/>
    <Corner X="534.3551" Y="109.4522"/>
    <Corner X="534.3551" Y="112.2547"/>
    <Corner X="534.1551" Y="112.2547"/>
  </Wall>
  <Wall Height="1">
    <Corner X="550.1175" Y="175.9500"/>
    <Corner X="552.8727" Y="175.9500"/>
    <Corner X="552.8727" Y="176.1500"/>
    <Corner X="550.3175" Y="176.1500"/>
    <Corner X="550.3175" Y="179.1013"/>
    <Corner X="550.1175" Y="179.1013"/>
  </Wall>
  <Wall Height="1">
    <Corner X="524.3585" Y="274.7531"/>
    <Corner X="527.3894" Y="274.7531"/>
    <Corner X="527.3894" Y="274.9531"/>
    <Corner X="524.5585" Y="274.9531"/>
    <Corner X="524.5585" Y="277.0428"/>
    <Corner X="524.3585" Y="277.0428"/>
  </Wall>
  <Wall Height="1">
    <Corner X="289.2907" Y="122.5307"/>
    <Corner X="291.9565" Y="122.5307"/>
    <Corner X="291.9565" Y="122.7307"/>
    <Corner X="289.4907" Y="122.7307"/>
    <Corner X="289.4907" Y="124.7332"/>
    <Corner X="289.2907" Y="124.7332"/>
  </Wall>
  <Wall Height="1">
    <Corner X="119.8039" Y="270.7173"/>
    <Corner X="123.2220" Y="270.7173"/>
    <Corner X="123.2220" Y="270.9173"/>
    <Corner X="120.0039" Y="270.9173"/>
    <Corner X="120.0039" Y="274.5368"/>
    <Corner X="119.8039" Y="274.5368"/>
  </Wall>
  <Wall Height="1">
    <Corner X="308.3003" Y="470.9242"/>
    <Corner X="311.3621" Y="470.9242"/>
    <Corner X="311.3621" Y="471.1242"/>
    <Corner X="308.5003" Y="471.1242"/>
    <Corner X="308.5003" Y="473.0004"/>
    <Corner X="308.3003" Y="473.0004"/>
  </Wall>
  <Wall Height="1">
    <Corner X="510.1706" Y="350.7954"/>
    <Corner X="512.2261" Y="350.7954"/>
    <Corner X="512.2261" Y="350.9954"/>
    <Corner X="510.3706" Y="350.9954"/>
    <Corner X="510.3706" Y="353.7246"/>
    <Corner X="510.1706" Y="353.7246"/>
  </Wall>
  <Wall Height="1">
    <Corner X="131.6297" Y="347.6233"/>
    <Corner X="135.4920" Y="347.6233"/>
    <Corner X="135.4920" Y="347.8233"/>
    <Corner X="131.8297" Y="347.8233"/>
    <Corner X="131.8297" Y="349.8906"/>
    <Corner X="131.6297" Y="349.8906"/>
  </Wall>
  <Wall Height="1">
    <Corner X="70.6310" Y="516.4308"/>
    <Corner X="72.8688" Y="516.4308"/>
    <Corner X="72.8688" Y="516.6308"/>
    <Corner X="70.8310" Y="516.6308"/>
    <Corner X="70.8310" Y="520.0225"/>
    <Corner X="70.6310" Y="520.0225"/>
  </Wall>
  <Wall Height="1">
    <Corner X="167.7116" Y="185.6495"/>
    <Corner X="170.2370" Y="185.6495"/>
    <Corner X="170.2370" Y="185.8495"/>
    <Corner X="167.9116" Y="185.8495"/>
    <Corner X="167.9116" Y="189.0979"/>
    <Corner X="167.7116" Y="189.0979"/>
  </Wall>
  <Wall Height="1">
    <Corner X="598.0850" Y="360.5219"/>
    <Corner X="601.1007" Y="360.5219"/>
    <Corner X="601.1007" Y="360.7219"/>
    <Corner X="598.2850" Y="360.7219"/>
    <Corner X="598.2850" Y="363.4059"/>
    <Corner X="598.0850" Y="363.4059"/>
  </Wall>
  <Wall Height="1">
    <Corner X="148.8453" Y="602.3157"/>
    <Corner X="152.1819" Y="602.3157"/>
    <Corner X="152.1819" Y="602.5157"/>
    <Corner X="149.0453" Y="602.5157"/>
    <Corner X="149.0453" Y="606.2620"/>
    <Corner X="148.8453" Y="606.2620"/>
  </Wall>
  <Wall Height="1">
    <Corner X="51.5464" Y="468.4649"/>
    <Corner X="55.1825" Y="468.4649"/>
    <Corner X="55.1825" Y="468.6649"/>
    <Corner X="51.7464" Y="468.6649"/>
    <Corner X="51.7464" Y="471.3501"/>
    <Corner X="51.5464" Y="471.3501"/>
  </Wall>
  <Wall Height="1">
    <Corner X="460.6541" Y="600.1517"/>
    <Corner X="464.0299" Y="600.1517"/>
    <Corner X="464.0299" Y="600.3517"/>
    <Corner X="460.8541" Y="600.3517"/>
    <Corner X="460.8541" Y="603.8995"/>
    <Corner X="460.6541" Y="603.8995"/>
  </Wall>
  <Wall Height="1">
    <Corner X="480.9116" Y="135.8148"/>
    <Corner X="484.7991" Y="135.8148"/>
    <Corner X="484.7991" Y="136.0148"/>
    <Corner X="481.1116" Y="136.0148"/>
    <Corner X="481.1116" Y="137.9882"/>
    <Corner X="480.9116" Y="137.9882"/>
  </Wall>
  <Wall Height="1">
    <Corner X="99.3099" Y="606.8577"/>
    <Corner X="102.0329" Y="606.8577"/>
    <Corner X="102.0329" Y="607.0577"/>
    <Corner X="99.5099" Y="607.0577"/>
    <Corner X="99.5099" Y="610.3295"/>
    <Corner X="99.3099" Y="610.3295"/>
  </Wall>
  <Wall Height="1">
    <Corner X="306.6282" Y="540.9508"/>
    <Corner X="310.5911" Y="540.9508"/>
    <Corner X="310.5911" Y="541.1508"/>
    <Corner X="306.8282" Y="541.1508"/>
    <Corner X="306.8282" Y="544.3551"/>
    <Corner X="306.6282" Y="544.3551"/>
  </Wall>
  <Wall Height="1">
    <Corner X="255.7108" Y="287.9178"/>
    <Corner X="259.4796" Y="287.9178"/>
    <Corner X="259.4796" Y="288.1178"/>
    <Corner X="255.9108" Y="288.1178"/>
    <Corner X="255.9108" Y="291.4210"/>
    <Corner X="255.7108" Y="291.4210"/>
  </Wall>
  <Wall Height="1">
    <Corner X="132.2249" Y="568.4469"/>
    <Corner X="135.8153" Y="568.4469"/>
    <Corner X="135.8153" Y="568.6469"/>
    <Corner X="132.4249" Y="568.6469"/>
    <Corner X="132.4249" Y="570.4504"/>
    <Corner X="132.2249" Y="570.4504"/>
  </Wall>
  <Wall Height="1">
    <Corner X="188.2782" Y="450.9020"/>
    <Corner X="190.5699" Y="450.9020"/>
    <Corner X="190.5699" Y="451.1020"/>
    <Corner X="188.4782" Y="451.1020"/>
    <Corner X="188.4782" Y="454.4801"/>
    <Corner X="188.2782" Y="454.4801"/>
  </Wall>
  <Wall Height="1">
    <Corner X="394.4828" Y="272.4322"/>
    <Corner X="397.6618" Y="272.4322"/>
    <Corner X="397.6618" Y="272.6322"/>
    <Corner X="394.6828" Y="272.6322"/>
    <Corner X="394.6828" Y="276.0648"/>
    <Corner X="394.4828" Y="276.0648"/>
  </Wall>
  <Wall Height="1">
    <Corner X="522.2221" Y="308.9523"/>
    <Corner X="525.6939" Y="308.9523"/>
    <Corner X="525.6939" Y="309.1523"/>
    <Corner X="522.4221" Y="309.1523"/>
    <Corner X="522.4221" Y="311.0882"/>
    <Corner X="522.2221" Y="311.0882"/>
  </Wall>
  <Wall Height="1">
    <Corner X="521.8845" Y="43.8836"/>
    <Corner X="525.1602" Y="43.8836"/>
    <Corner X="525.1602" Y="44.0836"/>
    <Corner X="522.0845" Y="44.0836"/>
    <Corner X="522.0845" Y="47.7609"/>
    <Corner X="521.8845" Y="47.7609"/>
  </Wall>
  <Wall Height="1">
    <Corner X="220.6784" Y="481.6908"/>
    <Corner X="223.5845" Y="481.6908"/>
    <Corner X="223.5845" Y="481.8908"/>
    <Corner X="220.8784" Y="481.8908"/>
    <Corner X="220.8784" Y="484.2531"/>
    <Corner X="220.6784" Y="484.2531"/>
  </Wall>
  <Wall Height="1">
    <Corner X="46.5575" Y="147.8092"/>
    <Corner X="49.6297" Y="147.8092"/>
    <Corner X="49.6297" Y="148.0092"/>
    <Corner X="46.7575" Y="148.0092"/>
    <Corner X="46.7575" Y="150.7790"/>
    <Corner X="46.5575" Y="150.7790"/>
  </Wall>
  <Wall Height="1">
    <Corner X="576.0548" Y="69.7391"/>
    <Corner X="578.8141" Y="69.7391"/>
    <Corner X="578.8141" Y="69.9391"/>
    <Corner X="576.2548" Y="69.9391"/>
    <Corner X="576.2548" Y="73.7091"/>
    <Corner X="576.0548" Y="73.7091"/>
  </Wall>
  <Wall Height="1">
    <Corner X="73.8209" Y="415.9727"/>
    <Corner X="77.6229" Y="415.9727"/>
    <Corner X="77.6229" Y="416.1727"/>
    <Corner X="74.0209" Y="416.1727"/>
    <Corner X="74.0209" Y="419.0059"/>
    <Corner X="73.8209" Y="419.0059"/>
  </Wall>
  <Wall Height="1">
    <Corner X="473.2939" Y="412.9050"/>
    <Corner X="475.5488" Y="412.9050"/>
    <Corner X="475.5488" Y="413.1050"/>
    <Corner X="473.4939" Y="413.1050"/>
    <Corner X="473.4939" Y="416.1399"/>
    <Corner X="473.2939" Y="416.1399"/>
  </Wall>
  <Wall Height="1">
    <Corner X="49.9951" Y="414.2024"/>
    <Corner X="53.5242" Y="414.2024"/>
    <Corner X="53.5242" Y="414.4024"/>
    <Corner X="50.1951" Y="414.4024"/>
    <Corner X="50.1951" Y="416.6789"/>
    <Corner X="49.9951" Y="416.6789"/>
  </Wall>
  <Wall Height="1">
    <Corner X="40.8621" Y="405.3717"/>
    <Corner X="43.5158" Y="405.3717"/>
    <Corner X="43.5158" Y="405.5717"/>
    <Corner X="41.0621" Y="405.5717"/>
    <Corner X="41.0621" Y="408.8395"/>
    <Corner X="40.8621" Y="408.8395"/>
  </Wall>
  <Wall Height="1">
    <Corner X="519.7701" Y="620.7373"/>
    <Corner X="523.5740" Y="620.7373"/>
    <Corner X="523.5740" Y="620.9373"/>
    <Corner X="519.9701" Y="620.9373"/>
    <Corner X="519.9701" Y="622.9781"/>
    <Corner X="519.7701" Y="622.9781"/>
  </Wall>
  <Wall Height="1">
    <Corner X="17.1546" Y="66.6957"/>
    <Corner X="20.1835" Y="66.6957"/>
    <Corner X="20.1835" Y="66.8957"/>
    <Corner X="17.3546" Y="66.8957"/>
    <Corner X="17.3546" Y="69.9594"/>
    <Corner X="17.1546" Y="69.9594"/>
  </Wall>
  <Wall Height="1">
    <Corner X="566.3662" Y="69.4926"/>
    <Corner X="568.8482" Y="69.4926"/>
    <Corner X="568.8482" Y="69.6926"/>
    <Corner X="566.5662" Y="69.6926"/>
    <Corner X="566.5662" Y="72.1172"/>
    <Corner X="566.3662" Y="72.1172"/>
  </Wall>
  <Wall Height="1">
    <Corner X="79.2417" Y="613.7858"/>
    <Corner X="81.7293" Y="613.7858"/>
    <Corner X="81.7293" Y="613.9858"/>
    <Corner X="79.4417" Y="613.9858"/>
    <Corner X="79.4417" Y="616.2719"/>
    <Corner X="79.2417" Y="616.2719"/>
  </Wall>
  <Wall Height="1">
    <Corner X="554.1430" Y="351.0942"/>
    <Corner X="556.3256" Y="351.0942"/>
    <Corner X="556.3256" Y="351.2942"/>
    <Corner X="554.3430" Y="351.2942"/>
    <Corner X="554.3430" Y="354.3856"/>
    <Corner X="554.1430" Y="354.3856"/>
  </Wall>
  <Wall Height="1">
    <Corner X="393.6151" Y="216.2785"/>
    <Corner X="395.8234" Y="216.2785"/>
    <Corner X="395.8234" Y="216.4785"/>
    <Corner X="393.8151" Y="216.4785"/>
    <Corner X="393.8151" Y="219.0096"/>
    <Corner X="393.6151" Y="219.0096"/>
  </Wall>
  <Wall Height="1">
    <Corner X="527.4322" Y="275.3462"/>
    <Corner X="529.5627" Y="275.3462"/>
    <Corner X="529.5627" Y="275.5462"/>
    <Corner X="527.6322" Y="275.5462"/>
    <Corner X="527.6322" Y="277.5249"/>
    <Corner X="527.4322" Y="277.5249"/>
  </Wall>
  <Wall Height="1">
    <Corner X="496.6689" Y="14.7575"/>
    <Corner X="500.1120" Y="14.7575"/>
    <Corner X="500.1120" Y="14.9575"/>
    <Corner X="496.8689" Y="14.9575"/>
    <Corner X="496.8689" Y="17.8072"/>
    <Corner X="496.6689" Y="17.8072"/>
  </Wall>
  <Wall Height="1">
    <Corner X="212.5431" Y="424.8090"/>
    <Corner X="215.5535" Y="424.8090"/>
    <Corner X="215.5535" Y="425.0090"/>
    <Corner X="212.7431" Y="425.0090"/>
    <Corner X="212.7431" Y="428.3366"/>
    <Corner X="212.5431" Y="428.3366"/>
  </Wall>
  <Wall Height="1">
    <Corner X="376.1849" Y="286.2173"/>
    <Corner X="378.7454" Y="286.2173"/>
    <Corner X="378.7454" Y="286.4173"/>
    <Corner X="376.3849" Y="286.4173"/>
    <Corner X="376.3849" Y="288.7959"/>
    <Corner X="376.1849" Y="288.7959"/>
  </Wall>
  <Wall Height="1">
    <Corner X="216.2483" Y="357.5222"/>
    <Corner X="218.4966" Y="357.5222"/>
    <Corner X="218.4966" Y="357.7222"/>
    <Corner X="216.4483" Y="357.7222"/>
    <Corner X="216.4483" Y="361.0298"/>
    <Corner X="216.2483" Y="361.0298"/>
  </Wall>
  <Wall Height="1">
    <Corner X="253.7660" Y="440.6505"/>
    <Corner X="257.7589" Y="440.6505"/>
    <Corner X="257.7589" Y="440.8505"/>
    <Corner X="253.9660" Y="440.8505"/>
    <Corner X="253.9660" Y="444.3753"/>
    <Corner X="253.7660" Y="444.3753"/>
  </Wall>
  <Wall Height="1">
    <Corner X="266.7895" Y="380.7306"/>
    <Corner X="269.2748" Y="380.7306"/>
    <Corner X="269.2748" Y="380.9306"/>
    <Corner X="266.9895" Y="380.9306"/>
    <Corner X="266.9895" Y="383.8637"/>
    <Corner X="266.7895" Y="383.8637"/>
  </Wall>
  <Wall Height="1">
    <Corner X="565.1712" Y="473.9303"/>
    <Corner X="568.4824" Y="473.9303"/>
    <Corner X="568.4824" Y="474.1303"/>
    <Corner X="565.3712" Y="474.1303"/>
    <Corner X="565.3712" Y="476.0528"/>
    <Corner X="565.1712" Y="476.0528"/>
  </Wall>
  <Wall Height="1">
    <Corner X="87.1387" Y="164.8692"/>
    <Corner X="89.9403" Y="164.8692"/>
    <Corner X="89.9403" Y="165.0692"/>
    <Corner X="87.3387" Y="165.0692"/>
    <Corner X="87.3387" Y="167.2645"/>
    <Corner X="87.1387" Y="167.2645"/>
  </Wall>
  <Wall Height="1">
    <Corner X="322.6926" Y="468.3088"/>
    <Corner X="325.3078" Y="468.3088"/>
    <Corner X="325.3078" Y="468.5088"/>
    <Corner X="322.8926" Y="468.5088"/>
    <Corner X="322.8926" Y="471.3243"/>
    <Corner X="322.6926" Y="471.3243"/>
  </Wall>
  <Wall Height="1">
    <Corner X="47.1067" Y="80.3728"/>
    <Corner X="49.2323" Y="80.3728"/>
    <Corner X="49.2323" Y="80.5728"/>
    <Corner X="47.3067" Y="80.5728"/>
    <Corner X="47.3067" Y="83.5288"/>
    <Corner X="47.1067" Y="83.5288"/>
  </Wall>
  <Wall Height="1">
    <Corner X="217.5242" Y="518.2852"/>
    <Corner X="221.4142" Y="518.2852"/>
    <Corner X="221.4142" Y="518.4852"/>
    <Corner X="217.7242" Y="518.4852"/>
    <Corner X="217.7242" Y="522.2204"/>
    <Corner X="217.5242" Y="522.2204"/>
  </Wall>
  <Wall Height="1">
    <Corner X="527.6209" Y="293.4325"/>
    <Corner X="530.5414" Y="293.4325"/>
    <Corner X="530.5414" Y="293.6325"/>
    <Corner X="527.8209" Y="293.6325"/>
    <Corner X="527.8209" Y="297.2398"/>
    <Corner X="527.6209" Y="297.2398"/>
  </Wall>
  <Wall Height="1">
    <Corner X="380.5028" Y="211.8745"/>
    <Corner X="384.0318" Y="211.8745"/>
    <Corner X="384.0318" Y="212.0745"/>
    <Corner X="380.7028" Y="212.0745"/>
    <Corner X="380.7028" Y="215.3834"/>
    <Corner X="380.5028" Y="215.3834"/>
  </Wall>
  <Wall Height="1">
    <Corner X="39.7833" Y="472.5930"/>
    <Corner X="42.7956" Y="472.5930"/>
    <Corner X="42.7956" Y="472.7930"/>
    <Corner X="39.9833" Y="472.7930"/>
    <Corner X="39.9833" Y="474.8490"/>
    <Corner X="39.7833" Y="474.8490"/>
  </Wall>
  <Wall Height="1">
    <Corner X="299.6380" Y="400.1239"/>
    <Corner X="302.9640" Y="400.1239"/>
    <Corner X="302.9640" Y="400.3239"/>
    <Corner X="299.8380" Y="400.3239"/>
    <Corner X="299.8380" Y="403.2033"/>
    <Corner X="299.6380" Y="403.2033"/>
  </Wall>
  <Wall Height="1">
    <Corner X="59.0896" Y="28.3518"/>
    <Corner X="61.9356" Y="28.3518"/>
    <Corner X="61.9356" Y="28.5518"/>
    <Corner X="59.2896" Y="28.5518"/>
    <Corner X="59.2896" Y="31.1206"/>
    <Corner X="59.0896" Y="31.1206"/>
  </Wall>
  <Wall Height="1">
    <Corner X="28.1775" Y="210.5528"/>
    <Corner X="31.5443" Y="210.5528"/>
    <Corner X="31.5443" Y="210.7528"/>
    <Corner X="28.3775" Y="210.7528"/>
    <Corner X="28.3775" Y="213.6834"/>
    <Corner X="28.1775" Y="213.6834"/>
  </Wall>
  <Wall Height="1">
    <Corner X="73.2037" Y="379.0258"/>
    <Corner X="76.4102" Y="379.0258"/>
    <Corner X="76.4102" Y="379.2258"/>
    <Corner X="73.4037" Y="379.2258"/>
    <Corner X="73.4037" Y="381.1424"/>
    <Corner X="73.2037" Y="381.1424"/>
  </Wall>
  <Wall Height="1">
    <Corner X="421.3591" Y="60.7387"/>
    <Corner X="424.3101" Y="60.7387"/>
    <Corner X="424.3101" Y="60.9387"/>
    <Corner X="421.5591" Y="60.9387"/>
    <Corner X="421.5591" Y="63.2744"/>
    <Corner X="421.3591" Y="63.2744"/>
  </Wall>
  <Wall Height="1">
    <Corner X="552.6176" Y="584.9210"/>
    <Corner X="555.2924" Y="584.9210"/>
    <Corner X="555.2924" Y="585.1210"/>
    <Corner X="552.8176" Y="585.1210"/>
    <Corner X="552.8176" Y="587.2812"/>
    <Corner X="552.6176" Y="587.2812"/>
  </Wall>
  <Wall Height="1">
    <Corner X="427.3028" Y="260.3407"/>
    <Corner X="430.4311" Y="260.3407"/>
    <Corner X="430.4311" Y="260.5407"/>
    <Corner X="427.5028" Y="260.5407"/>
    <Corner X="427.5028" Y="262.4604"/>
    <Corner X="427.3028" Y="262.4604"/>
  </Wall>
  <Wall Height="1">
    <Corner X="341.7252" Y="117.6644"/>
    <Corner X="344.5023" Y="117.6644"/>
    <Corner X="344.5023" Y="117.8644"/>
    <Corner X="341.9252" Y="117.8644"/>
    <Corner X="341.9252" Y="120.0579"/>
    <Corner X="341.7252" Y="120.0579"/>
  </Wall>
  <Wall Height="1">
    <Corner X="225.7186" Y="413.0013"/>
    <Corner X="228.3718" Y="413.0013"/>
    <Corner X="228.3718" Y="413.2013"/>
    <Corner X="225.9186" Y="413.2013"/>
    <Corner X="225.9186" Y="416.4629"/>
    <Corner X="225.7186" Y="416.4629"/>
  </Wall>
  <Wall Height="1">
    <Corner X="575.2662" Y="140.5130"/>
    <Corner X="579.0131" Y="140.5130"/>
    <Corner X="579.0131" Y="140.7130"/>
    <Corner X="575.4662" Y="140.7130"/>
    <Corner X="575.4662" Y="143.3472"/>
    <Corner X="575.2662" Y="143.3472"/>
  </Wall>
  <Wall Height="1">
    <Corner X="398.4396" Y="118.8119"/>
    <Corner X="400.5242" Y="118.8119"/>
    <Corner X="400.5242" Y="119.0119"/>
    <Corner X="398.6396" Y="119.0119"/>
    <Corner X="398.6396" Y="121.0816"/>
    <Corner X="398.4396" Y="121.0816"/>
  </Wall>
  <Wall Height="1">
    <Corner X="480.2496" Y="130.2646"/>
    <Corner X="483.5638" Y="130.2646"/>
    <Corner X="483.5638" Y="130.4646"/>
    <Corner X="480.4496" Y="130.4646"/>
    <Corner X="480.4496" Y="133.8699"/>
    <Corner X="480.2496" Y="133.8699"/>
  </Wall>
  <Wall Height="1">
    <Corner X="590.2432" Y="431.2005"/>
    <Corner X="592.8112" Y="431.2005"/>
    <Corner X="592.8112" Y="431.4005"/>
    <Corner X="590.4432" Y="431.4005"/>
    <Corner X="590.4432" Y="434.0393"/>
    <Corner X="590.2432" Y="434.0393"/>
  </Wall>
  <Wall Height="1">
    <Corner X="591.8267" Y="130.1892"/>
    <Corner X="594.1104" Y="130.1892"/>
    <Corner X="594.1104" Y="130.3892"/>
    <Corner X="592.0267" Y="130.3892"/>
    <Corner X="592.0267" Y="133.5235"/>
    <Corner X="591.8267" Y="133.5235"/>
  </Wall>
  <Wall Height="1">
    <Corner X="262.8412" Y="329.3769"/>
    <Corner X="265.7101" Y="329.3769"/>
    <Corner X="265.7101" Y="329.5769"/>
    <Corner X="263.0412" Y="329.5769"/>
    <Corner X="263.0412" Y="332.6139"/>
    <Corner X="262.8412" Y="332.6139"/>
  </Wall>
  <Wall Height="1">
    <Corner X="246.1540" Y="567.8713"/>
    <Corner X="249.9187" Y="567.8713"/>
    <Corner X="249.9187" Y="568.0713"/>
    <Corner X="246.3540" Y="568.0713"/>
    <Corner X="246.3540" Y="570.6668"/>
    <Corner X="246.1540" Y="570.6668"/>
  </Wall>
  <Wall Height="1">
    <Corner X="315.1904" Y="227.7755"/>
    <Corner X="318.2958" Y="227.7755"/>
    <Corner X="318.2958" Y="227.9755"/>
    <Corner X="315.3904" Y="227.9755"/>
    <Corner X="315.3904" Y="231.5534"/>
    <Corner X="315.1904" Y="231.5534"/>
  </Wall>
  <Wall Height="1">
    <Corner X="41.8439" Y="319.6248"/>
    <Corner X="45.4014" Y="319.6248"/>
    <Corner X="45.4014" Y="319.8248"/>
    <Corner X="42.0439" Y="319.8248"/>
    <Corner X="42.0439" Y="322.7953"/>
    <Corner X="41.8439" Y="322.7953"/>
  </Wall>
  <Wall Height="1">
    <Corner X="255.4749" Y="399.3301"/>
    <Corner X="258.5202" Y="399.3301"/>
    <Corner X="258.5202" Y="399.5301"/>
    <Corner X="255.6749" Y="399.5301"/>
    <Corner X="255.6749" Y="401.4095"/>
    <Corner X="255.4749" Y="401.4095"/>
  </Wall>
  <Wall Height="1">
    <Corner X="473.3698" Y="104.9870"/>
    <Corner X="476.8914" Y="104.9870"/>
    <Corner X="476.8914" Y="105.1870"/>
    <Corner X="473.5698" Y="105.1870"/>
    <Corner X="473.5698" Y="107.8130"/>
    <Corner X="473.3698" Y="107.8130"/>
  </Wall>
  <Wall Height="1">
    <Corner X="296.8369" Y="100.9090"/>
    <Corner X="299.1331" Y="100.9090"/>
    <Corner X="299.1331" Y="101.1090"/>
    <Corner X="297.0369" Y="101.1090"/>
    <Corner X="297.0369" Y="104.7327"/>
    <Corner X="296.8369" Y="104.7327"/>
  </Wall>
  <Wall Height="1">
    <Corner X="390.0811" Y="33.6098"/>
    <Corner X="392.8330" Y="33.6098"/>
    <Corner X="392.8330" Y="33.8098"/>
    <Corner X="390.2811" Y="33.8098"/>
    <Corner X="390.2811" Y="37.0536"/>
    <Corner X="390.0811" Y="37.0536"/>
  </Wall>
  <Wall Height="1">
    <Corner X="440.5210" Y="354.0688"/>
    <Corner X="444.0698" Y="354.0688"/>
    <Corner X="444.0698" Y="354.2688"/>
    <Corner X="440.7210" Y="354.2688"/>
    <Corner X="440.7210" Y="356.1849"/>
    <Corner X="440.5210" Y="356.1849"/>
  </Wall>
  <Wall Height="1">
    <Corner X="394.2304" Y="9.0760"/>
    <Corner X="397.9233" Y="9.0760"/>
    <Corner X="397.9233" Y="9.2760"/>
    <Corner X="394.4304" Y="9.2760"/>
    <Corner X="394.4304" Y="11.4161"/>
    <Corner X="394.2304" Y="11.4161"/>
  </Wall>
  <Wall Height="1">
    <Corner X="331.0196" Y="118.4788"/>
    <Corner X="333.0263" Y="118.4788"/>
    <Corner X="333.0263" Y="118.6788"/>
    <Corner X="331.2196" Y="118.6788"/>
    <Corner X="331.2196" Y="120.9236"/>
    <Corner X="331.0196" Y="120.9236"/>
  </Wall>
  <Wall Height="1">
    <Corner X="124.2083" Y="619.5122"/>
    <Corner X="126.8607" Y="619.5122"/>
    <Corner X="126.8607" Y="619.7122"/>
    <Corner X="124.4083" Y="619.7122"/>
    <Corner X="124.4083" Y="621.9039"/>
    <Corner X="124.2083" Y="621.9039"/>
  </Wall>
  <Wall Height="1">
    <Corner X="606.2648" Y="110.1435"/>
    <Corner X="608.6831" Y="110.1435"/>
    <Corner X="608.6831" Y="110.3435"/>
    <Corner X="606.4648" Y="110.3435"/>
    <Corner X="606.4648" Y="112.6453"/>
    <Corner X="606.2648" Y="112.6453"/>
  </Wall>
  <Wall Height="1">
    <Corner X="560.0616" Y="214.4683"/>
    <Corner X="562.6515" Y="214.4683"/>
    <Corner X="562.6515" Y="214.6683"/>
    <Corner X="560.2616" Y="214.6683"/>
    <Corner X="560.2616" Y="216.4700"/>
    <Corner X="560.0616" Y="216.4700"/>
  </Wall>
  <Wall Height="1">
    <Corner X="131.8218" Y="222.8543"/>
    <Corner X="134.9713" Y="222.8543"/>
    <Corner X="134.9713" Y="223.0543"/>
    <Corner X="132.0218" Y="223.0543"/>
    <Corner X="132.0218" Y="226.1018"/>
    <Corner X="131.8218" Y="226.1018"/>
  </Wall>
  <Wall Height="1">
    <Corner X="33.7990" Y="32.7379"/>
    <Corner X="37.3149" Y="32.7379"/>
    <Corner X="37.3149" Y="32.9379"/>
    <Corner X="33.9990" Y="32.9379"/>
    <Corner X="33.9990" Y="35.7225"/>
    <Corner X="33.7990" Y="35.7225"/>
  </Wall>
  <Wall Height="1">
    <Corner X="497.7764" Y="394.0064"/>
    <Corner X="501.4017" Y="394.0064"/>
    <Corner X="501.4017" Y="394.2064"/>
    <Corner X="497.9764" Y="394.2064"/>
    <Corner X="497.9764" Y="397.7349"/>
    <Corner X="497.7764" Y="397.7349"/>
  </Wall>
  <Wall Height="1">
    <Corner X="214.3819" Y="194.9028"/>
    <Corner X="217.5410" Y="194.9028"/>
    <Corner X="217.5410" Y="195.1028"/>
    <Corner X="214.5819" Y="195.1028"/>
    <Corner X="214.5819" Y="198.3930"/>
    <Corner X="214.3819" Y="198.3930"/>
  </Wall>
  <Wall Height="1">
    <Corner X="593.1752" Y="160.2927"/>
    <Corner X="595.9068" Y="160.2927"/>
    <Corner X="595.9068" Y="160.4927"/>
    <Corner X="593.3752" Y="160.4927"/>
    <Corner X="593.3752" Y="163.4762"/>
    <Corner X="593.1752" Y="163.4762"/>
  </Wall>
  <Wall Height="1">
    <Corner X="524.7973" Y="74.3818"/>
    <Corner X="526.9895" Y="74.3818"/>
    <Corner X="526.9895" Y="74.5818"/>
    <Corner X="524.9973" Y="74.5818"/>
    <Corner X="524.9973" Y="77.5628"/>
    <Corner X="524.7973" Y="77.5628"/>
  </Wall>
  <Wall Height="1">
    <Corner X="432.3537" Y="550.3963"/>
    <Corner X="435.2211" Y="550.3963"/>
    <Corner X="435.2211" Y="550.5963"/>
    <Corner X="432.5537" Y="550.5963"/>
    <Corner X="432.5537" Y="553.3408"/>
    <Corner X="432.3537" Y="553.3408"/>
  </Wall>
  <Wall Height="1">
    <Corner X="252.3601" Y="303.7050"/>
    <Corner X="255.6116" Y="303.7050"/>
    <Corner X="255.6116" Y="303.9050"/>
    <Corner X="252.5601" Y="303.9050"/>
    <Corner X="252.5601" Y="307.5941"/>
    <Corner X="252.3601" Y="307.5941"/>
  </Wall>
  <Wall Height="1">
    <Corner X="523.5821" Y="458.3111"/>
    <Corner X="526.6245" Y="458.3111"/>
    <Corner X="526.6245" Y="458.5111"/>
    <Corner X="523.7821" Y="458.5111"/>
    <Corner X="523.7821" Y="460.6034"/>
    <Corner X="523.5821" Y="460.6034"/>
  </Wall>
  <Wall Height="1">
    <Corner X="130.3644" Y="280.7582"/>
    <Corner X="132.5795" Y="280.7582"/>
    <Corner X="132.5795" Y="280.9582"/>
    <Corner X="130.5644" Y="280.9582"/>
    <Corner X="130.5644" Y="283.7849"/>
    <Corner X="130.3644" Y="283.7849"/>
  </Wall>
  <Wall Height="1">
    <Corner X="346.3216" Y="402.7168"/>
    <Corner X="348.6807" Y="402.7168"/>
    <Corner X="348.6807" Y="402.9168"/>
    <Corner X="346.5216" Y="402.9168"/>
    <Corner X="346.5216" Y="404.7181"/>
    <Corner X="346.3216" Y="404.7181"/>
  </Wall>
  <Wall Height="1">
    <Corner X="272.8444" Y="117.8963"/>
    <Corner X="276.0211" Y="117.8963"/>
    <Corner X="276.0211" Y="118.0963"/>
    <Corner X="273.0444" Y="118.0963"/>
    <Corner X="273.0444" Y="120.3571"/>
    <Corner X="272.8444" Y="120.3571"/>
  </Wall>
  <Wall Height="1">
    <Corner X="213.2427" Y="52.5117"/>
    <Corner X="216.0851" Y="52.5117"/>
    <Corner X="216.0851" Y="52.7117"/>
    <Corner X="213.4427" Y="52.7117"/>
    <Corner X="213.4427" Y="54.6911"/>
    <Corner X="213.2427" Y="54.6911"/>
  </Wall>
  <Wall Height="1">
    <Corner X="397.6197" Y="456.5050"/>
    <Corner X="399.7558" Y="456.5050"/>
    <Corner X="399.7558" Y="456.7050"/>
    <Corner X="397.8197" Y="456.7050"/>
    <Corner X="397.8197" Y="459.3453"/>
    <Corner X="397.6197" Y="459.3453"/>
  </Wall>
  <Wall Height="1">
    <Corner X="160.3752" Y="522.8332"/>
    <Corner X="164.1970" Y="522.8332"/>
    <Corner X="164.1970" Y="523.0332"/>
    <Corner X="160.5752" Y="523.0332"/>
    <Corner X="160.5752" Y="525.0163"/>
    <Corner X="160.3752" Y="525.0163"/>
  </Wall>
  <Wall Height="1">
    <Corner X="98.4056" Y="471.8844"/>
    <Corner X="101.6623" Y="471.8844"/>
    <Corner X="101.6623" Y="472.0844"/>
    <Corner X="98.6056" Y="472.0844"/>
    <Corner X="98.6056" Y="474.0717"/>
    <Corner X="98.4056" Y="474.0717"/>
  </Wall>
  <Wall Height="1">
    <Corner X="164.8794" Y="90.3596"/>
    <Corner X="168.6523" Y="90.3596"/>
    <Corner X="168.6523" Y="90.5596"/>
    <Corner X="165.0794" Y="90.5596"/>
    <Corner X="165.0794" Y="92.7203"/>
    <Corner X="164.8794" Y="92.7203"/>
  </Wall>
  <Wall Height="1">
    <Corner X="228.7119" Y="143.2060"/>
    <Corner X="231.0460" Y="143.2060"/>
    <Corner X="231.0460" Y="143.4060"/>
    <Corner X="228.9119" Y="143.4060"/>
    <Corner X="228.9119" Y="146.3191"/>
    <Corner X="228.7119" Y="146.3191"/>
  </Wall>
  <Wall Height="1">
    <Corner X="548.9251" Y="13.5044"/>
    <Corner X="552.2591" Y="13.5044"/>
    <Corner X="552.2591" Y="13.7044"/>
    <Corner X="549.1251" Y="13.7044"/>
    <Corner X="549.1251" Y="17.2076"/>
    <Corner X="548.9251" Y="17.2076"/>
  </Wall>
  <Wall Height="1">
    <Corner X="7.3732" Y="374.3804"/>
    <Corner X="10.8354" Y="374.3804"/>
    <Corner X="10.8354" Y="374.5804"/>
    <Corner X="7.5732" Y="374.5804"/>
    <Corner X="7.5732" Y="376.6813"/>
    <Corner X="7.3732" Y="376.6813"/>
  </Wall>
  <Wall Height="1">
    <Corner X="419.1779" Y="172.3623"/>
    <Corner X="421.9749" Y="172.3623"/>
    <Corner X="421.9749" Y="172.5623"/>
    <Corner X="419.3779" Y="172.5623"/>
    <Corner X="419.3779" Y="175.0375"/>
    <Corner X="419.1779" Y="175.0375"/>
  </Wall>
  <Wall Height="1">
    <Corner X="556.7825" Y="293.3069"/>
    <Corner X="560.4104" Y="293.3069"/>
    <Corner X="560.4104" Y="293.5069"/>
    <Corner X="556.9825" Y="293.5069"/>
    <Corner X="556.9825" Y="295.5580"/>
    <Corner X="556.7825" Y="295.5580"/>
  </Wall>
  <Wall Height="1">
    <Corner X="235.0793" Y="571.2706"/>
    <Corner X="237.8912" Y="571.2706"/>
    <Corner X="237.8912" Y="571.4706"/>
    <Corner X="235.2793" Y="571.4706"/>
    <Corner X="235.2793" Y="573.9792"/>
    <Corner X="235.0793" Y="573.9792"/>
  </Wall>
  <Wall Height="1">
    <Corner X="383.8445" Y="503.3834"/>
    <Corner X="387.3983" Y="503.3834"/>
    <Corner X="387.3983" Y="503.5834"/>
    <Corner X="384.0445" Y="503.5834"/>
    <Corner X="384.0445" Y="506.1273"/>
    <Corner X="383.8445" Y="506.1273"/>
  </Wall>
  <Wall Height="1">
    <Corner X="309.5090" Y="234.1072"/>
    <Corner X="313.5032" Y="234.1072"/>
    <Corner X="313.5032" Y="234.3072"/>
    <Corner X="309.7090" Y="234.3072"/>
    <Corner X="309.7090" Y="236.9189"/>
    <Corner X="309.5090" Y="236.9189"/>
  </Wall>
  <Wall Height="1">
    <Corner X="550.0239" Y="365.3735"/>
    <Corner X="553.2643" Y="365.3735"/>
    <Corner X="553.2643" Y="365.5735"/>
    <Corner X="550.2239" Y="365.5735"/>
    <Corner X="550.2239" Y="367.3828"/>
    <Corner X="550.0239" Y="367.3828"/>
  </Wall>
  <Wall Height="1">
    <Corner X="327.8901" Y="151.5719"/>
    <Corner X="331.2124" Y="151.5719"/>
    <Corner X="331.2124" Y="151.7719"/>
    <Corner X="328.0901" Y="151.7719"/>
    <Corner X="328.0901" Y="154.6601"/>
    <Corner X="327.8901" Y="154.6601"/>
  </Wall>
  <Wall Height="1">
    <Corner X="250.8196" Y="138.4397"/>
    <Corner X="253.2981" Y="138.4397"/>
    <Corner X="253.2981" Y="138.6397"/>
    <Corner X="251.0196" Y="138.6397"/>
    <Corner X="251.0196" Y="141.9649"/>
    <Corner X="250.8196" Y="141.9649"/>
  </Wall>
  <Wall Height="1">
    <Corner X="65.2148" Y="578.4321"/>
    <Corner X="68.3588" Y="578.4321"/>
    <Corner X="68.3588" Y="578.6321"/>
    <Corner X="65.4148" Y="578.6321"/>
    <Corner X="65.4148" Y="580.8049"/>
    <Corner X="65.2148" Y="580.8049"/>
  </Wall>
  <Wall Height="1">
    <Corner X="562.3269" Y="485.2494"/>
    <Corner X="565.0984" Y="485.2494"/>
    <Corner X="565.0984" Y="485.4494"/>
    <Corner X="562.5269" Y="485.4494"/>
    <Corner X="562.5269" Y="487.9368"/>
    <Corner X="562.3269" Y="487.9368"/>
  </Wall>
  <Wall Height="1">
    <Corner X="330.9402" Y="96.5546"/>
    <Corner X="333.4240" Y="96.5546"/>
    <Corner X="333.4240" Y="96.7546"/>
    <Corner X="331.1402" Y="96.7546"/>
    <Corner X="331.1402" Y="100.3927"/>
    <Corner X="330.9402" Y="100.3927"/>
  </Wall>
  <Wall Height="1">
    <Corner X="105.8469" Y="31.7759"/>
    <Corner X="109.3621" Y="31.7759"/>
    <Corner X="109.3621" Y="31.9759"/>
    <Corner X="106.0469" Y="31.9759"/>
    <Corner X="106.0469" Y="33.9457"/>
    <Corner X="105.8469" Y="33.9457"/>
  </Wall>
  <Wall Height="1">
    <Corner X="466.6682" Y="506.3068"/>
    <Corner X="469.8692" Y="506.3068"/>
    <Corner X="469.8692" Y="506.5068"/>
    <Corner X="466.8682" Y="506.5068"/>
    <Corner X="466.8682" Y="509.2679"/>
    <Corner X="466.6682" Y="509.2679"/>
  </Wall>
  <Wall Height="1">
    <Corner X="614.5555" Y="164.9687"/>
    <Corner X="617.5320" Y="164.9687"/>
    <Corner X="617.5320" Y="165.1687"/>
    <Corner X="614.7555" Y="165.1687"/>
    <Corner X="614.7555" Y="167.5546"/>
    <Corner X="614.5555" Y="167.5546"/>
  </Wall>
  <Wall Height="1">
    <Corner X="14.2383" Y="210.1650"/>
    <Corner X="18.2190" Y="210.1650"/>
    <Corner X="18.2190" Y="210.3650"/>
    <Corner X="14.4383" Y="210.3650"/>
    <Corner X="14.4383" Y="212.1795"/>
    <Corner X="14.2383" Y="212.1795"/>
  </Wall>
  <Wall Height="1">
    <Corner X="185.6985" Y="215.5259"/>
    <Corner X="187.8325" Y="215.5259"/>
    <Corner X="187.8325" Y="215.7259"/>
    <Corner X="185.8985" Y="215.7259"/>
    <Corner X="185.8985" Y="218.3098"/>
    <Corner X="185.6985" Y="218.3098"/>
  </Wall>
  <Wall Height="1">
    <Corner X="261.1569" Y="186.4235"/>
    <Corner X="263.9574" Y="186.4235"/>
    <Corner X="263.9574" Y="186.6235"/>
    <Corner X="261.3569" Y="186.6235"/>
    <Corner X="261.3569" Y="189.2338"/>
    <Corner X="261.1569" Y="189.2338"/>
  </Wall>
  <Wall Height="1">
    <Corner X="229.5892" Y="427.7304"/>
    <Corner X="233.2348" Y="427.7304"/>
    <Corner X="233.2348" Y="427.9304"/>
    <Corner X="229.7892" Y="427.9304"/>
    <Corner X="229.7892" Y="430.2326"/>
    <Corner X="229.5892" Y="430.2326"/>
  </Wall>
  <Wall Height="1">
    <Corner X="391.7144" Y="67.1581"/>
    <Corner X="394.0674" Y="67.1581"/>
    <Corner X="394.0674" Y="67.3581"/>
    <Corner X="391.9144" Y="67.3581"/>
    <Corner X="391.9144" Y="70.6679"/>
    <Corner X="391.7144" Y="70.6679"/>
  </Wall>
  <Wall Height="1">
    <Corner X="155.8545" Y="113.2274"/>
    <Corner X="158.0290" Y="113.2274"/>
    <Corner X="158.0290" Y="113.4274"/>
    <Corner X="156.0545" Y="113.4274"/>
    <Corner X="156.0545" Y="115.3528"/>
    <Corner X="155.8545" Y="115.3528"/>
  </Wall>
  <Wall Height="1">
    <Corner X="340.0709" Y="384.3197"/>
    <Corner X="343.1414" Y="384.3197"/>
    <Corner X="343.1414" Y="384.5197"/>
    <Corner X="340.2709" Y="384.5197"/>
    <Corner X="340.2709" Y="387.4478"/>
    <Corner X="340.0709" Y="387.4478"/>
  </Wall>
  <Wall Height="1">
    <Corner X="330.5198" Y="75.4529"/>
    <Corner X="333.8993" Y="75.4529"/>
    <Corner X="333.8993" Y="75.6529"/>
    <Corner X="330.7198" Y="75.6529"/>
    <Corner X="330.7198" Y="78.2984"/>
    <Corner X="330.5198" Y="78.2984"/>
  </Wall>
  <Wall Height="1">
    <Corner X="42.0832" Y="401.1746"/>
    <Corner X="44.5157" Y="401.1746"/>
    <Corner X="44.5157" Y="401.3746"/>
    <Corner X="42.2832" Y="401.3746"/>
    <Corner X="42.2832" Y="403.7349"/>
    <Corner X="42.0832" Y="403.7349"/>
  </Wall>
  <Wall Height="1">
    <Corner X="40.1250" Y="157.5503"/>
    <Corner X="43.1499" Y="157.5503"/>
    <Corner X="43.1499" Y="157.7503"/>
    <Corner X="40.3250" Y="157.7503"/>
    <Corner X="40.3250" Y="159.6020"/>
    <Corner X="40.1250" Y="159.6020"/>
  </Wall>
  <Wall Height="1">
    <Corner X="81.4691" Y="297.8949"/>
    <Corner X="85.1168" Y="297.8949"/>
    <Corner X="85.1168" Y="298.0949"/>
    <Corner X="81.6691" Y="298.0949"/>
    <Corner X="81.6691" Y="300.8909"/>
    <Corner X="81.4691" Y="300.8909"/>
  </Wall>
  <Wall Height="1">
    <Corner X="36.1697" Y="160.7135"/>
    <Corner X="40.0561" Y="160.7135"/>
    <Corner X="40.0561" Y="160.9135"/>
    <Corner X="36.3697" Y="160.9135"/>
    <Corner X="36.3697" Y="164.0042"/>
    <Corner X="36.1697" Y="164.0042"/>
  </Wall>
  <Wall Height="1">
    <Corner X="126.2255" Y="626.2714"/>
    <Corner X="128.2260" Y="626.2714"/>
    <Corner X="128.2260" Y="626.4714"/>
    <Corner X="126.4255" Y="626.4714"/>
    <Corner X="126.4255" Y="629.8042"/>
    <Corner X="126.2255" Y="629.8042"/>
  </Wall>
  <Wall Height="1">
    <Corner X="423.5912" Y="613.9416"/>
    <Corner X="427.3281" Y="613.9416"/>
    <Corner X="427.3281" Y="614.1416"/>
    <Corner X="423.7912" Y="614.1416"/>
    <Corner X="423.7912" Y="617.2029"/>
    <Corner X="423.5912" Y="617.2029"/>
  </Wall>
  <Wall Height="1">
    <Corner X="396.0748" Y="256.3546"/>
    <Corner X="399.2413" Y="256.3546"/>
    <Corner X="399.2413" Y="256.5546"/>
    <Corner X="396.2748" Y="256.5546"/>
    <Corner X="396.2748" Y="259.2782"/>
    <Corner X="396.0748" Y="259.2782"/>
  </Wall>
  <Wall Height="1">
    <Corner X="335.1741" Y="258.0356"/>
    <Corner X="337.2975" Y="258.0356"/>
    <Corner X="337.2975" Y="258.2356"/>
    <Corner X="335.3741" Y="258.2356"/>
    <Corner X="335.3741" Y="262.0222"/>
    <Corner X="335.1741" Y="262.0222"/>
  </Wall>
  <Wall Height="1">
    <Corner X="414.0609" Y="84.4277"/>
    <Corner X="416.7385" Y="84.4277"/>
    <Corner X="416.7385" Y="84.6277"/>
    <Corner X="414.2609" Y="84.6277"/>
    <Corner X="414.2609" Y="87.1324"/>
    <Corner X="414.0609" Y="87.1324"/>
  </Wall>
  <Wall Height="1">
    <Corner X="295.5037" Y="105.2620"/>
    <Corner X="298.7231" Y="105.2620"/>
    <Corner X="298.7231" Y="105.4620"/>
    <Corner X="295.7037" Y="105.4620"/>
    <Corner X="295.7037" Y="108.4266"/>
    <Corner X="295.5037" Y="108.4266"/>
  </Wall>
  <Wall Height="1">
    <Corner X="509.8262" Y="609.9022"/>
    <Corner X="513.6173" Y="609.9022"/>
    <Corner X="513.6173" Y="610.1022"/>
    <Corner X="510.0262" Y="610.1022"/>
    <Corner X="510.0262" Y="612.3435"/>
    <Corner X="509.8262" Y="612.3435"/>
  </Wall>
  <Wall Height="1">
    <Corner X="315.9852" Y="592.1924"/>
    <Corner X="318.4571" Y="592.1924"/>
    <Corner X="318.4571" Y="592.3924"/>
    <Corner X="316.1852" Y="592.3924"/>
    <Corner X="316.1852" Y="594.2500"/>
    <Corner X="315.9852" Y="594.2500"/>
  </Wall>
  <Wall Height="1">
    <Corner X="298.1273" Y="298.1152"/>
    <Corner X="302.0966" Y="298.1152"/>
    <Corner X="302.0966" Y="298.3152"/>
    <Corner X="298.3273" Y="298.3152"/>
    <Corner X="298.3273" Y="300.4589"/>
    <Corner X="298.1273" Y="300.4589"/>
  </Wall>
  <Wall Height="1">
    <Corner X="483.3356" Y="224.8958"/>
    <Corner X="486.0230" Y="224.8958"/>
    <Corner X="486.0230" Y="225.0958"/>
    <Corner X="483.5356" Y="225.0958"/>
    <Corner X="483.5356" Y="228.8213"/>
    <Corner X="483.3356" Y="228.8213"/>
  </Wall>
  <Wall Height="1">
    <Corner X="342.8024" Y="211.8663"/>
    <Corner X="345.4974" Y="211.8663"/>
    <Corner X="345.4974" Y="212.0663"/>
    <Corner X="343.0024" Y="212.0663"/>
    <Corner X="343.0024" Y="214.7404"/>
    <Corner X="342.8024" Y="214.7404"/>
  </Wall>
  <Wall Height="1">
    <Corner X="59.5057" Y="488.3370"/>
    <Corner X="63.3911" Y="488.3370"/>
    <Corner X="63.3911" Y="488.5370"/>
    <Corner X="59.7057" Y="488.5370"/>
    <Corner X="59.7057" Y="490.7349"/>
    <Corner X="59.5057" Y="490.7349"/>
  </Wall>
  <Wall Height="1">
    <Corner X="404.9104" Y="576.7778"/>
    <Corner X="408.3298" Y="576.7778"/>
    <Corner X="408.3298" Y="576.9778"/>
    <Corner X="405.1104" Y="576.9778"/>
    <Corner X="405.1104" Y="579.1046"/>
    <Corner X="404.9104" Y="579.1046"/>
  </Wall>
  <Wall Height="1">
    <Corner X="186.8481" Y="98.6598"/>
    <Corner X="190.3942" Y="98.6598"/>
    <Corner X="190.3942" Y="98.8598"/>
    <Corner X="187.0481" Y="98.8598"/>
    <Corner X="187.0481" Y="101.4728"/>
    <Corner X="186.8481" Y="101.4728"/>
  </Wall>
  <Wall Height="1">
    <Corner X="273.0867" Y="137.7551"/>
    <Corner X="275.3405" Y="137.7551"/>
    <Corner X="275.3405" Y="137.9551"/>
    <Corner X="273.2867" Y="137.9551"/>
    <Corner X="273.2867" Y="141.4813"/>
    <Corner X="273.0867" Y="141.4813"/>
  </Wall>
  <Wall Height="1">
    <Corner X="102.8974" Y="265.5846"/>
    <Corner X="105.1017" Y="265.5846"/>
    <Corner X="105.1017" Y="265.7846"/>
    <Corner X="103.0974" Y="265.7846"/>
    <Corner X="103.0974" Y="267.8732"/>
    <Corner X="102.8974" Y="267.8732"/>
  </Wall>
  <Wall Height="1">
    <Corner X="385.1669" Y="125.1253"/>
    <Corner X="387.6659" Y="125.1253"/>
    <Corner X="387.6659" Y="125.3253"/>
    <Corner X="385.3669" Y="125.3253"/>
    <Corner X="385.3669" Y="127.3328"/>
    <Corner X="385.1669" Y="127.3328"/>
  </Wall>
  <Wall Height="1">
    <Corner X="252.0122" Y="447.5134"/>
    <Corner X="254.4659" Y="447.5134"/>
    <Corner X="254.4659" Y="447.7134"/>
    <Corner X="252.2122" Y="447.7134"/>
    <Corner X="252.2122" Y="451.1404"/>
    <Corner X="252.0122" Y="451.1404"/>
  </Wall>
  <Wall Height="1">
    <Corner X="398.8853" Y="199.1541"/>
    <Corner X="401.3893" Y="199.1541"/>
    <Corner X="401.3893" Y="199.3541"/>
    <Corner X="399.0853" Y="199.3541"/>
    <Corner X="399.0853" Y="202.5348"/>
    <Corner X="398.8853" Y="202.5348"/>
  </Wall>
  <Wall Height="1">
    <Corner X="619.2282" Y="66.0043"/>
    <Corner X="622.9144" Y="66.0043"/>
    <Corner X="622.9144" Y="66.2043"/>
    <Corner X="619.4282" Y="66.2043"/>
    <Corner X="619.4282" Y="68.0062"/>
    <Corner X="619.2282" Y="68.0062"/>
  </Wall>
  <Wall Height="1">
    <Corner X="586.8074" Y="255.3867"/>
    <Corner X="589.4364" Y="255.3867"/>
    <Corner X="589.4364" Y="255.5867"/>
    <Corner X="587.0074" Y="255.5867"/>
    <Corner X="587.0074" Y="258.8538"/>
    <Corner X="586.8074" Y="258.8538"/>
  </Wall>
  <Wall Height="1">
    <Corner X="436.6476" Y="110.5177"/>
    <Corner X="440.5399" Y="110.5177"/>
    <Corner X="440.5399" Y="110.7177"/>
    <Corner X="436.8476" Y="110.7177"/>
    <Corner X="436.8476" Y="113.5147"/>
    <Corner X="436.6476" Y="113.5147"/>
  </Wall>
  <Wall Height="1">
    <Corner X="625.6375" Y="208.4188"/>
    <Corner X="629.3929" Y="208.4188"/>
    <Corner X="629.3929" Y="208.6188"/>
    <Corner X="625.8375" Y="208.6188"/>
    <Corner X="625.8375" Y="210.5132"/>
    <Corner X="625.6375" Y="210.5132"/>
  </Wall>
  <Wall Height="1">
    <Corner X="147.5562" Y="387.0159"/>
    <Corner X="151.3080" Y="387.0159"/>
    <Corner X="151.3080" Y="387.2159"/>
    <Corner X="147.7562" Y="387.2159"/>
    <Corner X="147.7562" Y="390.9585"/>
    <Corner X="147.5562" Y="390.9585"/>
  </Wall>
  <Wall Height="1">
    <Corner X="499.6397" Y="333.4435"/>
    <Corner X="503.0395" Y="333.4435"/>
    <Corner X="503.0395" Y="333.6435"/>
    <Corner X="499.8397" Y="333.6435"/>
    <Corner X="499.8397" Y="337.2421"/>
    <Corner X="499.6397" Y="337.2421"/>
  </Wall>
  <Wall Height="1">
    <Corner X="364.1095" Y="564.1766"/>
    <Corner X="367.2689" Y="564.1766"/>
    <Corner X="367.2689" Y="564.3766"/>
    <Corner X="364.3095" Y="564.3766"/>
    <Corner X="364.3095" Y="566.8261"/>
    <Corner X="364.1095" Y="566.8261"/>
  </Wall>
  <Wall Height="1">
    <Corner X="12.4796" Y="560.6298"/>
    <Corner X="16.0080" Y="560.6298"/>
    <Corner X="16.0080" Y="560.8298"/>
    <Corner X="12.6796" Y="560.8298"/>
    <Corner X="12.6796" Y="564.4370"/>
    <Corner X="12.4796" Y="564.4370"/>
  </Wall>
  <Wall Height="1">
    <Corner X="164.0977" Y="420.5530"/>
    <Corner X="166.1355" Y="420.5530"/>
    <Corner X="166.1355" Y="420.7530"/>
    <Corner X="164.2977" Y="420.7530"/>
    <Corner X="164.2977" Y="423.3737"/>
    <Corner X="164.0977" Y="423.3737"/>
  </Wall>
  <Wall Height="1">
    <Corner X="587.6918" Y="618.3073"/>
    <Corner X="591.1010" Y="618.3073"/>
    <Corner X="591.1010" Y="618.5073"/>
    <Corner X="587.8918" Y="618.5073"/>
    <Corner X="587.8918" Y="621.0503"/>
    <Corner X="587.6918" Y="621.0503"/>
  </Wall>
  <Wall Height="1">
    <Corner X="59.8433" Y="246.4996"/>
    <Corner X="62.1649" Y="246.4996"/>
    <Corner X="62.1649" Y="246.6996"/>
    <Corner X="60.0433" Y="246.6996"/>
    <Corner X="60.0433" Y="249.5375"/>
    <Corner X="59.8433" Y="249.5375"/>
  </Wall>
  <Wall Height="1">
    <Corner X="508.1274" Y="100.1173"/>
    <Corner X="511.8825" Y="100.1173"/>
    <Corner X="511.8825" Y="100.3173"/>
    <Corner X="508.3274" Y="100.3173"/>
    <Corner X="508.3274" Y="103.0590"/>
    <Corner X="508.1274" Y="103.0590"/>
  </Wall>
  <Wall Height="1">
    <Corner X="342.9462" Y="271.0980"/>
    <Corner X="345.2130" Y="271.0980"/>
    <Corner X="345.2130" Y="271.2980"/>
    <Corner X="343.1462" Y="271.2980"/>
    <Corner X="343.1462" Y="275.0262"/>
    <Corner X="342.9462" Y="275.0262"/>
  </Wall>
  <Wall Height="1">
    <Corner X="275.5184" Y="309.9492"/>
    <Corner X="278.7949" Y="309.9492"/>
    <Corner X="278.7949" Y="310.1492"/>
    <Corner X="275.7184" Y="310.1492"/>
    <Corner X="275.7184" Y="312.7701"/>
    <Corner X="275.5184" Y="312.7701"/>
  </Wall>
  <Wall Height="1">
    <Corner X="504.8203" Y="439.5819"/>
    <Corner X="507.8012" Y="439.5819"/>
    <Corner X="507.8012" Y="439.7819"/>
    <Corner X="505.0203" Y="439.7819"/>
    <Corner X="505.0203" Y="442.1791"/>
    <Corner X="504.8203" Y="442.1791"/>
  </Wall>
  <Wall Height="1">
    <Corner X="412.1663" Y="106.8198"/>
    <Corner X="416.0582" Y="106.8198"/>
    <Corner X="416.0582" Y="107.0198"/>
    <Corner X="412.3663" Y="107.0198"/>
    <Corner X="412.3663" Y="109.3703"/>
    <Corner X="412.1663" Y="109.3703"/>
  </Wall>
  <Wall Height="1">
    <Corner X="31.9878" Y="91.0749"/>
    <Corner X="35.1823" Y="91.0749"/>
    <Corner X="35.1823" Y="91.2749"/>
    <Corner X="32.1878" Y="91.2749"/>
    <Corner X="32.1878" Y="94.1847"/>
    <Corner X="31.9878" Y="94.1847"/>
  </Wall>
  <Wall Height="1">
    <Corner X="493.8258" Y="37.5000"/>
    <Corner X="495.9372" Y="37.5000"/>
    <Corner X="495.9372" Y="37.7000"/>
    <Corner X="494.0258" Y="37.7000"/>
    <Corner X="494.0258" Y="40.1651"/>
    <Corner X="493.8258" Y="40.1651"/>
  </Wall>
  <Wall Height="1">
    <Corner X="98.0591" Y="580.3819"/>
    <Corner X="101.6517" Y="580.3819"/>
    <Corner X="101.6517" Y="580.5819"/>
    <Corner X="98.2591" Y="580.5819"/>
    <Corner X="98.2591" Y="583.9220"/>
    <Corner X="98.0591" Y="583.9220"/>
  </Wall>
  <Wall Height="1">
    <Corner X="181.0841" Y="306.0931"/>
    <Corner X="183.4660" Y="306.0931"/>
    <Corner X="183.4660" Y="306.2931"/>
    <Corner X="181.2841" Y="306.2931"/>
    <Corner X="181.2841" Y="308.2432"/>
    <Corner X="181.0841" Y="308.2432"/>
  </Wall>
  <Wall Height="1">
    <Corner X="81.6543" Y="574.1887"/>
    <Corner X="84.6423" Y="574.1887"/>
    <Corner X="84.6423" Y="574.3887"/>
    <Corner X="81.8543" Y="574.3887"/>
    <Corner X="81.8543" Y="577.7863"/>
    <Corner X="81.6543" Y="577.7863"/>
  </Wall>
</Lab>
