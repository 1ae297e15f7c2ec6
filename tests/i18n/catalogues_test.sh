#!/usr/bin/env bash
# Every catalogue (po/LANG.po) valid and complete: msgfmt --check passes and counts no
# untranslated and no fuzzy message; and po/lightlab.pot is what xgettext extracts from the
# sources now (a message added, changed or removed in the code is in the template, and so, by the
# first check, translated).
# Usage: catalogues_test.sh REPOSITORY
set -euo pipefail
cd "$1"
fail() { echo "FAIL: $*"; exit 1; }
ls po/*.po > /dev/null || fail "no catalogue in po/"
template=$(grep -c '^msgid ' po/lightlab.pot)
for po in po/*.po; do
    stats=$(LC_ALL=C msgfmt --check --statistics -o /dev/null "$po" 2>&1) || fail "$po: msgfmt --check: $stats"
    case "$stats" in *untranslated*|*fuzzy*) fail "$po: $stats (bash scripts/update-po.sh, then translate them)" ;; esac
    translated=$(echo "$stats" | grep -oE '^[0-9]+')
    [ "$translated" -eq $((template - 1)) ] || fail "$po translates $translated messages, the template has $((template - 1))"
    echo "$po: $stats"
done
bash scripts/update-po.sh --check || fail "po/lightlab.pot is out of date"
echo "PASS: every catalogue complete; the template up to date ($((template - 1)) messages)"
