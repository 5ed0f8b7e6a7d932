#!/usr/bin/env python3
"""Convergence studies of the validation: plots and the "Convergence" section of Documentation/validation.md.

    python3 Reference/Testing/Validation/make_convergence_plots.py --run build    # sweeps + plots + page
    python3 Reference/Testing/Validation/make_convergence_plots.py                # plots + page from the CSVs

--run BUILD_DIR runs the full sweeps, `RefractiveScatteringReferenceTests
TestValidationConvergence <study> full` for study = resolution, stepsize,
threshold (Reference/Testing/TestValidationConvergence.cxx; the CI tests run
subsets of them), with RS_CONVERGENCE_OUTPUT=Reference/Testing/Validation/convergence,
which receives <study>.csv (committed). Then, from those CSVs, writes the PNG
plots to Documentation/images/validation/convergence/ and replaces the part of
Documentation/validation.md between the markers "<!-- convergence -->" and
"<!-- end convergence -->" (appended when absent; make_validation_page.py
keeps it). Needs numpy and matplotlib (Debian: python3-matplotlib).
"""
import argparse
import csv
import math
import os
import subprocess
import sys
import time

import numpy as np

here = os.path.dirname(os.path.abspath(__file__))
root = os.path.abspath(os.path.join(here, "..", "..", ".."))
data = os.path.join(here, "convergence")
images = os.path.join(root, "Documentation", "images", "validation", "convergence")
page = os.path.join(root, "Documentation", "validation.md")
BEGIN, END = "<!-- convergence -->", "<!-- end convergence -->"
STUDIES = ("resolution", "stepsize", "threshold")


def run(build):
    exe = os.path.join(os.path.abspath(build), "bin", "RefractiveScatteringReferenceTests")
    os.makedirs(data, exist_ok=True)
    env = dict(os.environ, RS_CONVERGENCE_OUTPUT=data)
    for study in STUDIES:
        t0 = time.time()
        p = subprocess.run([exe, "TestValidationConvergence", study, "full"], env=env,
                           capture_output=True, text=True)
        sys.stdout.write(p.stdout)
        with open(os.path.join(data, study + ".log"), "w") as f:  # the run's report, less its CSV
            f.write("".join(l for l in p.stdout.splitlines(True) if not l.startswith("CSV,")))
        print("%s: exit %d, %.0f s" % (study, p.returncode, time.time() - t0), flush=True)


def read(study):
    with open(os.path.join(data, study + ".csv")) as f:
        rows = list(csv.DictReader(f))
    out = {}
    for k in rows[0]:
        try:
            out[k] = np.array([float(r[k]) for r in rows])
        except ValueError:
            out[k] = np.array([r[k] for r in rows])
    return out


def slope(x, y):
    """Least-squares slope of log y against log x (the observed order)."""
    x, y = np.log(np.asarray(x, float)), np.log(np.asarray(y, float))
    return float(np.polyfit(x, y, 1)[0])


