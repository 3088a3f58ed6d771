<?xml version="1.0" encoding="UTF-8"?>
<!--
  A damped pendulum driven by a steady torque T, for trim and linearize
  on a nonlinear diagram:

    theta' = omega,
    omega' = -(g/L) sin(theta) - c omega + T/(mass L^2),
    g = 9.81, L = 2, mass = 1.5, c = 0.3.

  Held at theta = pi/6 (pendulum.trim): omega = 0 and
  T = mass g L sin(pi/6) = 14.715.  About that point (states in document
  order, omega then theta):
    A = [-c  -(g/L) cos(pi/6); 1 0] = [-0.3 -4.2478546055626718; 1 0],
  whose eigenvalues, the roots of s^2 + 0.3 s + 4.2478546055626718, are
  -0.15 +- i sqrt(4.2253546055626718) = -0.15 +- 2.055566735857212i
  (natural frequency sqrt(4.2478546055626718) = 2.0610324125453903,
  damping 0.15 / 2.0610324125453903 = 0.07277905921661314).
-->
<diagram name="pendulum">
  <solver method="rk4" step="0.01" stop="10"/>
  <param name="g" value="9.81"/>
  <param name="L" value="2"/>
  <param name="mass" value="1.5"/>
  <param name="c" value="0.3"/>
  <param name="T" value="0"/>
  <param name="theta0" value="0"/>
  <param name="omega0" value="0"/>
  <block type="Constant" name="torque" value="T/(mass*L^2)"/>
  <block type="Fcn" name="gravity" expr="-(g/L)*sin(u)"/>
  <block type="Gain" name="damping" k="-c"/>
  <block type="Sum" name="accel" signs="+++"/>
  <block type="Integrator" name="omega" ic="omega0"/>
  <block type="Integrator" name="theta" ic="theta0"/>
  <block type="Outport" name="angle"/>
  <line from="torque" to="accel:1"/>
  <line from="gravity" to="accel:2"/>
  <line from="damping" to="accel:3"/>
  <line from="accel" to="omega"/>
  <line from="omega" to="theta"/>
  <line from="omega" to="damping"/>
  <line from="theta" to="gravity"/>
  <line from="theta" to="angle"/>
</diagram>
