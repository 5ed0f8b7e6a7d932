"""paraview --script that records the committed trace TraceRefractiveScattering.py.

Run in the real GUI (under Xvfb), with the trace started as the GUI's
Tools > Start Trace does (vtkSMTrace, properties modified from their
defaults only):

    RS_PLUGIN=.../RefractiveScattering.so RS_TRACE=out.py \\
      xvfb-run -a paraview --script=Testing/Trace/RecordTrace.py --exit

Property edits go through smtrace.PropertiesModified, the trace item the
GUI's Apply uses, so the trace reads as one recorded from the panel. It
builds a material volume from a Wavelet with two Calculators (no file
needed): sigma_s = 0.04 max(RTData - 140, 0) and sigma_a = 0.1 sigma_s
(grey, per world unit), applies Refractive Scattering with a spot key light
placed by hand, a ground plane and an additional directional light, shows
port 0 with the "Refractive Scattering" representation and sets its
properties, then writes the trace to RS_TRACE.
"""
import os

from paraview import smtrace
from paraview.simple import (Calculator, GetActiveViewOrCreate, LoadPlugin, Render, Show,
                             Wavelet)

LoadPlugin(os.environ["RS_PLUGIN"], remote=False, ns=globals())
config = smtrace.start_trace()
config.SetPropertiesToTraceOnCreate(config.RECORD_MODIFIED_PROPERTIES)
config.SetFullyTraceSupplementalProxies(False)



def apply(proxy, **properties):
    """Edits properties as the Properties panel's Apply does: inside the trace
    item the GUI uses for it (smtrace.PropertiesModified)."""
    item = smtrace.PropertiesModified(proxy)
    for name, value in properties.items():
        setattr(proxy, name, value)
    item.finalize()


wavelet = Wavelet(registrationName="Wavelet1")
apply(wavelet, WholeExtent=[-12, 12, -12, 12, -12, 12])
scattering = Calculator(registrationName="Scattering", Input=wavelet)
apply(scattering, ResultArrayName="sigma_s", Function="0.04 * max(RTData - 140, 0)")
absorption = Calculator(registrationName="Absorption", Input=scattering)
apply(absorption, ResultArrayName="sigma_a", Function="0.1 * sigma_s")
light = RefractiveScattering(registrationName="RefractiveScattering1", Input=absorption)
apply(light, RenderImage=0, RaysPerVoxel=2.0, AutoLight=0, KeyLightType="Spot",
      LightPosition=[14.0, -18.0, 36.0], LightFocalPoint=[0.0, 0.0, 0.0], LightConeAngle=25.0,
      LightIntensity=400.0, GroundPlane=1,
      AdditionalLights=[0, -30.0, 10.0, 20.0, 0, 0, 0, 0.3, 0.5, 1.0, 0.5, 90.0])
view = GetActiveViewOrCreate("RenderView")
display = Show(light, view)
display.SetRepresentationType("Refractive Scattering")
apply(display, RefractiveCheckerboard=1, RefractiveCheckerSize=4.0,
      RefractiveInteractiveImageScale=0.5)
apply(view, CameraPosition=[40.0, -80.0, 45.0], CameraFocalPoint=[0.0, 0.0, -4.0],
      CameraViewUp=[0.0, 0.0, 1.0], CameraViewAngle=30.0)
Render(view)

trace = smtrace.stop_trace()
with open(os.environ["RS_TRACE"], "w") as f:
    f.write(trace)
print("TRACE-RECORDED %d lines" % trace.count("\n"))
