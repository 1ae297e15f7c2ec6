#!/usr/bin/env bash
# Renders every picture in docs/ with lightlab itself (headless), so the README shows what the
# program draws. Run it after a change that alters a picture: scripts/make-docs.sh
# The README is the one source of the pictures' commands: every `lightlab render OPTIONS -o
# docs/NAME.png` in it (scripts/readme-pictures.sh lists them) is run here exactly as written,
# and tests/docs/readme_pictures_test.sh checks that each still draws its picture. Only the two
# galleries, montages of several renders, are made here.
# With LIGHTLAB=PATH it uses that binary instead of building build/release/lightlab.
set -euo pipefail
cd "$(dirname "$0")/.."
if [ -n "${LIGHTLAB:-}" ]; then
  bin=$(readlink -f "$LIGHTLAB")
else
  bash scripts/build.sh release >/dev/null
  bin=build/release/lightlab
fi
out=docs
mkdir -p "$out"
shot() { local name=$1; shift; "$bin" render "$@" -o "$out/$name.png" | sed 's/^/  /'; }

echo "The README's pictures"
commands=$(bash scripts/readme-pictures.sh README.md)
while read -ra words; do
    # words: lightlab render OPTIONS... -o docs/NAME.png; lightlab is the binary just built.
    "$bin" "${words[@]:1}" | sed 's/^/  /'
done <<<"$commands"

echo "Pisanki: every pattern preset"
mkdir -p "$out/.gallery"
for pattern in classic hutsul bukovina lemko opole podlasie sorbian; do
  shot ".gallery/pisanka-$pattern" --stage pisanka --pattern "$pattern" --zoom 2.4 --rotate-x 12 --rotate-y 30 --no-axes \
    --width 480 --height 360
done
echo "Egg shapes: every egg preset"
for egg in hen guillemot ostrich ural-owl pear; do
  shot ".gallery/egg-$egg" --object universal-egg --egg-preset "$egg" --zoom 2.4 --rotate-x 10 --rotate-y 25 --no-axes \
    --light-dir -0.3,-1,-0.5 --ambient 0.35 --width 320 --height 240
done
# One picture per gallery, labelled (ImageMagick's montage).
montage -label '%t' "$out"/.gallery/pisanka-*.png -tile 4x -geometry +4+4 -background black -fill white \
  "$out/gallery-pisanki.png"
montage -label '%t' "$out"/.gallery/egg-*.png -tile 5x -geometry +4+4 -background black -fill white "$out/gallery-eggs.png"
rm -rf "$out/.gallery"
echo "  wrote $out/gallery-pisanki.png and $out/gallery-eggs.png"
