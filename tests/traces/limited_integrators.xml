<?xml version="1.0" encoding="UTF-8"?>
<!--
  Limited Integrators reaching their limits, in lane groups (golden
  trace against CVODE, rk4_vs_cvode.sh).  hit integrates the Clock from
  1 and stops at 1.5, reached on the grid at t = 1: a limit is decided
  at step times, so the fixed-step state gets there exactly and stays.
  tunable's limit comes from a tunable parameter; free has none; the two
  TransferFcns form a lane group of their own beside them.
-->
<diagram name="limited_integrators">
  <solver method="rk4" step="0.01" stop="2"/>
  <param name="g" value="2"/>
  <block type="Clock" name="c"/>
  <block type="Sine" name="wave" frequency="3"/>
  <block type="Integrator" name="hit" ic="1" upper="1.5"/>
  <block type="Integrator" name="tunable" ic="1.2" upper="g"/>
  <block type="Integrator" name="free"/>
  <block type="TransferFcn" name="f1" num="[1 2]" den="[1 3 g]"/>
  <block type="TransferFcn" name="f2" num="[3]" den="[1 4 5]"/>
  <block type="Mux" name="m" inputs="5"/>
  <block type="Outport" name="y"/>
  <line from="c" to="hit"/>
  <line from="c" to="tunable"/>
  <line from="wave" to="free"/>
  <line from="wave" to="f1"/>
  <line from="c" to="f2"/>
  <line from="hit" to="m:1"/>
  <line from="tunable" to="m:2"/>
  <line from="free" to="m:3"/>
  <line from="f1" to="m:4"/>
  <line from="f2" to="m:5"/>
  <line from="m" to="y"/>
</diagram>
