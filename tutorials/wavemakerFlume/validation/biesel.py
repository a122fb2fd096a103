#!/usr/bin/python3
# This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).
"""Piston wavemaker against the linear transfer function of Biesel (1951):

    H/S = 2 (cosh 2kd - 1) / (sinh 2kd + 2kd),   omega^2 = g k tanh(kd)

(S the stroke, peak to peak; H the height of the progressive wave it
makes, away from the evanescent modes near the paddle).

  biesel.py setup CASE KD [--height H]
      writes CASE/constant/paddle (the sine motion of the piston with a
      linear ramp over two periods, its stroke for the wave height H from
      Biesel) and prints the endTime of the analysis window
  biesel.py analyse CASE KD [--height H] [--tol 0.05] [--kr 0.10]
      the elevation of the gauge array (2 to 3.7 depths from the paddle),
      each gauge's first harmonic at omega fitted over whole periods of the
      window in which the wave and its reflection from the absorbing zone
      are steady; the incident and reflected amplitudes from those of the
      gauges by least squares (Mansard & Funke, Proc. 17th ICCE, 1980),
          Z_m = a_I exp(i k x_m) + a_R exp(-i k x_m);
      prints the incident height 2|a_I| against Biesel's H and the
      reflection coefficient K_r = |a_R|/|a_I|; appends to
      validation/biesel.csv of the tutorial; exit status 1 beyond the
      tolerances
  biesel.py early CASE KD [--height H] [--tol 0.05] [--x 1.0]
      the short check of the test suite: the first-harmonic height at the
      gauge x (2.5 depths) over the whole periods between the arrival of
      the full wave (ramp + travel + T) and that of the first reflection
      from the start of the absorbing zone (x = 3 m), against Biesel
  biesel.py plot CSV PNG
      H/S against kd: the theory and the runs

Window: from t1 = ramp (2T) + the travel at the group velocity from the
paddle to the middle of the absorbing zone and back to the first gauge + T,
to endTime = t1 + 4 T.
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
    sys.exit("biesel.py needs numpy: run it with Debian's /usr/bin/python3 (python3-numpy)")
import sphio

g = 9.81
depth = 0.4            # water depth d [m]
zoneStart = 3.0        # the absorbing zone: 3.0 to 7.2 m
zoneMid = 5.1
arrayX = (0.8, 0.92, 1.0, 1.14, 1.3, 1.48)


def wave(kd):
    k = kd/depth
    om = np.sqrt(g*k*np.tanh(kd))
    T = 2*np.pi/om
    c = om/k
    cg = 0.5*c*(1 + 2*kd/np.sinh(2*kd))
    return k, om, T, cg


def transfer(kd):
    return 2*(np.cosh(2*kd) - 1)/(np.sinh(2*kd) + 2*kd)


def window(kd):
    k, om, T, cg = wave(kd)
    t1 = 2*T + (2*zoneMid - arrayX[0])/cg + T
    return t1, t1 + 4*T


def setup(args):
    k, om, T, cg = wave(args.kd)
    S = args.height/transfer(args.kd)
    t1, t2 = window(args.kd)
    with open(os.path.join(args.case, "constant", "paddle"), "w") as f:
        f.write("// kd = %g: T = %.6g s, L = %.6g m, stroke S = %.6g m for H = %g m (Biesel)\n"
                % (args.kd, T, 2*np.pi/k, S, args.height))
        f.write("frequency   %.10g;\n" % (1/T))
        f.write("amplitude   table ((0 0) (%.10g 1) (1000 1));\n" % (2*T))
        f.write("scale       (%.10g 0 0);\n" % (S/2))
        f.write("level       (0 0 0);\n")
    print("%.4g" % (t2 + 0.05))


def analyse(args):
    k, om, T, cg = wave(args.kd)
    S = args.height/transfer(args.kd)
    Hth = args.height
    t1, t2 = window(args.kd)
    pts, t, eta = sphio.read_sample_series(sphio.sample_files(args.case, "waveGauges", "elevation.dat"))
    n = int(np.floor((t[-1] - t1)/T + 1e-6))
    if n < 2:
        sys.exit("FAIL: the run ends at t = %g s, before two periods of the window from %g s" % (t[-1], t1))
    m = (t >= t1 - 1e-9) & (t <= t1 + n*T + 1e-9)
    tw = t[m]
    A = np.column_stack([np.ones_like(tw), np.cos(om*tw), np.sin(om*tw)])
    Z = []
    cols = [int(np.argmin(np.abs(pts[:, 0] - x))) for x in arrayX]
    for j in cols:
        coef = np.linalg.lstsq(A, eta[m, j], rcond=None)[0]
        Z.append(coef[1] + 1j*coef[2])
    Z = np.array(Z)
    x = pts[cols, 0]
    M = np.column_stack([np.exp(1j*k*x), np.exp(-1j*k*x)])
    aI, aR = np.linalg.lstsq(M, Z, rcond=None)[0]
    HI = 2*abs(aI)
    Kr = abs(aR)/abs(aI)
    err = HI/Hth - 1
    print("kd = %g: T = %.4f s, L = %.4f m, stroke S = %.5f m; window %.2f to %.2f s (%d periods)"
          % (args.kd, T, 2*np.pi/k, S, t1, t1 + n*T, n))
    for xi, z in zip(x, Z):
        print("    gauge x = %.2f m: first-harmonic height %.5f m" % (xi, 2*abs(z)))
    print("  incident wave height %.5f m against Biesel %.5f m: %+.2f %%" % (HI, Hth, 100*err))
    print("  reflection coefficient K_r = %.3f" % Kr)
    csv = os.path.join(args.case, "validation", "run.csv")
    os.makedirs(os.path.dirname(csv), exist_ok=True)
    sphio.write_columns(csv, ["piston wavemaker, d = %g m: incident height from the gauge array against Biesel" % depth],
                        ["kd", "stroke_m", "H_biesel_m", "H_incident_m", "error_percent", "Kr"],
                        [np.array([args.kd]), np.array([S]), np.array([Hth]), np.array([HI]),
                         np.array([100*err]), np.array([Kr])], fmt="%.6g")
    ok = abs(err) <= args.tol and Kr <= args.kr
    print("%s: |H/H_biesel - 1| = %.2f %% (tolerance %.0f %%), K_r = %.3f (limit %.2f)"
          % ("PASS" if ok else "FAIL", 100*abs(err), 100*args.tol, Kr, args.kr))
    return 0 if ok else 1


def early(args):
    k, om, T, cg = wave(args.kd)
    pts, t, eta = sphio.read_sample_series(sphio.sample_files(args.case, "waveGauges", "elevation.dat"))
    j = int(np.argmin(np.abs(pts[:, 0] - args.x)))
    x = pts[j, 0]
    t1 = 2*T + x/cg + T
    t2 = min(2*T + (2*zoneStart - x)/cg, t[-1])
    n = int(np.floor((t2 - t1)/T + 1e-6))
    if n < 2:
        sys.exit("FAIL: fewer than two periods between %g s and %g s (the run ends at %g s)" % (t1, t2, t[-1]))
    m = (t >= t1 - 1e-9) & (t <= t1 + n*T + 1e-9)
    tw = t[m]
    A = np.column_stack([np.ones_like(tw), np.cos(om*tw), np.sin(om*tw)])
    coef = np.linalg.lstsq(A, eta[m, j], rcond=None)[0]
    H = 2*np.hypot(coef[1], coef[2])
    err = H/args.height - 1
    ok = abs(err) <= args.tol
    print("kd = %g, gauge x = %.2f m, window %.2f to %.2f s (%d periods, before any reflection):"
          " first-harmonic height %.5f m against Biesel %.5f m: %+.2f %%"
          % (args.kd, x, t1, t1 + n*T, n, H, args.height, 100*err))
    print("%s: tolerance %.0f %%" % ("PASS" if ok else "FAIL", 100*args.tol))
    return 0 if ok else 1


def plot(args):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    lines = [l for l in open(args.csv) if l.strip() and not l.startswith("#")]
    names = lines[0].strip().split(",")
    vals = np.array([[float(v) for v in l.split(",")] for l in lines[1:]])
    d = dict((n, vals[:, k]) for k, n in enumerate(names))
    kd = np.linspace(0.3, 2.5, 200)
    fig, ax = plt.subplots(1, 2, figsize=(10, 4))
    ax[0].plot(kd, transfer(kd), "k-", label="Biesel (linear)")
    ax[0].plot(d["kd"], d["H_incident_m"]/d["stroke_m"], "ro", label="sphFoam (incident, gauge array)")
    ax[0].set_xlabel("kd")
    ax[0].set_ylabel("H/S")
    ax[0].legend()
    ax[0].grid(alpha=0.3)
    ax[1].bar([str(v) for v in d["kd"]], d["Kr"], color="tab:blue")
    ax[1].axhline(0.1, color="r", ls="--", label="limit 0.10")
    ax[1].set_xlabel("kd")
    ax[1].set_ylabel("reflection coefficient K_r")
    ax[1].legend()
    fig.suptitle("Piston wavemaker, d = %g m, dx = d/25" % depth)
    fig.tight_layout()
    fig.savefig(args.png, dpi=110)
    print("Plot: %s" % args.png)


ap = argparse.ArgumentParser()
sub = ap.add_subparsers(dest="cmd", required=True)
for name in ("setup", "analyse", "early"):
    p = sub.add_parser(name)
    p.add_argument("case")
    p.add_argument("kd", type=float)
    p.add_argument("--height", type=float, default=0.06, help="target wave height H [m]")
    p.add_argument("--tol", type=float, default=0.05)
    p.add_argument("--kr", type=float, default=0.10)
    p.add_argument("--x", type=float, default=1.0, help="gauge of the early check [m]")
p = sub.add_parser("plot")
p.add_argument("csv")
p.add_argument("png")
a = ap.parse_args()
if a.cmd == "setup":
    setup(a)
elif a.cmd == "analyse":
    sys.exit(analyse(a))
elif a.cmd == "early":
    sys.exit(early(a))
else:
    plot(a)
