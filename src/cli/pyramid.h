/* pyramid.h - web map tile pyramids (CLI side; method.md section 13):
 * --tiles renders every zoom from DEM(z), the DEM averaged onto the
 * zoom's Web Mercator grid, and cuts it into tiles; --list-blocks prints
 * the pyramid as jobs, --block renders one, --merge joins the parts. */
#ifndef PYRAMID_H
#define PYRAMID_H

#include "dem.h"
#include "opt.h"

/* The pyramid of D for the options: --tiles (the tiles, or with --block
 * one job's), --list-blocks or --explain.  Progress on stderr through
 * *TICKS (msg_progress()).  0, or -1 with error_set(). */
int pyramid_run(const struct options *o, struct dem *d, int *ticks);

/* --merge OUT PARTS...: the exit status (messages printed). */
int pyramid_merge(const struct options *o);

#endif
