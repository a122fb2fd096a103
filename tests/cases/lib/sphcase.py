# This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).
"""Helpers for the solver test cases: write an sphFoam case from Python
values, run the applications, read the results.

Each test case lives in tests/cases/<name>/ with an executable 'run' that
exits 0 on pass; its working case goes to tests/results/run/<name>/.
"""
import os
import shutil
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.abspath(os.path.join(HERE, "..", "..", ".."))
sys.path.insert(0, os.path.join(ROOT, "tools", "python"))
import numpy as np  # noqa: E402
import sphio  # noqa: E402

if not os.environ.get("SPH_APPBIN"):
    sys.exit("FAIL: the sphFoam environment is not set: source etc/bashrc first")

REFDATA = os.environ.get("SPH_REFDATA") or os.path.abspath(os.path.join(ROOT, "..", "shared", "refdata"))


def foam_value(v, indent=0):
    pad = " " * indent
    if isinstance(v, bool):
        return "yes" if v else "no"
    if isinstance(v, (int, float, np.floating)):
        return repr(float(v)) if isinstance(v, float) else str(v)
    if isinstance(v, (tuple, list)):
        if v and isinstance(v[0], dict):
            return "(" + " ".join("{ " + " ".join("%s %s;" % (k, foam_value(x)) for k, x in d.items()) + " }" for d in v) + ")"
        return "(" + " ".join(foam_value(x) for x in v) + ")"
    return str(v)


def foam_dict(d, indent=0):
    pad = " " * indent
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


class Case:
    def __init__(self, name, clean=True):
        self.name = name
        self.path = os.path.join(ROOT, "tests", "results", "run", name)
        if clean and os.path.isdir(self.path):
            shutil.rmtree(self.path)
        os.makedirs(os.path.join(self.path, "system"), exist_ok=True)
        os.makedirs(os.path.join(self.path, "constant"), exist_ok=True)

    def write(self, rel, cls, d, raw=None):
        loc, obj = os.path.split(rel)
        with open(os.path.join(self.path, rel), "w") as f:
            f.write(header(cls, loc, obj))
            f.write(raw if raw is not None else foam_dict(d))

    def setup(self, control, sph, particles, g=(0, 0, 0)):
        """Writes system/controlDict, constant/sphProperties, constant/g
        (required by sphFoam: g=(0, 0, 0) for no gravity; g=None leaves it
        out) and system/sphSetParticlesDict."""
        ctl = {"application": "sphFoam", "startFrom": "latestTime", "startTime": 0,
               "stopAt": "endTime", "deltaT": 1e-5, "writeControl": "adjustableRunTime",
               "writeFormat": "binary", "writePrecision": 17, "timeFormat": "general",
               "timePrecision": 8, "runTimeModifiable": False}
        ctl.update(control)
        self.write("system/controlDict", "dictionary", ctl)
        self.write("constant/sphProperties", "dictionary", sph)
        self.write("system/sphSetParticlesDict", "dictionary", particles)
        if g is not None:
            self.write("constant/g", "uniformDimensionedVectorField", None,
                       raw="dimensions      [0 1 -2 0 0 0 0];\nvalue           %s;\n" % foam_value(g))

    def run(self, app, *args, check=True, log=None):
        log = log or "log." + app
        t0 = time.time()
        with open(os.path.join(self.path, log), "w") as f:
            r = subprocess.run([app, "-case", self.path] + list(args), stdout=f, stderr=subprocess.STDOUT)
        dt = time.time() - t0
        print("  %s: exit %d, %.1f s" % (app, r.returncode, dt))
        if check and r.returncode != 0:
            print(open(os.path.join(self.path, log)).read()[-3000:])
            raise SystemExit("FAIL: %s exited %d" % (app, r.returncode))
        return r.returncode

    def log(self, app="sphFoam"):
        return open(os.path.join(self.path, "log." + app)).read()

    def times(self):
        return sphio.times(self.path)

    def cloud(self, time_name, fields=("U", "rho", "p", "mass", "type", "origId")):
        return sphio.read_cloud(self.path, time_name, fields=fields)


def run_tutorial(name, *args, tail=2000, case_name=None):
    """A copy of tutorials/<name> without results in tests/results/run/<name>
    (or <case_name>), its Allrun run with args; returns (Case, completed
    process), the end of its output printed."""
    case = Case(case_name or name)
    shutil.rmtree(case.path)
    shutil.copytree(os.path.join(ROOT, "tutorials", name), case.path,
                    ignore=shutil.ignore_patterns("runs", "0", "[0-9].*", "[1-9]*", "log.*", "postProcessing",
                                                  "VTK", "*.orig"))
    r = subprocess.run([os.path.join(case.path, "Allrun")] + list(args), capture_output=True, text=True)
    print(r.stdout[-tail:])
    return case, r


def restart_copy(case, name, t_restart, t_end):
    """A copy of case in tests/results/run/<name> with the times up to
    t_restart only (no logs, no postProcessing), endTime set to t_end, run
    on from there; returns the new Case."""
    import re
    path = os.path.join(os.path.dirname(case.path), name)
    if os.path.isdir(path):
        shutil.rmtree(path)
    keep = lambda d, names: [k for k in names if re.match(r"^[0-9.e+-]+$", k) and float(k) > t_restart + 1e-9] + \
        [k for k in names if k.startswith("log.") or k == "postProcessing"]
    shutil.copytree(case.path, path, ignore=keep)
    rc = Case(name, clean=False)
    subprocess.run(["foamDictionary", os.path.join(path, "system", "controlDict"), "-entry", "endTime",
                    "-set", repr(t_end)], capture_output=True)
    rc.run("sphFoam")
    return rc


class Checks:
    """Collects named pass/fail checks and prints a table."""

    def __init__(self):
        self.results = []

    def check(self, name, ok, detail=""):
        self.results.append((name, bool(ok), detail))
        print("  [%s] %s %s" % ("ok" if ok else "FAIL", name, detail))

    def finish(self):
        failed = [r for r in self.results if not r[1]]
        print("%d checks, %d failed" % (len(self.results), len(failed)))
        sys.exit(1 if failed else 0)


def need_refdata(path):
    if not os.path.exists(path):
        print("FAIL: reference data missing: %s (set SPH_REFDATA)" % path)
        sys.exit(1)


def tree_hashes(path):
    """SHA-1 of every file under path, by relative name (a start time's files
    before and after a run: byte-identical or not)."""
    import hashlib
    out = {}
    for root, _, files in os.walk(path):
        for f in files:
            q = os.path.join(root, f)
            with open(q, "rb") as fh:
                out[os.path.relpath(q, path)] = hashlib.sha1(fh.read()).hexdigest()
    return out


def set_entry(path, value):
    """A change of a case dictionary given as nested Python dicts: the entry
    at the key path (a list, or one key) set to value."""
    path = [path] if isinstance(path, str) else path

    def f(d):
        for k in path[:-1]:
            d = d[k]
        d[path[-1]] = value
    return f


def drop_entry(path):
    """A change that removes the entry at the key path (a list, or one key)."""
    path = [path] if isinstance(path, str) else path

    def f(d):
        for k in path[:-1]:
            d = d[k]
        del d[path[-1]]
    return f
