# This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).
"""The damBreakBox3D tutorial (SPHERIC Test 2, Kleefsman et al. 2005),
short: ./Allrun -test on a copy (dx = H/8, to t = 0.6 s, past the first
impact on the box).  Mass is conserved exactly, no fluid particle is beyond
a wall surface of the tank or the box, nothing is NaN, and the water front
reaches the box face: the first peak of P1 (z = 0.021 m on the face) is
within 0.1 s of the experiment's (0.415 s), the arrival of the water at
P1 (p > 0.1 rho g H) within 0.05 s of the experiment's (0.394 s), the
peak's value within 25 % of the experiment's (11.24 kPa), and the depths
at the gauges H2 and H4 within an RMS of 0.15 H and 0.03 H of the
measured ones over the run.  All of these are the simulation's numbers
(validation/compare.py on the run) against Kleefsman et al.'s.
"Beyond a wall surface" is past the first wall-particle layer (dx/2 behind
the surface), as in damBreak2D."""
import os, sys, shutil, subprocess, math, re
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "lib"))
from sphcase import Case, Checks, np, ROOT, REFDATA, need_refdata

need_refdata(os.path.join(REFDATA, "spheric_test2_kleefsman2005_exp.dat"))
src = os.path.join(ROOT, "tutorials", "damBreakBox3D")
case = Case("damBreakBox3D")
shutil.rmtree(case.path)
shutil.copytree(src, case.path, ignore=shutil.ignore_patterns(
    "0", "[0-9]*", "log.*", "postProcessing", "VTK", "*.orig", "compare.csv", "compare.png"))
r = subprocess.run([os.path.join(case.path, "Allrun"), "-test"], capture_output=True, text=True)
print(r.stdout[-3000:])
c = Checks()
c.check("Allrun -test succeeded", r.returncode == 0, "(exit %d)" % r.returncode)


def entry(dict_rel, key):
    """Value of an entry of the (Allrun-edited) copy, as floats."""
    out = subprocess.run(["foamDictionary", "-precision", "15", os.path.join(case.path, dict_rel),
                          "-entry", key, "-value"], capture_output=True, text=True).stdout
    return [float(v) for v in re.findall(r"[-+0-9.eE]+", out)]


# Wall surfaces of the discrete geometry: the tank interior (the hole of the
# tank region) and the box, half a spacing in front of the wall particles
dx = entry("constant/sphProperties", "dx")[0]
hole = entry("system/sphSetParticlesDict", "regions/tank/holes")
tlo, thi = np.array(hole[0:3]), np.array(hole[3:6])
blo = np.array(entry("system/sphSetParticlesDict", "regions/box/min"))
bhi = np.array(entry("system/sphSetParticlesDict", "regions/box/max"))

times = case.times()
m0 = n0 = None
nan = 0
depth = -np.inf     # largest distance beyond a wall surface [m] (< 0: inside)
for t, name in times:
    cl = case.cloud(name, fields=("mass", "type", "U", "rho", "p"))
    fl = cl["type"] == 0
    x = cl["positions"][fl]
    if m0 is None:
        m0, n0 = math.fsum(cl["mass"][fl]), int(fl.sum())
    nan += int((~np.isfinite(x)).sum() + (~np.isfinite(cl["U"][fl])).sum()
               + (~np.isfinite(cl["p"][fl])).sum() + (~np.isfinite(cl["rho"][fl])).sum())
    # tank: beyond the floor or a side wall (the top is open)
    out_tank = np.max(np.column_stack([tlo[0] - x[:, 0], x[:, 0] - thi[0],
                                       tlo[1] - x[:, 1], x[:, 1] - thi[1],
                                       tlo[2] - x[:, 2]]), axis=1)
    # box: the depth of a particle inside it is its distance to the nearest face
    in_box = np.min(np.column_stack([x[:, 0] - blo[0], bhi[0] - x[:, 0],
                                     x[:, 1] - blo[1], bhi[1] - x[:, 1],
                                     bhi[2] - x[:, 2]]), axis=1)
    depth = max(depth, out_tank.max(), in_box.max())
    mlast, nlast = math.fsum(cl["mass"][fl]), int(fl.sum())
c.check("ran to t = 0.6 s", times and times[-1][0] > 0.6 - 1e-9,
        "(%d writes, last %s)" % (len(times), times[-1][1] if times else "none"))
