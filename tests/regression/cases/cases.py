# This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).
"""The cases of tests/regression/compareBuilds: short sphFoam runs (a few tens
of steps, a few hundred to a couple of thousand particles) that together
select every model the solver offers.

Each case is a dictionary made by one of the builders below from a base
scene and a list of changes:

    name        the case name (--only NAME)
    covers      what it exercises (printed by --list)
    sph         constant/sphProperties as nested Python dicts
    control     system/controlDict entries
    particles   system/sphSetParticlesDict
    g           constant/g
    functions   raw text of the controlDict 'functions' dictionary, or None
    restart     None, or the endTime of a first run: the case is run to it,
                then endTime is set to control['endTime'] and sphFoam is run
                again (startFrom latestTime)

Base scenes:
    dam break   a column (16 x 32 particles, dx = 3.125 mm) in a 2D tank of
                Adami walls (4 layers, open top), hydrostatic density, plus a
                rotation of the column (omega 10 1/s) so that shear, the free
                surface and the walls all act from the first step; fixed
                deltaT 3e-5 s, 50 steps, written at steps 25 and 50
    taylorGreen periodic unit square, 24 x 24, linear EoS, laminar
                viscosity, written at steps 25 and 50
    channel     periodic in x, Adami walls above and below, body force
    dam break 3D, Taylor-Green 3D (periodic in x, y, z)
"""
import copy

DT = 3e-5
NSTEPS = 50


def _set(d, path, value):
    keys = path.split("/")
    for k in keys[:-1]:
        d = d.setdefault(k, {})
    if value is None:
        d.pop(keys[-1], None)
    else:
        d[keys[-1]] = value


def _control(nsteps=NSTEPS, dt=DT, **extra):
    c = {"application": "sphFoam", "startFrom": "latestTime", "startTime": 0,
         "stopAt": "endTime", "endTime": nsteps*dt, "deltaT": dt,
         "adjustTimeStep": False, "maxCo": 0.25,
         "writeControl": "timeStep", "writeInterval": nsteps//2,
         "writeFormat": "ascii", "writePrecision": 17, "writeCompression": "off",
         "timeFormat": "general", "timePrecision": 10, "runTimeModifiable": False}
    c.update(extra)
    return c


# ---------------------------------------------------------------------------
# 2D dam break

def dam_break(name, covers, changes=(), control=None, functions=None, restart=None,
              hdx=1.3, layers=4):
    a, n = 0.05, 16
    dx = a/n
    L = layers*dx
    sph = {"dimension": 2, "dx": dx, "logInterval": 10,
           "kernel": {"type": "wendlandC2", "hdx": hdx},
           "fluid": {"rho0": 1000, "equationOfState": {"type": "tait", "gamma": 7, "c0": 25},
                     "viscosity": {"type": "artificial", "alpha": 0.02}},
           "densityDiffusion": {"type": "antuono", "delta": 0.1},
           "walls": {"type": "adami", "slip": "noSlip"},
           "timeScheme": {"type": "kickDriftKick"},
           "shifting": {"type": "none"}}
    for path, value in changes:
        _set(sph, path, value)
    particles = {
        "hydrostatic": True,
        "regions": {
            "tank": {"type": "wall", "min": (-L, -L, 0), "max": (3*a + L, 2.5*a, 0),
                     "holes": [{"min": (0, 0, 0), "max": (3*a, 1, 0)}]},
            "column": {"type": "fluid", "min": (0, 0, 0), "max": (a, 2*a, 0),
                       "velocity": {"type": "rotation", "omega": 10, "centre": (a/2, a, 0)}}}}
    return {"name": name, "covers": covers, "sph": sph,
            "control": _control(**(control or {})), "particles": particles,
            "g": (0, -9.81, 0), "functions": functions, "restart": restart}


# ---------------------------------------------------------------------------
# 2D periodic Taylor-Green box