def plots():
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.ticker import FixedLocator, NullFormatter, NullLocator
    os.makedirs(images, exist_ok=True)

    def ticks(axis, values, fmt):
        axis.xaxis.set_major_locator(FixedLocator(values))
        axis.xaxis.set_minor_locator(NullLocator())
        axis.xaxis.set_minor_formatter(NullFormatter())
        axis.set_xticklabels([fmt % v for v in values])

    # Resolution.
    r = read("resolution")
    fig, ax = plt.subplots(1, 2, figsize=(9, 3.6))
    ax[0].loglog(r["n"], r["rmse"], "o-", label="relative RMSE vs analytic sphere (Mitsuba)")
    ax[0].loglog(r["n"][:-1], r["rmse_vs_finest"][:-1], "s--", label="relative RMSE vs our 128$^3$")
    g = r["grid_truth_energy"] > 0
    ax[0].loglog(r["n"][g], r["grid_truth_rmse"][g], "D", label="Mitsuba on the grid vs analytic")
    ax[0].loglog(r["n"][g], r["rmse_vs_grid_truth"][g], "x", label="ours vs Mitsuba on the same grid")
    ax[0].axhline(r["truth_noise"][0], color="gray", ls=":", label="truth noise")
    ax[0].axhline(r["ours_noise"][0], color="k", ls=":", label="our noise (64$^3$)")
    ax[0].set_xlabel("grid points per axis N")
    ax[0].set_ylabel("relative RMSE")
    ticks(ax[0], r["n"], "%d")
    ax[0].legend(fontsize=7)
    ax[1].semilogx(r["n"], r["energy_ratio"] - 1, "o-", label="energy ratio - 1 vs analytic")
    ax[1].semilogx(r["n"], r["volume_ratio"] - 1, "^:", label="point-sampled volume / sphere - 1")
    ax[1].semilogx(r["n"][g], r["grid_truth_energy"][g] - 1, "D", label="Mitsuba on the grid vs analytic")
    ax[1].semilogx(r["n"][g], r["energy_vs_grid_truth"][g] - 1, "x", label="ours vs Mitsuba on the same grid")
    ax[1].axhline(0, color="gray", lw=0.5)
    ticks(ax[1], r["n"], "%d")
    ax[1].set_xlabel("grid points per axis N")
    ax[1].legend(fontsize=7)
    fig.suptitle("sphere_a0950: error against grid resolution")
    fig.tight_layout()
    fig.savefig(os.path.join(images, "resolution.png"), dpi=110)
    plt.close(fig)

    # Step size.
    s = read("stepsize")
    scenes = list(dict.fromkeys(s["scene"]))
    fig, ax = plt.subplots(1, 2, figsize=(9, 3.6))
    for k, name in enumerate(scenes):
        m = s["scene"] == name
        c = "C%d" % k
        ax[0].loglog(s["step"][m], s["rmse"][m], "o-", color=c, label="%s vs truth" % name)
        mm = m & (s["step"] > s["step"][m].min())
        ax[0].loglog(s["step"][mm], s["rmse_vs_finest"][mm], "s--", color=c,
                     label="%s vs our StepSize %g" % (name, s["step"][m].min()))
        ax[1].semilogx(s["step"][m], s["energy_ratio"][m] - 1, "o-", color=c, label=name)
    steps = sorted(set(s["step"]))
    ticks(ax[0], steps, "%g")
    ticks(ax[1], steps, "%g")
    ax[0].set_xlabel("StepSize (voxels)")
    ax[0].set_ylabel("relative RMSE")
    ax[0].legend(fontsize=6)
    ax[1].axhline(0, color="gray", lw=0.5)
    ax[1].set_xlabel("StepSize (voxels)")
    ax[1].set_ylabel("energy ratio - 1 vs truth")
    ax[1].legend(fontsize=7)
    fig.suptitle("error against the marching StepSize (64$^3$)")
    fig.tight_layout()
    fig.savefig(os.path.join(images, "stepsize.png"), dpi=110)
    plt.close(fig)

    # Threshold.
    t = read("threshold")
    tg = {k: v[t["lattice"] == "global"] for k, v in t.items()}
    t = {k: v[t["lattice"] == "blocked"] for k, v in t.items()}
    t["threshold"], t["fluence_deficit"] = t["threshold"][:-1], t["fluence_deficit"][:-1]
    for k in ("estimated_remaining", "rmse_vs_tightest", "rmse", "lattice_steps"):
        t[k] = t[k][:-1]  # the last row is the reference run
    fig, ax = plt.subplots(1, 2, figsize=(9, 3.6))
    ax[0].loglog(t["threshold"], np.maximum(t["fluence_deficit"], 1e-12), "o-",
                 label="real deficit of scattered fluence (vs 1e-8)")
    ax[0].loglog(t["threshold"], t["estimated_remaining"], "s--", label="estimated remaining")
    ax[0].loglog(t["threshold"], t["threshold"], "k:", label="threshold")
    ax[0].loglog(t["threshold"], t["rmse_vs_tightest"], "^-", label="image relative RMSE vs 1e-8")
    ax[0].loglog(t["threshold"], t["rmse"], "v-", label="image relative RMSE vs Mitsuba")
    ax[0].set_xlabel("ConvergenceThreshold")
    ax[0].legend(fontsize=6)
    ax[0].invert_xaxis()
    ax[1].semilogx(t["threshold"], t["lattice_steps"], "o-", label="blocked lattice (default)")
    ax[1].semilogx(tg["threshold"], tg["lattice_steps"], "s--", label="global lattice")
    ax[1].legend(fontsize=7)
    ax[1].set_xlabel("ConvergenceThreshold")
    ax[1].set_ylabel("lattice steps")
    ax[1].invert_xaxis()
    fig.suptitle("sphere_a0999 (64$^3$): error and cost against ConvergenceThreshold")
    fig.tight_layout()
    fig.savefig(os.path.join(images, "threshold.png"), dpi=110)
    plt.close(fig)
    return r, s, t