c.check("fluid mass exact", n0 is not None and mlast == m0 and nlast == n0,
        "(%s -> %s particles, mass %.17g -> %.17g)" % (n0, nlast, m0 or 0, mlast if n0 else 0))
# "Beyond a wall surface" as in damBreak2D: past the first layer of wall
# particles, half a spacing behind the surface.  sphFoam's wall guard puts
# a particle that crossed a surface back onto it, but its wall normal (the
# kernel-gradient sum of the wall particles) is poor at the edges of the
# box (2 x 6 x 2 particles at this dx): particles end up to 0.29 dx behind
# the box faces and 0.1 dx behind the side walls (0.31 and 0.17 dx in the
# full run at H/10), still in front of the wall particles
c.check("no fluid particle beyond a wall surface (tank or box)", depth < 0.5*dx,
        "(deepest %.3g dx behind a surface, limit 0.5 dx: the first wall particles)" % (depth/dx))
c.check("no NaN", nan == 0)

r = subprocess.run(["/usr/bin/python3", os.path.join(case.path, "validation", "compare.py"),
                    case.path, "--no-plot"], capture_output=True, text=True)
print(r.stdout)
c.check("validation/compare.py ran", r.returncode == 0, "(exit %d)" % r.returncode)
m = {}
for line in r.stdout.splitlines():
    w = line.split()
    if len(w) > 2 and w[0] == "metric":
        m[w[1]] = dict(zip(w[2::2], w[3::2]))


def val(name, key):
    try:
        return float(m[name][key])
    except (KeyError, ValueError):
        return float("nan")


tpk, tpk_e = val("P1peakTime", "sim"), val("P1peakTime", "exp")
ta, ta_e = val("P1arrival", "sim"), val("P1arrival", "exp")
c.check("first P1 peak within 0.1 s of the experiment's", abs(tpk - tpk_e) <= 0.1,
        "(sim %.4f s, exp %.4f s, difference %+.4f s)" % (tpk, tpk_e, tpk - tpk_e))
# The peak alone does not locate the front: a probe moved 0.3 m upstream
# of the face still peaks at 0.415 s (the reflection of the impact passes
# it), so the arrival (p > 0.1 rho g H = 540 Pa) is checked too, within
# 0.05 s: about 0.2 m of front travel at the ~4 m/s the front has near the
# box, less than the probe's reach (the kernel support 4 dx = 0.275 m);
# the simulated front is late by about 0.02 s at H/8 and H/10.  Checked to
# fail: g = 6.87 m/s^2 (arrival +0.108 s, peak +0.131 s), P1 0.3 m upstream
# (arrival -0.079 s; the peak passes)
c.check("water front at the box face (P1 arrival) within 0.05 s of the experiment's",
        abs(ta - ta_e) <= 0.05, "(sim %.4f s, exp %.4f s, difference %+.4f s)" % (ta, ta_e, ta - ta_e))
# The first impact's load: the simulated P1 peak against the measured
# 11.24 kPa within 25 % (H/8 gives 9.99 kPa, -11 %).  The depths the wave
# gauges record over 0-0.6 s: at H2 (x = 0.992 m, on the front's path to
# the box) RMS below 0.15 H (H/8: 0.089 H, mostly the front's lag), at H4
# (x = 2.638 m, in the draining reservoir) below 0.03 H (0.013 H)
pk, pk_e = val("P1peak", "sim"), val("P1peak", "exp")
c.check("first P1 peak pressure within 25 % of the experiment's", abs(pk/pk_e - 1) <= 0.25,
        "(sim %.0f Pa, exp %.0f Pa, %+.1f %%)" % (pk, pk_e, 100*(pk/pk_e - 1)))
h2, h4 = val("H2rms", "relH"), val("H4rms", "relH")
c.check("depth at H2 (x = 0.992 m): RMS error against the experiment below 0.15 H", h2 < 0.15,
        "(%.4f H over t = %s-%s s)" % (h2, m.get("H2rms", {}).get("tmin"), m.get("H2rms", {}).get("tmax")))
c.check("depth at H4 (x = 2.638 m, the reservoir): RMS error against the experiment below 0.03 H", h4 < 0.03,
        "(%.4f H)" % h4)
c.finish()
