#!/usr/bin/env bash
# Takes the README's GUI screenshot: starts Xvfb and the real paraview GUI on
# gui_scene.py, waits for it to render, dumps the screen (xwd, from x11-apps)
# and converts it to Documentation/images/gui.png.
#   bash Documentation/screenshots/make_screenshots.sh [BUILD_DIR]
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
root="$(cd "$here/../.." && pwd)"
build="${1:-$root/build}"
display=":$(( 200 + RANDOM % 500 ))"
tmp="$(mktemp -d)"
Xvfb "$display" -screen 0 1400x1000x24 -nolisten tcp > "$tmp/xvfb.log" 2>&1 &
xvfb=$!
sleep 2
DISPLAY="$display" RS_PLUGIN="$build/lib/paraview-plugins/RefractiveScattering/RefractiveScattering.so" \
  RS_SOURCE_DIR="$root" paraview --script="$here/gui_scene.py" > "$tmp/paraview.log" 2>&1 &
pv=$!
sleep "${RS_SCREENSHOT_WAIT:-40}"
# Fill the screen with the main window and scroll the Properties panel down
# to the key light's widget.
export DISPLAY="$display"
for w in $(xdotool search --name 'Welcome' || true); do xdotool windowclose "$w" || true; done
sleep 2
win="$(xdotool search --name '^ParaView [0-9]' | head -1)"
xdotool windowmove "$win" 0 0 windowsize "$win" 1400 1000
sleep 5
xdotool mousemove 120 760
for i in 1 2 3 4 5 6; do xdotool click 5; sleep 0.3; done
sleep 5
xwd -root -display "$display" -silent -out "$tmp/screen.xwd"
kill "$pv" || true
kill "$xvfb" || true
pvpython "$here/xwd_to_png.py" "$tmp/screen.xwd" "$root/Documentation/images/gui.png" "${RS_SCREENSHOT_WIDTH:-760}"
if [ -n "${RS_KEEP_XWD:-}" ]; then cp "$tmp/screen.xwd" "$RS_KEEP_XWD"; fi
rm -rf "$tmp"
