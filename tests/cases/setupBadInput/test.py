# This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).
"""Bad input of the set-up utilities (sphSetParticles, sphPacking) is refused
clearly: for each of the bad dictionaries, STL files and command lines
below the utility must exit non-zero (not killed by a signal, no stack
trace, no SIGFPE), print a message that names the entry and/or the file
(regular expressions), and write nothing (no start time, no VTK, no
postProcessing: the case's files are the same before and after); a correct
run in the same case afterwards must then work.  The last line is

    setup sweep: N refused clearly, M accepted silently, K crashed

(crashed: exit code >= 128 or killed by a signal, or 'stack trace' /
'sigFpe' / printStack in the log); the test fails unless every bad input
is refused clearly."""
import os
import re
import shutil
import subprocess
import sys
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "lib"))
from sphcase import Case, Checks, ROOT

c = Checks()
DX = 0.01

SPH2 = ("dimension 2;\ndx %s;\ncloudName particles;\n"
        "kernel { type wendlandC2; hdx 2; }\n"
        "fluid { rho0 1000; equationOfState { type tait; gamma 7; c0 20; } }\n")
SET = ("hydrostatic yes;\n"
       "regions\n{\n"
       "    tank   { type wall; min (-0.03 -0.03 0); max (0.23 0.2 0);"
       " holes ( { min (0 0 0); max (0.2 1 0); } ); }\n"
       "    column { type fluid; min (0 0 0); max (0.1 0.1 0); velocity { type uniform; U (0 0 0); } }\n"
       "}\n")
PACK2 = ("regions\n{\n"
         "    body  { type wall; shape { type cylinder; centre (0.1 0.1 0); radius 0.03; } }\n"
         "    water { type fluid; shape { type difference; from { type box; min (0 0 0); max (0.2 0.2 0); }"
         " subtract { c { type cylinder; centre (0.1 0.1 0); radius 0.03; } } } }\n}\n"
         "packing { maxIter 2; }\n")
PACK3 = ("regions\n{\n"
         "    body  { type wall; shape { type union; shapes { b { type triSurface; file \"body.stl\"; } } } }\n"
         "    water { type fluid; shape { type difference; from { type box; min (0 0 0); max (0.2 0.2 0.2); }"
         " subtract { b { type triSurface; file \"body.stl\"; } } } }\n}\n"
         "packing { maxIter 2; }\n")


def make(name, app):
    """A good case for app; returns (case, its good files {rel: text})"""
    case = Case("setupBadInput_" + name)
    case.write("system/controlDict", "dictionary",
               {"application": "sphFoam", "startTime": 0, "endTime": 1, "deltaT": 1e-4,
                "writeControl": "timeStep", "writeInterval": 1})
    stl = app == "sphPacking3D"
    files = {"constant/sphProperties": SPH2.replace("dimension 2", "dimension 3" if stl else "dimension 2")
             % (0.02 if stl else DX)}
    if app == "sphSetParticles":
        files["system/sphSetParticlesDict"] = SET
    else:
        files["system/sphPackingDict"] = PACK3 if stl else PACK2
    for rel, text in files.items():
        case.write(rel, "dictionary", None, raw=text)
    if stl:
        tri = os.path.join(case.path, "constant", "triSurface")
        os.makedirs(tri, exist_ok=True)
        subprocess.run([sys.executable, os.path.join(ROOT, "tools", "python", "stlbody.py"), "ellipsoid",
                        os.path.join(tri, "body.stl"), "--centre", "0.1", "0.1", "0.1",
                        "--axes", "0.05", "0.05", "0.04", "--n-lat", "8", "--n-lon", "16"],
                       check=True, stdout=subprocess.DEVNULL)
    return case


def snapshot(path):
    out = {}
    for d, _, fs in os.walk(path):
        for f in fs:
            if f.startswith("log."):
                continue
            p = os.path.join(d, f)
            out[os.path.relpath(p, path)] = os.path.getmtime(p)
    return out


counts = {"refused": 0, "accepted": 0, "crashed": 0, "unclear": 0}


def top(text, line):
    """Insert an entry at the top of a dictionary, below its FoamFile header"""
    return sub(text, "}\n\n", "}\n\n" + line + "\n")


def sub(text, old, new):
    assert old in text, "test bug: %r not in %r" % (old, text[:200])
    return text.replace(old, new, 1)


