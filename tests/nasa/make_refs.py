#!/usr/bin/python3
"""Copies the NASA check-case columns the tests compare into tests/nasa/data/.

Source: NASA/TM-2015-218675, "Check-Cases for Verification of
6-Degree-of-Freedom Flight Vehicle Simulations" (Jackson et al.), the
published trajectories of six anonymous simulation tools, as mirrored in
../shared/nasa-checkcases/ (from nasa/simupy-flight, NESC_data/).

For each case it writes
  data/<case>_sim05.csv  SIM 05 at 10 Hz (every tenth row of its 100 Hz
                         file, times rounded to 0.1 s), the baseline;
  data/<case>_spread.csv per column, the largest difference over the run
                         between SIM 05 and each other tool that writes
                         the column (SIM 04 apart, and the largest of all),
                         which is the spread between NASA's own tools;
  <case>.tol             per column the trace column that reproduces it and
                         the tolerance: twice the SIM 04 - SIM 05 spread
                         (the two tools that agree best), or where SIM 04
                         lacks the column the largest spread of the others,
                         and never under 1e-9 in the column's unit.
Run with Debian's /usr/bin/python3 (NumPy); CI uses the files, not this.
"""
import csv
import os
import sys

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
SRC = os.path.join(HERE, "..", "..", "..", "shared", "nasa-checkcases")
CASES = {
    "atmos_01": "Atmos_01_DroppedSphere",
    "atmos_02": "Atmos_02_TumblingBrickNoDamping",
    "atmos_03": "Atmos_03_TumblingBrickDamping",
    "atmos_06": "Atmos_06_DroppedSphereEllipsoidalNoWind",
}
COLUMNS = [
    "eiPosition_ft_X", "eiPosition_ft_Y", "eiPosition_ft_Z",
    "gePosition_ft_X", "gePosition_ft_Y", "gePosition_ft_Z",
    "eiVelocity_ft_s_X", "eiVelocity_ft_s_Y", "eiVelocity_ft_s_Z",
    "feVelocity_ft_s_X", "feVelocity_ft_s_Y", "feVelocity_ft_s_Z",
    "altitudeMsl_ft", "longitude_deg", "latitude_deg", "localGravity_ft_s2",
    "eulerAngle_deg_Yaw", "eulerAngle_deg_Pitch", "eulerAngle_deg_Roll",
    "bodyAngularRateWrtEi_deg_s_Roll", "bodyAngularRateWrtEi_deg_s_Pitch",
    "bodyAngularRateWrtEi_deg_s_Yaw", "altitudeRateWrtMsl_ft_min",
    "speedOfSound_ft_s", "airDensity_slug_ft3", "ambientPressure_lbf_ft2",
    "ambientTemperature_dgR", "aero_bodyForce_lbf_X", "aero_bodyForce_lbf_Y",
    "aero_bodyForce_lbf_Z", "aero_bodyMoment_ftlbf_L",
    "aero_bodyMoment_ftlbf_M", "aero_bodyMoment_ftlbf_N", "mach",
    "dynamicPressure_lbf_ft2", "trueAirspeed_nmi_h",
]


def ours(c):
    """The trace column of blockc's diagram that reproduces NASA column c."""
    for stem, parts in (("eulerAngle_deg", ("Roll", "Pitch", "Yaw")),
                        ("bodyAngularRateWrtEi_deg_s", ("Roll", "Pitch", "Yaw")),
                        ("aero_bodyMoment_ftlbf", ("L", "M", "N"))):
        if c.startswith(stem + "_"):
            return "%s[%d]" % (stem, parts.index(c[len(stem) + 1:]) + 1)
    for x, k in (("_X", 1), ("_Y", 2), ("_Z", 3)):
        if c.endswith(x):
            return "%s[%d]" % (c[:-2], k)
    return c


def read(path):
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    head = rows[0]
    data = {}
    for j, name in enumerate(head):
        if name in data:      # SIM 05 repeats feVelocity_ft_s_Z at the end
            continue
        data[name] = np.array([float(r[j]) for r in rows[1:]])
    return data


# NASA's F-16 cases (../shared/nasa-checkcases/F16/): compared at whole
# seconds, from FIRST to the end of SIM 04's run (20 s or 30 s in 13.x,
# SIM 05 flies on), as the F-16 README advises (the saturated response
# within a second of a step is sensitive to its exact time).  13.x start
# at 1 s: SIM 05's t = 0 row shows the case-11 trim before its control
# law acts (aileron and rudder 0; at 0.1 s it agrees with the SAS), SIM
# 04's another trim again.  SIM 04 writes no gePosition, altitude rate or
# true airspeed: they are derived from its own columns (ECI turned by the
# earth's rate, ECI and ECEF aligned at t = 0; -60 feVelocity_Z; |v_ned|
# in knots, still air) for the spread.
F16 = {
    "f16_case11": ("Atmos_11_TrimCheckSubsonicF16", "11", 0),
    "f16_case13p1": ("Atmos_13p1_SubsonicAltitudeChangeF16", "13p1", 1),
    "f16_case13p2": ("Atmos_13p2_SubsonicAirspeedChangeF16", "13p2", 1),
    "f16_case13p3": ("Atmos_13p3_SubsonicHeadingChangeF16", "13p3", 1),
}
OMEGA_E = 7.292115e-5
KT = 3600 / 6076.115485564304