def table(header, rows):
    lines = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    lines += ["| " + " | ".join(row) + " |" for row in rows]
    return lines


def section(r, s, t):
    L = [BEGIN, "", "## Convergence", "",
         "Generated by `python3 Reference/Testing/Validation/make_convergence_plots.py --run build` (the full",
         "sweeps of `Reference/Testing/TestValidationConvergence.cxx`, CSVs in",
         "`Reference/Testing/Validation/convergence/`; without `--run` it only redraws from those CSVs). Settings",
         "as above (RaysPerVoxel 16, view 64 x 64 at 16 spp), PoCL on 2 shared cores. Noise floors:",
         "the truth's share of the relative RMSE from its standard errors, and ours from two seeds",
         "(RMSE between them / sqrt 2).", ""]
    L += ["### Resolution", "",
          "Truth: Mitsuba's *analytic* sphere (`sphere_a0950_continuum`: a `sphere` shape with a",
          "homogeneous medium, %d spp) - the continuous scene, not a grid. Ours: the same sphere" % spp_of("sphere_a0950_continuum"),
          "point-sampled on N^3 points over [-1, 1]^3. The trilinear field's integral is h^3 x (points",
          "inside), so the grid's sphere has the volume ratio and effective radius below.", "",
          "![resolution](images/validation/convergence/resolution.png)", ""]
    L += table(["N", "h", "volume ratio", "effective R (0.7)", "rel. RMSE", "energy ratio",
                "RMSE vs 128^3", "lattice steps", "time (s)"],
               [["%d" % r["n"][k], "%.4f" % r["spacing"][k], "%.4f" % r["volume_ratio"][k],
                 "%.4f" % r["effective_radius"][k], "%.4f" % r["rmse"][k],
                 "%.4f" % r["energy_ratio"][k], "%.4f" % r["rmse_vs_finest"][k],
                 "%d" % r["lattice_steps"][k], "%.1f" % r["seconds"][k]] for k in range(len(r["n"]))])
    L += ["", "Noise floors: truth %.4f, ours %.4f (64^3)." % (r["truth_noise"][0], r["ours_noise"][0]), ""]
    L += RES_TEXT(r)
    L += ["### StepSize", "",
          "![stepsize](images/validation/convergence/stepsize.png)", ""]
    rows = []
    for k in range(len(s["step"])):
        rows.append(["`%s`" % s["scene"][k], "%g" % s["step"][k], "%.4f" % s["rmse"][k],
                     "%.4f" % s["energy_ratio"][k], "%.4f" % s["rmse_vs_finest"][k],
                     "%.2f" % s["focus_voxels"][k] if s["focus_voxels"][k] >= 0 else "",
                     "%.3g" % s["march_steps"][k], "%.1f" % s["seconds"][k]])
    L += table(["scene", "StepSize", "rel. RMSE vs truth", "energy ratio", "RMSE vs smallest step",
                "focus (voxels)", "ray steps", "time (s)"], rows)
    L += [""]
    for name in dict.fromkeys(s["scene"]):
        m = s["scene"] == name
        L.append("Noise floors `%s`: truth %.4f, ours %.4f." % (name, s["truth_noise"][m][0],
                                                                s["ours_noise"][m][0]))
    L += [""] + STEP_TEXT(s)
    L += ["### ConvergenceThreshold", "",
          "sphere_a0999 (albedo 0.999, the slowest lattice convergence). *Deficit*: 1 - (scattered",
          "fluence summed over the grid) / (the same with threshold 1e-8), same seed, so only the",
          "lattice's stopping differs; *estimated*: the convergence test's own estimate of the",
          "fluence still to come (`LatticeStats::remainingFraction`, on the monitored sites).", "",
          "![threshold](images/validation/convergence/threshold.png)", ""]
    L += ["Times: wall clock per run (light pass, lattice, view pass) on 2 cores shared with",
          "other jobs.", ""]
    L += table(["lattice", "threshold", "lattice steps", "estimated remaining", "real deficit",
                "deficit / threshold", "rel. RMSE vs Mitsuba", "energy ratio", "RMSE vs 1e-8",
                "time (s)"],
               [[t["lattice"][k], "%.0e" % t["threshold"][k], "%d" % t["lattice_steps"][k],
                 "%.2e" % t["estimated_remaining"][k], "%.2e" % t["fluence_deficit"][k],
                 "%.2f" % (t["fluence_deficit"][k] / t["threshold"][k]), "%.4f" % t["rmse"][k],
                 "%.4f" % t["energy_ratio"][k], "%.2e" % t["rmse_vs_tightest"][k],
                 "%.1f" % t["seconds"][k]] for k in range(len(t["threshold"]))])
    L += ["", "Noise floors: truth %.4f, ours %.4f." % (t["truth_noise"][0], t["ours_noise"][0]), ""]
    L += THR_TEXT(t)
    L += [CI_TEXT, "", END]
    return L


