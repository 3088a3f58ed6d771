<!-- A Lookup1D with spline ends for a pchip table. -->
<diagram name="m">
  <block type="Sine" name="u"/>
  <block type="Lookup1D" name="f" bp="[0 1 2]" table="[0 1 0]" interp="pchip"
         ends="clamped"/>
  <block type="Outport" name="y"/>
  <line from="u" to="f"/>
  <line from="f" to="y"/>
</diagram>
