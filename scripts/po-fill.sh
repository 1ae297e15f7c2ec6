#!/usr/bin/env bash
# Fills po/LANG.po's untranslated messages from other catalogues of the same language (a
# translator's files, an older po/LANG.po): bash scripts/po-fill.sh po/pl.po FILE.po...
set -euo pipefail
target=$1
shift
compendium=()
for f in "$@"; do compendium+=(--compendium="$f"); done
msgmerge --quiet --no-wrap --no-fuzzy-matching --add-location=file --sort-by-file "${compendium[@]}" -o "$target.new" "$target" "$(dirname "$target")/lightlab.pot"
mv "$target.new" "$target"
msgfmt --check --statistics -o /dev/null "$target"
