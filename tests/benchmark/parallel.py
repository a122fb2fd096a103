#!/usr/bin/python3
# This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).
"""Parallel benchmark of sphFoam: ranks against threads, and the halos.

The benchmark's 2D dam break (benchmark.py's configuration: Wendland C2,
h = 1.414 dx, artificial viscosity, Fourtakas diffusion, Adami walls, fixed
time step, no output) of --size fluid particles is run

  - as 1 rank x 1 thread, 1 rank x 2 threads and 2 ranks x 1 thread
    (mpirun -np 2 sphFoam -parallel on the case decomposed by sphDecompose;
    also with the decomposeParDict entry wallWeight --wall-weight),
    --repeat times alternating, the best of each counting; reported: fluid
    particle-steps/s, the ratios, and for the parallel run the halo
    particles and bytes sent per step, the migrations and the wall time in
    the exchanges per step (from the run's "Parallel:" line);
  - with --halos "2,4,8,16": for each rank count (oversubscribed on this
    machine: only the counts are meant, not the speed) a few steps, and the
    halo particles and bytes per step and per rank;
  - with --balance N: the damBreak2D tutorial's full run on N ranks
    (oversubscribed), the largest rank's share over the mean at each log
    line and the re-decompositions.

usage: tests/benchmark/parallel.py [--size 320000] [--steps 100] [--repeat 3]
                                   [--halos 2,4,8,16 [--halo-dim 3] [--halo-size N]]
                                   [--balance 4] [--skip-speed] [--out DIR]
Writes DIR/parallel.md and DIR/parallel.csv (default tests/results/benchmark).
"""
import argparse
import math
import os
import re
import shutil
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "cases", "lib"))
from sphcase import Case, ROOT  # noqa: E402
from parallelRun import decompose_dict, run as run_app, copy_case  # noqa: E402

ap = argparse.ArgumentParser()
ap.add_argument("--size", type=int, default=320000)
ap.add_argument("--steps", type=int, default=100)
ap.add_argument("--repeat", type=int, default=3)
ap.add_argument("--halos", default="")
ap.add_argument("--halo-steps", type=int, default=10)
ap.add_argument("--halo-dim", type=int, default=2)
ap.add_argument("--halo-size", type=int, default=0, help="fluid particles of the halo runs (default --size)")
ap.add_argument("--balance", type=int, default=0)
ap.add_argument("--skip-speed", action="store_true")
ap.add_argument("--wall-weight", type=float, default=0.25,
                help="decomposeParDict wallWeight of the second 2-rank configuration")
ap.add_argument("--out", default=os.path.join(ROOT, "tests", "results", "benchmark"))
args = ap.parse_args()
os.makedirs(args.out, exist_ok=True)
HDX = 1.414


