<?xml version="1.0" encoding="UTF-8"?>
<!--
  A rigid body spinning free of torque (SixDofBody, no force, no
  moment), for blockc linearize on the 6DoF equations: principal
  inertias I = (1, 2, 3), body rates w0 (a param: the spin axis).

  Euler's equations I1 p' = (I2 - I3) q r, I2 q' = (I3 - I1) r p,
  I3 r' = (I1 - I2) p q, linearised about a spin W about one principal
  axis, leave a pair of eigenvalues in the rates' block of A:
    about axis 3 (the largest), w0 = [0 0 2]:
      lambda^2 = -(I3 - I1)(I3 - I2) W^2 / (I1 I2) = -4: +-2i, nutation;
    about axis 2 (the intermediate), w0 = [0 2 0]:
      lambda^2 = (I3 - I2)(I2 - I1) W^2 / (I1 I3) = 4/3:
      +-1.1547005383792515, the unstable tumble of the tennis racket.
  The rest of the spectrum is the quaternion's kinematics and zeros
  (position and velocity, which no force moves).
-->
<diagram name="spin">
  <solver method="rk4" step="0.01" stop="10"/>
  <param name="w0" value="[0 0 2]"/>
  <block type="Constant" name="F" value="[0 0 0]"/>
  <block type="Constant" name="M" value="[0 0 0]"/>
  <block type="SixDofBody" name="eom" mass="1" inertia="[1 2 3]" rates="w0"/>
  <block type="Outport" name="w"/>
  <line from="F" to="eom:1"/>
  <line from="M" to="eom:2"/>
  <line from="eom:6" to="w"/>
</diagram>
