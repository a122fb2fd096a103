# This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).
"""pvpython script: open an sphFoam case in ParaView two ways and print what
ParaView sees, as JSON on the last line of stdout.

  1. the cloud's VTK time series  VTK/lagrangian/<cloud>/<cloud>.vtp.series
  2. the case itself through ParaView's built-in OpenFOAM reader (case.foam;
     needs a mesh in constant/polyMesh), lagrangian region of the cloud,
     'Skip Zero Time' off

For each time: the number of points (and cells), the point array names
and the range of the scalar arrays (ranges: {name: [min, max]}, as
ParaView's vtkDataArray::GetRange gives them).

usage: pvpython inspectCase.py CASE [CLOUD]
"""
import json
import os
import sys

from paraview import simple as pv
from paraview import servermanager as sm

case = os.path.abspath(sys.argv[1])
cloud = sys.argv[2] if len(sys.argv) > 2 else "particles"
out = {}


def ranges(pd):
    """[min, max] of each one-component point array."""
    r = {}
    for k in range(pd.GetNumberOfArrays()):
        a = pd.GetArray(k)
        if a is not None and a.GetNumberOfComponents() == 1:
            r[a.GetName()] = list(a.GetRange(0))
    return r


# 1. the .vtp.series
series = os.path.join(case, "VTK", "lagrangian", cloud, cloud + ".vtp.series")
r = pv.OpenDataFile(series)
times = list(r.TimestepValues) if hasattr(r.TimestepValues, "__len__") else [r.TimestepValues]
info = []
for t in times:
    r.UpdatePipeline(t)
    d = sm.Fetch(r)
    pd = d.GetPointData()
    info.append({"time": t, "points": d.GetNumberOfPoints(), "cells": d.GetNumberOfCells(),
                 "arrays": sorted(pd.GetArrayName(k) for k in range(pd.GetNumberOfArrays())),
                 "ranges": ranges(pd)})
out["series"] = info

# 2. the OpenFOAM reader on case.foam
foam = os.path.join(case, "case.foam")
open(foam, "a").close()
f = pv.OpenFOAMReader(FileName=foam)
f.SkipZeroTime = 0
# the reader lists the time directories when it is created: rescan
f.SMProxy.InvokeCommand("Refresh")
f.MeshRegions = ["internalMesh", "lagrangian/" + cloud]
f.CellArrays = []
f.LagrangianArrays = f.GetProperty("LagrangianArrayInfo")[::2] if f.GetProperty("LagrangianArrayInfo") else []
f.UpdatePipelineInformation()
ftimes = list(f.TimestepValues)
finfo = []
for t in ftimes:
    f.UpdatePipeline(t)
    mb = sm.Fetch(f)
    # find the lagrangian block
    it = mb.NewIterator()
    it.InitTraversal()
    npts, arrays, rng = None, [], {}
    while not it.IsDoneWithTraversal():
        name = it.GetCurrentMetaData().Get(mb.NAME())
        blk = it.GetCurrentDataObject()
        if name == cloud and blk is not None and blk.IsA("vtkPolyData"):
            npts = blk.GetNumberOfPoints()
            pd = blk.GetPointData()
            arrays = sorted(pd.GetArrayName(k) for k in range(pd.GetNumberOfArrays()))
            rng = ranges(pd)
        it.GoToNextItem()
    finfo.append({"time": t, "points": npts, "arrays": arrays, "ranges": rng})
out["foam"] = finfo
print(json.dumps(out))
