/* smooth.h - smoothed normals n_1..n_b (method.md section 3).
 * Each smoothing method is one const struct in its own smooth_*.c file;
 * smooth.c holds the table and the lookup by name. */
#ifndef SMOOTH_H
#define SMOOTH_H

#include <stdbool.h>
#include <stddef.h>

#include "grid.h"

/* An unnormalised normal field m = (-w zx, -w zy, w) over a W x H grid,
 * row-major.  W is NULL where the raster has no nodata: the third
 * component is then 1 everywhere and is neither stored nor blurred. */
struct field {
	float *p, *q, *w;
};


/* The finest field's rows, made on demand (smooth_method.prepare_rows):
 * OPEN gives one thread's maker (NULL when out of memory); ROW fills
 * region row Y of the field, every region column, into P, Q and (with
 * the weight channel, NCH 3) W; of the calls for one row exactly one has
 * OWNER set; CLOSE frees the maker. */
struct field_rows {
	void *(*open)(void *data);
	void (*row)(void *maker, int y, bool owner, float *p, float *q, float *w);
	void (*close)(void *maker);
	void *data;
	int nch;
};

struct smooth_method {
	const char *name;
	const char *summary;
	/* Per-region state for grid G whose scales will be SIGMA[1..B]
	 * (pixels), or NULL with error_set(). */
	void *(*start)(const struct grid *g, const double *sigma, int b);
	/* OUT = BASE blurred by a Gaussian of width SIGMA (pixels), needed
	 * within NEED (the cells the renderer keeps; a method may fill more,
	 * and must fill more where it starts a later scale from OUT).  PREV
	 * is BASE already blurred by SIGMA_PREV (or BASE itself with
	 * SIGMA_PREV = 0), which an incremental method may start from.  DONE
	 * (or NULL): told of OUT's rows as they are finished, when the method
	 * can. */
	int (*scale)(void *state, const struct field *base,
	             const struct field *prev, double sigma_prev, double sigma,
	             const struct rect *need, struct field *out,
	             struct rows_done *done);
	void (*stop)(void *state);
	/* Optional, together.  FREES_BASE: whether, once PREPARE has run on
	 * BASE (before scale 1), scales 2..B read only PREV and the method's
	 * own state, never BASE, given the scales SIGMA[1..B] on a RW x RH
	 * raster and every scale computed in order: the renderer may then
	 * keep n_2, n_3 .. in BASE's storage once band 0 is shaded, and hold
	 * two full-resolution fields instead of three. */
	bool (*frees_base)(const double *sigma, int b, const struct ground *gr);
	int (*prepare)(void *state, const struct field *base);
	/* Optional, together, where FREES_BASE holds and there are coarse
	 * scales: PREPARE (on a fresh state) from the rows ROWS makes, without
	 * the whole finest field.  FINE_REACH: how far
	 * (pixels) around the cells the renderer keeps the full-resolution
	 * scales read the finest field.  After PREPARE_ROWS the fields SCALE
	 * is given and makes (BASE, PREV, OUT) and its NEED lie on the grid
	 * FINE, a part of the region that holds that reach around what is
	 * kept, instead of on the region's. */
	int (*fine_reach)(const void *state);
	int (*prepare_rows)(void *state, const struct field_rows *rows,
	                    const struct grid *fine);
	/* Optional, together: coarse scales, held at a coarser level and
	 * brought to full resolution a row at a time, so that the renderer
	 * shades them without full-resolution fields.  COARSE: whether scale
	 * SIGMA is one on a RW x RH raster.  KEEP: make scale I (1 .. b) of
	 * width SIGMA and keep what its cells within NEED take (from BASE, or
	 * from what PREPARE made).
	 * ROWS_OPEN: one thread's reader of cells [X0, X1) of the kept
	 * scales' rows (NULL when out of memory); ROW: region row Y of kept
	 * scale I into P, Q and (with the weight channel) W, the same floats
	 * as SCALE gives there, cheapest in order of Y; ROWS_CLOSE frees the
	 * reader. */
	bool (*coarse)(double sigma, const struct ground *gr);
	int (*keep)(void *state, const struct field *base, int i, double sigma,
	            const struct rect *need);
	void *(*rows_open)(const void *state, int x0, int x1);
	void (*row)(void *reader, int i, int y, float *p, float *q, float *w);
	/* Optional: ROW of rows Y and Y + 1 at once, into OUT[0] and OUT[1]
	 * (their W NULL without the weight channel), the same floats. */
	void (*row2)(void *reader, int i, int y, const struct field out[2]);
	void (*rows_close)(void *reader);
	/* Relative cost of one scale, for progress. */
	double (*cost)(double sigma);
	/* How scale SIGMA is computed on the raster GR, for --explain. */
	void (*describe)(double sigma, const struct ground *gr, char *buf,
	                 size_t size);
	/* Context (pixels, along x or y, whichever is more) a pixel of the
	 * largest scale depends on: the halo a region needs around what it
	 * keeps. */
	int (*halo)(const double *sigma, int b, const struct ground *gr);
};

extern const struct smooth_method smooth_exact, smooth_pyramid;
extern const struct smooth_method *const smooth_methods[];

const struct smooth_method *smooth_find(const char *name);

/* OUT = BASE blurred by the reference kernel (sampled Gaussian to 4
 * sigma, reflecting at the raster's borders; round on the ground, 3b, on
 * G's ground) on grid G, within NEED (NULL: everywhere); the other
 * methods use it for the scales where it is the cheaper way. */
int smooth_exact_field(const struct field *base, double sigma,
                       const struct grid *g, const struct rect *need,
                       struct field *out, struct rows_done *done);
int smooth_exact_halo(double sigma);
/* The widths along x and y of scale SIGMA at region rows N->y0 .. y1 - 1
 * of G, into SX[y], SY[y] (indexed by region row). */
void smooth_row_widths(const struct grid *g, double sigma, const struct rect *n,
                       double *sx, double *sy);

/* Field storage for a W x H grid, with or without the weight channel. */
int field_alloc(struct field *f, size_t n, int with_weight);
void field_free(struct field *f);

#endif
