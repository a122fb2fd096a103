# This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).
"""Lid-driven cavity at Re = U L/nu = 100 (unit square, lid y = L moving at
U = 1 in +x): the velocity along the vertical centreline (u at x = 0.5) and
the horizontal centreline (v at y = 0.5), averaged over the writes of the
last 5 L/U up to t U/L = 15, agree with Ghia, Ghia & Shin (1982,
shared/refdata/cavity_ghia1982_*.csv): RMS over Ghia's interior points below
2.5 % (u) and 1 % (v) of U (the default run, n = 40, gets 1.92 % and 0.48 %;
the former scheme of this test, see below, 3.6 % and 2.1 %; with the lid at
rest, SPH_CAV_ULID=0, about 40 % and 14 %); no fluid particle leaves the
cavity; the flow is near steady: the mean profiles over the two halves of the
averaging window differ by less than 0.025 U (default run 0.005 U; a window
ending at t U/L = 7 gives 0.03 U, at 5 0.14 U).  The average is there because
the sampled velocity fluctuates by about 0.01 U from write to write (particle
noise, not an acoustic or a spin-up effect: density diffusion does not
reduce it, the series is stationary from t U/L = 8 to 30).

The internal-flow scheme of doc/switches.md: Adami no-slip walls, laminar
(Morris) viscosity, linear EOS (c0 = 10 U, no background pressure),
densityEquation summation, transportVelocity shifting (background pressure
rho0 c0^2 on the particle distribution only), kickDriftKick.  At Re 1000
(SPH_CAV_RE=1000, t U/L = 30) it gives an RMS over both centrelines of
0.067 / 0.0315 U at n = 40 / 80, where the former scheme of this test
(continuity, fickian shifting, background pressure 0.1 c0^2:
SPH_CAV_DENSITY=continuity SPH_CAV_SHIFT=fickian SPH_CAV_PB=10) gave 0.178 /
0.147 U, a Re 1000 flow that behaved like Re 150-300 (doc/switches.md has
the table of the changes one at a time).  Re 100, n = 50: 0.0074 U.  The Adami
model uses each wall particle's own velocity as the wall velocity and never
moves wall particles, so the lid is the top wall layers with U = (1 0 0).
It spans the full width, the corner blocks above the side walls included,
so that a fluid particle under the lid near a corner sees a lid that goes on
up to the corner (with resting corner blocks the lid would end a kernel
support short of it); the velocity jump at the corner is smeared over about
one support into the side walls' top either way.
The lid region's 'velocity' entry gives its particles U = (1 0 0) (checked
in the start time, and again at the end).

The sampled velocity is a Shepard (kernel-weighted, Wendland C2 with support
2h, V_j = m_j/rho_j) interpolation of the fluid particles at Ghia's points;
the wall points (y = 0, 1 and x = 0, 1: boundary values, not solutions) and
the points the refdata files call suspect (Re 400 v at x = 0.9063, Re 3200 u
at y = 0.4531, Re 10000 u at y = 0.5) are left out.  Near the walls the
fluid-only Shepard sum is one-sided (biased toward the interior: most of the
u error of the default run is at the four points under the lid); an
informative line also gives the RMS with the wall particles in the sum at
their Adami ghost velocities 2 U_w - u~_w (u~_w recomputed here with
Wendland C2 weights).

Environment: SPH_CAV_RE (100; a Ghia column: 100 400 1000 3200 5000 7500
10000), SPH_CAV_N (fluid particles per side, 40), SPH_CAV_HDX (2.0),
SPH_CAV_KERNEL (wendlandC2), SPH_CAV_TEND (t U/L, 15), SPH_CAV_WRITE (write
interval, 0.25 L/U), SPH_CAV_TAVG (averaging window, 5 L/U), SPH_CAV_ULID
(lid velocity, 1), SPH_CAV_SHIFT (transportVelocity), SPH_CAV_A (shifting
A, default the model's), SPH_CAV_SHIFT_VELOCITY (max|local, default the
model's), SPH_CAV_SHIFT_CONSISTENT (yes|no, default the model's),
SPH_CAV_DENSITY (densityEquation, summation), SPH_CAV_DIFF (density
diffusion, none), SPH_CAV_PB (background pressure, 0), SPH_CAV_TOL_U, SPH_CAV_TOL_V, SPH_CAV_TOL_STEADY (over U),
SPH_CAV_NAME (case folder under tests/results/run/; default cavity, with
_Re<Re> and _n<n> appended where they are not the default).
"""
import os, sys, time
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "lib"))
from sphcase import Case, Checks, np, REFDATA, need_refdata
from kernels import wendland_c2, SUPPORT

