#!/usr/bin/env python3
"""Write the seed corpora of the fuzzing runs (tests/fuzz/seeds/).

Small valid files of every input kind M-DART reads: scenes covering the
syntax of docs/scene-format.md, an OBJ with its MTL, PLY in ascii and
binary, PNG (RGB and gray+alpha, palette), Radiance HDR (flat and
run-length encoded), PFM (colour and gray), PPM (P6 and P3).  Each
non-scene file has a scene (use_KIND.mdart) that loads it, so that
`mdart check` exercises its loader.  Run: python3 tests/fuzz/make_seeds.py
"""
import os
import struct
import sys
import zlib

HERE = os.path.dirname(os.path.abspath(__file__))
OUT = os.path.join(HERE, "seeds")


def png(width, height, color_type, rows, palette=None, bit_depth=8):
    def chunk(kind, data):
        c = struct.pack(">I", len(data)) + kind + data
        return c + struct.pack(">I", zlib.crc32(kind + data) & 0xFFFFFFFF)
    raw = b"".join(b"\x00" + bytes(r) for r in rows)
    out = b"\x89PNG\r\n\x1a\n"
    out += chunk(b"IHDR", struct.pack(">IIBBBBB", width, height, bit_depth,
                                      color_type, 0, 0, 0))
    if palette:
        out += chunk(b"PLTE", bytes(palette))
    out += chunk(b"IDAT", zlib.compress(raw))
    out += chunk(b"IEND", b"")
    return out


def rgbe(r, g, b):
    import math
    m = max(r, g, b)
    if m < 1e-32:
        return bytes([0, 0, 0, 0])
    f, e = math.frexp(m)
    s = f * 256.0 / m
    return bytes([int(r * s), int(g * s), int(b * s), e + 128])


def hdr_flat(w, h):
    head = b"#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y %d +X %d\n" % (h, w)
    return head + b"".join(rgbe(0.1 * x, 0.2 * y, 1.5)
                           for y in range(h) for x in range(w))


def hdr_rle(w, h):
    head = b"#?RADIANCE\nFORMAT=32-bit_rle_rgbe\nEXPOSURE=1\n\n-Y %d +X %d\n" % (h, w)
    body = b""
    for y in range(h):
        px = [rgbe(0.5, 0.25 * y, 0.125 * x) for x in range(w)]
        body += bytes([2, 2, w >> 8, w & 255])
        for c in range(4):
            comp = [p[c] for p in px]
            half = w // 2
            # a run of the first half's first value, then literal bytes
            body += bytes([128 + half, comp[0]])
            body += bytes([w - half]) + bytes(comp[half:])
    return head + body


