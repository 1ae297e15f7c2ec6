#!/usr/bin/env python3
"""Reads an animation back with Pillow (an independent reader: lightlab writes it with giflib or
libwebp) and compares each frame with a PNG: prints one JSON object with the frame count, size,
each frame's duration in ms, the loop count, and per frame the mean and largest difference of any
channel (RGB, alpha where the PNG has it) and the count of pixels whose alpha differs by over 128.

    read_animation.py ANIMATION [FRAME0.png FRAME1.png ...]
"""
import json
import sys

from PIL import Image, ImageChops, ImageSequence, ImageStat


def main():
    path, references = sys.argv[1], sys.argv[2:]
    out = {"frames": 0, "size": None, "durations": [], "loop": None, "mean": [], "max": [], "alpha_flips": []}
    with Image.open(path) as animation:
        out["size"] = list(animation.size)
        out["loop"] = animation.info.get("loop")
        for i, frame in enumerate(ImageSequence.Iterator(animation)):
            out["frames"] += 1
            frame.load()  # WebP's duration is known once the frame is decoded
            out["durations"].append(frame.info.get("duration"))
            if i >= len(references):
                continue
            got = frame.convert("RGBA")
            with Image.open(references[i]) as ref:
                want = ref.convert("RGBA")
                if ref.mode == "RGB":  # an opaque picture: the colours alone
                    got, want = got.convert("RGB"), want.convert("RGB")
            diff = ImageChops.difference(got, want)
            stat = ImageStat.Stat(diff)
            out["mean"].append(sum(stat.mean) / len(stat.mean))
            out["max"].append(max(hi for lo, hi in diff.getextrema()))
            flips = 0
            if got.mode == "RGBA":
                alpha = ImageChops.difference(got.getchannel("A"), want.getchannel("A"))
                flips = sum(alpha.point(lambda v: 255 if v > 128 else 0).histogram()[255:])
            out["alpha_flips"].append(flips)
    print(json.dumps(out))


if __name__ == "__main__":
    main()
