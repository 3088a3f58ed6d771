<!-- NaN, Inf and a literal that overflows to Inf where a block needs
     finite values. -->
<diagram name="m">
  <block type="Clock" name="c"/>
  <block type="Integrator" name="i" ic="nan"/>
  <block type="TransferFcn" name="t" num="1" den="[1 1e400]"/>
  <block type="StateSpace" name="s" A="-inf" B="1" C="1" D="0"/>
  <block type="Outport" name="y1"/>
  <block type="Outport" name="y2"/>
  <block type="Outport" name="y3"/>
  <line from="c" to="i"/>
  <line from="c" to="t"/>
  <line from="c" to="s"/>
  <line from="i" to="y1"/>
  <line from="t" to="y2"/>
  <line from="s" to="y3"/>
</diagram>
