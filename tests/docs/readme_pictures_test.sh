#!/usr/bin/env bash
# Every picture the README and docs/*.md show is what its command draws: each command
# `lightlab render OPTIONS -o docs/NAME.png` of those pages (as scripts/readme-pictures.sh extracts
# them) is run again into a temporary folder and compared with docs/NAME.png, pixel for pixel
# (same size, ImageMagick's absolute error count 0). Also: every docs/*.png picture a page shows
# exists, and has its command in the page that shows it or, for the montaged galleries, in
# scripts/make-docs.sh; and docs/options.md is what `lightlab help options` prints now.
# Fails when a picture differs, is missing, or when the pages have no picture command at all.
# On failure the rendered pictures and a diff image are kept, and their folder is named.
# Usage: readme_pictures_test.sh PATH/TO/lightlab SOURCE-DIR
set -uo pipefail
[ $# -eq 2 ] || { echo "usage: $0 PATH/TO/lightlab SOURCE-DIR" >&2; exit 2; }
bin=$(readlink -f "$1")
src=$(readlink -f "$2")
readme=$src/README.md
[ -x "$bin" ] || { echo "FAIL: $1 is not an executable lightlab" >&2; exit 1; }
[ -f "$readme" ] || { echo "FAIL: no README.md in $src" >&2; exit 1; }
for tool in compare identify; do
    command -v "$tool" >/dev/null || { echo "FAIL: $tool is not installed (apt-get install imagemagick)" >&2; exit 1; }
done

work=$(mktemp -d)
keep=0
trap '[ "$keep" = 1 ] || rm -rf "$work"' EXIT
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }

