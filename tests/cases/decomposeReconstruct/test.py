# This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).
"""sphDecompose and sphReconstruct (the first part of running decomposed):
  - round trip bitwise: the small dam break's start (sphSetParticles, ids
    in order) decomposed into 2, 3 and 4 subdomains (simple, hierarchical)
    and reconstructed gives every file of the cloud back byte for
    byte; after a run (the particles in cell order) the reconstructed time
    has every field of every particle equal (by id) to the run's, and the
    uniform/ files;
  - the subdomains: every particle in exactly one, their union the cloud;
    simple (2 1 1) splits along x (to a cell's width: cells go whole);
    hierarchical (2 2 1) within 10 % of an equal share;
  - a restart from the reconstructed time gives the run's particles at
    the end time (positions within 1e-9 m);
  - the open-boundary stream (particles made and deleted: the fields
    openBoundary and the outlet's uniform/sphOpenBoundaries) round trip;
  - sphToVTK -decomposed writes the VTK files of the reconstructed case,
    byte for byte;
  - bad input, before anything is written: processor directories already
    there (no -force), a time that does not exist, an unknown method, a
    method the installation lacks (Debian's scotchDecomp is a stub),
    coefficients that do not match numberOfSubdomains, a
    gap in the processor directories, a damaged processor cloud (a field
    of another size), the same id in two processors."""
import os, sys, shutil, subprocess, filecmp
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "lib"))
from sphcase import Case, Checks, np, sphio, foam_dict, header
from smallDamBreak import small_dam_break
from openStream import open_stream

c = Checks()


def decompose_dict(case, n, method, coeffs=None):
    d = {"numberOfSubdomains": n, "method": method}
    if coeffs:
        d["coeffs"] = coeffs
    with open(os.path.join(case.path, "system", "decomposeParDict"), "w") as f:
        f.write(header("dictionary", "system", "decomposeParDict") + foam_dict(d))


def run(case, app, *args):
    r = subprocess.run([app, "-case", case.path] + list(args), capture_output=True, text=True)
    return r.returncode, r.stdout + r.stderr


def cloud_dir(path, tn):
    return os.path.join(path, tn, "lagrangian", "particles")


def same_files(a, b):
    """(the trees a and b hold the same files with the same bytes, their files)"""
    files = lambda d: sorted(os.path.relpath(os.path.join(r, f), d) for r, _, fs in os.walk(d) for f in fs)
    fa, fb = files(a), files(b)
    return fa == fb and all(filecmp.cmp(os.path.join(a, f), os.path.join(b, f), shallow=False) for f in fa), fa


base = small_dam_break("decompose", n=24, endTime=0.04, writeInterval=0.02)
base_dx = 0.05715/24
base.run("sphSetParticles")
ref = os.path.join(base.path, "0.ref")
shutil.copytree(os.path.join(base.path, "0"), ref)
for n, method, coeffs in ((2, "simple", {"n": (2, 1, 1)}), (3, "hierarchical", {"n": (3, 1, 1), "order": "xyz"}),
                          (4, "hierarchical", {"n": (2, 2, 1), "order": "xyz"})):
    decompose_dict(base, n, method, coeffs)
    rc, out = run(base, "sphDecompose", "-force")
    counts = []
    xs = []
    for k in range(n):
        cl = sphio.read_cloud(os.path.join(base.path, "processor%d" % k), "0", fields=("origId",))
        counts.append(len(cl["origId"]))
        xs.append(cl["positions"][:, 0])
    shutil.rmtree(os.path.join(base.path, "0", "lagrangian"))
    rc2, out2 = run(base, "sphReconstruct")
    ok, files = same_files(cloud_dir(base.path, "0"), os.path.join(ref, "lagrangian", "particles"))
    nAll = sum(counts)
    share = max(counts)/(nAll/n) - 1
    detail = "(%s: %s particles, %d files)" % (method, "+".join(map(str, counts)), len(files))
    c.check("%d subdomains (%s): decomposed and reconstructed, every file of the cloud byte for byte" % (n, method),
            rc == 0 and rc2 == 0 and ok, detail if rc == 0 and rc2 == 0 else out[-800:] + out2[-800:])
    if method == "simple":
        # (the cells of 4 dx go whole: the split is within a cell's width)
        c.check("simple (2 1 1) splits along x, to a cell's width", xs[0].max() - xs[1].min() <= 4*base_dx,
                "(%.4f, %.4f)" % (xs[0].max(), xs[1].min()))
    if n == 4:
        c.check("hierarchical (2 2 1): the largest subdomain within 10 % of an equal share", share < 0.1,
                "(%+.1f %%)" % (100*share))

