# This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).
"""Momentum of a floating body and the fluid: a box (density 600 kg/m^3)
in a doubly periodic square of water (no walls, no gravity) that flows
past it at 0.1 m/s from the start (gently enough that the wall guard
never acts).  The fluid's forces on the body and the body's on the fluid
are the same pair terms, and the body steps kick-drift-kick with the
fluid (OpenFOAM's symplectic sixDoF solver, its second half kick with the
forces of the evaluation at the end of the step), so the total momentum
of fluid and body is conserved to round-off: checked within 1e-12 of the
fluid's initial momentum over 0.3 s (with the forces of the start of each
step instead it was off by 5e-5), while the flow carries the body along;
the body's particles stay rigid (their distances to its centre unchanged
to 1e-9 m)."""
import os, sys, re
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "lib"))
from sphcase import Case, Checks, np

L, dx, u0 = 1.0, 0.02, 0.1
b = 0.2
sph = {"dimension": 2, "dx": dx, "logInterval": 1000,
       "kernel": {"type": "wendlandC2", "hdx": 2.0},
       "fluid": {"rho0": 1000, "equationOfState": {"type": "tait", "c0": 10},
                 "viscosity": {"type": "monaghanCleary", "nu": 1e-3}},
       "densityDiffusion": {"type": "antuono", "delta": 0.1},
       "walls": {"type": "adami", "slip": "noSlip"},
       "timeScheme": {"type": "kickDriftKick"},
       "domain": {"min": (0, 0, 0), "max": (L, L, 0), "periodic": ["x", "y"]},
       "movingWalls": {"box": {"type": "floating", "density": 600,
                               "shape": {"type": "box", "min": (0.3, 0.3, 0), "max": (0.7, 0.7, 0)}}}}
lo, hi = 0.5 - b/2, 0.5 + b/2
case = Case("floatingMomentum")
case.setup({"endTime": 0.3, "writeInterval": 0.05, "maxCo": 0.25}, sph,
           {"hydrostatic": False,
            "regions": {"box": {"type": "wall", "min": (lo, lo, 0), "max": (hi, hi, 0)},
                        "water": {"type": "fluid", "min": (0, 0, 0), "max": (L, L, 0),
                                  "holes": [{"min": (lo, lo, 0), "max": (hi, hi, 0)}],
                                  "velocity": {"type": "uniform", "U": (u0, 0, 0)}}}},
           g=(0, 0, 0))
case.run("sphSetParticles")
case.run("sphFoam")
c = Checks()


def body(name):
    txt = open(os.path.join(case.path, name, "uniform", "sphBodies")).read()
    blk = re.search(r"\bbox\s*\{(.*?)\}", txt, re.S).group(1)
    get = lambda k: np.array([float(v) for v in re.search(r"\b%s\s*\(([^)]*)\)" % k, blk).group(1).split()])
    mass = float(re.search(r"\bmass\s+([^;]+);", blk).group(1))
    return mass, get("velocity"), get("centreOfRotation")


times = case.times()
cl0 = case.cloud(times[0][1])
fl0 = cl0["type"] == 0
P0 = (cl0["mass"][fl0, None]*cl0["U"][fl0]).sum(axis=0)[:2]
worst, pb_last = 0.0, 0.0
for t, name in times[1:]:
    cl = case.cloud(name)
    fl = cl["type"] == 0
    Pf = (cl["mass"][fl, None]*cl["U"][fl]).sum(axis=0)[:2]
    M, v, cr = body(name)
    Pb = M*v[:2]
    err = np.abs(Pf + Pb - P0).max()/abs(P0[0])
    worst = max(worst, err)
    pb_last = Pb[0]/P0[0]
    wall = cl["type"] == 1
    print("  t = %.2f: fluid %.6e, body %.6e, total - start %.2e of the start" % (t, Pf[0], Pb[0], err))
c.check("total momentum of fluid and body within 1e-12 of the start", worst < 1e-12, "(largest %.2e)" % worst)
c.check("the flow carries the body along (its speed above half the flow's)", v[0] > 0.5*u0, "(%.3f m/s)" % v[0])
c.check("no wall-guard correction (it would take momentum out)", "wall guard corrections 0" in case.log(), "")
# rigid: the body particles' distances to its centre are those of the start
o0, o = np.argsort(cl0["origId"]), np.argsort(cl["origId"])
w0 = cl0["type"][o0] == 1
x0 = cl0["positions"][o0][w0, :2]
x1 = cl["positions"][o][w0, :2]
d0 = np.hypot(*(x0 - x0.mean(axis=0)).T)
d1 = np.hypot(*(x1 - cr[:2]).T)
c.check("the body stays rigid", np.abs(d1 - d0).max() < 1e-9, "(%.1e m)" % np.abs(d1 - d0).max())
c.finish()
