#!/usr/bin/env python3
"""Write the seed corpora of the fuzzing runs (tests/fuzz/seeds/).

Small valid files of every input kind M-DART reads: scenes covering the
syntax of docs/scene-format.md, an OBJ with its MTL, PLY in ascii and
binary, PNG (every colour type and bit depth, Adam7, stored and
compressed zlib blocks, several IDAT chunks, tRNS), Radiance HDR (flat and
run-length encoded), PFM (colour and gray), PPM (P6 and P3), partial
renders (MDPART), a render state (.mdstate, with the key of 64 '0'
digits that fuzz_state uses) and, with --mdart MDART, a radiosity
solution of radiosity.mdart (it carries the scene's hash, which only the
renderer computes).  Each
non-scene file has a scene (use_KIND.mdart) that loads it, so that
`mdart check` exercises its loader.
Run: python3 tests/fuzz/make_seeds.py [--mdart MDART]
"""
import os
import struct
import sys
import zlib

HERE = os.path.dirname(os.path.abspath(__file__))
OUT = os.path.join(HERE, "seeds")


ADAM7 = [(0, 0, 8, 8), (4, 0, 8, 8), (0, 4, 4, 8), (2, 0, 4, 4),
         (0, 2, 2, 4), (1, 0, 2, 2), (0, 1, 1, 2)]
CHANNELS = {0: 1, 2: 3, 3: 1, 4: 2, 6: 4}


