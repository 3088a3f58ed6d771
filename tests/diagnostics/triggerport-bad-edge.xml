<!-- A TriggerPort's edge is rising, falling or either. -->
<diagram name="m">
  <block type="Sine" name="s"/>
  <subsystem name="sub">
    <block type="Inport" name="u" port="1"/>
    <block type="TriggerPort" name="tr" edge="up"/>
    <block type="Outport" name="y" port="1"/>
    <line from="u" to="y"/>
  </subsystem>
  <block type="Outport" name="y"/>
  <line from="s" to="sub:1"/>
  <line from="s" to="sub:2"/>
  <line from="sub" to="y"/>
</diagram>
