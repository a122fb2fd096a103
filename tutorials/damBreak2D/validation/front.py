#!/usr/bin/python3
# This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).
"""Surge front of the 2D dam break against Martin & Moyce (1952).

Reads every time directory of the case, takes the front as the largest x of
the fluid particles, non-dimensionalises Z = x/a, T = t sqrt(2 g/a), and
compares with the a = 2.25 in, n^2 = 2 series of Martin & Moyce (and the
Koshizuka & Oka experiment).  Writes validation/front.csv and front.png and
prints the largest relative deviation for T <= Tmax.

usage: validation/front.py [case] [--tmax 2.5] [--tol 0.08]
exit status 1 when the deviation exceeds the tolerance.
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
    sys.exit("front.py needs numpy: run it with Debian's /usr/bin/python3 (python3-numpy)")
import sphio

ap = argparse.ArgumentParser()
ap.add_argument("case", nargs="?", default=os.path.join(here, ".."))
ap.add_argument("--a", type=float, default=0.05715, help="column width [m]")
ap.add_argument("--g", type=float, default=9.81)
ap.add_argument("--tmax", type=float, default=2.5)
ap.add_argument("--tol", type=float, default=0.08)
ap.add_argument("--refdata", default=None)
ap.add_argument("--time-shift", type=float, default=0.0,
                help="subtract this from the experimental T before comparing (gate-release delay; "
                     "Lethe's dam-break example uses 0.175)")
ap.add_argument("--no-plot", action="store_true")
args = ap.parse_args()

refdir = args.refdata or os.environ.get("SPH_REFDATA") or os.path.join(root, "..", "shared", "refdata")
mm_file = os.path.join(refdir, "dambreak2d_martin_moyce1952_front_pysph.csv")
ko_file = os.path.join(refdir, "dambreak2d_koshizuka_oka1996_front.csv")
if not os.path.exists(mm_file):
    sys.exit("reference data not found: %s (set SPH_REFDATA)" % mm_file)


def read_csv(path):
    rows = []
    with open(path) as f:
        for line in f:
            if line.startswith("#") or not line.strip():
                continue
            rows.append(line.strip().split(","))
    return rows[1:]


mm = [(float(r[1]), float(r[2])) for r in read_csv(mm_file) if r[0] == "a2.25in_n2eq2"]
mm = np.array(mm)
ko = np.array([(float(r[1]), float(r[2])) for r in read_csv(ko_file) if r[0] == "KO1996_exp_pysph"])

case = os.path.abspath(args.case)
Ts, Zs = [], []
for t, name in sphio.times(case):
    c = sphio.read_cloud(case, name, fields=("type",))
    fluid = c["type"] == 0
    Ts.append(t*np.sqrt(2*args.g/args.a))
    Zs.append(c["positions"][fluid, 0].max()/args.a)
Ts, Zs = np.array(Ts), np.array(Zs)

with open(os.path.join(case, "validation", "front.csv"), "w") as f:
    f.write("# sphFoam dam break front; Z = x_front/a, T = t sqrt(2g/a)\n")
    f.write("T,Z_sphFoam,Z_MartinMoyce_interp\n")
    for T, Z in zip(Ts, Zs):
        ref = np.interp(T, mm[:, 0], mm[:, 1]) if mm[0, 0] <= T <= mm[-1, 0] else float("nan")
        f.write("%.5f,%.5f,%.5f\n" % (T, Z, ref))

sel = (mm[:, 0] <= args.tmax) & (mm[:, 0] <= Ts.max())
raw = np.interp(mm[sel, 0], Ts, Zs)/mm[sel, 1] - 1
dev = np.interp(mm[sel, 0] - args.time_shift, Ts, Zs)/mm[sel, 1] - 1
print("Martin & Moyce (a = 2.25 in) comparison, T <= %.2f:" % args.tmax)
for (T, Zr), d, d0 in zip(mm[sel], dev, raw):
    print("  T = %.3f  Z_exp = %.3f  Z_sph = %.3f  deviation %+.1f %%%s"
          % (T, Zr, Zr*(1 + d0), 100*d0,
             "  (with T shifted by %.3f: %+.1f %%)" % (args.time_shift, 100*d) if args.time_shift else ""))
worst = np.max(np.abs(dev))
print("largest deviation %.1f %%%s (tolerance %.0f %%); without shift %.1f %%"
      % (100*worst, " with the time shift" if args.time_shift else "", 100*args.tol, 100*np.max(np.abs(raw))))
# the same for other scripts (tests/study/study.py): largest |Z_sph/Z_exp - 1|
print("metric frontDeviation shifted %.6g raw %.6g tmax %g timeShift %g" % (worst, np.max(np.abs(raw)), args.tmax,
                                                                           args.time_shift))

if not args.no_plot:
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fig, ax = plt.subplots(figsize=(6, 4.5))
        ax.plot(Ts, Zs, "-", label="sphFoam")
        if args.time_shift:
            ax.plot(Ts + args.time_shift, Zs, "--", color="C0", alpha=0.6,
                    label="sphFoam, T + %.3f (gate-release delay)" % args.time_shift)
        ax.plot(mm[:, 0], mm[:, 1], "o", label="Martin & Moyce 1952 (a = 2.25 in)")
        ax.plot(ko[:, 0], ko[:, 1], "s", mfc="none", label="Koshizuka & Oka 1996")
        ax.set_xlabel(r"$T = t\sqrt{2g/a}$")
        ax.set_ylabel(r"$Z = x_{front}/a$")
        ax.set_xlim(0, max(Ts.max(), 3))
        ax.set_ylim(0.8, 4.5)   # the tank is 4a long
        ax.grid(alpha=0.3)
        ax.legend()
        ax.set_title("2D dam break: surge front")
        fig.tight_layout()
        fig.savefig(os.path.join(case, "validation", "front.png"), dpi=120)
        print("wrote", os.path.join(case, "validation", "front.png"))
    except ImportError:
        print("matplotlib not found: no plot (install python3-matplotlib)")

sys.exit(0 if worst <= args.tol else 1)
