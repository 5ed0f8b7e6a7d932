"""pvpython example: two spheres of different materials inside a cube.

A clear, refracting cube (n = 1.33, little scattering) holds a bluish
scattering sphere and a strongly absorbing, high-index sphere. Assign
Material gives each mesh its material, Voxelize Materials builds the
material volume (each sphere, being inside the cube, keeps its own material),
Refractive Scattering lights it and the irradiance volume is written as .vti
(binary inline data).

    pvpython Examples/pvpython/spheres_in_cube.py PLUGIN.so [output.vti] [N]
"""
import sys

from paraview.simple import Box, LoadPlugin, SaveData, Sphere, servermanager

plugin = sys.argv[1]
out_path = sys.argv[2] if len(sys.argv) > 2 else "spheres_in_cube.vti"
n = int(sys.argv[3]) if len(sys.argv) > 3 else 64
LoadPlugin(plugin, remote=False, ns=globals())

cube = AssignMaterial(Input=Box(XLength=2.0, YLength=2.0, ZLength=2.0))
cube.Scattering = [0.2, 0.2, 0.2]
cube.Absorption = [0.02, 0.02, 0.02]
cube.RefractiveIndex = 1.33

blue = AssignMaterial(Input=Sphere(Center=[-0.45, 0.0, 0.0], Radius=0.4,
                                   ThetaResolution=96, PhiResolution=48))
blue.Scattering = [2.0, 4.0, 8.0]
blue.Absorption = [0.5, 0.2, 0.05]
blue.RefractiveIndex = 1.4

dark = AssignMaterial(Input=Sphere(Center=[0.5, 0.1, 0.2], Radius=0.3,
                                   ThetaResolution=96, PhiResolution=48))
dark.Scattering = [0.5, 0.5, 0.5]
dark.Absorption = [4.0, 4.0, 4.0]
dark.RefractiveIndex = 1.6

volume = VoxelizeMaterials(Input=[cube, blue, dark])
volume.Dimensions = [n, n, n]

light = RefractiveScattering(Input=volume)
result = servermanager.Fetch(light)
entered = result.GetFieldData().GetArray("PowerEntered").GetTuple3(0)
print("power entered (R, G, B): %.4f %.4f %.4f W" % entered)
SaveData(out_path, proxy=light, DataMode="Binary")
print("wrote the irradiance volume to %s" % out_path)
