<Lab Name="x" Width="28" Height="14">
  <Wall Height="1">
    <Corner X="1" Y="1"/>
    <Corner X="2"/>
    <Corner X="2" Y="2"/>
  </Wall>
</Lab>
