"""The benchmark of the Refractive Scattering plugin, through pvpython (prints numbers).

    pvpython run_benchmarks.py --plugin PLUGIN.so --out DIR [--label NAME] [--quick]
                               [--sections lattice,light,camera,view]

Runs the scenes of Documentation/performance.md through the filter and the
render view with the default settings (only what a scene needs is set) and
writes DIR/<label>-<sections>.json: one record per case, with the seconds measured, the
filter's own timings from its field data and, per case, the outputs saved as
DIR/<label>/<case>.npy, so that scripts/run-benchmarks.sh can compare two
builds (the ratios and output differences) with compare_benchmarks.py.

Sections:
  lattice  the lattice on a dense sphere (mean free path 2 voxels at 128^3):
           each mode and block size at albedo 0.95 on 128^3 (site-steps/s over
           64 steps, Sequential schedule so that the lattice runs alone), then
           steps and time to converge with the default mode at albedo 0.5 /
           0.9 / 0.99 / 0.999
           (threshold 1e-3) and the error against a run converged to 1e-6
           (DiffuseBounces 0: the lattice's own convergence), on
           --sweep-n^3 (default 64: at 128^3 the 1e-6 runs alone take longer
           than the benchmark's 10 minutes today);
  light    the light pass after a light change (the key light moved by 2
           degrees), 64^3 and 128^3: translucent sphere (albedo 0.95, n = 1),
           the sphere holding a Luneburg lens, a noise cloud under a spot light;
  camera   a camera-only frame (the camera moved, the irradiance reused) at
           256^2, 512^2, 800x600 and 1024^2 on the same scenes;
  view     the render view (needs an X server, e.g. xvfb-run): a still
           800x600 frame, an interactive frame (Interactive Image Scale
           0.25) and a still frame after an exposure change alone, of the
           128^3 sphere through the Refractive Scattering representation.
--quick runs every section at 32^3 and small images (a smoke run for CI).
"""
import argparse
import json
import math
import os
import sys
import time

import numpy as np

here = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(here, "..", "..", "Examples", "pvpython"))

import paraview.simple as simple  # noqa: E402
from paraview import servermanager  # noqa: E402
from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy  # noqa: E402
from vtkmodules.vtkCommonDataModel import vtkImageData  # noqa: E402

import rs_scenes  # noqa: E402

args = argparse.ArgumentParser()
args.add_argument("--plugin", required=True)
args.add_argument("--out", required=True)
args.add_argument("--label", default="current")
args.add_argument("--quick", action="store_true")
args.add_argument("--full", action="store_true",
                  help="the light and camera sections on all three scenes at 128^3 too")
args.add_argument("--check", action="store_true",
                  help="assert that each case measured what it names (the smoke test)")
args.add_argument("--no-reference", action="store_true",
                  help="no 1e-6 reference runs in the albedo sweep")
args.add_argument("--sections", default="lattice,light,camera,view")
args.add_argument("--sweep-n", type=int, default=64,
                  help="grid of the albedo sweep (the rates are measured at 128^3)")
opts = args.parse_args()
sections = set(opts.sections.split(","))
simple.LoadPlugin(opts.plugin, remote=False, ns=globals())
os.makedirs(os.path.join(opts.out, opts.label), exist_ok=True)

SIZES = [32] if opts.quick else [64, 128]
SCENES = ("sphere", "lens", "cloud")


def scenes_at(N):
    """The scenes of the light and camera sections at N^3: at 128^3 only the
    sphere unless --full (the lens and the cloud at 128^3 alone take longer
    than the benchmark's 10 minutes with the code before the performance work)."""
    return SCENES if (N < 128 or opts.full) else SCENES[:1]
LATTICE_N = 32 if opts.quick else 128
SWEEP_N = 32 if opts.quick else opts.sweep_n
RATE_STEPS = 64  # steps of the rate runs (a rate needs no convergence)
IMAGES = [(64, 64), (96, 72)] if opts.quick else [(256, 256), (512, 512), (800, 600), (1024, 1024)]
ALBEDOS = [0.5, 0.9, 0.99, 0.999]
records = []


