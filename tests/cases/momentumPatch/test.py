# This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).
"""A free rotating and translating patch (no walls, no gravity): the
symmetric pressure term and the artificial viscosity act along x_ij, so
linear momentum is conserved to round-off and angular momentum to 1e-6
relative over 1000 steps of the symplectic scheme."""
import os, sys
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "lib"))
from sphcase import Case, Checks, np

Lp, dx, c0 = 1.0, 0.05, 20.0
h = 1.3*dx
nSteps = 1000
dt = 0.2*h/(c0 + 1.0)
results = {}
for scheme in ("kickDriftKick", "predictorCorrector"):
    case = Case("momentumPatch_" + scheme)
    case.setup(
        {"endTime": nSteps*dt, "deltaT": dt, "adjustTimeStep": False,
         "writeControl": "timeStep", "writeInterval": nSteps},
        {"dimension": 2, "dx": dx, "logInterval": 250,
         "kernel": {"type": "wendlandC2", "hdx": 1.3},
         "fluid": {"rho0": 1000, "equationOfState": {"type": "tait", "c0": c0},
                   "viscosity": {"type": "artificial", "alpha": 0.1}},
         "densityDiffusion": {"type": "antuono", "delta": 0.1},
         "timeScheme": {"type": scheme},
         "domain": {"min": (-5, -5, 0), "max": (5, 5, 0)}},
        {"regions": {"patch": {"type": "fluid", "min": (0, 0, 0), "max": (Lp, Lp, 0),
                               "velocity": {"type": "rotation", "omega": 1.0,
                                            "centre": (0.5, 0.5, 0), "U": (0.3, 0.1, 0)}}}})
    case.run("sphSetParticles")
    case.run("sphFoam")
    out = []
    for t, name in case.times():
        cl = case.cloud(name)
        m, x, u = cl["mass"], cl["positions"][:, :2], cl["U"][:, :2]
        P = (m[:, None]*u).sum(axis=0)
        Lz = (m*(x[:, 0]*u[:, 1] - x[:, 1]*u[:, 0])).sum()
        out.append((t, P, Lz, (m*np.sqrt((u**2).sum(axis=1))).sum(), m.sum()))
    results[scheme] = out

c = Checks()
for scheme, out in results.items():
    (t0, P0, L0, S0, M0), (t1, P1, L1, S1, M1) = out[0], out[-1]
    dP = np.abs(P1 - P0).max()/S0
    dL = abs(L1 - L0)/abs(L0)
    print("  %s: %d steps, t = %g: |dP|/sum(m|u|) = %.2e, dL/L = %.2e" % (scheme, nSteps, t1, dP, dL))
    c.check(scheme + ": linear momentum to round-off (1e-12)", dP < 1e-12, "(%.1e)" % dP)
    c.check(scheme + ": mass exact", M1 == M0)
    if scheme == "kickDriftKick":
        c.check(scheme + ": angular momentum within 1e-6", dL < 1e-6, "(%.1e)" % dL)
    else:
        print("  (the predictor-corrector is not symplectic: dL/L = %.1e, reported only)" % dL)
c.finish()
