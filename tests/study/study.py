#!/usr/bin/python3
# This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).
"""Speed against error: runs benchmark cases at several resolutions and
configurations, records wall time, particle-steps per second, peak memory
and the error against the reference, and writes a CSV, a markdown table and
log-log plots of error against wall time (one curve per configuration,
the Pareto front marked) into a results folder.

Each case is set up here: the set-up of the case test of tests/cases/<name>
(or a copy of the tutorial), the configuration (kernel, h/dx, scheme,
spacing, end time) changed in its dictionaries with foamDictionary;
sphSetParticles and sphFoam are run here (wall time and peak RSS of
sphFoam, one thread unless SPH_STUDY_THREADS), and the results are read
from what they wrote: the time directories (the errors are computed here,
as the case tests compute them), the tutorials' validation scripts'
'metric' lines (from their postProcessing/ output), and the particle-steps/s
of the final Summary of log.sphFoam.  Cases:
    taylorGreen   Re = 100, L1 velocity error at t = 1 (refdata
                  taylor_green_2d.txt) and the amplitude (decay) error
    poiseuille    L-infinity error of the profile over nu t/L^2 = 0.02-1
                  (Morris et al. 1997 series), over u_max
    hydrostatic   largest pressure error on the centre line over rho0 g H
    damBreak      the damBreak2D tutorial (Martin & Moyce): the largest
                  deviation of the surge front for T <= 2.5, at a/dx = n
    cavity        lid-driven cavity at Re = 100: RMS of u along x = L/2
                  against Ghia et al. 1982 over U (RMS of v along y = L/2
                  in the 'extra' column)
    cavity1000    the same at Re = 1000 to t U/L = 50, averaged over 40-50:
                  RMS over both centrelines against Ghia (extra: the largest
                  change of the sampled profiles between the last two
                  writes; extra2: between the means over t = 40-45 and
                  45-50)
    lobovsky      the damBreakLobovsky tutorial at H/dx = n to T = 5.6:
                  mean wall pressure at sensor 2 (15 mm) over T in
                  [3.5, 5.5] relative to the experimental median (extra:
                  relative to De Courcy et al. 2024's 2D SPH; extra2: the
                  first peak's time T_sim - T_exp), from the tutorial's
                  validation/pressure.py
    sphericTest2  the damBreakBox3D tutorial (SPHERIC Test 2, Kleefsman et
                  al. 2005) at dx = H/n (H = 0.55 m) to t = 6 s: mean P1
                  over t in [0.8, 1.2] s relative to the experiment's
                  (extra: RMS of the H2 depth error over 0-6 s over H;
                  extra2: the P1 first peak's t_sim - t_exp), from the
                  tutorial's validation/compare.py; full mode only

Configurations: kernel x h/dx, for Taylor-Green the schemes of
TG_SCHEMES (time integrator, shifting, kernel correction, delta-SPH, the
pressure-gradient form) and delta-plus shifting on the wider kernels of
TG_WIDE, for the cavities the schemes of CAV_SCHEMES (the former test
set-up and the internal-flow scheme).

usage: tests/study/study.py [--quick] [--out DIR] [--only CASE[:KERNEL[:HDX[:SCHEME]]],...]
                            [--resolutions N,...] [--precision double|mixed]
    --quick   Wendland C2, h/dx 2, three resolutions of Taylor-Green and
              Poiseuille, and both with the second-order scheme
              (Wendland C2 h/dx 3; Taylor-Green n 45, 68, 100, Poiseuille
              n 20, 40, 80); asserts an observed order
              >= 0.8 (>= 1.8 for the second-order scheme; from the two
              finest resolutions) and errors that fall with resolution
              (exit 1 otherwise)
    full      (default) the kernels wendlandC2, wendlandC4, quinticSpline,
              cubicSpline at h/dx 1.2, 1.3, 1.5 and 2.0, the schemes for the
              default kernel, results in doc/validation/
    --only    rerun the rows that match one of the patterns, keep the
              others; an empty or '*' field matches anything, e.g.
              'cavity1000', 'taylorGreen:wendlandC2', 'poiseuille::1.2',
              'taylorGreen:wendlandC2:2:deltaPlusTIC'
    --resolutions  with --only: rerun only these n of the matching rows
              (the other resolutions' rows are kept)
    --precision  pairPrecision of every run: double (default) or mixed
              (the pair arithmetic in single precision; results in the
              default folder with the suffix _mixed; mixed needs a build
              with ./Allwmake --mixed-precision)
"""
import argparse
import os
import re
import shutil
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.abspath(os.path.join(HERE, "..", ".."))
sys.path.insert(0, os.path.join(ROOT, "tests", "cases", "lib"))
from sphcase import Case, np, REFDATA  # noqa: E402
from kernels import wendland_c2, SUPPORT  # noqa: E402
from hydrostaticTankCase import tank_case, W as TANK_W, H as TANK_H, g as TANK_G, rho0 as TANK_RHO0  # noqa: E402

ap = argparse.ArgumentParser()
ap.add_argument("--quick", action="store_true")
ap.add_argument("--out", default=None)
ap.add_argument("--only", default=None,
                help="comma-separated 'case[:kernel[:hdx[:scheme]]]' to rerun (empty or * matches any); the other rows are kept from the "
                     "results folder's study.csv and the tables and plots are rewritten from all of them")
ap.add_argument("--resolutions", default=None,
                help="comma-separated n: run only these resolutions of the selected rows (with --only)")
