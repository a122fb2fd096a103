# This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).
"""Bad geometry for sphPacking stops with a FatalIOError that names the
problem and the file, before anything is written: an STL that is not closed
(one triangle left out), a region that holds no particle (a cylinder
smaller than the spacing between lattice points), fluid and wall regions
that overlap (a fluid box that does not cut out the wall cylinder). A good
dictionary of the same case runs, so each failure is the geometry's.
The initial conditions of the 3D STL case from expressions of x, y, z stop
the same way (the entry, the region and the file named, nothing written):
a syntax error, an unknown variable or function, a scalar where a vector
is needed and the reverse, a value that is not finite at a particle, a
density through the inverse equation of state that is not positive."""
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


def dict_text(body, fluid, ics=""):
    return ("regions\n{\n    body  { type wall; shape %s; }\n    water { type fluid; shape %s; %s }\n}\n"
            "packing { maxIter 2; }\n" % (body, fluid, ics))


def cut(body):
    return "{ type difference; from %s subtract { body %s } }" % (BOX, body)


def make(name, body, fluid, open_stl=False, ics=""):
    case = Case("packingBadInput_" + name)
    case.write("system/controlDict", "dictionary",
               {"application": "sphFoam", "startTime": 0, "endTime": 1, "deltaT": 1e-4,
                "writeControl": "timeStep", "writeInterval": 1})
    case.write("constant/sphProperties", "dictionary", SPH)
    case.write("system/sphPackingDict", "dictionary", None, raw=dict_text(body, fluid, ics))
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
    written = any(os.path.isdir(os.path.join(case.path, d))
                  for d in (os.path.join("0", "lagrangian"), "VTK", "postProcessing"))
    if good:
        ok = rc == 0 and written
        c.check(name, ok, "(exit %d)" % rc)
    else:
        missing = [p for p in patterns if not re.search(p, log)]
        ok = rc != 0 and not missing and not written
        c.check(name, ok, "(exit %d%s%s)" % (rc, ", missing: %s" % missing if missing else "",
                                             ", wrote output" if written else ""))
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

# Initial conditions from expressions, on the 3D STL case
def ics(vel=None, prs=None):
    v = 'velocity { type expression; U "%s"; }' % vel if vel else ""
    p = ' pressure { type expression; p "%s"; }' % prs if prs else ""
    return v + p


expect("good expressions run", make("exprGood", STL, cut(STL),
       ics=ics("vector(y - z, z - x, 0.1*x*y)", "2000*exp(-10*((x - 0.1)^2 + z^2))")), [], good=True)
WHERE = r"of region water in .*sphPackingDict"
for name, text, patterns in [
        ("expression syntax error", ics(prs="2000*(1 +* z)"),
         [r"Entry 'p' of the pressure " + WHERE, r"expected a number.*found '\*'", r"at column 10:",
          r"2000\*\(1 \+\* z\)\n {13}\^"]),
        ("expression with an unknown variable", ics(prs="2000*t"),
         [r"Entry 'p' of the pressure " + WHERE, r"unknown variable 't'"]),
        ("expression with an unknown function", ics(vel="vector(sinus(x), 0, 0)"),
         [r"Entry 'U' of the velocity " + WHERE, r"unknown function 'sinus'"]),
        ("scalar expression for the velocity", ics(vel="mag(vector(x, y, z))"),
         [r"Entry 'U' of the velocity " + WHERE, r"is a scalar, a vector is needed"]),
        ("vector expression for the pressure", ics(prs="vector(x, y, z)*2"),
         [r"Entry 'p' of the pressure " + WHERE, r"is a vector, a scalar is needed"]),
        ("pressure not finite at a particle", ics(prs="100*log(z - 0.1)"),
         [r"Entry 'p' of the pressure " + WHERE, r"is not finite \((-?nan|-inf)\) at the particle at \("]),
        ("density not positive", ics(prs="-1e6*z"),
         [r"Entry 'pressure' of region water", r"gives no positive density", r"sphPackingDict"])]:
    expect(name, make("expr_" + name.replace(" ", "_"), STL, cut(STL), ics=text),
           [r"FOAM FATAL IO ERROR"] + patterns)
c.finish()
