#!/usr/bin/env python3
"""Checks the multi-pass demos' screenshots (tests/t3d/run) against
values computed here, independently of libtitan3d: the shadows demo's
shadow at floor points this file projects from the light through the
box (each exactly the board's attenuation of the unshadowed picture's
pixel) and unchanged lit points; transparency's layers beyond the first
showing through; full-scene anti-aliasing smoothing the edges (less
edge energy than the aliased picture); CSG's cavity walls; the
radiosity room's colour bleeding; the Figure 1 scene's walls, glass and
anti-aliasing. Prints PASS/FAIL lines; exit 1 on
failure.

usage: check_multipass_demos.py DIR FRAMES"""
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import demo_check  # noqa: E402
from demo_check import c8, px, result  # noqa: E402
from pngread import load  # noqa: E402

def sub(a, b):
    return [a[i] - b[i] for i in range(3)]


def cross(a, b):
    return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]


def unit(a):
    n = math.sqrt(sum(x * x for x in a))
    return [x / n for x in a]


def dot(a, b):
    return sum(a[i] * b[i] for i in range(3))


def project(eye, centre, up, fovy, w, h, p):
    """gluLookAt + gluPerspective + the viewport, pixel centres at
    integers: the window pixel of world point p"""
    f = unit(sub(centre, eye))
    s = unit(cross(f, up))
    u = cross(s, f)
    d = sub(p, eye)
    xe, ye, ze = dot(s, d), dot(u, d), -dot(f, d)
    fy = 1 / math.tan(math.radians(fovy / 2))
    nx = xe * fy / (w / h) / -ze
    ny = ye * fy / -ze
    return (nx + 1) * w / 2 - 0.5, (1 - ny) * h / 2 - 0.5


def hull_contains(pts, x, y, margin):
    """inside the convex hull of pts grown by margin pixels"""
    pts = sorted(set(pts))

    def cr(o, a, b):
        return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])
    lower, upper = [], []
    for p in pts:
        while len(lower) >= 2 and cr(lower[-2], lower[-1], p) <= 0:
            lower.pop()
        lower.append(p)
    for p in reversed(pts):
        while len(upper) >= 2 and cr(upper[-2], upper[-1], p) <= 0:
            upper.pop()
        upper.append(p)
    h = lower[:-1] + upper[:-1]
    for i in range(len(h)):
        a, b = h[i], h[(i + 1) % len(h)]
        l = math.hypot(b[0] - a[0], b[1] - a[1])
        if cr(a, b, (x, y)) / l < -margin:
            return False
    return True


