# This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).
"""sphCheckCase, the pre-run check of a case (Foam::SPH::sphCaseCheck):

- the damBreak2D tutorial with its old c0 = 22 m/s is flagged for its Mach
  number (the old run reached 2.93 m/s away from the walls' top, Ma 0.133;
  the jet up the downstream wall reaches 3.31 m/s: the check's estimate of
  the largest speed must lie within 10 % of that), and with the tutorial's
  c0 as committed it is not; its old walls of 4a (over which the old run
  lost 10 particles) are flagged, the committed tank (closed by a lid) is
  not;
- a dam break whose walls are lower than its fluid column is flagged for
  particles leaving the domain, the same scene under a lid is not;
- walls of one particle layer are flagged when the kernel support needs
  three, walls of three layers are not.

Every flag is checked in a scene that must raise it and in one that must
not, so that a check that always (or never) warns fails."""
import os, sys, re, shutil, subprocess
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "lib"))
from sphcase import Case, Checks, ROOT
from smallDamBreak import small_dam_break

c = Checks()


def check_case(case):
    """Run sphCheckCase; its exit status, log, and the parsed summary."""
    rc = case.run("sphCheckCase", check=False)
    log = case.log("sphCheckCase")
    m = re.search(r"Summary: Umax (\S+) m/s, c0 (\S+) m/s, Ma (\S+), wall layers (\d+) \(need (\d+)\)", log)
    if not m:
        print(log[-3000:])
        raise SystemExit("FAIL: no summary line in log.sphCheckCase")
    s = dict(Umax=float(m.group(1)), c0=float(m.group(2)), Ma=float(m.group(3)),
             layers=int(m.group(4)), need=int(m.group(5)))
    warnings = re.findall(r"^WARNING \((\w+)\): (.*)$", log, re.M)
    return rc, log, s, warnings


def topics(warnings):
    return sorted(set(t for t, _ in warnings))


def tutorial(name, c0=None, wallTop=None, domainTop=None):
    case = Case("caseCheck_" + name)
    src = os.path.join(ROOT, "tutorials", "damBreak2D")
    for d in ("system", "constant"):
        shutil.copytree(os.path.join(src, d), os.path.join(case.path, d), dirs_exist_ok=True)
    if c0 is not None:
        subprocess.run(["foamDictionary", os.path.join(case.path, "constant", "sphProperties"),
                        "-entry", "fluid/equationOfState/c0", "-set", str(c0)],
                       check=True, stdout=subprocess.DEVNULL)
    if wallTop is not None:
        subprocess.run(["foamDictionary", os.path.join(case.path, "system", "sphSetParticlesDict"),
                        "-entry", "regions/tank/max", "-set", "(0.234315 %g 0)" % wallTop],
                       check=True, stdout=subprocess.DEVNULL)
        subprocess.run(["foamDictionary", os.path.join(case.path, "constant", "sphProperties"),
                        "-entry", "domain/max", "-set", "(0.24 %g 0)" % domainTop],
                       check=True, stdout=subprocess.DEVNULL)
    case.run("sphSetParticles")
    return case


# 1. Mach number on the damBreak2D tutorial
old = tutorial("damBreak2D_c22", c0=22)
rc, log, s, w = check_case(old)
print("  damBreak2D, c0 22: Umax %.3f m/s, Ma %.3f, warnings %s" % (s["Umax"], s["Ma"], topics(w)))
c.check("damBreak2D with c0 = 22: Mach number flagged", "Mach" in topics(w) and s["Ma"] > 0.1 and rc == 1,
        "(Ma %.3f, exit %d)" % (s["Ma"], rc))
c.check("damBreak2D: the largest-speed estimate within 10 % of the 3.31 m/s the run reaches",
        abs(s["Umax"] / 3.31 - 1) < 0.10, "(%.3f m/s)" % s["Umax"])
m = re.search(r"recommended c0 = 10 Umax \+ 10 % = (\S+) m/s", log)
c.check("damBreak2D: recommended c0 is 10 Umax + 10 %, rounded up", m and 0 <= float(m.group(1)) - 11 * s["Umax"] < 1,
        "(%s)" % (m.group(1) if m else "missing"))