# After a run: the particles in cell order; the reconstructed time equals the run's by id, and restarts it
base.run("sphFoam")
decompose_dict(base, 3, "hierarchical", {"n": (1, 3, 1), "order": "xyz"})
rc, out = run(base, "sphDecompose", "-force", "-time", "0.02")
saved = os.path.join(base.path, "0.02.ref")
shutil.copytree(os.path.join(base.path, "0.02"), saved)
shutil.rmtree(os.path.join(base.path, "0.02"))
rc2, out2 = run(base, "sphReconstruct", "-time", "0.02")
fields = ("U", "rho", "p", "mass", "type", "origId", "dUdt", "dRhodt")
a = sphio.read_cloud(os.path.join(base.path), "0.02", fields=fields)
b = sphio.read_cloud(base.path, "0.02.ref", fields=fields)
oa, ob = np.argsort(a["origId"]), np.argsort(b["origId"])
equal = rc == 0 and rc2 == 0 and len(oa) == len(ob) and all(
    np.array_equal(a[k][oa], b[k][ob]) for k in ("positions",) + fields)
uni = same_files(os.path.join(base.path, "0.02", "uniform"), os.path.join(saved, "uniform"))[0]
c.check("after a run: the reconstructed time has every field of every particle equal to the run's (by id), and its"
        " uniform/ files", equal and uni, "" if equal else out[-600:] + out2[-600:])
end = [k for t, k in base.times() if abs(t - 0.04) < 1e-9][0]
endRef = sphio.read_cloud(base.path, end, fields=("origId",))
shutil.rmtree(os.path.join(base.path, end))
base.run("sphFoam")
endNew = sphio.read_cloud(base.path, end, fields=("origId",))
o1, o2 = np.argsort(endRef["origId"]), np.argsort(endNew["origId"])
dx = np.abs(endRef["positions"][o1] - endNew["positions"][o2]).max()
c.check("a restart from the reconstructed time gives the run's particles at the end (1e-9 m)", dx < 1e-9,
        "(%.1e m)" % dx)

# Open boundaries: the buffers' field and the outlet's state go along
st = open_stream("decomposeStream", {"nonReflecting": True, "lInf": 40}, endTime=0.1, writeInterval=0.05)
st.run("sphSetParticles")
st.run("sphFoam")
decompose_dict(st, 2, "simple", {"n": (2, 1, 1)})
rc, out = run(st, "sphDecompose")
savedS = os.path.join(st.path, "0.1.ref")
shutil.copytree(os.path.join(st.path, "0.1"), savedS)
shutil.rmtree(os.path.join(st.path, "0.1"))
rc2, out2 = run(st, "sphReconstruct")
a = sphio.read_cloud(st.path, "0.1", fields=("origId", "openBoundary", "U"))
b = sphio.read_cloud(st.path, "0.1.ref", fields=("origId", "openBoundary", "U"))
oa, ob = np.argsort(a["origId"]), np.argsort(b["origId"])
okS = rc == 0 and rc2 == 0 and len(oa) == len(ob) and all(np.array_equal(a[k][oa], b[k][ob])
                                                          for k in ("positions", "origId", "openBoundary", "U"))