def derive_sim04(s):
    """SIM 04's missing columns from its own ones (see F16 above)."""
    t = s["time"]
    c, n = np.cos(OMEGA_E * t), np.sin(OMEGA_E * t)
    x, y = s["eiPosition_ft_X"], s["eiPosition_ft_Y"]
    s.setdefault("gePosition_ft_X", c * x + n * y)
    s.setdefault("gePosition_ft_Y", -n * x + c * y)
    s.setdefault("gePosition_ft_Z", s["eiPosition_ft_Z"])
    s.setdefault("altitudeRateWrtMsl_ft_min", -60 * s["feVelocity_ft_s_Z"])
    s.setdefault("trueAirspeed_nmi_h", KT * np.sqrt(
        s["feVelocity_ft_s_X"] ** 2 + s["feVelocity_ft_s_Y"] ** 2 +
        s["feVelocity_ft_s_Z"] ** 2))


def f16(case, folder, tag, first):
    d = os.path.join(SRC, "F16", folder)
    s5 = read(os.path.join(d, "Atmos_%s_sim_05.csv" % tag))
    s4 = read(os.path.join(d, "Atmos_%s_sim_04.csv" % tag))
    derive_sim04(s4)
    t5 = np.round(s5["time"], 6)
    end = min(np.round(s4["time"][-1], 6), t5[-1])
    tk = np.arange(first, np.floor(end + 1e-9) + 0.5, 1.0)
    i5 = [int(np.argmin(np.abs(t5 - t))) for t in tk]
    assert np.max(np.abs(t5[i5] - tk)) < 1e-6
    i4 = [int(np.argmin(np.abs(s4["time"] - t))) for t in tk]
    assert np.max(np.abs(s4["time"][i4] - tk)) < 1e-6
    cols = [c for c in COLUMNS if c in s5]
    with open(os.path.join(HERE, "data", case + "_sim05.csv"), "w") as f:
        f.write("time," + ",".join(cols) + "\n")
        for k in range(len(tk)):
            f.write("%.1f," % tk[k] + ",".join(
                repr(float(s5[c][i5[k]])) for c in cols) + "\n")
    tol = open(os.path.join(HERE, case + ".tol"), "w")
    tol.write("# NASA F-16 %s against SIM 05 at whole seconds %g to %g: NASA "
              "column,\n# blockc trace column, tolerance.  Written by "
              "make_refs.py: twice the\n# SIM 04 - SIM 05 spread over those "
              "rows, at least 1e-9.\n" % (folder, tk[0], tk[-1]))
    with open(os.path.join(HERE, "data", case + "_spread.csv"), "w") as f:
        f.write("column,sim04,all,tools\n")
        for c in cols:
            dv = s4[c][i4] - s5[c][i5]
            if c.startswith("eulerAngle"):   # across +-180 deg
                dv = np.mod(dv + 180.0, 360.0) - 180.0
            s04 = float(np.max(np.abs(dv)))
            f.write("%s,%.6g,%.6g,04\n" % (c, s04, s04))
            tol.write("%-34s %-32s %.3g\n" % (c, ours(c), max(2 * s04, 1e-9)))
    tol.close()


def main():
    for case, args in F16.items():
        f16(case, *args)
    for case, folder in CASES.items():
        d = os.path.join(SRC, folder)
        sims = {}
        for fn in sorted(os.listdir(d)):
            sims[fn[-6:-4]] = read(os.path.join(d, fn))
        base = sims["05"]
        t = np.round(base["time"], 6)
        keep = np.isclose(np.mod(t + 1e-9, 0.1), 0, atol=1e-6)
        tk = np.round(t[keep], 1)
        cols = [c for c in COLUMNS if c in base]
        with open(os.path.join(HERE, "data", case + "_sim05.csv"), "w") as f:
            f.write("time," + ",".join(cols) + "\n")
            for i in range(len(tk)):
                f.write("%.1f," % tk[i] + ",".join(
                    repr(float(base[c][keep][i])) for c in cols) + "\n")
        tol = open(os.path.join(HERE, case + ".tol"), "w")
        tol.write("# %s against SIM 05: NASA column, blockc trace column, "
                  "tolerance.\n# Written by make_refs.py: twice the SIM 04 - "
                  "SIM 05 spread, else the\n# largest spread of the other "
                  "tools, at least 1e-9.\n" % folder)
        with open(os.path.join(HERE, "data", case + "_spread.csv"), "w") as f:
            f.write("column,sim04,all,tools\n")
            for c in cols:
                b = base[c][keep]
                s04, sall, tools = float("nan"), 0.0, []
                for k, s in sims.items():
                    if k == "05" or c not in s:
                        continue
                    v = np.interp(tk, np.round(s["time"], 6),
                                  np.unwrap(s[c], period=360.0)
                                  if c.startswith("eulerAngle") else s[c])
                    dv = v - b
                    if c.startswith("eulerAngle"):   # across +-180 deg
                        dv = np.mod(dv + 180.0, 360.0) - 180.0
                    diff = float(np.max(np.abs(dv)))
                    if k == "04":
                        s04 = diff
                    sall = max(sall, diff)
                    tools.append(k)
                f.write("%s,%.6g,%.6g,%s\n" % (c, s04, sall, " ".join(tools)))
                t = 2 * s04 if s04 == s04 else sall
                tol.write("%-34s %-32s %.3g\n" % (c, ours(c), max(t, 1e-9)))
        tol.close()
    return 0


if __name__ == "__main__":
    sys.exit(main())
