<Lab Name="x" Width="-28" Height="14">
</Lab>
