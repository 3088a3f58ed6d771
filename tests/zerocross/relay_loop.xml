<?xml version="1.0" encoding="UTF-8"?>
<diagram name="relay_loop">
  <!-- A relay with hysteresis closing a first-order lag: x' = y - x,
       y = +1 once -x >= 0.1, -1 once -x <= -0.1.  The switches fall
       between the grid's points; the reference is the exact piecewise
       solution (relay_loop_ref.py). -->
  <solver method="rk4" step="0.01" stop="5"/>
  <block type="UnaryMinus" name="e"/>
  <block type="Relay" name="relay" on="0.1" off="-0.1" onvalue="1"
         offvalue="-1"/>
  <block type="Sum" name="sum" signs="+-"/>
  <block type="Integrator" name="x" ic="0.5"/>
  <block type="Outport" name="xo"/>
  <block type="Outport" name="yo"/>
  <line from="x" to="e"/>
  <line from="e" to="relay"/>
  <line from="relay" to="sum:1"/>
  <line from="x" to="sum:2"/>
  <line from="sum" to="x"/>
  <line from="x" to="xo"/>
  <line from="relay" to="yo"/>
</diagram>
