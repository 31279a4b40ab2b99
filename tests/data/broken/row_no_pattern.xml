<Lab Name="x" Width="28" Height="14">
  <Row Pos="3"/>
</Lab>
