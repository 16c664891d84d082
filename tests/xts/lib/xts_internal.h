/* xts_internal.h: what the driver and the client-side setup share, and
 * nothing a test script needs. */
#ifndef XTS_INTERNAL_H
#define XTS_INTERNAL_H

#include "xts.h"

#define XTS_EXIT_NODISPLAY 77 /* the server could not be reached */
#define XTS_EXIT_NOREPORT 78

bool xts_setup(xts_ctx *t, const char *display, bool any_depth);
void xts_report(int result, const char *detail);

#endif