def log(*a):
    print(*a, flush=True)


# --- scenes -------------------------------------------------------------------

def dense_sphere(N, albedo):
    """A sphere of radius 0.8 in [-1, 1]^3, sigma_t = 0.5 per voxel at 128^3 (mean free path 2)."""
    x, y, z, ss, sa, n = rs_scenes._empty(N)
    inside = x * x + y * y + z * z <= 0.8 ** 2
    sigma_t = 0.5 / (2.0 / 127.0)
    ss[inside] = albedo * sigma_t
    sa[inside] = (1.0 - albedo) * sigma_t
    return rs_scenes._volume(N, ss, sa, n)


def medium_sites(image):
    ss = vtk_to_numpy(image.GetPointData().GetArray("sigma_s"))
    sa = vtk_to_numpy(image.GetPointData().GetArray("sigma_a"))
    return int(np.count_nonzero((ss + sa).max(axis=1) > 0.0))


def scene_input(name, N):
    """(pipeline source, key light properties) of a benchmark scene."""
    sun = dict(AutoLight=0, LightPosition=[0.6, 0.8, 3.0], LightFocalPoint=[0.0, 0.0, 0.0])
    if name == "sphere":
        return rs_scenes.producer(dense_sphere(N, 0.95)), sun
    if name == "lens":
        return rs_scenes.producer(rs_scenes.sphere_with_lens(N)), sun
    volume = rs_scenes.noise_cloud(N, globals())
    spot = dict(AutoLight=0, KeyLightType="Spot", LightConeAngle=25.0, LightPosition=[0.8, 1.0, 3.0],
                LightFocalPoint=[0.0, 0.0, 0.0])
    return volume, spot


def rotated(p, degrees):
    """p turned about the z axis by `degrees` (the light change)."""
    c, s = math.cos(math.radians(degrees)), math.sin(math.radians(degrees))
    return [c * p[0] - s * p[1], s * p[0] + c * p[1], p[2]]


def field(data, name, default=float("nan")):
    a = data.GetFieldData().GetArray(name)
    return a.GetTuple1(0) if a is not None else default


def outputs(f):
    """The filter's outputs in this (builtin) session, without a copy."""
    algo = f.GetClientSideObject()
    return algo.GetOutputDataObject(0), algo.GetOutputDataObject(1)


def timed_update(f):
    t0 = time.perf_counter()
    f.UpdatePipeline()
    return time.perf_counter() - t0


def save(case, array):
    np.save(os.path.join(opts.out, opts.label, case + ".npy"), np.asarray(array, dtype=np.float32))


def point_array(data, name):
    return vtk_to_numpy(data.GetPointData().GetArray(name)).copy()


# --- lattice ------------------------------------------------------------------

def lattice_run(N, albedo, threshold, lattice=None, block=4, save_as=None, max_iterations=None):
    """lattice None: the filter's default mode (the field data LatticeMode says which ran)."""
    image = dense_sphere(N, albedo)
    f = RefractiveScattering(Input=rs_scenes.producer(image))
    f.AutoLight = 0
    f.LightPosition = [0.6, 0.8, 3.0]
    f.LightFocalPoint = [0.0, 0.0, 0.0]
    f.AutoGroundPlane = 0
    f.GroundPlane = 0
    f.RenderImage = 0
    f.Schedule = 1  # Sequential: the lattice runs alone, so its kernel time is its own
    # The lattice alone: the escape rays' bounces stop by the threshold too, and
    # their Monte Carlo deposits would dominate the error against 1e-6.
    f.DiffuseBounces = 0
    if lattice is not None:
        f.Lattice = lattice
    f.BlockSize = block
    f.ConvergenceThreshold = threshold
    if max_iterations:
        f.MaxIterations = max_iterations
    wall = timed_update(f)
    out, _ = outputs(f)
    ran = out.GetFieldData().GetAbstractArray("LatticeMode")
    mode = ran.GetValue(0) if ran is not None else ("Global" if lattice == 1 else "Blocked")
    rec = dict(section="lattice", N=N, albedo=albedo, threshold=threshold,
               mode=mode, block=block, wall_seconds=wall,
               steps=field(out, "LatticeIterations"), lattice_seconds=field(out, "LatticeSeconds"),
               converged=field(out, "LatticeConverged"),
               sites=field(out, "LatticeSites", medium_sites(image)),
               total_seconds=field(out, "TotalSeconds"))
    rec["site_steps_per_second"] = rec["sites"] * rec["steps"] / max(rec["lattice_seconds"], 1e-12)
    scattered = point_array(out, "ScatteredIrradiance")
    simple.Delete(f)
    if save_as:
        save(save_as, scattered)
    return rec, scattered


