<!-- A Memory whose initial condition is wider than its input. -->
<diagram name="m">
  <block type="Sine" name="s"/>
  <block type="Memory" name="m1" ic="[0 1 2]"/>
  <block type="Outport" name="y"/>
  <line from="s" to="m1"/>
  <line from="m1" to="y"/>
</diagram>
