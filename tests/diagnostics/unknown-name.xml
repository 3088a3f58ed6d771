<!-- An expression that uses a name that is no param. -->
<diagram name="m">
  <param name="gain" value="2"/>
  <block type="Clock" name="c"/>
  <block type="Gain" name="g" k="2*gian"/>
  <block type="Outport" name="y"/>
  <line from="c" to="g"/>
  <line from="g" to="y"/>
</diagram>
