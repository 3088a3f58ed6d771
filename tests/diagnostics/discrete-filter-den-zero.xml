<!-- A DiscreteFilter whose den(1), the normalising coefficient, is 0. -->
<diagram name="m">
  <block type="Sine" name="s"/>
  <block type="DiscreteFilter" name="f" num="[1 2]" den="[0 1]" sample="0.1"/>
  <block type="Outport" name="y"/>
  <line from="s" to="f"/>
  <line from="f" to="y"/>
</diagram>
