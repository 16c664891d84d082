#!/usr/bin/env python3
"""Compares two XWD root dumps (the stock Xvfb's and Xtitan's) pixel for
pixel on the 24 colour bits, and refuses an image with too few colours so
a screenshot of nothing cannot pass. Prints the first difference.

    xwdcmp.py REF.xwd TEST.xwd [MIN_COLOURS]"""
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), '..', 'common'))
from xwdread import read_xwd  # noqa: E402


def main():
    ref, test = sys.argv[1], sys.argv[2]
    need = int(sys.argv[3]) if len(sys.argv) > 3 else 3
    w, h, a = read_xwd(ref)
    bw, bh, b = read_xwd(test)
    if (w, h) != (bw, bh):
        sys.exit(f'{ref} is {w}x{h} but {test} is {bw}x{bh}')
    colours = {v for row in b for v in row}
    if len(colours) < need:
        sys.exit(f'{test} has only {len(colours)} colours: nothing drawn?')
    diff = [(x, y) for y in range(h) for x in range(w) if a[y][x] != b[y][x]]
    if diff:
        x, y = diff[0]
        sys.exit(f'{len(diff)} pixels differ; first ({x},{y}): reference '
                 f'0x{a[y][x]:06x}, Xtitan 0x{b[y][x]:06x}')
    print(f'{w}x{h} identical ({len(colours)} colours)')


main()
