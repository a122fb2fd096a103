# This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).
"""SPH function objects (sphProbes, sphWaveGauges, sphForces, sphEnergy) run
by sphFoam through Time's functionObjectList, checked on properties:

1. hydrostatic tank at rest (the tank of hydrostaticTank: W = 1, H = 0.5,
   H/dx = 25, hdx 2, Adami walls; hydrostatic initial density, no gravity
   ramp), 0.2 s:
     - probes on the centre line: p within 2 % of rho0 g H of rho0 g (H - y);
     - wave gauges at x = W/4, W/2, 3W/4 read the surface H within dx/2;
     - sphForces on the bottom wall: -F_y within 2 % of the fluid weight
       rho0 g H W (per unit depth), F_x small;
     - sphEnergy: kinetic energy below 1e-4 of the potential energy scale
       M g H/2;
     - writeControl honoured: the gauges (adjustableRunTime 0.05) write at
       0, 0.05, ..., 0.2 exactly, the forces every 10 steps, the probes
       (runTime 0.02) 11 rows, the energy (default: every step) every step;
2. free patch (no walls, no gravity, no viscosity, no density diffusion),
   rotating and translating, kickDriftKick with a fixed step, 400 steps:
   kinetic + internal energy (sphEnergy 'total') constant to 1e-3 of its
   start value, and to 1e-2 of the energy exchanged (the largest internal
   energy, about Ma^2 = 1e-3 of the total): a wrong internal energy fails;
3. -noFunctionObjects: no postProcessing directory;
4. the former 'probes' entry of sphProperties: a FatalIOError that names
   the sphProbes function object.
"""
import os, sys, shutil, re
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "lib"))
from sphcase import Case, Checks, np

c = Checks()


def read_rows(path):
    """Rows of an OpenFOAM function-object text file: '#' lines skipped,
    vectors '(x y z)' flattened."""
    rows = []
    with open(path) as f:
        for line in f:
            s = line.strip()
            if not s or s.startswith("#"):
                continue
            rows.append([float(v) for v in s.replace("(", " ").replace(")", " ").split()])
    return np.array(rows)


# ---------------------------------------------------------------------------
# 1. Hydrostatic tank

W, H, g, rho0 = 1.0, 0.5, 9.81, 1000.0
n = 25
dx = H/n
hdx = 2.0
L = max(3, int(np.ceil(2*hdx)))*dx
tEnd = 0.2
yProbe = [0.05, 0.1, 0.2, 0.3, 0.4]
xGauge = [0.25*W, 0.5*W, 0.75*W]

tank = {
    "dimension": 2, "dx": dx, "logInterval": 1000,
    "kernel": {"type": "wendlandC2", "hdx": hdx},
    "fluid": {"rho0": rho0, "equationOfState": {"type": "tait", "c0": 35.0},
              "viscosity": {"type": "artificial", "alpha": 0.02}},
    "densityDiffusion": {"type": "antuono", "delta": 0.1},
    "walls": {"type": "adami", "slip": "noSlip"},
    "timeScheme": {"type": "kickDriftKick"}}
tankParticles = {
    "hydrostatic": True,
    "regions": {"tank": {"type": "wall", "min": (-L, -L, 0), "max": (W + L, H + 0.5, 0),
                         "holes": [{"min": (0, 0, 0), "max": (W, 10, 0)}]},
                "water": {"type": "fluid", "min": (0, 0, 0), "max": (W, H, 0)}}}
functions = (
    "functions\n{\n"
    "    probes\n    {\n        type sphProbes;\n        libs (SPH);\n        fields (p rho U);\n"
    "        points (%s);\n        writeControl runTime;\n        writeInterval 0.02;\n    }\n"
    "    gauges\n    {\n        type sphWaveGauges;\n        libs (SPH);\n"
    "        positions (%s);\n        direction (0 1 0);\n        range (0 %g);\n"
    "        writeControl adjustableRunTime;\n        writeInterval 0.05;\n    }\n"
    "    bottom\n    {\n        type sphForces;\n        libs (SPH);\n"
    "        min (%g %g 0);\n        max (%g 0 0);\n        CofR (%g 0 0);\n"
    "        writeControl timeStep;\n        writeInterval 10;\n        log no;\n    }\n"
    "    energy\n    {\n        type sphEnergy;\n        libs (SPH);\n        log no;\n    }\n"
    "}\n" % (" ".join("(%g %g 0)" % (W/2, y) for y in yProbe),
             " ".join("(%g 0 0)" % x for x in xGauge), 2*H,
             -L, -L, W + L, W/2))

