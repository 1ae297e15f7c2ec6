#!/usr/bin/env python3
"""An independent test renderer of the lab's cube: a second opinion for lightlab's pictures.

Written from the lab sheet's conventions alone, independently of lightlab's code (it shares no
source, shader or matrix routine with it): it casts one ray through each pixel's centre with numpy
(float64), finds the face of the cube [-1,1]^3 the ray enters, and evaluates the lighting sum of one
directional light there, either correctly or with one of the known student mistakes (--mistake),
so that `lightlab check` can be tested against pictures it did not draw itself.

    independent_cube.py [--width W] [--height H] [--fovy DEG] [--rotate-x DEG] [--rotate-y DEG]
        [--ambient A] [--light-color R,G,B] [--light-dir X,Y,Z] [--object-color R,G,B]
        [--specular KS] [--shininess ALPHA] [--two-sided] [--terms LIST] [--gamma G]
        [--background R,G,B] [--flip] [--mistake NAME]
        [--ambient-color R,G,B] [--diffuse-color R,G,B] [--specular-color R,G,B] [--emission R,G,B]
        [--texture FILE.png] [--specular-map FILE.png] [--emission-map FILE.png]
        [--texture-filter nearest|linear] [--texture-wrap repeat|clamp|mirror]
        [--texture-repeat U,V]
        -o OUT.png

Conventions: pixel centres in NDC, glm::perspective(fovy, W/H, 0.1, 100), glm::lookAt((5,5,5),
(0,0,0), (0,1,0)), M = Rx(rot_x) * Ry(rot_y), flat outward face normals, back faces culled,
n = transpose(inverse(mat3(M))) n_o, l = -L, v = normalize(e - p), d = max(0, n.l) (|n.l| with
n flipped per light when two-sided), Phong r = 2 (n.l) n - l, s = max(0, r.v)^alpha where n.l > 0,
C_f = clamp(C_m C_l (A_l + d) + C_l k_s s, 0, 1), C_out = C_f^(1/gamma), round(c * 255).
PNG rows top to bottom (--flip: bottom to top, as glReadPixels gives them).

Materials and lighting maps (the shared MATERIALS.md): the material's colours k_a
(--ambient-color), k_d (--diffuse-color), both C_m by default, k_s as a colour (--specular-color,
which replaces --specular's grey) and the emission k_e (--emission, default 0), so that
C_f = clamp(k_e + C_l (k_a A_l + k_d d + k_s s), 0, 1); --terms also takes emission (the default
keeps all four). Maps (PNG or JPEG files, read with PIL as RGB, T/255): --texture, the diffuse map
D (k_a D and k_d D), --specular-map S (k_s S), --emission-map E (k_e + E), sampled per fragment at
the face's (u, v): +Z ((x+1)/2, (1-y)/2), -Z ((1-x)/2, (1-y)/2), +X ((1-z)/2, (1-y)/2),
-X ((z+1)/2, (1-y)/2), +Y ((x+1)/2, (z+1)/2), -Y ((x+1)/2, (1-z)/2) in object space, v down, the
image's top-left texel at (0, 0); u' = u * repeat_u, v' = v * repeat_v (--texture-repeat); texel i
of W covers [i/W, (i+1)/W); --texture-filter nearest (the texel i = floor(u' W)) or linear
(bilinear between the four nearest texel centres, i0 = floor(u' W - 1/2)); --texture-wrap repeat,
clamp or mirror applied to the integer texel indices as GL_REPEAT, GL_CLAMP_TO_EDGE and
GL_MIRRORED_REPEAT do (OpenGL 4.6, section 8.14.2). Where gamma G != 1 each texel is linearised,
(T/255)^G, before it is filtered (the output is C_f^(1/G) as without maps). Mistakes for the maps:
shininess-fraction (exponent alpha/128), flipped-v (v -> 1 - v before the repeat), unlit-texture
(C_f = D, no lighting; needs --texture), double-gamma (texels not linearised, output still
C_f^(1/G)); the gamma mistake changes only the output's exponent (texels are linearised with
--gamma); ambient-only and no-ambient keep the emission (k_e is no term of the light). The sum is
evaluated per fragment only (the cube is flat; MATERIALS.md's Gouraud variant is not drawn).

Usable as a module: render(options) returns the picture as an H x W x 3 uint8 array (rows as in
the PNG), cube_mask(options) where the cube is, face_ids(options) which face each pixel shows,
texture_coords(options) the maps' (u', v') there; parse_args(argv) makes the options. A value
that begins with a minus sign is given as --light-dir=-1,-1,0 (argparse would take "-1,-1,0" after
a space for an option).
"""
import argparse
import math
import sys

