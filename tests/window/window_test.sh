#!/usr/bin/env bash
# The window under Xvfb with real key presses (xdotool, through XTEST): after F2 three times and
# the arrows, F12's screenshot must equal `lightlab render` with --ambient and --rotate-* set to
# match, pixel for pixel; likewise after the stage keys, N, a held key and a resize, and after the
# keys of LIGHTING.md's model (5-8, M, V, G, F3-F6), F7's multisampling; and the mouse's drags and wheel and the
# presenter's keys, each checked through a Ctrl+S scene rendered against F12's screenshot; and the
# panel (Tab, Shift+F12, a field typed into).
# Usage: window_test.sh PATH/TO/lightlab
set -euo pipefail
bin=$(readlink -f "$1")
work=$(mktemp -d)
xvfb_pid="" app_pid=""
cleanup() {
    [ -n "$app_pid" ] && kill "$app_pid" 2>/dev/null || true
    [ -n "$xvfb_pid" ] && kill "$xvfb_pid" 2>/dev/null || true
    rm -rf "$work"
}
trap cleanup EXIT
fail() { echo "FAIL: $*"; [ -f "$work/app.log" ] && sed 's/^/  app: /' "$work/app.log"; exit 1; }

for tool in Xvfb xdotool compare xdpyinfo; do
    command -v "$tool" >/dev/null || fail "$tool is not installed (apt-get install xvfb xdotool imagemagick x11-utils)"
done

# A free display number, then the server.
for n in $(seq 91 150); do
    if [ ! -e "/tmp/.X11-unix/X$n" ] && [ ! -e "/tmp/.X$n-lock" ]; then display=":$n"; break; fi
done
Xvfb "$display" -screen 0 1280x1024x24 -nolisten tcp >"$work/xvfb.log" 2>&1 &
xvfb_pid=$!
for _ in $(seq 100); do xdpyinfo -display "$display" >/dev/null 2>&1 && break; sleep 0.1; done
xdpyinfo -display "$display" >/dev/null 2>&1 || fail "Xvfb did not start on $display"
export DISPLAY="$display"

# start_window ARGS...: the window with these options, found, mapped and given the focus.
start_window() {
    "$bin" view "$@" >"$work/app.log" 2>&1 &
    app_pid=$!
    wid=$(timeout 30 xdotool search --sync --limit 1 --pid "$app_pid" --name '^lightlab' || true)
    [ -n "$wid" ] || fail "no lightlab window appeared"
    # With no window manager the focus is ours to give; retry until the window is mapped and has it.
    for _ in $(seq 50); do
        xdotool windowfocus "$wid" 2>/dev/null || true
        [ "$(xdotool getwindowfocus 2>/dev/null)" = "$wid" ] && break
        sleep 0.2
    done
    [ "$(xdotool getwindowfocus 2>/dev/null)" = "$wid" ] || fail "could not give the window the keyboard focus"
    sleep 0.3
}
# quit_window: Esc closes it, with exit status 0.
quit_window() {
    xdotool key Escape
    for _ in $(seq 100); do kill -0 "$app_pid" 2>/dev/null || break; sleep 0.1; done
    if kill -0 "$app_pid" 2>/dev/null; then fail "Esc did not close the window"; fi
    wait "$app_pid" || fail "the window exited with status $?"
    app_pid=""
}
start_window --screenshot-dir "$work"

shots=0
# press KEYS...: real key presses, then wait until the window has taken them (its title changes
# with the state, so the title is what we wait on when asked to).
press() { xdotool key --delay 60 "$@"; sleep 0.3; }
title() { xdotool getwindowname "$wid"; }
expect_title() {
    for _ in $(seq 50); do [[ "$(title)" == *"$1"* ]] && return 0; sleep 0.1; done
    fail "window title is '$(title)', expected it to contain '$1'"
}
# key_shot KEY DIR: a screenshot with KEY (F12 or shift+F12) into DIR, the window's
# --screenshot-dir (numbered after those there); $shot is its file.
key_shot() {
    local n
    n=$(find "$2" -maxdepth 1 -name 'lightlab-screenshot-*.png' | wc -l)
    shot=$(printf '%s/lightlab-screenshot-%03d.png' "$2" $((n + 1)))
    xdotool key "$1"
    # "saved screenshot PATH", in the window's language
    for _ in $(seq 100); do grep -qF " $shot" "$work/app.log" && break; sleep 0.1; done
    grep -qF " $shot" "$work/app.log" || fail "$1 did not report saving $shot"
}
# screenshot_matches RENDER-OPTIONS...: F12, then compare with lightlab render.
screenshot_matches() {
    shots=$((shots + 1))
    local shot
    shot=$(printf '%s/lightlab-screenshot-%03d.png' "$work" "$shots")
    xdotool key F12
    for _ in $(seq 100); do grep -q "saved screenshot $shot" "$work/app.log" && break; sleep 0.1; done
    grep -q "saved screenshot $shot" "$work/app.log" || fail "F12 did not report saving $shot"
    "$bin" render "$@" -o "$work/ref-$shots.png" >/dev/null || fail "lightlab render $* failed"
    local size_a size_b diff
    size_a=$(identify -format '%wx%h' "$shot"); size_b=$(identify -format '%wx%h' "$work/ref-$shots.png")
    [ "$size_a" = "$size_b" ] || fail "screenshot is $size_a, render is $size_b ($*)"
    diff=$(compare -metric AE "$shot" "$work/ref-$shots.png" null: 2>&1 || true)
    [ "$diff" = "0" ] || fail "screenshot $shots differs from 'lightlab render $*' in $diff pixels"
    echo "ok: screenshot $shots equals lightlab render $*"
}

