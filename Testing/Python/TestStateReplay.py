"""Loads the example state Examples/pvsm/wavelet_scattering.pvsm in pvpython.

    xvfb-run -a pvpython TestStateReplay.py PLUGIN.so STATE.pvsm BASELINE_DIR OUTPUT_DIR

After LoadPlugin, LoadState rebuilds the pipeline (Wavelet, two Calculators
making sigma_s and sigma_a, Refractive Scattering with a ground plane and two
lights) and the render view with the "Refractive Scattering" representation.
Checks: the filter's settings came back from the state (ground plane, the
additional light, the representation and its checkerboard); its port 0 has
a non-zero Irradiance computed from the Calculators' arrays (the material
is where RTData > 140); a 240 x 180 screenshot of the view matches
BASELINE_DIR/state_wavelet.png by vtkImageDifference (per-pixel threshold
16, thresholded error <= 1, as TestImageBaselines.py). RS_UPDATE_BASELINES=1
rewrites the baseline. Prints "state replay: OK".
"""
import os
import sys

from paraview.simple import (FindSource, GetActiveView, GetDisplayProperties, LoadPlugin, LoadState,
                             Render, SaveScreenshot, servermanager)

LoadPlugin(sys.argv[1], remote=False)
state, baselines, outdir = sys.argv[2:5]
os.makedirs(outdir, exist_ok=True)
LoadState(state)

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from rs_image_compare import screenshot_error  # noqa: E402

failures = []


def check(ok, what):
    print(("ok     " if ok else "FAILED ") + what)
    if not ok:
        failures.append(what)


f = FindSource("RefractiveScattering1")
check(f is not None, "the state has RefractiveScattering1")
check(f.GroundPlane == 1 and len(f.AdditionalLights) == 12 and f.KeyLight == 1,
      "filter settings from the state")
out = servermanager.Fetch(f)
phi = out.GetPointData().GetArray("Irradiance")
check(phi is not None and phi.GetRange(-1)[1] > 0.0, "port 0 has a non-zero Irradiance")
check(out.GetPointData().GetArray("sigma_s") is not None, "the Calculators' material arrays")
view = GetActiveView()
display = GetDisplayProperties(f, view)
check(display.Representation == "Refractive Scattering" and display.RefractiveCheckerboard == 1,
      "representation from the state: %s" % display.Representation)
Render(view)
shot = os.path.join(outdir, "state_wavelet.png")
SaveScreenshot(shot, view, ImageResolution=[240, 180])
error = screenshot_error(shot, os.path.join(baselines, "state_wavelet.png"))
check(error <= 1.0, "screenshot against the baseline: thresholded error %.4f" % error)

if failures:
    print("FAILED: %d checks" % len(failures))
    sys.exit(1)
print("state replay: OK")
