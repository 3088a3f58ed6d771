<?xml version="1.0" encoding="UTF-8"?>
<!-- A FunctionCallGenerator's period must be positive -->
<diagram name="d">
  <block type="FunctionCallGenerator" name="calls" period="-0.1"/>
  <block type="Outport" name="y"/>
  <line from="calls" to="y"/>
</diagram>