def spp_of(name):
    import json
    with open(os.path.join(here, "truth", name + ".json")) as f:
        return json.load(f)["mitsuba"]["spp"]


def load_truth(name):
    img = np.fromfile(os.path.join(here, "truth", name + ".f32"), "<f4").astype(float)
    return img.reshape(128, 128, 3).reshape(64, 2, 64, 2, 3).mean(axis=(1, 3))


def edge_share(a, b):
    """Share of the squared difference of truth a against truth b in the silhouette pixels
    (selected pixels with an unselected neighbour), their count, the selected count."""
    ia, ib = load_truth(a), load_truth(b)
    sel = ib.max(axis=2) > 0.01 * ib.max()
    p = np.pad(sel, 1)
    inner = np.ones_like(sel)
    for dy in (-1, 0, 1):
        for dx in (-1, 0, 1):
            inner &= p[1 + dy:65 + dy, 1 + dx:65 + dx]
    edge = sel & ~inner
    d2 = ((ia - ib) ** 2).sum(axis=2)
    return float(d2[edge].sum() / d2[sel].sum()), int(edge.sum()), int(sel.sum())


def RES_TEXT(r):
    n, e = r["n"], r["rmse"]
    k64 = list(n).index(64)
    edge = edge_share("sphere_a0950", "sphere_a0950_continuum")
    L = ["Observed order (least-squares slope of log error against log N, all N): relative RMSE",
         "%.2f, per-pixel relative RMSE %.2f. At 64^3 the point-sampled sphere's volume is right"
         % (slope(n, e), slope(n, r["pixel_rmse"])),
         "(ratio %.4f), yet Mitsuba's own image of that grid (`sphere_a0950`) differs from the"
         % r["volume_ratio"][k64],
         "continuum by relative RMSE %.4f and energy %.4f. The difference sits at the outline"
         % (r["grid_truth_rmse"][k64], r["grid_truth_energy"][k64]),
         "(%.0f%% of its squared error in the %d silhouette pixels of the %d compared): a"
         % (100 * edge[0], edge[1], edge[2]),
         "point-sampled, trilinearly interpolated sphere has a soft rim, sigma_t ramping to 0 over",
         "one spacing outside the last inside point, so its outline is blurred over about h",
         "where the analytic sphere's is sharp. The energy error of ours is the sum of two",
         "parts, of opposite sign at 64^3: the grid",
         "(Mitsuba on the grid against the continuum, above) and our solver on that grid (ours",
         "against Mitsuba on the same grid):", ""]
    rows = []
    for k in range(len(n)):
        if r["grid_truth_energy"][k] > 0:
            rows.append(["%d" % n[k], "%.4f" % r["grid_truth_rmse"][k],
                         "%.4f" % r["grid_truth_energy"][k], "%.4f" % r["rmse_vs_grid_truth"][k],
                         "%.4f" % r["energy_vs_grid_truth"][k]])
    L += table(["N", "Mitsuba grid vs continuum: RMSE", "energy", "ours vs Mitsuba grid: RMSE",
                "energy"], rows)
    gg = r["grid_truth_energy"] > 0
    L += ["", "The grid's energy error falls as N^%.1f (close to second order), our"
          % slope(n[gg], np.abs(r["grid_truth_energy"][gg] - 1)),
          "solver's against the same grid as N^%.1f. Our solver's RMSE against the same grid,"
          % slope(n[gg], np.abs(r["energy_vs_grid_truth"][gg] - 1)),
          "though, hardly falls from 64^3 to 128^3 (%.4f, %.4f; noise: the grid truths' about"
          % (r["rmse_vs_grid_truth"][list(n).index(64)], r["rmse_vs_grid_truth"][-1]),
          "0.0097 each, ours %.4f at 64^3, not measured at 128^3, which traces 4 x the rays): a part"
          % r["ours_noise"][0],
          "of our image error that does not shrink with h and dominates ours against the",
          "continuum at 128^3 (%.4f). It would fit an angular error, such as the lattice's 6" % r["rmse"][-1],
          "directions (diffusion-like), which no grid refinement removes; not tested here."]
    L += ["", "At the coarse grids the energy follows the point-sampled volume (32^3: volume %+.2f%%,"
          % (100 * (r["volume_ratio"][0] - 1)),
          "energy %+.2f%%; 48^3: volume %+.2f%%, energy %+.2f%%); from 64^3 on the volume is within"
          % (100 * (r["energy_ratio"][0] - 1), 100 * (r["volume_ratio"][1] - 1),
             100 * (r["energy_ratio"][1] - 1)),
          "0.1%% and the energy settles at %.4f (128^3) against the continuum." % r["energy_ratio"][-1],
          ""]
    return L


