<!-- A PID whose derivative filter coefficient N is 0. -->
<diagram name="m">
  <block type="Sine" name="r"/>
  <block type="PID" name="s" D="1" N="0"/>
  <block type="Outport" name="y"/>
  <line from="r" to="s"/>
  <line from="s" to="y"/>
</diagram>
