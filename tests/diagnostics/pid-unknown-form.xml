<!-- A PID with a form it does not know. -->
<diagram name="m">
  <block type="Sine" name="r"/>
  <block type="PID" name="s" form="series"/>
  <block type="Outport" name="y"/>
  <line from="r" to="s"/>
  <line from="s" to="y"/>
</diagram>
