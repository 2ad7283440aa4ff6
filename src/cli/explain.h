/* explain.h - the plan printed by --explain (CLI side). */
#ifndef EXPLAIN_H
#define EXPLAIN_H

#include "compose.h"
#include "dem.h"
#include "opt.h"
#include "render.h"
#include "spacing.h"

void explain_print(const struct options *o, const struct dem *d,
                   const struct spacing *sp, const struct render_job *job,
                   bool scales_from_size, const struct compose *k,
                   const struct output_band *bands, int nbands);

/* One zoom of a pyramid, as --explain shows it. */
struct explain_zoom {
	int z;
	double res, gain;          /* metres per pixel, the z factor's gain */
	long long wx0, wy0, wx1, wy1;   /* the tiles rendered */
	int w, h;                  /* DEM(z), pixels */
	int b;
	struct tiles plan;         /* the render's tiling */
	long long blocks;          /* its jobs */
};

struct explain_pyramid {
	int tile_size;
	const char *format;        /* "png" or "webp" */
	bool mbtiles;              /* else an XYZ folder */
	double west, south, east, north, lat_c, ground;
	int zn, zmin, zmax;
	double e;                  /* --zoom-exaggeration */
	int block_side;            /* tiles */
	bool block;                /* --block */
	double strips;             /* bytes of DEM(z)'s reading */
	const struct explain_zoom *zooms;
	int nzooms;
};

/* The pyramid's plan, with the render of its deepest zoom (SP, JOB, K,
 * BANDS; JOB may be NULL). */
void explain_pyramid(const struct options *o, const struct dem *d,
                     const struct explain_pyramid *p,
                     const struct spacing *sp, const struct render_job *job,
                     bool scales_from_size, const struct compose *k,
                     const struct output_band *bands, int nbands);

#endif
