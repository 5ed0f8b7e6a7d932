"""pvpython test of the scene-input filters of the RefractiveScattering plugin.

Usage: pvpython --force-offscreen-rendering TestSceneInputs.py PLUGIN.so

Checks from Python that:
  * OpticalMaterial on ParaView's Wavelet maps RTData through its default
    transfer functions (normalised range) and through flat control-point
    lists set from Python (absolute scalars), to the exact piecewise-linear
    values, and leaves the Wavelet's data alone;
  * AssignMaterial + VoxelizeMaterials on a Sphere and a Superquadric torus
    give the expected occupied volume and material values, with the
    innermost material for nested objects;
  * the voxelized volume feeds RefractiveScattering, which lights it;
  * bad inputs (an open mesh, a 2D image) give an error and an empty output.
Exits non-zero on any failure.
"""

import math
import sys
import traceback

from paraview import servermanager
from paraview.simple import (Clip, Delete, ExtractSurface, LoadPlugin, Sphere, Superquadric,
                             Wavelet)

from vtkmodules.vtkCommonCore import vtkOutputWindow, vtkStringOutputWindow

if len(sys.argv) < 2:
    sys.__stdout__.write("usage: TestSceneInputs.py PLUGIN\n")
    sys.exit(2)

PASSED = []
FAILED = []
OUTPUT = vtkStringOutputWindow()
vtkOutputWindow.SetInstance(OUTPUT)


def say(text):
    sys.__stdout__.write(text + "\n")
    sys.__stdout__.flush()


# Defines AssignMaterial, OpticalMaterial, VoxelizeMaterials and
# RefractiveScattering in this namespace.
LoadPlugin(sys.argv[1], remote=False, ns=globals())


def check(name, condition, detail=""):
    (PASSED if condition else FAILED).append(name)
    say(("PASS: %s" if condition else "FAIL: %s") % name + ("" if condition else " " + detail))
    return condition


def run(proxy):
    start = len(OUTPUT.GetOutput() or "")
    proxy.UpdatePipeline()
    return servermanager.Fetch(proxy), (OUTPUT.GetOutput() or "")[start:]


def near(a, b, tol):
    return abs(a - b) <= tol