if "lattice" in sections:
    for lattice, block in ((0, 2), (0, 4), (0, 8), (1, 4)):
        rec, _ = lattice_run(LATTICE_N, 0.95, 1e-3, lattice, block, max_iterations=RATE_STEPS)
        rec["case"] = "lattice-%s-b%d" % (rec["mode"], block)
        records.append(rec)
        log("%-24s steps %5d  %.3e site-steps/s  lattice %.2f s" % (
            rec["case"], rec["steps"], rec["site_steps_per_second"], rec["lattice_seconds"]))
    for albedo in ALBEDOS:
        name = "lattice-albedo-%g" % albedo
        rec, phi = lattice_run(SWEEP_N, albedo, 1e-3, save_as=name)
        rec["case"] = name
        records.append(rec)
        if opts.no_reference:
            log("%-24s steps %5d  lattice %.2f s" % (name, rec["steps"], rec["lattice_seconds"]))
            continue
        tight, phi_ref = lattice_run(SWEEP_N, albedo, 1e-6, max_iterations=100000)
        rec["reference_steps"] = tight["steps"]
        rec["reference_converged"] = tight["converged"]
        rec["error_vs_1e-6"] = float(np.linalg.norm(phi - phi_ref) / max(np.linalg.norm(phi_ref), 1e-30))
        log("%-24s %s steps %5d (1e-6: %5d)  lattice %.2f s  error vs 1e-6 %.2e" % (
            name, rec["mode"], rec["steps"], tight["steps"], rec["lattice_seconds"],
            rec["error_vs_1e-6"]))

# --- light pass after a light change, camera-only frames -----------------------

if sections & {"light", "camera"}:
    for N in SIZES:
        for name in scenes_at(N):
            source, light = scene_input(name, N)
            f = RefractiveScattering(Input=source)
            for k, v in light.items():
                setattr(f, k, v)
            f.AutoCamera = 0
            f.CameraPosition = [2.5, -3.0, 1.5]
            f.CameraFocalPoint = [0.0, 0.0, 0.0]
            f.CameraViewUp = [0.0, 0.0, 1.0]
            f.ImageSize = list(IMAGES[0])
            f.UpdatePipeline()  # builds the kernels and the volume
            case = "%s-%d" % (name, N)
            if "light" in sections:
                f.LightPosition = rotated(light["LightPosition"], 2.0)
                wall = timed_update(f)
                out, img = outputs(f)
                rec = dict(section="light", case="light-" + case, N=N, wall_seconds=wall,
                           total_seconds=field(out, "TotalSeconds"),
                           march_seconds=field(out, "MarchingSeconds"),
                           lattice_seconds=field(out, "LatticeSeconds"),
                           steps=field(out, "LatticeIterations"),
                           reused=field(out, "IrradianceReused"))
                records.append(rec)
                save("light-" + case, point_array(out, "Irradiance"))
                log("%-24s light change %.2f s (filter %.2f s, lattice %.2f s, %d steps)" % (
                    rec["case"], wall, rec["total_seconds"], rec["lattice_seconds"], rec["steps"]))
            if "camera" in sections:
                for i, (w, h) in enumerate(IMAGES):
                    f.ImageSize = [w, h]
                    f.CameraPosition = rotated([2.5, -3.0, 1.5], 3.0 * (i + 1))
                    wall = timed_update(f)
                    out, img = outputs(f)
                    rec = dict(section="camera", case="camera-%s-%dx%d" % (case, w, h), N=N,
                               pixels=w * h, wall_seconds=wall,
                               view_seconds=field(img, "ViewSeconds"),
                               view_total_seconds=field(img, "ViewTotalSeconds"),
                               view_steps=field(img, "ViewSteps"),
                               reused=field(img, "IrradianceReused"))
                    records.append(rec)
                    save(rec["case"], point_array(img, "Radiance"))
                    log("%-24s camera-only frame %.3f s (view kernel %.3f s, reused %d)" % (
                        rec["case"], wall, rec["view_seconds"], rec["reused"]))
            simple.Delete(f)
            simple.Delete(source)

