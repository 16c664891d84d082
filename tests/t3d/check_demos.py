#!/usr/bin/env python3
"""Checks the demos' screenshots (tests/t3d/run) against values computed
here, independently of libtitan3d: background colours where nothing is
drawn, the teapot's fill and outline halves, the molecule's atoms at the
screen positions its camera projects them to (this file's own pinhole
projection), the wireframe's depth cue (nearer lines brighter), the
texture scene's sky and floor. Prints PASS/FAIL lines; exit 1 on failure.

usage: check_demos.py DIR   (DIR holds teapot.png, molecule.png, ...)"""
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import demo_check  # noqa: E402
from demo_check import c8, px, result  # noqa: E402
from pngread import load  # noqa: E402

def teapot(img):
    w, h, _ = img
    bg = (c8(0.08), c8(0.09), c8(0.14))
    corners = [px(img, x, y) for x, y in ((0, 0), (w - 1, 0), (0, h - 1), (w - 1, h - 1))]
    result(all(c == bg for c in corners), "teapot: the corners are the clear colour %s: %s" % (bg, corners))
    red = [0, 0]
    light = [0, 0]
    for y in range(0, h, 2):
        for x in range(0, w, 2):
            r, g, b = px(img, x, y)
            half = 0 if x < w // 2 else 1
            red[half] += r > g + 60 and r > b + 60
            light[half] += b > 180 and b > r + 25 and g > 150
    n = (w // 2) * h // 4
    result(red[0] > n * 0.08 and red[1] == 0,
           "teapot: the shaded red fill is in the left half only (%d, %d samples)" % tuple(red))
    result(light[1] > n * 0.01 and light[0] == 0,
           "teapot: the light outline is in the right half only (%d, %d samples)" % tuple(light))


def mat_mul(a, b):
    return [[sum(a[i][k] * b[k][j] for k in range(4)) for j in range(4)] for i in range(4)]


def rot(deg, x, y, z):
    n = math.sqrt(x * x + y * y + z * z)
    x, y, z = x / n, y / n, z / n
    a = math.radians(deg)
    c, s, t = math.cos(a), math.sin(a), 1 - math.cos(a)
    return [[t * x * x + c, t * x * y - s * z, t * x * z + s * y, 0],
            [t * x * y + s * z, t * y * y + c, t * y * z - s * x, 0],
            [t * x * z - s * y, t * y * z + s * x, t * z * z + c, 0],
            [0, 0, 0, 1]]


def molecule(img, frames):
    """demos/molecule.c's scene: translate (0,0,-10), rotate -55 about x,
    rotate 15 + 2.5 f about z; fovy 40 on 640x480; atoms on rings of
    radius 1.4 (carbon, r 0.55) and 2.5 (hydrogen, r 0.33)."""
    w, h, _ = img
    f = frames - 1
    m = mat_mul(rot(-55, 1, 0, 0), rot(15 + 2.5 * f, 0, 0, 1))
    m[2][3] = -10
    fy = 1 / math.tan(math.radians(20))
    bg = (c8(0.05), c8(0.05), c8(0.1))
    ok_in = ok_out = 0
    atoms = []
    for i in range(12):
        a = 2 * math.pi * (i % 6) / 6
        rr = 1.4 if i < 6 else 2.5
        p = (rr * math.cos(a), rr * math.sin(a), 0, 1)
        e = [sum(m[r][k] * p[k] for k in range(4)) for r in range(4)]
        d = -e[2]
        sx = (e[0] / d * fy / (w / h) + 1) * w / 2 - 0.5
        sy = (1 - e[1] / d * fy) * h / 2 - 0.5
        rad = (0.55 if i < 6 else 0.33) * fy * h / 2 / d
        atoms.append((sx, sy, rad))
    for sx, sy, rad in atoms:
        c = px(img, int(round(sx)), int(round(sy)))
        ok_in += c != bg and sum(c) > 150
    # outside every atom by 3 pixels, away from the bonds: background
    samples = 0
    for sx, sy, rad in atoms[6:]:
        for ang in range(0, 360, 30):
            x = sx + (rad + 3) * math.cos(math.radians(ang))
            y = sy + (rad + 3) * math.sin(math.radians(ang))
            if any(math.hypot(x - ax, y - ay) < ar + 2 for ax, ay, ar in atoms):
                continue
            xi, yi = int(round(x)), int(round(y))
            c = px(img, xi, yi)
            # a bond may pass: grey (0.6, 0.6, 0.65) and its AA-free line
            bond = abs(c[0] - c8(0.6)) < 8 and abs(c[2] - c8(0.65)) < 8
            samples += 1
            ok_out += c == bg or bond
    result(ok_in == 12, "molecule: all 12 atoms drawn at their projected centres (%d)" % ok_in)
    result(samples > 40 and ok_out == samples,
           "molecule: background 3 pixels outside the hydrogens' silhouettes (%d of %d)" % (ok_out, samples))


def wireframe(img, img_nocue):
    """nearer lines brighter: the torus' lower part (nearer the viewer
    after the -60 degree tilt) is brighter than its upper part with depth
    cue, and about as bright without it"""
    w, h, _ = img

    def band(im, y0, y1):
        v = sorted(px(im, x, y)[1] for x in range(w) for y in range(y0, y1))
        v = [g for g in v if g > 40]
        return sum(v[-200:]) / max(1, len(v[-200:]))
    top, bot = band(img, 60, 160), band(img, 360, 460)
    ntop, nbot = band(img_nocue, 60, 160), band(img_nocue, 360, 460)
    result(bot > top * 1.15 and abs(nbot - ntop) < 0.1 * nbot,
           "wireframe: depth cue brightens near lines (near %.0f, far %.0f; without cue %.0f, %.0f)"
           % (bot, top, nbot, ntop))


def texture(img):
    w, h, _ = img
    sky = (c8(0.45), c8(0.6), c8(0.85))
    top = [px(img, x, 5) for x in range(0, w, 16)]
    result(all(c == sky for c in top), "texture: the sky is the clear colour %s" % (sky,))
    floor = [px(img, x, h - 5) for x in range(0, w, 16)]
    result(sum(c != sky for c in floor) == len(floor), "texture: the floor covers the bottom row")
    # the floor's squares shrink with distance: count colour changes
    # along a row near the bottom and one near the horizon
    def changes(y):
        row = [px(img, x, y) for x in range(w)]
        return sum(1 for a, b in zip(row, row[1:]) if a != b)
    near, far = changes(h - 10), changes(int(h * 0.5))
    result(far > near, "texture: more texel changes per row near the horizon (%d) than near the viewer (%d)" % (far, near))


def texture_summed_area(point, sa):
    """texture --summed-area: the same scene with the texture filtered
    from summed-area tables (§4.6): the sky is the same, the rows just
    below the horizon (many texels a pixel) are far smoother than the
    point-sampled ones, the rows near the viewer about as detailed"""
    w, h, _ = point

    def rough(img, y0, y1):
        s = 0
        for y in range(y0, y1):
            row = [px(img, x, y) for x in range(w)]
            s += sum(max(abs(a[i] - b[i]) for i in range(3))
                     for a, b in zip(row, row[1:]))
        return s
    sky = all(px(point, x, y) == px(sa, x, y) for x in range(0, w, 7)
              for y in range(0, 100, 7))
    far_p, far_s = rough(point, 205, 215), rough(sa, 205, 215)
    near_p, near_s = rough(point, 420, 470), rough(sa, 420, 470)
    result(sky and far_s < 0.5 * far_p and abs(near_s - near_p) < 0.1 * near_p,
           "texture --summed-area: the sky unchanged, the rows below the horizon "
           "smoothed (neighbour differences %d, point sampled %d), the near rows "
           "as detailed (%d, %d)" % (far_s, far_p, near_s, near_p))


def smooth_outline(aliased, smooth):
    """teapot --mode outline --smooth (§4.2, Figure 11): the anti-aliased
    outline's pixels take intermediate intensities of the line colour,
    the aliased one's none; both cover the same teapot (lit extents
    within 3 pixels)"""
    w, h, _ = aliased
    bg = px(aliased, 2, 2)
    full = (c8(0.75), c8(0.85), c8(1.0))

    def survey(img):
        lit = part = 0
        x0, y0, x1, y1 = w, h, -1, -1
        for y in range(0, h):
            for x in range(0, w):
                p = px(img, x, y)
                if p == bg:
                    continue
                lit += 1
                part += max(abs(p[i] - full[i]) for i in range(3)) > 8
                x0, y0, x1, y1 = min(x0, x), min(y0, y), max(x1, x), max(y1, y)
        return lit, part, (x0, y0, x1, y1)
    la, pa, ba = survey(aliased)
    ls, ps, bs = survey(smooth)
    same = all(abs(a - b) <= 3 for a, b in zip(ba, bs))
    result(la > 1000 and pa == 0 and ps > 0.3 * ls and same,
           "teapot --smooth: %d of %d outline pixels at intermediate intensities "
           "(aliased: %d of %d), extents %s and %s" % (ps, ls, pa, la, bs, ba))


def pseudocolor_tables():
    """demos/pseudocolor.c's two tables, computed again here"""
    spectrum, heat = set(), set()
    for i in range(4096):
        t = i / 4095.0
        r = 0 if t < 0.5 else (t - 0.5) * 4 if t < 0.75 else 1
        g = t * 4 if t < 0.25 else 1 if t < 0.75 else (1 - t) * 4
        b = 1 if t < 0.25 else (0.5 - t) * 4 if t < 0.5 else 0
        k = 0.25 if i % 512 < 24 else 1
        spectrum.add(tuple(int(math.floor(255 * c * k + 0.5)) for c in (r, g, b)))
        hr, hg = min(1, 3 * t), min(1, max(0, 3 * t - 1))
        hb = max(0, 3 * t - 2)
        heat.add(tuple(int(math.floor(255 * c + 0.5)) for c in (hr, hg, hb)))
    return spectrum, heat


def pseudocolor(spec_img, heat_img):
    """pseudocolor, the window on the spectrum table and (--table heat) on
    the heat table (§4.2, per window): every pixel of the plate and its
    grid is an entry of the window's table"""
    spectrum, heat = pseudocolor_tables()
    for img, table, other, name in ((spec_img, spectrum, heat, "spectrum"),
                                    (heat_img, heat, spectrum, "heat")):
        w, h, _ = img
        bg = px(img, 2, 2)
        n = bad = only_other = 0
        for y in range(0, h, 2):
            for x in range(0, w, 2):
                p = px(img, x, y)
                if p == bg:
                    continue
                n += 1
                bad += p not in table
                only_other += p in other and p not in table
        result(n > 20000 and bad == 0,
               "pseudocolor --table %s: %d plate pixels, %d not in the window's "
               "table (%d of them in the other table)" % (name, n, bad, only_other))


def lookup2d(img, frames):
    """demos/lookup2d.c's plate: its hot spot (0.6, -0.4) projects, by
    this file's own camera (translate 0,0,-5.5, rotate -55 about x, then
    10 + 1.5 f about z, fovy 40), to a pixel that must show the table's
    hottest colour (red); the corners show the clear colour"""
    w, h, _ = img
    f = frames - 1
    ph = 0.15 * f
    x, y = 0.6, -0.4
    z = 0.25 * math.sin(3 * x + ph) * math.cos(2.5 * y)
    m = mat_mul(rot(-55, 1, 0, 0), rot(10 + 1.5 * f, 0, 0, 1))
    m[2][3] = -5.5
    e = [sum(m[r][k] * p for k, p in enumerate((x, y, z, 1))) for r in range(4)]
    fy = 1 / math.tan(math.radians(20))
    d = -e[2]
    sx = int(round((e[0] / d * fy / (w / h) + 1) * w / 2 - 0.5))
    sy = int(round((1 - e[1] / d * fy) * h / 2 - 0.5))
    r, g, b = px(img, sx, sy)
    result(r > 200 and g < 90 and b < 60, "lookup2d: the hot spot at pixel %d,%d is red (%d, %d, %d)" % (sx, sy, r, g, b))
    bg = (c8(0.1),) * 3
    result(px(img, 0, 0) == bg and px(img, w - 1, 0) == bg, "lookup2d: the top corners are the clear colour")
    # isotherms: black pixels inside the plate, between coloured ones
    black = sum(1 for yy in range(h // 4, 3 * h // 4, 3) for xx in range(w // 4, 3 * w // 4, 3)
                if px(img, xx, yy) == (0, 0, 0))
    result(black > 50, "lookup2d: isotherm pixels (black) on the plate (%d samples)" % black)


def antialiased(plain, aa):
    """the anti-aliased filled teapot (left half; the outline half's dense
    lines soften everywhere) differs from the plain one only where the
    plain one has an edge (a neighbour more than 16 away in some channel)"""
    w, h, _ = plain
    w //= 2

    def dist(a, b):
        return max(abs(a[i] - b[i]) for i in range(3))
    changed = off_edge = 0
    for y in range(1, h - 1):
        for x in range(1, w - 1):
            p = px(plain, x, y)
            if dist(p, px(aa, x, y)) <= 12:
                continue
            changed += 1
            edge = any(dist(p, px(plain, x + dx, y + dy)) > 16
                       for dx in (-1, 0, 1) for dy in (-1, 0, 1))
            off_edge += not edge
    result(changed > 500 and off_edge < changed // 50,
           "teapot --aa 4: %d pixels of the fill soften, %d of them away from an edge" % (changed, off_edge))


def main():
    d = sys.argv[1]
    frames = int(sys.argv[2]) if len(sys.argv) > 2 else 3
    teapot(load(os.path.join(d, "teapot.png")))
    a, b = load(os.path.join(d, "teapot.png")), load(os.path.join(d, "teapot-double.png"))
    result(a[2] == b[2], "teapot --double: the swapped frame is the directly drawn one, pixel for pixel")
    antialiased(a, load(os.path.join(d, "teapot-aa.png")))
    molecule(load(os.path.join(d, "molecule.png")), frames)
    wireframe(load(os.path.join(d, "wireframe.png")), load(os.path.join(d, "wireframe-nocue.png")))
    smooth_outline(load(os.path.join(d, "teapot-outline.png")),
                   load(os.path.join(d, "teapot-smooth.png")))
    texture(load(os.path.join(d, "texture.png")))
    texture_summed_area(load(os.path.join(d, "texture.png")),
                        load(os.path.join(d, "texture-sa.png")))
    lookup2d(load(os.path.join(d, "lookup2d.png")), frames)
    pseudocolor(load(os.path.join(d, "pseudocolor.png")),
                load(os.path.join(d, "pseudocolor-heat.png")))
    return 1 if demo_check.failures else 0


if __name__ == "__main__":
    sys.exit(main())
