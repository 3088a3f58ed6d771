<!-- Input port 3 of a subsystem with one Inport and an EnablePort. -->
<diagram name="m">
  <block type="Sine" name="s"/>
  <subsystem name="sub">
    <block type="Inport" name="u" port="1"/>
    <block type="EnablePort" name="en"/>
    <block type="Outport" name="y" port="1"/>
    <line from="u" to="y"/>
  </subsystem>
  <block type="Outport" name="y"/>
  <line from="s" to="sub:1"/>
  <line from="s" to="sub:2"/>
  <line from="s" to="sub:3"/>
  <line from="sub" to="y"/>
</diagram>
