# This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).
"""The cavity tutorial at Re 100 (its Allrun, to t U/L = 15): the centreline
velocities within 2.5 % (u) and 1 % (v) of U (RMS) of Ghia et al. 1982,
as its validation script reports (the same scheme as tests/cases/cavity,
whose sampling this checks independently)."""
import os, sys, re
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "lib"))
from sphcase import Checks, run_tutorial

case, r = run_tutorial("cavity", tail=800, case_name="cavityTutorial")
c = Checks()
m = re.search(r"RMS\(u on x = L/2\) = ([0-9.]+) U, RMS\(v on y = L/2\) = ([0-9.]+) U", r.stdout)
c.check("Allrun passes: RMS(u) below 0.025 U, RMS(v) below 0.01 U", r.returncode == 0 and m is not None
        and float(m.group(1)) < 0.025 and float(m.group(2)) < 0.01,
        "(exit %d%s)" % (r.returncode, ", %s U and %s U" % m.groups() if m else ""))
c.finish()
