<Lab Name="x" Width="28" Height="14">
  <Beacon X="nan" Y="3" Height="2"/>
</Lab>
