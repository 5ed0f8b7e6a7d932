#!/usr/bin/env bash
# Runs a command under its own Xvfb for a test: xvfb-run -a with a random
# first display number, so that tests (and other users of the machine)
# starting Xvfb at the same moment do not race for the same display.
# Creating the first GL window on a freshly started Xvfb occasionally aborts
# (vtkXOpenGLRenderWindow::CreateAWindow, seen on this 2-core machine under
# load), and so does, rarely, Xlib on a GLX request ("X Error of failed
# request: GLXBadContext", which ends the process without a test result),
# or the first connection to a just started server fails ("bad X server
# connection", seen at a load average of 9 on 2 cores); only then, the
# command is run again on a new server, up to three times in all.
log="$(mktemp)"
trap 'rm -f "$log"' EXIT
for attempt in 1 2 3; do
  set +e
  xvfb-run -a -n "$(( 100 + RANDOM % 800 ))" -s "-screen 0 1280x1024x24 -nolisten tcp" \
    "$@" 2>&1 | tee "$log"
  rc=${PIPESTATUS[0]}
  set -e
  if [ "$rc" -eq 0 ] || ! grep -qE "CreateAWindow|X Error of failed request|bad X server connection" "$log"; then
    exit "$rc"
  fi
  echo "xvfb-run-test: the GL window could not be created (attempt $attempt)"
  sleep 2
done
exit "$rc"
