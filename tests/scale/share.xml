<?xml version="1.0" encoding="UTF-8"?>
<!--
  Identical derived coefficients are stored once: tf1 and tf2 have the
  same tunable num and den, so tf2 reads tf1's fields of the Params
  struct; tf3 is the same transfer function written otherwise (2*z*w as
  z*w*2, w*w as w^2), so it keeps its own, an independent check of the
  shared ones.  The integrator in front keeps the three out of a lane
  group (whose members keep their own coefficients).
-->
<diagram name="share">
  <solver method="rk4" step="0.01" stop="5"/>
  <param name="w" value="2"/>
  <param name="z" value="0.3"/>
  <block type="Sine" name="src" amplitude="1" frequency="1.3"/>
  <block type="Integrator" name="integ" ic="0"/>
  <block type="TransferFcn" name="tf1" num="[w*w]" den="[1 2*z*w w*w]"/>
  <block type="TransferFcn" name="tf2" num="[w*w]" den="[1 2*z*w w*w]"/>
  <block type="TransferFcn" name="tf3" num="[w^2]" den="[1 z*w*2 w^2]"/>
  <block type="Outport" name="y1"/>
  <block type="Outport" name="y2"/>
  <block type="Outport" name="y3"/>
  <line from="src" to="integ"/>
  <line from="integ" to="tf1"/>
  <line from="integ" to="tf2"/>
  <line from="integ" to="tf3"/>
  <line from="tf1" to="y1"/>
  <line from="tf2" to="y2"/>
  <line from="tf3" to="y3"/>
</diagram>
