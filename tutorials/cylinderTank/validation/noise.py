#!/usr/bin/python3
# This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).
"""Pressure noise of water at rest around a fixed cylinder, started from the
packed distribution (sphPacking) and from the cut lattice (sphPacking
-lattice), over the first T seconds (default 0.5 s).

    /usr/bin/python3 validation/noise.py PACKED_CASE LATTICE_CASE [--T 0.5]

Measures per run
    pNoise  std over the probes and t < T of the high-passed probe pressure
            p - (moving mean of p over 0.05 s) [Pa]
    pRange  largest |p - p_hydrostatic| over the probes and t < T [Pa]
    EkRMS   RMS of the fluid's kinetic energy for t < T [J/m] (zero at rest)
    EkMax   its maximum [J/m]

Writes validation/noise.csv and validation/noise.png (probe pressure above
the cylinder and kinetic energy against time, both runs).  Exits 1 when the
packed run is not quieter than the cut lattice in pNoise and EkRMS.
"""
import argparse
import os
import sys

try:
    import numpy as np
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
except ImportError as e:
    sys.exit("noise.py needs numpy and matplotlib (Debian's python3-numpy, python3-matplotlib "
             "for /usr/bin/python3): %s" % e)

RHO0, G, H = 1000.0, 9.81, 0.5


def probes(case):
    path = os.path.join(case, "postProcessing", "probes", "0", "p")
    pts = []
    for line in open(path):
        if line.startswith("# Probe ") and "(" in line:
            pts.append([float(v) for v in line.split("(")[1].split(")")[0].split()])
    d = np.loadtxt(path, comments="#")
    return d[:, 0], d[:, 1:], np.array(pts)


def energy(case):
    d = np.loadtxt(os.path.join(case, "postProcessing", "energy", "0", "energy.dat"), comments="#")
    return d[:, 0], d[:, 1]


def high_pass(t, p, window=0.05):
    dt = np.median(np.diff(t))
    n = max(int(round(window / dt)), 1) | 1
    k = np.ones(n) / n
    out = np.empty_like(p)
    for j in range(p.shape[1]):
        pad = np.pad(p[:, j], n // 2, mode="edge")
        out[:, j] = p[:, j] - np.convolve(pad, k, mode="valid")
    return out


def measure(case, T):
    t, p, pts = probes(case)
    sel = t <= T + 1e-12
    t, p = t[sel], p[sel]
    hp = high_pass(t, p)
    phyd = RHO0 * G * (H - pts[:, 1])
    te, ek = energy(case)
    sel = te <= T + 1e-12
    te, ek = te[sel], ek[sel]
    return {"pNoise": float(hp.std()), "pRange": float(np.abs(p - phyd[None, :]).max()),
            "EkRMS": float(np.sqrt((ek ** 2).mean())), "EkMax": float(ek.max()),
            "t": t, "p": p, "te": te, "ek": ek}


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("packed")
    ap.add_argument("lattice")
    ap.add_argument("--T", type=float, default=0.5)
    args = ap.parse_args()
    out = os.path.join(os.path.dirname(os.path.abspath(__file__)))
    runs = {"packed": measure(args.packed, args.T), "cut lattice": measure(args.lattice, args.T)}

    keys = ["pNoise", "pRange", "EkRMS", "EkMax"]
    with open(os.path.join(out, "noise.csv"), "w") as f:
        f.write("start,T," + ",".join(keys) + "\n")
        for name, m in runs.items():
            f.write("%s,%g," % (name, args.T) + ",".join("%.6g" % m[k] for k in keys) + "\n")
    print("%-12s %10s %10s %12s %12s" % ("start", "pNoise Pa", "pRange Pa", "EkRMS J/m", "EkMax J/m"))
    for name, m in runs.items():
        print("%-12s %10.2f %10.2f %12.4e %12.4e" % (name, m["pNoise"], m["pRange"], m["EkRMS"], m["EkMax"]))
    a, b = runs["packed"], runs["cut lattice"]
    print("packed / cut lattice: pNoise %.3f, EkRMS %.3f" % (a["pNoise"] / b["pNoise"], a["EkRMS"] / b["EkRMS"]))

    fig, ax = plt.subplots(2, 1, figsize=(8, 7), sharex=True)
    for name, m in runs.items():
        ax[0].plot(m["t"], m["p"][:, 0], label=name, lw=0.8)
        ax[1].semilogy(m["te"], np.maximum(m["ek"], 1e-12), label=name, lw=0.8)
    ax[0].axhline(RHO0 * G * (H - 0.38), color="k", ls="--", lw=0.8, label="hydrostatic")
    ax[0].set_ylabel("p at (0.5, 0.38) [Pa]")
    ax[0].legend()
    ax[1].set_ylabel("kinetic energy [J/m]")
    ax[1].set_xlabel("t [s]")
    ax[1].legend()
    ax[0].set_title("cylinderTank: water at rest around a fixed cylinder")
    fig.tight_layout()
    fig.savefig(os.path.join(out, "noise.png"), dpi=110)
    print("Wrote %s/noise.csv and noise.png" % out)
    ok = a["pNoise"] < b["pNoise"] and a["EkRMS"] < b["EkRMS"]
    sys.exit(0 if ok else 1)


if __name__ == "__main__":
    main()
