<?xml version="1.0" encoding="UTF-8"?>
<!--
  A mass on a spring with a viscous damper, pushed by a unit force from
  t = 1 s:

    m x'' + c x' + k x = F,   F(t) = 0 for t < 1, 1 for t >= 1,
    x(0) = x'(0) = 0,         m = 1, c = 0.4, k = 4.

  The diagram solves x'' = (F - c x' - k x)/m with two Integrators.

  Exact solution, for comparison: with wn = sqrt(k/m) = 2,
  zeta = c/(2 sqrt(k m)) = 0.1, sigma = zeta wn = 0.2,
  wd = wn sqrt(1 - zeta^2) = sqrt(3.96) and tau = t - 1 >= 0,

    x(t) = (1/k) (1 - exp(-sigma tau) (cos(wd tau) + (sigma/wd) sin(wd tau)))
    v(t) = x'(t) = exp(-sigma tau) sin(wd tau) / (m wd)

  and x = v = 0 before t = 1.  x settles at F/k = 0.25.
-->
<diagram name="mass_spring_damper">
  <solver method="rk4" step="0.01" stop="20"/>
  <param name="m" value="1"/>
  <param name="c" value="0.4"/>
  <param name="k" value="4"/>
  <block type="Step" name="force" time="1" before="0" after="1"/>
  <block type="Sum" name="net_force" signs="+--"/>
  <block type="Gain" name="inv_mass" k="1/m"/>
  <block type="Integrator" name="v" ic="0"/>
  <block type="Integrator" name="x" ic="0"/>
  <block type="Gain" name="damper" k="c"/>
  <block type="Gain" name="spring" k="k"/>
  <block type="Outport" name="position"/>
  <block type="Outport" name="velocity"/>
  <line from="force" to="net_force:1"/>
  <line from="damper" to="net_force:2"/>
  <line from="spring" to="net_force:3"/>
  <line from="net_force" to="inv_mass"/>
  <line from="inv_mass" to="v"/>
  <line from="v" to="x"/>
  <line from="v" to="damper"/>
  <line from="x" to="spring"/>
  <line from="x" to="position"/>
  <line from="v" to="velocity"/>
</diagram>