import numpy as np

EYE = np.array([5.0, 5.0, 5.0])
CENTRE = np.array([0.0, 0.0, 0.0])
UP = np.array([0.0, 1.0, 0.0])
NEAR, FAR = 0.1, 100.0
TERMS = ("ambient", "diffuse", "specular")  # the lit terms (the selftest draws from these)
ALL_TERMS = TERMS + ("emission",)  # --terms's choices and default (MATERIALS.md)

MISTAKES = (
    "normal-matrix", "light-sign", "eye-space", "abs-max", "no-ambient", "ambient-only",
    "inward-normals", "radians", "radians-twice", "rotation-order", "gamma", "reflect-sign",
    "back-specular", "eye-origin", "no-renormalize",
    # MATERIALS.md's
    "shininess-fraction", "flipped-v", "unlit-texture", "double-gamma",
)
FILTERS = ("nearest", "linear")
WRAPS = ("repeat", "clamp", "mirror")


# ---------------------------------------------------------------------------- matrices

def rot_x(a):
    """glm::rotate(a, (1,0,0)): right-handed, column vectors."""
    c, s = math.cos(a), math.sin(a)
    return np.array([[1.0, 0.0, 0.0], [0.0, c, -s], [0.0, s, c]])


def rot_y(a):
    """glm::rotate(a, (0,1,0)): right-handed, column vectors."""
    c, s = math.cos(a), math.sin(a)
    return np.array([[c, 0.0, s], [0.0, 1.0, 0.0], [-s, 0.0, c]])


def view_rotation(eye=EYE, centre=CENTRE, up=UP):
    """mat3 of glm::lookAt: rows s, u, -f (the view matrix is [R | -R e])."""
    f = centre - eye
    f = f / np.linalg.norm(f)
    s = np.cross(f, up)
    s = s / np.linalg.norm(s)
    u = np.cross(s, f)
    return np.array([s, u, -f])


def model_matrix(rx_deg, ry_deg, mistake=None):
    """mat3(M): M = Rx(rot_x) * Ry(rot_y), or as the mistake builds it."""
    if mistake == "radians":
        ax, ay = rx_deg, ry_deg  # the degree numbers taken as radians
    elif mistake == "radians-twice":
        k = (math.pi / 180.0) ** 2
        ax, ay = rx_deg * k, ry_deg * k
    else:
        ax, ay = math.radians(rx_deg), math.radians(ry_deg)
    if mistake == "rotation-order":
        return rot_y(ay) @ rot_x(ax)
    return rot_x(ax) @ rot_y(ay)


# ---------------------------------------------------------------------------- ray casting

def _rays(o):
    """World-space ray directions through the pixel centres, shape (H, W, 3), window rows j from
    the bottom (row 0 at the bottom); not normalised: eye-space z = -1, so t is the eye depth."""
    w, h = o.width, o.height
    x = (np.arange(w) + 0.5) / w * 2.0 - 1.0
    y = (np.arange(h) + 0.5) / h * 2.0 - 1.0
    t = math.tan(math.radians(o.fovy) / 2.0)
    aspect = w / h
    ex = np.broadcast_to(x[None, :] * (t * aspect), (h, w))
    ey = np.broadcast_to(y[:, None] * t, (h, w))
    d_eye = np.stack([ex, ey, -np.ones((h, w))], axis=-1)
    r = view_rotation()
    return d_eye @ r  # row vectors: (R^T d)^T = d^T R


