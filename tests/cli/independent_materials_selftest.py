#!/usr/bin/env python3
"""Checks the materials and lighting maps of the independent cube renderer (independent_cube.py,
the shared MATERIALS.md), on its own and, where LIGHTLAB is given, against `lightlab render`.

    independent_materials_selftest.py [LIGHTLAB] [--keep DIR] [--tolerance T]

On its own: the faces' (u, v) are upright and not mirrored as seen from outside; the wraps give
OpenGL 4.6's table 8.20 indices; the new options at their defaults, given explicitly, change no
byte; a texel's centre gives the texel under both filters; unlit-texture at --gamma 2.2 gives the
texels back; each new mistake changes the picture where it should. With LIGHTLAB: for a set of
states (colours, maps, filters, wraps, repeats, gamma) both draw the cube and at least 99.9% of
the interior pixels (3 x 3 neighbourhood on one face and, for nearest, one texel) agree within T
(default 3) / 255 per channel; the worst pixel of each state is printed. Mistakes lightlab does not
take are skipped there; the states of OPEN, where MATERIALS.md leaves the answer open, are
reported ("open") but not counted. Exits 1 on a failure, 2 on a usage error.
"""
import argparse
import os
import subprocess
import sys
import tempfile

import numpy as np
from PIL import Image

sys.dont_write_bytecode = True  # no __pycache__ in the source tree
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import independent_cube as ic  # noqa: E402

FAILURES = []


def note(ok, what):
    print(("ok    " if ok else "open  ") + what)


def check(ok, what):
    print(("ok    " if ok else "FAIL  ") + what)
    if not ok:
        FAILURES.append(what)


def make_images(d):
    """Small test images: an 8 x 8 'F' on four tinted quadrants, a 5 x 3 random one, a 2 x 2
    specular map (left white, right black) and a 4 x 4 emission map (an orange centre)."""
    a = np.zeros((8, 8, 3), np.uint8)
    for j in range(8):
        for i in range(8):
            a[j, i] = (40 + 200 * (i >= 4), 40 + 200 * (j >= 4), 120)
    glyph = ["........", ".######.", ".#......", ".####...", ".#......", ".#......", ".#......",
             "........"]
    for j, row in enumerate(glyph):
        for i, ch in enumerate(row):
            if ch == "#":
                a[j, i] = (255, 255, 255)
    rng = np.random.default_rng(7)
    r = rng.integers(0, 256, (3, 5, 3), dtype=np.uint8)
    s = np.zeros((2, 2, 3), np.uint8)
    s[:, 0] = 255
    e = np.zeros((4, 4, 3), np.uint8)
    e[1:3, 1:3] = (255, 120, 0)
    paths = {}
    for name, img in (("F8", a), ("rand53", r), ("spec2", s), ("emis4", e)):
        paths[name] = os.path.join(d, name + ".png")
        Image.fromarray(img, "RGB").save(paths[name])
    return paths


def opts(args, out="unused.png"):
    return ic.parse_args(list(args) + ["-o", out])