expect_title "lightlab | diffuse | ambient 0.5"
press F2 F2 F2
expect_title "ambient 0.8"
press Up Up Right
expect_title "rotate 10, 5"
screenshot_matches --ambient 0.8 --rotate-x 10 --rotate-y 5

press F1 Down Left Left Left
expect_title "ambient 0.7 | rotate 5, -10"
screenshot_matches --ambient 0.7 --rotate-x 5 --rotate-y -10

press 3
expect_title "ellipsoid | ambient 0.7"
screenshot_matches --stage ellipsoid --ambient 0.7 --rotate-x 5 --rotate-y -10
press n
expect_title "smooth normals"
screenshot_matches --stage ellipsoid --normals smooth --ambient 0.7 --rotate-x 5 --rotate-y -10

press 4
expect_title "pisanka"
screenshot_matches --stage pisanka --ambient 0.7 --rotate-x 5 --rotate-y -10
# F7: 4 samples a pixel (smooth silhouettes), as render --samples 4 draws them; again: 1.
press F7
expect_title "4 samples"
screenshot_matches --stage pisanka --samples 4 --ambient 0.7 --rotate-x 5 --rotate-y -10
press F7

press 1
expect_title "lightlab | ambient"
screenshot_matches --stage ambient --ambient 0.7 --rotate-x 5 --rotate-y -10

# A held key repeats: rot_y goes on growing while Right is down. On a loaded machine the window
# may still be working through the repeats after the key is up: wait until the title settles.
press 2
xdotool keydown Right; sleep 1.2; xdotool keyup Right
settled=""
for _ in $(seq 40); do
    sleep 0.5
    now=$(title)
    [ "$now" = "$settled" ] && break
    settled=$now
done
held=$(title | sed -n 's/.*rotate 5, \(-\{0,1\}[0-9]*\).*/\1/p')
[ -n "$held" ] && [ "$held" -ge 0 ] || fail "holding Right did not repeat (title '$(title)')"
echo "ok: holding Right for 1.2 s turned rot_y from -10 to $held"
screenshot_matches --ambient 0.7 --rotate-x 5 --rotate-y "$held"

# Shapes and patterns: O cycles the objects, E the egg presets, P the pattern presets, and the
# title shows each egg's parameters.
press o
expect_title "| ellipsoid, flat normals"
press o
expect_title "hugelschaffer, smooth normals | L 2.6 B 1.9 w 0.15"
screenshot_matches --object hugelschaffer --ambient 0.7 --rotate-x 5 --rotate-y "$held"
press o
expect_title "universal-egg, smooth normals | L 2.6 B 1.9 w 0.15 D 1.549"
press e
expect_title "L 2.6 Gallus gallus (hen)"
screenshot_matches --object universal-egg --egg-preset hen --ambient 0.7 --rotate-x 5 --rotate-y "$held"
press e
expect_title "(guillemot)"
press o
expect_title "pisanka, smooth normals | L 2.6 Uria aalge (guillemot) | pattern classic"
press p
expect_title "pattern bukovina"
screenshot_matches --object pisanka --egg-preset guillemot --pattern bukovina --ambient 0.7 --rotate-x 5 --rotate-y "$held"
press o
expect_title "| cube, flat normals"

# Resizing: the picture follows the framebuffer and stays undistorted (the aspect of the new size).
xdotool windowsize --sync "$wid" 640 360 2>/dev/null || xdotool windowsize "$wid" 640 360
sleep 0.5
screenshot_matches --object cube --ambient 0.7 --rotate-x 5 --rotate-y "$held" --width 640 --height 360

quit_window

