# This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).
"""Moving walls (movingWalls in constant/sphProperties).

1. A tank of water (W x H = 1 x 0.5, Adami walls) accelerated upward,
   d(t) = A (omega t - sin omega t): velocity and acceleration start from
   zero, a(t) = A omega^2 sin(omega t) up to 0.4 g.  The motion is slow
   against the tank's acoustic period, so the water moves with the tank
   and its pressure is hydrostatic in the effective gravity g + a(t).
   Checked at the largest upward and downward acceleration: the wall
   particles are where the motion puts them (to round-off) and move at its
   velocity; the water's velocity is the tank's (within 2 % of the tank's
   speed); the pressure of the bottom wall particles (the Adami
   extrapolation with g - a_w) is within 0.5 % of rho0 (g + a) H of rho0 (g + a)(H - y) at
   its depth (without the wall acceleration the deepest layer is off by
   about rho0 a 4 dx, 4-6 %); no water inside the walls.
2. A closed tank turning about its centre at a constant rate (angular
   velocity given as omega): the wall particles on the circle the rotation
   gives them, at the velocity omega x r, to round-off.
3. Restart: the accelerated tank stopped half-way and restarted gives the
   uninterrupted run's particles at the end (to 1e-9 of dx: the reference
   positions are recovered from the written ones)."""
import os, sys, shutil
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "lib"))
from sphcase import Case, Checks, np, sphio

W, H, g, rho0, c0 = 1.0, 0.5, 9.81, 1000.0, 35.0
n = int(os.environ.get("SPH_MOVING_NH", "25"))
dx = H/n
hdx = 2.0
L = 4*dx
A, f = 0.1, 1.0
om = 2*np.pi*f
tRamp = 0.5
# largest upward (t = 1.25) and downward (t = 1.75) acceleration
tChecks = (1.25, 1.75)


def tank_dy(t):
    return A*(om*t - np.sin(om*t)), A*om*(1 - np.cos(om*t)), A*om**2*np.sin(om*t)


def sph_dict(moving):
    return {"dimension": 2, "dx": dx, "logInterval": 2000, "gravityRampTime": tRamp,
            "kernel": {"type": "wendlandC2", "hdx": hdx},
            "fluid": {"rho0": rho0, "equationOfState": {"type": "tait", "c0": c0},
                      "viscosity": {"type": "artificial", "alpha": 0.02}},
            "densityDiffusion": {"type": "fourtakas", "delta": 0.1},
            "walls": {"type": "adami", "slip": "noSlip"},
            "timeScheme": {"type": "kickDriftKick"},
            "domain": {"min": (-1, -1, 0), "max": (2, 3, 0)},
            "movingWalls": moving}


def accelerated_tank(name, tEnd, write):
    moving = {"tank": {"type": "prescribed",
                       "shape": {"type": "box", "min": (-1, -1, 0), "max": (2, 2, 0)},
                       "translation": "sine",
                       "translationCoeffs": {"frequency": f, "amplitude": 1, "scale": (0, -A, 0),
                                             "level": "polynomial (((0 %.17g 0) (1 1 1)))" % (A*om)}}}
    case = Case(name)
    case.setup({"endTime": tEnd, "writeInterval": write, "maxCo": 0.25}, sph_dict(moving),
               {"hydrostatic": False,
                "regions": {"tank": {"type": "wall", "min": (-L, -L, 0), "max": (W + L, H + 0.3, 0),
                                     "holes": [{"min": (0, 0, 0), "max": (W, 10, 0)}]},
                            "water": {"type": "fluid", "min": (0, 0, 0), "max": (W, H, 0)}}},
               g=(0, -g, 0))
    return case


c = Checks()

