<?xml version="1.0" encoding="UTF-8"?>
<!-- SixDofAccel placed in a diagram by hand -->
<diagram name="d">
  <block type="Constant" name="u" value="[0 0 0]"/>
  <block type="SixDofAccel" name="acc"/>
  <block type="Outport" name="y"/>
  <line from="u" to="acc"/>
  <line from="acc" to="y"/>
</diagram>
