#!/usr/bin/env python3
"""Writes scenes/meshes/knot.obj: a (2, 3) torus knot tube, a small closed
mesh with vertex normals and uvs for the mesh scenes (about 4000 triangles).

Usage: python3 tools/make_knot.py [OUTPUT]
"""
import math
import sys

def knot(t):
    # The (2, 3) torus knot.
    r = 2.0 + math.cos(3.0 * t)
    return (r * math.cos(2.0 * t), math.sin(3.0 * t), r * math.sin(2.0 * t))

def sub(a, b): return (a[0]-b[0], a[1]-b[1], a[2]-b[2])
def cross(a, b): return (a[1]*b[2]-a[2]*b[1], a[2]*b[0]-a[0]*b[2], a[0]*b[1]-a[1]*b[0])
def norm(a):
    l = math.sqrt(a[0]**2 + a[1]**2 + a[2]**2)
    return (a[0]/l, a[1]/l, a[2]/l)

def main():
    out = sys.argv[1] if len(sys.argv) > 1 else "scenes/meshes/knot.obj"
    n_along, n_around, radius = 160, 12, 0.45
    lines = ["# (2, 3) torus knot tube, made by tools/make_knot.py"]
    for i in range(n_along):
        t = 2.0 * math.pi * i / n_along
        p = knot(t)
        tangent = norm(sub(knot(t + 1e-4), knot(t - 1e-4)))
        side = norm(cross(tangent, (0.0, 1.0, 0.0)))
        up = cross(side, tangent)
        for j in range(n_around):
            a = 2.0 * math.pi * j / n_around
            n = tuple(math.cos(a) * side[k] + math.sin(a) * up[k] for k in range(3))
            v = tuple(p[k] + radius * n[k] for k in range(3))
            lines.append("v %.6f %.6f %.6f" % v)
            lines.append("vn %.6f %.6f %.6f" % n)
            lines.append("vt %.6f %.6f" % (i / n_along, j / n_around))
    for i in range(n_along):
        for j in range(n_around):
            a = i * n_around + j + 1
            b = ((i + 1) % n_along) * n_around + j + 1
            c = ((i + 1) % n_along) * n_around + (j + 1) % n_around + 1
            d = i * n_around + (j + 1) % n_around + 1
            lines.append("f %d/%d/%d %d/%d/%d %d/%d/%d" % (a, a, a, b, b, b, c, c, c))
            lines.append("f %d/%d/%d %d/%d/%d %d/%d/%d" % (a, a, a, c, c, c, d, d, d))
    with open(out, "w") as f:
        f.write("\n".join(lines) + "\n")

if __name__ == "__main__":
    main()
