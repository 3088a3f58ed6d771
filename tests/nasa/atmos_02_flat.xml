<?xml version="1.0" encoding="UTF-8"?>
<!--
  NASA check case 2 (Atmos_02_TumblingBrickNoDamping, NASA/TM-2015-218675)
  on the flat-earth SixDofBody: the brick tumbling free of torque from
  inertial body rates of 10, 20 and 30 deg/s, body axes along the earth
  axes at t = 0.  The flat earth is inertial, so the body rates must match
  NASA's; the Euler angles are relative to the flat earth's axes, which
  stay put while NASA's local NED axes turn with the earth, by
  omega_E 30 s = 0.1253 deg by the end (atmos_02_flat.tol).
-->
<diagram name="atmos_02_flat">
  <solver method="rk4" step="0.01" stop="30"/>
  <param name="deg" value="pi/180" tunable="false"/>
  <block type="Constant" name="forces" value="[0 0 0]"/>
  <block type="Constant" name="moments" value="[0 0 0]"/>
  <block type="SixDofBody" name="eom" mass="0.155404754"
         inertia="[0.001894220 0.006211019 0.007194665]"
         rates="[10 20 30]*deg"/>
  <block type="Gain" name="euler_in_deg" k="1/deg"/>
  <block type="Gain" name="rates_in_deg" k="1/deg"/>
  <block type="Outport" name="eulerAngle_deg"/>
  <block type="Outport" name="bodyAngularRateWrtEi_deg_s"/>
  <line from="forces" to="eom:1"/>
  <line from="moments" to="eom:2"/>
  <line from="eom:3" to="euler_in_deg"/>
  <line from="eom:6" to="rates_in_deg"/>
  <line from="euler_in_deg" to="eulerAngle_deg"/>
  <line from="rates_in_deg" to="bodyAngularRateWrtEi_deg_s"/>
</diagram>
