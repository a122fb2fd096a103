# This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).
"""The real ParaView (Debian's pvpython, under xvfb-run) reads sphFoam's
output: the cloud's .vtp.series (written by sphFoam, 'writeVTK yes') and the
case through ParaView's built-in OpenFOAM reader (case.foam with a background
blockMesh, Skip Zero Time off).  Particle counts, array names and the number
of time steps must match what the solver wrote, the range of the pressure
and of the density ParaView reads must be the solver's (the time
directories, read with tools/python/sphio; relative 1e-6 of the largest
|value|: the OpenFOAM reader may hold single precision), and a PNG of the
dam break at T = t sqrt(2g/a) = 2 coloured by pressure is rendered."""
import os, sys, json, shutil, subprocess
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "lib"))
from sphcase import Case, Checks, np, ROOT
from smallDamBreak import small_dam_break, add_background_mesh

c = Checks()
pvpython = shutil.which("pvpython")
xvfb = shutil.which("xvfb-run")
c.check("pvpython and xvfb-run installed (etc/bootstrap)", pvpython and xvfb, "(%s, %s)" % (pvpython, xvfb))
if not (pvpython and xvfb):
    c.finish()

def pv_run(script, *args):
    """pvpython under its own virtual X server; a display number of our own
    (xvfb-run -a can pick the same one as a concurrent run); ParaView 5.11
    now and then loses its fresh X server connection at start-up under load
    ("bad X server connection"), so up to four attempts"""
    import time
    for attempt in range(4):
        if attempt:
            time.sleep(2)
        n = 100 + (os.getpid()*7 + attempt*131) % 800
        r = subprocess.run([xvfb, "-n", str(n), "-s", "-screen 0 1600x1200x24", pvpython,
                            os.path.join(ROOT, "tools", "paraview", script)] + list(args),
                           capture_output=True, text=True, timeout=600)
        if r.returncode == 0:
            break
    return r


a = 0.05715
tT2 = 2/np.sqrt(2*9.81/a)          # T = 2
case = small_dam_break("paraviewCheck", endTime=tT2, writeInterval=tT2/4,
                       control_changes={"writeVTK": True})
add_background_mesh(case)
case.run("sphSetParticles")
case.run("sphFoam")
case.run("blockMesh")

written = case.times()                       # (t, name), 0 included
clouds = {name: case.cloud(name, fields=("p", "rho")) for t, name in written}
counts = {name: len(cl["positions"]) for name, cl in clouds.items()}
RANGE_FIELDS = ("p", "rho")


def range_error(seen, name):
    """Largest difference between ParaView's [min, max] of p and rho and the
    solver's at the time name, relative to the field's largest |value|
    (inf where ParaView gave none)."""
    worst = 0.0
    for fld in RANGE_FIELDS:
        v = clouds[name][fld]
        r = (seen or {}).get(fld)
        if r is None or len(v) == 0:
            return np.inf
        scale = max(np.abs(v).max(), 1e-300)
        worst = max(worst, abs(r[0] - v.min())/scale, abs(r[1] - v.max())/scale)
    return worst
want = {"U", "p", "rho", "mass", "type", "origId"}

r = pv_run("inspectCase.py", case.path)
print(r.stdout[-3000:], r.stderr[-3000:])
c.check("pvpython inspectCase ran", r.returncode == 0, "(exit %d)" % r.returncode)
try:
    info = json.loads(r.stdout.strip().splitlines()[-1])
except Exception:
    info = {"series": [], "foam": []}

# the series: one entry per write of sphFoam (time 0 is the input, not written by it)
later = [(t, n) for t, n in written if t > 0]
ser = info["series"]
c.check("series time steps = sphFoam's writes", len(ser) == len(later), "(%d vs %d)" % (len(ser), len(later)))
ok_counts = len(ser) == len(later) and all(
    abs(s["time"] - t) < 1e-9 and s["points"] == counts[n] and s["cells"] == counts[n]
    for s, (t, n) in zip(ser, later))
c.check("series: particle (and vertex cell) counts per time", ok_counts,
        str([(s["time"], s["points"]) for s in ser]))
c.check("series: point arrays", ser and all(want <= set(s["arrays"]) for s in ser),
        str(ser[-1]["arrays"] if ser else None))
err = [range_error(s.get("ranges"), n) for s, (t, n) in zip(ser, later)]
c.check("series: range of p and rho per time = the solver's (relative 1e-6)",
        len(ser) == len(later) and max(err, default=np.inf) < 1e-6,
        "(worst %.1e; p at %s: ParaView %s, sphFoam [%.6g, %.6g])" % (
            max(err, default=np.inf), later[-1][1] if later else "-",
            ser[-1].get("ranges", {}).get("p") if ser else None,
            clouds[written[-1][1]]["p"].min(), clouds[written[-1][1]]["p"].max()))

foam = info["foam"]
c.check("case.foam: every time directory (0 included)", len(foam) == len(written),
        "(%d vs %d)" % (len(foam), len(written)))
ok_counts = len(foam) == len(written) and all(
    abs(f["time"] - t) < 1e-9 and f["points"] == counts[n] for f, (t, n) in zip(foam, written))
c.check("case.foam: lagrangian particle counts per time", ok_counts,
        str([(f["time"], f["points"]) for f in foam]))
c.check("case.foam: lagrangian arrays", foam and all(want <= set(f["arrays"]) for f in foam),
        str(foam[-1]["arrays"] if foam else None))
err = [range_error(f.get("ranges"), n) for f, (t, n) in zip(foam, written)]
c.check("case.foam: range of p and rho per time = the solver's (relative 1e-6)",
        len(foam) == len(written) and max(err, default=np.inf) < 1e-6,
        "(worst %.1e)" % max(err, default=np.inf))

png = os.path.join(case.path, "damBreak_T2_p.png")
series = os.path.join(case.path, "VTK", "lagrangian", "particles", "particles.vtp.series")
r = pv_run("renderCloud.py", series, str(tT2), "p", png, "dam break, T = 2")
print(r.stdout[-1000:], r.stderr[-1000:])
ok = r.returncode == 0 and os.path.exists(png)
detail = ""
if ok:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    img = plt.imread(png)
    colourful = np.abs(img[..., 0] - img[..., 2]).max()     # pressure colours, not a blank frame
    ok = img.shape[0] >= 600 and colourful > 0.3
    detail = "(%dx%d, colour range %.2f)" % (img.shape[1], img.shape[0], colourful)
c.check("PNG of the dam break at T = 2 coloured by p", ok, detail)
c.finish()
