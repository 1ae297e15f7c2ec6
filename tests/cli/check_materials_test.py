#!/usr/bin/env python3
"""`lightlab check` on the materials chapters' mistakes, in pictures it did not draw.

The pictures come from tests/cli/independent_cube.py (numpy ray casting written from the sheet and
MATERIALS.md without lightlab's code): a textured cube (an image written here with PIL) correct and
with flipped-v, unlit-texture and double-gamma, and gold's colours with the table's shininess used
as a fraction (shininess-fraction). check, given the scene's options (the material by its name),
must call the correct one correct and name each mistake.

usage: check_materials_test.py LIGHTLAB
"""
import json
import os
import subprocess
import sys
import tempfile

import numpy as np
from PIL import Image

HERE = os.path.dirname(os.path.abspath(__file__))
LIGHTLAB = sys.argv[1]
GOLD = ["--ambient-color", "0.24725,0.1995,0.0745", "--diffuse-color", "0.75164,0.60648,0.22648",
        "--specular-color", "0.628281,0.555802,0.366065", "--shininess", "51.2"]
failures = []


def independent(options, out):
    subprocess.run([sys.executable, os.path.join(HERE, "independent_cube.py"), *options, "-o", out], check=True)


def check(picture, options):
    r = subprocess.run([LIGHTLAB, "check", "--json", picture, *options], capture_output=True, text=True)
    if r.returncode not in (0, 1):
        return {"error": r.stderr.strip()}
    return json.loads(r.stdout.splitlines()[0])


def main():
    work = tempfile.mkdtemp(prefix="lightlab-check-materials-")
    rng = np.random.default_rng(7)
    # An image with an up and a down: a light top half, random colours, 6 x 6 texels.
    texels = rng.integers(40, 256, (6, 6, 3), dtype=np.uint8)
    texels[:3] = np.minimum(255, texels[:3].astype(int) + 60).astype(np.uint8)
    texels[3:] //= 2
    image = os.path.join(work, "image.png")
    Image.fromarray(texels).save(image)
    view = ["--rotate-x", "35", "--rotate-y", "40"]
    mapped = ["--texture", image, "--texture-filter", "nearest", "--object-color", "1,1,1"]
    cases = [
        ("textured, correct", view + mapped, view + mapped + ["--object", "cube"], None),
        ("flipped-v", view + mapped + ["--mistake", "flipped-v"], view + mapped + ["--object", "cube"], "flipped-v"),
        ("unlit-texture", view + mapped + ["--mistake", "unlit-texture"], view + mapped + ["--object", "cube"],
         "unlit-texture"),
        ("double-gamma", view + mapped + ["--gamma", "2.2", "--mistake", "double-gamma"],
         view + mapped + ["--gamma", "2.2", "--object", "cube"], "double-gamma"),
        ("gold, correct", view + GOLD, view + ["--object", "cube", "--material", "gold"], None),
        ("shininess-fraction", view + GOLD + ["--mistake", "shininess-fraction"],
         view + ["--object", "cube", "--material", "gold"], "shininess-fraction"),
    ]
    for i, (name, drawn, checked, mistake) in enumerate(cases):
        picture = os.path.join(work, f"{i}.png")
        independent(drawn, picture)
        j = check(picture, checked)
        if mistake is None:
            ok = j.get("correct") is True
        else:
            ok = j.get("mistake") == mistake
        print(("ok: " if ok else "FAIL: ") + f"{name}: {json.dumps({k: j.get(k) for k in ('correct', 'mistake', 'within', 'error')})}")
        if not ok:
            failures.append(name)
    if failures:
        print(f"{len(failures)} failed: {failures}")
        sys.exit(1)
    print("all passed")


main()
