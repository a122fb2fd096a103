# This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).
"""Pressure waves at a pressure outlet: fixed pressure against
'nonReflecting yes' (pressureOutlet.H).

1. An acoustic pulse in a uniform stream: a channel L = 4 m long, H = 0.2 m
   wide (free-slip walls, dx = 0.02 m), water (rho0 = 1000, c0 = 20) moving
   at U0 = 1 m/s from a velocity inlet to a pressure outlet (p = 0).  The
   inlet adds a sin^2 pulse of 0.05 U0 lasting 0.05 s, a pressure wave of
   rho0 c0 0.05 U0 = 1000 Pa (twice the dynamic pressure q = rho0 U0^2/2)
   that runs down the channel at c0 + U0.  A probe at x = 1.5 m sees it
   pass at t = 0.09..0.14 s and, after its reflection at the outlet,
   again at 0.34..0.42 s (the reflection at the inlet comes back later);
   each wave is measured against the level before it arrives.
     - fixed pressure: the wave comes back inverted, |R| > 0.8 (the
       reflection coefficient, reflected over incident amplitude);
     - non-reflecting (lInf = 40 m): |R| < 0.05, the reflected wave below
       5 % of the dynamic pressure (theory for this pulse: K/(2 omega),
       about 0.005; the rest is the buffer's interpolation);
     - a restart in the middle of the reflection (t = 0.25 s) reproduces
       the uninterrupted run at 0.3 s (positions within 1e-9 m): the
       outlet's invariants are written and read back.
2. The Poiseuille channel of openChannel (Re = 10, n = 20, the profile
   from the start, 6 s) with the non-reflecting outlet (lInf = 10 m,
   K = c0/lInf = 2 /s, 6 time constants 2/K): the pressure of the fluid
   at the outlet (the line fit of p over the middle half, at x = L) within
   5 % of the channel's pressure drop of p_out (fixed pressure: 8.5 %,
   the jump at the plane; no relaxation: the drop itself), the profile
   within 2 % of the analytic one and dp/dx within 5 %.
3. Still water 0.5 m deep in a tank closed on the left and open on the
   right through a pressure outlet whose profile is the hydrostatic
   pressure rho0 g (H - y) (gravity, a free surface), 2 s: the water
   stays at rest (max |U| below 2 % of sqrt(g H), the domain's mass
   within 0.5 %), with either outlet (fixed or non-reflecting); with a
   uniform p = 0 instead it pours out.
4. A stream with a free surface (a river): water 0.5 m deep at 0.5 m/s
   (Froude 0.23) over a free-slip bed 2 m long, from a velocity inlet to
   the hydrostatic outlet, 6 s: the surface stays within dx/4 of its
   depth at three stations, the mean velocity within 2 % of the inlet's,
   the domain's mass within 0.5 % over the last 4 s.
"""
import os, sys, math
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "lib"))
from sphcase import Case, Checks, np, sphio, restart_copy

from openStream import open_stream, poiseuille_sph, poiseuille_particles, RHO0 as rho0, C0 as c0, U0

c = Checks()
dU = 0.05*U0
q = 0.5*rho0*U0**2
xProbe = 1.5


def pulse_case(name, outlet):
    case = open_stream(name, outlet, dU=dU, probes=[(xProbe, y, 0) for y in (0.05, 0.1, 0.15)])
    case.run("sphSetParticles")
    case.run("sphFoam")
    pts, t, v = sphio.read_samples(sphio.sample_files(case.path, "probes", "p")[0])
    p = v.mean(axis=1)
    # each wave against the level before it arrives (the pulse leaves the
    # stream's pressure a few Pa lower behind it, with either outlet)
    base = p[t < 0.07].mean()
    base2 = p[(t > 0.2) & (t < 0.3)].mean()
    inc = (t > 0.08) & (t < 0.17)
    ref = (t > 0.31) & (t < 0.43)
    Ai = np.abs(p[inc] - base).max()
    k = np.argmax(np.abs(p[ref] - base2))
    Ar = (p[ref] - base2)[k]
    return case, Ai, Ar


