#!/usr/bin/env bash
# The main job: installs, builds, then opens the lightlab window where there is a display;
# with none, renders the default scene to lightlab.png and says where it is.
# Extra arguments go to lightlab (for example: scripts/run.sh --stage pisanka).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh release lightlab  # only the program: no tests, no benchmarks
if [ -n "${DISPLAY:-}" ] || [ -n "${WAYLAND_DISPLAY:-}" ]; then
  exec build/release/lightlab "$@"
fi
echo "lightlab: no display (DISPLAY is not set), so rendering the default scene headless instead of opening the window"
exec build/release/lightlab render "$@" -o "$PWD/lightlab.png"