# LIGHTING.md's model past the sheet: the stage keys 5-8, M (Phong / Blinn-Phong), V (per fragment /
# per vertex), G (gamma 1 / 2.2), F3 / F4 (k_s -/+ 0.1) and F5 / F6 (shininess halved / doubled).
# Each screenshot equals lightlab render with the options the keys stand for; the stage keys bring
# their own lights, k_s and shininess and keep the model, the shading and the gamma.
start_window --screenshot-dir "$work"
expect_title "lightlab | diffuse | ambient 0.5 | rotate 0, 0 | cube, flat normals"
press 5
expect_title "lightlab | specular | ambient 0.5 | rotate 0, 0 | cube, flat normals | specular 0.8 phong, shininess 128 | fragment shading"
screenshot_matches --stage specular
press m
expect_title "| specular 0.8 blinn-phong, shininess 128 |"
screenshot_matches --stage specular --specular-model blinn-phong
press F4
expect_title "| specular 0.9 blinn-phong, shininess 128 |"
press F6
expect_title "| specular 0.9 blinn-phong, shininess 256 |"
screenshot_matches --stage specular --specular-model blinn-phong --specular 0.9 --shininess 256
press v
expect_title "shininess 256 | vertex shading"
screenshot_matches --stage specular --specular-model blinn-phong --specular 0.9 --shininess 256 --shading vertex
press g
expect_title "| vertex shading | gamma 2.2"
screenshot_matches --stage specular --specular-model blinn-phong --specular 0.9 --shininess 256 --shading vertex --gamma 2.2
press F3 F3 F5 F5 F5
expect_title "| specular 0.7 blinn-phong, shininess 32 |"
screenshot_matches --stage specular --specular-model blinn-phong --specular 0.7 --shininess 32 --shading vertex --gamma 2.2
press Up Right Right
expect_title "rotate 5, 10"
press 6
expect_title "lightlab | point | ambient 0.5 | rotate 5, 10 | cube, flat normals | specular 0.3 blinn-phong, shininess 32 | vertex shading | gamma 2.2"
screenshot_matches --stage point --specular-model blinn-phong --shading vertex --gamma 2.2 --rotate-x 5 --rotate-y 10
press v
expect_title "shininess 32 | fragment shading | gamma 2.2"
screenshot_matches --stage point --specular-model blinn-phong --gamma 2.2 --rotate-x 5 --rotate-y 10
press 7
expect_title "lightlab | spot | ambient 0.5"
screenshot_matches --stage spot --specular-model blinn-phong --gamma 2.2 --rotate-x 5 --rotate-y 10
press m g
expect_title "| specular 0.3 phong, shininess 32 | fragment shading"
screenshot_matches --stage spot --rotate-x 5 --rotate-y 10
press 8
expect_title "lightlab | lights | ambient 0.5 | rotate 5, 10 | universal-egg, smooth normals"
expect_title "| specular 0.5 phong, shininess 32 | fragment shading"
screenshot_matches --stage lights --rotate-x 5 --rotate-y 10
press F4 F6 v
expect_title "| specular 0.6 phong, shininess 64 | vertex shading"
screenshot_matches --stage lights --specular 0.6 --shininess 64 --shading vertex --rotate-x 5 --rotate-y 10
# MATERIALS.md's stages: 9 gold on the egg, 0 the grid on the ellipsoid (the shading stays: per vertex,
# so the texture stage's texels multiply the interpolated light).
press 9
expect_title "lightlab | material | ambient 0.5 | rotate 5, 10 | hugelschaffer"
screenshot_matches --stage material --shading vertex --rotate-x 5 --rotate-y 10
press 0
expect_title "lightlab | texture | ambient 0.5 | rotate 5, 10 | ellipsoid"
screenshot_matches --stage texture --shading vertex --rotate-x 5 --rotate-y 10
# Back on the sheet's stage (after V: fragment shading) the title is the sheet's again: k_s 0, gamma 1.
press v 2
for _ in $(seq 50); do [ "$(title)" = "lightlab | diffuse | ambient 0.5 | rotate 5, 10 | cube, flat normals" ] && break; sleep 0.1; done
[ "$(title)" = "lightlab | diffuse | ambient 0.5 | rotate 5, 10 | cube, flat normals" ] ||
    fail "back on the diffuse stage the title is '$(title)', not the sheet's"
screenshot_matches --rotate-x 5 --rotate-y 10
quit_window

# With -o FILE, the first F12 saves FILE and the next ones are numbered after it: none is overwritten.
start_window -o "$work/shot.png" --width 200 --height 150
xdotool key F12
for _ in $(seq 100); do grep -q "saved screenshot $work/shot.png" "$work/app.log" && break; sleep 0.1; done
xdotool key F12
for _ in $(seq 100); do grep -q "saved screenshot $work/shot-002.png" "$work/app.log" && break; sleep 0.1; done
grep -q "saved screenshot $work/shot-002.png" "$work/app.log" || fail "the second F12 with -o did not save shot-002.png"
"$bin" render --width 200 --height 150 -o "$work/shot-ref.png" >/dev/null || fail "lightlab render failed"
for shot in shot shot-002; do
    diff=$(compare -metric AE "$work/$shot.png" "$work/shot-ref.png" null: 2>&1 || true)
    [ "$diff" = "0" ] || fail "$shot.png differs from lightlab render in $diff pixels"
