#!/usr/bin/python3
# This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).
"""SPHERIC Test 2 (3D dam break against a box) against Kleefsman et al. (2005).

Reads what sphFoam's function objects wrote in a case:

  * postProcessing/probes/<startTime>/p: pressure on the box face
    x = 0.8245 m (sphProbes), the sensors P1-P4 identified by their height
    z = 0.021, 0.061, 0.101, 0.141 m;
  * postProcessing/waveGauges/<startTime>/elevation.dat: water depth
    (sphWaveGauges), the gauges H1-H4 identified by x = 0.496, 0.992,
    1.488, 2.638 m;

(restarts: several <startTime> folders, the later ones win) and the
measurements, spheric_test2_kleefsman2005_exp.dat (time [s], P1-P8 [Pa],
H1-H4 [m]; its H1 and H3 columns are swapped: the column named H1 is the
gauge at x = 1.488 m, see spheric_test2_geometry.txt), from --refdata,
$SPH_REFDATA or ../shared/refdata relative to the project root
($SPH_PROJECT_DIR, else the root above this script).  The digitised
P1/P3 of pysph (dambreak3d_kleefsman2005_P1P3_pysph_digitised.csv) is
plotted as a cross-check of the data file.

Writes <case>/validation/compare.csv (the experiment's sample times up to
the end of the run, simulation interpolated linearly to them, every probe
and gauge) and <case>/validation/compare.png (P1, P3, H2, H4; not with
--no-plot), and prints one line per metric,

    metric <name> key value key value ...

  P1arrival    first time P1 exceeds --rise (default 0.1 rho g H = 540 Pa)
  P1peakTime   time of the largest P1 in [arrival, arrival + --peak-window
  P1peak       (0.1 s)]: the first impact peak (experiment: 11.24 kPa at
               0.415 s); --filter > 0 smooths both signals first
  P3peakTime, P3peak   the same for P3
  P1mean       mean P1 over t in [0.8, 1.2] s (the quasi-steady load of
               the water piled up against the box)
  H2rms, H4rms RMS of (simulated - measured) depth over t in [0, 6] s (the
               part of it covered by both), in m and relative to H = 0.55 m

Usage: validation/compare.py [CASE] [--no-plot] [--refdata DIR] [--filter s]
Exit status: 0 (metrics are information, no pass/fail), 2 when an input
file is missing or unreadable.
"""
import argparse
import math
import os
import sys

here = os.path.dirname(os.path.abspath(__file__))
# the project root: from the environment (etc/bashrc), else this script's
# place in it (tutorials/damBreakBox3D/validation)
root = os.environ.get("SPH_PROJECT_DIR") or os.path.abspath(os.path.join(here, "..", "..", ".."))
sys.path.insert(0, os.path.join(root, "tools", "python"))
try:
    import numpy as np
except ImportError:
    print("compare.py needs numpy: run it with Debian's /usr/bin/python3 (python3-numpy)")
    sys.exit(2)
import sphio  # noqa: E402

H = 0.55            # water height [m]
RHO, G = 1000.0, 9.81
PROBES = [("P1", 0.021), ("P2", 0.061), ("P3", 0.101), ("P4", 0.141)]   # z [m]
GAUGES = [("H1", 0.496), ("H2", 0.992), ("H3", 1.488), ("H4", 2.638)]   # x [m]
# columns of the data file: time, P1..P8, then the file's H1..H4, which are
# the gauges at x = 1.488, 0.992, 0.496, 2.638 (H1 and H3 swapped)
EXP_COL = {"P1": 1, "P2": 2, "P3": 3, "P4": 4,
           "H1": 11, "H2": 10, "H3": 9, "H4": 12}

ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
ap.add_argument("case", nargs="?", default=os.path.join(here, ".."))
ap.add_argument("--refdata", default=None, help="reference data folder")
ap.add_argument("--no-plot", action="store_true")
ap.add_argument("--rise", type=float, default=0.1,
                help="p/(rho g H) that marks the arrival at a sensor (default 0.1)")
