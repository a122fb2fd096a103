# This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).
"""A plane Poiseuille channel driven by its ends (no periodic direction, no
body force): a velocity inlet with the parabolic profile
u = 6 U y (H - y)/H^2 (mean U = 1 m/s, H = 1 m) and a pressure outlet
(p = 0), 2 H long, Re = U H/nu = 10, dx = H/20, no-slip Adami walls.
After 4 s (the profile everywhere from the start; 2 flow-through times):
  - the profile at mid-length within 2 % of the analytic one (RMS of the
    particles' u over U_max);
  - the pressure drop along the channel that of Poiseuille,
    dp/dx = -12 rho nu U/H^2, within 5 %;
  - the mass flux in equals the flux out within 0.5 % over the last 2 s
    (function object sphOpenBoundaries; the domain's mass is what came in
    less what went out, to round-off), the particle count within 1 % of
    its mean over the run;
  - ids unique; particles made and deleted, counted in the log;
  - a restart at 2 s reproduces the run at 3 s: the same particles (the
    ids of those made since included), positions within 1e-9 m;
  - 3D: the same channel between two plates, periodic across, n = 10,
    with the non-reflecting outlet:
    profile within 3 %, flux in equals out within 2 % (a cross-section
    is 90 particles: the domain's mass moves by a few of them), the
    inflow rho U H W within 2 %.
Started from rest instead (SPH_CHANNEL_REST=1, SPH_CHANNEL_T=12): the
profile 1.7 %, dp/dx -1.9 %, and the particle count grows by 3 % while
the flow starts (the lanes of the particles break up)."""
import os, sys, re, math
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "lib"))
from sphcase import Case, Checks, np, sphio, restart_copy
from openStream import poiseuille_sph, poiseuille_particles

H, L, U, nu, rho0, c0 = 1.0, 2.0, 1.0, 0.1, 1000.0, 20.0
n = int(os.environ.get("SPH_CHANNEL_N", "20"))
dx = H/n
layers = 4
T = float(os.environ.get("SPH_CHANNEL_T", "4"))
rest = os.environ.get("SPH_CHANNEL_REST", "0") == "1"
sph, profile = poiseuille_sph(dx, layers)
fo = {"fluxes": {"type": "sphOpenBoundaries", "libs": ("SPH",), "writeControl": "timeStep", "writeInterval": 20,
                 "log": False}}
case = Case("openChannel")
case.setup({"endTime": T, "writeInterval": 0.5, "maxCo": 0.25, "writeFormat": "binary", "functions": fo}, sph,
           poiseuille_particles(dx, layers, profile if not rest else "\"vector(0, 0, 0)\""), g=(0, 0, 0))
case.run("sphSetParticles")
case.run("sphFoam")
c = Checks()
log = case.log()
print("\n".join(l for l in log.split("\n") if "open boundar" in l.lower())[-600:])

times = case.times()
tn = times[-1][1]
cl = case.cloud(tn, fields=("U", "p", "type", "origId", "mass", "openBoundary"))
fl = (cl["type"] == 0) & (cl["openBoundary"] < 0)
x, y = cl["positions"][:, 0], cl["positions"][:, 1]
mid = fl & (np.abs(x - L/2) < 2*dx)
ua = 6*U*y[mid]*(H - y[mid])/H**2
err = math.sqrt(np.mean((cl["U"][mid, 0] - ua)**2))/(1.5*U)
print("  profile at x = L/2: RMS %.4f of U_max over %d particles" % (err, mid.sum()))
c.check("steady profile at mid-length within 2 % of Poiseuille's", err < 0.02, "(%.2f %%)" % (100*err))

# pressure drop: a line fit of p over the fluid away from the ends
core = fl & (x > 0.25*L) & (x < 0.75*L)
slope = np.polyfit(x[core], cl["p"][core], 1)[0]
theory = -12*rho0*nu*U/H**2
print("  dp/dx %.2f Pa/m against %.2f (%+.2f %%)" % (slope, theory, 100*(slope/theory - 1)))
c.check("pressure gradient that of Poiseuille within 5 %", abs(slope/theory - 1) < 0.05,
        "(%+.2f %%)" % (100*(slope/theory - 1)))

rows = sphio.read_table(os.path.join(case.path, "postProcessing", "fluxes", "0", "openBoundaries.dat"))
late = rows[:, 0] >= T - 2
t0, t1 = rows[late, 0][0], rows[late, 0][-1]
fin = (rows[late, 2][-1] - rows[late, 2][0])/(t1 - t0)
fout = -(rows[late, 5][-1] - rows[late, 5][0])/(t1 - t0)
expect = rho0*U*H
print("  mass flux in %.2f, out %.2f kg/s/m (rho U H = %.0f); in - out %.3f %%" % (fin, fout, expect,
                                                                                  100*(fin - fout)/fin))
acc = np.abs(rows[:, 1] - rows[0, 1] - rows[:, 2] - rows[:, 5]).max()/rows[0, 1]
c.check("mass flux in equals out within 0.5 % at steady state; the domain's mass is what came in less what"
        " went out (1e-12)", abs(fin - fout) < 0.005*fin and acc < 1e-12,
        "(%.3f %%, %.1e)" % (100*(fin - fout)/fin, acc))
c.check("mass flux in within 2 % of rho U H", abs(fin/expect - 1) < 0.02, "(%+.2f %%)" % (100*(fin/expect - 1)))
counts = []
for t, name in times:
    cc = case.cloud(name, fields=("type",))
    counts.append((cc["type"] == 0).sum())
