#!/usr/bin/env python3
"""Writes scenes/textures/tiles.png: a small picture for the image-textured
object of scenes/textures.mdart (8-bit sRGB PNG, written with zlib only).

A 4 x 4 grid of colored tiles with thin dark grout, and a white arrow in
the top-left tile pointing up (towards t = 1), so that the orientation
of the mapping can be read in a render: the tile colors run from warm in
the top row to cool in the bottom row.

Usage: python3 tools/make_texture.py [OUTPUT] [SIZE]   (default 128)
"""
import os
import sys

from png_file import png

PALETTE = [
    [(200, 70, 50), (220, 140, 40), (230, 200, 70), (180, 90, 60)],
    [(120, 170, 60), (200, 190, 150), (90, 150, 110), (160, 120, 80)],
    [(60, 140, 170), (230, 220, 200), (70, 110, 180), (110, 170, 160)],
    [(80, 70, 160), (140, 100, 170), (50, 60, 110), (170, 170, 190)],
]


def pixel(x, y, size):
    tile = size // 4
    i, j = y // tile, x // tile
    u, v = (x % tile) / tile, (y % tile) / tile
    if u < 0.06 or v < 0.06:
        return (40, 36, 32)                      # grout
    if i == 0 and j == 0:
        # An arrow pointing up: a triangle head and a shaft.
        if 0.2 < v < 0.5 and abs(u - 0.5) < (v - 0.2) * 0.9:
            return (250, 250, 250)
        if 0.5 <= v < 0.85 and abs(u - 0.5) < 0.08:
            return (250, 250, 250)
    return PALETTE[i][j]


def main():
    out = sys.argv[1] if len(sys.argv) > 1 else "scenes/textures/tiles.png"
    size = int(sys.argv[2]) if len(sys.argv) > 2 else 128
    rows = [b"\x00" + bytes(c for x in range(size) for c in pixel(x, y, size))
            for y in range(size)]
    os.makedirs(os.path.dirname(out) or ".", exist_ok=True)
    with open(out, "wb") as f:
        f.write(png(size, size, 3, rows))


if __name__ == "__main__":
    main()
