# This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).
"""Start-up plane Poiseuille flow between no-slip walls (Adami et al. 2012),
periodic in x, driven by a body force, laminar (Morris) viscosity: the
velocity profile stays within 2 % of u_max of the series solution of
Morris et al. (1997) at nu t/L^2 = 0.02, 0.1, 0.2 and 1 (steady)."""
import os, sys
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "lib"))
from sphcase import Case, Checks, np, REFDATA, need_refdata

need_refdata(os.path.join(REFDATA, "poiseuille_morris1997.txt"))
L, nu, umax = 1.0, 0.1, 1.0
F = 8*nu*umax/L**2
n = int(os.environ.get("SPH_POIS_N", "30"))
dx = L/n
kernel = os.environ.get("SPH_POIS_KERNEL", "wendlandC2")
qMax = 3.0 if kernel == "quinticSpline" else 2.0     # support / h
Lx = max(10, int(np.ceil(2*qMax*float(os.environ.get("SPH_POIS_HDX", "2.0")))) + 2)*dx   # periodic length > 2 supports
nl = int(np.ceil(qMax*float(os.environ.get("SPH_POIS_HDX", "2.0")) - 1e-9))   # wall layers
c0 = 10.0
times = [0.02, 0.1, 0.2, 1.0]    # nu t / L^2


def series(y, t):
    u = F/(2*nu)*y*(L - y)
    for k in range(200):
        m = 2*k + 1
        u -= 4*F*L**2/(nu*np.pi**3*m**3)*np.sin(np.pi*y*m/L)*np.exp(-m**2*np.pi**2*nu*t/L**2)
    return u


# the reference table of the refdata file, checked against the series here
ref = [l for l in open(os.path.join(REFDATA, "poiseuille_morris1997.txt")) if l[:1].isdigit()]
t0, *u0 = map(float, ref[1].split(","))   # jax-sph set: nu = 100, F = 1000, L = 1
scale = (1000/(2*100))/(F/(2*nu))
assert np.allclose(np.array(u0), scale*series(np.linspace(0, 1, 11), t0*100/nu), atol=1e-5), "series check"

case = Case("poiseuille")
case.setup(
    {"endTime": times[-1]*L**2/nu, "writeControl": "adjustableRunTime",
     "writeInterval": 0.02*L**2/nu, "maxCo": 0.25},
    {"dimension": 2, "dx": dx, "logInterval": 2000,
     "kernel": {"type": kernel, "hdx": float(os.environ.get("SPH_POIS_HDX", "2.0"))},
     "fluid": {"rho0": 1.0, "equationOfState": {"type": "linear", "c0": c0, "Uref": umax,
                                                "backgroundPressure": 0.1*c0**2},
               "viscosity": {"type": "laminar", "nu": nu}},
     "walls": {"type": "adami", "slip": "noSlip"},
     "timeScheme": {"type": "kickDriftKick"},
     "domain": {"min": (0, -0.5, 0), "max": (Lx, L + 0.5, 0), "periodic": ["x"]}},
    {"regions": {"plates": {"type": "wall", "min": (0, -nl*dx, 0), "max": (Lx, L + nl*dx, 0),
                            "holes": [{"min": (-1, 0, 0), "max": (Lx + 1, L, 0)}]},
                 "fluid": {"type": "fluid", "min": (0, 0, 0), "max": (Lx, L, 0)}}},
    g=(F, 0, 0))
case.run("sphSetParticles")
case.run("sphFoam")

c = Checks()
avail = dict((round(t*nu/L**2, 6), name) for t, name in case.times())
for tau in times:
    name = avail.get(round(tau, 6))
    if name is None:
        c.check("write at nu t/L^2 = %g" % tau, False)
        continue
    cl = case.cloud(name)
    fl = cl["type"] == 0
    y, u = cl["positions"][fl, 1], cl["U"][fl, 0]
    err = np.abs(u - series(y, tau*L**2/nu)).max()/umax
    c.check("profile at nu t/L^2 = %g within 2 %% of u_max" % tau, err < 0.02, "(max error %.2f %%)" % (100*err))
c.finish()