fixed, Ai, Ar = pulse_case("outletReflectionFixed", {})
R = Ar/Ai
print("  fixed pressure: incident %.1f Pa (rho0 c0 dU = %.0f), reflected %+.1f Pa: R = %+.3f"
      % (Ai, rho0*c0*dU, Ar, R))
c.check("pulse: the incident wave at least 0.7 rho0 c0 dU (attenuated on its way)", Ai > 0.7*rho0*c0*dU,
        "(%.1f Pa)" % Ai)
c.check("fixed pressure: the wave comes back inverted, R < -0.6", R < -0.6, "(%+.3f)" % R)

nr, Ai, Ar = pulse_case("outletReflection", {"nonReflecting": True, "lInf": 40})
R = Ar/Ai
print("  non-reflecting: incident %.1f Pa, reflected %+.1f Pa: R = %+.4f, %.2f %% of q"
      % (Ai, Ar, R, 100*abs(Ar)/q))
c.check("non-reflecting: |R| < 0.05 and the reflected wave below 5 % of the dynamic pressure",
        abs(R) < 0.05 and abs(Ar) < 0.05*q, "(R = %+.4f, %.2f %% of q)" % (R, 100*abs(Ar)/q))

rc = restart_copy(nr, "outletReflection_restart", 0.25, 0.3)
ta = dict((round(tt, 6), kk) for tt, kk in nr.times())[0.3]
tb = dict((round(tt, 6), kk) for tt, kk in rc.times())[0.3]
fa = nr.cloud(ta, fields=("origId", "p"))
fb = rc.cloud(tb, fields=("origId", "p"))
oa, ob = np.argsort(fa["origId"]), np.argsort(fb["origId"])
same = len(oa) == len(ob) and (fa["origId"][oa] == fb["origId"][ob]).all()
dpos = np.abs(fa["positions"][oa] - fb["positions"][ob]).max() if same else float("inf")
dp = np.abs(fa["p"][oa] - fb["p"][ob]).max() if same else float("inf")
state = os.path.isfile(os.path.join(nr.path, "0.25", "uniform", "sphOpenBoundaries"))
print("  restart at 0.25 s: same ids %s, positions within %.1e m, p within %.1e Pa; state file %s"
      % (same, dpos, dp, state))
c.check("restart in the reflection reproduces t = 0.3 s (positions within 1e-9 m; the outlet's invariants in"
        " uniform/sphOpenBoundaries)", same and dpos < 1e-9 and state, "(%.1e m)" % dpos)

# 2. The channel: the outlet's pressure relaxes to p_out
Hc, Lc, Uc, nu, n, layers = 1.0, 2.0, 1.0, 0.1, 20, 4
dxc = Hc/n
lInf = 10.0
Tc = 6.0
sph, profile = poiseuille_sph(dxc, layers, {"nonReflecting": True, "lInf": lInf}, log_interval=5000)
case = Case("outletReflectionChannel")
case.setup({"endTime": Tc, "writeInterval": 1, "maxCo": 0.25}, sph, poiseuille_particles(dxc, layers, profile),
           g=(0, 0, 0))
case.run("sphSetParticles")
case.run("sphFoam")
cl = case.cloud(case.times()[-1][1], fields=("U", "p", "type", "openBoundary"))
fl = (cl["type"] == 0) & (cl["openBoundary"] < 0)
x, y = cl["positions"][:, 0], cl["positions"][:, 1]
mid = fl & (np.abs(x - Lc/2) < 2*dxc)
err = math.sqrt(np.mean((cl["U"][mid, 0] - 6*Uc*y[mid]*(Hc - y[mid])/Hc**2)**2))/(1.5*Uc)
core = fl & (x > 0.25*Lc) & (x < 0.75*Lc)
slope, icpt = np.polyfit(x[core], cl["p"][core], 1)
theory = -12*rho0*nu*Uc/Hc**2
pOutlet = slope*Lc + icpt
drop = -theory*Lc
print("  channel: profile RMS %.4f of U_max, dp/dx %+.2f %%, p at the outlet %.2f Pa (%.2f %% of the drop %.0f Pa;"
      " 2/K = %.1f s)" % (err, 100*(slope/theory - 1), pOutlet, 100*pOutlet/drop, drop, 2*lInf/c0))
