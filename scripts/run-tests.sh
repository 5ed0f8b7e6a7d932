#!/usr/bin/env bash
# Set up, build, and run the whole test suite (ctest) on the OpenCL device
# (PoCL's CPU device when there is no GPU).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
bash "$root/scripts/build.sh"
cd "$root/build"
ctest --output-on-failure --timeout 900 "$@"
