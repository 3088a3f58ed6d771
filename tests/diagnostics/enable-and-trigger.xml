<!-- One subsystem with both an EnablePort and a TriggerPort. -->
<diagram name="m">
  <block type="Sine" name="s"/>
  <subsystem name="sub">
    <block type="Inport" name="u" port="1"/>
    <block type="EnablePort" name="en"/>
    <block type="TriggerPort" name="tr"/>
    <block type="Gain" name="g" k="2"/>
    <block type="Outport" name="y" port="1"/>
    <line from="u" to="g"/>
    <line from="g" to="y"/>
  </subsystem>
  <block type="Outport" name="y"/>
  <line from="s" to="sub:1"/>
  <line from="s" to="sub:2"/>
  <line from="s" to="sub:3"/>
  <line from="sub" to="y"/>
</diagram>
