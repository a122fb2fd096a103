"""A small 2D dam break (column a x 2a in a 4a tank) shared by the restart
and bad-input tests."""
from sphcase import Case


def small_dam_break(name, a=0.05715, n=16, endTime=0.04, writeInterval=0.02,
                    sph_changes=None, control_changes=None, particles=None, clean=True):
    dx = a/n
    L = 3*dx
    sph = {"dimension": 2, "dx": dx, "logInterval": 200,
           "kernel": {"type": "wendlandC2", "hdx": 1.3},
           "fluid": {"rho0": 1000, "equationOfState": {"type": "tait", "c0": 22},
                     "viscosity": {"type": "artificial", "alpha": 0.02}},
           "densityDiffusion": {"type": "antuono", "delta": 0.1},
           "walls": {"type": "adami", "slip": "noSlip"},
           "timeScheme": {"type": "kickDriftKick"}}
    if sph_changes:
        sph_changes(sph)
    ctl = {"endTime": endTime, "writeInterval": writeInterval, "maxCo": 0.25}
    if control_changes:
        ctl.update(control_changes)
    parts = particles or {
        "hydrostatic": True,
        "regions": {"tank": {"type": "wall", "min": (-L, -L, 0), "max": (4*a + L, 3*a, 0),
                             "holes": [{"min": (0, 0, 0), "max": (4*a, 1, 0)}]},
                    "column": {"type": "fluid", "min": (0, 0, 0), "max": (a, 2*a, 0)}}}
    case = Case(name, clean=clean)
    case.setup(ctl, sph, parts, g=(0, -9.81, 0))
    return case
