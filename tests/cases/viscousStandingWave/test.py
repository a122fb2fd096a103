# This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).
"""Viscous standing gravity wave: decay rate and period against linear
theory.

Set-up: a 2D tank periodic in x, one wavelength lambda = 1 m long (k = 2
pi), depth H = 0.5 m (kH = pi), water rho0 = 1000, g = 9.81, kinematic
viscosity nu = 2e-3 m^2/s, an Adami wall at the bottom (free slip, so that
no bottom boundary layer adds to the damping; the wave's velocity there is
1/cosh(kH) = 9 % of the surface's), a free surface on top.  The start
state is the linear standing wave eta = a cos(kx) sin(omega t) at t = 0: a
flat surface, the hydrostatic pressure (phi_t = 0 at that phase) and the
velocity of the potential phi = a omega/(k sinh kH) cosh(ky) cos(kx),

    u = -a omega cosh(ky)/sinh(kH) sin(kx),  v = a omega sinh(ky)/sinh(kH) cos(kx)

(y from the bottom), with ka = 0.05 (a = 8 mm: the nonlinear frequency
shift is O((ka)^2) = 0.25 %).  It runs 4 inviscid periods T0 = 2 pi/omega0,
omega0 = sqrt(g k tanh kH) = 7.836 1/s, written 20 times a period.

What is measured: the modal velocity amplitude q(t) = sum m u.Phi /
sum m |Phi|^2 over the fluid (Phi the mode shape above, at the particles'
positions), fitted with c + exp(-gamma t)(A cos(omega t) + B sin(omega t))
(variable projection, tests/cases/lib/dampedFit.py).  gamma is the decay
rate of the AMPLITUDE (velocity and elevation alike), which is what is
compared; the kinetic energy's envelope (fitted with exp(-Gamma t), Gamma
= 2 gamma) and the surface elevation of the top row of particles (tracked
by origId, projected on cos(kx)) are fitted too and printed, not asserted.

Theory: Lamb (Hydrodynamics, arts. 348-349).  To leading order in 1/Re
(Re = omega/(nu k^2) = 99 here) the amplitude decays as exp(-2 nu k^2 t)
(energy exp(-4 nu k^2 t)); with a free-slip bottom this holds at any depth
(Lamb's irrotational dissipation mu int d(q^2)/dn dS has no bottom
part: v = 0 and u_y = 0 there).  At Re = 99 the vortical surface layer lowers the
rate by 7 %, O(Re^-1/2), so the reference is the root of Lamb's exact
linear dispersion relation (art. 349, deep water, with g k tanh(kH) for g k;
the finite depth changes it by O(exp(-2kH)) = 0.2 %)

    (s + 2 nu k^2)^2 + g k tanh(kH) = 4 nu^2 k^3 m,  m^2 = k^2 + s/nu,

s = -gamma_L + i omega_L: gamma_L = 0.1467 1/s (2 nu k^2 = 0.1579),
omega_L = 7.825 1/s.  The period is compared with 2 pi/omega0 from
sqrt(g k tanh kH) (the viscous shift, -0.14 %, is printed).  Targets
(the physics, not the scheme's present accuracy): the amplitude decay rate
within 5 % of gamma_L and the period within 1 % of T0.  A numerical
damping of its own (the inviscid run, SPH_SW_NU=0) counts against the
first.

Default scheme: the row "free-surface waves" of doc/switches.md:
Wendland C2, h/dx 2, Tait c0 = 25 (> 10 sqrt(gH)), the Monaghan & Cleary
viscosity (monaghanCleary: the divergence of the whole viscous stress, which
at the free surface is what damps a wave; Colagrossi et al., Phys. Rev. E 87
(2013) 023302), Fourtakas density diffusion delta 0.1 with surfaceFade
(0.95 0.99), Adami walls, kickDriftKick, no shifting; 80 particles per
wavelength (40 over the depth; about 30-50 s), SPH_SW_FULL=1 100.

Measured (OMP_NUM_THREADS=1 on the shared 2-core machine):
    default n 80, monaghanCleary: gamma 0.1520 1/s = gamma_L + 3.67 %
        (passes), period 0.7997 s = T0 - 0.26 %
    n 40, monaghanCleary: gamma 0.1585 (+8.10 %), period +0.49 %: the
        scheme's own damping (the inviscid run below, 0.0133) on top of a
        viscous damping 0.1452 = gamma_L - 1 %; it falls with dx
    laminar (Morris) viscosity, SPH_SW_VISC=laminar, before the
        monaghanCleary model: n 40: gamma 0.0859 1/s = gamma_L - 41.4 %
        (FAILS), period 0.8049 s = T0 + 0.39 %; the energy envelope and
        the top-row elevation give the same rate (-41.5 %, -41.4 %)
    n 80 laminar:  gamma 0.0790 (-46.1 %), period -0.37 %
    full n 100 laminar (about 56 s): gamma 0.0782
        (-46.7 %), period 0.7981 s (-0.46 %)
    variations at n 40:
        SPH_SW_NU=0 (inviscid): gamma 0.0133 1/s, the scheme's own
            damping (4.2 % of the amplitude over the run, 9 % of gamma_L),
            period +0.35 %; so the viscous term gives 0.0726 = 0.49 gamma_L:
            about half the physical damping, and no better at n 80, 100.
            In a potential flow the viscous force nu lap u vanishes inside:
            the damping acts through the stress-free surface condition
            (the vortical layer it makes), which the viscous sum with the
            kernel truncated at the free surface plausibly misses (a
            cause not verified here)
        SPH_SW_VISC=artificial SPH_SW_ALPHA=0.0128 (nu = alpha h c0/8 =
            2e-3): gamma 0.0859 (-41.4 %), the same as laminar
        SPH_SW_SLIP=noSlip: gamma 0.0882 (-39.9 %; the bottom layer adds 3 %)
        SPH_SW_SHIFT=deltaPlus: gamma 0.0844 (-42.4 %), period +0.47 %
        SPH_SW_DIFF=none: unstable (kinetic energy x 700 by t = 3.2 s), all
            checks fail: the density diffusion is needed

Knobs (SPH_SW_*; unset = default): N (particles per wavelength), FULL=1,
KERNEL, HDX, C0, NU (0: inviscid, viscosity 'none'), VISC (type; artificial
takes SPH_SW_ALPHA), SHIFT (type word or block dict literal), SHIFT_A,
DIFF (type word or block), DIFF_DELTA, FADE (0 drops surfaceFade), PB
(backgroundPressure), SLIP (freeSlip | noSlip), SCHEME (timeScheme type),
PERIODS (run length in periods, 4), KA (ka, 0.05), TOL_DECAY (0.05),
TOL_PERIOD (0.01), EXTRA (dict literal merged into sphProperties, see
tests/cases/lib/schemeKnobs.py), NAME (case folder).
"""
import cmath
import os
import sys
import time
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "lib"))
from sphcase import Case, Checks, np  # noqa: E402
from schemeKnobs import env, block, extra, describe  # noqa: E402
from dampedFit import fit_damped_cosine, fit_damped_energy  # noqa: E402
from kernels import SUPPORT  # noqa: E402

