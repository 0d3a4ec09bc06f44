#!/usr/bin/env python3
"""png_check.py FILE.png: exit 0 when FILE is a PNG that a real render wrote: its signature, an
IHDR of a sane size, and its pixels not all one colour (decoded here: zlib, the five row filters).
One line on stderr and exit 1 otherwise. The standard library only (the test's host may be a fresh root)."""
import struct
import sys
import zlib


def fail(path, why):
    print(f"png_check: {path}: {why}", file=sys.stderr)
    sys.exit(1)


def paeth(a, b, c):
    p = a + b - c
    pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
    return a if pa <= pb and pa <= pc else (b if pb <= pc else c)


def main(path):
    data = open(path, "rb").read()
    if data[:8] != b"\x89PNG\r\n\x1a\n":
        fail(path, "not a PNG (no signature)")
    pos, idat, width = 8, b"", 0
    while pos + 8 <= len(data):
        length, kind = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + length]
        if kind == b"IHDR":
            width, height, depth, colour, _, _, interlace = struct.unpack(">IIBBBBB", body)
            if depth != 8 or colour not in (2, 6) or interlace:
                fail(path, f"unexpected format (depth {depth}, colour type {colour}, interlace {interlace})")
            channels = 3 if colour == 2 else 4
        elif kind == b"IDAT":
            idat += body
        pos += 12 + length
    if not width or not (16 <= width <= 8192 and 16 <= height <= 8192):
        fail(path, "no IHDR of a sane size")
    raw = zlib.decompress(idat)
    stride = width * channels
    if len(raw) != height * (stride + 1):
        fail(path, f"{len(raw)} bytes of pixels for {width}x{height}")
    prev = bytearray(stride)
    colours = set()
    for y in range(height):
        f, row = raw[y * (stride + 1)], bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
        for x in range(stride):
            a = row[x - channels] if x >= channels else 0
            b, c = prev[x], prev[x - channels] if x >= channels else 0
            row[x] = (row[x] + (0, a, b, (a + b) // 2, paeth(a, b, c))[f]) & 255
        for x in range(0, stride, channels * 7):  # every 7th pixel: enough to see a picture
            colours.add(bytes(row[x:x + 3]))
        prev = row
    if len(colours) < 16:
        fail(path, f"{len(colours)} colours: a blank or uniform picture")
    print(f"png_check: {path}: {width}x{height}, {len(colours)} colours sampled")


if __name__ == "__main__":
    if len(sys.argv) != 2:
        print("usage: png_check.py FILE.png", file=sys.stderr)
        sys.exit(2)
    main(sys.argv[1])