done
quit_window
echo "ok: -o shot.png, then shot-002.png, both equal to lightlab render"

# The mouse and the presenter's keys (real pointer events through XTEST). After each drag, wheel
# turn or key, Ctrl+S saves the scene and F12 the picture: `lightlab render --scene` of the scene
# must equal the screenshot pixel for pixel, and what the mouse moved must have gone its way.
mkdir "$work/mouse"
start_window --screenshot-dir "$work/mouse" --width 640 --height 480
saves=0
# save_both: Ctrl+S, then F12, then the comparison; $scene is the scene file.
save_both() {
    saves=$((saves + 1))
    scene=$(printf '%s/mouse/lightlab-scene-%03d.toml' "$work" "$saves")
    local shot
    shot=$(printf '%s/mouse/lightlab-screenshot-%03d.png' "$work" "$saves")
    xdotool key ctrl+s
    for _ in $(seq 100); do grep -q "saved scene $scene" "$work/app.log" && break; sleep 0.1; done
    grep -q "saved scene $scene" "$work/app.log" || fail "Ctrl+S did not report saving $scene"
    xdotool key F12
    for _ in $(seq 100); do grep -q "saved screenshot $shot" "$work/app.log" && break; sleep 0.1; done
    grep -q "saved screenshot $shot" "$work/app.log" || fail "F12 did not report saving $shot"
    "$bin" render --scene "$scene" -o "$work/mouse/ref-$saves.png" >/dev/null || fail "lightlab render --scene $scene failed"
    local diff
    diff=$(compare -metric AE "$shot" "$work/mouse/ref-$saves.png" null: 2>&1 || true)
    [ "$diff" = "0" ] || fail "the screenshot after $1 differs from 'lightlab render --scene' of its Ctrl+S scene in $diff pixels"
    echo "ok: after $1, lightlab render --scene of Ctrl+S's scene equals F12's screenshot"
}
# vec KEY: the three numbers of "KEY = [x, y, z]" in $scene; scalar KEY: the number of "KEY = v".
vec() { awk -v k="$1" '$1 == k { sub(/.*\[/, ""); sub(/\].*/, ""); gsub(/,/, " "); $1 = $1; print; exit }' "$scene"; }
scalar() { awk -v k="$1" '$1 == k { print $3; exit }' "$scene"; }
# holds "AWK-CONDITION" VALUES...: the condition on $1, $2, ... is true.
holds() { local c=$1; shift; awk -v values="$*" "BEGIN { split(values, v, \" \"); exit !($c) }"; }
# drag BUTTON DX DY: press in the middle, move there in steps, release.
drag() {
    xdotool mousemove --window "$wid" 320 240 mousedown "$1"
    for i in 1 2 3 4 5; do xdotool mousemove --window "$wid" $((320 + $2 * i / 5)) $((240 + $3 * i / 5)); sleep 0.05; done
    xdotool mouseup "$1"
    sleep 0.5
}

save_both "nothing"
[ "$(vec eye)" = "5 5 5" ] || fail "the eye starts at '$(vec eye)', not 5 5 5"
drag 1 80 0
save_both "a left drag to the right"
e=$(vec eye)
# From (5, 5, 5) the screen's right is (1, 0, -1): the eye went right, at the same height and distance.
holds 'v[1] - v[3] > 1 && v[2] > 4.99 && v[2] < 5.01 && (v[1]^2 + v[2]^2 + v[3]^2 - 75)^2 < 0.01' $e ||
    fail "a left drag to the right left the eye at $e"
drag 1 0 -60
save_both "a left drag upwards"
holds 'v[2] > 6' $(vec eye) || fail "a left drag upwards left the eye at $(vec eye)"
before=$(vec eye)
xdotool mousemove --window "$wid" 320 240 click 4 click 4
sleep 0.5
save_both "two wheel turns away"
e=$(vec eye)
holds 'v[1]^2 + v[2]^2 + v[3]^2 < 0.9 * 0.9 * (v[4]^2 + v[5]^2 + v[6]^2) + 0.01' $e $before ||
    fail "the wheel left the eye at $e, from $before: not nearer"
drag 3 40 -20
save_both "a right drag right and up"
holds 'v[1] > 0 && v[2] > 0' "$(scalar rotate-x)" "$(scalar rotate-y)" ||
    fail "a right drag right and up left rotate-x $(scalar rotate-x), rotate-y $(scalar rotate-y)"
turned="$(scalar rotate-x) $(scalar rotate-y)"
xdotool keydown shift
drag 1 60 0
xdotool keyup shift
save_both "a Shift drag to the right"
d=$(vec direction)
e=$(vec eye)
# The light now comes from the screen's right: -direction . right > 0, right = (e.z, 0, -e.x) / |...|.
holds '-(v[1] * v[6] - v[3] * v[4]) > 0.1' $d $e || fail "a Shift drag to the right left light 0's direction at $d (eye $e)"
[ "$(scalar rotate-x) $(scalar rotate-y)" = "$turned" ] ||
    fail "the Shift drag turned the object too: rotate $(scalar rotate-x) $(scalar rotate-y), before it $turned"
