<!-- The enable signal must be a scalar. -->
<diagram name="m">
  <block type="Constant" name="c" value="[1 0]"/>
  <block type="Sine" name="s"/>
  <subsystem name="sub">
    <block type="Inport" name="u" port="1"/>
    <block type="EnablePort" name="en"/>
    <block type="Outport" name="y" port="1"/>
    <line from="u" to="y"/>
  </subsystem>
  <block type="Outport" name="y"/>
  <line from="s" to="sub:1"/>
  <line from="c" to="sub:2"/>
  <line from="sub" to="y"/>
</diagram>
