#!/usr/bin/env bash
# Installs the Debian 12 packages lightlab needs to build, run and test (as root, or with sudo).
# Does nothing when they are all there already.
set -euo pipefail
PACKAGES=(
  build-essential cmake ninja-build pkg-config git ccache
  libglfw3-dev libglm-dev libepoxy-dev libegl-dev libegl1-mesa-dev libgl1-mesa-dri libgl-dev
  libegl1 libegl-mesa0 libgl1 libglx-mesa0
  libpng-dev libgif-dev libwebp-dev libcli11-dev libtomlplusplus-dev
  libimgui-dev libgtest-dev libgmock-dev libbenchmark-dev libstb-dev libtinyobjloader-dev libassimp-dev nlohmann-json3-dev
  xvfb xauth xdotool x11-utils x11-apps x11-xserver-utils twm imagemagick fonts-dejavu-core python3-pil python3-numpy
  clang libclang-rt-14-dev gettext locales
)
# `deps.sh web`: also what the web page needs (Emscripten) and its tests (Chromium, its driver,
# selenium).
if [ "${1:-}" = web ]; then
  PACKAGES+=(emscripten nodejs chromium chromium-driver python3-selenium)
fi
missing=()
for p in "${PACKAGES[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
# The locales the tests run lightlab under (its pictures and numbers must not change with them).
locales() {
  locale -a 2>/dev/null | grep -qx pl_PL.utf8 && locale -a | grep -qx en_US.utf8 && return 0
  local s=""
  [ "$(id -u)" -eq 0 ] || s="sudo"
  $s sed -i -E 's/^# *(pl_PL.UTF-8 UTF-8|en_US.UTF-8 UTF-8)$/\1/' /etc/locale.gen
  $s locale-gen >/dev/null
}
if [ ${#missing[@]} -eq 0 ]; then
  locales
  exit 0
fi
echo "lightlab: installing Debian packages: ${missing[*]}"
SUDO=""
[ "$(id -u)" -eq 0 ] || SUDO="sudo"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
# With their recommended packages: a fresh machine gets what the GL drivers and ImageMagick
# expect to find, not only what they link against.
$SUDO apt-get install -y -qq "${missing[@]}" >/dev/null
locales
