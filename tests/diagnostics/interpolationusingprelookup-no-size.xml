<!-- A three-dimensional InterpolationUsingPrelookup without 'size': a
     row-major table does not say its lengths. -->
<diagram name="m">
  <block type="Sine" name="u"/>
  <block type="Prelookup" name="p" bp="[0 1]"/>
  <block type="InterpolationUsingPrelookup" name="t" dims="3"
         table="[1 2; 3 4; 5 6; 7 8]"/>
  <block type="Outport" name="y"/>
  <line from="u" to="p"/>
  <line from="p:1" to="t:1"/>
  <line from="p:2" to="t:2"/>
  <line from="p:1" to="t:3"/>
  <line from="p:2" to="t:4"/>
  <line from="p:1" to="t:5"/>
  <line from="p:2" to="t:6"/>
  <line from="t" to="y"/>
</diagram>
