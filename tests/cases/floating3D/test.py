# This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).
"""Floating bodies in 3D.
  - free rotation: an L-shaped body (two boxes of the lattice, dx = 0.02 m),
    whose inertia tensor about its centre of mass is not diagonal in the
    global axes, spins without gravity or contact (a small pool of water
    far from it).  The inertia sphFoam uses, Q0 diag(I) Q0^T from the
    principal moments and axes it computed, is the particles' tensor
    (within 1e-12), and the angular momentum J(t) omega(t) of the body's
    particles at each write (J from their positions, omega from the
    function object sphBodies) is that of the start within 1e-6 over 2 s
    (an asymmetric top: omega itself wanders; with the axes of the global
    frame instead of the principal ones, J omega drifts by 0.14);
  - momentum: the L in a triply periodic cube of water flowing past it
    (no walls, no gravity) is pushed and turned, and the momentum of fluid
    and body is conserved within 1e-12."""
import os, sys, re, math
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "lib"))
from sphcase import Case, Checks, np, sphio

dx, rho0, c0 = 0.02, 1000.0, 20.0


def rows_of(case, name):
    return sphio.read_table(os.path.join(case.path, "postProcessing", "bodies", "0", name + ".dat"))


def inertia(x, m):
    """about the centre of mass, each particle a cube of side dx"""
    c = x.mean(axis=0)
    r = x - c
    J = m*(np.sum(r*r)*np.eye(3) - r.T @ r)
    return J + (m*len(x)*dx*dx/6)*np.eye(3), c


def vec(s):
    return np.array([float(v) for v in s.split()])


c = Checks()
rho_b = 800.0
arm = {"min": (0.2, 0.2, 0.2), "max": (0.4, 0.26, 0.26)}
leg = {"min": (0.2, 0.26, 0.2), "max": (0.26, 0.4, 0.26)}
sph = {"dimension": 3, "dx": dx, "logInterval": 5000,
       "kernel": {"type": "wendlandC2", "hdx": 2.0},
       "fluid": {"rho0": rho0, "equationOfState": {"type": "tait", "c0": c0, "Uref": 1},
                 "viscosity": {"type": "monaghanCleary", "nu": 1e-6}},
       "densityDiffusion": {"type": "fourtakas", "delta": 0.1},
       "walls": {"type": "adami", "slip": "freeSlip"},
       "timeScheme": {"type": "kickDriftKick"},
       "movingWalls": {"L": {"type": "floating", "density": rho_b, "angularMomentum": (0, 0, 0),
                             "shape": {"type": "union", "shapes": {
                                 "arm": {"type": "box", "min": (0.199, 0.199, 0.199), "max": (0.401, 0.261, 0.261)},
                                 "leg": {"type": "box", "min": (0.199, 0.261, 0.199), "max": (0.261, 0.401, 0.261)}}}}},
       "domain": {"min": (-0.1, -0.1, -0.1), "max": (0.8, 0.8, 0.8)}}
fo = {"bodies": {"type": "sphBodies", "libs": ("SPH",), "writeControl": "timeStep", "writeInterval": 1,
                 "log": False}}
case = Case("floating3D_freeRotation")
case.setup({"endTime": 2.0, "writeInterval": 0.25, "maxCo": 0.25, "writeFormat": "ascii", "functions": fo}, sph,
           {"regions": {"arm": dict(type="wall", **arm), "leg": dict(type="wall", **leg),
                        "pool": {"type": "fluid", "min": (0.6, 0.6, 0.6), "max": (0.7, 0.7, 0.7)}}},
           g=(0, 0, 0))
case.run("sphSetParticles")
# an initial angular velocity omega0: angularMomentum = J omega0 (sixDoF's
# state holds the body-frame angular momentum: Q0^T J omega0)
cl0 = case.cloud("0", fields=("type", "origId"))
body0 = cl0["type"] == 1
m = rho_b*dx**3
J0, c0m = inertia(cl0["positions"][body0], m)
w, E = np.linalg.eigh(J0)
if np.linalg.det(E) < 0:
    E[:, 2] *= -1
omega0 = np.array([0.3, -0.5, 2.0])
piBody = E.T @ (J0 @ omega0)
props = open(os.path.join(case.path, "constant", "sphProperties")).read()
props = re.sub(r"angularMomentum\s+\(0 0 0\)", "angularMomentum (%.17g %.17g %.17g)" % tuple(piBody), props)
open(os.path.join(case.path, "constant", "sphProperties"), "w").write(props)
case.run("sphFoam")
log = case.log()
m_t = re.search(r"inertia tensor \(([^)]*)\) about the centre of mass, principal axes \(columns of\) \(([^)]*)\)", log)
m_i = re.search(r"Floating body L: \d+ particles, mass [^,]+, centre of mass \([^)]*\), moment of inertia \(([^)]*)\)",
                log)