pages=("$readme" "$src"/docs/*.md)
if ! commands=$(bash "$src/scripts/readme-pictures.sh" "${pages[@]}" 2>"$work/extract.log"); then
    sed 's/^/FAIL: /' "$work/extract.log"
    echo "FAIL: no picture checked: scripts/readme-pictures.sh refused the pages (above)"
    exit 1
fi
mapfile -t lines <<<"$commands"
[ "${#lines[@]}" -gt 0 ] && [ -n "${lines[0]}" ] || { echo "FAIL: the README and docs/ have no picture command"; exit 1; }

cd "$src"  # the commands are written for the repository root, as a reader runs them
declare -A commanded=() scenes=()
checked=0
scened=0
for line in "${lines[@]}"; do
    read -ra words <<<"$line"
    n=${#words[@]}
    picture=${words[n - 1]}  # docs/NAME.png: readme-pictures.sh guarantees the `-o docs/NAME.png` ending
    name=${picture#docs/}
    commanded[$picture]=1
    if [ ! -f "$picture" ]; then
        fail "$picture: the README shows its command, but there is no such picture (bash scripts/make-docs.sh makes it)"
        continue
    fi
    actual=$work/$name
    if ! "$bin" render "${words[@]:2:n-4}" -o "$actual" >"$work/$name.log" 2>&1; then
        fail "$picture: the command failed: $line"
        sed 's/^/  /' "$work/$name.log"
        keep=1
        continue
    fi
    if [ ! -f "$actual" ]; then
        fail "$picture: the command exited 0 but wrote no picture: $line"
        sed 's/^/  /' "$work/$name.log"
        continue
    fi
    want=$(identify -format '%w x %h' "$picture" 2>&1)
    got=$(identify -format '%w x %h' "$actual" 2>&1)
    if [ "$want" != "$got" ]; then
        fail "$picture is $want, its command draws $got: $line"
        keep=1
        continue
    fi
    # AE: the number of pixels that differ at all (no fuzz). compare exits 1 when they differ.
    differing=$(compare -metric AE "$picture" "$actual" "$work/${name%.png}-diff.png" 2>&1)
    if [ "$differing" != "0" ]; then
        renderer=$(sed -n 's/^lightlab: wrote .*, stage [a-z]*, \(.*\))$/\1/p' "$work/$name.log")
        fail "$picture differs from what its command draws in $differing pixels (rendered with ${renderer:-?}): $line"
        keep=1
        continue
    fi
    echo "ok: $picture ($got) is what \`$line\` draws"
    checked=$((checked + 1))
    # Its scene file draws it too, with no other option.
    scene=scenes/${name%.png}.toml
    scenes[$scene]=1
    if [ ! -f "$scene" ]; then
        fail "$picture: no scene file $scene (bash scripts/make-docs.sh writes it)"
        continue
    fi
    # The figure's lines (--show-vectors X,Y, --gizmos) draw over a scene: given with the file.
    figure=()
    for ((i = 2; i < n - 2; i++)); do
        case ${words[i]} in
            --show-vectors) figure+=("${words[i]}" "${words[i + 1]}") ;;
            --gizmos) figure+=("${words[i]}") ;;
        esac
    done
    if ! "$bin" render --scene "$scene" "${figure[@]}" -o "$work/scene-$name" >"$work/$name.scene.log" 2>&1; then
        fail "$scene: lightlab render --scene $scene failed"
        sed 's/^/  /' "$work/$name.scene.log"
        continue
    fi
    differing=$(compare -metric AE "$picture" "$work/scene-$name" "$work/${name%.png}-scene-diff.png" 2>&1)
    if [ "$differing" != "0" ]; then
        fail "$picture differs from what $scene draws in $differing pixels"
        keep=1
        continue
    fi
    echo "ok: $picture is what lightlab render --scene $scene draws"
    scened=$((scened + 1))
done
# No scene file is left over from a picture the README no longer shows.
for scene in scenes/*.toml; do
    [ -e "$scene" ] || continue
    [ -n "${scenes[$scene]:-}" ] || fail "$scene belongs to no README picture (scripts/make-docs.sh writes them afresh)"
done

# Every docs picture a page shows (the README as docs/NAME.png, a page of docs/ as NAME.png): it
# exists, and its command is in that page, or, for a gallery (a montage of several renders), in
# scripts/make-docs.sh.
[ -n "$(grep -o '!\[[^]]*\](docs/[^)]*\.png)' "$readme")" ] || fail "README.md shows no picture from docs/"
for page in "${pages[@]}"; do
  name=${page#"$src"/}
  if [ "$page" = "$readme" ]; then
    shown=$(grep -o '!\[[^]]*\](docs/[^)/]*\.png)' "$page" | sed 's/.*(\(docs\/[^)]*\))/\1/' | sort -u)
  else
    shown=$(grep -o '!\[[^]]*\]([^)/]*\.png)' "$page" | sed 's/.*(\([^)]*\))/docs\/\1/' | sort -u)
  fi
  for picture in $shown; do
    if [ ! -f "$picture" ]; then
        [ -n "${commanded[$picture]:-}" ] ||  # else reported above
            fail "$name shows $picture, which does not exist (bash scripts/make-docs.sh makes the pictures)"
    elif ! grep -qF -- "-o $picture\`" "$page" && ! grep -qF -- "-o $picture<br>" "$page"; then
        if [[ "$picture" == docs/gallery-*.png ]] && grep -qF "\$out/${picture#docs/}" "$src/scripts/make-docs.sh"; then
            echo "ok: $picture exists (a gallery: scripts/make-docs.sh montages it)"
        elif grep -qF "lightlab eggs --plot $picture" "$page"; then
            # The eggs' figure: drawn again by its own command, pixel for pixel.
            "$bin" eggs --plot "$work/plot.png" >/dev/null 2>&1 || fail "lightlab eggs --plot failed"
            n=$(compare -metric AE "$work/plot.png" "$picture" null: 2>&1 || true)
            if [ "$n" = "0" ]; then echo "ok: $picture is what lightlab eggs --plot draws"
            else fail "$picture differs from lightlab eggs --plot in $n pixels (bash scripts/make-docs.sh draws it again)"; fi
        else
            fail "$name shows $picture without its command beside it (\`lightlab render OPTIONS -o $picture\`)"
        fi
    fi
  done
done

# The options reference is the table's, now.
if "$bin" help options >"$work/options.md" 2>&1 && cmp -s "$work/options.md" "$src/docs/options.md"; then
    echo "ok: docs/options.md is what lightlab help options prints"
else
    fail "docs/options.md is stale: it differs from lightlab help options (bash scripts/make-docs.sh writes it; $bin help options >docs/options.md)"
    diff "$src/docs/options.md" "$work/options.md" | head -20
fi

if [ "$failures" -gt 0 ]; then
    [ "$keep" = 1 ] && echo "the pictures as rendered now, and diff images, are in $work"
    echo "FAIL: $failures problem(s) with the README's pictures, each named above"
    exit 1
fi
echo "ok: all $checked README picture commands, and their $scened scene files, reproduce their pictures pixel for pixel"
