#!/usr/bin/python3
# This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).
"""Floating box: heave decay and equilibrium draft against Archimedes.

Reads the body's state in every time directory (<time>/uniform/sphBodies:
the centre of mass and orientation) and the fluid particles of the last
one.  The draft is the depth of the box's bottom below the water level,
the level from the fluid's volume: level = (sum V_f - b y_bottom)/(W - b) for a
tank W wide with the box b wide at y_bottom (a flat surface);
Archimedes: draft = rho_b h / rho0.  The draft at the end is the mean over
the last --window seconds.  Writes validation/heave.csv and heave.png;
exit status 1 when the draft is off by more than --tol or the heave has
not settled (its range over the window above --settle of the initial
offset, default 0.1).

usage: validation/floating.py [case] [--tol 0.01] [--settle 0.1]
"""
import argparse
import os
import re
import sys

here = os.path.dirname(os.path.abspath(__file__))
root = os.environ.get("SPH_PROJECT_DIR") or os.path.abspath(os.path.join(here, "..", "..", ".."))
sys.path.insert(0, os.path.join(root, "tools", "python"))
try:
    import numpy as np
except ImportError:
    sys.exit("floating.py needs numpy: run it with Debian's /usr/bin/python3 (python3-numpy)")
import sphio

ap = argparse.ArgumentParser()
ap.add_argument("case", nargs="?", default=os.path.join(here, ".."))
ap.add_argument("--body", default="box")
ap.add_argument("--W", type=float, default=2.0, help="tank width [m]")
ap.add_argument("--b", type=float, default=0.4, help="box width [m]")
ap.add_argument("--h", type=float, default=0.2, help="box height [m]")
ap.add_argument("--rhob", type=float, default=500.0)
ap.add_argument("--rho0", type=float, default=1000.0)
ap.add_argument("--window", type=float, default=1.0, help="averaging window at the end [s]")
ap.add_argument("--tol", type=float, default=0.01)
ap.add_argument("--settle", type=float, default=0.1, help="largest heave range over the window, of the offset")
a = ap.parse_args()


def body_state(case, name):
    f = os.path.join(case, name, "uniform", "sphBodies")
    if not os.path.isfile(f):
        return None
    txt = open(f).read()
    m = re.search(r"\b%s\s*\{(.*?)\}" % re.escape(a.body), txt, re.S)
    blk = m.group(1)

    def vec(key):
        v = re.search(r"\b%s\s*\(([^)]*)\)" % key, blk).group(1).split()
        return np.array([float(x) for x in v])
    return vec("centreOfRotation"), vec("orientation").reshape(3, 3)


ts, ys, angles = [], [], []
for t, name in sphio.times(a.case):
    s = body_state(a.case, name)
    if s is None:
        continue
    c, Q = s
    ts.append(t)
    ys.append(c[1])
    angles.append(np.degrees(np.arctan2(Q[1, 0], Q[0, 0])))
ts, ys, angles = np.array(ts), np.array(ys), np.array(angles)

t_end, last = sphio.times(a.case)[-1]
cl = sphio.read_cloud(a.case, last, fields=("type", "mass", "rho"))
fl = cl["type"] == 0
Vf = (cl["mass"][fl]/cl["rho"][fl]).sum()
dArch = a.rhob*a.h/a.rho0
late = ts >= ts[-1] - a.window
yc = ys[late].mean()
ybot = yc - a.h/2
level = (Vf - a.b*ybot)/(a.W - a.b)
draft = level - ybot
err = draft/dArch - 1
y0 = ys[0]
settle = (ys[late].max() - ys[late].min())
offset = abs(y0 - yc)
print("floating box %g x %g m, rho_b = %g: Archimedes' draft %.5f m" % (a.b, a.h, a.rhob, dArch))
print("  centre of mass from %.5f m to %.5f m (mean over t = %.2f to %.2f s; range there %.2e m, %.1f %% of the"
      " initial offset %.4f m); roll within %.2e deg"
      % (y0, yc, ts[late][0], ts[-1], settle, 100*settle/offset, offset, np.abs(angles).max()))
print("  water level %.5f m, draft %.5f m: %+.2f %% of Archimedes'" % (level, draft, 100*err))
sphio.write_columns(os.path.join(a.case, "validation", "heave.csv"),
                    ["floating box: centre of mass height and roll angle; Archimedes' draft %.6g m, measured %.6g m"
                     % (dArch, draft)], ["t_s", "y_centre_m", "roll_deg"], [ts, ys, angles])
try:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(8, 3.5))
    ax.plot(ts, ys, "b-", label="sphFoam: centre of mass")
    ax.axhline(level - dArch + a.h/2, color="k", ls="--", label="Archimedes (at the measured level)")
    ax.set_xlabel("t [s]")
    ax.set_ylabel("y [m]")
    ax.set_title("Floating box: heave decay, draft %+.2f %% of Archimedes'" % (100*err))
    ax.legend()
    ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(os.path.join(a.case, "validation", "heave.png"), dpi=110)
except ImportError:
    print("(matplotlib missing: no plot)")
ok = abs(err) <= a.tol and settle <= a.settle*offset
print("%s: draft within %.0f %% of Archimedes' (%+.2f %%), heave settled (range %.1f %% of the offset)"
      % ("PASS" if ok else "FAIL", 100*a.tol, 100*err, 100*settle/offset))
sys.exit(0 if ok else 1)
