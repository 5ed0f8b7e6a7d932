"""pvpython example: render one of the example scenes (paper Figs. 8 and 9).

    pvpython Examples/pvpython/render_scene.py PLUGIN.so SCENE [OUTDIR] [N] [PIXELS]

SCENE is one of translucent_sphere, sphere_with_lens, object_in_sphere,
two_spheres_in_cube, caustics (a refracting sphere over a checkerboard with
the caustic it focuses). Writes OUTDIR/SCENE.png (the filter's image, output
port 1) and OUTDIR/SCENE.vti (the irradiance volume, binary inline data:
Debian's ParaView 5.11 cannot read appended-mode files of this size back).
N is the volume's resolution (default 64), PIXELS the image's (default 512).
"""
import os
import sys

from paraview.simple import LoadPlugin, SaveData

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

plugin = sys.argv[1]
scene = sys.argv[2] if len(sys.argv) > 2 else "caustics"
outdir = sys.argv[3] if len(sys.argv) > 3 else "."
N = int(sys.argv[4]) if len(sys.argv) > 4 else 64
pixels = int(sys.argv[5]) if len(sys.argv) > 5 else 512
LoadPlugin(plugin, remote=False)  # adds RefractiveScattering to paraview.simple

import rs_scenes  # noqa: E402

if scene not in rs_scenes.SCENES:
    sys.exit("unknown scene %r; choose one of %s" % (scene, ", ".join(rs_scenes.SCENES)))
make, extra = rs_scenes.SCENES[scene]
os.makedirs(outdir, exist_ok=True)
f = rs_scenes.render(make(N), ImageSize=[pixels, pixels], SamplesPerPixel=4, **extra)
img = rs_scenes.image_output(f)
fd = img.GetFieldData()
print("%s: %d^3 volume, %d x %d image, view pass %.2f s (%.3g pixels/s), exposure %.4g"
      % (scene, N, pixels, pixels, fd.GetArray("ViewSeconds").GetValue(0),
         fd.GetArray("PixelsPerSecond").GetValue(0), fd.GetArray("Exposure").GetValue(0)))
png = rs_scenes.write_png(f, os.path.join(outdir, scene + ".png"))
vti = os.path.join(outdir, scene + ".vti")
SaveData(vti, proxy=f, DataMode="Binary")
print("wrote the image to %s" % png)
print("wrote the irradiance volume to %s" % vti)
