#!/usr/bin/python3
# This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).
"""Lid-driven cavity (tutorial cavity) against Ghia, Ghia & Shin (1982):
the velocity along the vertical centreline (u at x = L/2) and along the
horizontal one (v at y = L/2).

  ghia.py CASE [--out NAME] [--window 5] [--tol-u TOL] [--tol-v TOL]
      Re = U L/nu from CASE/constant/sphProperties (U = L = 1); the
      velocity at Ghia's interior points, a Shepard sum (Wendland C2,
      support 2h, V = m/rho) of the fluid particles, averaged over the
      writes of the last 'window' L/U (the sampled velocity fluctuates by
      about 0.01 U from write to write: particle noise); RMS over U against
      Ghia's column for Re (the points the refdata README calls suspect
      left out).  validation/NAME.csv and NAME.png (NAME: centrelines, or
      centrelines_Re<Re> beyond Re 100).  Exit status 1 beyond the
      tolerances (Re 100: 0.025 U for u and 0.01 U for v; otherwise 0.04 U
      for both).
The reference tables: $SPH_REFDATA or ../shared/refdata beside the project.
"""
import argparse
import os
import re
import sys

here = os.path.dirname(os.path.abspath(__file__))
root = os.environ.get("SPH_PROJECT_DIR") or os.path.abspath(os.path.join(here, "..", "..", ".."))
sys.path.insert(0, os.path.join(root, "tools", "python"))
sys.path.insert(0, os.path.join(root, "tests", "cases", "lib"))
try:
    import numpy as np
except ImportError:
    sys.exit("ghia.py needs numpy: run it with Debian's /usr/bin/python3 (python3-numpy)")
import sphio
from kernels import wendland_c2

L, U = 1.0, 1.0


def entry(text, key):
    m = re.search(r"\b%s\s+([-+0-9.eE]+)\s*;" % key, text)
    if m is None:
        sys.exit("ghia.py: no entry '%s' in constant/sphProperties" % key)
    return float(m.group(1))


def ghia(path, coord, Re):
    rows = [l.strip() for l in open(path) if l.strip() and not l.startswith("#")]
    head = rows[0].split(",")
    col = "Re%g" % Re
    if col not in head:
        sys.exit("ghia.py: %s has no column %s (Ghia's Re: %s)" % (path, col, " ".join(h for h in head if h.startswith("Re"))))
    data = np.array([[float(x) for x in r.split(",")] for r in rows[1:]])
    return data[:, head.index(coord)], data[:, head.index(col)]