def bad(name, app, patterns, edits=None, args=(), stl_bytes=None, stl_rename=None):
    """edits: {rel: function(text) -> text} applied to the good files"""
    exe = "sphPacking" if app.startswith("sphPacking") else app
    case = make(re.sub(r"\W+", "_", name), app)
    good = {}
    for rel in ("constant/sphProperties", "system/sphSetParticlesDict", "system/sphPackingDict"):
        p = os.path.join(case.path, rel)
        if os.path.exists(p):
            good[rel] = open(p).read()
    stl = os.path.join(case.path, "constant", "triSurface", "body.stl")
    good_stl = open(stl, "rb").read() if os.path.exists(stl) else None
    for rel, f in (edits or {}).items():
        open(os.path.join(case.path, rel), "w").write(f(good[rel]))
    if stl_bytes is not None:
        open(stl, "wb").write(stl_bytes)
    if stl_rename:
        os.rename(stl, os.path.join(os.path.dirname(stl), stl_rename))
        for rel in good:
            p = os.path.join(case.path, rel)
            text = open(p).read()
            open(p, "w").write(text.replace("body.stl", stl_rename))

    before = snapshot(case.path)
    rc = case.run(exe, *args, check=False)
    log = open(os.path.join(case.path, "log." + exe), errors="replace").read()
    after = snapshot(case.path)
    written = sorted(k for k in after if k not in before or after[k] != before[k])
    # (case-sensitive: the banner's "FOAM_SIGFPE" is not a crash)
    crashed = rc < 0 or rc >= 128 or re.search(r"[Ss]tack trace|sigFpe|printStack", log) is not None
    missing = [p for p in patterns if not re.search(p, log)]
    if crashed:
        counts["crashed"] += 1
        kind = "crashed"
    elif rc == 0:
        counts["accepted"] += 1
        kind = "accepted silently"
    elif missing or written:
        counts["unclear"] += 1
        kind = "refused unclearly"
    else:
        counts["refused"] += 1
        kind = "refused clearly"
    m = re.search(r"FOAM FATAL (?:IO )?ERROR:?\s*\n(.*)", log)
    first = m.group(1).strip()[:150] if m else (log.strip().splitlines() or [""])[-1][:150]
    c.check("%s: %s" % (name, kind), kind == "refused clearly",
            "(exit %d%s%s)\n        -> %s" % (rc, ", missing: %s" % missing if missing else "",
                                           ", wrote %s" % written[:3] if written else "", first))
    if kind != "refused clearly":
        print(log[-1500:])

    # the same case, corrected, runs
    for rel, text in good.items():
        open(os.path.join(case.path, rel), "w").write(text)
    if good_stl is not None:
        for f in os.listdir(os.path.dirname(stl)):
            os.remove(os.path.join(os.path.dirname(stl), f))
        open(stl, "wb").write(good_stl)
    rc2 = case.run(exe, check=False)
    ok2 = rc2 == 0 and os.path.isfile(os.path.join(case.path, "0", "lagrangian", "particles", "positions"))
    c.check("%s: the corrected case then runs" % name, ok2, "(exit %d)" % rc2)
    if not ok2:
        print(open(os.path.join(case.path, "log." + exe), errors="replace").read()[-1500:])


SP = "constant/sphProperties"
SD = "system/sphSetParticlesDict"
PD = "system/sphPackingDict"
FILE_SP = r"constant/sphProperties"
FILE_SD = r"system/sphSetParticlesDict"
FILE_PD = r"system/sphPackingDict"

# --- sphSetParticles ------------------------------------------------------
bad("setParticles: dx 1e999", "sphSetParticles", [r"'dx'", FILE_SP],
    {SP: lambda t: sub(t, "dx 0.01;", "dx 1e999;")})
bad("setParticles: dx negative", "sphSetParticles", [r"Entry 'dx'", r"positive", r"found -0\.01", FILE_SP],
    {SP: lambda t: sub(t, "dx 0.01;", "dx -0.01;")})
bad("setParticles: dx 1e-6 (too many particles)", "sphSetParticles",
    [r"Entry 'dx' = 1e-06", r"about [0-9.e+]+ particles", r"maxParticles = 5e\+07", FILE_SP, FILE_SD],
    {SP: lambda t: sub(t, "dx 0.01;", "dx 1e-6;")})
bad("setParticles: maxParticles exceeded", "sphSetParticles",
    [r"Entry 'dx' = 0\.01", r"maxParticles = 100\b", FILE_SD],
    {SD: lambda t: top(t, "maxParticles 100;")})
