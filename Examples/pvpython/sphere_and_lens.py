"""pvpython example: a scattering sphere and a gradient-index (Luneburg) lens.

Builds the material volume with a ProgrammableSource (sigma_s, sigma_a RGB and
n), lights it with a directional key light, runs Refractive Scattering and
writes the irradiance volume as .vti (binary inline data: Debian's ParaView
5.11 cannot read appended-mode files of this size back).

    pvpython Examples/pvpython/sphere_and_lens.py PLUGIN.so [output.vti] [N]
"""
import sys

from paraview.simple import (LoadPlugin, ProgrammableSource, SaveData, UpdatePipeline,
                             servermanager)

plugin = sys.argv[1]
out_path = sys.argv[2] if len(sys.argv) > 2 else "sphere_and_lens.vti"
n = int(sys.argv[3]) if len(sys.argv) > 3 else 48
LoadPlugin(plugin, remote=False, ns=globals())

source = ProgrammableSource()
source.OutputDataSetType = "vtkImageData"
source.ScriptRequestInformation = f"""
from paraview import util
util.SetOutputWholeExtent(self, [0, {n - 1}, 0, {n - 1}, 0, {n - 1}])
"""
source.Script = f"""
import numpy as np
from vtkmodules.util.numpy_support import numpy_to_vtk
N = {n}
h = 2.0 / (N - 1)
out = self.GetOutput()
out.SetExtent(0, N - 1, 0, N - 1, 0, N - 1)
out.SetSpacing(h, h, h)
out.SetOrigin(-1.0, -1.0, -1.0)
z, y, x = np.meshgrid(*(np.linspace(-1.0, 1.0, N),) * 3, indexing="ij")  # x varies fastest
R = 0.4
sphere = (x + 0.45) ** 2 + y ** 2 + z ** 2 <= R * R   # milky sphere
r2 = np.sqrt((x - 0.45) ** 2 + y ** 2 + z ** 2)
lens = r2 <= R                                          # Luneburg lens
ss = np.zeros(x.shape + (3,), np.float32)
sa = np.zeros(x.shape + (3,), np.float32)
ss[sphere] = (8.0, 6.0, 4.0)
sa[sphere] = 0.5
ss[lens] = 0.2
index = np.ones(x.shape, np.float32)
index[lens] = np.sqrt(2.0 - (r2[lens] / R) ** 2)
for name, a in (("sigma_s", ss.reshape(-1, 3)), ("sigma_a", sa.reshape(-1, 3)),
                ("n", index.reshape(-1))):
    v = numpy_to_vtk(a, deep=1)
    v.SetName(name)
    out.GetPointData().AddArray(v)
"""

light = RefractiveScattering(Input=source)
light.AutoLight = 0
light.KeyLightType = "Directional"
light.LightPosition = [0.0, 0.0, 3.0]
light.LightFocalPoint = [0.0, 0.0, 0.0]
light.LightIntensity = 1.0
UpdatePipeline(proxy=light)

result = servermanager.Fetch(light)
fd = result.GetFieldData()
entered = fd.GetArray("PowerEntered").GetTuple3(0)
print("rays traced: %d, marching %.3f s" % (fd.GetArray("RaysTraced").GetValue(0),
                                           fd.GetArray("MarchingSeconds").GetValue(0)))
print("power entered (R, G, B): %.4f %.4f %.4f W" % entered)
SaveData(out_path, proxy=light, DataMode="Binary")
print("wrote the irradiance volume to %s" % out_path)
