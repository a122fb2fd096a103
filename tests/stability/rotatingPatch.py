#!/usr/bin/python3
# This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).
"""Rotating square patch (Colagrossi 2005; Sun et al. 2017): side L = 1,
rigid rotation omega = 1, no gravity, free surface all round, the
incompressible initial pressure (shared/refdata/rotating_square_patch.txt),
c0 = 10 U_max, inviscid with delta-SPH density diffusion (Antuono et al.
2010, delta = 0.1).  The centre is under tension (p0(0) = -0.1473 rho omega^2
L^2), so the (p_i + p_j) pressure term with its p_i grad Gamma part drives
the tensile instability there.

Schemes:
    standard   the notes' scheme (+ delta-SPH), no shifting, no TIC
    tic        + tensile instability control only
    shifting   + delta-plus shifting only
    deltaPlus  + TIC + delta-plus shifting (Sun et al. 2017): the recommended

Per write time: the smallest pair distance over dx, the number of particles
detached from the patch (no other particle within the kernel support 2h:
it no longer interacts with the fluid), the number stretched apart (no
other particle within 1.5 dx: the tips of the thinning arms), the angular
momentum, the centre pressure (Shepard over the support) and the void
fraction (the area of the lattice cells of side dx inside the initial
inscribed circle that hold no particle: a void, or a clump with its hole).

usage: rotatingPatch.py [--n 40] [--tEnd 5] [--schemes standard,deltaPlus]
                        [--out DIR]   (CSV per scheme + summary.csv)
Importable: run(scheme, n, tEnd) returns (history array, summary dict).
"""
import argparse
import os
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "cases", "lib"))
from sphcase import Case, np  # noqa: E402
from kernels import wendland_c2  # noqa: E402

L, omega, rho0 = 1.0, 1.0, 1000.0
p0Centre = -0.14734245*rho0*omega**2*L**2
Umax = omega*L/np.sqrt(2)
c0 = 10*Umax
hdx = 2.0

SCHEMES = {
    "standard": {},
    "tic": {"tensileInstabilityControl": True},
    "shifting": {"shifting": {"type": "deltaPlus", "A": 4, "R": 0.4, "maxShift": 0.1}},
    "deltaPlus": {"tensileInstabilityControl": True,
                  "shifting": {"type": "deltaPlus", "A": 4, "R": 0.4, "maxShift": 0.1}},
    # Sun et al.'s shift alone near the surface (no close-pair repulsion,
    # surface particles not shifted): the pairs close up in the arms
    "deltaPlusSun": {"tensileInstabilityControl": True,
                     "shifting": {"type": "deltaPlus", "A": 4, "R": 0.2, "maxShift": 0.1,
                                  "closePairRadius": 0, "gammaSurface": 0.75}},
}


def nearest(x, dx):
    """Smallest distance to another particle, per particle (cell binning
    of side dx: exact up to 2 dx, inf beyond 2 dx)."""
    from collections import defaultdict
    cell = np.floor(x/dx).astype(int)
    bins = defaultdict(list)
    for k, c in enumerate(map(tuple, cell)):
        bins[c].append(k)
    d = np.full(len(x), np.inf)
    for (cx, cy), ks in bins.items():
        cand = [j for ox in (-2, -1, 0, 1, 2) for oy in (-2, -1, 0, 1, 2)
                for j in bins.get((cx + ox, cy + oy), [])]
        cand = np.array(cand)
        for k in ks:
            r = np.hypot(*(x[cand] - x[k]).T)
            r[cand == k] = np.inf
            d[k] = r.min()
    return d


