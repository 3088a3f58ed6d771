<!-- A Relay whose off point lies above its on point. -->
<diagram name="m">
  <block type="Sine" name="s"/>
  <block type="Relay" name="r" on="0" off="0.5"/>
  <block type="Outport" name="y"/>
  <line from="s" to="r"/>
  <line from="r" to="y"/>
</diagram>