def _hit(o, m):
    """The face each ray enters: (mask, t, object-space normal) in window row order."""
    d_world = _rays(o)
    minv = np.linalg.inv(m)
    o_obj = minv @ EYE  # the ray's origin in object space
    d_obj = d_world @ minv.T
    with np.errstate(divide="ignore", invalid="ignore"):
        inv = 1.0 / d_obj
        t1 = (-1.0 - o_obj) * inv
        t2 = (1.0 - o_obj) * inv
    tmin = np.fmin(t1, t2)  # fmin/fmax ignore the NaNs of rays parallel to a slab ...
    tmax = np.fmax(t1, t2)
    # ... a ray parallel to a slab's planes is inside it (both infinite, same sign) or never:
    parallel = d_obj == 0.0
    inside = (o_obj >= -1.0) & (o_obj <= 1.0)
    tmin = np.where(parallel, np.where(inside, -np.inf, np.inf), tmin)
    tmax = np.where(parallel, np.where(inside, np.inf, -np.inf), tmax)
    axis = np.argmax(tmin, axis=-1)
    t_enter = np.take_along_axis(tmin, axis[..., None], axis=-1)[..., 0]
    t_exit = np.min(tmax, axis=-1)
    mask = (t_enter <= t_exit) & (t_enter >= NEAR) & (t_enter <= FAR)
    comp = np.take_along_axis(d_obj, axis[..., None], axis=-1)[..., 0]
    n_o = np.zeros(d_obj.shape)
    np.put_along_axis(n_o, axis[..., None], np.where(comp > 0.0, -1.0, 1.0)[..., None], axis=-1)
    return mask, t_enter, n_o, d_world


def _dot(a, b):
    return np.einsum("...i,...i->...", a, b)


def _normalize(a):
    return a / np.linalg.norm(a, axis=-1, keepdims=True)


# ---------------------------------------------------------------------------- textures

def _opt(o, name, default=None):
    """An option, or its default where o was made without the newer options."""
    return getattr(o, name, default)


_IMAGES = {}


def load_map(path):
    """An image file as an H x W x 3 float64 array T / 255, row 0 the image's top row."""
    if path not in _IMAGES:
        from PIL import Image
        with Image.open(path) as im:
            _IMAGES[path] = np.asarray(im.convert("RGB"), dtype=np.float64) / 255.0
    return _IMAGES[path]


def face_uv(p_obj, n_o):
    """MATERIALS.md's (u, v) of the cube's faces at the object-space points p_obj (N x 3), the face
    given by the outward object-space normal n_o (N x 3, one component +-1)."""
    x, y, z = (np.clip(p_obj[:, k], -1.0, 1.0) for k in range(3))
    axis = np.argmax(np.abs(n_o), axis=-1)
    pos = n_o.sum(axis=-1) > 0.0
    u = np.empty(x.shape)
    v = np.empty(x.shape)
    side = axis != 1
    v[side] = ((1.0 - y) / 2.0)[side]
    for ax, sign, uu in ((2, True, (x + 1.0) / 2.0), (2, False, (1.0 - x) / 2.0),
                         (0, True, (1.0 - z) / 2.0), (0, False, (z + 1.0) / 2.0),
                         (1, True, (x + 1.0) / 2.0), (1, False, (x + 1.0) / 2.0)):
        sel = (axis == ax) & (pos == sign)
        u[sel] = uu[sel]
    top = (axis == 1) & pos
    bottom = (axis == 1) & ~pos
    v[top] = ((z + 1.0) / 2.0)[top]
    v[bottom] = ((1.0 - z) / 2.0)[bottom]
    return u, v


def wrap_index(i, size, mode):
    """OpenGL 4.6 section 8.14.2 (table 8.20) on integer texel indices."""
    if mode == "clamp":
        return np.clip(i, 0, size - 1)
    if mode == "mirror":
        a = np.mod(i, 2 * size) - size
        return (size - 1) - np.where(a >= 0, a, -(1 + a))
    return np.mod(i, size)  # repeat


