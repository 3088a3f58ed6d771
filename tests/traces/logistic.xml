<?xml version="1.0" encoding="UTF-8"?>
<!--
  The logistic equation x' = x (1 - x), x(0) = 0.1: nonlinear, so a
  solver shows its full order only if every order condition holds.
  Exact solution: x(t) = 1 / (1 + 9 exp(-t)).
-->
<diagram name="logistic">
  <solver method="rk4" step="0.1" stop="4"/>
  <block type="Constant" name="one" value="1"/>
  <block type="Integrator" name="x" ic="0.1"/>
  <block type="Sum" name="rest" signs="+-"/>
  <block type="Product" name="growth" ops="**"/>
  <block type="Outport" name="y"/>
  <line from="one" to="rest:1"/>
  <line from="x" to="rest:2"/>
  <line from="x" to="growth:1"/>
  <line from="rest" to="growth:2"/>
  <line from="growth" to="x"/>
  <line from="x" to="y"/>
</diagram>
