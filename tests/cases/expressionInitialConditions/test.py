# This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).
"""Initial conditions from expressions of x, y, z: a fluid region with
velocity { type expression; U "vector(...)"; } and pressure { type
expression; p "..."; }, and a wall region with an expression velocity (the
wall velocity), set by sphSetParticles (2D, Tait, gravity and hydrostatic
yes, background pressure; a second case with a linear equation of state
and an expression that uses every operator and most functions) and by
sphPacking (2D, packed, so the particles are off the lattice; 3D with a
z-dependent expression).  At every written particle, evaluated here in
Python (math, i.e. the same libm) at the written position:

    U    = the region's velocity expression (fluid and wall regions)
    p    = p_b + rho0 |g| max(H - y, 0) + the pressure expression (fluid),
           p_b + rho0 |g| max(H - y, 0) (wall)
    rho  = the inverse equation of state of p (Tait or linear)
    mass = rho dx^D

each to round-off (relative 1e-12 of the field's scale)."""
import math
import os
import sys
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "lib"))
from sphcase import Case, Checks, np

c = Checks()
RHO0 = 1000.0
G = 9.81
CONTROL = {"application": "sphFoam", "startTime": 0, "endTime": 1, "deltaT": 1e-4,
           "writeControl": "timeStep", "writeInterval": 1, "writeFormat": "ascii",
           "writePrecision": 17}


def sph_properties(dim, dx, eos):
    return {"dimension": dim, "dx": dx, "cloudName": "particles",
            "kernel": {"type": "wendlandC2", "hdx": 2.0},
            "fluid": {"rho0": RHO0, "equationOfState": eos}}


def inverse_eos(p, eos):
    pb = eos.get("backgroundPressure", 0.0)
    c0 = eos["c0"]
    if eos["type"] == "linear":
        return RHO0 + (p - pb) / (c0 * c0)
    gamma = eos.get("gamma", 7.0)
    return RHO0 * (1 + gamma * (p - pb) / (RHO0 * c0 * c0)) ** (1 / gamma)


def compare(name, got, want):
    got = np.asarray(got, float)
    want = np.asarray(want, float)
    scale = max(np.abs(want).max(), 1e-300)
    err = np.abs(got - want).max() / scale
    c.check("%s to round-off" % name, got.shape == want.shape and err < 1e-12,
            "(max relative error %.2e of scale %.4g, %d values)" % (err, scale, want.size))


def check_case(label, case, dim, dx, eos, H, regions):
    """regions: list of (type 0/1, U(x, y, z) -> 3-tuple, p(x, y, z) or None, inside(x, y, z))"""
    cl = case.cloud("0")
    x = cl["positions"]
    n = len(x)
    t = cl["type"].astype(int)
    U = np.zeros((n, 3))
    p = np.zeros(n)
    owner = np.full(n, -1)
    for k, (typ, uf, pf, inside) in enumerate(regions):
        for i in range(n):
            if owner[i] < 0 and t[i] == typ and inside(*x[i]):
                owner[i] = k
    c.check("%s: every particle in one of the regions" % label, (owner >= 0).all(),
            "(%d of %d unassigned)" % ((owner < 0).sum(), n))
    pb = eos.get("backgroundPressure", 0.0)
    for i in range(n):
        typ, uf, pf, _ = regions[owner[i]]
        xi, yi, zi = x[i]
        U[i] = uf(xi, yi, zi)
        p[i] = pb + RHO0 * G * max(H - yi, 0.0)
        if pf is not None:
            p[i] += pf(xi, yi, zi)
    nf = int((t == 0).sum())
    walls = any(r[0] == 1 for r in regions)
    c.check("%s: fluid%s particles" % (label, " and wall" if walls else ""),
            nf > 0 and (nf < n) == walls, "(%d fluid, %d wall)" % (nf, n - nf))
    compare("%s: U" % label, cl["U"], U)
    compare("%s: p" % label, cl["p"], p)
    rho = inverse_eos(p, eos)
    compare("%s: rho = inverse EOS(p)" % label, cl["rho"], rho)
    compare("%s: mass = rho dx^%d" % (label, dim), cl["mass"], rho * dx ** dim)
    # The expressions are not trivial: the pressure varies over the fluid
    pf_ = cl["p"][t == 0]
    c.check("%s: the pressure varies over the fluid" % label, pf_.max() - pf_.min() > 100,
            "(%.1f .. %.1f Pa)" % (pf_.min(), pf_.max()))