REF_U = os.path.join(REFDATA, "cavity_ghia1982_u_vs_y_at_x0.5.csv")
REF_V = os.path.join(REFDATA, "cavity_ghia1982_v_vs_x_at_y0.5.csv")
need_refdata(REF_U)
need_refdata(REF_V)


def env(name, default, conv=float):
    s = os.environ.get(name, "")
    if s == "":
        return default
    try:
        return conv(s)
    except ValueError:
        sys.exit("FAIL: %s=%r is not a valid %s" % (name, s, conv.__name__))


L, U = 1.0, 1.0
Re = env("SPH_CAV_RE", 100.0)
n = env("SPH_CAV_N", 40, int)
hdx = env("SPH_CAV_HDX", 2.0)
kernel = os.environ.get("SPH_CAV_KERNEL") or "wendlandC2"
tEnd = env("SPH_CAV_TEND", 15.0)*L/U
tWrite = env("SPH_CAV_WRITE", 0.25)*L/U
tAvg = env("SPH_CAV_TAVG", 5.0)*L/U
Ulid = env("SPH_CAV_ULID", U)
shift = {"type": os.environ.get("SPH_CAV_SHIFT") or "transportVelocity"}
if os.environ.get("SPH_CAV_A"):
    shift["A"] = env("SPH_CAV_A", 2.0)
if os.environ.get("SPH_CAV_SHIFT_VELOCITY"):
    shift["velocity"] = os.environ["SPH_CAV_SHIFT_VELOCITY"]
if os.environ.get("SPH_CAV_SHIFT_CONSISTENT"):
    shift["consistent"] = os.environ["SPH_CAV_SHIFT_CONSISTENT"]
c0 = 10*U
pb = env("SPH_CAV_PB", 0.0)
tolU = env("SPH_CAV_TOL_U", 0.025)
tolV = env("SPH_CAV_TOL_V", 0.01)
tolSteady = env("SPH_CAV_TOL_STEADY", 0.025)
if not (Re > 0 and n >= 4 and hdx > 0 and tEnd > 0 and 0 < tWrite <= tEnd and 0 < tAvg <= tEnd):
    sys.exit("FAIL: need SPH_CAV_RE > 0, SPH_CAV_N >= 4, SPH_CAV_HDX > 0, 0 < SPH_CAV_WRITE <= SPH_CAV_TEND,"
             " 0 < SPH_CAV_TAVG <= SPH_CAV_TEND")
nu = U*L/Re
dx = L/n
h = hdx*dx
qmax = SUPPORT.get(kernel)
if qmax is None:
    sys.exit("FAIL: SPH_CAV_KERNEL=%s: unknown kernel (wendlandC2 wendlandC4 cubicSpline quinticSpline gaussian)" % kernel)
nl = int(np.ceil(qmax*hdx - 1e-9))   # wall layers: the kernel support


def ghia(path, coord):
    """(coordinate, values at Re, grid point) of a Ghia table."""
    rows = [l.strip() for l in open(path) if l.strip() and not l.startswith("#")]
    head = rows[0].split(",")
    col = "Re%g" % Re
    for need in (coord, col, "grid_pt"):
        if need not in head:
            sys.exit("FAIL: %s has no column %s (columns: %s)%s" % (path, need, " ".join(head),
                     ": set SPH_CAV_RE to one of the Re columns" if need == col else ""))
    data = np.array([[float(x) for x in r.split(",")] for r in rows[1:]])
    return data[:, head.index(coord)], data[:, head.index(col)], data[:, head.index("grid_pt")]


yG, uG, _ = ghia(REF_U, "y")
xG, vG, _ = ghia(REF_V, "x")
# Interior points only; the suspect points of the refdata README
useU = (yG > 0) & (yG < L)
useV = (xG > 0) & (xG < L)
if Re == 400:
    useV &= ~np.isclose(xG, 0.9063)
if Re == 3200:
    useU &= ~np.isclose(yG, 0.4531)
if Re == 10000:
    useU &= ~np.isclose(yG, 0.5)

