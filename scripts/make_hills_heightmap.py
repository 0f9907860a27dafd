#!/usr/bin/env python3
"""Writes worlds/hills_heightmap.png, the terrain of worlds/hills.yaml.

A 40x30 16-bit grayscale PNG: one round hill, a Gaussian of height PEAK metres and width
SIGMA cells centred on cell CENTRE (world coordinates, y up), on flat ground. Sample value =
elevation / SCALE (the world file's `terrain.heightmap.scale`), rounded. PNG row 0 is the
top of the picture, the world's row y = 29. Only the standard library (zlib, struct): the
PNG chunks are written by hand, so the file is the same byte for byte on every machine.

Usage: scripts/make_hills_heightmap.py [OUT.png]   (default worlds/hills_heightmap.png)
"""

import math
import os
import struct
import sys
import zlib

WIDTH, HEIGHT = 40, 30
CENTRE = (20.0, 16.0)  # cells; a little north of the robots' row, so the detour goes south
PEAK = 5.0  # metres
SIGMA = 3.2  # cells; steepest flank = PEAK / SIGMA * exp(-1/2) ~ 0.95 rise over run
SCALE = 0.0001  # metres per sample unit (terrain.heightmap.scale)


def elevation(x, y):
    dx, dy = x - CENTRE[0], y - CENTRE[1]
    return PEAK * math.exp(-(dx * dx + dy * dy) / (2.0 * SIGMA * SIGMA))


def chunk(kind, data):
    body = kind + data
    return struct.pack(">I", len(data)) + body + struct.pack(">I", zlib.crc32(body) & 0xFFFFFFFF)


def png_bytes():
    raw = bytearray()
    for row in range(HEIGHT):
        y = HEIGHT - 1 - row  # PNG row 0 is the world's top row
        raw.append(0)  # filter type: none
        for x in range(WIDTH):
            raw += struct.pack(">H", round(elevation(x, y) / SCALE))
    header = struct.pack(">IIBBBBB", WIDTH, HEIGHT, 16, 0, 0, 0, 0)  # 16-bit gray
    return (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", header) +
            chunk(b"IDAT", zlib.compress(bytes(raw), 9)) + chunk(b"IEND", b""))


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    default = os.path.normpath(os.path.join(here, "..", "worlds", "hills_heightmap.png"))
    out = sys.argv[1] if len(sys.argv) > 1 else default
    with open(out, "wb") as f:
        f.write(png_bytes())
    print(out)


if __name__ == "__main__":
    main()
