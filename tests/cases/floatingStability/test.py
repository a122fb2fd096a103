# This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).
"""Stability of a floating box from a 10-degree tilt: two boxes of density
500 kg/m^3 floating at Archimedes' draft d = h/2 in a tank of water,
tilted by 10 degrees about their centre of mass and released.  The wide
one (b x h = 0.4 x 0.2 m) has the metacentric height
GM = d/2 + b^2/(12 d) - h/2 = +0.083 m and rolls back through upright,
its roll decaying (below 7 degrees over the last second of 3 s, the mean
there within 2 degrees of upright; measured 5.3 and 0.3); the tall one
(0.2 x 0.4 m, GM = -0.083 m) capsizes: past 30 degrees (it turns over to
about 90 degrees).  The tilted start is made from
sphSetParticles' upright one: the box's particles turned about its centre,
the water's lattice refilled around it (hydrostatic, a spacing clear of
the box)."""
import os, sys, re, math
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "lib"))
from sphcase import Case, Checks, np

W, H, dx, rho0, c0, g = 2.0, 0.6, 0.01, 1000.0, 25.0, 9.81
tilt = math.radians(10)


def read_list(path):
    txt = open(path).read()
    m = re.search(r"\n(\d+)\n\(\n", txt)
    if m is None:
        # a uniform list, N{value}
        m = re.search(r"\n(\d+)\{(.*)\}", txt)
        return txt[:m.start()] + "\n", [m.group(2)]*int(m.group(1))
    n = int(m.group(1))
    body = txt[m.end():].split("\n")[:n]
    return txt[:m.start()] + "\n", body


def write_list(path, head, items):
    with open(path, "w") as f:
        f.write(head + "%d\n(\n" % len(items) + "\n".join(items) + "\n)\n")


def tilted_case(name, b, h):
    d = 0.5*h                                   # rho_b/rho0 = 1/2
    yc = H - d + h/2                            # centre of mass, upright at its draft
    lo, hi = (1 - b/2, yc - h/2), (1 + b/2, yc + h/2)
    sph = {"dimension": 2, "dx": dx, "logInterval": 2000,
           "kernel": {"type": "wendlandC2", "hdx": 2.0},
           "fluid": {"rho0": rho0, "equationOfState": {"type": "tait", "c0": c0, "Uref": 1},
                     "viscosity": {"type": "monaghanCleary", "nu": 1e-6}},
           "densityDiffusion": {"type": "fourtakas", "delta": 0.1},
           "walls": {"type": "adami", "slip": "freeSlip"},
           "timeScheme": {"type": "kickDriftKick"},
           "movingWalls": {"box": {"type": "floating", "density": 500,
                                   "shape": {"type": "box", "min": (0.5, 0.2, 0), "max": (1.5, 1.0, 0)}}},
           "dampingZones": {"left": {"start": (0.5, 0, 0), "end": (0, 0, 0), "beta": 10},
                            "right": {"start": (1.5, 0, 0), "end": (2, 0, 0), "beta": 10}},
           "domain": {"min": (-0.2, -0.2, 0), "max": (2.2, 1.4, 0)}}
    case = Case(name)
    case.setup({"endTime": 3.0, "writeInterval": 0.02, "maxCo": 0.25, "writeFormat": "ascii"}, sph,
               {"hydrostatic": True,
                "regions": {"tank": {"type": "wall", "min": (-0.04, -0.04, 0), "max": (W + 0.04, 1.2, 0),
                                     "holes": [{"min": (0, 0, 0), "max": (W, 2, 0)}]},
                            "box": {"type": "wall", "min": (lo[0], lo[1], 0), "max": (hi[0], hi[1], 0)},
                            "water": {"type": "fluid", "min": (0, 0, 0), "max": (W, H, 0),
                                      "holes": [{"min": (lo[0], lo[1], 0), "max": (hi[0], hi[1], 0)}]}}},
               g=(0, -g, 0))
    case.run("sphSetParticles")
    cdir = os.path.join(case.path, "0", "lagrangian", "particles")
    fields = ["positions", "type", "U", "rho", "p", "mass", "origId"]
    data = dict((f, read_list(os.path.join(cdir, f))) for f in fields)
    pos = np.array([[float(v) for v in re.match(r"\(([^)]*)\)", s).group(1).split()] for s in data["positions"][1]])
    typ = np.array([int(s) for s in data["type"][1]])
    inbox = (typ == 1) & (pos[:, 0] > lo[0]) & (pos[:, 0] < hi[0]) & (pos[:, 1] > lo[1]) & (pos[:, 1] < hi[1])
    cx, cy = 1.0, yc
    ct, st = math.cos(tilt), math.sin(tilt)
    rows = {f: list(data[f][1]) for f in fields}

    def clear_of_box(x, y):
        # distance to the tilted box's surface, in its own axes
        u = (x - cx)*ct + (y - cy)*st
        v = -(x - cx)*st + (y - cy)*ct
        return abs(u) > b/2 + 0.5*dx or abs(v) > h/2 + 0.5*dx

    keep = []
    for i in range(len(typ)):
        x, y = pos[i, 0], pos[i, 1]
        if inbox[i]:
            xr = cx + (x - cx)*ct - (y - cy)*st
            yr = cy + (x - cx)*st + (y - cy)*ct
            rows["positions"][i] = "(%.17g %.17g 0) -1" % (xr, yr)
            keep.append(i)
        elif typ[i] == 0 and not clear_of_box(x, y):
            continue
        else:
            keep.append(i)
    out = {f: [rows[f][i] for i in keep] for f in fields}
    # refill the water's lattice where the upright box was
    B = rho0*c0**2/7
    for ix in range(int(round(lo[0]/dx)), int(round(hi[0]/dx))):
        for iy in range(int(round(lo[1]/dx)), int(round(H/dx))):
            x, y = (ix + 0.5)*dx, (iy + 0.5)*dx
            if not clear_of_box(x, y):
                continue
            p = rho0*g*(H - y)
            rho = rho0*(1 + p/B)**(1/7)
            out["positions"].append("(%.17g %.17g 0) -1" % (x, y))
            out["type"].append("0")
            out["U"].append("(0 0 0)")
            out["rho"].append("%.17g" % rho)
            out["p"].append("%.17g" % p)
            out["mass"].append("%.17g" % (rho*dx*dx))
            out["origId"].append("0")
    out["origId"] = [str(k) for k in range(len(out["positions"]))]
    for f in fields:
        write_list(os.path.join(cdir, f), data[f][0], out[f])
    return case


