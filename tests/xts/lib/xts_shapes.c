/* xts_shapes.c: classifiers for shapes whose boundary pixels the protocol
 * leaves to the implementation (arcs: "the pixels drawn are those whose
 * centres lie inside" a path the server may approximate).  A pixel is
 * classified must-set, must-not-set or open; open pixels lie within a
 * margin of the ideal outline, so only what the specification guarantees
 * is asserted.
 */
#include "xts.h"

#include <math.h>
#include <stdio.h>

void xts_expect_classified(xts_ctx *t, const xts_img *got, xts_classify f,
                           const void *arg, uint32_t v, const char *what)
{
    int missing = 0, extra = 0, mx = 0, my = 0, ex = 0, ey = 0, checked = 0;
    for (int y = 0; y < got->h; y++)
        for (int x = 0; x < got->w; x++) {
            int c = f(x, y, arg);
            bool set = xts_px(got, x, y) == v;
            checked += c != 0;
            if (c > 0 && !set && !missing++) {
                mx = x;
                my = y;
            }
            if (c < 0 && set && !extra++) {
                ex = x;
                ey = y;
            }
        }
    if (checked == 0)
        xts_fail(t, "%s: the classifier checked no pixel", what);
    if (missing)
        xts_fail(t, "%s: %d pixels well inside are not 0x%06x, first (%d,%d) "
                    "is 0x%06x",
                 what, missing, v, mx, my, xts_px(got, mx, my));
    if (extra)
        xts_fail(t, "%s: %d pixels well outside are 0x%06x, first (%d,%d)",
                 what, extra, v, ex, ey);
}

static double norm_angle(double a)
{
    a = fmod(a, 360.0);
    return a < 0 ? a + 360.0 : a;
}

/* Distance from p (relative to the centre) to the ray at angle a (deg). */
static double ray_dist(double dx, double dy, double a)
{
    double ux = cos(a * M_PI / 180), uy = -sin(a * M_PI / 180);
    double along = dx * ux + dy * uy;
    if (along < 0)
        return hypot(dx, dy);
    return fabs(dx * uy - dy * ux);
}

/* +1 well inside the sector, -1 well outside, 0 near its rays. */
static int sector(const xts_arc *a, double dx, double dy)
{
    double sweep = a->a2;
    if (fabs(sweep) >= 360)
        return 1;
    double s = sweep >= 0 ? a->a1 : a->a1 + sweep;
    double e = fabs(sweep);
    double ang = norm_angle(atan2(-dy, dx) * 180 / M_PI - s);
    bool in = ang <= e;
    if (ray_dist(dx, dy, s) < a->margin || ray_dist(dx, dy, s + e) < a->margin)
        return 0;
    return in ? 1 : -1;
}

int xts_arc_classify(int px, int py, const void *arg)
{
    const xts_arc *a = arg;
    double cx = a->x + a->w / 2, cy = a->y + a->h / 2;
    double rx = a->w / 2, ry = a->h / 2, m = a->margin;
    double dx = px - cx, dy = py - cy;
    /* Radial distance from the ellipse, approximated in the scaled space
     * (exact for circles, conservative margins are used for ellipses). */
    double r = hypot(dx / rx, dy / ry);
    double scale = fmin(rx, ry);
    double d = (r - 1) * scale; /* > 0 outside the path */
    if (!a->fill) {
        double half = a->lw / 2;
        double off = fabs(d);
        if (off > half + m)
            return -1;
        if (off > half - m || half - m <= 0)
            return 0;
        return sector(a, dx, dy);
    }
    if (d > m)
        return -1;
    if (d > -m)
        return 0;
    if (!a->chord)
        return sector(a, dx, dy);
    if (fabs(a->a2) >= 360)
        return 1;
    /* ArcChord: the side of the chord the arc lies on. */
    double t1 = a->a1 * M_PI / 180, t2 = (a->a1 + a->a2) * M_PI / 180;
    double x1 = rx * cos(t1), y1 = -ry * sin(t1);
    double x2 = rx * cos(t2), y2 = -ry * sin(t2);
    double tm = (t1 + t2) / 2;
    double xm = rx * cos(tm), ym = -ry * sin(tm);
    double len = hypot(x2 - x1, y2 - y1);
    double side = ((x2 - x1) * (dy - y1) - (y2 - y1) * (dx - x1)) / len;
    double arcside = (x2 - x1) * (ym - y1) - (y2 - y1) * (xm - x1);
    if (arcside < 0)
        side = -side;
    if (side > m)
        return 1;
    if (side < -m)
        return -1;
    return 0;
}
