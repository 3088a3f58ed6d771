<!-- A UnitDelay whose initial condition is wider than its input. -->
<diagram name="m">
  <block type="Sine" name="s"/>
  <block type="UnitDelay" name="d" ic="[1 2]" sample="0.1"/>
  <block type="Outport" name="y"/>
  <line from="s" to="d"/>
  <line from="d" to="y"/>
</diagram>
