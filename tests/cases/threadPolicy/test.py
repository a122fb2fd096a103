# This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).
"""The idle-thread policy (src/SPH/system/threadPolicy): with 2 threads and
no policy in the environment, sphFoam sets GOMP_SPINCOUNT and executes
itself again before anything else (libgomp reads it only when loaded), and
the log says so; a policy the user set (OMP_WAIT_POLICY, GOMP_SPINCOUNT) is
kept and reported; one thread is left alone.  Each run keeps its arguments
(-case) across the second execution and gives the same particles."""
import os, shutil, sys
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "lib"))
from sphcase import Case, Checks, np

n, L = 40, 1.0
dx = L/n
case = Case("threadPolicy")
case.setup(
    {"endTime": 20*0.01*dx, "deltaT": 0.01*dx, "adjustTimeStep": False,
     "writeControl": "timeStep", "writeInterval": 20},
    {"dimension": 2, "dx": dx, "logInterval": 10, "minParticlesPerThread": 100,
     "kernel": {"type": "wendlandC2", "hdx": 2.0},
     "fluid": {"rho0": 1.0, "equationOfState": {"type": "linear", "c0": 10.0, "backgroundPressure": 1.0},
               "viscosity": {"type": "laminar", "nu": 0.01}},
     "timeScheme": {"type": "kickDriftKick"},
     "domain": {"min": (0, 0, 0), "max": (L, L, 0), "periodic": ["x", "y"]}},
    {"regions": {"fluid": {"type": "fluid", "min": (0, 0, 0), "max": (L, L, 0),
                           "velocity": {"type": "expression", "U": '"vector(sin(2*pi*y), 0, 0)"'}}}})
case.run("sphSetParticles")

policy_vars = ("OMP_WAIT_POLICY", "GOMP_SPINCOUNT", "SPH_THREAD_POLICY")
saved = dict(os.environ)
c = Checks()
results = {}
for name, env in [("default", {"OMP_NUM_THREADS": "2"}),
                  ("user passive", {"OMP_NUM_THREADS": "2", "OMP_WAIT_POLICY": "passive"}),
                  ("user spin count", {"OMP_NUM_THREADS": "2", "GOMP_SPINCOUNT": "500"}),
                  ("one thread", {"OMP_NUM_THREADS": "1"})]:
    for k in policy_vars:
        os.environ.pop(k, None)
    os.environ.update(env)
    log = "log.sphFoam." + name.replace(" ", "_")
    for t, tn in case.times():
        if t > 0:
            shutil.rmtree(os.path.join(case.path, tn))
    rc = case.run("sphFoam", check=False, log=log)
    text = open(os.path.join(case.path, log)).read()
    os.environ.clear()
    os.environ.update(saved)
    lines = [l.strip() for l in text.splitlines() if "idle threads:" in l]
    c.check("%s: sphFoam ran in the case (-case kept)" % name, rc == 0 and len(case.times()) == 2,
            "(exit %d, %d times)" % (rc, len(case.times())))
    if name == "default":
        c.check("default: the spin count set and the application executed again",
                lines == ["idle threads: GOMP_SPINCOUNT=10000 (libSPH's default; set OMP_WAIT_POLICY or "
                          "GOMP_SPINCOUNT to choose another)"], str(lines))
        c.check("default: the set-up ran once (one banner)", text.count("Create time") == 1,
                "(%d)" % text.count("Create time"))
    elif name == "user passive":
        c.check("the user's OMP_WAIT_POLICY kept", lines == ["idle threads: OMP_WAIT_POLICY=passive (from the environment)"],
                str(lines))
    elif name == "user spin count":
        c.check("the user's GOMP_SPINCOUNT kept", lines == ["idle threads: GOMP_SPINCOUNT=500 (from the environment)"],
                str(lines))
    else:
        c.check("one thread: no policy line", lines == [], str(lines))
    if rc == 0:
        cl = case.cloud(case.times()[-1][1], fields=("U", "type"))
        results[name] = (cl["positions"], cl["U"])
if len(results) == 4:
    ref = results["one thread"]
    dev = max(max(np.abs(r[0] - ref[0]).max(), np.abs(r[1] - ref[1]).max()) for r in results.values())
    c.check("every policy gives the same particles (within 1e-12)", dev < 1e-12, "(largest difference %.2e)" % dev)
c.finish()
