# This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).
"""Bad input stops with a clear error before anything is written: a missing
or mistyped entry (FatalIOError naming entry and file), non-positive dx or
h, an unknown model, no fluid particles, fluid inside the wall, a speed of
sound too small for the Mach limit; a blow-up writes the last good state,
names the step and the particle, and exits non-zero."""
import os, sys, re, shutil
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "lib"))
from sphcase import Case, Checks, np, sphio, tree_hashes, set_entry, drop_entry
from smallDamBreak import small_dam_break

c = Checks()


def expect(name, case, app, patterns, files_written_ok=False):
    rc = case.run(app, check=False)
    log = case.log(app)
    missing = [p for p in patterns if not re.search(p, log)]
    written = [n for t, n in case.times() if t > 0]
    ok = rc != 0 and not missing and (files_written_ok or not written)
    detail = "(exit %d%s%s)" % (rc, ", missing: %s" % missing if missing else "",
                                ", wrote %s" % written if written and not files_written_ok else "")
    c.check(name, ok, detail)
    if not ok:
        print(log[-1500:])
    return log


drop, setv = drop_entry, set_entry


def piston_shape(x0=0.2286):
    """A prescribed moving wall around the right wall of the small dam break
    (x0 = 4a), without its motion; x0 far away: a shape with no particle"""
    return {"type": "prescribed", "shape": {"type": "box", "min": (x0, -0.02, 0), "max": (x0 + 0.02, 0.2, 0)}}


