# This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).
"""Hydrostatic tank held at rest for t sqrt(g/H) = 100 with delta-plus
shifting (tests/stability/hydrostaticLong.py, short version at H/dx = N):
with the density diffusion faded out at the free surface (surfaceFade
(0.95 0.99)) the spurious kinetic energy decays (its mean over the last
quarter of the run below half that of the second quarter, and below the
level left at the end of settling), the centre-line pressure stays within
1 % of rho0 g H and the free-surface particles drift less than 0.1 dx.
The same run without the fade is the baseline it is compared with: the
fade decays the energy at least as well (a ratio last / second quarter no
higher than the unfaded run's; now 0.05 against 1.56: without the fade the
term keeps removing the density that the truncated supports of the outer
rows need, so the surface creeps).  Nothing is asserted about the baseline
alone: an unfaded run that got better passes; a change that lost the fade
fails the first group."""
import os, sys
HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "lib"))
sys.path.insert(0, os.path.join(HERE, "..", "..", "stability"))
from sphcase import Checks  # noqa: E402
import hydrostaticLong  # noqa: E402

n = int(os.environ.get("SPH_TANKREST_N", "15"))
T = float(os.environ.get("SPH_TANKREST_T", "100"))
runs = {}
for label, fade in (("faded", (0.95, 0.99)), ("unfaded", None)):
    hist, r = hydrostaticLong.run("deltaPlus", n, T, fade=fade, tag="_tankAtRest")
    settle = hist[(hist[:, 0] >= 15) & (hist[:, 0] <= 25), 1].mean()
    r["settle"] = settle
    runs[label] = r
    print("  %-8s H/dx %d to T %.1f: KE/(m g H) after settling (T 15-25) %.2e, max %.2e, end %.2e, "
          "last/second quarter %.3f; pressure error %.2f %%; surface drift %.3f dx" % (
              label, n, r["T"], settle, r["KEmax"], r["KEend"], r["KEdecay"], 100*r["pErrEnd"], r["driftEnd"]))
f, u = runs["faded"], runs["unfaded"]
c = Checks()
c.check("both runs reach T = %g" % T, f["completed"] and u["completed"])
c.check("faded: kinetic energy decaying (last / second quarter < 0.5)", f["KEdecay"] < 0.5,
        "(%.3f)" % f["KEdecay"])
c.check("faded: kinetic energy at the end below the level after settling", f["KEend"] < f["settle"],
        "(%.2e against %.2e)" % (f["KEend"], f["settle"]))
c.check("faded: pressure error below 1 % of rho0 g H", f["pErrEnd"] < 0.01, "(%.2f %%)" % (100*f["pErrEnd"]))
c.check("faded: free-surface drift below 0.1 dx", f["driftEnd"] < 0.1, "(%.3f dx)" % f["driftEnd"])
c.check("faded decays the kinetic energy at least as well as unfaded (last / second quarter not higher)",
        f["KEdecay"] <= u["KEdecay"], "(%.3f against %.3f)" % (f["KEdecay"], u["KEdecay"]))
c.finish()
