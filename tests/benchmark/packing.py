#!/usr/bin/python3
# This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).
"""Wall-clock benchmark of sphPacking (issue 6: 100,000 particles in 2D in
under 5 minutes on 2 cores).  Not a timed test: run it by hand.

The case: a 2D square tank of side L = 1 m (walls 4 dx thick) full of water
around a cylinder of radius 0.15 m, Wendland C2 with h = 2 dx, the default
packing controls.  dx is chosen for about N fluid particles.

usage: tests/benchmark/packing.py [--fluid 100000] [--threads 2] [--out DIR]
Writes DIR/packing.csv (default tests/results/benchmark): fluid and total
particle counts, iterations, the time of the packing loop and of the whole
utility, and the fluid Gamma statistics before and after.
"""
import argparse
import math
import os
import re
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "cases", "lib"))
from sphcase import Case, ROOT  # noqa: E402

ap = argparse.ArgumentParser()
ap.add_argument("--fluid", type=int, default=100000)
ap.add_argument("--threads", type=int, default=2)
ap.add_argument("--out", default=os.path.join(ROOT, "tests", "results", "benchmark"))
args = ap.parse_args()

R = 0.15
dx = math.sqrt((1.0 - math.pi * R * R) / args.fluid)
case = Case("benchmark_packing")
case.write("system/controlDict", "dictionary",
           {"application": "sphFoam", "startTime": 0, "endTime": 1, "deltaT": 1e-4,
            "writeControl": "timeStep", "writeInterval": 1, "writeFormat": "binary"})
case.write("constant/sphProperties", "dictionary",
           {"dimension": 2, "dx": dx, "cloudName": "particles",
            "kernel": {"type": "wendlandC2", "hdx": 2.0},
            "fluid": {"rho0": 1000.0, "equationOfState": {"type": "tait", "gamma": 7, "c0": 20}}})
t = 4 * dx
cyl = "{ type cylinder; centre (0.5 0.5 0); radius %g; }" % R
case.write("system/sphPackingDict", "dictionary", None, raw=(
    "regions\n{\n"
    "    tank { type wall; shape { type difference; from { type box; min (%g %g 0); max (%g %g 0); }"
    " subtract { inner { type box; min (0 0 0); max (1 1 0); } } } }\n"
    "    body { type wall; shape %s; }\n"
    "    water { type fluid; shape { type difference; from { type box; min (0 0 0); max (1 1 0); }"
    " subtract { body %s } } }\n}\npacking { logInterval 100; }\n" % (-t, -t, 1 + t, 1 + t, cyl, cyl)))

env = dict(os.environ, OMP_NUM_THREADS=str(args.threads))
t0 = time.time()
with open(os.path.join(case.path, "log.sphPacking"), "w") as f:
    rc = subprocess.run(["sphPacking", "-case", case.path], stdout=f, stderr=subprocess.STDOUT, env=env).returncode
wall = time.time() - t0
log = open(os.path.join(case.path, "log.sphPacking")).read()
if rc != 0:
    print(log[-2000:])
    sys.exit("sphPacking failed (exit %d)" % rc)

nf = int(re.search(r"Region water: (\d+) fluid", log).group(1))
ntot = int(re.search(r"Wrote (\d+) particles", log).group(1))
its = re.search(r"(Converged in|Stopped at the iteration limit) (\d+)", log).group(2)
tpack = float(re.search(r"Packing time ([0-9.eE+-]+) s", log).group(1))
rows = {}
for line in open(os.path.join(case.path, "postProcessing", "sphPacking", "metrics.dat")):
    w = line.split()
    if len(w) == 7 and w[1] == "fluid":
        rows[w[0]] = w[2:]
os.makedirs(args.out, exist_ok=True)
csv = os.path.join(args.out, "packing.csv")
with open(csv, "w") as f:
    f.write("threads,dx,nFluid,nTotal,iterations,packingTime_s,wallTime_s,"
            "latticeGammaStd,latticeGammaMin,latticeGammaMax,packedGammaStd,packedGammaMin,packedGammaMax\n")
    f.write("%d,%.6g,%d,%d,%s,%.2f,%.2f,%s,%s,%s,%s,%s,%s\n" % (
        args.threads, dx, nf, ntot, its, tpack, wall,
        rows["lattice"][2], rows["lattice"][3], rows["lattice"][4],
        rows["packed"][2], rows["packed"][3], rows["packed"][4]))
print(open(csv).read())
print("%d fluid particles (%d in all), %s iterations: packing %.1f s, sphPacking %.1f s (%s the 5 min target)"
      % (nf, ntot, its, tpack, wall, "within" if wall < 300 else "OVER"))
