<Lab Name="x" Width="  " Height="14"/>
