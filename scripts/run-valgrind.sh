#!/usr/bin/env bash
# valgrind memcheck of the main C++ test executables (Documentation/hardening.md).
# Not part of CI (it takes minutes: PoCL's kernel compiler and the kernels
# themselves run under memcheck). Uses the ordinary build (./build, from
# scripts/build.sh) unless RS_BUILD names another; prints one ERROR SUMMARY
# per test and fails if any reports an error.
#
#   bash scripts/run-valgrind.sh [TestName ...]
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${RS_BUILD:-$root/build}"
if [ ! -x "$build/bin/RefractiveScatteringFilterTests" ]; then
  bash "$root/scripts/build.sh"
fi
logs="$build/valgrind"
mkdir -p "$logs"
# PoCL's kernel cache for the runs under memcheck. PoCL specialises kernels
# for the device it sees, which differs under valgrind, so kernels compiled by
# a plain run are not reused: the first run compiles them with LLVM under
# memcheck (minutes). The cache is kept between runs of this script (later
# runs are faster); RS_VALGRIND_COLD=1 empties it first.
export POCL_CACHE_DIR="$logs/pocl-cache"
if [ "${RS_VALGRIND_COLD:-0}" != 0 ]; then
  rm -rf "$POCL_CACHE_DIR"
fi

tests=("$@")
if [ ${#tests[@]} -eq 0 ]; then
  tests=(Core:TestLightRays Device:TestGradientIndexPath
    Filter:TestRefractiveScatteringBadInput Filter:TestRefractiveScatteringNoDevice
    Filter:TestRefractiveScatteringBeerLambert)
fi

status=0
for entry in "${tests[@]}"; do
  kind="${entry%%:*}" name="${entry#*:}"
  exe="$build/bin/RefractiveScattering${kind}Tests"
  env=()
  if [ "$name" = TestRefractiveScatteringNoDevice ]; then
    mkdir -p "$logs/no-icd"
    env=(OCL_ICD_VENDORS="$logs/no-icd")
  fi
  log="$logs/$name.log"
  t0=$SECONDS
  rc=0
  env "${env[@]}" valgrind --tool=memcheck --error-exitcode=99 --track-origins=yes \
    --leak-check=full --show-leak-kinds=definite --errors-for-leak-kinds=definite \
    --suppressions="$root/Testing/Valgrind/pocl.supp" --num-callers=30 \
    --log-file="$log" "$exe" "$name" > "$log.out" 2>&1 || rc=$?
  summary="$(grep "ERROR SUMMARY" "$log" | tail -1 | sed 's/^==[0-9]*== //')"
  echo "run-valgrind: $name: exit $rc, $summary ($((SECONDS - t0)) s)"
  if [ "$rc" -ne 0 ]; then
    status=1
  fi
done
exit $status
