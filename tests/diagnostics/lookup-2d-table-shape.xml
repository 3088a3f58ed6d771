<!-- A Lookup2D table has a row per breakpoint of input 1: here it is
     transposed. -->
<diagram name="m">
  <block type="Clock" name="c"/>
  <block type="Lookup2D" name="cl" bp1="[0 1 2]" bp2="[0 10]" table="[1 2 3; 4 5 6]"/>
  <block type="Outport" name="y"/>
  <line from="c" to="cl:1"/>
  <line from="c" to="cl:2"/>
  <line from="cl" to="y"/>
</diagram>
