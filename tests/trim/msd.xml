<?xml version="1.0" encoding="UTF-8"?>
<!--
  The mass-spring-damper of diagrams/mass_spring_damper.xml, for trim and
  linearize: a root input `force` (0 unless given), a steady push F (a
  tunable param) and initial states x0, v0 that are params, so that a
  trim can free them.

    m x'' + c x' + k x = force + F,   m = 2, c = 0.4, k = 4.

  By hand (states in document order, v then x):
    A = [-c/m -k/m; 1 0] = [-0.2 -2; 1 0],  B = [1/m; 0] = [0.5; 0],
    C = [0 1; 1 0] (position, velocity),    D = [0; 0];
    eigenvalues: roots of s^2 + (c/m) s + k/m = s^2 + 0.2 s + 2,
    -0.1 +- i sqrt(1.99); natural frequency sqrt(2), damping
    0.2 / (2 sqrt(2)) = 0.070710678118654752.
  Trimmed at position 0.5 with F, x0, v0 free: x0 = 0.5, v0 = 0, F = k x0 = 2.
-->
<diagram name="msd">
  <solver method="rk4" step="0.01" stop="10"/>
  <param name="m" value="2"/>
  <param name="c" value="0.4"/>
  <param name="k" value="4"/>
  <param name="F" value="0"/>
  <param name="x0" value="0"/>
  <param name="v0" value="0"/>
  <block type="Inport" name="force" port="1"/>
  <block type="Constant" name="push" value="F"/>
  <block type="Sum" name="net_force" signs="++--"/>
  <block type="Gain" name="inv_mass" k="1/m"/>
  <block type="Integrator" name="v" ic="v0"/>
  <block type="Integrator" name="x" ic="x0"/>
  <block type="Gain" name="damper" k="c"/>
  <block type="Gain" name="spring" k="k"/>
  <block type="Outport" name="position"/>
  <block type="Outport" name="velocity"/>
  <line from="force" to="net_force:1"/>
  <line from="push" to="net_force:2"/>
  <line from="damper" to="net_force:3"/>
  <line from="spring" to="net_force:4"/>
  <line from="net_force" to="inv_mass"/>
  <line from="inv_mass" to="v"/>
  <line from="v" to="x"/>
  <line from="v" to="damper"/>
  <line from="x" to="spring"/>
  <line from="x" to="position"/>
  <line from="v" to="velocity"/>
</diagram>
