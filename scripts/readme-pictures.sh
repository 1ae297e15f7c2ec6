#!/usr/bin/env bash
# Prints the picture commands of the README and the docs, one a line, exactly as they are shown:
# every inline code span of the form `lightlab render OPTIONS -o docs/NAME.png`, in README.md
# and docs/*.md. scripts/make-docs.sh runs them to make the pictures;
# tests/docs/readme_pictures_test.sh runs them to check the pictures in docs/ are what they claim
# to be. A picture keeps its command beside it, in whichever page shows it.
# Usage: scripts/readme-pictures.sh [FILE.md...]   (default: README.md and docs/*.md beside scripts/)
#
# A picture command must stand on one line, end in `-o docs/NAME.png`, and consist of plain words
# (letters, digits and , . _ / = - only): its consumers split it at spaces and never hand it to a
# shell. Exits 1, naming the line, for a command that breaks these rules, for two commands that
# write one picture, and when there is no picture command at all.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
if [ $# -eq 0 ]; then set -- "$root/README.md" "$root"/docs/*.md; fi
for page in "$@"; do [ -f "$page" ] || { echo "readme-pictures: no file $page" >&2; exit 1; }; done

awk '
function fail(msg) { printf "readme-pictures: %s:%d: %s\n", FILENAME, FNR, msg > "/dev/stderr"; bad = 1 }
FNR == 1 { fenced = 0 }
/^[ \t]*(```|~~~)/ { fenced = !fenced; next }  # commands in fenced blocks are examples, not pictures
fenced { next }
{
    rest = $0
    while ((start = index(rest, "`")) > 0) {
        rest = substr(rest, start + 1)
        stop = index(rest, "`")
        if (stop == 0) {
            if (rest ~ /^lightlab render/ && rest ~ /docs\//) fail("a picture command must stand on one line")
            break
        }
        span = substr(rest, 1, stop - 1)
        rest = substr(rest, stop + 1)
        if (span !~ /^lightlab render/ || span !~ /docs\//) continue
        if (span !~ /^lightlab render( [-A-Za-z0-9,._\/=]+)* -o docs\/[-A-Za-z0-9._]+\.png$/) {
            fail("not a picture command (`lightlab render OPTIONS -o docs/NAME.png`, plain words): " span)
            continue
        }
        picture = span
        sub(/.* -o /, "", picture)
        if (picture in seen) { fail(picture " is written by two commands (the other at " seen[picture] ")"); continue }
        seen[picture] = FILENAME ":" FNR
        out[++count] = span
    }
}
END {
    if (count == 0 && !bad) { printf "readme-pictures: no picture command (`lightlab render OPTIONS -o docs/NAME.png`) in the pages given\n" > "/dev/stderr"; bad = 1 }
    if (!bad) for (i = 1; i <= count; i++) print out[i]
    exit bad
}' "$@"