P = "SW"
lam, H, g, rho0 = 1.0, 0.5, 9.81, 1000.0
k = 2*np.pi/lam
full = env(P, "FULL", 0, int) == 1
n = env(P, "N", 100 if full else 80, int)
hdx = env(P, "HDX", 2.0)
kernel = os.environ.get("SPH_SW_KERNEL") or "wendlandC2"
nu = env(P, "NU", 2e-3)
ka = env(P, "KA", 0.05)
c0 = env(P, "C0", 25.0)
periods = env(P, "PERIODS", 4.0)
tolDecay = env(P, "TOL_DECAY", 0.05)
tolPeriod = env(P, "TOL_PERIOD", 0.01)
if kernel not in SUPPORT:
    sys.exit("FAIL: SPH_SW_KERNEL=%s: unknown kernel (%s)" % (kernel, " ".join(SUPPORT)))
if n % 2 or n < 8 or hdx <= 0 or nu < 0 or not 0 < ka < 0.3 or periods < 1.5:
    sys.exit("FAIL: need SPH_SW_N even >= 8, SPH_SW_HDX > 0, SPH_SW_NU >= 0, 0 < SPH_SW_KA < 0.3, "
             "SPH_SW_PERIODS >= 1.5")

dx = lam/n
a = ka/k
omega0 = np.sqrt(g*k*np.tanh(k*H))
T0 = 2*np.pi/omega0
tEnd = periods*T0
A0 = a*omega0/np.sinh(k*H)        # velocity scale of the potential


