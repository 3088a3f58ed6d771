<!-- A LookupND table file holds one row per point of the full grid,
     the last input fastest: here a point is missing. -->
<diagram name="m">
  <block type="Clock" name="c"/>
  <block type="LookupND" name="g" dims="2" file="lookup-grid-file-incomplete.xml.csv"/>
  <block type="Outport" name="y"/>
  <line from="c" to="g:1"/>
  <line from="c" to="g:2"/>
  <line from="g" to="y"/>
</diagram>
