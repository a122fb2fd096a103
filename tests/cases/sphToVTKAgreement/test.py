# This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).
"""The VTK output of sphFoam (writeVTK yes) and of sphToVTK agrees with
OpenFOAM's own foamToVTK (Debian's binary) on a small dam break: the same
layout (VTK/lagrangian/<cloud>/<cloud>_<timeIndex>.vtp and
<cloud>.vtp.series), number of points, coordinates, point arrays (names,
order, component counts, values) and series entries; the files sphFoam
wrote during the run agree exactly with sphToVTK's.

foamToVTK writes Float32, ours Float64: values are compared to float32
round-off (relative 1e-6; the report also says whether our values cast to
float32 are bitwise foamToVTK's). Ours against ours: exact (binary) and
relative 1e-12 (ascii).  VTK files are parsed with plain Python
(vtkxml.py: xml, base64, zlib, numpy)."""
import os
import shutil
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "lib"))
sys.path.insert(0, HERE)
from sphcase import Case, Checks, np  # noqa: E402
from smallDamBreak import small_dam_break, add_background_mesh  # noqa: E402
import vtkxml  # noqa: E402

CLOUD = "particles"

case = small_dam_break("sphToVTKAgreement", endTime=0.02, writeInterval=0.01,
                       control_changes={"writeVTK": True})
add_background_mesh(case)

case.run("sphSetParticles")
case.run("sphFoam")
case.run("blockMesh")

c = Checks()
P = case.path


def cdir(top):
    return os.path.join(P, top, "lagrangian", CLOUD)


# sphFoam's run-time output, moved aside so that foamToVTK can write VTK/
c.check("sphFoam wrote VTK/lagrangian/%s" % CLOUD, os.path.isdir(cdir("VTK")))
shutil.move(os.path.join(P, "VTK"), os.path.join(P, "VTKrun"))
runFiles = sorted(os.listdir(cdir("VTKrun")))
c.check("sphFoam left no temporary files", not [f for f in runFiles if f.startswith(".")], str(runFiles))

times = [tn for t, tn in case.times() if t > 0]
T = times[-1]
nCloudT = len(case.cloud(T, fields=())["positions"])
case.run("foamToVTK", "-time", T)
case.run("sphToVTK", "-time", T, "-name", "VTKsph")
case.run("sphToVTK", "-time", T, "-name", "VTKascii", "-ascii", log="log.sphToVTK.ascii")
case.run("foamToVTK", "-noZero", "-name", "VTKfoamAll", log="log.foamToVTK.all")
case.run("sphToVTK", "-noZero", "-name", "VTKsphAll", log="log.sphToVTK.all")


def rel_err(a, b):
    """max |a - b| / max(|b|) per component (0 for two zero arrays)"""
    a = np.asarray(a, float)
    b = np.asarray(b, float)
    if a.size == 0:
        return 0.0
    scale = np.abs(b).max()
    return float(np.abs(a - b).max() / scale) if scale > 0 else float(np.abs(a).max())


def compare(name, ref, ours, tol, exact=False):
    """Compare two .vtp; ref from foamToVTK (Float32) or from us."""
    ok = True
    msgs = []
    c.check("%s: same number of points" % name, ref.npoints == ours.npoints,
            "(%d, reference %d)" % (ours.npoints, ref.npoints))
    if ref.npoints != ours.npoints:
        return
    refNames = [(a.name, a.ncomp) for a in ref.point_data]
    ourNames = [(a.name, a.ncomp) for a in ours.point_data]
    c.check("%s: point arrays (names, order, components)" % name, refNames == ourNames,
            "(%s)" % " ".join("%s:%d" % x for x in ourNames)
            + ("" if refNames == ourNames else " vs (%s)" % " ".join("%s:%d" % x for x in refNames)))
    worst = 0.0
    notBitwise = []
    pairs = [(ref.points, ours.points)] + [(a, ours.point_array(a.name)) for a in ref.point_data
                                           if a.name in [b.name for b in ours.point_data]]
    pairs += [(a, b) for a in ref.field_data for b in ours.field_data if a.name == b.name]
    for a, b in pairs:
        if a.values.shape != b.values.shape:
            ok = False
            msgs.append("%s shape %s vs %s" % (a.name, a.values.shape, b.values.shape))
            continue
        if a.type.startswith("Int") or b.type.startswith("Int"):
            same = a.type == b.type and np.array_equal(a.values, b.values)
            if not same:
                ok = False
                msgs.append("%s (%s vs %s) differs" % (a.name, a.type, b.type))
            continue
        e = rel_err(b.values, a.values)
        worst = max(worst, e)
        if exact and not np.array_equal(a.values, b.values):
            ok = False
            msgs.append("%s not identical" % a.name)
        if e > tol:
            ok = False
            msgs.append("%s rel %.1e" % (a.name, e))
        if a.type == "Float32" and b.type == "Float64" \
                and not np.array_equal(a.values, b.values.astype(np.float32)):
            notBitwise.append(a.name)
    detail = "(max rel %.1e, tol %.0e%s)" % (worst, tol, "; " + ", ".join(msgs) if msgs else "")
    if ref.points.type == "Float32" and ours.points.type == "Float64":
        # foamToVTK's positions come from OpenFOAM's barycentric particle
        # coordinates in the mesh: a float32 ulp off ours at most
        detail += " Float32 vs Float64; ours cast to float32 bitwise equal except: %s" % (
            " ".join(notBitwise) or "none")
    c.check("%s: coordinates, point arrays, TimeValue" % name, ok, detail)
    tv = [a for a in ours.field_data if a.name == "TimeValue"]
    c.check("%s: TimeValue field data" % name, len(tv) == 1)
    # one vertex cell per particle
    v = ours.verts
    n = ours.npoints
    okv = ("connectivity" in v and "offsets" in v and np.array_equal(v["connectivity"], np.arange(n))
           and np.array_equal(v["offsets"][-n:], np.arange(1, n + 1)))
    c.check("%s: one vertex cell per particle" % name, okv)


