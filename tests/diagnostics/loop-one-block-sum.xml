<!-- A Sum that feeds its own second input. -->
<diagram name="m">
  <block type="Clock" name="c"/>
  <block type="Sum" name="s"/>
  <block type="Outport" name="y"/>
  <line from="c" to="s:1"/>
  <line from="s" to="s:2"/>
  <line from="s" to="y"/>
</diagram>
