/* colours.h - the colour maps a command line asks for (CLI side): a
 * NAME or FILE resolved, files read, the tint's percentages set from the
 * DEM's range. */
#ifndef COLOURS_H
#define COLOURS_H

#include <stdbool.h>

#include "colormap.h"
#include "colormap2d.h"
#include "dem.h"
#include "opt.h"

struct colours {
	struct colormap *map;       /* --colormap, or NULL */
	struct colormap2d *map2d;   /* --colormap2d, or NULL */
	struct colormap *tint;      /* --tint, or NULL */
};

/* The maps of the options, the tint's "%" entries taken of D's range
 * (its whole band). */
int colours_load(const struct options *o, struct dem *d, struct colours *c);
/* Whether the tint has "%" entries, which need the heights' range. */
bool colours_need_range(const struct options *o);
/* The same maps, the tint's "%" entries of RANGE (lowest, highest; NULL
 * when colours_need_range() says no). */
int colours_load_range(const struct options *o, const double range[2],
                       struct colours *c);
void colours_free(struct colours *c);

#endif
