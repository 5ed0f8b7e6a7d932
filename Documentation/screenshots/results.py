"""Renders Documentation/images/representation.png with the render-view
representation (pvpython under xvfb-run):

    xvfb-run -a pvpython Documentation/screenshots/results.py PLUGIN.so

The refracting sphere (n = 1.5) of Examples/pvpython/rs_scenes.py (48^3) over
a checkerboard, lit by a spot light from above: its shadow and the caustic it
focuses, as the render view shows them (480 x 300, 2 samples per pixel)."""
import os
import sys

from paraview.simple import CreateView, LoadPlugin, Render, SaveScreenshot, Show

LoadPlugin(sys.argv[1], remote=False, ns=globals())
root = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..")
sys.path.insert(0, os.path.join(root, "Examples", "pvpython"))
import rs_scenes  # noqa: E402

material = rs_scenes.producer(rs_scenes.refracting_sphere(48))
light = RefractiveScattering(Input=material, RenderImage=0, GroundPlane=1, RaysPerVoxel=16,
                             AutoLight=0, KeyLightType="Spot", LightPosition=[0.4, -0.5, 4.0],
                             LightFocalPoint=[0.0, 0.0, 0.0], LightConeAngle=14.0,
                             LightIntensity=30.0)
view = CreateView("RenderView")
view.ViewSize = [480, 300]
view.OrientationAxesVisibility = 0
display = Show(light, view)
display.RefractiveCheckerboard = 1
display.RefractiveCheckerSize = 0.4
display.RefractiveSamplesPerPixel = 2
view.CameraPosition = [1.6, -4.6, 2.6]
view.CameraFocalPoint = [0.0, 0.0, -0.7]
view.CameraViewUp = [0.0, 0.0, 1.0]
view.CameraViewAngle = 30.0
Render(view)
out = os.path.join(root, "Documentation", "images", "representation.png")
SaveScreenshot(out, view, ImageResolution=[480, 300])
print("wrote %s" % out)
