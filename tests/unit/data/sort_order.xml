<?xml version="1.0" encoding="UTF-8"?>
<!-- The execution-order fixture of test_sort.c: a loop closed through an
     Integrator, with a controller in a subsystem.  Blocks are written out
     of data-flow order on purpose; the expected order is worked out in
     test_sort.c. -->
<diagram name="ordered">
  <block type="Outport" name="y"/>
  <subsystem name="ctl">
    <block type="Outport" name="u"/>
    <block type="Gain" name="kp" k="2"/>
    <block type="Sum" name="e" signs="+-"/>
    <block type="Inport" name="r"/>
    <block type="Inport" name="m"/>
    <line from="r" to="e:1"/>
    <line from="m" to="e:2"/>
    <line from="e" to="kp"/>
    <line from="kp" to="u"/>
  </subsystem>
  <block type="Integrator" name="plant"/>
  <block type="Step" name="ref"/>
  <line from="ref" to="ctl:1"/>
  <line from="plant" to="ctl:2"/>
  <line from="ctl" to="plant"/>
  <line from="plant" to="y"/>
</diagram>