# errors in constant/sphProperties, seen by sphFoam after a good set-up
cases = [
    ("missing entry dx", drop("dx"), [r"Entry 'dx' not found", r"sphProperties"]),
    ("wrong type of dx", setv(["dx"], "abc"), [r"sphProperties", r"(?i)(wrong|expected)"]),
    ("non-positive dx", setv(["dx"], -0.01), [r"Entry 'dx'", r"sphProperties"]),
    ("non-positive h/dx", setv(["kernel", "hdx"], 0), [r"Entry 'hdx'", r"sphProperties"]),
    ("unknown kernel", setv(["kernel", "type"], "wendlandC3"),
     [r"Unknown kernel type wendlandC3", r"wendlandC2", r"quinticSpline", r"sphProperties"]),
    ("unknown viscosity", setv(["fluid", "viscosity", "type"], "turbulent"),
     [r"Unknown viscosityModel type turbulent", r"artificial", r"laminar"]),
    ("c0 too small for Mach 0.1", setv(["fluid", "equationOfState", "c0"], 5),
     [r"Speed of sound c0 = 5", r"too small", r"sphProperties"]),
    ("closePairRadius out of range", setv(["shifting"], {"type": "deltaPlus", "closePairRadius": 1.5}),
     [r"Entry 'closePairRadius'", r"\[0, 1\)", r"sphProperties"]),
    ("surfaceFade out of order", setv(["densityDiffusion"], {"type": "fourtakas", "surfaceFade": (0.99, 0.95)}),
     [r"Entry 'surfaceFade'", r"0 < G0 < G1 <= 1", r"sphProperties"]),
    # moving walls and damping zones
    ("moving wall with no particle", setv(["movingWalls"], {"piston": dict(piston_shape(1.0), translation=(0.01, 0, 0))}),
     [r"moving wall 'piston' has no wall particle inside its shape", r"sphProperties"]),
    ("motion table shorter than the run",
     setv(["movingWalls"], {"piston": dict(piston_shape(), translation="table ((0 (0 0 0)) (0.02 (0.001 0 0)))")}),
     [r"Entry 'translation' of the moving wall 'piston'", r"covers t = 0 to 0.02", r"endTime"]),
    ("2D rotation about x", setv(["movingWalls"], {"flap": dict(piston_shape(), rotation={"origin": (0.23, 0, 0), "axis": (1, 0, 0), "angle": 0.1})}),
     [r"Entry 'axis' of the moving wall 'flap'", r"rotates about z"]),
    ("rotation with angle and omega", setv(["movingWalls"], {"flap": dict(piston_shape(), rotation={"origin": (0.23, 0, 0), "axis": (0, 0, 1), "angle": 0.1, "omega": 1})}),
     [r"exactly one of 'angle'", r"flap"]),
    ("omega that cannot be integrated", setv(["movingWalls"], {"flap": dict(piston_shape(), rotation={"origin": (0.23, 0, 0), "axis": (0, 0, 1), "omega": "sine", "omegaCoeffs": {"frequency": 1, "amplitude": 1, "scale": 1, "level": 0}})}),
     [r"Entry 'omega' of the moving wall 'flap'", r"cannot be integrated"]),
    ("moving wall leaving the domain", setv(["movingWalls"], {"piston": dict(piston_shape(), translation="table ((0 (0 0 0)) (0.04 (5 0 0)))")}),
     [r"moving wall 'piston' takes its particle", r"outside the domain"]),
    ("misspelled moving-wall entry", setv(["movingWalls"], {"piston": dict(piston_shape(), translaton=(0.01, 0, 0))}),
     [r"translaton", r"sphProperties"]),
    ("moving wall without a motion", setv(["movingWalls"], {"piston": piston_shape()}),
     [r"has neither 'translation' nor 'rotation'"]),
    ("unknown body motion", setv(["movingWalls"], {"piston": dict(piston_shape(), type="floatingg")}),
     [r"Unknown bodyMotion type floatingg", r"prescribed"]),
    ("floating body with no particle", setv(["movingWalls"], {"box": dict(piston_shape(1.0), type="floating", density=500)}),
     [r"moving wall 'box' has no wall particle inside its shape"]),
    ("floating body of negative mass", setv(["movingWalls"], {"box": dict(piston_shape(), type="floating", mass=-1)}),
     [r"Entry 'mass' of the floating body 'box' must be positive"]),
    ("floating body with density and mass", setv(["movingWalls"], {"box": dict(piston_shape(), type="floating", mass=1, density=500)}),
     [r"needs exactly one of 'density'"]),
    ("floating body with predictorCorrector", lambda d: (setv(["movingWalls"], {"box": dict(piston_shape(), type="floating", density=500)})(d),
                                                         setv(["timeScheme", "type"], "predictorCorrector")(d)),
     [r"Floating bodies need timeScheme kickDriftKick", r"predictorCorrector"]),
    ("floating body contact with restitution above 1",
     setv(["movingWalls"], {"box": dict(piston_shape(), type="floating", density=500, contact={"restitution": 1.5})}),
     [r"Entry 'restitution' of the contact of the floating body 'box' must be in \[0.15, 1\]", r"sphProperties"]),
    ("floating body contact with negative stiffness",
     setv(["movingWalls"], {"box": dict(piston_shape(), type="floating", density=500, contact={"stiffness": -1})}),
     [r"Entry 'stiffness' of the contact of the floating body 'box' must be positive"]),
    ("floating body contact with negative friction",
     setv(["movingWalls"], {"box": dict(piston_shape(), type="floating", density=500, contact={"friction": -0.1})}),
     [r"Entry 'friction' of the contact of the floating body 'box'"]),
    ("misspelled contact entry",
     setv(["movingWalls"], {"box": dict(piston_shape(), type="floating", density=500, contact={"frction": 0.3})}),
     [r"frction", r"sphProperties"]),
    # open boundaries
    ("open boundary outside the domain",
     setv(["openBoundaries"], {"inlet": {"type": "velocityInlet", "origin": (10, 0.05, 0), "normal": (-1, 0, 0),
                                         "U": "constant (-1 0 0)"}}),
     [r"The open boundary .inlet. has its plane at \(10 0.05", r"outside the domain", r"sphProperties"]),
    ("open boundary buffer thinner than the kernel support",
     setv(["openBoundaries"], {"inlet": {"type": "velocityInlet", "origin": (0.03, 0, 0), "normal": (1, 0, 0),
                                         "layers": 1, "U": "constant (1 0 0)"}}),
     [r"The buffer of the open boundary 'inlet' is 1 layers", r"thinner than the kernel support", r"'layers' 3"]),
    ("outlet with no fluid near it",
     setv(["openBoundaries"], {"outlet": {"type": "pressureOutlet", "origin": (0.2, 0.05, 0), "normal": (-1, 0, 0)}}),
     [r"The open boundary 'outlet' has no fluid particle in its buffer", r"nor next to it"]),
    ("inflow profile with a z component in 2D",
     setv(["openBoundaries"], {"inlet": {"type": "velocityInlet", "origin": (0.03, 0, 0), "normal": (1, 0, 0),
                                         "profile": '"vector(1, 0, 1)"'}}),
     [r"Entry 'profile' of the open boundary 'inlet'", r"no z component"]),
    ("inflow profile that is a scalar",
     setv(["openBoundaries"], {"inlet": {"type": "velocityInlet", "origin": (0.03, 0, 0), "normal": (1, 0, 0),
                                         "profile": '"2*y"'}}),
     [r"profile", r"(?i)vector"]),
    ("inlet with U and profile",
     setv(["openBoundaries"], {"inlet": {"type": "velocityInlet", "origin": (0.03, 0, 0), "normal": (1, 0, 0),
                                         "U": "constant (1 0 0)", "profile": '"vector(1, 0, 0)"'}}),
     [r"needs exactly one of 'U'"]),
    ("open boundaries with summation density",
     lambda d: (setv(["openBoundaries"], {"inlet": {"type": "velocityInlet", "origin": (0.03, 0, 0),
                                                    "normal": (1, 0, 0), "U": "constant (1 0 0)"}})(d),
                setv(["densityEquation"], "summation")(d), setv(["densityDiffusion"], {"type": "none"})(d)),
     [r"Open boundaries need densityEquation continuity"]),
    ("inlet table shorter than the run",
     setv(["openBoundaries"], {"inlet": {"type": "velocityInlet", "origin": (0.03, 0, 0), "normal": (1, 0, 0),
                                         "U": "table ((0 (0 0 0)) (0.01 (1 0 0)))"}}),
     [r"Entry 'U' of the open boundary 'inlet'", r"covers t = 0 to 0.01"]),
    ("non-reflecting outlet without lInf",
     setv(["openBoundaries"], {"outlet": {"type": "pressureOutlet", "origin": (0.03, 0, 0), "normal": (-1, 0, 0),
                                          "nonReflecting": True}}),
     [r"The open boundary 'outlet' has 'nonReflecting yes' and no 'lInf'", r"sphProperties"]),
    ("non-reflecting outlet with a negative lInf",
     setv(["openBoundaries"], {"outlet": {"type": "pressureOutlet", "origin": (0.03, 0, 0), "normal": (-1, 0, 0),
                                          "nonReflecting": True, "lInf": -1}}),
     [r"Entry 'lInf' of the open boundary 'outlet' must be a positive length", r"found -1"]),
    ("outlet pressure profile that is a vector",
     setv(["openBoundaries"], {"outlet": {"type": "pressureOutlet", "origin": (0.03, 0, 0), "normal": (-1, 0, 0),
                                          "profile": '"vector(1, 0, 0)"'}}),
     [r"profile", r"(?i)scalar"]),
    ("lInf of an outlet that is not non-reflecting",
     setv(["openBoundaries"], {"outlet": {"type": "pressureOutlet", "origin": (0.03, 0, 0), "normal": (-1, 0, 0),
                                          "lInf": 10}}),
     [r"The open boundary 'outlet' gives 'lInf' but not 'nonReflecting yes'"]),
    ("damping zone with negative beta", setv(["dampingZones"], {"beach": {"start": (0.1, 0, 0), "end": (0.2, 0, 0), "beta": -1}}),
     [r"Entry 'beta' of damping zone 'beach'", r"positive"]),
    ("damping zone of no length", setv(["dampingZones"], {"beach": {"start": (0.1, 0, 0), "end": (0.1, 0, 0), "beta": 5}}),
     [r"Damping zone 'beach'", r"coincide"]),
]
for name, change, patterns in cases:
    good = small_dam_break("badInput_" + re.sub(r"\W+", "_", name))
    good.run("sphSetParticles")
    bad = small_dam_break("badInput_" + re.sub(r"\W+", "_", name), sph_changes=change, clean=False)
    expect(name, bad, "sphFoam", patterns)