def roll_history(case):
    ts, th = [], []
    for t, name in case.times():
        f = os.path.join(case.path, name, "uniform", "sphBodies")
        if not os.path.isfile(f):
            continue
        q = [float(v) for v in re.search(r"\borientation\s*\(([^)]*)\)", open(f).read()).group(1).split()]
        ts.append(t)
        # the body's orientation is relative to its start, tilted already
        th.append(math.degrees(tilt + math.atan2(q[3], q[0])))
    return np.array(ts), np.array(th)


c = Checks()
for name, b, h, stable in (("floatingStability_wide", 0.4, 0.2, True), ("floatingStability_tall", 0.2, 0.4, False)):
    d = 0.5*h
    GM = d/2 + b*b/(12*d) - h/2
    case = tilted_case(name, b, h)
    case.run("sphFoam")
    ts, th = roll_history(case)
    late = ts >= ts[-1] - 1.0
    print("  %s: b x h = %g x %g m, GM = %+.3f m; roll from %.1f deg: at the end %.1f deg, over the last second"
          " within %.1f deg" % (name, b, h, GM, th[0], th[-1], np.abs(th[late]).max()))
    if stable:
        c.check("GM > 0 (b x h = %g x %g): rolls back through upright, the roll decaying (below 7 deg over the"
                " last second, its mean within 2 deg of upright)" % (b, h),
                th.min() < 0 and np.abs(th[late]).max() < 7 and abs(th[late].mean()) < 2,
                "(largest %.2f deg, mean %.2f deg)" % (np.abs(th[late]).max(), th[late].mean()))
    else:
        c.check("GM < 0 (b x h = %g x %g): capsizes (past 30 deg)" % (b, h), np.abs(th).max() > 30,
                "(%.1f deg)" % np.abs(th).max())
c.finish()
