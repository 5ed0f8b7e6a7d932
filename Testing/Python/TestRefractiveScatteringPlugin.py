"""pvpython test of the RefractiveScattering ParaView plugin.

Usage: pvpython --force-offscreen-rendering TestRefractiveScatteringPlugin.py PLUGIN.so

Loads the plugin, runs the "RefractiveScattering" filter on a small material
volume with every property set from Python, checks the output arrays and field
data, checks that the array properties keep their default names (no fallback
to the active scalars), and checks that bad inputs give an error message and
an empty output. Exits non-zero on any failure.
"""

import math
import os
import shutil
import sys
import tempfile
import traceback

from paraview import servermanager
from paraview.simple import Delete, LoadPlugin, OpenDataFile

from vtkmodules.vtkCommonCore import vtkFloatArray, vtkOutputWindow, vtkStringOutputWindow
from vtkmodules.vtkCommonDataModel import vtkImageData
from vtkmodules.vtkIOXML import vtkXMLImageDataWriter

if len(sys.argv) < 2:
    sys.__stdout__.write("usage: TestRefractiveScatteringPlugin.py PLUGIN\n")
    sys.exit(2)

PLUGIN = sys.argv[1]
TMP = tempfile.mkdtemp(prefix="rs_plugin_test_")
PASSED = []
FAILED = []

# Capture VTK's error output to check the messages. pvpython routes Python's
# sys.stdout and sys.stderr through the VTK output window too, so this script
# reports through the original streams (say()).
OUTPUT = vtkStringOutputWindow()
vtkOutputWindow.SetInstance(OUTPUT)


def say(text):
    sys.__stdout__.write(text + "\n")
    sys.__stdout__.flush()


LoadPlugin(PLUGIN, remote=False, ns=globals())


# ---------------------------------------------------------------------- helpers
def check(name, condition, detail=""):
    if condition:
        PASSED.append(name)
        say("PASS: %s" % name)
    else:
        FAILED.append(name)
        say("FAIL: %s %s" % (name, detail))
    return condition


def make_array(name, comps, n, value):
    """A float array of n tuples; value(i, c) gives each component."""
    a = vtkFloatArray()
    a.SetName(name)
    a.SetNumberOfComponents(comps)
    a.SetNumberOfTuples(n)
    for i in range(n):
        for c in range(comps):
            a.SetComponent(i, c, value(i, c))
    return a


def write_volume(filename, dims=(16, 16, 16), spacing=0.1, arrays=None, active=None):
    """Write a material volume to a .vti (inline binary, not appended: the
    Debian ParaView 5.11 reader fails on large appended files)."""
    img = vtkImageData()
    img.SetDimensions(*dims)
    img.SetSpacing(spacing, spacing, spacing)
    img.SetOrigin(0.0, 0.0, 0.0)
    n = dims[0] * dims[1] * dims[2]
    for name, comps, value in arrays or []:
        img.GetPointData().AddArray(make_array(name, comps, n, value))
    if active:
        img.GetPointData().SetActiveScalars(active)
    path = os.path.join(TMP, filename)
    writer = vtkXMLImageDataWriter()
    writer.SetFileName(path)
    writer.SetInputData(img)
    writer.SetDataModeToBinary()
    if not writer.Write():
        raise RuntimeError("could not write " + path)
    return path


