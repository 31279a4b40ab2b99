<Lab Name="x" Width="abc" Height="14">
</Lab>
