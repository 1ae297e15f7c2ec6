#!/usr/bin/env bash
# Builds the web page (lightlab compiled to WebAssembly with Debian's Emscripten, WebGL 2) into
# build/web/ and serves it on http://127.0.0.1:8080/ (this machine only) until Ctrl+C.
#   bash scripts/web.sh [--port N] [--build-only]
# build/web/ is a folder of static files: any web server can host it (README, "In the browser").
set -euo pipefail
cd "$(dirname "$0")/.."
port=8080
serve=1
while [ $# -gt 0 ]; do
  case "$1" in
    --port)
      [ $# -ge 2 ] || { echo "scripts/web.sh: --port needs a number, 1024..65535" >&2; exit 2; }
      [[ "$2" =~ ^[0-9]+$ ]] && [ "$2" -ge 1024 ] && [ "$2" -le 65535 ] ||
        { echo "scripts/web.sh: --port must be a number in 1024..65535, got '$2'" >&2; exit 2; }
      port=$2
      shift 2 ;;
    --build-only) serve=0; shift ;;
    -h|--help) sed -n '2,5p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) echo "scripts/web.sh: unknown argument '$1' (--port N, --build-only, --help)" >&2; exit 2 ;;
  esac
done
bash scripts/deps.sh web
# Debian's emcc runs under the system node and finds acorn there.
export NODE_PATH=/usr/share/nodejs
emcmake cmake -S web -B build/web-build -G Ninja -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build/web-build
echo "lightlab: the web page is in $(pwd)/build/web ($(du -sh build/web | cut -f1))"
[ "$serve" = 1 ] || exit 0
echo "lightlab: serving it on http://127.0.0.1:$port/ (Ctrl+C stops)"
exec python3 -m http.server "$port" --bind 127.0.0.1 --directory build/web