def index_value(dims):
    """n = 1.3 in a ball at the centre of the volume, 1 elsewhere."""
    def value(i, c):
        x = i % dims[0]
        y = (i // dims[0]) % dims[1]
        z = i // (dims[0] * dims[1])
        cx, cy, cz = [(d - 1) / 2.0 for d in dims]
        r2 = (x - cx) ** 2 + (y - cy) ** 2 + (z - cz) ** 2
        return 1.3 if r2 < (dims[0] / 4.0) ** 2 else 1.0
    return value


def good_arrays(dims=(16, 16, 16)):
    return [
        ("sigma_s", 3, lambda i, c: (0.5, 1.0, 1.5)[c]),
        ("sigma_a", 1, lambda i, c: 0.2),  # grey: 1 component is accepted
        ("n", 1, index_value(dims)),
    ]


def open_volume(path):
    reader = OpenDataFile(path)
    # Update so that the array domains know the input's arrays, as in the GUI.
    reader.UpdatePipeline()
    return reader


def array_max(array):
    m = -math.inf
    for c in range(array.GetNumberOfComponents()):
        m = max(m, array.GetRange(c)[1])
    return m


def run(filt):
    """Update, fetch the output and return (output, error text)."""
    start = len(OUTPUT.GetOutput() or "")  # the window cannot be cleared
    filt.UpdatePipeline()
    out = servermanager.Fetch(filt)
    return out, (OUTPUT.GetOutput() or "")[start:]


# ------------------------------------------------------------------ the tests
def test_plugin_loaded():
    check("proxy 'RefractiveScattering' in namespace", "RefractiveScattering" in globals())
    proxy = servermanager.ProxyManager().GetPrototypeProxy("filters", "RefractiveScattering")
    check("proxy definition registered", proxy is not None)


def test_defaults_and_no_fallback():
    """An input lacking sigma_s whose active scalars are another array: the
    property must stay "sigma_s" (NoDefault hint), the filter must report it."""
    path = write_volume("no_sigma_s.vti", arrays=[
        ("other", 3, lambda i, c: 1.0),
        ("sigma_a", 3, lambda i, c: 0.1),
    ], active="other")
    reader = open_volume(path)
    f = RefractiveScattering(Input=reader, RenderImage=0)
    available = list(f.GetProperty("Scattering").Available)
    check("array domain lists the input's arrays", "other" in available, str(available))
    check("Scattering keeps its default 'sigma_s'", f.Scattering == "sigma_s", repr(f.Scattering))
    check("Absorption default 'sigma_a'", f.Absorption == "sigma_a", repr(f.Absorption))
    check("RefractiveIndex keeps its default 'n'", f.RefractiveIndex == "n", repr(f.RefractiveIndex))
    check("RefractiveIndex offers 'None'",
          "None" in list(f.GetProperty("RefractiveIndex").Available))
    # The other defaults, as documented in the XML.
    expect = {
        "KeyLight": 1, "AutoLight": 1, "KeyLightType": "Directional",
        "LightPosition": [0.0, 0.0, 1.0], "LightFocalPoint": [0.0, 0.0, 0.0],
        "LightColor": [1.0, 1.0, 1.0], "LightIntensity": 1.0, "LightConeAngle": 30.0,
        "AdditionalLights": [], "RayHistoryLength": 16, "BlockSize": 4,
        "ConvergenceThreshold": 1e-3, "MaxIterations": 10000, "StepSize": 0.5,
        "MultipleScattering": 1, "Lattice": "Automatic", "Schedule": "Automatic",
        "StepsPerLaunch": 8,
        "GradientSmoothing": 0.0, "RaysPerVoxel": 4.0, "Device": "auto", "RandomSeed": 0,
        "MemoryBudget": 0.0,
    }
    for name, value in expect.items():
        got = getattr(f, name)  # the Python (label) names
        if isinstance(value, list):
            got = list(got)
        check("default %s = %r" % (name, value), got == value, "got %r" % (got,))
    out, err = run(f)
    check("missing sigma_s: error names the array", "'sigma_s'" in err and "not in the input" in err,
          repr(err))
    check("missing sigma_s: empty output",
          out.GetNumberOfPoints() == 0 or out.GetPointData().GetArray("Irradiance") is None)
    Delete(f)
    Delete(reader)


def test_all_properties():
    reader = open_volume(write_volume("good.vti", arrays=good_arrays()))
    f = RefractiveScattering(Input=reader, RenderImage=0)
    f.Scattering = "sigma_s"
    f.Absorption = "sigma_a"
    f.RefractiveIndex = "n"
    f.KeyLight = 1
    f.AutoLight = 0
    f.KeyLightType = "Spot"
    f.LightPosition = [0.75, 0.75, 5.0]
    f.LightFocalPoint = [0.75, 0.75, 0.75]
    f.LightColor = [1.0, 0.8, 0.6]
    f.LightIntensity = 2.0
    f.LightConeAngle = 20.0
    f.AdditionalLights = [
        0, 0.75, 0.75, -5.0, 0.75, 0.75, 0.75, 1.0, 1.0, 1.0, 0.5, 30.0,  # directional
        1, 4.0, 0.75, 0.75, 0.0, 0.0, 0.0, 0.2, 0.4, 1.0, 3.0, 30.0,  # point
    ]
    f.RaysPerVoxel = 2.0
    f.RayHistoryLength = 8
    f.StepSize = 0.5
    f.GradientSmoothing = 1.0
    f.MultipleScattering = 1
    f.Lattice = "Global"
    f.Schedule = "Sequential"
    f.StepsPerLaunch = 4
    f.BlockSize = 4
    f.ConvergenceThreshold = 1e-3
    f.MaxIterations = 100000
    f.Device = "auto"
    f.RandomSeed = 7
    # The type's XML name is Positional (the light widget's), in the widget's
    # order: 0 Directional, 1 Spot, 2 Point; Python names it by its label.
    check("KeyLightType enumeration", f.KeyLightType == "Spot" and
          f.GetProperty("Positional").SMProperty.GetElement(0) == 1)
    check("AdditionalLights holds 2 rows of 12", len(f.AdditionalLights) == 24)

    out, err = run(f)
    check("good input: no error", "ERR" not in err and "Error" not in err, repr(err))
    check("good input: output has the input's points", out.GetNumberOfPoints() == 16 ** 3,
          str(out.GetNumberOfPoints()))
    for name in ("Irradiance", "DirectIrradiance", "ScatteredIrradiance"):
        a = out.GetPointData().GetArray(name)
        if not check("array %s exists" % name, a is not None):
            continue
        check("array %s has 3 components" % name, a.GetNumberOfComponents() == 3)
        check("array %s has a positive max" % name, array_max(a) > 0.0, str(array_max(a)))
    check("input arrays passed", out.GetPointData().GetArray("sigma_s") is not None)
    converged = out.GetFieldData().GetArray("LatticeConverged")
    check("lattice converged", converged is not None and converged.GetValue(0) == 1.0)
    power = out.GetFieldData().GetArray("PowerEntered")
    if check("field data PowerEntered exists", power is not None):
        check("PowerEntered > 0", array_max(power) > 0.0, str(array_max(power)))
    # The scene for the representation is one record; the Lights table is
    # an informational copy of the lights used.
    fd = out.GetFieldData()
    record = fd.GetAbstractArray("RefractiveScatteringScene")
    check("the scene record is in the field data",
          record is not None and record.GetNumberOfTuples() > 0)
    lights = fd.GetArray("Lights")
    check("the Lights table has 12 numbers per light",
          lights is not None and lights.GetNumberOfComponents() == 12 and
          lights.GetNumberOfTuples() >= 1)
    check("no loose copies of the record's other fields",
          all(fd.GetAbstractArray(n) is None
              for n in ("GroundPlaneMap", "GroundPlaneIrradiance", "MaterialArrays", "StepSize",
                        "GradientSmoothing")))

    # Removing the additional lights clears them on the VTK side too.
    f.AdditionalLights = []
    f.KeyLight = 0
    out, err = run(f)
    check("cleared AdditionalLights and KeyLight off: 'no lights' error", "no lights" in err,
          repr(err))
    Delete(f)

    # Defaults only, and RefractiveIndex "None" (then n = 1).
    f = RefractiveScattering(Input=reader, RenderImage=0)
    f.RefractiveIndex = "None"
    out, err = run(f)
    a = out.GetPointData().GetArray("Irradiance")
    check("defaults with RefractiveIndex 'None': Irradiance > 0",
          a is not None and array_max(a) > 0.0, repr(err))
    Delete(f)
    Delete(reader)


def bad_case(label, arrays, expected, dims=(16, 16, 16), setup=None):
    reader = open_volume(write_volume(label.replace(" ", "_") + ".vti", dims=dims, arrays=arrays))
    f = RefractiveScattering(Input=reader, RenderImage=0)
    if setup:
        setup(f)
    out, err = run(f)
    check("%s: error mentions %r" % (label, expected), expected in err, repr(err))
    check("%s: empty output" % label,
          out.GetNumberOfPoints() == 0 or out.GetPointData().GetArray("Irradiance") is None,
          "%d points" % out.GetNumberOfPoints())
    Delete(f)
    Delete(reader)


def test_bad_inputs():
    good = dict((a[0], a) for a in good_arrays())

    bad_case("renamed sigma_s", [("sigma_s_renamed",) + good["sigma_s"][1:], good["sigma_a"]],
             "'sigma_s'")
    bad_case("sigma_a with 2 components",
             [good["sigma_s"], ("sigma_a", 2, lambda i, c: 0.1)], "components")
    bad_case("negative sigma_s",
             [("sigma_s", 3, lambda i, c: -1.0 if i == 100 else 0.5), good["sigma_a"]],
             "non-negative")
    bad_case("NaN in sigma_a",
             [good["sigma_s"], ("sigma_a", 1, lambda i, c: float("nan") if i == 5 else 0.1)],
             "finite")
    bad_case("n below 1",
             [good["sigma_s"], good["sigma_a"], ("n", 1, lambda i, c: 0.5 if i == 7 else 1.0)],
             "refractive index")
    bad_case("2D image", [
        ("sigma_s", 3, lambda i, c: 0.5), ("sigma_a", 3, lambda i, c: 0.1)],
        "3D", dims=(16, 16, 1))

    def no_lights(f):
        f.KeyLight = 0
        f.AdditionalLights = []
    bad_case("zero lights", [good["sigma_s"], good["sigma_a"]], "no lights", setup=no_lights)

    def zero_intensity(f):
        f.LightIntensity = 0.0
    bad_case("zero intensity", [good["sigma_s"], good["sigma_a"]], "no power",
             setup=zero_intensity)


# ----------------------------------------------------------------------- main
for test in (test_plugin_loaded, test_defaults_and_no_fallback, test_all_properties,
             test_bad_inputs):
    try:
        test()
    except Exception:
        FAILED.append(test.__name__ + " (exception)")
        say("FAIL: %s raised:" % test.__name__)
        traceback.print_exc(file=sys.__stdout__)

shutil.rmtree(TMP, ignore_errors=True)
say("%d passed, %d failed" % (len(PASSED), len(FAILED)))
for name in FAILED:
    say("  failed: %s" % name)
sys.exit(1 if FAILED else 0)