def lamb_root(nu):
    """s = -gamma + i omega of (s + 2 nu k^2)^2 + g k tanh(kH) = 4 nu^2 k^3 m."""
    if nu == 0:
        return complex(0, omega0)
    gk = g*k*np.tanh(k*H)
    f = lambda s: (s + 2*nu*k*k)**2 + gk - 4*nu**2*k**3*cmath.sqrt(k*k + s/nu)
    s = complex(-2*nu*k*k, omega0)
    for _ in range(100):
        d = 1e-7*abs(s)
        ds = f(s)*d/(f(s + d) - f(s))
        s -= ds
        if abs(ds) < 1e-14*abs(s):
            break
    return s


sL = lamb_root(nu)
gammaL, omegaL = -sL.real, sL.imag
gamma0 = 2*nu*k*k

nl = int(np.ceil(SUPPORT[kernel]*hdx - 1e-9))
visc = {"type": "monaghanCleary", "nu": nu} if nu > 0 else {"type": "none"}
visc = block(P, "VISC", visc)
if visc["type"] == "artificial":
    visc.setdefault("alpha", env(P, "ALPHA", 0.02))
elif visc["type"] in ("laminar", "monaghanCleary"):
    visc.setdefault("nu", nu)
diff = block(P, "DIFF", {"type": "fourtakas", "delta": env(P, "DIFF_DELTA", 0.1), "surfaceFade": (0.95, 0.99)})
if env(P, "FADE", 1, int) == 0:
    diff.pop("surfaceFade", None)
shift = block(P, "SHIFT", {"type": "none"})
if os.environ.get("SPH_SW_SHIFT_A"):
    shift["A"] = env(P, "SHIFT_A", 1.0)
eos = {"type": "tait", "c0": c0, "Uref": A0*np.cosh(k*H)}
if os.environ.get("SPH_SW_PB"):
    eos["backgroundPressure"] = env(P, "PB", 0.0)
sph = {"dimension": 2, "dx": dx, "logInterval": 5000,
       "kernel": {"type": kernel, "hdx": hdx},
       "fluid": {"rho0": rho0, "equationOfState": eos, "viscosity": visc},
       "densityDiffusion": diff,
       "walls": {"type": "adami", "slip": os.environ.get("SPH_SW_SLIP") or "freeSlip"},
       "timeScheme": {"type": os.environ.get("SPH_SW_SCHEME") or "kickDriftKick"},
       "shifting": shift,
       "domain": {"min": (0, -nl*dx - 0.1, 0), "max": (lam, H + 0.5, 0), "periodic": ["x"]}}
sph = extra(P, sph)

name = os.environ.get("SPH_SW_NAME") or "viscousStandingWave" + ("" if n == 80 else "_n%d" % n)
case = Case(name)
U = "vector(%r*cosh(%r*y)*sin(%r*x), %r*sinh(%r*y)*cos(%r*x), 0)" % (-A0, k, k, A0, k, k)
case.setup(
    {"endTime": tEnd, "writeInterval": T0/20, "maxCo": 0.25},
    sph,
    {"hydrostatic": True, "freeSurface": H,
     "regions": {"bottom": {"type": "wall", "min": (0, -nl*dx, 0), "max": (lam, 0, 0)},
                 "water": {"type": "fluid", "min": (0, 0, 0), "max": (lam, H, 0),
                           "velocity": {"type": "expression", "U": '"%s"' % U}}}},
    g=(0, -g, 0))
print("standing wave: lambda %g, H %g (kH %.3f), ka %g, nu %g (Re = omega/(nu k^2) %.1f), n %d (dx %g), "
      "to %g periods" % (lam, H, k*H, ka, nu, omega0/(nu*k*k) if nu > 0 else np.inf, n, dx, periods))
print("  scheme: %s" % describe(sph))
print("  theory: omega0 %.5f (T0 %.5f s); Lamb exact: gamma_L %.5f, omega_L %.5f; 2 nu k^2 = %.5f"
      % (omega0, T0, gammaL, omegaL, gamma0))
case.run("sphSetParticles")
t0 = time.time()
rc = case.run("sphFoam", check=False)
wall = time.time() - t0

c = Checks()
times = case.times()
c.check("sphFoam ran to t = %.4g" % tEnd, rc == 0 and times and abs(times[-1][0] - tEnd) < 1e-6*tEnd,
        "(exit %d, last write %s)" % (rc, times[-1][1] if times else "none"))
if rc != 0 or not times:
    c.finish()

