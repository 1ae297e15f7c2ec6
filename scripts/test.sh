#!/usr/bin/env bash
# The whole test suite, as CI runs it: installs, builds Release with tests and benchmarks, runs
# every test (core, GL on llvmpipe through EGL, command line, the window under Xvfb), builds the
# web page (Emscripten) and tests it in headless Chromium, then builds with AddressSanitizer +
# UndefinedBehaviorSanitizer and runs them all again, runs the benchmarks once briefly to show
# they work, and finally fuzzes the pattern-file reader, the command-line parser and the scene
# reader (libFuzzer, clang) for 60 s each.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/deps.sh web
jobs=$(nproc)
# Each tier says how long it took (bash's SECONDS), so that a slow one shows in CI's log.
tier_start=$SECONDS
took() { echo "   (took $((SECONDS - tier_start)) s)"; tier_start=$SECONDS; }

# The CI presets are release and sanitize with warnings as errors (build/ci, build/ci-sanitize):
# the build stays free of warnings.
echo "== Release build (warnings are errors) and tests"
cmake --preset ci >/dev/null
cmake --build --preset ci
ctest --preset ci -j "$jobs"

took
echo "== The web page: built with Emscripten, tested in headless Chromium against the native build"
bash scripts/web.sh --build-only
/usr/bin/python3 tests/web/web_test.py build/ci/lightlab

took
echo "== AddressSanitizer + UndefinedBehaviorSanitizer build and tests"
cmake --preset ci-sanitize >/dev/null
cmake --build --preset ci-sanitize
ctest --preset ci-sanitize -j "$jobs"

took
echo "== Benchmarks (a short smoke run; see README for the figures)"
build/ci/bench/lightlab_bench --benchmark_min_time=0.05 --benchmark_filter='BM_MakeEllipsoid/1000/1000|BM_MemsetMeshBytes/1000/1000|BM_RenderFrame'

took
echo "== Fuzzing (libFuzzer, clang: the corpus in fuzz/corpus, then 60 s per target)"
bash scripts/fuzz.sh 60
took
