<!-- A DiscreteTransferFcn whose numerator outgrows its denominator. -->
<diagram name="m">
  <block type="Sine" name="s"/>
  <block type="DiscreteTransferFcn" name="f" num="[1 2 3]" den="[1 0.5]" sample="0.1"/>
  <block type="Outport" name="y"/>
  <line from="s" to="f"/>
  <line from="f" to="y"/>
</diagram>
