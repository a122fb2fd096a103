# This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).
"""Helpers of the parallel-run tests: system/decomposeParDict, sphDecompose,
mpirun of sphFoam -parallel, sphReconstruct, and the comparison of two clouds
by particle id."""
import os
import shutil
import subprocess
import time
from sphcase import np, sphio, foam_dict, header

FIELDS = ("U", "rho", "p", "mass", "origId")


def decompose_dict(path, n, method, coeffs=None, **extra):
    d = {"numberOfSubdomains": n, "method": method}
    if coeffs:
        d["coeffs"] = coeffs
    d.update(extra)
    with open(os.path.join(path, "system", "decomposeParDict"), "w") as f:
        f.write(header("dictionary", "system", "decomposeParDict") + foam_dict(d))


def run(path, app, *args, log=None):
    """(exit code, output) of app on the case path"""
    r = subprocess.run([app, "-case", path] + list(args), capture_output=True, text=True)
    out = r.stdout + r.stderr
    if log:
        with open(os.path.join(path, log), "w") as f:
            f.write(out)
    return r.returncode, out


def mpirun(path, n, *args, log="log.sphFoam", threads=1):
    """mpirun -np n sphFoam -parallel on the case path: (exit code, output, seconds)"""
    env = dict(os.environ, OMP_NUM_THREADS=str(threads))
    t0 = time.time()
    r = subprocess.run(["mpirun", "--allow-run-as-root", "--oversubscribe", "-np", str(n), "sphFoam", "-parallel",
                        "-case", path] + list(args), capture_output=True, text=True, env=env)
    dt = time.time() - t0
    out = r.stdout + r.stderr
    with open(os.path.join(path, log), "w") as f:
        f.write(out)
    print("  mpirun -np %d sphFoam -parallel (%s): exit %d, %.1f s" % (n, os.path.basename(path), r.returncode, dt))
    return r.returncode, out, dt


def copy_case(src, dst, keep_times=("0",)):
    """A copy of the case src without results: its set-up and the times named"""
    if os.path.isdir(dst):
        shutil.rmtree(dst)

    def ignore(d, names):
        if d != src:
            return []
        return [k for k in names if k.startswith("log.") or k.startswith("processor") or k in ("postProcessing", "VTK")
                or (k[0].isdigit() and k not in keep_times)]
    shutil.copytree(src, dst, ignore=ignore)
    return dst


def parallel_copy(src, dst, n, method="hierarchical", coeffs=None, **extra):
    """A copy of the set-up case src decomposed into n subdomains (sphDecompose)"""
    copy_case(src, dst)
    decompose_dict(dst, n, method, coeffs or {"n": (n, 1, 1), "order": "xyz"}, **extra)
    rc, out = run(dst, "sphDecompose", log="log.sphDecompose")
    if rc != 0:
        raise SystemExit("FAIL: sphDecompose of %s: %s" % (dst, out[-1500:]))
    return dst


def compare(a_path, a_time, b_path, b_time, fields=FIELDS, periods=(None, None, None)):
    """The clouds a and b by id: (same ids, {field: largest difference over the
    field's largest magnitude}, largest position difference [m]); positions
    along a direction of period L compared modulo L (a serial run wraps them
    at each evaluation, a parallel run at the start of each step)"""
    a = sphio.read_cloud(a_path, a_time, fields=fields)
    b = sphio.read_cloud(b_path, b_time, fields=fields)
    oa, ob = np.argsort(a["origId"]), np.argsort(b["origId"])
    same = len(oa) == len(ob) and np.array_equal(a["origId"][oa], b["origId"][ob])
    rel = {}
    dxMax = float("nan")
    if same:
        for k in ("positions",) + tuple(f for f in fields if f != "origId"):
            x, y = a[k][oa].astype(float), b[k][ob].astype(float)
            d = x - y
            if k == "positions":
                for j, L in enumerate(periods):
                    if L:
                        d[:, j] -= L*np.round(d[:, j]/L)
                dxMax = float(np.abs(d).max())
            scale = max(np.abs(x).max(), 1e-300)
            rel[k] = float(np.abs(d).max()/scale)
    return same, rel, dxMax


def read_table(path):
    """The numbers of a function object's table (comment lines skipped;
    vectors' brackets dropped)"""
    rows = []
    for line in open(path):
        if line.startswith("#") or not line.strip():
            continue
        rows.append([float(w.strip("()")) for w in line.split()])
    return np.array(rows)
