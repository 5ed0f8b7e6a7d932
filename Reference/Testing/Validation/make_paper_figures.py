"""Reproduces the paper's Figs. 6 and 7 and writes their section of Documentation/validation.md.

    pvpython Reference/Testing/Validation/make_paper_figures.py BUILD_DIR

(python3 works too where the vtkmodules of python3-paraview are importable.)
Runs the tests' binary `BUILD_DIR/bin/RefractiveScatteringReferenceTests` with the cases
of Reference/Testing/CMakeLists.txt and RS_VALIDATION_OUTPUT set, reads the float
images they write and makes, under Documentation/images/validation/paper/:

* fig6.png: the paper's Fig. 6, blocked against global lattice-Boltzmann
  lighting (TestValidationBlocked), one row per albedo: global | blocked |
  signed difference, converged and after FIG6_STEPS lattice steps;
* fig7.png (and fig7_<scene>.png for further cases): the paper's Fig. 7, ours
  against the ground truth of a spot-lit homogeneous sphere
  (TestValidationView): ours | truth | signed difference.

Signed differences: red where the first image is brighter, blue where it is
darker, |difference| times the stated factor at the same exposure as the
images. Its section of Documentation/validation.md, between the markers
"<!-- paper figures -->" and "<!-- end paper figures -->", is replaced (or
appended); the rest of the page is kept.
"""
import json
import os
import re
import subprocess
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from rs_images import tonemap, write_png  # noqa: E402

FIG6_STEPS = "32"           # the fixed step count shown in fig6.png (must be one of the tests')
FIG6_SCALE_CONVERGED = 10000.0
FIG6_SCALE_FIXED = 2.0
FIG7_SCALE = 4.0
FIG7_SCENES = ("sphere_spot", "sphere_spot_n13")  # shown when they are validation cases
SECTION = "## The paper's Figs. 6 and 7"

build = os.path.abspath(sys.argv[1])
root = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", "..", ".."))
validation = os.path.join(root, "Reference", "Testing", "Validation")
images = os.path.join(root, "Documentation", "images", "validation", "paper")
os.makedirs(images, exist_ok=True)
out = os.path.join(build, "paper-figures-output")
os.makedirs(out, exist_ok=True)
exe = os.path.join(build, "bin", "RefractiveScatteringReferenceTests")
env = dict(os.environ, RS_VALIDATION_OUTPUT=out)
cmake = open(os.path.join(root, "Reference", "Testing", "CMakeLists.txt")).read()


def cases(marker):
    m = re.search(r"foreach \(case IN ITEMS ([^)]*)\)\n  # " + marker, cmake)
    if not m:
        sys.exit("no '# %s' case list in Reference/Testing/CMakeLists.txt" % marker)
    return [c.split(":") for c in m.group(1).split()]


def run(args):
    r = subprocess.run([exe] + args, capture_output=True, text=True, env=env)
    sys.stdout.write(r.stdout)
    if r.returncode != 0:
        print("warning: %s exited with %d" % (" ".join(args), r.returncode))
    return r.stdout.splitlines()


def signed(a, b, scale, exposure):
    """Red: a brighter than b, blue: a darker; |a - b| (channel mean) times scale."""
    d = scale * (a - b).mean(axis=2)
    rgb = np.zeros(a.shape)
    rgb[..., 0] = np.maximum(d, 0.0)
    rgb[..., 2] = np.maximum(-d, 0.0)
    return tonemap(rgb, exposure)


def load(name, size=64):
    return np.fromfile(os.path.join(out, name), np.float32).reshape(size, size, 3)


def exposure_of(img):
    return np.log(10.0) / max(np.percentile(img.max(axis=2), 99.5), 1e-30)


def gap(h):
    return np.full((h, 2, 3), 255, np.uint8)


# Fig. 6: blocked against global lattice.
fig6 = []
for scene, spp, rmse, energy, steps in cases("Fig. 6"):
    lines = run(["TestValidationBlocked", scene, spp, rmse, energy] + steps.split(","))
    for line in lines:
        if line.startswith("FIG6,"):
            f = line.split(",")
            fig6.append((f[1], f[2], float(f[3]), float(f[4]), float(f[5]), int(f[6]), int(f[7]),
                         float(f[8]), float(f[9]), rmse, energy))
