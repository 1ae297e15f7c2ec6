#!/usr/bin/env bash
# The message catalogues (GNU gettext): extracts po/lightlab.pot from the sources (the C++ and the
# page's script) and merges it into every po/LANG.po, whose new messages are then untranslated
# (or fuzzy, where msgmerge guesses) until a translator fills them in:
#   bash scripts/update-po.sh           # po/lightlab.pot and po/*.po brought up to date
#   bash scripts/update-po.sh --check   # exit 1 if po/lightlab.pot is not what the sources give
# A new language: msginit -i po/lightlab.pot -l LANG -o po/LANG.po, translate it, rebuild.
set -euo pipefail
cd "$(dirname "$0")/.."
pot=$(mktemp --suffix=.pot)
trap 'rm -f "$pot" "$pot.js"' EXIT
common=(--from-code=UTF-8 --no-wrap --add-location=file --sort-by-file --add-comments=TRANSLATORS: --package-name=lightlab
        --package-version=0.1.0 --msgid-bugs-address=lightlab --copyright-holder="the lightlab authors")
# The C++: tr, trc (a context first), trn (singular, plural), N_ and NC_ (in tables).
xgettext "${common[@]}" --language=C++ --keyword= --keyword=tr --keyword=trc:1c,2 --keyword=trn:1,2 \
  --keyword=N_ --keyword=NC_:1c,2 --flag=fill:1:c-format -o "$pot" $(git ls-files 'src/*.cpp' 'src/*.h' 'web/main.cpp' | sort)
# The parameters' and the lights' names, which the panels show as their labels (trc("parameter",
# name)): taken from the table's rows, as if each were marked there.
names=$(mktemp -d)
trap 'rm -f "$pot" "$pot.js"; rm -rf "$names"' EXIT
for table in src/core/Parameters.cpp src/core/LightSpec.cpp; do
  mkdir -p "$names/$(dirname "$table")"
  grep -o '{\.name = "[a-z0-9-]*"' "$table" | sed 's/{\.name = \(".*"\)/NC_("parameter", \1);/' > "$names/$table"
done
(cd "$names" && xgettext "${common[@]}" --language=C++ --keyword= --keyword=NC_:1c,2 -j -o "$pot" src/core/Parameters.cpp src/core/LightSpec.cpp)
# The page's script: tr and trc, as in the C++.
xgettext "${common[@]}" --language=JavaScript --keyword= --keyword=tr --keyword=trc:1c,2 -j -o "$pot" web/page.js
# The header's date changes with every extraction: the check compares the rest.
strip() { grep -v '^"POT-Creation-Date:' "$1"; }
if [ "${1:-}" = --check ]; then
  if ! diff -u <(strip po/lightlab.pot) <(strip "$pot") > /dev/null; then
    diff -u <(strip po/lightlab.pot) <(strip "$pot") | head -40
    echo "po/lightlab.pot is not what the sources give: run bash scripts/update-po.sh and translate what is new"
    exit 1
  fi
  exit 0
fi
if [ -f po/lightlab.pot ] && diff -q <(strip po/lightlab.pot) <(strip "$pot") > /dev/null; then
  echo "po/lightlab.pot: up to date"
else
  cp "$pot" po/lightlab.pot
  echo "po/lightlab.pot: $(grep -c '^msgid ' po/lightlab.pot) messages (the header's included)"
fi
for po in po/*.po; do
  msgmerge --quiet --update --backup=none --no-wrap --no-fuzzy-matching --add-location=file --sort-by-file "$po" po/lightlab.pot
  printf '%s: ' "$po"
  msgfmt --check --statistics -o /dev/null "$po"
done
