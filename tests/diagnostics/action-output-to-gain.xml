<?xml version="1.0" encoding="UTF-8"?>
<!-- An If output wired to a Gain instead of an action subsystem. -->
<diagram name="m">
  <block type="Sine" name="s"/>
  <block type="If" name="sel" if="u1 > 0" else="no"/>
  <block type="Gain" name="g" k="2"/>
  <block type="Outport" name="y"/>
  <line from="s" to="sel"/>
  <line from="sel" to="g"/>
  <line from="g" to="y"/>
</diagram>