rows = []
for scene, spp, rmse, energy, steps in cases("Fig. 6"):
    g = load("%s.fig6.global.converged.f32" % scene)
    b = load("%s.fig6.blocked.converged.f32" % scene)
    gs = load("%s.fig6.global.%s.f32" % (scene, FIG6_STEPS))
    bs = load("%s.fig6.blocked.%s.f32" % (scene, FIG6_STEPS))
    e = exposure_of(g)
    rows.append(np.concatenate([tonemap(g, e), tonemap(b, e), signed(b, g, FIG6_SCALE_CONVERGED, e),
                                gap(64), tonemap(gs, e), tonemap(bs, e),
                                signed(bs, gs, FIG6_SCALE_FIXED, e)], axis=1))
# Arrays have row 0 at the bottom (as vtkImageData): the first scene goes on top.
sep = np.full((2, rows[0].shape[1], 3), 255, np.uint8)
stack = []
for r in rows[::-1]:
    stack += [r, sep]
write_png(np.concatenate(stack[:-1]), os.path.join(images, "fig6.png"), zoom=2)

# Fig. 7: ours against the truth.
fig7 = []
bands = {}
for scene, spp, rmse, energy in cases("ours"):
    if scene not in FIG7_SCENES:
        continue
    for line in run(["TestValidationView", scene, spp, rmse, energy]):
        if line.startswith("VALIDATION,"):
            f = line.split(",")
            fig7.append((f[1], float(f[2]), float(f[3]), float(f[4]), float(f[5]),
                         int(spp), float(rmse), float(energy)))
    ours = load(scene + ".ours.f32")
    full = np.fromfile(os.path.join(validation, "truth", scene + ".f32"), np.float32)
    truth = full.reshape(128, 128, 3).reshape(64, 2, 64, 2, 3).mean(axis=(1, 3))
    # Where the difference lies: energy ratio ours / truth in bands of the truth's brightness.
    lum_t, lum_o = truth.mean(axis=2), ours.mean(axis=2)
    top = lum_t.max()
    bands[scene] = []
    for lo, hi in ((0.3, 1.01), (0.1, 0.3), (0.01, 0.1)):
        sel = (lum_t >= lo * top) & (lum_t < hi * top)
        bands[scene].append((lo, min(hi, 1.0), int(sel.sum()),
                             float(lum_o[sel].sum() / max(lum_t[sel].sum(), 1e-30)),
                             float(lum_t[sel].sum() / lum_t[lum_t >= 0.01 * top].sum())))
    e = exposure_of(truth)
    strip = np.concatenate([tonemap(ours, e), gap(64), tonemap(truth, e), gap(64),
                            signed(ours, truth, FIG7_SCALE, e)], axis=1)
    write_png(strip, os.path.join(images, "fig7.png" if scene == FIG7_SCENES[0]
                                  else "fig7_%s.png" % scene), zoom=2)

truth_json = {}
for r in fig7:
    with open(os.path.join(validation, "truth", r[0] + ".json")) as fh:
        truth_json[r[0]] = json.load(fh)

