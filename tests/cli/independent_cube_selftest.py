#!/usr/bin/env python3
"""Checks the independent cube renderer (independent_cube.py) against `lightlab render`.

    independent_cube_selftest.py LIGHTLAB [--states N] [--seed S] [--keep DIR]

For the defaults at 800 x 600 and N random correct states (seeded) it draws the cube with
both and asserts that
  - the masks (where the cube is) agree except within one pixel of the renderer's silhouette;
    lightlab's mask is where two of its pictures, on black and on white, agree;
  - at least 99% of the pixels both draw the cube at agree within 1/255 per channel, and at least
    99.9% of the interior ones (those whose 3 x 3 neighbourhood lies on one face of the cube);
  - the background where neither draws the cube is the same;
  - --flip gives the rows in the reverse order.
Prints one line a state and a summary; exits 1 on a failure, 2 on a usage error.
"""
import argparse
import math
import os
import random
import subprocess
import sys
import tempfile

import numpy as np
from PIL import Image

sys.dont_write_bytecode = True  # no __pycache__ in the source tree
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import independent_cube as ic  # noqa: E402

MIN_AGREE = 0.99
MIN_AGREE_INTERIOR = 0.999


# The mistakes both draw (no-renormalize changes nothing on the flat cube; radians-twice is the
# renderer's own, lightlab's check draws it without a --mistake).
MISTAKES = ["normal-matrix", "light-sign", "eye-space", "abs-max", "no-ambient", "ambient-only", "inward-normals",
            "radians", "rotation-order", "gamma", "reflect-sign", "back-specular", "eye-origin"]


def random_state(rng, i, mistake=None):
    """One state, correct or with `mistake`: (lightlab's options, the renderer's options), both as argv lists."""
    if i == 0:
        s = dict(width=800, height=600, rx=0.0, ry=0.0, ambient=0.5, lc=(1, 1, 1),
                 ld=(0, -1, 0), oc=(0, 1, 0), ks=0.0, alpha=32.0, two_sided=False, terms=None,
                 gamma=1.0, zoom=1.0)
    else:
        def unit():
            return round(rng.uniform(0.0, 1.0), 3)

        def direction():
            while True:
                v = [round(rng.uniform(-1.0, 1.0), 3) for _ in range(3)]
                if math.sqrt(sum(c * c for c in v)) > 0.2:
                    return tuple(v)

        terms = None
        if rng.random() < 0.25:
            pick = [t for t in ic.TERMS if rng.random() < 0.6]
            terms = ",".join(pick or ["diffuse"])
        s = dict(width=rng.choice([160, 240, 320, 400, 640]), height=rng.choice([120, 200, 240, 300, 480]),
                 rx=round(rng.uniform(-180.0, 180.0), 2), ry=round(rng.uniform(-180.0, 180.0), 2),
                 ambient=unit(), lc=(unit(), unit(), unit()), ld=direction(),
                 oc=(unit(), unit(), unit()), ks=unit() if rng.random() < 0.7 else 0.0,
                 alpha=float(rng.choice([1, 4, 16, 32, 100, 512])),
                 two_sided=rng.random() < 0.4, terms=terms,
                 gamma=1.0 if rng.random() < 0.5 else round(rng.uniform(1.0, 3.0), 2),
                 zoom=1.0 if rng.random() < 0.5 else round(rng.uniform(1.0, 2.0), 3))
    fovy = math.degrees(2.0 * math.atan(math.tan(math.radians(22.5)) / s["zoom"]))

    def triple(v):
        return ",".join(repr(float(c)) for c in v)

    # --NAME=VALUE: a value such as -0.5,1,0 would read as an option after a space
    common = [f"--width={s['width']}", f"--height={s['height']}",
              f"--rotate-x={s['rx']!r}", f"--rotate-y={s['ry']!r}",
              f"--ambient={s['ambient']!r}", f"--light-color={triple(s['lc'])}",
              f"--light-dir={triple(s['ld'])}", f"--object-color={triple(s['oc'])}",
              f"--specular={s['ks']!r}", f"--shininess={s['alpha']!r}",
              f"--gamma={s['gamma']!r}"]
    if s["two_sided"]:
        common.append("--two-sided")
    if s["terms"]:
        common.append(f"--terms={s['terms']}")
    if mistake:
        common.append(f"--mistake={mistake}")
        s["mistake"] = mistake
    lightlab = ["render", "--object", "cube", "--no-axes", f"--zoom={s['zoom']!r}"] + common
    mine = common + [f"--fovy={fovy!r}"]
    return s, lightlab, mine


def read_rgb(path):
    with Image.open(path) as im:
        return np.asarray(im.convert("RGB")).astype(np.int16)


def near_edge(mask):
    """Pixels whose 3 x 3 neighbourhood holds both values of mask."""
    p = np.pad(mask, 1, mode="edge")
    h, w = mask.shape
    stack = np.stack([p[dy:dy + h, dx:dx + w] for dy in range(3) for dx in range(3)])
    return stack.any(axis=0) & ~stack.all(axis=0)


def face_interior(o):
    """Pixels whose 3 x 3 neighbourhood lies on one face (the renderer's picture rows)."""
    face = ic.face_ids(o)
    p = np.pad(face, 1, mode="edge")
    h, w = face.shape
    same = np.ones(face.shape, dtype=bool)
    for dy in range(3):
        for dx in range(3):
            same &= p[dy:dy + h, dx:dx + w] == face
    return same & (face >= 0)


