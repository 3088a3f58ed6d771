<?xml version="1.0" encoding="UTF-8"?>
<!--
  NASA 6DoF check case Atmos_02_TumblingBrickNoDamping: a brick tumbling free of torque; the rotational equations.

  From NASA/TM-2015-218675, "Check-Cases for Verification of
  6-Degree-of-Freedom Flight Vehicle Simulations" (Jackson et al.):
  WGS-84 rotating earth, J2 gravitation, US Standard Atmosphere 1976,
  English units, start at latitude 0, longitude 0, 30 000 ft, at rest
  relative to the earth, body axes along the local NED axes.
  Vehicle: m = 0.155404754 slug, Ixx, Iyy, Izz = 0.001894220, 0.006211019, 0.007194665 slug ft^2, S = 0.22222 ft^2, b = 0.33333 ft, c = 0.66667 ft (brick_*.dml).
  Every Outport is named after the NASA column it reproduces (vector
  ports: X, Y, Z or roll, pitch, yaw in order); tests/nasa compares
  them with SIM 05 (docs/nasa-checkcases.md has the table).
-->
<diagram name="atmos_02">
  <solver method="rk4" step="0.01" stop="30"/>
  <param name="deg" value="pi/180" tunable="false"/>
  <param name="mass" value="0.155404754" tunable="false"/>
  <param name="S" value="0.22222" tunable="false"/>
  <param name="CD" value="0" tunable="false"/>
  <param name="a_ft" value="6378137/0.3048" tunable="false"/>
  <param name="f_wgs84" value="1/298.257223563" tunable="false"/>
  <param name="omega_e" value="7.292115e-5" tunable="false"/>
  <param name="mu" value="3.986004418e14/0.3048^3" tunable="false"/>
  <param name="J2" value="1.08262982e-3" tunable="false"/>
  <block type="SixDofEcef" name="eom" a="a_ft" f="f_wgs84" omega="omega_e"
         altitude="30000" rates="[10 20 30]*deg"/>
  <block type="Constant" name="m" value="mass"/>
  <block type="Constant" name="mdot" value="0"/>
  <block type="Constant" name="inertia"
         value="[0.001894220 0.006211019 0.007194665]"/>
  <block type="Constant" name="inertia_rate" value="[0 0 0]"/>
  <block type="Gravity" name="gravity" mu="mu" j2="J2" a="a_ft"/>
  <block type="MatrixMultiply" name="gravity_body"/>
  <block type="Gain" name="weight" k="mass"/>
  <block type="Selector" name="height" indices="3"/>
  <block type="Atmosphere" name="atmosphere" units="english"/>
  <block type="Constant" name="wind" value="[0 0 0]"/>
  <block type="AirData" name="air"/>
  <block type="Product" name="rho_V_v" ops="***"/>
  <block type="Gain" name="drag" k="-0.5*S*CD"/>
  <block type="Sum" name="forces" signs="++"/>
  <block type="Constant" name="moments" value="[0 0 0]"/>
  <block type="Selector" name="latitude" indices="1"/>
  <block type="Selector" name="longitude" indices="2"/>
  <block type="Gain" name="latitude_in_deg" k="1/deg"/>
  <block type="Gain" name="longitude_in_deg" k="1/deg"/>
  <block type="Fcn" name="gravity_norm" expr="sqrt(u[1]^2 + u[2]^2 + u[3]^2)"/>
  <block type="Gain" name="euler_in_deg" k="1/deg"/>
  <block type="Gain" name="rates_in_deg" k="1/deg"/>
  <block type="Selector" name="v_down" indices="3"/>
  <block type="Gain" name="climb_ft_min" k="-60"/>
  <block type="Gain" name="airspeed_knots" k="3600/6076.115485564304"/>
  <block type="Outport" name="eiPosition_ft"/>
  <block type="Outport" name="gePosition_ft"/>
  <block type="Outport" name="eiVelocity_ft_s"/>
  <block type="Outport" name="feVelocity_ft_s"/>
  <block type="Outport" name="altitudeMsl_ft"/>
  <block type="Outport" name="longitude_deg"/>
  <block type="Outport" name="latitude_deg"/>
  <block type="Outport" name="localGravity_ft_s2"/>
  <block type="Outport" name="eulerAngle_deg"/>
  <block type="Outport" name="bodyAngularRateWrtEi_deg_s"/>
  <block type="Outport" name="altitudeRateWrtMsl_ft_min"/>
  <block type="Outport" name="speedOfSound_ft_s"/>
  <block type="Outport" name="airDensity_slug_ft3"/>
  <block type="Outport" name="ambientPressure_lbf_ft2"/>
  <block type="Outport" name="ambientTemperature_dgR"/>
  <block type="Outport" name="aero_bodyForce_lbf"/>
  <block type="Outport" name="aero_bodyMoment_ftlbf"/>
  <block type="Outport" name="mach"/>
  <block type="Outport" name="dynamicPressure_lbf_ft2"/>
  <block type="Outport" name="trueAirspeed_nmi_h"/>
  <line from="forces" to="eom:1"/>
  <line from="moments" to="eom:2"/>
  <line from="m" to="eom:3"/>
  <line from="mdot" to="eom:4"/>
  <line from="inertia" to="eom:5"/>
  <line from="inertia_rate" to="eom:6"/>
  <line from="eom:3" to="gravity"/>
  <line from="eom:8" to="gravity_body:1"/>
  <line from="gravity" to="gravity_body:2"/>
  <line from="gravity_body" to="weight"/>
  <line from="eom:5" to="height"/>
  <line from="height" to="atmosphere"/>
  <line from="eom:11" to="air:1"/>
  <line from="eom:10" to="air:2"/>
  <line from="wind" to="air:3"/>
  <line from="atmosphere:3" to="air:4"/>
  <line from="atmosphere:4" to="air:5"/>
  <line from="atmosphere:3" to="rho_V_v:1"/>
  <line from="air:2" to="rho_V_v:2"/>
  <line from="air:1" to="rho_V_v:3"/>
  <line from="rho_V_v" to="drag"/>
  <line from="weight" to="forces:1"/>
  <line from="drag" to="forces:2"/>
  <line from="eom:5" to="latitude"/>
  <line from="eom:5" to="longitude"/>
  <line from="latitude" to="latitude_in_deg"/>
  <line from="longitude" to="longitude_in_deg"/>
  <line from="gravity" to="gravity_norm"/>
  <line from="eom:7" to="euler_in_deg"/>
  <line from="eom:12" to="rates_in_deg"/>
  <line from="eom:6" to="v_down"/>
  <line from="v_down" to="climb_ft_min"/>
  <line from="air:2" to="airspeed_knots"/>
  <line from="eom:3" to="eiPosition_ft"/>
  <line from="eom:1" to="gePosition_ft"/>
  <line from="eom:4" to="eiVelocity_ft_s"/>
  <line from="eom:6" to="feVelocity_ft_s"/>
  <line from="height" to="altitudeMsl_ft"/>
  <line from="longitude_in_deg" to="longitude_deg"/>
  <line from="latitude_in_deg" to="latitude_deg"/>
  <line from="gravity_norm" to="localGravity_ft_s2"/>
  <line from="euler_in_deg" to="eulerAngle_deg"/>
  <line from="rates_in_deg" to="bodyAngularRateWrtEi_deg_s"/>
  <line from="climb_ft_min" to="altitudeRateWrtMsl_ft_min"/>
  <line from="atmosphere:4" to="speedOfSound_ft_s"/>
  <line from="atmosphere:3" to="airDensity_slug_ft3"/>
  <line from="atmosphere:2" to="ambientPressure_lbf_ft2"/>
  <line from="atmosphere:1" to="ambientTemperature_dgR"/>
  <line from="drag" to="aero_bodyForce_lbf"/>
  <line from="moments" to="aero_bodyMoment_ftlbf"/>
  <line from="air:6" to="mach"/>
  <line from="air:5" to="dynamicPressure_lbf_ft2"/>
  <line from="airspeed_knots" to="trueAirspeed_nmi_h"/>
</diagram>
