#!/usr/bin/python3
"""make_refs.py - inputs and reference traces of the frame, earth and
atmosphere blocks' tests (blockc/blocks_env.c), from NumPy and SciPy
(Debian 12's python3-numpy 1.24 and python3-scipy 1.10), never from
blockc.

    /usr/bin/python3 tests/blocks/env/make_refs.py

writes, beside this script, for each test diagram NAME.xml the input
file NAME*.in.csv its root Inports read (one row per second; the
models run with --interp hold on a step of 1 s, so the block sees each
row's values exactly at the trace time of the row) and the references
NAME*.ref.csv that CMakeLists.txt compares the traces with.  Each
reference says where it comes from in a '#' line after its header
(tracecmp skips those lines).  The references:

  env_rot      scipy.spatial.transform.Rotation: C_br is the transpose of
               from_euler('ZYX', [psi, theta, phi]).as_matrix(), the
               quaternion [w x y z] of as_quat() with w >= 0, the angles
               of as_euler('ZYX') reversed
  env_geo      the geodetic-to-ECEF formula written out in NumPy; ECEF to
               geodetic by fixed-point iteration on the latitude
               (lat = atan2(z + e^2 N sin lat, p), 30 rounds) and
               h = p cos lat + z sin lat - a sqrt(1 - e^2 sin^2 lat),
               not Heikkinen's closed form that the block uses; the
               sphere from atan2 and |r| - a; gravitation by the formula
               of NASA/TM-2015-218675 (nasa/README.md)
  env_nasa     NASA's own SIM 05 columns (nasa/atmos01_sim05.csv), and
               mu/|r|^2 for the point mass
  env_atmos    the standard's tabulated values (TABLE below), NASA's SIM
               05 and SIM 04 columns, and the 1976 standard's layer
               formulas written out here for the sweep
  env_air      NumPy: v_air = V_b - C_bn w and what follows from it,
               matrix products with einsum

With --nasa DIR (the project's ../shared/nasa-checkcases) it first
copies the NASA columns the tests use into nasa/ (see nasa/README.md);
the tests never read DIR.
"""
import csv
import math
import os
import sys

import numpy as np
from scipy.spatial.transform import Rotation

HERE = os.path.dirname(os.path.abspath(__file__))

# Elementwise through Python's math (the C library's functions): NumPy's
# vectorised sin, arctan2, log, ... may round the last bit differently
# from one element's position in an array to another's, which would make
# the references change from run to run.
sin = np.vectorize(math.sin)
cos = np.vectorize(math.cos)
atan2 = np.vectorize(math.atan2)
asin = np.vectorize(math.asin)
log = np.vectorize(math.log)
hypot = np.vectorize(math.hypot)

WGS84_A = 6378137.0
WGS84_F = 1 / 298.257223563
FT = 0.3048


def write(name, header, rows, source=None):
    """A CSV of %.17g numbers; source: the '#' line after the header."""
    with open(os.path.join(HERE, name), "w") as f:
        f.write(",".join(header) + "\n")
        if source:
            f.write("# " + source + "\n")
        for row in rows:
            assert len(row) == len(header), name
            f.write(",".join("%.17g" % v for v in row) + "\n")


def columns(name, width):
    """A trace's column names for an output of `width` elements (one
    element alone: `name` as given, "lla_rt[3]" say)."""
    if width == 1:
        return [name]
    return ["%s[%d]" % (name, i + 1) for i in range(width)]


def table(name, cols, source=None):
    """cols: a list of (name, array of shape (n,) or (n, w)); the time
    column 0, 1, 2, ... first."""
    n = len(cols[0][1])
    header, data = ["time"], [np.arange(n, dtype=float)]
    for c, v in cols:
        v = np.asarray(v, dtype=float)
        v = v.reshape(n, -1)
        header += columns(c, v.shape[1])
        data += [v[:, i] for i in range(v.shape[1])]
    for h, d in zip(header, data):
        assert np.all(np.isfinite(d)), (name, h)
    write(name, header, np.array(data).T, source)