def g_file(case):
    case.write("constant/g", "uniformDimensionedVectorField", None,
               raw="dimensions      [0 1 -2 0 0 0 0];\nvalue           (0 %g 0);\n" % -G)


def in_box(lo, hi):
    return lambda x, y, z: all(lo[d] < v < hi[d] for d, v in enumerate((x, y)))


# --- sphSetParticles, Tait, the brief's expressions -------------------------
DX = 0.02
H = 1.0
TAIT = {"type": "tait", "gamma": 7, "c0": 1500, "backgroundPressure": 1000}
case = Case("expressionInitialConditions_setParticles")
case.write("system/controlDict", "dictionary", CONTROL)
case.write("constant/sphProperties", "dictionary", sph_properties(2, DX, TAIT))
g_file(case)
case.write("system/sphSetParticlesDict", "dictionary", None, raw=(
    "hydrostatic yes;\nfreeSurface %g;\n"
    "regions\n{\n"
    "    water { type fluid; min (-0.5 0 0); max (0.5 1 0);\n"
    "            velocity { type expression; U \"vector(-100*x, 100*y, 0)\"; }\n"
    "            pressure { type expression; p \"5000*(1 - x*x - y*y)\"; } }\n"
    "    tank  { type wall; min (-0.6 -0.1 0); max (0.6 1.2 0); holes ( { min (-0.5 0 0); max (0.5 2 0); } );\n"
    "            velocity { type expression; U \"vector(2*sin(pi*y), 0.5*x^2, 0)\"; } }\n"
    "}\n" % H))
case.run("sphSetParticles")
check_case("sphSetParticles (tait)", case, 2, DX, TAIT, H, [
    (0, lambda x, y, z: (-100 * x, 100 * y, 0.0), lambda x, y, z: 5000 * (1 - x * x - y * y),
     in_box((-0.5, 0), (0.5, 1))),
    (1, lambda x, y, z: (2 * math.sin(math.pi * y), 0.5 * x ** 2, 0.0), None, lambda x, y, z: True),
])

# --- sphSetParticles, linear EOS, every operator and most functions ---------
LIN = {"type": "linear", "c0": 60}
PEXPR = ("1000*(sqr(x) + pow(y, 2)) + 100*log(2 + x) - 50*tan(0.3*y) + 10*mag(vector(x, y, 0))"
         " - -x^2*300 + 2^3^2/512*40 + 20*exp(-y)*cos(3*x) - 7*sqrt(abs(x - 0.1)) + 30*atan2(y, x + 2)"
         " + 5*(x - y)/(1 + y) + 3*hypot(x, y) + 2*min(x, y) - 2*max(x, y) + sign(x)*floor(3*y)"
         " + 4*sinh(y) + cosh(x) + 6*tanh(x) + 2*asin(0.5*y) + acos(0.4*x) + atan(x) + log10(3 + y)"
         " + ceil(2*x) + pi() + pi")


def p_lin(x, y, z):
    s = (1000 * (x * x + y ** 2) + 100 * math.log(2 + x) - 50 * math.tan(0.3 * y)
         + 10 * math.sqrt(x * x + y * y) - (-(x ** 2) * 300) + 2 ** 3 ** 2 / 512 * 40
         + 20 * math.exp(-y) * math.cos(3 * x) - 7 * math.sqrt(abs(x - 0.1)) + 30 * math.atan2(y, x + 2)
         + 5 * (x - y) / (1 + y) + 3 * math.hypot(x, y) + 2 * min(x, y) - 2 * max(x, y)
         + (1 if x > 0 else (-1 if x < 0 else 0)) * math.floor(3 * y)
         + 4 * math.sinh(y) + math.cosh(x) + 6 * math.tanh(x) + 2 * math.asin(0.5 * y) + math.acos(0.4 * x)
         + math.atan(x) + math.log10(3 + y) + math.ceil(2 * x) + math.pi + math.pi)
    return s


case = Case("expressionInitialConditions_setParticlesLinear")
case.write("system/controlDict", "dictionary", CONTROL)
case.write("constant/sphProperties", "dictionary", sph_properties(2, DX, LIN))
g_file(case)
case.write("system/sphSetParticlesDict", "dictionary", None, raw=(
    "hydrostatic yes;\nfreeSurface %g;\n"
    "regions\n{\n"
    "    water { type fluid; min (-0.5 0 0); max (0.5 1 0);\n"
    "            velocity { type expression; U \"vector(0.5*cos(2*pi*x)*sin(2*pi*y), -(x + 1)^2/4, 0) + vector(0, 0, 0)*2 - x*vector(0.1, 0, 0)/2\"; }\n"
    "            pressure { type expression; p \"%s\"; } }\n"
    "    tank  { type wall; min (-0.6 -0.1 0); max (0.6 1.2 0); holes ( { min (-0.5 0 0); max (0.5 2 0); } ); }\n"
    "}\n" % (H, PEXPR)))
