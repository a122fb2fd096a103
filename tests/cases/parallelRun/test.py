# This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).
"""mpirun -np N sphFoam -parallel against the serial run (one thread each):

  - equivalence after about 200 steps, on 2 and 3 ranks (SPH_PARALLEL_RANKS
    to change, e.g. "2 3 4"): the damBreak2D tutorial (Adami walls, Antuono
    diffusion), a channel periodic in x (Poiseuille flow, laminar viscosity;
    the fluid crosses the periodic plane) and a 3D dam break in a box: the same
    particles by id, positions and U, rho, p within 1e-10 of the field's
    largest magnitude, the mass exact; the dam break's function objects
    (energy, wave gauges, the force on a wall) within 1e-10 of the serial
    files' largest value, and with writeVTK its VTK files (one .vtp per
    write, gathered by the master) as sphToVTK -decomposed writes them; a
    periodic Taylor-Green vortex with fickian
    shifting over 40 steps (its serial run is chaotic: round-off grows
    tenfold every 10 steps);
  - hybrid: the dam break on 2 ranks of 2 threads;
  - the halo lists: the channel on 2 ranks with a skin of 3.5 steps' moves
    (decomposeParDict skin), which migrates and makes the lists at every
    step, against every third step with the default dx/2: both the serial
    run's particles;
  - restart on another number of ranks: the dam break stopped at T/2 on 2
    ranks, reconstructed, decomposed for 3 and run on to T: the particles at T
    as the uninterrupted serial run's (same tolerance);
  - load balancing: the small dam break on 2 ranks split along x, whose
    surge carries the fluid to the right: with balanceThreshold 0.05 the run
    decomposes again (logged), and the largest rank stays within 15 % of the
    mean at every log line;
  - bad input, each refused before anything is written: numberOfSubdomains
    unlike the number of ranks, fewer processor directories than ranks, a
    missing processor directory, a damaged processor cloud, skin 0, open
    boundaries (not in parallel runs yet)."""
import os
import sys
import shutil
import re
import filecmp
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "lib"))
from sphcase import Case, Checks, np, sphio  # noqa: E402
from smallDamBreak import small_dam_break  # noqa: E402
from openStream import open_stream  # noqa: E402
from parallelRun import (decompose_dict, run, mpirun, copy_case, parallel_copy, compare,  # noqa: E402
                         read_table)

TOL = 1e-10
RANKS = [int(k) for k in os.environ.get("SPH_PARALLEL_RANKS", "2 3").split()]
c = Checks()
os.environ["OMP_NUM_THREADS"] = "1"


def end_time(path):
    return max(sphio.times(path))[1]


def equivalence(label, serial, n, coeffs=None, method="hierarchical", periods=(None, None, None), vtk=False,
                tag="", threads=1, **extra):
    par = parallel_copy(serial.path, serial.path + "_np%d%s" % (n, tag), n, method, coeffs, **extra)
    if vtk:
        run(par, "foamDictionary", os.path.join(par, "system", "controlDict"), "-entry", "writeVTK", "-add", "yes")
    rc, out, _ = mpirun(par, n, threads=threads)
    tn = end_time(serial.path)
    rc2, out2 = run(par, "sphReconstruct", "-time", tn)
    if rc != 0 or rc2 != 0:
        c.check("%s on %d ranks: runs and reconstructs" % (label, n), False, (out + out2)[-1500:])
        return par, out
    same, rel, dxMax = compare(serial.path, tn, par, tn, periods=periods)
    steps = re.findall(r"Summary: (\d+) steps", out)
    worst = max(v for k, v in rel.items() if k != "mass") if same else float("nan")
    c.check("%s on %d ranks: the serial run's particles after %s steps (largest difference %.1e of the field's"
            " magnitude, %.1e m; the mass exact)" % (label, n, steps[0] if steps else "?", worst, dxMax),
            same and worst < TOL and rel["mass"] == 0 and ("on %d threads" % threads) in out,
            "" if same else "(the ids differ)")
    return par, out


# The damBreak2D tutorial, about 200 steps
db = Case("parallelDamBreak")
src = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "..", "tutorials", "damBreak2D")
copy_case(os.path.abspath(src), db.path, keep_times=())
for k in ("Allrun", "Allclean", "README.md", "validation"):
    p = os.path.join(db.path, k)
    shutil.rmtree(p) if os.path.isdir(p) else os.remove(p)
T = 0.0034
for entry, value in (("endTime", T), ("writeInterval", T/2), ("writePrecision", 17)):
    run(db.path, "foamDictionary", os.path.join(db.path, "system", "controlDict"), "-entry", entry, "-set", repr(value))