# ------------------------------------------------------------------ the tests
def test_optical_material_wavelet():
    wavelet = Wavelet()
    source, _ = run(wavelet)
    rt = source.GetPointData().GetArray("RTData")
    lo, hi = rt.GetRange()
    material = OpticalMaterial(Input=wavelet)
    for prop in ("Scalars", "Density", "UseScalarRange", "ExtinctionPoints", "AlbedoPoints",
                 "IndexPoints"):
        check("OpticalMaterial has property %s" % prop, prop in material.ListProperties())
    check("default ExtinctionPoints", list(material.ExtinctionPoints) == [0, 0, 1, 1],
          str(list(material.ExtinctionPoints)))
    out, errors = run(material)
    check("OpticalMaterial on Wavelet runs", out.GetNumberOfPoints() == 21 ** 3, errors)
    ss = out.GetPointData().GetArray("sigma_s")
    sa = out.GetPointData().GetArray("sigma_a")
    n = out.GetPointData().GetArray("n")
    worst = 0.0
    for i in range(0, out.GetNumberOfPoints(), 97):
        t = (rt.GetValue(i) - lo) / (hi - lo)
        worst = max(worst, abs(ss.GetComponent(i, 1) - 0.9 * t), abs(sa.GetComponent(i, 2) - 0.1 * t),
                    abs(n.GetValue(i) - 1.0))
    check("defaults: sigma_s = 0.9 t, sigma_a = 0.1 t, n = 1 (t the normalised RTData)",
          worst < 1e-5, "worst %g" % worst)
    check("the output keeps RTData", out.GetPointData().GetArray("RTData") is not None)

    # Absolute control points as flat lists from Python.
    material.UseScalarRange = 0
    material.Density = 0.5
    material.ExtinctionPoints = [100.0, 0.0, 200.0, 2.0]
    material.AlbedoPoints = [100.0, 1.0, 0.5, 0.0, 200.0, 0.0, 0.5, 1.0]
    material.IndexPoints = [100.0, 1.0, 200.0, 1.5]
    out, errors = run(material)
    ss = out.GetPointData().GetArray("sigma_s")
    sa = out.GetPointData().GetArray("sigma_a")
    n = out.GetPointData().GetArray("n")
    worst = 0.0
    for i in range(0, out.GetNumberOfPoints(), 53):
        v = rt.GetValue(i)
        t = min(max((v - 100.0) / 100.0, 0.0), 1.0)
        sigma_t = 0.5 * 2.0 * t
        albedo = (1.0 - t, 0.5, t)
        for c in range(3):
            worst = max(worst, abs(ss.GetComponent(i, c) - albedo[c] * sigma_t),
                        abs(sa.GetComponent(i, c) - (1.0 - albedo[c]) * sigma_t))
        worst = max(worst, abs(n.GetValue(i) - (1.0 + 0.5 * t)))
    check("absolute control points from Python: exact piecewise-linear values", worst < 1e-5,
          "worst %g, errors %s" % (worst, errors))
    # The extinction from ParaView's transfer-function editor (a PiecewiseFunction proxy).
    material.UseScalarRange = 1
    material.AlbedoPoints = [0.0, 0.8, 0.8, 0.8, 1.0, 0.8, 0.8, 0.8]
    material.UseExtinctionEditor = 1
    material.ExtinctionFunction.Points = [0.0, 0.0, 0.5, 0.0, 0.5, 1.0, 0.5, 0.0,
                                          1.0, 1.0, 0.5, 0.0]
    out, errors = run(material)
    ss = out.GetPointData().GetArray("sigma_s")
    worst = 0.0
    for i in range(0, out.GetNumberOfPoints(), 37):
        t = (rt.GetValue(i) - lo) / (hi - lo)
        worst = max(worst, abs(ss.GetComponent(i, 0) - 0.8 * 0.5 * min(2.0 * t, 1.0)))
    check("ExtinctionFunction (the editor's piecewise function) drives the extinction",
          worst < 1e-5, "worst %g, errors %s" % (worst, errors))
    source2, _ = run(wavelet)
    check("the Wavelet's output is not modified",
          source2.GetPointData().GetNumberOfArrays() == 1, "arrays: %d" %
          source2.GetPointData().GetNumberOfArrays())

    # A 2D image is an error with an empty output.
    flat = Wavelet(WholeExtent=[-10, 10, -10, 10, 0, 0])
    bad = OpticalMaterial(Input=flat)
    out, errors = run(bad)
    check("OpticalMaterial on a 2D image: error and empty output",
          out.GetNumberOfPoints() == 0 and "3D image" in errors, errors)
    for p in (bad, flat, material, wavelet):
        Delete(p)