def sample(img, u, v, filt, wrap):
    """The map img (H x W x 3, already linearised where it must be) at (u, v) (v down, the top-left
    texel at (0, 0)): N x 3."""
    h, w = img.shape[:2]
    if filt == "nearest":
        i = wrap_index(np.floor(u * w).astype(np.int64), w, wrap)
        j = wrap_index(np.floor(v * h).astype(np.int64), h, wrap)
        return img[j, i]
    x = u * w - 0.5
    y = v * h - 0.5
    i0 = np.floor(x)
    j0 = np.floor(y)
    a = (x - i0)[:, None]
    b = (y - j0)[:, None]
    i0 = i0.astype(np.int64)
    j0 = j0.astype(np.int64)
    i1 = wrap_index(i0 + 1, w, wrap)
    j1 = wrap_index(j0 + 1, h, wrap)
    i0 = wrap_index(i0, w, wrap)
    j0 = wrap_index(j0, h, wrap)
    return ((1.0 - a) * (1.0 - b) * img[j0, i0] + a * (1.0 - b) * img[j0, i1]
            + (1.0 - a) * b * img[j1, i0] + a * b * img[j1, i1])


def _maps(o, p_obj, n_o):
    """The diffuse, specular and emission maps' samples at the fragments (None where not given)."""
    names = (_opt(o, "texture"), _opt(o, "specular_map"), _opt(o, "emission_map"))
    if not any(names):
        return None, None, None
    mk = o.mistake
    u, v = face_uv(p_obj, n_o)
    if mk == "flipped-v":
        v = 1.0 - v
    ru, rv = _opt(o, "texture_repeat", (1.0, 1.0))
    u = u * ru
    v = v * rv
    filt = _opt(o, "texture_filter", "linear")
    wrap = _opt(o, "texture_wrap", "repeat")
    lin = o.gamma if (o.gamma != 1.0 and mk != "double-gamma") else None
    out = []
    for name in names:
        if not name:
            out.append(None)
            continue
        img = load_map(name)
        if lin is not None:
            img = img ** lin  # linearised before filtering
        out.append(sample(img, u, v, filt, wrap))
    return tuple(out)


def shade(o):
    """The picture in window row order (row 0 at the bottom) as floats in [0,1], and the mask."""
    mk = o.mistake
    m = model_matrix(o.rotate_x, o.rotate_y, mk)
    mask, t, n_o, d_world = _hit(o, m)
    out = np.empty((o.height, o.width, 3))
    out[...] = np.asarray(o.background, dtype=np.float64)
    if not mask.any():
        return out, mask
    t = t[mask]
    n_o = n_o[mask]
    p = EYE + t[:, None] * d_world[mask]  # world position M * p_object
    tex_d, tex_s, tex_e = _maps(o, p @ np.linalg.inv(m).T, n_o)
    nmat = np.linalg.inv(m).T  # transpose(inverse(mat3(M)))
    n = n_o @ nmat.T
    e = EYE
    if mk == "normal-matrix":
        n = n_o
    elif mk == "inward-normals":
        n = -n
    elif mk == "eye-space":
        r = view_rotation()
        n = n @ r.T
        p = (p - EYE) @ r.T
        e = np.zeros(3)
    elif mk == "eye-origin":
        e = np.zeros(3)
    n = _normalize(n)

    big_l = np.asarray(o.light_dir, dtype=np.float64)
    big_l = big_l / np.linalg.norm(big_l)
    l = big_l if mk == "light-sign" else -big_l
    v = _normalize(e - p)

    two_sided = o.two_sided != (mk == "abs-max")
    ndl = n @ l
    if two_sided:
        flip = ndl < 0.0
        n = np.where(flip[:, None], -n, n)
        ndl = np.where(flip, -ndl, ndl)
    d = np.maximum(0.0, ndl)
    r = 2.0 * ndl[:, None] * n - l
    if mk == "reflect-sign":
        r = -r
    alpha = o.shininess / 128.0 if mk == "shininess-fraction" else o.shininess
    s = np.maximum(0.0, _dot(r, v)) ** alpha
    if mk != "back-specular":
        s = np.where(ndl > 0.0, s, 0.0)

    terms = set(o.terms)
    if mk == "no-ambient":
        terms.discard("ambient")
    elif mk == "ambient-only":
        terms &= {"ambient", "emission"}  # k_e is no term of the light: it stays
    cm = np.asarray(o.object_color, dtype=np.float64)
    cl = np.asarray(o.light_color, dtype=np.float64)

    def colour(name, default):
        x = _opt(o, name)
        return np.asarray(default if x is None else x, dtype=np.float64)

    ka = colour("ambient_color", cm)
    kd = colour("diffuse_color", cm)
    ks = colour("specular_color", (o.specular,) * 3)
    ke = colour("emission", (0.0, 0.0, 0.0))
    if tex_d is not None:
        ka = ka * tex_d
        kd = kd * tex_d
    if tex_s is not None:
        ks = ks * tex_s
    if tex_e is not None:
        ke = ke + tex_e
    c = np.zeros((t.shape[0], 3))
    if "ambient" in terms:
        c += ka * cl * o.ambient
    if "diffuse" in terms:
        c += kd * cl * d[:, None]
    if "specular" in terms:
        c += cl * ks * s[:, None]
    if "emission" in terms:
        c += ke
    if mk == "unlit-texture":
        c = tex_d.copy()  # the texel written as the colour
    c = np.clip(c, 0.0, 1.0)

    gamma = o.gamma
    if mk == "gamma":
        gamma = 2.2 if gamma == 1.0 else 1.0
    if gamma != 1.0:
        c = c ** (1.0 / gamma)
    out[mask] = c
    return out, mask


