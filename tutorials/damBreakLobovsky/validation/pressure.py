#!/usr/bin/python3
# This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).
"""Downstream-wall pressure of the 2D dam break against Lobovsky et al. (2014).

Reads the probe file(s) postProcessing/probes/<startTime>/p that sphFoam
writes (OpenFOAM probes text format: '# Probe i (x y z)' lines, a '# Time'
line, then rows 'time p0 p1 ...'), identifies the sensors by their height,
non-dimensionalises

    T = t sqrt(g/H),    P = p/(rho0 g H)

(the scaling of all three reference files) and compares with

  * Lobovsky et al. (2014), H = 300 mm, sensor 2 (15 mm): 2.5 %, median and
    97.5 % percentiles over the repeated experiments;
  * Lobovsky et al. (2014) sensors 1, 3, 4 (3, 30, 80 mm), digitised (pysph);
  * Buchner (2002), same geometry, sensor at y = 0.2 H (60 mm), if probed;
  * for information, De Courcy et al. (2024), incompressible delta-SPH at
    H/dx = 400 in the same geometry scaled to H = 0.6 m, sensors at 0.01,
    0.05, 0.1, 0.267 H, i.e. at 3, 15, 30, 80 mm for H = 0.3 m (NUMERICAL).

Writes validation/pressure.csv (simulation and references at the simulated
times) and validation/pressure.png (one panel per sensor), and checks

  (a) the first impact peak at sensor 2 arrives within +-dT (0.15) of the
      peak of the experimental median;
  (b) the mean P over T in [3.5, 5.5] at sensor 2 is within 15 % of the
      experimental median's mean over the same window.

First impact peak (the same definition for simulation and experiment): the
signal is smoothed by a centred moving average over 'filter' seconds (1 ms);
the impact starts where the smoothed P first exceeds 'rise' (0.5, i.e.
half the hydrostatic pressure of the column); the peak is the maximum of
the smoothed P in the following 0.5 in T (87 ms).

usage: validation/pressure.py [case] [--H 0.3] [--tol-time 0.15] [--tol-mean 0.15]
exit status: 0 both criteria hold, 1 a criterion fails, 2 unusable input.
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
    sys.exit("pressure.py needs numpy: run it with Debian's /usr/bin/python3 (python3-numpy)")
import sphio  # noqa: E402

ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
ap.add_argument("case", nargs="?", default=os.path.join(here, ".."))
ap.add_argument("--H", type=float, default=0.3, help="column height [m]")
ap.add_argument("--g", type=float, default=9.81)
ap.add_argument("--rho", type=float, default=1000.0, help="rho0 [kg/m^3]")
ap.add_argument("--probes", default=None,
                help="probe file (default: <case>/postProcessing/probes/*/p)")
ap.add_argument("--filter", type=float, default=0.001,
                help="moving-average width for the peak [s] (default 1 ms)")
ap.add_argument("--rise", type=float, default=0.5,
                help="P that marks the start of the impact (default 0.5)")
ap.add_argument("--peak-window", type=float, default=0.5,
                help="peak searched in [T_rise, T_rise + this] (default 0.5)")
ap.add_argument("--tol-time", type=float, default=0.15)
ap.add_argument("--window", type=float, nargs=2, default=(3.5, 5.5))
ap.add_argument("--tol-mean", type=float, default=0.15)
ap.add_argument("--refdata", default=None)
ap.add_argument("--no-plot", action="store_true")
args = ap.parse_args()

case = os.path.abspath(args.case)
Tscale = np.sqrt(args.g/args.H)          # T = t*Tscale
Pscale = 1.0/(args.rho*args.g*args.H)    # P = p*Pscale

refdir = args.refdata or os.environ.get("SPH_REFDATA") \
    or os.path.join(root, "..", "shared", "refdata")
f_pct = os.path.join(refdir, "dambreak2d_lobovsky2014_H300_sensor2_percentiles.csv")
f_lob = os.path.join(refdir, "dambreak_lobovsky2014_H300_pressure_pysph.csv")
f_buc = os.path.join(refdir, "dambreak2d_buchner2002_pressure.csv")
f_dec = {z: os.path.join(refdir, "dambreak2d_decourcy2024_sph_P%d.csv" % k)
         for k, z in ((1, 3), (2, 15), (3, 30), (4, 80))}
for f in (f_pct, f_lob, f_buc):
    if not os.path.exists(f):
        print("reference data not found: %s (set SPH_REFDATA)" % f)
        sys.exit(2)


# ---------------------------------------------------------------------------
# Reference data (all: T = t sqrt(g/H), P = p/(rho g H))

def csv_rows(path):
    rows = []
    with open(path) as f:
        for line in f:
            if line.startswith("#") or not line.strip():
                continue
            rows.append([c.strip().strip('"') for c in line.strip().split(",")])
    return rows[1:]   # first non-comment line: column names


def sorted_series(TP):
    TP = np.array(TP, float)
    return TP[np.argsort(TP[:, 0], kind="stable")]


pct = np.array(csv_rows(f_pct), float)        # T, p2.5, median, p97.5
lob = csv_rows(f_lob)                          # probe, z_mm, T, P
lob_by_z = {}
for r in lob:
    lob_by_z.setdefault(int(float(r[1])), []).append((float(r[2]), float(r[3])))
lob_by_z = {z: sorted_series(v) for z, v in lob_by_z.items()}
buc = csv_rows(f_buc)                          # source, T, P
buc_by_src = {}
for r in buc:
    buc_by_src.setdefault(r[0], []).append((float(r[1]), float(r[2])))
buc_by_src = {s: sorted_series(v) for s, v in buc_by_src.items()}
dec_by_z = {z: sorted_series(np.array(csv_rows(f), float))
            for z, f in f_dec.items() if os.path.exists(f)}


# ---------------------------------------------------------------------------
# Probe file(s)

files = [args.probes] if args.probes else sphio.sample_files(case, "probes", "p")
if not files:
    print("no probe file %s: run the case first (sphFoam writes it from the"
          " 'probes' function object of system/controlDict)"
          % os.path.join(case, "postProcessing", "probes", "<startTime>", "p"))
    sys.exit(2)
try:
    pts, t, p = sphio.read_sample_series(files)   # restarts: later ones win
except (ValueError, OSError) as e:
    print("cannot read the probe file: %s" % e)
    sys.exit(2)

T = t*Tscale
P = p*Pscale

# sensors by height above the floor (y) [mm]
SENSORS = [(3, "sensor 1"), (15, "sensor 2"), (30, "sensor 3"), (80, "sensor 4"),
           (60, "0.2 H (Buchner)")]
col = {}
for k, (x, y, z) in enumerate(pts):
    for zmm, name in SENSORS:
        if abs(y*1000 - zmm) < 0.5:
            col[zmm] = k
if 15 not in col:
    print("no probe at y = 15 mm (sensor 2) among %s" % pts.tolist())
    sys.exit(2)
print("probe file%s: %s" % ("s" if len(files) > 1 else "", ", ".join(files)))
print("%d samples, t = %.4f .. %.4f s (T = %.3f .. %.3f); probes: %s"
      % (len(t), t[0], t[-1], T[0], T[-1],
         ", ".join("%s y = %g mm" % (n, z) for z, n in SENSORS if z in col)))


# ---------------------------------------------------------------------------
# Criteria

def moving_average(tt, yy, width):
    """Centred moving average over a window 'width' wide (same units as tt):
    (smoothed values, number of samples in the window)."""
    if width <= 0 or len(tt) < 2:
        return yy.copy(), 1
    dt = np.median(np.diff(tt))
    n = max(1, int(round(width/dt)) + 1)      # samples spanning 'width'
    if n <= 1:
        return yy.copy(), 1
    kern = np.ones(n)/n
    pad = n//2
    ypad = np.concatenate([np.full(pad, yy[0]), yy, np.full(n - 1 - pad, yy[-1])])
    return np.convolve(ypad, kern, mode="valid"), n


def first_peak(TT, PP, rise, window):
    """(T_rise, T_peak, P_peak) of the first impact, or None."""
    above = np.nonzero(PP > rise)[0]
    if not len(above):
        return None
    Tr = TT[above[0]]
    sel = (TT >= Tr) & (TT <= Tr + window)
    k = np.nonzero(sel)[0][np.argmax(PP[sel])]
    return Tr, TT[k], PP[k]


def window_mean(TT, PP, a, b):
    sel = (TT >= a) & (TT <= b)
    if sel.sum() < 2 or TT[0] > a + 1e-9 or TT[-1] < b - 1e-9:
        return None
    return np.trapz(PP[sel], TT[sel])/(TT[sel][-1] - TT[sel][0])


Ts2, Ps2 = T, P[:, col[15]]
Ps2f, nsim = moving_average(t, Ps2, args.filter)
Te, Pe = pct[:, 0], pct[:, 2]
te = Te/Tscale
Pef, nexp = moving_average(te, Pe, args.filter)

ok = True
print("\nSensor 2 (y = 15 mm), T = t sqrt(g/H), P = p/(rho0 g H):")
print("  first impact peak: moving average over %.2f ms (%d samples sim, %d exp),"
      " start where P > %.2f, peak = max over the next %.2f in T"
      % (1000*args.filter, nsim, nexp, args.rise, args.peak_window))
pk_e_raw = first_peak(Te, Pe, args.rise, args.peak_window)
pk_e = first_peak(Te, Pef, args.rise, args.peak_window)
pk_s = first_peak(Ts2, Ps2f, args.rise, args.peak_window)
print("  experiment median: rise T = %.3f, peak T = %.3f, P = %.3f"
      " (unfiltered median: peak T = %.3f, P = %.3f)"
      % (pk_e[0], pk_e[1], pk_e[2], pk_e_raw[1], pk_e_raw[2]))
if pk_s is None:
    print("  sphFoam: P never exceeds %.2f (largest %.3f): no impact" % (args.rise, Ps2f.max()))
    print("  (a) impact time: FAIL (no impact)")
    ok = False
    dTpk = float("nan")
else:
    dTpk = pk_s[1] - pk_e[1]
    print("  sphFoam:           rise T = %.3f, peak T = %.3f, P = %.3f"
          " (largest unfiltered sample %.3f)"
          % (pk_s[0], pk_s[1], pk_s[2], Ps2[(Ts2 >= pk_s[0]) & (Ts2 <= pk_s[0] + args.peak_window)].max()))
    print("      (information: impact start, P > %.2f: T_sim - T_exp = %+.3f)"
          % (args.rise, pk_s[0] - pk_e[0]))
    pa = abs(dTpk) <= args.tol_time
    print("  (a) peak time T_sim - T_exp = %+.3f (tolerance +-%.2f): %s"
          % (dTpk, args.tol_time, "pass" if pa else "FAIL"))
    ok &= pa

a, b = args.window
m_e = window_mean(Te, Pe, a, b)
m_s = window_mean(Ts2, Ps2, a, b)
if m_s is None:
    print("  (b) mean P over T in [%.1f, %.1f]: FAIL (the run ends at T = %.3f)"
          % (a, b, Ts2[-1]))
    ok = False
    rel = float("nan")
else:
    rel = m_s/m_e - 1
    pb = abs(rel) <= args.tol_mean
    print("  (b) mean P over T in [%.1f, %.1f]: sphFoam %.4f, experiment median %.4f,"
          " deviation %+.1f %% (tolerance %.0f %%): %s"
          % (a, b, m_s, m_e, 100*rel, 100*args.tol_mean, "pass" if pb else "FAIL"))
    # the band: where the experiments spread
    m_lo, m_hi = window_mean(Te, pct[:, 1], a, b), window_mean(Te, pct[:, 3], a, b)
    print("      (experimental 2.5 %% .. 97.5 %% percentile means: %.4f .. %.4f)" % (m_lo, m_hi))
    if 15 in dec_by_z:
        d = dec_by_z[15]
        m_d = window_mean(d[:, 0], d[:, 1], a, b)
        kd = np.argmax(d[:, 1])
        print("      (information: 2D delta-SPH of De Courcy et al. 2024 at 0.05 H: mean %.4f,"
              " sphFoam deviation from it %+.1f %%; its max P = %.3f at T = %.3f)"
              % (m_d, 100*(m_s/m_d - 1), d[kd, 1], d[kd, 0]))
    ok &= pb

# the numbers of (a) and (b) for other scripts (tests/study/study.py), one
# line each: metric <name> key value ...
m_dec = float("nan")
if 15 in dec_by_z and m_s is not None:
    m_dec = window_mean(dec_by_z[15][:, 0], dec_by_z[15][:, 1], a, b)
    m_dec = float("nan") if m_dec is None else m_dec
print("metric S2peakTime sim %.6g exp %.6g diff %.6g unit T"
      % (pk_s[1] if pk_s is not None else float("nan"), pk_e[1], dTpk))
print("metric S2mean sim %.6g exp %.6g deCourcy %.6g Tmin %g Tmax %g"
      % (m_s if m_s is not None else float("nan"), m_e, m_dec, a, b))

# other sensors: peaks and means for information
print("\nOther sensors (information, no criterion):")
for zmm, name in SENSORS:
    if zmm == 15 or zmm not in col:
        continue
    Ps = P[:, col[zmm]]
    Psf = moving_average(t, Ps, args.filter)[0]
    ref = lob_by_z.get(zmm)
    if ref is None:
        ref = buc_by_src.get("pysph")
    pk = first_peak(T, Psf, args.rise if zmm < 60 else 0.2, args.peak_window)
    rpk = ref[np.argmax(ref[:, 1])]
    ms, mr = window_mean(T, Ps, a, b), window_mean(ref[:, 0], ref[:, 1], a, b)
    md = None
    if zmm in dec_by_z:
        md = window_mean(dec_by_z[zmm][:, 0], dec_by_z[zmm][:, 1], a, b)
    print("  %-16s y = %2d mm: peak sphFoam %s, experiment max P = %.3f at T = %.3f;"
          " mean over [%.1f, %.1f] sphFoam %s, experiment %s%s"
          % (name, zmm, "P = %.3f at T = %.3f" % (pk[2], pk[1]) if pk else "none",
             rpk[1], rpk[0], a, b, "%.3f" % ms if ms is not None else "n/a",
             "%.3f" % mr if mr is not None else "n/a",
             ", De Courcy 2D SPH %.3f" % md if md is not None else ""))


# ---------------------------------------------------------------------------
# CSV: simulation and references at the simulated times

def interp(ref, TT):
    out = np.interp(TT, ref[:, 0], ref[:, 1])
    out[(TT < ref[0, 0]) | (TT > ref[-1, 0])] = np.nan
    return out


cols, names = [T, t], ["T", "t_s"]
for zmm, name in SENSORS:
    if zmm not in col:
        continue
    s = "y%dmm" % zmm
    cols.append(P[:, col[zmm]]); names.append(s + "_sphFoam")
    if zmm == 15:
        for j, lab in ((1, "p2.5"), (2, "median"), (3, "p97.5")):
            cols.append(interp(pct[:, [0, j]], T)); names.append(s + "_Lobovsky_" + lab)
    elif zmm in lob_by_z:
        cols.append(interp(lob_by_z[zmm], T)); names.append(s + "_Lobovsky")
    else:
        for src, ref in sorted(buc_by_src.items()):
            cols.append(interp(ref, T)); names.append(s + "_Buchner_" + src)
    if zmm in dec_by_z:
        cols.append(interp(dec_by_z[zmm], T)); names.append(s + "_DeCourcy2024_SPH")
out_csv = os.path.join(case, "validation", "pressure.csv")
sphio.write_columns(out_csv, [
    "sphFoam 2D dam break (Lobovsky et al. 2014, H = %g m), pressure on the"
    " downstream wall x = %g m" % (args.H, pts[0, 0]),
    "T = t sqrt(g/H), P = p/(rho0 g H) with rho0 = %g, g = %g; references"
    " interpolated linearly at the simulated T (nan outside their range)" % (args.rho, args.g),
    "sensor 2 peak: T_sim %.4f T_exp %.4f; mean P over T in [%g, %g]: sim %s exp %.4f"
    % (pk_s[1] if pk_s else float("nan"), pk_e[1], a, b, "%.4f" % m_s if m_s is not None else "nan", m_e)],
    names, cols, "%.5g")
print("\nwrote", out_csv)

if not args.no_plot:
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        order = [z for z, _ in SENSORS if z in col]
        fig, axes = plt.subplots(len(order), 1, figsize=(7, 2.4*len(order)), sharex=True)
        axes = np.atleast_1d(axes)
        for ax, zmm in zip(axes, order):
            name = dict(SENSORS)[zmm]
            Ps = P[:, col[zmm]]
            if zmm == 15:
                ax.fill_between(Te, pct[:, 1], pct[:, 3], color="0.8",
                                label="Lobovsky 2014, 2.5-97.5 %")
                ax.plot(Te, Pe, "k-", lw=0.8, label="Lobovsky 2014, median")
                ax.axvspan(a, b, color="C2", alpha=0.08)
            elif zmm in lob_by_z:
                ax.plot(lob_by_z[zmm][:, 0], lob_by_z[zmm][:, 1], "k.-", lw=0.6, ms=3,
                        label="Lobovsky 2014 (digitised)")
            else:
                for (src, ref), m in zip(sorted(buc_by_src.items()), ("ks", "k^")):
                    ax.plot(ref[:, 0], ref[:, 1], m, ms=3, mfc="none",
                            label="Buchner 2002 (%s)" % src)
            if zmm in dec_by_z:
                ax.plot(dec_by_z[zmm][:, 0], dec_by_z[zmm][:, 1], "g--", lw=1.3, zorder=5,
                        label="De Courcy 2024, 2D SPH (numerical)")
            ax.plot(T, Ps, "C0-", lw=0.5, alpha=0.5, label="sphFoam")
            ax.plot(T, moving_average(t, Ps, args.filter)[0], "C3-", lw=0.9,
                    label="sphFoam, %.0f ms average" % (1000*args.filter))
            if zmm == 15 and pk_s:
                ax.plot([pk_s[1]], [pk_s[2]], "v", color="C3", ms=6)
                ax.plot([pk_e[1]], [pk_e[2]], "kv", ms=6)
            ax.set_ylabel(r"$p/\rho g H$")
            ax.set_title("%s, y = %d mm" % (name, zmm), fontsize=9)
            ax.grid(alpha=0.3)
            ax.legend(fontsize=7, loc="upper right")
            ax.set_ylim(-0.3, 3.2 if zmm < 10 else 2.3)
        axes[-1].set_xlabel(r"$T = t\sqrt{g/H}$")
        axes[-1].set_xlim(0, max(7.0, T[-1]))
        fig.tight_layout()
        out_png = os.path.join(case, "validation", "pressure.png")
        fig.savefig(out_png, dpi=110)
        print("wrote", out_png)
    except ImportError:
        print("matplotlib not found: no plot (install python3-matplotlib)")

print("\nresult: %s" % ("PASS" if ok else "FAIL"))
sys.exit(0 if ok else 1)
