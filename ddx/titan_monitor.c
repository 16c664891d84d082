/*
 * The monitor output as Xvfb's -fbdir / -shmem present a screen: an XWD
 * image (header, window name, colormap, pixels) in a file named
 * DIR/Xvfb_screenN or in a System V shared memory segment whose id is
 * printed at start-up, so xwud, `convert xwd:` and scripts written for Xvfb
 * work unchanged. What it holds is the monitor image (§3): the display
 * quadrant after the three RAMDACs, always 24-bit TrueColor in 32-bit
 * pixels, whatever colormaps are installed; titan_video.c refreshes it.
 * In the stereo mode it is the eye -stereo-view names, or both side by
 * side (twice the screen's width, left eye first).
 */
#ifdef HAVE_DIX_CONFIG_H
#include <dix-config.h>
#endif

#include <arpa/inet.h>
#include <errno.h>
#include <fcntl.h>
#include <stdio.h>
#include <string.h>
#include <sys/ipc.h>
#include <sys/mman.h>
#include <sys/shm.h>
#include <unistd.h>

#include <X11/X.h>
#include <X11/XWDFile.h>

#include "os.h"
#include "opaque.h"

#include "titan.h"

#define XWD_NAME_LEN 60 /* as Xvfb: the name field is fixed */
#define XWD_NCOLORS 256

static size_t
xwd_prefix_size(void)
{
	return sz_XWDheader + XWD_NAME_LEN + XWD_NCOLORS * sz_XWDColor;
}

static bool
host_is_lsb_first(void)
{
	const uint32_t one = 1;

	return *(const uint8_t *)&one == 1;
}

/* Values in an XWD file are most significant byte first. */
static void
write_header(titan_monitor *m, int screen, int width, int height)
{
	XWDFileHeader *h = m->base;
	char *name = (char *)m->base + sz_XWDheader;
	uint8_t *cmap = (uint8_t *)name + XWD_NAME_LEN;
	char host[XWD_NAME_LEN];
	CARD32 order = host_is_lsb_first() ? LSBFirst : MSBFirst;

	h->header_size = htonl(sz_XWDheader + XWD_NAME_LEN);
	h->file_version = htonl(XWD_FILE_VERSION);
	h->pixmap_format = htonl(ZPixmap);
	h->pixmap_depth = htonl(TITAN_DEPTH);
	h->pixmap_width = htonl(width);
	h->pixmap_height = htonl(height);
	h->xoffset = 0;
	h->byte_order = htonl(order);
	h->bitmap_unit = htonl(32);
	h->bitmap_bit_order = htonl(order);
	h->bitmap_pad = htonl(32);
	h->bits_per_pixel = htonl(32);
	h->bytes_per_line = htonl(width * 4);
	h->visual_class = htonl(TrueColor);
	h->red_mask = htonl(0xff0000);
	h->green_mask = htonl(0x00ff00);
	h->blue_mask = htonl(0x0000ff);
	h->bits_per_rgb = htonl(8);
	h->colormap_entries = htonl(XWD_NCOLORS);
	h->ncolors = htonl(XWD_NCOLORS);
	h->window_width = htonl(width);
	h->window_height = htonl(height);
	h->window_x = h->window_y = h->window_bdrwidth = 0;

	if (gethostname(host, sizeof(host)) != 0)
		host[0] = '\0';
	host[sizeof(host) - 1] = '\0';
	memset(name, 0, XWD_NAME_LEN);
	snprintf(name, XWD_NAME_LEN, "Xtitan %s:%s.%d", host, display, screen);

	/* The identity ramps of a 24-bit TrueColor image: 12 bytes each. */
	for (int i = 0; i < XWD_NCOLORS; i++) {
		uint8_t *c = cmap + i * sz_XWDColor;
		CARD32 pixel = htonl(i);
		CARD16 v = htons((CARD16)(i * 257));

		memcpy(c, &pixel, 4);
		memcpy(c + 4, &v, 2);
		memcpy(c + 6, &v, 2);
		memcpy(c + 8, &v, 2);
		c[10] = DoRed | DoGreen | DoBlue;
		c[11] = 0;
	}
}

static bool
open_file(titan_monitor *m, const char *dir, int screen)
{
	snprintf(m->path, sizeof(m->path), "%s/Xvfb_screen%d", dir, screen);
	m->fd = open(m->path, O_CREAT | O_RDWR, 0666);
	if (m->fd < 0) {
		ErrorF("Xtitan: -fbdir: cannot create %s: %s\n", m->path,
		       strerror(errno));
		return false;
	}
	if (ftruncate(m->fd, (off_t)m->size) != 0) {
		ErrorF("Xtitan: -fbdir: cannot size %s to %zu bytes: %s\n",
		       m->path, m->size, strerror(errno));
		return false;
	}
	m->base = mmap(NULL, m->size, PROT_READ | PROT_WRITE, MAP_SHARED,
		       m->fd, 0);
	if (m->base == MAP_FAILED) {
		m->base = NULL;
		ErrorF("Xtitan: -fbdir: cannot map %s: %s\n", m->path,
		       strerror(errno));
		return false;
	}
	return true;
}

static bool
open_shm(titan_monitor *m, int screen)
{
	m->shmid = shmget(IPC_PRIVATE, m->size, IPC_CREAT | 0777);
	if (m->shmid < 0) {
		ErrorF("Xtitan: -shmem: shmget of %zu bytes failed: %s\n",
		       m->size, strerror(errno));
		return false;
	}
	m->base = shmat(m->shmid, NULL, 0);
	if (m->base == (void *)-1) {
		m->base = NULL;
		ErrorF("Xtitan: -shmem: shmat failed: %s\n", strerror(errno));
		return false;
	}
	ErrorF("screen %d shmid %d\n", screen, m->shmid); /* as Xvfb */
	return true;
}

bool
titan_monitor_open(titan_monitor *m, enum titan_monitor_kind kind,
		   const char *fbdir, int screen, int width, int height)
{
	bool ok;

	/* both eyes side by side (-stereo -stereo-view both) */
	if (titan_opts.stereo && titan_opts.stereo_view == TITAN_VIEW_BOTH)
		width *= 2;
	m->kind = kind;
	m->fd = m->shmid = -1;
	m->size = xwd_prefix_size() + (size_t)width * height * 4;
	ok = kind == TITAN_MONITOR_FILE ? open_file(m, fbdir, screen)
					: open_shm(m, screen);
	if (!ok) {
		titan_monitor_close(m);
		return false;
	}
	memset(m->base, 0, m->size);
	write_header(m, screen, width, height);
	m->pixels = (uint32_t *)((char *)m->base + xwd_prefix_size());
	return true;
}

void
titan_monitor_close(titan_monitor *m)
{
	if (m->kind == TITAN_MONITOR_FILE) {
		if (m->base)
			munmap(m->base, m->size);
		if (m->fd >= 0) {
			close(m->fd);
			unlink(m->path); /* as Xvfb */
		}
	} else if (m->kind == TITAN_MONITOR_SHM) {
		if (m->base)
			shmdt(m->base);
		/* removed once the last reader detaches */
		if (m->shmid >= 0)
			shmctl(m->shmid, IPC_RMID, NULL);
	}
	m->base = NULL;
	m->pixels = NULL;
	m->fd = m->shmid = -1;
	m->kind = TITAN_MONITOR_NONE;
}
