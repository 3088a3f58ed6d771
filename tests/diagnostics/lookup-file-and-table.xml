<!-- A table comes from a file or from parameters, not both. -->
<diagram name="m">
  <block type="Clock" name="c"/>
  <block type="Lookup1D" name="f" bp="[0 1 2 3]" file="lookup-file-bad-cell.xml.csv"/>
  <block type="Outport" name="y"/>
  <line from="c" to="f"/>
  <line from="f" to="y"/>
</diagram>
