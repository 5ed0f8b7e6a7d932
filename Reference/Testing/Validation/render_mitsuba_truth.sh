#!/usr/bin/env bash
# Creates .venv-mitsuba (ignored by git) with Mitsuba 3 from PyPI and renders
# the truth images into Reference/Testing/Validation/truth/. Arguments go to the script.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../../.." && pwd)"
venv="$root/.venv-mitsuba"
if [ ! -x "$venv/bin/python" ]; then
  python3 -m venv "$venv"
  "$venv/bin/pip" install -q "mitsuba==3.9.1" numpy pillow
fi
exec "$venv/bin/python" "$root/Reference/Testing/Validation/render_mitsuba_truth.py" "$@"
