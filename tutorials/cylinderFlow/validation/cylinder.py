#!/usr/bin/python3
# This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).
"""Flow past a cylinder in a channel at Re = 100 (tutorial cylinderFlow)
against the benchmark 2D-2 of Schaefer and Turek (1996), blockage
D/H = 0.1/0.41 = 0.244 (../shared/refdata/cylinder_schaefer_turek1996_2D2.txt):

    c_D = 2 F_x/(rho U^2 D),  c_L = 2 F_y/(rho U^2 D),  St = f D/U,
    U = 1 m/s (the mean inflow), D = 0.1 m, rho = 1,

F the force on the cylinder's wall particles (function object
cylinderForce, per unit depth), f the frequency of c_L.

  cylinder.py CASE [--from T] [--tol-st 0.03] [--tol-cd 0.05] [--tol-wave 0.05]
      over t >= T (default 4 s): St from the mean period between the
      upward zero crossings of c_L - mean(c_L); the mean, minimum and
      maximum of c_D and the amplitude of c_L over whole periods; deltaP =
      p(0.15, 0.2) - p(0.25, 0.2) (front and back of the cylinder, probes
      'pressure').  The reference of the mean drag is the benchmark's
      c_D,max interval (3.22..3.24): its drag oscillates by about 1 %
      about its mean, well inside the tolerance.
      Waves in the channel: the pressure across the channel before the
      outlet (x = 2.1, three probes averaged: the cross-section's mean, in
      which a plane acoustic wave shows whole and the vortices' signatures
      partly cancel) and upstream of the cylinder (x = 0.05), averaged
      over 0.05 s (the particles' pressure noise above 20 Hz removed; the
      channel's acoustic modes between a velocity inlet and a fixed
      pressure are c0/(4 L) = 1.7 Hz and its odd multiples); the amplitude
      of the part that is not the shedding's harmonics (the signal less
      its fit by the first three harmonics of f and a parabola, the slow
      relaxation of the outlet's pressure), as sqrt(2) times its RMS (the
      amplitude of a sine of that RMS), over the dynamic pressure
      q = rho U^2/2: a reflected wave shows there.  validation/cylinder.csv (t, c_D, c_L) and cylinder.png.
      Exit status 1 beyond the tolerances.
"""
import argparse
import math
import os
import sys

here = os.path.dirname(os.path.abspath(__file__))
root = os.environ.get("SPH_PROJECT_DIR") or os.path.abspath(os.path.join(here, "..", "..", ".."))
sys.path.insert(0, os.path.join(root, "tools", "python"))
try:
    import numpy as np
except ImportError:
    sys.exit("cylinder.py needs numpy: run it with Debian's /usr/bin/python3 (python3-numpy)")
import sphio

U, D, rho = 1.0, 0.1, 1.0
q = 0.5*rho*U**2
refdata = os.environ.get("SPH_REFDATA") or os.path.join(root, "..", "shared", "refdata")


def reference():
    ref = {}
    path = os.path.join(refdata, "cylinder_schaefer_turek1996_2D2.txt")
    if os.path.isfile(path):
        for line in open(path):
            if line.startswith("#") or line.startswith("quantity"):
                continue
            w = line.strip().split(",")
            if len(w) >= 3:
                ref[w[0]] = (float(w[1]), float(w[2]))
    # the benchmark's intervals (as in refdata)
    ref.setdefault("St", (0.295, 0.305))
    ref.setdefault("deltaP", (2.46, 2.50))
    ref.setdefault("c_D_max", (3.22, 3.24))
    ref.setdefault("c_L_max", (0.99, 1.01))
    return ref


def series(case, name, field):
    pts, t, v = sphio.read_sample_series(sphio.sample_files(case, name, field))
    return pts, t, v


