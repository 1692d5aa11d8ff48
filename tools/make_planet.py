#!/usr/bin/env python3
"""Writes the maps of scenes/planet.mdart: an invented earth-like planet in
equirectangular projection (8-bit PNG, written with zlib only).

  planet.png         colors: oceans (deeper is darker), continents from
                     fractal noise (green lowlands, brown and gray
                     mountains), deserts near the tropics, ice caps at the
                     poles;
  planet_height.png  the land's height (gray, not sRGB: the bump map),
                     oceans flat.

The noise is evaluated on the unit sphere (3-D value noise, fBm), so the
maps have no seam at the date line and no pinching at the poles.  Column
x is the longitude (s = (x + 0.5) / W), row y from the top the latitude
(t = 1 at the north pole), as M-DART's spherical mapping reads them.

Usage: python3 tools/make_planet.py [FOLDER] [WIDTH]   (default
scenes/textures, 512; the height is WIDTH / 2)
"""
import math
import os
import sys

from png_file import png

SEED = 7


def lattice(i, j, k):
    h = (i * 73856093) ^ (j * 19349663) ^ (k * 83492791) ^ (SEED * 2654435761)
    h = (h ^ (h >> 13)) * 1274126177 & 0xFFFFFFFF
    return ((h ^ (h >> 16)) & 0xFFFF) / 65535.0


def smooth(t):
    return t * t * (3.0 - 2.0 * t)


def value_noise(x, y, z):
    i, j, k = math.floor(x), math.floor(y), math.floor(z)
    fx, fy, fz = smooth(x - i), smooth(y - j), smooth(z - k)
    def lerp(a, b, t):
        return a + (b - a) * t
    c = [[[lattice(i + a, j + b, k + c) for c in (0, 1)] for b in (0, 1)]
         for a in (0, 1)]
    x00 = lerp(c[0][0][0], c[1][0][0], fx)
    x10 = lerp(c[0][1][0], c[1][1][0], fx)
    x01 = lerp(c[0][0][1], c[1][0][1], fx)
    x11 = lerp(c[0][1][1], c[1][1][1], fx)
    return lerp(lerp(x00, x10, fy), lerp(x01, x11, fy), fz)


def fbm(x, y, z, octaves):
    total, amplitude, norm = 0.0, 1.0, 0.0
    for _ in range(octaves):
        total += amplitude * value_noise(x, y, z)
        norm += amplitude
        amplitude *= 0.5
        x, y, z = 2.03 * x + 1.7, 2.03 * y + 9.2, 2.03 * z + 3.1
    return total / norm


def mix(a, b, t):
    t = max(0.0, min(1.0, t))
    return tuple(p + (q - p) * t for p, q in zip(a, b))


def texel(s, t):
    # The sphere point of M-DART's spherical mapping at (s, t).
    phi = (s - 0.5) * 2.0 * math.pi
    theta = (1.0 - t) * math.pi
    px = math.sin(theta) * math.sin(phi)
    py = -math.cos(theta)
    pz = math.sin(theta) * math.cos(phi)
    latitude = abs(py)
    h = fbm(1.6 * px + 5.0, 1.6 * py + 5.0, 1.6 * pz + 5.0, 7)
    sea = 0.5
    if h < sea:
        depth = (sea - h) / sea
        color = mix((30, 90, 150), (8, 24, 70), depth * 3.0)
        height = 0.0
    else:
        e = (h - sea) / (1.0 - sea)
        dry = fbm(4.0 * px, 4.0 * py, 4.0 * pz, 3)
        tropic = math.exp(-((latitude - 0.35) / 0.15) ** 2)
        low = mix((60, 120, 50), (190, 165, 110), tropic * dry * 1.6)
        color = mix(low, (120, 95, 70), e * 2.5)
        color = mix(color, (150, 145, 140), (e - 0.45) * 3.0)
        height = min(1.0, e * 1.6)
    ice = latitude + 0.08 * (fbm(6 * px, 6 * py, 6 * pz, 3) - 0.5)
    if ice > 0.93:
        color = mix(color, (240, 245, 250), (ice - 0.93) * 30.0)
        height = max(height, 0.2)
    return (tuple(int(round(c)) for c in color), int(round(255 * height)))


def main():
    folder = sys.argv[1] if len(sys.argv) > 1 else "scenes/textures"
    width = int(sys.argv[2]) if len(sys.argv) > 2 else 512
    height = width // 2
    color_rows, height_rows = [], []
    for y in range(height):
        colors, heights = bytearray(b"\x00"), bytearray(b"\x00")
        for x in range(width):
            c, h = texel((x + 0.5) / width, 1.0 - (y + 0.5) / height)
            colors.extend(c)
            heights.append(h)
        color_rows.append(bytes(colors))
        height_rows.append(bytes(heights))
    os.makedirs(folder, exist_ok=True)
    with open(os.path.join(folder, "planet.png"), "wb") as f:
        f.write(png(width, height, 3, color_rows))
    with open(os.path.join(folder, "planet_height.png"), "wb") as f:
        f.write(png(width, height, 1, height_rows))


if __name__ == "__main__":
    main()
