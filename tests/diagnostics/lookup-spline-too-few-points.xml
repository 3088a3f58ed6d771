<!-- A cubic interpolation needs three breakpoints or more per input. -->
<diagram name="m">
  <block type="Clock" name="c"/>
  <block type="Lookup2D" name="g" bp1="[0 1 2]" bp2="[0 1]" table="[1 2; 3 4; 5 6]" interp="spline"/>
  <block type="Outport" name="y"/>
  <line from="c" to="g:1"/>
  <line from="c" to="g:2"/>
  <line from="g" to="y"/>
</diagram>
