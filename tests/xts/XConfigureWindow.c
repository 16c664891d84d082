/* XConfigureWindow: resizing with bit gravity and win gravity, border
 * width and stacking (X11 protocol §ConfigureWindow; the server may ignore
 * a bit gravity and use Forget, so each pixel must either hold the
 * contents moved by the gravity or lie in an Expose event and show the
 * background). */
#include "xts.h"

#define W0 100
#define H0 80
#define DW 40
#define DH 30
#define CBG 0x101010u

static Window content_child(xts_ctx *t, int gravity)
{
    XSetWindowAttributes a;
    a.background_pixel = CBG;
    a.bit_gravity = gravity;
    a.event_mask = ExposureMask | StructureNotifyMask;
    Window c = XCreateWindow(t->dpy, t->win, 20, 20, W0, H0, 0, CopyFromParent, InputOutput, CopyFromParent,
                             CWBackPixel | CWBitGravity | CWEventMask, &a);
    xts_map_wait(t, c);
    XCopyArea(t->dpy, xts_tile(t, W0, H0), c, t->gc, 0, 0, W0, H0, 0, 0);
    xts_drain(t);
    return c;
}

static void offsets(int g, int *ox, int *oy)
{
    static const int fx[] = {0, 0, 1, 2, 0, 1, 2, 0, 1, 2};
    static const int fy[] = {0, 0, 0, 0, 1, 1, 1, 2, 2, 2};
    *ox = fx[g] * DW / 2;
    *oy = fy[g] * DH / 2;
}

static void check(xts_ctx *t, Window c, int w, int h, int ox, int oy, bool all_exposed)
{
    Region r = xts_queued_exposures(t, c);
    xts_img *g = xts_read(t, c, 0, 0, w, h);
    for (int y = 0; y < h; y++)
        for (int x = 0; x < w; x++) {
            int sx = x - ox, sy = y - oy;
            bool inside = sx >= 0 && sy >= 0 && sx < W0 && sy < H0;
            bool exposed = XPointInRegion(r, x, y);
            if (!inside || all_exposed)
                xts_check(t, exposed, "pixel (%d,%d) has no old contents but was not exposed", x, y);
            uint32_t want = exposed ? CBG : xts_tile_value(sx, sy);
            xts_check(t, xts_px(g, x, y) == want, "pixel (%d,%d) is 0x%06x, want 0x%06x (%s)", x, y, xts_px(g, x, y),
                      want, exposed ? "exposed: background" : "contents moved by bit gravity");
        }
}

static void bit_gravity(xts_ctx *t)
{
    int g = t->param, ox, oy;
    Window c = content_child(t, g);
    offsets(g, &ox, &oy);
    XResizeWindow(t->dpy, c, W0 + DW, H0 + DH);
    check(t, c, W0 + DW, H0 + DH, ox, oy, false);
}

static void forget(xts_ctx *t)
{
    Window c = content_child(t, ForgetGravity);
    XResizeWindow(t->dpy, c, W0 + DW, H0 + DH);
    check(t, c, W0 + DW, H0 + DH, 0, 0, true);
}

static void shrink(xts_ctx *t)
{
    Window c = content_child(t, SouthEastGravity);
    XResizeWindow(t->dpy, c, W0 - DW, H0 - DH);
    /* contents shift by (-DW,-DH): the bottom right part is kept */
    Region r = xts_queued_exposures(t, c);
    xts_img *g = xts_read(t, c, 0, 0, W0 - DW, H0 - DH);
    for (int y = 0; y < H0 - DH; y++)
        for (int x = 0; x < W0 - DW; x++) {
            uint32_t want = XPointInRegion(r, x, y) ? CBG : xts_tile_value(x + DW, y + DH);
            xts_check(t, xts_px(g, x, y) == want, "pixel (%d,%d) is 0x%06x, want 0x%06x", x, y, xts_px(g, x, y), want);
        }
}

static void static_gravity(xts_ctx *t)
{
    Window c = content_child(t, StaticGravity);
    XWindowChanges ch = {.x = 10, .y = 5, .width = W0 + 10, .height = H0 + 15};
    XConfigureWindow(t->dpy, c, CWX | CWY | CWWidth | CWHeight, &ch);
    /* the window origin moved by (-10,-15): contents keep their place on
     * the screen, i.e. move by (+10,+15) in window coordinates */
    check(t, c, W0 + 10, H0 + 15, 10, 15, false);
}

static void win_gravity(xts_ctx *t)
{
    XSetWindowAttributes a;
    a.win_gravity = t->param;
    a.background_pixel = 0x00ff00;
    a.event_mask = StructureNotifyMask;
    Window p = xts_window(t, t->win, 10, 10, 100, 80, 0x333333);
    Window c = XCreateWindow(t->dpy, p, 30, 20, 10, 10, 0, CopyFromParent, InputOutput, CopyFromParent,
                             CWWinGravity | CWBackPixel | CWEventMask, &a);
    XMapWindow(t->dpy, c);
    xts_sync(t);
    XResizeWindow(t->dpy, p, 140, 110);
    xts_sync(t);
    int ox, oy;
    offsets(t->param, &ox, &oy);
    Window r;
    int x, y;
    unsigned w, h, b, d;
    XGetGeometry(t->dpy, c, &r, &x, &y, &w, &h, &b, &d);
    xts_check(t, x == 30 + ox && y == 20 + oy, "child at (%d,%d) after resizing the parent, want (%d,%d)", x, y,
              30 + ox, 20 + oy);
}

