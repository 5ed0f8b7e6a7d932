"""pvpython example: a cloud, a sphere whose density is fractal noise.

Assign Material sets a white, highly scattering material (albedo 0.98) with
Noise Amplitude 3: the density factor max(0, 1 + 3 noise) leaves holes and
dense puffs; Voxelize Materials samples it into the material volume,
Refractive Scattering lights it and the irradiance volume is written as .vti
(binary inline data).

    pvpython Examples/pvpython/noise_cloud.py PLUGIN.so [output.vti] [N]
"""
import sys

from paraview.simple import LoadPlugin, SaveData, Sphere, servermanager

plugin = sys.argv[1]
out_path = sys.argv[2] if len(sys.argv) > 2 else "noise_cloud.vti"
n = int(sys.argv[3]) if len(sys.argv) > 3 else 64
LoadPlugin(plugin, remote=False, ns=globals())

cloud = AssignMaterial(Input=Sphere(Radius=1.0, ThetaResolution=96, PhiResolution=48))
cloud.Scattering = [4.9, 4.9, 4.9]
cloud.Absorption = [0.1, 0.1, 0.1]
cloud.NoiseAmplitude = 3.0
cloud.NoiseScale = 0.6
cloud.NoiseOctaves = 5
cloud.NoiseSeed = 42

volume = VoxelizeMaterials(Input=[cloud])
volume.Dimensions = [n, n, n]
volume.SamplesPerAxis = 2  # 8 lines per voxel: the noise varies slower than a voxel

light = RefractiveScattering(Input=volume)
result = servermanager.Fetch(light)
entered = result.GetFieldData().GetArray("PowerEntered").GetTuple3(0)
print("power entered (R, G, B): %.4f %.4f %.4f W" % entered)
SaveData(out_path, proxy=light, DataMode="Binary")
print("wrote the irradiance volume to %s" % out_path)
