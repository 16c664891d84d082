#!/usr/bin/env python3
"""Plots the soak test's RSS samples (tests/soak/run's rss.csv: seconds,
rss_kb) as a PNG line chart with no library beyond the standard one: a
white 640x360 canvas, grey grid lines every tenth of each axis, the curve
in blue, written with zlib. The axis ranges are printed, since the image
carries no text.

    plot.py rss.csv rss.png
"""
import struct
import sys
import zlib

W, H, M = 640, 360, 30  # size and margin in pixels


def read(path):
    pts = []
    with open(path) as f:
        next(f, None)
        for line in f:
            t, _, kb = line.strip().partition(",")
            if t and kb:
                pts.append((float(t), float(kb)))
    if len(pts) < 2:
        raise SystemExit("plot.py: %s has fewer than two samples" % path)
    return pts


def png(path, rows):
    raw = b"".join(b"\0" + bytes(r) for r in rows)

    def chunk(kind, data):
        c = struct.pack(">I", len(data)) + kind + data
        return c + struct.pack(">I", zlib.crc32(kind + data) & 0xffffffff)

    with open(path, "wb") as f:
        f.write(b"\x89PNG\r\n\x1a\n")
        f.write(chunk(b"IHDR", struct.pack(">IIBBBBB", W, H, 8, 2, 0, 0, 0)))
        f.write(chunk(b"IDAT", zlib.compress(raw, 9)))
        f.write(chunk(b"IEND", b""))


def main():
    if len(sys.argv) != 3:
        raise SystemExit("usage: plot.py rss.csv rss.png")
    pts = read(sys.argv[1])
    t0, t1 = pts[0][0], max(p[0] for p in pts)
    lo, hi = 0.0, max(p[1] for p in pts) * 1.1
    t1 = t1 if t1 > t0 else t0 + 1
    img = [[255] * (3 * W) for _ in range(H)]

    def put(x, y, rgb):
        if 0 <= x < W and 0 <= y < H:
            img[y][3 * x:3 * x + 3] = rgb

    def to_px(t, kb):
        x = M + (t - t0) / (t1 - t0) * (W - 2 * M)
        y = H - M - (kb - lo) / (hi - lo) * (H - 2 * M)
        return int(round(x)), int(round(y))

    for k in range(11):
        gx = M + k * (W - 2 * M) // 10
        gy = M + k * (H - 2 * M) // 10
        for y in range(M, H - M + 1):
            put(gx, y, (220, 220, 220))
        for x in range(M, W - M + 1):
            put(x, gy, (220, 220, 220))
    for x in range(M, W - M + 1):
        put(x, H - M, (0, 0, 0))
    for y in range(M, H - M + 1):
        put(M, y, (0, 0, 0))
    prev = None
    for t, kb in pts:
        cur = to_px(t, kb)
        if prev:
            n = max(abs(cur[0] - prev[0]), abs(cur[1] - prev[1]), 1)
            for i in range(n + 1):
                x = prev[0] + (cur[0] - prev[0]) * i // n
                y = prev[1] + (cur[1] - prev[1]) * i // n
                for dy in (0, 1):
                    put(x, y + dy, (20, 60, 200))
        prev = cur
    png(sys.argv[2], img)
    print("plot.py: %s: x %g..%g s, y 0..%d kB (grid: tenths)"
          % (sys.argv[2], t0, t1, int(hi)))


if __name__ == "__main__":
    main()
