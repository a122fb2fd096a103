# This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).
"""Dam break to T = t sqrt(g/H) = 8 (tests/stability/damBreakLong.py), short
version at H/dx = 15: past the overturning wave and the second impact the
run ends normally (no NaN), no fluid particle is beyond a wall surface
(1e-2 dx), the mass is exact, and the high-passed wall pressure at 0.2 H is
less than half as noisy with delta-SPH (Fourtakas, Antuono) as without."""
import os, sys
HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "lib"))
sys.path.insert(0, os.path.join(HERE, "..", "..", "stability"))
from sphcase import Checks  # noqa: E402
import damBreakLong  # noqa: E402

n = 15
res = {d: damBreakLong.run(d, n, 8.0) for d in ("none", "fourtakas", "antuono")}
c = Checks()
for d, s in res.items():
    print("  %-10s T %.2f  depth %.1e dx  noise %.4f rho g H" % (d, s["TEnd"], s["depthOverDx"], s["noise"]))
    c.check("%s: reaches T = 8 without NaN" % d, s["completed"])
    c.check("%s: no particle beyond a wall" % d, s["inside"], "(depth %.1e dx)" % s["depthOverDx"])
    c.check("%s: mass exact, no particle lost" % d, s["massExact"] and s["nFluid"] == s["nFluid0"])
for d in ("fourtakas", "antuono"):
    c.check("%s: wall-pressure noise below half that without delta-SPH" % d,
            res[d]["noise"] < 0.5*res["none"]["noise"],
            "(%.4f against %.4f rho g H)" % (res[d]["noise"], res["none"]["noise"]))
c.finish()
