<!-- The root element must be <diagram>. -->
<model name="m">
  <block type="Clock" name="c"/>
  <block type="Outport" name="y"/>
  <line from="c" to="y"/>
</model>
