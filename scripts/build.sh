#!/usr/bin/env bash
# Configures and builds lightlab in build/ (Release), after installing what it needs.
# Usage: scripts/build.sh [PRESET [TARGET...]]   (presets: release, debug, sanitize, ci, ci-sanitize;
# see CMakePresets.json). With targets, builds only those (scripts/run.sh builds only lightlab).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/deps.sh
preset=${1:-release}
shift || true
cmake --preset "$preset" >/dev/null
if [ $# -gt 0 ]; then
  cmake --build --preset "$preset" --target "$@"
else
  cmake --build --preset "$preset"
fi
