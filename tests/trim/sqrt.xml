<?xml version="1.0" encoding="UTF-8"?>
<!--
  x' = sqrt(x) - 1, x(0) = x0: one equilibrium, x = 1, and no real
  derivative for x < 0.  A Newton step from x0 = 9 (slope 1/6, residual
  2) lands at x = -3, where the derivative is NaN: the trim must reject
  that trial and reach x = 1 all the same (sqrt.trim).
-->
<diagram name="sqrt_model">
  <solver method="rk4" step="0.01" stop="1"/>
  <param name="x0" value="9"/>
  <block type="Fcn" name="rate" expr="sqrt(u) - 1"/>
  <block type="Integrator" name="x" ic="x0"/>
  <block type="Outport" name="y"/>
  <line from="x" to="rate"/>
  <line from="rate" to="x"/>
  <line from="x" to="y"/>
</diagram>