def taylor_green(name, covers, changes=(), control=None, functions=None, restart=None,
                 n=24, dim=2):
    L = 1.0
    dx = L/n
    sph = {"dimension": dim, "dx": dx, "logInterval": 10,
           "kernel": {"type": "wendlandC2", "hdx": 2.0 if dim == 2 else 1.5},
           "fluid": {"rho0": 1.0, "equationOfState": {"type": "linear", "c0": 10, "Uref": 1,
                                                      "backgroundPressure": 1.0},
                     "viscosity": {"type": "laminar", "nu": 0.01}},
           "densityDiffusion": {"type": "none"},
           "timeScheme": {"type": "kickDriftKick"},
           "shifting": {"type": "fickian", "A": 40},
           "domain": {"min": (0, 0, 0), "max": (L, L, L if dim == 3 else 0),
                      "periodic": ["x", "y", "z"] if dim == 3 else ["x", "y"]}}
    for path, value in changes:
        _set(sph, path, value)
    particles = {"regions": {"fluid": {"type": "fluid", "min": (0, 0, 0),
                                       "max": (L, L, L if dim == 3 else 0),
                                       "velocity": {"type": "taylorGreen", "U": 1, "L": L}}}}
    ctl = {"dt": 1e-3}
    ctl.update(control or {})
    return {"name": name, "covers": covers, "sph": sph, "control": _control(**ctl),
            "particles": particles, "g": (0, 0, 0), "functions": functions, "restart": restart}


# ---------------------------------------------------------------------------
# 2D periodic channel (Poiseuille start-up) between Adami walls

def channel(name, covers, changes=()):
    H, n = 0.1, 16
    dx = H/n
    Lx = 12*dx
    nl = 4
    sph = {"dimension": 2, "dx": dx, "logInterval": 10,
           "kernel": {"type": "wendlandC2", "hdx": 1.5},
           "fluid": {"rho0": 1000, "equationOfState": {"type": "linear", "c0": 5, "Uref": 0.5},
                     "viscosity": {"type": "laminar", "nu": 1e-3}},
           "densityDiffusion": {"type": "fourtakas", "delta": 0.1},
           "walls": {"type": "adami", "slip": "noSlip"},
           "timeScheme": {"type": "predictorCorrector"},
           "domain": {"min": (0, -0.05, 0), "max": (Lx, H + 0.05, 0), "periodic": ["x"]}}
    for path, value in changes:
        _set(sph, path, value)
    particles = {"regions": {
        "plates": {"type": "wall", "min": (0, -nl*dx, 0), "max": (Lx, H + nl*dx, 0),
                   "holes": [{"min": (-1, 0, 0), "max": (Lx + 1, H, 0)}]},
        "fluid": {"type": "fluid", "min": (0, 0, 0), "max": (Lx, H, 0),
                  "velocity": {"type": "uniform", "U": (0.2, 0, 0)}}}}
    return {"name": name, "covers": covers, "sph": sph,
            "control": _control(dt=2e-4), "particles": particles,
            "g": (2.0, 0, 0), "functions": None, "restart": None}


# ---------------------------------------------------------------------------
# 3D dam break

def dam_break_3d(name, covers, changes=(), functions=None):
    dx = 0.01
    nl = 3
    L = nl*dx
    Lx, Ly, Lz = 0.12, 0.06, 0.1
    sph = {"dimension": 3, "dx": dx, "logInterval": 10,
           "kernel": {"type": "wendlandC2", "hdx": 1.3},
           "fluid": {"rho0": 1000, "equationOfState": {"type": "tait", "c0": 15},
                     "viscosity": {"type": "artificial", "alpha": 0.05}},
           "densityDiffusion": {"type": "fourtakas", "delta": 0.1, "surfaceFade": (0.95, 0.99)},
           "walls": {"type": "adami", "slip": "freeSlip", "noTension": True},
           "timeScheme": {"type": "predictorCorrector"},
           "shifting": {"type": "deltaPlus"}}
    for path, value in changes:
        _set(sph, path, value)
    particles = {"hydrostatic": True, "regions": {
        "tank": {"type": "wall", "min": (-L, -L, -L), "max": (Lx + L, Ly + L, Lz),
                 "holes": [{"min": (0, 0, 0), "max": (Lx, Ly, 1)}]},
        "column": {"type": "fluid", "min": (0, 0, 0), "max": (0.05, Ly, 0.08),
                   "velocity": {"type": "uniform", "U": (0.3, 0, 0)}}}}
    return {"name": name, "covers": covers, "sph": sph,
            "control": _control(nsteps=30, dt=1e-4), "particles": particles,
            "g": (0, 0, -9.81), "functions": functions, "restart": None}


