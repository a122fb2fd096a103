# This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).
"""The damBreak2D tutorial, short (to T = t sqrt(2g/a) = 1.5): mass is
conserved exactly, no fluid particle crosses a wall or becomes NaN, and the
surge front is within 8 % of Martin & Moyce (1952) once the experiment's
gate-release delay (T shift of 0.175, as in Lethe's dam-break example) is
taken out; the raw deviation is printed as well."""
import os, sys, shutil, subprocess, math
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "lib"))
from sphcase import Case, Checks, np, ROOT, REFDATA, need_refdata

need_refdata(os.path.join(REFDATA, "dambreak2d_martin_moyce1952_front_pysph.csv"))
src = os.path.join(ROOT, "tutorials", "damBreak2D")
case = Case("damBreak2D")
shutil.rmtree(case.path)
shutil.copytree(src, case.path, ignore=shutil.ignore_patterns("0", "[0-9].*", "log.*", "postProcessing"))
r = subprocess.run([os.path.join(case.path, "Allrun"), "-test"], capture_output=True, text=True)
print(r.stdout[-2500:])
c = Checks()
c.check("Allrun -test succeeded", r.returncode == 0, "(exit %d)" % r.returncode)

a = 0.05715
times = case.times()
m0 = None
crossed, nan = 0, 0
depth = -1.0
for t, name in times:
    cl = case.cloud(name, fields=("mass", "type", "U", "rho"))
    fl = cl["type"] == 0
    if m0 is None:
        m0, n0 = math.fsum(cl["mass"][fl]), fl.sum()
    x = cl["positions"][fl]
    # the wall surface is at x = 0, 4a and y = 0, the first wall particles
    # dx/2 behind it: crossing the wall is passing them
    dx = a/40
    crossed += int(((x[:, 0] < -dx/2) | (x[:, 0] > 4*a + dx/2) | (x[:, 1] < -dx/2)).sum())
    depth = max(depth, -x[:, 0].min(), x[:, 0].max() - 4*a, -x[:, 1].min())
    nan += int((~np.isfinite(x)).sum() + (~np.isfinite(cl["U"])).sum())
    mlast, nlast = math.fsum(cl["mass"][fl]), fl.sum()
c.check("ran past T = 1.4", times and times[-1][0]*np.sqrt(2*9.81/a) > 1.4, "(%d writes)" % len(times))
c.check("fluid mass exact", mlast == m0 and nlast == n0, "(%d -> %d particles, mass %.17g -> %.17g)" % (n0, nlast, m0, mlast))
c.check("no fluid particle crossed a wall", crossed == 0,
        "(%d; deepest position beyond the wall surface %.2f dx)" % (crossed, depth/(a/40)))
c.check("no NaN", nan == 0)
r = subprocess.run(["/usr/bin/python3", os.path.join(case.path, "validation", "front.py"), case.path,
                    "--tmax", "1.5", "--time-shift", "0.175", "--no-plot"], capture_output=True, text=True)
print(r.stdout)
c.check("front within 8 % of Martin & Moyce (gate delay removed)", r.returncode == 0)
c.finish()