# ---- the NASA check cases ---------------------------------------------------

NASA_COLS = {
    "atmos01_sim05.csv": ("Atmos_01_DroppedSphere/Atmos_01_sim_05.csv", 10,
                          ["time", "gePosition_ft_X", "gePosition_ft_Y",
                           "gePosition_ft_Z", "latitude_deg", "longitude_deg",
                           "altitudeMsl_ft", "localGravity_ft_s2",
                           "ambientTemperature_dgR", "ambientPressure_lbf_ft2",
                           "airDensity_slug_ft3", "speedOfSound_ft_s"]),
    "atmos01_sim04.csv": ("Atmos_01_DroppedSphere/Atmos_01_sim_04.csv", 1,
                          ["time", "altitudeMsl_ft", "ambientTemperature_dgR",
                           "ambientPressure_lbf_ft2", "airDensity_slug_ft3",
                           "speedOfSound_ft_s"]),
}


def copy_nasa(src):
    """Copies the columns the tests use, every `step`-th row (SIM 05
    writes at 100 Hz, SIM 04 at 10 Hz), the numbers' text unchanged."""
    for dst, (path, step, cols) in NASA_COLS.items():
        with open(os.path.join(src, path)) as f:
            rows = list(csv.reader(f))
        idx = [rows[0].index(c) for c in cols]
        with open(os.path.join(HERE, "nasa", dst), "w") as f:
            f.write(",".join(cols) + "\n")
            for r in rows[1::step]:
                f.write(",".join(r[i] for i in idx) + "\n")


def nasa(name):
    with open(os.path.join(HERE, "nasa", name)) as f:
        rows = list(csv.reader(f))
    return {c: np.array([float(r[i]) for r in rows[1:]])
            for i, c in enumerate(rows[0])}


# ---- rotations --------------------------------------------------------------

def env_rot():
    d = math.radians
    phis = [-179, -90, -30, 0, 45, 179.5]
    thetas = [-89.9999, -89.99, -89, -60, -30, 0, 15, 45, 75, 89, 89.99,
              89.9999]
    psis = [-179, -45, 0, 90, 179.9]
    e = np.array([[d(a), d(b), d(c)] for a in phis for b in thetas
                  for c in psis])
    n = len(e)
    rng = np.random.default_rng(1976)
    q = rng.normal(size=(n, 4)) * rng.uniform(0.2, 3.0, size=(n, 1))
    q[:8] = [[1, 0, 0, 0], [-1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 0, -2],
             [0.5, 0.5, 0.5, 0.5], [1e-3, 0, 1, 0], [0, 0, 1e-8, 1],
             [2, -1, 0.5, 3]]
    rot_e = Rotation.from_euler("ZYX", e[:, ::-1])
    C_e = np.transpose(rot_e.as_matrix(), (0, 2, 1)).reshape(n, 9)
    xyzw = rot_e.as_quat()
    q_e = np.concatenate([xyzw[:, 3:], xyzw[:, :3]], axis=1)
    q_e *= np.where(q_e[:, :1] < 0, -1.0, 1.0)
    rot_C = Rotation.from_matrix(np.transpose(C_e.reshape(n, 3, 3), (0, 2, 1)))
    e_C = rot_C.as_euler("ZYX")[:, ::-1]
    rot_q = Rotation.from_quat(np.concatenate([q[:, 1:], q[:, :1]], axis=1))
    C_q = np.transpose(rot_q.as_matrix(), (0, 2, 1)).reshape(n, 9)
    e_q = rot_q.as_euler("ZYX")[:, ::-1]
    table("env_rot.in.csv", [("e", e), ("q", q)])
    src = "scipy.spatial.transform.Rotation (make_refs.py env_rot)"
    table("env_rot.ref.csv", [("C_e", C_e), ("q_e", q_e), ("C_q", C_q),
                              ("e_q", e_q)], src)
    # the angles of a DCM near +-90 degrees of pitch are ill-conditioned
    # (errors grow as 1/cos theta): a tolerance of their own
    table("env_rot_euler.ref.csv", [("e_C", e_C)], src)
    assert n == 360


