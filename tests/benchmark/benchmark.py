#!/usr/bin/python3
# This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).
"""Throughput and memory benchmark of sphFoam (issue: fast neighbour loops).

The configuration of the DualSPHysics reference run: a 2D dam break, Wendland
C2 with h = 1.414 dx, artificial viscosity alpha = 0.02, delta-SPH density
diffusion delta = 0.1 (Fourtakas et al. 2019, as DualSPHysics), walls (here Adami et al.),
fixed time step from CFL 0.2, no output.  For each particle count and thread
count it runs a fixed number of steps and reports fluid particle-steps per
second, ns per particle-step and peak memory per particle (resident set of the
run minus that of a 1-particle-column run, over the particle count).

usage: tests/benchmark/benchmark.py [--sizes 20000,80000] [--threads 1,2]
                                    [--steps 200] [--dim 2] [--repeat 3]
                                    [--switches] [--busy] [--out DIR]
                                    [--precision double|mixed]
Writes DIR/benchmark.csv and DIR/benchmark.md (default tests/results/benchmark).

--busy runs every configuration twice, on a quiet machine and with a
competing busy process (one single-threaded busy loop, started before the
run and stopped after it), and reports both, with the ratio of each thread
count's busy rate to the 1-thread busy rate: a 2-thread run on a machine
whose second core is taken must not be much slower than a 1-thread run.
SPH_BENCH_ENV="NAME=VALUE ..." adds environment entries to the runs (for
example GOMP_SPINCOUNT=0 to compare OpenMP wait policies).

--against DIR runs another build side by side (DIR holds its bin/sphFoam and
lib/libSPH.so, for example a copy of platforms/$WM_OPTIONS made from an
older commit): every run of this build is preceded by one of the other, and
the ratios of the best rates are printed and written to
against.md in the --out folder.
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
ap.add_argument("--sizes", default="20000,80000,320000,1280000")
ap.add_argument("--threads", default="1,2")
ap.add_argument("--steps", type=int, default=200)
ap.add_argument("--dim", type=int, default=2)
ap.add_argument("--hdx", type=float, default=1.414)
ap.add_argument("--diffusion", default="fourtakas",
                help="density diffusion model (DualSPHysics default: Fourtakas)")
ap.add_argument("--out", default=os.path.join(ROOT, "tests", "results", "benchmark"))
ap.add_argument("--repeat", type=int, default=3, help="runs per configuration, alternating (the best counts)")
ap.add_argument("--switches", action="store_true",
                help="cost of each switch: the configuration with one option changed at a time")
ap.add_argument("--busy", action="store_true",
                help="each run also with a competing busy process (both reported)")
ap.add_argument("--against", default="",
                help="another build's platforms directory (bin/, lib/), run alternately with this one")
ap.add_argument("--precision", default="double", choices=["double", "mixed"],
                help="this build's pairPrecision (mixed: the pair arithmetic in single precision; needs a build with "
                     "./Allwmake --mixed-precision); an --against "
                     "build runs without the entry (its default, double)")
ap.add_argument("--adapt-threads", default="yes", choices=["yes", "no"],
                help="sphProperties adaptThreads (the thread count follows the cores obtained)")
args = ap.parse_args()

# One option changed at a time from the reference configuration (--switches)
SWITCHES = [
    ("reference (fourtakas, artificial viscosity)", {}),
    ("densityDiffusion none", {"densityDiffusion": {"type": "none"}}),
    ("densityDiffusion molteniColagrossi", {"densityDiffusion": {"type": "molteniColagrossi", "delta": 0.1}}),
    ("densityDiffusion antuono", {"densityDiffusion": {"type": "antuono", "delta": 0.1}}),
    ("densityDiffusion fourtakas + surfaceFade",
     {"densityDiffusion": {"type": "fourtakas", "delta": 0.1, "surfaceFade": (0.95, 0.99)}}),
    ("viscosity laminar", {"fluid": "laminar"}),
    ("viscosity monaghanCleary", {"fluid": "monaghanCleary"}),
    ("viscosity laminar normalise", {"fluid": ("laminar", {"normalise": True})}),
    ("shifting fickian", {"shifting": {"type": "fickian", "A": 2}}),
    ("shifting deltaPlus", {"shifting": {"type": "deltaPlus"}}),
    ("shifting fickian consistent", {"shifting": {"type": "fickian", "A": 2, "consistent": True}}),
    ("shifting transportVelocity", {"shifting": {"type": "transportVelocity"}}),
    ("densityEquation summation (diffusion none)",
     {"densityEquation": "summation", "densityDiffusion": {"type": "none"}}),
    ("internal flows: summation + transportVelocity",
     {"densityEquation": "summation", "densityDiffusion": {"type": "none"},
      "shifting": {"type": "transportVelocity"}}),
    ("tensileInstabilityControl", {"tensileInstabilityControl": True}),
    ("deltaPlus + TIC", {"shifting": {"type": "deltaPlus"}, "tensileInstabilityControl": True}),
    ("kernelCorrection continuity + momentum", {"kernelCorrection": {"continuity": True, "momentum": True}}),
    ("pressureGradient difference", {"pressureGradient": "difference"}),
    ("pressureGradient difference + kernelCorrection",
     {"pressureGradient": "difference", "kernelCorrection": {"continuity": True, "momentum": True}}),
    ("walls dynamic (DBC)", {"walls": {"type": "dynamic"}}),
    ("timeScheme predictorCorrector", {"timeScheme": {"type": "predictorCorrector"}}),
]
os.makedirs(args.out, exist_ok=True)


def make_case(nFluid, dim, changes=None, tag=""):
    """Dam-break column (width a, height 2a; depth a in 3D) in a 4a tank."""
    per = nFluid/2.0 if dim == 2 else nFluid/2.0
    n = int(round(math.sqrt(per))) if dim == 2 else int(round((nFluid/2.0)**(1/3)))
    a = 1.0
    dx = a/n
    nl = int(math.ceil(2*args.hdx))
    L = nl*dx
    c0 = 10*math.sqrt(2*9.81*2*a)
    h = args.hdx*dx
    dt = 0.2*h/c0
    z0, z1 = (0, 0) if dim == 2 else (0, a)
    case = Case("benchmark_%dD_%d%s" % (dim, nFluid, tag))
    sph = {"dimension": dim, "dx": dx, "logInterval": max(args.steps//4, 1),
         "kernel": {"type": "wendlandC2", "hdx": args.hdx},
         "fluid": {"rho0": 1000, "equationOfState": {"type": "tait", "c0": c0},
                   "viscosity": {"type": "artificial", "alpha": 0.02}},
         "densityDiffusion": {"type": args.diffusion, "delta": 0.1},
         "walls": {"type": "adami", "slip": "freeSlip"},
         "timeScheme": {"type": "kickDriftKick"},
         "adaptThreads": args.adapt_threads == "yes"}
    for k, v in (changes or {}).items():
        if k == "fluid":
            # a viscosity type, or (type, its other entries)
            t, extra = (v, {}) if isinstance(v, str) else v
            sph["fluid"]["viscosity"] = dict({"type": t, "nu": 1e-6}, **extra)
        else:
            sph[k] = v
    case.setup(
        {"endTime": args.steps*dt, "deltaT": dt, "adjustTimeStep": False,
         "writeControl": "timeStep", "writeInterval": 10*args.steps + 1},
        sph,
        {"hydrostatic": True,
         "regions": {"tank": {"type": "wall", "min": (-L, -L, z0 - (L if dim == 3 else 0)),
                              "max": (4*a + L, 3*a, z1 + (L if dim == 3 else 0)),
                              "holes": [{"min": (0, 0, z0), "max": (4*a, 10, z1 if dim == 3 else 0)}]},
                     "column": {"type": "fluid", "min": (0, 0, z0), "max": (a, 2*a, z1)}}},
        g=(0, -9.81, 0))
    return case


def run(case, threads, busy=False, build=""):
    env = dict(os.environ, OMP_NUM_THREADS=str(threads))
    # This build in --precision, an older one (which may not know the
    # entry) without it
    props = os.path.join(case.path, "constant", "sphProperties")
    if build or args.precision == "double":
        subprocess.run(["foamDictionary", "-precision", "17", props, "-entry", "pairPrecision", "-remove"],
                       stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    else:
        subprocess.run(["foamDictionary", "-precision", "17", props, "-entry", "pairPrecision", "-set", args.precision],
                       check=True, stdout=subprocess.DEVNULL)
    exe = "sphFoam"
    if build:
        exe = os.path.join(build, "bin", "sphFoam")
        env["LD_LIBRARY_PATH"] = os.path.join(build, "lib") + ":" + env.get("LD_LIBRARY_PATH", "")
    for kv in os.environ.get("SPH_BENCH_ENV", "").split():
        k, v = kv.split("=", 1)
        env[k] = v
    log = os.path.join(case.path, "log.sphFoam.%dt%s%s" % (threads, ".busy" if busy else "", ".against" if build else ""))
    # The competitor: one busy loop on its own, as another user's job
    hog = subprocess.Popen([sys.executable, "-c", "while True: pass"]) if busy else None
    try:
        t0 = time.time()
        with open(log, "w") as f:
            proc = subprocess.Popen([exe, "-case", case.path], stdout=f, stderr=subprocess.STDOUT, env=env)
            _, status, usage = os.wait4(proc.pid, 0)
        wall = time.time() - t0
    finally:
        if hog:
            hog.kill()
            hog.wait()
    text = open(log).read()
    if status != 0:
        print(text[-2000:])
        raise SystemExit("sphFoam failed")
    rates = [float(x) for x in re.findall(r"  ([0-9.e+]+) particle-steps/s", text)]
    rss = usage.ru_maxrss*1024
    nf = int(re.search(r"particles \((\d+) fluid", text).group(1))
    ntot = int(re.search(r"SPH system: \dD, (\d+) particles", text).group(1))
    # the first interval includes warm-up; take the mean of the others
    rate = sum(rates[1:])/len(rates[1:]) if len(rates) > 1 else rates[0]
    return rate, rss, nf, ntot, wall


if args.switches:
    n = int(args.sizes.split(",")[0])
    th = int(args.threads.split(",")[0])
    cases = []
    for k, (name, changes) in enumerate(SWITCHES):
        case = make_case(n, args.dim, changes, "_switch%d" % k)
        case.run("sphSetParticles")
        cases.append(case)
    # Round robin over the configurations, --repeat times, the best run of
    # each counting: the machine's noise only slows a run down, and comes
    # in spells that a round robin spreads over all configurations
    best = [0.0]*len(cases)
    for r in range(args.repeat):
        for k, case in enumerate(cases):
            best[k] = max(best[k], run(case, th)[0])
    out = []
    for k, (name, changes) in enumerate(SWITCHES):
        out.append((name, 1e9/best[k]))
        print("%-45s %7.1f ns/particle-step  (%+.0f %%)" % (name, out[-1][1], 100*(out[-1][1]/out[0][1] - 1)))
    sys.stdout.flush()
    with open(os.path.join(args.out, "switches.md"), "w") as f:
        f.write("%dD dam break, %d fluid particles, %d thread(s), %d steps, best of %d runs\n\n"
                % (args.dim, n, th, args.steps, args.repeat))
        f.write("| configuration | ns/particle-step | vs reference |\n|---|---|---|\n")
        for name, ns in out:
            f.write("| %s | %.1f | %+.0f %% |\n" % (name, ns, 100*(ns/out[0][1] - 1)))
    print("wrote", os.path.join(args.out, "switches.md"))
    sys.exit(0)

rows = []
against = []
baseline = {}
for dim in [args.dim]:
    tiny = make_case(200, dim)
    tiny.run("sphSetParticles")
    _, base_rss, _, _, _ = run(tiny, 1)
    for n in [int(s) for s in args.sizes.split(",")]:
        case = make_case(n, dim)
        case.run("sphSetParticles")
        # --repeat runs alternating over the thread counts, the fastest
        # counting (host noise only ever slows a run down)
        threads = [int(t) for t in args.threads.split(",")]
        modes = [False, True] if args.busy else [False]
        best = {}
        other = {}
        for r in range(args.repeat):
            for busy in modes:
                for th in threads:
                    if args.against:
                        res = run(case, th, busy, args.against)
                        if (th, busy) not in other or res[0] > other[th, busy][0]:
                            other[th, busy] = res
                    res = run(case, th, busy)
                    if (th, busy) not in best or res[0] > best[th, busy][0]:
                        best[th, busy] = res
        for busy in modes:
            for th in threads:
                rate, rss, nf, ntot, wall = best[th, busy]
                bpp = (rss - base_rss)/ntot
                rows.append((dim, nf, ntot, th, rate, 1e9/rate, bpp, wall, busy))
                print("%dD  fluid %8d  total %8d  threads %d  %.3e particle-steps/s  %6.1f ns/particle-step"
                      "  %5.0f bytes/particle  (%.1f s)%s" % (rows[-1][:8] + (" with a busy process" if busy else "",)))
                if args.against:
                    o = other[th, busy][0]
                    against.append((dim, nf, th, busy, o, rate, rate/o))
                    print("    against %s: %.3e particle-steps/s, this build %.2f times that"
                          % (args.against, o, rate/o))
                if busy and th != threads[0] and (threads[0], True) in best:
                    print("    %d threads against %d with the busy process: %.2f"
                          % (th, threads[0], rate/best[threads[0], True][0]))
                sys.stdout.flush()

with open(os.path.join(args.out, "benchmark.csv"), "w") as f:
    f.write("dim,fluid,total,threads,particle_steps_per_s,ns_per_particle_step,bytes_per_particle,wall_s,busy\n")
    for r in rows:
        f.write("%d,%d,%d,%d,%.6g,%.4g,%.1f,%.2f,%d\n" % r)
with open(os.path.join(args.out, "benchmark.md"), "w") as f:
    f.write("| dim | fluid particles | all particles | threads | particle-steps/s | ns/particle-step | bytes/particle |"
            + (" machine |\n" if args.busy else "\n"))
    f.write("|---|---|---|---|---|---|---|" + ("---|\n" if args.busy else "\n"))
    for r in rows:
        f.write("| %dD | %d | %d | %d | %.3g | %.1f | %.0f |" % r[:7]
                + ((" busy process |\n" if r[8] else " quiet |\n") if args.busy else "\n"))
print("wrote", os.path.join(args.out, "benchmark.md"))
if args.against:
    with open(os.path.join(args.out, "against.md"), "w") as f:
        f.write("Side by side with %s (alternating runs, best of %d)\n\n" % (args.against, args.repeat))
        f.write("| dim | fluid particles | threads | machine | other build | this build | ratio |\n"
                "|---|---|---|---|---|---|---|\n")
        for dim, nf, th, busy, o, rate, ratio in against:
            f.write("| %dD | %d | %d | %s | %.3g | %.3g | %.2f |\n"
                    % (dim, nf, th, "busy process" if busy else "quiet", o, rate, ratio))
    print("wrote", os.path.join(args.out, "against.md"))