case.run("sphSetParticles")
check_case("sphSetParticles (linear, every operator)", case, 2, DX, LIN, H, [
    (0, lambda x, y, z: (0.5 * math.cos(2 * math.pi * x) * math.sin(2 * math.pi * y) - x * 0.1 / 2,
                         -((x + 1) ** 2) / 4, 0.0), p_lin, in_box((-0.5, 0), (0.5, 1))),
    (1, lambda x, y, z: (0.0, 0.0, 0.0), None, lambda x, y, z: True),
])

# --- sphPacking, 2D, packed (off the lattice) -------------------------------
case = Case("expressionInitialConditions_packing")
case.write("system/controlDict", "dictionary", CONTROL)
case.write("constant/sphProperties", "dictionary", sph_properties(2, DX, TAIT))
g_file(case)
case.write("system/sphPackingDict", "dictionary", None, raw=(
    "hydrostatic yes;\nfreeSurface %g;\n"
    "regions\n{\n"
    "    tank  { type wall; shape { type difference; from { type box; min (-0.6 -0.1 0); max (0.6 1.2 0); }"
    " subtract { inner { type box; min (-0.5 0 0); max (0.5 2 0); } } };\n"
    "            velocity { type expression; U \"vector(2*sin(pi*y), 0.5*x^2, 0)\"; } }\n"
    "    body  { type wall; shape { type cylinder; centre (0 0.5 0); radius 0.15; } }\n"
    "    water { type fluid; shape { type difference; from { type box; min (-0.5 0 0); max (0.5 1 0); }"
    " subtract { body { type cylinder; centre (0 0.5 0); radius 0.15; } } };\n"
    "            velocity { type expression; U \"vector(-100*x, 100*y, 0)\"; }\n"
    "            pressure { type expression; p \"5000*(1 - x*x - y*y)\"; } }\n"
    "}\npacking { maxIter 60; }\n" % H))
case.run("sphPacking")
cl = case.cloud("0")
off = np.abs((cl["positions"][:, :2] / DX - 0.5) - np.round(cl["positions"][:, :2] / DX - 0.5)).max()
c.check("sphPacking: the particles are packed off the lattice", off > 1e-3, "(largest offset %.3f dx)" % off)


def in_cylinder(x, y, z):
    return x * x + (y - 0.5) ** 2 < 0.15 ** 2 + 1e-9


check_case("sphPacking (2D)", case, 2, DX, TAIT, H, [
    (0, lambda x, y, z: (-100 * x, 100 * y, 0.0), lambda x, y, z: 5000 * (1 - x * x - y * y),
     lambda x, y, z: True),
    # body (a wall, no velocity) before the tank: the particles inside the cylinder
    (1, lambda x, y, z: (0.0, 0.0, 0.0), None, in_cylinder),
    (1, lambda x, y, z: (2 * math.sin(math.pi * y), 0.5 * x ** 2, 0.0), None, lambda x, y, z: True),
])

# --- sphPacking, 3D, z in the expressions ------------------------------------
DX3 = 0.05
case = Case("expressionInitialConditions_packing3D")
case.write("system/controlDict", "dictionary", CONTROL)
case.write("constant/sphProperties", "dictionary", sph_properties(3, DX3, TAIT))
g_file(case)
case.write("system/sphPackingDict", "dictionary", None, raw=(
    "hydrostatic yes;\nfreeSurface 0.5;\n"
    "regions\n{\n"
    "    water { type fluid; shape { type box; min (0 0 0); max (0.5 0.5 0.5); };\n"
    "            velocity { type expression; U \"vector(y - z, z - x, x*y)\"; }\n"
    "            pressure { type expression; p \"3000*exp(-(x^2 + y^2 + z^2)) - 800*z\"; } }\n"
    "}\npacking { maxIter 20; }\n"))
case.run("sphPacking")
check_case("sphPacking (3D)", case, 3, DX3, TAIT, 0.5, [
    (0, lambda x, y, z: (y - z, z - x, x * y), lambda x, y, z: 3000 * math.exp(-(x ** 2 + y ** 2 + z ** 2)) - 800 * z,
     lambda x, y, z: True),
])
c.finish()
