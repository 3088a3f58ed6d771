<!-- A Lookup2D with extrap="nan", which only Lookup1D takes. -->
<diagram name="m">
  <block type="Sine" name="u"/>
  <block type="Lookup2D" name="f" bp1="[0 1 2]" bp2="[0 1 2]"
         table="[0 1 0; 1 2 1; 0 1 0]" extrap="nan"/>
  <block type="Outport" name="y"/>
  <line from="u" to="f:1"/>
  <line from="u" to="f:2"/>
  <line from="f" to="y"/>
</diagram>
