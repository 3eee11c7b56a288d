<!-- five start poses in the west room of tbots-default-lab.xml -->
<Grid>
  <Position X="2" Y="7" Dir="0"/>
  <Position X="2" Y="4.5" Dir="0"/>
  <Position X="2" Y="9.5" Dir="0"/>
  <Position X="4" Y="2.5" Dir="90"/>
  <Position X="4" Y="11.5" Dir="-90"/>
</Grid>
