<!-- A Gain that feeds itself: an algebraic loop of one block. -->
<diagram name="m">
  <block type="Gain" name="g" k="0.5"/>
  <block type="Outport" name="y"/>
  <line from="g" to="g"/>
  <line from="g" to="y"/>
</diagram>