# 1. the accelerated tank
case = accelerated_tank("movingWalls_accelerated", tChecks[-1], 0.25)
case.run("sphSetParticles")
c0cl = case.cloud("0")
wall0 = c0cl["type"] == 1
x0 = c0cl["positions"][:, :2]
id0 = c0cl["origId"]
case.run("sphFoam")
times = dict((round(t, 6), name) for t, name in case.times())
for tc in tChecks:
    cl = case.cloud(times[round(tc, 6)], fields=("U", "rho", "p", "mass", "type", "origId", "body"))
    order = np.argsort(cl["origId"])
    x, U, p = cl["positions"][order, :2], cl["U"][order, :2], cl["p"][order]
    typ, body = cl["type"][order], cl["body"][order]
    assert (cl["origId"][order] == np.sort(id0)).all()
    d, v, a = tank_dy(tc)
    wall = typ == 1
    x0s = x0[np.argsort(id0)]
    pos_err = np.abs(x[wall] - (x0s[wall] + [0, d])).max()
    vel_err = np.abs(U[wall] - [0, v]).max()
    c.check("t = %g: wall particles at x0 + d(t) (d = %.4f m)" % (tc, d), pos_err < 1e-12 + 1e-14*abs(d),
            "(largest difference %.2e m)" % pos_err)
    c.check("t = %g: wall particles at the tank's velocity (%.4f m/s)" % (tc, v), vel_err < 1e-6*abs(v),
            "(largest difference %.2e m/s)" % vel_err)
    c.check("t = %g: every wall particle in body 0" % tc, (body[wall] == 0).all() and (body[~wall] == -1).all())
    fl = ~wall
    urel = np.abs(U[fl] - [0, v]).max()
    c.check("t = %g: water moves with the tank (|U - U_tank| < 2 %% of %.3f m/s)" % (tc, v), urel < 0.02*v,
            "(largest %.2e m/s = %.2f %%)" % (urel, 100*urel/v))
    yr = x[:, 1] - d
    inside = (x[fl, 0] > 0) & (x[fl, 0] < W) & (yr[fl] > 0)
    c.check("t = %g: no water inside the walls" % tc, inside.all(), "(%d outside)" % (~inside).sum())
    # bottom wall particles away from the side walls, by layer
    bottom = wall & (yr < 0) & (x[:, 0] > 4*dx) & (x[:, 0] < W - 4*dx)
    geff = g + a
    pref = rho0*geff*(H - yr[bottom])
    err = np.abs(p[bottom] - pref)/(rho0*geff*H)
    layers = sorted(set(np.round(yr[bottom]/dx, 1)))
    print("  t = %g: a = %+.3f m/s^2; bottom wall pressure against rho0 (g + a)(H - y):" % (tc, a))
    for lay in layers:
        m = np.round(yr[bottom]/dx, 1) == lay
        print("    y = %+.1f dx: p = %8.1f  exact %8.1f  (%.2f %% of rho0 (g+a) H)"
              % (lay, p[bottom][m].mean(), pref[m].mean(), 100*np.abs(p[bottom][m].mean() - pref[m].mean())/(rho0*geff*H)))
    worst = max(np.abs(p[bottom][np.round(yr[bottom]/dx, 1) == lay].mean()
                       - pref[np.round(yr[bottom]/dx, 1) == lay].mean()) for lay in layers)/(rho0*geff*H)
    c.check("t = %g: bottom wall pressure within 0.5 %% of rho0 (g + a) H of rho0 (g + a)(H - y), every layer" % tc, worst < 0.005,
            "(worst layer %.2f %%)" % (100*worst))

# 3. restart half-way
full = accelerated_tank("movingWalls_restart", 1.0, 0.5)
full.run("sphSetParticles")
full.run("sphFoam")
part = os.path.join(os.path.dirname(full.path), "movingWalls_restart_b")
if os.path.isdir(part):
    shutil.rmtree(part)
shutil.copytree(full.path, part, ignore=shutil.ignore_patterns("1", "log.*"))
rcase = Case("movingWalls_restart_b", clean=False)
rcase.run("sphFoam")
a1 = full.cloud("1", fields=("U", "origId"))
b1 = rcase.cloud("1", fields=("U", "origId"))
oa, ob = np.argsort(a1["origId"]), np.argsort(b1["origId"])
dxmax = np.abs(a1["positions"][oa] - b1["positions"][ob]).max()
c.check("restart at t = 0.5 reproduces the run to t = 1 (positions within 1e-9 dx)", dxmax < 1e-9*dx,
        "(largest difference %.2e m)" % dxmax)

# 2. a closed tank turning at a constant rate
w = 2.0
Wt = 0.4
Lt = 4*dx
moving = {"box": {"type": "prescribed",
                  "shape": {"type": "box", "min": (-1, -1, 0), "max": (2, 2, 0)},
                  "rotation": {"origin": (Wt/2, Wt/2, 0), "axis": (0, 0, 1), "omega": w}}}
sph = sph_dict(moving)
sph["domain"] = {"min": (-0.5, -0.5, 0), "max": (1, 1, 0)}
del sph["gravityRampTime"]
rot = Case("movingWalls_rotating")
rot.setup({"endTime": 0.2, "writeInterval": 0.1, "maxCo": 0.25}, sph,
          {"hydrostatic": False,
           "regions": {"tank": {"type": "wall", "min": (-Lt, -Lt, 0), "max": (Wt + Lt, Wt + Lt, 0),
                                "holes": [{"min": (0, 0, 0), "max": (Wt, Wt, 0)}]},
                       "water": {"type": "fluid", "min": (0, 0, 0), "max": (Wt, Wt/2, 0)}}},
          g=(0, 0, 0))
rot.run("sphSetParticles")
r0 = rot.cloud("0")
rot.run("sphFoam")
for t, name in rot.times():
    if t == 0:
        continue
    cl = rot.cloud(name)
    o, o0 = np.argsort(cl["origId"]), np.argsort(r0["origId"])
    wall = cl["type"][o] == 1
    X = r0["positions"][o0][wall, :2] - Wt/2
    th = w*t
    R = np.array([[np.cos(th), -np.sin(th)], [np.sin(th), np.cos(th)]])
    xe = X @ R.T
    ue = w*np.stack([-xe[:, 1], xe[:, 0]], axis=1)
    ep = np.abs(cl["positions"][o][wall, :2] - Wt/2 - xe).max()
    eu = np.abs(cl["U"][o][wall, :2] - ue).max()
    c.check("rotating tank, t = %g: wall particles at R(omega t) X" % t, ep < 1e-12, "(largest difference %.2e m)" % ep)
    c.check("rotating tank, t = %g: wall velocity omega x r" % t, eu < 1e-9, "(largest difference %.2e m/s)" % eu)
c.finish()
