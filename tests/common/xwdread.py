"""Reads an XWD dump of a 32-bit ZPixmap (xwd -root, the screenshot
tools): width, height and rows of 24-bit pixel values. Shared by
tests/clients/imgcheck.py and tests/render/xwdcmp.py."""
import struct
import sys


def read_xwd(path):
    data = open(path, 'rb').read()
    hdr = struct.unpack('>25I', data[:100])
    hsize, w, h, bpp, bpl, ncolors = hdr[0], hdr[4], hdr[5], hdr[11], hdr[12], hdr[19]
    order = '<' if hdr[7] == 0 else '>'  # byte_order LSBFirst = 0
    if bpp != 32:
        sys.exit(f'{path}: expected 32 bits per pixel, got {bpp}')
    pix = hsize + ncolors * 12
    rows = []
    for y in range(h):
        line = data[pix + y * bpl:pix + y * bpl + 4 * w]
        rows.append([v & 0xffffff for v in struct.unpack(f'{order}{w}I', line)])
    return w, h, rows
