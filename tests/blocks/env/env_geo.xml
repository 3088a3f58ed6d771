<?xml version="1.0" encoding="UTF-8"?>
<!--
  The ellipsoid and gravitation blocks over inputs read from
  env_geo.in.csv (make_refs.py): lla sweeps latitude (poles and
  equator included), longitude and height (-5 km to geostationary) on
  WGS-84 and on a sphere; r is a set of ECEF points (on the axis, in
  the equatorial plane, 1 mm off the axis, and scattered from 6300 km to
  42 000 km from the centre) for EcefToGeodetic and Gravity.  lla_rt is
  the round trip of lla.  One row per second, held.
-->
<diagram name="env_geo">
  <solver method="rk4" step="1" stop="359"/>
  <block type="Inport" name="lla" width="3"/>
  <block type="Inport" name="r" width="3"/>
  <block type="GeodeticToEcef" name="g2e"/>
  <block type="EcefToGeodetic" name="rt"/>
  <block type="EcefToGeodetic" name="e2g"/>
  <block type="GeodeticToEcef" name="g2e_sph" a="6371000" f="0"/>
  <block type="EcefToGeodetic" name="e2g_sph" a="6371000" f="0"/>
  <block type="Gravity" name="grav"/>
  <block type="Gravity" name="grav_sph" model="spherical"/>
  <block type="Outport" name="r_lla"/>
  <block type="Outport" name="lla_rt"/>
  <block type="Outport" name="lla_r"/>
  <block type="Outport" name="r_sph"/>
  <block type="Outport" name="lla_sph"/>
  <block type="Outport" name="g_j2"/>
  <block type="Outport" name="g_sph"/>
  <line from="lla" to="g2e"/>
  <line from="g2e" to="rt"/>
  <line from="r" to="e2g"/>
  <line from="lla" to="g2e_sph"/>
  <line from="r" to="e2g_sph"/>
  <line from="r" to="grav"/>
  <line from="r" to="grav_sph"/>
  <line from="g2e" to="r_lla"/>
  <line from="rt" to="lla_rt"/>
  <line from="e2g" to="lla_r"/>
  <line from="g2e_sph" to="r_sph"/>
  <line from="e2g_sph" to="lla_sph"/>
  <line from="grav" to="g_j2"/>
  <line from="grav_sph" to="g_sph"/>
</diagram>
