/* tileblocks.h - a pyramid's jobs: each zoom's tiles cut into blocks on
 * the global tile grid, so that machines that share nothing can each
 * render some and the parts be joined (mbtiles_merge).
 *
 * Block (i, j) of zoom z holds the tiles [i S, (i + 1) S) x [j S,
 * (j + 1) S), S = TILEBLOCKS_PIXELS / T tiles of T pixels (16 tiles of
 * 256, 8 of 512), clipped to the zoom's tile range: the same DEM and tile
 * size give the same blocks whatever the zooms asked for.  A block costs
 * about the time of a TILEBLOCKS_PIXELS^2 render, and its halo is
 * computed twice where it meets another block. */
#ifndef TILEBLOCKS_H
#define TILEBLOCKS_H

#include <stdbool.h>
#include <stdint.h>

#include "webmerc.h"

#define TILEBLOCKS_PIXELS 4096

/* S: the side of a block in tiles of TILE_SIZE pixels. */
int tileblocks_side(int tile_size);

/* The number of blocks of range R, blocks of SIDE tiles. */
int64_t tileblocks_count(const struct webmerc_range *r, int side);

/* Block K (0 .. tileblocks_count() - 1, in the order y, then x) of R. */
void tileblocks_get(const struct webmerc_range *r, int side, int64_t k,
                    struct webmerc_range *b);

/* The tiles of R inside B (both of one zoom) into OUT: false when they
 * do not meet or the zooms differ. */
bool tileblocks_clip(const struct webmerc_range *r,
                     const struct webmerc_range *b, struct webmerc_range *out);

#endif