press plus plus t a
save_both "+ + T A"
[ "$(scalar zoom)" = "1.5625" ] || fail "+ + left zoom $(scalar zoom), not 1.5625"
grep -q '^two-sided = true' "$scene" || fail "T did not make the light two-sided"
grep -q '^no-axes = true' "$scene" || fail "A did not hide the axes"
press minus Home
save_both "- Home"
[ "$(vec eye)" = "5 5 5" ] && [ "$(scalar zoom)" = "1" ] && [ "$(scalar rotate-x)" = "0" ] ||
    fail "Home left the eye at $(vec eye), zoom $(scalar zoom), rotate-x $(scalar rotate-x)"
quit_window


# The probe: Ctrl+click on the cube prints what `lightlab probe --at X,Y` prints for the same
# state and pixel (the state saved by Ctrl+S), and pins arrows there (n yellow, v cyan, r
# magenta, l in the light's colour) that Shift+F12 shows and F12 leaves out; Ctrl+click on the
# background removes them.
mkdir "$work/probe"
start_window --stage specular --screenshot-dir "$work/probe"
xdotool mousemove --window "$wid" 420 260 keydown ctrl click 1 keyup ctrl
for _ in $(seq 100); do grep -q "rendered  " "$work/app.log" && break; sleep 0.1; done
sed -n '/^lightlab probe: pixel (420, 260)/,/^  rendered  /p' "$work/app.log" >"$work/probe/window.txt"
[ -s "$work/probe/window.txt" ] || fail "Ctrl+click on the cube printed no probe"
xdotool key ctrl+s
scene=$work/probe/lightlab-scene-001.toml
for _ in $(seq 100); do grep -q "saved scene $scene" "$work/app.log" && break; sleep 0.1; done
"$bin" probe --scene "$scene" --at 420,260 >"$work/probe/cli.txt" || fail "lightlab probe --scene failed"
diff "$work/probe/window.txt" "$work/probe/cli.txt" >"$work/probe/diff.txt" ||
    fail "the window's probe differs from lightlab probe --at 420,260: $(head -c 600 "$work/probe/diff.txt")"
echo "ok: Ctrl+click printed exactly what lightlab probe --at 420,260 prints for the saved state ($(wc -l <"$work/probe/window.txt") lines)"
# count COLOUR FILE: pixels of exactly that colour within 120 pixels of the probed point.
count() { convert "$2" -crop 240x240+300+140 +repage -fill black +opaque "$1" -fill white -opaque "$1" -format '%[fx:int(mean*w*h+0.5)]' info:; }
key_shot shift+F12 "$work/probe"
for colour in '#FFFF00' '#FF00FF'; do
    n=$(count "$colour" "$shot")
    [ "$n" -ge 5 ] || fail "Shift+F12 shows only $n pixels of the arrow colour $colour near the probe"
done
key_shot F12 "$work/probe"
for colour in '#FFFF00' '#FF00FF'; do
    n=$(count "$colour" "$shot")
    [ "$n" = 0 ] || fail "F12 shows $n pixels of the arrow colour $colour: the arrows are the window's, not the picture's"
done
echo "ok: the probe's arrows are in Shift+F12's screenshot and not in F12's"
xdotool mousemove --window "$wid" 40 40 keydown ctrl click 1 keyup ctrl
for _ in $(seq 100); do grep -q "misses the object" "$work/app.log" && break; sleep 0.1; done
grep -q "lightlab probe: pixel (40, 40)" "$work/app.log" || fail "Ctrl+click on the background printed no probe"
sleep 0.5
key_shot shift+F12 "$work/probe"
n=$(count '#FFFF00' "$shot")
[ "$n" = 0 ] || fail "after Ctrl+click on the background the probe's arrows are still there ($n yellow pixels)"
echo "ok: Ctrl+click on the background removed the probe"
quit_window

# Side by side: --compare splits the window as it splits `lightlab render`'s picture, and what the
# keys and the mouse change, they change in both halves.
mkdir "$work/compare"
start_window --stage ellipsoid --compare normals=flat,smooth --screenshot-dir "$work/compare"
shot=$work/compare/lightlab-screenshot-001.png
xdotool key F12
for _ in $(seq 100); do grep -q "saved screenshot $shot" "$work/app.log" && break; sleep 0.1; done
"$bin" render --stage ellipsoid --compare normals=flat,smooth -o "$work/compare/ref-1.png" >/dev/null || fail "render --compare failed"
[ "$(compare -metric AE "$shot" "$work/compare/ref-1.png" null: 2>&1 || true)" = "0" ] ||
    fail "the window's --compare differs from lightlab render --compare"
