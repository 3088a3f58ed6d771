<!-- Every cell of a table file is a number (after an optional header
     row); the error points into the file, lookup-file-bad-cell.xml.csv. -->
<diagram name="m">
  <block type="Clock" name="c"/>
  <block type="Lookup1D" name="f" file="lookup-file-bad-cell.xml.csv"/>
  <block type="Outport" name="y"/>
  <line from="c" to="f"/>
  <line from="f" to="y"/>
</diagram>