def _to_png_rows(a, o):
    return a if o.flip else a[::-1]


def render(o):
    """The picture: an H x W x 3 uint8 array, rows as the PNG has them."""
    f, _ = shade(o)
    img = np.floor(np.clip(f, 0.0, 1.0) * 255.0 + 0.5).astype(np.uint8)
    return np.ascontiguousarray(_to_png_rows(img, o))


def face_ids(o):
    """Which face each pixel shows: an H x W int array, -1 the background, else 2 * axis + (the
    outward normal's sign > 0) (0: -X, 1: +X, 2: -Y, ...), rows as the PNG has them."""
    m = model_matrix(o.rotate_x, o.rotate_y, o.mistake)
    mask, _, n_o, _ = _hit(o, m)
    face = np.where(mask, np.argmax(np.abs(n_o), axis=-1) * 2 + (n_o.sum(axis=-1) > 0), -1)
    return np.ascontiguousarray(_to_png_rows(face, o))


def texture_coords(o):
    """The maps' coordinates (u', v') at each pixel, after flipped-v and the repeat, before the
    wrap: an H x W x 2 array, NaN on the background, rows as the PNG has them."""
    m = model_matrix(o.rotate_x, o.rotate_y, o.mistake)
    mask, t, n_o, d_world = _hit(o, m)
    out = np.full((o.height, o.width, 2), np.nan)
    if mask.any():
        p = EYE + t[mask][:, None] * d_world[mask]
        u, v = face_uv(p @ np.linalg.inv(m).T, n_o[mask])
        if o.mistake == "flipped-v":
            v = 1.0 - v
        ru, rv = _opt(o, "texture_repeat", (1.0, 1.0))
        out[mask] = np.stack([u * ru, v * rv], axis=-1)
    return np.ascontiguousarray(_to_png_rows(out, o))


def cube_mask(o):
    """Where the cube is drawn: an H x W bool array, rows as the PNG has them."""
    m = model_matrix(o.rotate_x, o.rotate_y, o.mistake)
    mask = _hit(o, m)[0]
    return np.ascontiguousarray(_to_png_rows(mask, o))


# ---------------------------------------------------------------------------- command line

