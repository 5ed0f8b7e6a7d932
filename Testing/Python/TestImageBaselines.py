"""Image regression of the view pass: float radiance against committed baselines.

Usage: RS_EXAMPLE_SCENES_DIR=Examples/pvpython \
           pvpython TestImageBaselines.py PLUGIN.so BASELINE_DIR OUTPUT_DIR

RS_EXAMPLE_SCENES_DIR is the folder of rs_scenes.py (ctest sets it).

Renders three example scenes (Examples/pvpython/rs_scenes.py) small: a
translucent sphere, a sphere with a refracting (Luneburg) lens inside, and a
refracting sphere over a checkerboard floor with its caustic; 32^3 volumes,
96 x 96 images. Compared is the image's float `Radiance` array (the radiance
before the exposure maps it to colour: a fixed exposure), not the 8-bit
colour, which the automatic exposure rescales and so cannot show an error in
the overall brightness. Against BASELINE_DIR/NAME.radiance.vti:

* relative RMSE  sqrt(sum (a - b)^2 / sum b^2) over all pixels and channels;
* energy ratio   sum a / sum b.

The bounds come from the measured Monte Carlo noise: when the baselines are
recorded (RS_UPDATE_BASELINES=1), each scene is rendered again with random
seeds 1..K, and the relative RMSE and energy ratio of each against seed 0
are stored in the baseline's field data. A render on another device or with
other float rounding decorrelates the noise like a new seed, so the test
accepts

    RMSE   <= mean + 4 sd   of the seed-to-seed relative RMSE,
    |energy ratio - 1| <= 4 sd   of the seed-to-seed energy ratio,

with sd over the K seeds: the sample standard deviation of the RMSE (at
least a tenth of its mean, as K = 8 estimates it only roughly), and the root
mean square of the energy ratio's deviation from 1 (its expectation). On the device that recorded them the runs are deterministic
(seeded jitter, fixed-point accumulation) and both differences are 0.
Failing images are written to OUTPUT_DIR as PNG.
"""
import os
import sys

import numpy as np

from paraview.simple import Delete, LoadPlugin
from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy
from vtkmodules.vtkCommonCore import vtkDoubleArray
from vtkmodules.vtkCommonDataModel import vtkImageData
from vtkmodules.vtkIOXML import vtkXMLImageDataReader, vtkXMLImageDataWriter

plugin, baselines, outdir = sys.argv[1], sys.argv[2], sys.argv[3]
LoadPlugin(plugin, remote=False)
here = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.environ["RS_EXAMPLE_SCENES_DIR"])
sys.path.insert(0, here)
import rs_scenes  # noqa: E402

SEEDS = 8  # renders with seeds 1..SEEDS measure the noise when recording


def say(text):
    sys.__stdout__.write(text + "\n")
    sys.__stdout__.flush()


def render(name, seed):
    """The Radiance array (H x W x 3, float) of scene `name` with RandomSeed `seed`."""
    make, extra = rs_scenes.SCENES[name]
    f = rs_scenes.render(make(32), ImageSize=[96, 96], RandomSeed=seed, **extra)
    radiance = rs_scenes.radiance(f).astype(np.float64)
    if seed == 0:
        rs_scenes.write_png(f, os.path.join(outdir, name + ".png"))
    Delete(f)
    return radiance


def relative_rmse(a, b):
    return float(np.sqrt(np.sum((a - b) ** 2) / np.sum(b ** 2)))


def energy_ratio(a, b):
    return float(np.sum(a) / np.sum(b))


def write_baseline(path, radiance, noise):
    h, w, _ = radiance.shape
    image = vtkImageData()
    image.SetDimensions(w, h, 1)
    array = numpy_to_vtk(np.ascontiguousarray(radiance.reshape(-1, 3), dtype=np.float32), deep=1)
    array.SetName("Radiance")
    image.GetPointData().AddArray(array)
    for key, values in noise.items():
        a = vtkDoubleArray()
        a.SetName(key)
        for v in values:
            a.InsertNextValue(v)
        image.GetFieldData().AddArray(a)
    writer = vtkXMLImageDataWriter()
    writer.SetInputData(image)
    writer.SetDataModeToBinary()  # inline: ParaView 5.11 here misreads large appended data
    writer.SetCompressorTypeToZLib()
    writer.SetFileName(path)
    writer.Write()


def read_baseline(path):
    reader = vtkXMLImageDataReader()
    reader.SetFileName(path)
    reader.Update()
    image = reader.GetOutput()
    w, h, _ = image.GetDimensions()
    radiance = vtk_to_numpy(image.GetPointData().GetArray("Radiance")).reshape(h, w, 3)
    fd = image.GetFieldData()
    noise = {fd.GetArrayName(i): vtk_to_numpy(fd.GetArray(i)).astype(np.float64)
             for i in range(fd.GetNumberOfArrays())}
    return radiance.astype(np.float64), noise


update = os.environ.get("RS_UPDATE_BASELINES") == "1"
os.makedirs(outdir, exist_ok=True)
failed = []
for name in ("translucent_sphere", "sphere_with_lens", "caustics"):
    current = render(name, 0)
    baseline = os.path.join(baselines, name + ".radiance.vti")
    if update:
        others = [render(name, seed) for seed in range(1, SEEDS + 1)]
        noise = {"SeedRelativeRMSE": [relative_rmse(o, current) for o in others],
                 "SeedEnergyRatio": [energy_ratio(o, current) for o in others]}
        write_baseline(baseline, current, noise)
        say("updated baseline %s: seed-to-seed relative RMSE %s, energy ratio %s" %
            (baseline, np.round(noise["SeedRelativeRMSE"], 5), np.round(noise["SeedEnergyRatio"], 5)))
        continue
    if not os.path.exists(baseline):
        say("ERROR: no baseline %s" % baseline)
        failed.append(name)
        continue
    reference, noise = read_baseline(baseline)
    if reference.shape != current.shape or len(noise.get("SeedRelativeRMSE", [])) < 2:
        say("ERROR: baseline %s: shape %s (rendered %s) or no noise estimate" %
            (baseline, reference.shape, current.shape))
        failed.append(name)
        continue
    rmse, energy = relative_rmse(current, reference), energy_ratio(current, reference)
    r, e = noise["SeedRelativeRMSE"], noise["SeedEnergyRatio"] - 1.0
    rmse_bound = r.mean() + 4.0 * max(r.std(ddof=1), 0.1 * r.mean())
    energy_bound = 4.0 * np.sqrt(np.mean(e ** 2))
    ok = rmse <= rmse_bound and abs(energy - 1.0) <= energy_bound
    say("%s: relative RMSE %.5f (bound %.5f; seed-to-seed %.5f +- %.5f), energy ratio %.5f "
        "(bound 1 +- %.5f)%s" % (name, rmse, rmse_bound, r.mean(), r.std(ddof=1), energy,
                                 energy_bound, "" if ok else "  FAILED"))
    if not ok:
        failed.append(name)
say("image baselines: %s" % ("FAILED " + ", ".join(failed) if failed else "OK"))
sys.exit(1 if failed else 0)
