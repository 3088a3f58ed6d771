<!-- Flat and nearest lookups only clip: there is no slope to continue. -->
<diagram name="m">
  <block type="Clock" name="c"/>
  <block type="Lookup1D" name="f" bp="[0 1 2 3]" table="[0 1 2 3]" interp="flat" extrap="linear"/>
  <block type="Outport" name="y"/>
  <line from="c" to="f"/>
  <line from="f" to="y"/>
</diagram>