# errors in the particles
only_walls = {"regions": {"box": {"type": "wall", "min": (0, 0, 0), "max": (0.05, 0.05, 0)}}}
case = small_dam_break("badInput_no_fluid", particles=only_walls)
case.run("sphSetParticles")
expect("no fluid particles", case, "sphFoam", [r"No fluid particles"])

case = small_dam_break("badInput_fluid_in_wall")
case.run("sphSetParticles")
pos_file = os.path.join(case.path, "0", "lagrangian", "particles", "positions")
cl = case.cloud("0")
iw, jf = np.where(cl["type"] == 1)[0][0], np.where(cl["type"] == 0)[0][0]
lines = open(pos_file).read().split("\n")
start = lines.index("(") + 1
# the fluid particle 0.3 dx beside a wall particle (on it would be two
# particles at one position, refused as such)
m = re.match(r"\(([^ ]+) ([^ ]+) ([^ )]+)\)(.*)", lines[start + iw])
dx = 0.05715/16
lines[start + jf] = "(%.17g %s %s)%s" % (float(m.group(1)) + 0.3*dx, m.group(2), m.group(3), m.group(4))
open(pos_file, "w").write("\n".join(lines))
expect("fluid particle inside the wall", case, "sphFoam", [r"lies inside the wall"])

