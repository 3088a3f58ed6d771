<!-- A line from output 2 of a Gain, which has one output. -->
<diagram name="m">
  <block type="Clock" name="c"/>
  <block type="Gain" name="g" k="2"/>
  <block type="Outport" name="y"/>
  <line from="c" to="g"/>
  <line from="g:2" to="y"/>
</diagram>
