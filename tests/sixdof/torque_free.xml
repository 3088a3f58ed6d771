<?xml version="1.0" encoding="UTF-8"?>
<!--
  A rigid body tumbling free of torque, with products of inertia:
  SixDofBody with no force and no moment.  Its angular momentum in the
  earth frame, H = C_be^T I w, and its kinetic energy T = w.I w/2 are
  constants of the exact motion; tests/sixdof/test_sixdof.c measures
  their drift over 1000 s of RK4 at 0.01 s.  The rates are NASA check
  case 2's (10, 20, 30 deg/s).
-->
<diagram name="torque_free">
  <solver method="rk4" step="0.01" stop="1000"/>
  <param name="deg" value="pi/180" tunable="false"/>
  <block type="Constant" name="F" value="[0 0 0]"/>
  <block type="Constant" name="M" value="[0 0 0]"/>
  <block type="SixDofBody" name="eom" mass="0.155404754"
         inertia="[0.0019 0.0002 -0.0001; 0.0002 0.0062 0.0003; -0.0001 0.0003 0.0072]"
         rates="[10 20 30]*deg"/>
  <block type="Outport" name="w"/>
  <block type="Outport" name="q"/>
  <block type="Outport" name="dcm"/>
  <line from="F" to="eom:1"/>
  <line from="M" to="eom:2"/>
  <line from="eom:6" to="w"/>
  <line from="eom:7" to="q"/>
  <line from="eom:4" to="dcm"/>
</diagram>
