"""Replays the committed GUI trace in pvpython and checks what it built.

    RS_TEST_PYTHON_DIR=Testing/Python \
        xvfb-run -a pvpython TestTraceReplay.py PLUGIN.so TRACE.py BASELINE_DIR OUTPUT_DIR

RS_TEST_PYTHON_DIR is the folder of rs_image_compare.py (ctest sets it).

TRACE.py is Testing/Trace/TraceRefractiveScattering.py, recorded in the
ParaView GUI by RecordTrace.py (Tools > Start Trace's machinery). It is run
unchanged after loading the plugin. Checks: the filter exists with the traced
settings (spot key light placed by hand, a second light, ground plane); its
port 0 carries the irradiance and the two lights in its Lights field data,
the spot where the trace put it; the display uses the "Refractive
Scattering" representation with the traced checkerboard; the rendered view
is a lit picture (a 240 x 160 screenshot in OUTPUT_DIR, at least 5% of its
pixels brighter than 40 of 255) and matches BASELINE_DIR/trace_replay.png by
vtkImageDifference (rs_image_compare.py: per-pixel threshold 16, thresholded
error <= 1, as TestStateReplay.py), so a trace saved with an earlier version
of the plugin still renders the same picture. RS_UPDATE_BASELINES=1 rewrites
the baseline. Prints "trace replay: OK".
"""
import os
import sys

import numpy as np

from paraview.simple import (FindSource, GetActiveView, GetDisplayProperties, LoadPlugin, Render,
                             SaveScreenshot, servermanager)

# Into paraview.simple itself, so that the trace's "from paraview.simple import *" sees it.
LoadPlugin(sys.argv[1], remote=False)
trace, baselines, outdir = sys.argv[2:5]
os.makedirs(outdir, exist_ok=True)
exec(compile(open(trace).read(), trace, "exec"), {"__name__": "__main__"})

sys.path.insert(0, os.environ["RS_TEST_PYTHON_DIR"])
from rs_image_compare import screenshot_error  # noqa: E402

from vtkmodules.util.numpy_support import vtk_to_numpy  # noqa: E402
from vtkmodules.vtkIOImage import vtkPNGReader  # noqa: E402

failures = []


def check(ok, what):
    print(("ok     " if ok else "FAILED ") + what)
    if not ok:
        failures.append(what)


f = FindSource("RefractiveScattering1")
check(f is not None, "the trace made RefractiveScattering1")
check(f.KeyLightType == "Spot" and f.AutoLight == 0 and list(f.LightPosition) == [14, -18, 36],
      "traced key light: %s at %s, AutoLight %d" % (f.KeyLightType, list(f.LightPosition),
                                                    f.AutoLight))
check(len(f.AdditionalLights) == 12 and f.GroundPlane == 1, "traced additional light and plane")
out = servermanager.Fetch(f)
phi = out.GetPointData().GetArray("Irradiance")
check(phi is not None and phi.GetRange(-1)[1] > 0.0, "port 0 has a non-zero Irradiance")
lights = out.GetFieldData().GetArray("Lights")
check(lights is not None and lights.GetNumberOfTuples() == 2, "two lights in the field data")
if lights is not None and lights.GetNumberOfTuples() == 2:
    spot = lights.GetTuple(0)
    check(spot[0] == 2 and list(spot[1:4]) == [14, -18, 36] and spot[11] == 25,
          "the spot light as traced: %s" % (spot,))
display = GetDisplayProperties(f, GetActiveView())
check(display.Representation == "Refractive Scattering" and display.RefractiveCheckerboard == 1,
      "display: %s, checkerboard %d" % (display.Representation, display.RefractiveCheckerboard))
view = GetActiveView()
view.OrientationAxesVisibility = 0
Render(view)
shot = os.path.join(outdir, "trace_replay.png")
SaveScreenshot(shot, view, ImageResolution=[240, 160])
reader = vtkPNGReader()
reader.SetFileName(shot)
reader.Update()
pixels = vtk_to_numpy(reader.GetOutput().GetPointData().GetScalars())[:, :3]
lit = np.mean(pixels.max(axis=1) > 40)
check(lit > 0.05, "the view shows a lit picture (%.0f%% of the pixels > 40)" % (100 * lit))
error = screenshot_error(shot, os.path.join(baselines, "trace_replay.png"))
check(error <= 1.0, "screenshot against the baseline: thresholded error %.4f" % error)

if failures:
    print("FAILED: %d checks" % len(failures))
    sys.exit(1)
print("trace replay: OK")
