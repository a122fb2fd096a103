#!/usr/bin/python3
"""Speed against error: runs benchmark cases at several resolutions and
configurations, records wall time, particle-steps per second, peak memory
and the error against the reference, and writes a CSV, a markdown table and
log-log plots of error against wall time (one curve per configuration,
the Pareto front marked) into a results folder.

Cases (each the case test of tests/cases/<name>, driven by its environment
variables, so that the study measures exactly what the tests check):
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

Configurations: kernel x h/dx, and for Taylor-Green the schemes of
TG_SCHEMES (time integrator, shifting, kernel correction, delta-SPH).

usage: tests/study/study.py [--quick] [--out DIR] [--only CASE[:KERNEL[:HDX[:SCHEME]]],...]
    --quick   Wendland C2, h/dx 2, three resolutions of Taylor-Green and
              Poiseuille; asserts an observed order >= 0.8 (from the two
              finest resolutions) and errors that fall with resolution
              (exit 1 otherwise)
    full      (default) the kernels wendlandC2, wendlandC4, quinticSpline,
              cubicSpline at h/dx 1.2, 1.3, 1.5 and 2.0, the schemes for the
              default kernel, results in doc/validation/
    --only    rerun the rows that match one of the patterns, keep the
              others; an empty or '*' field matches anything, e.g.
              'cavity1000', 'taylorGreen:wendlandC2', 'poiseuille::1.2',
              'taylorGreen:wendlandC2:2:deltaPlusTIC'
"""
import argparse
import os
import re
import resource
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.abspath(os.path.join(HERE, "..", ".."))
sys.path.insert(0, os.path.join(ROOT, "tests", "cases", "lib"))
from sphcase import np  # noqa: E402

ap = argparse.ArgumentParser()
ap.add_argument("--quick", action="store_true")
ap.add_argument("--out", default=None)
ap.add_argument("--only", default=None,
                help="comma-separated 'case[:kernel[:hdx[:scheme]]]' to rerun (empty or * matches any); the other rows are kept from the "
                     "results folder's study.csv and the tables and plots are rewritten from all of them")
a = ap.parse_args()
out = a.out or (os.path.join(ROOT, "tests", "results", "study") if a.quick
                else os.path.join(ROOT, "doc", "validation"))
os.makedirs(out, exist_ok=True)

CASES = {
    # name: (test directory, resolution variable, resolutions quick, full)
    "taylorGreen": ("taylorGreen", "SPH_TG_N", [30, 45, 68], [20, 30, 45, 68]),
    "poiseuille": ("poiseuille", "SPH_POIS_N", [10, 20, 40], [10, 20, 40, 80]),
    "hydrostatic": ("hydrostaticTank", "SPH_TANK_NH", [], [12, 25, 50]),
    "cavity": ("cavity", "SPH_CAV_N", [], [20, 30, 40]),
    "damBreak": ("damBreak2D", None, [], [40, 60, 80]),
    "cavity1000": ("cavity", "SPH_CAV_N", [], [40, 60, 80]),
    "lobovsky": ("damBreakLobovsky", None, [], [30, 40, 50]),
    "sphericTest2": ("damBreakBox3D", None, [], [8, 10]),
}
KERNEL_VAR = {"taylorGreen": "SPH_TG_KERNEL", "poiseuille": "SPH_POIS_KERNEL", "hydrostatic": None,
              "cavity": "SPH_CAV_KERNEL", "damBreak": None,
              "cavity1000": "SPH_CAV_KERNEL", "lobovsky": None, "sphericTest2": None}
HDX_VAR = {"taylorGreen": "SPH_TG_HDX", "poiseuille": "SPH_POIS_HDX", "hydrostatic": "SPH_TANK_HDX",
           "cavity": "SPH_CAV_HDX", "damBreak": None,
           "cavity1000": "SPH_CAV_HDX", "lobovsky": None, "sphericTest2": None}
