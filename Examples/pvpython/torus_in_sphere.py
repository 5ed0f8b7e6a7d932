"""pvpython example: a torus of one material inside a sphere of another.

Like the paper's object-in-a-sphere scenes (Figs. 8-9): a dense, reddish
superquadric torus (n = 1.5) nested in a milky, weakly refracting sphere
(n = 1.2). Each mesh gets its material from Assign Material; Voxelize
Materials turns both into one material volume (the torus, the innermost
object, keeps its own material); Refractive Scattering lights it and the
irradiance volume is written as .vti (binary inline data: Debian's ParaView
5.11 cannot read appended-mode files of this size back).

    pvpython Examples/pvpython/torus_in_sphere.py PLUGIN.so [output.vti] [N]
"""
import sys

from paraview.simple import LoadPlugin, SaveData, Sphere, Superquadric, servermanager

plugin = sys.argv[1]
out_path = sys.argv[2] if len(sys.argv) > 2 else "torus_in_sphere.vti"
n = int(sys.argv[3]) if len(sys.argv) > 3 else 64
LoadPlugin(plugin, remote=False, ns=globals())

sphere = AssignMaterial(Input=Sphere(Radius=1.0, ThetaResolution=128, PhiResolution=64))
sphere.Scattering = [1.5, 1.5, 1.5]
sphere.Absorption = [0.05, 0.05, 0.05]
sphere.RefractiveIndex = 1.2

# vtkSuperquadricSource's torus: ring in the xz plane, outer radius Size.
torus = AssignMaterial(Input=Superquadric(Toroidal=1, Size=0.7, Thickness=0.35,
                                          ThetaResolution=128, PhiResolution=64))
torus.Scattering = [6.0, 2.0, 1.0]
torus.Absorption = [0.2, 1.5, 2.5]
torus.RefractiveIndex = 1.5

volume = VoxelizeMaterials(Input=[sphere, torus])
volume.Dimensions = [n, n, n]

light = RefractiveScattering(Input=volume)
light.LightIntensity = 1.0
result = servermanager.Fetch(light)
entered = result.GetFieldData().GetArray("PowerEntered").GetTuple3(0)
print("power entered (R, G, B): %.4f %.4f %.4f W" % entered)
SaveData(out_path, proxy=light, DataMode="Binary")
print("wrote the irradiance volume to %s" % out_path)
