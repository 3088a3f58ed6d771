<!-- A DirectLookupTable asked for a column of a one-dimensional table. -->
<diagram name="m">
  <block type="Sine" name="u"/>
  <block type="DirectLookupTable" name="t" output="column" table="[1 2 3]"/>
  <block type="Outport" name="y"/>
  <line from="u" to="t"/>
  <line from="t" to="y"/>
</diagram>
