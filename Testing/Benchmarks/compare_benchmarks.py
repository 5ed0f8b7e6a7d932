"""Prints the benchmark's table: this build against the build before, side by side.

    pvpython compare_benchmarks.py DIR

Reads DIR/probe.json (the bandwidth probe), DIR/current-*.json and, when
present, DIR/before-*.json (run_benchmarks.py's records), prints one table and
writes DIR/benchmarks.json. Speed-ups are before / current of the same case
measured in the same run; the output difference is the relative RMSE
||a - b|| / ||b|| of the case's saved output (Irradiance for the light pass and
the lattice's scattered irradiance, Radiance for frames).

The lattice's byte model (compulsory traffic of the kernel, per medium site;
the sites of vacuum are not counted):
  Blocked: per launch of S steps it reads P0, P1, P2 (48 B) and the 6 float4
           densities (96 B), writes the densities (96 B), reads and writes the
           fluence and its Kahan term (64 B) and writes the launch's increment
           (16 B): 320 B per site per launch, 320 / S B per site-step.
  Global:  per step it reads the densities (96 B) and P0-P2 (48 B), writes the
           densities (96 B), reads and writes the fluence, its Kahan term and
           the increment (96 B): 336 B per site-step.
"""
import glob
import json
import os
import sys

import numpy as np

STEPS_PER_LAUNCH = 8  # the filter's default StepsPerLaunch
BYTES_PER_SITE_STEP = {"Blocked": 320.0 / STEPS_PER_LAUNCH, "Global": 336.0}

out = sys.argv[1]


def load(name):
    path = os.path.join(out, name + ".json")
    if not os.path.exists(path):
        return None
    with open(path) as fp:
        return json.load(fp)


def load_runs(label):
    """The records of every run_benchmarks.py call of `label`, in section order."""
    records = []
    for section in ("lattice", "light", "camera", "view"):
        for name in sorted(glob.glob(os.path.join(out, "%s-*.json" % label))):
            with open(name) as fp:
                records += [r for r in json.load(fp)["records"] if r["section"] == section]
    return dict(records=records) if records else None


probe = load("probe")
current = load_runs("current")
before = load_runs("before")
if current is None:
    sys.exit("no %s/current.json" % out)
bandwidth = probe["bytes_per_second"] if probe else float("nan")
by_case = {r["case"]: r for r in before["records"]} if before else {}


def rmse(case):
    a = os.path.join(out, "current", case + ".npy")
    b = os.path.join(out, "before", case + ".npy")
    if not (os.path.exists(a) and os.path.exists(b)):
        return float("nan")
    x, y = np.load(a).astype(np.float64), np.load(b).astype(np.float64)
    if x.shape != y.shape:
        return float("nan")
    return float(np.linalg.norm(x - y) / max(np.linalg.norm(y), 1e-300))


if probe:
    print("bandwidth probe: %.2f GB/s on %s (triad, %d MiB buffers, %s)" % (
        bandwidth / 1e9, probe["device"], probe["buffer_bytes"] >> 20, probe["byte_model"]))
rows = []
print("%-30s %10s %10s %8s %10s  %s" % ("case", "before s", "now s", "speedup", "out. diff",
                                          "details"))
for r in current["records"]:
    b = by_case.get(r["case"])
    now = r.get("lattice_seconds") if r["section"] == "lattice" else r["wall_seconds"]
    was = None
    if b:
        was = b.get("lattice_seconds") if r["section"] == "lattice" else b["wall_seconds"]
    details = ""
    if r["section"] == "lattice":
        bps = r["site_steps_per_second"] * BYTES_PER_SITE_STEP[r["mode"]]
        r["fraction_of_probe"] = bps / bandwidth
        details = "%s, %d steps, %.2e site-steps/s, %.1f%% of probe" % (
            r["mode"], r["steps"], r["site_steps_per_second"], 100.0 * r["fraction_of_probe"])
        if b and b.get("mode") != r["mode"]:
            details += " (before: %s, %d steps)" % (b.get("mode"), b.get("steps"))
        if "error_vs_1e-6" in r:
            details += ", error vs 1e-6 %.1e (%d steps)" % (r["error_vs_1e-6"], r["reference_steps"])
    elif r["section"] == "light":
        details = "lattice %.2f s, %d steps" % (r["lattice_seconds"], r["steps"])
    elif r["section"] == "camera":
        details = "view kernel %.3f s, reused %d" % (r["view_seconds"], r["reused"])
    elif r["section"] == "view":
        details = "%.1f fps, image %s" % (r["fps"], r["image_size"])
    r["before_seconds"] = was
    r["speedup"] = was / now if was and now else None
    r["output_difference"] = rmse(r["case"])
    rows.append(r)
    print("%-30s %10s %10.3f %8s %10s  %s" % (
        r["case"], "%.3f" % was if was else "-", now, "%.2f" % r["speedup"] if r["speedup"] else "-",
        "%.1e" % r["output_difference"] if r["output_difference"] == r["output_difference"] else "-",
        details))

with open(os.path.join(out, "benchmarks.json"), "w") as fp:
    json.dump(dict(probe=probe, records=rows), fp, indent=1)
print("wrote", os.path.join(out, "benchmarks.json"))
