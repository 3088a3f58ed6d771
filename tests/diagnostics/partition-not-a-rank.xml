<!-- A partition attribute that is not a rank number. -->
<diagram name="m">
  <block type="Clock" name="c"/>
  <subsystem name="s" partition="one">
    <block type="Inport" name="i" port="1"/>
    <block type="Gain" name="g" k="2"/>
    <block type="Outport" name="o" port="1"/>
    <line from="i" to="g"/>
    <line from="g" to="o"/>
  </subsystem>
  <block type="Outport" name="y"/>
  <line from="c" to="s"/>
  <line from="s" to="y"/>
</diagram>
