#!/usr/bin/env bash
# The test suite a second time, built with AddressSanitizer and
# UndefinedBehaviorSanitizer (RS_SANITIZE=ON) into ./build-asan, then a short
# libFuzzer run. Documentation/hardening.md explains every option below. The
# tests labelled `validation` (cmake/rsTestLabels.cmake: long comparisons with
# the reference renderer and the Mitsuba truth, convergence studies) run only
# in the normal build (scripts/run-tests.sh): they exercise the same code as
# the quick tests, at sizes that take minutes under the sanitizers.
#
#   bash scripts/run-sanitized-tests.sh            # all of it
#   RS_FUZZ_RUNS=0 bash scripts/run-sanitized-tests.sh   # without the fuzz run
#
# Any sanitizer report fails the run: halt_on_error makes the process exit
# non-zero, and the tests' FAIL_REGULAR_EXPRESSION matches "AddressSanitizer".
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${RS_ASAN_BUILD:-$root/build-asan}"
start=$SECONDS

bash "$root/scripts/install-deps.sh"
mkdir -p "$build"
cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DRS_SANITIZE=ON \
  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1 -DNDEBUG" -DCMAKE_C_FLAGS_RELWITHDEBINFO="-O1 -g1 -DNDEBUG" \
  -DRS_VALIDATION_TESTS=OFF \
  > "$build/configure.log" 2>&1 || { cat "$build/configure.log"; exit 1; }
cmake --build "$build" --parallel "$(nproc)"
echo "run-sanitized-tests: built in $((SECONDS - start)) s"

# A fresh PoCL kernel cache: every OpenCL program is compiled by PoCL in this
# run (so its LLVM runs inside the sanitized processes), whatever ran before.
export POCL_CACHE_DIR="$build/pocl-cache"
rm -rf "$POCL_CACHE_DIR"
mkdir -p "$POCL_CACHE_DIR"

# UBSan: stop at the first finding, with a stack (the code is also built with
# -fno-sanitize-recover=undefined, so a finding aborts the process).
export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1"
# The tests labelled python or gui (pvpython, the ParaView GUI, the pvpython
# examples) load the plugin into uninstrumented executables; the quick tests
# run instrumented executables.
# Runs in the normal build only: its corrupt .vdb files make libopenvdb's
# blosc reader request up to 2^54 bytes. The normal build's operator new
# throws std::bad_alloc, which the reader turns into an error (asserted by
# this test); ASan's operator new aborts on such a request instead and cannot
# be made to throw (Documentation/hardening.md).
normal_build_only="TestOpenVDBReaderCorrupt"

# 1. Instrumented executables (core, filter and abort tests, the C++ example,
#    format and no-VTK checks), with leak detection: leaks inside PoCL/LLVM
#    are suppressed (Testing/Sanitizers/lsan.supp), the project's are errors.
cd "$build"
run_instrumented() {
  ASAN_OPTIONS="halt_on_error=1:detect_leaks=1:abort_on_error=0:strict_string_checks=1:detect_stack_use_after_return=1:check_initialization_order=1" \
  LSAN_OPTIONS="suppressions=$root/Testing/Sanitizers/lsan.supp:print_suppressions=0" \
    ctest --output-on-failure --timeout 600 -j "${RS_CTEST_JOBS:-2}" "$@"
}
# LeakSanitizer's own tracer can crash while it stops the process's threads
# (PoCL's workers among them) for the leak check at exit: "Tracer caught
# signal 11" and "LeakSanitizer has encountered a fatal error", an internal
# failure of the checker that says nothing about the code. Tests that failed
# only so run again, up to twice; any other failure fails the run.
lsan_only_failures() {
  local lsan other
  lsan="$(awk '/^[0-9]+\/[0-9]+ Testing: /{name=$3}
               /LeakSanitizer has encountered a fatal error/{print name}' \
    Testing/Temporary/LastTest.log | sort -u)"
  other="$(cut -d: -f2- Testing/Temporary/LastTestsFailed.log | sort -u | comm -23 - <(echo "$lsan"))"
  if [ -n "$other" ]; then
    echo "run-sanitized-tests: failed: $other"
    return 1
  fi
  echo "run-sanitized-tests: LeakSanitizer's tracer failed in: $lsan; running it again"
}
if ! run_instrumented -LE "validation|python|gui|bundle" -E "$normal_build_only"; then
  lsan_only_failures
  if ! run_instrumented --rerun-failed; then
    lsan_only_failures
    run_instrumented --rerun-failed
  fi
fi

# 2. pvpython and paraview: the ASan runtime must come first in the library
#    list, so it is preloaded (the plugin links it, but an executable that
#    does not would load it too late). Leak detection is off: at exit these
#    processes leak ~3 MB of Python, MPI (pmix, hwloc), loguru and ParaView
#    Remoting objects, none of it allocated by the plugin (which the C++
#    tests above check for leaks).
LD_PRELOAD="$(gcc -print-file-name=libasan.so)" \
ASAN_OPTIONS="halt_on_error=1:detect_leaks=0" \
  ctest --output-on-failure --timeout 600 -j "${RS_CTEST_JOBS:-2}" -L "python|gui" -LE validation
echo "run-sanitized-tests: sanitized tests passed after $((SECONDS - start)) s"

# 3. A short fuzz run of the material-validation harness (libFuzzer, clang),
#    seeded with the reproducers of the known findings (Testing/Fuzz/known).
runs="${RS_FUZZ_RUNS:-100000}"
if [ "$runs" != 0 ]; then
  RS_FUZZ_BUILD="$root/build-fuzz" bash "$root/scripts/build-fuzzers.sh"
  corpus="$root/build-fuzz/corpus-ci"
  mkdir -p "$corpus"
  rm -f "$root"/build-fuzz/crash-* "$root"/build-fuzz/timeout-* "$root"/build-fuzz/oom-*
  # A finding prints the harness's message, the reproducer and its decoded input.
  if ! (cd "$root/build-fuzz" && ./FuzzMaterialValidation -runs="$runs" -seed=1 -print_final_stats=1 \
    -rss_limit_mb=2048 -timeout=25 -artifact_prefix="$root/build-fuzz/" "$corpus" "$root/Testing/Fuzz/known" \
    > "$root/build-fuzz/fuzz-ci.log" 2>&1); then
    grep -E "FuzzMaterialValidation:|runtime error|ERROR|SUMMARY|Test unit written|^stat::" "$root/build-fuzz/fuzz-ci.log"
    for unit in "$root"/build-fuzz/crash-* "$root"/build-fuzz/timeout-* "$root"/build-fuzz/oom-*; do
      [ -f "$unit" ] || continue
      echo "run-sanitized-tests: fuzz finding $unit (base64: $(base64 -w0 "$unit"))"
      (cd "$root/build-fuzz" && RS_FUZZ_PRINT=1 ./FuzzMaterialValidation "$unit" 2>&1 | grep -vE "^ +#|^INFO" | head -40) || true
    done
    exit 1
  fi
  grep -E "DONE|^stat::" "$root/build-fuzz/fuzz-ci.log"
  echo "run-sanitized-tests: fuzzing done after $((SECONDS - start)) s"
fi
echo "run-sanitized-tests: OK ($((SECONDS - start)) s)"
