#!/usr/bin/env python3
"""Writes an 8-bit PNG again as a 16-bit one, as other programs save screenshots, with its own PNG
writer (zlib and struct; Pillow only reads the 8-bit picture): independent of lightlab's reader.

  png16.py IN.png OUT.png [--alpha] [--gama N | --linear | --srgb | --iccp]

--gama N writes a gAMA chunk of N (the file's gamma times 100000, 45455 for 1/2.2) with the values
unchanged; --linear writes the values converted to linear light with gAMA 100000 (a viewer shows the
same picture); --srgb an sRGB chunk; --iccp an iCCP chunk (a profile's name and a few bytes)."""
import struct
import sys
import zlib

from PIL import Image


def chunk(kind, data):
    body = kind + data
    return struct.pack('>I', len(data)) + body + struct.pack('>I', zlib.crc32(body) & 0xffffffff)


def linear(v):
    c = v / 255.0
    return c / 12.92 if c <= 0.04045 else ((c + 0.055) / 1.055) ** 2.4


def main():
    src, dst, options = sys.argv[1], sys.argv[2], sys.argv[3:]
    alpha = '--alpha' in options
    picture = Image.open(src).convert('RGBA' if alpha else 'RGB')
    width, height = picture.size
    channels = 4 if alpha else 3
    pixels = list(picture.getdata())
    to16 = (lambda v: round(linear(v) * 65535)) if '--linear' in options else (lambda v: v * 257)
    raw = bytearray()
    for y in range(height):
        raw.append(0)  # no filter
        for p in pixels[y * width:(y + 1) * width]:
            for c in range(channels):
                raw += struct.pack(">H", p[c] * 257 if c == 3 else to16(p[c]))
    out = b'\x89PNG\r\n\x1a\n' + chunk(b'IHDR', struct.pack('>IIBBBBB', width, height, 16, 6 if alpha else 2, 0, 0, 0))
    if '--gama' in options:
        out += chunk(b'gAMA', struct.pack('>I', int(options[options.index('--gama') + 1])))
    if '--linear' in options:
        out += chunk(b'gAMA', struct.pack('>I', 100000))
    if '--srgb' in options:
        out += chunk(b'sRGB', b'\x00')
    if '--iccp' in options:
        out += chunk(b'iCCP', b'screen\x00\x00' + zlib.compress(b'\x00' * 132))
    out += chunk(b'IDAT', zlib.compress(bytes(raw), 6)) + chunk(b'IEND', b'')
    with open(dst, 'wb') as f:
        f.write(out)


if __name__ == '__main__':
    main()
