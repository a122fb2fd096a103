# This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).
"""sphPacking of STL bodies is repeatable on 2 threads.

OpenFOAM builds a triSurface's demand-driven data (pointEdges, edgeFaces,
faceNormals, the octree's volume types, ...) on first use, unguarded; the
geometry queries (inside, distance) run in OpenMP loops, and a build from
two threads at once aborted the STL packing at random ("pointEdges already
calculated", 1 run in 7).  triSurfaceShape now builds all of it in its
constructor.  This case packs a fluid box around a wall body that is the
union of two STL ellipsoids (one with inward normals, flipped on reading),
with the fluid cut out by a difference of the same union, 20 times with
OMP_NUM_THREADS=2, and asserts that every run succeeds and that the 20
outputs (positions and metrics.dat) are identical, and identical to a run
on 1 thread."""
import hashlib
import os
import subprocess
import sys
import time
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "lib"))
from sphcase import Case, Checks, ROOT

c = Checks()
RUNS = 20
SPH = {"dimension": 3, "dx": 0.02, "cloudName": "particles",
       "kernel": {"type": "wendlandC2", "hdx": 2.0},
       "fluid": {"rho0": 1000.0, "equationOfState": {"type": "tait", "gamma": 7, "c0": 20}}}
BODY = ('{ type union; shapes { a { type triSurface; file "a.stl"; } '
        'b { type triSurface; file "b.stl"; } } }')
DICT = ("regions\n{\n"
        "    body  { type wall; shape %s; }\n"
        "    water { type fluid; shape { type difference; from { type box; min (0 0 0); max (0.3 0.2 0.2); }"
        " subtract { body %s } } }\n}\n"
        "packing { maxIter 12; logInterval 4; }\n" % (BODY, BODY))


def flip(path):
    """Reverse the vertex order of every facet of an ASCII STL (inward normals)."""
    out, facet = [], []
    for line in open(path).read().split("\n"):
        if line.strip().startswith("vertex"):
            facet.append(line)
            if len(facet) == 3:
                out += [facet[0], facet[2], facet[1]]
                facet = []
        else:
            out.append(line)
    open(path, "w").write("\n".join(out))


case = Case("packingThreads")
case.write("system/controlDict", "dictionary",
           {"application": "sphFoam", "startTime": 0, "endTime": 1, "deltaT": 1e-4,
            "writeControl": "timeStep", "writeInterval": 1, "writeFormat": "ascii"})
case.write("constant/sphProperties", "dictionary", SPH)
case.write("system/sphPackingDict", "dictionary", None, raw=DICT)
tri = os.path.join(case.path, "constant", "triSurface")
os.makedirs(tri, exist_ok=True)
for name, centre in (("a", ("0.09", "0.1", "0.1")), ("b", ("0.2", "0.1", "0.1"))):
    subprocess.run([sys.executable, os.path.join(ROOT, "tools", "python", "stlbody.py"), "ellipsoid",
                    os.path.join(tri, name + ".stl"), "--centre"] + list(centre)
                   + ["--axes", "0.05", "0.045", "0.04", "--n-lat", "12", "--n-lon", "24"],
                   check=True, stdout=subprocess.DEVNULL)
flip(os.path.join(tri, "b.stl"))


def run(threads, tag):
    env = dict(os.environ, OMP_NUM_THREADS=str(threads))
    log = os.path.join(case.path, "log.sphPacking." + tag)
    for d in ("0", "VTK", "postProcessing"):
        subprocess.run(["rm", "-rf", os.path.join(case.path, d)], check=True)
    with open(log, "w") as f:
        rc = subprocess.run(["sphPacking", "-case", case.path], stdout=f, stderr=subprocess.STDOUT,
                            env=env).returncode
    text = open(log, errors="replace").read()
    digest = None
    if rc == 0:
        h = hashlib.sha1()
        for rel in ("0/lagrangian/particles/positions", "postProcessing/sphPacking/metrics.dat"):
            h.update(open(os.path.join(case.path, rel), "rb").read())
        digest = h.hexdigest()
    return rc, text, digest


t0 = time.time()
rc1, log1, ref = run(1, "1thread")
c.check("1 thread: runs", rc1 == 0 and ref, "(exit %d)" % rc1)
if rc1 != 0:
    print(log1[-2000:])
c.check("the flipped body is read and flipped", "normals of b.stl point inwards; flipped" in log1)

rcs, digests, bad = [], [], []
t1 = time.time()
for k in range(RUNS):
    rc, log, digest = run(2, "2threads.%d" % k)
    rcs.append(rc)
    digests.append(digest)
    if rc != 0 and not bad:
        bad = log
t2 = time.time()
ok = [r == 0 for r in rcs]
c.check("2 threads: all %d runs succeed" % RUNS, all(ok),
        "(%d failed, exits %s; %.1f s per run)" % (ok.count(False), sorted(set(rcs)), (t2 - t1) / RUNS))
if bad:
    print(bad[-2000:])
c.check("2 threads: the %d outputs are identical" % RUNS,
        all(ok) and len(set(digests)) == 1, "(%d distinct)" % len(set(digests)))
c.check("2 threads: identical to the 1-thread output", all(d == ref for d in digests))
print("  %d runs on 2 threads in %.1f s (1 thread: %.1f s)" % (RUNS, t2 - t1, t1 - t0))
c.finish()
