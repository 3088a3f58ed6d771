<?xml version="1.0" encoding="UTF-8"?>
<!--
  x'' + x = sin(2 t), x(0) = x'(0) = 0, written as a TransferFcn
  1/(s^2 + 1) driven by a Sine block: the input is a function of time,
  so the solver must evaluate sources at its stage times to keep its
  order.  Exact solution: x(t) = (2 sin t - sin 2t) / 3.
-->
<diagram name="forced_oscillator">
  <solver method="rk4" step="0.1" stop="4"/>
  <block type="Sine" name="force" frequency="2"/>
  <block type="TransferFcn" name="plant" num="1" den="[1 0 1]"/>
  <block type="Outport" name="x"/>
  <line from="force" to="plant"/>
  <line from="plant" to="x"/>
</diagram>
