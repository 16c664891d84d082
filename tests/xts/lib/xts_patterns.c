/* xts_patterns.c: tiles and stipples with known contents, and the
 * protocol's rule for where they land: the tile/stipple pixel used at
 * drawable position (x,y) is the one at ((x - ts_x_origin) mod width,
 * (y - ts_y_origin) mod height). */
#include "xts.h"

uint32_t xts_tile_value(int tx, int ty)
{
    return (uint32_t)((tx * 37 + 11) & 0xff) << 16 | (uint32_t)((ty * 53 + 7) & 0xff) << 8 |
           (uint32_t)((tx * ty + 3) & 0xff);
}

Pixmap xts_tile(xts_ctx *t, int w, int h)
{
    Pixmap p = XCreatePixmap(t->dpy, t->root, (unsigned)w, (unsigned)h, (unsigned)t->depth);
    for (int y = 0; y < h; y++)
        for (int x = 0; x < w; x++)
            xts_fill(t, p, x, y, 1, 1, xts_tile_value(x, y));
    return p;
}

bool xts_stipple_bit(int sx, int sy)
{
    return ((sx * 3 + sy * 5 + (sx ^ sy)) % 7) < 3;
}

Pixmap xts_stipple(xts_ctx *t, int w, int h)
{
    char rows[64 * 64];
    for (int y = 0; y < h; y++)
        for (int x = 0; x < w; x++)
            rows[y * w + x] = xts_stipple_bit(x, y) ? '#' : '.';
    return xts_bitmap(t, w, h, rows);
}

int xts_mod(int a, int m)
{
    int r = a % m;
    return r < 0 ? r + m : r;
}
