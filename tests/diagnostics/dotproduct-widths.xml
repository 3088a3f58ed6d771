<!-- A DotProduct of a 3-vector and a 2-vector. -->
<diagram name="m">
  <block type="Constant" name="a" value="[1 2 3]"/>
  <block type="Constant" name="b" value="[1 2]"/>
  <block type="DotProduct" name="dot"/>
  <block type="Outport" name="y"/>
  <line from="a" to="dot:1"/>
  <line from="b" to="dot:2"/>
  <line from="dot" to="y"/>
</diagram>