def shadows(img, lit, frames):
    """demos/shadows.c: camera (2.5, -9, 6.5) -> (0, 0, 0.8), fovy 45;
    light 0 at (4.5 cos a, 4.5 sin a, 6), a = 0.6 + 0.05 f; the box
    x -2.2..-0.8, y -1..0.4, z 0..1.4; the shadow keeps 0.35 (89/255)"""
    w, h, _ = img
    f = frames - 1
    a = 0.6 + 0.05 * f
    L = [4.5 * math.cos(a), 4.5 * math.sin(a), 6]
    cam = ([2.5, -9, 6.5], [0, 0, 0.8], [0, 0, 1], 45, w, h)
    box = [(x, y, z) for x in (-2.2, -0.8) for y in (-1.0, 0.4) for z in (0, 1.4)]
    box_px = [project(*cam, p) for p in box]
    keep = 89
    n = bad = 0
    for i in range(7):
        for j in range(7):
            b = [-2.1 + 1.2 * i / 6, -0.9 + 1.2 * j / 6, 1.4]  # the box's top
            t = L[2] / (L[2] - b[2])
            q = [L[k] + t * (b[k] - L[k]) for k in range(2)] + [0]
            if -2.35 < q[0] < -0.65 and -1.15 < q[1] < 0.55:
                continue  # under the box
            sx, sy = project(*cam, q)
            if hull_contains(box_px, sx, sy, 3):
                continue  # the box hides it
            xi, yi = int(round(sx)), int(round(sy))
            if not (0 <= xi < w and 0 <= yi < h):
                continue
            want = tuple((c * keep + 127) // 255 for c in px(lit, xi, yi))
            n += 1
            if px(img, xi, yi) != want:
                bad += 1
                if bad <= 3:
                    print("  pixel %d,%d: %s, want %s (lit %s)" % (xi, yi, px(img, xi, yi), want, px(lit, xi, yi)))
    result(n >= 10 and bad == 0,
           "shadows: %d floor points in the box's shadow (projected here from the light) are the "
           "unshadowed picture's pixels attenuated to 89/255 (%d wrong)" % (n, bad))
    # far from every caster and its shadow: unchanged
    same = sum(px(img, x, y) == px(lit, x, y) for x in range(20, 120, 10) for y in range(430, 470, 10))
    result(same == 40, "shadows: the floor's near left corner is the same as without shadows (%d of 40)" % same)


def transparency(img, one):
    w, h, _ = img
    bg = (c8(0.1), c8(0.1), c8(0.15))
    result(px(img, 0, 0) == bg, "transparency: the top-left corner is the background %s: %s" % (bg, px(img, 0, 0)))
    diff = same = 0
    for y in range(0, h, 2):
        for x in range(0, w, 2):
            if px(img, x, y) == px(one, x, y):
                same += 1
            else:
                diff += 1
    n = diff + same
    result(diff > n * 0.05 and same > n * 0.3,
           "transparency: with every layer the glass shows what is behind it (%d of %d samples differ "
           "from the first layer alone), opaque surfaces in front of any glass unchanged (%d)" % (diff, n, same))


def variation(img, y0, y1):
    w = img[0]
    t = 0
    for y in range(y0, y1):
        for x in range(w - 1):
            a, b = px(img, x, y), px(img, x + 1, y)
            t += sum((a[k] - b[k]) ** 2 for k in range(3))
    return t


def fsaa(aa, off):
    """the anti-aliased picture's edges are spread over more pixels with
    smaller steps: its edge energy (the sum of squared neighbour
    differences; a step of height d split in two steps of d / 2 halves
    it) is well below the aliased one's, for the pinwheel against the
    sky and for the floor's checkers near the horizon"""
    e_aa, e_off = variation(aa, 40, 230), variation(off, 40, 230)
    result(e_aa < 0.75 * e_off, "fsaa: the pinwheel's edge energy %d, aliased %d" % (e_aa, e_off))
    e_aa, e_off = variation(aa, 225, 300), variation(off, 225, 300)
    result(e_aa < 0.75 * e_off, "fsaa: the far checkers' edge energy %d, aliased %d" % (e_aa, e_off))


def csg(img):
    """the left object is a sphere (orange) bored by a cylinder (cyan
    walls) and cut by a box (red-pink walls); the right one a cube
    intersected with a sphere (blue)"""
    w, h, _ = img
    cyan = pink = orange = blue_r = blue_l = 0
    for y in range(0, h, 2):
        for x in range(0, w, 2):
            r, g, b = px(img, x, y)
            left = x < w // 2
            if left and b > r + 40 and g > r + 40:
                cyan += 1
            if left and r > g + 60 and r > b + 30 and b > g:
                pink += 1
            if left and r > b + 80 and g > b + 30:
                orange += 1
            if b > r + 60 and b > g + 15:
                if left:
                    blue_l += 1
                else:
                    blue_r += 1
    result(cyan > 100 and pink > 100 and orange > 1000,
           "csg: the left sphere (%d orange samples) shows the bored cylinder's walls (%d cyan) and the "
           "box cut's walls (%d pink)" % (orange, cyan, pink))
    result(blue_r > 1000 and blue_l < 50,
           "csg: the rounded die (cube and sphere) on the right (%d blue samples, %d on the left)" % (blue_r, blue_l))


def radiosity(img):
    """walls red (left) and green (right); the interreflection bleeds
    their colours onto the white back wall: redder near the left wall,
    greener near the right"""
    w, h, _ = img
    l, r = px(img, 20, h // 2), px(img, w - 20, h // 2)
    result(l[0] > l[1] + 60 and r[1] > r[0] + 60, "radiosity: the left wall is red %s, the right green %s" % (l, r))
    bl, br = px(img, 140, 120), px(img, 500, 120)
    result(bl[0] - bl[1] > br[0] - br[1] + 10,
           "radiosity: colour bleeding on the back wall, red minus green %d near the red wall, %d near "
           "the green one" % (bl[0] - bl[1], br[0] - br[1]))


def figure1(img, noaa):
    """the combined picture: the radiosity room's red and blue walls, the
    magenta pane tinting what is behind it, and the whole frame
    anti-aliased (less edge energy than the same frame without)"""
    w, h, _ = img
    l, r = px(img, 20, h // 2), px(img, w - 20, h // 2)
    result(l[0] > l[2] + 60 and r[2] > r[0] + 60, "figure1: the room's left wall is red %s, the right blue %s" % (l, r))
    m = px(img, 545, 400)
    result(m[0] > m[1] + 30 and m[2] > m[1] + 30, "figure1: the magenta glass tints the floor behind it %s" % (m,))
    e_aa, e_off = variation(img, 0, h), variation(noaa, 0, h)
    result(e_aa < 0.8 * e_off, "figure1: anti-aliased, edge energy %d, without %d" % (e_aa, e_off))


def main():
    d = sys.argv[1]
    frames = int(sys.argv[2]) if len(sys.argv) > 2 else 3
    ld = lambda n: load(os.path.join(d, n))  # noqa: E731
    shadows(ld("shadows.png"), ld("shadows-lit.png"), frames)
    transparency(ld("transparency.png"), ld("transparency-1.png"))
    fsaa(ld("fsaa.png"), ld("fsaa-off.png"))
    csg(ld("csg.png"))
    radiosity(ld("radiosity.png"))
    figure1(ld("figure1.png"), ld("figure1-noaa.png"))
    return 1 if demo_check.failures else 0


if __name__ == "__main__":
    sys.exit(main())
