#!/bin/bash
# Build the student's lab program: bash build.sh OUT_BINARY
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
out="${1:?usage: bash build.sh OUT_BINARY}"
mkdir -p "$(dirname "$out")"
cc -std=c11 -D_POSIX_C_SOURCE=200809L -O2 -Wall -Wextra -o "$out" "$here/student.c" \
    $(pkg-config --cflags --libs glfw3 epoxy libpng) -lm