ap.add_argument("--peak-window", type=float, default=0.1,
                help="first peak: largest p in [arrival, arrival + this] [s]")
ap.add_argument("--filter", type=float, default=0.0,
                help="centred moving average [s] applied before the peak search"
                     " (default 0: raw samples)")
ap.add_argument("--mean-window", type=float, nargs=2, default=(0.8, 1.2))
ap.add_argument("--rms-window", type=float, nargs=2, default=(0.0, 6.0))
args = ap.parse_args()

case = os.path.abspath(args.case)
refdir = args.refdata or os.environ.get("SPH_REFDATA") \
    or os.path.join(root, "..", "shared", "refdata")
f_exp = os.path.join(refdir, "spheric_test2_kleefsman2005_exp.dat")
f_dig = os.path.join(refdir, "dambreak3d_kleefsman2005_P1P3_pysph_digitised.csv")
if not os.path.exists(f_exp):
    print("reference data not found: %s (set SPH_REFDATA or --refdata)" % f_exp)
    sys.exit(2)


# ---------------------------------------------------------------------------
# Input

def read_series(name, file, what):
    """The samples of function object <name> (restarts merged, sphio)."""
    files = sphio.sample_files(case, name, file)
    if not files:
        print("no %s file %s: run the case first"
              % (what, os.path.join(case, "postProcessing", name, "<startTime>", file)))
        sys.exit(2)
    try:
        pts, t, v = sphio.read_sample_series(files)
    except (ValueError, OSError) as e:
        print("cannot read the %s file: %s" % (what, e))
        sys.exit(2)
    return files, pts, t, v


pfiles, ppts, tp, p = read_series("probes", "p", "probe")
gfiles, gpts, tg, eta = read_series("waveGauges", "elevation.dat", "wave-gauge")

sim = {}          # name -> (t, values)
for name, z in PROBES:
    k = [i for i, q in enumerate(ppts) if abs(q[2] - z) < 1e-4]
    if k:
        sim[name] = (tp, p[:, k[0]])
for name, x in GAUGES:
    k = [i for i, q in enumerate(gpts) if abs(q[0] - x) < 1e-4]
    if k:
        sim[name] = (tg, eta[:, k[0]])
missing = [n for n in ("P1", "P3", "H2", "H4") if n not in sim]
if missing:
    print("no probe/gauge for %s (probes at %s, gauges at %s)"
          % (", ".join(missing), ppts.tolist(), gpts.tolist()))
    sys.exit(2)

# whitespace-separated; the original (uncommented) header row is skipped
rows = []
with open(f_exp, encoding="latin-1") as f:
    for line in f:
        if line.startswith("#"):
            continue
        try:
            r = [float(v) for v in line.split()]
        except ValueError:
            continue
        if len(r) == 13:
            rows.append(r)
if not rows:
    print("no data rows in %s" % f_exp)
    sys.exit(2)
exp = np.array(rows)
te = exp[:, 0]
dig = {}
if os.path.exists(f_dig):
    with open(f_dig) as f:
        for line in f:
            w = line.strip().split(",")
            if line.startswith("#") or len(w) != 4 or w[0] not in ("P1", "P3"):
                continue
            dig.setdefault(w[0], []).append((float(w[2])/math.sqrt(G/H),
                                             float(w[3])*RHO*G*H))
    dig = {k: np.array(sorted(v)) for k, v in dig.items()}

tEnd = min(tp[-1], tg[-1])
print("probe file%s: %s" % ("s" if len(pfiles) > 1 else "", ", ".join(pfiles)))
print("gauge file%s: %s" % ("s" if len(gfiles) > 1 else "", ", ".join(gfiles)))
print("%d probe rows, %d gauge rows, t = 0 .. %.4f s; experiment: %d rows to %.3f s"
      % (len(tp), len(tg), tEnd, len(te), te[-1]))


# ---------------------------------------------------------------------------
# Metrics

