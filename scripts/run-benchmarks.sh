#!/usr/bin/env bash
# The benchmark (prints numbers; Documentation/performance.md). Builds this
# checkout and the commit before the performance work (in .bench/, once),
# measures the memory bandwidth of the OpenCL device, then runs each section
# of Testing/Benchmarks/run_benchmarks.py through pvpython with this build and
# with the build before, back to back, and prints one table of times,
# speed-ups and output differences (out/benchmarks/benchmarks.json for plots).
#
#   scripts/run-benchmarks.sh [--quick | --full] [--no-before] [--before COMMIT] [--sections "a b,c"]
#
# --sections: the pvpython calls, space-separated; each runs the comma-joined
# sections of run_benchmarks.py (light and camera share their scenes' light
# passes).
#
# --quick: 32^3 scenes and small images (a smoke run). --full: the lens and
# the cloud at 128^3 too (about 30 minutes today). RS_OPENCL_DEVICE picks
# the device for the probe and the plugin alike.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
before_commit=ea796af # the last commit before the performance work
quick=""
full=""
with_before=1
sections="lattice light,camera view"
while [ $# -gt 0 ]; do
  case "$1" in
    --quick) quick="--quick" ;;
    --full) full="--full" ;;
    --no-before) with_before=0 ;;
    --before) before_commit="$2"; shift ;;
    --sections) sections="$2"; shift ;;
    *) echo "unknown argument $1" >&2; exit 2 ;;
  esac
  shift
done

bash "$root/scripts/build.sh"
plugin_path=lib/paraview-plugins/RefractiveScattering/RefractiveScattering.so
current="$root/build/$plugin_path"
if [ "$with_before" = 1 ]; then
  sha="$(git -C "$root" rev-parse --short "$before_commit")"
  src="$root/.bench/before-$sha"
  if [ ! -f "$src/build/$plugin_path" ]; then
    if [ ! -d "$src" ]; then
      git -C "$root" worktree add --detach "$src" "$sha"
    fi
    bash "$src/scripts/build.sh"
  fi
  before="$src/build/$plugin_path"
fi

out="$root/out/benchmarks"
rm -rf "$out"
mkdir -p "$out"
"$root/build/bin/RefractiveScatteringBandwidthProbe" "${RS_OPENCL_DEVICE:-auto}" \
  "$([ -n "$quick" ] && echo 64 || echo 0)" 10 > "$out/probe.json"
cat "$out/probe.json"
bench="$root/Testing/Benchmarks/run_benchmarks.py"
for section in $sections; do
  run=(pvpython)
  if [[ "$section" == *view* ]]; then
    run=(xvfb-run -a -s "-screen 0 1280x1024x24" pvpython)
  fi
  echo "== $section (this build)"
  "${run[@]}" "$bench" --plugin "$current" --out "$out" --label current $quick $full --sections "$section"
  if [ "$with_before" = 1 ]; then
    echo "== $section (before: $sha)"
    "${run[@]}" "$bench" --plugin "$before" --out "$out" --label before $quick $full --no-reference --sections "$section"
  fi
done
pvpython "$root/Testing/Benchmarks/compare_benchmarks.py" "$out"