def run_lightlab(exe, args, out, background):
    cmd = [exe] + args + [f"--background={background}", "-o", out]
    r = subprocess.run(cmd, capture_output=True, text=True, timeout=120)
    if r.returncode != 0:
        raise RuntimeError(f"{' '.join(cmd)} failed ({r.returncode}): {r.stderr.strip()}")
    return read_rgb(out)


def check_state(exe, i, rng, tmp, mistakes=False):
    mistake = MISTAKES[(i - 1) % len(MISTAKES)] if mistakes and i > 0 else None
    s, ll_args, my_args = random_state(rng, i, mistake)
    black = run_lightlab(exe, ll_args, os.path.join(tmp, f"ll{i}-black.png"), "0,0,0")
    white = run_lightlab(exe, ll_args, os.path.join(tmp, f"ll{i}-white.png"), "1,1,1")
    ll_mask = np.all(black == white, axis=-1)

    o = ic.parse_args(my_args + ["--background=0,0,0", "-o", os.path.join(tmp, f"me{i}.png")])
    mine = ic.render(o).astype(np.int16)
    Image.fromarray(mine.astype(np.uint8), "RGB").save(o.output)
    my_mask = ic.cube_mask(o)
    o.flip = True
    flip_ok = np.array_equal(ic.render(o), mine[::-1].astype(np.uint8))
    o.flip = False

    failures = []
    if mine.shape != black.shape:
        return s, [f"sizes differ: {mine.shape} and {black.shape}"], {}
    if not flip_ok:
        failures.append("--flip is not the rows reversed")
    differ = my_mask != ll_mask
    bad_mask = differ & ~near_edge(my_mask)
    both = my_mask & ll_mask
    close = np.all(np.abs(mine - black) <= 1, axis=-1)
    interior = face_interior(o) & ll_mask
    neither = ~my_mask & ~ll_mask
    n_both = int(both.sum())
    agree = float(close[both].mean()) if n_both else 1.0
    agree_int = float(close[interior].mean()) if interior.any() else 1.0
    bg_bad = int((~close & neither).sum())
    fig = dict(both=n_both, close=int(close[both].sum()), agree=agree,
               interior=int(interior.sum()), agree_interior=agree_int,
               mask_diff=int(differ.sum()), mask_bad=int(bad_mask.sum()),
               max_diff=int(np.abs(mine - black)[both].max()) if n_both else 0)
    if n_both == 0:
        failures.append("neither draws the cube")
    if bad_mask.any():
        ys, xs = np.nonzero(bad_mask)
        failures.append(f"masks differ away from an edge at {int(bad_mask.sum())} pixels "
                        f"(first at column {xs[0]}, row {ys[0]})")
    if agree < MIN_AGREE:
        failures.append(f"only {agree:.4%} of the cube's pixels agree within 1/255 (< {MIN_AGREE:.0%})")
    if agree_int < MIN_AGREE_INTERIOR:
        failures.append(f"only {agree_int:.4%} of the interior pixels agree (< {MIN_AGREE_INTERIOR:.1%})")
    if bg_bad:
        failures.append(f"the background differs at {bg_bad} pixels")
    return s, failures, fig


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("lightlab", help="the lightlab executable")
    ap.add_argument("--states", type=int, default=12,
                    help="how many random states after the defaults (default 12)")
    ap.add_argument("--seed", type=int, default=20240531, help="the random seed")
    ap.add_argument("--keep", metavar="DIR", help="keep the pictures in DIR")
    ap.add_argument("--mistakes", action="store_true",
                    help="each random state drawn with a mistake (--mistake) by both, in turn")
    a = ap.parse_args()
    if not os.access(a.lightlab, os.X_OK):
        ap.error(f"{a.lightlab} is not an executable")
    rng = random.Random(a.seed)
    failed = 0
    worst, worst_int, total_both, total_close = 1.0, 1.0, 0, 0
    with tempfile.TemporaryDirectory() as scratch:
        tmp = a.keep or scratch
        if a.keep:
            os.makedirs(tmp, exist_ok=True)
        for i in range(a.states + 1):
            s, failures, fig = check_state(a.lightlab, i, rng, tmp, a.mistakes)
            desc = (f"{s['width']}x{s['height']} rot {s['rx']},{s['ry']} zoom {s['zoom']} "
                    f"ks {s['ks']} alpha {s['alpha']:g} gamma {s['gamma']}"
                    f"{' two-sided' if s['two_sided'] else ''}"
                    f"{' terms ' + s['terms'] if s['terms'] else ''}"
                    f"{' mistake ' + s['mistake'] if s.get('mistake') else ''}")
            if fig:
                worst = min(worst, fig["agree"])
                worst_int = min(worst_int, fig["agree_interior"])
                total_both += fig["both"]
                total_close += fig["close"]
                line = (f"cube px {fig['both']}, agree {fig['agree']:.4%}, interior "
                        f"{fig['agree_interior']:.4%} of {fig['interior']}, max diff "
                        f"{fig['max_diff']}, mask diff {fig['mask_diff']} ({fig['mask_bad']} off edge)")
            else:
                line = ""
            print(f"state {i:2d} {'ok  ' if not failures else 'FAIL'} {desc}: {line}")
            for f in failures:
                print(f"         {f}")
            failed += bool(failures)
    overall = total_close / total_both if total_both else 0.0
    print(f"{a.states + 1 - failed} of {a.states + 1} states pass (the defaults and {a.states} "
          f"random); cube pixels within 1/255: "
          f"{overall:.4%} overall, worst state {worst:.4%}, worst interior {worst_int:.4%}")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
