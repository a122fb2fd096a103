# This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).
"""sphPacking packs a small 2D cylinder in a box, a small 3D sphere in a box
and a small 3D STL ellipsoid in a box.  For each, Gamma_i = sum_j W_ij V_j
of the fluid particles is recomputed here from the written start time
(Wendland C2, h = 2 dx, fluid and wall particles) and must meet the
criteria of issue 6: std(Gamma) < 0.5 % and every |Gamma_i - 1| < 2 %, and
improve on the cut lattice it started from (metrics.dat) at least 4 times
in both. The
fluid must stay inside its region, the masses be rho0 dx^D, and the
metrics.dat of the packed state agree with the recomputed Gamma."""
import os
import subprocess
import sys
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "lib"))
from sphcase import Case, Checks, np, ROOT
from kernels import wendland_c2

c = Checks()
RHO0 = 1000.0


def sph_properties(dim, dx):
    return {"dimension": dim, "dx": dx, "cloudName": "particles",
            "kernel": {"type": "wendlandC2", "hdx": 2.0},
            "fluid": {"rho0": RHO0, "equationOfState": {"type": "tait", "gamma": 7, "c0": 20},
                      "viscosity": {"type": "artificial", "alpha": 0.02}}}


def tank(lo, hi, t):
    return ("{ type difference; from { type box; min (%s); max (%s); } "
            "subtract { inner { type box; min (%s); max (%s); } } }"
            % (" ".join(str(v - t) for v in lo), " ".join(str(v + t) for v in hi),
               " ".join(map(str, lo)), " ".join(map(str, hi))))


def packing_dict(lo, hi, t, body):
    return ("regions\n{\n"
            "    tank  { type wall; shape %s; }\n"
            "    body  { type wall; shape %s; }\n"
            "    water { type fluid; shape { type difference; from { type box; min (%s); max (%s); }"
            " subtract { body %s } } }\n}\n"
            "packing { maxIter 1500; logInterval 100; }\n"
            % (tank(lo, hi, t), body, " ".join(map(str, lo)), " ".join(map(str, hi)), body))


def gamma(x, dim, dx, V, targets):
    h = 2.0 * dx
    out = np.empty(len(targets))
    for k0 in range(0, len(targets), 256):
        idx = targets[k0:k0 + 256]
        r = np.sqrt(((x[idx, None, :] - x[None, :, :]) ** 2).sum(-1))
        out[k0:k0 + 256] = (wendland_c2(r, h, dim) * V[None, :]).sum(1)
    return out


def read_metrics(path):
    m = {}
    for line in open(path):
        if line.startswith("#"):
            continue
        w = line.split()
        m[(w[0], w[1])] = [float(v) for v in w[2:]]
    return m


def run_case(name, dim, dx, lo, hi, body, inside_body, stl=None):
    case = Case("packing_" + name)
    case.write("system/controlDict", "dictionary",
               {"application": "sphFoam", "startTime": 0, "endTime": 1, "deltaT": 1e-4,
                "writeControl": "timeStep", "writeInterval": 1, "writeFormat": "ascii"})
    case.write("constant/sphProperties", "dictionary", sph_properties(dim, dx))
    t = 4 * dx
    case.write("system/sphPackingDict", "dictionary", None, raw=packing_dict(lo, hi, t, body))
    if stl:
        os.makedirs(os.path.join(case.path, "constant", "triSurface"), exist_ok=True)
        subprocess.run([sys.executable, os.path.join(ROOT, "tools", "python", "stlbody.py")]
                       + stl + [os.path.join(case.path, "constant", "triSurface", "body.stl")],
                       check=True, stdout=subprocess.DEVNULL)
    case.run("sphPacking")
    cl = case.cloud("0", fields=("rho", "mass", "type"))
    x = np.asarray(cl["positions"])[:, :dim]
    typ = np.asarray(cl["type"]).astype(int)
    V = np.asarray(cl["mass"]) / np.asarray(cl["rho"])
    fluid = np.where(typ == 0)[0]
    G = gamma(x, dim, dx, V, fluid)
    m = read_metrics(os.path.join(case.path, "postProcessing", "sphPacking", "metrics.dat"))
    lat = m[("lattice", "fluid")]
    pk = m[("packed", "fluid")]
    std, dev = G.std(), np.abs(G - 1).max()
    lat_dev = max(lat[4] - 1, 1 - lat[3])
    c.check("%s: std(Gamma) < 0.5 %%" % name, std < 0.005,
            "(packed %.2e, lattice %.2e, %d fluid particles)" % (std, lat[2], len(fluid)))
    c.check("%s: every |Gamma - 1| < 2 %%" % name, dev < 0.02,
            "(packed %.4f, lattice %.4f)" % (dev, lat_dev))
    c.check("%s: 4x better than the cut lattice in max |Gamma - 1| and std" % name,
            dev < lat_dev / 4 and std < lat[2] / 4, "(%.4f vs %.4f, %.2e vs %.2e)" % (dev, lat_dev, std, lat[2]))
    c.check("%s: metrics.dat agrees with the recomputed Gamma" % name,
            abs(pk[1] - G.mean()) < 1e-6 and abs(pk[2] - std) < 1e-6 and int(pk[0]) == len(fluid),
            "(mean %.8f vs %.8f)" % (pk[1], G.mean()))
    xin = x[fluid]
    inside = np.all((xin > np.array(lo[:dim])) & (xin < np.array(hi[:dim])), axis=1) & ~inside_body(xin)
    c.check("%s: fluid inside its region" % name, inside.all(), "(%d outside)" % (~inside).sum())
    c.check("%s: masses rho0 dx^D" % name,
            np.allclose(cl["mass"], RHO0 * dx ** dim) and np.allclose(cl["rho"], RHO0))
    log = case.log("sphPacking")
    c.check("%s: converged" % name, "Converged in" in log)


run_case("cylinder2D", 2, 0.02, (0, 0, 0), (0.6, 0.6, 0),
         "{ type cylinder; centre (0.3 0.3 0); radius 0.101; }",
         lambda p: np.hypot(p[:, 0] - 0.3, p[:, 1] - 0.3) < 0.101)
run_case("sphere3D", 3, 0.025, (0, 0, 0), (0.3, 0.3, 0.3),
         "{ type sphere; centre (0.15 0.15 0.15); radius 0.076; }",
         lambda p: np.linalg.norm(p - 0.15, axis=1) < 0.076)
run_case("stl3D", 3, 0.025, (0, 0, 0), (0.3, 0.3, 0.3),
         "{ type triSurface; file \"body.stl\"; }",
         lambda p: (((p[:, 0] - 0.15) / 0.09) ** 2 + ((p[:, 1] - 0.15) / 0.075) ** 2
                    + ((p[:, 2] - 0.15) / 0.065) ** 2) < 0.98,
         stl=["ellipsoid", "--centre", "0.15", "0.15", "0.15", "--axes", "0.09", "0.075", "0.065"])
c.finish()
