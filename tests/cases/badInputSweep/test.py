# This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).
"""A sweep of bad inputs to sphFoam: dictionaries (constant/sphProperties,
constant/g, system/controlDict) and the particle files of the start time.

For each input the run must be refused clearly: a non-zero exit (not a
signal: SIGFPE, SIGSEGV, abort), the log naming the cause (regular
expressions for the entry and the file), nothing written (no new time
directory, no unfinished write, the start time's files byte-identical, no
lock left), and within a time limit (no hang).  After each, the case is
restored and a correct run in the same case must work.

Prints "sphFoam sweep: N refused clearly, M accepted silently, K crashed"
(M counts the runs that exited 0, K those killed by a signal, hung, or that
printed a stack trace; a refusal whose message misses the cause, or that
damaged the case, counts as 'unclear') and fails unless M = K = unclear = 0.
"""
import os
import re
import shutil
import subprocess
import sys
import time

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "lib"))
from sphcase import Checks, header, np, tree_hashes, set_entry, drop_entry  # noqa: E402
from smallDamBreak import small_dam_break  # noqa: E402

NAME = "badInputSweep"
N = 10                       # particles across the column: a fast case
GOOD_CTL = {"endTime": 0.002, "writeInterval": 0.001}
TIMEOUT = 60

c = Checks()


case_files = tree_hashes


def make_case(sph_changes=None, control_changes=None, clean=False):
    ctl = dict(GOOD_CTL)
    ctl.update(control_changes or {})
    return small_dam_break(NAME, n=N, sph_changes=sph_changes, control_changes=ctl, clean=clean, **{})


# the pristine case: set up once, its start time kept aside
case = make_case(clean=True)
case.run("sphSetParticles")
pristine = os.path.join(case.path + ".pristine")
if os.path.isdir(pristine):
    shutil.rmtree(pristine)
shutil.copytree(case.path, pristine)
P0 = os.path.join(case.path, "0", "lagrangian", "particles")


def restore():
    for e in os.listdir(case.path):
        p = os.path.join(case.path, e)
        shutil.rmtree(p) if os.path.isdir(p) else os.remove(p)
    for e in os.listdir(pristine):
        s, d = os.path.join(pristine, e), os.path.join(case.path, e)
        shutil.copytree(s, d) if os.path.isdir(s) else shutil.copy2(s, d)


def run_sphFoam():
    log = os.path.join(case.path, "log.sphFoam")
    t0 = time.time()
    with open(log, "w") as f:
        try:
            r = subprocess.run(["sphFoam", "-case", case.path], stdout=f, stderr=subprocess.STDOUT,
                               timeout=TIMEOUT)
            rc = r.returncode
        except subprocess.TimeoutExpired:
            rc = None
    return rc, open(log, errors="replace").read(), time.time() - t0


# mutations ------------------------------------------------------------------

def sph(change):
    return lambda: make_case(sph_changes=change)


def ctl(**changes):
    return lambda: make_case(control_changes=changes)


setv, drop = set_entry, drop_entry


def raw(rel, old, new):
    """Replace text in a case file (regular expression, first match)."""
    def f():
        p = os.path.join(case.path, rel)
        s = open(p).read()
        s2 = re.sub(old, new, s, count=1)
        assert s2 != s, "mutation of %s did not apply: %s" % (rel, old)
        open(p, "w").write(s2)
    return f


def remove(rel):
    return lambda: os.remove(os.path.join(case.path, rel))


def write_file(rel, text):
    def f():
        open(os.path.join(case.path, rel), "w").write(text)
    return f


def field_lines(name):
    p = os.path.join(P0, name)
    lines = open(p).read().split("\n")
    start = lines.index("(") + 1
    return p, lines, start


def set_value(name, k, value):
    """Particle k's entry of an ascii field (positions, U, type, ...)."""
    def f():
        p, lines, start = field_lines(name)
        lines[start + k] = value
        open(p, "w").write("\n".join(lines))
    return f