def smooth(t, y, width):
    if width <= 0 or len(t) < 3:
        return y
    n = max(1, int(round(width/np.median(np.diff(t)))) + 1)
    if n <= 1:
        return y
    pad = n//2
    yp = np.concatenate([np.full(pad, y[0]), y, np.full(n - 1 - pad, y[-1])])
    return np.convolve(yp, np.ones(n)/n, mode="valid")


def first_peak(t, y):
    """(arrival, peak time, peak value) or None (never above the rise)."""
    ys = smooth(t, y, args.filter)
    above = np.nonzero(ys > args.rise*RHO*G*H)[0]
    if not len(above):
        return None
    ta = t[above[0]]
    sel = np.nonzero((t >= ta) & (t <= ta + args.peak_window))[0]
    k = sel[np.argmax(ys[sel])]
    return ta, t[k], ys[k]


def window_mean(t, y, a, b):
    sel = (t >= a) & (t <= b)
    if sel.sum() < 2 or t[0] > a + 1e-9 or t[-1] < b - 1e-6:
        return float("nan")
    return np.trapz(y[sel], t[sel])/(t[sel][-1] - t[sel][0])


def fmt(v, f="%.4g"):
    return "nan" if v is None or not np.isfinite(v) else f % v


def metric(name, **kv):
    print("metric %s %s" % (name, " ".join("%s %s" % (k, v) for k, v in kv.items())))


print("\nMetrics (sim: sphFoam, exp: Kleefsman et al. 2005; p in Pa, depth in m, t in s;"
      " arrival: p > %.3g Pa = %.2f rho g H; peak: max over %.3g s after it, %s):"
      % (args.rise*RHO*G*H, args.rise, args.peak_window,
         "moving average %.3g s" % args.filter if args.filter > 0 else "raw samples"))
res = {}
for name in ("P1", "P3"):
    ts, ys = sim[name]
    pk_s = first_peak(ts, ys)
    pk_e = first_peak(te, exp[:, EXP_COL[name]])
    res[name] = (pk_s, pk_e)
    nan = (float("nan"),)*3
    s, e = pk_s or nan, pk_e or nan
    metric(name + "arrival", sim=fmt(s[0]), exp=fmt(e[0]), unit="s")
    metric(name + "peakTime", sim=fmt(s[1]), exp=fmt(e[1]), unit="s")
    metric(name + "peak", sim=fmt(s[2], "%.1f"), exp=fmt(e[2], "%.1f"), unit="Pa")
a, b = args.mean_window
m_s = window_mean(*sim["P1"], a, b)
m_e = window_mean(te, exp[:, EXP_COL["P1"]], a, b)
metric("P1mean", sim=fmt(m_s, "%.1f"), exp=fmt(m_e, "%.1f"), unit="Pa",
       tmin=a, tmax=b, relErr=fmt(m_s/m_e - 1 if np.isfinite(m_s) else float("nan"), "%.3f"))
a, b = args.rms_window
for name in ("H1", "H2", "H3", "H4"):
    if name not in sim:
        continue
    ts, ys = sim[name]
    sel = (te >= max(a, ts[0])) & (te <= min(b, ts[-1]))
    if sel.sum() < 2:
        rms, span = float("nan"), (a, a)
    else:
        err = np.interp(te[sel], ts, ys) - exp[sel, EXP_COL[name]]
        rms = math.sqrt(np.mean(err**2))
        span = (te[sel][0], te[sel][-1])
    metric(name + "rms", m=fmt(rms), relH=fmt(rms/H, "%.4f"),
           tmin="%.3f" % span[0], tmax="%.3f" % span[1])
if "P1" in dig:
    d = dig["P1"]
    k = np.argmax(d[:, 1])
    metric("P1peakDigitisedPysph", t=fmt(d[k, 0]), p=fmt(d[k, 1], "%.1f"), unit="Pa",
           note="cross-check_of_the_data_file")


# ---------------------------------------------------------------------------
# CSV: the experiment's sample times up to the end of the run

