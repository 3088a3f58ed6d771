<!-- The blocks of a triggered subsystem run at its trigger only. -->
<diagram name="m">
  <block type="Sine" name="s"/>
  <subsystem name="sub">
    <block type="Inport" name="u" port="1"/>
    <block type="TriggerPort" name="tr"/>
    <block type="UnitDelay" name="d" sample="0.1"/>
    <block type="Outport" name="y" port="1"/>
    <line from="u" to="d"/>
    <line from="d" to="y"/>
  </subsystem>
  <block type="Outport" name="y"/>
  <line from="s" to="sub:1"/>
  <line from="s" to="sub:2"/>
  <line from="sub" to="y"/>
</diagram>