def shepard(cl, pts, h):
    fl = cl["type"] == 0
    x, u = cl["positions"][fl, :2], cl["U"][fl, :2]
    V = cl["mass"][fl]/cl["rho"][fl]
    W = wendland_c2(np.sqrt(((pts[:, None, :] - x[None, :, :])**2).sum(axis=2)), h)*V[None, :]
    return (W @ u)/W.sum(axis=1)[:, None]


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("case")
    ap.add_argument("--out", default=None)
    ap.add_argument("--window", type=float, default=5.0)
    ap.add_argument("--tol-u", type=float, default=None)
    ap.add_argument("--tol-v", type=float, default=None)
    a = ap.parse_args()
    props = open(os.path.join(a.case, "constant", "sphProperties")).read()
    nu, dx, hdx = entry(props, "nu"), entry(props, "dx"), entry(props, "hdx")
    Re = round(U*L/nu)
    h = hdx*dx
    tolU = a.tol_u if a.tol_u is not None else (0.025 if Re == 100 else 0.04)
    tolV = a.tol_v if a.tol_v is not None else (0.01 if Re == 100 else 0.04)
    out = a.out or ("centrelines" if Re == 100 else "centrelines_Re%d" % Re)
    refdir = os.environ.get("SPH_REFDATA") or os.path.join(root, "..", "shared", "refdata")
    fu = os.path.join(refdir, "cavity_ghia1982_u_vs_y_at_x0.5.csv")
    fv = os.path.join(refdir, "cavity_ghia1982_v_vs_x_at_y0.5.csv")
    for f in (fu, fv):
        if not os.path.isfile(f):
            sys.exit("ghia.py: reference data not found: %s (set SPH_REFDATA)" % f)
    yG, uG = ghia(fu, "y", Re)
    xG, vG = ghia(fv, "x", Re)
    useU, useV = (yG > 0) & (yG < L), (xG > 0) & (xG < L)
    if Re == 400:
        useV &= ~np.isclose(xG, 0.9063)
    yG, uG, xG, vG = yG[useU], uG[useU], xG[useV], vG[useV]

    writes = [(t, n) for t, n in sphio.times(a.case) if t > 0]
    tEnd = writes[-1][0]
    window = [(t, n) for t, n in writes if t >= tEnd - a.window*L/U - 1e-9]
    ptsU = np.column_stack([np.full(len(yG), 0.5*L), yG])
    ptsV = np.column_stack([xG, np.full(len(xG), 0.5*L)])
    uS = np.zeros(len(yG))
    vS = np.zeros(len(xG))
    for t, n in window:
        cl = sphio.read_cloud(a.case, n, fields=("U", "rho", "mass", "type"))
        uS += shepard(cl, ptsU, h)[:, 0]/U
        vS += shepard(cl, ptsV, h)[:, 1]/U
    uS /= len(window)
    vS /= len(window)
    rmsU = np.sqrt(np.mean((uS - uG)**2))
    rmsV = np.sqrt(np.mean((vS - vG)**2))
    print("cavity: Re %d, n = %d, mean over %d writes from t U/L = %g to %g" % (Re, round(L/dx), len(window),
                                                                             window[0][0], tEnd))
    print("  RMS(u on x = L/2) = %.4f U, RMS(v on y = L/2) = %.4f U (Ghia et al. 1982, %d and %d points)"
          % (rmsU, rmsV, len(yG), len(xG)))
    n = max(len(yG), len(xG))
    pad = lambda v: np.concatenate([v, np.full(n - len(v), np.nan)])
    sphio.write_columns(os.path.join(a.case, "validation", out + ".csv"),
                        ["Re %d, n %d: u at x = L/2 and v at y = L/2, Shepard sums averaged over t U/L = %g to %g, "
                         "against Ghia, Ghia & Shin 1982; RMS %.4f and %.4f U" % (Re, round(L/dx), window[0][0],
                                                                              tEnd, rmsU, rmsV)],
                        ["y", "u_sph", "u_ghia", "x", "v_sph", "v_ghia"],
                        [pad(yG), pad(uS), pad(uG), pad(xG), pad(vS), pad(vG)])
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        s = np.linspace(0, L, 201)
        cl = sphio.read_cloud(a.case, window[-1][1], fields=("U", "rho", "mass", "type"))
        fig, ax = plt.subplots(1, 2, figsize=(10, 4.2))
        ax[0].plot(shepard(cl, np.column_stack([np.full_like(s, 0.5*L), s]), h)[:, 0], s, "c-", lw=0.8,
                   label="sphFoam, t = %g" % tEnd)
        ax[0].plot(uS, yG, "b+", ms=8, label="sphFoam, mean over %g L/U" % a.window)
        ax[0].plot(uG, yG, "ko", mfc="none", label="Ghia et al. 1982")
        ax[0].set_xlabel("u/U at x = L/2")
        ax[0].set_ylabel("y/L")
        ax[0].set_title("Re %d, n %d: RMS(u) %.4f U" % (Re, round(L/dx), rmsU))
        ax[1].plot(s, shepard(cl, np.column_stack([s, np.full_like(s, 0.5*L)]), h)[:, 1], "c-", lw=0.8,
                   label="sphFoam, t = %g" % tEnd)
        ax[1].plot(xG, vS, "b+", ms=8, label="sphFoam, mean over %g L/U" % a.window)
        ax[1].plot(xG, vG, "ko", mfc="none", label="Ghia et al. 1982")
        ax[1].set_xlabel("x/L")
        ax[1].set_ylabel("v/U at y = L/2")
        ax[1].set_title("RMS(v) %.4f U" % rmsV)
        for x in ax:
            x.grid(alpha=0.3)
            x.legend(fontsize=8)
        fig.tight_layout()
        fig.savefig(os.path.join(a.case, "validation", out + ".png"), dpi=110)
    except ImportError:
        print("(matplotlib missing: no plot)")
    ok = rmsU <= tolU and rmsV <= tolV
    print("%s: RMS(u) %.4f U (tolerance %g), RMS(v) %.4f U (tolerance %g)" % ("PASS" if ok else "FAIL", rmsU, tolU,
                                                                            rmsV, tolV))
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
