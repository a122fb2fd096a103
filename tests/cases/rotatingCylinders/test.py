# This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).
"""The rotatingCylinders tutorial (circular Couette flow, Re = 5, the inner
cylinder a rotating wall): the azimuthal velocity within 2 % of omega R1 of
A r + B/r, the torque on the inner cylinder within 3 % of the analytic one
(Allrun's validation/couette.py), the torques on the two cylinders balanced
within 2 % at the steady state, the inner wall particles on their circles
at omega r, the fluid mass exact."""
import os, sys, shutil, subprocess, math, re
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "lib"))
from sphcase import Case, Checks, np, ROOT, run_tutorial, sphio

case, r = run_tutorial("rotatingCylinders", tail=1500)
c = Checks()
mu = re.search(r"largest ([0-9.]+) %\), torque within 3 % \(([-+0-9.]+) %\)", r.stdout)
c.check("Allrun: profile within 2 % and torque within 3 % of the analytic ones", r.returncode == 0 and mu is not None,
        "(exit %d%s)" % (r.returncode, ", profile %s %%, torque %s %%" % mu.groups() if mu else ""))

def moments(name):
    rows = []
    for f in sphio.sample_files(case.path, name, "moment.dat"):
        for line in open(f):
            if line.startswith("#") or not line.strip():
                continue
            v = line.replace("(", " ").replace(")", " ").split()
            rows.append([float(v[0]), float(v[3])])
    return np.array(rows)

inner, both = moments("innerTorque"), moments("allWalls")
late = inner[:, 0] >= 0.8*inner[-1, 0]
imbalance = abs(both[late, 1].mean())/abs(inner[late, 1].mean())
c.check("torques on the two cylinders balance (steady state)", imbalance < 0.02, "(sum %.2f %% of the inner one)" % (100*imbalance))

times = case.times()
cl0 = case.cloud(times[0][1], fields=("type", "origId", "mass"))
cl = case.cloud(times[-1][1], fields=("type", "origId", "mass", "U"))
o0, o = np.argsort(cl0["origId"]), np.argsort(cl["origId"])
x0, x, U = cl0["positions"][o0, :2], cl["positions"][o, :2], cl["U"][o, :2]
inner_w = (cl0["type"][o0] == 1) & (np.hypot(x0[:, 0], x0[:, 1]) < 1.5)
th = times[-1][0]
R = np.array([[math.cos(th), -math.sin(th)], [math.sin(th), math.cos(th)]])
ep = np.abs(x[inner_w] - x0[inner_w] @ R.T).max()
eu = np.abs(U[inner_w] - np.stack([-x[inner_w, 1], x[inner_w, 0]], axis=1)).max()
c.check("inner wall particles turned by omega t, at omega x r", ep < 1e-10 and eu < 1e-10, "(%.1e m, %.1e m/s)" % (ep, eu))
fl0, fl = cl0["type"] == 0, cl["type"] == 0
c.check("fluid mass exact", math.fsum(cl0["mass"][fl0]) == math.fsum(cl["mass"][fl]))
c.finish()