def standalone(img):
    # (u, v) of each face: right x down points into the face (not mirrored), and "up" is the
    # table's up (+Y for the sides, -Z on top, +Z underneath).
    faces = {(2, 1): (0, 1, 0), (2, -1): (0, 1, 0), (0, 1): (0, 1, 0), (0, -1): (0, 1, 0),
             (1, 1): (0, 0, -1), (1, -1): (0, 0, 1)}
    ok = True
    for (ax, sg), up in faces.items():
        n = np.zeros(3)
        n[ax] = sg
        c = n * 1.0
        pts = np.array([c, c, c])
        e = np.eye(3)
        t1, t2 = [k for k in range(3) if k != ax]
        h = 1e-3
        pts[1] += h * e[t1]
        pts[2] += h * e[t2]
        u, v = ic.face_uv(pts, np.array([n, n, n]))
        grad_u = (u[1] - u[0]) / h * e[t1] + (u[2] - u[0]) / h * e[t2]
        grad_v = (v[1] - v[0]) / h * e[t1] + (v[2] - v[0]) / h * e[t2]
        ok &= abs(u[0] - 0.5) < 1e-12 and abs(v[0] - 0.5) < 1e-12
        ok &= np.allclose(np.cross(grad_u, grad_v), -n * 0.25)  # |grad| = 1/2 each
        ok &= np.allclose(grad_v, -0.5 * np.array(up))
    check(ok, "faces' (u, v): centred, upright, not mirrored")

    i = np.arange(-9, 10)
    want = {"repeat": [(k % 4) for k in i],
            "clamp": [min(max(k, 0), 3) for k in i],
            "mirror": [[0, 1, 2, 3, 3, 2, 1, 0][k % 8] for k in i]}
    check(all(list(ic.wrap_index(i, 4, m)) == want[m] for m in ic.WRAPS),
          "wrap indices: repeat, clamp, mirror (GL 4.6 table 8.20)")

    base = ["--width", "240", "--height", "180", "--rotate-x", "35", "--rotate-y", "40",
            "--object-color", "0.8,0.4,0.2", "--specular", "0.6", "--gamma", "2.2"]
    explicit = base + ["--ambient-color", "0.8,0.4,0.2", "--diffuse-color", "0.8,0.4,0.2",
                       "--specular-color", "0.6,0.6,0.6", "--emission", "0,0,0",
                       "--terms", "ambient,diffuse,specular,emission", "--texture-repeat", "1,1"]
    check(np.array_equal(ic.render(opts(base)), ic.render(opts(explicit))),
          "the new options at their defaults change no byte")

    t = ic.load_map(img["rand53"])
    h, w = t.shape[:2]
    jj, ii = np.meshgrid(np.arange(h), np.arange(w), indexing="ij")
    u = ((ii + 0.5) / w).ravel()
    v = ((jj + 0.5) / h).ravel()
    ok = all(np.allclose(ic.sample(t, u + k, v - k, f, wr), t.reshape(-1, 3))
             for f in ic.FILTERS for wr in ("repeat", "mirror") for k in (0, 2))
    check(ok, "a texel's centre gives the texel (nearest, linear; repeat, mirror)")
    mid = ic.sample(t, np.array([1.0 / w]), np.array([0.5 / h]), "linear", "clamp")
    check(np.allclose(mid[0], (t[0, 0] + t[0, 1]) / 2), "linear halfway between two centres")

    # unlit-texture with nearest on the +Z-facing view: the texel itself, and with gamma too
    view = ["--width", "400", "--height", "300", "--rotate-x=-45", "--rotate-y", "35.26",
            "--texture", img["F8"], "--texture-filter", "nearest", "--mistake", "unlit-texture"]
    for g in ("1", "2.2"):
        o = opts(view + ["--gamma", g])
        pic = ic.render(o).astype(int)
        uv = ic.texture_coords(o)
        face = ic.face_ids(o)
        sel = face == 5
        tex = np.asarray(Image.open(img["F8"]).convert("RGB")).astype(int)
        i = np.floor(uv[..., 0][sel] * 8).astype(int)
        j = np.floor(uv[..., 1][sel] * 8).astype(int)
        err = np.abs(pic[sel] - tex[j, i]).max()
        check(sel.sum() > 1000 and err <= (0 if g == "1" else 1),
              f"unlit-texture at gamma {g} writes the texels (max error {err})")

    lit = ["--width", "240", "--height", "180", "--rotate-x", "35", "--rotate-y", "40",
           "--object-color", "0.3,0.3,0.3", "--ambient", "0.2", "--specular", "0.5",
           "--shininess", "64", "--light-dir=-0.3,-1,-0.6"]
    cube = ic.cube_mask(opts(lit))
    a = ic.render(opts(lit)).astype(int)
    b = ic.render(opts(lit + ["--mistake", "shininess-fraction"])).astype(int)
    check((b >= a).all() and (b > a).any(-1)[cube].mean() > 0.5,
          "shininess-fraction spreads the highlight (brighter on most of the lit cube)")
    a = ic.render(opts(lit + ["--texture", img["F8"]]))
    b = ic.render(opts(lit + ["--texture", img["F8"], "--mistake", "flipped-v"]))
    c = ic.render(opts(lit + ["--texture", img["F8"], "--texture-repeat", "1,2",
                              "--mistake", "flipped-v"]))
    check(not np.array_equal(a, b) and not np.array_equal(b, c), "flipped-v changes the picture")
    a = ic.render(opts(lit + ["--texture", img["F8"], "--gamma", "2.2"])).astype(int)
    b = ic.render(opts(lit + ["--texture", img["F8"], "--gamma", "2.2",
                              "--mistake", "double-gamma"])).astype(int)
    check((b >= a).all() and (b > a).any(-1)[cube].mean() > 0.5,
          "double-gamma: brighter, never darker")