def smooth(t, s, width):
    """The moving average of s over width [s] (samples evenly spaced),
    and the times where it is complete"""
    k = max(1, int(round(width/np.diff(t).mean())))
    if k < 2:
        return t, s
    m = np.convolve(s, np.ones(k)/k, mode="valid")
    return t[k//2:k//2 + len(m)], m


def harmonic_residual(t, s, f, n=3):
    """s less its least-squares fit by a parabola and the first n
    harmonics of f"""
    tc = t - t.mean()
    cols = [np.ones_like(t), tc, tc**2]
    for k in range(1, n + 1):
        cols += [np.cos(2*math.pi*k*f*t), np.sin(2*math.pi*k*f*t)]
    A = np.array(cols).T
    c, *_ = np.linalg.lstsq(A, s, rcond=None)
    return s - A @ c


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("case")
    ap.add_argument("--from", dest="t0", type=float, default=4.0)
    ap.add_argument("--tol-st", type=float, default=0.03)
    ap.add_argument("--tol-cd", type=float, default=0.05)
    ap.add_argument("--tol-wave", type=float, default=0.05)
    a = ap.parse_args()
    ref = reference()

    # (a restarted run: where the files overlap the later one wins)
    rows = None
    for path in sphio.sample_files(a.case, "cylinderForce", "force.dat"):
        r = sphio.read_table(path)
        rows = r if rows is None else np.vstack([rows[rows[:, 0] < r[0, 0] - 1e-12], r])
    t = rows[:, 0]
    cd = 2*rows[:, 1]/(rho*U**2*D)
    cl = 2*rows[:, 2]/(rho*U**2*D)
    w = t >= a.t0
    if w.sum() < 100:
        sys.exit("cylinder.py: too few force samples after t = %g" % a.t0)
    # zero crossings of c_L smoothed over 0.04 s (an eighth of a period:
    # the force of a few particles' pressure noise crosses zero often)
    tw, s = smooth(t[w], cl[w] - cl[w].mean(), 0.04)
    up = np.where((s[:-1] < 0) & (s[1:] >= 0))[0]
    tz = tw[up] - s[up]*(tw[up + 1] - tw[up])/(s[up + 1] - s[up])
    if len(tz) < 3:
        sys.exit("cylinder.py: no shedding after t = %g (%d zero crossings of c_L)" % (a.t0, len(tz)))
    period = (tz[-1] - tz[0])/(len(tz) - 1)
    f = 1/period
    St = f*D/U
    whole = (t >= tz[0]) & (t <= tz[-1])
    cdMean = cd[whole].mean()
    cdMax, cdMin = cd[whole].max(), cd[whole].min()
    clAmp = 0.5*(cl[whole].max() - cl[whole].min())
    # per-period maxima (the benchmark's max is of the periodic state)
    cdMaxes = [cd[(t >= tz[k]) & (t < tz[k + 1])].max() for k in range(len(tz) - 1)]
    clMaxes = [cl[(t >= tz[k]) & (t < tz[k + 1])].max() for k in range(len(tz) - 1)]

    pts, tp, pv = series(a.case, "pressure", "p")
    wp = (tp >= tz[0]) & (tp <= tz[-1])
    dP = pv[:, 0] - pv[:, 1]
    dPmax = dP[wp].max()
    dPmean = dP[wp].mean()
    xs = pts[:, 0]
    up_ = np.abs(xs - 0.05) < 1e-9
    out_ = np.abs(xs - 2.1) < 1e-9
    waves = {}
    for name, sel in (("upstream (x = 0.05)", up_), ("outlet (x = 2.1)", out_)):
        pm = pv[:, sel].mean(axis=1)
        ts, ps = smooth(tp[wp], pm[wp], 0.05)
        r = harmonic_residual(ts, ps, f)
        waves[name] = (math.sqrt(2)*r.std()/q, pm[wp].mean(), 0.5*(r.max() - r.min())/q)

    stRef = 0.5*sum(ref["St"])
    cdRef = 0.5*sum(ref["c_D_max"])
    eSt = St/stRef - 1
    eCd = cdMean/cdRef - 1
    print("cylinder: Re = 100, blockage D/H = 0.244 (Schaefer and Turek 1996, 2D-2); window t = %.3f to %.3f s"
          " (%d periods)" % (tz[0], tz[-1], len(tz) - 1))
    print("  St %.4f against %.3f..%.3f: %+.2f %%" % (St, ref["St"][0], ref["St"][1], 100*eSt))
    print("  c_D mean %.4f (min %.4f, max %.4f, mean of the periods' maxima %.4f) against c_D,max %.2f..%.2f:"
          " mean %+.2f %%" % (cdMean, cdMin, cdMax, np.mean(cdMaxes), ref["c_D_max"][0], ref["c_D_max"][1],
                              100*eCd))
    print("  c_L amplitude %.4f (mean of the periods' maxima %.4f) against c_L,max %.2f..%.2f"
          % (clAmp, np.mean(clMaxes), ref["c_L_max"][0], ref["c_L_max"][1]))
    print("  deltaP max %.4f, mean %.4f against %.2f..%.2f (the maximum over a period)"
          % (dPmax, dPmean, ref["deltaP"][0], ref["deltaP"][1]))
    for name, (amp, mean, half) in waves.items():
        print("  pressure across the channel %s: mean %.3f Pa; beyond the shedding's harmonics amplitude %.2f %%"
              " of q (half its range %.2f %%)" % (name, mean, 100*amp, 100*half))
    waveMax = max(v[0] for v in waves.values())

    sphio.write_columns(os.path.join(a.case, "validation", "cylinder.csv"),
                        ["cylinderFlow: c_D, c_L of the force on the cylinder (D = 0.1 m, U = 1 m/s, rho = 1)",
                         "St %.4f, c_D mean %.4f, c_L amplitude %.4f over t >= %.3f" % (St, cdMean, clAmp, tz[0])],
                        ["t", "c_D", "c_L"], [t[::5], cd[::5], cl[::5]])
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fig, ax = plt.subplots(3, 1, figsize=(9, 9), sharex=True)
        ax[0].plot(t, cd, lw=0.8, label="sphFoam")
        ax[0].axhspan(ref["c_D_max"][0], ref["c_D_max"][1], color="0.8", label="c_D,max (2D-2)")
        ax[0].axhline(cdMean, ls="--", color="C1", lw=0.8, label="mean %.3f" % cdMean)
        ax[0].set_ylim(2.5, 3.8)
        ax[0].set_ylabel("c_D")
        ax[0].legend(loc="lower right", fontsize=8)
        ax[1].plot(t, cl, lw=0.8)
        for v in ref["c_L_max"]:
            ax[1].axhline(v, color="0.6", lw=0.5)
            ax[1].axhline(-v, color="0.6", lw=0.5)
        ax[1].set_ylabel("c_L")
        ax[1].set_title("St = %.4f (reference %.3f..%.3f)" % (St, ref["St"][0], ref["St"][1]), fontsize=9)
        for sel, lab in ((up_, "x = 0.05"), (out_, "x = 2.1")):
            ax[2].plot(tp, pv[:, sel].mean(axis=1), lw=0.8, label="p across the channel at " + lab)
        ax[2].set_ylabel("p [Pa]")
        ax[2].set_xlabel("t [s]")
        ax[2].legend(fontsize=8)
        for x in ax:
            x.axvline(tz[0], color="0.5", ls=":", lw=0.8)
        fig.tight_layout()
        fig.savefig(os.path.join(a.case, "validation", "cylinder.png"), dpi=110)
    except ImportError:
        print("  (no matplotlib: no plot)")

    ok = abs(eSt) <= a.tol_st and abs(eCd) <= a.tol_cd and waveMax <= a.tol_wave
    print("%s: St within %.0f %% (%+.2f %%), mean c_D within %.0f %% (%+.2f %%), waves beyond the shedding's"
          " harmonics within %.0f %% of q (%.2f %%)"
          % ("PASS" if ok else "FAIL", 100*a.tol_st, 100*eSt, 100*a.tol_cd, 100*eCd, 100*a.tol_wave,
             100*waveMax))
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