overlap = {"regions": {"wall": {"type": "wall", "min": (0, 0, 0), "max": (0.05, 0.05, 0)},
                       "water": {"type": "fluid", "min": (0.02, 0.02, 0), "max": (0.04, 0.04, 0)}}}
case = small_dam_break("badInput_overlap", particles=overlap)
expect("overlapping fluid and wall regions (sphSetParticles)", case, "sphSetParticles",
       [r"overlaps wall region", r"sphSetParticlesDict"])

# a restart from a damaged time directory (one written by sphFoam: it has
# uniform/time) is refused instead of filling the missing field with defaults
case = small_dam_break("badInput_damaged_restart", endTime=0.02, writeInterval=0.01)
case.run("sphSetParticles")
case.run("sphFoam")
last = case.times()[-1][1]
os.remove(os.path.join(case.path, last, "lagrangian", "particles", "U"))
case2 = small_dam_break("badInput_damaged_restart", endTime=0.03, writeInterval=0.01, clean=False)
rc = case2.run("sphFoam", check=False, log="log.sphFoam")
log = case2.log("sphFoam")
c.check("restart from a time directory with a missing field is refused",
        rc != 0 and "Missing particle field" in log and "/U" in log, "(exit %d)" % rc)

# a blow-up: far too large a time step.  The last good state is the state
# before the failed step: written to its own time directory, never over the
# start time, whose files must stay byte-identical (a blow-up at step 1 once
# wrote its rates of 3e22 over 0/, so that the corrected run blew up too)
for label, ctl in (("at step 1", {"maxCo": 4.0, "writeInterval": 0.02}),
                   ("later in the run", {"maxCo": 1.2, "writeInterval": 0.002, "endTime": 0.04})):
    case = small_dam_break("badInput_blowup", control_changes=ctl)
    case.run("sphSetParticles")
    before = tree_hashes(os.path.join(case.path, "0"))
    log = expect("blow-up %s stops with an error" % label, case, "sphFoam",
                 [r"Blow-up at step \d+", r"particle \d+", r"last good state"], files_written_ok=True)
    c.check("blow-up %s: the start time's files unchanged" % label,
            tree_hashes(os.path.join(case.path, "0")) == before)
    m = re.search(r"last good state \(time ([0-9.e-]+)\) (was written to|is the start time|was written at the last write time,) (\S+)", log)
    ok = False
    if m:
        tn = os.path.basename(m.group(3).strip('"').rstrip(","))
        try:
            good = case.cloud(tn)
            ok = np.isfinite(good["positions"]).all() and np.isfinite(good["rho"]).all() \
                and np.isfinite(good["U"]).all()
        except Exception as e:
            print("  cannot read the last good state:", e)
    c.check("blow-up %s: the last good state (%s) is readable and finite" % (label, m.group(2) if m else "?"), ok)
    # the corrected run from the start works
    for t, n in case.times():
        if t > 0:
            shutil.rmtree(os.path.join(case.path, n))
    fixed = small_dam_break("badInput_blowup", control_changes={"startFrom": "startTime"}, clean=False)
    rc = fixed.run("sphFoam", check=False)
    c.check("blow-up %s: the corrected run from the start time works" % label,
            rc == 0 and "End" in fixed.log("sphFoam"), "(exit %d)" % rc)
c.finish()
