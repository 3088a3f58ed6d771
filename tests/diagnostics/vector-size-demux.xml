<!-- Output widths [1 1] do not add up to the input width 3. -->
<diagram name="m">
  <block type="Constant" name="a" value="[1 2 3]"/>
  <block type="Demux" name="d" outputs="[1 1]"/>
  <block type="Outport" name="y1"/>
  <block type="Outport" name="y2"/>
  <line from="a" to="d"/>
  <line from="d:1" to="y1"/>
  <line from="d:2" to="y2"/>
</diagram>
