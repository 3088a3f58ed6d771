<!-- A HitCrossing whose offset is a vector: it is one level for every element. -->
<diagram name="m">
  <block type="Ramp" name="r"/>
  <block type="HitCrossing" name="s" offset="[0 1]"/>
  <block type="Outport" name="y"/>
  <line from="r" to="s"/>
  <line from="s" to="y"/>
</diagram>