def test_voxelize_nested():
    outer = AssignMaterial(Input=Sphere(Radius=0.5, ThetaResolution=96, PhiResolution=48))
    outer.Scattering = [1.0, 1.0, 1.0]
    outer.Absorption = [0.1, 0.2, 0.3]
    outer.RefractiveIndex = 1.2
    torus = Superquadric(Toroidal=1, Size=0.5, Thickness=0.25, ThetaResolution=96,
                         PhiResolution=48)
    inner = AssignMaterial(Input=torus)
    inner.Scattering = [4.0, 3.0, 2.0]
    inner.Absorption = [0.0, 0.5, 1.0]
    inner.RefractiveIndex = 1.5
    for prop in ("Scattering", "Absorption", "RefractiveIndex", "NoiseAmplitude", "NoiseScale",
                 "NoiseOctaves", "NoiseSeed", "UseTexture"):
        check("AssignMaterial has property %s" % prop, prop in inner.ListProperties())
    vox = VoxelizeMaterials(Input=[outer, inner])
    for prop in ("Dimensions", "Bounds", "Margin", "SamplesPerAxis", "Texture", "TextureArray"):
        check("VoxelizeMaterials has property %s" % prop, prop in vox.ListProperties())
    check("default Dimensions and Bounds", list(vox.Dimensions) == [64, 64, 64] and
          list(vox.Bounds) == [0, -1, 0, -1, 0, -1])
    vox.Dimensions = [40, 40, 40]
    out, errors = run(vox)
    check("VoxelizeMaterials runs on a sphere and a torus", out.GetNumberOfPoints() == 40 ** 3,
          errors)
    b = out.GetBounds()
    check("automatic bounds: the sphere's bounds plus 5%",
          near(b[1], 0.5 + 0.05, 0.01) and near(b[0], -0.55, 0.01), str(b))
    occ = out.GetPointData().GetArray("occupancy")
    sp = out.GetSpacing()
    dims = out.GetDimensions()
    volume = 0.0
    for k in range(dims[2]):
        wz = sp[2] * (0.5 if k in (0, dims[2] - 1) else 1.0)
        for j in range(dims[1]):
            wy = sp[1] * (0.5 if j in (0, dims[1] - 1) else 1.0)
            for i in range(dims[0]):
                wx = sp[0] * (0.5 if i in (0, dims[0] - 1) else 1.0)
                volume += occ.GetValue(i + dims[0] * (j + dims[1] * k)) * wx * wy * wz
    analytic = 4.0 / 3.0 * math.pi * 0.5 ** 3
    check("occupied volume = the sphere's volume within 1%",
          abs(volume - analytic) < 0.01 * analytic, "%g vs %g" % (volume, analytic))

    # The torus tube: the superquadric torus of Size 0.5 and Thickness 0.25
    # has its ring in the xz plane (vtkSuperquadricSource's axis is y) at radius
    # 0.5 / (1 + 0.25) = 0.4; probe on the ring and at the centre.
    def material_at(x, y, z):
        o = out.GetOrigin()
        idx = [int(round((p - o[a]) / sp[a])) for a, p in enumerate((x, y, z))]
        pid = idx[0] + dims[0] * (idx[1] + dims[1] * idx[2])
        return (out.GetPointData().GetArray("sigma_s").GetTuple3(pid),
                out.GetPointData().GetArray("n").GetValue(pid), occ.GetValue(pid))
    ring = max((material_at(r, 0.0, 0.0) for r in (0.38, 0.39, 0.40, 0.41, 0.42)),
               key=lambda m: m[0][0])
    centre = material_at(0.0, 0.0, 0.0)
    check("inside the torus: the torus's material (innermost)",
          near(ring[0][0], 4.0, 1e-4) and near(ring[1], 1.5, 1e-5), str(ring))
    check("at the centre (outer sphere only): the sphere's material",
          near(centre[0][0], 1.0, 1e-5) and near(centre[1], 1.2, 1e-5), str(centre))

    # Feed Refractive Scattering.
    light = RefractiveScattering(Input=vox)
    light.MultipleScattering = 0
    light.RaysPerVoxel = 1
    result, errors = run(light)
    irr = result.GetPointData().GetArray("Irradiance")
    fd = result.GetFieldData()
    absorbed = fd.GetArray("PowerAbsorbed") if fd else None
    check("RefractiveScattering lights the voxelized scene",
          irr is not None and irr.GetRange(0)[1] > 0.0 and absorbed is not None and
          absorbed.GetTuple3(0)[2] > 0.0, errors)
    for p in (light, vox, inner, outer, torus):
        Delete(p)


def test_open_mesh_rejected():
    sphere = Sphere(ThetaResolution=32, PhiResolution=16)
    clipped = Clip(Input=sphere)
    clipped.ClipType = "Plane"
    surface = ExtractSurface(Input=clipped)  # a hemisphere: open
    vox = VoxelizeMaterials(Input=[surface])
    vox.Dimensions = [16, 16, 16]
    out, errors = run(vox)
    check("an open mesh gives an error and an empty output",
          out.GetNumberOfPoints() == 0 and "not a closed surface" in errors, errors)
    for p in (vox, surface, clipped, sphere):
        Delete(p)


for test in (test_optical_material_wavelet, test_voxelize_nested, test_open_mesh_rejected):
    try:
        test()
    except Exception:  # report and go on with the next test
        FAILED.append(test.__name__)
        say("FAIL: %s raised\n%s" % (test.__name__, traceback.format_exc()))

say("%d passed, %d failed" % (len(PASSED), len(FAILED)))
if FAILED:
    say("failed: " + ", ".join(FAILED))
sys.exit(1 if FAILED else 0)
