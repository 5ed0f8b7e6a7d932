#!/usr/bin/env bash
# Runs the device bundle (made by scripts/device-check.sh): registers the
# OpenCL drivers it finds, runs the core and device tests and the device
# benchmark, and writes RESULTS/summary.md (devices, tests, benchmark table).
#
#   bash run.sh [--quick] [--local] [--out RESULTS] [--device SPEC]
#
#   --quick   the tests labelled quick and the benchmark at 32^3 (default:
#             every test and the benchmark at 128^3)
#   --local   register the CPU driver (PoCL) instead of the GPU drivers
#   --out     results folder (default: ./results beside this script)
#   --device  the OpenCL device the tests and the benchmark use (as the
#             filter's Device property; default auto: the first GPU)
# Needs bash, coreutils and an OpenCL driver; nothing is installed.
set -uo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
out="$here/results"
quick=0
local_run=0
device=auto
while [ $# -gt 0 ]; do
  case "$1" in
    --quick) quick=1; shift ;;
    --local) local_run=1; shift ;;
    --out) out="$2"; shift 2 ;;
    --device) device="$2"; shift 2 ;;
    *) echo "usage: $0 [--quick] [--local] [--out RESULTS] [--device SPEC]" >&2; exit 2 ;;
  esac
done
mkdir -p "$out"
out="$(cd "$out" && pwd)"
log="$out/run.log"
: >"$log"
say() { echo "$*" | tee -a "$log"; }

# 1. The OpenCL drivers: each vendor library found, as one .icd file per
# driver in a folder of our own (OCL_ICD_VENDORS), and as a list
# (OCL_ICD_FILENAMES, for a Khronos loader found first on the path).
vendors="$out/vendors"
rm -rf "$vendors"
mkdir -p "$vendors"
if [ "$local_run" = 1 ]; then
  names="libpocl.so.2 libpocl.so"
else
  names="libnvidia-opencl.so.1 libamdocl64.so libigdrcl.so"
fi
dirs="/usr/local/nvidia/lib64 /usr/local/nvidia/lib /usr/lib/x86_64-linux-gnu /usr/lib64 /usr/lib
  /usr/local/lib /usr/local/cuda/lib64 /opt/rocm/lib /opt/rocm/opencl/lib"
filenames=""
for name in $names; do
  found=""
  ld_path="${LD_LIBRARY_PATH:-}"
  for d in $dirs ${ld_path//:/ }; do
    if [ -e "$d/$name" ]; then found="$d/$name"; break; fi
  done
  if [ -z "$found" ] && command -v ldconfig >/dev/null; then
    found="$(ldconfig -p 2>/dev/null | awk -v n="$name" '$1 == n {print $NF; exit}')"
  fi
  if [ -n "$found" ]; then
    echo "$found" >"$vendors/${name%%.so*}.icd"
    filenames="${filenames:+$filenames:}$found"
    say "OpenCL driver: $found"
  fi
done
if [ -z "$filenames" ]; then
  say "ERROR: no OpenCL driver found (looked for $names in $dirs and ldconfig)"
  exit 1
fi
export OCL_ICD_VENDORS="$vendors"
export OCL_ICD_FILENAMES="$filenames"
export LD_LIBRARY_PATH="$here/lib${LD_LIBRARY_PATH:+:$LD_LIBRARY_PATH}"
export RS_REGRESSION_BASELINE_DIR="$here/data/RegressionBaseline"
[ "$device" = auto ] || export RS_OPENCL_DEVICE="$device"

# 2. The binaries: the bundled ones, or built here from the bundled sources
# when they cannot start (an older glibc than the build machine's).
bin="$here/bin"
if ! "$bin/RefractiveScatteringBenchmark" --list >"$out/devices.txt" 2>"$out/start.err"; then
  say "the bundled binaries do not start here: $(head -c 300 "$out/start.err")"
  if ! command -v cmake >/dev/null || ! command -v c++ >/dev/null; then
    say "ERROR: no cmake or C++ compiler to build them here"
    exit 1
  fi
  say "building them from the bundled sources"
  gen=()
  command -v ninja >/dev/null && gen=(-G Ninja)
  cmake -S "$here/src" -B "$out/build" "${gen[@]}" -DCMAKE_BUILD_TYPE=Release -DRS_CORE_ONLY=ON \
    -DRS_VALIDATION_TESTS=OFF -DRS_WARNINGS_AS_ERRORS=OFF \
    -DOpenCL_INCLUDE_DIR="$here/src/include" -DOpenCL_LIBRARY="$here/lib/libOpenCL.so.1" \
    -DGLM_INCLUDE_DIRS="$here/src/include" >>"$log" 2>&1 &&
    cmake --build "$out/build" --parallel "$(nproc)" >>"$log" 2>&1 || {
    say "ERROR: the build failed (see $log)"
    exit 1
  }
  bin="$out/build/bin"
  "$bin/RefractiveScatteringBenchmark" --list >"$out/devices.txt" 2>>"$log" || {
    say "ERROR: the benchmark cannot list the OpenCL devices"
    exit 1
  }
fi
say "OpenCL devices:"
sed 's/^/  /' "$out/devices.txt" | tee -a "$log"

# 3. The tests, one at a time, each with its own log.
mkdir -p "$out/tests"
passed=0
failed=0
rows=""
while IFS=$'\t' read -r name labels driver args; do
  case ",$labels," in *,quick,*) ;; *) [ "$quick" = 1 ] && continue ;; esac
  start=$(date +%s.%N)
  # shellcheck disable=SC2086
  timeout 900 "$bin/$driver" $args </dev/null >"$out/tests/$name.log" 2>&1
  rc=$?
  seconds=$(awk -v a="$start" -v b="$(date +%s.%N)" 'BEGIN {printf "%.1f", b - a}')
  if [ $rc = 0 ] && ! grep -q "^ERROR: " "$out/tests/$name.log"; then
    passed=$((passed + 1)); status=passed
  else
    failed=$((failed + 1)); status="FAILED (rc $rc)"
  fi
  rows+="| $name | $labels | $status | $seconds |"$'\n'
  say "$(printf '%-58s %-16s %6s s' "$name" "$status" "$seconds")"
done <"$here/tests.tsv"

# 4. The benchmark.
bench_args=(--out "$out")
[ "$quick" = 1 ] && bench_args+=(--quick)
say "benchmark: RefractiveScatteringBenchmark ${bench_args[*]}"
"$bin/RefractiveScatteringBenchmark" "${bench_args[@]}" </dev/null >"$out/benchmark.log" 2>&1
bench_rc=$?
[ $bench_rc = 0 ] || say "ERROR: the benchmark failed (rc $bench_rc, see benchmark.log)"

{
  echo "# Device bundle results"
  echo
  echo "Commit $(cat "$here/commit.txt"), $(date -u '+%Y-%m-%d %H:%M UTC'), $(uname -srm)."
  echo
  echo "OpenCL devices:"
  echo
  sed 's/^/    /' "$out/devices.txt"
  echo
  echo "## Tests: $passed passed, $failed failed"
  echo
  echo "| test | labels | result | seconds |"
  echo "|---|---|---|---|"
  printf '%s' "$rows"
  echo
  echo "## Benchmark"
  echo
  if [ -f "$out/benchmark.md" ] && [ $bench_rc = 0 ]; then cat "$out/benchmark.md"; else echo "failed (rc $bench_rc)"; fi
} >"$out/summary.md"
say "tests: $passed passed, $failed failed; summary: $out/summary.md"
[ "$failed" = 0 ] && [ $bench_rc = 0 ]
