#!/usr/bin/env python3
"""make_control_shots.py - check data for NASA's F16_control.dml and
F16_gnc.dml, which have none: F16_control.shots.xml, F16_gnc.shots.xml.  The expected values follow the control law as
../shared/nasa-checkcases/F16/README.md states it ("F16_control.dml - SAS
and three-axis autopilot": the references, the LQR gains K and L, the
limits, el = -25 stick, ail = -21.5 lat, rdr = -30 pedal + 0.008 ail,
PLA = 100 throttle), evaluated here in plain Python, not by blockc.

    python3 tests/daveml/make_control_shots.py > tests/daveml/F16_control.shots.xml
    python3 tests/daveml/make_control_shots.py gnc > tests/daveml/F16_gnc.shots.xml

F16_gnc is the same law with the course command made inside, as the
README's "F16_gnc.dml - circling autopilot" states: a 3-nmi circle about the
North Pole (selectCircumnavigator_disc > 0.5) or about the intersection of
the equator and the date line.

Tolerance 1e-9 (deg or percent) on every output.
"""
K = [[-0.063009074230494, 0.113230403179271, 10.113432224566077, 3.154983341632913],
     [0.997260602961658, -0.025467711176391, 1.213308488207827, 0.208744369535208]]
L = [[3.078043941515770, 0.032365863044163, 4.557858908828332, 0.589443156647647],
     [-0.705817452754520, -0.256362860634868, -1.073666149713151, 0.822114635953878]]
ALPHA0 = THETA0 = 2.653813535191715
KEAS0 = 287.8088596053291

def clip(v, lo, hi): return min(max(v, lo), hi)

def law(i):
    sas = i["stabilityAugmentationOn_disc"] + i["autopilotOn_disc"] > 0.5
    ap = i["autopilotOn_disc"] > 0.5
    pilot = 0.0 if ap else 1.0
    thr_p = clip(i["pilotControl_throttle"], 0, 1) * pilot
    lon_p = clip(i["pilotControl_long"], -1, 1) * pilot
    lat_p = clip(i["pilotControl_lat"], -1, 1) * pilot
    yaw_p = clip(i["pilotControl_yaw"], -1, 1) * pilot
    theta_c = THETA0 + clip(-0.05 * (i["altitudeMsl"] - i["altitudeMslCommand"]), -5, 5)
    chi_est = i["angleOfSideslip"] + i["eulerAngle_Yaw"]
    chi_c = i["trueBaseCourseCommand"] + clip(-0.01 * i["lateralDeviationError"], -30, 30)
    err = chi_est - chi_c
    if abs(err) > 180:
        err = err - 360 if err > 0 else err + 360
    phi_c = clip(-10 * err, -30, 30)
    vref, thref, phiref = (i["equivalentAirspeedCommand"], theta_c, phi_c) if ap \
        else (KEAS0, THETA0, 0.0)
    dv = i["equivalentAirspeed"] - vref
    da = i["angleOfAttack"] - ALPHA0
    dth = i["eulerAngle_Pitch"] - thref
    dphi = i["eulerAngle_Roll"] - phiref
    q, p, r, beta = (i["bodyAngularRate_Pitch"], i["bodyAngularRate_Roll"],
                     i["bodyAngularRate_Yaw"], i["angleOfSideslip"])
    if sas:
        lon = -(K[0][0] * dv + K[0][1] * da + K[0][2] * q + K[0][3] * dth)
        thr = -(K[1][0] * dv + K[1][1] * da + K[1][2] * q + K[1][3] * dth)
        lat = -(L[0][0] * dphi + L[0][1] * beta + L[0][2] * p + L[0][3] * r)
        dr = -(L[1][0] * dphi + L[1][1] * beta + L[1][2] * p + L[1][3] * r)
    else:
        lon = thr = lat = dr = 0.0
    stick = clip(i["trimmedPilotControl_long"] + lon_p + lon, -1, 1)
    latt = clip(lat_p + lat, -1, 1)
    pedal = clip(yaw_p + dr, -1, 1)
    throttle = clip(i["trimmedPilotControl_throttle"] + thr_p + thr, 0, 1)
    ail = -21.5 * latt
    return {"elevatorDeflection": -25 * stick, "aileronDeflection": ail,
            "rudderDeflection": -30 * pedal + 0.008 * ail, "powerLeverAngle": 100 * throttle}

BASE = {"pilotControl_throttle": 0.0, "pilotControl_long": 0.0, "pilotControl_lat": 0.0,
        "pilotControl_yaw": 0.0, "stabilityAugmentationOn_disc": 0.0, "autopilotOn_disc": 0.0,
        "equivalentAirspeedCommand": 287.98, "altitudeMslCommand": 10013.0,
        "lateralDeviationError": 0.0, "trueBaseCourseCommand": 45.0, "altitudeMsl": 10013.0,
        "equivalentAirspeed": 287.98, "angleOfAttack": 2.6389261150480663,
        "angleOfSideslip": 0.0, "eulerAngle_Roll": 0.0,
        "eulerAngle_Pitch": 2.6389261150480663, "eulerAngle_Yaw": 45.0,
        "bodyAngularRate_Roll": 0.0, "bodyAngularRate_Pitch": 0.0, "bodyAngularRate_Yaw": 0.0,
        "trimmedPilotControl_throttle": 0.1390191130965607,
        "trimmedPilotControl_long": 0.1296382327486013}

