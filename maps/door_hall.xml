<!-- A 12 x 8 m hall split by a wall at y = 4 with a 1.2 m doorway (x 5.0 .. 6.2) for the door test
     of the thesis's 7.4. -->
<Lab Name="door_hall" Width="12" Height="8">
  <Wall Height="2.5">
    <Corner X="0.5" Y="3.9"/><Corner X="5.0" Y="3.9"/><Corner X="5.0" Y="4.1"/><Corner X="0.5" Y="4.1"/>
  </Wall>
  <Wall Height="2.5">
    <Corner X="6.2" Y="3.9"/><Corner X="11.5" Y="3.9"/><Corner X="11.5" Y="4.1"/><Corner X="6.2" Y="4.1"/>
  </Wall>
</Lab>
