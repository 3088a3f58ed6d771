<?xml version="1.0" encoding="UTF-8"?>
<!-- The reader's fixture: test_read.c checks every line number below. -->
<diagram name="basic">
  <param name="h" value="0.02"/>
  <solver method="heun" step="h/2" stop="5"/>
  <param name="kmax" value="[1 2; 3 4]" tunable="false"/>
  <param name="on" tunable="true" value="1"/>
  <block type="Step" name="src" time="1" after="2*h"/>
  <line from="src" to="ctl:1"/>
  <subsystem name="ctl">
    <block type="Inport" name="e" port="1"/>
    <subsystem name="inner">
      <block type="Gain" name="k" k="kmax"/>
    </subsystem>
    <block type="Outport" name="u"/>
    <line from="e" to="u"/>
  </subsystem>
  <block name="sat" upper="1" type="Saturation" lower="-1"/>

  <!-- a comment and a blank line between elements -->
  <block type="Outport" name="y"/>
  <line
      from="ctl"
      to="sat"/>
  <line from="sat:1" to="y"/>
</diagram>
