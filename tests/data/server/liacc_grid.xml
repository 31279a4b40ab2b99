<!-- Start positions in the IW_LIACC corridor (maps/IW_LIACC.xml): 1 is the slalom's checkpoint 1
     (maps/scenarios/liacc_slalom.xml), so a chair joining the world server as robot 1 starts
     where the in-process slalom starts. -->
<Grid>
<Position X="10.00" Y="6.10" Dir="0.00"/>
<Position X="12.00" Y="7.00" Dir="0.00"/>
</Grid>