def copy_position(src, dst):
    def f():
        p, lines, start = field_lines("positions")
        lines[start + dst] = lines[start + src]
        open(p, "w").write("\n".join(lines))
    return f


def ascii_fields():
    """The start time is written by sphSetParticles in the case's
    writeFormat (binary): rewrite the fields that mutations edit as ascii."""
    cl = case.cloud("0")
    n = len(cl["type"])

    def put(name, cls, vals, fmt):
        body = "%d\n(\n%s\n)\n" % (n, "\n".join(fmt(v) for v in vals))
        open(os.path.join(P0, name), "w").write(header(cls, "0/lagrangian/particles", name) + body)
    put("type", "labelField", cl["type"], lambda v: "%d" % v)
    put("rho", "scalarField", cl["rho"], lambda v: "%.17g" % v)
    put("mass", "scalarField", cl["mass"], lambda v: "%.17g" % v)
    put("U", "vectorField", cl["U"], lambda v: "(%.17g %.17g %.17g)" % tuple(v))


ascii_fields()
shutil.rmtree(pristine)
shutil.copytree(case.path, pristine)
cl0 = case.cloud("0")
iw = int(np.where(cl0["type"] == 1)[0][0])
fl = np.where(cl0["type"] == 0)[0]
jf, jf2 = int(fl[0]), int(fl[len(fl)//2])

SPHP = r"sphProperties"
CD = r"controlDict"
inputs = [
    # constant/sphProperties: entries
    ("dx missing", sph(drop(["dx"])), [r"Entry 'dx' not found", SPHP]),
    ("dx a word", sph(setv(["dx"], "abc")), [SPHP, r"(?i)(wrong|expected)"]),
    ("dx negative", sph(setv(["dx"], -0.01)), [r"Entry 'dx'", SPHP]),
    ("dx zero", sph(setv(["dx"], 0)), [r"Entry 'dx'", SPHP]),
    ("dx 1e999", lambda: (make_case(), raw("constant/sphProperties", r"dx\s+[^;]+;", "dx 1e999;")())[-1],
     [r"'dx'", r"out of the range", SPHP]),
    ("dx twice the particles' spacing", sph(lambda s: s.update(dx=2*s["dx"])),
     [r"Entry 'dx'", r"does not match", r"positions"]),
    ("dx half the particles' spacing", sph(lambda s: s.update(dx=0.5*s["dx"])),
     [r"Entry 'dx'", r"does not match", r"positions"]),
    ("unknown entry dxx", sph(setv(["dxx"], 0.01)), [r"Unknown entry 'dxx'", SPHP, r"Valid entries"]),
    ("misspelled block densityDifusion", sph(lambda s: s.update(densityDifusion=s.pop("densityDiffusion"))),
     [r"Unknown entry 'densityDifusion'", SPHP]),
    ("misspelled block wall", sph(lambda s: s.update(wall=s.pop("walls"))), [r"Unknown entry 'wall'", SPHP]),
    ("misspelled kernel entry hdxx", sph(setv(["kernel", "hdxx"], 1.3)), [r"Unknown entry 'hdxx'", r"kernel", SPHP]),
    ("misspelled diffusion entry deltaa", sph(setv(["densityDiffusion", "deltaa"], 0.1)),
     [r"Unknown entry 'deltaa'", SPHP]),
    ("misspelled walls entry slipp", sph(setv(["walls", "slipp"], "freeSlip")), [r"Unknown entry 'slipp'", SPHP]),
    ("misspelled viscosity entry alpah", sph(setv(["fluid", "viscosity", "alpah"], 0.1)),
     [r"Unknown entry 'alpah'", SPHP]),
    ("misspelled equationOfState entry gama", sph(setv(["fluid", "equationOfState", "gama"], 7)),
     [r"Unknown entry 'gama'", SPHP]),
    ("misspelled shifting entry AA", sph(setv(["shifting"], {"type": "fickian", "AA": 2})),
     [r"Unknown entry 'AA'", SPHP]),
    ("unknown timeScheme entry order", sph(setv(["timeScheme", "order"], 2)), [r"Unknown entry 'order'", SPHP]),
    ("misspelled fluid entry rho00", sph(setv(["fluid", "rho00"], 1000)), [r"Unknown entry 'rho00'", SPHP]),
    ("kernel a word, not a block", lambda: (make_case(), raw("constant/sphProperties", r"kernel\s*\{[^}]*\}",
                                                             "kernel wendlandC2;")())[-1],
     [r"Entry 'kernel'", r"sub-dictionary", SPHP]),
    ("fluid a word, not a block", lambda: (make_case(), raw("constant/sphProperties", r"fluid\s*\{(?:[^{}]|\{[^{}]*\})*\}",
                                                            "fluid water;")())[-1],
     [r"Entry 'fluid'", r"sub-dictionary", SPHP]),
    ("hdx 1.0 (below the kernel's range)", sph(setv(["kernel", "hdx"], 1.0)), [r"Entry 'hdx'", r"stable range", SPHP]),
    ("hdx 0.75", sph(setv(["kernel", "hdx"], 0.75)), [r"Entry 'hdx'", r"stable range", SPHP]),
    ("hdx 0.5", sph(setv(["kernel", "hdx"], 0.5)), [r"Entry 'hdx'", r"stable range", SPHP]),
    ("hdx 0", sph(setv(["kernel", "hdx"], 0)), [r"Entry 'hdx'", SPHP]),
    ("quintic spline hdx 0.7", sph(setv(["kernel"], {"type": "quinticSpline", "hdx": 0.7})),
     [r"Entry 'hdx'", r"quinticSpline", SPHP]),
    ("unknown kernel", sph(setv(["kernel", "type"], "wendlandC3")), [r"Unknown kernel type wendlandC3", SPHP]),
    ("unknown viscosity", sph(setv(["fluid", "viscosity", "type"], "turbulent")),
     [r"Unknown viscosityModel type turbulent", SPHP]),
    ("unknown density diffusion", sph(setv(["densityDiffusion", "type"], "fickian")), [r"type fickian", SPHP]),
    ("unknown walls", sph(setv(["walls", "type"], "mirror")), [r"type mirror", SPHP]),
    ("unknown time scheme", sph(setv(["timeScheme", "type"], "rk4")), [r"type rk4", SPHP]),
    ("unknown shifting", sph(setv(["shifting"], {"type": "lind"})), [r"type lind", SPHP]),
    ("unknown equation of state", sph(setv(["fluid", "equationOfState", "type"], "cole")), [r"type cole", SPHP]),
    ("dimension 4", sph(setv(["dimension"], 4)), [r"Entry 'dimension'", SPHP]),
    ("dimension 3 on 2D particles", sph(setv(["dimension"], 3)),
     [r"Entry 'dimension' is 3", r"plane", r"positions"]),
    ("rho0 1 on a set-up at 1000", sph(setv(["fluid", "rho0"], 1)), [r"'rho0'", r"maxDensityVariation", r"rho"]),
    ("maxDensityVariation -1", sph(setv(["maxDensityVariation"], -1)), [r"Entry 'maxDensityVariation'", SPHP]),
    ("c0 too small for Mach 0.1", sph(setv(["fluid", "equationOfState", "c0"], 5)), [r"c0 = 5", r"too small", SPHP]),
    ("c0 negative", sph(setv(["fluid", "equationOfState", "c0"], -1)), [r"Entry 'c0'", SPHP]),
    ("Ma 2", sph(lambda s: s["fluid"]["equationOfState"].update(Ma=2)), [r"Entry 'Ma'", SPHP]),
    ("logInterval 0", sph(setv(["logInterval"], 0)), [r"Entry 'logInterval'", SPHP]),
    ("gravityRampTime -1", sph(setv(["gravityRampTime"], -1)), [r"Entry 'gravityRampTime'", SPHP]),
    ("minParticlesPerThread 0", sph(setv(["minParticlesPerThread"], 0)), [r"Entry 'minParticlesPerThread'", SPHP]),
    ("domain max below min", sph(setv(["domain"], {"min": (0, 0, 0), "max": (-1, 1, 0)})), [r"Entry 'max'", SPHP]),
    ("domain periodic w", sph(setv(["domain"], {"min": (-1, -1, 0), "max": (1, 1, 0), "periodic": ["w"]})),
     [r"periodic", r"unknown direction w", SPHP]),
    ("domain too small for the particles", sph(setv(["domain"], {"min": (0.01, 0.01, 0), "max": (1, 1, 0)})),
     [r"Particle \d+ at \(", r"outside the domain \(", r"positions", SPHP]),
    ("closePairRadius 1.5", sph(setv(["shifting"], {"type": "deltaPlus", "closePairRadius": 1.5})),
     [r"Entry 'closePairRadius'", SPHP]),
    ("surfaceFade reversed", sph(setv(["densityDiffusion"], {"type": "fourtakas", "surfaceFade": (0.99, 0.95)})),
     [r"Entry 'surfaceFade'", SPHP]),
    ("old probes entry", sph(setv(["probes"], {"fields": ["p"]})), [r"Entry 'probes'", r"function object"]),
    ("walls slip partial", sph(setv(["walls", "slip"], "partial")), [r"slip", SPHP]),
    ("walls velocityExtrapolation linear", sph(setv(["walls", "velocityExtrapolation"], "linear")),
     [r"Entry 'velocityExtrapolation'", SPHP]),
    ("adaptThreads not a switch", sph(setv(["adaptThreads"], "sometimes")), [r"adaptThreads", SPHP]),
    ("shifting velocity mean", sph(setv(["shifting"], {"type": "fickian", "velocity": "mean"})),
     [r"Entry 'velocity'", SPHP]),
    ("densityEquation unknown", sph(setv(["densityEquation"], "integral")), [r"Entry 'densityEquation'", SPHP]),
    ("pressureGradient unknown", sph(setv(["pressureGradient"], "antisymmetric")), [r"Entry 'pressureGradient'", SPHP]),
    ("pairPrecision unknown", sph(setv(["pairPrecision"], "single")), [r"Entry 'pairPrecision'", SPHP]),
    ("normalise on monaghanCleary viscosity",
     sph(setv(["fluid", "viscosity"], {"type": "monaghanCleary", "nu": 1e-6, "normalise": True})),
     [r"Unknown entry 'normalise'", SPHP]),
    ("densityEquation summation with a density diffusion",
     sph(setv(["densityEquation"], "summation")), [r"densityEquation summation", r"densityDiffusion", SPHP]),
    ("transportVelocity backgroundPressure -1",
     sph(setv(["shifting"], {"type": "transportVelocity", "backgroundPressure": -1})),
     [r"Entry 'backgroundPressure'", SPHP]),
    ("transportVelocity with an A", sph(setv(["shifting"], {"type": "transportVelocity", "A": 2})),
     [r"Unknown entry 'A'", SPHP]),
    ("shifting consistent maybe", sph(setv(["shifting"], {"type": "fickian", "consistent": "maybe"})),
     [r"consistent", SPHP]),
    ("monaghanCleary viscosity without nu", sph(setv(["fluid", "viscosity"], {"type": "monaghanCleary"})),
     [r"Entry 'nu' not found", SPHP]),
    ("artificial viscosity without alpha", sph(drop(["fluid", "viscosity", "alpha"])), [r"Entry 'alpha' not found", SPHP]),
    ("laminar viscosity without nu", sph(setv(["fluid", "viscosity"], {"type": "laminar"})), [r"Entry 'nu' not found", SPHP]),
    # constant/g
    ("g missing", remove("constant/g"), [r"gravity file", r"constant/g"]),
    ("g empty", write_file("constant/g", ""), [r"constant/g"]),
    ("g with a misspelled class", raw("constant/g", r"uniformDimensionedVectorField", "uniformDimensionedVectorFeld"),
     [r"uniformDimensionedVectorField", r"constant/g"]),
    ("g without value", raw("constant/g", r"value\s+[^;]+;", ""), [r"'value'", r"constant/g"]),
    ("g out of the 2D plane", raw("constant/g", r"value\s+[^;]+;", "value (0 -9.81 1);"), [r"x-y plane", r"g"]),
    ("g 1e999", raw("constant/g", r"value\s+[^;]+;", "value (0 -1e999 0);"), [r"out of the range", r"constant/g"]),
    # the start time's particles
    ("type field missing", remove("0/lagrangian/particles/type"), [r"Missing particle field", r"/type"]),
    ("rho field missing", remove("0/lagrangian/particles/rho"), [r"Missing particle field", r"/rho"]),
    ("positions missing", remove("0/lagrangian/particles/positions"), [r"positions"]),
    ("type 7", set_value("type", jf, "7"), [r"has type 7", r"/type"]),
    ("rho with too few values", raw("0/lagrangian/particles/rho", r"\n(\d+)\n\(", lambda m: "\n%d\n(" % (int(m.group(1)) + 1)),
     [r"rho"]),
    ("two particles at the same position", copy_position(jf2, jf), [r"same\s+position", r"positions"]),
    ("fluid particle inside the wall", lambda: None, None),  # filled below
    ("one particle with U = 1000", set_value("U", jf2, "(1000 0 0)"), [r"particle \d+", r"/U", r"c0"]),
    ("negative mass", set_value("mass", jf, "-1"), [r"non-positive mass"]),
    ("positions garbage", raw("0/lagrangian/particles/positions", r"\n\(\n", "\n(\nxyz\n"), [r"positions"]),
    ("no fluid particles", raw("0/lagrangian/particles/type", r"\n(\d+)\n\((?s:.*)\)", lambda m: "\n%s\n(\n%s\n)" % (m.group(1), "\n".join(["1"]*int(m.group(1))))),
     [r"No fluid particles"]),
    # system/controlDict
    ("writeInterval 0", ctl(writeInterval=0), [r"Entry 'writeInterval'", CD]),
    ("writeInterval -1e-4", ctl(writeInterval=-1e-4), [r"Entry 'writeInterval'", CD]),
    ("writeInterval 1e999", lambda: (make_case(), raw("system/controlDict", r"writeInterval\s+[^;]+;", "writeInterval 1e999;")())[-1],
     [r"'writeInterval'", r"out of the range", CD]),
    ("deltaT 0 with a fixed step", ctl(deltaT=0, adjustTimeStep=False), [r"Entry 'deltaT'", CD]),
    ("deltaT negative", ctl(deltaT=-1e-5), [r"Entry 'deltaT'", CD]),
    ("maxDeltaT negative", ctl(maxDeltaT=-1), [r"Entry 'maxDeltaT'", CD]),
    ("maxCo 0", ctl(maxCo=0), [r"Entry 'maxCo'", CD]),
    ("endTime -1", ctl(endTime=-1), [r"Entry 'endTime'", CD]),
    ("endTime before startTime", ctl(endTime=0.001, startTime=0.002, startFrom="startTime"), [r"Entry 'endTime'", CD]),
    ("writeControl runtime", ctl(writeControl="runtime"), [r"Entry 'writeControl'", r"runtime", CD]),
    ("startFrom first", ctl(startFrom="first"), [r"Entry 'startFrom'", CD]),
    ("writeInterval 2.5 steps", ctl(writeControl="timeStep", writeInterval=2.5), [r"Entry 'writeInterval'", CD]),
    ("vtkFormat xml", ctl(writeVTK=True, vtkFormat="xml"), [r"Entry 'vtkFormat'", CD]),
    ("endTime a word", ctl(endTime="abc"), [r"endTime", CD]),
]


def inside_wall():
    # a fluid particle moved to 0.3 dx from a wall particle
    p, lines, start = field_lines("positions")
    m = re.match(r"\(([^ ]+) ([^ ]+) ([^ )]+)\)(.*)", lines[start + iw])
    x, y, z = float(m.group(1)), float(m.group(2)), float(m.group(3))
    dx = 0.05715/N
    lines[start + jf] = "(%.17g %.17g %.17g)%s" % (x + 0.3*dx, y, z, m.group(4))
    open(p, "w").write("\n".join(lines))


# A libSPH built without the single-precision lanes (the default; Allwmake
# records the setting) refuses pairPrecision mixed
settings = os.path.join(os.environ["SPH_LIBBIN"], "..", "buildSettings")
if os.path.exists(settings) and open(settings).read().strip() == "SPH_MIXED_PRECISION=":
    inputs.append(("pairPrecision mixed in a build without single-precision lanes",
                   sph(setv(["pairPrecision"], "mixed")),
                   [r"Entry 'pairPrecision'", r"SPH_MIXED_PRECISION", SPHP]))

for k, (name, f, pats) in enumerate(inputs):
    if name == "fluid particle inside the wall":
        inputs[k] = (name, inside_wall, [r"lies inside the wall", r"wall particle \d+"])

good_runs = []
counts = {"refused clearly": 0, "accepted silently": 0, "crashed": 0, "unclear": 0}
# OpenFOAM's banner says "sigFpe : Enabling ...": a crash shows a stack trace
CRASH = re.compile(r"(printStack|sigHandler|#\d+\s+Foam::|Segmentation fault|\bAborted\b|terminate called)")
for name, mutate, pats in inputs:
    restore()
    start_files = case_files(os.path.join(case.path, "0"))
    mutate()
    after_mutation = case_files(os.path.join(case.path, "0"))
    rc, log, dt = run_sphFoam()
    written = [e for e in os.listdir(case.path) if e not in os.listdir(pristine) and e not in ("log.sphFoam",)]
    damaged = case_files(os.path.join(case.path, "0")) != after_mutation
    if rc is None:
        kind, why = "crashed", "hung (> %d s)" % TIMEOUT
    elif rc < 0 or rc >= 128 or CRASH.search(log):
        kind, why = "crashed", "exit %s" % rc
    elif rc == 0:
        kind, why = "accepted silently", "exit 0"
    else:
        missing = [p for p in pats if not re.search(p, log)]
        if missing or written or damaged:
            kind = "unclear"
            why = "exit %d%s%s%s" % (rc, ", message lacks %s" % missing if missing else "",
                                     ", wrote %s" % written if written else "",
                                     ", start time changed" if damaged else "")
        else:
            kind, why = "refused clearly", "exit %d, %.1f s" % (rc, dt)
    counts[kind] += 1
    lines = log.split("\n")
    at = next((k for k, l in enumerate(lines) if "FOAM FATAL" in l), None)
    first = next((l.strip() for l in lines[at + 1:] if l.strip()), "") if at is not None else ""
    c.check("%s: %s" % (name, kind), kind == "refused clearly", "(%s) %s" % (why, first[:110]))
    if kind != "refused clearly":
        print(log[-1200:])

    # a correct run in the same case afterwards
    restore()
    rc, log, dt = run_sphFoam()
    good_runs.append(rc == 0 and "End" in log)
    if not good_runs[-1]:
        c.check("correct run after '%s'" % name, False, "(exit %s)" % rc)
        print(log[-1500:])

n_ok = counts["refused clearly"]
print("sphFoam sweep: %d refused clearly, %d accepted silently, %d crashed%s"
      % (n_ok, counts["accepted silently"], counts["crashed"],
         (", %d unclear" % counts["unclear"]) if counts["unclear"] else ""))
c.check("sweep of %d bad inputs, all refused clearly" % len(inputs), n_ok == len(inputs) and len(inputs) >= 60)
c.check("a correct run in the same case after each bad input", len(good_runs) == len(inputs) and all(good_runs),
        "(%d of %d)" % (sum(good_runs), len(good_runs)))
c.finish()
