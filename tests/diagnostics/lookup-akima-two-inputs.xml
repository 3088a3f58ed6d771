<!-- Akima's interpolation is one-dimensional. -->
<diagram name="m">
  <block type="Clock" name="c"/>
  <block type="Lookup2D" name="g" bp1="[0 1 2]" bp2="[0 1 2]" table="[1 2 3; 3 4 5; 5 6 7]" interp="akima"/>
  <block type="Outport" name="y"/>
  <line from="c" to="g:1"/>
  <line from="c" to="g:2"/>
  <line from="g" to="y"/>
</diagram>
