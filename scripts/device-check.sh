#!/usr/bin/env bash
# The device bundle: the VTK-free layers (Core, Device, Reference), their
# tests and the device benchmark, built here and packed with the OpenCL ICD
# loader into one folder that runs on a GPU compute node with only a driver
# (no ParaView, no network, no package installation).
#
#   bash scripts/device-check.sh [--bundle DIR] [--local] [--full]
#
#   --bundle DIR  where the bundle goes (default out/device-bundle); at most 64 MiB
#   --local       then run it here, on the CPU's OpenCL driver (PoCL), at the
#                 bundle's --quick size: the CI proof that it runs (results in
#                 DIR/results)
#   --full        with --local: every test and the full-size benchmark
#
# On the node: `bash DIR/run.sh [--quick] [--out RESULTS]` (DIR/README.md).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
bundle="$root/out/device-bundle"
local_run=0
full=0
while [ $# -gt 0 ]; do
  case "$1" in
    --bundle) bundle="$(mkdir -p "$2" && cd "$2" && pwd)"; shift 2 ;;
    --local) local_run=1; shift ;;
    --full) full=1; shift ;;
    *) echo "usage: $0 [--bundle DIR] [--local] [--full]" >&2; exit 2 ;;
  esac
done

build="$bundle-build"
# Static libstdc++ and libgcc: the node's C++ runtime may be older or newer
# than this machine's; glibc stays dynamic (the binaries need the glibc they
# were linked against or newer; run.sh rebuilds from the bundled sources
# where that fails).
cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release -DRS_CORE_ONLY=ON \
  -DRS_VALIDATION_TESTS=OFF -DCMAKE_EXE_LINKER_FLAGS="-static-libstdc++ -static-libgcc" >/dev/null
cmake --build "$build" --parallel "$(nproc)" >"$build.log" 2>&1 || { tail -30 "$build.log"; exit 1; }

rm -rf "$bundle"
mkdir -p "$bundle/bin" "$bundle/lib" "$bundle/data" "$bundle/src/include"
cp "$build"/bin/RefractiveScattering* "$bundle/bin/"
strip "$bundle"/bin/*
# The ICD loader (ocl-icd: OCL_ICD_VENDORS and OCL_ICD_FILENAMES select the drivers).
loader="$(readlink -f "$(ldd "$build/bin/RefractiveScatteringDeviceTests" | awk '/libOpenCL/ {print $3}')")"
cp "$loader" "$bundle/lib/libOpenCL.so.1"
cp -r "$root/Testing/Data/RegressionBaseline" "$bundle/data/"

# The tests to run there: name, label, driver, arguments (from ctest, the
# drivers' tests only; the include-rule check reads the source tree).
ctest --test-dir "$build" --show-only=json-v1 | python3 -c '
import json, os, sys
for t in json.load(sys.stdin)["tests"]:
    cmd = t.get("command") or []
    if not cmd or os.path.dirname(cmd[0]) != sys.argv[1]:
        continue
    labels = next((p["value"] for p in t.get("properties", []) if p["name"] == "LABELS"), ["quick"])
    print("\t".join([t["name"], ",".join(labels), os.path.basename(cmd[0])] + cmd[1:]))
' "$build/bin" >"$bundle/tests.tsv"

# The sources of the same layers, for a build on the node where the binaries
# cannot run (an older glibc), with the OpenCL and GLM headers they need.
for d in Core Device Reference cmake Testing/Benchmarks Testing/Data/RegressionBaseline; do
  mkdir -p "$bundle/src/$d"
  cp -r "$root/$d/." "$bundle/src/$d/"
done
cp "$root/CMakeLists.txt" "$bundle/src/"
rm -rf "$bundle/src/Reference/Testing/Validation"
cp -r /usr/include/CL "$bundle/src/include/"
cp -r /usr/include/glm "$bundle/src/include/"
(cd "$root" && git rev-parse --short HEAD 2>/dev/null || echo unknown) >"$bundle/commit.txt"
cp "$root/scripts/device-bundle/run.sh" "$root/scripts/device-bundle/README.md" "$bundle/"
chmod +x "$bundle/run.sh"

size_kib=$(du -sk "$bundle" | cut -f1)
echo "device bundle: $bundle, $((size_kib / 1024)) MiB, $(wc -l <"$bundle/tests.tsv") tests, commit $(cat "$bundle/commit.txt")"
if [ "$size_kib" -gt $((64 * 1024)) ]; then
  echo "ERROR: the bundle is larger than 64 MiB" >&2
  exit 1
fi

if [ "$local_run" = 1 ]; then
  args=(--local --out "$bundle/results")
  [ "$full" = 1 ] || args+=(--quick)
  bash "$bundle/run.sh" "${args[@]}"
fi
