/* xts_text.c: helpers for text assertions -- per-character metrics from
 * XQueryFont and the ink boxes the protocol confines glyph pixels to
 * (lbearing..rbearing, -ascent..descent around each character origin;
 * origins advance by each character's width). */
#include "xts.h"

#include <stdio.h>

const XCharStruct *xts_char(const XFontStruct *f, unsigned c)
{
    if (!f->per_char || c < f->min_char_or_byte2 || c > f->max_char_or_byte2)
        return &f->max_bounds;
    return &f->per_char[c - f->min_char_or_byte2];
}

/* Marks in im (1) every pixel inside the ink boxes of s drawn at (x,y). */
void xts_ink_boxes(xts_img *im, const XFontStruct *f, const char *s, int n, int x, int y)
{
    for (int i = 0; i < n; i++) {
        const XCharStruct *c = xts_char(f, (unsigned char)s[i]);
        xts_img_rect(im, x + c->lbearing, y - c->ascent, c->rbearing - c->lbearing, c->ascent + c->descent, 1);
        x += c->width;
    }
}

int xts_text_width(const XFontStruct *f, const char *s, int n)
{
    int w = 0;
    for (int i = 0; i < n; i++)
        w += xts_char(f, (unsigned char)s[i])->width;
    return w;
}

xts_img *xts_changed(xts_ctx *t, uint32_t bg)
{
    xts_img *g = xts_read(t, t->win, 0, 0, XTS_W, XTS_H);
    for (int i = 0; i < g->w * g->h; i++)
        g->px[i] = g->px[i] != bg;
    return g;
}
