# This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).
"""Monaghan's elliptical drop (J.J. Monaghan, J. Comput. Phys. 110 (1994)
399-406): the semi-axes of a stretching free drop against the ODE of the
incompressible solution, and no pairing.

Set-up: a 2D circular drop of radius 1 m, rho0 = 1, no gravity, no walls,
free surface all round, the initial velocity (-A0 x, A0 y), A0 = 100 1/s,
and the incompressible pressure of that flow.  Derivation: the linear
field u = -A(t) x, v = A(t) y keeps an ellipse x^2/a^2 + y^2/b^2 <= 1 an
ellipse (da/dt = -A a, db/dt = A b, so a b = 1); its acceleration is
Du/Dt = (A^2 - A') x, Dv/Dt = (A^2 + A') y, hence

    p = p0 - rho/2 [(A^2 - A') x^2 + (A^2 + A') y^2],

and p = 0 on the ellipse needs (A^2 - A') a^2 = (A^2 + A') b^2, i.e.

    dA/dt = A^2 (a^2 - b^2)/(a^2 + b^2),
    p = rho A^2 a^2 b^2/(a^2 + b^2) (1 - x^2/a^2 - y^2/b^2)   (>= 0 inside).

At t = 0 (a = b = 1, A' = 0): p = rho A0^2/2 (1 - x^2 - y^2) = 5000 (1 - x^2
- y^2) Pa, the issue's example (it is right).  The ODE is integrated by
RK4 (1e-7 s steps); b(0.0076 s) = 1.9445, a = 0.5143, A = 70.3 1/s (the
end of Monaghan's run).

Measured at every write (every 0.0002 s): the semi-axes of the SPH drop
from its second moments about the centre of mass, a_SPH = sqrt(I_xx(t) /
I_xx(0)), b_SPH = sqrt(I_yy(t)/I_yy(0)) (mass-weighted: for the exact flow
every material point moves as (a x0, b y0), so this is exact for any
start distribution; it is the least-squares ellipse of the particles),
and the shape error max(|a_SPH - a|, |b_SPH - b|)/b (over the semi-major
axis); the smallest distance between two particles over dx (the exact
flow maps the start lattice affinely, so its own smallest pair is a(t) dx,
0.514 dx at the end: 0.3 dx is below it, a pairing of the scheme's own);
printed only:
the farthest particle along y against b times its start value, the
particle-wise error |x_i - (a x0_i, b y0_i)| (by origId) and I_xy.  Checks:
shape error within 1 % of the semi-major axis at every write; smallest
pair distance above 0.3 dx at every write (anti-pairing); every particle
kept (the domain, [-2.5, 2.5] x [-3, 3], is larger than the drop gets),
fields finite.

Default scheme: the "strained free surfaces" row of doc/switches.md
(tensileInstabilityControl yes, delta-plus shifting R 0.4), Fourtakas
density diffusion delta 0.1 and a small artificial viscosity alpha = 0.02
(the benchmark's value); Tait gamma 7, c0 = 1400 m/s (Mach 0.1 of the tip
speed at the end), Wendland C2 h/dx 2, kickDriftKick; the start
distribution is sphPacking's cut lattice (-lattice: points (i + 1/2) dx
within the circle).  Default 40 particles per radius (dx = 0.025, 5,024
particles, quick); SPH_ED_FULL=1: 100 (31,428 particles).

Measured (OMP_NUM_THREADS=1 on the shared 2-core machine):
    default n 40: shape error at most 0.440 %, smallest pair 0.612 dx
        (I_xy 2e-6: the shift breaks the symmetry slightly); n 100
        (sphFoam 90 s): 0.250 %, 0.640 dx
    without TIC and shifting (SPH_ED_TIC=0 SPH_ED_SHIFT=none, the
        free-surface impact row): n 40 shape 0.334 % but smallest pair
        0.171 dx (FAILS 0.3 dx; the exact flow's own is 0.514 dx): the
        pairs form in the second and third rows under the surface
        (ellipse radius 0.90-0.95: a third of those particles closer than
        0.4 dx), where the truncated kernel gives p < 0 (down to -920 Pa
        against p0 = 5000 Pa): the tensile instability of the outer rows;
        n 100 0.346 %, 0.165 dx (FAILS)
    SPH_ED_TIC=0 SPH_ED_SHIFT=none SPH_ED_DIFF=none: shape 0.348 %,
        smallest pair 0.011 dx (the density diffusion delays the pairing,
        does not prevent it)
    SPH_ED_TIC=0 SPH_ED_SHIFT=none SPH_ED_SETUP=packed (sphPacking's
        packed circle): 0.362 %, 0.166 dx (fails as the lattice start)

Knobs (SPH_ED_*; unset = default): N (particles per radius), FULL=1,
KERNEL, HDX, C0, A0, TEND (0.0076), WRITE (0.0002), VISC (type word or
block: artificial with SPH_ED_ALPHA 0.02, laminar with SPH_ED_NU, none),
DIFF (type or block), DIFF_DELTA, SHIFT (type or block), SHIFT_A, SHIFT_R,
TIC (1; 0 off), PB (backgroundPressure), SCHEME (timeScheme type), SETUP (lattice
| packed: sphPacking's packed circle), TOL_SHAPE (0.01), TOL_PAIR (0.3),
EXTRA (dict literal merged into sphProperties, tests/cases/lib/
schemeKnobs.py), NAME (case folder).
"""
import os
import sys
import time
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "lib"))
from sphcase import Case, Checks, np  # noqa: E402
from schemeKnobs import env, block, extra, describe  # noqa: E402

