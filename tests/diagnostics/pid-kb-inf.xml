<?xml version="1.0" encoding="UTF-8"?>
<!-- A PID's back-calculation gain must be finite -->
<diagram name="d">
  <block type="Sine" name="e"/>
  <block type="PID" name="pid" upper="1" antiwindup="backcalc" Kb="inf"/>
  <block type="Outport" name="y"/>
  <line from="e" to="pid"/>
  <line from="pid" to="y"/>
</diagram>