counts = np.array(counts)
spread = np.abs(counts - counts.mean()).max()/counts.mean()
print("  fluid particles (buffers included) %d..%d, mean %.1f" % (counts.min(), counts.max(), counts.mean()))
c.check("particle count within 1 % of its mean", spread < 0.01, "(%.2f %%)" % (100*spread))
c.check("ids unique", len(np.unique(cl["origId"])) == len(cl["origId"]))
m = re.findall(r"open boundaries: (\d+) particles made, (\d+) deleted", log)
c.check("particles made and deleted (counted in the log)", m and int(m[-1][0]) > 100 and int(m[-1][1]) > 100,
        "(%s made, %s deleted)" % m[-1] if m else "")

# restart at 2 s: the particles at 3 s (ids of the particles made
# included) as the uninterrupted run's
rc = restart_copy(case, "openChannel_restart", 2.0, 3.0)
ta = dict((round(t, 6), k) for t, k in case.times())[3.0]
tb = dict((round(t, 6), k) for t, k in rc.times())[3.0]
fa = case.cloud(ta, fields=("origId", "U", "openBoundary"))
fb = rc.cloud(tb, fields=("origId", "U", "openBoundary"))
oa, ob = np.argsort(fa["origId"]), np.argsort(fb["origId"])
same_ids = len(oa) == len(ob) and (fa["origId"][oa] == fb["origId"][ob]).all()
dp = np.abs(fa["positions"][oa] - fb["positions"][ob]).max() if same_ids else float("inf")
dflag = (fa["openBoundary"][oa] != fb["openBoundary"][ob]).sum() if same_ids else -1
print("  restart at 2 s: %d and %d particles at 3 s, same ids %s, positions within %.1e m, %d buffer flags differ"
      % (len(oa), len(ob), same_ids, dp, dflag))
c.check("restart at 2 s reproduces t = 3 s (the same ids, positions within 1e-9 m, the same buffers)",
        same_ids and dp < 1e-9 and dflag == 0, "(%.1e m)" % dp)

# 3D: the channel between two plates, periodic across (z), n = 10
n3, W3 = 10, 0.9
dx3 = H/n3
sph3 = dict(sph)
# (the 3D outlet is the non-reflecting one: its invariants in bins across a plane)
sph3["openBoundaries"] = {"inlet": sph["openBoundaries"]["inlet"],
                          "outlet": dict(sph["openBoundaries"]["outlet"], nonReflecting=True, lInf=10.0)}
sph3.update({"dimension": 3, "dx": dx3,
             "domain": {"min": (-(layers + 6)*dx3, -(layers + 2)*dx3, 0),
                        "max": (L + (layers + 6)*dx3, H + (layers + 2)*dx3, W3), "periodic": ["z"]}})
case3 = Case("openChannel3D")
ext3 = (layers + 4)*dx3
case3.setup({"endTime": 2.0, "writeInterval": 0.5, "maxCo": 0.25, "writeFormat": "binary", "functions": fo}, sph3,
            {"regions": {
                "bottom": {"type": "wall", "min": (-ext3, -layers*dx3, 0), "max": (L + ext3, 0, W3)},
                "top": {"type": "wall", "min": (-ext3, H, 0), "max": (L + ext3, H + layers*dx3, W3)},
                "water": {"type": "fluid", "min": (-layers*dx3, 0, 0), "max": (L + layers*dx3, H, W3),
                          "velocity": {"type": "expression", "U": profile}}}},
            g=(0, 0, 0))
case3.run("sphSetParticles")
case3.run("sphFoam")
cl = case3.cloud(case3.times()[-1][1], fields=("U", "type", "origId", "openBoundary"))
fl = (cl["type"] == 0) & (cl["openBoundary"] < 0)
x, y = cl["positions"][:, 0], cl["positions"][:, 1]
mid = fl & (np.abs(x - L/2) < 2*dx3)
err3 = math.sqrt(np.mean((cl["U"][mid, 0] - 6*U*y[mid]*(H - y[mid])/H**2)**2))/(1.5*U)
rows = sphio.read_table(os.path.join(case3.path, "postProcessing", "fluxes", "0", "openBoundaries.dat"))
late = rows[:, 0] >= 0.5
fin = (rows[late, 2][-1] - rows[late, 2][0])/(rows[late, 0][-1] - rows[late, 0][0])
fout = -(rows[late, 5][-1] - rows[late, 5][0])/(rows[late, 0][-1] - rows[late, 0][0])
# the accounting: what came in less what went out is the domain's gain
acc3 = np.abs(rows[:, 1] - rows[0, 1] - rows[:, 2] - rows[:, 5]).max()/rows[0, 1]
print("  3D: profile RMS %.4f of U_max; flux in %.2f, out %.2f kg/s (rho U H W = %.0f)" % (err3, fin, fout,
                                                                                        rho0*U*H*W3))
c.check("3D (n = 10): profile within 3 %, flux in equals out within 2 % (a cross-section is 90 particles) and"
        " is rho U H W within 2 %, the domain's mass what came in less what went out (1e-12), ids unique",
        err3 < 0.03 and abs(fin - fout) < 0.02*fin and abs(fin/(rho0*U*H*W3) - 1) < 0.02 and acc3 < 1e-12
        and len(np.unique(cl["origId"])) == len(cl["origId"]),
        "(%.2f %%, %.2f %%, %+.2f %%, %.1e)" % (100*err3, 100*(fin - fout)/fin, 100*(fin/(rho0*U*H*W3) - 1), acc3))
c.finish()
