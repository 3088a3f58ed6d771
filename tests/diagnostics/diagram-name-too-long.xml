<!-- A diagram name of 41 characters: every generated symbol starts with it. -->
<diagram name="abcdefghijabcdefghijabcdefghijabcdefghijk">
  <block type="Constant" name="c" value="1"/>
  <block type="Outport" name="y"/>
  <line from="c" to="y"/>
</diagram>
