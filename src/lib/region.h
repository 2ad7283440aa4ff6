/* region.h - one region being rendered: a tile's core and its halo, its
 * heights read from the job with a one-cell border, and the slopes and
 * finest normals of its rows (Horn's or Zevenbergen and Thorne's, with
 * gdaldem's edge rule at the raster's edges). */
#ifndef REGION_H
#define REGION_H

#include <stdbool.h>
#include <stddef.h>

#include "render.h"

struct prefetch;

/* One region being rendered. */
struct region {
	const struct render_job *job;
	struct grid g;
	int holes;
	float *hz;             /* heights with a 1-cell border: (w+2) x (h+2) */
	double steepest;       /* the largest |slope| seen, over all tiles */
	/* A multiscale region's heights are done with once its finest field
	 * is made: then NEXT (when set) starts reading the next region at
	 * (NEXT_X0, NEXT_Y0) into HZ, while this one is smoothed and shaded. */
	struct prefetch *next;
	int next_x0, next_y0;
};

/* Scratch of one thread computing slopes: 3 padded rows, one row out
 * (and the mean curvature per cell, for a method that uses it). */
struct slopes {
	float *rows;
	float *up, *mid, *down;    /* the three padded rows of ROWS */
	int last;                  /* the region row they are for, or -2 */
	double *zx, *zy, *hl;
	bool curved;               /* HL also when the job's method has none */
};

/* Scratch for rows W cells wide: 0, or -1 (with error_set()). */
int region_slopes_open(struct slopes *s, int w);
void region_slopes_close(struct slopes *s);

/* A region of tiling T; with HEIGHTS, its own heights buffer (else it
 * reads into one it is given).  0 or -1. */
int region_open(struct region *r, const struct render_job *job,
                const struct tiles *t, int holes, bool heights);
void region_close(struct region *r);

/* Padded rows FROM .. TO - 1 (0 .. h + 2) of the region's heights, or all
 * of them: 0 or -1 (the reader's error). */
int region_read_rows(struct region *r, int from, int to);
int region_read(struct region *r);

/* The heights of the core's rows into DST (rows BSTRIDE apart), NaN at
 * nodata. */
void region_copy_heights(const struct region *r, int cx, int cy, int cw,
                         int ch, float *dst, size_t bstride);

/* The slopes of region row Y into s->zx, s->zy (NaN at nodata). */
void region_slopes_row(const struct region *r, struct slopes *s, int y);

/* Region row Y of the finest field into P, Q (and WT, with holes); the
 * row's steepest slope when COUNT, else 0. */
double region_field_row(const struct region *r, struct slopes *s, int y,
                        bool count, float *p, float *q, float *wt);

#endif
