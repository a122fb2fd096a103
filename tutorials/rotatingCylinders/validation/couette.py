#!/usr/bin/python3
# This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).
"""Circular Couette flow against the analytic solution: between an inner
cylinder of radius R1 turning at omega and a fixed outer one of radius R2,

    u_theta(r) = A r + B/r,   A = -omega R1^2/(R2^2 - R1^2),
                              B = omega R1^2 R2^2/(R2^2 - R1^2),

and the torque of the fluid on the inner cylinder (per unit depth)

    M = -4 pi mu omega R1^2 R2^2/(R2^2 - R1^2).

Reads the last time directory (the azimuthal velocity of the fluid
particles averaged in rings dx wide) and postProcessing/innerTorque (the
moment's mean over the last fifth of the run).  Writes validation/profile.csv,
torque.csv and couette.png; exit status 1 when the largest deviation of
the profile exceeds --tol-u of omega R1 or the torque's exceeds --tol-m.

usage: validation/couette.py [case] [--tol-u 0.02] [--tol-m 0.03]
"""
import argparse
import os
import sys

here = os.path.dirname(os.path.abspath(__file__))
root = os.environ.get("SPH_PROJECT_DIR") or os.path.abspath(os.path.join(here, "..", "..", ".."))
sys.path.insert(0, os.path.join(root, "tools", "python"))
try:
    import numpy as np
except ImportError:
    sys.exit("couette.py needs numpy: run it with Debian's /usr/bin/python3 (python3-numpy)")
import sphio

ap = argparse.ArgumentParser()
ap.add_argument("case", nargs="?", default=os.path.join(here, ".."))
ap.add_argument("--R1", type=float, default=1.0)
ap.add_argument("--R2", type=float, default=2.0)
ap.add_argument("--omega", type=float, default=1.0)
ap.add_argument("--nu", type=float, default=0.2)
ap.add_argument("--rho", type=float, default=1.0)
ap.add_argument("--dx", type=float, default=0.05)
ap.add_argument("--tol-u", type=float, default=0.02)
ap.add_argument("--tol-m", type=float, default=0.03)
a = ap.parse_args()

R1, R2, om = a.R1, a.R2, a.omega
A = -om*R1**2/(R2**2 - R1**2)
B = om*R1**2*R2**2/(R2**2 - R1**2)
Mth = -4*np.pi*a.rho*a.nu*om*R1**2*R2**2/(R2**2 - R1**2)

t, name = sphio.times(a.case)[-1]
cl = sphio.read_cloud(a.case, name, fields=("U", "type"))
fl = cl["type"] == 0
x, U = cl["positions"][fl, :2], cl["U"][fl, :2]
r = np.hypot(x[:, 0], x[:, 1])
ut = (x[:, 0]*U[:, 1] - x[:, 1]*U[:, 0])/r
ur = (x[:, 0]*U[:, 0] + x[:, 1]*U[:, 1])/r
edges = np.arange(R1, R2 + 1e-9, a.dx)
rc, um, ue = [], [], []
for lo, hi in zip(edges[:-1], edges[1:]):
    m = (r >= lo) & (r < hi)
    if m.sum() == 0:
        continue
    rr = r[m].mean()
    rc.append(rr)
    um.append(ut[m].mean())
    ue.append(A*rr + B/rr)
rc, um, ue = np.array(rc), np.array(um), np.array(ue)
dev = np.abs(um - ue)/(om*R1)
print("t = %g s: azimuthal velocity in %d rings against A r + B/r (A = %.4f, B = %.4f)" % (t, len(rc), A, B))
for k in range(0, len(rc), max(1, len(rc)//10)):
    print("    r = %.3f  u = %.5f  exact %.5f  (%.2f %% of omega R1)" % (rc[k], um[k], ue[k], 100*dev[k]))
print("  largest deviation %.2f %% of omega R1 (at r = %.3f); radial velocity up to %.2e"
      % (100*dev.max(), rc[dev.argmax()], np.abs(ur).max()))

files = sphio.sample_files(a.case, "innerTorque", "moment.dat")
rows = []
for f in files:
    for line in open(f):
        if line.startswith("#") or not line.strip():
            continue
        v = line.replace("(", " ").replace(")", " ").split()
        rows.append([float(v[0]), float(v[3])])
rows = np.array(rows)
tm, Mz = rows[:, 0], rows[:, 1]
late = tm >= 0.8*tm[-1]
M = Mz[late].mean()
devM = M/Mth - 1
print("  torque on the inner cylinder %.4f (mean over t = %.1f to %.1f s) against %.4f: %+.2f %%"
      % (M, tm[late][0], tm[-1], Mth, 100*devM))

sphio.write_columns(os.path.join(here, "profile.csv"),
                    ["circular Couette flow, R1 = %g, R2 = %g, omega = %g, nu = %g, dx = %g, t = %g s"
                     % (R1, R2, om, a.nu, a.dx, t)],
                    ["r_m", "u_theta_sph", "u_theta_exact"], [rc, um, ue])
sphio.write_columns(os.path.join(here, "torque.csv"),
                    ["torque of the fluid on the inner cylinder per unit depth; exact %.6g" % Mth],
                    ["t_s", "Mz"], [tm, Mz])
try:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(1, 2, figsize=(10, 4))
    rr = np.linspace(R1, R2, 100)
    ax[0].plot(rr, A*rr + B/rr, "k-", label="A r + B/r")
    ax[0].plot(rc, um, "ro", ms=4, label="sphFoam")
    ax[0].set_xlabel("r [m]")
    ax[0].set_ylabel("u_theta [m/s]")
    ax[0].legend()
    ax[0].grid(alpha=0.3)
    ax[1].plot(tm, Mz, "b-", label="sphFoam")
    ax[1].axhline(Mth, color="k", ls="--", label="exact")
    ax[1].set_xlabel("t [s]")
    ax[1].set_ylabel("torque on the inner cylinder [N m/m]")
    ax[1].legend()
    ax[1].grid(alpha=0.3)
    fig.suptitle("Circular Couette flow, Re = %g, (R2 - R1)/dx = %d" % (om*R1*(R2 - R1)/a.nu, round((R2 - R1)/a.dx)))
    fig.tight_layout()
    fig.savefig(os.path.join(here, "couette.png"), dpi=110)
except ImportError:
    print("(matplotlib missing: no plot)")

ok = dev.max() <= a.tol_u and abs(devM) <= a.tol_m
print("%s: profile within %.0f %% of omega R1 (largest %.2f %%), torque within %.0f %% (%+.2f %%)"
      % ("PASS" if ok else "FAIL", 100*a.tol_u, 100*dev.max(), 100*a.tol_m, 100*devM))
sys.exit(0 if ok else 1)
