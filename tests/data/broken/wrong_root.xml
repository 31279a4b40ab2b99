<Labyrinth Width="28" Height="14"/>