ap.add_argument("--precision", default="double", choices=["double", "mixed"],
                help="pairPrecision of every run (mixed: the pair arithmetic in single precision); the default "
                     "results folder gets the suffix _mixed")
a = ap.parse_args()
out = a.out or (os.path.join(ROOT, "tests", "results", "study") if a.quick
                else os.path.join(ROOT, "doc", "validation"))
if a.precision != "double" and not a.out:
    out += "_" + a.precision
os.makedirs(out, exist_ok=True)

CASES = {
    # name: (resolutions quick, full)
    "taylorGreen": ([30, 45, 68], [20, 30, 45, 68]),
    "poiseuille": ([10, 20, 40], [10, 20, 40, 80]),
    "hydrostatic": ([], [12, 25, 50]),
    "cavity": ([], [20, 30, 40]),
    "damBreak": ([], [40, 60, 80]),
    "cavity1000": ([], [40, 60, 80]),
    "lobovsky": ([], [30, 40, 50]),
    "sphericTest2": ([], [8, 10]),
}
# The study's own case folders, tests/results/run/<name> (not the tests')
RUN_DIR = {"taylorGreen": "taylorGreen_study", "poiseuille": "poiseuille_study",
           "hydrostatic": "hydrostatic_study", "cavity": "cavity_study",
           "damBreak": "damBreak_study", "cavity1000": "cavity1000_study_n%d",
           "lobovsky": "lobovsky_study", "sphericTest2": "sphericTest2_study"}
ERROR_NAME = {"taylorGreen": "L1 velocity error at t = 1", "poiseuille": "max profile error over u_max",
              "hydrostatic": "max pressure error over rho0 g H", "cavity": "RMS(u on x = L/2) over U",
              "damBreak": "largest front deviation from Martin & Moyce, T <= 2.5",
              "cavity1000": "RMS(u on x = L/2 and v on y = L/2) over U, Re 1000",
              "lobovsky": "abs(mean P at 15 mm, T 3.5-5.5 / experimental median - 1)",
              "sphericTest2": "abs(mean P1, t 0.8-1.2 s / experiment - 1)"}
EXTRA_NAME = {"taylorGreen": "abs(amplitude/exact - 1)", "cavity": "RMS(v on y = L/2) over U",
              "damBreak": "the same with the gate delay (T - 0.175)",
              "cavity1000": "max change between the last two writes over U",
              "lobovsky": "abs(the same / De Courcy 2D SPH - 1)",
              "sphericTest2": "RMS(H2 - experiment), t 0-6 s, over H"}
# A third number, for the cases that have one (a column of its own)
EXTRA2_NAME = {"cavity1000": "max change between the means over t 40-45 and 45-50, over U",
               "lobovsky": "first peak T_sim - T_exp",
               "sphericTest2": "P1 first peak t_sim - t_exp [s]"}
KERNELS = ["wendlandC2", "wendlandC4", "quinticSpline", "cubicSpline"]
# Scheme variants of Taylor-Green: the foamDictionary changes of
# constant/sphProperties (entry path, value) from the reference set-up
# (kick-drift-kick, fickian shifting A = 40, background pressure 1, no
# density diffusion, no kernel correction)
TG_SCHEMES = {
    "reference": [],
    "predictorCorrector": [("timeScheme/type", "predictorCorrector")],
    "deltaPlusShifting": [("shifting/type", "deltaPlus")],
    "kernelCorrection": [("kernelCorrection/continuity", "yes"), ("kernelCorrection/momentum", "yes")],
    "deltaSPH": [("densityDiffusion/type", "molteniColagrossi")],
    "noShifting": [("shifting/type", "none")],
    # Tensile instability control with delta-plus shifting (as the notes pair
    # them): with the background pressure (p > 0 everywhere, so TIC does
    # nothing but cost), and without one (p < 0 over half the domain), next
    # to delta-plus alone without one
    "deltaPlusTIC": [("shifting/type", "deltaPlus"), ("tensileInstabilityControl", "yes")],
    "deltaPlusTIC_pb0": [("shifting/type", "deltaPlus"), ("tensileInstabilityControl", "yes"),
                         ("fluid/equationOfState/backgroundPressure", "0")],
    "deltaPlus_pb0": [("shifting/type", "deltaPlus"), ("fluid/equationOfState/backgroundPressure", "0")],
    # The shift's first-order correction of u and rho (Sun et al. 2019)
    "consistentFickian": [("shifting/consistent", "yes")],
    # The first-order consistent operators: (p_j - p_i) and the kernel
    # correction of the pressure gradient and the divergence, delta-plus
    # shifting
    "differenceKC": [("shifting/type", "deltaPlus"), ("pressureGradient", "difference"),
                     ("kernelCorrection/continuity", "yes"), ("kernelCorrection/momentum", "yes")],
}
# The second-order scheme of doc/switches.md: delta-plus shifting, the
# laminar sum normalised by its moment N_i (the particle volumes drift with
# the continuity equation), Wendland C2 at h/dx 3
TG_SCHEMES["secondOrder"] = [("shifting/type", "deltaPlus"), ("fluid/viscosity/normalise", "yes")]
# Taylor-Green with delta-plus shifting on the wider kernels (h/dx 3 for
# Wendland C2, 2 for the quintic spline): the error is then mostly the
# kernel smoothing of the viscous term, of second order, and the particle
# volumes' drift; the second-order scheme
TG_WIDE = [("wendlandC2", 3.0, "deltaPlusShifting"), ("quinticSpline", 2.0, "deltaPlusShifting"),
           ("wendlandC2", 3.0, "secondOrder")]
