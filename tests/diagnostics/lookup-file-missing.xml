<!-- The table file a lookup names must exist (it is looked for beside
     the diagram). -->
<diagram name="m">
  <block type="Clock" name="c"/>
  <block type="Lookup1D" name="f" file="lookup-file-missing.xml.csv"/>
  <block type="Outport" name="y"/>
  <line from="c" to="f"/>
  <line from="f" to="y"/>
</diagram>
