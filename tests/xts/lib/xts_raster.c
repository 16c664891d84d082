/* xts_raster.c: the protocol's pixel-inclusion rule for filled shapes,
 * used to build expected pictures of FillPolygon, wide lines and filled
 * rectangles.  A pixel is drawn when its centre (integer coordinates) is
 * inside the shape; a centre on a boundary counts when the interior is
 * immediately to its right, and on a horizontal edge when the interior is
 * immediately below.  Modelled exactly by sampling at a point displaced
 * right by a small amount and down by a far smaller one, in integers so
 * no sample can land on an edge of an integer-vertex polygon.
 */
#include "xts.h"

#define K (1LL << 20) /* scale of a pixel */
#define E (1LL << 9)  /* displacement right */
#define D 1LL         /* displacement down */

bool xts_poly_contains(const XPoint *p, int n, int rule, int px, int py)
{
    long long X = px * K + E, Y = py * K + D;
    int wn = 0, cn = 0;
    for (int i = 0; i < n; i++) {
        long long ax = p[i].x * K, ay = p[i].y * K;
        long long bx = p[(i + 1) % n].x * K, by = p[(i + 1) % n].y * K;
        long long left = (bx - ax) * (Y - ay) - (X - ax) * (by - ay);
        if (ay <= Y) {
            if (by > Y) {
                if (left > 0)
                    wn++;
            }
        } else if (by <= Y) {
            if (left < 0)
                wn--;
        }
        /* Even-odd: a crossing of the ray going right from the sample. */
        if ((ay <= Y) != (by <= Y)) {
            /* x of the edge at Y compared with X, via the sign of left
             * relative to the edge's direction. */
            bool right = (by > ay) ? left > 0 : left < 0;
            if (right)
                cn++;
        }
    }
    return rule == WindingRule ? wn != 0 : (cn & 1) != 0;
}

void xts_img_poly(xts_img *im, const XPoint *p, int n, int rule, uint32_t v)
{
    for (int y = 0; y < im->h; y++)
        for (int x = 0; x < im->w; x++)
            if (xts_poly_contains(p, n, rule, x, y))
                im->px[y * im->w + x] = v;
}
