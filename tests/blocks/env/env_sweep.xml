<?xml version="1.0" encoding="UTF-8"?>
<!--
  Every block of the family on every backend (batch, MPI, CUDA), driven
  by sources: attitude angles from Sines and a Ramp (pitch to +-80
  degrees), a geodetic position whose height a tunable gain scales (the
  batch test sweeps hscale), the velocity that MatrixMultiply turns into
  body axes for AirData.  The ellipsoid's a is a tunable parameter (a
  coefficient the backends read from the parameters), and an Integrator
  gives the model a state to step.
-->
<diagram name="env_sweep">
  <solver method="rk4" step="0.01" stop="4"/>
  <param name="hscale" value="1"/>
  <param name="re" value="6378137"/>
  <block type="Sine" name="phi" amplitude="0.8" frequency="1.3"/>
  <block type="Sine" name="theta" amplitude="1.4" frequency="0.7" phase="0.3"/>
  <block type="Ramp" name="psi" slope="0.9" initial="-3"/>
  <block type="Mux" name="e" inputs="3"/>
  <block type="EulerToDcm" name="e2c"/>
  <block type="DcmToEuler" name="c2e"/>
  <block type="EulerToQuat" name="e2q"/>
  <block type="QuatToDcm" name="q2c"/>
  <block type="QuatToEuler" name="q2e"/>
  <block type="Sine" name="vn" amplitude="30" frequency="0.5" bias="200"/>
  <block type="Constant" name="ve_vd" value="[12 -4]"/>
  <block type="Mux" name="v_ned"/>
  <block type="MatrixMultiply" name="v_b"/>
  <block type="MatrixMultiply" name="v_back" transpose="yes"/>
  <block type="Sine" name="lat" amplitude="1.5" frequency="0.4"/>
  <block type="Ramp" name="lon" slope="0.5" initial="-3"/>
  <block type="Ramp" name="h0" slope="20000" initial="-1000"/>
  <block type="Gain" name="h" k="hscale"/>
  <block type="Mux" name="lla" inputs="3"/>
  <block type="GeodeticToEcef" name="g2e" a="re"/>
  <block type="EcefToGeodetic" name="e2g" a="re"/>
  <block type="Gravity" name="grav"/>
  <block type="Gravity" name="grav_sph" model="spherical"/>
  <block type="Atmosphere" name="atm"/>
  <block type="Gain" name="h_ft" k="1/0.3048"/>
  <block type="Atmosphere" name="atm_en" units="english"/>
  <block type="Constant" name="wind" value="[5 -3 1]"/>
  <block type="AirData" name="air"/>
  <block type="Sum" name="sum" signs="+++"/>
  <block type="Integrator" name="integral"/>
  <block type="Outport" name="C"/>
  <block type="Outport" name="eul"/>
  <block type="Outport" name="q"/>
  <block type="Outport" name="C2"/>
  <block type="Outport" name="eul2"/>
  <block type="Outport" name="vb"/>
  <block type="Outport" name="vned"/>
  <block type="Outport" name="r"/>
  <block type="Outport" name="lla2"/>
  <block type="Outport" name="g"/>
  <block type="Outport" name="g_sph"/>
  <block type="Outport" name="T"/>
  <block type="Outport" name="p"/>
  <block type="Outport" name="p_en"/>
  <block type="Outport" name="v_air"/>
  <block type="Outport" name="V"/>
  <block type="Outport" name="alpha"/>
  <block type="Outport" name="beta"/>
  <block type="Outport" name="qbar"/>
  <block type="Outport" name="mach"/>
  <block type="Outport" name="y_int"/>
  <line from="phi" to="e:1"/>
  <line from="theta" to="e:2"/>
  <line from="psi" to="e:3"/>
  <line from="e" to="e2c"/>
  <line from="e2c" to="c2e"/>
  <line from="e" to="e2q"/>
  <line from="e2q" to="q2c"/>
  <line from="e2q" to="q2e"/>
  <line from="vn" to="v_ned:1"/>
  <line from="ve_vd" to="v_ned:2"/>
  <line from="q2c" to="v_b:1"/>
  <line from="v_ned" to="v_b:2"/>
  <line from="e2c" to="v_back:1"/>
  <line from="v_b" to="v_back:2"/>
  <line from="lat" to="lla:1"/>
  <line from="lon" to="lla:2"/>
  <line from="h0" to="h"/>
  <line from="h" to="lla:3"/>
  <line from="lla" to="g2e"/>
  <line from="g2e" to="e2g"/>
  <line from="g2e" to="grav"/>
  <line from="g2e" to="grav_sph"/>
  <line from="h" to="atm"/>
  <line from="h" to="h_ft"/>
  <line from="h_ft" to="atm_en"/>
  <line from="v_b" to="air:1"/>
  <line from="e2c" to="air:2"/>
  <line from="wind" to="air:3"/>
  <line from="atm:3" to="air:4"/>
  <line from="atm:4" to="air:5"/>
  <line from="air:6" to="sum:1"/>
  <line from="atm:1" to="sum:2"/>
  <line from="air:5" to="sum:3"/>
  <line from="sum" to="integral"/>
  <line from="e2c" to="C"/>
  <line from="c2e" to="eul"/>
  <line from="e2q" to="q"/>
  <line from="q2c" to="C2"/>
  <line from="q2e" to="eul2"/>
  <line from="v_b" to="vb"/>
  <line from="v_back" to="vned"/>
  <line from="g2e" to="r"/>
  <line from="e2g" to="lla2"/>
  <line from="grav" to="g"/>
  <line from="grav_sph" to="g_sph"/>
  <line from="atm:1" to="T"/>
  <line from="atm:2" to="p"/>
  <line from="atm_en:2" to="p_en"/>
  <line from="air:1" to="v_air"/>
  <line from="air:2" to="V"/>
  <line from="air:3" to="alpha"/>
  <line from="air:4" to="beta"/>
  <line from="air:5" to="qbar"/>
  <line from="air:6" to="mach"/>
  <line from="integral" to="y_int"/>
</diagram>