RUN_DIR = {"taylorGreen": "taylorGreen", "poiseuille": "poiseuille",
           "hydrostatic": "hydrostaticTank_fourtakas", "cavity": "cavity_study",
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
# Scheme variants of the Taylor-Green test (its environment variables);
# "reference" is the test's own: kick-drift-kick, fickian shifting
TG_SCHEMES = {
    "reference": {},
    "predictorCorrector": {"SPH_TG_SCHEME": "predictorCorrector"},
    "deltaPlusShifting": {"SPH_TG_SHIFT": "deltaPlus"},
    "kernelCorrection": {"SPH_TG_KC": "1", "SPH_TG_KM": "1"},
    "deltaSPH": {"SPH_TG_DIFF": "molteniColagrossi"},
    "noShifting": {"SPH_TG_SHIFT": "none"},
    # Tensile instability control with delta-plus shifting (as the notes pair
    # them): with the test's background pressure (p > 0 everywhere, so TIC
    # does nothing but cost), and without one (p < 0 over half the domain),
    # next to delta-plus alone without one
    "deltaPlusTIC": {"SPH_TG_SHIFT": "deltaPlus", "SPH_TG_TIC": "1"},
    "deltaPlusTIC_pb0": {"SPH_TG_SHIFT": "deltaPlus", "SPH_TG_TIC": "1", "SPH_TG_PB": "0"},
    "deltaPlus_pb0": {"SPH_TG_SHIFT": "deltaPlus", "SPH_TG_PB": "0"},
}


def configs(case):
    """(kernel, h/dx, scheme) triples of a case."""
    if a.quick:
        return [("wendlandC2", 2.0, "reference")]
    if case in ("hydrostatic", "cavity"):
        return [("wendlandC2", hdx, "reference") for hdx in (1.5, 2.0)]
    if case == "damBreak":
        # the tutorial's scheme (Antuono diffusion), and Fourtakas'
        return [("wendlandC2", 2.0, "reference"), ("wendlandC2", 2.0, "fourtakas")]
    if case in ("cavity1000", "lobovsky", "sphericTest2"):
        return [("wendlandC2", 2.0, "reference")]
    out = [(k, hdx, "reference") for k in KERNELS for hdx in (1.2, 1.3, 1.5, 2.0)]
    if case == "taylorGreen":
        out += [("wendlandC2", 2.0, s) for s in TG_SCHEMES if s != "reference"]
    return out


def copy_tutorial(tutorial, case, ignore):
    """A fresh copy of tutorials/<tutorial> in tests/results/run/RUN_DIR[case]
    (never run in the tutorial itself): (source, path, environment with
    the study's thread count, foamDictionary runner in the copy)."""
    import shutil
    src = os.path.join(ROOT, "tutorials", tutorial)
    path = os.path.join(ROOT, "tests", "results", "run", RUN_DIR[case])
    if os.path.isdir(path):
        shutil.rmtree(path)
    shutil.copytree(src, path, ignore=shutil.ignore_patterns(*ignore))
    env = dict(os.environ, OMP_NUM_THREADS=os.environ.get("SPH_STUDY_THREADS", "1"))

    def fd(*args):
        subprocess.run(["foamDictionary"] + list(args), cwd=path, env=env, check=True,
                       stdout=subprocess.DEVNULL)
    return src, path, env, fd


def run_apps(path, env, apps=("sphSetParticles", "sphFoam")):
    """Run the applications in turn, each with its log.<app>: (all exited 0,
    wall time and peak RSS in bytes of the last one run)."""
    wall, rss = np.nan, np.nan
    for app in apps:
        with open(os.path.join(path, "log." + app), "w") as f:
            t0 = time.time()
            p = subprocess.Popen([app, "-case", path], env=env, stdout=f, stderr=subprocess.STDOUT)
            _, status, ru = os.wait4(p.pid, 0)     # this child's own rusage (peak RSS)
            wall = time.time() - t0
        rss = ru.ru_maxrss*1024
        if os.waitstatus_to_exitcode(status) != 0:
            return False, wall, rss
    return True, wall, rss


def validation_output(script, path, *args):
    """stdout of a tutorial's validation script run on the copy (the
    reference data from SPH_REFDATA where set), also kept in log.<name>."""
    r = subprocess.run(["/usr/bin/python3", script, path] + list(args)
                       + (["--refdata", os.environ["SPH_REFDATA"]] if os.environ.get("SPH_REFDATA") else []),
                       stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    name = os.path.splitext(os.path.basename(script))[0]
    with open(os.path.join(path, "log." + name), "w") as f:
        f.write(r.stdout)
    return r.stdout


def run_dam_break(scheme, n):
    """The damBreak2D tutorial at a/dx = n to T = 2.5 (walls as in the
    tutorial: 4 layers at a/dx 40, more at finer spacing)."""
    a0 = 0.05715
    src, path, env, fd = copy_tutorial("damBreak2D", "damBreak", ("0", "[0-9].*", "log.*", "postProcessing"))
    fd("constant/sphProperties", "-entry", "dx", "-set", "%.17g" % (a0/n))
    if scheme == "fourtakas":
        fd("constant/sphProperties", "-entry", "densityDiffusion/type", "-set", "fourtakas")
    fd("system/controlDict", "-entry", "endTime", "-set", "%.6g" % (2.55/np.sqrt(2*9.81/a0)))
    ok, wall, _ = run_apps(path, env)
    if not ok:
        return np.nan, np.nan, wall, ""
    out = validation_output(os.path.join(path, "validation", "front.py"), path,
                            "--tmax", "2.5", "--time-shift", "0.175", "--no-plot")
    m = re.findall(r"largest deviation ([0-9.]+) %.*without shift ([0-9.]+) %", out)
    log = open(os.path.join(path, "log.sphFoam")).read()
    return (float(m[-1][1])/100, float(m[-1][0])/100, wall, log) if m else (np.nan, np.nan, wall, log)


def run_lobovsky(n):
    """The damBreakLobovsky tutorial at H/dx = n to T = 5.6 (the end of the
    mean-pressure window 5.5, and a little), walls of 4 layers as in the
    tutorial (the tank box = interior + 4 dx); the tutorial's
    validation/pressure.py evaluates it: (mean P at 15 mm over T in
    [3.5, 5.5] / the experimental median - 1, the same against De Courcy's
    2D SPH, the first peak's T_sim - T_exp, wall time, log)."""
    H, g = 0.3, 9.81
    dx = H/n
    src, path, env, fd = copy_tutorial("damBreakLobovsky", "lobovsky",
                                       ("0", "[0-9]*", "log.*", "postProcessing", "*.orig"))
    fd("constant/sphProperties", "-entry", "dx", "-set", "%.17g" % dx)
    fd("system/sphSetParticlesDict", "-entry", "regions/tank/min", "-set", "(%.17g %.17g 0)" % (-4*dx, -4*dx))
    fd("system/sphSetParticlesDict", "-entry", "regions/tank/max", "-set", "(%.17g 0.6 0)" % (1.61 + 4*dx))
    fd("system/controlDict", "-entry", "endTime", "-set", "%.6g" % (5.6/np.sqrt(g/H)))
    nan = (np.nan, np.nan, np.nan)
    ok, wall, _ = run_apps(path, env)
    if not ok:
        return nan + (wall, "")
    out = validation_output(os.path.join(src, "validation", "pressure.py"), path, "--no-plot")
    log = open(os.path.join(path, "log.sphFoam")).read()
    mb = re.findall(r"\(b\) mean P over T in \[[0-9.]+, [0-9.]+\]: sphFoam ([0-9.eE+-]+), experiment median "
                    r"([0-9.eE+-]+)", out)
    md = re.findall(r"De Courcy et al\. 2024 at 0\.05 H: mean ([0-9.eE+-]+)", out)
    ma = re.findall(r"\(a\) peak time T_sim - T_exp = ([0-9.eE+-]+)", out)
    if not mb:
        return nan + (wall, log)
    m_s, m_e = float(mb[-1][0]), float(mb[-1][1])
    return (abs(m_s/m_e - 1), abs(m_s/float(md[-1]) - 1) if md else np.nan,
            float(ma[-1]) if ma else np.nan, wall, log)


def run_spheric_test2(n):
    """The damBreakBox3D tutorial (SPHERIC Test 2) at dx = H/n to t = 6 s,
    in a copy (tests/results/run/sphericTest2_study): the geometry for the
    spacing is set by the tutorial's own setResolution (the function of its
    Allrun, the code of `Allrun -res n`), sphSetParticles and sphFoam are
    run here (wall time and peak memory of sphFoam), the tutorial's
    validation/compare.py evaluates it: (abs(mean P1 over t in [0.8, 1.2] s
    / experiment - 1), H2 RMS depth error over 0-6 s / H, P1 first peak
    t_sim - t_exp, wall time, peak RSS of sphFoam in bytes, log)."""
    H = 0.55
    src, path, env, fd = copy_tutorial("damBreakBox3D", "sphericTest2",
                                       ("[0-9]*", "log.*", "postProcessing", "VTK", "*.orig"))
    nan = (np.nan, np.nan, np.nan)
    allrun = open(os.path.join(path, "Allrun")).read()
    fn = re.search(r"^setResolution\(\)\n\{\n.*?^\}\n", allrun, re.M | re.S)
    if not fn:
        sys.exit("sphericTest2: no setResolution() in %s/Allrun" % src)
    r = subprocess.run(["bash", "-c", fn.group(0) + 'setResolution "$1"', "setResolution", str(n)], cwd=path,
                       env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    with open(os.path.join(path, "log.setResolution"), "w") as f:
        f.write(r.stdout)
    if r.returncode != 0:
        return nan + (np.nan, np.nan, "")
    ok, wall, rss = run_apps(path, env)
    if not ok:
        return nan + (wall, rss, "")
    out = validation_output(os.path.join(src, "validation", "compare.py"), path, "--no-plot")
    log = open(os.path.join(path, "log.sphFoam")).read()
    met = {}
    for l in out.splitlines():
        w = l.split()
        if len(w) >= 2 and w[0] == "metric":
            met[w[1]] = dict(zip(w[2::2], w[3::2]))

    def num(name, key):
        try:
            return float(met[name][key])
        except (KeyError, ValueError):
            return np.nan
    err = abs(num("P1mean", "sim")/num("P1mean", "exp") - 1)
    return (err, num("H2rms", "m")/H, num("P1peakTime", "sim") - num("P1peakTime", "exp"), wall, rss, log)


def run_one(case, kernel, hdx, scheme, n):
    tdir, nvar, _, _ = CASES[case]
    if case == "sphericTest2":
        err, extra, extra2, wall, rss, log = run_spheric_test2(n)
        rates = [float(x) for x in re.findall(r"  ([0-9.e+]+) particle-steps/s", log)]
        return {"case": case, "kernel": kernel, "hdx": hdx, "scheme": scheme, "n": n,
                "error": err, "extra": extra, "extra2": extra2, "wall_s": wall,
                "particle_steps_per_s": np.mean(rates[1:]) if len(rates) > 1 else np.nan,
                "peak_rss_MB": rss/1e6}
    if case == "lobovsky":
        err, extra, extra2, wall, log = run_lobovsky(n)
        rates = [float(x) for x in re.findall(r"  ([0-9.e+]+) particle-steps/s", log)]
        return {"case": case, "kernel": kernel, "hdx": hdx, "scheme": scheme, "n": n,
                "error": err, "extra": extra, "extra2": extra2, "wall_s": wall,
                "particle_steps_per_s": np.mean(rates[1:]) if len(rates) > 1 else np.nan,
                "peak_rss_MB": np.nan}
    if case == "damBreak":
        err, extra, wall, log = run_dam_break(scheme, n)
        rates = [float(x) for x in re.findall(r"  ([0-9.e+]+) particle-steps/s", log)]
        return {"case": case, "kernel": kernel, "hdx": hdx, "scheme": scheme, "n": n,
                "error": err, "extra": extra, "extra2": np.nan, "wall_s": wall,
                "particle_steps_per_s": np.mean(rates[1:]) if len(rates) > 1 else np.nan,
                "peak_rss_MB": np.nan}
    env = dict(os.environ)
    # One thread by default: comparable wall times, and small cases are not
    # held up by a busy second core (SPH_STUDY_THREADS to change it)
    env["OMP_NUM_THREADS"] = os.environ.get("SPH_STUDY_THREADS", "1")
    env[nvar] = str(n)
    env[HDX_VAR[case]] = str(hdx)
    if KERNEL_VAR[case]:
        env[KERNEL_VAR[case]] = kernel
    if case == "taylorGreen":
        env.update(TG_SCHEMES[scheme])
    if case == "cavity":
        env["SPH_CAV_NAME"] = "cavity_study"
    run_dir = RUN_DIR[case]
    if case == "cavity1000":
        # Re 1000 spins up slowly: to t U/L = 50, the mean over 40-50 (20
        # writes); a folder per resolution (the logs stay to be read)
        run_dir = RUN_DIR[case] % n
        env.update({"SPH_CAV_RE": "1000", "SPH_CAV_TEND": "50", "SPH_CAV_TAVG": "10", "SPH_CAV_WRITE": "0.5",
                    "SPH_CAV_NAME": run_dir})
    logFile = os.path.join(ROOT, "tests", "results", "run", run_dir, "log.sphFoam")
    if os.path.exists(logFile):
        os.remove(logFile)      # never read a previous run's log
    t0 = time.time()
    r = subprocess.run(["/usr/bin/python3", os.path.join(ROOT, "tests", "cases", tdir, "test.py")],
                       env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    wall = time.time() - t0
    rss = resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss*1024
    text = r.stdout
    log = open(logFile).read() if os.path.exists(logFile) else ""
    rates = [float(x) for x in re.findall(r"  ([0-9.e+]+) particle-steps/s", log)]
    solver = [float(x) for x in re.findall(r"sphFoam: exit 0, ([0-9.]+) s", text)]
    extra2 = np.nan
    if case == "taylorGreen":
        rows = re.findall(r"t = ([0-9.]+)  amplitude/exact = ([0-9.]+)  L1\(velocity\) = ([0-9.]+)", text)
        err = float(rows[-1][2]) if rows else np.nan
        extra = abs(float(rows[-1][1]) - 1) if rows else np.nan
    elif case == "poiseuille":
        errs = [float(x) for x in re.findall(r"max error ([0-9.]+) %", text)]
        err = max(errs)/100 if errs else np.nan
        extra = np.nan
    elif case == "cavity":
        m = re.findall(r"RMS\(u on x=0.5\)/U = ([0-9.]+)  RMS\(v on y=0.5\)/U = ([0-9.]+)", text)
        err = float(m[-1][0]) if m else np.nan
        extra = float(m[-1][1]) if m else np.nan
    elif case == "cavity1000":
        with open(os.path.join(ROOT, "tests", "results", "run", run_dir, "log.test"), "w") as f:
            f.write(text)
        m = re.findall(r"both centrelines: RMS/U = ([0-9.]+)", text)
        st = re.findall(r"steady: mean profiles over .* differ by ([0-9.e+-]+) U at most;"
                        r" last two writes \(t = [^)]*\) by ([0-9.e+-]+) U", text)
        err = float(m[-1]) if m else np.nan
        extra = float(st[-1][1]) if st else np.nan
        extra2 = float(st[-1][0]) if st else np.nan
    else:
        m = re.findall(r"fourtakas: pressure within 2 % of rho0 g H \(max ([0-9.]+) %\)", text)
        err = float(m[0])/100 if m else np.nan
        extra = np.nan
    return {"case": case, "kernel": kernel, "hdx": hdx, "scheme": scheme, "n": n,
            "error": err, "extra": extra, "extra2": extra2, "wall_s": solver[-1] if solver else wall,
            "particle_steps_per_s": np.mean(rates[1:]) if len(rates) > 1 else (rates[0] if rates else np.nan),
            "peak_rss_MB": rss/1e6}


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
        if selected(v["case"], v["kernel"], v["hdx"], v["scheme"]):
            continue
        rows.append({k: (v[k] if k in ("case", "kernel", "scheme") else
                         int(v[k]) if k == "n" else float(v.get(k, "nan"))) for k in KEYS})
for case, (tdir, nvar, quick, full) in CASES.items():
    ns = quick if a.quick else full
    for (kernel, hdx, scheme) in configs(case):
        if not selected(case, kernel, hdx, scheme):
            continue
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
            if not (p >= 0.8):
                failures.append("%s %s: observed order %.2f < 0.8" % (case, cfg, p))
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
        md.append("Runs without a result (refused at set-up or blown up; see the case test): " + "; ".join(
            "%s h/dx %.1f %s n %d" % (r["kernel"], r["hdx"], r["scheme"], r["n"]) for r in failed) + "\n")
    md.append("![%s](%s.png)\n" % (case, case))
with open(os.path.join(out, "study.md"), "w") as f:
    f.write("\n".join(md) + "\n")
print("wrote", os.path.join(out, "study.md"))
for msg in failures:
    print("FAIL", msg)
sys.exit(1 if failures else 0)
