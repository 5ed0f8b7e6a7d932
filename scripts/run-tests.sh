#!/usr/bin/env bash
# Set up, build, and run the whole test suite (ctest) on the OpenCL device
# (PoCL's CPU device when there is no GPU), every label (quick, validation,
# python, gui; cmake/rsTestLabels.cmake). Two tests at a time (RS_CTEST_JOBS):
# the tests write distinct files, the .vdb files the pvpython tests read come
# from a fixture, each GUI test starts its own Xvfb, and the latency tests run
# alone (RUN_SERIAL). A second test uses the cores while the first is in a
# single-threaded part (pvpython or Xvfb start-up, a PoCL kernel build).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
bash "$root/scripts/build.sh"
cd "$root/build"
ctest --output-on-failure --timeout 900 -j "${RS_CTEST_JOBS:-2}" "$@"
