# This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).
"""The wavemakerFlume tutorial, short (Allrun -test: kd = 2.0 to t = 6.8 s):
the piston's particles are where its motion puts them, no water passes the
piston or the bottom, the fluid mass is exact, and the first-harmonic wave
height 2.5 depths from the paddle, before any reflection reaches it, is
within 5 % of Biesel's transfer function (the full three-kd validation with
the reflection from the absorbing zone: the tutorial's Allrun)."""
import os, sys, shutil, subprocess, math, re
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "lib"))
from sphcase import Case, Checks, np, ROOT, run_tutorial

case, r = run_tutorial("wavemakerFlume", "-test", tail=2500)
c = Checks()
m = re.search(r"first-harmonic height ([0-9.]+) m against Biesel ([0-9.]+) m: ([-+0-9.]+) %", r.stdout)
c.check("Allrun -test: height at x = 2.5 d within 5 % of Biesel", r.returncode == 0 and m is not None,
        "(exit %d%s)" % (r.returncode, ", %s %%" % m.group(3) if m else ""))

run = Case(os.path.join("wavemakerFlume", "runs", "kd2.0"), clean=False)
kd, d = 2.0, 0.4
k = kd/d
om = math.sqrt(9.81*k*math.tanh(kd))
T = 2*math.pi/om
S = 0.06/(2*(math.cosh(2*kd) - 1)/(math.sinh(2*kd) + 2*kd))
dx = 0.016
times = run.times()
cl0 = run.cloud(times[0][1], fields=("type", "origId", "mass"))
o0 = np.argsort(cl0["origId"])
paddle0 = (cl0["type"][o0] == 1) & (cl0["positions"][o0, 0] < 0) & (cl0["positions"][o0, 1] > 0)
m0 = math.fsum(cl0["mass"][cl0["type"] == 0])
worst, crossed, mass_ok = 0.0, 0, True
for t, name in times[1:]:
    cl = run.cloud(name, fields=("type", "origId", "mass", "body"))
    o = np.argsort(cl["origId"])
    xp = 0.5*S*min(t/(2*T), 1)*math.sin(om*t)
    moved = cl["positions"][o][paddle0, 0] - cl0["positions"][o0][paddle0, 0]
    worst = max(worst, np.abs(moved - xp).max())
    fl = cl["type"] == 0
    x = cl["positions"][fl]
    crossed += int(((x[:, 0] < xp - dx/2) | (x[:, 1] < -dx/2)).sum())
    mass_ok = mass_ok and math.fsum(cl["mass"][fl]) == m0
# (constant/paddle gives the motion to 10 digits)
c.check("piston particles at x_p(t) = (S/2) r(t) sin(omega t)", worst < 1e-9, "(largest difference %.2e m)" % worst)
c.check("no water behind the piston or below the bottom", crossed == 0, "(%d particle-writes)" % crossed)
c.check("fluid mass exact", mass_ok)
c.finish()
