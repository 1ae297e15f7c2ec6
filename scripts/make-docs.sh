#!/usr/bin/env bash
# Renders every picture in docs/ with lightlab itself (headless), so the pages show what the
# program draws. Run it after a change that alters a picture: scripts/make-docs.sh
# The pages are the one source of the pictures' commands: every `lightlab render OPTIONS -o
# docs/NAME.png` in README.md and docs/*.md (scripts/readme-pictures.sh lists them) is run with --save-scene, which
# writes its scene file scenes/NAME.toml, and the picture is then drawn from that file alone
# (`lightlab render --scene scenes/NAME.toml -o docs/NAME.png`). tests/docs/readme_pictures_test.sh
# checks that the README's command and the scene file each still draw the picture. The two
# galleries, montages of several renders, get scene files under scenes/gallery/.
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
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
# scene SCENE-FILE PICTURE OPTIONS...: the options' scene saved as SCENE-FILE, then the picture
# drawn from that file alone, with the figure's lines (--show-vectors X,Y, --gizmos: they draw
# over a scene, they are not part of it).
scene() {
  local file=$1 picture=$2; shift 2
  local figure=() rest=()
  while [ $# -gt 0 ]; do
    case $1 in
      --show-vectors) figure+=("$1" "$2"); shift 2 ;;
      --gizmos) figure+=("$1"); shift ;;
      *) rest+=("$1"); shift ;;
    esac
  done
  "$bin" render "${rest[@]}" -o "$work/options.png" --save-scene "$file" >/dev/null
  "$bin" render --scene "$file" "${figure[@]}" -o "$picture" | sed -n '1s/^/  /p'  # the first line: what it wrote
}
shot() { local name=$1; shift; scene "scenes/gallery/${name#.gallery/}.toml" "$out/$name.png" "$@"; }

