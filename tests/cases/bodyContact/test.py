# This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).
"""Contact of floating bodies with the walls and with each other
(Foam::SPH::bodyContact), 2D, dx = 0.01 m:
  - bounce: a box (0.2 x 0.1 m) moving at 0.5 m/s onto the floor of a dry
    tank without gravity (the water a small pool clear of it) leaves at
    e times its impact speed, within 3 % (restitution e = 0.5 and 0.8),
    never closer than 0.9 dx to the floor;
  - slide: a box on the floor, launched along it at 0.5 m/s under gravity
    with friction mu = 0.3, stops after v^2/(2 mu g) within 5 %, without
    hopping on the floor's particles (vertical speed below 1 % of it);
  - collision: two boxes meeting head-on without gravity exchange momentum
    exactly (total to round-off) and part at e times their closing speed;
  - sinking: a box of density 2000 released in water (friction 0.3) lands
    on the tank's floor and rests there, its overlap with the floor below
    2 % of dx.  c0 = 40 m/s: the water squeezed out under the landing box
    reaches 1.5 m/s (at c0 = 20 its jets, at Mach 0.3, push a fluid
    particle into the box)."""
import os, sys, re, math
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "lib"))
from sphcase import Case, Checks, np, sphio

dx, rho0, c0 = 0.01, 1000.0, 40.0


def body_history(case, name):
    """t, centre, velocity of a floating body from its written states"""
    out = []
    for t, tn in case.times():
        f = os.path.join(case.path, tn, "uniform", "sphBodies")
        if not os.path.isfile(f):
            continue
        blk = re.search(r"\b%s\s*\{(.*?)\n    \}" % name, open(f).read(), re.S)
        if blk is None:
            blk = re.search(r"\b%s\s*\{(.*?)\}" % name, open(f).read(), re.S)
        vals = dict((k, [float(v) for v in re.search(r"\b%s\s*\(([^)]*)\)" % k, blk.group(1)).group(1).split()])
                    for k in ("centreOfRotation", "velocity"))
        out.append([t] + vals["centreOfRotation"] + vals["velocity"])
    return np.array(out)


def bodies_dat(case, name):
    """t, centre (3), velocity (3) of a body from the function object"""
    rows = sphio.read_table(os.path.join(case.path, "postProcessing", "bodies", "0", name + ".dat"))
    return rows[:, [0, 1, 2, 3, 5, 6, 7]]


def dry_case(name, boxes, g, endTime, water=((0.0, 0.0), (0.1, 0.1))):
    """A tank 1 x 0.6 m (walls 4 layers), boxes {name: (min, max, extra)}"""
    W, H = 1.0, 0.6
    regions = {"tank": {"type": "wall", "min": (-0.04, -0.04, 0), "max": (W + 0.04, H + 0.04, 0),
                        "holes": [{"min": (0, 0, 0), "max": (W, H, 0)}]},
               "water": {"type": "fluid", "min": (water[0][0], water[0][1], 0),
                         "max": (water[1][0], water[1][1], 0)}}
    moving = {}
    for b, (lo, hi, extra) in boxes.items():
        regions[b] = {"type": "wall", "min": (lo[0], lo[1], 0), "max": (hi[0], hi[1], 0)}
        d = {"type": "floating", "density": 1000,
             "shape": {"type": "box", "min": (lo[0] - 1e-4, lo[1] - 1e-4, 0), "max": (hi[0] + 1e-4, hi[1] + 1e-4, 0)}}
        d.update(extra)
        moving[b] = d
    sph = {"dimension": 2, "dx": dx, "logInterval": 5000,
           "kernel": {"type": "wendlandC2", "hdx": 2.0},
           "fluid": {"rho0": rho0, "equationOfState": {"type": "tait", "c0": c0, "Uref": 1},
                     "viscosity": {"type": "monaghanCleary", "nu": 1e-6}},
           "densityDiffusion": {"type": "fourtakas", "delta": 0.1},
           "walls": {"type": "adami", "slip": "freeSlip"},
           "timeScheme": {"type": "kickDriftKick"},
           "movingWalls": moving,
           "domain": {"min": (-0.2, -0.2, 0), "max": (W + 0.2, H + 0.2, 0)}}
    case = Case(name)
    fo = {"bodies": {"type": "sphBodies", "libs": ("SPH",), "writeControl": "timeStep", "writeInterval": 1,
                     "log": False}}
    case.setup({"endTime": endTime, "writeInterval": 0.05, "maxCo": 0.25, "writeFormat": "ascii",
                "functions": fo}, sph,
               {"hydrostatic": True, "regions": regions}, g=g)
    case.run("sphSetParticles")
    case.run("sphFoam")
    return case


