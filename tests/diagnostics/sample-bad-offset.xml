<!-- A sample offset must lie in [0, period). -->
<diagram name="m">
  <solver method="rk4" step="0.01" stop="1"/>
  <block type="Sine" name="s"/>
  <block type="UnitDelay" name="d" sample="[0.1 0.1]"/>
  <block type="Outport" name="y"/>
  <line from="s" to="d"/>
  <line from="d" to="y"/>
</diagram>
