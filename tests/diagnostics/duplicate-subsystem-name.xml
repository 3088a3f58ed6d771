<!-- A subsystem and a block share one namespace. -->
<diagram name="m">
  <block type="Clock" name="c"/>
  <subsystem name="c">
    <block type="Inport" name="u"/>
    <block type="Outport" name="out"/>
    <line from="u" to="out"/>
  </subsystem>
  <block type="Outport" name="y"/>
  <line from="c" to="y"/>
</diagram>