def run(scheme, n, tEnd, writeInterval=0.1):
    dx = L/n
    h = hdx*dx
    sph = {"dimension": 2, "dx": dx, "logInterval": 2000,
           "kernel": {"type": "wendlandC2", "hdx": hdx},
           "fluid": {"rho0": rho0, "equationOfState": {"type": "tait", "c0": c0},
                     "viscosity": {"type": "none"}},
           "densityDiffusion": {"type": "antuono", "delta": 0.1},
           "timeScheme": {"type": "kickDriftKick"},
           "domain": {"min": (-6, -6, 0), "max": (6, 6, 0)}}
    sph.update(SCHEMES[scheme])
    case = Case("rotatingPatch_%s_%d" % (scheme, n))
    case.setup(
        {"endTime": tEnd, "writeInterval": writeInterval, "maxCo": 0.2},
        sph,
        {"regions": {"patch": {
            "type": "fluid", "min": (-L/2, -L/2, 0), "max": (L/2, L/2, 0),
            "velocity": {"type": "rotation", "omega": omega, "centre": (0, 0, 0)},
            "pressure": {"type": "rotatingSquarePatch", "L": L, "omega": omega,
                         "centre": (0, 0, 0)}}}})
    case.run("sphSetParticles")
    t0 = time.time()
    rc = case.run("sphFoam", check=False)
    wall = time.time() - t0
    log = case.log()
    import re
    rates = [float(r) for r in re.findall(r"  ([0-9.e+]+) particle-steps/s", log)]
    hist = []
    L0 = None
    for t, name in case.times():
        cl = case.cloud(name)
        x, u, m, p = cl["positions"][:, :2], cl["U"][:, :2], cl["mass"], cl["p"]
        d = nearest(x, dx)
        far = d > 2*dx
        dFar = nearest(x, 2*h) if far.any() else d   # exact up to 4 h
        Lz = (m*(x[:, 0]*u[:, 1] - x[:, 1]*u[:, 0])).sum()
        L0 = Lz if L0 is None else L0
        w = wendland_c2(np.hypot(x[:, 0], x[:, 1]), h)*m/cl["rho"]
        pc = (w*p).sum()/w.sum() if w.sum() > 0 else np.nan
        # Voids: empty 2dx-cells inside the circle of radius 0.35 L, which
        # the patch covers at all times (its inscribed circle is 0.5 L); a
        # regular distribution leaves none empty, clumping does
        occ = set(map(tuple, np.floor(x/(2*dx)).astype(int)))
        cells = [(i, j) for i in range(-n, n) for j in range(-n, n)
                 if np.hypot((i + 1)*2*dx, (j + 1)*2*dx) < 0.35*L and np.hypot(i*2*dx, j*2*dx) < 0.35*L]
        voids = sum(1 for c in cells if c not in occ)/len(cells)
        core = np.hypot(x[:, 0], x[:, 1]) < 0.35*L
        hist.append((t, d.min()/dx, int((dFar > 2*h).sum()), Lz/L0 - 1, pc/abs(p0Centre), voids,
                     d[core].min()/dx if core.any() else np.nan, int((d > 1.5*dx).sum())))
    hist = np.array(hist)
    summary = {"scheme": scheme, "n": n, "tEnd": hist[-1, 0] if len(hist) else 0,
               "completed": rc == 0 and abs(hist[-1, 0] - tEnd) < 1e-6,
               "minPairOverDx": hist[:, 1].min(), "separatedMax": int(hist[:, 2].max()),
               "stretchedMax": int(hist[:, 7].max()),
               "angularMomentumDriftMax": np.abs(hist[:, 3]).max(),
               "centrePressureEarly": hist[hist[:, 0] <= 0.5 + 1e-9, 4].mean(),
               "voidFractionMax": hist[:, 5].max(),
               "minPairCoreOverDx": np.nanmin(hist[:, 6]),
               "particleStepsPerS": np.mean(rates[1:]) if len(rates) > 1 else (rates[0] if rates else 0),
               "wall_s": wall}
    return hist, summary


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--n", type=int, default=40)
    ap.add_argument("--tEnd", type=float, default=5.0)
    ap.add_argument("--schemes", default="standard,tic,shifting,deltaPlusSun,deltaPlus")
    ap.add_argument("--out", default=None)
    a = ap.parse_args()
    rows = []
    for s in a.schemes.split(","):
        hist, summ = run(s, a.n, a.tEnd)
        rows.append(summ)
        print("  %-9s n %d: t %.2f  min pair %.3f dx (core %.3f dx)  detached %d (stretched %d)  |dL/L| %.2e"
              "  p_c(t<=0.5) %.3f of |p0|  voids %.3f  %.2e particle-steps/s" % (
                  s, a.n, summ["tEnd"], summ["minPairOverDx"], summ["minPairCoreOverDx"], summ["separatedMax"],
                  summ["stretchedMax"],
                  summ["angularMomentumDriftMax"], summ["centrePressureEarly"],
                  summ["voidFractionMax"], summ["particleStepsPerS"]))
        if a.out:
            os.makedirs(a.out, exist_ok=True)
            np.savetxt(os.path.join(a.out, "rotatingPatch_%s_%d.csv" % (s, a.n)), hist, delimiter=",",
                       header="t,minPairOverDx,detached,dL_over_L0,pCentre_over_absP0,voidFraction,minPairCoreOverDx,"
                       "stretched",
                       comments="")
    return rows


if __name__ == "__main__":
    main()