L = [SECTION, "",
     "Regenerate (images, tables and this section) with one command after building",
     "(`ninja -C build RefractiveScatteringReferenceTests`):",
     "",
     "    pvpython Reference/Testing/Validation/make_paper_figures.py build",
     "",
     "It runs the tests `RefractiveScatteringCore-TestValidationBlocked-<scene>`",
     "(`Reference/Testing/TestValidationBlocked.cxx`) and `RefractiveScatteringCore-TestValidationView-<scene>`",
     "with their CMake arguments (35 s to 2.5 min on 2 shared CPU cores, PoCL) and writes",
     "`Documentation/images/validation/paper/`.",
     "",
     "### Fig. 6: blocked against global lattice-Boltzmann lighting",
     "",
     "The paper compares LBL run inside %s-voxel blocks that exchange density through interface" % "4³",
     "buffers (its §III-C) with LBL run globally, for a single light in a homogeneous material at",
     "two albedos. Here: the spheres `sphere_a0500` (albedo 0.5, σt R = 4) and `sphere_a0999`",
     "(albedo 0.999, σt R = 10) of `Reference/Testing/Validation/scenes.txt`, 64³ points, sun light, through",
     "the whole renderer (RaysPerVoxel 16, view pass 64 x 64 at 16 spp; BlockSize 4, StepsPerLaunch",
     "8), global and blocked lattice with the same (bit-for-bit repeatable) marching pass, so the",
     "images differ only by the lattice.",
     "",
     "* **Converged** (the filter's Concurrent schedule, ConvergenceThreshold 1e-4): the blocked",
     "  lattice needs about twice the steps and gives the global lattice's image. Density that",
     "  crosses a block face waits in the interface buffer until the next launch, but the lattice",
     "  is linear and time-invariant and the fluence is its time integral, so the delayed",
     "  density adds the same fluence later.",
     "* **After the same %s lattice steps** (Sequential schedule: all scattered power injected, then" % FIG6_STEPS,
     "  exactly that many steps): the blocked lattice lags, its scattered fluence is lower (more of",
     "  the power is still in the lattice and its buffers), and the deficit shrinks with the steps.",
     "  This transient is what a comparison of the two lattices at a fixed iteration budget shows.",
     "",
     "Each row (top: albedo 0.5, bottom: 0.999): converged global | blocked | (blocked − global) ×",
     "%g, then after %s steps global | blocked | (blocked − global) × %g; same exposure per row, red:" % (
         FIG6_SCALE_CONVERGED, FIG6_STEPS, FIG6_SCALE_FIXED),
     "blocked brighter, blue: blocked darker.",
     "",
     "![Fig. 6: global | blocked | difference, converged and after %s steps](images/validation/paper/fig6.png)" % FIG6_STEPS,
     "",
     "Blocked against global: relative RMSE of the image (as above, over the pixels above 1% of",
     "the global image's maximum), ratio of total image energy, ratio of the scattered fluence",
     "summed over the grid, lattice steps run, and wall-clock time of light pass + view pass (2",
     "CPU cores shared with other jobs). The image energy ratio is closer to 1 than the fluence",
     "ratio because the image also holds the single scattering of the direct irradiance, the same",
     "in both.",
     "",
     "| scene | lattice steps | relative RMSE | image energy ratio | scattered-fluence ratio | steps global / blocked | time global / blocked (s) |",
     "|---|---|---|---|---|---|---|"]
for r in fig6:
    L.append("| `%s` | %s | %.2e | %.5f | %.5f | %d / %d | %.1f / %.1f |" % (
        r[0], r[1], r[2], r[3], r[4], r[5], r[6], r[7], r[8]))
L += ["",
      "Asserted (limits in `Reference/Testing/CMakeLists.txt`): converged relative RMSE and |energy",
      "ratio − 1| within the limits below (each run stops with an estimated remaining fluence under",
      "1e-4 of its total and both tend to the same fluence, so 2e-4 allows each its whole",
      "threshold); at each fixed step count the blocked scattered fluence is below the global one's by",
      "more than 1e-3 (the lattices' float32 budgets close to 1e-6), the deficit shrinks from one",
      "listed step count to the next, the blocked lattice holds more power than the global one,",
      "and both close their budget (injected = absorbed + escaped + remaining) within 1e-3.",
      "",
      "| test | converged RMSE limit | converged energy limit | fixed step counts |",
      "|---|---|---|---|"]
for scene, spp, rmse, energy, steps in cases("Fig. 6"):
    L.append("| `RefractiveScatteringCore-TestValidationBlocked-%s` | %s | %s | %s |" % (
        scene, rmse, energy, steps.replace(",", ", ")))
