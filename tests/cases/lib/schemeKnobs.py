# This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).
"""Environment knobs for the scheme switches of a test case, shared by the
analytic cases (viscousStandingWave, stationaryVortex, ellipticalDrop).

Every knob of case prefix P reads SPH_<P>_<NAME>; an unset or empty
variable keeps the case's default:

    env(P, "N", 40, int)          a number (exits with FAIL on a bad value)
    block(P, "SHIFT", default)    a model block: a word is its type (the
                                  default's other entries are kept only
                                  while the type is the default's), a
                                  Python dict literal the whole block
    extra(P, sph)                 SPH_<P>_EXTRA: a Python dict literal
                                  merged into sphProperties (below)

The EXTRA merge is recursive: a dict merges into a dict entry of the same
name, except that a dict with a 'type' other than the entry's replaces
it (so "{'shifting': {'type': 'transportVelocity'}}" drops fickian's A,
while "{'shifting': {'consistent': True}}" adds an entry to the default
block); any other value replaces the entry, None removes it.  True/False
are written as yes/no.  Example:

    SPH_GV_EXTRA="{'shifting': {'consistent': True}, 'kernelCorrection': {'momentum': True}}"
"""
import ast
import os
import sys


def env(prefix, name, default, conv=float):
    key = "SPH_%s_%s" % (prefix, name)
    s = os.environ.get(key, "")
    if s == "":
        return default
    try:
        return conv(s)
    except ValueError:
        sys.exit("FAIL: %s=%r is not a valid %s" % (key, s, conv.__name__))


def literal(key, s):
    try:
        v = ast.literal_eval(s)
    except (ValueError, SyntaxError) as e:
        sys.exit("FAIL: %s=%r is not a Python literal (%s)" % (key, s, e))
    return v


def block(prefix, name, default):
    """The model block of knob SPH_<prefix>_<name>: default (a dict with a
    'type'), a type word, or a dict literal."""
    key = "SPH_%s_%s" % (prefix, name)
    s = os.environ.get(key, "").strip()
    if s == "":
        return dict(default)
    if s.startswith("{"):
        v = literal(key, s)
        if not isinstance(v, dict) or "type" not in v:
            sys.exit("FAIL: %s=%r: a block needs a 'type'" % (key, s))
        return v
    return dict(default) if s == default.get("type") else {"type": s}


def merge(d, extra):
    for k, v in extra.items():
        if v is None:
            d.pop(k, None)
        elif isinstance(v, dict) and isinstance(d.get(k), dict) and \
                ("type" not in v or v["type"] == d[k].get("type")):
            merge(d[k], v)
        else:
            d[k] = v
    return d


def extra(prefix, sph):
    """sph with SPH_<prefix>_EXTRA merged in (see the module docstring)."""
    key = "SPH_%s_EXTRA" % prefix
    s = os.environ.get(key, "").strip()
    if s == "":
        return sph
    v = literal(key, s)
    if not isinstance(v, dict):
        sys.exit("FAIL: %s=%r is not a dict literal" % (key, s))
    return merge(sph, v)


def describe(sph):
    """One line with the scheme's switches, for the log."""
    f = sph.get("fluid", {})
    parts = ["kernel %s" % (sph.get("kernel"),), "eos %s" % (f.get("equationOfState"),),
             "viscosity %s" % (f.get("viscosity"),)]
    for k in ("densityDiffusion", "shifting", "walls", "timeScheme", "tensileInstabilityControl",
              "kernelCorrection"):
        if k in sph:
            parts.append("%s %s" % (k, sph[k]))
    known = {"dimension", "dx", "logInterval", "kernel", "fluid", "densityDiffusion", "shifting", "walls",
             "timeScheme", "tensileInstabilityControl", "kernelCorrection", "domain"}
    parts += ["%s %s" % (k, v) for k, v in sph.items() if k not in known]
    return "; ".join(parts)
