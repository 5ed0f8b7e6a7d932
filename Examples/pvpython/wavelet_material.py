"""pvpython example: ParaView's Wavelet turned into an optical material.

Optical Material maps the Wavelet's RTData through transfer functions given
as flat control-point lists in the normalised scalar range [0, 1]: clear below
the middle of the range, then an extinction ramp; the albedo goes from orange
to white; the index rises to 1.3 at the top of the range. Refractive
Scattering lights the result and the irradiance volume is written as .vti
(binary inline data).

    pvpython Examples/pvpython/wavelet_material.py PLUGIN.so [output.vti] [N]
"""
import sys

from paraview.simple import LoadPlugin, SaveData, Wavelet, servermanager

plugin = sys.argv[1]
out_path = sys.argv[2] if len(sys.argv) > 2 else "wavelet_material.vti"
n = int(sys.argv[3]) if len(sys.argv) > 3 else 64
LoadPlugin(plugin, remote=False, ns=globals())

half = n // 2
wavelet = Wavelet(WholeExtent=[-half, n - 1 - half] * 3)

material = OpticalMaterial(Input=wavelet)
material.UseScalarRange = 1  # control points in [0, 1] of RTData's range
material.Density = 0.3       # per world unit (the Wavelet's spacing is 1)
material.ExtinctionPoints = [0.0, 0.0, 0.5, 0.0, 1.0, 1.0]
material.AlbedoPoints = [0.0, 0.9, 0.5, 0.2, 1.0, 0.95, 0.95, 0.95]
material.IndexPoints = [0.0, 1.0, 0.5, 1.0, 1.0, 1.3]

light = RefractiveScattering(Input=material)
result = servermanager.Fetch(light)
entered = result.GetFieldData().GetArray("PowerEntered").GetTuple3(0)
print("power entered (R, G, B): %.4f %.4f %.4f W" % entered)
SaveData(out_path, proxy=light, DataMode="Binary")
print("wrote the irradiance volume to %s" % out_path)
