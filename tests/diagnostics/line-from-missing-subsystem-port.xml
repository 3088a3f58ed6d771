<!-- A line from output port 2 of a subsystem that has one Outport. -->
<diagram name="m">
  <block type="Clock" name="c"/>
  <subsystem name="twice">
    <block type="Inport" name="u"/>
    <block type="Gain" name="g" k="2"/>
    <block type="Outport" name="out"/>
    <line from="u" to="g"/>
    <line from="g" to="out"/>
  </subsystem>
  <block type="Outport" name="y"/>
  <line from="c" to="twice"/>
  <line from="twice:2" to="y"/>
</diagram>
