<?xml version="1.0" encoding="UTF-8"?>
<!--
  A constant body force on a body that does not turn, in both 6DoF
  blocks: the trajectory is x0 + v0 t + a t^2/2 with a = C_eb F/m.  For
  SixDofEcef the earth is a sphere that does not turn (f = 0, omega = 0),
  so ECI, ECEF and the closed form coincide; the test computes x0 and v0
  from the latitude, longitude, height and NED velocity itself.
  'spun' starts on a turning WGS-84 earth at a Greenwich angle of 0.5 rad,
  with rates stated relative to the earth: at t = 0 its outputs must give
  back its initial conditions.  'nav' starts with rates relative to the
  local NED frame (ratesframe="ned"): its rates relative to the earth are
  those plus the transport rate of its velocity over the ellipsoid, which
  the test computes from the WGS-84 radii of curvature itself.
-->
<diagram name="const_force">
  <solver method="rk4" step="0.01" stop="100"/>
  <block type="Constant" name="F" value="[2 -1 0.5]"/>
  <block type="Constant" name="M" value="[0 0 0]"/>
  <block type="Constant" name="mass" value="2"/>
  <block type="Constant" name="mdot" value="0"/>
  <block type="Constant" name="inertia" value="[1 2 3]"/>
  <block type="Constant" name="inertia_rate" value="[0 0 0]"/>
  <block type="SixDofBody" name="flat" mass="2" inertia="[1 2 3]"
         position="[1 2 3]" velocity="[10 -5 2]" euler="[0.3 0.2 0.1]"/>
  <block type="SixDofEcef" name="round" a="6.4e6" f="0" omega="0"
         latitude="0.7" longitude="-1.2" altitude="1000"
         velocity="[30 -20 5]" euler="[0.3 0.2 0.1]"/>
  <block type="SixDofEcef" name="spun" gst0="0.5" latitude="-0.9"
         longitude="2.5" altitude="12000" velocity="[100 -50 20]"
         euler="[-0.4 0.6 -2.8]" rates="[0.05 -0.02 0.1]" ratesframe="earth"/>
  <block type="SixDofEcef" name="nav" latitude="0.63" longitude="-1.32"
         altitude="3000" velocity="[180 -140 12]" euler="[0.1 0.05 2.4]"
         rates="[0.01 0.02 -0.03]" ratesframe="ned"/>
  <block type="Outport" name="nav_wbe"/>
  <block type="Outport" name="nav_cbn"/>
  <block type="Outport" name="spun_lla"/>
  <block type="Outport" name="spun_vned"/>
  <block type="Outport" name="spun_euler"/>
  <block type="Outport" name="spun_wbe"/>
  <block type="Outport" name="flat_x"/>
  <block type="Outport" name="flat_v"/>
  <block type="Outport" name="flat_dcm"/>
  <block type="Outport" name="flat_ab"/>
  <block type="Outport" name="round_x"/>
  <block type="Outport" name="round_v"/>
  <block type="Outport" name="round_dcm"/>
  <block type="Outport" name="round_ab"/>
  <line from="F" to="flat:1"/>
  <line from="M" to="flat:2"/>
  <line from="F" to="round:1"/>
  <line from="M" to="round:2"/>
  <line from="mass" to="round:3"/>
  <line from="mdot" to="round:4"/>
  <line from="inertia" to="round:5"/>
  <line from="inertia_rate" to="round:6"/>
  <line from="F" to="spun:1"/>
  <line from="M" to="spun:2"/>
  <line from="mass" to="spun:3"/>
  <line from="mdot" to="spun:4"/>
  <line from="inertia" to="spun:5"/>
  <line from="inertia_rate" to="spun:6"/>
  <line from="F" to="nav:1"/>
  <line from="M" to="nav:2"/>
  <line from="mass" to="nav:3"/>
  <line from="mdot" to="nav:4"/>
  <line from="inertia" to="nav:5"/>
  <line from="inertia_rate" to="nav:6"/>
  <line from="nav:13" to="nav_wbe"/>
  <line from="nav:10" to="nav_cbn"/>
  <line from="spun:5" to="spun_lla"/>
  <line from="spun:6" to="spun_vned"/>
  <line from="spun:7" to="spun_euler"/>
  <line from="spun:13" to="spun_wbe"/>
  <line from="flat:1" to="flat_x"/>
  <line from="flat:2" to="flat_v"/>
  <line from="flat:4" to="flat_dcm"/>
  <line from="flat:9" to="flat_ab"/>
  <line from="round:3" to="round_x"/>
  <line from="round:4" to="round_v"/>
  <line from="round:8" to="round_dcm"/>
  <line from="round:16" to="round_ab"/>
</diagram>