c.check("channel with the non-reflecting outlet: the outlet's pressure p_out within 5 % of the pressure drop,"
        " profile within 2 %, dp/dx within 5 %",
        abs(pOutlet) < 0.05*drop and err < 0.02 and abs(slope/theory - 1) < 0.05,
        "(%.2f %%, %.2f %%, %+.2f %%)" % (100*pOutlet/drop, 100*err, 100*(slope/theory - 1)))

# 3. Still water against a hydrostatic outlet
def still_water(name, outlet):
    Hs, Ls, dxs, g = 0.5, 1.0, 0.025, 9.81
    sph = {"dimension": 2, "dx": dxs, "logInterval": 5000,
           "kernel": {"type": "wendlandC2", "hdx": 2.0},
           "fluid": {"rho0": rho0, "equationOfState": {"type": "tait", "c0": 32},
                     "viscosity": {"type": "artificial", "alpha": 0.02}},
           "densityDiffusion": {"type": "fourtakas", "delta": 0.1},
           "walls": {"type": "adami", "slip": "noSlip"},
           "timeScheme": {"type": "kickDriftKick"},
           "openBoundaries": {"outlet": dict({"type": "pressureOutlet", "origin": (Ls, 0, 0),
                                              "normal": (-1, 0, 0), "layers": layers}, **outlet)},
           "domain": {"min": (-(layers + 2)*dxs, -(layers + 2)*dxs, 0),
                      "max": (Ls + (layers + 6)*dxs, 2*Hs, 0)}}
    case = Case(name)
    ext = (layers + 4)*dxs
    case.setup({"endTime": 2.0, "writeInterval": 0.5, "maxCo": 0.25}, sph,
               {"hydrostatic": True,
                "regions": {
                    "bottom": {"type": "wall", "min": (-layers*dxs, -layers*dxs, 0), "max": (Ls + ext, 0, 0)},
                    "left": {"type": "wall", "min": (-layers*dxs, 0, 0), "max": (0, 1.5*Hs, 0)},
                    "water": {"type": "fluid", "min": (0, 0, 0), "max": (Ls + layers*dxs, Hs, 0)}}},
               g=(0, -g, 0))
    case.run("sphSetParticles")
    case.run("sphFoam")
    first, last = case.times()[0][1], case.times()[-1][1]
    out = []
    for tn in (first, last):
        cl = case.cloud(tn, fields=("U", "type", "mass", "openBoundary") if tn != first else ("U", "type", "mass"))
        fl = cl["type"] == 0
        if "openBoundary" in cl:
            fl = fl & (cl["openBoundary"] < 0)
        else:
            fl = fl & (cl["positions"][:, 0] < Ls)
        out.append((cl["mass"][fl].sum(), np.abs(cl["U"][fl]).max()))
    return out[1][0]/out[0][0] - 1, out[1][1]/math.sqrt(g*Hs)


dm, umax = still_water("outletHydrostatic", {"p": 0, "profile": '"%.17g*(0.5 - y)"' % (rho0*9.81)})
dmn, umaxn = still_water("outletHydrostaticNonReflecting", {"p": 0, "profile": '"%.17g*(0.5 - y)"' % (rho0*9.81),
                                                            "nonReflecting": True, "lInf": 10})
dm0, umax0 = still_water("outletHydrostaticUniform", {"p": 0})
print("  still water against a hydrostatic outlet: domain mass %+.3f %%, max |U| %.4f sqrt(g H); non-reflecting"
      " %+.3f %%, %.4f; with a uniform p = 0: %+.2f %%, %.3f sqrt(g H)"
      % (100*dm, umax, 100*dmn, umaxn, 100*dm0, umax0))
