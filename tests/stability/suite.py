#!/usr/bin/python3
# This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).
"""The stability suite, full versions (the short ones are case tests in
./Alltest: rotatingPatch, damBreakLong, hydrostaticTank, tankAtRest, taylorGreen;
the tank is run with and without the density diffusion's surfaceFade).
Runs each hard case with and without the switches it needs and writes
doc/stability/results.md (the table committed with the code) and the
history CSVs beside it.

    rotating square patch, 50 particles per side, to t = 5
    dam break (Lobovsky geometry), H/dx = 30, to T = 8
    hydrostatic tank held for t sqrt(g/H) = 100 (pressure; and with shifting:
        kinetic energy, surface drift, tests/stability/hydrostaticLong.py)
    Taylor-Green at Re = 100 and 1000 to t = 2, with and without shifting

usage: tests/stability/suite.py [--only rotatingPatch,damBreak,tank,taylorGreen]
"""
import argparse
import os
import re
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.abspath(os.path.join(HERE, "..", ".."))
sys.path.insert(0, HERE)
sys.path.insert(0, os.path.join(HERE, "..", "cases", "lib"))
import rotatingPatch  # noqa: E402
import damBreakLong  # noqa: E402
import hydrostaticLong  # noqa: E402
from sphcase import np  # noqa: E402

ap = argparse.ArgumentParser()
ap.add_argument("--only", default="rotatingPatch,damBreak,tank,taylorGreen")
ap.add_argument("--out", default=os.path.join(ROOT, "doc", "stability"))
a = ap.parse_args()
os.makedirs(a.out, exist_ok=True)
only = a.only.split(",")
md = []


def section(title, lines):
    md.append("## " + title + "\n\n" + "\n".join(lines) + "\n")
    print("\n".join(lines))
    sys.stdout.flush()


if "rotatingPatch" in only:
    n, tEnd = 50, 5.0
    rows = ["Command: `tests/stability/rotatingPatch.py --n %d --tEnd %g`\n" % (n, tEnd),
            "| scheme | reaches t = 5 | min pair / dx (all) | min pair / dx (core r < 0.35 L) | detached (none within 2h) | stretched (none within 1.5 dx) | max abs(dL/L) | p_centre(t <= 0.5) / abs(p0) | ns/particle-step |",
            "|---|---|---|---|---|---|---|---|---|"]
    for s in ("standard", "tic", "shifting", "deltaPlusSun", "deltaPlus"):
        hist, r = rotatingPatch.run(s, n, tEnd)
        np.savetxt(os.path.join(a.out, "rotatingPatch_%s_%d.csv" % (s, n)), hist, delimiter=",",
                   header="t,minPairOverDx,detached,dL_over_L0,pCentre_over_absP0,voidFraction,minPairCoreOverDx,"
                          "stretched",
                   comments="")
        rows.append("| %s | %s | %.3f | %.3f | %d | %d | %.2e | %.3f | %.0f |" % (
            s, "yes" if r["completed"] else "no (t = %.2f)" % r["tEnd"], r["minPairOverDx"],
            r["minPairCoreOverDx"], r["separatedMax"], r["stretchedMax"], r["angularMomentumDriftMax"],
            r["centrePressureEarly"], 1e9/r["particleStepsPerS"] if r["particleStepsPerS"] else 0))
    section("Rotating square patch (L = 1, omega = 1, c0 = 10 U_max, inviscid, delta-SPH antuono 0.1)", rows)

if "damBreak" in only:
    n = 30
    rows = ["Command: `tests/stability/damBreakLong.py --n %d --TEnd 8`\n" % n,
            "| densityDiffusion | reaches T = 8 | depth beyond walls / dx | mass exact | wall-pressure noise / (rho g H) | wall time [s] |",
            "|---|---|---|---|---|---|"]
    for d in ("none", "fourtakas", "antuono"):
        r = damBreakLong.run(d, n, 8.0)
        rows.append("| %s | %s | %.1e | %s | %.4f | %.1f |" % (
            d, "yes" if r["completed"] else "no (T = %.2f)" % r["TEnd"], r["depthOverDx"],
            "yes" if r["massExact"] and r["nFluid"] == r["nFluid0"] else "no", r["noise"], r["wall_s"]))
    section("Dam break to T = 8 (H = 0.3 m, H/dx = 30, closed tank 3H high, Adami free-slip walls)", rows)


