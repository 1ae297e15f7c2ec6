#!/usr/bin/env bash
# Pictures and numbers do not change with the locale: under C, pl_PL.UTF-8 and en_US.UTF-8 (each
# as LC_ALL and as LANG) `render` writes the same PNG bytes, `export` the same OBJ, `probe` and
# `check --json` (in English, --lang en) the same text; a Polish locale still reads 0.5 as 0.5
# and refuses 0,5; and the Polish probe holds the same numbers as the English one.
# Usage: locale_test.sh PATH/TO/lightlab
set -euo pipefail
bin=$(readlink -f "$1")
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
for locale in pl_PL.UTF-8 en_US.UTF-8; do
    locale -a | grep -qix "${locale/UTF-8/utf8}" || fail "the locale $locale is not installed (bash scripts/deps.sh generates it)"
done
scene=(--stage pisanka --rotate-x 15 --rotate-y 25 --ambient 0.35 --light-dir 0.5,-1,0.25 --width 320 --height 240)
lights=(--stage lights --rotate-x 20 --rotate-y 30 --specular 0.6 --shininess 12.5 --gamma 2.2 --width 320 --height 240)
run() {  # run NAME LOCALE_VARIABLE LOCALE ARGS...
    local name=$1 variable=$2 locale=$3
    shift 3
    env -u LANGUAGE -u LC_ALL -u LC_MESSAGES -u LANG -u LC_NUMERIC "$variable=$locale" "$bin" "$@" > "$work/$name.out" 2> "$work/$name.err" \
        || { cat "$work/$name.err"; fail "$* under $variable=$locale"; }
}
n=0
for variable in LC_ALL LANG; do
    for locale in C pl_PL.UTF-8 en_US.UTF-8; do
        id="$variable-$locale"
        run "$id-render" "$variable" "$locale" render "${scene[@]}" -o "$work/$id.png"
        run "$id-lights" "$variable" "$locale" render "${lights[@]}" --lang en -o "$work/$id-lights.png"
        run "$id-export" "$variable" "$locale" export --object hugelschaffer --egg-preset hen --stacks 12 --slices 10 --scale 1.5 -o "$work/$id.obj"
        run "$id-probe" "$variable" "$locale" probe "${lights[@]}" --at 160,120 --lang en
        run "$id-check" "$variable" "$locale" check "$work/LC_ALL-C.png" "${scene[@]}" --json --lang en
        for f in "$id.png" "$id-lights.png" "$id.obj" "$id-probe.out" "$id-check.out"; do
            base=${f/$id/LC_ALL-C}
            cmp -s "$work/$base" "$work/$f" || fail "$f differs from $base: the locale changed lightlab's output"
            n=$((n + 1))
        done
    done
done
grep -q '0\.' "$work/LC_ALL-C-probe.out" || fail "the probe wrote no decimal number"
grep -q '"correct"\|correct' "$work/LC_ALL-C-check.out" || fail "check --json said nothing of the picture"
# 0.35 was read as 0.35 under pl_PL.UTF-8 (the pictures above are the same bytes); a comma is no
# decimal point in any locale.
if LC_ALL=pl_PL.UTF-8 "$bin" render --ambient 0,35 -o "$work/comma.png" 2> "$work/comma.err"; then fail "--ambient 0,35 was taken"; fi
grep -q -- "--ambient" "$work/comma.err" || fail "the refusal of 0,35 does not name --ambient: $(cat "$work/comma.err")"
[ ! -e "$work/comma.png" ] || fail "a refused render wrote its file"
# The Polish probe: other words, the same numbers in the same order.
run probe-pl LC_ALL C probe "${lights[@]}" --at 160,120 --lang pl
cmp -s "$work/probe-pl.out" "$work/LC_ALL-C-probe.out" && fail "the probe in Polish is the English text"
numbers() { grep -oE '[-+]?[0-9]+\.[0-9]+' "$1"; }
diff <(numbers "$work/LC_ALL-C-probe.out") <(numbers "$work/probe-pl.out") > "$work/numbers.diff" \
    || { head "$work/numbers.diff"; fail "the Polish probe's numbers are not the English probe's"; }
echo "PASS: $n outputs identical under C, pl_PL.UTF-8 and en_US.UTF-8; 0.35 read, 0,35 refused; the Polish probe's $(numbers "$work/probe-pl.out" | wc -l) numbers are the English ones"
