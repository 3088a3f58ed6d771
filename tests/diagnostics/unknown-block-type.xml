<!-- A block type that is not in the library. -->
<diagram name="m">
  <block type="Clock" name="c"/>
  <block type="Differentiator" name="d"/>
  <block type="Outport" name="y"/>
  <line from="c" to="d"/>
  <line from="d" to="y"/>
</diagram>
