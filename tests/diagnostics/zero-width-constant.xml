<!-- A signal of no elements: a Constant of the empty matrix. -->
<diagram name="m">
  <block type="Constant" name="c" value="[]"/>
  <block type="Gain" name="g" k="2"/>
  <block type="Outport" name="y"/>
  <line from="c" to="g"/>
  <line from="g" to="y"/>
</diagram>
