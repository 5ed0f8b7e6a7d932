"""Runs inside the ParaView GUI (paraview --script=... --exit under Xvfb).

Loads the plugin, applies Refractive Scattering to an example scene (the
sphere holding a Luneburg lens of Examples/pvpython/rs_scenes.py, 32^3, over
a ground plane), shows output port 0 in the GUI's render view with the
representation "Refractive Scattering" (checkerboard floor), then:

* checks that the representation type is offered for port 0 and that the
  filter's key-light group uses ParaView's interactive light widget;
* fixes the exposure (the filter's automatic one for this camera), saves a
  200 x 150 screenshot of the view and compares it with the filter's own
  view pass (output port 1) run with the view's camera, size and floor: a
  reference that does not come through the representation's Render path
  (rs_image_compare.view_pass_match: equal up to the GL resampling of sharp
  edges);
* drags the mouse through the GUI's interactor (QVTKInteractor, ParaView's
  interactor style): the camera turns, frames are a quarter of the view's
  size while the button is down and full size after the release, and the
  filter does not execute;
* orbits the camera by 60 degrees and checks the screenshot changed while the
  filter did not execute again (its port 0 output keeps its MTime).

Environment: RS_PLUGIN (the plugin .so), RS_EXAMPLE_SCENES_DIR (the folder of
rs_scenes.py, Examples/pvpython), RS_TEST_PYTHON_DIR (the folder of
rs_image_compare.py, Testing/Python), RS_OUTPUT (where the screenshots go).
Prints GUI-REPRESENTATION-OK on success.
"""
import os
import sys

from paraview.simple import (Delete, GetActiveViewOrCreate, GetLayout, LoadPlugin, Render, SaveScreenshot, Show,
                             servermanager)

# (paraview --script runs the file without __file__: the helpers' folders come
# from the environment.)
sys.path.insert(0, os.environ["RS_EXAMPLE_SCENES_DIR"])
LoadPlugin(os.environ["RS_PLUGIN"], remote=False, ns=globals())
import rs_scenes  # noqa: E402
sys.path.insert(0, os.environ["RS_TEST_PYTHON_DIR"])
from rs_image_compare import png_difference, view_pass_match  # noqa: E402
from vtkmodules.util.numpy_support import vtk_to_numpy  # noqa: E402
from vtkmodules.vtkIOImage import vtkPNGReader  # noqa: E402

failures = []


def check(ok, what):
    print(("ok     " if ok else "FAILED ") + what)
    if not ok:
        failures.append(what)


outdir = os.environ.get("RS_OUTPUT", ".")
os.makedirs(outdir, exist_ok=True)

source = rs_scenes.producer(rs_scenes.sphere_with_lens(32))
light = RefractiveScattering(Input=source, RenderImage=0, GroundPlane=1, RaysPerVoxel=2)
groups = [light.SMProxy.GetPropertyGroup(i) for i in range(light.SMProxy.GetNumberOfPropertyGroups())]
check(any(g.GetPanelWidget() == "InteractiveLight" for g in groups),
      "a property group uses the InteractiveLight panel widget")
view = GetActiveViewOrCreate("RenderView")
# The view at the screenshot's size (the layout's preview size), so that the
# screenshot is the representation's frame as drawn, not a resampled copy.
GetLayout(view).SetSize(200, 150)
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


W, H = 200, 150


def screenshot(name):
    path = os.path.join(outdir, name)
    SaveScreenshot(path, view, ImageResolution=[W, H])
    return path


def difference(a, b):
    diff = png_difference(a, b)
    return diff.GetThresholdedError()


def shot_pixels(path):
    reader = vtkPNGReader()
    reader.SetFileName(path)
    reader.Update()
    png = vtk_to_numpy(reader.GetOutput().GetPointData().GetScalars())
    return png.reshape(H, W, -1)[:, :, :3].astype(int)


def reference(auto_exposure, checkerboard):
    """The filter's own view pass (port 1, not the representation's Render
    path) with the view's camera, size and floor: its Color and Exposure."""
    camera = view.GetActiveCamera()
    g = RefractiveScattering(Input=source, GroundPlane=1, RaysPerVoxel=2, AutoCamera=0,
                             ImageSize=[W, H], Checkerboard=checkerboard, CheckerSize=0.5,
                             AutoExposure=auto_exposure, Exposure=EXPOSURE[0],
                             CameraPosition=list(camera.GetPosition()),
                             CameraFocalPoint=list(camera.GetFocalPoint()),
                             CameraViewUp=list(camera.GetViewUp()),
                             CameraViewAngle=camera.GetViewAngle())
    g.UpdatePipeline()
    image = servermanager.Fetch(g, idx=1)
    color = vtk_to_numpy(image.GetPointData().GetArray("Color")).reshape(H, W, 3).astype(int)
    exposure = image.GetFieldData().GetArray("Exposure").GetValue(0)
    Delete(g)
    return color, exposure


# The exposure: the filter's automatic one for this view, then fixed in both.
EXPOSURE = [1.0]
EXPOSURE[0] = reference(1, 1)[1]
display.RefractiveAutoExposure = 0
display.RefractiveExposure = EXPOSURE[0]
display.RefractiveCheckerboard = 0
Render(view)
ref = reference(0, 0)[0]
check(ref.max() > 50, "a lit picture (brightest %d, exposure %.4g)" % (ref.max(), EXPOSURE[0]))
ok, how = view_pass_match(shot_pixels(screenshot("gui_representation_plain.png")), ref)
check(ok, "screenshot = the filter's own view pass at the view's camera (" + how + ")")
# The checkerboard's sharp edges cover about a quarter of this picture; at
# them the GL resampling moves values by up to a pixel, so only the 3 x 3
# range is asserted here.
display.RefractiveCheckerboard = 1
Render(view)
first = screenshot("gui_representation.png")
ok, how = view_pass_match(shot_pixels(first), reference(0, 1)[0], max_off=1.0)
check(ok, "with the checkerboard: within the filter's 3 x 3 ranges (" + how + ")")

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