P = "ED"
full = env(P, "FULL", 0, int) == 1
n = env(P, "N", 100 if full else 40, int)
hdx = env(P, "HDX", 2.0)
kernel = os.environ.get("SPH_ED_KERNEL") or "wendlandC2"
c0 = env(P, "C0", 1400.0)
A0 = env(P, "A0", 100.0)
tEnd = env(P, "TEND", 0.0076)
tWrite = env(P, "WRITE", 0.0002)
setup = os.environ.get("SPH_ED_SETUP") or "lattice"
tolShape = env(P, "TOL_SHAPE", 0.01)
tolPair = env(P, "TOL_PAIR", 0.3)
if n < 4 or hdx <= 0 or tEnd <= 0 or not 0 < tWrite <= tEnd or setup not in ("lattice", "packed"):
    sys.exit("FAIL: need SPH_ED_N >= 4, SPH_ED_HDX > 0, 0 < SPH_ED_WRITE <= SPH_ED_TEND, SPH_ED_SETUP lattice|packed")
R, rho0 = 1.0, 1.0
dx = R/n


def ode(tEnd, dt=1e-7):
    """(t, a, b, A) of the incompressible drop, RK4, sampled every step."""
    def f(s):
        a, b, A = s
        return np.array([-A*a, A*b, A*A*(a*a - b*b)/(a*a + b*b)])
    s = np.array([1.0, 1.0, A0])
    out = [(0.0, 1.0, 1.0, A0)]
    m = int(np.ceil(tEnd/dt))
    h = tEnd/m
    for i in range(m):
        k1 = f(s); k2 = f(s + h/2*k1); k3 = f(s + h/2*k2); k4 = f(s + h*k3)
        s = s + h/6*(k1 + 2*k2 + 2*k3 + k4)
        out.append(((i + 1)*h, s[0], s[1], s[2]))
    return np.array(out)


visc = block(P, "VISC", {"type": "artificial", "alpha": env(P, "ALPHA", 0.02)})
if visc["type"] == "laminar":
    visc.setdefault("nu", env(P, "NU", 1e-3))
diff = block(P, "DIFF", {"type": "fourtakas", "delta": env(P, "DIFF_DELTA", 0.1)})
shift = block(P, "SHIFT", {"type": "deltaPlus", "R": 0.4})
for key in ("A", "R"):
    if os.environ.get("SPH_ED_SHIFT_" + key):
        shift[key] = env(P, "SHIFT_" + key, 1.0)
eos = {"type": "tait", "c0": c0, "Uref": 1.37*A0*R}     # the tip speed A b at the end
if os.environ.get("SPH_ED_PB"):
    eos["backgroundPressure"] = env(P, "PB", 0.0)
sph = {"dimension": 2, "dx": dx, "logInterval": 5000,
       "kernel": {"type": kernel, "hdx": hdx},
       "fluid": {"rho0": rho0, "equationOfState": eos, "viscosity": visc},
       "densityDiffusion": diff,
       "timeScheme": {"type": os.environ.get("SPH_ED_SCHEME") or "kickDriftKick"},
       "shifting": shift,
       "domain": {"min": (-2.5, -3, 0), "max": (2.5, 3, 0)}}
if env(P, "TIC", 1, int) == 1:
    sph["tensileInstabilityControl"] = True
sph = extra(P, sph)

name = os.environ.get("SPH_ED_NAME") or "ellipticalDrop" + ("" if n == 40 else "_n%d" % n)
case = Case(name)
case.setup({"endTime": tEnd, "writeInterval": tWrite, "maxCo": 0.25}, sph, {"regions": {}})
drop = {"type": "fluid", "shape": {"type": "sphere", "centre": (0, 0, 0), "radius": R},
        "velocity": {"type": "expression", "U": '"vector(%r*x, %r*y, 0)"' % (-A0, A0)},
        "pressure": {"type": "expression", "p": '"%r*(1 - x*x - y*y)"' % (0.5*rho0*A0*A0)}}
case.write("system/sphPackingDict", "dictionary",
           {"regions": {"drop": drop}, "packing": {"maxIter": 2000, "logInterval": 500, "freeSurface": "none"}})
print("elliptical drop: R %g, A0 %g, n %d per radius (dx %g), %s start, to t = %g; scheme: %s"
      % (R, A0, n, dx, setup, tEnd, describe(sph)))
if setup == "lattice":
    case.run("sphPacking", "-lattice")
else:
    case.run("sphPacking")
t0 = time.time()
rc = case.run("sphFoam", check=False)
wall = time.time() - t0
sol = ode(tEnd)