press Right Right
expect_title "rotate 0, 10"
shot=$work/compare/lightlab-screenshot-002.png
xdotool key F12
for _ in $(seq 100); do grep -q "saved screenshot $shot" "$work/app.log" && break; sleep 0.1; done
"$bin" render --stage ellipsoid --rotate-y 10 --compare normals=flat,smooth -o "$work/compare/ref-2.png" >/dev/null ||
    fail "render --compare failed"
[ "$(compare -metric AE "$shot" "$work/compare/ref-2.png" null: 2>&1 || true)" = "0" ] ||
    fail "after Right Right the window's halves differ from lightlab render --rotate-y 10 --compare"
xdotool key ctrl+s
scene=$work/compare/lightlab-scene-001.toml
for _ in $(seq 100); do grep -q "saved scene $scene" "$work/app.log" && break; sleep 0.1; done
"$bin" render --scene "$scene" -o "$work/compare/ref-3.png" >/dev/null || fail "render --scene of the compared scene failed"
[ "$(compare -metric AE "$shot" "$work/compare/ref-3.png" null: 2>&1 || true)" = "0" ] ||
    fail "render --scene of Ctrl+S's scene is not the window's split picture"
echo "ok: --compare in the window equals lightlab render --compare, before and after the keys turned both halves, and Ctrl+S keeps it"
quit_window

# Ctrl+click in either half of a comparison probes that half: the ray through the half's own
# camera (its width, its side of the comparison), what `lightlab probe --at` prints for the half
# alone, after a line naming it; its colour is the screenshot's pixel there.
cmp=(--compare shading=vertex,fragment --stage specular --object ellipsoid --stacks 8 --slices 8 --normals smooth --zoom 1.6)
start_window "${cmp[@]}" --width 1200 --height 600 --screenshot-dir "$work/compare"
for click in "left 300 300 0 vertex" "right 900 300 600 fragment"; do
    read -r side x y x0 shading <<<"$click"
    xdotool mousemove --window "$wid" "$x" "$y" keydown ctrl click 1 keyup ctrl
    heading="the $side half, shading=$shading (the window's pixel $x, $y):"
    for _ in $(seq 100); do grep -qF "$heading" "$work/app.log" && break; sleep 0.1; done
    grep -qF "$heading" "$work/app.log" || fail "Ctrl+click at ($x, $y) did not name the $side half: $(tail -3 "$work/app.log")"
    for _ in $(seq 100); do sed -n "/^$heading/,/^  rendered  /p" "$work/app.log" | grep -q "rendered  " && break; sleep 0.1; done
    sed -n "/^$heading/,/^  rendered  /p" "$work/app.log" | tail -n +2 >"$work/compare/$side.txt"
    grep -q "misses the object" "$work/compare/$side.txt" && fail "Ctrl+click on the $side egg missed it"
    "$bin" probe "${cmp[@]:2}" --shading "$shading" --width 600 --height 600 --at "$((x - x0)),$y" >"$work/compare/$side-cli.txt" ||
        fail "lightlab probe of the $side half failed"
    diff "$work/compare/$side.txt" "$work/compare/$side-cli.txt" >"$work/compare/$side-diff.txt" ||
        fail "the $side half's probe differs from lightlab probe of that half: $(head -c 600 "$work/compare/$side-diff.txt")"
    key_shot F12 "$work/compare"
    pixel=$(convert "$shot" -format "%[fx:int(255*p{$x,$y}.r+0.5)], %[fx:int(255*p{$x,$y}.g+0.5)], %[fx:int(255*p{$x,$y}.b+0.5)]" info:)
    grep -qF "rendered          ($pixel)" "$work/compare/$side.txt" ||
        fail "the $side half's probe says $(grep rendered "$work/compare/$side.txt"), the screenshot has ($pixel) at ($x, $y)"
done
echo "ok: Ctrl+click in each half of a comparison probes that half, as lightlab probe of the half alone, its colour the screenshot's"
quit_window

