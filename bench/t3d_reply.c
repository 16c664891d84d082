/*
 * A TITAN-3D reply and its body of counters (bench/t3d_reply.h).
 */
#include <stdlib.h>

#include "t3d_reply.h"

uint32_t *t3d_reply_read(Display *dpy, xReply *rep)
{
	uint32_t *buf = NULL;

	if (_XReply(dpy, rep, 0, xFalse)) {
		size_t words = rep->generic.length;
		buf = malloc(words * 4 + 4);
		if (buf)
			_XRead(dpy, (char *)buf, (long)(words * 4));
		else
			_XEatDataWords(dpy, rep->generic.length);
	}
	UnlockDisplay(dpy);
	SyncHandle();
	return buf;
}