def _number(lo=None, hi=None, lo_open=False, name="a number"):
    def parse(text):
        try:
            x = float(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"'{text}' is not a number")
        if not math.isfinite(x):
            raise argparse.ArgumentTypeError(f"'{text}' is not a finite number")
        if lo is not None and (x < lo or (lo_open and x == lo)):
            raise argparse.ArgumentTypeError(f"{text} is out of range ({name})")
        if hi is not None and x > hi:
            raise argparse.ArgumentTypeError(f"{text} is out of range ({name})")
        return x
    return parse


def _integer(lo, hi):
    def parse(text):
        try:
            x = int(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"'{text}' is not an integer")
        if not lo <= x <= hi:
            raise argparse.ArgumentTypeError(f"{text} is out of range (an integer in [{lo}, {hi}])")
        return x
    return parse


def _triple(lo=None, hi=None, nonzero=False):
    number = _number(lo, hi, name=f"each in [{lo}, {hi}]")

    def parse(text):
        parts = text.split(",")
        if len(parts) != 3:
            raise argparse.ArgumentTypeError(f"'{text}' is not three comma-separated numbers")
        xs = tuple(number(part) for part in parts)
        if nonzero and not any(xs):
            raise argparse.ArgumentTypeError(f"'{text}': the three numbers are all zero")
        return xs
    return parse


def _terms(text):
    parts = [p.strip() for p in text.split(",")]
    bad = [p for p in parts if p not in ALL_TERMS]
    if bad or not parts:
        raise argparse.ArgumentTypeError(
            f"'{text}': a comma-separated list of {', '.join(ALL_TERMS)} (at least one)")
    return tuple(dict.fromkeys(parts))


def _pair(lo, hi):
    number = _number(lo, hi, name=f"each in [{lo}, {hi}]")

    def parse(text):
        parts = text.split(",")
        if len(parts) != 2:
            raise argparse.ArgumentTypeError(f"'{text}' is not two comma-separated numbers")
        return tuple(number(part) for part in parts)
    return parse


