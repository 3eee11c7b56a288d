<!-- The speed bar's stress case (docs/simulator.md, Performance): the t-bots default maze with its target
     room closed by two more low walls, west and south, so that nobody can get in and every match runs the
     whole 1800 cycles with the agents busy all along (seeing the beacon, planning to a target they cannot
     reach), with the default maze's grid file. Not a contest maze. -->
<Lab Name="t-bots walled in" Width="28" Height="14">
  <Beacon X="23.5" Y="6" Height="2"/>
  <Target X="23.5" Y="6" Radius="2"/>
  <!-- west room: a high wall with a door between y 5 and y 9 -->
  <Wall Height="3"><Corner X="7" Y="0"/><Corner X="7.5" Y="0"/><Corner X="7.5" Y="5"/><Corner X="7" Y="5"/></Wall>
  <Wall Height="3"><Corner X="7" Y="9"/><Corner X="7.5" Y="9"/><Corner X="7.5" Y="14"/><Corner X="7" Y="14"/></Wall>
  <!-- middle: a low bar and a high pillar -->
  <Wall Height="1"><Corner X="11" Y="7"/><Corner X="16" Y="7"/><Corner X="16" Y="7.5"/><Corner X="11" Y="7.5"/></Wall>
  <Wall Height="3"><Corner X="13" Y="10.5"/><Corner X="14" Y="10.5"/><Corner X="14" Y="14"/><Corner X="13" Y="14"/></Wall>
  <Wall Height="3"><Corner X="13" Y="0"/><Corner X="14" Y="0"/><Corner X="14" Y="3"/><Corner X="13" Y="3"/></Wall>
  <!-- east: a high wall in front of the target room, passable north and south of it -->
  <Wall Height="3"><Corner X="19" Y="3"/><Corner X="19.5" Y="3"/><Corner X="19.5" Y="11"/><Corner X="19" Y="11"/></Wall>
  <!-- an L of low walls around the target -->
  <Wall Height="1"><Corner X="21" Y="9.5"/><Corner X="26" Y="9.5"/><Corner X="26" Y="10"/><Corner X="21" Y="10"/></Wall>
  <Wall Height="1"><Corner X="26" Y="3"/><Corner X="26.5" Y="3"/><Corner X="26.5" Y="10"/><Corner X="26" Y="10"/></Wall>
  <!-- the two walls that close the room -->
  <Wall Height="1"><Corner X="20.5" Y="2.5"/><Corner X="21" Y="2.5"/><Corner X="21" Y="10"/><Corner X="20.5" Y="10"/></Wall>
  <Wall Height="1"><Corner X="20.5" Y="2.5"/><Corner X="26.5" Y="2.5"/><Corner X="26.5" Y="3"/><Corner X="20.5" Y="3"/></Wall>
</Lab>
