<!-- y = u - 2y: a Sum and a Gain in a loop without a state. -->
<diagram name="m">
  <block type="Clock" name="c"/>
  <block type="Sum" name="s" signs="+-"/>
  <block type="Gain" name="g" k="2"/>
  <block type="Outport" name="y"/>
  <line from="c" to="s:1"/>
  <line from="g" to="s:2"/>
  <line from="s" to="g"/>
  <line from="s" to="y"/>
</diagram>