name = os.environ.get("SPH_CAV_NAME") or \
    "cavity" + ("" if Re == 100 else "_Re%g" % Re) + ("" if n == 40 else "_n%d" % n)
case = Case(name)
print("Re %g  n %d  h/dx %g  %s  t_end U/L %g  lid %g  shifting %s  %d wall layers"
      % (Re, n, hdx, kernel, tEnd*U/L, Ulid, shift, nl))
wall = nl*dx
case.setup(
    {"endTime": tEnd, "writeControl": "adjustableRunTime", "writeInterval": tWrite, "maxCo": 0.25},
    {"dimension": 2, "dx": dx, "logInterval": 2000,
     "kernel": {"type": kernel, "hdx": hdx},
     "fluid": {"rho0": 1.0, "equationOfState": {"type": "linear", "c0": c0, "Uref": U,
                                                "backgroundPressure": pb},
               "viscosity": {"type": "laminar", "nu": nu}},
     "walls": {"type": "adami", "slip": "noSlip"},
     "timeScheme": {"type": "kickDriftKick"},
     "densityDiffusion": {"type": os.environ.get("SPH_CAV_DIFF") or "none", "delta": 0.1},
     "shifting": shift,
     "densityEquation": os.environ.get("SPH_CAV_DENSITY") or "summation"},
    {"regions": {
        # bottom and side walls up to y = L (an open box), the lid above
        "box": {"type": "wall", "min": (-wall, -wall, 0), "max": (L + wall, L, 0),
                "holes": [{"min": (0, 0, 0), "max": (L, 2*L, 0)}]},
        "lid": {"type": "wall", "min": (-wall, L, 0), "max": (L + wall, L + wall, 0),
                "velocity": {"type": "uniform", "U": (Ulid, 0, 0)}},
        "fluid": {"type": "fluid", "min": (0, 0, 0), "max": (L, L, 0)}}})
case.run("sphSetParticles")


def lid_mask(cl):
    return (cl["type"] != 0) & (cl["positions"][:, 1] > L)


# The lid velocity, as sphSetParticles wrote it
t0name = case.times()[0][1]
cl0 = case.cloud(t0name, fields=("U", "type"))
lid0 = lid_mask(cl0)
if lid0.sum() != nl*(n + 2*nl) or (cl0["type"] == 0).sum() != n*n:
    sys.exit("FAIL: sphSetParticles wrote %d lid and %d fluid particles, expected %d and %d"
             % (lid0.sum(), (cl0["type"] == 0).sum(), nl*(n + 2*nl), n*n))
if not (np.allclose(cl0["U"][lid0], (Ulid, 0, 0)) and np.allclose(cl0["U"][~lid0], 0)):
    sys.exit("FAIL: sphSetParticles did not give the lid particles U = (%g 0 0) and the rest U = 0" % Ulid)

t_start = time.time()
case.run("sphFoam")
wall_s = time.time() - t_start


def shepard(cl, pts, ghost=False):
    """Velocity (M, 2) at the points pts (M, 2): Shepard sum of the fluid
    particles (with ghost, also of the wall particles at 2 U_w - u~_w)."""
    x, u = cl["positions"][:, :2], cl["U"][:, :2]
    V = cl["mass"]/cl["rho"]
    fl = cl["type"] == 0
    xs, us, Vs = x[fl], u[fl], V[fl]
    if ghost:
        wl = ~fl
        W = wendland_c2(np.sqrt(((x[wl, None, :] - x[None, fl, :])**2).sum(axis=2)), h)
        sw = W.sum(axis=1)
        ut = (W @ u[fl])/np.maximum(sw, 1e-300)[:, None]
        ug = np.where((sw > 0)[:, None], 2*u[wl] - ut, u[wl])
        xs, us, Vs = np.vstack([xs, x[wl]]), np.vstack([us, ug]), np.concatenate([Vs, V[wl]])
    W = wendland_c2(np.sqrt(((pts[:, None, :] - xs[None, :, :])**2).sum(axis=2)), h)*Vs[None, :]
    return (W @ us)/W.sum(axis=1)[:, None]


ptsU = np.column_stack([np.full(useU.sum(), 0.5*L), yG[useU]])
ptsV = np.column_stack([xG[useV], np.full(useV.sum(), 0.5*L)])


def profiles(cl, ghost=False):
    return shepard(cl, ptsU, ghost)[:, 0]/U, shepard(cl, ptsV, ghost)[:, 1]/U


