"""pvpython test of the lattice's extrapolated tail on a heterogeneous medium.

Usage: pvpython --force-offscreen-rendering TestLatticeExtrapolation.py PLUGIN.so

The benchmark's noise cloud (rs_scenes.noise_cloud: AssignMaterial's noise on
a sphere, VoxelizeMaterials at 24^3 and 32^3, albedo 0.98, rough surface and
holes) under a spot light, without diffuse bounces: the scattered irradiance
of the default run
(LatticeExtrapolation on, ConvergenceThreshold 1e-3) must lie within 1e-3
(relative L2) of the plain iteration run to 1e-6. Here the debts of the
vacuum faces' negative reflections make the lattice's content fall below the
fitted tail's loss: a tail scaled to that content stopped 7e-3 off; the
energy check must refuse it (or the tail must be right). Exits non-zero on
failure.
"""

import os
import sys

import numpy as np
from paraview.simple import Delete, LoadPlugin
from paraview import servermanager
from vtkmodules.util.numpy_support import vtk_to_numpy

if len(sys.argv) < 2:
    sys.stdout.write("usage: TestLatticeExtrapolation.py PLUGIN\n")
    sys.exit(2)
LoadPlugin(sys.argv[1], remote=False, ns=globals())
here = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(here, "..", "..", "Examples", "pvpython"))
import rs_scenes  # noqa: E402

FAILED = []


def run(source, extrapolate, threshold):
    f = RefractiveScattering(Input=source)
    f.AutoLight = 0
    f.KeyLightType = "Spot"
    f.LightConeAngle = 25.0
    f.LightPosition = [0.8, 1.0, 3.0]
    f.LightFocalPoint = [0.0, 0.0, 0.0]
    f.RenderImage = 0
    f.DiffuseBounces = 0
    f.LatticeExtrapolation = extrapolate
    f.ConvergenceThreshold = threshold
    f.MaxIterations = 1000000
    f.UpdatePipeline()
    out = servermanager.Fetch(f)
    fd = out.GetFieldData()
    result = (vtk_to_numpy(out.GetPointData().GetArray("ScatteredIrradiance")).astype(np.float64),
              fd.GetArray("LatticeIterations").GetTuple1(0),
              fd.GetArray("LatticeExtrapolated").GetTuple1(0),
              fd.GetArray("LatticeErrorEstimate").GetTuple1(0))
    Delete(f)
    return result


for n in (24, 32):
    source = rs_scenes.noise_cloud(n, globals())
    truth = run(source, 0, 1e-6)
    fast = run(source, 1, 1e-3)
    error = np.linalg.norm(fast[0] - truth[0]) / np.linalg.norm(truth[0])
    ok = error < 1e-3
    print("%s cloud %d^3: relative L2 against the plain 1e-6 run %.2e (< 1e-3); %d steps "
          "(plain 1e-6: %d), extrapolated %d, estimate %.2e" %
          ("ok   " if ok else "ERROR:", n, error, fast[1], truth[1], fast[2], fast[3]))
    if not ok:
        FAILED.append(n)

print("lattice extrapolation: %s" % ("FAILED" if FAILED else "OK"))
sys.exit(1 if FAILED else 0)
