<?xml version="1.0" encoding="UTF-8"?>
<!--
  Linear blocks whose matrices are known exactly, for blockc linearize.

  `ss`, a StateSpace of 3 states, 2 inputs (u1, u2 muxed), 2 outputs:
    A = [0 1 0; 0 0 1; -6 -11 -6], the companion matrix of
        (s + 1)(s + 2)(s + 3) = s^3 + 6 s^2 + 11 s + 6: eigenvalues -1, -2, -3;
    B = [0 1; 0 0; 1 0.5], C = [1 0 0; 0 1 2], D = [0 0.1; 0.2 0].
  `tf1` = (s + 5) / (2 s^2 + 6 s + 4) from u1: made monic,
    (0.5 s + 2.5) / (s^2 + 3 s + 2); in the controllable canonical form of
    docs/blocks.md (x1 the last integrator's output):
    A = [0 1; -2 -3], B = [0; 1], C = [2.5 0.5], D = 0; eigenvalues -1, -2.
  `tf2` = (s^2 + 2 s + 10) / (s^2 + 0.6 s + 9) from u2, biproper:
    A = [0 1; -9 -0.6], B = [0; 1], C = [10 - 9, 2 - 0.6] = [1 1.4], D = 1;
    eigenvalues -0.3 +- i sqrt(8.91).
  The states are named after their blocks: ss[1..3], tf1[1..2], tf2[1..2].
-->
<diagram name="lti">
  <solver method="rk4" step="0.01" stop="1"/>
  <block type="Inport" name="u1" port="1"/>
  <block type="Inport" name="u2" port="2"/>
  <block type="Mux" name="both" inputs="2"/>
  <block type="StateSpace" name="ss" A="[0 1 0; 0 0 1; -6 -11 -6]"
         B="[0 1; 0 0; 1 0.5]" C="[1 0 0; 0 1 2]" D="[0 0.1; 0.2 0]"/>
  <block type="TransferFcn" name="tf1" num="[1 5]" den="[2 6 4]"/>
  <block type="TransferFcn" name="tf2" num="[1 2 10]" den="[1 0.6 9]"/>
  <block type="Outport" name="y"/>
  <block type="Outport" name="z1"/>
  <block type="Outport" name="z2"/>
  <line from="u1" to="both:1"/>
  <line from="u2" to="both:2"/>
  <line from="both" to="ss"/>
  <line from="u1" to="tf1"/>
  <line from="u2" to="tf2"/>
  <line from="ss" to="y"/>
  <line from="tf1" to="z1"/>
  <line from="tf2" to="z2"/>
</diagram>