c = Checks()
writes = [w for w in case.times() if w[0] > 0]
if not writes or abs(writes[-1][0] - tEnd) > 1e-6*tEnd:
    c.check("sphFoam wrote t = %g" % tEnd, False, "(last write %s)" % (writes[-1][1] if writes else "none"))
    c.finish()
window = [w for w in writes if w[0] >= tEnd - tAvg - 1e-9*tEnd]
if len(window) < 4:
    sys.exit("FAIL: only %d writes in the averaging window t U/L >= %g: make SPH_CAV_WRITE smaller"
             % (len(window), (tEnd - tAvg)*U/L))
fields = ("U", "rho", "mass", "type")
s = np.linspace(0, L, 201)
lineU = np.column_stack([np.full_like(s, 0.5*L), s])
lineV = np.column_stack([s, np.full_like(s, 0.5*L)])
P, Pg, lines = [], [], []
for t, tn in window:
    cl = case.cloud(tn, fields=fields)
    P.append(np.concatenate(profiles(cl)))
    Pg.append(np.concatenate(profiles(cl, ghost=True)))
    lines.append((shepard(cl, lineU)[:, 0]/U, shepard(cl, lineV)[:, 1]/U))
P, Pg = np.array(P), np.array(Pg)
nu_ = useU.sum()
mean = P.mean(axis=0)
uS, vS = mean[:nu_], mean[nu_:]
eu, ev = uS - uG[useU], vS - vG[useV]
rmsU, rmsV = np.sqrt(np.mean(eu**2)), np.sqrt(np.mean(ev**2))
k = np.argmax(np.concatenate([np.abs(eu), np.abs(ev)]))
worst = ("u at y = %.4f" % yG[useU][k]) if k < len(eu) else ("v at x = %.4f" % xG[useV][k - len(eu)])
emax = max(np.abs(eu).max(), np.abs(ev).max())
mg = Pg.mean(axis=0)
rmsUg = np.sqrt(np.mean((mg[:nu_] - uG[useU])**2))
rmsVg = np.sqrt(np.mean((mg[nu_:] - vG[useV])**2))
# Steadiness: the means over the two halves of the window; the change
# between the last two writes (instantaneous, includes the particle noise)
half = len(P)//2
dSteady = np.abs(P[:half].mean(axis=0) - P[-half:].mean(axis=0)).max()
dLast = np.abs(P[-1] - P[-2]).max()
noise = P.std(axis=0).max()
# RMS over both centrelines together; the same for the means over the two
# halves of the window (does the error still move?)
eBoth = np.concatenate([eu, ev])
rmsBoth = np.sqrt(np.mean(eBoth**2))
ref = np.concatenate([uG[useU], vG[useV]])
rmsHalf = [np.sqrt(np.mean((Ph.mean(axis=0) - ref)**2)) for Ph in (P[:half], P[-half:])]
tA, tB = window[0][0], window[-1][0]
tM = 0.5*(window[half - 1][0] + window[-half][0])

print("  time-averaged over %d writes, t U/L = %g to %g" % (len(P), tA*U/L, tB*U/L))
print("   y       u SPH    u Ghia  |    x       v SPH    v Ghia")
for i in range(max(len(eu), len(ev))):
    a = ("%.4f  %8.4f  %8.4f" % (yG[useU][i], uS[i], uG[useU][i])) if i < len(eu) else " "*28
    b = ("%.4f  %8.4f  %8.4f" % (xG[useV][i], vS[i], vG[useV][i])) if i < len(ev) else ""
    print("  %s  |  %s" % (a, b))

cl = case.cloud(writes[-1][1], fields=fields)
fl = cl["type"] == 0
xf = cl["positions"][fl, :2]
# Clumping: the smallest distance from a fluid particle to any other
dmin = np.inf
xa = cl["positions"][:, :2]
for k0 in range(0, len(xf), 500):
    r = np.sqrt(((xf[k0:k0 + 500, None, :] - xa[None, :, :])**2).sum(axis=2))
    r[r == 0] = np.inf
    dmin = min(dmin, r.min())
rhoMean = cl["rho"][fl].mean()

print("Re %g  n %d  RMS(u on x=0.5)/U = %.4f  RMS(v on y=0.5)/U = %.4f  max = %.4f (%s)"
      % (Re, n, rmsU, rmsV, emax, worst))
