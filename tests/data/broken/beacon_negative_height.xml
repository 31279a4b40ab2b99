<Lab Name="x" Width="28" Height="14">
  <Beacon X="1" Y="2" Height="-3"/>
</Lab>
