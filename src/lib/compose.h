/* compose.h - from the render's planes to the output's bands: the shading
 * through a 1D or 2D colour map, a hypsometric tint blended with it, an
 * alpha band, and the planes passed through as they are (--layers).
 * Pure: no I/O; the maps are read by the caller. */
#ifndef COMPOSE_H
#define COMPOSE_H

#include <stdbool.h>
#include <stddef.h>

#include "colormap.h"
#include "colormap2d.h"
#include "output.h"

enum compose_blend {
	COMPOSE_MULTIPLY,   /* tint x shade */
	COMPOSE_SOFT,       /* W3C soft light: the tint lit by the shade, flat
	                     * (0.5) leaves the tint as it is */
};

struct compose {
	const struct colormap *map;      /* by c; NULL: c as grey */
	const struct colormap2d *map2d;  /* by (c, c'); NULL: none */
	const struct colormap *tint;     /* by height; NULL: none */
	enum compose_blend blend;
	bool alpha;
	/* The grey band in RVT's 8-bit encoding (OUTPUT_SHADE_RVT), for
	 * --preset vat. */
	bool rvt_byte;
	/* The render's planes: c is plane 0; c' (with MAP2D), the heights
	 * (with TINT) and the EXTRA planes passed through are at these. */
	int plane_c2, plane_z, plane_extra, extra;
};

/* Whether the colour part is RGB (else one grey band). */
bool compose_is_rgb(const struct compose *k);
/* The output bands: grey or R, G, B, then alpha, then the extra planes;
 * NAMES[i] names extra plane i.  BANDS has room for compose_bands(). */
int compose_bands(const struct compose *k);
void compose_describe(const struct compose *k, const char *const *names,
                      struct output_band *bands);
/* Whether the output's bands are the render's planes unchanged (grey
 * shading, no alpha): then compose_block() need not run. */
bool compose_is_identity(const struct compose *k);

/* A W x H block: render plane P at IN + P * IN_PLANE, rows IN_STRIDE
 * apart; output band B to OUT + B * W * H, rows W apart. */
void compose_block(const struct compose *k, const float *in, size_t in_stride,
                   size_t in_plane, int w, int h, float *out);

/* The blends of one component, tint T and shade S in [0, 1]. */
float compose_blend_value(enum compose_blend blend, float t, float s);

#endif