def make_case(nFluid, steps, tag="", dim=2):
    """benchmark.py's dam break: column a x 2a in a 4a tank (depth a in 3D),
    fixed dt"""
    n = int(round(math.sqrt(nFluid/2.0))) if dim == 2 else int(round((nFluid/2.0)**(1/3)))
    a = 1.0
    dx = a/n
    L = int(math.ceil(2*HDX))*dx
    c0 = 10*math.sqrt(2*9.81*2*a)
    dt = 0.2*HDX*dx/c0
    case = Case("parallelBench_%dD_%d%s" % (dim, nFluid, tag))
    z0, z1, zl = (0, 0, 0) if dim == 2 else (0, a, L)
    case.setup(
        {"endTime": steps*dt, "deltaT": dt, "adjustTimeStep": False,
         "writeControl": "timeStep", "writeInterval": 10*steps + 1},
        {"dimension": dim, "dx": dx, "logInterval": max(steps//4, 1),
         "kernel": {"type": "wendlandC2", "hdx": HDX},
         "fluid": {"rho0": 1000, "equationOfState": {"type": "tait", "c0": c0},
                   "viscosity": {"type": "artificial", "alpha": 0.02}},
         "densityDiffusion": {"type": "fourtakas", "delta": 0.1},
         "walls": {"type": "adami", "slip": "freeSlip"},
         "timeScheme": {"type": "kickDriftKick"},
         "adaptThreads": False},
        {"hydrostatic": True,
         "regions": {"tank": {"type": "wall", "min": (-L, -L, z0 - zl), "max": (4*a + L, 3*a, z1 + zl),
                              "holes": [{"min": (0, 0, z0), "max": (4*a, 10, z1)}]},
                     "column": {"type": "fluid", "min": (0, 0, z0), "max": (a, 2*a, z1)}}},
        g=(0, -9.81, 0))
    case.run("sphSetParticles")
    return case


def decomposed(case, ranks, dim3=False, tag="", **extra):
    """a copy of case decomposed for ranks (hierarchical, split along x)"""
    path = case.path + "_np%d%s" % (ranks, tag)
    copy_case(case.path, path)
    n = {2: (2, 1, 1), 4: (2, 2, 1), 8: (4, 2, 1), 16: (4, 4, 1)}.get(ranks, (ranks, 1, 1))
    if dim3:
        n = {2: (2, 1, 1), 4: (2, 2, 1), 8: (2, 2, 2), 16: (4, 2, 2)}.get(ranks, (ranks, 1, 1))
    decompose_dict(path, ranks, "hierarchical", {"n": n, "order": "xyz"}, **extra)
    rc, out = run_app(path, "sphDecompose", "-force")
    if rc:
        raise SystemExit(out[-2000:])
    return path


PARALLEL = re.compile(r"Parallel: (\d+) ranks.*?per step over all ranks: (\S+) halo particles sent \((\S+) KiB\),"
                      r" (\S+) migrated; (\d+) migration passes and (\d+) halo scans in \d+ steps; exchanges (\S+)"
                      r" per step, (\S+) ms per step on the slowest rank")


def sph(path, ranks, threads, tag):
    env = dict(os.environ, OMP_NUM_THREADS=str(threads))
    cmd = ["sphFoam", "-case", path]
    if ranks > 1:
        cmd = ["mpirun", "--allow-run-as-root", "--oversubscribe", "-np", str(ranks)] + cmd + ["-parallel"]
    log = os.path.join(path, "log.sphFoam.%dr%dt%s" % (ranks, threads, tag))
    t0 = time.time()
    with open(log, "w") as f:
        rc = subprocess.run(cmd, stdout=f, stderr=subprocess.STDOUT, env=env).returncode
    wall = time.time() - t0
    text = open(log).read()
    if rc:
        print(text[-2000:])
        raise SystemExit("sphFoam failed (%s)" % log)
    rates = [float(x) for x in re.findall(r"  ([0-9.e+]+) particle-steps/s", text)]
    rate = sum(rates[1:])/len(rates[1:]) if len(rates) > 1 else rates[0]
    m = PARALLEL.search(text)
    par = None
    if m:
        par = {"sent": float(m.group(2)), "KiB": float(m.group(3)), "migrated": float(m.group(4)),
               "migrations": int(m.group(5)), "scans": int(m.group(6)),
               "exchanges": float(m.group(7)), "ms": float(m.group(8))}
    return rate, par, wall, text


rows = []
md = []
if not args.skip_speed:
    case = make_case(args.size, args.steps)
    par2 = decomposed(case, 2)
    par2w = decomposed(case, 2, tag="_w", wallWeight=args.wall_weight)
    nf = int(re.search(r"(\d+) fluid", open(os.path.join(case.path, "log.sphSetParticles")).read()).group(1)) \
        if os.path.isfile(os.path.join(case.path, "log.sphSetParticles")) else args.size
    configs = [("1 rank x 1 thread", case.path, 1, 1), ("1 rank x 2 threads", case.path, 1, 2),
               ("2 ranks x 1 thread", par2, 2, 1),
               ("2 ranks x 1 thread, wallWeight %g" % args.wall_weight, par2w, 2, 1)]
    best = {}
    for r in range(args.repeat):
        for name, path, ranks, threads in configs:
            res = sph(path, ranks, threads, ".%d" % r)
            print("  %-20s run %d: %.3e particle-steps/s (%.1f s)" % (name, r, res[0], res[2]))
            sys.stdout.flush()
            if name not in best or res[0] > best[name][0]:
                best[name] = res
    ref = best["1 rank x 1 thread"][0]
    md.append("2D dam break, %d fluid particles, %d steps, best of %d alternating runs\n" % (args.size, args.steps,
                                                                                          args.repeat))
    md.append("| configuration | particle-steps/s | ns/particle-step | against 1 x 1 |")
    md.append("|---|---|---|---|")
    for name, _, ranks, threads in configs:
        rate = best[name][0]
        md.append("| %s | %.3g | %.0f | %.2f |" % (name, rate, 1e9/rate*ranks*threads, rate/ref))
        rows.append(("speed", name, ranks, threads, rate, rate/ref))
    p = best["2 ranks x 1 thread"][1]
    for name, _, ranks, threads in configs[2:]:
        md.append("\n%s against 1 rank x 2 threads: %.2f" % (name, best[name][0]/best["1 rank x 2 threads"][0]))
    if p:
        md.append("Exchanges of the 2-rank run per step: %.0f halo particles sent (%.0f KiB), %.1f migrated"
                  " (%d migration passes and %d halo scans in %d steps), %.1f exchanges, %.2f ms on the slowest rank"
                  " (%.1f %% of its step)"
                  % (p["sent"], p["KiB"], p["migrated"], p["migrations"], p["scans"], args.steps, p["exchanges"],
                     p["ms"],
                     100*p["ms"]*1e-3*best["2 ranks x 1 thread"][0]/args.size))
    print("\n".join(md))
    sys.stdout.flush()

if args.halos:
    hs = args.halo_size or args.size
    case = make_case(hs, args.halo_steps, "_halos", args.halo_dim)
    md.append("\nHalos of the %dD %d-fluid-particle dam break at its start (%d steps; oversubscribed: counts only)\n"
              % (args.halo_dim, hs, args.halo_steps))
    md.append("| ranks | halo particles sent per step (all ranks) | per rank | KiB per step (all ranks) |"
              " exchanges per step |")
    md.append("|---|---|---|---|---|")
    for ranks in [int(k) for k in args.halos.split(",")]:
        path = decomposed(case, ranks, args.halo_dim == 3)
        rate, p, wall, _ = sph(path, ranks, 1, ".halos")
        md.append("| %d | %.0f | %.0f | %.0f | %.1f |" % (ranks, p["sent"], p["sent"]/ranks, p["KiB"], p["exchanges"]))
        rows.append(("halos", ranks, p["sent"], p["KiB"], p["exchanges"]))
        print(md[-1])
        sys.stdout.flush()
        shutil.rmtree(path)

if args.balance:
    src = os.path.join(ROOT, "tutorials", "damBreak2D")
    tut = Case("parallelBalance_damBreak2D")
    copy_case(src, tut.path, keep_times=())
    tut.run("sphSetParticles")
    path = decomposed(tut, args.balance)
    rate, p, wall, text = sph(path, args.balance, 1, ".balance")
    shares = [float(x) for x in re.findall(r"ranks \d+: the largest holds (\S+) % more", text)]
    nb = len(re.findall(r"Load balance at step", text))
    md.append("\ndamBreak2D tutorial (full run) on %d ranks: the largest rank's particles over the mean at %d log"
              " lines: at most %+.1f %%, mean %+.1f %%; %d re-decompositions (balanceThreshold default 0.1);"
              " %.0f s" % (args.balance, len(shares), max(shares), sum(shares)/len(shares), nb, wall))
    rows.append(("balance", args.balance, max(shares), nb))
    print(md[-1])

with open(os.path.join(args.out, "parallel.md"), "w") as f:
    f.write("\n".join(md) + "\n")
with open(os.path.join(args.out, "parallel.csv"), "w") as f:
    for r in rows:
        f.write(",".join(str(x) for x in r) + "\n")
print("wrote", os.path.join(args.out, "parallel.md"))
