#!/usr/bin/python3
# This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).
"""Dam break in the Lobovsky et al. (2014) geometry (H = 0.3 m water column
2H long in a 1.61 m tank) run to T = t sqrt(g/H) = 8, past the overturning
wave and the second impact on the downstream wall (closed tank 3H high):
no NaN (the run ends
normally), no fluid particle inside a wall or out of the tank, mass exact,
and the wall-pressure noise at y = 0.2 H (Buchner 2002's sensor): the
standard deviation of the probe signal minus its running mean over 0.1
sqrt(H/g) (a high-pass), for T in [3, 8], with and without delta-SPH.

usage: damBreakLong.py [--n 20] [--TEnd 8] [--diffusions none,fourtakas,antuono] [--fade G0,G1]
Importable: run(diffusion, n, TEnd) -> summary dict.
"""
import argparse
import os
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "cases", "lib"))
from sphcase import Case, np  # noqa: E402

H, g, rho0 = 0.3, 9.81, 1000.0
Lt, Ht = 1.61, 0.9   # a closed tank 3H high: the thin run-up jet on the
                     # downstream wall would climb over open walls
hdx = 2.0


def run(diffusion, n, TEnd, fade=None):
    """fade: the density diffusion's surfaceFade (G0, G1), or None"""
    dx = H/n
    nl = int(np.ceil(2*hdx))
    Lw = nl*dx
    c0 = 10*np.sqrt(2*g*H)
    tEnd = TEnd*np.sqrt(H/g)
    yProbe = 0.2*H
    sph = {"dimension": 2, "dx": dx, "logInterval": 5000,
           "kernel": {"type": "wendlandC2", "hdx": hdx},
           "fluid": {"rho0": rho0, "equationOfState": {"type": "tait", "c0": c0},
                     "viscosity": {"type": "artificial", "alpha": 0.02}},
           "densityDiffusion": {"type": diffusion, "delta": 0.1},
           "walls": {"type": "adami", "slip": "freeSlip"},
           "timeScheme": {"type": "kickDriftKick"}}
    if fade is not None:
        sph["densityDiffusion"]["surfaceFade"] = tuple(fade)
    case = Case("damBreakLong_%s_%d%s" % (diffusion, n, "" if fade is None else "_fade"))
    case.setup(
        {"endTime": tEnd, "writeInterval": tEnd/float(os.environ.get("SPH_DBL_WRITES", "4")), "maxCo": 0.25,
         "functions": {"probes": {"type": "sphProbes", "libs": "(SPH)", "fields": "(p)",
                                  "points": "((%g %g 0))" % (Lt, yProbe),
                                  "writeControl": "runTime", "writeInterval": 0.001}}},
        sph,
        {"hydrostatic": True,
         "regions": {"tank": {"type": "wall", "min": (-Lw, -Lw, 0), "max": (Lt + Lw, Ht + Lw, 0),
                              "holes": [{"min": (0, 0, 0), "max": (Lt, Ht, 0)}]},
                     "column": {"type": "fluid", "min": (0, 0, 0), "max": (2*H, H, 0)}}},
        g=(0, -g, 0))
    case.run("sphSetParticles")
    t0 = time.time()
    rc = case.run("sphFoam", check=False)
    wall = time.time() - t0
    times = case.times()
    first = case.cloud(times[0][1])
    last = case.cloud(times[-1][1])
    fl = last["type"] == 0
    x = last["positions"][fl]
    # Depth beyond the wall surfaces (the wall guard leaves a particle on
    # the surface, to 1e-3 dx at corners); a crossing is a depth over 1e-2 dx
    depth = max(0.0, -x[:, 0].min(), x[:, 0].max() - Lt, -x[:, 1].min(), x[:, 1].max() - Ht)
    inside = depth < 1e-2*dx
    # Same particles with the same masses (the order changes with reordering)
    massExact = np.array_equal(np.sort(first["mass"][first["type"] == 0]), np.sort(last["mass"][fl]))
    # Probe signal
    pdir = os.path.join(case.path, "postProcessing", "probes")
    sub = sorted(os.listdir(pdir))[0]
    data = np.loadtxt(os.path.join(pdir, sub, "p"), comments="#")
    t, p = data[:, 0], data[:, 1]
    T = t*np.sqrt(g/H)
    w = max(int(round(0.1*np.sqrt(H/g)/0.001)), 3)
    kern = np.ones(w)/w
    smooth = np.convolve(p, kern, mode="same")
    sel = (T >= 3) & (T <= min(8, TEnd)) 
    noise = np.std((p - smooth)[sel])/(rho0*g*H)
    return {"diffusion": diffusion, "n": n, "TEnd": T[-1] if len(T) else 0,
            "completed": rc == 0 and abs(times[-1][0] - tEnd) < 1e-6,
            "inside": bool(inside), "depthOverDx": depth/dx, "massExact": bool(massExact),
            "nFluid": int(fl.sum()), "nFluid0": int((first["type"] == 0).sum()),
            "noise": noise, "wall_s": wall}


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--n", type=int, default=20)
    ap.add_argument("--TEnd", type=float, default=8.0)
    ap.add_argument("--diffusions", default="none,fourtakas,antuono")
    ap.add_argument("--fade", default=None, help="densityDiffusion surfaceFade G0,G1 (default: off)")
    a = ap.parse_args()
    fade = None if a.fade is None else tuple(float(v) for v in a.fade.split(","))
    rows = []
    for d in a.diffusions.split(","):
        s = run(d, a.n, a.TEnd, fade=fade)
        rows.append(s)
        print("  %-12s H/dx %d: T %.2f completed %s inside %s (depth %.1e dx) mass exact %s (%d of %d fluid)"
              "  wall-pressure noise %.4f rho g H  (%.0f s)" % (
                  d, a.n, s["TEnd"], s["completed"], s["inside"], s["depthOverDx"], s["massExact"],
                  s["nFluid"], s["nFluid0"], s["noise"], s["wall_s"]))
    return rows


if __name__ == "__main__":
    main()