echo "The options reference, from the tables: docs/options.md"
"$bin" help options >docs/options.md
echo "The pictures of the README and docs/, each from its scene file in scenes/"
mkdir -p scenes/gallery
rm -f scenes/*.toml scenes/gallery/*.toml
commands=$(bash scripts/readme-pictures.sh)  # README.md and docs/*.md
while read -ra words; do
    # words: lightlab render OPTIONS... -o docs/NAME.png; lightlab is the binary just built.
    n=${#words[@]}
    picture=${words[n - 1]}
    name=$(basename "$picture" .png)
    scene "scenes/$name.toml" "$picture" "${words[@]:2:n-4}"
done <<<"$commands"

echo "Pisanki: every pattern preset"
mkdir -p "$out/.gallery"
for pattern in classic hutsul bukovina lemko opole podlasie sorbian; do
  shot ".gallery/pisanka-$pattern" --stage pisanka --pattern "$pattern" --zoom 2.4 --rotate-x 12 --rotate-y 30 --no-axes \
    --samples 4 --width 480 --height 360
done
echo "Egg shapes: every egg preset"
for egg in hen guillemot ostrich mallard pigeon blackbird house-sparrow king-penguin ural-owl pear; do
  shot ".gallery/egg-$egg" --object universal-egg --egg-preset "$egg" --zoom 2.4 --rotate-x 10 --rotate-y 25 --no-axes \
    --light-dir -0.3,-1,-0.5 --ambient 0.35 --samples 4 --width 320 --height 240
done
echo "Real eggs: ten species of the table from round to pointed (asymmetry at its tenths)"
mapfile -t species < <("$bin" eggs --sort asymmetry --format csv | tail -n +2 | cut -d, -f1)
for i in $(seq 0 9); do
  name=${species[$((i * (${#species[@]} - 1) / 9))]}
  shot ".gallery/real-$i-${name// /-}" --object universal-egg --egg-species "$name" --zoom 2.4 --rotate-x 10 \
    --rotate-y 25 --no-axes --light-dir -0.3,-1,-0.5 --ambient 0.35 --object-color 0.96,0.9,0.74 --samples 4 --width 320 \
    --height 240
done
echo "The morphospace: every species by asymmetry and ellipticity, some as their eggs"
"$bin" eggs --plot "$out/egg-morphospace.png" >/dev/null
# One picture per gallery, labelled (ImageMagick's montage).
montage -label '%t' "$out"/.gallery/pisanka-*.png -tile 4x -geometry +4+4 -background black -fill white \
  "$out/gallery-pisanki.png"
montage -label '%t' "$out"/.gallery/egg-*.png -tile 5x -geometry +4+4 -background black -fill white "$out/gallery-eggs.png"
# The real eggs in their order (the file names sort by it), each labelled with its species.
labels=()
for f in "$out"/.gallery/real-*.png; do
  base=$(basename "$f" .png)
  name=${base#real-?-}
  labels+=(-label "${name//-/ }" "$f")
done
montage "${labels[@]}" -tile 5x -geometry +4+4 -background black -fill white "$out/gallery-real-eggs.png"
echo "Edges: the exact pixels (sharp ornament, 1 sample) against a figure's (smooth ornament, 4 samples), magnified 4 times"
shot ".gallery/edges-1-exact" --stage pisanka --ornament-edges sharp --zoom 1.6 --rotate-x 12 --rotate-y 30 --no-axes \
  --width 480 --height 360
shot ".gallery/edges-2-figure" --stage pisanka --samples 4 --zoom 1.6 --rotate-x 12 --rotate-y 30 --no-axes --width 480 \
  --height 360
for f in "$out"/.gallery/edges-*.png; do convert "$f" -crop 120x90+150+105 +repage -filter point -resize 400% "$f"; done
montage -label '%t' "$out"/.gallery/edges-*.png -tile 2x -geometry +4+4 -background black -fill white "$out/gallery-edges.png"
echo "A turntable for slides: 36 frames, 10 degrees each, as a GIF"
"$bin" render --stage pisanka --pattern hutsul --zoom 2.2 --rotate-x 12 --no-axes --samples 4 --width 320 --height 240 \
  --turntable 36 --fps 12 -o "$out/turntable.gif" 2>/dev/null | sed 's/^/  /'
echo "Mistakes: each mistake lightlab check names, drawn with --mistake, beside the correct picture"
diffuse=(--rotate-x 35 --rotate-y 40 --zoom 1.3 --width 320 --height 240)
specular=(--stage specular --shininess 8 --rotate-x 15 --rotate-y 25 --zoom 1.3 --width 320 --height 240)
shot ".gallery/mistake-00-right" "${diffuse[@]}"
for m in normal-matrix light-sign eye-space abs-max no-ambient ambient-only inward-normals radians rotation-order gamma; do
  shot ".gallery/mistake-10-$m" "${diffuse[@]}" --mistake "$m"
done
shot ".gallery/mistake-20-right-smooth" --stage ellipsoid --normals smooth --slices 6 --ambient 0.2 "${diffuse[@]}"
shot ".gallery/mistake-21-no-renormalize" --stage ellipsoid --normals smooth --slices 6 --ambient 0.2 "${diffuse[@]}" --mistake no-renormalize
shot ".gallery/mistake-30-right-specular" "${specular[@]}"
for m in reflect-sign eye-origin; do shot ".gallery/mistake-31-$m" "${specular[@]}" --mistake "$m"; done
shot ".gallery/mistake-32-back-specular" "${specular[@]}" --light-dir 0.8,0.1,0.7 --shininess 2 --mistake back-specular
labels=()
for f in "$out"/.gallery/mistake-*.png; do
  base=$(basename "$f" .png)
  name=${base#mistake-??-}
  case $name in right) name="right (diffuse)" ;; right-smooth) name="right (smooth normals)" ;;
                right-specular) name="right (specular)" ;; esac
  labels+=(-label "$name" "$f")
done
montage "${labels[@]}" -tile 4x -geometry +4+4 -background black -fill white "$out/gallery-mistakes.png"
echo "Materials: the Red Book's 24 on the egg, laid out as its teapots' plate (a column a kind, top to bottom)"
mapfile -t materials < <("$bin" help options | grep -o 'one of emerald[^|]*' | head -1 | sed 's/one of //; s/ *$//; s/, /\n/g')
for i in $(seq 0 23); do
  kind=$((i / 6)) row=$((i % 6))
  shot ".gallery/material-$row$kind-${materials[$i]}" --stage material --material "${materials[$i]}" --ambient 0.2 \
    --specular-model blinn-phong --zoom 2.4 --rotate-x 10 --rotate-y 25 --no-axes --background 0.35,0.35,0.35 --samples 4 \
    --width 240 --height 180
done
labels=()
for f in "$out"/.gallery/material-*.png; do base=$(basename "$f" .png); labels+=(-label "${base#material-??-}" "$f"); done
montage "${labels[@]}" -tile 4x -geometry +4+4 -background black -fill white "$out/gallery-materials.png"
echo "Filters: a receding checker, nearest and linear alias (moire), mipmap averages to grey"
for f in 1-nearest 2-linear 3-mipmap; do
  shot ".gallery/filter-$f" --object cube --object-color 1,1,1 --texture checker --texture-repeat 8,8 --eye 0,1.35,2.6 \
    --texture-filter "${f#?-}" --no-axes --ambient 1 --light-color 0.6,0.6,0.6 --width 320 --height 240
done
labels=()
for f in "$out"/.gallery/filter-*.png; do base=$(basename "$f" .png); labels+=(-label "${base#filter-?-}" "$f"); done
montage "${labels[@]}" -tile 3x -geometry +4+4 -background black -fill white "$out/gallery-filters.png"
echo "A check: a screenshot with a mistake, and the differences' picture lightlab check writes"
"$bin" render --rotate-x 35 --rotate-y 40 --width 400 --height 300 --background 0.2,0.3,0.3 --mistake normal-matrix \
  -o "$work/mine.png" >/dev/null
"$bin" check "$work/mine.png" --rotate-x 35 --rotate-y 40 -o "$out/gallery-check.png" >/dev/null || true
rm -rf "$out/.gallery"
echo "  wrote $out/gallery-pisanki.png, $out/gallery-eggs.png, $out/gallery-real-eggs.png, $out/gallery-edges.png," \
  "$out/gallery-mistakes.png, $out/gallery-materials.png, $out/gallery-filters.png, $out/gallery-check.png, $out/turntable.gif and $out/egg-morphospace.png"