def STEP_TEXT(s):
    def get(name, step, key):
        m = (s["scene"] == name) & (np.abs(s["step"] - step) < 1e-9)
        return float(s[key][m][0]) if m.any() else float("nan")
    L = ["The view pass and the light pass both march with StepSize. In an index-matched medium",
         "(`sphere_a0950`, n = 1) rays are straight and Beer-Lambert is exact per piece, so the",
         "step should not matter: the image changes by relative RMSE %.4f (energy %+.4f) between"
         % (get("sphere_a0950", 1.0, "rmse_vs_finest"),
            get("sphere_a0950", 1.0, "energy_vs_finest") - 1),
         "StepSize 1 and %g (the same seed: the same rays), against our seed noise %.4f."
         % (s["step"].min(), s["ours_noise"][s["scene"] == "sphere_a0950"][0]),
         "Its error against Mitsuba (%.4f) is the solver's bias at 64^3, not the step's."
         % get("sphere_a0950", 0.5, "rmse"),
         "",
         "In the refracting scenes the rays curve and the integration of the ray equation errs:",
         "the leapfrog step (Device/Kernels/rsCommon.cl, rs_ray_step) is second order, O(delta^2); the",
         "explicit Euler step it replaced was first order. Against our own",
         "smallest step the Luneburg lens's error falls from %.4f (StepSize 1) to %.4f (0.5):"
         % (get("luneburg_lens", 1.0, "rmse_vs_finest"), get("luneburg_lens", 0.5, "rmse_vs_finest")),
         "a ratio of %.2f, where first order predicts (1 - %g) / (0.5 - %g) = %.2f and second"
         % (get("luneburg_lens", 1.0, "rmse_vs_finest") / get("luneburg_lens", 0.5, "rmse_vs_finest"),
            s["step"].min(), s["step"].min(), (1 - s["step"].min()) / (0.5 - s["step"].min())),
         "order %.1f (`graded_sphere`: %.4f to %.4f, %.2f)."
         % ((1 - s["step"].min() ** 2) / (0.25 - s["step"].min() ** 2),
            get("graded_sphere", 1.0, "rmse_vs_finest"), get("graded_sphere", 0.5, "rmse_vs_finest"),
            get("graded_sphere", 1.0, "rmse_vs_finest") / get("graded_sphere", 0.5, "rmse_vs_finest")),
         "The same seed gives strongly correlated rays, so these self-differences lie below our",
         "seed-to-seed noise (%.4f) and show the step's own error."
         % s["ours_noise"][s["scene"] == "luneburg_lens"][0], ""]
    hmin = s["step"].min()
    rows = []
    for name in dict.fromkeys(s["scene"]):
        e = [get(name, h, "energy_ratio") for h in (2.0, 1.0, 0.5, 0.25, hmin)]
        rows.append(["`%s`" % name] + ["%.4f" % x for x in e] + ["%.4f" % (2 * e[-1] - get(name, 2 * hmin, "energy_ratio"))])
    L += ["Energy ratio against the truth by StepSize, and its extrapolation to StepSize 0",
          "(first order: 2 E(%g) - E(%g)):" % (hmin, 2 * hmin), ""]
    L += table(["scene", "2", "1", "0.5", "0.25", "%g" % hmin, "extrapolated to 0"], rows)
    L += ["",
          "With the leapfrog step the refracting scenes' energies hardly depend on the step",
          "(within 0.001 from StepSize 2 to %g), so their remaining excess over the truth" % hmin,
          "(`graded_sphere` 4.0%, `luneburg_lens` 3.1% at the default 0.5) is not a marching-step",
          "error. With the Euler step they converged at first order, from 1.0745 (graded_sphere,",
          "Euler step and the old lattice hop rule, StepSize 0.5) to 1.0858 extrapolated to step 0:",
          "its error had partly cancelled the lattice's. The Luneburg focus (brightest voxel of the direct",
          "irradiance) stays %.2f-%.2f voxels from the analytic one at every step."
          % (np.min(s["focus_voxels"][s["focus_voxels"] >= 0]),
             np.max(s["focus_voxels"][s["focus_voxels"] >= 0])), ""]
    return L


