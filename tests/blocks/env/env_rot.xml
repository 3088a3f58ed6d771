<?xml version="1.0" encoding="UTF-8"?>
<!--
  The rotation conversions over a sweep of inputs read from
  env_rot.in.csv (make_refs.py): every 3-2-1 attitude of a grid of roll,
  pitch and yaw, pitch within 1e-4 degree of +-90 included, and
  quaternions of assorted norms and signs (not unit: QuatToDcm and
  QuatToEuler divide by |q|^2).  One row per second, held.
-->
<diagram name="env_rot">
  <solver method="rk4" step="1" stop="359"/>
  <block type="Inport" name="e" width="3"/>
  <block type="Inport" name="q" width="4"/>
  <block type="EulerToDcm" name="e2c"/>
  <block type="EulerToQuat" name="e2q"/>
  <block type="DcmToEuler" name="c2e"/>
  <block type="QuatToDcm" name="q2c"/>
  <block type="QuatToEuler" name="q2e"/>
  <block type="Outport" name="C_e"/>
  <block type="Outport" name="q_e"/>
  <block type="Outport" name="e_C"/>
  <block type="Outport" name="C_q"/>
  <block type="Outport" name="e_q"/>
  <line from="e" to="e2c"/>
  <line from="e" to="e2q"/>
  <line from="e2c" to="c2e"/>
  <line from="q" to="q2c"/>
  <line from="q" to="q2e"/>
  <line from="e2c" to="C_e"/>
  <line from="e2q" to="q_e"/>
  <line from="c2e" to="e_C"/>
  <line from="q2c" to="C_q"/>
  <line from="q2e" to="e_q"/>
</diagram>
