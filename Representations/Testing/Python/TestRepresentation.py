"""The render-view representation "Refractive Scattering" in pvpython.

    RS_EXAMPLE_SCENES_DIR=Examples/pvpython \
        pvpython --force-offscreen-rendering TestRepresentation.py PLUGIN.so

RS_EXAMPLE_SCENES_DIR is the folder of rs_scenes.py (ctest sets it).

A 32^3 translucent sphere over a ground plane, lit by the filter; its output
port 0 shown with the representation in a 160 x 120 render view, exposure
fixed. The reference for each picture is the filter's own view pass (output
port 1, Color) run with the view's camera and size. Checks:

1. the screenshot equals the reference up to the GL resampling of sharp
   edges (see compare());
2. orbiting the camera reruns only the view pass (the filter does not
   execute: its port 0 output keeps its MTime), the screenshot matches the
   reference at the new camera, and rendering again with nothing changed
   runs no pass;
3. an interactive frame (the window's DesiredUpdateRate 15, as VTK's
   interactor styles set it, or ParaView's interactor style between its
   Start- and EndInteractionEvent, with the view's InteractiveRender) is
   computed at InteractiveImageScale (40 x 30), the next still frame at full
   size;
4. a light change recomputes the irradiance upstream (IrradianceReused 0)
   and the screenshot matches the reference with the new light; so does
   moving the key light by hand (Auto Light off, a new Light Position: what
   the light widget does).
5. a screenshot at twice the view's size (rendered by VTK in tiles) runs one
   pass at that size and matches the filter's image at that size;
6. progressive refinement (Progressive Samples 1, Samples Per Pixel 4): each
   render of the same frame runs one pass adding one sample until four are
   shown, then none; the picture is then the four-sample render's (within 1
   of 255), while one sample alone differs; a camera change starts again;
7. a cell-data material (averaged to the points, as the filter does) gives
   the filter's picture too.
Prints "representation: OK" on success, "FAILED" lines otherwise.
"""
import os
import sys

import numpy as np

from paraview.simple import (CreateView, Delete, LoadPlugin, Render, SaveScreenshot, Show,
                             servermanager)

LoadPlugin(sys.argv[1], remote=False, ns=globals())
sys.path.insert(0, os.environ["RS_EXAMPLE_SCENES_DIR"])
import rs_scenes  # noqa: E402
sys.path.insert(0, os.environ["RS_TEST_PYTHON_DIR"])
from rs_image_compare import view_pass_match  # noqa: E402
from vtkmodules.util.numpy_support import vtk_to_numpy  # noqa: E402
from vtkmodules.vtkIOImage import vtkPNGReader  # noqa: E402

failures = []


def check(ok, what):
    print(("ok     " if ok else "FAILED ") + what)
    if not ok:
        failures.append(what)


W, H = 160, 120
EXPOSURE = 40.0
material = rs_scenes.producer(rs_scenes.translucent_sphere(32))
common = dict(GroundPlane=1, RaysPerVoxel=2)
f = RefractiveScattering(Input=material, RenderImage=0, **common)
view = CreateView("RenderView")
view.ViewSize = [W, H]
view.OrientationAxesVisibility = 0
display = Show(f, view)
display.SetRepresentationType("Refractive Scattering")
display.RefractiveAutoExposure = 0
display.RefractiveExposure = EXPOSURE
view.ResetCamera()
Render(view)
algorithm = f.GetClientSideObject()


def info(name):
    display.UpdatePropertyInformation()
    return display.GetProperty(name)[:]


def passes():
    return info("RefractiveViewPasses")[0]


def screenshot():
    shot = os.path.join(os.environ.get("TMPDIR", "/tmp"), "rs-repr-%d.png" % os.getpid())
    SaveScreenshot(shot, view, ImageResolution=[W, H])
    reader = vtkPNGReader()
    reader.SetFileName(shot)
    reader.Update()
    png = vtk_to_numpy(reader.GetOutput().GetPointData().GetScalars())
    os.remove(shot)
    return png.reshape(H, W, -1)[:, :, :3].astype(int)


