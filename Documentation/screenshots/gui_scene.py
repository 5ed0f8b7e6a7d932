"""paraview --script for the README's GUI screenshots (see make_screenshots.sh):
the sphere holding a Luneburg lens (Examples/pvpython/rs_scenes.py) made by a
Programmable Source, Refractive Scattering applied with a ground plane and
Auto Light off, so that the key light's interactive widget is in the panel
and in the view, shown with the "Refractive Scattering" representation."""
import os

from paraview.simple import (GetActiveViewOrCreate, LoadPlugin, ProgrammableSource, Render,
                             SetActiveSource, Show)

LoadPlugin(os.environ["RS_PLUGIN"], remote=False, ns=globals())
source = ProgrammableSource(registrationName="LuneburgLensInSphere")
source.OutputDataSetType = "vtkImageData"
source.ScriptRequestInformation = """
from paraview import util
from vtkmodules.vtkCommonDataModel import vtkDataObject
util.SetOutputWholeExtent(self, [0, 47, 0, 47, 0, 47])
self.GetOutputInformation(0).Set(vtkDataObject.SPACING(), 2.0 / 47, 2.0 / 47, 2.0 / 47)
self.GetOutputInformation(0).Set(vtkDataObject.ORIGIN(), -1.0, -1.0, -1.0)
"""
source.Script = """
import sys
sys.path.insert(0, %r)
import rs_scenes
self.GetOutput().ShallowCopy(rs_scenes.sphere_with_lens(48))
""" % os.path.join(os.environ["RS_SOURCE_DIR"], "Examples", "pvpython")
light = RefractiveScattering(registrationName="RefractiveScattering1", Input=source)
light.RenderImage = 0
light.GroundPlane = 1
light.RaysPerVoxel = 2
light.AutoLight = 0
light.KeyLightType = "Spot"
light.LightPosition = [1.2, -1.6, 3.2]
light.LightFocalPoint = [0.0, 0.0, 0.0]
light.LightConeAngle = 28.0
light.LightIntensity = 6.0
view = GetActiveViewOrCreate("RenderView")
display = Show(light, view)
display.SetRepresentationType(os.environ.get("RS_REPRESENTATION", "Refractive Scattering"))
display.RefractiveCheckerboard = 1
display.RefractiveCheckerSize = 0.5
view.CameraPosition = [3.4, -8.4, 4.6]
view.CameraFocalPoint = [0.0, 0.0, 0.4]
view.CameraViewUp = [0.0, 0.0, 1.0]
SetActiveSource(light)
Render(view)
