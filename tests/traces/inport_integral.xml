<?xml version="1.0" encoding="UTF-8"?>
<!--
  y = integral of an external input u, fed from a CSV file at run time:
  the end-to-end test of root Inports (tests/traces/inport.sh).  With
  u(t) = 2t given as rows the integral is t^2 exactly; rk4 integrates
  the linearly interpolated input exactly.
-->
<diagram name="inport_integral">
  <solver method="rk4" step="0.1" stop="3"/>
  <block type="Inport" name="u"/>
  <block type="Integrator" name="integral"/>
  <block type="Outport" name="y"/>
  <block type="Outport" name="u_seen"/>
  <line from="u" to="integral"/>
  <line from="integral" to="y"/>
  <line from="u" to="u_seen"/>
</diagram>
