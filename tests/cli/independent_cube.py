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
        [--background R,G,B] [--flip] [--mistake NAME] -o OUT.png

Conventions: pixel centres in NDC, glm::perspective(fovy, W/H, 0.1, 100), glm::lookAt((5,5,5),
(0,0,0), (0,1,0)), M = Rx(rot_x) * Ry(rot_y), flat outward face normals, back faces culled,
n = transpose(inverse(mat3(M))) n_o, l = -L, v = normalize(e - p), d = max(0, n.l) (|n.l| with
n flipped per light when two-sided), Phong r = 2 (n.l) n - l, s = max(0, r.v)^alpha where n.l > 0,
C_f = clamp(C_m C_l (A_l + d) + C_l k_s s, 0, 1), C_out = C_f^(1/gamma), round(c * 255).
PNG rows top to bottom (--flip: bottom to top, as glReadPixels gives them).

Usable as a module: render(options) returns the picture as an H x W x 3 uint8 array (rows as in
the PNG), cube_mask(options) where the cube is and face_ids(options) which face each pixel shows;
parse_args(argv) makes the options. A value that begins with a minus sign is given as
--light-dir=-1,-1,0 (argparse would take "-1,-1,0" after a space for an option).
"""
import argparse
import math
import sys

import numpy as np

EYE = np.array([5.0, 5.0, 5.0])
CENTRE = np.array([0.0, 0.0, 0.0])
UP = np.array([0.0, 1.0, 0.0])
NEAR, FAR = 0.1, 100.0
TERMS = ("ambient", "diffuse", "specular")

MISTAKES = (
    "normal-matrix", "light-sign", "eye-space", "abs-max", "no-ambient", "ambient-only",
    "inward-normals", "radians", "radians-twice", "rotation-order", "gamma", "reflect-sign",
    "back-specular", "eye-origin", "no-renormalize",
)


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
    s = np.maximum(0.0, _dot(r, v)) ** o.shininess
    if mk != "back-specular":
        s = np.where(ndl > 0.0, s, 0.0)

    terms = set(o.terms)
    if mk == "no-ambient":
        terms.discard("ambient")
    elif mk == "ambient-only":
        terms &= {"ambient"}
    cm = np.asarray(o.object_color, dtype=np.float64)
    cl = np.asarray(o.light_color, dtype=np.float64)
    c = np.zeros((t.shape[0], 3))
    if "ambient" in terms:
        c += cm * cl * o.ambient
    if "diffuse" in terms:
        c += cm * cl * d[:, None]
    if "specular" in terms:
        c += cl * o.specular * s[:, None]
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
    bad = [p for p in parts if p not in TERMS]
    if bad or not parts:
        raise argparse.ArgumentTypeError(
            f"'{text}': a comma-separated list of {', '.join(TERMS)} (at least one)")
    return tuple(dict.fromkeys(parts))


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
    p.add_argument("--terms", type=_terms, default=TERMS,
                   help="the terms the sum keeps: ambient,diffuse,specular (default all)")
    p.add_argument("--gamma", type=_number(0.0, 100.0, lo_open=True, name="a number > 0"),
                   default=1.0, help="C_out = C_f^(1/G) (default 1)")
    p.add_argument("--background", type=_triple(0.0, 1.0), default=(0.0, 0.0, 0.0),
                   help="R,G,B in [0, 1] where no face is hit (default 0,0,0)")
    p.add_argument("--flip", action="store_true", help="rows bottom to top (as glReadPixels)")
    p.add_argument("--mistake", choices=MISTAKES, default=None, help="a student mistake to make")
    p.add_argument("-o", "--output", required=True, help="the PNG to write")
    return p


def parse_args(argv=None):
    o = make_parser().parse_args(argv)
    if o.mistake == "no-renormalize":
        print("independent_cube.py: note: no-renormalize changes nothing on the flat cube "
              "(its normals are unit vectors already)", file=sys.stderr)
    return o


def main(argv=None):
    o = parse_args(argv)
    from PIL import Image
    img = render(o)
    try:
        Image.fromarray(img, "RGB").save(o.output, format="PNG")
    except (OSError, ValueError) as err:
        print(f"independent_cube.py: cannot write {o.output}: {err}", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
