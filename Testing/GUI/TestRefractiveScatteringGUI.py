"""Runs inside the ParaView GUI (paraview --script=... --exit under Xvfb):
loads the plugin, checks the filter is registered for the Filters menu,
applies it to a small material volume, shows the result in the render view
and checks the irradiance. Prints GUI-OK on success.

    paraview --script=TestRefractiveScatteringGUI.py --exit   (RS_PLUGIN = the plugin .so)
"""
import os

from paraview.simple import (GetActiveViewOrCreate, LoadPlugin, ProgrammableSource, Render,
                             Show, servermanager)

LoadPlugin(os.environ["RS_PLUGIN"], remote=False, ns=globals())
pdm = servermanager.ProxyManager().GetProxyDefinitionManager()
assert pdm.HasDefinition("filters", "RefractiveScattering"), "proxy not registered"

source = ProgrammableSource()
source.OutputDataSetType = "vtkImageData"
source.ScriptRequestInformation = """
from paraview import util
util.SetOutputWholeExtent(self, [0, 15, 0, 15, 0, 15])
"""
source.Script = """
import numpy as np
from vtkmodules.util.numpy_support import numpy_to_vtk
out = self.GetOutput()
out.SetExtent(0, 15, 0, 15, 0, 15)
for name, value in (("sigma_s", 0.3), ("sigma_a", 0.1)):
    a = numpy_to_vtk(np.full((16 ** 3, 3), value, np.float32), deep=1)
    a.SetName(name)
    out.GetPointData().AddArray(a)
"""
light = RefractiveScattering(Input=source)
view = GetActiveViewOrCreate("RenderView")
display = Show(light, view)
display.SetRepresentationType("Outline")
Render(view)
result = servermanager.Fetch(light)
phi = result.GetPointData().GetArray("Irradiance")
assert phi is not None and phi.GetNumberOfComponents() == 3, "no Irradiance"
assert phi.GetRange(0)[1] > 0.0, "zero irradiance"
print("GUI-OK max irradiance %.4g" % phi.GetRange(0)[1])