case = Case("functionObjects_tank")
case.setup({"endTime": tEnd, "writeInterval": tEnd, "maxCo": 0.25}, tank, tankParticles, g=(0, -g, 0))
with open(os.path.join(case.path, "system", "controlDict"), "a") as f:
    f.write(functions)
case.run("sphSetParticles")
case.run("sphFoam")
pp = os.path.join(case.path, "postProcessing")

# probes: postProcessing/probes/0/p, rows 'time p0 p1 ...'
P = read_rows(os.path.join(pp, "probes", "0", "p"))
p = P[-1, 1:]
exact = rho0*g*(H - np.array(yProbe))
err = np.abs(p - exact)/(rho0*g*H)
for y, pv, e in zip(yProbe, p, err):
    print("    probe y = %.2f: p = %9.2f, exact %9.2f (%.2f %% of rho0 g H)" % (y, pv, rho0*g*(H - y), 100*e))
c.check("probes: p within 2 % of rho0 g H of rho0 g (H - y)", err.max() < 0.02,
        "(max %.2f %% at t = %g)" % (100*err.max(), P[-1, 0]))
R = read_rows(os.path.join(pp, "probes", "0", "rho"))
U = read_rows(os.path.join(pp, "probes", "0", "U"))
c.check("probes: rho and U files (5 values, 5 vectors a row)",
        R.shape[1] == 6 and U.shape[1] == 16 and len(R) == len(P) == len(U))
c.check("probes: writeControl runTime 0.02 over 0.2 s: 11 rows (start included)",
        len(P) == 11, "(%d rows)" % len(P))

# wave gauges
G = read_rows(os.path.join(pp, "gauges", "0", "elevation.dat"))
eta = G[-1, 1:]
print("    gauges at x = %s: eta = %s (H = %g, dx = %g)" % (xGauge, eta, H, dx))
c.check("wave gauges read the surface H within dx/2", np.abs(eta - H).max() < dx/2,
        "(max |eta - H| = %.4f = %.2f dx)" % (np.abs(eta - H).max(), np.abs(eta - H).max()/dx))
tg = G[:, 0]
c.check("wave gauges: adjustableRunTime 0.05 hits 0, 0.05, ..., 0.2",
        len(tg) == 5 and np.abs(tg - 0.05*np.arange(5)).max() < 1e-9, "(times %s)" % tg)

# forces on the bottom wall
F = read_rows(os.path.join(pp, "bottom", "0", "force.dat"))
M = read_rows(os.path.join(pp, "bottom", "0", "moment.dat"))
weight = rho0*g*H*W
Fy = F[-1, 2]
c.check("sphForces: bottom wall carries the weight rho0 g H W within 2 %",
        abs(-Fy - weight) < 0.02*weight,
        "(F_y = %.2f N/m, weight %.2f N/m, %.2f %%)" % (Fy, weight, 100*(-Fy - weight)/weight))
c.check("sphForces: no net horizontal force, no moment about the centre (1 %)",
        abs(F[-1, 1]) < 0.01*weight and abs(M[-1, 3]) < 0.01*weight*W/2,
        "(F_x = %.3f N/m, M_z = %.3f N)" % (F[-1, 1], M[-1, 3]))
