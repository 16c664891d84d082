#!/usr/bin/env python3
"""Compares the monitor image (a titanshot PNG) with an xwd dump of the root
window: on a TrueColor screen with identity RAMDAC tables the monitor shows
exactly what pixel memory holds. Also refuses a blank image, so a screenshot
of nothing cannot pass. Decodes PNG itself and XWD with
tests/common/xwdread.py (no imaging library)."""
import os
import struct
import sys
import zlib

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), '..', 'common'))
from xwdread import read_xwd  # noqa: E402


def read_png(path):
    data = open(path, 'rb').read()
    if data[:8] != b'\x89PNG\r\n\x1a\n':
        sys.exit(f'{path}: not a PNG file')
    pos, idat, w = 8, b'', 0
    while pos < len(data):
        n, kind = struct.unpack('>I4s', data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + n]
        if kind == b'IHDR':
            w, h, depth, ctype, _, _, interlace = struct.unpack('>IIBBBBB', body)
            if depth != 8 or ctype != 2 or interlace:
                sys.exit(f'{path}: expected 8-bit RGB non-interlaced, got depth {depth} type {ctype}')
        elif kind == b'IDAT':
            idat += body
        pos += 12 + n
    raw, bpp, stride = zlib.decompress(idat), 3, w * 3
    rows, prev, off = [], bytearray(stride), 0
    for _ in range(h):
        ftype, line = raw[off], bytearray(raw[off + 1:off + 1 + stride])
        off += 1 + stride
        for i in range(stride):
            a = line[i - bpp] if i >= bpp else 0
            b = prev[i]
            c = prev[i - bpp] if i >= bpp else 0
            if ftype == 1:
                line[i] = (line[i] + a) & 255
            elif ftype == 2:
                line[i] = (line[i] + b) & 255
            elif ftype == 3:
                line[i] = (line[i] + (a + b) // 2) & 255
            elif ftype == 4:
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                pr = a if pa <= pb and pa <= pc else (b if pb <= pc else c)
                line[i] = (line[i] + pr) & 255
        rows.append(bytes(line))
        prev = line
    return w, h, [[(r[3 * x] << 16) | (r[3 * x + 1] << 8) | r[3 * x + 2] for x in range(w)] for r in rows]


def main():
    png, xwd = sys.argv[1], sys.argv[2]
    w, h, mon = read_png(png)
    xw, xh, root = read_xwd(xwd)
    if (w, h) != (xw, xh):
        sys.exit(f'monitor {w}x{h} but root window {xw}x{xh}')
    colours = {v for row in mon for v in row[::7]}
    if len(colours) < 3:
        sys.exit(f'monitor image has only {len(colours)} colours: nothing drawn?')
    diff = [(x, y) for y in range(h) for x in range(w) if mon[y][x] != root[y][x]]
    if diff:
        x, y = diff[0]
        sys.exit(f'{len(diff)} pixels differ between monitor and pixel memory; first ({x},{y}): '
                 f'monitor 0x{mon[y][x]:06x}, GetImage 0x{root[y][x]:06x}')
    print(f'monitor image {w}x{h} identical to the root window ({len(colours)} colours sampled)')


main()
