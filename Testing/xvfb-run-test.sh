#!/usr/bin/env bash
# Runs a command under its own Xvfb for a test: xvfb-run -a with a random
# first display number, so that tests (and other users of the machine)
# starting Xvfb at the same moment do not race for the same display.
exec xvfb-run -a -n "$(( 100 + RANDOM % 800 ))" -s "-screen 0 1280x1024x24 -nolisten tcp" "$@"