bad("setParticles: misspelled top-level entry dxx", "sphSetParticles",
    [r"Unknown entry 'dxx'", r"Valid entries:.*regions", FILE_SD],
    {SD: lambda t: top(t, "dxx 0.01;")})
bad("setParticles: misspelled keyword in a region", "sphSetParticles",
    [r"Unknown entry 'mx' in region column", r"Valid entries:.*max", FILE_SD],
    {SD: lambda t: sub(t, "max (0.1 0.1 0)", "mx (0.1 0.1 0)")})
bad("setParticles: region given as a word", "sphSetParticles",
    [r"Entry 'column'", r"must be a region sub-dictionary", FILE_SD],
    {SD: lambda t: re.sub(r"    column \{.*\n", "    column fluid;\n", t)})
bad("setParticles: velocity given as a word", "sphSetParticles",
    [r"Entry 'velocity'", r"must be a sub-dictionary", FILE_SD],
    {SD: lambda t: sub(t, "velocity { type uniform; U (0 0 0); }", "velocity uniform;")})
bad("setParticles: misspelled entry in a velocity", "sphSetParticles",
    [r"Unknown entry 'UU' in the velocity of region column", r"Valid entries:.*U", FILE_SD],
    {SD: lambda t: sub(t, "U (0 0 0);", "UU (0 0 0);")})
bad("setParticles: misspelled entry in a hole", "sphSetParticles",
    [r"Unknown entry 'maxx' in hole 0 of region tank", FILE_SD],
    {SD: lambda t: sub(t, "max (0.2 1 0)", "maxx (0.2 1 0)")})
bad("setParticles: holes given as a dictionary, not a list", "sphSetParticles",
    [r"Entry 'holes' of region tank", r"must be a list of boxes", FILE_SD],
    {SD: lambda t: sub(t, "holes ( { min (0 0 0); max (0.2 1 0); } );", "holes { min (0 0 0); max (0.2 1 0); }")})
bad("setParticles: regions given as a word", "sphSetParticles",
    [r"Entry 'regions'", r"must be a sub-dictionary", FILE_SD],
    {SD: lambda t: top(re.sub(r"regions\n\{\n(.*\n)*\}\n", "", t), "regions none;")})
bad("setParticles: fluid given as a word", "sphSetParticles",
    [r"Entry 'fluid'", r"must be a sub-dictionary", FILE_SP],
    {SP: lambda t: sub(t, "fluid {", "fluid water; fluidProperties {")})
bad("setParticles: -dict names a missing file", "sphSetParticles",
    [r"cannot find file", r"system/noSuchDict"], args=("-dict", "system/noSuchDict"))

# --- sphPacking -----------------------------------------------------------
bad("packing: dx 1e999", "sphPacking", [r"'dx'", FILE_SP],
    {SP: lambda t: sub(t, "dx 0.01;", "dx 1e999;")})
bad("packing: dx 1e-6 (too many lattice points)", "sphPacking",
    [r"Entry 'dx' = 1e-06", r"lattice points", r"maxParticles", FILE_SP, FILE_PD],
    {SP: lambda t: sub(t, "dx 0.01;", "dx 1e-6;")})
bad("packing: dx 1e200 in 3D (dx^3 overflows)", "sphPacking3D", [r"Entry 'dx'", r"dx\^3", FILE_SP],
    {SP: lambda t: sub(t, "dx 0.02;", "dx 1e200;")})
bad("packing: kernel given as a word", "sphPacking",
    [r"Entry 'kernel'", r"must be a sub-dictionary", r"wendlandC2", FILE_SP],
    {SP: lambda t: re.sub(r"kernel \{[^}]*\}", "kernel wendlandC2;", t)})
bad("packing: misspelled top-level entry", "sphPacking",
    [r"Unknown entry 'orgin'", r"Valid entries:.*origin", FILE_PD],
    {PD: lambda t: top(t, "orgin (0 0 0);")})
bad("packing: region given as a word", "sphPacking",
    [r"Entry 'body'", r"must be a region sub-dictionary", FILE_PD],
    {PD: lambda t: re.sub(r"    body  \{.*\n", "    body wall;\n", t)})
bad("packing: misspelled keyword in a region", "sphPacking",
    [r"Unknown entry 'layer' in region body", r"Valid entries:.*layers", FILE_PD],
    {PD: lambda t: sub(t, "type wall;", "type wall; layer 3;")})
