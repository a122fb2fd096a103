# This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).
"""The hydrostatic tank of Adami et al. 2012 as set up by the tests: water
W x H at rest (W = 1, H = 0.5), Adami walls of at least the kernel support
on three sides (open top), gravity ramped up over tRamp, c0 = 35, Wendland
C2.  Used by tests/cases/hydrostaticTank and tests/stability/hydrostaticLong."""
from sphcase import Case, np

W, H, g, rho0, c0, tRamp = 1.0, 0.5, 9.81, 1000.0, 35.0, 1.0


def tank_case(name, n, tEnd, writeInterval, hdx=2.0, diffusion="fourtakas", logInterval=1000,
              eos="tait", viscosity=None, slip="noSlip", shifting=None, fade=None):
    """A set-up Case (sphSetParticles not yet run) with H/dx = n; fade: the
    density diffusion's surfaceFade (G0, G1) or None."""
    dx = H/n
    L = max(3, int(np.ceil(2*hdx)))*dx
    sph = {"dimension": 2, "dx": dx, "logInterval": logInterval, "gravityRampTime": tRamp,
           "kernel": {"type": "wendlandC2", "hdx": hdx},
           "fluid": {"rho0": rho0, "equationOfState": {"type": eos, "c0": c0},
                     "viscosity": viscosity or {"type": "artificial", "alpha": 0.02}},
           "densityDiffusion": {"type": diffusion, "delta": 0.1},
           "walls": {"type": "adami", "slip": slip},
           "timeScheme": {"type": "kickDriftKick"}}
    if shifting is not None:
        sph["shifting"] = shifting
    if fade is not None:
        sph["densityDiffusion"]["surfaceFade"] = tuple(fade)
    case = Case(name)
    case.setup(
        {"endTime": tEnd, "writeInterval": writeInterval, "maxCo": 0.25},
        sph,
        {"hydrostatic": False,
         "regions": {"tank": {"type": "wall", "min": (-L, -L, 0), "max": (W + L, H + 0.5, 0),
                              "holes": [{"min": (0, 0, 0), "max": (W, 10, 0)}]},
                     "water": {"type": "fluid", "min": (0, 0, 0), "max": (W, H, 0)}}},
        g=(0, -g, 0))
    return case