# The panel: Tab shows it, and Shift+F12 saves the window as it looks (the panel's pixels; L has
# hidden the light gizmos first), where
# F12 still saves what `lightlab render` draws; typing into one of its fields goes to the field
# (the digits typed there are not the stage keys); Tab hides it again.
mkdir "$work/panel"
start_window --screenshot-dir "$work/panel"
differing() { compare -metric AE "$1" "$2" null: 2>&1 || true; }
press l  # the light gizmos off: Shift+F12 is then the picture and the panel alone
press Tab
sleep 0.5
key_shot shift+F12 "$work/panel"
with_panel=$shot
key_shot F12 "$work/panel"
"$bin" render -o "$work/panel/ref.png" >/dev/null || fail "lightlab render failed"
[ "$(differing "$shot" "$work/panel/ref.png")" = "0" ] || fail "with the panel shown, F12 is not what lightlab render draws"
n=$(differing "$with_panel" "$shot")
[ "$n" -gt 20000 ] || fail "Tab showed no panel: Shift+F12 differs from F12 in only $n pixels"
echo "ok: Tab shows the panel (Shift+F12 differs from F12 in $n pixels; F12 equals lightlab render)"
# Beside the panel (26 characters wide, 338 pixels here) the scene moves aside: the rest of the
# window is the picture of its own width, the whole cube in it, none of it under the panel.
convert "$with_panel" -crop 462x600+338+0 +repage "$work/panel/right-with.png"
"$bin" render --width 462 --height 600 -o "$work/panel/ref-beside.png" >/dev/null || fail "lightlab render --width 462 failed"
n=$(differing "$work/panel/right-with.png" "$work/panel/ref-beside.png")
[ "$n" = "0" ] || fail "with the panel shown, the window beside it differs from lightlab render --width 462 in $n pixels"
echo "ok: with the panel open the scene moves beside it: the window right of it is lightlab render --width 462, pixel for pixel"
# Ctrl+click on rotate-x's slider makes it a text field: 123 typed there is its value, not the
# keys 1, 2 and 3 (the stages ambient, diffuse, ellipsoid).
xdotool mousemove --window "$wid" 110 266 keydown ctrl click 1 keyup ctrl
sleep 0.5
xdotool type --delay 80 123
# Return pressed and released between two frames of the window (it is stopped meanwhile, as a
# busy machine may hold it): the field must still take it (Dear ImGui 1.86 sees a key only if it
# is down at a frame), and give the keyboard back.
sleep 0.5
kill -STOP "$app_pid"
xdotool key --delay 0 Return
sleep 0.2
kill -CONT "$app_pid"
expect_title "lightlab | diffuse | ambient 0.5 | rotate 123, 0 | cube"
sleep 1  # until the field has taken the Return (a loaded machine lags)
echo "ok: 123 typed into the panel's rotate-x field set rot_x, and changed no stage"
press Tab
sleep 0.5
key_shot shift+F12 "$work/panel"
hidden=$shot
key_shot F12 "$work/panel"
"$bin" render --rotate-x 123 -o "$work/panel/ref-123.png" >/dev/null || fail "lightlab render failed"
[ "$(differing "$shot" "$work/panel/ref-123.png")" = "0" ] || fail "after the panel's edit, F12 is not lightlab render --rotate-x 123"
[ "$(differing "$hidden" "$shot")" = "0" ] || fail "Tab again did not hide the panel: Shift+F12 differs from F12"
echo "ok: Tab hides the panel again (Shift+F12 equals F12, which equals lightlab render --rotate-x 123)"
# H shows the list of keys over the picture (Shift+F12 only), and hides it again.
press h
sleep 0.5
key_shot shift+F12 "$work/panel"
keys=$shot
key_shot F12 "$work/panel"
n=$(differing "$keys" "$shot")
[ "$n" -gt 20000 ] || fail "H showed no list of keys: Shift+F12 differs from F12 in only $n pixels"
press h
sleep 0.5
key_shot shift+F12 "$work/panel"
[ "$(differing "$shot" "$work/panel/ref-123.png")" = "0" ] || fail "H again did not hide the list of keys"
echo "ok: H shows the list of keys ($n pixels) and hides it again"
# F11: the window fills the screen (1280 x 1024 here), and comes back to 800 x 600.
size() { xdotool getwindowgeometry "$wid" | awk '/Geometry/ { print $2 }'; }
press F11
for _ in $(seq 50); do [ "$(size)" = "1280x1024" ] && break; sleep 0.1; done
[ "$(size)" = "1280x1024" ] || fail "F11 left the window at $(size), not the screen's 1280x1024"
press F11
for _ in $(seq 50); do [ "$(size)" = "800x600" ] && break; sleep 0.1; done
[ "$(size)" = "800x600" ] || fail "F11 again left the window at $(size), not 800x600"
echo "ok: F11 fills the screen and comes back"
quit_window