def case_test(name, env):
    e = dict(os.environ, **env)
    t0 = time.time()
    r = subprocess.run(["/usr/bin/python3", os.path.join(ROOT, "tests", "cases", name, "test.py")],
                       env=e, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    return r.returncode, r.stdout, time.time() - t0


if "tank" in only:
    tEnd = 100*np.sqrt(0.5/9.81)
    rc, out, wall = case_test("hydrostaticTank", {"SPH_TANK_TEND": "%.4f" % tEnd})
    rows = ["Command: `SPH_TANK_TEND=%.2f tests/cases/hydrostaticTank/test.py` (t sqrt(g/H) = 100)\n" % tEnd,
            "```"] + [l for l in out.splitlines() if "[" in l or "densityDiffusion" in l] + ["```"]
    section("Hydrostatic tank held for t sqrt(g/H) = 100 (H/dx = 25)", rows)
    rows = ["Command: `tests/stability/hydrostaticLong.py --n 25 --T 100 [--fade 0.95,0.99]` (Fourtakas diffusion; KE over m g H;"
            " surface drift: the top layer's mean displacement since the end of the gravity ramp)\n",
            "| shifting | reaches T = 100 | max KE after T = 2 | KE at the end | KE last / second quarter |"
            " pressure error at the end | surface drift / dx | vertical / dx |",
            "|---|---|---|---|---|---|---|---|"]
    # Without and with the density diffusion's free-surface fade (recommended for long runs at rest)
    for fade in (None, (0.95, 0.99)):
        for s in ("none", "fickian", "deltaPlus"):
            hist, r = hydrostaticLong.run(s, 25, 100.0, fade=fade)
            np.savetxt(os.path.join(a.out, "hydrostaticLong_%s_25%s.csv" % (s, hydrostaticLong.suffix(0.02, fade))),
                       hist, delimiter=",",
                       header="T,KE_over_mgH,pressureError,surfaceDrift_over_dx,surfaceDriftY_over_dx", comments="")
            rows.append("| %s | %s | %.2e | %.2e | %.2f | %.2f %% | %.3f | %+.3f |" % (
                s + ("" if fade is None else ", surfaceFade (%g %g)" % fade),
                "yes" if r["completed"] else "no (T = %.1f)" % r["T"], r["KEmax"], r["KEend"], r["KEdecay"],
                100*r["pErrEnd"], r["driftEnd"], r["driftYEnd"]))
    section("Hydrostatic tank to t sqrt(g/H) = 100 with shifting: kinetic energy and surface drift", rows)

if "taylorGreen" in only:
    rows = ["| Re | shifting | t | amplitude / exact | L1 velocity error | min pair / dx over the run |",
            "|---|---|---|---|---|---|"]
    for Re in ("100", "1000"):
        for sh in ("fickian", "none"):
            rc, out, wall = case_test("taylorGreen", {"SPH_TG_RE": Re, "SPH_TG_TEND": "2", "SPH_TG_SHIFT": sh})
            lines = re.findall(r"t = ([0-9.]+)  amplitude/exact = ([0-9.]+)  L1\(velocity\) = ([0-9.]+)  min pair ([0-9.]+) dx", out)
            if not lines:
                rows.append("| %s | %s | failed | | | |" % (Re, sh))
                continue
            t, amp, l1, _ = lines[-1]
            dmin = min(float(l[3]) for l in lines)
            rows.append("| %s | %s | %s | %s | %s | %.3f |" % (Re, sh, t, amp, l1, dmin))
    section("Taylor-Green vortex to t = 2 (50 x 50, periodic, c0 = 10, background pressure 1)",
            ["Command: `SPH_TG_RE=<Re> SPH_TG_TEND=2 SPH_TG_SHIFT=<fickian|none> tests/cases/taylorGreen/test.py`\n"] + rows)

with open(os.path.join(a.out, "results.md"), "w") as f:
    f.write("# Stability suite: results\n\nWritten by `tests/stability/suite.py` (%s).\n\n" % time.strftime("%Y-%m-%d"))
    f.write("\n".join(md))
print("wrote", os.path.join(a.out, "results.md"))
