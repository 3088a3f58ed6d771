<!-- The MPI target cannot partition an enabled subsystem yet. -->
<diagram name="m">
  <block type="Sine" name="s" partition="1"/>
  <subsystem name="sub">
    <block type="Inport" name="u" port="1"/>
    <block type="EnablePort" name="en"/>
    <block type="Integrator" name="x"/>
    <block type="Outport" name="y" port="1"/>
    <line from="u" to="x"/>
    <line from="x" to="y"/>
  </subsystem>
  <block type="Outport" name="y"/>
  <line from="s" to="sub:1"/>
  <line from="s" to="sub:2"/>
  <line from="sub" to="y"/>
</diagram>