db.run("sphSetParticles")
db.run("sphFoam")
tEnd = end_time(db.path)
for n in RANKS:
    par, _ = equivalence("damBreak2D", db, n, vtk=(n == RANKS[0]))
    if n == RANKS[0]:
        # The run's VTK (writeVTK yes): one file per time, as sphToVTK
        # -decomposed writes them
        rc, out = run(par, "sphToVTK", "-decomposed", "-name", "VTKdecomposed")
        d1 = os.path.join(par, "VTK", "lagrangian", "particles")
        d2 = os.path.join(par, "VTKdecomposed", "lagrangian", "particles")
        vtps = sorted(f for f in os.listdir(d1) if f.endswith(".vtp")) if os.path.isdir(d1) else []
        ok = rc == 0 and len(vtps) == 2 and all(filecmp.cmp(os.path.join(d1, f), os.path.join(d2, f), shallow=False)
                                                for f in vtps)
        series = open(os.path.join(d1, "particles.vtp.series")).read() if vtps else ""
        ok = ok and all(f in series for f in vtps)
        c.check("damBreak2D on %d ranks, writeVTK yes: one .vtp per write (%s) listed in the .vtp.series, byte for"
                " byte those of sphToVTK -decomposed" % (n, ", ".join(vtps)), ok, out[-600:] if rc else "")
    worst = 0
    files = 0
    for fo in ("energy/0/energy.dat", "waveGauges/0/elevation.dat", "downstreamWall/0/force.dat"):
        a = read_table(os.path.join(db.path, "postProcessing", fo))
        b_file = os.path.join(par, "postProcessing", fo)
        if not os.path.isfile(b_file):
            worst = float("inf")
            continue
        b = read_table(b_file)
        files += 1
        worst = max(worst, np.abs(a - b).max()/max(np.abs(a).max(), 1e-300) if a.shape == b.shape else float("inf"))
    c.check("damBreak2D on %d ranks: the function objects' files as the serial run's (energy, wave gauges, force;"
            " largest difference %.1e of the file's largest value)" % (n, worst), files == 3 and worst < TOL)

# Hybrid: 2 ranks of 2 threads (the threads' sums in the serial run's
# order: the same particles)
equivalence("damBreak2D, 2 threads per rank,", db, 2, tag="_hybrid", threads=2)

# Restart: T/2 on 2 ranks, then on 3 ranks to T
rs = parallel_copy(db.path, db.path + "_restart", 2)
run(rs, "foamDictionary", os.path.join(rs, "system", "controlDict"), "-entry", "endTime", "-set", repr(T/2))
rc1, out1, _ = mpirun(rs, 2, log="log.sphFoam.2ranks")
half = [k for t, k in sphio.times(os.path.join(rs, "processor0")) if abs(t - T/2) < 1e-12]
ok = rc1 == 0 and len(half) == 1
if ok:
    rc2, out2 = run(rs, "sphReconstruct", "-time", half[0])
    decompose_dict(rs, 3, "hierarchical", {"n": (1, 3, 1), "order": "xyz"})
    rc3, out3 = run(rs, "sphDecompose", "-force", "-time", half[0])
    run(rs, "foamDictionary", os.path.join(rs, "system", "controlDict"), "-entry", "endTime", "-set", repr(T))
    rc4, out4, _ = mpirun(rs, 3, log="log.sphFoam.3ranks")
    rc5, out5 = run(rs, "sphReconstruct", "-time", tEnd)
    ok = rc2 == 0 and rc3 == 0 and rc4 == 0 and rc5 == 0 and "rates of the last step read" in out4
    detail = (out2 + out3 + out4 + out5)[-1500:]
else:
    detail = out1[-1500:]
if ok:
    same, rel, dxMax = compare(db.path, tEnd, rs, tEnd)
    worst = max(v for k, v in rel.items() if k != "mass") if same else float("nan")
    c.check("restart: stopped at T/2 on 2 ranks, on to T on 3 ranks: the serial run's particles at T (largest"
            " difference %.1e)" % worst, same and worst < TOL and rel["mass"] == 0)
else:
    c.check("restart: stopped at T/2 on 2 ranks, on to T on 3 ranks", False, detail)

