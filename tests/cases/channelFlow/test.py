# This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).
"""The channelFlow tutorial, full (20 s from rest): a Poiseuille channel
driven by a velocity inlet and a pressure outlet.  Its Allrun passes
(profile at mid-length within 2 % of the analytic one, mass flux in equals
out within 0.5 %, particle count within 1.5 % of its mean over the second
half), and the pressure gradient is Poiseuille's within 3 %."""
import os, sys, re
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "lib"))
from sphcase import Checks, run_tutorial

case, r = run_tutorial("channelFlow", tail=1200)
c = Checks()
c.check("Allrun: profile, flux balance and particle count within their tolerances", r.returncode == 0,
        "(exit %d)" % r.returncode)
m = re.search(r"dp/dx [-0-9.]+ Pa/m against [-0-9.]+: ([-+0-9.]+) %", r.stdout)
c.check("pressure gradient within 3 % of Poiseuille's", m is not None and abs(float(m.group(1))) < 3,
        "(%s %%)" % (m.group(1) if m else "?"))
c.finish()
