#!/usr/bin/env bash
# Builds the libFuzzer harnesses (Testing/Fuzz) with clang into ./build-fuzz
# (or $RS_FUZZ_BUILD). Needs clang and libclang-rt-14-dev (scripts/install-deps.sh).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${RS_FUZZ_BUILD:-$root/build-fuzz}"
cxx="$(command -v clang++ || command -v clang++-14)"
mkdir -p "$build"
cmake -S "$root/Testing/Fuzz" -B "$build" -G Ninja -DCMAKE_CXX_COMPILER="$cxx" \
  -DCMAKE_BUILD_TYPE=RelWithDebInfo > "$build/configure.log" 2>&1 ||
  { cat "$build/configure.log"; exit 1; }
cmake --build "$build" --parallel "$(nproc)"
echo "build-fuzzers: $build/FuzzMaterialValidation $build/FuzzOpenVDBReader"