print("  both centrelines: RMS/U = %.4f over %d points; first-half and second-half window means: %.4f, %.4f"
      % (rmsBoth, len(eBoth), rmsHalf[0], rmsHalf[1]))
print("  with the walls' ghost velocities in the Shepard sum: RMS(u)/U = %.4f  RMS(v)/U = %.4f" % (rmsUg, rmsVg))
print("  steady: mean profiles over t U/L <= %.3g and >= %.3g differ by %.2e U at most;"
      " last two writes (t = %s, %s) by %.2e U; fluctuation (std) %.2e U"
      % (tM*U/L, tM*U/L, dSteady, writes[-2][1], writes[-1][1], dLast, noise))
print("  smallest fluid-particle distance %.3f dx;  mean fluid density %.5f rho0;  sphFoam wall time %.1f s"
      % (dmin/dx, rhoMean, wall_s))

c.check("RMS(u on x = 0.5) below %g U" % tolU, rmsU < tolU, "(%.4f)" % rmsU)
c.check("RMS(v on y = 0.5) below %g U" % tolV, rmsV < tolV, "(%.4f)" % rmsV)
out = (xf < -1e-9*L) | (xf > L*(1 + 1e-9))
c.check("no fluid particle outside the cavity", not out.any() and fl.sum() == n*n,
        "(%d outside, %d of %d fluid particles left)" % (out.any(axis=1).sum(), fl.sum(), n*n))
c.check("all fields finite", np.isfinite(cl["U"]).all() and np.isfinite(cl["rho"]).all()
        and np.isfinite(cl["positions"]).all())
lid = lid_mask(cl)
c.check("lid particles at U = (%g 0 0), the other walls at rest" % Ulid,
        np.allclose(cl["U"][lid], (Ulid, 0, 0)) and np.allclose(cl["U"][(cl["type"] != 0) & ~lid], 0))
c.check("near steady: the two half-window mean profiles differ by less than %g U" % tolSteady,
        dSteady < tolSteady, "(%.2e)" % dSteady)

# Plot: both centreline profiles against Ghia, and the particles
try:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    uL = np.mean([l[0] for l in lines], axis=0)
    vL = np.mean([l[1] for l in lines], axis=0)
    fig, ax = plt.subplots(1, 3, figsize=(15, 4.8))
    ax[0].plot(lines[-1][0], s/L, "c-", lw=0.8, label="SPH, t = %s" % writes[-1][1])
    ax[0].plot(uL, s/L, "b-", label="SPH, mean t = %g-%g" % (tA, tB))
    ax[0].plot(uG, yG, "ko", mfc="none", label="Ghia et al. 1982")
    ax[0].plot(uG[~useU], yG[~useU], "kx", label="left out")
    ax[0].set_xlabel("u/U at x = 0.5"); ax[0].set_ylabel("y/L")
    ax[1].plot(s/L, lines[-1][1], "c-", lw=0.8, label="SPH, t = %s" % writes[-1][1])
    ax[1].plot(s/L, vL, "b-", label="SPH, mean t = %g-%g" % (tA, tB))
    ax[1].plot(xG, vG, "ko", mfc="none", label="Ghia et al. 1982")
    ax[1].plot(xG[~useV], vG[~useV], "kx", label="left out")
    ax[1].set_xlabel("x/L"); ax[1].set_ylabel("v/U at y = 0.5")
    for a in ax[:2]:
        a.grid(alpha=0.3); a.legend(fontsize=8)
    ax[0].set_title("Re %g, n %d: RMS(u) %.4f U, RMS(v) %.4f U" % (Re, n, rmsU, rmsV))
    sp = np.sqrt((cl["U"][:, :2]**2).sum(axis=1))
    sc = ax[2].scatter(cl["positions"][:, 0], cl["positions"][:, 1], c=sp, s=3, cmap="viridis")
    fig.colorbar(sc, ax=ax[2], label="|u|/U")
    ax[2].set_aspect("equal"); ax[2].set_title("particles at t = %s" % writes[-1][1])
    fig.tight_layout()
    png = os.path.join(case.path, "cavity_centrelines.png")
    fig.savefig(png, dpi=110)
    plt.close(fig)
    print("  wrote %s" % png)
except Exception as e:   # the plot is a by-product, not a check
    print("  (no plot: %s)" % e)
c.finish()
