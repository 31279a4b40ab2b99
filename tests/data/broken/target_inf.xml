<Lab Name="x" Width="28" Height="14">
  <Target X="1" Y="inf" Radius="2"/>
</Lab>
