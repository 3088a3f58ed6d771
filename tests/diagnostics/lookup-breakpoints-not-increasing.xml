<!-- Breakpoints of a lookup table must be strictly increasing. -->
<diagram name="m">
  <block type="Clock" name="c"/>
  <block type="Lookup1D" name="f" bp="[0 1 1 2]" table="[0 1 2 3]"/>
  <block type="Outport" name="y"/>
  <line from="c" to="f"/>
  <line from="f" to="y"/>
</diagram>
