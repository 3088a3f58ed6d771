<!-- The MPI target without partition attributes or with no ranks given. -->
<diagram name="m">
  <block type="Clock" name="c"/>
  <block type="Gain" name="g" k="2"/>
  <block type="Outport" name="y"/>
  <line from="c" to="g"/>
  <line from="g" to="y"/>
</diagram>
