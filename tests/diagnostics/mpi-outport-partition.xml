<!-- A root Outport outside rank 0, which writes the trace. -->
<diagram name="m">
  <block type="Clock" name="c"/>
  <block type="Gain" name="g" k="2" partition="1"/>
  <block type="Outport" name="y" partition="1"/>
  <line from="c" to="g"/>
  <line from="g" to="y"/>
</diagram>
