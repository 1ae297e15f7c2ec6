#!/usr/bin/env bash
# The main job: installs, builds, then opens the lightlab window where there is a display;
# with none, renders the default scene to lightlab.png and says where it is.
# Extra arguments go to lightlab (for example: scripts/run.sh --stage pisanka).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh release lightlab  # only the program: no tests, no benchmarks
# `lightlab` on the PATH, so that the commands of the README and docs/ run as written.
if [ -w /usr/local/bin ] && { [ ! -e /usr/local/bin/lightlab ] || [ -L /usr/local/bin/lightlab ]; }; then
  ln -sf "$PWD/build/release/lightlab" /usr/local/bin/lightlab
  echo "lightlab: /usr/local/bin/lightlab now calls $PWD/build/release/lightlab" >&2
else
  echo "lightlab: the program is $PWD/build/release/lightlab (put build/release on your PATH to call it lightlab)" >&2
fi
if [ -n "${DISPLAY:-}" ] || [ -n "${WAYLAND_DISPLAY:-}" ]; then
  exec build/release/lightlab "$@"
fi
echo "lightlab: no display (DISPLAY is not set), so rendering the default scene headless instead of opening the window"
exec build/release/lightlab render "$@" -o "$PWD/lightlab.png"
