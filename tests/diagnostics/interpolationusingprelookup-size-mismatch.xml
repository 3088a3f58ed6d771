<!-- An InterpolationUsingPrelookup whose 'size' does not hold its table. -->
<diagram name="m">
  <block type="Sine" name="u"/>
  <block type="Prelookup" name="p" bp="[0 1]"/>
  <block type="InterpolationUsingPrelookup" name="t" dims="2" size="[2 3]"
         table="[1 2; 3 4]"/>
  <block type="Outport" name="y"/>
  <line from="u" to="p"/>
  <line from="p:1" to="t:1"/>
  <line from="p:2" to="t:2"/>
  <line from="p:1" to="t:3"/>
  <line from="p:2" to="t:4"/>
  <line from="t" to="y"/>
</diagram>
