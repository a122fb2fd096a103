#!/usr/bin/python3
# This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).
"""Histories of the damBreak2D function objects (postProcessing/): energy
budget, wave gauges and the force on the downstream wall, against
T = t sqrt(2g/a); writes validation/histories.png.  The reference data has
no series for these quantities in this geometry (the Martin & Moyce residual
height in shared/refdata is for a 1 x 1 column with an unstated time
scaling), so they are plotted on their own; the energy panel shows the
budget closing (total - total(0) = -dissipated by construction).

usage: validation/histories.py [case]
"""
import os
import sys

import numpy as np
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt

here = os.path.dirname(os.path.abspath(__file__))
case = os.path.abspath(sys.argv[1] if len(sys.argv) > 1 else os.path.join(here, ".."))
root = os.environ.get("SPH_PROJECT_DIR") or os.path.abspath(os.path.join(here, "..", "..", ".."))
refdir = os.environ.get("SPH_REFDATA") or os.path.join(root, "..", "shared", "refdata")
a, g, rho0 = 0.05715, 9.81, 1000.0
Tscale = np.sqrt(2*g/a)


def read(name, file):
    d = os.path.join(case, "postProcessing", name)
    starts = sorted(os.listdir(d), key=float)
    data = [np.loadtxt(os.path.join(d, s, file), comments="#",
                       converters=None) for s in starts]
    return np.vstack([x for x in data if x.size])


def read_vectors(name, file):
    """forces layout: time (total) (pressure) (viscous)"""
    d = os.path.join(case, "postProcessing", name)
    rows = []
    for s in sorted(os.listdir(d), key=float):
        for line in open(os.path.join(d, s, file)):
            if line.startswith("#") or not line.strip():
                continue
            rows.append([float(v) for v in line.replace("(", " ").replace(")", " ").split()])
    return np.array(rows)


E = read("energy", "energy.dat")
G = read("waveGauges", "elevation.dat")
F = read_vectors("downstreamWall", "force.dat")

fig, ax = plt.subplots(3, 1, figsize=(7, 10), sharex=True)
T = E[:, 0]*Tscale
scale = E[0, 3] if abs(E[0, 3]) > 0 else 1
Etot0 = E[0, 4]
# energies per unit depth, over the initial potential energy available (m g a/2 ~ rho0 g a^2 (2a)^2/2 ...)
ref = rho0*g*(2*a)*a*(2*a)/2       # potential energy of the column about the floor [J/m]
for k, lab in [(1, "kinetic"), (2, "potential (from the start)"), (3, "internal"), (5, "dissipated")]:
    ax[0].plot(T, E[:, k]/ref, label=lab)
ax[0].plot(T, (E[:, 4] - Etot0)/ref, "k--", label="total - total(0)")
ax[0].set_ylabel("energy / (rho0 g H^2 a / 2)")
ax[0].legend(fontsize=8)
ax[0].grid(alpha=0.3)
ax[0].set_title("damBreak2D: function objects")

TG = G[:, 0]*Tscale
labels = ["x = a/2", "x = 2a", "x = 3a", "x = 4a - dx"]
for k in range(1, G.shape[1]):
    ax[1].plot(TG, G[:, k]/a, label=labels[k - 1] if k - 1 < len(labels) else "gauge %d" % (k - 1))
ax[1].set_ylabel("surface height / a")
ax[1].legend(fontsize=7)
ax[1].grid(alpha=0.3)

TF = F[:, 0]*Tscale
ax[2].plot(TF, F[:, 1]/(rho0*g*a**2), label="F_x total")
ax[2].plot(TF, F[:, 4]/(rho0*g*a**2), label="F_x pressure")
ax[2].set_ylabel("force on the downstream wall / (rho0 g a^2)")
ax[2].set_xlabel("T = t sqrt(2g/a)")
ax[2].legend(fontsize=8)
ax[2].grid(alpha=0.3)
fig.tight_layout()
out = os.path.join(case, "validation", "histories.png")
fig.savefig(out, dpi=110)
print("energy: kinetic max %.3g, final total - initial = %.3g of the column's potential energy"
      % (E[:, 1].max()/ref, (E[-1, 4] - Etot0)/ref))
print("wrote", out)
