# This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).
"""Gresho vortex (a stationary inviscid vortex): the velocity error at
t = 1 against the Taylor-Green vortex's at the same dx and scheme.

Set-up: the periodic box [-0.5, 0.5]^2, rho0 = 1, the Gresho-Chan (1990)
vortex, an exact steady solution of the Euler equations:

    u_theta = 5 r (r < 0.2),  2 - 5 r (0.2 <= r < 0.4),  0 (r >= 0.4)
    p = p_b + 12.5 r^2 + 2 - 4 ln 2                     (r < 0.2)
        p_b + 12.5 r^2 - 20 r + 4 ln(r/0.4) + 6        (0.2 <= r < 0.4)
        p_b                                            (r >= 0.4)

(dp/dr = rho u_theta^2/r, p = p_b outside the vortex; the lowest
pressure, at the centre, is p_b - 0.773), both from expressions of the
start time (README, Initial conditions), written without conditionals:
u_theta/r = max(0, min(5 r, 2 - 5 r))/r and p from the clamped radii
min(r, 0.2) and min(max(r, 0.2), 0.4).  The start time is checked
against the formulas to round-off.  The peak velocity is 1 (at r = 0.2).

The comparison: the Taylor-Green vortex u = -cos(2 pi x) sin(2 pi y),
v = sin(2 pi x) cos(2 pi y) on the unit square (peak velocity 1, also an
exact steady Euler solution), run in the same test with the same dx,
scheme, c0, background pressure and end time.  For both, at every write,
L1 = mean over the particles of |u_i - u_exact(x_i)| (vector difference,
over the peak velocity 1).  Target: L1 of the vortex at t = 1 no larger
than the Taylor-Green vortex's at t = 1.  The vortex is harder: its
velocity gradient jumps at r = 0.2 and 0.4, and its outer ring r > 0.4 is
at rest, so particle noise there is not swept away.  Also printed, not
asserted: the pressure L1 (over the pressure drop 0.773; Taylor-Green's
over its amplitude 0.5; both after removing the mean offset, which is
printed: a drift of the mean pressure), the smallest
pair distance over dx, the vortex's angular momentum drift.

Default scheme: the row "internal vortical flows with negative pressure
(Taylor-Green, cavities, wakes)" of doc/switches.md: shifting { type
fickian; } (the model's default A) and a background pressure (p_b = 1, as
tests/cases/taylorGreen; p > 0 everywhere: 0.227 at the centre), linear
EOS c0 = 10 (10 U), Wendland C2 h/dx 2, kickDriftKick, no density
diffusion, inviscid (viscosity none: both solutions are inviscid); n = 50
particles per unit length (dx = 0.02, as tests/cases/taylorGreen;
quick, a few s), SPH_GV_FULL=1: n = 100.

Measured (current scheme, OMP_NUM_THREADS=1 on the shared 2-core machine;
L1 at t = 1, vortex against Taylor-Green):
    default n 50 (about 15 s): 0.0312 against 0.2544 (ratio 0.12, passes);
        pressure L1 0.120 of the drop, mean pressure +0.38 (Taylor-Green's
        +3.81: the inviscid Taylor-Green run with the model's A = 2 is
        poor, its smallest pair 0.36 dx)
    full n 100: 0.0201 against 0.0691 (ratio 0.29, passes); smallest pair
        0.60 / 0.61 dx
    variations at n 50:
        SPH_GV_SHIFT_A=40 (tests/cases/taylorGreen's A): 0.0214 against
            0.0579 (ratio 0.37); at n 100 both worse than with A = 2:
            0.0703 against 0.0941 (ratio 0.75; mean pressure +2.5, +2.9)
        SPH_GV_SHIFT=none: 0.0827 against 0.6530 (ratio 0.13; the
            Taylor-Green particles pair, 0.025 dx)
    The vortex meets the target with every scheme tried; Taylor-Green is
    the harder of the two at these dx.

Knobs (SPH_GV_*; unset = default): N, FULL=1, KERNEL, HDX, C0, PB,
VISC (type or block; laminar takes SPH_GV_NU, 1e-3: then the vortex is no
longer exact, the Taylor-Green reference decays as exp(-8 pi^2 nu t)),
SHIFT (type word or block dict literal), SHIFT_A, DIFF (type or block),
DIFF_DELTA, SCHEME (timeScheme type), TIC=1, TEND (1), WRITE (0.1),
EXTRA (dict literal merged into sphProperties of both runs,
tests/cases/lib/schemeKnobs.py), TOL_RATIO (1: the vortex's L1 over
Taylor-Green's at most this), NAME (prefix of the case folders).
"""
import os
import sys
import time
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "lib"))
from sphcase import Case, Checks, np  # noqa: E402
from schemeKnobs import env, block, extra, describe  # noqa: E402