static void unmap_gravity(xts_ctx *t)
{
    XSetWindowAttributes a;
    a.win_gravity = UnmapGravity;
    a.event_mask = StructureNotifyMask;
    Window p = xts_window(t, t->win, 10, 10, 100, 80, 0x333333);
    Window c = XCreateWindow(t->dpy, p, 30, 20, 10, 10, 0, CopyFromParent, InputOutput, CopyFromParent,
                             CWWinGravity | CWEventMask, &a);
    XMapWindow(t->dpy, c);
    xts_sync(t);
    XResizeWindow(t->dpy, p, 140, 110);
    XEvent ev;
    xts_check(t, xts_wait_event(t, c, UnmapNotify, &ev, 2000), "no UnmapNotify for an UnmapGravity child");
    XWindowAttributes wa;
    XGetWindowAttributes(t->dpy, c, &wa);
    xts_check(t, wa.map_state == IsUnmapped && wa.x == 30 && wa.y == 20, "child state %d at (%d,%d)", wa.map_state, wa.x,
              wa.y);
}

static void border_width(xts_ctx *t)
{
    XSetWindowAttributes a;
    a.background_pixel = 0x222222;
    a.border_pixel = 0xff00ff;
    a.event_mask = ExposureMask;
    Window c = XCreateWindow(t->dpy, t->win, 20, 30, 40, 20, 1, CopyFromParent, InputOutput, CopyFromParent,
                             CWBackPixel | CWBorderPixel | CWEventMask, &a);
    xts_map_wait(t, c);
    XSetWindowBorderWidth(t->dpy, c, 4);
    xts_sync(t);
    xts_img *e = xts_winimg();
    xts_img_rect(e, 20, 30, 48, 28, 0xff00ff);
    xts_img_rect(e, 24, 34, 40, 20, 0x222222);
    xts_expect_win(t, e, "border widened to 4 (window moves inward by the border)");
}

static void stack_above(xts_ctx *t)
{
    Window a = xts_window(t, t->win, 10, 10, 40, 40, 0x0000aa);
    Window b = xts_window(t, t->win, 30, 30, 40, 40, 0x00aa00);
    Window c = xts_window(t, t->win, 50, 50, 40, 40, 0xaa0000);
    XWindowChanges ch = {.sibling = b, .stack_mode = Above};
    XConfigureWindow(t->dpy, a, CWSibling | CWStackMode, &ch);
    xts_sync(t);
    xts_expect_pixel(t, t->win, 45, 45, 0x0000aa, "a now above b");
    xts_expect_pixel(t, t->win, 55, 55, 0xaa0000, "c still above a and b");
    (void)c;
}

static void bad_sibling(xts_ctx *t)
{
    Window a = xts_window(t, t->win, 10, 10, 40, 40, 0x0000aa);
    Window other = xts_window(t, t->root, 400, 400, 10, 10, 0);
    XWindowChanges ch = {.sibling = other, .stack_mode = Above};
    xts_expect_error_begin(t);
    XConfigureWindow(t->dpy, a, CWSibling | CWStackMode, &ch);
    int e = xts_expect_error_end(t);
    xts_check(t, e == BadMatch, "a sibling that is not a sibling gave error %d, want BadMatch", e);
}

#define G(n, g) {n, "With bit_gravity " #g ", after a resize each pixel holds the contents moved by the gravity's offset, or is exposed and shows the background", bit_gravity, g}

static const xts_assertion tests[] = {
    G(1, NorthWestGravity), G(2, NorthGravity), G(3, NorthEastGravity), G(4, WestGravity), G(5, CenterGravity),
    G(6, EastGravity), G(7, SouthWestGravity), G(8, SouthGravity), G(9, SouthEastGravity),
    {10, "With ForgetGravity a resize exposes the whole window and paints its background", forget, 0},
    {11, "Shrinking with SouthEastGravity keeps the bottom right of the contents (or exposes)", shrink, 0},
    {12, "With StaticGravity the contents keep their position on the screen when the origin moves", static_gravity, 0},
    {13, "A child with win_gravity SouthEast moves by the parent's change in size", win_gravity, SouthEastGravity},
    {14, "A child with win_gravity Center moves by half the parent's change in size", win_gravity, CenterGravity},
    {15, "A child with win_gravity NorthWest does not move", win_gravity, NorthWestGravity},
    {16, "A child with UnmapGravity is unmapped (UnmapNotify) and not moved", unmap_gravity, 0},
    {17, "Changing border_width redraws the border with the border pixel at the new width", border_width, 0},
    {18, "stack_mode Above with a sibling places the window directly above that sibling", stack_above, 0},
    {19, "A sibling that is not a sibling of the window gives BadMatch", bad_sibling, 0},
};

XTS_SCRIPT("XConfigureWindow", "window", tests)
