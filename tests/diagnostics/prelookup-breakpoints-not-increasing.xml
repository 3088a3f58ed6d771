<!-- A Prelookup whose breakpoints repeat one. -->
<diagram name="m">
  <block type="Sine" name="u"/>
  <block type="Prelookup" name="p" bp="[0 1 1 2]"/>
  <block type="Outport" name="k"/>
  <block type="Outport" name="f"/>
  <line from="u" to="p"/>
  <line from="p:1" to="k"/>
  <line from="p:2" to="f"/>
</diagram>
