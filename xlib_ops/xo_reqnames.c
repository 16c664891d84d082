/*
 * Names of X request types for the per-request counts (xo_reqstats.c):
 * core requests by major opcode as the protocol names them, extension
 * requests as "EXTENSION:Request" (the X registry's form) for the
 * extensions whose requests draw (RENDER, MIT-SHM, DOUBLE-BUFFER), and
 * "EXTENSION:minor N" for the others.
 */
#include "xo_priv.h"

#include <stdio.h>
#include <string.h>

#include <X11/Xproto.h>
#include <X11/extensions/render.h>
#include <X11/extensions/shmproto.h>
#include <X11/extensions/dbeproto.h>

#include "extnsionst.h"

static const char *const core_names[128] = {
	[0] = "(server, no request)",
	[X_CreateWindow] = "CreateWindow",
	[X_ChangeWindowAttributes] = "ChangeWindowAttributes",
	[X_GetWindowAttributes] = "GetWindowAttributes",
	[X_DestroyWindow] = "DestroyWindow",
	[X_DestroySubwindows] = "DestroySubwindows",
	[X_ChangeSaveSet] = "ChangeSaveSet",
	[X_ReparentWindow] = "ReparentWindow",
	[X_MapWindow] = "MapWindow",
	[X_MapSubwindows] = "MapSubwindows",
	[X_UnmapWindow] = "UnmapWindow",
	[X_UnmapSubwindows] = "UnmapSubwindows",
	[X_ConfigureWindow] = "ConfigureWindow",
	[X_CirculateWindow] = "CirculateWindow",
	[X_KillClient] = "KillClient",
	[X_ForceScreenSaver] = "ForceScreenSaver",
	[X_FreePixmap] = "FreePixmap",
	[X_ClearArea] = "ClearArea",
	[X_CopyArea] = "CopyArea",
	[X_CopyPlane] = "CopyPlane",
	[X_PolyPoint] = "PolyPoint",
	[X_PolyLine] = "PolyLine",
	[X_PolySegment] = "PolySegment",
	[X_PolyRectangle] = "PolyRectangle",
	[X_PolyArc] = "PolyArc",
	[X_FillPoly] = "FillPoly",
	[X_PolyFillRectangle] = "PolyFillRectangle",
	[X_PolyFillArc] = "PolyFillArc",
	[X_PutImage] = "PutImage",
	[X_GetImage] = "GetImage",
	[X_PolyText8] = "PolyText8",
	[X_PolyText16] = "PolyText16",
	[X_ImageText8] = "ImageText8",
	[X_ImageText16] = "ImageText16",
	[X_CreateCursor] = "CreateCursor",
	[X_CreateGlyphCursor] = "CreateGlyphCursor",
	[X_FreeCursor] = "FreeCursor",
	[X_RecolorCursor] = "RecolorCursor",
	[X_WarpPointer] = "WarpPointer",
	[X_SetScreenSaver] = "SetScreenSaver",
};

static const char *const render_names[] = {
	[X_RenderCreatePicture] = "CreatePicture",
	[X_RenderChangePicture] = "ChangePicture",
	[X_RenderFreePicture] = "FreePicture",
	[X_RenderComposite] = "Composite",
	[X_RenderTrapezoids] = "Trapezoids",
	[X_RenderTriangles] = "Triangles",
	[X_RenderTriStrip] = "TriStrip",
	[X_RenderTriFan] = "TriFan",
	[X_RenderAddGlyphs] = "AddGlyphs",
	[X_RenderCompositeGlyphs8] = "CompositeGlyphs8",
	[X_RenderCompositeGlyphs16] = "CompositeGlyphs16",
	[X_RenderCompositeGlyphs32] = "CompositeGlyphs32",
	[X_RenderFillRectangles] = "FillRectangles",
	[X_RenderCreateCursor] = "CreateCursor",
	[X_RenderCreateAnimCursor] = "CreateAnimCursor",
	[X_RenderAddTraps] = "AddTraps",
};

static const char *const shm_names[] = {
	[X_ShmPutImage] = "ShmPutImage",
	[X_ShmGetImage] = "ShmGetImage",
	[X_ShmCreatePixmap] = "ShmCreatePixmap",
};

static const char *const dbe_names[] = {
	[X_DbeSwapBuffers] = "SwapBuffers",
};

#define NAMES(ext, table) { ext, table, sizeof(table) / sizeof(table[0]) }
static const struct {
	const char *ext;
	const char *const *names;
	unsigned n;
} ext_tables[] = {
	NAMES("RENDER", render_names),
	NAMES("MIT-SHM", shm_names),
	NAMES("DOUBLE-BUFFER", dbe_names),
};

void xo_request_name(int major, int minor, char *buf, size_t len)
{
	const ExtensionEntry *ext;

	if (major < 128) {
		if (core_names[major])
			snprintf(buf, len, "%s", core_names[major]);
		else
			snprintf(buf, len, "core request %d", major);
		return;
	}
	ext = GetExtensionEntry(major);
	if (!ext) {
		snprintf(buf, len, "extension %d:minor %d", major, minor);
		return;
	}
	for (unsigned k = 0; k < sizeof(ext_tables) / sizeof(ext_tables[0]);
	     k++)
		if (strcmp(ext->name, ext_tables[k].ext) == 0 && minor >= 0 &&
		    (unsigned)minor < ext_tables[k].n &&
		    ext_tables[k].names[minor]) {
			snprintf(buf, len, "%s:%s", ext->name,
				 ext_tables[k].names[minor]);
			return;
		}
	snprintf(buf, len, "%s:minor %d", ext->name, minor);
}
