#!/usr/bin/python3
# This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).
"""Plane Poiseuille channel driven by its ends (tutorial channelFlow): the
profile, the pressure gradient and the fluxes against the analytic flow

    u(y) = 6 U y (H - y)/H^2,    dp/dx = -12 rho nu U/H^2.

  channel.py CASE [--from T] [--tol-profile 0.02] [--tol-flux 0.005]
      over the writes from T on (default: the second half of the run):
      the particles' u at mid-length (|x - L/2| < 2 dx) against u(y), RMS
      over U_max, and in bins of dx (validation/profile.csv); dp/dx from a
      line fit of p over the middle half; the mass fluxes through the inlet
      and the outlet (function object fluxes) over the same window; the
      particle count (buffers included) against its mean; validation/
      channel.png.  Exit status 1 beyond the tolerances (profile, flux
      balance, count: 1.5 %, a column of particles across the channel is
      2 % of them at H/dx = 20).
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
    sys.exit("channel.py needs numpy: run it with Debian's /usr/bin/python3 (python3-numpy)")
import sphio

H, L, U, nu, rho0 = 1.0, 2.0, 1.0, 0.1, 1000.0


def case_dx(case):
    """dx of constant/sphProperties"""
    import re
    with open(os.path.join(case, "constant", "sphProperties")) as f:
        m = re.search(r"^\s*dx\s+([0-9.eE+-]+)\s*;", f.read(), re.M)
    if not m:
        sys.exit("channel.py: no dx in %s/constant/sphProperties" % case)
    return float(m.group(1))


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("case")
    ap.add_argument("--from", dest="t0", type=float, default=None)
    ap.add_argument("--tol-profile", type=float, default=0.02)
    ap.add_argument("--tol-flux", type=float, default=0.005)
    # (at H/dx = 20 a column of particles across the channel is 2 % of them)
    ap.add_argument("--tol-count", type=float, default=0.015)
    a = ap.parse_args()
    global dx
    dx = case_dx(a.case)
    times = [(t, n) for t, n in sphio.times(a.case) if t > 0]
    tEnd = times[-1][0]
    t0 = a.t0 if a.t0 is not None else 0.5*tEnd
    late = [(t, n) for t, n in times if t >= t0 - 1e-9]

    ys, us, ps, xs, counts = [], [], [], [], []
    for t, n in times:
        cl = sphio.read_cloud(a.case, n, fields=("U", "p", "type", "openBoundary"))
        counts.append(((cl["type"] == 0)).sum())
        if t < t0 - 1e-9:
            continue
        fl = (cl["type"] == 0) & (cl["openBoundary"] < 0)
        x, y = cl["positions"][fl, 0], cl["positions"][fl, 1]
        mid = np.abs(x - L/2) < 2*dx
        ys.append(y[mid])
        us.append(cl["U"][fl][mid, 0])
        core = (x > 0.25*L) & (x < 0.75*L)
        xs.append(x[core])
        ps.append(cl["p"][fl][core])
    y, u = np.concatenate(ys), np.concatenate(us)
    ua = 6*U*y*(H - y)/H**2
    err = math.sqrt(np.mean((u - ua)**2))/(1.5*U)
    slope = np.polyfit(np.concatenate(xs), np.concatenate(ps), 1)[0]
    theory = -12*rho0*nu*U/H**2

    rows = sphio.read_table(os.path.join(a.case, "postProcessing", "fluxes", "0", "openBoundaries.dat"))
    w = rows[:, 0] >= t0 - 1e-9
    span = rows[w, 0][-1] - rows[w, 0][0]
    fin = (rows[w, 2][-1] - rows[w, 2][0])/span
    fout = -(rows[w, 5][-1] - rows[w, 5][0])/span
    counts = np.array(counts)
    cl = counts[[k for k, (t, n) in enumerate(times) if t >= t0 - 1e-9]]
    spread = np.abs(cl - cl.mean()).max()/cl.mean()

    print("channel: Re = %g, n = %d, from rest; window t = %g to %g s (%d writes)"
          % (U*H/nu, round(H/dx), t0, tEnd, len(late)))
    print("  profile at mid-length: RMS %.4f of U_max over %d particle samples" % (err, len(u)))
    print("  dp/dx %.2f Pa/m against %.2f: %+.2f %%" % (slope, theory, 100*(slope/theory - 1)))
    print("  mass flux in %.3f kg/s/m, out %.3f kg/s/m (rho U H = %.0f): in - out %+.3f %% of in"
          % (fin, fout, rho0*U*H, 100*(fin - fout)/fin))
    print("  particles (buffers included) %d..%d over the window, mean %.1f: within %.2f %%"
          % (cl.min(), cl.max(), cl.mean(), 100*spread))

    edges = np.arange(0, H + 1e-9, dx)
    yc = 0.5*(edges[1:] + edges[:-1])
    ub = np.array([u[(y >= e0) & (y < e1)].mean() if ((y >= e0) & (y < e1)).any() else np.nan
                   for e0, e1 in zip(edges[:-1], edges[1:])])
    sphio.write_columns(os.path.join(a.case, "validation", "profile.csv"),
                        ["u at mid-length (|x - L/2| < 2 dx), the writes from t = %g s on, in bins of dx; "
                         "analytic 6 U y (H - y)/H^2; RMS %.4f of U_max" % (t0, err)],
                        ["y_m", "u_sph_m_per_s", "u_analytic_m_per_s"], [yc, ub, 6*U*yc*(H - yc)/H**2])
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fig, ax = plt.subplots(1, 2, figsize=(10, 3.8))
        yy = np.linspace(0, H, 101)
        ax[0].plot(6*U*yy*(H - yy)/H**2, yy, "k-", label="Poiseuille")
        ax[0].plot(ub, yc, "bo", ms=4, label="sphFoam (bins of dx)")
        ax[0].set_xlabel("u [m/s]")
        ax[0].set_ylabel("y [m]")
        ax[0].set_title("profile at x = L/2: RMS %.2f %% of U_max" % (100*err))
        ax[0].legend(loc="lower right")
        tm = 0.5*(rows[1:, 0] + rows[:-1, 0])
        dt = np.diff(rows[:, 0])
        k = max(1, int(round(0.5/np.median(dt))))
        fi = (rows[k:, 2] - rows[:-k, 2])/(rows[k:, 0] - rows[:-k, 0])
        fo = -(rows[k:, 5] - rows[:-k, 5])/(rows[k:, 0] - rows[:-k, 0])
        tt = 0.5*(rows[k:, 0] + rows[:-k, 0])
        ax[1].plot(tt, fi, "b-", lw=1, label="in (inlet)")
        ax[1].plot(tt, fo, "r-", lw=1, label="out (outlet)")
        ax[1].axhline(rho0*U*H, color="k", ls=":", label="rho U H")
        ax[1].axvline(t0, color="gray", ls="--", lw=0.8)
        ax[1].set_xlabel("t [s]")
        ax[1].set_ylabel("mass flux [kg/s per m], 0.5 s means")
        ax[1].set_title("in - out over the window: %+.2f %%" % (100*(fin - fout)/fin))
        ax[1].legend(loc="lower right")
        fig.tight_layout()
        fig.savefig(os.path.join(a.case, "validation", "channel.png"), dpi=110)
    except ImportError:
        print("(matplotlib missing: no plot)")
    ok = err <= a.tol_profile and abs(fin - fout) <= a.tol_flux*fin and spread <= a.tol_count
    print("%s: profile within %.0f %% (%.2f %%), flux in = out within %.1f %% (%+.3f %%), count within %.1f %% (%.2f %%)"
          % ("PASS" if ok else "FAIL", 100*a.tol_profile, 100*err, 100*a.tol_flux, 100*(fin - fout)/fin,
             100*a.tol_count, 100*spread))
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
