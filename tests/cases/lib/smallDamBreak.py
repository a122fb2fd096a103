# This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).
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


def add_background_mesh(case):
    """A blockMesh of the small dam-break tank (and fvSchemes/fvSolution), so
    that foamToVTK and ParaView's OpenFOAM reader can open the case."""
    case.write("system/blockMeshDict", "dictionary", None, raw="""
convertToMeters 1;
vertices ( (-0.02 -0.02 -0.001) (0.25 -0.02 -0.001) (0.25 0.2 -0.001) (-0.02 0.2 -0.001)
           (-0.02 -0.02 0.001) (0.25 -0.02 0.001) (0.25 0.2 0.001) (-0.02 0.2 0.001) );
blocks ( hex (0 1 2 3 4 5 6 7) (27 22 1) simpleGrading (1 1 1) );
boundary ( walls { type wall; faces ( (0 4 7 3) (1 2 6 5) (0 1 5 4) (3 7 6 2) ); }
           frontAndBack { type empty; faces ( (0 3 2 1) (4 5 6 7) ); } );
""")
    case.write("system/fvSchemes", "dictionary", None, raw="""
ddtSchemes { default Euler; } gradSchemes { default Gauss linear; } divSchemes { default none; }
laplacianSchemes { default Gauss linear corrected; } interpolationSchemes { default linear; }
snGradSchemes { default corrected; }
""")
    case.write("system/fvSolution", "dictionary", None, raw="\n")