# A periodic channel: Poiseuille flow driven by a body force between Adami
# walls, periodic in x (the fluid crosses the periodic plane), laminar
# viscosity
Lc, nc = 1.0, 20
dxc = Lc/nc
Lx = 40*dxc
ch = Case("parallelChannel")
ch.setup({"endTime": 0.45, "writeInterval": 0.45, "maxCo": 0.25},
         {"dimension": 2, "dx": dxc, "logInterval": 1000,
          "kernel": {"type": "wendlandC2", "hdx": 2.0},
          "fluid": {"rho0": 1.0, "equationOfState": {"type": "linear", "c0": 10.0, "Uref": 1.0,
                                                     "backgroundPressure": 10.0},
                    "viscosity": {"type": "laminar", "nu": 0.1}},
          "walls": {"type": "adami", "slip": "noSlip"},
          "timeScheme": {"type": "kickDriftKick"},
          "domain": {"min": (0, -0.5, 0), "max": (Lx, Lc + 0.5, 0), "periodic": ["x"]}},
         {"regions": {"plates": {"type": "wall", "min": (0, -4*dxc, 0), "max": (Lx, Lc + 4*dxc, 0),
                                 "holes": [{"min": (-1, 0, 0), "max": (Lx + 1, Lc, 0)}]},
                      "fluid": {"type": "fluid", "min": (0, 0, 0), "max": (Lx, Lc, 0),
                                "velocity": {"type": "expression", "U": "\"vector(4*y*(1 - y), 0, 0)\""}}}},
         g=(0.8, 0, 0))
ch.run("sphSetParticles")
ch.run("sphFoam")
passes = {}
for n in RANKS:
    passes[n] = equivalence("periodic channel", ch, n, {"n": (n, 1, 1), "order": "xyz"}, periods=(Lx, None, None))[1]
# The halo lists with a skin of about 3.5 steps' moves (the fastest
# particle moves about 2.3e-3 m per step): migrations and scans every step;
# with the default dx/2 every third step, the lists kept in between
skin = 0.008
_, small_log = equivalence("periodic channel, skin %g m" % skin, ch, 2, {"n": (2, 1, 1), "order": "xyz"},
                           periods=(Lx, None, None), tag="_skin", skin=skin)
if 2 not in passes:
    passes[2] = equivalence("periodic channel", ch, 2, {"n": (2, 1, 1), "order": "xyz"}, periods=(Lx, None, None))[1]
PASSES = r"(\d+) migration passes and (\d+) halo scans in (\d+) steps"


def counts(log):
    m = re.search(PASSES, log)
    return [int(k) for k in m.groups()] if m else [0, 0, 0]


small, default = counts(small_log), counts(passes[2])
c.check("periodic channel: the halo lists made again every step with a skin of %g m (%d migrations and %d scans in"
        " %d steps), kept for several steps with the default dx/2 (%d and %d)"
        % (skin, small[0], small[1], small[2], default[0], default[1]),
        small[2] > 100 and small[0] > 0.9*small[2] and 0 < default[0] < small[0]/2)


# A periodic Taylor-Green vortex with fickian shifting, over 40 steps: the
# lattice start with shifting is chaotic (the serial run itself, its
# background pressure changed by one part in 1e15, differs by 1e-4 after
# 170 steps), so the comparison is made before round-off has grown
L, ntg = 1.0, 30
tg = Case("parallelTaylorGreen")
tg.setup({"endTime": 0.06, "writeInterval": 0.06, "maxCo": 0.25},
         {"dimension": 2, "dx": L/ntg, "logInterval": 1000,
          "kernel": {"type": "wendlandC2", "hdx": 2.0},
          "fluid": {"rho0": 1.0, "equationOfState": {"type": "linear", "c0": 10.0, "Uref": 1.0,
                                                     "backgroundPressure": 1.0},
                    "viscosity": {"type": "laminar", "nu": 0.01}},
          "timeScheme": {"type": "kickDriftKick"},
          "shifting": {"type": "fickian", "A": 40},
          "domain": {"min": (0, 0, 0), "max": (L, L, 0), "periodic": ["x", "y"]}},
         {"regions": {"fluid": {"type": "fluid", "min": (0, 0, 0), "max": (L, L, 0),
                                "velocity": {"type": "taylorGreen", "U": 1.0, "L": L}}}})
tg.run("sphSetParticles")
tg.run("sphFoam")
for n in RANKS:
    equivalence("periodic Taylor-Green with shifting", tg, n,
                {"n": (n, 1, 1) if n != 4 else (2, 2, 1), "order": "xyz"}, periods=(L, L, None))

