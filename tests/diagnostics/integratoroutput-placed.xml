<?xml version="1.0" encoding="UTF-8"?>
<!-- IntegratorOutput placed in a diagram by hand -->
<diagram name="d">
  <block type="Constant" name="u" value="1"/>
  <block type="IntegratorOutput" name="out"/>
  <block type="Outport" name="y"/>
  <line from="u" to="out"/>
  <line from="out" to="y"/>
</diagram>
