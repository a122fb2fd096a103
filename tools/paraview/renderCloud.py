# This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).
"""pvpython script: render the particles of a .vtp.series at the written time
closest to TIME, coloured by FIELD, into PNG.

usage: pvpython renderCloud.py SERIES TIME FIELD PNG [TITLE]
"""
import sys

from paraview import simple as pv

series, time, field, png = sys.argv[1], float(sys.argv[2]), sys.argv[3], sys.argv[4]
title = sys.argv[5] if len(sys.argv) > 5 else ""

r = pv.OpenDataFile(series)
times = list(r.TimestepValues)
t = min(times, key=lambda x: abs(x - time))
view = pv.CreateView("RenderView")
view.ViewSize = [1200, 700]
view.Background = [1, 1, 1]
try:
    view.UseColorPaletteForBackground = 0
except AttributeError:
    pass
view.OrientationAxesVisibility = 0
view.ViewTime = t
d = pv.Show(r, view)
d.SetRepresentationType("Points")
d.PointSize = 4
pv.ColorBy(d, ("POINTS", field))
lut = pv.GetColorTransferFunction(field)
lut.ApplyPreset("Cool to Warm", True)
d.RescaleTransferFunctionToDataRange(True, False)
d.SetScalarBarVisibility(view, True)
bar = pv.GetScalarBar(lut, view)
bar.Title = field
bar.TitleColor = [0, 0, 0]
bar.LabelColor = [0, 0, 0]
if title:
    txt = pv.Text(Text="%s   t = %.4g s" % (title, t))
    td = pv.Show(txt, view)
    td.Color = [0, 0, 0]
    td.FontSize = 14
view.InteractionMode = "2D"
pv.ResetCamera(view)
pv.Render(view)
pv.SaveScreenshot(png, view, ImageResolution=[1200, 700])
print("rendered %s at t = %g (requested %g) into %s" % (series, t, time, png))