P = "GV"
full = env(P, "FULL", 0, int) == 1
n = env(P, "N", 100 if full else 50, int)
hdx = env(P, "HDX", 2.0)
kernel = os.environ.get("SPH_GV_KERNEL") or "wendlandC2"
c0 = env(P, "C0", 10.0)
pb = env(P, "PB", 1.0)
tEnd = env(P, "TEND", 1.0)
tWrite = env(P, "WRITE", 0.1)
tolRatio = env(P, "TOL_RATIO", 1.0)
if n < 8 or n % 2 or hdx <= 0 or tEnd <= 0 or not 0 < tWrite <= tEnd:
    sys.exit("FAIL: need SPH_GV_N even >= 8, SPH_GV_HDX > 0, 0 < SPH_GV_WRITE <= SPH_GV_TEND")
dx = 1.0/n
nu = 0.0
visc = block(P, "VISC", {"type": "none"})
if visc["type"] == "laminar":
    visc.setdefault("nu", env(P, "NU", 1e-3))
    nu = visc["nu"]
elif visc["type"] == "artificial":
    visc.setdefault("alpha", env(P, "ALPHA", 0.02))
shift = block(P, "SHIFT", {"type": "fickian"})
if os.environ.get("SPH_GV_SHIFT_A"):
    shift["A"] = env(P, "SHIFT_A", 2.0)
diff = block(P, "DIFF", {"type": "none"})
if diff["type"] != "none":
    diff.setdefault("delta", env(P, "DIFF_DELTA", 0.1))


def scheme(lo, hi):
    sph = {"dimension": 2, "dx": dx, "logInterval": 5000,
           "kernel": {"type": kernel, "hdx": hdx},
           "fluid": {"rho0": 1.0, "equationOfState": {"type": "linear", "c0": c0, "Uref": 1.0,
                                                      "backgroundPressure": pb},
                     "viscosity": dict(visc)},
           "densityDiffusion": dict(diff),
           "timeScheme": {"type": os.environ.get("SPH_GV_SCHEME") or "kickDriftKick"},
           "shifting": dict(shift),
           "domain": {"min": (lo, lo, 0), "max": (hi, hi, 0), "periodic": ["x", "y"]}}
    if env(P, "TIC", 0, int) == 1:
        sph["tensileInstabilityControl"] = True
    return extra(P, sph)


# The Gresho vortex: u_theta/r and p - p_b, as expressions and in numpy
R = "hypot(x, y)"
W = "max(0, min(5*%s, 2 - 5*%s))/max(%s, 1e-12)" % (R, R, R)
R1, R2 = "min(%s, 0.2)" % R, "min(max(%s, 0.2), 0.4)" % R
PEXPR = "12.5*%s^2 - 0.5 + 12.5*%s^2 - 20*%s + 4*log(%s) + 6 - 4*log(0.4)" % (R1, R2, R2, R2)
UEXPR = "vector(-(%s)*y, (%s)*x, 0)" % (W, W)
DP = 2 - 4*np.log(2)          # p(0) - p_b = -0.773


def gresho(x, y):
    r = np.hypot(x, y)
    ut = np.where(r < 0.2, 5*r, np.where(r < 0.4, 2 - 5*r, 0.0))
    p = np.where(r < 0.2, 12.5*r**2 + 2 - 4*np.log(2),
                 np.where(r < 0.4, 12.5*r**2 - 20*r + 4*np.log(np.maximum(r, 1e-300)/0.4) + 6, 0.0))
    rs = np.maximum(r, 1e-300)
    return -ut*y/rs, ut*x/rs, p


def taylor_green(x, y, t):
    d = np.exp(-8*np.pi**2*nu*t)
    return (-d*np.cos(2*np.pi*x)*np.sin(2*np.pi*y), d*np.sin(2*np.pi*x)*np.cos(2*np.pi*y),
            -0.25*d*d*(np.cos(4*np.pi*x) + np.cos(4*np.pi*y)))


def min_pair(x, L):
    dmin = np.inf
    for k0 in range(0, len(x), 400):
        dd = x[k0:k0 + 400, None, :] - x[None, :, :]
        dd -= L*np.round(dd/L)
        r = np.sqrt((dd**2).sum(axis=2))
        r[r == 0] = np.inf
        dmin = min(dmin, r.min())
    return dmin