def exact(t):
    return np.interp(t, sol[:, 0], sol[:, 1]), np.interp(t, sol[:, 0], sol[:, 2])


def min_pair(x, d):
    """Smallest distance between two points of x (M, 2), exact when below d
    (cells of side d, the 3 x 3 stencil, vectorised over cell slots)."""
    ij = np.floor((x - x.min(axis=0))/d).astype(np.int64) + 1
    nx, ny = ij.max(axis=0) + 2
    key = ij[:, 0]*ny + ij[:, 1]
    order = np.argsort(key, kind="stable")
    ks = key[order]
    start = np.searchsorted(ks, np.arange(nx*ny))
    count = np.searchsorted(ks, np.arange(nx*ny), side="right") - start
    slots = count.max()
    grid = -np.ones((nx*ny, slots), dtype=np.int64)
    rank = np.arange(len(ks)) - start[ks]
    grid[ks, rank] = order
    best = np.inf
    for ox in (-1, 0, 1):
        for oy in (-1, 0, 1):
            nb = key + ox*ny + oy
            for s in range(slots):
                j = grid[nb, s]
                ok = (j >= 0) & (j != np.arange(len(x)))
                if ok.any():
                    r = np.hypot(*(x[ok] - x[j[ok]]).T)
                    best = min(best, r.min())
    return best


c = Checks()
times = case.times()
c.check("sphFoam ran to t = %g" % tEnd, rc == 0 and times and abs(times[-1][0] - tEnd) < 1e-6*tEnd,
        "(exit %d, last write %s)" % (rc, times[-1][1] if times else "none"))
if not times:
    c.finish()
hist = []
ref = None
for t, tn in times:
    cl = case.cloud(tn, fields=("U", "p", "mass", "type", "origId"))
    x, m = cl["positions"][:, :2], cl["mass"]
    ids = cl["origId"].astype(np.int64)
    xc = x - (m[:, None]*x).sum(axis=0)/m.sum()
    Ixx, Iyy, Ixy = (m*xc[:, 0]**2).sum(), (m*xc[:, 1]**2).sum(), (m*xc[:, 0]*xc[:, 1]).sum()
    if ref is None:
        ref = {"Ixx": Ixx, "Iyy": Iyy, "ymax": np.abs(xc[:, 1]).max(), "n": len(x),
               "x0": dict(zip(ids, map(tuple, xc)))}
    a, b = exact(t)
    aS, bS = np.sqrt(Ixx/ref["Ixx"]), np.sqrt(Iyy/ref["Iyy"])
    x0 = np.array([ref["x0"].get(i, (np.nan, np.nan)) for i in ids])
    perr = np.hypot(xc[:, 0] - a*x0[:, 0], xc[:, 1] - b*x0[:, 1])
    hist.append({"t": t, "a": a, "b": b, "aS": aS, "bS": bS,
                 "shape": max(abs(aS - a), abs(bS - b))/max(a, b),
                 "bFar": np.abs(xc[:, 1]).max()/ref["ymax"], "Ixy": Ixy/np.sqrt(Ixx*Iyy),
                 "dmin": min_pair(x, dx)/dx, "perrMean": np.nanmean(perr)/b, "perrMax": np.nanmax(perr)/b,
                 "n": len(x), "finite": bool(np.isfinite(x).all() and np.isfinite(cl["U"]).all()),
                 "pmin": cl["p"].min()})
print("   t [ms]   a ODE   a SPH    b ODE   b SPH   shape err  b far/b   I_xy     min pair (exact flow)"
      "  particle err mean/max (of b)  p_min")
for h in hist:
    print("  %6.3f  %.4f  %.4f   %.4f  %.4f   %.3f %%   %+.3f %%  %+.1e  %.3f dx (%.3f)  %.4f / %.4f  %.0f" % (
        1e3*h["t"], h["a"], h["aS"], h["b"], h["bS"], 100*h["shape"], 100*(h["bFar"]/h["b"] - 1), h["Ixy"],
        h["dmin"], min(h["a"], h["b"]), h["perrMean"], h["perrMax"], h["pmin"]))
worst = max(hist, key=lambda h: h["shape"])
dmin = min(hist, key=lambda h: h["dmin"])
print("  largest shape error %.3f %% of the semi-major axis (t = %.4f); smallest pair %.3f dx (t = %.4f); "
      "sphFoam %.1f s for %d particles" % (100*worst["shape"], worst["t"], dmin["dmin"], dmin["t"], wall, ref["n"]))
c.check("every particle kept, fields finite", all(h["n"] == ref["n"] and h["finite"] for h in hist))
c.check("shape error within %g %% of the semi-major axis at every write (semi-axes from the second moments "
        "against the ODE)" % (100*tolShape), worst["shape"] < tolShape,
        "(max %.3f %% at t = %.4f; b SPH %.4f, ODE %.4f at the end)"
        % (100*worst["shape"], worst["t"], hist[-1]["bS"], hist[-1]["b"]))
c.check("smallest pair distance above %g dx at every write" % tolPair, dmin["dmin"] > tolPair,
        "(%.3f dx at t = %.4f)" % (dmin["dmin"], dmin["t"]))
c.finish()
