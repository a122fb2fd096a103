# This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).
"""Restart equivalence: a dam break run 0 -> T and one stopped at T/2 and
continued with startFrom latestTime give the same fields at T (binary
output, 17 digits: the difference is round-off)."""
import os, sys, shutil
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "lib"))
from sphcase import Case, Checks, np
from smallDamBreak import small_dam_break

c = Checks()
for scheme in ("kickDriftKick", "predictorCorrector"):
    def ch(s):
        s["timeScheme"]["type"] = scheme
    T = 0.04
    full = small_dam_break("restart_full_" + scheme, endTime=T, writeInterval=T/2, sph_changes=ch)
    full.run("sphSetParticles")
    full.run("sphFoam")

    half = small_dam_break("restart_half_" + scheme, endTime=T/2, writeInterval=T/2, sph_changes=ch)
    half.run("sphSetParticles")
    half.run("sphFoam")
    # continue: same case, endTime T, startFrom latestTime
    half2 = small_dam_break("restart_half_" + scheme, endTime=T, writeInterval=T/2, sph_changes=ch, clean=False)
    half2.run("sphFoam", log="log.sphFoam.restart")
    log = open(os.path.join(half2.path, "log.sphFoam.restart")).read()
    import re
    steps = [float(v) for v in re.findall(r"^Time = ([0-9.e+-]+)  deltaT", log, re.M)]
    c.check(scheme + ": the second run continued from T/2",
            len(steps) > 0 and min(steps) > T/2 and "rates of the last step" in log or
            (scheme != "kickDriftKick" and len(steps) > 0 and min(steps) > T/2),
            "(first logged time %s)" % (steps[0] if steps else None))

    tf = dict((round(t, 10), n) for t, n in full.times())
    th = dict((round(t, 10), n) for t, n in half2.times())
    if round(T, 10) not in tf or round(T, 10) not in th:
        c.check(scheme + ": both runs reached T", False)
        continue
    A = full.cloud(tf[round(T, 10)])
    B = half2.cloud(th[round(T, 10)])
    ia, ib = np.argsort(A["origId"]), np.argsort(B["origId"])
    same_ids = np.array_equal(A["origId"][ia], B["origId"][ib])
    c.check(scheme + ": same particles at T", same_ids)
    if not same_ids:
        continue
    dx = 0.05715/16
    dpos = np.abs(A["positions"][ia] - B["positions"][ib]).max()/dx
    dU = np.abs(A["U"][ia] - B["U"][ib]).max()/np.abs(A["U"]).max()
    drho = np.abs(A["rho"][ia] - B["rho"][ib]).max()/1000
    print("  %s: max |dx|/dx = %.2e, max |dU|/max|U| = %.2e, max |drho|/rho0 = %.2e"
          % (scheme, dpos, dU, drho))
    c.check(scheme + ": fields at T equal to round-off (1e-9)", max(dpos, dU, drho) < 1e-9,
            "(%.1e)" % max(dpos, dU, drho))
c.finish()
