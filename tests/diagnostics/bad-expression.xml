<!-- An expression that does not parse: the column and a caret. -->
<diagram name="m">
  <block type="Clock" name="c"/>
  <block type="Gain" name="g" k="2 * (3 + )"/>
  <block type="Outport" name="y"/>
  <line from="c" to="g"/>
  <line from="g" to="y"/>
</diagram>
