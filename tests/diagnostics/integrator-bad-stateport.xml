<?xml version="1.0" encoding="UTF-8"?>
<!-- An Integrator's stateport is yes or no -->
<diagram name="d">
  <block type="Constant" name="u" value="1"/>
  <block type="Integrator" name="x" stateport="maybe"/>
  <block type="Outport" name="y"/>
  <line from="u" to="x"/>
  <line from="x" to="y"/>
</diagram>
