<!-- The MPI target cannot partition a model with memory yet. -->
<diagram name="m">
  <block type="Sine" name="s" partition="1"/>
  <block type="UnitDelay" name="d" sample="0.1"/>
  <block type="Outport" name="y"/>
  <line from="s" to="d"/>
  <line from="d" to="y"/>
</diagram>