# Poiseuille's schemes: the wall velocity from the fluid at the mirror
# point (Adami walls' velocityExtrapolation mirror) alone, and the
# second-order scheme (with it; delta-plus shifting does nothing in the
# parallel flow, the laminar normalisation next to nothing)
POIS_SCHEMES = {"reference": [], "mirror": [("walls/velocityExtrapolation", "mirror")],
                "secondOrder": [("shifting", "{ type deltaPlus; }"), ("fluid/viscosity/normalise", "yes"),
                                ("walls/velocityExtrapolation", "mirror")]}
# Resolutions of a (case, scheme) other than CASES's: (quick, full); the
# second-order scheme's observed order is asserted >= 1.8 in quick mode
RESOLUTIONS = {("taylorGreen", "secondOrder"): ([45, 68, 100], [30, 45, 68, 100, 150]),
               ("poiseuille", "secondOrder"): ([20, 40, 80], [20, 40, 80, 160])}
MIN_ORDER = {"secondOrder": 1.8}
# The lid-driven cavities: the test's former set-up (continuity, fickian
# shifting, background pressure 0.1 c0^2) and the internal-flow scheme of
# doc/switches.md (tests/cases/cavity's default)
CAV_SCHEMES = {"reference": [],
               "internalFlow": [("fluid/equationOfState/backgroundPressure", "0"),
                                ("shifting/type", "transportVelocity"), ("densityEquation", "summation")]}
CAV_SCHEMES["internalFlowMirror"] = CAV_SCHEMES["internalFlow"] + [("walls/velocityExtrapolation", "mirror")]
# damBreak schemes: the tutorial's (Antuono diffusion) and Fourtakas'
DB_SCHEMES = {"reference": [], "fourtakas": [("densityDiffusion/type", "fourtakas")]}


def configs(case):
    """(kernel, h/dx, scheme) triples of a case."""
    if a.quick:
        return [("wendlandC2", 2.0, "reference")] + (
            [("wendlandC2", 3.0, "secondOrder")] if case in ("taylorGreen", "poiseuille") else [])
    if case == "hydrostatic":
        return [("wendlandC2", hdx, "reference") for hdx in (1.5, 2.0)]
    if case == "cavity":
        return [("wendlandC2", hdx, "reference") for hdx in (1.5, 2.0)] + [("wendlandC2", 2.0, "internalFlow")]
    if case == "cavity1000":
        return [("wendlandC2", 2.0, s) for s in CAV_SCHEMES]
    if case == "damBreak":
        return [("wendlandC2", 2.0, s) for s in DB_SCHEMES]
    if case in ("lobovsky", "sphericTest2"):
        return [("wendlandC2", 2.0, "reference")]
    out = [(k, hdx, "reference") for k in KERNELS for hdx in (1.2, 1.3, 1.5, 2.0)]
    if case == "poiseuille":
        out += [("wendlandC2", hdx, s) for hdx in (2.0, 3.0) for s in ("mirror", "secondOrder")]
    if case == "taylorGreen":
        out += [("wendlandC2", 2.0, s) for s in TG_SCHEMES if s != "reference"] + TG_WIDE
    return out


# ---------------------------------------------------------------------------
# Running a case: dictionaries changed with foamDictionary, the applications
# run here, the results read from what they wrote

def study_env():
    # One thread by default: comparable wall times, and small cases are not
    # held up by a busy second core (SPH_STUDY_THREADS to change it)
    return dict(os.environ, OMP_NUM_THREADS=os.environ.get("SPH_STUDY_THREADS", "1"))


def foam_set(path, dict_rel, changes):
    """foamDictionary -entry KEY -set VALUE on the case's dict_rel for each
    (KEY, VALUE) of changes (an absent entry is added).  foamDictionary
    writes the whole dictionary back, at its default precision of 6 digits
    unless told: -precision 17 keeps the other entries' values (dx = 1/30)."""
    for key, value in changes:
        subprocess.run(["foamDictionary", "-precision", "17", os.path.join(path, dict_rel), "-entry", key,
                        "-set", str(value)],
                       env=study_env(), check=True, stdout=subprocess.DEVNULL)


def copy_tutorial(tutorial, case, ignore):
    """A fresh copy of tutorials/<tutorial> in tests/results/run/RUN_DIR[case]
    (never run in the tutorial itself): (source, path)."""
    src = os.path.join(ROOT, "tutorials", tutorial)
    path = os.path.join(ROOT, "tests", "results", "run", RUN_DIR[case])
    if os.path.isdir(path):
        shutil.rmtree(path)
    shutil.copytree(src, path, ignore=shutil.ignore_patterns(*ignore))
    return src, path


def run_apps(path, apps=("sphSetParticles", "sphFoam")):
    """Run the applications in turn, each with its log.<app>: (all exited 0,
    wall time and peak RSS in bytes of the last one run)."""
    wall, rss = np.nan, np.nan
    if "sphFoam" in apps:
        foam_set(path, "constant/sphProperties", [("pairPrecision", a.precision)])
    for app in apps:
        with open(os.path.join(path, "log." + app), "w") as f:
            t0 = time.time()
            p = subprocess.Popen([app, "-case", path], env=study_env(), stdout=f, stderr=subprocess.STDOUT)
            _, status, ru = os.wait4(p.pid, 0)     # this child's own rusage (peak RSS)
            wall = time.time() - t0
        rss = ru.ru_maxrss*1024
        if os.waitstatus_to_exitcode(status) != 0:
            return False, wall, rss
    return True, wall, rss