# ---- the ellipsoid and gravitation ------------------------------------------

def geodetic_to_ecef(lla, a, f):
    e2 = f * (2 - f)
    lat, lon, h = lla.T
    n = a / np.sqrt(1 - e2 * sin(lat) ** 2)
    return np.array([(n + h) * cos(lat) * cos(lon),
                     (n + h) * cos(lat) * sin(lon),
                     (n * (1 - e2) + h) * sin(lat)]).T


def ecef_to_geodetic(r, a, f):
    """Fixed-point iteration on the latitude: contracts by about e^2
    per round, so 30 rounds leave no error above rounding."""
    e2 = f * (2 - f)
    x, y, z = r.T
    p = hypot(x, y)
    lat = atan2(z, p * (1 - e2))
    for _ in range(30):
        n = a / np.sqrt(1 - e2 * sin(lat) ** 2)
        lat = atan2(z + e2 * n * sin(lat), p)
    h = p * cos(lat) + z * sin(lat) - a * np.sqrt(1 - e2 *
                                                         sin(lat) ** 2)
    return np.array([lat, atan2(y, x), h]).T


def gravity_j2(r, mu, j2, a):
    rn = np.linalg.norm(r, axis=1)
    z = r[:, 2]
    t = 1.5 * j2 * (a / rn) ** 2
    w = 5 * z ** 2 / rn ** 2
    k = -mu / rn ** 3
    return np.array([k * r[:, 0] * (1 + t * (1 - w)),
                     k * r[:, 1] * (1 + t * (1 - w)),
                     k * z * (1 + t * (3 - w))]).T


def env_geo():
    d = math.radians
    lats = [-90, -89.999, -60, -30, -1e-7, 0, 0.5, 30, 45, 60, 89.9, 90]
    lons = [-180, -90, 0, 45, 179]
    hs = [-5000, 0, 1000, 1e5, 1e6, 3.5786e7]
    lla = np.array([[d(a), d(b), c] for a in lats for b in lons for c in hs])
    n = len(lla)
    b = WGS84_A * (1 - WGS84_F)
    special = [[0, 0, b], [0, 0, -b], [0, 0, b + 1e4], [0, 0, -(b - 3e3)],
               [1e-3, 0, b], [0, 1e-3, -b - 5e5], [WGS84_A, 0, 0],
               [0, -WGS84_A - 100, 0], [-WGS84_A + 2000, 0, 0],
               [4.2164e7, 0, 0], [3e6, 4e6, 4e6], [-1e6, -2e6, 6e6]]
    rng = np.random.default_rng(84)
    u = rng.normal(size=(n - len(special), 3))
    u /= np.linalg.norm(u, axis=1)[:, None]
    rad = rng.uniform(6.3e6, 4.2e7, size=(n - len(special), 1))
    r = np.concatenate([np.array(special, dtype=float), u * rad])
    a_s = 6371000.0
    sph = np.array([atan2(r[:, 2], hypot(r[:, 0], r[:, 1])),
                    atan2(r[:, 1], r[:, 0]),
                    np.linalg.norm(r, axis=1) - a_s]).T
    mu = 3.986004418e14
    rn = np.linalg.norm(r, axis=1)
    r_lla = geodetic_to_ecef(lla, WGS84_A, WGS84_F)
    table("env_geo.in.csv", [("lla", lla), ("r", r)])
    src = "NumPy: the formulas, and ECEF to geodetic by iteration " \
          "(make_refs.py env_geo)"
    # angles (rad) and lengths (m) are compared with tolerances of
    # their own: two references of the same trace
    lla_r = ecef_to_geodetic(r, WGS84_A, WGS84_F)
    table("env_geo_angles.ref.csv",
          [("lla_rt", lla[:, :2]), ("lla_r", lla_r[:, :2]),
           ("lla_sph", sph[:, :2])], src)
    table("env_geo_lengths.ref.csv",
          [("r_lla", r_lla), ("lla_rt[3]", lla[:, 2]),
           ("lla_r[3]", lla_r[:, 2]),
           ("r_sph", geodetic_to_ecef(lla, a_s, 0.0)),
           ("lla_sph[3]", sph[:, 2])], src)
    table("env_geo_gravity.ref.csv",
          [("g_j2", gravity_j2(r, mu, 1.08262982e-3, WGS84_A)),
           ("g_sph", -mu * r / rn[:, None] ** 3)],
          "NumPy: g of NASA/TM-2015-218675's J2 formula and -mu r/|r|^3 "
          "(make_refs.py env_geo)")
    assert n == 360