bad("packing: misspelled keyword in a shape", "sphPacking",
    [r"Unknown entry 'raduis' in cylinder shape body", r"Valid entries:.*radius", FILE_PD],
    {PD: lambda t: sub(t, "radius 0.03; } }", "raduis 0.03; } }")})
bad("packing: misspelled packing control", "sphPacking",
    [r"Unknown entry 'tolGama' in the packing controls", r"Valid entries:.*tolGamma", FILE_PD],
    {PD: lambda t: sub(t, "maxIter 2;", "maxIter 2; tolGama 0.01;")})
bad("packing: a word among the subtracted shapes", "sphPacking",
    [r"Entry 'hole'", r"must be a shape sub-dictionary", FILE_PD],
    {PD: lambda t: sub(t, "subtract { c", "subtract { hole cylinder; c")})
bad("packing: STL of random bytes", "sphPacking3D",
    [r"Shape body\.b: cannot read the surface file", r"triSurface/body\.stl", r"entry 'file'", FILE_PD],
    stl_bytes=bytes((i * 7919 + 13) % 251 for i in range(3000)))
bad("packing: unsupported surface extension", "sphPacking3D",
    [r"unknown extension 'xyz'", r"body\.xyz", r"entry 'file'", r"Supported extensions: .*\bstl\b", r"Supported extensions: .*\bobj\b",
     FILE_PD], stl_rename="body.xyz")
bad("packing: STL file missing", "sphPacking3D",
    [r"Shape body\.b: surface file .*triSurface/missing\.stl.*\(entry 'file'\) not found", FILE_PD],
    {PD: lambda t: sub(t, '"body.stl"', '"missing.stl"')})
bad("packing: unknown command-line option", "sphPacking", [r"Invalid option: -fast", r"sphPacking -help"],
    args=("-fast",))

# --- initial conditions from expressions (velocity / pressure { type
# expression; }): each error names the entry, the region and the file ----
UNI = "velocity { type uniform; U (0 0 0); }"


def expr_cases(app, region_edit, file_re):
    """The expression errors for app; region_edit(text, ics) puts the
    velocity/pressure dictionaries ics into the fluid region (and removes
    any there before)"""
    rel = SD if app == "sphSetParticles" else PD
    fluid = "column" if app == "sphSetParticles" else "water"
    wall = "tank" if app == "sphSetParticles" else "body"

    def vel(e):
        return {rel: lambda t: region_edit(t, 'velocity { type expression; U "%s"; }' % e)}

    def prs(e):
        return {rel: lambda t: region_edit(t, UNI + ' pressure { type expression; p "%s"; }' % e)}

    where = r"of region %s in .*%s" % (fluid, file_re)
    tag = "setParticles" if app == "sphSetParticles" else "packing"
    bad("%s: expression syntax error (unclosed parenthesis)" % tag, app,
        [r"Entry 'p' of the pressure " + where, r"expected '\)' to close the '\(' at column 6",
         r"at column 14:", r"5000\*\(1 - x\*x\n +\^"], prs("5000*(1 - x*x"))
    bad("%s: expression syntax error (two commas)" % tag, app,
        [r"Entry 'U' of the velocity " + where, r"found ','", r"at column 15:",
         r"vector\(-100\*x,, 100\*y, 0\)\n {18}\^"], vel("vector(-100*x,, 100*y, 0)"))
    bad("%s: expression with an unknown variable" % tag, app,
        [r"Entry 'p' of the pressure " + where, r"unknown variable 'r' \(valid: x y z pi\)"],
        prs("5000*(1 - r*r)"))
    bad("%s: expression with an unknown function" % tag, app,
        [r"Entry 'p' of the pressure " + where, r"unknown function 'cosine' \(valid: .*\batan2\b"],
        prs("5000*cosine(x)"))
    bad("%s: vector expression for a pressure" % tag, app,
        [r"Entry 'p' of the pressure " + where, r"is a vector, a scalar is needed"],
        prs("vector(x, y, 0)"))
    bad("%s: scalar expression for a velocity" % tag, app,
        [r"Entry 'U' of the velocity " + where, r"is a scalar, a vector is needed"], vel("100*x"))
    bad("%s: vector plus scalar in an expression" % tag, app,
        [r"Entry 'U' of the velocity " + where, r"'\+' of a vector and a scalar"],
        vel("vector(x, y, 0) + 1"))
    bad("%s: pressure expression not finite at a particle" % tag, app,
        [r"Entry 'p' of the pressure " + where, r"is not finite \(-?nan\) at the particle at \(0\.0",
         r"particles of the region get a value that is not finite"], prs("5000*sqrt(x - 0.05)"))
    bad("%s: velocity expression not finite at a particle" % tag, app,
        [r"Entry 'U' of the velocity " + where, r"is not finite \(\(-?inf 0 0\)\) at the particle at \("],
        vel("vector(1/(x - 0.005)^2, 0, 0)") if app == "sphSetParticles"
        else vel("vector(exp(1e5*(0.2 - y)), 0, 0)"))
    bad("%s: expression not a quoted string" % tag, app,
        [r"Entry 'p' of the pressure " + where, r"must be one quoted string"],
        {rel: lambda t: region_edit(t, UNI + " pressure { type expression; p 5000; }")})
    bad("%s: pressure whose density is not positive" % tag, app,
        [r"Entry 'pressure' of region %s in .*%s" % (fluid, file_re), r"gives no positive density",
         r"inverse equation of state \(tait, rho0 1000, c0 20"], prs("-1e5"))
    bad("%s: misspelled velocity type" % tag, app,
        [r"Unknown velocity type expresion of region %s" % fluid, r"valid: .*\bexpression\b", file_re],
        {rel: lambda t: region_edit(t, 'velocity { type expresion; U "vector(x, y, 0)"; }')})
    bad("%s: pressure on a wall region" % tag, app,
        [r"Entry 'pressure' of wall region %s" % wall, r"only a fluid region takes a pressure", file_re],
        {rel: lambda t: sub(t, "type wall;", 'type wall; pressure { type expression; p "1"; }')})
    bad("%s: scalar expression for a wall velocity" % tag, app,
        [r"Entry 'U' of the velocity of region %s" % wall, r"is a scalar, a vector is needed", file_re],
        {rel: lambda t: sub(t, "type wall;", 'type wall; velocity { type expression; U "7"; }')})