L += ["",
      "### Fig. 7: ours against ground truth, a spot-lit homogeneous sphere",
      "",
      "The paper's truth was volumetric photon mapping; ours is Mitsuba 3 `volpath` for the",
      "index-matched sphere (see `Reference/Testing/Validation/README.md`) and the reference renderer",
      "(FluenceMarching) where the sphere refracts. `sphere_spot`: a sphere of radius 0.7, albedo",
      "0.95, σt R = 5, lit by a spot light whose 7° cone lights a patch of its near side;",
      "`sphere_spot_n13`: the same sphere with n = 1.3 inside (its truth rendered by",
      "`RefractiveScatteringReferenceTests RenderReferenceTruth`, as the other refracting scenes; the",
      "paper's own truth also bent its photons with the eikonal equation). The refracting",
      "numbers depend on the lattice's hop rule at index steps and on the smoothing of n. Strip:",
      "ours | truth | (ours − truth) × %g (red: ours brighter), same exposure." % FIG7_SCALE,
      ""]
for r in fig7:
    png = "fig7.png" if r[0] == FIG7_SCENES[0] else "fig7_%s.png" % r[0]
    L += ["**%s**" % r[0], "", "![%s: ours | truth | difference](images/validation/paper/%s)" % (r[0], png), ""]
L += ["| scene | truth | relative RMSE | energy ratio | ours (s) | truth (s) | spp | RMSE limit | energy limit |",
      "|---|---|---|---|---|---|---|---|---|"]
for r in fig7:
    side = truth_json.get(r[0], {})
    if "mitsuba" in side:
        what = "Mitsuba %s, %d spp" % (side["mitsuba"]["version"], side["mitsuba"]["spp"])
    elif "renderer" in side:
        what = "reference renderer, %d × %d photons, %d spp" % (
            side["renderer"]["passes"], side["renderer"]["photonsPerLight"], side["renderer"]["spp"])
    else:
        what = "?"
    L.append("| `%s` | %s | %.4f | %.4f | %.1f | %.0f | %d | %.3f | %.3f |" % (
        (r[0], what) + r[1:]))
L += ["",
      "Where the difference lies: ratio ours / truth of the image energy (channel mean) in bands of",
      "the truth's brightness (fraction of its maximum pixel), with each band's share of the truth's",
      "energy over the compared pixels.",
      "",
      "| scene | band | pixels | ours / truth | share of the energy |",
      "|---|---|---|---|---|"]
for r in fig7:
    for lo, hi, count, ratio, share in bands[r[0]]:
        L.append("| `%s` | %g to %g | %d | %.3f | %.3f |" % (r[0], lo, hi, count, ratio, share))
L += ["",
      "The tests `RefractiveScatteringCore-TestValidationView-<scene>` assert the limits in the",
      "last two columns (regression limits: the measured value plus about a third). The Mitsuba",
      "truth of `sphere_spot` is cross-checked by the reference renderer's PathTracing",
      "(`TestReferenceMitsuba-sphere_spot-PathTracing`, see `Reference/Testing/Validation/README.md`).",
      ""]
for r in fig7:
    # The physics issue's targets for the index-matched scenes (Mitsuba truth): 5%, 2%.
    if r[0] == "sphere_spot" and (abs(r[2] - 1.0) > 0.02 or r[1] > 0.05):
        L += ["**Open:** `%s` is %.1f%% %s than its truth (relative RMSE %.3f), beyond "
              "the accuracy targets (RMSE 0.05, energy 2%%); its test asserts the measured values "
              "with a margin." % (r[0], 100 * abs(r[2] - 1.0),
                                  "brighter" if r[2] > 1.0 else "darker", r[1]), ""]

page = os.path.join(root, "Documentation", "validation.md")
text = open(page).read() if os.path.exists(page) else ""
BEGIN, END = "<!-- paper figures -->", "<!-- end paper figures -->"
section = BEGIN + "\n\n" + "\n".join(L).rstrip("\n") + "\n\n" + END
if BEGIN in text and END in text:
    text = text[:text.index(BEGIN)] + section + text[text.index(END) + len(END):]
else:
    text = text.rstrip("\n") + "\n\n" + section + "\n"
with open(page, "w") as f:
    f.write(text)
print("wrote Documentation/images/validation/paper/ and the section of Documentation/validation.md")
