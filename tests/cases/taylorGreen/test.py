# This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).
"""Taylor-Green vortex at Re = 100 on the periodic unit square: the velocity
amplitude decays as exp(-8 pi^2 t/Re) within 5 % up to t = 1 (the analytic
solution, at every write), and the kinetic energy KE/KE0 at the times of
the reference table of shared/refdata/taylor_green_2d.txt (its
exp_2bt column, Re = 100: t = 0.5 and 1 within this run) within 10 % of
the table's values (5 % in amplitude).  The table is read, and its values
are checked against the formula first (as the poiseuille test does with its
series): a table that does not match exp(2 b t) fails.  Lagrangian particles cluster along
the outflow axes of the stagnation points (strain rate 2 pi U/L), so the
case runs with particle shifting (fickian, A = 40); without it the
amplitude is 30 % low at t = 1 (SPH_TG_SHIFT=none shows it).

SPH_TG_TIC=1 switches tensile instability control on
(tensileInstabilityControl yes; it acts only where p < 0 away from a free
surface, so with the default background pressure SPH_TG_PB=1 it changes
nothing: set SPH_TG_PB=0 to have negative pressures)."""
import os, sys
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "lib"))
from sphcase import Case, Checks, np, REFDATA, need_refdata

REF = os.path.join(REFDATA, "taylor_green_2d.txt")
need_refdata(REF)


def reference_table(path):
    """(t, exp(b t), exp(2 b t)) rows of the refdata table (Re = 100)."""
    rows = []
    for line in open(path):
        w = line.strip().split(",")
        if len(w) == 3 and not line.startswith("#"):
            try:
                rows.append([float(x) for x in w])
            except ValueError:
                pass        # the header line
    return np.array(rows)


Re, U, L = float(os.environ.get("SPH_TG_RE", "100")), 1.0, 1.0
nu = U*L/Re
n = int(os.environ.get("SPH_TG_N", "50"))
dx = L/n
c0 = float(os.environ.get("SPH_TG_C0", "10.0"))
b = -8*np.pi**2/Re

case = Case("taylorGreen" + ("" if Re == 100 else "_Re%g" % Re))
case.setup(
    {"endTime": float(os.environ.get("SPH_TG_TEND", "1.0")), "writeInterval": 0.1, "maxCo": 0.25},
    {"dimension": 2, "dx": dx, "logInterval": 1000,
     "kernel": {"type": os.environ.get("SPH_TG_KERNEL", "wendlandC2"), "hdx": float(os.environ.get("SPH_TG_HDX", "2.0"))},
     "fluid": {"rho0": 1.0, "equationOfState": {"type": "linear", "c0": c0, "Uref": U,
                                                "backgroundPressure": float(os.environ.get("SPH_TG_PB", "1.0"))},
               "viscosity": {"type": "laminar", "nu": nu} if os.environ.get("SPH_TG_VISC", "1") == "1" else {"type": "none"}},
     "timeScheme": {"type": os.environ.get("SPH_TG_SCHEME", "kickDriftKick")},
     "densityDiffusion": {"type": os.environ.get("SPH_TG_DIFF", "none"), "delta": 0.1},
     "shifting": {"type": os.environ.get("SPH_TG_SHIFT", "fickian"), "A": float(os.environ.get("SPH_TG_A", "40"))},
     "kernelCorrection": {"continuity": os.environ.get("SPH_TG_KC", "0") == "1", "momentum": os.environ.get("SPH_TG_KM", "0") == "1"},
     **({"tensileInstabilityControl": True} if os.environ.get("SPH_TG_TIC", "0") == "1" else {}),
     "domain": {"min": (0, 0, 0), "max": (L, L, 0), "periodic": ["x", "y"]}},
    {"regions": {"fluid": {"type": "fluid", "min": (0, 0, 0), "max": (L, L, 0),
                           "velocity": {"type": "taylorGreen", "U": U, "L": L}}}})
case.run("sphSetParticles")
case.run("sphFoam")

c = Checks()
table = reference_table(REF)
c.check("reference table read (%s)" % os.path.basename(REF), len(table) >= 3 and np.allclose(
    table[:, 2], np.exp(2*(-8*np.pi**2/100)*table[:, 0]), rtol=1e-6),
    "(%d rows; its exp_2bt against exp(2 b t) at Re = 100)" % len(table))
keRatio = {}
A0 = None
worst = 0
for t, name in case.times():
    cl = case.cloud(name, fields=("U", "mass"))
    u = cl["U"][:, :2]
    A = np.sqrt((cl["mass"]*(u**2).sum(axis=1)).sum())
    if A0 is None:
        A0 = A
    keRatio[name] = (t, (A/A0)**2)        # sum m |u|^2 over its start value
    ratio = (A/A0)/np.exp(b*t)
    worst = max(worst, abs(ratio - 1))
    x = cl["positions"]
    ue = -U*np.exp(b*t)*np.cos(2*np.pi*x[:, 0])*np.sin(2*np.pi*x[:, 1])
    ve = U*np.exp(b*t)*np.sin(2*np.pi*x[:, 0])*np.cos(2*np.pi*x[:, 1])
    L1 = np.abs(np.sqrt((u**2).sum(axis=1)) - np.sqrt(ue**2 + ve**2)).mean()/np.sqrt(ue**2 + ve**2).mean()
    # Clustering: the smallest distance between two particles (periodic)
    xp = np.mod(x[:, :2], L)
    dmin = np.inf
    for k0 in range(0, len(xp), 500):
        dd = xp[k0:k0 + 500, None, :] - xp[None, :, :]
        dd -= L*np.round(dd/L)
        r = np.sqrt((dd**2).sum(axis=2))
        r[r == 0] = np.inf
        dmin = min(dmin, r.min())
    dmin /= dx
    print("  t = %.2f  amplitude/exact = %.4f  L1(velocity) = %.4f  min pair %.3f dx" % (t, ratio, L1, dmin))
c.check("decay within 5 %% of exp(-8 pi^2 t/Re) up to t = %g" % t, worst < 0.05, "(worst %.2f %%)" % (100*worst))
if Re == 100:
    cmp = []
    for tr, _, ke in table:
        hit = [r for tt, r in keRatio.values() if abs(tt - tr) < 1e-9]
        if tr > 0 and hit:
            cmp.append((tr, hit[0], ke))
    c.check("KE/KE0 within 10 % of taylor_green_2d.txt at its times in the run",
            len(cmp) >= 1 and all(abs(r/ke - 1) < 0.10 for tr, r, ke in cmp),
            "(%s)" % ", ".join("t = %g: %.4f, table %.4f (%+.1f %%)" % (tr, r, ke, 100*(r/ke - 1))
                               for tr, r, ke in cmp))
c.finish()