def reference(exposure=EXPOSURE, **extra):
    """The filter's own view pass with the view's current camera."""
    camera = view.GetActiveCamera()
    g = RefractiveScattering(Input=material, AutoCamera=0, ImageSize=[W, H], AutoExposure=0,
                             Exposure=exposure, CameraPosition=list(camera.GetPosition()),
                             CameraFocalPoint=list(camera.GetFocalPoint()),
                             CameraViewUp=list(camera.GetViewUp()),
                             CameraViewAngle=camera.GetViewAngle(), **dict(common, **extra))
    g.UpdatePipeline()
    image = servermanager.Fetch(g, idx=1)
    color = vtk_to_numpy(image.GetPointData().GetArray("Color")).reshape(H, W, 3).astype(int)
    Delete(g)
    return color


def compare(what, exposure=EXPOSURE, **extra):
    """The screenshot against the filter's image at the same camera, up to
    the GL resampling of sharp edges (rs_image_compare.view_pass_match)."""
    shot, ref = screenshot(), reference(exposure, **extra)
    check(ref.max() > 50, what + ": a lit picture (brightest %d)" % ref.max())
    ok, how = view_pass_match(shot, ref)
    check(ok, what + ": screenshot = filter's view pass (" + how + ")")
    return shot


check(passes() == 1, "one view pass after the first render")
check(tuple(info("RefractiveLastImageSize")) == (W, H), "image at the viewport size %s" %
      (tuple(info("RefractiveLastImageSize")),))
print("view kernel %.3f s for %d x %d" % (info("RefractiveLastViewSeconds")[0], W, H))
first = compare("first render")

# Orbiting reruns only the view pass.
output0 = algorithm.GetOutputDataObject(0)
mtime0 = output0.GetMTime()
view.GetActiveCamera().Azimuth(40.0)
Render(view)
check(passes() == 2, "orbit: one more view pass (%d)" % passes())
check(algorithm.GetOutputDataObject(0).GetMTime() == mtime0,
      "orbit: the filter did not execute (port 0 MTime unchanged)")
second = compare("orbit")
changed = np.mean(np.abs(second - first).max(axis=2) > 8)
check(changed > 0.03, "orbit: the picture changed (%.0f%% of the pixels)" % (100 * changed))
Render(view)
check(passes() == 2, "unchanged view: no view pass")

# An exposure change alone tone-maps the last radiance again: no view pass,
# and the picture is the filter's at the new exposure.
display.RefractiveExposure = 2.0 * EXPOSURE
Render(view)
check(passes() == 2 and info("RefractiveToneMaps")[0] == 1,
      "exposure change: no view pass, one tone mapping (%d passes, %d tone maps)" %
      (passes(), info("RefractiveToneMaps")[0]))
brighter = compare("exposure change", exposure=2.0 * EXPOSURE)
check(brighter.sum() > second.sum(), "exposure change: a brighter picture")
display.RefractiveExposure = EXPOSURE
Render(view)
check(passes() == 2, "exposure back: no view pass (%d)" % passes())

