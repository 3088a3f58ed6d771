<!-- Partitions 0 and 2 but none numbered 1. -->
<diagram name="m">
  <block type="Clock" name="c"/>
  <block type="Gain" name="g" k="2" partition="2"/>
  <block type="Outport" name="y"/>
  <line from="c" to="g"/>
  <line from="g" to="y"/>
</diagram>
