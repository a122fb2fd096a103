# This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).
"""The cylinderFlow tutorial's first 1.5 s (the full run, to 8 s and 12
minutes, is its Allrun, whose results validation/cylinder.csv and .png are
committed): the same case (Schaefer and Turek's 2D-2, Re = 100, blockage
0.244, D/dx = 20, the inflow ramped up over 1 s, the non-reflecting
outlet), before the vortex street forms:
  - the drag of the attached wake over t = 1.2..1.5 s within 10 % of the
    benchmark's c_D,max 3.23 (the mean of the periodic state, 2 % above
    the steady wake's in the full run);
  - the inflow's mass flux that of the profile (rho U H = 0.41 kg/s/m)
    within 2 % over 1.2..1.5 s, the domain's mass what came in less what
    went out (1e-12), its mass over rho0 within 2 % of the channel's area
    less the cylinder's (no voids in the wake);
  - particles made and deleted, counted in the log; ids unique.
(Shorter versions do not shed at all: at D/dx = 10 or 12.5 the force's
noise is as large as the lift.)"""
import os, sys, re, shutil
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "lib"))
from sphcase import Case, Checks, ROOT, np, sphio

T = float(os.environ.get("SPH_CYLINDER_T", "1.5"))
case = Case("cylinderFlow")
shutil.rmtree(case.path)
shutil.copytree(os.path.join(ROOT, "tutorials", "cylinderFlow"), case.path,
                ignore=shutil.ignore_patterns("0", "[0-9].*", "[1-9]*", "log.*", "postProcessing", "VTK"))
p = os.path.join(case.path, "system", "controlDict")
s = open(p).read()
if "endTime         8;" not in s:
    raise SystemExit("FAIL: no 'endTime 8' in the tutorial's controlDict")
open(p, "w").write(s.replace("endTime         8;", "endTime         %g;" % T).replace(
    "writeInterval   1;", "writeInterval   0.5;"))
case.run("sphPacking")
case.run("sphFoam")
c = Checks()
U, D, H, rho = 1.0, 0.1, 0.41, 1.0
rows = sphio.read_table(os.path.join(case.path, "postProcessing", "cylinderForce", "0", "force.dat"))
w = rows[:, 0] >= T - 0.3
cd = 2*rows[w, 1]/(rho*U**2*D)
print("  c_D over t = %.1f..%.1f s: mean %.4f (min %.4f, max %.4f)" % (T - 0.3, T, cd.mean(), cd.min(), cd.max()))
c.check("drag of the attached wake within 10 % of 3.23", abs(cd.mean()/3.23 - 1) < 0.10, "(%.4f)" % cd.mean())
fl = sphio.read_table(os.path.join(case.path, "postProcessing", "fluxes", "0", "openBoundaries.dat"))
late = fl[:, 0] >= T - 0.3
fin = (fl[late, 2][-1] - fl[late, 2][0])/(fl[late, 0][-1] - fl[late, 0][0])
acc = np.abs(fl[:, 1] - fl[0, 1] - fl[:, 2] - fl[:, 5]).max()/fl[0, 1]
cl = case.cloud(case.times()[-1][1], fields=("rho", "mass", "type", "origId", "openBoundary"))
dom = (cl["type"] == 0) & (cl["openBoundary"] < 0)
vol = cl["mass"][dom].sum()/rho
area = 2.2*H - np.pi*(D/2)**2
print("  inflow %.4f kg/s/m (rho U H = %.2f); domain: mass/rho0 %.5f m^2 against %.5f; accounting %.1e"
      % (fin, rho*U*H, vol, area, acc))
c.check("inflow's mass flux within 2 % of rho U H, the domain's mass what came in less what went out (1e-12),"
        " the particles' mass over rho0 within 2 % of the domain's area", abs(fin/(rho*U*H) - 1) < 0.02 and acc < 1e-12
        and abs(vol/area - 1) < 0.02, "(%+.2f %%, %.1e, %+.2f %%)" % (100*(fin/(rho*U*H) - 1), acc,
                                                                       100*(vol/area - 1)))
m = re.findall(r"open boundaries: (\d+) particles made, (\d+) deleted", case.log())
c.check("particles made and deleted (counted in the log), ids unique",
        bool(m) and int(m[-1][0]) > 1000 and int(m[-1][1]) > 1000
        and len(np.unique(cl["origId"])) == len(cl["origId"]), "(%s made, %s deleted)" % m[-1] if m else "")
c.finish()