def THR_TEXT(t):
    b = t["lattice"] == "blocked"
    g = t["lattice"] == "global"
    thr, steps = t["threshold"][b], t["lattice_steps"][b]
    ratio = t["fluence_deficit"][b][:-1] / thr[:-1]
    est = t["estimated_remaining"][b][:-1] / np.maximum(t["fluence_deficit"][b][:-1], 1e-30)
    m = (thr[:-1] <= 1e-2)
    per_decade = -np.polyfit(np.log10(thr[thr <= 1e-2][:-1]), steps[thr <= 1e-2][:-1], 1)[0]
    per_decade_g = -np.polyfit(np.log10(t["threshold"][g]), t["lattice_steps"][g], 1)[0] if g.any() else float("nan")
    # Diffusion theory: the slowest mode of a sphere of radius R + z_b (z_b = 0.7104 / sigma_t)
    # decays at sigma_a + D (pi / R_e)^2 per unit path, D = 1 / (3 sigma_t); one step = h of path.
    sigma_t, sigma_a, R, h = 14.28571428, 0.014285714, 0.7, 2.0 / 63.0
    Re = R + 0.7104 / sigma_t
    rate = sigma_a + math.pi ** 2 / (3 * sigma_t * Re ** 2)
    predicted = math.log(10) / (rate * h)
    return [
        "The stopping rule is honest: at every threshold from 1e-2 down, the scattered fluence",
        "still missing (against a run to 1e-8) is %.2f-%.2f x the threshold, and the test's own"
        % (ratio[m].min(), ratio[m].max()),
        "estimate of it is within %.0f%% of the real deficit (%.0f%% at 1e-1, where the geometric"
        % (100 * np.abs(est[m] - 1).max(), 100 * abs(est[0] - 1)),
        "tail is not yet set in). The lattice steps grow linearly in log(1 / threshold), %.0f per"
        % per_decade,
        "decade for the blocked lattice and %.0f for the global one: a geometric decay. Diffusion"
        % per_decade_g,
        "theory's slowest mode of this sphere (extrapolated radius R + 0.7104 / sigma_t, decay",
        "sigma_a + pi^2 / (3 sigma_t R_e^2) per unit path, one step = one spacing) predicts %.0f"
        % predicted,
        "steps per decade, %.0f%% from the global lattice's. The blocked lattice needs %.1f x as"
        % (100 * abs(per_decade_g / predicted - 1), per_decade / per_decade_g),
        "many (lattice-boltzmann.md reports about 2.5 x, from the delay at the block interfaces).",
        "The image error against Mitsuba is flat from 1e-3 on (%.4f at 1e-3,"
        % t["rmse"][b][list(thr).index(1e-3)],
        "%.4f at 1e-6): below the filter's default 1e-3 the lattice's stopping is not what limits"
        % t["rmse"][b][list(thr).index(1e-6)],
        "accuracy; the remaining %.1f%% energy deficit of this scene is the solver's bias at 64^3."
        % (100 * (1 - t["energy_ratio"][b][-1])), ""]


