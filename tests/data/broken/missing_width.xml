<Lab Name="x" Height="14"/>
