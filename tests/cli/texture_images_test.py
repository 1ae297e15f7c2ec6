#!/usr/bin/env python3
"""The lighting maps' images (--texture, --specular-map, --emission-map) as users give them.

Bad images: not an image, truncated PNG and JPEG, a PNG whose header declares 100000 x 100000
pixels (refused from the header, at once), a folder, a FIFO, a device, a missing file: each one
line naming the option, exit 2, no picture written. Good ones of every PNG kind (16-bit, palette,
grey, grey with alpha) and a JPEG, of sizes that are no power of two: each draws the same picture
as the same texels given as an 8-bit RGB PNG (the JPEG: as its decoded texels). The images are
written here with PIL (an independent writer), not by lightlab.

usage: texture_images_test.py LIGHTLAB
"""
import os
import struct
import subprocess
import sys
import tempfile
import time
import zlib

import numpy as np
from PIL import Image

LIGHTLAB = sys.argv[1]
failures = []


def run(*args, timeout=60):
    return subprocess.run([LIGHTLAB, *args], capture_output=True, text=True, timeout=timeout)


def check(condition, what):
    print(("ok: " if condition else "FAIL: ") + what)
    if not condition:
        failures.append(what)


def png_chunk(kind, data):
    return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data) & 0xFFFFFFFF)


def main():
    work = tempfile.mkdtemp(prefix="lightlab-textures-")
    os.chdir(work)
    base = ["render", "--object", "cube", "--rotate-x", "20", "--rotate-y", "30", "--no-axes",
            "--texture-filter", "nearest", "--width", "320", "--height", "240"]

    # Bad images: one line, exit 2, nothing written.
    with open("text.png", "w") as f:
        f.write("not a picture\n")
    rng = np.random.default_rng(23)
    good = rng.integers(0, 256, (23, 37, 3), dtype=np.uint8)
    Image.fromarray(good).save("good.png")
    data = open("good.png", "rb").read()
    open("truncated.png", "wb").write(data[: len(data) // 2])
    Image.fromarray(good).save("good.jpg", quality=95, subsampling=0)
    jpeg = open("good.jpg", "rb").read()
    open("truncated.jpg", "wb").write(jpeg[: len(jpeg) // 3])
    ihdr = struct.pack(">IIBBBBB", 100000, 100000, 8, 2, 0, 0, 0)
    open("huge.png", "wb").write(b"\x89PNG\r\n\x1a\n" + png_chunk(b"IHDR", ihdr) +
                                 png_chunk(b"IDAT", zlib.compress(b"\0" * 64)) + png_chunk(b"IEND", b""))
    os.mkdir("folder.png")
    os.mkfifo("fifo.png")
    for name, option in [("text.png", "--texture"), ("truncated.png", "--texture"), ("truncated.jpg", "--specular-map"),
                         ("huge.png", "--emission-map"), ("folder.png", "--texture"), ("fifo.png", "--texture"),
                         ("/dev/zero", "--texture"), ("missing.png", "--specular-map")]:
        if os.path.exists("out.png"):
            os.remove("out.png")
        start = time.monotonic()
        r = run(*base, option, name, "-o", "out.png")
        took = time.monotonic() - start
        lines = r.stderr.strip().splitlines()
        check(r.returncode == 2, f"{option} {name}: exit 2 (got {r.returncode}: {r.stderr.strip()})")
        check(len(lines) == 1 and option in lines[0], f"{option} {name}: one line naming {option}: {lines}")
        check(not os.path.exists("out.png"), f"{option} {name}: no picture written")
        check(took < 10, f"{option} {name}: answered in {took:.1f} s")

    # Good images of every kind draw as their texels given as 8-bit RGB.
    def same_picture(path, texels, what, tolerance=0):
        Image.fromarray(texels).save("reference.png")
        a = run(*base, "--texture", path, "-o", "a.png")
        b = run(*base, "--texture", "reference.png", "-o", "b.png")
        check(a.returncode == 0 and b.returncode == 0, f"{what}: drawn ({a.stderr.strip()} {b.stderr.strip()})")
        if a.returncode == 0 and b.returncode == 0:
            diff = np.abs(np.asarray(Image.open("a.png")).astype(int) - np.asarray(Image.open("b.png")).astype(int))
            check(diff.max() <= tolerance, f"{what}: the same picture as its texels in 8-bit RGB (within "
                                           f"{tolerance}/255: {diff.max()})")

    grey16 = (rng.integers(0, 65536, (19, 29), dtype=np.uint16))
    Image.fromarray(grey16, mode="I;16").save("grey16.png")
    g8 = np.round(grey16.astype(np.float64) / 257.0).astype(np.uint8)
    same_picture("grey16.png", np.stack([g8] * 3, axis=-1), "a 16-bit grey PNG, 29 x 19")
    palette = Image.fromarray(good).quantize(colors=16)
    palette.save("palette.png")
    same_picture("palette.png", np.asarray(palette.convert("RGB")), "a palette PNG, 37 x 23")
    grey = good[:, :, 0]
    Image.fromarray(grey, mode="L").save("grey.png")
    same_picture("grey.png", np.stack([grey] * 3, axis=-1), "a grey PNG")
    Image.fromarray(np.stack([grey, grey[::-1]], axis=-1), mode="LA").save("grey-alpha.png")
    same_picture("grey-alpha.png", np.stack([grey] * 3, axis=-1), "a grey PNG with alpha (the alpha left out)")
    # Two JPEG decoders (stb_image's and libjpeg's) may round an IDCT a level apart.
    same_picture("good.jpg", np.asarray(Image.open("good.jpg").convert("RGB")), "a JPEG", tolerance=3)
    wide = rng.integers(0, 256, (3, 1000, 3), dtype=np.uint8)
    Image.fromarray(wide).save("wide.png")
    same_picture("wide.png", wide, "a 1000 x 3 PNG")

    if failures:
        print(f"{len(failures)} failed")
        sys.exit(1)
    print("all passed")


main()
