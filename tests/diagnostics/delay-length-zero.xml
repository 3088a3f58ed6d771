<!-- A Delay of no samples: length must be at least 1. -->
<diagram name="m">
  <block type="Sine" name="s"/>
  <block type="Delay" name="f" length="0" sample="0.1"/>
  <block type="Outport" name="y"/>
  <line from="s" to="f"/>
  <line from="f" to="y"/>
</diagram>
