<!-- Lookup tables are fixed when the code is generated: a table that
     depends on a tunable parameter is refused, with the way out. -->
<diagram name="m">
  <param name="gain" value="2"/>
  <block type="Clock" name="c"/>
  <block type="Lookup1D" name="f" bp="[0 1 2 3]" table="gain*[0 1 2 3]"/>
  <block type="Outport" name="y"/>
  <line from="c" to="f"/>
  <line from="f" to="y"/>
</diagram>
