# This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).
"""Read VTK XML PolyData (.vtp) and .series files with plain Python (xml,
base64, zlib, numpy): no VTK module needed.

Handles the encodings that foamToVTK and the VTK library write:
    format="ascii"
    format="binary"    inline base64, uncompressed or compressed
    format="appended"  AppendedData encoding="raw" or "base64",
                       uncompressed or vtkZLibDataCompressor
with header_type UInt32 or UInt64.
"""
import base64
import json
import re
import struct
import xml.etree.ElementTree as ET
import zlib

import numpy as np

_DTYPE = {"Int8": "i1", "UInt8": "u1", "Int16": "i2", "UInt16": "u2",
          "Int32": "i4", "UInt32": "u4", "Int64": "i8", "UInt64": "u8",
          "Float32": "f4", "Float64": "f8"}


class Array:
    """One DataArray: its VTK type, component count and values (n, ncomp)
    or (n,) for one component."""

    def __init__(self, name, vtype, ncomp, values):
        self.name, self.type, self.ncomp, self.values = name, vtype, ncomp, values

    def __repr__(self):
        return "Array(%s, %s, %d, %d values)" % (self.name, self.type, self.ncomp, len(self.values))


class PolyData:
    """points (Array), verts {'connectivity','offsets'}, point_data and
    field_data: lists of Array in file order; attrs of the VTKFile tag."""

    def __init__(self):
        self.attrs, self.points, self.verts = {}, None, {}
        self.point_data, self.field_data, self.npoints = [], [], 0

    def point_array(self, name):
        for a in self.point_data:
            if a.name == name:
                return a
        raise KeyError(name)


def _decode_block(raw, head, compressed, endian):
    """Payload of a binary array from its bytes (header + data)."""
    hsize = struct.calcsize(head)
    if not compressed:
        n = struct.unpack(endian + head, raw[:hsize])[0]
        return raw[hsize:hsize + n]
    nb = struct.unpack(endian + head, raw[:hsize])[0]
    h = struct.unpack(endian + head * (3 + nb), raw[:hsize * (3 + nb)])
    sizes = h[3:]
    pos = hsize * (3 + nb)
    out = []
    for s in sizes:
        out.append(zlib.decompress(raw[pos:pos + s]))
        pos += s
    return b"".join(out)


def read_vtp(path):
    data = open(path, "rb").read()
    appended = b""
    encoding = "raw"
    i = data.find(b"<AppendedData")
    if i >= 0:
        tag_end = data.index(b">", i)
        m = re.search(rb'encoding="(\w+)"', data[i:tag_end + 1])
        encoding = m.group(1).decode() if m else "raw"
        start = data.index(b"_", tag_end) + 1
        stop = data.rindex(b"</AppendedData>")
        appended = data[start:stop]
        if encoding != "raw":
            appended = appended.strip()
        xml_text = data[:i] + b"</VTKFile>"
    else:
        xml_text = data
    root = ET.fromstring(xml_text)
    pd = PolyData()
    pd.attrs = dict(root.attrib)
    endian = "<" if root.get("byte_order", "LittleEndian") == "LittleEndian" else ">"
    head = "Q" if root.get("header_type", "UInt32") == "UInt64" else "I"
    compressed = root.get("compressor") is not None
    if compressed and root.get("compressor") != "vtkZLibDataCompressor":
        raise ValueError("%s: unsupported compressor %s" % (path, root.get("compressor")))

    def values(el):
        vtype = el.get("type")
        dt = np.dtype(endian + _DTYPE[vtype])
        ncomp = int(el.get("NumberOfComponents", "1"))
        fmt = el.get("format")
        if fmt == "ascii":
            arr = np.array((el.text or "").split(), dtype=dt)
        elif fmt == "binary":
            text = "".join((el.text or "").split())
            if compressed:
                # header and blocks are encoded separately
                hsize = struct.calcsize(head)
                first = base64.b64decode(text[:4 * ((hsize + 2) // 3)])
                nb = struct.unpack(endian + head, first[:hsize])[0]
                hlen = 4 * ((hsize * (3 + nb) + 2) // 3)
                hdr = base64.b64decode(text[:hlen])
                raw = hdr + base64.b64decode(text[hlen:])
            else:
                raw = base64.b64decode(text)
            arr = np.frombuffer(_decode_block(raw, head, compressed, endian), dtype=dt)
        elif fmt == "appended":
            off = int(el.get("offset"))
            if encoding == "raw":
                raw = appended[off:]
            else:
                raise ValueError("%s: base64 appended data not supported" % path)
            arr = np.frombuffer(_decode_block(raw, head, compressed, endian), dtype=dt)
        else:
            raise ValueError("%s: unknown format %s" % (path, fmt))
        if ncomp > 1:
            arr = arr.reshape(-1, ncomp)
        return Array(el.get("Name"), vtype, ncomp, arr)

    poly = root.find("PolyData")
    fd = poly.find("FieldData")
    if fd is not None:
        pd.field_data = [values(e) for e in fd.findall("DataArray")]
    piece = poly.find("Piece")
    pd.npoints = int(piece.get("NumberOfPoints"))
    pts = piece.find("Points")
    if pts is not None:
        pd.points = values(pts.find("DataArray"))
    verts = piece.find("Verts")
    if verts is not None:
        pd.verts = {e.get("Name"): values(e).values for e in verts.findall("DataArray")}
    ptd = piece.find("PointData")
    if ptd is not None:
        pd.point_data = [values(e) for e in ptd.findall("DataArray")]
    return pd


def read_series(path):
    """[(name, time)] of a .series file (JSON)."""
    with open(path) as f:
        d = json.load(f)
    assert d["file-series-version"] == "1.0", path
    return [(e["name"], float(e["time"])) for e in d["files"]]