c.check("still water against a hydrostatic outlet stays still (max |U| < 0.02 sqrt(g H), mass within 0.5 %);"
        " a uniform p = 0 lets it pour out (mass -5 % or more)",
        umax < 0.02 and abs(dm) < 0.005 and dm0 < -0.05,
        "(%.4f, %+.3f %%; %+.2f %%)" % (umax, 100*dm, 100*dm0))
c.check("the same with the non-reflecting outlet", umaxn < 0.02 and abs(dmn) < 0.005,
        "(%.4f, %+.3f %%)" % (umaxn, 100*dmn))

# 4. A stream with a free surface
Hs, Ls, dxs, g, Us = 0.5, 2.0, 0.025, 9.81, 0.5
sph = {"dimension": 2, "dx": dxs, "logInterval": 5000,
       "kernel": {"type": "wendlandC2", "hdx": 2.0},
       "fluid": {"rho0": rho0, "equationOfState": {"type": "tait", "c0": 35},
                 "viscosity": {"type": "artificial", "alpha": 0.02}},
       "densityDiffusion": {"type": "fourtakas", "delta": 0.1},
       "walls": {"type": "adami", "slip": "freeSlip"},
       "timeScheme": {"type": "kickDriftKick"},
       "openBoundaries": {
           "inlet": {"type": "velocityInlet", "origin": (0, 0, 0), "normal": (1, 0, 0), "layers": layers,
                     "U": "constant (%g 0 0)" % Us},
           "outlet": {"type": "pressureOutlet", "origin": (Ls, 0, 0), "normal": (-1, 0, 0), "layers": layers,
                      "p": 0, "profile": '"%.17g*(0.5 - y)"' % (rho0*g)}},
       "domain": {"min": (-(layers + 6)*dxs, -(layers + 2)*dxs, 0), "max": (Ls + (layers + 6)*dxs, 2*Hs, 0)}}
case = Case("outletRiver")
ext = (layers + 4)*dxs
case.setup({"endTime": 6.0, "writeInterval": 1, "maxCo": 0.25}, sph,
           {"hydrostatic": True,
            "regions": {"bottom": {"type": "wall", "min": (-ext, -layers*dxs, 0), "max": (Ls + ext, 0, 0)},
                        "water": {"type": "fluid", "min": (-layers*dxs, 0, 0), "max": (Ls + layers*dxs, Hs, 0),
                                  "velocity": {"type": "uniform", "U": (Us, 0, 0)}}}},
           g=(0, -g, 0))
case.run("sphSetParticles")
case.run("sphFoam")
levels, means, masses = [], [], []
for t, tn in case.times():
    if t < 2 - 1e-9:
        continue
    cl = case.cloud(tn, fields=("U", "type", "mass", "openBoundary"))
    fl = (cl["type"] == 0) & (cl["openBoundary"] < 0)
    x, y = cl["positions"][fl, 0], cl["positions"][fl, 1]
    levels += [y[(x > a) & (x < a + 0.1)].max() + dxs/2 for a in (0.2, 0.95, 1.7)]
    means.append(cl["U"][fl, 0].mean())
    masses.append(cl["mass"][fl].sum())
dl = np.abs(np.array(levels) - Hs).max()
du = np.abs(np.array(means)/Us - 1).max()
dmr = (max(masses) - min(masses))/np.mean(masses)
print("  river: surface within %.4f m (dx/4 = %.4f) of %.2f m, mean u within %.2f %%, mass within %.3f %%"
      % (dl, dxs/4, Hs, 100*du, 100*dmr))
c.check("a free-surface stream through an inlet and a hydrostatic outlet keeps its depth (dx/4), speed (2 %) and"
        " mass (0.5 %)", dl < dxs/4 and du < 0.02 and dmr < 0.005, "(%.4f m, %.2f %%, %.3f %%)"
        % (dl, 100*du, 100*dmr))
c.finish()
