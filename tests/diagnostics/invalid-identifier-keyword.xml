<!-- A C keyword is no name, for the diagram or a block. -->
<diagram name="static">
  <block type="Clock" name="c"/>
  <block type="Gain" name="double" k="2"/>
  <block type="Outport" name="y"/>
  <line from="c" to="double"/>
  <line from="double" to="y"/>
</diagram>
