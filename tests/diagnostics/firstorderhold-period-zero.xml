<?xml version="1.0" encoding="UTF-8"?>
<!-- A FirstOrderHold's period must be positive -->
<diagram name="d">
  <block type="Sine" name="u"/>
  <block type="FirstOrderHold" name="foh" period="0"/>
  <block type="Outport" name="y"/>
  <line from="u" to="foh"/>
  <line from="foh" to="y"/>
</diagram>
