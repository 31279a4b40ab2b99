<Lab Name="x" Width="28" Height="14">
  <Target X="1" Y="2" Radius="0"/>
</Lab>
