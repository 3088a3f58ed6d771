<?xml version="1.0" encoding="UTF-8"?>
<!--
  Two checks of the rotational equations with closed forms.
  'pitch': a sphere (equal moments) spinning about its y axis at 1 rad/s,
  so q = [cos(t/2) 0 sin(t/2) 0]; its pitch passes through 90 degrees,
  where Euler angles are singular and the quaternion is not.
  'grow': SixDofEcef free of torque on a non-turning earth while its
  inertia grows, I(t) = I0 + t dI/dt: with I dw/dt = -w x I w - dI/dt w,
  the inertial angular momentum C_bi^T I w keeps its value.
-->
<diagram name="spin">
  <solver method="rk4" step="0.01" stop="20"/>
  <block type="Constant" name="zero" value="[0 0 0]"/>
  <block type="SixDofBody" name="pitch" mass="1" inertia="[2 2 2]"
         rates="[0 1 0]"/>
  <block type="Constant" name="mass" value="5"/>
  <block type="Constant" name="mdot" value="0"/>
  <block type="Constant" name="I0" value="[4 0.3 -0.2 0.3 5 0.1 -0.2 0.1 6]"/>
  <block type="Constant" name="Idot" value="[0.2 0.01 0 0.01 0.3 -0.02 0 -0.02 0.1]"/>
  <block type="Clock" name="t"/>
  <block type="Product" name="t_Idot" ops="**"/>
  <block type="Sum" name="I" signs="++"/>
  <block type="SixDofEcef" name="grow" f="0" omega="0" rates="[0.4 -0.3 0.8]"
         euler="[0.1 0.2 0.3]"/>
  <block type="Outport" name="pitch_q"/>
  <block type="Outport" name="pitch_euler"/>
  <block type="Outport" name="grow_w"/>
  <block type="Outport" name="grow_dcm"/>
  <block type="Outport" name="grow_I"/>
  <line from="zero" to="pitch:1"/>
  <line from="zero" to="pitch:2"/>
  <line from="Idot" to="t_Idot:1"/>
  <line from="t" to="t_Idot:2"/>
  <line from="I0" to="I:1"/>
  <line from="t_Idot" to="I:2"/>
  <line from="zero" to="grow:1"/>
  <line from="zero" to="grow:2"/>
  <line from="mass" to="grow:3"/>
  <line from="mdot" to="grow:4"/>
  <line from="I" to="grow:5"/>
  <line from="Idot" to="grow:6"/>
  <line from="pitch:7" to="pitch_q"/>
  <line from="pitch:3" to="pitch_euler"/>
  <line from="grow:12" to="grow_w"/>
  <line from="grow:8" to="grow_dcm"/>
  <line from="I" to="grow_I"/>
</diagram>
