<Lab Name="x" Width="1e999" Height="14"/>