prefix = os.environ.get("SPH_GV_NAME") or "stationaryVortex" + ("" if n == 50 else "_n%d" % n)
runs = {}
for label, lo, hi, region in (
        ("gresho", -0.5, 0.5, {"velocity": {"type": "expression", "U": '"%s"' % UEXPR},
                               "pressure": {"type": "expression", "p": '"%s"' % PEXPR}}),
        ("taylorGreen", 0.0, 1.0, {"velocity": {"type": "taylorGreen", "U": 1.0, "L": 1.0}})):
    sph = scheme(lo, hi)
    case = Case("%s_%s" % (prefix, label))
    case.setup({"endTime": tEnd, "writeInterval": tWrite, "maxCo": 0.25}, sph,
               {"regions": {"fluid": dict({"type": "fluid", "min": (lo, lo, 0), "max": (hi, hi, 0)}, **region)}})
    print("%s: n %d (dx %g), to t = %g; scheme: %s" % (label, n, dx, tEnd, describe(sph)))
    case.run("sphSetParticles")
    t0 = time.time()
    rc = case.run("sphFoam", check=False)
    wall = time.time() - t0
    hist = []
    for t, tn in case.times():
        cl = case.cloud(tn, fields=("U", "p", "rho", "mass", "type"))
        x, y = cl["positions"][:, 0], cl["positions"][:, 1]
        if label == "gresho":
            ue, ve, pe = gresho(x, y)
            pOff = (cl["p"] - pb - pe).mean()                 # drift of the mean pressure
            L1p = np.abs(cl["p"] - pb - pe - pOff).mean()/abs(DP)
            Lz = (cl["mass"]*(x*cl["U"][:, 1] - y*cl["U"][:, 0])).sum()
        else:
            ue, ve, pe = taylor_green(x, y, t)
            pOff = (cl["p"] - pb - pe).mean()
            L1p = np.abs(cl["p"] - pb - pe - pOff).mean()/0.5
            Lz = np.nan
        err = np.hypot(cl["U"][:, 0] - ue, cl["U"][:, 1] - ve)
        hist.append((t, err.mean(), L1p, pOff, min_pair(cl["positions"][:, :2], hi - lo)/dx, Lz,
                     bool(np.isfinite(cl["U"]).all() and np.isfinite(cl["positions"]).all()), len(x)))
    runs[label] = {"rc": rc, "wall": wall, "hist": hist, "n0": hist[0][7] if hist else 0}
    if label == "gresho" and hist:
        cl = case.cloud(case.times()[0][1], fields=("U", "p", "type"))
        ue, ve, pe = gresho(cl["positions"][:, 0], cl["positions"][:, 1])
        runs[label]["icU"] = np.abs(cl["U"][:, :2] - np.column_stack([ue, ve])).max()
        runs[label]["icP"] = np.abs(cl["p"] - pb - pe).max()
    for t, L1, L1p, pOff, dmin, Lz, ok, npart in hist:
        print("  %-11s t = %.2f  L1(u) = %.5f  L1(p) = %.4f (mean offset %+.4f)  min pair %.3f dx%s" % (
            label, t, L1, L1p, pOff, dmin, "" if np.isnan(Lz) else "  L_z/L_z0 - 1 = %+.2e" % (Lz/hist[0][5] - 1)))
    print("  sphFoam %.1f s" % wall)

c = Checks()
g, tg = runs["gresho"], runs["taylorGreen"]
for label, r in runs.items():
    last = r["hist"][-1] if r["hist"] else (0,)
    c.check("%s: sphFoam ran to t = %g, fields finite, no particle removed" % (label, tEnd),
            r["rc"] == 0 and abs(last[0] - tEnd) < 1e-6*tEnd and all(h[6] for h in r["hist"])
            and all(h[7] == r["n0"] for h in r["hist"]), "(exit %d)" % r["rc"])
if "icU" in g:
    c.check("vortex start time: U and p equal the Gresho formulas (expressions, to round-off)",
            g["icU"] < 1e-9 and g["icP"] < 1e-9, "(max |dU| %.1e, max |dp| %.1e)" % (g["icU"], g["icP"]))
if g["hist"] and tg["hist"]:
    eg, et = g["hist"][-1][1], tg["hist"][-1][1]
    c.check("vortex L1 velocity error at t = %g no larger than %g x Taylor-Green's at the same dx" % (tEnd, tolRatio),
            eg <= tolRatio*et, "(vortex %.5f, Taylor-Green %.5f, ratio %.2f)" % (eg, et, eg/et))
c.finish()
