# This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).
"""Damping zone: water in a doubly periodic square (no walls, gravity or
viscosity) flowing along x at u0 = 0.1 m/s, a zone from y = 0.5 (start)
to y = 1 (end, beta = 5 1/s).  The flow stays a parallel shear flow
(divergence-free, so the pressure does not act), each particle keeps its y,
and its velocity relaxes as U = u0 exp(-beta s^2 t), s = (y - 0.5)/0.5 in
[0, 1]: checked within 1 % of u0 after 0.2 s, and below the start
(s = 0) unchanged within 1e-3 of u0."""
import os, sys
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "lib"))
from sphcase import Case, Checks, np

L, dx, u0, beta, T = 1.0, 0.02, 0.1, 5.0, 0.2
sph = {"dimension": 2, "dx": dx, "logInterval": 1000,
       "kernel": {"type": "wendlandC2", "hdx": 2.0},
       "fluid": {"rho0": 1000, "equationOfState": {"type": "tait", "c0": 10},
                 "viscosity": {"type": "none"}},
       "densityDiffusion": {"type": "antuono", "delta": 0.1},
       "timeScheme": {"type": "kickDriftKick"},
       "domain": {"min": (0, 0, 0), "max": (L, L, 0), "periodic": ["x", "y"]},
       "dampingZones": {"top": {"start": (0, 0.5, 0), "end": (0, 1.0, 0), "beta": beta}}}
case = Case("dampingZone")
case.setup({"endTime": T, "writeInterval": T, "maxCo": 0.25}, sph,
           {"hydrostatic": False,
            "regions": {"water": {"type": "fluid", "min": (0, 0, 0), "max": (L, L, 0),
                                  "velocity": {"type": "uniform", "U": (u0, 0, 0)}}}},
           g=(0, 0, 0))
case.run("sphSetParticles")
case.run("sphFoam")
cl = case.cloud(case.times()[-1][1])
y, U = cl["positions"][:, 1], cl["U"][:, 0]
s = np.clip((y - 0.5)/0.5, 0, 1)
exact = u0*np.exp(-beta*s**2*T)
err = np.abs(U - exact)/u0
c = Checks()
c.check("U = u0 exp(-beta s^2 t) in the zone within 1 % of u0", err[s > 0].max() < 0.01,
        "(largest %.2e of u0; U at the end of the zone %.4f against %.4f)" % (err[s > 0].max(), U[s > 0.98].mean(), exact[s > 0.98].mean()))
c.check("unchanged before the zone's start within 1e-3 of u0", err[s == 0].max() < 1e-3, "(largest %.2e)" % err[s == 0].max())
c.finish()