def summary_rate(path):
    """particle-steps/s of sphFoam's final Summary in log.sphFoam ('Summary:
    N steps, R particle-steps/s on T threads'; nan without one)."""
    try:
        log = open(os.path.join(path, "log.sphFoam")).read()
    except OSError:
        return np.nan
    m = re.findall(r"^Summary: (\d+) steps, ([0-9.eE+-]+) particle-steps/s on (\d+) threads", log, re.M)
    return float(m[-1][1]) if m else np.nan


def validation_metrics(script, path, *args):
    """The 'metric NAME key value ...' lines of a tutorial's validation script
    run on the copy (its whole output kept in log.<script>): {NAME: {key:
    value}}; the reference data from SPH_REFDATA where set."""
    r = subprocess.run(["/usr/bin/python3", script, path] + list(args)
                       + (["--refdata", os.environ["SPH_REFDATA"]] if os.environ.get("SPH_REFDATA") else []),
                       stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    with open(os.path.join(path, "log." + os.path.splitext(os.path.basename(script))[0]), "w") as f:
        f.write(r.stdout)
    met = {}
    for line in r.stdout.splitlines():
        w = line.split()
        if len(w) >= 2 and w[0] == "metric":
            met[w[1]] = dict(zip(w[2::2], w[3::2]))
    return met


def num(met, name, key):
    try:
        return float(met[name][key])
    except (KeyError, ValueError):
        return np.nan


def writes(case):
    return [(t, n) for t, n in case.times() if t > 0]


# -- Taylor-Green -------------------------------------------------------------
# The set-up of tests/cases/taylorGreen at its defaults (Re = 100, c0 = 10 U,
# background pressure 1, laminar viscosity, kick-drift-kick, fickian
# shifting A = 40); the error: L1 of the speed against the analytic solution
# at the last write, t = 1 (the metric of taylor_green_2d.txt), extra: the
# amplitude sqrt(sum m |u|^2) over its start value against exp(b t)

def run_taylor_green(kernel, hdx, scheme, n):
    Re, U, L = 100.0, 1.0, 1.0
    b = -8*np.pi**2/Re
    case = Case(RUN_DIR["taylorGreen"])
    case.setup(
        {"endTime": 1.0, "writeInterval": 0.1, "maxCo": 0.25},
        {"dimension": 2, "dx": L/n, "logInterval": 1000,
         "kernel": {"type": "wendlandC2", "hdx": 2.0},
         "fluid": {"rho0": 1.0, "equationOfState": {"type": "linear", "c0": 10.0, "Uref": U, "backgroundPressure": 1.0},
                   "viscosity": {"type": "laminar", "nu": U*L/Re}},
         "timeScheme": {"type": "kickDriftKick"},
         "densityDiffusion": {"type": "none", "delta": 0.1},
         "shifting": {"type": "fickian", "A": 40.0},
         "kernelCorrection": {"continuity": False, "momentum": False},
         "domain": {"min": (0, 0, 0), "max": (L, L, 0), "periodic": ["x", "y"]}},
        {"regions": {"fluid": {"type": "fluid", "min": (0, 0, 0), "max": (L, L, 0),
                               "velocity": {"type": "taylorGreen", "U": U, "L": L}}}})
    foam_set(case.path, "constant/sphProperties",
             [("kernel/type", kernel), ("kernel/hdx", "%.17g" % hdx)] + TG_SCHEMES[scheme])
    ok, wall, rss = run_apps(case.path)
    err = extra = np.nan
    ws = case.times()
    if ok and ws and abs(ws[-1][0] - 1.0) < 1e-9:
        amp = lambda cl: np.sqrt((cl["mass"]*(cl["U"][:, :2]**2).sum(axis=1)).sum())
        A0 = amp(case.cloud(ws[0][1], fields=("U", "mass")))
        t, name = ws[-1]
        cl = case.cloud(name, fields=("U", "mass"))
        x, u = cl["positions"], cl["U"][:, :2]
        ue = -U*np.exp(b*t)*np.cos(2*np.pi*x[:, 0])*np.sin(2*np.pi*x[:, 1])
        ve = U*np.exp(b*t)*np.sin(2*np.pi*x[:, 0])*np.cos(2*np.pi*x[:, 1])
        se = np.sqrt(ue**2 + ve**2)
        err = np.abs(np.sqrt((u**2).sum(axis=1)) - se).mean()/se.mean()
        extra = abs((amp(cl)/A0)/np.exp(b*t) - 1)
    return err, extra, np.nan, wall, rss, case.path


# -- Poiseuille ---------------------------------------------------------------
# tests/cases/poiseuille: start-up plane Poiseuille flow; the error: the
# largest |u - series| over u_max at nu t/L^2 = 0.02, 0.1, 0.2 and 1

def poiseuille_series(y, t, F, nu, L):
    u = F/(2*nu)*y*(L - y)
    for k in range(200):
        m = 2*k + 1
        u -= 4*F*L**2/(nu*np.pi**3*m**3)*np.sin(np.pi*y*m/L)*np.exp(-m**2*np.pi**2*nu*t/L**2)
    return u


def run_poiseuille(kernel, hdx, scheme, n):
    L, nu, umax, c0 = 1.0, 0.1, 1.0, 10.0
    F = 8*nu*umax/L**2
    dx = L/n
    q = SUPPORT[kernel]
    Lx = max(10, int(np.ceil(2*q*hdx)) + 2)*dx      # periodic length > 2 supports
    nl = int(np.ceil(q*hdx - 1e-9))                  # wall layers: the support
    taus = [0.02, 0.1, 0.2, 1.0]
    case = Case(RUN_DIR["poiseuille"])
    case.setup(
        {"endTime": taus[-1]*L**2/nu, "writeControl": "adjustableRunTime", "writeInterval": 0.02*L**2/nu,
         "maxCo": 0.25},
        {"dimension": 2, "dx": dx, "logInterval": 2000,
         "kernel": {"type": "wendlandC2", "hdx": 2.0},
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
    foam_set(case.path, "constant/sphProperties",
             [("kernel/type", kernel), ("kernel/hdx", "%.17g" % hdx)] + POIS_SCHEMES[scheme])
    ok, wall, rss = run_apps(case.path)
    err = np.nan
    if ok:
        avail = dict((round(t*nu/L**2, 6), name) for t, name in case.times())
        errs = []
        for tau in taus:
            if round(tau, 6) not in avail:
                errs = []
                break
            cl = case.cloud(avail[round(tau, 6)], fields=("U", "type"))
            fl = cl["type"] == 0
            errs.append(np.abs(cl["U"][fl, 0] - poiseuille_series(cl["positions"][fl, 1], tau*L**2/nu, F, nu, L)).max()
                        / umax)
        err = max(errs) if errs else np.nan
    return err, np.nan, np.nan, wall, rss, case.path


# -- Hydrostatic tank ---------------------------------------------------------
# tests/cases/hydrostaticTank's Fourtakas run (lib/hydrostaticTankCase.py) to
# t = 2 s; the error: the largest Shepard-interpolated (Wendland C2, fluid
# particles) centre-line pressure error over rho0 g H at the last write, 15
# points from one support above the floor to two below the surface

def run_hydrostatic(kernel, hdx, scheme, n):
    # the geometry (walls of max(3, ceil(2 h/dx)) layers) for the h/dx
    case = tank_case(RUN_DIR["hydrostatic"], n, 2.0, 0.5, hdx=hdx, diffusion="fourtakas")
    foam_set(case.path, "constant/sphProperties", [("kernel/type", kernel), ("kernel/hdx", "%.17g" % hdx)])
    ok, wall, rss = run_apps(case.path)
    err = np.nan
    if ok:
        dx = TANK_H/n
        hk = hdx*dx
        cl = case.cloud(case.times()[-1][1], fields=("p", "rho", "mass", "type"))
        fl = cl["type"] == 0
        x, y, p = cl["positions"][fl, 0], cl["positions"][fl, 1], cl["p"][fl]
        V = cl["mass"][fl]/cl["rho"][fl]
        ys = np.linspace(hk, y.max() + dx/2 - 2*hk, 15)
        e = []
        for yy in ys:
            w = wendland_c2(np.hypot(x - TANK_W/2, y - yy), hk)*V
            e.append(abs((w*p).sum()/w.sum() - TANK_RHO0*TANK_G*(TANK_H - yy))/(TANK_RHO0*TANK_G*TANK_H))
        err = max(e)
    return err, np.nan, np.nan, wall, rss, case.path


# -- Lid-driven cavity --------------------------------------------------------
# tests/cases/cavity (Adami no-slip walls of the support's thickness, lid =
# the top wall layers at U = (1 0 0), c0 = 10 U, background pressure
# 0.1 c0^2, laminar viscosity, kick-drift-kick, fickian shifting); the
# velocity at Ghia's interior points is the fluid-only Shepard sum
# (Wendland C2 weights, V = m/rho), averaged over the writes of the last
# tAvg

def ghia(path, coord, Re):
    rows = [l.strip() for l in open(path) if l.strip() and not l.startswith("#")]
    head = rows[0].split(",")
    data = np.array([[float(x) for x in r.split(",")] for r in rows[1:]])
    return data[:, head.index(coord)], data[:, head.index("Re%g" % Re)]


def run_cavity(kernel, hdx, scheme, n, Re, tEnd, tWrite, tAvg, name):
    L, U, c0 = 1.0, 1.0, 10.0
    dx = L/n
    h = hdx*dx
    nl = int(np.ceil(SUPPORT[kernel]*hdx - 1e-9))
    wall = nl*dx
    case = Case(name)
    case.setup(
        {"endTime": tEnd, "writeControl": "adjustableRunTime", "writeInterval": tWrite, "maxCo": 0.25},
        {"dimension": 2, "dx": dx, "logInterval": 2000,
         "kernel": {"type": "wendlandC2", "hdx": 2.0},
         "fluid": {"rho0": 1.0, "equationOfState": {"type": "linear", "c0": c0, "Uref": U,
                                                    "backgroundPressure": 0.1*c0**2},
                   "viscosity": {"type": "laminar", "nu": U*L/Re}},
         "walls": {"type": "adami", "slip": "noSlip"},
         "timeScheme": {"type": "kickDriftKick"},
         "densityDiffusion": {"type": "none", "delta": 0.1},
         "shifting": {"type": "fickian"}},
        {"regions": {
            "box": {"type": "wall", "min": (-wall, -wall, 0), "max": (L + wall, L, 0),
                    "holes": [{"min": (0, 0, 0), "max": (L, 2*L, 0)}]},
            "lid": {"type": "wall", "min": (-wall, L, 0), "max": (L + wall, L + wall, 0),
                    "velocity": {"type": "uniform", "U": (U, 0, 0)}},
            "fluid": {"type": "fluid", "min": (0, 0, 0), "max": (L, L, 0)}}})
    foam_set(case.path, "constant/sphProperties",
             [("kernel/type", kernel), ("kernel/hdx", "%.17g" % hdx)] + CAV_SCHEMES[scheme])
    ok, wall_s, rss = run_apps(case.path)
    nan3 = (np.nan, np.nan, np.nan)
    ws = writes(case)
    if not ok or not ws or abs(ws[-1][0] - tEnd) > 1e-6*tEnd:
        return nan3 + (wall_s, rss, case.path)
    yG, uG = ghia(os.path.join(REFDATA, "cavity_ghia1982_u_vs_y_at_x0.5.csv"), "y", Re)
    xG, vG = ghia(os.path.join(REFDATA, "cavity_ghia1982_v_vs_x_at_y0.5.csv"), "x", Re)
    useU, useV = (yG > 0) & (yG < L), (xG > 0) & (xG < L)
    pts = np.vstack([np.column_stack([np.full(useU.sum(), 0.5*L), yG[useU]]),
                     np.column_stack([xG[useV], np.full(useV.sum(), 0.5*L)])])
    nU = useU.sum()
    P = []
    for t, tn in [w for w in ws if w[0] >= tEnd - tAvg - 1e-9*tEnd]:
        cl = case.cloud(tn, fields=("U", "rho", "mass", "type"))
        fl = cl["type"] == 0
        xs, us = cl["positions"][fl, :2], cl["U"][fl, :2]
        W = wendland_c2(np.sqrt(((pts[:, None, :] - xs[None, :, :])**2).sum(axis=2)), h)*(cl["mass"]/cl["rho"])[fl][None, :]
        s = (W @ us)/W.sum(axis=1)[:, None]
        P.append(np.concatenate([s[:nU, 0], s[nU:, 1]])/U)
    P = np.array(P)
    ref = np.concatenate([uG[useU], vG[useV]])
    e = P.mean(axis=0) - ref
    rmsU, rmsV, rmsBoth = np.sqrt(np.mean(e[:nU]**2)), np.sqrt(np.mean(e[nU:]**2)), np.sqrt(np.mean(e**2))
    half = len(P)//2
    dSteady = np.abs(P[:half].mean(axis=0) - P[-half:].mean(axis=0)).max() if half else np.nan
    dLast = np.abs(P[-1] - P[-2]).max() if len(P) > 1 else np.nan
    if Re == 100:
        return rmsU, rmsV, np.nan, wall_s, rss, case.path
    return rmsBoth, dLast, dSteady, wall_s, rss, case.path


# -- Tutorials: a copy, changed with foamDictionary, and the tutorial's own
#    validation script's 'metric' lines

def run_dam_break(scheme, n):
    """The damBreak2D tutorial at a/dx = n to T = 2.5 (walls as in the
    tutorial: 4 layers at a/dx 40, more at finer spacing); validation/front.py:
    (largest front deviation, the same with the gate delay)."""
    a0 = 0.05715
    src, path = copy_tutorial("damBreak2D", "damBreak", ("0", "[0-9].*", "log.*", "postProcessing"))
    foam_set(path, "constant/sphProperties", [("dx", "%.17g" % (a0/n))] + DB_SCHEMES[scheme])
    foam_set(path, "system/controlDict", [("endTime", "%.6g" % (2.55/np.sqrt(2*9.81/a0)))])
    ok, wall, rss = run_apps(path)
    if not ok:
        return np.nan, np.nan, np.nan, wall, rss, path
    met = validation_metrics(os.path.join(path, "validation", "front.py"), path,
                             "--tmax", "2.5", "--time-shift", "0.175", "--no-plot")
    return num(met, "frontDeviation", "raw"), num(met, "frontDeviation", "shifted"), np.nan, wall, rss, path


def run_lobovsky(n):
    """The damBreakLobovsky tutorial at H/dx = n to T = 5.6 (the end of the
    mean-pressure window 5.5, and a little), walls of 4 layers as in the
    tutorial (the tank box = interior + 4 dx); validation/pressure.py:
    (mean P at 15 mm over T in [3.5, 5.5] / the experimental median - 1, the
    same against De Courcy's 2D SPH, the first peak's T_sim - T_exp)."""
    H, g = 0.3, 9.81
    dx = H/n
    src, path = copy_tutorial("damBreakLobovsky", "lobovsky", ("0", "[0-9]*", "log.*", "postProcessing", "*.orig"))
    foam_set(path, "constant/sphProperties", [("dx", "%.17g" % dx)])
    foam_set(path, "system/sphSetParticlesDict", [("regions/tank/min", "(%.17g %.17g 0)" % (-4*dx, -4*dx)),
                                                  ("regions/tank/max", "(%.17g 0.6 0)" % (1.61 + 4*dx))])
    foam_set(path, "system/controlDict", [("endTime", "%.6g" % (5.6/np.sqrt(g/H)))])
    ok, wall, rss = run_apps(path)
    if not ok:
        return np.nan, np.nan, np.nan, wall, rss, path
    met = validation_metrics(os.path.join(src, "validation", "pressure.py"), path, "--no-plot")
    m_s, m_e, m_d = num(met, "S2mean", "sim"), num(met, "S2mean", "exp"), num(met, "S2mean", "deCourcy")
    return abs(m_s/m_e - 1), abs(m_s/m_d - 1), num(met, "S2peakTime", "diff"), wall, rss, path


def run_spheric_test2(n):
    """The damBreakBox3D tutorial (SPHERIC Test 2) at dx = H/n to t = 6 s,
    in a copy: the geometry for the spacing is set by the tutorial's own
    setResolution (the function of its Allrun, the code of `Allrun -res
    n`); validation/compare.py: (abs(mean P1 over t in [0.8, 1.2] s /
    experiment - 1), H2 RMS depth error over 0-6 s / H, P1 first peak
    t_sim - t_exp)."""
    src, path = copy_tutorial("damBreakBox3D", "sphericTest2", ("[0-9]*", "log.*", "postProcessing", "VTK", "*.orig"))
    allrun = open(os.path.join(path, "Allrun")).read()
    fn = re.search(r"^setResolution\(\)\n\{\n.*?^\}\n", allrun, re.M | re.S)
    if not fn:
        sys.exit("sphericTest2: no setResolution() in %s/Allrun" % src)
    r = subprocess.run(["bash", "-c", fn.group(0) + 'setResolution "$1"', "setResolution", str(n)], cwd=path,
                       env=study_env(), stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    with open(os.path.join(path, "log.setResolution"), "w") as f:
        f.write(r.stdout)
    if r.returncode != 0:
        return np.nan, np.nan, np.nan, np.nan, np.nan, path
    ok, wall, rss = run_apps(path)
    if not ok:
        return np.nan, np.nan, np.nan, wall, rss, path
    met = validation_metrics(os.path.join(src, "validation", "compare.py"), path, "--no-plot")
    return (abs(num(met, "P1mean", "sim")/num(met, "P1mean", "exp") - 1), num(met, "H2rms", "relH"),
            num(met, "P1peakTime", "sim") - num(met, "P1peakTime", "exp"), wall, rss, path)


def run_one(case, kernel, hdx, scheme, n):
    if case == "taylorGreen":
        r = run_taylor_green(kernel, hdx, scheme, n)
    elif case == "poiseuille":
        r = run_poiseuille(kernel, hdx, scheme, n)
    elif case == "hydrostatic":
        r = run_hydrostatic(kernel, hdx, scheme, n)
    elif case == "cavity":
        r = run_cavity(kernel, hdx, scheme, n, 100.0, 15.0, 0.25, 5.0, RUN_DIR["cavity"])
    elif case == "cavity1000":
        # Re 1000 spins up slowly: to t U/L = 50, the mean over 40-50 (20
        # writes); a folder per resolution
        r = run_cavity(kernel, hdx, scheme, n, 1000.0, 50.0, 0.5, 10.0, RUN_DIR["cavity1000"] % n)
    elif case == "damBreak":
        r = run_dam_break(scheme, n)
    elif case == "lobovsky":
        r = run_lobovsky(n)
    else:
        r = run_spheric_test2(n)
    err, extra, extra2, wall, rss, path = r
    return {"case": case, "kernel": kernel, "hdx": hdx, "scheme": scheme, "n": n,
            "error": err, "extra": extra, "extra2": extra2, "wall_s": wall,
            "particle_steps_per_s": summary_rate(path), "peak_rss_MB": rss/1e6}


KEYS = ["case", "kernel", "hdx", "scheme", "n", "error", "extra", "extra2", "wall_s", "particle_steps_per_s",
        "peak_rss_MB"]
only = [tuple(x.split(":")) for x in a.only.split(",")] if a.only else None
if only:
    for o in only:
        if o[0] not in CASES or len(o) > 4:
            sys.exit("--only %s: want case[:kernel[:hdx[:scheme]]] with case one of %s" % (":".join(o), " ".join(CASES)))


def selected(case, kernel, hdx=None, scheme=None):
    """Whether a row is to be rerun; hdx and scheme None: any (a whole case or
    case:kernel)."""
    def match(pat, v, num=False):
        if pat in ("", "*") or v is None:
            return True
        return abs(float(pat) - float(v)) < 1e-9 if num else pat == v
    return only is None or any(
        o[0] == case and (len(o) < 2 or match(o[1], kernel)) and (len(o) < 3 or match(o[2], hdx, True))
        and (len(o) < 4 or match(o[3], scheme)) for o in only)


rows = []
if only:
    csv = os.path.join(out, "study.csv")
    if not os.path.exists(csv):
        sys.exit("--only needs a previous %s" % csv)
    lines = open(csv).read().splitlines()
    head = lines[0].split(",")
    for l in lines[1:]:
        v = dict(zip(head, l.split(",")))
        if selected(v["case"], v["kernel"], v["hdx"], v["scheme"]) and (
                not a.resolutions or int(v["n"]) in [int(x) for x in a.resolutions.split(",")]):
            continue
        rows.append({k: (v[k] if k in ("case", "kernel", "scheme") else
                         int(v[k]) if k == "n" else float(v.get(k, "nan"))) for k in KEYS})
for case, (quick, full) in CASES.items():
    for (kernel, hdx, scheme) in configs(case):
        if not selected(case, kernel, hdx, scheme):
            continue
        ns = RESOLUTIONS.get((case, scheme), (quick, full))[0 if a.quick else 1]
        if a.resolutions:
            ns = [n for n in ns if n in [int(x) for x in a.resolutions.split(",")]]
        for n in ns:
            r = run_one(case, kernel, hdx, scheme, n)
            rows.append(r)
            print("%-11s %-13s h/dx %.1f %-18s n %3d  error %.4g  solver %.1f s  %.3g particle-steps/s" % (
                case, kernel, hdx, scheme, n, r["error"], r["wall_s"], r["particle_steps_per_s"]))
            sys.stdout.flush()

keys = KEYS
rows.sort(key=lambda r: (list(CASES).index(r["case"]), r["kernel"], r["hdx"], r["scheme"], r["n"]))
with open(os.path.join(out, "study.csv"), "w") as f:
    f.write(",".join(keys) + "\n")
    for r in rows:
        f.write(",".join(str(r[k]) for k in keys) + "\n")


def order(rs):
    """Observed order from the two finest resolutions: error ~ dx^p."""
    rs = sorted(rs, key=lambda r: r["n"])
    if len(rs) < 2:
        return np.nan
    e1, e2 = rs[-2]["error"], rs[-1]["error"]
    return np.log(e1/e2)/np.log(rs[-1]["n"]/rs[-2]["n"])


def pareto(points):
    """Indices of the points not dominated in (time, error)."""
    idx = []
    for i, (t, e) in enumerate(points):
        if not any((t2 <= t and e2 <= e) and (t2 < t or e2 < e) for j, (t2, e2) in enumerate(points) if j != i):
            idx.append(i)
    return idx


import matplotlib  # noqa: E402
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

md = ["# Speed against error\n", "Written by `tests/study/study.py%s`.\n" % (" --quick" if a.quick else "")]
failures = []
for case in CASES:
    rs = [r for r in rows if r["case"] == case]
    if not rs:
        continue
    md.append("## %s\n" % case)
    md.append("Error: %s.\n" % ERROR_NAME[case])
    x2 = case in EXTRA2_NAME
    md.append("| kernel | h/dx | scheme | n | error | %s |%s solver wall [s] | particle-steps/s | observed order |"
              % (EXTRA_NAME.get(case, "-"), " %s |" % EXTRA2_NAME[case] if x2 else ""))
    md.append("|---|---|---|---|---|---|%s---|---|---|" % ("---|" if x2 else ""))
    fig, ax = plt.subplots(figsize=(9, 5))
    colours = plt.cm.tab20(np.linspace(0, 1, 20))
    markers = "osD^v<>px*h"
    cfgs = sorted(set((r["kernel"], r["hdx"], r["scheme"]) for r in rs))
    for cfg in cfgs:
        cr = sorted([r for r in rs if (r["kernel"], r["hdx"], r["scheme"]) == cfg], key=lambda r: r["n"])
        p = order(cr)
        for r in cr:
            md.append("| %s | %.1f | %s | %d | %.4g | %.4g |%s %.2f | %.3g | %s |" % (
                r["kernel"], r["hdx"], r["scheme"], r["n"], r["error"], r["extra"],
                " %.4g |" % r["extra2"] if x2 else "", r["wall_s"],
                r["particle_steps_per_s"], "%.2f" % p if r is cr[-1] else ""))
        k = cfgs.index(cfg)
        ax.loglog([r["wall_s"] for r in cr], [r["error"] for r in cr], "-", marker=markers[k % len(markers)],
                  color=colours[k % 20], label="%s h/dx %.1f %s" % cfg)
        if a.quick:
            pmin = MIN_ORDER.get(cfg[2], 0.8)
            if not (p >= pmin):
                failures.append("%s %s: observed order %.2f < %g" % (case, cfg, p, pmin))
            if any(cr[k + 1]["error"] >= cr[k]["error"] for k in range(len(cr) - 1)):
                failures.append("%s %s: error does not fall with resolution" % (case, cfg))
    rs_ok = [r for r in rs if np.isfinite(r["error"])]     # failed runs have no error
    pts = [(r["wall_s"], r["error"]) for r in rs_ok]
    front = sorted((pts[i] for i in pareto(pts)), key=lambda q: q[0])
    ax.loglog([q[0] for q in front], [q[1] for q in front], "k--", lw=2, alpha=0.5, label="Pareto front")
    ax.set_xlabel("solver wall time [s]")
    ax.set_ylabel(ERROR_NAME[case])
    ax.set_title(case)
    ax.legend(fontsize=7, loc="center left", bbox_to_anchor=(1.01, 0.5))
    fig.tight_layout()
    fig.savefig(os.path.join(out, "%s.png" % case), dpi=90)
    plt.close(fig)
    on = sorted((rs_ok[i] for i in pareto(pts)), key=lambda r: r["wall_s"])
    md.append("\nOn the Pareto front (by wall time): " + "; ".join(
        "%s h/dx %.1f %s n %d (%.3g, %.1f s)" % (r["kernel"], r["hdx"], r["scheme"], r["n"], r["error"], r["wall_s"])
        for r in on) + "\n")
    failed = [r for r in rs if not np.isfinite(r["error"])]
    if failed:
        md.append("Runs without a result (refused at set-up or blown up; see the logs in tests/results/run/): " + "; ".join(
            "%s h/dx %.1f %s n %d" % (r["kernel"], r["hdx"], r["scheme"], r["n"]) for r in failed) + "\n")
    md.append("![%s](%s.png)\n" % (case, case))
with open(os.path.join(out, "study.md"), "w") as f:
    f.write("\n".join(md) + "\n")
print("wrote", os.path.join(out, "study.md"))
for msg in failures:
    print("FAIL", msg)
sys.exit(1 if failures else 0)
