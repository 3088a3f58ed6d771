<!-- A Lookup1D table needs one value per breakpoint. -->
<diagram name="m">
  <block type="Clock" name="c"/>
  <block type="Lookup1D" name="f" bp="[0 1 2 3]" table="[0 1 2]"/>
  <block type="Outport" name="y"/>
  <line from="c" to="f"/>
  <line from="f" to="y"/>
</diagram>
