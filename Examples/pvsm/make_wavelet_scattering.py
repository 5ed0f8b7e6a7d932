"""Writes Examples/pvsm/wavelet_scattering.pvsm (pvpython, under xvfb-run).

    xvfb-run -a pvpython Examples/pvsm/make_wavelet_scattering.py PLUGIN.so [OUT.pvsm]

A state that needs no data file: a Wavelet turned into a material by two
Calculators (sigma_s = 0.04 max(RTData - 140, 0), sigma_a = 0.1 sigma_s),
Refractive Scattering with a ground plane and a second, bluish light, shown
with the "Refractive Scattering" representation over a checkerboard. Load it
in the GUI (File > Load State, after loading the plugin) or in pvpython
(LoadPlugin(...); LoadState(...)).
"""
import os
import sys

from paraview.simple import (Calculator, GetActiveViewOrCreate, LoadPlugin, Render, SaveState,
                             Show, Wavelet)

LoadPlugin(sys.argv[1], remote=False, ns=globals())
out = sys.argv[2] if len(sys.argv) > 2 else os.path.join(os.path.dirname(__file__),
                                                         "wavelet_scattering.pvsm")
wavelet = Wavelet(registrationName="Wavelet1", WholeExtent=[-12, 12, -12, 12, -12, 12])
scattering = Calculator(registrationName="Scattering", Input=wavelet, ResultArrayName="sigma_s",
                        Function="0.04 * max(RTData - 140, 0)")
absorption = Calculator(registrationName="Absorption", Input=scattering,
                        ResultArrayName="sigma_a", Function="0.1 * sigma_s")
light = RefractiveScattering(registrationName="RefractiveScattering1", Input=absorption,
                             RenderImage=0, RaysPerVoxel=2.0, GroundPlane=1,
                             AdditionalLights=[0, -30.0, 10.0, 20.0, 0, 0, 0, 0.3, 0.5, 1.0, 0.5,
                                               90.0])
view = GetActiveViewOrCreate("RenderView")
view.ViewSize = [320, 240]
view.OrientationAxesVisibility = 0
display = Show(light, view)
display.SetRepresentationType("Refractive Scattering")
display.RefractiveCheckerboard = 1
display.RefractiveCheckerSize = 4.0
view.CameraPosition = [40.0, -80.0, 45.0]
view.CameraFocalPoint = [0.0, 0.0, -4.0]
view.CameraViewUp = [0.0, 0.0, 1.0]
view.CameraViewAngle = 30.0
Render(view)
SaveState(out)
print("wrote %s" % out)