T, Q, KE, ETA = [], [], [], []
top0 = None
nFluid0 = None
finite = True
for t, tn in times:
    cl = case.cloud(tn, fields=("U", "mass", "type", "origId"))
    fl = cl["type"] == 0
    x, y = cl["positions"][fl, 0], cl["positions"][fl, 1]
    u, v, m = cl["U"][fl, 0], cl["U"][fl, 1], cl["mass"][fl]
    ids = cl["origId"][fl]
    finite &= bool(np.isfinite(cl["U"]).all() and np.isfinite(cl["positions"]).all())
    pu, pv = -np.cosh(k*y)*np.sin(k*x), np.sinh(k*y)*np.cos(k*x)
    Q.append((m*(u*pu + v*pv)).sum()/(m*(pu*pu + pv*pv)).sum())
    KE.append(0.5*(m*(u*u + v*v)).sum())
    if top0 is None:
        nFluid0 = fl.sum()
        top = y > H - dx
        top0 = dict(zip(ids[top], y[top]))
    sel = np.array([i in top0 for i in ids])
    y0 = np.array([top0[i] for i in ids[sel]])
    ETA.append(2*np.mean((y[sel] - y0)*np.cos(k*x[sel])))
    T.append(t)
T, Q, KE, ETA = map(np.array, (T, Q, KE, ETA))

fq = fit_damped_cosine(T, Q/Q[0], gammaL, omegaL)
fe = fit_damped_energy(T, KE/KE[0], 2*gammaL, omegaL)
fh = fit_damped_cosine(T, ETA/a, gammaL, omegaL)
period = 2*np.pi/fq["omega"]
# inviscid (SPH_SW_NU=0): the reference is no decay; the error is the
# amplitude lost over the run, exp(-gamma tEnd) against 1
errDecay = fq["gamma"]/gammaL - 1 if gammaL > 0 else 1 - np.exp(-fq["gamma"]*tEnd)
errPeriod = period/T0 - 1
print("  modal velocity amplitude: gamma %.5f 1/s (%s), omega %.5f, period %.5f s (%+.3f %% of T0), "
      "fit residual %.2e" % (fq["gamma"], "%+.2f %% of gamma_L, %+.2f %% of 2 nu k^2" % (
          100*errDecay, 100*(fq["gamma"]/gamma0 - 1)) if gammaL > 0 else "inviscid: %.2f %% of the amplitude "
          "lost over the run" % (100*errDecay), fq["omega"], period, 100*errPeriod, fq["rel_residual"]))
print("  kinetic energy envelope: Gamma %.5f 1/s (Gamma/2 %+.2f %% of gamma_L), fit residual %.2e"
      % (fe["Gamma"], 100*(fe["Gamma"]/2/gammaL - 1) if gammaL > 0 else float("nan"), fe["rel_residual"]))
print("  surface elevation (top row): gamma %.5f (%+.2f %% of gamma_L), omega %.5f, amplitude %.3f a, "
      "fit residual %.2e" % (fh["gamma"], 100*(fh["gamma"]/gammaL - 1) if gammaL > 0 else float("nan"), fh["omega"],
                             np.hypot(fh["A"], fh["B"]), fh["rel_residual"]))
print("  amplitude at the end: %.3f of the start (theory %.3f); sphFoam %.1f s for %d fluid particles"
      % (np.exp(-fq["gamma"]*tEnd), np.exp(-gammaL*tEnd), wall, nFluid0))
print("  t       q/q0      KE/KE0    eta/a")
for i in range(0, len(T), 5):
    print("  %.3f  %+.4f  %.4f  %+.4f" % (T[i], Q[i]/Q[0], KE[i]/KE[0], ETA[i]/a))

c.check("fields finite, no fluid particle removed", finite and len(T) > 10)
if gammaL > 0:
    c.check("amplitude decay rate within %g %% of Lamb's linear theory (gamma_L = %.4f 1/s)"
            % (100*tolDecay, gammaL), abs(errDecay) < tolDecay,
            "(%.4f 1/s, %+.2f %%)" % (fq["gamma"], 100*errDecay))
else:
    c.check("inviscid: amplitude lost to numerical damping over the run below %g %%" % (100*tolDecay),
            abs(errDecay) < tolDecay, "(gamma %.4f 1/s, %.2f %%)" % (fq["gamma"], 100*errDecay))
c.check("period within %g %% of 2 pi/sqrt(g k tanh kH) = %.4f s" % (100*tolPeriod, T0),
        abs(errPeriod) < tolPeriod, "(%.4f s, %+.3f %%)" % (period, 100*errPeriod))
c.check("the fit describes the signal (relative RMS residual < 0.05)", fq["rel_residual"] < 0.05,
        "(%.2e)" % fq["rel_residual"])
c.finish()
