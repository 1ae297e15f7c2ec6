#!/usr/bin/env bash
# The libFuzzer targets (fuzz/): builds them with clang (preset fuzz: ASan + UBSan, every library
# instrumented), then for each target
#   1. replays every input of its corpus in the repository (fuzz/corpus/TARGET) once: the shipped
#      presets, the README's command lines and every input that once failed;
#   2. fuzzes for SECONDS (default 60) from a copy of that corpus in a temporary folder, so that
#      the repository's corpus does not grow.
# Fails on any crash, hang, leak, sanitizer report or broken message rule, printing the input
# (escaped) and where it was saved; a clean run prints one line per target.
# Usage: scripts/fuzz.sh [SECONDS]
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-60}
if ! [[ $seconds =~ ^[0-9]+$ ]] || [ "$seconds" -lt 1 ]; then
  echo "usage: scripts/fuzz.sh [SECONDS]  (whole seconds of fuzzing per target, default 60)" >&2
  exit 2
fi
bash scripts/deps.sh
cmake --preset fuzz >/dev/null
cmake --build --preset fuzz

bin=build/fuzz/fuzz
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
work=$(mktemp -d "${TMPDIR:-/tmp}/lightlab-fuzz.XXXXXX")
failed=0
# What each run must not print (a sanitizer may report and still exit 0 with some options).
reports='ERROR: (AddressSanitizer|LeakSanitizer|UndefinedBehaviorSanitizer|libFuzzer)|runtime error:|lightlab fuzz:|ALARM: working on the last Unit|out-of-memory|terminate called'

# The input in a file, printable: every byte outside ASCII 0x20..0x7e as \xNN (\x00 separates
# the command line's arguments), cut at 2000 bytes.
show() {
  local size
  size=$(wc -c <"$1")
  echo "  input ($size bytes, escaped):"
  head -c 2000 "$1" | od -An -v -tx1 | awk '
    BEGIN { for (i = 0; i < 256; i++) code[sprintf("%02x", i)] = i }
    { for (i = 1; i <= NF; i++) { c = code[$i]
        if (c >= 32 && c < 127 && c != 92) printf "%c", c; else printf "\\x%s", $i } }
    END { print "" }' | fold -w 120 | sed 's/^/    /'
  [ "$size" -le 2000 ] || echo "    ... (cut at 2000 bytes)"
}

# The lines of a log that say what went wrong.
why() { grep -E "$reports|^SUMMARY|^ +#[0-3] " "$1" | head -n 12 | cut -c1-300 | sed 's/^/  /'; }

# Every file of the corpus on its own, so that each failing one is named (and listed in
# $work/TARGET-failing, left out of the fuzzing that follows).
replay() {
  local target=$1 corpus=$2 log=$work/$1-replay.log n=0 bad=0
  : >"$work/$target-failing"
  for input in "$corpus"/*; do
    n=$((n + 1))
    if ! timeout 120 "$bin/lightlab_fuzz_$target" -timeout=10 -rss_limit_mb=2048 -close_fd_mask=1 "$input" >"$log" 2>&1 ||
       grep -Eq "$reports" "$log"; then
      bad=$((bad + 1))
      echo "$input" >>"$work/$target-failing"
      echo "lightlab fuzz: $target: $input fails:"
      why "$log"
      show "$input"
    fi
  done
  if [ "$bad" -gt 0 ]; then
    echo "lightlab fuzz: $target: $bad of $n corpus inputs fail (replay one: $bin/lightlab_fuzz_$target FILE)"
    return 1
  fi
  echo "  $target: $n corpus inputs replayed, none fails"
}

fuzz() {
  local target=$1 corpus=$2 maxlen=$3 dir=$work/$1
  mkdir -p "$dir/corpus" "$dir/artifacts"
  for input in "$corpus"/*; do
    grep -qxF "$input" "$work/$target-failing" || cp "$input" "$dir/corpus/"
  done
  [ "$target" != pattern ] || cp patterns/*.toml "$dir/corpus/"  # presets added since the corpus was seeded
  [ "$target" != scene ] || cp scenes/*.toml "$dir/corpus/"      # the README's scenes
  local log=$dir/fuzz.log rc=0
  timeout $((seconds + 300)) "$bin/lightlab_fuzz_$target" "$dir/corpus" -dict="fuzz/$target.dict" \
    -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -max_len="$maxlen" -close_fd_mask=1 \
    -print_final_stats=1 -artifact_prefix="$dir/artifacts/" >"$log" 2>&1 || rc=$?
  local artifacts
  artifacts=$(find "$dir/artifacts" -type f | sort)
  if [ "$rc" -ne 0 ] || [ -n "$artifacts" ] || grep -Eq "$reports" "$log"; then
    echo "lightlab fuzz: $target: fuzzing failed (exit status $rc); the log: $log"
    why "$log"
    for a in $artifacts; do
      echo "  artifact: $a (to keep it: copy it into $corpus/ with a name that says what fails)"
      show "$a"
    done
    [ -n "$artifacts" ] || [ "$rc" -ne 124 ] || echo "  (killed by timeout after $((seconds + 300)) s: a hang libFuzzer could not catch)"
    return 1
  fi
  local runs secs
  runs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -n 1)
  secs=$(sed -n 's/^Done [0-9]* runs in \([0-9]*\) second.*/\1/p' "$log" | tail -n 1)
  echo "  $target: ${runs:-?} executions in ${secs:-$seconds} s, corpus $(find "$dir/corpus" -type f | wc -l) inputs, no failure"
}

# One target: its replay, then its fuzzing from the inputs that pass (to find what else fails);
# what it prints into $work/TARGET.out, its status into $work/TARGET.status.
target() {
  local status=0
  { replay "$1" "fuzz/corpus/$1" || status=1
    fuzz "$1" "fuzz/corpus/$1" "$2" || status=1; } >"$work/$1.out" 2>&1
  echo "$status" >"$work/$1.status"
}
# The targets run side by side, as many at once as there are cores (each libFuzzer run is one
# thread): every target still fuzzes for SECONDS, in less time on the clock.
echo "Fuzzing: replaying fuzz/corpus, then $seconds s per target, $(nproc) at a time"
for spec in "pattern 16384" "cmdline 4096" "scene 8192" "address 8192"; do
  while [ "$(jobs -rp | wc -l)" -ge "$(nproc)" ]; do wait -n || true; done
  target $spec &
done
wait
for name in pattern cmdline scene address; do
  cat "$work/$name.out"
  [ "$(cat "$work/$name.status" 2>/dev/null)" = 0 ] || failed=1
done
if [ "$failed" -ne 0 ]; then
  echo "lightlab fuzz: FAILED (logs and artifacts kept in $work)"
  exit 1
fi
rm -rf "$work"
