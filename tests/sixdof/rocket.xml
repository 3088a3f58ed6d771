<?xml version="1.0" encoding="UTF-8"?>
<!--
  Two checks with closed forms of what SixDofEcef adds to a rigid body.
  'rocket': mass leaves at a constant rate (dm/dt = -0.5) with velocity
  vre = [-2000 0 0] relative to the body, no other force, no gravity, on
  a sphere that does not turn: along the body x axis the velocity grows
  by vre_x ln(m/m0) (Tsiolkovsky) and the distance is
  (m0/mdot)(u ln u - u + 1) vre_x with u = m/m0.
  'frozen': the flat SixDofBody under a constant force inside an enabled
  subsystem, enabled until t = 5 s: its states follow the closed form
  until then and hold after (the seed's freeze from an instructor
  station).
-->
<diagram name="rocket">
  <solver method="rk4" step="0.01" stop="100"/>
  <block type="Constant" name="zero" value="[0 0 0]"/>
  <block type="Constant" name="m0" value="100"/>
  <block type="Constant" name="mdot" value="-0.5"/>
  <block type="Clock" name="t"/>
  <block type="Product" name="burnt" ops="**"/>
  <block type="Sum" name="mass" signs="++"/>
  <block type="Constant" name="inertia" value="[10 20 30]"/>
  <block type="SixDofEcef" name="rocket" a="6.4e6" f="0" omega="0"
         latitude="0.3" longitude="0.4" altitude="100" euler="[0.5 -0.2 1]"
         vre="[-2000 0 0]"/>
  <block type="Step" name="freeze" time="5" before="1" after="0"/>
  <subsystem name="ship">
    <block type="EnablePort" name="run"/>
    <block type="Constant" name="F" value="[3 0 -1]"/>
    <block type="Constant" name="M" value="[0 0 0]"/>
    <block type="SixDofBody" name="eom" mass="1.5" inertia="[1 1 1]"
           velocity="[2 1 0]"/>
    <block type="Outport" name="x" port="1"/>
    <line from="F" to="eom:1"/>
    <line from="M" to="eom:2"/>
    <line from="eom:1" to="x"/>
  </subsystem>
  <block type="Outport" name="rocket_vb"/>
  <block type="Outport" name="rocket_x"/>
  <block type="Outport" name="rocket_x0"/>
  <block type="Outport" name="rocket_dcm"/>
  <block type="Outport" name="rocket_ab"/>
  <block type="Outport" name="rocket_m"/>
  <block type="Outport" name="frozen_x"/>
  <line from="mdot" to="burnt:1"/>
  <line from="t" to="burnt:2"/>
  <line from="m0" to="mass:1"/>
  <line from="burnt" to="mass:2"/>
  <line from="zero" to="rocket:1"/>
  <line from="zero" to="rocket:2"/>
  <line from="mass" to="rocket:3"/>
  <line from="mdot" to="rocket:4"/>
  <line from="inertia" to="rocket:5"/>
  <line from="zero" to="rocket:6"/>
  <line from="rocket:11" to="rocket_vb"/>
  <line from="rocket:3" to="rocket_x"/>
  <line from="rocket:1" to="rocket_x0"/>
  <line from="rocket:8" to="rocket_dcm"/>
  <line from="rocket:16" to="rocket_ab"/>
  <line from="mass" to="rocket_m"/>
  <line from="freeze" to="ship:1"/>
  <line from="ship:1" to="frozen_x"/>
</diagram>