def env_nasa():
    s5 = nasa("atmos01_sim05.csv")
    r = np.array([s5["gePosition_ft_X"], s5["gePosition_ft_Y"],
                  s5["gePosition_ft_Z"]]).T
    mu = 1.4076441757e16
    table("env_nasa.in.csv", [("r", r)])
    src = "NASA/TM-2015-218675 check case Atmos_01, SIM 05 " \
          "(nasa/atmos01_sim05.csv)"
    # one reference per tolerance: angles, altitude, gravitation
    table("env_nasa_angles.ref.csv",
          [("latitude_deg", s5["latitude_deg"]),
           ("longitude_deg", s5["longitude_deg"])], src)
    table("env_nasa_altitude.ref.csv",
          [("altitudeMsl_ft", s5["altitudeMsl_ft"])], src)
    table("env_nasa_gravity.ref.csv",
          [("localGravity_ft_s2", s5["localGravity_ft_s2"])], src)
    table("env_nasa_sph.ref.csv",
          [("g_sph", mu / np.sum(r * r, axis=1))],
          "NumPy: mu/|r|^2 at NASA's positions (make_refs.py env_nasa)")


# ---- the atmosphere ---------------------------------------------------------

# U.S. Standard Atmosphere, 1976 (NOAA-S/T 76-1562), Part 4, its tables
# of the atmosphere's properties as printed (T in K to 3 decimals; p in
# Pa and rho in kg/m^3 to 6 digits; a in m/s to 3 decimals): Table I
# (geometric altitude, metric units) at round geometric heights z, and
# the standard's geopotential-altitude table at round geopotential
# heights H, converted here to z = r0 H/(r0 - H).  As transcribed from
# the standard into the test data of the ambiance package
# (github.com/airinnova/ambiance, tests/table_data.py).
#           z or H [m]  T [K]     p [Pa]      rho [kg/m^3]  a [m/s]
TABLE = [
    ("z", -5000, 320.676, 1.77762e5, 1.93113, 358.986),
    ("z", -2500, 304.406, 1.35205e5, 1.54731, 349.761),
    ("z", 0, 288.150, 1.01325e5, 1.22500, 340.294),
    ("z", 1000, 281.651, 8.98763e4, 1.11166, 336.435),
    ("z", 2000, 275.154, 7.95014e4, 1.00655, 332.532),
    ("z", 11000, 216.774, 2.26999e4, 3.64801e-1, 295.154),
    ("z", 15000, 216.650, 1.21118e4, 1.94755e-1, 295.069),
    ("z", 20000, 216.650, 5.52929e3, 8.89097e-2, 295.069),
    ("z", 25000, 221.552, 2.54921e3, 4.00837e-2, 298.389),
    ("H", 11000, 216.650, 2.26320e4, 3.63918e-1, 295.069),
    ("H", 20000, 216.650, 5.47487e3, 8.80345e-2, 295.069),
    ("H", 32000, 228.650, 8.68014e2, 1.32249e-2, 303.131),
    ("H", 41000, 253.850, 2.42394e2, 3.32646e-3, 319.399),
    ("H", 47000, 270.650, 1.10906e2, 1.42752e-3, 329.799),
    ("H", 50000, 270.650, 7.59443e1, 9.77519e-4, 329.799),
    ("H", 51000, 270.650, 6.69384e1, 8.61600e-4, 329.799),
    ("H", 61000, 242.650, 1.76605e1, 2.53548e-4, 312.274),
    ("H", 71000, 214.650, 3.95639e0, 6.42105e-5, 293.704),
    ("H", 75000, 206.650, 2.06790e0, 3.48604e-5, 288.179),
    ("H", 80000, 196.650, 8.86272e-1, 1.57004e-5, 281.120),
]

