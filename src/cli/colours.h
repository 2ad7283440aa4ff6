/* colours.h - the colour maps a command line asks for (CLI side): a
 * NAME or FILE resolved, files read, the tint's percentages set from the
 * DEM's range. */
#ifndef COLOURS_H
#define COLOURS_H

#include "colormap.h"
#include "colormap2d.h"
#include "dem.h"
#include "opt.h"

struct colours {
	struct colormap *map;       /* --colormap, or NULL */
	struct colormap2d *map2d;   /* --colormap2d, or NULL */
	struct colormap *tint;      /* --tint, or NULL */
};

int colours_load(const struct options *o, struct dem *d, struct colours *c);
void colours_free(struct colours *c);

#endif
