# This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).
"""A uniform stream through a 2D channel with free-slip walls, from a
velocity inlet to a pressure outlet, with an optional sin^2 pulse of the
inlet's velocity: the outlet tests (outletReflection) and the kill test on
an open-boundary case (killRestart --scene openStream)."""
import math
import numpy as np
from sphcase import Case

RHO0, C0, U0 = 1000.0, 20.0, 1.0


def open_stream(name, outlet=None, L=4.0, H=0.2, dx=0.02, layers=4, dU=0.05, t0=0.02, T=0.05,
                endTime=0.45, writeInterval=0.05, probes=None, control_changes=None, log_interval=1000,
                clean=True):
    """The case (not run); outlet: entries added to the pressure outlet's
    dictionary; probes: points of an sphProbes 'probes' of p."""
    ts = np.concatenate([[0.0], np.linspace(t0, t0 + T, 26), [100.0]])
    us = U0 + dU*np.where((ts > t0) & (ts < t0 + T), np.sin(math.pi*(ts - t0)/T)**2, 0.0)
    table = "table (%s)" % " ".join("(%.17g (%.17g 0 0))" % (t, u) for t, u in zip(ts, us))
    sph = {"dimension": 2, "dx": dx, "logInterval": log_interval,
           "kernel": {"type": "wendlandC2", "hdx": 2.0},
           "fluid": {"rho0": RHO0, "equationOfState": {"type": "tait", "c0": C0},
                     "viscosity": {"type": "none"}},
           "densityDiffusion": {"type": "fourtakas", "delta": 0.1},
           "walls": {"type": "adami", "slip": "freeSlip"},
           "timeScheme": {"type": "kickDriftKick"},
           "openBoundaries": {
               "inlet": {"type": "velocityInlet", "origin": (0, 0, 0), "normal": (1, 0, 0), "layers": layers,
                         "U": table, "extrapolation": "zeroGradient"},
               "outlet": dict({"type": "pressureOutlet", "origin": (L, 0, 0), "normal": (-1, 0, 0),
                               "layers": layers, "p": 0}, **(outlet or {}))},
           "domain": {"min": (-(layers + 6)*dx, -(layers + 2)*dx, 0),
                      "max": (L + (layers + 6)*dx, H + (layers + 2)*dx, 0)}}
    ctl = {"endTime": endTime, "writeInterval": writeInterval, "maxCo": 0.25}
    if probes:
        ctl["functions"] = {"probes": {"type": "sphProbes", "libs": ("SPH",), "fields": ("p",),
                                       "points": [tuple(p) for p in probes],
                                       "writeControl": "timeStep", "writeInterval": 1}}
    if control_changes:
        ctl.update(control_changes)
    case = Case(name, clean=clean)
    ext = (layers + 4)*dx
    case.setup(ctl, sph,
               {"regions": {
                   "bottom": {"type": "wall", "min": (-ext, -layers*dx, 0), "max": (L + ext, 0, 0)},
                   "top": {"type": "wall", "min": (-ext, H, 0), "max": (L + ext, H + layers*dx, 0)},
                   "water": {"type": "fluid", "min": (-layers*dx, 0, 0), "max": (L + layers*dx, H, 0),
                             "velocity": {"type": "uniform", "U": (U0, 0, 0)}}}},
               g=(0, 0, 0))
    return case


def poiseuille_sph(dx, layers=4, outlet=None, H=1.0, L=2.0, U=1.0, nu=0.1, log_interval=2000):
    """constant/sphProperties of the plane Poiseuille channel driven by its
    ends (openChannel, outletReflection): a velocity inlet with the profile
    u = 6 U y (H - y)/H^2 at x = 0, a pressure outlet (p = 0; outlet: its
    entries added) at x = L, no-slip Adami walls, water (c0 = 20);
    returns (dictionary, profile expression)."""
    profile = "\"vector(%.17g*y*(%.17g - y), 0, 0)\"" % (6*U/H**2, H)
    sph = {"dimension": 2, "dx": dx, "logInterval": log_interval,
           "kernel": {"type": "wendlandC2", "hdx": 2.0},
           "fluid": {"rho0": RHO0, "equationOfState": {"type": "tait", "c0": C0},
                     "viscosity": {"type": "laminar", "nu": nu}},
           "densityDiffusion": {"type": "fourtakas", "delta": 0.1},
           "walls": {"type": "adami", "slip": "noSlip"},
           "timeScheme": {"type": "kickDriftKick"},
           "openBoundaries": {
               "inlet": {"type": "velocityInlet", "origin": (0, 0, 0), "normal": (1, 0, 0), "layers": layers,
                         "profile": profile},
               "outlet": dict({"type": "pressureOutlet", "origin": (L, 0, 0), "normal": (-1, 0, 0),
                               "layers": layers, "p": 0}, **(outlet or {}))},
           "domain": {"min": (-(layers + 6)*dx, -(layers + 2)*dx, 0),
                      "max": (L + (layers + 6)*dx, H + (layers + 2)*dx, 0)}}
    return sph, profile


def poiseuille_particles(dx, layers, velocity, H=1.0, L=2.0):
    """system/sphSetParticlesDict of that channel: walls of 4 layers past
    each buffer, the water in the channel and both buffers with the
    velocity expression 'velocity'."""
    ext = (layers + 4)*dx
    return {"regions": {
        "bottom": {"type": "wall", "min": (-ext, -layers*dx, 0), "max": (L + ext, 0, 0)},
        "top": {"type": "wall", "min": (-ext, H, 0), "max": (L + ext, H + layers*dx, 0)},
        "water": {"type": "fluid", "min": (-layers*dx, 0, 0), "max": (L + layers*dx, H, 0),
                  "velocity": {"type": "expression", "U": velocity}}}}
