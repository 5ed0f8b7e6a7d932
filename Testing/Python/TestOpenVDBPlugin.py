"""pvpython test of the OpenVDB reader and writer in the plugin.

Usage: pvpython TestOpenVDBPlugin.py PLUGIN.so INPUT.vdb TEMPDIR

INPUT.vdb is a file the C++ tests wrote (a fog sphere with a "density" grid).
Checks that OpenDataFile picks the plugin's reader by the .vdb extension,
that its grid list and material properties work, that SaveData('x.vdb', ...)
picks the plugin's writer, and that the written file reads back with the same
arrays and values. Exits non-zero on failure and prints OPENVDB-PLUGIN-OK.
"""
import os
import sys

from paraview.simple import *

plugin, source_file, temp_dir = sys.argv[1:4]
LoadPlugin(plugin, remote=False, ns=globals())

failures = []


def check(ok, what):
    if not ok:
        failures.append(what)
        print("FAILED: " + what, flush=True)


reader = OpenDataFile(source_file)
check(reader is not None and reader.GetXMLName() == "OpenVDBReader",
      "OpenDataFile did not pick OpenVDBReader")
check(list(reader.Grids) == ["density"], "grid list %s" % list(reader.Grids))
reader.ExtinctionScale = 10.0
reader.Albedo = [0.5, 0.6, 0.7]
reader.RefractiveIndex = 1.2
reader.UpdatePipeline()
data = servermanager.Fetch(reader)
pd = data.GetPointData()
names = [pd.GetArrayName(i) for i in range(pd.GetNumberOfArrays())]
check(names == ["density", "sigma_s", "sigma_a", "n"], "arrays %s" % names)
check(data.GetNumberOfPoints() > 1000, "points %d" % data.GetNumberOfPoints())
density, sigma_s = pd.GetArray("density"), pd.GetArray("sigma_s")
worst = 0.0
for p in range(0, data.GetNumberOfPoints(), 97):
    d = max(density.GetValue(p), 0.0)
    worst = max(worst, abs(sigma_s.GetComponent(p, 1) - 0.6 * 10.0 * d))
check(worst < 1e-5, "sigma_s mapping off by %g" % worst)

out = os.path.join(temp_dir, "plugin-roundtrip.vdb")
if os.path.exists(out):
    os.remove(out)
SaveData(out, proxy=reader)
check(os.path.exists(out), "SaveData wrote no file")
back = OpenDataFile(out)
check(back is not None and back.GetXMLName() == "OpenVDBReader", "written file not picked")
check(sorted(back.Grids) == sorted(names), "written grids %s" % list(back.Grids))
back.UpdatePipeline()
data2 = servermanager.Fetch(back)
check(data2.GetNumberOfPoints() > 0, "round trip empty")
# Compare every array at equal world positions (the round trip keeps them).
for name in names:
    a, b = pd.GetArray(name), data2.GetPointData().GetArray(name)
    if b is None:
        check(False, "array %s missing after the round trip" % name)
        continue
    err = 0.0
    for p in range(0, data.GetNumberOfPoints(), 53):
        x = data.GetPoint(p)
        q = data2.FindPoint(x)
        if q < 0:
            # Outside the written active region: zero there.
            err = max(err, max(abs(a.GetComponent(p, c)) for c in range(a.GetNumberOfComponents())))
            continue
        for c in range(a.GetNumberOfComponents()):
            err = max(err, abs(a.GetComponent(p, c) - b.GetComponent(q, c)))
    check(err < 1e-6, "round trip of %s off by %g" % (name, err))

print("OpenVDB plugin: %d points, arrays %s, round trip through %s" %
      (data.GetNumberOfPoints(), names, out), flush=True)
if failures:
    sys.exit(1)
print("OPENVDB-PLUGIN-OK", flush=True)
