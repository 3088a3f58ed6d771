<!-- Messages name a block in a subsystem by its path. -->
<diagram name="m">
  <block type="Clock" name="c"/>
  <subsystem name="ctl">
    <block type="Inport" name="e"/>
    <block type="Gain" name="g" k="2" gian="3"/>
    <block type="Outport" name="u"/>
    <line from="e" to="g"/>
    <line from="g" to="u"/>
  </subsystem>
  <block type="Outport" name="y"/>
  <line from="c" to="ctl"/>
  <line from="ctl" to="y"/>
</diagram>
