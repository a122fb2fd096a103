#!/usr/bin/python3
# This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).
"""Free decay of the first sloshing mode of a rectangular tank against
linear theory:

    T1 = 2 pi / sqrt(g k tanh(k h)),   k = pi/L.

  sloshing.py setup CASE [--theta0 DEG]
      writes CASE/constant/roll: the tank's rotation rate, a table of
      dtheta/dt for theta(t) = theta0 sin^2(pi t/(2 T1)) sin(2 pi t/T1),
      t < 2 T1, then 0 (a resonant roll that starts and ends at rest,
      upright); prints T1
  sloshing.py analyse CASE [--tol 0.02]
      the elevation at the gauge near the left wall from t = 2.5 T1 on (the
      tank at rest): the period from the up- and down-crossings of its mean,
      against T1; validation/decay.csv and decay.png; exit status 1 beyond
      the tolerance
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
    sys.exit("sloshing.py needs numpy: run it with Debian's /usr/bin/python3 (python3-numpy)")
import sphio

g, L, h = 9.81, 1.0, 0.5
k = np.pi/L
T1 = 2*np.pi/np.sqrt(g*k*np.tanh(k*h))


def setup(a):
    th0 = np.radians(a.theta0)
    om = 2*np.pi/T1
    t = np.linspace(0, 2*T1, 801)
    s = np.sin(np.pi*t/(2*T1))**2
    ds = (np.pi/(2*T1))*np.sin(np.pi*t/T1)
    w = th0*(ds*np.sin(om*t) + s*om*np.cos(om*t))
    with open(os.path.join(a.case, "constant", "roll"), "w") as f:
        f.write("// dtheta/dt [rad/s] of theta(t) = theta0 sin^2(pi t/(2 T1)) sin(2 pi t/T1), t < 2 T1;\n")
        f.write("// theta0 = %g deg, T1 = %.10g s (linear theory, L = %g m, h = %g m)\n" % (a.theta0, T1, L, h))
        f.write("(\n")
        for ti, wi in zip(t, w):
            f.write("    (%.10g %.10g)\n" % (ti, wi))
        f.write("    (1000 0)\n)\n")
    print("%.10g" % T1)


def crossings(t, y, up):
    s = np.sign(y)
    idx = np.where((s[:-1] < 0) & (s[1:] >= 0))[0] if up else np.where((s[:-1] > 0) & (s[1:] <= 0))[0]
    return t[idx] - y[idx]*(t[idx + 1] - t[idx])/(y[idx + 1] - y[idx])


def analyse(a):
    pts, t, eta = sphio.read_sample_series(sphio.sample_files(a.case, "waveGauges", "elevation.dat"))
    m = t >= 2.5*T1
    tf, y = t[m], eta[m, 0]
    level = y.mean()
    y = y - level
    periods = []
    for up in (True, False):
        c = crossings(tf, y, up)
        periods.extend(np.diff(c))
    periods = np.array(periods)
    T = periods.mean()
    err = T/T1 - 1
    amp = np.abs(y).max()
    print("free decay from t = %.2f s to %.2f s (%d periods between up- or down-crossings), amplitude up to %.4f m (k a = %.3f)"
          % (tf[0], tf[-1], len(periods), amp, k*amp))
    print("  sloshing period %.4f s (spread %.4f s) against linear theory %.4f s: %+.2f %%"
          % (T, periods.std(), T1, 100*err))
    sphio.write_columns(os.path.join(a.case, "validation", "decay.csv"),
                        ["elevation at x = %.3f m minus its mean over the free decay; T1 (linear) = %.6g s, measured %.6g s"
                         % (pts[0, 0], T1, T)], ["t_s", "eta_m"], [tf, y])
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fig, ax = plt.subplots(figsize=(9, 3.5))
        ax.plot(t, eta[:, 0] - level, "b-", lw=1, label="sphFoam, x = %.2f m" % pts[0, 0])
        ax.axvline(2*T1, color="gray", ls=":", label="tank at rest from 2 T1")
        ax.set_xlabel("t [s]")
        ax.set_ylabel("elevation - mean [m]")
        ax.set_title("Sloshing tank: period %.4f s against linear theory %.4f s (%+.2f %%)" % (T, T1, 100*err))
        ax.legend(loc="upper right")
        ax.grid(alpha=0.3)
        fig.tight_layout()
        fig.savefig(os.path.join(a.case, "validation", "decay.png"), dpi=110)
    except ImportError:
        print("(matplotlib missing: no plot)")
    ok = abs(err) <= a.tol
    print("%s: period within %.0f %% of linear theory (%+.2f %%)" % ("PASS" if ok else "FAIL", 100*a.tol, 100*err))
    return 0 if ok else 1


ap = argparse.ArgumentParser()
sub = ap.add_subparsers(dest="cmd", required=True)
p = sub.add_parser("setup")
p.add_argument("case")
p.add_argument("--theta0", type=float, default=0.5, help="roll amplitude [deg]")
p = sub.add_parser("analyse")
p.add_argument("case")
p.add_argument("--tol", type=float, default=0.02)
a = ap.parse_args()
if a.cmd == "setup":
    setup(a)
else:
    sys.exit(analyse(a))