# --- the render view ----------------------------------------------------------

if "view" in sections:
    N = SIZES[-1]
    source, light = scene_input("sphere", N)
    f = RefractiveScattering(Input=source)
    for k, v in light.items():
        setattr(f, k, v)
    f.RenderImage = 0
    view = simple.CreateRenderView()
    view.ViewSize = [800, 600]
    view.OrientationAxesVisibility = 0
    display = simple.Show(f, view)
    display.SetRepresentationType("Refractive Scattering")
    view.CameraPosition = [2.5, -3.0, 1.5]
    view.CameraFocalPoint = [0.0, 0.0, 0.0]
    view.CameraViewUp = [0.0, 0.0, 1.0]
    simple.Render(view)  # the light pass and the first frame
    for kind in ("still", "interactive"):
        times = []
        for i in range(3):
            view.CameraPosition = rotated([2.5, -3.0, 1.5], 2.0 * (i + 1) + (10 if kind == "interactive" else 0))
            t0 = time.perf_counter()
            if kind == "still":
                view.StillRender()
            else:
                view.InteractiveRender()
            times.append(time.perf_counter() - t0)
        display.UpdatePropertyInformation()
        size = list(display.GetProperty("RefractiveLastImageSize"))
        rec = dict(section="view", case="view-%s-%d" % (kind, N), N=N, wall_seconds=min(times),
                   median_seconds=sorted(times)[1], image_size=size,
                   fps=1.0 / max(min(times), 1e-9))
        records.append(rec)
        log("%-24s %s frame %.3f s (%.1f fps), image %s" % (rec["case"], kind, rec["wall_seconds"],
                                                           rec["fps"], size))
    # An exposure change alone (still frames).
    display.RefractiveAutoExposure = 0
    view.StillRender()
    times = []
    for i in range(3):
        display.RefractiveExposure = 1.0 + 0.5 * (i + 1)
        t0 = time.perf_counter()
        view.StillRender()
        times.append(time.perf_counter() - t0)
    rec = dict(section="view", case="view-exposure-%d" % N, N=N, wall_seconds=min(times),
               median_seconds=sorted(times)[1], image_size=[800, 600],
               fps=1.0 / max(min(times), 1e-9))
    records.append(rec)
    log("%-24s exposure-only frame %.3f s" % (rec["case"], rec["wall_seconds"]))

if opts.check:
    # Each case measured what it names: a light change recomputed the
    # irradiance, a camera-only frame reused it, every time is positive.
    bad = [r["case"] for r in records if not r["wall_seconds"] > 0.0 or
           (r["section"] == "light" and r["reused"] != 0.0) or
           (r["section"] == "camera" and r["reused"] != 1.0) or
           (r["section"] == "lattice" and not r["site_steps_per_second"] > 0.0)]
    wanted = {"lattice", "light", "camera", "view"} & sections
    missing = wanted - {r["section"] for r in records}
    print("benchmark: %s" % ("OK" if records and not bad and not missing else
                              "FAILED %s %s" % (bad, sorted(missing))))
path = os.path.join(opts.out, "%s-%s.json" % (opts.label, "+".join(sorted(sections))))
with open(path, "w") as fp:
    json.dump(dict(label=opts.label, plugin=opts.plugin, quick=opts.quick, records=records), fp, indent=1)
log("wrote", path)
