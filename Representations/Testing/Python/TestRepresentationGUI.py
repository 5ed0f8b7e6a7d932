"""Runs inside the ParaView GUI (paraview --script=... --exit under Xvfb).

Loads the plugin, applies Refractive Scattering to an example scene (the
sphere holding a Luneburg lens of Examples/pvpython/rs_scenes.py, 32^3, over
a ground plane), shows output port 0 in the GUI's render view with the
representation "Refractive Scattering" (checkerboard floor), then:

* checks that the representation type is offered for port 0 and that the
  filter's key-light group uses ParaView's interactive light widget;
* saves a 200 x 150 screenshot of the view and compares it with
  Testing/Baselines/gui_representation.png by VTK's vtkImageDifference
  (per-pixel threshold 16 on the summed RGB difference, as
  TestImageBaselines.py; fails when the thresholded error exceeds 1);
* drags the mouse through the GUI's interactor (QVTKInteractor, ParaView's
  interactor style): the camera turns, frames are a quarter of the view's
  size while the button is down and full size after the release, and the
  filter does not execute;
* orbits the camera by 60 degrees and checks the screenshot changed while the
  filter did not execute again (its port 0 output keeps its MTime).

Environment: RS_PLUGIN (the plugin .so), RS_EXAMPLE_SCENES_DIR (the folder of
rs_scenes.py, Examples/pvpython), RS_TEST_PYTHON_DIR (the folder of
rs_image_compare.py, Testing/Python), RS_BASELINES (the baseline folder),
RS_OUTPUT (where the screenshots go), RS_UPDATE_BASELINES=1 rewrites the
baseline. Prints GUI-REPRESENTATION-OK on success.
"""
import os
import sys

from paraview.simple import (GetActiveViewOrCreate, LoadPlugin, Render, SaveScreenshot, Show,
                             servermanager)

# (paraview --script runs the file without __file__: the helpers' folders come
# from the environment.)
sys.path.insert(0, os.environ["RS_EXAMPLE_SCENES_DIR"])
LoadPlugin(os.environ["RS_PLUGIN"], remote=False, ns=globals())
import rs_scenes  # noqa: E402
sys.path.insert(0, os.environ["RS_TEST_PYTHON_DIR"])
from rs_image_compare import png_difference  # noqa: E402

failures = []


def check(ok, what):
    print(("ok     " if ok else "FAILED ") + what)
    if not ok:
        failures.append(what)


outdir = os.environ.get("RS_OUTPUT", ".")
os.makedirs(outdir, exist_ok=True)
baseline = os.path.join(os.environ["RS_BASELINES"], "gui_representation.png")

source = rs_scenes.producer(rs_scenes.sphere_with_lens(32))
light = RefractiveScattering(Input=source, RenderImage=0, GroundPlane=1, RaysPerVoxel=2)
groups = [light.SMProxy.GetPropertyGroup(i) for i in range(light.SMProxy.GetNumberOfPropertyGroups())]
check(any(g.GetPanelWidget() == "InteractiveLight" for g in groups),
      "a property group uses the InteractiveLight panel widget")
view = GetActiveViewOrCreate("RenderView")
view.OrientationAxesVisibility = 0
display = Show(light, view)
check(display.Representation == "Refractive Scattering",
      "port 0 is shown with the representation by default (%s)" % display.Representation)
offered = list(display.GetProperty("Representation").Available)
check("Refractive Scattering" in offered, "port 0 offers the representation (%s)" % offered)
display.SetRepresentationType("Refractive Scattering")
display.RefractiveCheckerboard = 1
display.RefractiveCheckerSize = 0.5
view.CameraPosition = [2.2, -5.5, 3.0]
view.CameraFocalPoint = [0.0, 0.0, -0.2]
view.CameraViewUp = [0.0, 0.0, 1.0]
view.CameraViewAngle = 30.0
Render(view)


def screenshot(name):
    path = os.path.join(outdir, name)
    SaveScreenshot(path, view, ImageResolution=[200, 150])
    return path


def difference(a, b):
    diff = png_difference(a, b)
    return diff.GetThresholdedError()


first = screenshot("gui_representation.png")
if os.environ.get("RS_UPDATE_BASELINES") == "1":
    import shutil
    shutil.copyfile(first, baseline)
    print("baseline rewritten: %s" % baseline)
if os.path.exists(baseline):
    error = difference(first, baseline)
    check(error <= 1.0, "screenshot against the baseline: thresholded error %.4f" % error)
else:
    check(False, "no baseline %s" % baseline)

output0 = light.GetClientSideObject().GetOutputDataObject(0)
mtime = output0.GetMTime()


def info(name):
    display.UpdatePropertyInformation()
    return tuple(display.GetProperty(name))


# A mouse drag through the GUI's own interactor (QVTKInteractor) and
# ParaView's interactor style: frames at a quarter of the view while the
# button is down, full size after the release; the filter does not execute.
pvview = view.GetClientSideObject()
interactor = pvview.GetInteractor()
w, h = view.ViewSize
camera0 = tuple(view.GetActiveCamera().GetPosition())
x, y = w // 2, h // 2
interactor.SetEventInformation(x, y, 0, 0)
interactor.InvokeEvent("LeftButtonPressEvent")
for step in range(4):
    x += 12
    interactor.SetEventInformation(x, y, 0, 0)
    interactor.InvokeEvent("MouseMoveEvent")
during = info("RefractiveLastImageSize")
interactor.InvokeEvent("LeftButtonReleaseEvent")
Render(view)
after = info("RefractiveLastImageSize")
quarter = (int(round(0.25 * w)), int(round(0.25 * h)))
check(tuple(view.GetActiveCamera().GetPosition()) != camera0, "the drag rotated the camera")
check(during == quarter, "%s interactor drag: frames at %s (1/4 of %d x %d)" %
      (interactor.GetClassName(), during, w, h))
check(after == (w, h), "after the release: a frame at the view's size %s" % (after,))
check(light.GetClientSideObject().GetOutputDataObject(0).GetMTime() == mtime,
      "the drag did not execute the filter")
view.GetActiveCamera().Azimuth(60.0)
Render(view)
second = screenshot("gui_representation_orbit.png")
moved = difference(first, second)
check(moved > 5.0, "orbit changes the picture (thresholded error %.1f against the first)" % moved)
check(light.GetClientSideObject().GetOutputDataObject(0).GetMTime() == mtime,
      "orbit: the filter did not execute again")
phi = servermanager.Fetch(light).GetPointData().GetArray("Irradiance")
check(phi is not None and phi.GetRange(0)[1] > 0.0, "the irradiance is there")

if failures:
    print("FAILED: %d checks" % len(failures))
else:
    print("GUI-REPRESENTATION-OK")