# ---------------------------------------------------------------------------
# Function objects of the dam break

FUNCTIONS_2D = """
    probes
    {
        type            sphProbes;
        libs            (SPH);
        fields          (p rho U);
        points          ((0.01 0.01 0) (0.025 0.05 0) (0.04 0.09 0) (0.12 0.01 0));
        writeControl    timeStep;
        writeInterval   5;
    }
    probesRunTime
    {
        type            sphProbes;
        libs            (SPH);
        fields          (p);
        points          ((0.02 0.02 0));
        writeControl    runTime;
        writeInterval   2e-4;
        writeAtStart    no;
        writePrecision  15;
    }
    waveGauges
    {
        type            sphWaveGauges;
        libs            (SPH);
        positions       ((0.01 0 0) (0.03 0 0) (0.049 0 0));
        range           (0 0.12);
        spacing         0.001;
        writeControl    timeStep;
        writeInterval   5;
    }
    waveGaugesThreshold
    {
        type            sphWaveGauges;
        libs            (SPH);
        positions       ((0.025 0 0));
        direction       (0 1 0);
        range           (0 0.12);
        threshold       0.7;
        writeControl    timeStep;
        writeInterval   10;
    }
    bottomForce
    {
        type            sphForces;
        libs            (SPH);
        min             (-0.0125 -0.0125 -1);
        max             (0.1625 0 1);
        CofR            (0.075 0 0);
        writeControl    timeStep;
        writeInterval   5;
    }
    leftWallForce
    {
        type            sphForces;
        libs            (SPH);
        min             (-0.0125 0 -1);
        max             (0 0.125 1);
        writeControl    timeStep;
        writeInterval   1;
        log             no;
    }
    energy
    {
        type            sphEnergy;
        libs            (SPH);
        writeControl    timeStep;
        writeInterval   1;
    }
"""

FUNCTIONS_3D = """
    probes
    {
        type            sphProbes;
        libs            (SPH);
        fields          (p U);
        points          ((0.02 0.03 0.02) (0.04 0.03 0.06));
        writeControl    timeStep;
        writeInterval   5;
    }
    waveGauges
    {
        type            sphWaveGauges;
        libs            (SPH);
        positions       ((0.02 0.03 0) (0.045 0.015 0));
        range           (0 0.1);
        writeControl    timeStep;
        writeInterval   5;
    }
    bottomForce
    {
        type            sphForces;
        libs            (SPH);
        min             (-0.03 -0.03 -0.03);
        max             (0.15 0.09 0);
        CofR            (0.06 0.03 0);
        writeControl    timeStep;
        writeInterval   5;
    }
    energy
    {
        type            sphEnergy;
        libs            (SPH);
        writeControl    timeStep;
        writeInterval   5;
    }
"""


