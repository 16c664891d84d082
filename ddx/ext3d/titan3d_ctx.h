/*
 * TITAN-3D contexts inside the server: a context draws into one window
 * and owns the board quadrants it asked for (§3.2: z, buildup, tables,
 * texture). Shared by the context, submission and query handlers.
 */
#ifndef TITAN3D_CTX_H
#define TITAN3D_CTX_H

#include "dixstruct.h"
#include "windowstr.h"

#include "titan3dproto.h"
#include "titan3d_reloc.h"
#include "../titan.h"

/* A table the context loaded, kept to reload it (titan3d_tables.c). */
typedef struct t3d_table {
	bool loaded;
	uint32_t quad;
	int x, y;
	uint8_t *data; /* its entries, host order */
	size_t bytes;
} t3d_table;

typedef struct t3d_context {
	XID id;
	WindowPtr win;
	titan_screen *ts;
	int quad[TITAN3D_BUFFER_COUNT]; /* WINDOW: the screen's rgba; -1: none */
	uint32_t buffers;               /* TITAN3D_BUFFER_BIT()s owned */
	t3d_regs regs;
	uint32_t last_fence;
	uint64_t stat[TITAN3D_CTX_STAT_COUNT];
	uint32_t last_error_offset;
	char last_error[192];
	bool has_tables;
	t3d_table table[TB_TABLE_KIND_COUNT][TB_TABLE_SLOTS_MAX];
	struct t3d_context *next; /* the screen's contexts */
} t3d_context;

extern RESTYPE t3d_context_type;
extern int t3d_error_base;

/* Sets up the resource type and the window hook; false on failure. */
Bool t3d_contexts_init(void);

/* The context named by id, or an error code (BadContext) with
 * client->errorValue set. */
int t3d_context_lookup(ClientPtr client, XID id, t3d_context **out);

/* Runs a client's buffer (host-order words, data as the client sent it)
 * for ctx: checked, relocated, submitted. DMA_READ results are written
 * back into readback (ndata bytes) when it is not NULL. Returns Success
 * or an X error (BadPacket with the packet's byte offset). */
int t3d_submit(ClientPtr client, t3d_context *ctx, const uint32_t *cmd,
	       size_t ncmd, const void *data, size_t ndata, void *readback,
	       bool shm);

/* titan3d_tables.c: the board's table directory across contexts. Reloads
 * ctx's tables when another context's are in the directory; records the
 * TABLE_LOAD packets among the first nrun of out; frees them. */
bool t3d_tables_restore(t3d_context *ctx);
void t3d_tables_record(t3d_context *ctx, const tb_cmdbuf *out, uint32_t nrun);
void t3d_tables_free(t3d_context *ctx);

/* titan3d_pseudo.c: a window's 12-bit pseudo-colour table (§4.2), -1
 * when off (the default); forgotten when the window is destroyed. */
int t3d_window_pseudo(WindowPtr win);
void t3d_window_pseudo_forget(WindowPtr win);

int ProcTitan3DCreateContext(ClientPtr client);
int ProcTitan3DDestroyContext(ClientPtr client);
int ProcTitan3DSubmit(ClientPtr client);
int ProcTitan3DSubmitShm(ClientPtr client);
int ProcTitan3DQueryFence(ClientPtr client);
int ProcTitan3DReadPixels(ClientPtr client);
int ProcTitan3DGetContextStatistics(ClientPtr client);
int ProcTitan3DPseudoColorWindow(ClientPtr client);

#endif
