#!/usr/bin/env bash
# Regenerates Documentation/validation.md and its images from a build of the
# tests (default: build/): our images against the truth of every validation
# scene and our fluence against the reference renderer (make_validation_page.py),
# the paper's Figs. 6 and 7 (make_paper_figures.py) and the convergence studies
# (make_convergence_plots.py --run: the full sweeps, about 5 minutes on 2 cores).
# About 8 minutes in all on a 2-core machine; the truth itself is not re-rendered
# (Reference/Testing/Validation/render_mitsuba_truth.sh does that).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="$(cd "${1:-$root/build}" && pwd)"
pvpython "$root/Reference/Testing/Validation/make_validation_page.py" "$build"
pvpython "$root/Reference/Testing/Validation/make_paper_figures.py" "$build"
/usr/bin/python3 "$root/Reference/Testing/Validation/make_convergence_plots.py" --run "$build"
