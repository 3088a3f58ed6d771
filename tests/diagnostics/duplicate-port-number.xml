<!-- Two Inports of one system with the same port number. -->
<diagram name="m">
  <block type="Inport" name="a" port="1"/>
  <block type="Inport" name="b" port="1"/>
  <block type="Sum" name="s"/>
  <block type="Outport" name="y"/>
  <line from="a" to="s:1"/>
  <line from="b" to="s:2"/>
  <line from="s" to="y"/>
</diagram>
