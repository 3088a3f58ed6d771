<!-- A DiscreteFilter with an empty denominator. -->
<diagram name="m">
  <block type="Sine" name="s"/>
  <block type="DiscreteFilter" name="f" num="1" den="[]" sample="0.1"/>
  <block type="Outport" name="y"/>
  <line from="s" to="f"/>
  <line from="f" to="y"/>
</diagram>
