<!-- Sum inputs of width 2 and 3: wider inputs must agree. -->
<diagram name="m">
  <block type="Constant" name="a" value="[1 2]"/>
  <block type="Constant" name="b" value="[1 2 3]"/>
  <block type="Sum" name="s" signs="+-"/>
  <block type="Outport" name="y"/>
  <line from="a" to="s:1"/>
  <line from="b" to="s:2"/>
  <line from="s" to="y"/>
</diagram>
