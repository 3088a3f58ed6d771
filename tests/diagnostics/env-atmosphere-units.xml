<!-- Atmosphere units are si or english. -->
<diagram name="m">
  <block type="Constant" name="h" value="1000"/>
  <block type="Atmosphere" name="atm" units="metric"/>
  <block type="Outport" name="y"/>
  <line from="h" to="atm"/>
  <line from="atm:1" to="y"/>
</diagram>
