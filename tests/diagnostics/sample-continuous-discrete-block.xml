<!-- A UnitDelay that inherits a continuous rate has no hits. -->
<diagram name="m">
  <block type="Sine" name="s"/>
  <block type="UnitDelay" name="d"/>
  <block type="Outport" name="y"/>
  <line from="s" to="d"/>
  <line from="d" to="y"/>
</diagram>
