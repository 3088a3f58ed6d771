<!-- deg num > deg den: s^2/(s + 1) differentiates its input. -->
<diagram name="m">
  <block type="Clock" name="c"/>
  <block type="TransferFcn" name="tf" num="[1 0 0]" den="[1 1]"/>
  <block type="Outport" name="y"/>
  <line from="c" to="tf"/>
  <line from="tf" to="y"/>
</diagram>