# A 3D dam break in a box
a, n3 = 0.1, 8
dx3 = a/n3
Lw = 3*dx3
box = Case("parallelBox3D")
box.setup({"endTime": 0.04, "writeInterval": 0.04, "maxCo": 0.25},
          {"dimension": 3, "dx": dx3, "logInterval": 1000,
           "kernel": {"type": "wendlandC2", "hdx": 1.3},
           "fluid": {"rho0": 1000, "equationOfState": {"type": "tait", "c0": 20},
                     "viscosity": {"type": "artificial", "alpha": 0.02}},
           "densityDiffusion": {"type": "fourtakas", "delta": 0.1},
           "walls": {"type": "adami", "slip": "noSlip"},
           "timeScheme": {"type": "kickDriftKick"}},
          {"hydrostatic": True,
           "regions": {"tank": {"type": "wall", "min": (-Lw, -Lw, -Lw), "max": (3*a + Lw, 2.5*a, a + Lw),
                                "holes": [{"min": (0, 0, 0), "max": (3*a, 1, a)}]},
                       "column": {"type": "fluid", "min": (0, 0, 0), "max": (a, 2*a, a)}}},
          g=(0, -9.81, 0))
box.run("sphSetParticles")
box.run("sphFoam")
for n in RANKS:
    equivalence("3D box", box, n, {"n": (n, 1, 1) if n != 4 else (2, 1, 2), "order": "xyz"})

# Load balancing: the surge carries the fluid across the split
lb = small_dam_break("parallelBalance", n=24, endTime=0.15, writeInterval=0.15,
                     sph_changes=lambda s: s.update(logInterval=50))
lb.run("sphSetParticles")
lbp = parallel_copy(lb.path, lb.path + "_np2", 2, "simple", {"n": (2, 1, 1)}, balanceThreshold=0.05)
rc, out, _ = mpirun(lbp, 2)
shares = [float(x) for x in re.findall(r"ranks 2: the largest holds (\S+) % more", out)]
balances = len(re.findall(r"Load balance at step", out))
c.check("load balancing: the surge's run decomposes again (balanceThreshold 0.05: %d times) and the largest rank"
        " stays within 15 %% of the mean at each of %d log lines (at most %+.1f %%)"
        % (balances, len(shares), max(shares) if shares else float("nan")),
        rc == 0 and balances >= 1 and len(shares) >= 10 and max(shares) < 15, out[-800:] if rc != 0 else "")

# Bad input: refused before anything is written
bad = parallel_copy(lb.path, lb.path + "_bad", 2, "simple", {"n": (2, 1, 1)})


def listing(path):
    return sorted(os.path.relpath(os.path.join(r, f), path) for r, _, fs in os.walk(path) for f in fs
                  if not f.startswith("log.") and f != ".sphFoam.lock")


def refused(name, n, expect, setup=None, undo=None):
    if setup:
        setup()
    before = listing(bad)
    rc, out, _ = mpirun(bad, n, log="log.sphFoam.bad")
    after = listing(bad)
    ok = rc != 0 and all(e in out for e in expect) and before == after
    c.check("bad input, %s: refused (%s), nothing written" % (name, ", ".join(expect)), ok,
            "" if ok else "(exit %d) %s" % (rc, out[-800:]))
    if undo:
        undo()


refused("numberOfSubdomains 3 on 2 ranks", 2, ["decomposeParDict", "specifies 3 processors"],
        lambda: decompose_dict(bad, 3, "simple", {"n": (3, 1, 1)}),
        lambda: decompose_dict(bad, 2, "simple", {"n": (2, 1, 1)}))
refused("3 ranks on 2 processor directories", 3, ["number of processor directories = 2"])
refused("skin 0", 2, ["Entry 'skin' must be a positive length", "decomposeParDict"],
        lambda: decompose_dict(bad, 2, "simple", {"n": (2, 1, 1)}, skin=0),
        lambda: decompose_dict(bad, 2, "simple", {"n": (2, 1, 1)}))
moved = os.path.join(bad, "processor1.away")
refused("processor1 missing", 2, ["has no processor directory", "processor1"],
        lambda: os.rename(os.path.join(bad, "processor1"), moved),
        lambda: os.rename(moved, os.path.join(bad, "processor1")))
rho = os.path.join(bad, "processor1", "0", "lagrangian", "particles", "rho")
saved = open(rho, "rb").read()
refused("a damaged processor cloud (rho cut short)", 2, ["rho"],
        lambda: open(rho, "wb").write(saved[:len(saved)//2]),
        lambda: open(rho, "wb").write(saved))
st = open_stream("parallelStream", {"nonReflecting": True, "lInf": 40}, endTime=0.05, writeInterval=0.05)
st.run("sphSetParticles")
decompose_dict(st.path, 2, "simple", {"n": (2, 1, 1)})
st.run("sphDecompose")
bad = st.path
refused("open boundaries", 2, ["does not have open boundaries", "openBoundaries"])
c.finish()
