<!-- A Backlash whose deadband width is negative. -->
<diagram name="m">
  <block type="Ramp" name="r"/>
  <block type="Backlash" name="s" width="-1"/>
  <block type="Outport" name="y"/>
  <line from="r" to="s"/>
  <line from="s" to="y"/>
</diagram>
