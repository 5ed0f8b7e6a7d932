"""Image regression of the view pass against committed baseline PNGs.

Usage: RS_EXAMPLE_SCENES_DIR=Examples/pvpython \
           pvpython TestImageBaselines.py PLUGIN.so BASELINE_DIR OUTPUT_DIR

RS_EXAMPLE_SCENES_DIR is the folder of rs_scenes.py (ctest sets it).

Renders three example scenes (Examples/pvpython/rs_scenes.py) small: a
translucent sphere, a sphere with a refracting (Luneburg) lens inside, and a
refracting sphere over a checkerboard floor with its caustic; 32^3 volumes,
96 x 96 images. Each Color image is compared with BASELINE_DIR/NAME.png by
VTK's vtkImageDifference (per-pixel threshold 16 on the summed RGB
difference, the usual tolerance of VTK's regression tests for renderers with
different float rounding); the test fails when the thresholded error exceeds
1. The runs are deterministic on a given device (seeded jitter, fixed-point
accumulation). With RS_UPDATE_BASELINES=1 the baselines are rewritten
instead (review the PNGs before committing them). Failing images and their
differences are written to OUTPUT_DIR.
"""
import os
import sys

from paraview.simple import LoadPlugin
from vtkmodules.vtkIOImage import vtkPNGWriter

plugin, baselines, outdir = sys.argv[1], sys.argv[2], sys.argv[3]
LoadPlugin(plugin, remote=False)
here = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.environ["RS_EXAMPLE_SCENES_DIR"])
sys.path.insert(0, here)
import rs_scenes  # noqa: E402
from rs_image_compare import png_difference  # noqa: E402


def say(text):
    sys.__stdout__.write(text + "\n")
    sys.__stdout__.flush()


update = os.environ.get("RS_UPDATE_BASELINES") == "1"
os.makedirs(outdir, exist_ok=True)
failed = []
for name in ("translucent_sphere", "sphere_with_lens", "caustics"):
    make, extra = rs_scenes.SCENES[name]
    f = rs_scenes.render(make(32), ImageSize=[96, 96], **extra)
    current = os.path.join(outdir, name + ".png")
    rs_scenes.write_png(f, current)
    baseline = os.path.join(baselines, name + ".png")
    if update:
        rs_scenes.write_png(f, baseline)
        say("updated baseline %s" % baseline)
        continue
    if not os.path.exists(baseline):
        say("ERROR: no baseline %s" % baseline)
        failed.append(name)
        continue
    diff = png_difference(current, baseline)
    error = diff.GetThresholdedError()
    say("%s: thresholded error %.4f (raw %.4f)" % (name, error, diff.GetError()))
    if not (error <= 1.0):
        failed.append(name)
        w = vtkPNGWriter()
        w.SetInputConnection(diff.GetOutputPort())
        w.SetFileName(os.path.join(outdir, name + ".diff.png"))
        w.Write()
say("image baselines: %s" % ("FAILED " + ", ".join(failed) if failed else "OK"))
sys.exit(1 if failed else 0)
