# This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).
"""Bad geometry for sphPacking stops with a FatalIOError that names the
problem and the file, before anything is written: an STL that is not closed
(one triangle left out), a region that holds no particle (a cylinder
smaller than the spacing between lattice points), fluid and wall regions
that overlap (a fluid box that does not cut out the wall cylinder). A good
dictionary of the same case runs, so each failure is the geometry's."""
import os
import re
import subprocess
import sys
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "lib"))
from sphcase import Case, Checks, ROOT

c = Checks()
DX = 0.02
SPH = {"dimension": 3, "dx": DX, "cloudName": "particles",
       "kernel": {"type": "wendlandC2", "hdx": 2.0},
       "fluid": {"rho0": 1000.0, "equationOfState": {"type": "tait", "gamma": 7, "c0": 20}}}
BOX = "{ type box; min (0 0 0); max (0.2 0.2 0.2); }"


def dict_text(body, fluid):
    return ("regions\n{\n    body  { type wall; shape %s; }\n    water { type fluid; shape %s; }\n}\n"
            "packing { maxIter 2; }\n" % (body, fluid))


def cut(body):
    return "{ type difference; from %s subtract { body %s } }" % (BOX, body)


def make(name, body, fluid, open_stl=False):
    case = Case("packingBadInput_" + name)
    case.write("system/controlDict", "dictionary",
               {"application": "sphFoam", "startTime": 0, "endTime": 1, "deltaT": 1e-4,
                "writeControl": "timeStep", "writeInterval": 1})
    case.write("constant/sphProperties", "dictionary", SPH)
    case.write("system/sphPackingDict", "dictionary", None, raw=dict_text(body, fluid))
    os.makedirs(os.path.join(case.path, "constant", "triSurface"), exist_ok=True)
    subprocess.run([sys.executable, os.path.join(ROOT, "tools", "python", "stlbody.py"), "ellipsoid",
                    os.path.join(case.path, "constant", "triSurface", "body.stl"),
                    "--centre", "0.1", "0.1", "0.1", "--axes", "0.05", "0.05", "0.04",
                    "--n-lat", "8", "--n-lon", "16"] + (["--open"] if open_stl else []),
                   check=True, stdout=subprocess.DEVNULL)
    return case


def expect(name, case, patterns, good=False):
    rc = case.run("sphPacking", check=False)
    log = case.log("sphPacking")
    written = os.path.isdir(os.path.join(case.path, "0", "lagrangian"))
    if good:
        ok = rc == 0 and written
        c.check(name, ok, "(exit %d)" % rc)
    else:
        missing = [p for p in patterns if not re.search(p, log)]
        ok = rc != 0 and not missing and not written
        c.check(name, ok, "(exit %d%s%s)" % (rc, ", missing: %s" % missing if missing else "",
                                             ", wrote 0/lagrangian" if written else ""))
    if not ok:
        print(log[-2000:])


STL = '{ type triSurface; file "body.stl"; }'
CYL = "{ type cylinder; point1 (0.1 0.1 0.05); point2 (0.1 0.1 0.15); radius 0.05; }"

expect("good STL body runs", make("good", STL, cut(STL)), [], good=True)
expect("open STL", make("openStl", STL, cut(STL), open_stl=True),
       [r"FOAM FATAL IO ERROR", r"body\.stl.*\(entry 'file'\) is not a closed", r"3 are open",
        r"sphPackingDict"])
tiny = "{ type sphere; centre (0.1 0.1 0.1); radius 0.004; }"
expect("empty region", make("empty", tiny, cut(tiny)),
       [r"FOAM FATAL IO ERROR", r"Region body holds no particle", r"sphPackingDict"])
expect("overlapping fluid and wall", make("overlap", CYL, BOX),
       [r"FOAM FATAL IO ERROR", r"Fluid region water overlaps wall region body",
        r"lattice points lie inside both", r"sphPackingDict"])
c.finish()
