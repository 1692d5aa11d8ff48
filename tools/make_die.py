#!/usr/bin/env python3
"""Writes the textured mesh of scenes/textured_mesh.mdart: a die with
rounded-looking pips, as a Wavefront OBJ with an MTL material and two
pictures (8-bit PNG, written with zlib only):

  die.obj       the cube [-1, 1]³, 24 vertices (4 per face, each with its
                own vt into the picture) and 12 triangles, one `usemtl`;
  die.mtl       `newmtl ivory` with Kd, Ks, Ns, `map_Kd die.png` and
                `map_Bump -bm 0.02 die_bump.png`;
  die.png       a 3 × 2 atlas of 64-pixel faces: ivory with dark pips, the
                faces 1 .. 6 (opposite faces add up to 7), each with a thin
                border;
  die_bump.png  the same atlas as heights (gray, read without sRGB): white
                face, each pip a smooth round pit (the bump map).

Usage: python3 tools/make_die.py [FOLDER] [FACE]   (default scenes/meshes,
64 pixels per face)
"""
import math
import os
import sys

from png_file import png

# Pip positions on a face in [0, 1]², by face value.
PIPS = {
    1: [(0.5, 0.5)],
    2: [(0.25, 0.25), (0.75, 0.75)],
    3: [(0.25, 0.25), (0.5, 0.5), (0.75, 0.75)],
    4: [(0.25, 0.25), (0.75, 0.25), (0.25, 0.75), (0.75, 0.75)],
    5: [(0.25, 0.25), (0.75, 0.25), (0.5, 0.5), (0.25, 0.75), (0.75, 0.75)],
    6: [(0.25, 0.22), (0.25, 0.5), (0.25, 0.78),
        (0.75, 0.22), (0.75, 0.5), (0.75, 0.78)],
}
PIP_RADIUS = 0.1

# The faces: value, outward axis, and the cube's corners in the order
# (u, v) = (0, 0), (1, 0), (1, 1), (0, 1) seen from outside.
FACES = [
    (1, [(-1, -1, 1), (1, -1, 1), (1, 1, 1), (-1, 1, 1)]),        # +z
    (6, [(1, -1, -1), (-1, -1, -1), (-1, 1, -1), (1, 1, -1)]),    # -z
    (2, [(1, -1, 1), (1, -1, -1), (1, 1, -1), (1, 1, 1)]),        # +x
    (5, [(-1, -1, -1), (-1, -1, 1), (-1, 1, 1), (-1, 1, -1)]),    # -x
    (3, [(-1, 1, 1), (1, 1, 1), (1, 1, -1), (-1, 1, -1)]),        # +y
    (4, [(-1, -1, -1), (1, -1, -1), (1, -1, 1), (-1, -1, 1)]),    # -y
]


def cell(value):
    """The atlas cell (column, row from the top) of a face value."""
    return ((value - 1) % 3, (value - 1) // 3)


def texel(value, u, v):
    """Color and height of a face at (u, v), v upwards."""
    border = min(u, v, 1 - u, 1 - v)
    d = min(math.hypot(u - px, v - py) for px, py in PIPS[value])
    if d < PIP_RADIUS:
        depth = math.sqrt(1.0 - (d / PIP_RADIUS) ** 2)
        color = (150, 20, 25) if value == 1 else (25, 25, 35)
        return color, int(round(255 * (1.0 - 0.8 * depth)))
    if border < 0.03:
        return (200, 190, 170), 255
    return (238, 230, 210), 255


def main():
    folder = sys.argv[1] if len(sys.argv) > 1 else "scenes/meshes"
    face = int(sys.argv[2]) if len(sys.argv) > 2 else 64
    width, height = 3 * face, 2 * face
    color_rows, height_rows = [], []
    for y in range(height):
        colors, heights = bytearray(b"\x00"), bytearray(b"\x00")
        for x in range(width):
            column, row = x // face, y // face
            value = 1 + column + 3 * row
            u = (x % face + 0.5) / face
            v = 1.0 - (y % face + 0.5) / face
            c, h = texel(value, u, v)
            colors.extend(c)
            heights.append(h)
        color_rows.append(bytes(colors))
        height_rows.append(bytes(heights))
    os.makedirs(folder, exist_ok=True)
    with open(os.path.join(folder, "die.png"), "wb") as f:
        f.write(png(width, height, 3, color_rows))
    with open(os.path.join(folder, "die_bump.png"), "wb") as f:
        f.write(png(width, height, 1, height_rows))
    with open(os.path.join(folder, "die.mtl"), "w") as f:
        f.write("# An ivory die (tools/make_die.py).\n"
                "newmtl ivory\n"
                "Kd 1 1 1\n"
                "Ks 0.25 0.25 0.25\n"
                "Ns 60\n"
                "map_Kd die.png\n"
                "map_Bump -bm 0.02 die_bump.png\n")
    lines = ["# A die: the cube [-1, 1]^3, its faces in a 3 x 2 atlas "
             "(tools/make_die.py).", "mtllib die.mtl", "o die"]
    texcoords, faces = [], []
    for index, (value, corners) in enumerate(FACES):
        column, row = cell(value)
        for (x, y, z) in corners:
            lines.append("v %d %d %d" % (x, y, z))
        # The cell's (u, v) rectangle; v upwards, row 0 is the top.
        u0, u1 = column / 3.0, (column + 1) / 3.0
        v1 = 1.0 - row / 2.0
        v0 = v1 - 0.5
        texcoords += [(u0, v0), (u1, v0), (u1, v1), (u0, v1)]
        b = 4 * index + 1
        faces.append((b, b + 1, b + 2))
        faces.append((b, b + 2, b + 3))
    lines += ["vt %.6f %.6f" % t for t in texcoords]
    lines.append("usemtl ivory")
    lines += ["f %d/%d %d/%d %d/%d" % (a, a, b, b, c, c) for a, b, c in faces]
    with open(os.path.join(folder, "die.obj"), "w") as f:
        f.write("\n".join(lines) + "\n")


if __name__ == "__main__":
    main()
