<!-- A PID whose upper output limit is not a number. -->
<diagram name="m">
  <block type="Sine" name="r"/>
  <block type="PID" name="s" upper="0/0"/>
  <block type="Outport" name="y"/>
  <line from="r" to="s"/>
  <line from="s" to="y"/>
</diagram>