Jlog = vec(m_t.group(1))
Q = vec(m_t.group(2)).reshape(3, 3)
I = vec(m_i.group(1))
Juse = Q @ np.diag(I) @ Q.T
Jp = np.array([[J0[0, 0], J0[0, 1], J0[0, 2]], [J0[0, 1], J0[1, 1], J0[1, 2]], [J0[0, 2], J0[1, 2], J0[2, 2]]])
err_J = np.abs(Juse - Jp).max()/np.abs(Jp).max()
off = max(abs(J0[0, 1]), abs(J0[0, 2]), abs(J0[1, 2]))/np.abs(J0).max()
print("  inertia: off-diagonal %.3f of the largest entry; principal moments %s; Q0 diag(I) Q0^T against the"
      " particles' tensor %.1e" % (off, I, err_J))
c.check("inertia of the L (not diagonal in the global axes, off-diagonal %.2f): Q0 diag(I) Q0^T is the"
        " particles' tensor (1e-12)" % off, off > 0.1 and err_J < 1e-12, "(%.1e)" % err_J)

rows = rows_of(case, "L")
Lerr, wspread = 0.0, 0.0
L0 = J0 @ omega0
for t, name in case.times():
    cl = case.cloud(name, fields=("type", "origId"))
    o = np.argsort(cl["origId"])
    Jt, ct = inertia(cl["positions"][o][cl["type"][o] == 1], m)
    k = np.argmin(np.abs(rows[:, 0] - t))
    wt = rows[k, 8:11]
    Lerr = max(Lerr, np.abs(Jt @ wt - L0).max()/np.linalg.norm(L0))
    wspread = max(wspread, np.linalg.norm(wt - omega0)/np.linalg.norm(omega0))
print("  free rotation: |J omega - L0|/|L0| up to %.1e over %d writes; omega changes by up to %.2f of |omega0|"
      % (Lerr, len(case.times()), wspread))
c.check("free rotation: the particles' angular momentum J omega conserved (1e-6) while omega wanders",
        Lerr < 1e-6 and wspread > 0.05, "(%.1e, omega by %.2f)" % (Lerr, wspread))

# momentum: the L in a triply periodic cube of water flowing at 0.1 m/s
# (no walls, no gravity): the flow pushes and turns it, and the momentum
# of fluid and body is conserved to round-off (as floatingMomentum in 2D)
Lc, u0 = 0.4, 0.1
sphp = dict(sph)
sphp["fluid"] = {"rho0": rho0, "equationOfState": {"type": "tait", "c0": 10},
                 "viscosity": {"type": "monaghanCleary", "nu": 1e-3}}
sphp["densityDiffusion"] = {"type": "antuono", "delta": 0.1}
sphp["walls"] = {"type": "adami", "slip": "noSlip"}
sphp["domain"] = {"min": (0, 0, 0), "max": (Lc, Lc, Lc), "periodic": ["x", "y", "z"]}
sphp["movingWalls"] = {"L": dict(sph["movingWalls"]["L"])}
del sphp["movingWalls"]["L"]["angularMomentum"]
case = Case("floating3D_momentum")
holes = [{"min": arm["min"], "max": arm["max"]}, {"min": leg["min"], "max": leg["max"]}]
case.setup({"endTime": 0.2, "writeInterval": 0.05, "maxCo": 0.25, "functions": fo}, sphp,
           {"hydrostatic": False,
            "regions": {"arm": dict(type="wall", **arm), "leg": dict(type="wall", **leg),
                        "water": {"type": "fluid", "min": (0, 0, 0), "max": (Lc, Lc, Lc), "holes": holes,
                                  "velocity": {"type": "uniform", "U": (u0, 0, 0)}}}},
           g=(0, 0, 0))
case.run("sphSetParticles")
case.run("sphFoam")
cl0 = case.cloud("0")
fl0 = cl0["type"] == 0
P0 = (cl0["mass"][fl0, None]*cl0["U"][fl0]).sum(axis=0)
worst = 0.0
for t, name in case.times()[1:]:
    cl = case.cloud(name)
    fl = cl["type"] == 0
    Pf = (cl["mass"][fl, None]*cl["U"][fl]).sum(axis=0)
    txt = open(os.path.join(case.path, name, "uniform", "sphBodies")).read()
    Mb = float(re.search(r"\bmass\s+([^;]+);", txt).group(1))
    vb = vec(re.search(r"\bvelocity\s*\(([^)]*)\)", txt).group(1))
    worst = max(worst, np.abs(Pf + Mb*vb - P0).max()/abs(P0[0]))
rows = rows_of(case, "L")
wend = np.linalg.norm(rows[-1, 8:11])
print("  3D momentum: fluid and body within %.1e of the start over 0.2 s; the body at %.3f m/s, turning at %.3f rad/s"
      % (worst, rows[-1, 5], wend))
c.check("3D: total momentum of fluid and body within 1e-12 of the start while the flow pushes and turns the body",
        worst < 1e-12 and rows[-1, 5] > 0.01 and wend > 1e-3, "(%.1e, %.3f rad/s)" % (worst, wend))


c.finish()