R0 = 6356766.0
G0 = 9.80665
M0 = 0.0289644
RSTAR = 8.31432
LAYERS = [  # H_b [m], T_b [K], lapse [K/m]
    (0, 288.15, -0.0065), (11000, 216.65, 0.0), (20000, 216.65, 0.001),
    (32000, 228.65, 0.0028), (47000, 270.65, 0.0), (51000, 270.65, -0.0028),
    (71000, 214.65, -0.002)]


def layer_p(pb, tb, lb, dh):
    """The pressure dh above the base of a layer."""
    if lb == 0:
        return pb * math.exp(-G0 * M0 * dh / (RSTAR * tb))
    return pb * (tb / (tb + lb * dh)) ** (G0 * M0 / (RSTAR * lb))


def us76(z):
    """The standard's equations (geopotential height, temperature,
    pressure in its two forms, density, speed of sound), each layer's
    base pressure from the one below: what docs/blocks.md specifies,
    written out independently of brt_env.h in Python's floats.  The
    first layer goes on below 0, the last above 84.852 km."""
    H = R0 * z / (R0 + z)
    i = max([k for k, (hb, _, _) in enumerate(LAYERS) if hb <= H] or [0])
    p = 101325.0
    for k in range(i):
        hb, tb, lb = LAYERS[k]
        p = layer_p(p, tb, lb, LAYERS[k + 1][0] - hb)
    hb, tb, lb = LAYERS[i]
    T = tb + lb * (H - hb)
    P = layer_p(p, tb, lb, H - hb)
    return T, P, P * M0 / (RSTAR * T), math.sqrt(1.4 * RSTAR * T / M0)


def english(T, P, rho, a):
    return (T * 1.8, P * FT ** 2 / 4.4482216152605,
            rho * FT ** 3 / 14.593902937206364, a / FT)


def atmos_cols(si, en):
    cols = []
    if si is not None:
        si = np.array(si)
        cols += [("lnT_K", log(si[:, 0])), ("lnp_Pa", log(si[:, 1])),
                 ("lnrho_kg_m3", log(si[:, 2])),
                 ("lna_m_s", log(si[:, 3]))]
    if en is not None:
        en = np.array(en)
        cols += [("lnT_dgR", log(en[:, 0])),
                 ("lnp_lbf_ft2", log(en[:, 1])),
                 ("lnrho_slug_ft3", log(en[:, 2])),
                 ("lna_ft_s", log(en[:, 3]))]
    return cols