def shot(name, **kw):
    i = dict(BASE); i.update(kw); return name, i

SHOTS = [
    shot("trim, SAS and autopilot off"),
    shot("pilot inputs, SAS off", pilotControl_long=0.2, pilotControl_lat=0.3,
         pilotControl_yaw=-0.1, pilotControl_throttle=0.25),
    shot("pilot inputs beyond their limits", pilotControl_long=1.5, pilotControl_lat=-2.0,
         pilotControl_throttle=1.2, trimmedPilotControl_long=0.5),
    shot("SAS on", stabilityAugmentationOn_disc=1.0, equivalentAirspeed=290.0,
         angleOfAttack=3.0, eulerAngle_Pitch=2.8, bodyAngularRate_Pitch=0.01,
         eulerAngle_Roll=0.1, angleOfSideslip=0.05, bodyAngularRate_Roll=0.002,
         bodyAngularRate_Yaw=-0.001),
    shot("autopilot on, climb and turn", autopilotOn_disc=1.0, altitudeMslCommand=10113.0,
         trueBaseCourseCommand=47.0, equivalentAirspeedCommand=282.98,
         bodyAngularRate_Pitch=0.004, eulerAngle_Roll=0.5),
    shot("autopilot on, course error wrapped", autopilotOn_disc=1.0, eulerAngle_Yaw=350.0,
         trueBaseCourseCommand=10.0, lateralDeviationError=-150.0),
    shot("autopilot on, course error wrapped the other way", autopilotOn_disc=1.0,
         eulerAngle_Yaw=-170.0, trueBaseCourseCommand=175.0, lateralDeviationError=400.0),
    shot("autopilot on, saturated", autopilotOn_disc=1.0, altitudeMsl=9000.0,
         equivalentAirspeed=250.0, pilotControl_long=0.7),
]

import math, sys
GNC = len(sys.argv) > 1 and sys.argv[1] == "gnc"
PI = 3.14159265
FT_PER_DEG = 60 * 6076.12
RADIUS = 3 * 6076.12

def gnc(i):
    """The control-law inputs the guidance makes from position."""
    j = dict(i)
    lat, lon = j.pop("geLatitude"), j.pop("geLongitude")
    if j.pop("selectCircumnavigator_disc") > 0.5:
        j["lateralDeviationError"] = FT_PER_DEG * (90 - lat) - RADIUS
        j["trueBaseCourseCommand"] = 90.0
    else:
        off = lon - 180 if lon > 0 else lon + 180
        n = FT_PER_DEG * lat
        e = FT_PER_DEG * off * math.cos(lat * PI / 180)
        j["lateralDeviationError"] = (n * n + e * e) ** 0.5 - RADIUS
        j["trueBaseCourseCommand"] = -math.atan2(n, e) * 180 / PI
    return j

if GNC:
    G = []
    for name, i in SHOTS:
        i = dict(i)
        del i["lateralDeviationError"], i["trueBaseCourseCommand"]
        i.update(selectCircumnavigator_disc=1.0, geLatitude=89.96, geLongitude=20.0)
        G.append((name + ", polar circle", i))
    for lat, lon, yaw in ((0.01, 179.98, 120.0), (-0.02, -179.97, 10.0), (0.05, 179.9, -60.0)):
        i = dict(BASE)
        del i["lateralDeviationError"], i["trueBaseCourseCommand"]
        i.update(autopilotOn_disc=1.0, selectCircumnavigator_disc=0.0, geLatitude=lat,
                 geLongitude=lon, eulerAngle_Yaw=yaw)
        G.append(("equator circle at %g, %g, heading %g" % (lat, lon, yaw), i))
    # near the circle, heading 0.3 deg off the course command, banked
    # close to the bank command: no output saturates, so every term of
    # the guidance shows in the aileron and rudder
    for lat, off in ((0.03, -0.04), (-0.035, 0.03)):
        i = dict(BASE)
        del i["lateralDeviationError"], i["trueBaseCourseCommand"]
        i.update(autopilotOn_disc=1.0, selectCircumnavigator_disc=0.0, geLatitude=lat,
                 geLongitude=180 + off if off < 0 else off - 180)
        j = gnc(i)
        chi_c = j["trueBaseCourseCommand"] + clip(-0.01 * j["lateralDeviationError"], -30, 30)
        i.update(eulerAngle_Yaw=chi_c + 0.3, eulerAngle_Roll=-2.9)
        G.append(("equator circle at %g, %g, on course" % (lat, i["geLongitude"]), i))
    SHOTS = G

def expected(i):
    return law(gnc(i)) if GNC else law(i)

print('<?xml version="1.0"?>')
print('<!-- Written by tests/daveml/make_control_shots.py from the control law as')
print('     ../shared/nasa-checkcases/F16/README.md states it; not NASA\'s check data. -->')
print('<checkData>')
for name, i in SHOTS:
    print('  <staticShot name="%s">' % name)
    print('    <checkInputs>')
    for k, v in i.items():
        print('      <signal><signalName>%s</signalName><signalValue>%r</signalValue></signal>' % (k, v))
    print('    </checkInputs>')
    print('    <checkOutputs>')
    for k, v in expected(i).items():
        print('      <signal><signalName>%s</signalName><signalValue>%r</signalValue>'
              '<tol>1e-9</tol></signal>' % (k, v))
    print('    </checkOutputs>')
    print('  </staticShot>')
print('</checkData>')
