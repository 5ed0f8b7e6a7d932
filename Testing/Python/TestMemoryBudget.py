"""A volume beyond the memory budget is refused before the source allocates it.

    pvpython TestMemoryBudget.py PLUGIN.so

A Wavelet of 4001^3 points (64e9, about 256 GB of RTData alone) feeds
Refractive Scattering: the filter must report a memory-budget error from its
update-extent request, the Wavelet must execute on an empty extent (nothing
allocated: the process survives), both outputs must be empty, and a small
Wavelet must then still run. Prints "memory budget: OK".
"""
import sys

import paraview.simple as pvs
from paraview.simple import LoadPlugin, Wavelet, servermanager
from vtkmodules.vtkCommonCore import vtkCommand, vtkOutputWindow

LoadPlugin(sys.argv[1], remote=False)

failures = []


def check(ok, what):
    print(("ok     " if ok else "FAILED ") + what)
    if not ok:
        failures.append(what)


class Errors:
    """Collects the text written to VTK's output window."""

    def __init__(self):
        self.text = ""
        window = vtkOutputWindow.GetInstance()
        window.AddObserver(vtkCommand.ErrorEvent, self.on_text)
        window.AddObserver(vtkCommand.WarningEvent, self.on_text)
        window.AddObserver("MessageEvent", self.on_text)

    def on_text(self, obj, event, data=None):
        self.text += str(data)

    on_text.CallDataType = "string0"


errors = Errors()
# A non-negative Gaussian of peak 1 (no sine terms) as both coefficients.
huge = Wavelet(WholeExtent=[0, 4000, 0, 4000, 0, 4000], Maximum=1.0, XMag=0.0, YMag=0.0, ZMag=0.0)
f = pvs.RefractiveScattering(Input=huge, Scattering="RTData", Absorption="RTData",
                             MultipleScattering=0, RenderImage=0)
f.UpdatePipeline()
check("memory budget" in errors.text, "a 4001^3 Wavelet is refused with a memory-budget error")
# The data information describes the Wavelet's current output without
# updating it (Fetch would ask it for its whole extent).
check(huge.GetDataInformation().GetNumberOfPoints() == 0, "the Wavelet allocated nothing")
check(servermanager.Fetch(f).GetNumberOfPoints() == 0, "port 0 is empty")
check(servermanager.Fetch(f, idx=1).GetNumberOfPoints() == 0, "port 1 is empty")

errors.text = ""
huge.WholeExtent = [0, 15, 0, 15, 0, 15]
f.UpdatePipeline()
out = servermanager.Fetch(f)
check("memory budget" not in errors.text and out.GetNumberOfPoints() == 16 ** 3
      and out.GetPointData().GetArray("Irradiance") is not None,
      "a 16^3 Wavelet through the same filter runs")

if failures:
    print("FAILED: %d check(s)" % len(failures))
    sys.exit(1)
print("memory budget: OK")
sys.exit(0)
