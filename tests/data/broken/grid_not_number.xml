<Grid>
  <Position X="1" Y="2" Dir="0"/>
  <Position X="one" Y="2" Dir="0"/>
</Grid>