def interior(o, face, nearest, w_h):
    """Pixels whose 3 x 3 neighbourhood lies on one face (and, for nearest, one texel)."""
    h, w = face.shape
    key = face.astype(np.int64)
    if nearest:
        uv = ic.texture_coords(o)
        iu = np.floor(np.nan_to_num(uv[..., 0]) * w_h[0]).astype(np.int64)
        iv = np.floor(np.nan_to_num(uv[..., 1]) * w_h[1]).astype(np.int64)
        key = key * 10**12 + iu * 10**6 + iv
    ok = face >= 0
    for dy in (-1, 0, 1):
        for dx in (-1, 0, 1):
            shifted = np.full_like(key, -1)
            ys = slice(max(0, dy), h + min(0, dy))
            yd = slice(max(0, -dy), h + min(0, -dy))
            xs = slice(max(0, dx), w + min(0, dx))
            xd = slice(max(0, -dx), w + min(0, -dx))
            shifted[yd, xd] = key[ys, xs]
            ok &= shifted == key
    return ok


def states(img):
    F, R, S, E = img["F8"], img["rand53"], img["spec2"], img["emis4"]
    common = ["--rotate-x", "35", "--rotate-y", "40"]
    return [
        common + ["--ambient-color", "0.2,0.1,0.05", "--diffuse-color", "0.9,0.3,0.1",
                  "--specular-color", "0.2,0.9,0.4", "--shininess", "20",
                  "--light-dir=-0.4,-1,-0.7"],
        common + ["--emission", "0.3,0.1,0", "--object-color", "0.2,0.4,0.9", "--ambient", "0.3"],
        common + ["--emission", "0.3,0.1,0", "--terms", "emission,diffuse",
                  "--object-color", "0.2,0.4,0.9"],
        common + ["--texture", F, "--texture-filter", "nearest", "--object-color", "1,1,1"],
        common + ["--texture", F, "--texture-filter", "linear", "--object-color", "1,0.8,0.6"],
        common + ["--texture", R, "--texture-filter", "nearest", "--texture-wrap", "mirror",
                  "--texture-repeat", "2.5,1.7", "--object-color", "1,1,1"],
        common + ["--texture", R, "--texture-filter", "linear", "--texture-wrap", "repeat",
                  "--texture-repeat", "1.5,2.25", "--object-color", "1,1,1"],
        common + ["--texture", R, "--texture-filter", "linear", "--texture-wrap", "clamp",
                  "--texture-repeat", "1.3,1.6", "--object-color", "1,1,1"],
        common + ["--texture", R, "--texture-filter", "linear", "--texture-wrap", "mirror",
                  "--texture-repeat", "2.2,1.4", "--object-color", "1,1,1", "--gamma", "2.2"],
        common + ["--texture", F, "--texture-filter", "nearest", "--gamma", "2.2",
                  "--object-color", "0.9,0.9,0.9", "--specular", "0.5"],
        common + ["--specular-map", S, "--texture-filter", "nearest", "--specular", "1",
                  "--shininess", "8", "--light-dir=-0.3,-1,-0.6", "--object-color", "0.3,0.3,0.6"],
        common + ["--emission-map", E, "--texture-filter", "nearest", "--emission", "0,0,0.2",
                  "--object-color", "0.2,0.5,0.2"],
        common + ["--texture", F, "--specular-map", S, "--emission-map", E,
                  "--texture-filter", "linear", "--specular-color", "1,0.8,0.2",
                  "--shininess", "10", "--light-dir=-0.3,-1,-0.6", "--gamma", "1.8"],
        ["--rotate-x=-120", "--rotate-y", "200", "--texture", F, "--texture-filter", "nearest",
         "--object-color", "1,1,1", "--light-dir=0.5,0.7,-0.4", "--two-sided"],
        ["--rotate-x", "150", "--rotate-y=-30", "--texture", F, "--texture-filter", "nearest",
         "--object-color", "1,1,1", "--light-dir=0.3,1,0.2"],
        common + ["--texture", F, "--texture-filter", "nearest", "--mistake", "ambient-only",
                  "--emission", "0.2,0,0.3"],
    ] + [common + ["--texture", F, "--texture-filter", "nearest", "--specular", "0.7",
                   "--gamma", "2.2", "--object-color", "1,1,1", "--mistake", m]
         for m in ("shininess-fraction", "flipped-v", "unlit-texture", "double-gamma")]


