<!-- A periodic spline whose first and last values differ. -->
<diagram name="m">
  <block type="Sine" name="u"/>
  <block type="Lookup1D" name="f" bp="[0 1 2 3]" table="[0 1 2 0.5]"
         interp="spline" ends="periodic"/>
  <block type="Outport" name="y"/>
  <line from="u" to="f"/>
  <line from="f" to="y"/>
</diagram>