# Interactive frames at InteractiveImageScale, still frames at full size.
window = view.GetRenderWindow()
window.SetDesiredUpdateRate(15.0)
view.GetActiveCamera().Elevation(10.0)
window.Render()
size = tuple(info("RefractiveLastImageSize"))
check(size == (W // 4, H // 4), "interactive frame at 1/4 of the viewport: %s" % (size,))
window.SetDesiredUpdateRate(0.0001)
window.Render()
size = tuple(info("RefractiveLastImageSize"))
check(size == (W, H), "still frame at full size: %s" % (size,))

# ParaView's own camera drag: its interactor style's Start/EndInteractionEvent
# around the view's InteractiveRender (the representation follows the style).
from vtkmodules.vtkCommonCore import vtkCommand  # noqa: E402
pvview = view.GetClientSideObject()
style = pvview.GetInteractorStyle()
check(style is not None, "the render view has an interactor style (%s)" %
      (style.GetClassName() if style else None))
if style is not None:
    style.InvokeEvent(vtkCommand.StartInteractionEvent)
    view.GetActiveCamera().Azimuth(5.0)
    pvview.InteractiveRender()
    size = tuple(info("RefractiveLastImageSize"))
    check(size == (W // 4, H // 4), "ParaView drag (style's StartInteractionEvent, "
          "InteractiveRender): frame at 1/4: %s" % (size,))
    style.InvokeEvent(vtkCommand.EndInteractionEvent)
    pvview.StillRender()
    size = tuple(info("RefractiveLastImageSize"))
    check(size == (W, H), "after EndInteractionEvent, StillRender at full size: %s" % (size,))

# A light change recomputes the irradiance upstream.
f.LightIntensity = 0.5
f.LightColor = [1.0, 0.6, 0.3]
Render(view)
reused = algorithm.GetOutputDataObject(0).GetFieldData().GetArray("IrradianceReused").GetValue(0)
check(reused == 0.0, "light change: irradiance recomputed (IrradianceReused %g)" % reused)
compare("light change", LightIntensity=0.5, LightColor=[1.0, 0.6, 0.3])

# A screenshot larger than the view (VTK renders it in 2 x 2 tiles, each
# with a narrowed, shifted camera): one pass at the screenshot's size, each
# tile showing its part of it.
camera = view.GetActiveCamera()
before = passes()
big = os.path.join(os.environ.get("TMPDIR", "/tmp"), "rs-repr-big-%d.png" % os.getpid())
SaveScreenshot(big, view, ImageResolution=[2 * W, 2 * H])
check(passes() == before + 1 and tuple(info("RefractiveLastImageSize")) == (2 * W, 2 * H),
      "screenshot at twice the view size: one pass at %s" %
      (tuple(info("RefractiveLastImageSize")),))
reader = vtkPNGReader()
reader.SetFileName(big)
reader.Update()
shot = vtk_to_numpy(reader.GetOutput().GetPointData().GetScalars())
os.remove(big)
shot = shot.reshape(2 * H, 2 * W, -1)[:, :, :3].astype(int)
g = RefractiveScattering(Input=material, AutoCamera=0, ImageSize=[2 * W, 2 * H], AutoExposure=0,
                         Exposure=EXPOSURE, CameraPosition=list(camera.GetPosition()),
                         CameraFocalPoint=list(camera.GetFocalPoint()),
                         CameraViewUp=list(camera.GetViewUp()),
                         CameraViewAngle=camera.GetViewAngle(), LightIntensity=0.5,
                         LightColor=[1.0, 0.6, 0.3], **common)
g.UpdatePipeline()
ref = vtk_to_numpy(servermanager.Fetch(g, idx=1).GetPointData().GetArray("Color"))
ref = ref.reshape(2 * H, 2 * W, 3).astype(int)
Delete(g)
off = np.abs(shot - ref).max(axis=2) > 2
check(off.mean() <= 0.02, "it equals the filter's image at that size (%.2f%% of the pixels off "
      "by > 2 of 255)" % (100 * off.mean()))
Render(view)

# The key light moved by hand (what the light widget does): recomputed upstream.
f.AutoLight = 0
f.LightPosition = [2.0, -1.0, 3.0]
f.LightFocalPoint = [0.0, 0.0, 0.0]
Render(view)
out0 = algorithm.GetOutputDataObject(0)
reused = out0.GetFieldData().GetArray("IrradianceReused").GetValue(0)
key = out0.GetFieldData().GetArray("Lights").GetTuple(0)
check(reused == 0.0 and list(key[1:4]) == [2.0, -1.0, 3.0],
      "light moved: irradiance recomputed with the key light at %s" % (list(key[1:4]),))
compare("light moved", LightIntensity=0.5, LightColor=[1.0, 0.6, 0.3], AutoLight=0,
        LightPosition=[2.0, -1.0, 3.0], LightFocalPoint=[0.0, 0.0, 0.0])

# A cell-data material (the filter averages cells to points; so does the
# representation): the picture matches the filter's own pass again.
from paraview.simple import PointDatatoCellData  # noqa: E402
# Progressive refinement: with Progressive Samples 1 and Samples Per Pixel 4,
# each render of the same frame adds one sample until four are shown, and
# the picture is then the four-sample one; a camera change starts again.
window.SetDesiredUpdateRate(0.0001)
display.RefractiveSamplesPerPixel = 4
Render(view)
four = screenshot()
display.RefractiveSamplesPerPixel = 1
Render(view)
one = screenshot()
# Supersampling changes the silhouettes' pixels (a few of them).
single_off = np.mean(np.abs(one - four).max(axis=2) > 8)
check(single_off > 0.0, "one sample per pixel differs from four (%.2f%% of the pixels by > 8)" %
      (100 * single_off))
display.RefractiveProgressiveSamples = 1
display.RefractiveSamplesPerPixel = 4
steps = []
for i in range(5):
    before = passes()
    Render(view)
    steps.append((passes() - before, info("RefractiveAccumulatedSamples")[0],
                  info("RefractiveProgressivePending")[0]))
check(steps == [(1, 1, 1), (1, 2, 1), (1, 3, 1), (1, 4, 0), (0, 4, 0)],
      "progressive: one pass per render adding one sample each, none once four are shown "
      "((passes, samples, pending) per render: %s)" % steps)
progressive = screenshot()
worst = np.abs(progressive - four).max()
check(worst <= 1, "progressive: four one-sample renders = one four-sample render "
      "(largest difference %d of 255)" % worst)
view.GetActiveCamera().Azimuth(5.0)
Render(view)
check(info("RefractiveAccumulatedSamples")[0] == 1 and info("RefractiveProgressivePending")[0] == 1,
      "progressive: a camera change starts again from one sample (%d)" %
      info("RefractiveAccumulatedSamples")[0])
display.RefractiveProgressiveSamples = 0
display.RefractiveSamplesPerPixel = 1

cellular = PointDatatoCellData(Input=material)
cellular.PassPointData = 0
h = RefractiveScattering(Input=cellular, RenderImage=0, **common)
display2 = Show(h, view)
display2.SetRepresentationType("Refractive Scattering")
display2.RefractiveAutoExposure = 0
display2.RefractiveExposure = EXPOSURE
from paraview.simple import Hide  # noqa: E402
Hide(f, view)
Render(view)
shot = screenshot()
camera = view.GetActiveCamera()
g = RefractiveScattering(Input=cellular, AutoCamera=0, ImageSize=[W, H], AutoExposure=0,
                         Exposure=EXPOSURE, CameraPosition=list(camera.GetPosition()),
                         CameraFocalPoint=list(camera.GetFocalPoint()),
                         CameraViewUp=list(camera.GetViewUp()),
                         CameraViewAngle=camera.GetViewAngle(), **common)
g.UpdatePipeline()
ref = vtk_to_numpy(servermanager.Fetch(g, idx=1).GetPointData().GetArray("Color"))
ref = ref.reshape(H, W, 3).astype(int)
cells_in = servermanager.Fetch(h).GetCellData().GetArray("sigma_s") is not None
off = np.abs(shot - ref).max(axis=2) > 2
check(cells_in and ref.max() > 50 and off.mean() <= 0.02,
      "cell-data material (port 0 keeps it as cell data: %s): screenshot = filter's pass "
      "(%.2f%% of the pixels off by > 2 of 255)" % (cells_in, 100 * off.mean()))

if failures:
    print("FAILED: %d checks" % len(failures))
    sys.exit(1)
print("representation: OK")