def main():
    os.makedirs(OUT, exist_ok=True)
    files = {}
    files["tex.png"] = png(4, 3, 2, [[v for x in range(4)
                                      for v in (x * 60, y * 80, 128)]
                                     for y in range(3)])
    files["tex_ga.png"] = png(3, 2, 4, [[v for x in range(3)
                                         for v in (x * 100, 255)]
                                        for y in range(2)])
    files["tex_pal.png"] = png(4, 2, 3, [[(x + y) % 3 for x in range(4)]
                                         for y in range(2)],
                               palette=[255, 0, 0, 0, 255, 0, 0, 0, 255])
    files["tex.hdr"] = hdr_flat(4, 3)
    files["tex_rle.hdr"] = hdr_rle(8, 2)
    files["tex.pfm"] = b"PF\n3 2\n-1.0\n" + b"".join(
        struct.pack("<fff", 0.1 * i, 0.5, 2.0) for i in range(6))
    files["tex_gray.pfm"] = b"Pf\n2 2\n1.0\n" + b"".join(
        struct.pack(">f", 0.25 * i) for i in range(4))
    files["tex.ppm"] = b"P6\n# tiny\n3 2\n255\n" + bytes(
        (i * 40) % 256 for i in range(18))
    files["tex_ascii.ppm"] = b"P3\n2 2\n255\n255 0 0  0 255 0\n0 0 255  9 9 9\n"
    files["die.obj"] = b"""# a textured square pyramid
mtllib die.mtl
o pyramid
v -1 0 -1
v 1 0 -1
v 1 0 1
v -1 0 1
v 0 1.5 0
vt 0 0
vt 1 0
vt 1 1
vt 0 1
vt 0.5 0.5
vn 0 -1 0
vn 0 0.7 0.7
g base
usemtl stone
f 1/1/1 2/2/1 3/3/1 4/4/1
usemtl gold
f 4/4 3/3 5/5
f -2//2 -3//2 -1//2
f 1 5 2
s 1
f 1/1 4/4 5/5
"""
    files["die.mtl"] = b"""newmtl stone
Kd 0.6 0.6 0.55
Ks 0.1 0.1 0.1
Ns 20
map_Kd tex.png
newmtl gold
Kd 1 0.8 0.3
Ke 0 0 0
d 1
Ni 1.5
map_Bump -bm 0.2 tex_ga.png
"""
    verts = [(-1, 0, -1, 0, 0), (1, 0, -1, 1, 0), (1, 0, 1, 1, 1),
             (-1, 0, 1, 0, 1), (0, 1, 0, 0.5, 0.5)]
    faces = [(0, 1, 2, 3), (0, 4, 1), (1, 4, 2), (2, 4, 3), (3, 4, 0)]
    head = ("ply\nformat %s 1.0\ncomment tiny pyramid\nelement vertex 5\n"
            "property float x\nproperty float y\nproperty float z\n"
            "property float u\nproperty float v\n"
            "element face 5\nproperty list uchar int vertex_indices\n"
            "end_header\n")
    body = "".join("%g %g %g %g %g\n" % v for v in verts)
    body += "".join("%d %s\n" % (len(f), " ".join(map(str, f))) for f in faces)
    files["mesh_ascii.ply"] = (head % "ascii" + body).encode()
    data = b"".join(struct.pack("<5f", *v) for v in verts)
    data += b"".join(struct.pack("<B%di" % len(f), len(f), *f) for f in faces)
    files["mesh_le.ply"] = (head % "binary_little_endian").encode() + data
    bhead = ("ply\nformat binary_big_endian 1.0\nelement vertex 5\n"
             "property double x\nproperty double y\nproperty double z\n"
             "property uchar red\n"
             "element face 5\nproperty list uint8 uint16 vertex_index\n"
             "end_header\n")
    data = b"".join(struct.pack(">3dB", v[0], v[1], v[2], 7) for v in verts)
    data += b"".join(struct.pack(">B%dH" % len(f), len(f), *f) for f in faces)
    files["mesh_be.ply"] = bhead.encode() + data

    files["scene.mdart"] = b"""// Seed: most of the scene language.
settings {
  resolution 16 12  samples 2  sampler jittered  filter gaussian 1.0
  integrator whitted  max_depth 3  russian_roulette 2
  background (0.1, 0.2, 0.3)  tone_map reinhard  exposure 0.5
  output "seed.png"  seed 3
}
camera perspective { position (0, 1, 5)  look_at (0, 0, 0)  up (0, 1, 0)
                     fov 40  aperture 0.01  focus_distance 5 }
let radius = 0.5
let gold = (1.0, 0.78, 0.34)
let p = (1, 2, 3) * 2 + (0, radius, 0) / 2 - -1
let q = sin(pi / 4) + cos(radians(30)) * sqrt(abs(-4)) + max(1, 2) + pow(2, 3)
   + atan2(1, 2) + floor(2.5) + ceil(0.1) + exp(0) + log(1) + degrees(1)
material red matte { color (0.65, 0.05, 0.05) diffuse 0.9 }
material shiny phong { color gold specular 0.5 exponent 30 }
material glassy glass { ior 1.5 absorption (0.1, 0, 0) }
material lamp emissive { color (4, 4, 4) strength 2 }
texture check checker { even (1, 1, 1) odd (0, 0, 0) size 0.5 }
texture marb marble { color1 (1, 1, 1) color2 (0.2, 0.2, 0.2) scale 2 }
material tex matte { color check }
define ball sphere { radius radius  material shiny }
/* a block comment */
sphere { center (0, 0, 0) radius 1 material red translate (1, 0, 0)
         scale 2 rotate y 30 rotate (10, 20, 30) rotate axis (1, 1, 0) 45 }
box { min (-1, -1, -1) max (1, 1, 1) material tex skew xy 0.2 }
cylinder { base (0, 0, 0) top (0, 1, 0) radius 0.3 open true }
cone { base (0, 0, 0) base_radius 1 top (0, 1, 0) top_radius 0.2 }
torus { major 1 minor 0.25 material matte { color marb } }
plane { normal (0, 1, 0) distance -1 }
disk { center (0, 0, 0) normal (0, 1, 0) radius 1 hole 0.2 }
rectangle { corner (-1, 2, -1) edge1 (0, 0, 2) edge2 (2, 0, 0) material lamp }
triangle { vertices [(0, 0, 0), (1, 0, 0), (0, 1, 0)] }
mesh { points [(0, 0, 0), (1, 0, 0), (0, 1, 0), (1, 1, 0)]
       faces [(0, 1, 2), (1, 3, 2)] uvs [(0, 0), (1, 0), (0, 1), (1, 1)]
       smooth true }
difference {
  intersection { box { } sphere { radius 1.3 } }
  sphere { center (0, 0, 1) radius 0.2 }
  matrix [1, 0, 0, 0,  0, 1, 0, 0,  0, 0, 1, 0,  0, 0, 0, 1]
}
union { sphere { } box { translate (1, 0, 0) } }
merge { sphere { } sphere { center (0.5, 0, 0) } material glassy }
group { instance { of ball } instance { of ball translate (2, 0, 0) }
        shadows false }
blob { threshold 0.5
       ball { center (0, 0, 0) radius 1 strength 1 }
       capsule { base (0, 0, 0) top (0, 1, 0) radius 0.5 strength 1 } }
for i in 0 .. 3 step 1 {
  let x = i * 0.5
  sphere { center (x, 2, 0) radius 0.1 }
}
light point { position (0, 5, 5) intensity 10 falloff none }
light directional { direction (0, -1, 0) intensity 1 }
light spot { position (0, 4, 0) target (0, 0, 0) angle 30 falloff_angle 25 }
light ambient { intensity 0.1 occlusion true samples 4 }
environment { color (0.1, 0.1, 0.2) intensity 1 rotate y 10 }
"""
    files["inc.mdart"] = b"""material ivory matte { color (0.9, 0.9, 0.8) }
"""
    files["use_include.mdart"] = b"""include "inc.mdart"
settings { resolution 8 8 samples 1 integrator raycast }
sphere { material ivory }
light point { }
"""
    files["use_obj.mdart"] = b"""settings { resolution 8 8 samples 1 }
mesh { file "die.obj" smooth true }
light point { }
"""
    for name in ("mesh_ascii.ply", "mesh_le.ply", "mesh_be.ply"):
        files["use_%s.mdart" % name.replace(".", "_")] = (
            'settings { resolution 8 8 samples 1 }\n'
            'mesh { file "%s" }\nlight point { }\n' % name).encode()
    for name in ("tex.png", "tex_ga.png", "tex_pal.png", "tex.hdr",
                 "tex_rle.hdr", "tex.pfm", "tex_gray.pfm", "tex.ppm",
                 "tex_ascii.ppm"):
        files["use_%s.mdart" % name.replace(".", "_")] = (
            'settings { resolution 8 8 samples 1 }\n'
            'sphere { material matte { color image { file "%s" '
            'mapping spherical filter nearest } } }\n'
            'light point { }\n' % name).encode()
    files["use_env_hdr.mdart"] = (
        b'environment { image "tex_rle.hdr" intensity 2 rotate y 90 }\n'
        b'sphere { }\n')
    # Regression cases the mutation run found (each once a crash).
    files["regress_huge_bounds.mdart"] = (
        b"// mdart check printed the bounds with three decimals: overflow\n"
        b"rectangle { corner (-1, 2, -1) edge1 (0, 0, 2) edge2 (1e308, 0, 0) }\n")
    for name, data in files.items():
        with open(os.path.join(OUT, name), "wb") as f:
            f.write(data)
    print("wrote %d seed files in %s" % (len(files), OUT))


if __name__ == "__main__":
    sys.exit(main())