def all_cases():
    C = []
    db, tg = dam_break, taylor_green
    C.append(db("dbBase", "tait, artificial viscosity, antuono, adami noSlip, kickDriftKick, wendlandC2, shifting none"))
    C.append(db("dbNoViscNoDiff", "viscosity none, densityDiffusion none",
                [("fluid/viscosity", {"type": "none"}), ("densityDiffusion", {"type": "none"})]))
    C.append(db("dbLaminarMolteni", "laminar viscosity, molteniColagrossi",
                [("fluid/viscosity", {"type": "laminar", "nu": 1e-4}),
                 ("densityDiffusion", {"type": "molteniColagrossi", "delta": 0.1})]))
    C.append(db("dbMolteniFade", "molteniColagrossi with surfaceFade",
                [("densityDiffusion", {"type": "molteniColagrossi", "delta": 0.1, "surfaceFade": (0.95, 0.99)})]))
    C.append(db("dbAntuonoFade", "antuono with surfaceFade",
                [("densityDiffusion", {"type": "antuono", "delta": 0.1, "surfaceFade": (0.9, 0.99)})]))
    C.append(db("dbFourtakas", "fourtakas (no fade)",
                [("densityDiffusion", {"type": "fourtakas", "delta": 0.15})]))
    C.append(db("dbFourtakasFade", "fourtakas with surfaceFade",
                [("densityDiffusion", {"type": "fourtakas", "delta": 0.1, "surfaceFade": (0.95, 0.99)})]))
    C.append(db("dbFreeSlipNoTension", "adami freeSlip + noTension",
                [("walls", {"type": "adami", "slip": "freeSlip", "noTension": True})]))
    C.append(db("dbNoSlipNoTensionLaminar", "adami noSlip + noTension, laminar viscosity (wall viscous term)",
                [("walls", {"type": "adami", "slip": "noSlip", "noTension": True}),
                 ("fluid/viscosity", {"type": "laminar", "nu": 1e-4})]))
    C.append(db("dbDynamicWalls", "dynamic walls, kickDriftKick",
                [("walls", {"type": "dynamic"})]))
    C.append(db("dbPredictorCorrector", "predictorCorrector (adami noSlip, antuono, artificial)",
                [("timeScheme/type", "predictorCorrector")]))
    C.append(db("dbPCDynamicLaminar", "predictorCorrector + dynamic walls + laminar + fourtakas",
                [("timeScheme/type", "predictorCorrector"), ("walls", {"type": "dynamic"}),
                 ("fluid/viscosity", {"type": "laminar", "nu": 1e-4}),
                 ("densityDiffusion", {"type": "fourtakas", "delta": 0.1})]))
    C.append(db("dbFickian", "fickian shifting (local velocity, explicit gammas)",
                [("shifting", {"type": "fickian", "A": 2, "velocity": "local", "maxShift": 0.05,
                               "gammaInterior": 0.9, "gammaSurface": 0.7})]))
    C.append(db("dbFickianMax", "fickian shifting (defaults, velocity max)",
                [("shifting", {"type": "fickian"})]))
    C.append(db("dbDeltaPlus", "deltaPlus shifting (defaults)",
                [("shifting", {"type": "deltaPlus"})]))
    C.append(db("dbDeltaPlusPC", "deltaPlus (local velocity, closePairRadius 0) + predictorCorrector",
                [("shifting", {"type": "deltaPlus", "A": 3, "R": 0.3, "velocity": "local",
                               "closePairRadius": 0}),
                 ("timeScheme/type", "predictorCorrector")]))
    C.append(db("dbMonaghanCleary", "monaghanCleary viscosity",
                [("fluid/viscosity", {"type": "monaghanCleary", "nu": 1e-4})]))
    C.append(db("dbMonaghanGingold", "monaghanGingold viscosity (linear and quadratic)",
                [("fluid/viscosity", {"type": "monaghanGingold", "alpha": 0.05, "beta": 0.1})]))
    C.append(db("dbTransportVelocity", "transportVelocity shifting (consistent: the shift's gradients)",
                [("shifting", {"type": "transportVelocity"})]))
    C.append(db("dbSummationDifference", "densityEquation summation, pressureGradient difference",
                [("densityEquation", "summation"), ("densityDiffusion", {"type": "none"}),
                 ("pressureGradient", "difference")]))
    C.append(db("dbKernelCorrContinuity", "kernelCorrection continuity",
                [("kernelCorrection", {"continuity": True, "momentum": False})]))
    C.append(db("dbKernelCorrMomentum", "kernelCorrection momentum",
                [("kernelCorrection", {"continuity": False, "momentum": True})]))
    C.append(db("dbKernelCorrBothPC", "kernelCorrection continuity + momentum, predictorCorrector",
                [("kernelCorrection", {"continuity": True, "momentum": True}),
                 ("timeScheme/type", "predictorCorrector")]))
    C.append(db("dbTensileControl", "tensileInstabilityControl (tait, backgroundPressure 0)",
                [("tensileInstabilityControl", True)]))
    C.append(db("dbWendlandC4", "kernel wendlandC4 (hdx 2)",
                [("kernel", {"type": "wendlandC4", "hdx": 2.0})]))
    C.append(db("dbCubicSpline", "kernel cubicSpline (hdx 1.3)",
                [("kernel", {"type": "cubicSpline", "hdx": 1.3})]))
    C.append(db("dbQuinticSpline", "kernel quinticSpline (hdx 1.3)",
                [("kernel", {"type": "quinticSpline", "hdx": 1.3})]))
    C.append(db("dbGaussian", "kernel gaussian (hdx 1.3)",
                [("kernel", {"type": "gaussian", "hdx": 1.3})]))
    C.append(db("dbLinearEosMa", "linear EoS from Ma/Uref/dpMax, backgroundPressure",
                [("fluid/equationOfState", {"type": "linear", "Ma": 0.05, "Uref": 1.0, "dpMax": 1500,
                                            "backgroundPressure": 100})]))
    C.append(db("dbTaitGamma", "tait with gamma 1 and backgroundPressure",
                [("fluid/equationOfState", {"type": "tait", "gamma": 1, "c0": 30, "backgroundPressure": 50})]))
    C.append(db("dbGravityRamp", "gravityRampTime (the run ends inside the ramp), maxDensityVariation",
                [("gravityRampTime", 0.003), ("maxDensityVariation", 0.3)]))
    C.append(db("dbAdjustDt", "adjustTimeStep yes (stableDeltaT, maxCo 0.3), writeControl adjustableRunTime",
                control={"adjustTimeStep": True, "maxCo": 0.3, "maxDeltaT": 1e-4,
                         "writeControl": "adjustableRunTime", "writeInterval": 1e-3, "endTime": 2e-3}))
    C.append(db("dbFunctionObjects", "sphProbes (timeStep, runTime), sphWaveGauges, sphForces, sphEnergy",
                functions=FUNCTIONS_2D))
    C.append(db("dbRestartKDK", "restart: kickDriftKick run to step 25, then continued to 50 (+ energy, forces)",
                functions=FUNCTIONS_2D, restart=25*DT))
    C.append(db("dbRestartPC", "restart: predictorCorrector + deltaPlus run to step 25, continued to 50",
                [("timeScheme/type", "predictorCorrector"), ("shifting", {"type": "deltaPlus"})],
                restart=25*DT))
    C.append(tg("tgPeriodic", "periodic x y, linear EoS (pb 1), laminar, fickian (A 40), kickDriftKick"))
    C.append(tg("tgPCDeltaPlusTIC", "periodic, pb 0, tensileInstabilityControl, deltaPlus, predictorCorrector, antuono",
                [("fluid/equationOfState/backgroundPressure", 0), ("tensileInstabilityControl", True),
                 ("shifting", {"type": "deltaPlus"}), ("timeScheme/type", "predictorCorrector"),
                 ("densityDiffusion", {"type": "antuono", "delta": 0.1})]))
    C.append(tg("tgKernelCorrQuintic", "periodic, kernelCorrection both, quinticSpline, artificial viscosity, molteniColagrossi",
                [("kernelCorrection", {"continuity": True, "momentum": True}),
                 ("kernel", {"type": "quinticSpline", "hdx": 1.5}),
                 ("fluid/viscosity", {"type": "artificial", "alpha": 0.05}),
                 ("densityDiffusion", {"type": "molteniColagrossi", "delta": 0.1})]))
    C.append(tg("tgGaussianNoVisc", "periodic, gaussian kernel, no viscosity, no shifting, tait",
                [("kernel", {"type": "gaussian", "hdx": 1.5}), ("fluid/viscosity", {"type": "none"}),
                 ("shifting", {"type": "none"}),
                 ("fluid/equationOfState", {"type": "tait", "c0": 10, "backgroundPressure": 1.0})]))
    C.append(channel("channelPeriodicWalls", "periodic x with adami walls, body force, laminar, fourtakas, predictorCorrector"))
    C.append(channel("channelDynamicKDK", "periodic x with dynamic walls, kickDriftKick, fickian, cubicSpline",
                     [("walls", {"type": "dynamic"}), ("timeScheme/type", "kickDriftKick"),
                      ("shifting", {"type": "fickian"}), ("kernel", {"type": "cubicSpline", "hdx": 1.5})]))
    C.append(dam_break_3d("db3D", "3D dam break: adami freeSlip noTension, fourtakas+fade, deltaPlus, predictorCorrector, function objects in 3D",
                          functions=FUNCTIONS_3D))
    C.append(tg("tg3DPeriodic", "3D periodic x y z, wendlandC4, kernelCorrection continuity, fickian, kickDriftKick",
                [("kernel", {"type": "wendlandC4", "hdx": 1.5}),
                 ("kernelCorrection", {"continuity": True, "momentum": False})],
                control={"nsteps": 20, "dt": 2e-3}, n=10, dim=3))
    return C


