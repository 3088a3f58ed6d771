<!-- Input 2 of a Sum is driven by no line. -->
<diagram name="m">
  <block type="Clock" name="c"/>
  <block type="Sum" name="s" signs="+-"/>
  <block type="Outport" name="y"/>
  <line from="c" to="s:1"/>
  <line from="s" to="y"/>
</diagram>