log = case.log()
nSteps = max(int(s) for s in re.findall(r"step (\d+)", log))
c.check("sphForces: writeControl timeStep 10: a row every 10 steps",
        len(F) == 1 + nSteps//10, "(%d rows, %d steps)" % (len(F), nSteps))

# energy: kinetic tiny
E = read_rows(os.path.join(pp, "energy", "0", "energy.dat"))
Mass = rho0*H*W
scale = Mass*g*H/2
kmax = E[:, 1].max()
c.check("sphEnergy: kinetic energy of the tank at rest below 1e-4 M g H/2",
        kmax < 1e-4*scale, "(max %.2e J/m = %.1e M g H/2)" % (kmax, kmax/scale))
c.check("sphEnergy: a row every step (default writeControl) and at the start",
        len(E) == nSteps + 1, "(%d rows, %d steps)" % (len(E), nSteps))

# ---------------------------------------------------------------------------
# 2. Free patch: K + I conserved

Lp, dxp, c0 = 1.0, 0.05, 17.0
h = 1.3*dxp
nPatch = 400
dt = 0.2*h/(c0 + 1.0)
patch = Case("functionObjects_patch")
patch.setup(
    {"endTime": nPatch*dt, "deltaT": dt, "adjustTimeStep": False,
     "writeControl": "timeStep", "writeInterval": nPatch},
    {"dimension": 2, "dx": dxp, "logInterval": 200,
     "kernel": {"type": "wendlandC2", "hdx": 1.3},
     "fluid": {"rho0": 1000, "equationOfState": {"type": "tait", "c0": c0},
               "viscosity": {"type": "none"}},
     "densityDiffusion": {"type": "none"},
     "timeScheme": {"type": "kickDriftKick"},
     "domain": {"min": (-5, -5, 0), "max": (5, 5, 0)}},
    {"regions": {"patch": {"type": "fluid", "min": (0, 0, 0), "max": (Lp, Lp, 0),
                           "velocity": {"type": "rotation", "omega": 2.0,
                                        "centre": (0.5, 0.5, 0), "U": (0.3, 0.1, 0)}}}})
with open(os.path.join(patch.path, "system", "controlDict"), "a") as f:
    f.write("functions\n{\n    energy\n    {\n        type sphEnergy;\n        libs (SPH);\n"
            "        writePrecision 12;\n        log no;\n    }\n}\n")
patch.run("sphSetParticles")
patch.run("sphFoam")
E = read_rows(os.path.join(patch.path, "postProcessing", "energy", "0", "energy.dat"))
K, I, T = E[:, 1], E[:, 3], E[:, 4]
drift = np.abs(T - T[0]).max()/T[0]
print("    patch: %d rows, K0 = %.4e, I max = %.4e, |E - E0|/E0 max = %.2e" % (len(E), K[0], I.max(), drift))
c.check("sphEnergy: kinetic + internal constant to 1e-3 (inviscid free patch, %d steps)" % nPatch,
        drift < 1e-3 and len(E) == nPatch + 1, "(%.2e)" % drift)
c.check("sphEnergy: kinetic + internal constant to 1e-2 of the energy exchanged",
        np.abs(T - T[0]).max() < 1e-2*I.max(), "(|E - E0| max / I max = %.2e)" % (np.abs(T - T[0]).max()/I.max()))

# ---------------------------------------------------------------------------
# 3. -noFunctionObjects

off = Case("functionObjects_off")
shutil.rmtree(off.path)
shutil.copytree(patch.path, off.path, ignore=shutil.ignore_patterns("postProcessing", "0.*", "log.*"))
off.run("sphFoam", "-noFunctionObjects")
c.check("-noFunctionObjects: no postProcessing written",
        not os.path.exists(os.path.join(off.path, "postProcessing")))

# ---------------------------------------------------------------------------
# 4. The former sphProperties 'probes' entry

old = Case("functionObjects_oldProbes")
shutil.rmtree(old.path)
shutil.copytree(patch.path, old.path, ignore=shutil.ignore_patterns("postProcessing", "0.*", "log.*"))
with open(os.path.join(old.path, "constant", "sphProperties"), "a") as f:
    f.write("probes\n{\n    fields (p);\n    points ((0.5 0.5 0));\n}\n")
rc = old.run("sphFoam", check=False)
msg = old.log()
c.check("old sphProperties 'probes': FatalIOError pointing to sphProbes",
        rc != 0 and "sphProbes" in msg and "no longer read" in msg)

c.finish()
