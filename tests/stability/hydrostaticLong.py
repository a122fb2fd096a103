#!/usr/bin/python3
# This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).
"""Hydrostatic tank held for t sqrt(g/H) = 100 (the set-up of
tests/cases/hydrostaticTank: W = 1, H = 0.5, c0 = 35, gravity ramped over
1 s, Adami no-slip walls, artificial viscosity 0.02, Fourtakas density
diffusion), with and without particle shifting.  Per write time:

    KE        kinetic energy of the fluid over m g H (m: fluid mass)
    pErr      largest centre-line pressure error over rho0 g H (Shepard)
    drift     the free-surface particles (the top layer at the start,
              followed by origId): mean displacement since the end of the
              ramp over dx, and the mean vertical part over dx

Reports: the largest KE after settling (bounded), the mean KE of the last
quarter against the second quarter (decaying when below 1), the final
pressure error and the surface drift.

usage: hydrostaticLong.py [--n 25] [--T 100] [--schemes none,fickian,deltaPlus]
                          [--alpha 0.02] [--fade G0,G1] [--out DIR]
(--fade: the density diffusion's surfaceFade, off by default)
Importable: run(scheme, n, T) returns (history array, summary dict).
"""
import argparse
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "cases", "lib"))
from sphcase import np  # noqa: E402
from hydrostaticTankCase import tank_case, W, H, g, rho0, tRamp  # noqa: E402
from kernels import wendland_c2  # noqa: E402

hdx = 2.0
SHIFTING = {"none": {"type": "none"}, "fickian": {"type": "fickian"}, "deltaPlus": {"type": "deltaPlus"}}


def suffix(alpha, fade):
    """File-name suffix of the non-default settings"""
    return ("" if alpha == 0.02 else "_alpha%g" % alpha) + ("" if fade is None else "_fade%g-%g" % tuple(fade))


def run(scheme, n, T, writes=50, alpha=0.02, diffusion="fourtakas", eos="tait", tag="", viscosity=None, slip="noSlip",
        fade=None):
    dx = H/n
    tEnd = T/np.sqrt(g/H)
    case = tank_case("hydrostaticLong_%s_%d%s%s" % (scheme, n, suffix(alpha, fade), tag),
                     n, tEnd, tEnd/writes, hdx=hdx, diffusion=diffusion, logInterval=20000, eos=eos,
                     viscosity=viscosity or {"type": "artificial", "alpha": alpha}, slip=slip,
                     shifting=SHIFTING[scheme], fade=fade)
    case.run("sphSetParticles")
    case.run("sphFoam", check=False)
    hk = hdx*dx
    hist = []
    ref = None
    surf = None
    mTot = None
    for t, name in case.times():
        t = float(t)
        cl = case.cloud(name)
        fl = cl["type"] == 0
        ids = cl["origId"][fl]
        order = np.argsort(ids)
        x = cl["positions"][fl][order, :2]
        u = cl["U"][fl][order, :2]
        m = cl["mass"][fl][order]
        p = cl["p"][fl][order]
        V = m/cl["rho"][fl][order]
        if surf is None:
            surf = x[:, 1] > H - dx
            mTot = m.sum()
        KE = 0.5*(m*(u**2).sum(axis=1)).sum()/(mTot*g*H)
        if t >= tRamp - 1e-12 and ref is None:
            ref = x.copy()
        err = np.nan
        if t >= tRamp:
            ys = np.linspace(hk, x[:, 1].max() + dx/2 - 2*hk, 15)
            e = []
            for yy in ys:
                w = wendland_c2(np.hypot(x[:, 0] - W/2, x[:, 1] - yy), hk)*V
                e.append(abs((w*p).sum()/w.sum() - rho0*g*(H - yy))/(rho0*g*H))
            err = max(e)
        d = (x - ref)[surf] if ref is not None else np.zeros((surf.sum(), 2))
        hist.append((t*np.sqrt(g/H), KE, err, np.hypot(*d.T).mean()/dx, d[:, 1].mean()/dx))
    hist = np.array(hist)
    after = hist[hist[:, 0] >= 2*tRamp*np.sqrt(g/H)]
    q = len(after)//4
    summ = {"scheme": scheme, "n": n, "T": hist[-1, 0],
            "completed": abs(hist[-1, 0] - T) < 1e-6*T,
            "KEmax": after[:, 1].max(), "KEend": after[-1, 1],
            "KEdecay": after[-q:, 1].mean()/after[q:2*q, 1].mean() if q > 0 else np.nan,
            "pErrEnd": after[-1, 2], "driftEnd": after[-1, 3], "driftYEnd": after[-1, 4]}
    return hist, summ


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--n", type=int, default=25)
    ap.add_argument("--T", type=float, default=100.0)
    ap.add_argument("--schemes", default="none,fickian,deltaPlus")
    ap.add_argument("--out", default=None)
    ap.add_argument("--alpha", type=float, default=0.02, help="artificial viscosity (default 0.02)")
    ap.add_argument("--fade", default=None, help="densityDiffusion surfaceFade G0,G1 (default: off)")
    a = ap.parse_args()
    fade = None if a.fade is None else tuple(float(v) for v in a.fade.split(","))
    rows = []
    for s in a.schemes.split(","):
        hist, r = run(s, a.n, a.T, alpha=a.alpha, fade=fade)
        rows.append(r)
        print("  shifting %-9s H/dx %d: T %.1f  KE/(m g H) max %.2e end %.2e  last/second quarter %.2f"
              "  pressure error %.2f %%  surface drift %.3f dx (vertical %+.3f dx)" % (
                  s, a.n, r["T"], r["KEmax"], r["KEend"], r["KEdecay"], 100*r["pErrEnd"],
                  r["driftEnd"], r["driftYEnd"]))
        sys.stdout.flush()
        if a.out:
            os.makedirs(a.out, exist_ok=True)
            np.savetxt(os.path.join(a.out, "hydrostaticLong_%s_%d%s.csv" % (s, a.n, suffix(a.alpha, fade))), hist, delimiter=",",
                       header="T,KE_over_mgH,pressureError,surfaceDrift_over_dx,surfaceDriftY_over_dx",
                       comments="")
    return rows


if __name__ == "__main__":
    main()
