<!-- Start positions in maps/door_hall.xml for the seed's 7.4 over the network: 1 the door's hinge
     at the doorway's left edge (as in maps/scenarios/door.xml), 2 the chair below the doorway,
     facing it. -->
<Grid>
<Position X="5.08" Y="4.00" Dir="0.00"/>
<Position X="5.65" Y="0.90" Dir="90.00"/>
</Grid>
