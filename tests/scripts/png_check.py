#!/usr/bin/env python3
"""An independent PNG checker for the M-DART tests (Python 3 standard library
only, sharing no code with the Ada decoder).

    png_check.py FILE.png [EXPECTED]

Parses every chunk of FILE.png, checks each CRC with zlib.crc32, requires
IHDR first, IDAT chunks and IEND, inflates the IDAT data with zlib, undoes
the five filter types and, when EXPECTED is given, compares the pixels with
it.  EXPECTED is an ASCII line "WIDTH HEIGHT CHANNELS" followed by the 8-bit
samples, row by row from the top, channels interleaved (1 gray, 2 gray +
alpha, 3 RGB, 4 RGBA; a palette image is compared as RGB).

Supported: bit depth 8, color types 0, 2, 3, 4 and 6, no interlacing: what
M-DART writes.  Anything else is reported as a failure.

Prints one line saying what was found and exits 0 when the file is valid
(and matches EXPECTED), 1 when it is not, 2 on a usage error.
"""

import struct
import sys
import zlib

SIGNATURE = b"\x89PNG\r\n\x1a\n"
CHANNELS = {0: 1, 2: 3, 3: 1, 4: 2, 6: 4}


class Invalid(Exception):
    """The file is not a valid PNG of the supported kind."""


def chunks(data):
    """Yield (offset, type, content) for every chunk, checking the CRCs."""
    if data[:8] != SIGNATURE:
        raise Invalid("bad signature")
    pos = 8
    while True:
        if pos + 12 > len(data):
            raise Invalid("byte %d: truncated chunk header (no IEND?)" % pos)
        length, kind = struct.unpack(">I4s", data[pos:pos + 8])
        if length > 2**31 - 1:
            raise Invalid("byte %d: chunk length %d too large" % (pos, length))
        if pos + 12 + length > len(data):
            raise Invalid("byte %d: chunk %r runs past the end" % (pos, kind))
        content = data[pos + 8:pos + 8 + length]
        crc_at = pos + 8 + length
        (stored,) = struct.unpack(">I", data[crc_at:crc_at + 4])
        computed = zlib.crc32(kind + content) & 0xFFFFFFFF
        if stored != computed:
            raise Invalid("byte %d: chunk %r CRC mismatch (stored %08x, "
                          "computed %08x)" % (pos, kind, stored, computed))
        yield pos, kind, content
        if kind == b"IEND":
            return
        pos += 12 + length


def paeth(a, b, c):
    p = a + b - c
    pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
    if pa <= pb and pa <= pc:
        return a
    if pb <= pc:
        return b
    return c


def decode(data):
    """(width, height, channels, samples as bytes, filters used)."""
    header = None
    palette = None
    alpha = None
    idat = []
    first = True
    for pos, kind, content in chunks(data):
        if first and kind != b"IHDR":
            raise Invalid("byte %d: first chunk is %r, not IHDR" % (pos, kind))
        first = False
        if kind == b"IHDR":
            if len(content) != 13:
                raise Invalid("IHDR of %d bytes" % len(content))
            header = struct.unpack(">IIBBBBB", content)
        elif kind == b"PLTE":
            palette = content
        elif kind == b"tRNS":
            alpha = content
        elif kind == b"IDAT":
            idat.append(content)
        elif kind[0:1].isupper() and kind != b"IEND":
            raise Invalid("unknown critical chunk %r" % kind)
    if not idat:
        raise Invalid("no IDAT chunk")
    width, height, depth, color, compression, filtering, interlace = header
    if width == 0 or height == 0:
        raise Invalid("zero size")
    if depth != 8 or color not in CHANNELS:
        raise Invalid("unsupported bit depth %d / color type %d"
                      % (depth, color))
    if compression != 0 or filtering != 0 or interlace != 0:
        raise Invalid("unsupported compression/filter/interlace method")
    try:
        raw = zlib.decompress(b"".join(idat))
    except zlib.error as error:
        raise Invalid("zlib: %s" % error)
    bpp = CHANNELS[color]
    stride = width * bpp
    if len(raw) != height * (stride + 1):
        raise Invalid("%d bytes of image data, expected %d"
                      % (len(raw), height * (stride + 1)))
    out = bytearray()
    previous = bytearray(stride)
    filters = set()
    for y in range(height):
        row_start = y * (stride + 1)
        kind = raw[row_start]
        line = bytearray(raw[row_start + 1:row_start + 1 + stride])
        filters.add(kind)
        for i in range(stride):
            a = line[i - bpp] if i >= bpp else 0
            b = previous[i]
            c = previous[i - bpp] if i >= bpp else 0
            if kind == 0:
                pred = 0
            elif kind == 1:
                pred = a
            elif kind == 2:
                pred = b
            elif kind == 3:
                pred = (a + b) // 2
            elif kind == 4:
                pred = paeth(a, b, c)
            else:
                raise Invalid("row %d: unknown filter type %d" % (y, kind))
            line[i] = (line[i] + pred) & 0xFF
        out += line
        previous = line
    channels = bpp
    if color == 3:
        if palette is None:
            raise Invalid("palette image without PLTE")
        entries = len(palette) // 3
        channels = 4 if alpha is not None else 3
        expanded = bytearray()
        for index in out:
            if index >= entries:
                raise Invalid("palette index %d out of range" % index)
            expanded += palette[3 * index:3 * index + 3]
            if alpha is not None:
                expanded.append(alpha[index] if index < len(alpha) else 255)
        out = expanded
    return width, height, channels, bytes(out), sorted(filters)


def read_expected(path):
    with open(path, "rb") as f:
        data = f.read()
    newline = data.index(b"\n")
    width, height, channels = (int(v) for v in data[:newline].split())
    samples = data[newline + 1:]
    if len(samples) != width * height * channels:
        raise ValueError("%s: %d samples, the header says %d"
                         % (path, len(samples), width * height * channels))
    return width, height, channels, samples


def main(argv):
    if len(argv) not in (2, 3):
        print(__doc__.strip().splitlines()[2].strip(), file=sys.stderr)
        return 2
    try:
        with open(argv[1], "rb") as f:
            data = f.read()
        expected = read_expected(argv[2]) if len(argv) == 3 else None
    except (OSError, ValueError) as error:
        print("png_check: %s" % error, file=sys.stderr)
        return 2
    try:
        width, height, channels, samples, filters = decode(data)
    except Invalid as error:
        print("%s: INVALID: %s" % (argv[1], error))
        return 1
    print("%s: valid PNG, %d x %d, %d channels, filter types %s"
          % (argv[1], width, height, channels, filters))
    if expected is not None:
        if (width, height, channels) != expected[:3]:
            print("%s: MISMATCH: %d x %d x %d, expected %d x %d x %d"
                  % ((argv[1], width, height, channels) + expected[:3]))
            return 1
        if samples != expected[3]:
            first = next(i for i in range(len(samples))
                         if samples[i] != expected[3][i])
            pixel = first // channels
            print("%s: MISMATCH: first at pixel (%d, %d) channel %d: "
                  "%d, expected %d"
                  % (argv[1], pixel % width, pixel // width,
                     first % channels, samples[first], expected[3][first]))
            return 1
        print("%s: pixels match %s" % (argv[1], argv[2]))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
