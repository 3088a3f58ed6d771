<!-- A HitCrossing with a direction it does not know. -->
<diagram name="m">
  <block type="Ramp" name="r"/>
  <block type="HitCrossing" name="s" direction="up"/>
  <block type="Outport" name="y"/>
  <line from="r" to="s"/>
  <line from="s" to="y"/>
</diagram>
