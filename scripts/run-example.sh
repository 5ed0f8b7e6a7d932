#!/usr/bin/env bash
# Main job: set up, build, and render the built-in example scene (after the
# paper's Fig. 9: a refracting, high-albedo sphere over a checkerboard floor,
# with the caustic it focuses) with pvpython. Writes the image
# out/example/caustics.png and the irradiance volume out/example/caustics.vti
# and prints where they are. Optional arguments: volume resolution (default
# 64) and image size in pixels (default 512).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
bash "$root/scripts/build.sh"
mkdir -p "$root/out/example"
pvpython "$root/Examples/pvpython/render_scene.py" \
  "$root/build/lib/paraview-plugins/RefractiveScattering/RefractiveScattering.so" \
  caustics "$root/out/example" "${1:-64}" "${2:-512}"
