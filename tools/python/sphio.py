# This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).
"""Read the particle clouds that sphFoam writes (OpenFOAM lagrangian layout),
and the sample files of its probe and wave-gauge function objects.

    <case>/<time>/lagrangian/<cloud>/positions   legacy Cloud<passiveParticle>, ascii
    <case>/<time>/lagrangian/<cloud>/<field>     IOField, ascii or binary
    <case>/postProcessing/<name>/<startTime>/<file>   '# Probe i (x y z)' or
                                                '# Gauge i (x y z)' header, rows 'time v0 v1 ...'

Used by the tutorials' validation scripts and by the tests.  Needs numpy
(Debian's python3-numpy, i.e. /usr/bin/python3).
"""
import os
import re
import numpy as np

_NCOMP = {"scalarField": 1, "labelField": 1, "vectorField": 3,
          "Cloud<passiveParticle>": 3}


def _header(data):
    m = re.search(rb"FoamFile\s*\{(.*?)\}", data, re.S)
    if not m:
        return {}, 0
    hdr = {}
    for k, v in re.findall(rb"(\w+)\s+([^;]+);", m.group(1)):
        hdr[k.decode()] = v.decode().strip().strip('"')
    return hdr, m.end()


def read_field(path):
    """numpy array of an IOField (N,) or (N, 3), or of a positions file."""
    with open(path, "rb") as f:
        data = f.read()
    hdr, pos = _header(data)
    cls = hdr.get("class", "scalarField")
    ncomp = _NCOMP.get(cls, 1)
    is_label = cls == "labelField"
    body = data[pos:]
    # strip comment lines
    m = re.search(rb"\s*(\d+)\s*", body)
    n = int(m.group(1))
    rest = body[m.end():]
    if rest[:1] == b"{":  # uniform list  N{value}
        close = rest.index(b"}")
        vals = np.array(rest[1:close].replace(b"(", b" ").replace(b")", b" ").split(), float)
        arr = np.tile(vals, (n, 1))
        return _shape(arr, ncomp, is_label)
    assert rest[:1] == b"(", path
    if hdr.get("format", "ascii") == "binary" and cls != "Cloud<passiveParticle>":
        dtype = np.int32 if is_label else np.float64
        nbytes = n * ncomp * np.dtype(dtype).itemsize
        arr = np.frombuffer(rest[1:1 + nbytes], dtype=dtype).reshape(n, ncomp)
        return _shape(arr.astype(float) if not is_label else arr, ncomp, is_label)
    close = rest.rindex(b")")
    text = rest[1:close].replace(b"(", b" ").replace(b")", b" ").split()
    vals = np.array(text, float)
    if cls == "Cloud<passiveParticle>":
        arr = vals.reshape(n, 4)[:, :3]
        return arr
    return _shape(vals.reshape(n, ncomp), ncomp, is_label)


def _shape(arr, ncomp, is_label):
    arr = np.asarray(arr)
    if is_label:
        arr = arr.astype(np.int64)
    return arr[:, 0] if ncomp == 1 else arr


def times(case):
    """Sorted (value, name) of the time directories holding a cloud."""
    out = []
    for d in os.listdir(case):
        try:
            t = float(d)
        except ValueError:
            continue
        if os.path.isdir(os.path.join(case, d, "lagrangian")):
            out.append((t, d))
    return sorted(out)


def read_cloud(case, time_name, cloud="particles", fields=("U", "rho", "p", "mass", "type", "origId")):
    """dict of numpy arrays: 'positions' plus the requested fields that exist."""
    d = os.path.join(case, time_name, "lagrangian", cloud)
    out = {"positions": read_field(os.path.join(d, "positions"))}
    for f in fields:
        p = os.path.join(d, f)
        if os.path.exists(p):
            out[f] = read_field(p)
    return out


def read_table(path):
    """The rows of a function object's table (sphBodies, sphOpenBoundaries,
    ...): '#' lines skipped, vectors' parentheses dropped, so that every
    component is a column; an (n, columns) array."""
    rows = []
    with open(path) as f:
        for line in f:
            if line.startswith("#") or not line.strip():
                continue
            rows.append([float(v) for v in line.replace("(", " ").replace(")", " ").split()])
    return np.array(rows)


def read_samples(path):
    """Points (n, 3), times (m,) and values (m, n) of one probes or
    wave-gauge file; an incomplete last row (a running case) is skipped."""
    pts, rows = [], []
    with open(path) as f:
        for line in f:
            s = line.strip()
            if not s:
                continue
            if s.startswith("#"):
                w = s[1:].split()
                if len(w) >= 2 and w[0] in ("Probe", "Gauge") and "(" in s:
                    pts.append([float(v) for v in s[s.index("(") + 1:s.index(")")].split()])
                continue
            try:
                row = [float(v) for v in s.split()]
            except ValueError:
                continue
            if len(row) == len(pts) + 1:
                rows.append(row)
    if not pts or not rows:
        raise ValueError("no points or no samples in %s" % path)
    a = np.array(rows)
    return np.array(pts), a[:, 0], a[:, 1:]


def sample_files(case, name, file):
    """<case>/postProcessing/<name>/<startTime>/<file>, earliest start first."""
    import glob

    def start(f):
        try:
            return float(os.path.basename(os.path.dirname(f)))
        except ValueError:
            return 0.0
    return sorted(glob.glob(os.path.join(case, "postProcessing", name, "*", file)), key=start)


def read_sample_series(files):
    """read_samples over the files of a restarted run (sample_files): where
    they overlap the later file wins.  ValueError if the points differ."""
    pts, t, v = read_samples(files[0])
    for f in files[1:]:
        pts2, t2, v2 = read_samples(f)
        if pts2.shape != pts.shape or np.abs(pts2 - pts).max() > 1e-9:
            raise ValueError("points of %s differ from %s" % (f, files[0]))
        keep = t < t2[0] - 1e-12
        t, v = np.concatenate([t[keep], t2]), np.vstack([v[keep], v2])
    return pts, t, v


def write_columns(path, comments, names, cols, fmt="%.6g"):
    """A validation CSV: '# ' comment lines, the header of column names, then
    the columns (equal-length arrays) row by row in the format fmt."""
    with open(path, "w") as f:
        for c in comments:
            f.write("# " + c + "\n")
        f.write(",".join(names) + "\n")
        for row in np.column_stack(cols):
            f.write(",".join(fmt % v for v in row) + "\n")