CI_TEXT = "\n".join([
    "### In CI",
    "",
    "`RefractiveScatteringCore-TestValidationConvergence-{resolution,stepsize,threshold}` run",
    "subsets of these sweeps and assert (limits from the numbers above):",
    "",
    "* resolution (32^3, 64^3): at 64^3 relative RMSE <= 0.09 (measured 0.0726) and energy within",
    "  0.006 of the continuum (0.9960); the 32^3 RMSE at least 1.5 x the 64^3 one (1.88 x);",
    "  against Mitsuba on the same grid the energy within 0.03 at 64^3 (0.9780) and its error",
    "  at 32^3 at least 1.5 x that at 64^3 (0.9493: 2.3 x).",
    "* stepsize (1, 0.5, 0.25 at 64^3): `sphere_a0950` (n = 1) changes by <= 0.3% in energy",
    "  from StepSize 1 to 0.25 (0.11%) and stays within RMSE 0.065 of Mitsuba (0.047);",
    "  `luneburg_lens` within RMSE 0.10 of its truth at 0.25 (0.0659), and its error against our",
    "  0.25 image falls at least 2 x from StepSize 1 to 0.5 (0.0009 to 0.0002; second order: 5 x).",
    "* threshold (1e-2 ... 1e-6, reference 1e-6): steps grow; the fluence missing within 0.5-1.5 x",
    "  the threshold and the estimate within 10% of it (1e-2 ... 1e-4); steps per decade within",
    "  10% of their mean; at 1e-5 the RMSE and energy against Mitsuba within 1e-4 of 1e-6's;",
    "  RMSE <= 0.09 at 1e-4 (0.0661).",
])


def write_page(lines):
    text = open(page).read() if os.path.exists(page) else ""
    block = "\n".join(lines) + "\n"
    if BEGIN in text and END in text:
        a = text.index(BEGIN)
        b = text.index(END) + len(END)
        text = text[:a] + block.rstrip("\n") + text[b:]
    else:
        text = text.rstrip("\n") + "\n\n" + block
    with open(page, "w") as f:
        f.write(text)
    print("wrote the Convergence section of %s and %s/*.png" % (page, images))


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--run", metavar="BUILD_DIR", help="run the full sweeps first")
    a = ap.parse_args()
    if a.run:
        run(a.run)
    plots()
    write_page(section(read("resolution"), read("stepsize"), read("threshold")))


if __name__ == "__main__":
    main()