uniS = filecmp.cmp(os.path.join(st.path, "0.1", "uniform", "sphOpenBoundaries"),
                   os.path.join(savedS, "uniform", "sphOpenBoundaries"), shallow=False)
c.check("open boundaries: the buffers' field and uniform/sphOpenBoundaries round trip", okS and uniS,
        "" if okS else out[-600:] + out2[-600:])

# sphToVTK -decomposed writes the files of the reconstructed case
rc, out = run(st, "sphToVTK", "-decomposed", "-name", "VTKdecomposed")
rc2, out2 = run(st, "sphToVTK", "-time", "0.1", "-name", "VTKreconstructed")
okV, filesV = same_files(os.path.join(st.path, "VTKdecomposed"), os.path.join(st.path, "VTKreconstructed"))
c.check("sphToVTK -decomposed writes the reconstructed case's VTK files byte for byte", rc == 0 and rc2 == 0
        and okV and any(f.endswith(".vtp") for f in filesV), "(%s)" % ", ".join(filesV) if rc == 0 and rc2 == 0
        else out[-600:] + out2[-600:])

# Bad input
procPos = os.path.join(st.path, "processor0", "0.1", "lagrangian", "particles", "positions")
procStamp = os.stat(procPos).st_mtime_ns
rc, out = run(st, "sphDecompose")
c.check("processor directories already there: refused without -force", rc != 0 and "use -force" in out, out[-300:]
        if rc == 0 else "")
rc, out = run(st, "sphDecompose", "-force", "-time", "7")
c.check("a time that does not exist: refused", rc != 0 and "No time directory 7" in out, out[-300:] if rc == 0 else "")
decompose_dict(st, 2, "noSuchMethod")
rc, out = run(st, "sphDecompose", "-force")
c.check("an unknown method: refused, naming the valid ones", rc != 0 and "noSuchMethod" in out and "simple" in out,
        out[-300:] if rc == 0 else "")
decompose_dict(st, 2, "scotch")
rc, out = run(st, "sphDecompose", "-force")
c.check("a method the installation lacks (Debian's scotchDecomp is OpenFOAM's stub): refused",
        rc != 0 and "scotch" in out, out[-300:] if rc == 0 else "")
decompose_dict(st, 3, "simple", {"n": (2, 1, 1)})
rc, out = run(st, "sphDecompose", "-force")
c.check("coefficients that do not match numberOfSubdomains: refused", rc != 0, out[-300:] if rc == 0 else "")
c.check("the refused decompositions left the processor directories as they were",
        os.stat(procPos).st_mtime_ns == procStamp)
shutil.copytree(os.path.join(st.path, "processor1"), os.path.join(st.path, "processor3"))
rc, out = run(st, "sphReconstruct")
c.check("a gap in the processor directories: refused, naming the missing one", rc != 0 and "processor2 is missing"
        in out, out[-300:] if rc == 0 else "")
shutil.rmtree(os.path.join(st.path, "processor3"))
shutil.copytree(os.path.join(st.path, "processor1"), os.path.join(st.path, "processor2"))
rc, out = run(st, "sphReconstruct")
c.check("the same ids in two processors: refused", rc != 0 and "is in two particles" in out,
        out[-300:] if rc == 0 else "")
shutil.rmtree(os.path.join(st.path, "processor2"))
rho = os.path.join(st.path, "processor1", "0.1", "lagrangian", "particles", "rho")
txt = open(rho, "rb").read()
open(rho, "wb").write(txt[:len(txt)//2])
stamp = os.stat(os.path.join(st.path, "0.1", "lagrangian", "particles", "positions")).st_mtime_ns
rc, out = run(st, "sphReconstruct")
unchanged = os.stat(os.path.join(st.path, "0.1", "lagrangian", "particles", "positions")).st_mtime_ns == stamp
c.check("a damaged processor cloud: refused, the case's time untouched", rc != 0 and "rho" in out and unchanged,
        out[-300:] if rc == 0 else "")
c.finish()
