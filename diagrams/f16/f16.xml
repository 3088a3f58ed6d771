<?xml version="1.0" encoding="UTF-8"?>
<!--
  NASA's F-16 (its DAVE-ML package, AIAA S-119) on a rotating WGS-84
  earth: the vehicle of NASA's 6DoF check cases 11 and 13.1 to 13.3
  (NASA/TM-2015-218675, Jackson et al.).

  The five .dml files beside this diagram are NASA's, unmodified
  (diagrams/f16/README.md says where they come from).  They are wired as
  NASA's README for the package describes: aerodynamic coefficients
  (F16_aero) from the air data and the control surfaces, turned into
  forces with q S and moments with q S b, q S c and moved from the moment
  reference point to the centre of mass (F16_inertia's offset); thrust
  (F16_prop) along body x through the centre of mass; mass and inertia
  (F16_inertia) at the centre of mass cg; the control law of F16_control
  (stability augmentation and the altitude, airspeed and course
  autopilot) or, with gnc = 1, the circling guidance of F16_gnc; J2
  gravitation, the US 1976 atmosphere, still air.  English units
  (ft, slug, lbf, s); the DAVE-ML models take degrees, SixDofEcef radians.

  Everything a flight needs is a tunable parameter, so a new case is a
  parameter file and a trim specification, not a new diagram
  (diagrams/f16/cases/, docs/f16.md):
  - initial position lat0, lon0 (deg), h0 (ft above the ellipsoid),
    velocity vned0 (ft/s, relative to the earth, local NED), attitude
    phi0, theta0, psi0 (deg), body rates rates0 (deg/s, relative to the
    local NED frame);
  - the trim inputs of the control law throttleTrim, longStkTrim, and the
    centre of mass cg (% MAC);
  - the modes sasOn, apOn (0 or 1), gnc (0: F16_control, 1: F16_gnc) and
    circlePole (F16_gnc's circle: 1 the north pole, 0 the equator at the
    date line);
  - the autopilot's commands, each a value and a step at a time:
    altitude altCmd0 (ft) + altStep from altStepTime, equivalent airspeed
    keasCmd0 (kt) + keasStep from keasStepTime, course courseCmd0 (deg)
    + courseStep from courseStepTime, and the lateral deviation latOffset
    (ft, F16_control only).
  The pilot's stick, pedal and throttle are root inputs (0 unless an
  input file gives them: option input).

  The Outports named like NASA's columns reproduce them (vector ports:
  X, Y, Z or roll, pitch, yaw); tests/f16 compares them with SIM 05.
  nedAcceleration and angularAcceleration are what a trim makes vanish.