# Presentation mode (--present, F9): the panel's text 1/40 of the window's height at least (its
# lines of text measured on Shift+F12's screenshot), the picture's lines thick (F12 is then
# lightlab render --line-width 6, the mode's width at 1000 rows); F9 leaves it and the text is
# as before; ] makes it 1.25 times larger.
mkdir "$work/present"
# line_pitch SHOT: the rows from the first line of the panel's equation to the second (bands of
# bright text in the panel's first 300 columns; the first is the title bar's).
line_pitch() {
    /usr/bin/python3 - "$1" <<'PY'
import sys
from PIL import Image
im = Image.open(sys.argv[1]).convert("RGB")
px = im.load()
ink = [any(sum(px[x, y]) > 600 for x in range(8, 300)) for y in range(im.size[1])] + [False]
bands, y = [], 0
while y < len(ink) - 1:
    if ink[y]:
        start = y
        while ink[y]:
            y += 1
        if y - start >= 5:  # a line of text, not an edge's row of anti-aliasing
            bands.append(start)
    y += 1
print(bands[2] - bands[1] if len(bands) > 2 else 0)
PY
}
start_window --present --panel show --stage specular --width 1280 --height 1000 --screenshot-dir "$work/present"
grep -q "presentation mode on" "$work/app.log" || fail "--present did not start presentation mode: $(cat "$work/app.log")"
sleep 1
key_shot shift+F12 "$work/present"
presented=$(line_pitch "$shot")
[ "$presented" -ge 25 ] || fail "in presentation mode the panel's lines of text are $presented rows apart, under 1/40 of 1000 rows"
# A probe pinned on the cube's top face: its n arrow (yellow, straight up) thick in Shift+F12's
# screenshot, named on a black box above its tip; none of it in F12's.
xdotool mousemove --window "$wid" 960 330 keydown ctrl click 1 keyup ctrl
for _ in $(seq 100); do grep -q "rendered  " "$work/app.log" && break; sleep 0.1; done
sleep 0.5
key_shot shift+F12 "$work/present"
yellow_width() {  # the widest run of pure yellow in the rows 65 to 120 above the probed point (the shaft)
    /usr/bin/python3 - "$1" <<'PY'
import sys
from PIL import Image
im = Image.open(sys.argv[1]).convert("RGB")
px = im.load()
best = 0
for y in range(210, 266):
    run = 0
    for x in range(900, 1021):
        run = run + 1 if px[x, y] == (255, 255, 0) else 0
        best = max(best, run)
print(best)
PY
}
thick=$(yellow_width "$shot")
[ "$thick" -ge 4 ] || fail "in presentation mode the probe's n arrow is $thick pixels wide on Shift+F12's screenshot"
key_shot F12 "$work/present"
[ "$(yellow_width "$shot")" = 0 ] || fail "F12 shows the probe's arrow: it is the window's, not the picture's"
xdotool mousemove --window "$wid" 1250 980 keydown ctrl click 1 keyup ctrl  # the background: no probe
sleep 0.5
"$bin" render --stage specular --width 1280 --height 1000 --line-width 6 -o "$work/present/ref.png" >/dev/null || fail "lightlab render --line-width 6 failed"
[ "$(differing "$shot" "$work/present/ref.png")" = "0" ] || fail "in presentation mode F12 is not lightlab render --line-width 6"
press F9
sleep 1
key_shot shift+F12 "$work/present"
plain=$(line_pitch "$shot")
[ "$plain" -lt "$presented" ] && [ "$plain" -lt 25 ] || fail "after F9 the panel's lines are $plain rows apart, as large as in presentation mode ($presented)"
key_shot F12 "$work/present"
"$bin" render --stage specular --width 1280 --height 1000 -o "$work/present/ref-plain.png" >/dev/null || fail "lightlab render failed"
[ "$(differing "$shot" "$work/present/ref-plain.png")" = "0" ] || fail "after F9 F12 is not lightlab render: the lines were not restored"
press bracketright
sleep 1
key_shot shift+F12 "$work/present"
larger=$(line_pitch "$shot")
[ "$larger" -gt "$plain" ] || fail "] did not make the panel's text larger ($larger rows apart, $plain before)"
echo "ok: presentation mode: the panel's lines $presented rows apart at 1000 rows, the probe's arrow $thick pixels wide, F12 lightlab render --line-width 6; F9 back to $plain, ] to $larger"
quit_window

# In Polish (--lang pl): the title and the panel in the sheet's language, with its letters (the
# font's coverage of every catalogue's character is tests/ui/FontsTest.cpp's); the picture the same.
for language in en pl; do
    mkdir "$work/$language"
    start_window --lang "$language" --panel show --stage diffuse --screenshot-dir "$work/$language"
    [ "$language" = en ] || expect_title "lightlab | diffuse | otaczające 0.5 | rotacja 0, 0"
    press l
    key_shot shift+F12 "$work/$language"
    cp "$shot" "$work/$language-panel.png"
    key_shot F12 "$work/$language"
    cp "$shot" "$work/$language-picture.png"
    quit_window
done
[ "$(differing "$work/en-picture.png" "$work/pl-picture.png")" = "0" ] || fail "in Polish F12 draws another picture"
n=$(differing "$work/en-panel.png" "$work/pl-panel.png")
[ "$n" -gt 2000 ] || fail "the Polish panel differs from the English one in only $n pixels: is it translated?"
[ -z "${LIGHTLAB_KEEP_SCREENSHOTS:-}" ] || cp "$work/pl-panel.png" "$LIGHTLAB_KEEP_SCREENSHOTS/window-panel-pl.png"
echo "ok: in Polish the title is Polish, the panel differs from the English one in $n pixels, F12's picture is the same"

echo "window test passed: $shots screenshots equal to lightlab render, two numbered after -o, $saves Ctrl+S scenes equal to F12's screenshots, and the panel"
