<!-- A Lookup1D that would continue the end pieces of a linear table. -->
<diagram name="m">
  <block type="Sine" name="u"/>
  <block type="Lookup1D" name="f" bp="[0 1 2]" table="[0 1 0]" extrap="cubic"/>
  <block type="Outport" name="y"/>
  <line from="u" to="f"/>
  <line from="f" to="y"/>
</diagram>
