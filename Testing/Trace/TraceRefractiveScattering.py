# trace generated using paraview version 5.11.0
#import paraview
#paraview.compatibility.major = 5
#paraview.compatibility.minor = 11

#### import the simple module from the paraview
from paraview.simple import *
#### disable automatic camera reset on 'Show'
paraview.simple._DisableFirstRenderCameraReset()

# create a new 'Wavelet'
wavelet1 = Wavelet(registrationName='Wavelet1')

# Properties modified on wavelet1
wavelet1.WholeExtent = [-12, 12, -12, 12, -12, 12]

# create a new 'Calculator'
scattering = Calculator(registrationName='Scattering', Input=wavelet1)
scattering.Function = ''

# Properties modified on scattering
scattering.ResultArrayName = 'sigma_s'
scattering.Function = '0.04 * max(RTData - 140, 0)'

# create a new 'Calculator'
absorption = Calculator(registrationName='Absorption', Input=scattering)
absorption.Function = ''

# Properties modified on absorption
absorption.ResultArrayName = 'sigma_a'
absorption.Function = '0.1 * sigma_s'

# create a new 'Refractive Scattering'
refractiveScattering1 = RefractiveScattering(registrationName='RefractiveScattering1', Input=absorption,
    Environment=None,
    EnvironmentFile='')

# Properties modified on refractiveScattering1
refractiveScattering1.AutoLight = 0
refractiveScattering1.KeyLightType = 'Spot'
refractiveScattering1.LightPosition = [14.0, -18.0, 36.0]
refractiveScattering1.LightIntensity = 400.0
refractiveScattering1.LightConeAngle = 25.0
refractiveScattering1.AdditionalLights = [0.0, -30.0, 10.0, 20.0, 0.0, 0.0, 0.0, 0.3, 0.5, 1.0, 0.5, 90.0]
refractiveScattering1.RaysPerVoxel = 2.0
refractiveScattering1.RenderImage = 0
refractiveScattering1.GroundPlane = 1

# get active view
renderView1 = GetActiveViewOrCreate('RenderView')

# show data in view
refractiveScattering1Display = Show(refractiveScattering1, renderView1, 'UniformGridRepresentation')

# trace defaults for the display properties.
refractiveScattering1Display.Representation = 'Outline'
refractiveScattering1Display.ColorArrayName = ['POINTS', '']
refractiveScattering1Display.SelectTCoordArray = 'None'
refractiveScattering1Display.SelectNormalArray = 'None'
refractiveScattering1Display.SelectTangentArray = 'None'
refractiveScattering1Display.OSPRayScaleArray = 'sigma_a'
refractiveScattering1Display.OSPRayScaleFunction = 'PiecewiseFunction'
refractiveScattering1Display.SelectOrientationVectors = 'DirectIrradiance'
refractiveScattering1Display.ScaleFactor = 2.4000000000000004
refractiveScattering1Display.SelectScaleArray = 'sigma_a'
refractiveScattering1Display.GlyphType = 'Arrow'
refractiveScattering1Display.GlyphTableIndexArray = 'sigma_a'
refractiveScattering1Display.GaussianRadius = 0.12
refractiveScattering1Display.SetScaleArray = ['POINTS', 'sigma_a']
refractiveScattering1Display.ScaleTransferFunction = 'PiecewiseFunction'
refractiveScattering1Display.OpacityArray = ['POINTS', 'sigma_a']
refractiveScattering1Display.OpacityTransferFunction = 'PiecewiseFunction'
refractiveScattering1Display.DataAxesGrid = 'GridAxesRepresentation'
refractiveScattering1Display.PolarAxes = 'PolarAxesRepresentation'
refractiveScattering1Display.ScalarOpacityUnitDistance = 1.7320508075688772
refractiveScattering1Display.OpacityArrayName = ['POINTS', 'sigma_a']
refractiveScattering1Display.ColorArray2Name = ['POINTS', 'sigma_a']
refractiveScattering1Display.IsosurfaceValues = [0.284564208984375]
refractiveScattering1Display.SliceFunction = 'Plane'
refractiveScattering1Display.Slice = 12
refractiveScattering1Display.SelectInputVectors = ['POINTS', 'DirectIrradiance']
refractiveScattering1Display.WriteLog = ''

# init the 'PiecewiseFunction' selected for 'ScaleTransferFunction'
refractiveScattering1Display.ScaleTransferFunction.Points = [0.0, 0.0, 0.5, 0.0, 0.56912841796875, 1.0, 0.5, 0.0]

# init the 'PiecewiseFunction' selected for 'OpacityTransferFunction'
refractiveScattering1Display.OpacityTransferFunction.Points = [0.0, 0.0, 0.5, 0.0, 0.56912841796875, 1.0, 0.5, 0.0]

# change representation type
refractiveScattering1Display.SetRepresentationType('Refractive Scattering')

# Properties modified on refractiveScattering1Display
refractiveScattering1Display.RefractiveInteractiveImageScale = 0.5
refractiveScattering1Display.RefractiveCheckerboard = 1
refractiveScattering1Display.RefractiveCheckerSize = 4.0

# Properties modified on renderView1
renderView1.CameraPosition = [40.0, -80.0, 45.0]
renderView1.CameraFocalPoint = [0.0, 0.0, -4.0]
renderView1.CameraViewUp = [0.0, 0.0, 1.0]

# reset view to fit data
renderView1.ResetCamera(False)

#================================================================
# addendum: following script captures some of the application
# state to faithfully reproduce the visualization during playback
#================================================================

# get layout
layout1 = GetLayout()

#--------------------------------
# saving layout sizes for layouts

# layout/tab size in pixels
layout1.SetSize(844, 527)

#-----------------------------------
# saving camera placements for views

# current camera placement for renderView1
renderView1.CameraPosition = [53.899281358986514, -108.5291869168866, 78.36721109542255]
renderView1.CameraFocalPoint = [0.0, -0.7306241989135742, 12.340591430664062]
renderView1.CameraViewUp = [0.0, 0.0, 1.0]
renderView1.CameraParallelScale = 35.567780254002784

#--------------------------------------------
# uncomment the following to render all views
# RenderAllViews()
# alternatively, if you want to write images, you can use SaveScreenshot(...).