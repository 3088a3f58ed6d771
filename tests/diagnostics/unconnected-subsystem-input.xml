<!-- Input port 2 of a subsystem is driven by no line in the parent. -->
<diagram name="m">
  <block type="Clock" name="c"/>
  <subsystem name="add">
    <block type="Inport" name="a"/>
    <block type="Inport" name="b"/>
    <block type="Sum" name="s"/>
    <block type="Outport" name="out"/>
    <line from="a" to="s:1"/>
    <line from="b" to="s:2"/>
    <line from="s" to="out"/>
  </subsystem>
  <block type="Outport" name="y"/>
  <line from="c" to="add:1"/>
  <line from="add" to="y"/>
</diagram>