new = tutorial("damBreak2D")
rc, log, s, w = check_case(new)
print("  damBreak2D as committed: c0 %g m/s, Ma %.3f, warnings %s" % (s["c0"], s["Ma"], topics(w)))
c.check("damBreak2D as committed: Mach number not flagged", "Mach" not in topics(w) and s["Ma"] <= 0.1,
        "(c0 %g, Ma %.3f)" % (s["c0"], s["Ma"]))
c.check("damBreak2D as committed: no warning at all (walls high enough, layers enough)", not w and rc == 0,
        "(%s, exit %d)" % (topics(w), rc))

old = tutorial("damBreak2D_c22_walls4a", c0=22, wallTop=0.2286, domainTop=0.40)
rc, log, s, w = check_case(old)
c.check("damBreak2D as before (c0 22, walls of 4a): Mach and walls not high enough flagged",
        topics(w) == ["Mach", "domain"] and "fly over the walls" in " ".join(t for _, t in w),
        "(%s)" % topics(w))

# 2. walls lower than the fluid column (column 2a, walls to 1.5a)
a, n = 0.05715, 16
dx = a / n
L = 3 * dx
low = {"hydrostatic": True,
       "regions": {"tank": {"type": "wall", "min": (-L, -L, 0), "max": (4 * a + L, 1.5 * a, 0),
                            "holes": [{"min": (0, 0, 0), "max": (4 * a, 1, 0)}]},
                   "column": {"type": "fluid", "min": (0, 0, 0), "max": (a, 2 * a, 0)}}}
case = small_dam_break("caseCheck_lowWalls", particles=low)
case.run("sphSetParticles")
rc, log, s, w = check_case(case)
texts = " ".join(t for k, t in w if k == "domain")
c.check("walls lower than the fluid column: flagged", "lower than the fluid column" in texts and rc == 1,
        "(%s)" % topics(w))

# the same tank closed by a lid at 5a (fluid column 2a): nothing can leave
lid = {"hydrostatic": True,
       "regions": {"tank": {"type": "wall", "min": (-L, -L, 0), "max": (4 * a + L, 5 * a + L, 0),
                            "holes": [{"min": (0, 0, 0), "max": (4 * a, 5 * a, 0)}]},
                   "column": {"type": "fluid", "min": (0, 0, 0), "max": (a, 2 * a, 0)}}}
case = small_dam_break("caseCheck_lid", particles=lid)
case.run("sphSetParticles")
rc, log, s, w = check_case(case)
c.check("the same dam break under a lid: nothing leaves the domain", "domain" not in topics(w)
        and "container: closed" in log, "(%s)" % topics(w))

# 3. wall layers: Wendland C2 with h = 1.3 dx (support 2.6 dx) needs 3
def layers_case(name, nl):
    Lw = nl * dx
    parts = {"hydrostatic": True,
             "regions": {"tank": {"type": "wall", "min": (-Lw, -Lw, 0), "max": (4 * a + Lw, 5 * a + Lw, 0),
                                  "holes": [{"min": (0, 0, 0), "max": (4 * a, 5 * a, 0)}]},
                         "column": {"type": "fluid", "min": (0, 0, 0), "max": (a, 2 * a, 0)}}}
    case = small_dam_break(name, particles=parts)
    case.run("sphSetParticles")
    return check_case(case)

rc, log, s, w = layers_case("caseCheck_thinWalls", 1)
c.check("walls of 1 layer (support needs 3): flagged", "walls" in topics(w) and s["layers"] == 1 and s["need"] == 3,
        "(layers %d, need %d, %s)" % (s["layers"], s["need"], topics(w)))
rc, log, s, w = layers_case("caseCheck_thickWalls", 3)
c.check("walls of 3 layers (support needs 3): not flagged", "walls" not in topics(w) and s["layers"] >= 3,
        "(layers %d, need %d, %s)" % (s["layers"], s["need"], topics(w)))

c.finish()
