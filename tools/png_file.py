"""The one PNG writer of the tools that make the committed pictures
(make_texture.py, make_planet.py, make_die.py): 8-bit gray or RGB, no
interlace, rows already prefixed with their filter byte."""

import struct
import zlib


def chunk(kind, data):
    """A PNG chunk: length, type, data, CRC-32 of type and data."""
    body = kind + data
    return (struct.pack(">I", len(data)) + body
            + struct.pack(">I", zlib.crc32(body) & 0xFFFFFFFF))


def png(width, height, channels, rows):
    """The bytes of a PNG file: channels 1 (gray) or 3 (RGB), 8 bits; rows
    an iterable of byte strings, each starting with its filter byte."""
    kind = 2 if channels == 3 else 0
    return (b"\x89PNG\r\n\x1a\n"
            + chunk(b"IHDR", struct.pack(">IIBBBBB", width, height, 8, kind,
                                         0, 0, 0))
            + chunk(b"IDAT", zlib.compress(b"".join(rows), 9))
            + chunk(b"IEND", b""))