def env_atmos():
    z = np.array([h if k == "z" else R0 * h / (R0 - h)
                  for k, h, *_ in TABLE])
    table("env_atmos_table.in.csv", [("z_m", z)])
    table("env_atmos_table.ref.csv",
          atmos_cols([row[2:] for row in TABLE], None),
          "U.S. Standard Atmosphere 1976, Part 4: Table I and the "
          "geopotential-altitude table (make_refs.py TABLE)")

    for sim in ("05", "04"):
        s = nasa("atmos01_sim%s.csv" % sim)
        table("env_atmos_sim%s.in.csv" % sim, [("z_ft", s["altitudeMsl_ft"])])
        table("env_atmos_sim%s.ref.csv" % sim,
              atmos_cols(None, np.array([s["ambientTemperature_dgR"],
                                         s["ambientPressure_lbf_ft2"],
                                         s["airDensity_slug_ft3"],
                                         s["speedOfSound_ft_s"]]).T),
              "NASA/TM-2015-218675 check case Atmos_01, SIM %s "
              "(nasa/atmos01_sim%s.csv)" % (sim, sim))

    # the sweep: -6 km to 100 km geometric, every layer's base and 1 mm
    # either side of it, 84.852 km geopotential and beyond
    zs = list(np.linspace(-6000.0, 100000.0, 213))
    for hb, _, _ in LAYERS[1:] + [(84852, 0, 0)]:
        zb = R0 * hb / (R0 - hb)
        zs += [zb - 1e-3, zb, zb + 1e-3]
    zs = np.array(zs)
    si = [us76(v) for v in zs]
    en = [english(*us76(v)) for v in zs]
    table("env_atmos_sweep.in.csv", [("z_m", zs), ("z_ft", zs / FT)])
    table("env_atmos_sweep.ref.csv", atmos_cols(si, en),
          "the standard's layer equations in Python (make_refs.py us76)")


# ---- AirData and MatrixMultiply ---------------------------------------------

def env_air():
    n = 200
    rng = np.random.default_rng(2015)
    vb = rng.normal(size=(n, 3)) * [200, 30, 40] + [150, 0, 10]
    ang = rng.uniform(-np.pi, np.pi, size=(n, 3)) * [1, 0.5, 1]
    C = np.transpose(Rotation.from_euler("ZYX", ang[:, ::-1]).as_matrix(),
                     (0, 2, 1)).reshape(n, 9)
    wind = rng.normal(size=(n, 3)) * 15
    rho = rng.uniform(1e-4, 1.3, size=n)
    a = rng.uniform(280, 345, size=n)
    # chosen rows: still air at rest (V = 0: beta 0, alpha atan2(0, 0) = 0),
    # no wind, flight along each body axis, straight up and down
    vb[0], wind[0] = 0, 0
    wind[1:4] = 0
    vb[1], vb[2], vb[3] = [100, 0, 0], [0, 50, 0], [0, 0, -20]
    vb[4], wind[4], C[4] = [0, 0, 0], [0, 0, 10], np.eye(3).ravel()
    A = rng.normal(size=(n, 12))
    u3 = rng.normal(size=(n, 3))
    u4 = rng.normal(size=(n, 4))
    va = vb - np.einsum("nij,nj->ni", C.reshape(n, 3, 3), wind)
    V = np.linalg.norm(va, axis=1)
    with np.errstate(invalid="ignore", divide="ignore"):
        beta = np.where(V > 0, asin(np.where(V > 0, va[:, 1] / V, 0.0)), 0.0)
    A34 = A.reshape(n, 3, 4)
    A43 = A.reshape(n, 4, 3)
    table("env_air.in.csv", [("vb", vb), ("C", C), ("wind", wind),
                             ("rho", rho), ("a", a), ("A", A), ("u3", u3),
                             ("u4", u4)])
    table("env_air.ref.csv",
          [("v_air", va), ("V", V), ("alpha", atan2(va[:, 2], va[:, 0])),
           ("beta", beta), ("qbar", 0.5 * rho * V ** 2), ("mach", V / a),
           ("y_mm3", np.einsum("nij,nj->ni", A34, u4)),
           ("y_mm3t", np.einsum("nji,nj->ni", A34, u3)),
           ("y_mm4", np.einsum("nij,nj->ni", A43, u3)),
           ("y_mm4t", np.einsum("nji,nj->ni", A43, u4))],
          "NumPy (make_refs.py env_air)")


if __name__ == "__main__":
    if len(sys.argv) == 3 and sys.argv[1] == "--nasa":
        copy_nasa(sys.argv[2])
    env_rot()
    env_geo()
    env_nasa()
    env_atmos()
    env_air()