def compare_series(name, a, b):
    sa = vtkxml.read_series(a)
    sb = vtkxml.read_series(b)
    c.check("%s: .series entries (names, times)" % name, sa == sb, "(%s%s)" % (
        ", ".join("%s @ %g" % x for x in sb), "" if sa == sb else " vs " + ", ".join("%s @ %g" % x for x in sa)))
    return sb


# 1. Layout: the same file names as foamToVTK's
foam = sorted(f for f in os.listdir(cdir("VTK")))
sph = sorted(f for f in os.listdir(cdir("VTKsph")))
c.check("sphToVTK: same files as foamToVTK in lagrangian/%s" % CLOUD, foam == sph, "(%s)" % " ".join(sph))
seriesName = CLOUD + ".vtp.series"
vtp = [f for f in sph if f.endswith(".vtp")]

# 2. foamToVTK -time T against sphToVTK -time T (binary) and -ascii
for f in vtp:
    ref = vtkxml.read_vtp(os.path.join(cdir("VTK"), f))
    ours = vtkxml.read_vtp(os.path.join(cdir("VTKsph"), f))
    c.check("sphToVTK %s: one point per particle of the cloud at %s" % (f, T), ours.npoints == nCloudT,
            "(%d points, %d particles)" % (ours.npoints, nCloudT))
    compare("foamToVTK vs sphToVTK %s" % f, ref, ours, 1e-6)
    c.check("sphToVTK default: zlib-compressed appended binary",
            ours.attrs.get("compressor") == "vtkZLibDataCompressor", str(ours.attrs.get("compressor")))
    asc = vtkxml.read_vtp(os.path.join(cdir("VTKascii"), f))
    compare("sphToVTK -ascii vs binary %s" % f, ours, asc, 1e-12)
compare_series("foamToVTK vs sphToVTK -time %s" % T, os.path.join(cdir("VTK"), seriesName),
               os.path.join(cdir("VTKsph"), seriesName))

# 3. All written times: foamToVTK, sphToVTK and sphFoam's run-time output
foamAll = sorted(os.listdir(cdir("VTKfoamAll")))
sphAll = sorted(os.listdir(cdir("VTKsphAll")))
c.check("all times: sphToVTK files = foamToVTK files", foamAll == sphAll, "(%s)" % " ".join(sphAll))
c.check("all times: sphFoam's files = sphToVTK files", runFiles == sphAll, "(%s)" % " ".join(runFiles))
for f in [x for x in sphAll if x.endswith(".vtp")]:
    ours = vtkxml.read_vtp(os.path.join(cdir("VTKsphAll"), f))
    compare("foamToVTK vs sphToVTK %s" % f, vtkxml.read_vtp(os.path.join(cdir("VTKfoamAll"), f)), ours, 1e-6)
    if f in runFiles:
        compare("sphFoam run vs sphToVTK %s" % f, ours, vtkxml.read_vtp(os.path.join(cdir("VTKrun"), f)),
                1e-12, exact=True)
s = compare_series("all times: foamToVTK vs sphToVTK", os.path.join(cdir("VTKfoamAll"), seriesName),
                   os.path.join(cdir("VTKsphAll"), seriesName))
compare_series("all times: sphFoam run vs sphToVTK", os.path.join(cdir("VTKsphAll"), seriesName),
               os.path.join(cdir("VTKrun"), seriesName))
c.check("series has every written time", [t for n, t in s] == [float(x) for x in times], str(times))

# 4. Re-converting an earlier time updates the series as foamToVTK does
#    (entries before it kept, later ones dropped)
t0 = times[0]
case.run("foamToVTK", "-time", t0, "-name", "VTKfoamAll", log="log.foamToVTK.again")
case.run("sphToVTK", "-time", t0, "-name", "VTKsphAll", log="log.sphToVTK.again")
compare_series("re-conversion of %s: foamToVTK vs sphToVTK" % t0, os.path.join(cdir("VTKfoamAll"), seriesName),
               os.path.join(cdir("VTKsphAll"), seriesName))

# 5. -fields selects point arrays (foamToVTK v1912 ignores -fields for clouds)
case.run("sphToVTK", "-time", T, "-name", "VTKfields", "-fields", "(U p)", log="log.sphToVTK.fields")
sel = vtkxml.read_vtp(os.path.join(cdir("VTKfields"), vtp[0]))
c.check("sphToVTK -fields '(U p)'", [a.name for a in sel.point_data] == ["p", "U"],
        "(%s)" % " ".join(a.name for a in sel.point_data))

c.finish()
