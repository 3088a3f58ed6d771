<!-- A LookupDynamic with 3 breakpoints and 2 values. -->
<diagram name="m">
  <block type="Sine" name="u"/>
  <block type="Constant" name="bp" value="[0 1 2]"/>
  <block type="Constant" name="v" value="[5 6]"/>
  <block type="LookupDynamic" name="t"/>
  <block type="Outport" name="y"/>
  <line from="u" to="t:1"/>
  <line from="bp" to="t:2"/>
  <line from="v" to="t:3"/>
  <line from="t" to="y"/>
</diagram>