# States where MATERIALS.md leaves the answer open and the two renderers read it differently:
# drawn and reported, not counted as failures. The gamma mistake with a map: this renderer changes
# only the output's exponent (the texels are linearised with --gamma, as the texture's format
# would); lightlab (seen as a black box) linearises the texels with the mistaken gamma as well.
OPEN = [["--rotate-x", "35", "--rotate-y", "40", "--texture-filter", "nearest",
         "--mistake", "gamma"] + g for g in ([], ["--gamma", "2.2"])]


def against(lightlab, img, tmp, tol):
    lightlab_mistakes = None
    todo = [(a, False) for a in states(img)]
    todo += [(a[:4] + ["--texture", img["F8"]] + a[4:], True) for a in OPEN]
    for k, (args, is_open) in enumerate(todo):
        o = opts(args, os.path.join(tmp, f"me{k}.png"))
        mk = o.mistake
        if mk and lightlab_mistakes is not None and mk not in lightlab_mistakes:
            print(f"skip  state {k}: lightlab has no --mistake {mk}")
            continue
        theirs = os.path.join(tmp, f"ll{k}.png")
        run = subprocess.run([lightlab, "render", "--no-axes", *args, "-o", theirs],
                             capture_output=True, text=True)
        if run.returncode != 0:
            if mk and "mistake" in run.stderr:
                print(f"skip  state {k}: lightlab does not take --mistake {mk}")
                continue
            check(False, f"state {k}: lightlab failed: {run.stderr.strip()[-300:]}")
            continue
        mine = ic.render(o).astype(int)
        Image.fromarray(mine.astype(np.uint8), "RGB").save(o.output)
        ll = np.asarray(Image.open(theirs).convert("RGB")).astype(int)
        nearest = o.texture_filter == "nearest" and any(
            (o.texture, o.specular_map, o.emission_map))
        name = o.texture or o.specular_map or o.emission_map
        wh = ic.load_map(name).shape[1::-1] if name else (1, 1)
        sel = interior(o, ic.face_ids(o), nearest, wh)
        diff = np.abs(mine - ll).max(axis=-1)
        agree = (diff[sel] <= tol).mean() if sel.any() else 0.0
        y, x = np.unravel_index(np.argmax(np.where(sel, diff, -1)), diff.shape)
        (note if is_open else check)(
              sel.sum() > 1000 and agree >= 0.999,
              f"state {k}: {agree * 100:.3f}% of {sel.sum()} interior pixels within {tol}/255; "
              f"worst ({x},{y}) mine {tuple(mine[y, x])} lightlab {tuple(ll[y, x])}: "
              f"{' '.join(os.path.basename(a) if a.endswith('.png') else a for a in args)}")


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("lightlab", nargs="?", help="the lightlab binary (optional)")
    p.add_argument("--keep", help="keep the pictures in this folder")
    p.add_argument("--tolerance", type=int, default=3, help="per channel, in 1/255 (default 3)")
    a = p.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        d = a.keep or tmp
        os.makedirs(d, exist_ok=True)
        img = make_images(d)
        standalone(img)
        if a.lightlab:
            against(a.lightlab, img, d, a.tolerance)
    print(f"{len(FAILURES)} failure(s)")
    return 1 if FAILURES else 0


if __name__ == "__main__":
    sys.exit(main())
