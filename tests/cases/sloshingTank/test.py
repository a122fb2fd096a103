# This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).
"""The sloshingTank tutorial (a tank rolled at its first sloshing mode for
two periods, then at rest): the period of the free decay within 2 % of
linear theory (Allrun's validation/sloshing.py), the tank back upright at
rest at the end (its wall particles where they started, to round-off of the
integrated rotation), no water inside the walls, the fluid mass exact."""
import os, sys, shutil, subprocess, math, re
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "lib"))
from sphcase import Case, Checks, np, ROOT, run_tutorial

case, r = run_tutorial("sloshingTank", tail=1200)
c = Checks()
m = re.search(r"period within 2 % of linear theory \(([-+0-9.]+) %\)", r.stdout)
c.check("Allrun: free-decay period within 2 % of linear theory", r.returncode == 0 and m is not None,
        "(exit %d%s)" % (r.returncode, ", %s %%" % m.group(1) if m else ""))
times = case.times()
cl0 = case.cloud(times[0][1], fields=("type", "origId", "mass"))
cl = case.cloud(times[-1][1], fields=("type", "origId", "mass", "U"))
o0, o = np.argsort(cl0["origId"]), np.argsort(cl["origId"])
wall = cl0["type"][o0] == 1
dxw = np.abs(cl["positions"][o][wall] - cl0["positions"][o0][wall]).max()
uw = np.abs(cl["U"][o][wall]).max()
c.check("tank upright and at rest at the end", dxw < 1e-6 and uw < 1e-9, "(moved %.1e m, speed %.1e m/s)" % (dxw, uw))
x = cl["positions"][cl["type"] == 0]
dx = 0.0125
inside = (x[:, 0] > -dx/2) & (x[:, 0] < 1 + dx/2) & (x[:, 1] > -dx/2)
c.check("no water inside the walls", inside.all(), "(%d outside)" % (~inside).sum())
c.check("fluid mass exact", math.fsum(cl0["mass"][cl0["type"] == 0]) == math.fsum(cl["mass"][cl["type"] == 0]))
c.finish()
