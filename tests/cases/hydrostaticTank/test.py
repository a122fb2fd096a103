# This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).
"""Hydrostatic tank (Adami et al. 2012 wall condition and set-up: fluid at
rest, gravity ramped up over tRamp): after settling, the pressure along the
vertical centre line (Shepard-interpolated from the particles) is within
2 % of rho0 g H of the exact profile rho0 g (H - y), and the spurious
velocity (largest particle speed) is below 1 % of sqrt(g H), with the
density diffusion of Antuono et al. 2010 and of Fourtakas et al. 2019 (both
free of the hydrostatic part); Molteni-Colagrossi, which is not, drifts
more than Fourtakas."""
import os, sys
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "lib"))
from sphcase import Checks, np
from hydrostaticTankCase import tank_case, W, H, g, rho0
from kernels import wendland_c2

n = int(os.environ.get("SPH_TANK_NH", "25"))
dx = H/n
tEnd = float(os.environ.get("SPH_TANK_TEND", "2.0"))
hdx = float(os.environ.get("SPH_TANK_HDX", "2.0"))

def run(diffusion):
    case = tank_case("hydrostaticTank_" + diffusion, n, tEnd, tEnd/4, hdx=hdx, diffusion=diffusion)
    case.run("sphSetParticles")
    case.run("sphFoam")

    t, name = case.times()[-1]
    cl = case.cloud(name)
    fl = cl["type"] == 0
    x, y = cl["positions"][fl, 0], cl["positions"][fl, 1]
    p = cl["p"][fl]
    V = cl["mass"][fl]/cl["rho"][fl]
    hk = hdx*dx


    # Shepard interpolation on the centre line, from half a support above the
    # bottom to the same below the surface
    Hs = y.max() + dx/2
    ys = np.linspace(hk, Hs - 2*hk, 15)
    err = []
    print("  t = %g s (t sqrt(g/H) = %.1f); surface at %.4f" % (t, t*np.sqrt(g/H), Hs))
    for yy in ys:
        w = wendland_c2(np.hypot(x - W/2, y - yy), hk)*V
        pp = (w*p).sum()/w.sum()
        err.append(abs(pp - rho0*g*(H - yy))/(rho0*g*H))
        print("    y = %.3f  p = %9.2f  exact %9.2f  (%.2f %%)" % (yy, pp, rho0*g*(H - yy), 100*err[-1]))
    err = np.array(err)
    umax = np.sqrt((cl["U"][fl]**2).sum(axis=1)).max()
    inside = (x > 0) & (x < W) & (y > 0)
    return err.max(), umax, inside.all()


c = Checks()
res = {}
for diffusion in ["antuono", "fourtakas", "molteniColagrossi"]:
    print("  densityDiffusion %s" % diffusion)
    res[diffusion] = run(diffusion)
for diffusion in ["antuono", "fourtakas"]:
    e, umax, inside = res[diffusion]
    c.check("%s: pressure within 2 %% of rho0 g H" % diffusion, e < 0.02, "(max %.2f %%)" % (100*e))
    c.check("%s: spurious velocity below 1 %% of sqrt(gH)" % diffusion, umax < 0.01*np.sqrt(g*H),
            "(max |U| = %.2e = %.2f %% of sqrt(gH))" % (umax, 100*umax/np.sqrt(g*H)))
    c.check("%s: no fluid particle in the walls" % diffusion, inside)
# The hydrostatic correction is what keeps the tank at rest: the plain
# Molteni-Colagrossi term diffuses the hydrostatic density gradient itself
c.check("fourtakas drifts less than molteniColagrossi (hydrostatic part removed)",
        res["fourtakas"][0] < res["molteniColagrossi"][0],
        "(%.2f %% against %.2f %%)" % (100*res["fourtakas"][0], 100*res["molteniColagrossi"][0]))
c.finish()