def png(width, height, color_type, rows, palette=None, bit_depth=8,
        interlace=False, level=6, trns=None, idat_parts=1, filters=False):
    """A PNG file.  rows[y][x] is the tuple of samples of pixel (x, y)
    (each 0 .. 2^bit_depth - 1; the palette index for color type 3);
    level is zlib's (0: stored blocks, whose bytes the fuzzers' mutations
    reach unchanged); filters: filter types 0 .. 4 in turn on the rows
    (any bytes are valid filtered data); idat_parts: the zlib stream cut
    into that many IDAT chunks."""
    def chunk(kind, data):
        c = struct.pack(">I", len(data)) + kind + data
        return c + struct.pack(">I", zlib.crc32(kind + data) & 0xFFFFFFFF)

    def pack(pixels):
        if bit_depth == 16:
            return b"".join(struct.pack(">H", v) for p in pixels for v in p)
        if bit_depth == 8:
            return bytes(v for p in pixels for v in p)
        bits, acc, n, out = bit_depth, 0, 0, bytearray()
        for p in pixels:
            for v in p:
                acc = (acc << bits) | v
                n += bits
                if n == 8:
                    out.append(acc)
                    acc, n = 0, 0
        if n:
            out.append(acc << (8 - n))
        return bytes(out)

    passes = ADAM7 if interlace else [(0, 0, 1, 1)]
    raw, k = b"", 0
    for (x0, y0, dx, dy) in passes:
        xs = range(x0, width, dx)
        for y in range(y0, height, dy):
            if len(xs) == 0:
                break
            raw += bytes([k % 5 if filters else 0]) + pack(
                [rows[y][x] for x in xs])
            k += 1
    out = b"\x89PNG\r\n\x1a\n"
    out += chunk(b"IHDR", struct.pack(">IIBBBBB", width, height, bit_depth,
                                      color_type, 0, 0, 1 if interlace else 0))
    if palette:
        out += chunk(b"PLTE", bytes(palette))
    if trns is not None:
        out += chunk(b"tRNS", bytes(trns))
    z = zlib.compress(raw, level)
    cut = [len(z) * i // idat_parts for i in range(idat_parts + 1)]
    for i in range(idat_parts):
        out += chunk(b"IDAT", z[cut[i]:cut[i + 1]])
    out += chunk(b"IEND", b"")
    return out


def png_image(width, height, color_type, bit_depth, **kw):
    """png() of a made-up picture of every sample value pattern."""
    top = (2 ** bit_depth) if color_type != 3 else min(2 ** bit_depth, 5)
    rows = [[tuple((x * 37 + y * 11 + c * 73) % top
                   for c in range(CHANNELS[color_type]))
             for x in range(width)] for y in range(height)]
    pal = None
    if color_type == 3:
        pal = [255, 0, 0, 0, 255, 0, 0, 0, 255, 255, 255, 0, 30, 60, 90]
    return png(width, height, color_type, rows, palette=pal,
               bit_depth=bit_depth, **kw)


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


def mdpart(region, tile, width=6, height=4, values=None):
    """A partial render (MDPART 1, docs/partial-renders.md) of the picture
    width x height: its header and region (x0, y0, x1, y1)'s pixels."""
    x0, y0, x1, y1 = region
    head = ("MDPART 1\nversion=0.1.0\nhash=d8d630ac623598bd\n"
            "width=%d\nheight=%d\nregion=%d,%d,%d,%d\ntile=%s\nspp=1\n"
            "integrator=ray_cast\nsampler=multi_jittered\nseed=1\n"
            "frame=0\nexposure_bits=0000000000000000\ntone_map=aces\n"
            "scene=tiny.mdart\nend\n" % (width, height, x0, y0, x1, y1,
                                          tile)).encode()
    body = b"".join(struct.pack("<3f", 0.1 * x, 0.2 * y, 0.5)
                    for y in range(y0, y1) for x in range(x0, x1))
    return head + body


STATE_KEY = b"0" * 64
#  The key of the state seeds: fuzz_state loads them with it.


def mdstate(width, height, per_pass, passes, key=STATE_KEY):
    """A render state file (MDART-STATE 2, M_Dart.Rendering.Control): the
    key line, the size, samples per pass, the times, every pixel's passes
    and its 8 sums (colour sum, plain sum, weights, spread)."""
    out = b"MDART-STATE 2\n" + key + b"\n"
    out += struct.pack("<3I", width, height, per_pass)
    out += struct.pack("<3d", 0.5, 0.0, 0.01)
    n = width * height
    out += struct.pack("<%dI" % n, *[passes] * n)
    w = float(passes * per_pass)
    for i in range(n):
        c = 0.1 + 0.05 * (i % 7)
        out += struct.pack("<8d", c * w, c * w * 0.5, c * w * 0.25,
                           c * w, c * w * 0.5, c * w * 0.25, w, 0.01 * w)
    return out


RADIOSITY_SCENE = b"""// The scene of the radiosity seed (fuzz_radiosity, mutate.py)
settings { resolution 6 4 samples 1 integrator radiosity
  radiosity { patch_size 2 iterations 4 final_gather false } }
camera perspective { position (0, 1, 4) look_at (0, 1, 0) fov 50 }
material white matte { color (0.8, 0.8, 0.8) }
material lamp emissive { color (1, 1, 1) strength 4 }
rectangle { corner (-1, 0, -1) edge1 (2, 0, 0) edge2 (0, 0, 2)
            material white }
rectangle { corner (-1, 0, -1) edge1 (0, 2, 0) edge2 (2, 0, 0)
            material white }
rectangle { corner (-0.3, 1.9, -0.3) edge1 (0.6, 0, 0) edge2 (0, 0, 0.6)
            material lamp }
"""


def main():
    os.makedirs(OUT, exist_ok=True)
    mdart = None
    if len(sys.argv) == 3 and sys.argv[1] == "--mdart":
        mdart = os.path.abspath(sys.argv[2])
    elif len(sys.argv) != 1:
        print("usage: make_seeds.py [--mdart MDART]", file=sys.stderr)
        return 2
    files = {}
    files["tex.png"] = png(4, 3, 2, [[(x * 60, y * 80, 128)
                                      for x in range(4)] for y in range(3)])
    files["tex_ga.png"] = png(3, 2, 4, [[(x * 100, 255) for x in range(3)]
                                        for y in range(2)])
    files["tex_pal.png"] = png(4, 2, 3, [[((x + y) % 3,) for x in range(4)]
                                         for y in range(2)],
                               palette=[255, 0, 0, 0, 255, 0, 0, 0, 255])
    # every colour type and bit depth the decoder reads, some interlaced
    # (Adam7), some with stored (level 0) zlib blocks, filters 0 .. 4, a
    # stream cut in several IDAT chunks, tRNS
    png_names = ["tex.png", "tex_ga.png", "tex_pal.png"]
    for name, (w, h, ct, depth, kw) in {
            "png_g1.png": (9, 3, 0, 1, dict(level=0)),
            "png_g2.png": (5, 3, 0, 2, dict(filters=True)),
            "png_g4.png": (5, 3, 0, 4, dict(interlace=True)),
            "png_g8.png": (4, 4, 0, 8, dict(level=0, filters=True)),
            "png_g16.png": (3, 2, 0, 16, dict(trns=[0, 7])),
            "png_rgb16.png": (3, 2, 2, 16, dict(level=0, filters=True)),
            "png_rgb8_adam7.png": (9, 9, 2, 8, dict(interlace=True,
                                                    level=0,
                                                    filters=True)),
            "png_p1.png": (10, 2, 3, 1, dict(level=0)),
            "png_p2.png": (6, 3, 3, 2, dict(trns=[128, 0])),
            "png_p4.png": (5, 5, 3, 4, dict(interlace=True, level=0)),
            "png_p8.png": (4, 3, 3, 8, dict(level=0, trns=[10, 20, 30])),
            "png_ga16.png": (3, 3, 4, 16, dict(interlace=True)),
            "png_rgba8.png": (4, 3, 6, 8, dict(level=0, filters=True,
                                               idat_parts=3)),
            "png_rgba16.png": (2, 2, 6, 16, dict(level=0)),
    }.items():
        files[name] = png_image(w, h, ct, depth, **kw)
        png_names.append(name)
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
    for name in png_names + ["tex.hdr", "tex_rle.hdr", "tex.pfm",
                             "tex_gray.pfm", "tex.ppm", "tex_ascii.ppm"]:
        files["use_%s.mdart" % name.replace(".", "_")] = (
            'settings { resolution 8 8 samples 1 }\n'
            'sphere { material matte { color image { file "%s" '
            'mapping spherical filter nearest } } }\n'
            'light point { }\n' % name).encode()
    files["use_env_hdr.mdart"] = (
        b'environment { image "tex_rle.hdr" intensity 2 rotate y 90 }\n'
        b'sphere { }\n')
    # Partial renders: the two tiles of a 6 x 4 picture and a region that
    # is the whole picture (mdart merge TOP BOTTOM, mdart merge REGION)
    files["part_top.mdpart"] = mdpart((0, 0, 6, 2), "0/2")
    files["part_bottom.mdpart"] = mdpart((0, 2, 6, 4), "1/2")
    files["part_region.mdpart"] = mdpart((0, 0, 6, 4), "0/0")
    # A render state of 4 x 3 pixels, 1 sample per pass, 3 passes each
    files["state.mdstate"] = mdstate(4, 3, 1, 3)
    files["radiosity.mdart"] = RADIOSITY_SCENE
    # Regression cases the mutation run found (each once a crash).
    files["regress_huge_bounds.mdart"] = (
        b"// mdart check printed the bounds with three decimals: overflow\n"
        b"rectangle { corner (-1, 2, -1) edge1 (0, 0, 2) edge2 (1e308, 0, 0) }\n")
    for name, data in files.items():
        with open(os.path.join(OUT, name), "wb") as f:
            f.write(data)
    if mdart:
        # The radiosity solution carries the scene's hash, which only the
        # renderer computes: solved and saved by mdart.
        import subprocess
        import tempfile
        with tempfile.TemporaryDirectory() as tmp:
            subprocess.run([mdart, "render", "radiosity.mdart", "-q",
                            "-o", os.path.join(tmp, "r.pfm"),
                            "--save-radiosity",
                            os.path.join(OUT, "radiosity.mdrad")],
                           cwd=OUT, check=True)
        # the solve's time (the 7th value after the magic line, the hash
        # and the patch count) set to 0, so the seed is the same each time
        with open(os.path.join(OUT, "radiosity.mdrad"), "r+b") as f:
            f.seek(19 + 8 + 8 + 6 * 8)
            f.write(struct.pack("<d", 0.0))
        files["radiosity.mdrad"] = b""
    else:
        print("make_seeds.py: radiosity.mdrad kept as it is (written only"
              " with --mdart MDART)")
    print("wrote %d seed files in %s" % (len(files), OUT))


if __name__ == "__main__":
    sys.exit(main())