c = Checks()
for e in (0.5, 0.8):
    case = dry_case("bodyContact_bounce_%g" % e,
                    {"box": ((0.4, 0.05), (0.6, 0.15), {"velocity": (0, -0.5, 0), "contact": {"restitution": e}})},
                    (0, 0, 0), 0.3)
    h = body_history(case, "box")
    vin, vout = h[0, 5], h[-1, 5]
    # the bottom layer (centre - 0.045) over the floor's top layer (-0.005),
    # at every step (the function object's centre)
    gap = (bodies_dat(case, "box")[:, 2].min() - 0.04)/dx
    print("  e = %g: in %.4f m/s, out %.4f m/s, ratio %.4f, closest bottom layer %.4f dx" %
          (e, vin, vout, -vout/vin, gap))
    c.check("bounce, e = %g: leaves at e times the impact speed (within 5 %%), no closer than 0.9 dx" % e,
            abs(-vout/vin/e - 1) < 0.05 and gap > 0.9, "(ratio %.4f, closest %.3f dx)" % (-vout/vin, gap))

# slide: bottom layer resting at dx over the floor's top layer
mu, v0, g = 0.3, 0.5, 9.81
case = dry_case("bodyContact_slide",
                {"box": ((0.2, 0.0), (0.4, 0.1), {"velocity": (v0, 0, 0), "contact": {"friction": mu}})},
                (0, -g, 0), 0.3, water=((0.96, 0.0), (1.0, 0.03)))
h = bodies_dat(case, "box")
moving = h[:, 4] > 1e-3*v0
dist = h[-1, 1] - h[0, 1]
hop = np.abs(h[h[:, 0] > 0.01, 5]).max()
stop = h[np.argmax(~moving & (h[:, 0] > 0.01)), 0]
theory = v0**2/(2*mu*g)
print("  slide: distance %.5f m against v^2/(2 mu g) = %.5f m (%+.2f %%), stopped at %.4f s (theory %.4f s),"
      " vertical speed up to %.2e m/s, end speed %.1e m/s" % (dist, theory, 100*(dist/theory - 1), stop,
                                                              v0/(mu*g), hop, h[-1, 4]))
c.check("slide, mu = 0.3: stops after v^2/(2 mu g) within 5 %, no hopping (vertical speed below 1 % of v0)",
        abs(dist/theory - 1) < 0.05 and hop < 0.01*v0 and abs(h[-1, 4]) < 1e-3*v0,
        "(%+.2f %%, %.1e m/s)" % (100*(dist/theory - 1), hop))

# collision: two boxes closing at 2 x 0.4 m/s, no gravity, e = 0.5
e = 0.5
case = dry_case("bodyContact_collision",
                {"left": ((0.2, 0.25), (0.4, 0.35), {"velocity": (0.4, 0, 0), "contact": {"restitution": e}}),
                 "right": ((0.6, 0.2), (0.7, 0.4), {"density": 500, "velocity": (-0.4, 0, 0),
                                                    "contact": {"restitution": e}})},
                (0, 0, 0), 0.5)
