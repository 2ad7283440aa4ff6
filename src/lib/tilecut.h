/* tilecut.h - a zoom's render cut into web map tiles (method.md section
 * 13): the composed blocks of a window of DEM(z) whose edges are tile
 * edges, taken in as the render delivers them (left to right within a
 * band of blocks, bands top to bottom, blocks anywhere), kept as 8-bit
 * pixels until a row of tiles is whole, then cut into tiles of T x T
 * pixels, encoded on several threads and put out in the order y, then x:
 * the order that makes an MBTiles file the same bytes whatever the
 * render's blocks.  Tiles with no valid pixel are not put out.
 *
 * Memory: the window's width times at most the rows of a band of blocks
 * and one row of tiles, of 8-bit pixels, and the encoded tiles of the
 * rows of tiles a band completes. */
#ifndef TILECUT_H
#define TILECUT_H

#include <stddef.h>
#include <stdint.h>

#include "tileimage.h"
#include "tileout.h"

struct tilecut_spec {
	struct tileout *out;            /* where the tiles go (not owned) */
	enum tileimage_format format;
	int z, tile_size;
	int64_t tx0, ty0;               /* the window's first tile (XYZ) */
	int ntx, nty;                   /* its tiles across and down */
	/* The composed bands: COLOURS of them (1: grey shading, 3: R, G, B;
	 * NaN at nodata), then the alpha (0 .. 1). */
	int colours;
	int threads;                    /* encoders; 1 or less: one */
};

struct tilecut;

/* NULL with a message (bad spec, out of memory). */
struct tilecut *tilecut_new(const struct tilecut_spec *s);
void tilecut_free(struct tilecut *t);

/* The W x H block at (X, Y) of the window: band B at C + B * PLANE, rows
 * STRIDE floats apart.  Tiles whole once it is in are put out.  -1 with
 * a message on a write or encoding error, or a block out of order. */
int tilecut_block(struct tilecut *t, int x, int y, int w, int h,
                  const float *c, size_t stride, size_t plane);

/* 0 once every row of tiles is out, else -1 with a message. */
int tilecut_finish(const struct tilecut *t);

/* Tiles put out so far, and those left out as empty ground. */
long tilecut_written(const struct tilecut *t);
long tilecut_empty(const struct tilecut *t);

/* The 8-bit pixels of a W x H composed block (as tilecut_block's, COLOURS
 * 1 or 3) interleaved at PX, rows PX_STRIDE bytes apart, COLOURS + 1
 * components a pixel: grey as the shading of a Byte output, 1 +
 * round(254 c) (method.md section 6), colour components round(255 v),
 * alpha round(255 a); every component 0 at nodata (transparent). */
void tilecut_pixels(int colours, const float *c, size_t stride, size_t plane,
                    int w, int h, unsigned char *px, size_t px_stride);

#endif
