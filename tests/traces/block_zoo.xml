<?xml version="1.0" encoding="UTF-8"?>
<!--
  Every block of the first library in one smooth model, for the golden
  trace test against CVODE (rk4_vs_cvode.sh): a two-state StateSpace
  with feedthrough driven by a Mux of a Sine and a Ramp, a matrix Gain,
  a Demux, a Product with a division, a Clock, a Saturation that never
  saturates (it must still pass the signal through), a limited
  Integrator that never reaches its limits, and a subsystem.
-->
<diagram name="block_zoo">
  <solver method="rk4" step="0.005" stop="5"/>
  <param name="A" value="[0 1; -4 -0.8]"/>
  <param name="K" value="[1 0.5; -0.25 2]"/>
  <block type="Sine" name="wave" amplitude="0.5" frequency="3" phase="0.1" bias="0.2"/>
  <block type="Ramp" name="ramp" slope="0.3" start="0" initial="0.1"/>
  <block type="Mux" name="u" inputs="2"/>
  <block type="StateSpace" name="plant" A="A" B="[0 0; 1 0.5]" C="[1 0; 0 1]" D="[0 0; 0.1 0]" x0="[0.2 0]"/>
  <block type="Gain" name="mix" k="K"/>
  <block type="Demux" name="split" outputs="2"/>
  <block type="Clock" name="clock"/>
  <block type="Constant" name="one" value="1"/>
  <block type="Sum" name="denom" signs="++"/>
  <block type="Product" name="ratio" ops="*/"/>
  <subsystem name="shape">
    <block type="Inport" name="in"/>
    <block type="Saturation" name="sat" upper="100" lower="-100"/>
    <block type="Integrator" name="acc" ic="0.5" upper="1000" lower="-1000"/>
    <block type="Outport" name="out"/>
    <line from="in" to="sat"/>
    <line from="sat" to="acc"/>
    <line from="acc" to="out"/>
  </subsystem>
  <block type="Outport" name="states"/>
  <block type="Outport" name="ratio_out"/>
  <block type="Outport" name="accumulated"/>
  <line from="wave" to="u:1"/>
  <line from="ramp" to="u:2"/>
  <line from="u" to="plant"/>
  <line from="plant" to="mix"/>
  <line from="mix" to="split"/>
  <line from="split:1" to="ratio:1"/>
  <line from="clock" to="denom:1"/>
  <line from="one" to="denom:2"/>
  <line from="denom" to="ratio:2"/>
  <line from="ratio" to="shape"/>
  <line from="plant" to="states"/>
  <line from="ratio" to="ratio_out"/>
  <line from="shape" to="accumulated"/>
</diagram>
