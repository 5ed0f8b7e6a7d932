#!/usr/bin/env bash
# Main job: set up, build, and compute the irradiance volume of the built-in
# example scene (a scattering sphere and a Luneburg lens under sunlight).
# Writes out/example/irradiance.vti and prints where it is.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
bash "$root/scripts/build.sh"
mkdir -p "$root/out/example"
"$root/build/bin/RefractiveScatteringExample" "$root/out/example/irradiance.vti" "${1:-64}"
