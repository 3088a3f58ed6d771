<?xml version="1.0" encoding="UTF-8"?>
<!--
  Blocks whose parameters blockc checks against each other (lower <=
  upper, off <= on, rising >= 0 >= falling), from tunable parameters:
  a run's values get the same checks (params.sh).
-->
<diagram name="limits">
  <solver method="rk4" step="0.01" stop="1"/>
  <param name="lo" value="-0.5"/>
  <param name="hi" value="0.5"/>
  <param name="on" value="0.2"/>
  <param name="off" value="-0.2"/>
  <param name="rise" value="3"/>
  <param name="fall" value="-3"/>
  <block type="Sine" name="wave" frequency="3"/>
  <block type="Saturation" name="sat" lower="lo" upper="hi"/>
  <block type="Integrator" name="integ" lower="lo" upper="hi"/>
  <block type="Relay" name="relay" on="on" off="off" onvalue="1" offvalue="0"/>
  <block type="RateLimiter" name="rate" rising="rise" falling="fall"/>
  <block type="Mux" name="m" inputs="4"/>
  <block type="Outport" name="y"/>
  <line from="wave" to="sat"/>
  <line from="wave" to="integ"/>
  <line from="wave" to="relay"/>
  <line from="wave" to="rate"/>
  <line from="sat" to="m:1"/>
  <line from="integ" to="m:2"/>
  <line from="relay" to="m:3"/>
  <line from="rate" to="m:4"/>
  <line from="m" to="y"/>
</diagram>
