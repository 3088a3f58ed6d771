<!-- A PID whose lower output limit is above its upper one. -->
<diagram name="m">
  <block type="Sine" name="r"/>
  <block type="PID" name="s" upper="-1" lower="1"/>
  <block type="Outport" name="y"/>
  <line from="r" to="s"/>
  <line from="s" to="y"/>
</diagram>
