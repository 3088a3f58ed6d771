<!-- A PID fed a vector: it is single-input. -->
<diagram name="m">
  <block type="Constant" name="r" value="[1 2]"/>
  <block type="PID" name="s"/>
  <block type="Outport" name="y"/>
  <line from="r" to="s"/>
  <line from="s" to="y"/>
</diagram>
