# This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).
"""The floatingBox tutorial, short (Allrun -test: to t = 5 s): the box
released 0.2 of its draft too high settles at Archimedes' draft within 1 %
(its heave range over the last second below 25 % of the initial offset),
stays upright and rigid, and the fluid mass is exact; the function object
sphBodies reports the body's centre and the fluid's force on it (the
weight, at rest).  Restart: the run
stopped at t = 2.5 s and restarted gives the uninterrupted run's body state
and particles at t = 3 s (within 1e-9 m)."""
import os, sys, math, re
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "lib"))
from sphcase import Case, Checks, np, ROOT, run_tutorial, sphio, restart_copy

case, r = run_tutorial("floatingBox", "-test", tail=1500)
c = Checks()
m = re.search(r"draft within 1 % of Archimedes' \(([-+0-9.]+) %\), heave settled \(range ([0-9.]+) %", r.stdout)
c.check("Allrun -test: draft within 1 % of Archimedes', heave settled", r.returncode == 0 and m is not None,
        "(exit %d%s)" % (r.returncode, ", draft %s %%, range %s %% of the offset" % m.groups() if m else ""))


def body(path, name):
    txt = open(os.path.join(path, name, "uniform", "sphBodies")).read()
    blk = re.search(r"\bbox\s*\{(.*?)\}", txt, re.S).group(1)
    return dict((k, np.array([float(v) for v in re.search(r"\b%s\s*\(([^)]*)\)" % k, blk).group(1).split()]))
                for k in ("centreOfRotation", "orientation", "velocity"))


times = dict((round(t, 6), n) for t, n in case.times())
b5 = body(case.path, times[5.0])
roll = math.degrees(math.atan2(b5["orientation"][3], b5["orientation"][0]))
c.check("the box stays upright", abs(roll) < 0.5, "(roll %.3f deg)" % roll)
cl0 = case.cloud(times[0.0], fields=("type", "origId", "mass"))
cl = case.cloud(times[5.0], fields=("type", "origId", "mass"))
o0, o = np.argsort(cl0["origId"]), np.argsort(cl["origId"])
box0 = (cl0["type"][o0] == 1) & (cl0["positions"][o0, 0] > 0.7) & (cl0["positions"][o0, 0] < 1.3) \
    & (cl0["positions"][o0, 1] > 0.4)
x0 = cl0["positions"][o0][box0, :2]
x1 = cl["positions"][o][box0, :2]
d0 = np.hypot(*(x0 - x0.mean(axis=0)).T)
d1 = np.hypot(*(x1 - b5["centreOfRotation"][:2]).T)
c.check("the box stays rigid", np.abs(d1 - d0).max() < 1e-9, "(%.1e m)" % np.abs(d1 - d0).max())
c.check("fluid mass exact", math.fsum(cl0["mass"][cl0["type"] == 0]) == math.fsum(cl["mass"][cl["type"] == 0]))

# the function object sphBodies: the body's centre as in its state, and
# the fluid's force on it at rest the weight (within 2 % over the last second)
rows = sphio.read_table(os.path.join(case.path, "postProcessing", "bodies", "0", "box.dat"))
at5 = np.argmin(np.abs(rows[:, 0] - 5.0))
dc = np.abs(rows[at5, 1:4] - b5["centreOfRotation"]).max()
late = rows[:, 0] >= 4.0
Fy = rows[late, 12].mean()
weight = 500*0.4*0.2*9.81
c.check("sphBodies: centre as the body's state, fluid force the weight at rest (within 2 %)",
        dc < 1e-9 and abs(Fy/weight - 1) < 0.02, "(centre %.1e m, force %.2f N against %.2f N)" % (dc, Fy, weight))

# restart from 2.5 s to 3 s
rc = restart_copy(case, "floatingBox_restart", 2.5, 3.0)
rpath = rc.path
rt = dict((round(t, 6), n) for t, n in rc.times())
ba, bb = body(case.path, times[3.0]), body(rpath, rt[3.0])
db = max(np.abs(ba[k] - bb[k]).max() for k in ba)
ca, cb = case.cloud(times[3.0], fields=("origId",)), rc.cloud(rt[3.0], fields=("origId",))
dp = np.abs(ca["positions"][np.argsort(ca["origId"])] - cb["positions"][np.argsort(cb["origId"])]).max()
c.check("restart at 2.5 s reproduces t = 3 s (body state and particles within 1e-9)", db < 1e-9 and dp < 1e-9,
        "(body %.1e, particles %.1e m)" % (db, dp))
c.finish()
