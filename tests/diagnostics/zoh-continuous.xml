<!-- A ZeroOrderHold that inherits a continuous rate holds nothing. -->
<diagram name="m">
  <block type="Sine" name="s"/>
  <block type="ZeroOrderHold" name="z"/>
  <block type="Outport" name="y"/>
  <line from="s" to="z"/>
  <line from="z" to="y"/>
</diagram>
