<?xml version="1.0" encoding="UTF-8"?>
<!--
  NASA's check case Atmos_01 (dropped sphere, NASA/TM-2015-218675), SIM
  05's ECEF positions in feet as the input r (env_nasa.in.csv, one row
  of nasa/atmos01_sim05.csv per second): geodetic coordinates on WGS-84
  in feet, in degrees, and the magnitude of the J2 gravitation with the
  check cases' constants, against the same rows' latitude_deg,
  longitude_deg, altitudeMsl_ft and localGravity_ft_s2; and the point
  mass's |g| against mu/|r|^2.
-->
<diagram name="env_nasa">
  <solver method="rk4" step="1" stop="300"/>
  <param name="a_ft" value="20925646.3255" tunable="false"/>
  <param name="mu_ft" value="1.4076441757e16" tunable="false"/>
  <block type="Inport" name="r" width="3"/>
  <block type="EcefToGeodetic" name="e2g" a="a_ft" f="1/298.257223563"/>
  <block type="Gain" name="deg" k="[180/pi 180/pi 1]"/>
  <block type="Demux" name="lla" outputs="3"/>
  <block type="Gravity" name="grav" mu="mu_ft" j2="1.08262982e-3" a="a_ft"/>
  <block type="Gravity" name="grav_sph" model="spherical" mu="mu_ft"/>
  <block type="Fcn" name="gmag" expr="sqrt(u[1]^2 + u[2]^2 + u[3]^2)"/>
  <block type="Fcn" name="gmag_sph" expr="sqrt(u[1]^2 + u[2]^2 + u[3]^2)"/>
  <block type="Outport" name="latitude_deg"/>
  <block type="Outport" name="longitude_deg"/>
  <block type="Outport" name="altitudeMsl_ft"/>
  <block type="Outport" name="localGravity_ft_s2"/>
  <block type="Outport" name="g_sph"/>
  <line from="r" to="e2g"/>
  <line from="e2g" to="deg"/>
  <line from="deg" to="lla"/>
  <line from="lla:1" to="latitude_deg"/>
  <line from="lla:2" to="longitude_deg"/>
  <line from="lla:3" to="altitudeMsl_ft"/>
  <line from="r" to="grav"/>
  <line from="r" to="grav_sph"/>
  <line from="grav" to="gmag"/>
  <line from="grav_sph" to="gmag_sph"/>
  <line from="gmag" to="localGravity_ft_s2"/>
  <line from="gmag_sph" to="g_sph"/>
</diagram>
