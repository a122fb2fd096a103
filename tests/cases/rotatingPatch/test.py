# This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).
"""Rotating square patch (tests/stability/rotatingPatch.py), short version:
30 particles per side to t = 2.5.  With tensile instability control +
delta-plus shifting (R 0.4, close-pair repulsion) every pair of the patch
stays above 0.5 dx (smallest over the writes, every 0.1), no particle
detaches (none without a neighbour within the support 2h), angular
momentum stays within 1 % and the centre pressure over t <= 0.5 is within
5 % of the incompressible value p0(0) = -0.1473 rho omega^2 L^2.  The
standard scheme is the baseline: in the core (r < 0.35 L, where p < 0) its
smallest pair is compared with TIC + delta-plus's, which must be the larger
(now 0.63 dx against the standard scheme's 0.025 dx, the tensile
instability's clumps); nothing is asserted about the standard scheme
alone, so a better standard scheme passes.  A change that silently turned
TIC, shifting or its close-pair repulsion off fails the TIC + delta-plus
checks."""
import os, sys
HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "lib"))
sys.path.insert(0, os.path.join(HERE, "..", "..", "stability"))
from sphcase import Checks  # noqa: E402
import rotatingPatch  # noqa: E402

n, tEnd = 30, 2.5
_, std = rotatingPatch.run("standard", n, tEnd, writeInterval=0.1)
_, dp = rotatingPatch.run("deltaPlus", n, tEnd, writeInterval=0.1)
for s in (std, dp):
    print("  %-9s core min pair %.3f dx, min pair %.3f dx, detached %d (stretched %d), |dL/L| %.2e, "
          "p_c %.3f |p0|" % (
        s["scheme"], s["minPairCoreOverDx"], s["minPairOverDx"], s["separatedMax"], s["stretchedMax"],
        s["angularMomentumDriftMax"], s["centrePressureEarly"]))
c = Checks()
c.check("both runs reach t = %g" % tEnd, std["completed"] and dp["completed"])
c.check("core: TIC + delta-plus keeps the smallest pair larger than the standard scheme",
        dp["minPairCoreOverDx"] > std["minPairCoreOverDx"],
        "(%.3f dx against %.3f dx)" % (dp["minPairCoreOverDx"], std["minPairCoreOverDx"]))
c.check("TIC + delta-plus shifting: every pair stays above 0.5 dx", dp["minPairOverDx"] > 0.5,
        "(%.3f dx)" % dp["minPairOverDx"])
c.check("TIC + delta-plus shifting: no particle detaches", dp["separatedMax"] == 0)
c.check("TIC + delta-plus shifting: angular momentum within 1 %", dp["angularMomentumDriftMax"] < 0.01,
        "(%.2e)" % dp["angularMomentumDriftMax"])
c.check("centre pressure (t <= 0.5) within 5 % of the incompressible value",
        abs(dp["centrePressureEarly"] + 1) < 0.05, "(%.3f of p0)" % -dp["centrePressureEarly"])
c.finish()