def foam_value(v):
    if isinstance(v, bool):
        return "yes" if v else "no"
    if isinstance(v, float):
        return repr(v)
    if isinstance(v, int):
        return str(v)
    if isinstance(v, (tuple, list)):
        if v and isinstance(v[0], dict):
            return "(" + " ".join("{ " + " ".join("%s %s;" % (k, foam_value(x)) for k, x in d.items()) + " }"
                                  for d in v) + ")"
        return "(" + " ".join(foam_value(x) for x in v) + ")"
    return str(v)


def foam_dict(d, indent=0):
    pad = " "*indent
    out = []
    for k, v in d.items():
        if isinstance(v, dict):
            out.append("%s%s\n%s{\n%s%s}\n" % (pad, k, pad, foam_dict(v, indent + 4), pad))
        else:
            out.append("%s%-16s %s;\n" % (pad, k, foam_value(v)))
    return "".join(out)


def header(cls, location, obj):
    return ("FoamFile\n{\n    version     2.0;\n    format      ascii;\n"
            "    class       %s;\n    location    \"%s\";\n    object      %s;\n}\n\n" % (cls, location, obj))


def write_case(case, path, end_time=None):
    """Writes the case's dictionaries under path (system/, constant/);
    end_time overrides controlDict's endTime (the first run of a restart)."""
    import os
    os.makedirs(os.path.join(path, "system"), exist_ok=True)
    os.makedirs(os.path.join(path, "constant"), exist_ok=True)
    ctl = copy.deepcopy(case["control"])
    if end_time is not None:
        ctl["endTime"] = end_time
    text = foam_dict(ctl)
    if case["functions"]:
        text += "\nfunctions\n{\n" + case["functions"] + "}\n"
    files = {
        "system/controlDict": ("dictionary", text),
        "system/sphSetParticlesDict": ("dictionary", foam_dict(case["particles"])),
        "constant/sphProperties": ("dictionary", foam_dict(case["sph"])),
        "constant/g": ("uniformDimensionedVectorField",
                       "dimensions      [0 1 -2 0 0 0 0];\nvalue           %s;\n" % foam_value(case["g"])),
    }
    for rel, (cls, body) in files.items():
        loc, obj = os.path.split(rel)
        with open(os.path.join(path, rel), "w") as f:
            f.write(header(cls, loc, obj) + body)
