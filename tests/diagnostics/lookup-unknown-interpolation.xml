<!-- The interpolation is one of the names docs/blocks.md lists. -->
<diagram name="m">
  <block type="Clock" name="c"/>
  <block type="Lookup1D" name="f" bp="[0 1 2 3]" table="[0 1 2 3]" interp="cubic"/>
  <block type="Outport" name="y"/>
  <line from="c" to="f"/>
  <line from="f" to="y"/>
</diagram>