-->
<diagram name="f16">
  <solver method="rk4" step="0.01" stop="180"/>
  <param name="deg" value="pi/180" tunable="false"/>
  <param name="a_ft" value="6378137/0.3048" tunable="false"/>
  <param name="f_wgs84" value="1/298.257223563" tunable="false"/>
  <param name="omega_e" value="7.292115e-5" tunable="false"/>
  <param name="mu" value="3.986004418e14/0.3048^3" tunable="false"/>
  <param name="J2" value="1.08262982e-3" tunable="false"/>
  <!-- sea-level density of the 1976 atmosphere (slug/ft^3), for the
       equivalent airspeed; knots per ft/s -->
  <param name="rho0" value="0.0023768924" tunable="false"/>
  <param name="kt" value="3600/6076.115485564304" tunable="false"/>
  <!-- the flight: NASA's case-11 start, a trim fills in theta0 and the
       trim inputs (diagrams/f16/cases/) -->
  <param name="lat0" value="36.01916667"/>
  <param name="lon0" value="-75.67444444"/>
  <param name="h0" value="10013"/>
  <param name="vned0" value="[400 400 0]"/>
  <param name="phi0" value="0"/>
  <param name="theta0" value="2.653813535191715"/>
  <param name="psi0" value="45"/>
  <param name="rates0" value="[0 0 0]"/>
  <param name="cg" value="25"/>
  <param name="throttleTrim" value="0.1390191130965607"/>
  <param name="longStkTrim" value="0.1296382327486013"/>
  <param name="sasOn" value="0"/>
  <param name="apOn" value="0"/>
  <param name="gnc" value="0"/>
  <param name="circlePole" value="1"/>
  <param name="altCmd0" value="10013"/>
  <param name="altStep" value="0"/>
  <param name="altStepTime" value="0"/>
  <param name="keasCmd0" value="287.8088596053291"/>
  <param name="keasStep" value="0"/>
  <param name="keasStepTime" value="0"/>
  <param name="courseCmd0" value="45"/>
  <param name="courseStep" value="0"/>
  <param name="courseStepTime" value="0"/>
  <param name="latOffset" value="0"/>

  <!-- the equations of motion and the environment -->
  <block type="SixDofEcef" name="eom" a="a_ft" f="f_wgs84" omega="omega_e"
         latitude="lat0*deg" longitude="lon0*deg" altitude="h0" velocity="vned0"
         euler="[phi0 theta0 psi0]*deg" rates="rates0*deg" ratesframe="ned"/>
  <block type="Gravity" name="gravity" mu="mu" j2="J2" a="a_ft"/>
  <block type="MatrixMultiply" name="gravity_body"/>
  <block type="Product" name="weight" ops="**"/>
  <block type="Selector" name="latitude" indices="1"/>
  <block type="Selector" name="longitude" indices="2"/>
  <block type="Selector" name="height" indices="3"/>
  <block type="Atmosphere" name="atmosphere" units="english"/>
  <block type="Constant" name="wind" value="[0 0 0]"/>
  <block type="AirData" name="air"/>

  <!-- what the DAVE-ML models read: degrees, rad/s, knots -->
  <block type="Gain" name="alpha_deg" k="1/deg"/>
  <block type="Gain" name="beta_deg" k="1/deg"/>
  <block type="Gain" name="euler_deg" k="1/deg"/>
  <block type="Demux" name="attitude" outputs="3"/>
  <block type="Demux" name="rates" outputs="3"/>
  <block type="Gain" name="latitude_in_deg" k="1/deg"/>
  <block type="Gain" name="longitude_in_deg" k="1/deg"/>
  <block type="Mux" name="keas_in" inputs="2"/>
  <block type="Fcn" name="keas" expr="u[1]*sqrt(u[2]/rho0)*kt"/>

  <!-- the pilot (root inputs), the modes and the commands -->
  <block type="Inport" name="pilotControl_throttle"/>
  <block type="Inport" name="pilotControl_long"/>
  <block type="Inport" name="pilotControl_lat"/>
  <block type="Inport" name="pilotControl_yaw"/>
  <block type="Constant" name="sas_on" value="sasOn"/>
  <block type="Constant" name="ap_on" value="apOn"/>
  <block type="Constant" name="circle_pole" value="circlePole"/>
  <block type="Step" name="alt_cmd" time="altStepTime" before="altCmd0"
         after="altCmd0 + altStep"/>
  <block type="Step" name="keas_cmd" time="keasStepTime" before="keasCmd0"
         after="keasCmd0 + keasStep"/>
  <block type="Step" name="course_cmd" time="courseStepTime" before="courseCmd0"
         after="courseCmd0 + courseStep"/>
  <block type="Constant" name="lat_offset" value="latOffset"/>
  <block type="Constant" name="throttle_trim" value="throttleTrim"/>
  <block type="Constant" name="long_stk_trim" value="longStkTrim"/>

  <!-- NASA's models -->
  <block type="DaveML" name="aero" file="F16_aero.dml" partition="1"/>
  <block type="DaveML" name="prop" file="F16_prop.dml" partition="1"/>
  <block type="DaveML" name="inertia" file="F16_inertia.dml"/>
  <block type="DaveML" name="control" file="F16_control.dml"/>
  <block type="DaveML" name="guidance" file="F16_gnc.dml"/>
  <block type="Constant" name="cg_pct_mac" value="cg"/>

  <!-- el, ail, rdr (deg), PLA (%) from F16_control, or F16_gnc -->
  <block type="Mux" name="control_out" inputs="4"/>
  <block type="Mux" name="guidance_out" inputs="4"/>
  <block type="Constant" name="use_gnc" value="gnc"/>
  <block type="Switch" name="law" threshold="0.5"/>
  <block type="Demux" name="surfaces" outputs="4"/>

  <!-- aerodynamic force and moment: q S C, about the moment reference
       point, then about the centre of mass: M_cg = M_mrc + r x F with
       r = MRC - CG = -bodyPositionOfCmWrtMrc -->
  <block type="Product" name="qbar_s" ops="**"/>
  <block type="Mux" name="force_coefs" inputs="3"/>
  <block type="Product" name="aero_force" ops="**"/>
  <block type="Mux" name="moment_coefs" inputs="3"/>
  <block type="Mux" name="moment_arms" inputs="3"/>
  <block type="Product" name="aero_moment_mrc" ops="***"/>
  <block type="Mux" name="transfer_in" inputs="4"/>
  <block type="Fcn" name="transfer_l" expr="-(u[2]*u[6] - u[3]*u[5])"/>
  <block type="Fcn" name="transfer_m" expr="-(u[3]*u[4] - u[1]*u[6])"/>
  <block type="Fcn" name="transfer_n" expr="-(u[1]*u[5] - u[2]*u[4])"/>
  <block type="Mux" name="transfer" inputs="3"/>
  <block type="Sum" name="aero_moment" signs="++"/>

  <!-- thrust: body x, through the centre of mass -->
  <block type="Mux" name="thrust" inputs="3"/>
  <block type="Mux" name="thrust_moment" inputs="3"/>
  <block type="Sum" name="forces" signs="+++"/>
  <block type="Sum" name="moments" signs="++"/>

  <!-- mass properties: the inertia tensor from the moments and products
       of inertia, [Ixx -Ixy -Izx; -Ixy Iyy -Iyz; -Izx -Iyz Izz] -->
  <block type="UnaryMinus" name="minus_ixy"/>
  <block type="UnaryMinus" name="minus_iyz"/>
  <block type="UnaryMinus" name="minus_izx"/>
  <block type="Mux" name="inertia_tensor" inputs="9"/>
  <block type="Constant" name="mass_rate" value="0"/>
  <block type="Constant" name="inertia_rate" value="[0 0 0]"/>

  <!-- the acceleration relative to the earth in local NED axes, what a
       trim zeroes: the inertial acceleration in NED, less the
       centripetal term of the earth's turning, the Coriolis term and the
       transport terms of flight over the ellipsoid (N, M the radii of
       curvature in the prime vertical and the meridian):
         dvN/dt = aN - 2 w sin(lat) vE - w^2 (N+h) cos(lat) sin(lat)
                  + vN vD/(M+h) - vE^2 tan(lat)/(N+h)
         dvE/dt = aE + 2 w (sin(lat) vN + cos(lat) vD)
                  + vE (vN tan(lat) + vD)/(N+h)
         dvD/dt = aD - 2 w cos(lat) vE - w^2 (N+h) cos(lat)^2
                  - vE^2/(N+h) - vN^2/(M+h) -->
  <block type="MatrixMultiply" name="accel_ned" transpose="yes"/>
  <block type="Fcn" name="radius_n"
         expr="a_ft/sqrt(1 - f_wgs84*(2 - f_wgs84)*sin(u[1])^2) + u[2]"/>
  <block type="Fcn" name="radius_m"
         expr="a_ft*(1 - f_wgs84*(2 - f_wgs84))/(1 - f_wgs84*(2 - f_wgs84)*sin(u[1])^2)^1.5 + u[2]"/>
  <block type="Mux" name="lat_h" inputs="2"/>
  <block type="Mux" name="ned_in" inputs="5"/>
  <block type="Fcn" name="dvn"
         expr="u[1] - 2*omega_e*sin(u[7])*u[5] - omega_e^2*u[8]*cos(u[7])*sin(u[7]) + u[4]*u[6]/u[9] - u[5]^2*tan(u[7])/u[8]"/>
  <block type="Fcn" name="dve"
         expr="u[2] + 2*omega_e*(sin(u[7])*u[4] + cos(u[7])*u[6]) + u[5]*(u[4]*tan(u[7]) + u[6])/u[8]"/>
  <block type="Fcn" name="dvd"
         expr="u[3] - 2*omega_e*cos(u[7])*u[5] - omega_e^2*u[8]*cos(u[7])^2 - u[5]^2/u[8] - u[4]^2/u[9]"/>
  <block type="Mux" name="ned_accel" inputs="3"/>
  <!-- the rate of change of the speed over the earth, d|v|/dt = v.dv/dt/|v| -->
  <block type="Mux" name="speed_in" inputs="2"/>
  <block type="Fcn" name="speed_rate"
         expr="(u[1]*u[4] + u[2]*u[5] + u[3]*u[6])/sqrt(u[4]^2 + u[5]^2 + u[6]^2)"/>
  <block type="Sum" name="keas_error" signs="+-"/>

  <!-- NASA's columns -->
  <block type="Fcn" name="gravity_norm" expr="sqrt(u[1]^2 + u[2]^2 + u[3]^2)"/>
  <block type="Gain" name="rates_in_deg" k="1/deg"/>
  <block type="Selector" name="v_down" indices="3"/>
  <block type="Gain" name="climb_ft_min" k="-60"/>
  <block type="Gain" name="airspeed_knots" k="kt"/>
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
  <!-- and what NASA's files leave out: the controls, air data, the trim -->
  <block type="Outport" name="elevator_deg"/>
  <block type="Outport" name="aileron_deg"/>
  <block type="Outport" name="rudder_deg"/>
  <block type="Outport" name="powerLeverAngle_pct"/>
  <block type="Outport" name="thrust_lbf"/>
  <block type="Outport" name="angleOfAttack_deg"/>
  <block type="Outport" name="angleOfSideslip_deg"/>
  <block type="Outport" name="equivalentAirspeed_kt"/>
  <block type="Outport" name="keasError_kt"/>
  <block type="Outport" name="nedAcceleration_ft_s2"/>
  <block type="Outport" name="speedRate_ft_s2"/>
  <block type="Outport" name="angularAcceleration_rad_s2"/>

  <!-- gravity in body axes, times the mass -->
  <line from="eom:3" to="gravity"/>
  <line from="eom:8" to="gravity_body:1"/>
  <line from="gravity" to="gravity_body:2"/>
  <line from="inertia:totalMass" to="weight:1"/>
  <line from="gravity_body" to="weight:2"/>
  <!-- position, atmosphere, air data -->
  <line from="eom:5" to="latitude"/>
  <line from="eom:5" to="longitude"/>
  <line from="eom:5" to="height"/>
  <line from="height" to="atmosphere"/>
  <line from="eom:11" to="air:1"/>
  <line from="eom:10" to="air:2"/>
  <line from="wind" to="air:3"/>
  <line from="atmosphere:3" to="air:4"/>
  <line from="atmosphere:4" to="air:5"/>
  <line from="air:3" to="alpha_deg"/>
  <line from="air:4" to="beta_deg"/>
  <line from="eom:7" to="euler_deg"/>
  <line from="euler_deg" to="attitude"/>
  <line from="eom:13" to="rates"/>
  <line from="latitude" to="latitude_in_deg"/>
  <line from="longitude" to="longitude_in_deg"/>
  <line from="air:2" to="keas_in:1"/>
  <line from="atmosphere:3" to="keas_in:2"/>
  <line from="keas_in" to="keas"/>
  <!-- aero: the body rates relative to the earth, as SIM 05 feeds them -->
  <line from="air:2" to="aero:vt"/>
  <line from="alpha_deg" to="aero:alpha"/>
  <line from="beta_deg" to="aero:beta"/>
  <line from="rates:1" to="aero:p"/>
  <line from="rates:2" to="aero:q"/>
  <line from="rates:3" to="aero:r"/>
  <line from="surfaces:1" to="aero:el"/>
  <line from="surfaces:2" to="aero:ail"/>
  <line from="surfaces:3" to="aero:rdr"/>
  <line from="surfaces:4" to="prop:PWR"/>
  <line from="height" to="prop:ALT"/>
  <line from="air:6" to="prop:RMACH"/>
  <line from="cg_pct_mac" to="inertia:CG_PCT_MAC"/>
  <line from="pilotControl_throttle" to="control:throttle"/>
  <line from="pilotControl_long" to="control:longStk"/>
  <line from="pilotControl_lat" to="control:latStk"/>
  <line from="pilotControl_yaw" to="control:pedal"/>
  <line from="sas_on" to="control:sasOn"/>
  <line from="ap_on" to="control:apOn"/>
  <line from="keas_cmd" to="control:keasCmd"/>
  <line from="alt_cmd" to="control:altCmd"/>
  <line from="lat_offset" to="control:latOffset"/>
  <line from="course_cmd" to="control:baseChiCmd"/>
  <line from="height" to="control:altMsl"/>
  <line from="keas" to="control:Vequiv"/>
  <line from="alpha_deg" to="control:alpha"/>
  <line from="beta_deg" to="control:beta"/>
  <line from="attitude:1" to="control:phi"/>
  <line from="attitude:2" to="control:theta"/>
  <line from="attitude:3" to="control:psi"/>
  <line from="rates:1" to="control:pb"/>
  <line from="rates:2" to="control:qb"/>
  <line from="rates:3" to="control:rb"/>
  <line from="throttle_trim" to="control:throttleTrim"/>
  <line from="long_stk_trim" to="control:longStkTrim"/>
  <line from="pilotControl_throttle" to="guidance:throttle"/>
  <line from="pilotControl_long" to="guidance:longStk"/>
  <line from="pilotControl_lat" to="guidance:latStk"/>
  <line from="pilotControl_yaw" to="guidance:pedal"/>
  <line from="sas_on" to="guidance:sasOn"/>
  <line from="ap_on" to="guidance:apOn"/>
  <line from="circle_pole" to="guidance:circlePoleSW"/>
  <line from="latitude_in_deg" to="guidance:ownshipN_deg"/>
  <line from="longitude_in_deg" to="guidance:ownshipE_deg"/>
  <line from="keas_cmd" to="guidance:keasCmd"/>
  <line from="alt_cmd" to="guidance:altCmd"/>
  <line from="height" to="guidance:altMsl"/>
  <line from="keas" to="guidance:Vequiv"/>
  <line from="alpha_deg" to="guidance:alpha"/>
  <line from="beta_deg" to="guidance:beta"/>
  <line from="attitude:1" to="guidance:phi"/>
  <line from="attitude:2" to="guidance:theta"/>
  <line from="attitude:3" to="guidance:psi"/>
  <line from="rates:1" to="guidance:pb"/>
  <line from="rates:2" to="guidance:qb"/>
  <line from="rates:3" to="guidance:rb"/>
  <line from="throttle_trim" to="guidance:throttleTrim"/>
  <line from="long_stk_trim" to="guidance:longStkTrim"/>
  <line from="control:elevatorDeflection" to="control_out:1"/>
  <line from="control:aileronDeflection" to="control_out:2"/>
  <line from="control:rudderDeflection" to="control_out:3"/>
  <line from="control:powerLeverAngle" to="control_out:4"/>
  <line from="guidance:elevatorDeflection" to="guidance_out:1"/>
  <line from="guidance:aileronDeflection" to="guidance_out:2"/>
  <line from="guidance:rudderDeflection" to="guidance_out:3"/>
  <line from="guidance:powerLeverAngle" to="guidance_out:4"/>
  <line from="guidance_out" to="law:1"/>
  <line from="use_gnc" to="law:2"/>
  <line from="control_out" to="law:3"/>
  <line from="law" to="surfaces"/>
  <!-- aerodynamic force and moment -->
  <line from="air:5" to="qbar_s:1"/>
  <line from="aero:referenceWingArea" to="qbar_s:2"/>
  <line from="aero:aeroBodyForceCoefficient_X" to="force_coefs:1"/>
  <line from="aero:aeroBodyForceCoefficient_Y" to="force_coefs:2"/>
  <line from="aero:aeroBodyForceCoefficient_Z" to="force_coefs:3"/>
  <line from="qbar_s" to="aero_force:1"/>
  <line from="force_coefs" to="aero_force:2"/>
  <line from="aero:aeroBodyMomentCoefficient_Roll" to="moment_coefs:1"/>
  <line from="aero:aeroBodyMomentCoefficient_Pitch" to="moment_coefs:2"/>
  <line from="aero:aeroBodyMomentCoefficient_Yaw" to="moment_coefs:3"/>
  <line from="aero:referenceWingSpan" to="moment_arms:1"/>
  <line from="aero:referenceWingChord" to="moment_arms:2"/>
  <line from="aero:referenceWingSpan" to="moment_arms:3"/>
  <line from="qbar_s" to="aero_moment_mrc:1"/>
  <line from="moment_arms" to="aero_moment_mrc:2"/>
  <line from="moment_coefs" to="aero_moment_mrc:3"/>
  <line from="inertia:bodyPositionOfCmWrtMrc_X" to="transfer_in:1"/>
  <line from="inertia:bodyPositionOfCmWrtMrc_Y" to="transfer_in:2"/>
  <line from="inertia:bodyPositionOfCmWrtMrc_Z" to="transfer_in:3"/>
  <line from="aero_force" to="transfer_in:4"/>
  <line from="transfer_in" to="transfer_l"/>
  <line from="transfer_in" to="transfer_m"/>
  <line from="transfer_in" to="transfer_n"/>
  <line from="transfer_l" to="transfer:1"/>
  <line from="transfer_m" to="transfer:2"/>
  <line from="transfer_n" to="transfer:3"/>
  <line from="aero_moment_mrc" to="aero_moment:1"/>
  <line from="transfer" to="aero_moment:2"/>
  <!-- thrust, totals -->
  <line from="prop:thrustBodyForce_X" to="thrust:1"/>
  <line from="prop:thrustBodyForce_Y" to="thrust:2"/>
  <line from="prop:thrustBodyForce_Z" to="thrust:3"/>
  <line from="prop:thrustBodyMoment_Roll" to="thrust_moment:1"/>
  <line from="prop:thrustBodyMoment_Pitch" to="thrust_moment:2"/>
  <line from="prop:thrustBodyMoment_Yaw" to="thrust_moment:3"/>
  <line from="aero_force" to="forces:1"/>
  <line from="thrust" to="forces:2"/>
  <line from="weight" to="forces:3"/>
  <line from="aero_moment" to="moments:1"/>
  <line from="thrust_moment" to="moments:2"/>
  <!-- mass properties -->
  <line from="inertia:bodyProductOfInertia_XY" to="minus_ixy"/>
  <line from="inertia:bodyProductOfInertia_YZ" to="minus_iyz"/>
  <line from="inertia:bodyProductOfInertia_ZX" to="minus_izx"/>
  <line from="inertia:bodyMomentOfInertia_Roll" to="inertia_tensor:1"/>
  <line from="minus_ixy" to="inertia_tensor:2"/>
  <line from="minus_izx" to="inertia_tensor:3"/>
  <line from="minus_ixy" to="inertia_tensor:4"/>
  <line from="inertia:bodyMomentOfInertia_Pitch" to="inertia_tensor:5"/>
  <line from="minus_iyz" to="inertia_tensor:6"/>
  <line from="minus_izx" to="inertia_tensor:7"/>
  <line from="minus_iyz" to="inertia_tensor:8"/>
  <line from="inertia:bodyMomentOfInertia_Yaw" to="inertia_tensor:9"/>
  <line from="forces" to="eom:1"/>
  <line from="moments" to="eom:2"/>
  <line from="inertia:totalMass" to="eom:3"/>
  <line from="mass_rate" to="eom:4"/>
  <line from="inertia_tensor" to="eom:5"/>
  <line from="inertia_rate" to="eom:6"/>
  <!-- acceleration relative to the earth, NED -->
  <line from="eom:10" to="accel_ned:1"/>
  <line from="eom:16" to="accel_ned:2"/>
  <line from="latitude" to="lat_h:1"/>
  <line from="height" to="lat_h:2"/>
  <line from="lat_h" to="radius_n"/>
  <line from="lat_h" to="radius_m"/>
  <line from="accel_ned" to="ned_in:1"/>
  <line from="eom:6" to="ned_in:2"/>
  <line from="latitude" to="ned_in:3"/>
  <line from="radius_n" to="ned_in:4"/>
  <line from="radius_m" to="ned_in:5"/>
  <line from="ned_in" to="dvn"/>
  <line from="ned_in" to="dve"/>
  <line from="ned_in" to="dvd"/>
  <line from="dvn" to="ned_accel:1"/>
  <line from="dve" to="ned_accel:2"/>
  <line from="dvd" to="ned_accel:3"/>
  <line from="ned_accel" to="speed_in:1"/>
  <line from="eom:6" to="speed_in:2"/>
  <line from="speed_in" to="speed_rate"/>
  <line from="keas" to="keas_error:1"/>
  <line from="keas_cmd" to="keas_error:2"/>
  <!-- outputs -->
  <line from="gravity" to="gravity_norm"/>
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
  <line from="euler_deg" to="eulerAngle_deg"/>
  <line from="rates_in_deg" to="bodyAngularRateWrtEi_deg_s"/>
  <line from="climb_ft_min" to="altitudeRateWrtMsl_ft_min"/>
  <line from="atmosphere:4" to="speedOfSound_ft_s"/>
  <line from="atmosphere:3" to="airDensity_slug_ft3"/>
  <line from="atmosphere:2" to="ambientPressure_lbf_ft2"/>
  <line from="atmosphere:1" to="ambientTemperature_dgR"/>
  <line from="aero_force" to="aero_bodyForce_lbf"/>
  <line from="aero_moment" to="aero_bodyMoment_ftlbf"/>
  <line from="air:6" to="mach"/>
  <line from="air:5" to="dynamicPressure_lbf_ft2"/>
  <line from="airspeed_knots" to="trueAirspeed_nmi_h"/>
  <line from="surfaces:1" to="elevator_deg"/>
  <line from="surfaces:2" to="aileron_deg"/>
  <line from="surfaces:3" to="rudder_deg"/>
  <line from="surfaces:4" to="powerLeverAngle_pct"/>
  <line from="prop:thrustBodyForce_X" to="thrust_lbf"/>
  <line from="alpha_deg" to="angleOfAttack_deg"/>
  <line from="beta_deg" to="angleOfSideslip_deg"/>
  <line from="keas" to="equivalentAirspeed_kt"/>
  <line from="keas_error" to="keasError_kt"/>
  <line from="ned_accel" to="nedAcceleration_ft_s2"/>
  <line from="speed_rate" to="speedRate_ft_s2"/>
  <line from="eom:15" to="angularAcceleration_rad_s2"/>
</diagram>
