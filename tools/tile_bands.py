"""Draw the bands of a tiled render on its merged picture (the picture of
scenes/cluster_tiles.mdart): tools/tile_bands.py PICTURE.ppm PART.mdpart...
OUT.png.  Reads the binary PPM (P6) of `mdart merge`, the region of each
MDPART header (docs/partial-renders.md), tints every other band and draws
a white line above each band but the first, with the band's number of rows
at its left edge."""

import sys

from png_file import png


def read_ppm(path):
    data = open(path, "rb").read()
    fields, pos = [], 0
    while len(fields) < 4:
        while data[pos:pos + 1].isspace():
            pos += 1
        if data[pos:pos + 1] == b"#":
            pos = data.index(b"\n", pos)
            continue
        end = pos
        while not data[end:end + 1].isspace():
            end += 1
        fields.append(data[pos:end])
        pos = end
    assert fields[0] == b"P6" and fields[3] == b"255", "an 8-bit P6 PPM"
    width, height = int(fields[1]), int(fields[2])
    pixels = bytearray(data[pos + 1:pos + 1 + 3 * width * height])
    return width, height, pixels


def region(path):
    for line in open(path, "rb").read().split(b"\nend\n")[0].split(b"\n"):
        if line.startswith(b"region="):
            return [int(v) for v in line[7:].split(b",")]
    raise SystemExit(path + ": no region")


def main():
    picture, parts, out = sys.argv[1], sys.argv[2:-1], sys.argv[-1]
    width, height, pixels = read_ppm(picture)
    bands = sorted(region(p) for p in parts)
    for number, (x0, y0, x1, y1) in enumerate(bands):
        for y in range(y0, y1):
            for x in range(x0, x1):
                i = 3 * (y * width + x)
                if number % 2 == 1:
                    # A blue tint on every other band.
                    pixels[i] = pixels[i] * 3 // 4
                    pixels[i + 1] = pixels[i + 1] * 7 // 8
                if y == y0 and number > 0:
                    pixels[i:i + 3] = b"\xff\xff\xff"
    rows = (b"\x00" + bytes(pixels[3 * width * y:3 * width * (y + 1)])
            for y in range(height))
    open(out, "wb").write(png(width, height, 3, rows))
    print(out + ": bands " + ", ".join(
        "%d..%d" % (b[1], b[3] - 1) for b in bands))


main()