sel = te <= tEnd + 1e-9
tc = te[sel]
cols, names = [tc], ["t_s"]
for name, _ in PROBES + GAUGES:
    if name not in sim:
        continue
    ts, ys = sim[name]
    cols.append(np.interp(tc, ts, ys))
    names.append(name + "_sim")
    cols.append(exp[sel, EXP_COL[name]])
    names.append(name + "_exp")
outdir = os.path.join(case, "validation")
os.makedirs(outdir, exist_ok=True)
out_csv = os.path.join(outdir, "compare.csv")
comments = ["sphFoam, SPHERIC Test 2 (Kleefsman et al. 2005 experiment): P1-P4 [Pa] on the"
            " box face x = 0.8245 m, H1-H4 water depth [m] at x = 0.496, 0.992, 1.488, 2.638 m",
            "time base: the experiment's samples; simulation interpolated linearly"
            " (H1/H3 of the data file swapped back to the benchmark's labels)"]
for name in ("P1", "P3"):
    pk_s, pk_e = res[name]
    comments.append("%s first peak: sim %s Pa at %s s, exp %s Pa at %s s"
                    % (name, fmt(pk_s and pk_s[2], "%.1f"), fmt(pk_s and pk_s[1]),
                       fmt(pk_e and pk_e[2], "%.1f"), fmt(pk_e and pk_e[1])))
sphio.write_columns(out_csv, comments, names, cols, "%.6g")
print("\nwrote", out_csv)

if not args.no_plot:
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        print("matplotlib not found: no plot (install python3-matplotlib)")
    else:
        fig, axes = plt.subplots(2, 2, figsize=(11, 6.5), sharex=True)
        tmax = max(6.0, tEnd) if tEnd > 2 else max(1.0, tEnd)
        sele = te <= tmax
        for ax, name in zip(axes.ravel(), ("P1", "P3", "H2", "H4")):
            ts, ys = sim[name]
            ax.plot(te[sele], exp[sele, EXP_COL[name]], "k-", lw=0.7,
                    label="Kleefsman et al. 2005 (experiment)")
            if name in dig:
                ax.plot(dig[name][:, 0], dig[name][:, 1], "g^", ms=3.5, mfc="none",
                        label="same, digitised (pysph)")
            if name.startswith("P"):
                ax.plot(ts, ys, "C3-", lw=0.5, alpha=0.45, label="sphFoam")
                ax.plot(ts, smooth(ts, ys, 0.01), "C0-", lw=0.9,
                        label="sphFoam, 10 ms moving average")
            else:
                ax.plot(ts, ys, "C3-", lw=0.8, label="sphFoam")
            if name.startswith("P"):
                pk_s, pk_e = res.get(name, (None, None))
                if pk_s:
                    ax.plot([pk_s[1]], [pk_s[2]], "v", color="C3", ms=6)
                if pk_e:
                    ax.plot([pk_e[1]], [pk_e[2]], "kv", ms=6)
                z = dict(PROBES)[name]
                ax.set_title("%s: pressure on the box face, z = %g m" % (name, z), fontsize=9)
                ax.set_ylabel("p [Pa]")
                top = max(14000, 1.1*max(pk_s[2] if pk_s else 0, pk_e[2] if pk_e else 0))
                ax.set_ylim(-3000, min(top, 30000))
            else:
                x = dict(GAUGES)[name]
                ax.set_title("%s: water depth at x = %g m" % (name, x), fontsize=9)
                ax.set_ylabel("depth [m]")
            ax.grid(alpha=0.3)
            ax.legend(fontsize=7, loc="center right" if name.startswith("P") else "upper right")
        for ax in axes[-1]:
            ax.set_xlabel("t [s]")
            ax.set_xlim(0, tmax)
        fig.suptitle("SPHERIC Test 2, dam break against a box: sphFoam against the experiment",
                     fontsize=10)
        fig.tight_layout()
        out_png = os.path.join(outdir, "compare.png")
        fig.savefig(out_png, dpi=110)
        print("wrote", out_png)
sys.exit(0)