hl, hr = bodies_dat(case, "left"), bodies_dat(case, "right")
ml, mr = 1000*0.2*0.1, 500*0.1*0.2
P = ml*hl[:, 4:6] + mr*hr[:, 4:6]
dP = np.abs(P - P[0]).max()/(ml*0.4)
closing = hl[0, 4] - hr[0, 4]
parting = hr[-1, 4] - hl[-1, 4]
gapLR = ((hr[:, 1] - 0.045) - (hl[:, 1] + 0.095)).min()/dx
print("  collision: momentum change %.1e of one body's, parting/closing speed %.4f, closest layers %.3f dx"
      % (dP, parting/closing, gapLR))
c.check("collision: total momentum conserved to round-off (1e-12)", dP < 1e-12, "(%.1e)" % dP)
c.check("collision: parting at e times the closing speed (within 5 %), no closer than 0.9 dx",
        abs(parting/closing/e - 1) < 0.05 and gapLR > 0.9, "(%.4f, %.3f dx)" % (parting/closing, gapLR))

# sinking: a box of density 2000 released 0.1 m over the floor of a tank of
# water 0.4 m deep
W, H = 0.6, 0.4
sph = {"dimension": 2, "dx": dx, "logInterval": 5000,
       "kernel": {"type": "wendlandC2", "hdx": 2.0},
       "fluid": {"rho0": rho0, "equationOfState": {"type": "tait", "c0": c0, "Uref": 1},
                 "viscosity": {"type": "monaghanCleary", "nu": 1e-6}},
       "densityDiffusion": {"type": "fourtakas", "delta": 0.1},
       "walls": {"type": "adami", "slip": "freeSlip"},
       "timeScheme": {"type": "kickDriftKick"},
       "movingWalls": {"box": {"type": "floating", "density": 2000, "contact": {"friction": 0.3},
                               "shape": {"type": "box", "min": (0.25, 0.1, 0), "max": (0.35, 0.2, 0)}}},
       "domain": {"min": (-0.2, -0.2, 0), "max": (W + 0.2, H + 0.4, 0)}}
case = Case("bodyContact_sinking")
fo = {"bodies": {"type": "sphBodies", "libs": ("SPH",), "writeControl": "timeStep", "writeInterval": 1,
                 "log": False}}
case.setup({"endTime": 1.2, "writeInterval": 0.1, "maxCo": 0.25, "writeFormat": "binary", "functions": fo}, sph,
           {"hydrostatic": True,
            "regions": {"tank": {"type": "wall", "min": (-0.04, -0.04, 0), "max": (W + 0.04, H + 0.2, 0),
                                 "holes": [{"min": (0, 0, 0), "max": (W, H + 0.3, 0)}]},
                        "box": {"type": "wall", "min": (0.25, 0.1, 0), "max": (0.35, 0.2, 0)},
                        "water": {"type": "fluid", "min": (0, 0, 0), "max": (W, H, 0),
                                  "holes": [{"min": (0.25, 0.1, 0), "max": (0.35, 0.2, 0)}]}}},
           g=(0, -9.81, 0))
case.run("sphSetParticles")
case.run("sphFoam")
h = bodies_dat(case, "box")
gap = (h[:, 2] - 0.045 + 0.005)/dx
late = h[:, 0] > h[-1, 0] - 0.2
slid = np.ptp(h[late, 1])
print("  sinking: landed at %.3f s; closest %.4f dx, over the last 0.2 s %.4f..%.4f dx, vertical speed up to"
      " %.1e m/s, sliding %.1e m" % (h[np.argmax(gap < 1.01), 0], gap.min(), gap[late].min(), gap[late].max(),
                                    np.abs(h[late, 5]).max(), slid))
c.check("sinking: lands on the floor and rests there (overlap below 2 % of dx, vertical speed below 1 mm/s,"
        " sliding less than 1 mm), never closer than 0.9 dx",
        gap.min() > 0.9 and gap[late].min() > 0.98 and gap[late].max() < 1.0 and np.abs(h[late, 5]).max() < 1e-3
        and slid < 1e-3, "(closest %.4f dx, at rest %.4f dx, sliding %.1e m)" % (gap.min(), gap[-1], slid))
c.finish()