expr_cases("sphSetParticles", lambda t, ics: sub(t, UNI, ics), FILE_SD)
expr_cases("sphPacking", lambda t, ics: sub(t, "water { type fluid;", "water { type fluid; " + ics), FILE_PD)

# --- overlapping regions of the same type: one particle per lattice point,
# reported (not two particles at the same position) --------------------------
def overlap(name, app, rel, text, pattern, n_fluid):
    case = make(re.sub(r"\W+", "_", name), app)
    case.write(rel, "dictionary", None, raw=text)
    rc = case.run(app, check=False)
    log = open(os.path.join(case.path, "log." + app), errors="replace").read()
    ok = rc == 0
    detail = "(exit %d" % rc
    if ok:
        cl = case.cloud("0", fields=("type",))
        x = [tuple(round(v / DX, 6) for v in p) for p in cl["positions"]]
        nf = int((cl["type"] == 0).sum())
        ok = len(set(x)) == len(x) and nf == n_fluid and re.search(pattern, log) is not None
        detail += ", %d particles, %d distinct positions, %d fluid (expected %d)%s" % (
            len(x), len(set(x)), nf, n_fluid, "" if re.search(pattern, log) else ", no message")
    c.check(name, ok, detail + ")")
    if not ok:
        print(log[-1500:])


overlap("setParticles: overlapping fluid regions give one particle per point, reported", "sphSetParticles",
        SD, "regions\n{\n"
        "    a { type fluid; min (0 0 0); max (0.1 0.1 0); }\n"
        "    b { type fluid; min (0.05 0 0); max (0.15 0.1 0); }\n}\n",
        r"Regions of the same type overlap \(e\.g\. a and b\): 50 lattice points", 150)
overlap("packing: overlapping fluid regions give one particle per point, reported", "sphPacking",
        PD, "regions\n{\n"
        "    a { type fluid; shape { type box; min (0 0 0); max (0.1 0.1 0); } }\n"
        "    b { type fluid; shape { type box; min (0.05 0 0); max (0.15 0.1 0); } }\n}\n"
        "packing { maxIter 2; freeSurface none; }\n",
        r"Regions of the same type overlap \(e\.g\. a and b\): 50 lattice points", 150)

print("setup sweep: %d refused clearly, %d accepted silently, %d crashed"
      % (counts["refused"], counts["accepted"], counts["crashed"]))
if counts["unclear"]:
    print("(%d refused without a clear message or after writing)" % counts["unclear"])
c.check("every bad input refused clearly (none accepted silently, none crashed)",
        counts["accepted"] == 0 and counts["crashed"] == 0 and counts["unclear"] == 0
        and counts["refused"] >= 40)
c.finish()
