<Lab Name="x" Width="3199e9" Height="14"/>