def make_parser():
    p = argparse.ArgumentParser(
        prog="independent_cube.py",
        description="An independent ray-cast renderer of the lab's cube (not lightlab's code), "
                    "correct or with a known student mistake.")
    p.add_argument("--width", type=_integer(1, 8192), default=800, help="picture width (default 800)")
    p.add_argument("--height", type=_integer(1, 8192), default=600, help="picture height (default 600)")
    p.add_argument("--fovy", type=_number(0.0, 179.0, lo_open=True, name="degrees in (0, 179]"),
                   default=45.0, help="vertical field of view in degrees (default 45)")
    p.add_argument("--rotate-x", type=_number(), default=0.0, help="rot_x in degrees (default 0)")
    p.add_argument("--rotate-y", type=_number(), default=0.0, help="rot_y in degrees (default 0)")
    p.add_argument("--ambient", type=_number(0.0, 1.0, name="a number in [0, 1]"), default=0.5,
                   help="A_l (default 0.5)")
    p.add_argument("--light-color", type=_triple(0.0, 1.0), default=(1.0, 1.0, 1.0),
                   help="C_l, R,G,B in [0, 1] (default 1,1,1)")
    p.add_argument("--light-dir", type=_triple(nonzero=True), default=(0.0, -1.0, 0.0),
                   help="L, the direction the light travels (default 0,-1,0)")
    p.add_argument("--object-color", type=_triple(0.0, 1.0), default=(0.0, 1.0, 0.0),
                   help="C_m, R,G,B in [0, 1] (default 0,1,0)")
    p.add_argument("--specular", type=_number(0.0, 1.0, name="a number in [0, 1]"), default=0.0,
                   help="k_s (default 0)")
    p.add_argument("--shininess", type=_number(0.0, 1e6, lo_open=True, name="a number > 0"),
                   default=32.0, help="alpha (default 32)")
    p.add_argument("--two-sided", action="store_true", help="|n.l| with n flipped per light")
    p.add_argument("--terms", type=_terms, default=ALL_TERMS,
                   help="the terms the sum keeps: ambient,diffuse,specular,emission (default all)")
    p.add_argument("--gamma", type=_number(0.0, 100.0, lo_open=True, name="a number > 0"),
                   default=1.0, help="C_out = C_f^(1/G) (default 1)")
    p.add_argument("--background", type=_triple(0.0, 1.0), default=(0.0, 0.0, 0.0),
                   help="R,G,B in [0, 1] where no face is hit (default 0,0,0)")
    p.add_argument("--flip", action="store_true", help="rows bottom to top (as glReadPixels)")
    p.add_argument("--mistake", choices=MISTAKES, default=None, help="a student mistake to make")
    g = p.add_argument_group("materials and lighting maps (MATERIALS.md)")
    g.add_argument("--ambient-color", type=_triple(0.0, 1.0), default=None, metavar="R,G,B",
                   help="k_a, R,G,B in [0, 1]: the ambient term is k_a C_l A_l (default C_m)")
    g.add_argument("--diffuse-color", type=_triple(0.0, 1.0), default=None, metavar="R,G,B",
                   help="k_d, R,G,B in [0, 1]: the diffuse term is k_d C_l d (default C_m)")
    g.add_argument("--specular-color", type=_triple(0.0, 1.0), default=None, metavar="R,G,B",
                   help="k_s as a colour, R,G,B in [0, 1]; replaces --specular's grey "
                        "(default k_s,k_s,k_s)")
    g.add_argument("--emission", type=_triple(0.0, 1.0), default=None, metavar="R,G,B",
                   help="k_e, R,G,B in [0, 1], added unlit (default 0,0,0)")
    g.add_argument("--texture", metavar="FILE", default=None,
                   help="the diffuse map D (PNG or JPEG): k_a D and k_d D (default none)")
    g.add_argument("--specular-map", metavar="FILE", default=None,
                   help="the specular map S: k_s S (default none)")
    g.add_argument("--emission-map", metavar="FILE", default=None,
                   help="the emission map E: k_e + E (default none)")
    g.add_argument("--texture-filter", choices=FILTERS, default="linear",
                   help="the maps' filter: the nearest texel or bilinear between the four nearest "
                        "texel centres (default linear)")
    g.add_argument("--texture-wrap", choices=WRAPS, default="repeat",
                   help="outside [0, 1]: GL_REPEAT, GL_CLAMP_TO_EDGE or GL_MIRRORED_REPEAT on the "
                        "texel indices (default repeat)")
    g.add_argument("--texture-repeat", type=_pair(0.01, 1000.0), default=(1.0, 1.0),
                   metavar="U,V", help="u' = u U, v' = v V before the wrap, U,V in [0.01, 1000] "
                                       "(default 1,1)")
    p.add_argument("-o", "--output", required=True, help="the PNG to write")
    return p


def parse_args(argv=None):
    parser = make_parser()
    o = parser.parse_args(argv)
    if o.mistake == "no-renormalize":
        print("independent_cube.py: note: no-renormalize changes nothing on the flat cube "
              "(its normals are unit vectors already)", file=sys.stderr)
    maps = (o.texture, o.specular_map, o.emission_map)
    if o.mistake == "unlit-texture" and not o.texture:
        parser.error("--mistake unlit-texture needs --texture (it writes the diffuse map's texel)")
    if o.mistake in ("flipped-v", "double-gamma") and not any(maps):
        print(f"independent_cube.py: note: {o.mistake} changes nothing without a map",
              file=sys.stderr)
    elif o.mistake == "double-gamma" and o.gamma == 1.0:
        print("independent_cube.py: note: double-gamma changes nothing where --gamma is 1",
              file=sys.stderr)
    return o


def main(argv=None):
    o = parse_args(argv)
    from PIL import Image
    try:
        img = render(o)
    except OSError as err:  # a map that cannot be read
        print(f"independent_cube.py: cannot read a map: {err}", file=sys.stderr)
        return 1
    try:
        Image.fromarray(img, "RGB").save(o.output, format="PNG")
    except (OSError, ValueError) as err:
        print(f"independent_cube.py: cannot write {o.output}: {err}", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
