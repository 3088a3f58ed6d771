<!-- A CrossProduct of a 3-vector and a 2-vector. -->
<diagram name="m">
  <block type="Constant" name="a" value="[1 2 3]"/>
  <block type="Constant" name="b" value="[1 2]"/>
  <block type="CrossProduct" name="s"/>
  <block type="Outport" name="y"/>
  <line from="a" to="s:1"/>
  <line from="b" to="s:2"/>
  <line from="s" to="y"/>
</diagram>
