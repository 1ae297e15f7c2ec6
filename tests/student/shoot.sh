#!/bin/bash
# shoot.sh OUTDIR - build the student's program and take its screenshots
# under a fresh Xvfb (Mesa llvmpipe), writing OUTDIR/manifest.tsv.
#
# Part one runs without a window manager and reads the framebuffer with
# glReadPixels (--shot). Part two starts twm on the same server, drives a
# running program with real key presses (xdotool) and grabs the screen,
# the framed window and the client area with ImageMagick's import.
set -euo pipefail

here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
out="${1:?usage: shoot.sh OUTDIR}"
mkdir -p "$out"
out="$(cd "$out" && pwd)"
rm -f "$out"/*.png "$out"/*.jpg "$out"/manifest.tsv

work="$(mktemp -d /tmp/student-shoot.XXXXXX)"
bin="$work/student"
bash "$here/build.sh" "$bin"

export LIBGL_ALWAYS_SOFTWARE=1
export GALLIUM_DRIVER=llvmpipe
unset WAYLAND_DISPLAY

pids=()
cleanup() {
    local p
    for ((i = ${#pids[@]} - 1; i >= 0; i--)); do
        p="${pids[$i]}"
        kill "$p" 2>/dev/null || true
    done
    for p in "${pids[@]}"; do
        wait "$p" 2>/dev/null || true
    done
    rm -rf "$work"
}
trap cleanup EXIT

# --- a fresh X server on a free display (Xvfb picks it: -displayfd) -----
exec 3>"$work/displayfd"
Xvfb -displayfd 3 -screen 0 1280x1024x24 -nolisten tcp -noreset \
    >"$work/xvfb.log" 2>&1 &
pids+=($!)
exec 3>&-
for _ in $(seq 100); do
    [ -s "$work/displayfd" ] && break
    sleep 0.05
done
[ -s "$work/displayfd" ] || { echo "Xvfb did not start" >&2; cat "$work/xvfb.log" >&2; exit 1; }
export DISPLAY=":$(head -n1 "$work/displayfd" | tr -d '[:space:]')"
for _ in $(seq 100); do
    xdpyinfo >/dev/null 2>&1 && break
    sleep 0.05
done

# --- manifest --------------------------------------------------------------
manifest="$out/manifest.tsv"
printf 'file\tobject\trotate_x\trotate_y\tambient\tmistake\tcube_size\tobject_color\tclear_color\taxes\tfovy\tcapture\n' >"$manifest"
row() {  # file object rx ry ambient mistake size ocolor ccolor axes fovy capture
    local IFS=$'\t'
    printf '%s\n' "$*" >>"$manifest"
}

# shot FILE OBJECT RX RY AMBIENT MISTAKE SIZE OCOLOR CCOLOR AXES FOVY CAPTURE [extra args]
# passes only what differs from the program's defaults, so the defaults
# themselves are exercised too
shot() {
    local file=$1 obj=$2 rx=$3 ry=$4 amb=$5 mis=$6 size=$7 ocol=$8 ccol=$9
    local axes=${10} fovy=${11} cap=${12}
    shift 12
    local args=(--rotate-x "$rx" --rotate-y "$ry" --shot "$out/$file")
    [ "$obj" = ellipsoid ] && args+=(--object ellipsoid)
    [ "$mis" != none ] && args+=(--mistake "$mis")
    if [ "$obj" = cube ]; then
        [ "$size" != 2 ] && args+=(--cube-size "$size")
        [ "$ocol" != 0,1,0 ] && args+=(--object-color "$ocol")
    else
        [ "$ocol" != 1,1,0 ] && args+=(--object-color "$ocol")
    fi
    [ "$ccol" != 0,0,0 ] && args+=(--clear-color "$ccol")
    [ "$axes" = 0 ] && args+=(--no-axes)
    [ "$fovy" != 45 ] && args+=(--fovy "$fovy")
    [ "$cap" = readpixels-noflip ] && args+=(--no-flip)
    "$bin" "${args[@]}" "$@" >"$work/last.out"
    [ -s "$out/$file" ] || { echo "no picture: $file" >&2; exit 1; }
    row "$file" "$obj" "$rx" "$ry" "$amb" "$mis" "$size" "$ocol" "$ccol" "$axes" "$fovy" "$cap"
}

mistakes="normal-matrix light-sign abs-max no-ambient ambient-only inward-normals radians rotation-order"

# (a) correct pictures, defaults
for r in "0 0" "20 -35" "35 40" "-30 60" "15 195"; do
    set -- $r
    shot "correct_rx$1_ry$2.png" cube "$1" "$2" 0.5 none 2 0,1,0 0,0,0 1 45 readpixels
done

# (b) every mistake at (35,40) and (20,-35)
for m in $mistakes; do
    for r in "35 40" "20 -35"; do
        set -- $r
        shot "mistake_${m}_rx$1_ry$2.png" cube "$1" "$2" 0.5 "$m" 2 0,1,0 0,0,0 1 45 readpixels
    done
done

# (c) the choices the sheet leaves open, correct, at (35,40)
shot open_cube1_rx35_ry40.png        cube 35 40 0.5 none 1 0,1,0   0,0,0       1 45 readpixels
shot open_cube3_rx35_ry40.png        cube 35 40 0.5 none 3 0,1,0   0,0,0       1 45 readpixels
shot open_color080_rx35_ry40.png     cube 35 40 0.5 none 2 0,0.8,0 0,0,0       1 45 readpixels
shot open_clear_rx35_ry40.png        cube 35 40 0.5 none 2 0,1,0   0.2,0.3,0.3 1 45 readpixels
shot open_noaxes_rx35_ry40.png       cube 35 40 0.5 none 2 0,1,0   0,0,0       0 45 readpixels
shot open_fovy60_rx35_ry40.png       cube 35 40 0.5 none 2 0,1,0   0,0,0       1 60 readpixels
shot open_noflip_rx35_ry40.png       cube 35 40 0.5 none 2 0,1,0   0,0,0       1 45 readpixels-noflip

# (d) the ellipsoid (MakeEgg 1.3, 0.7, 50, 10) at (10,25); cube_size is "-"
shot egg_yellow_rx10_ry25.png        ellipsoid 10 25 0.5 none          - 1,1,0       0,0,0 1 45 readpixels
shot egg_orange_rx10_ry25.png        ellipsoid 10 25 0.5 none          - 0.9,0.4,0.1 0,0,0 1 45 readpixels
shot egg_normal-matrix_rx10_ry25.png ellipsoid 10 25 0.5 normal-matrix - 1,1,0       0,0,0 1 45 readpixels

# (e) ambient 1.1: six F2 presses from 0.5, through --keys
shot ambient1.1_keys_rx35_ry40.png   cube 35 40 1.1 none 2 0,1,0 0,0,0 1 45 readpixels \
    --keys f2,f2,f2,f2,f2,f2 --print-state
last="$(tail -n1 "$work/last.out")"
[ "$last" = "rot_x=35 rot_y=40 ambient=1.1" ] || { echo "--keys gave: $last" >&2; exit 1; }

# (g) JPEG (quality 75) of readpixels shots
for m in none light-sign no-ambient; do
    if [ "$m" = none ]; then src=correct_rx35_ry40.png; else src="mistake_${m}_rx35_ry40.png"; fi
    convert "$out/$src" -quality 75 "$out/jpeg_${m}_rx35_ry40.jpg"
    row "jpeg_${m}_rx35_ry40.jpg" cube 35 40 0.5 "$m" 2 0,1,0 0,0,0 1 45 jpeg
done

# (f) under twm: real key presses, then root / frame / window grabs ------
cat >"$work/twmrc" <<'EOF'
UsePPosition "on"
RandomPlacement
NoGrabServer
BorderWidth 2
TitleFont "fixed"
MenuFont "fixed"
IconFont "fixed"
ResizeFont "fixed"
IconManagerFont "fixed"
EOF
xsetroot -solid '#3a5f8a'
twm -f "$work/twmrc" >"$work/twm.log" 2>&1 &
pids+=($!)
sleep 0.5
xlogo -geometry 200x200+1020+780 >/dev/null 2>&1 &
pids+=($!)
xdotool search --sync --onlyvisible --name '^xlogo$' >/dev/null

keys=(Up Up Up Up Up Up Up Right Right Right Right Right Right Right Right)
for m in none normal-matrix; do
    args=(--print-state)
    [ "$m" != none ] && args+=(--mistake "$m")
    "$bin" "${args[@]}" >"$work/state.txt" 2>"$work/student.err" &
    spid=$!
    pids+=($spid)
    wid="$(timeout 20 xdotool search --sync --onlyvisible --name '^student lab$' | head -n1)"
    sleep 0.3
    # focus: twm focuses the window under the pointer; also ask directly
    xdotool mousemove --window "$wid" 400 300
    xdotool windowfocus "$wid" 2>/dev/null || true
    sleep 0.2
    xdotool key --delay 40 "${keys[@]}"
    ok=0
    for _ in $(seq 100); do
        if [ "$(wc -l <"$work/state.txt")" -ge ${#keys[@]} ]; then ok=1; break; fi
        sleep 0.05
    done
    last="$(tail -n1 "$work/state.txt")"
    if [ $ok != 1 ] || [ "$last" != "rot_x=35 rot_y=40 ambient=0.5" ]; then
        echo "keys did not arrive ($m): $(wc -l <"$work/state.txt") lines, last: $last" >&2
        exit 1
    fi
    xdotool mousemove 1270 1010   # pointer out of the way (grabs have no cursor anyway)
    sleep 0.4                     # let it redraw the last state
    import -window root "PNG24:$out/twm_root_${m}_rx35_ry40.png"
    import -frame -window "$wid" "PNG24:$out/twm_frame_${m}_rx35_ry40.png"
    import -window "$wid" "PNG24:$out/twm_window_${m}_rx35_ry40.png"
    for c in root frame window; do
        row "twm_${c}_${m}_rx35_ry40.png" cube 35 40 0.5 "$m" 2 0,1,0 0,0,0 1 45 "$c"
    done
    xdotool windowfocus "$wid" 2>/dev/null || true
    xdotool key Escape
    for _ in $(seq 100); do
        kill -0 "$spid" 2>/dev/null || break
        sleep 0.05
    done
    kill "$spid" 2>/dev/null || true
    wait "$spid" 2>/dev/null || true
done

echo "$(($(wc -l <"$manifest") - 1)) pictures in $out"
