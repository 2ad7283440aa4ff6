/* grid.h - where a region lies in its raster, the ground under it, and
 * the edge rule every blur and search shares: the geometry the
 * smoothing (smooth.h), the blurs (gauss.h) and the renderer agree on. */
#ifndef GRID_H
#define GRID_H

#include <stdbool.h>

/* Where a field lies: a W x H region held in memory, at (X0, Y0) of a
 * RASTER_W x RASTER_H raster.  Blurs reflect at the raster's edges (the
 * reference's border rule) and clamp at the region's other edges, which
 * the renderer keeps farther from the pixels it keeps than any kernel
 * reaches (the halo).  Pyramid levels are anchored to the raster, so a
 * region gives bit for bit the pixels of the whole raster there. */
struct grid {
	int w, h, x0, y0, raster_w, raster_h;
	const struct ground *gr;   /* NULL: square on the ground */
};

/* The ground under the scales (method.md 3b): scale SIGMA (pixels of the
 * raster's reference spacing, the finer direction of its centre row) is
 * SIGMA * FX[R] pixels along x and SIGMA * FY[R] along y at raster row R
 * of a RW x RH raster.  FX and FY are NULL where both are 1 on every row
 * (square pixels: section 3, computed as it always was). */
struct ground {
	int rw, rh;
	const double *fx, *fy;
	bool uniform;            /* the same FX, FY on every row */
	double fmin, fmax;       /* the least and largest of all FX, FY */
};

/* A RW x RH raster's ground from per-row factors FX, FY (NULL: square);
 * they must outlive it. */
void ground_init(struct ground *gr, int rw, int rh, const double *fx,
                 const double *fy);
/* Whether the ground is square (every factor 1). */
static inline bool ground_square(const struct ground *gr)
{
	return !gr || !gr->fx;
}
/* The factors at raster row R (clamped into the raster). */
double ground_fx(const struct ground *gr, long r);
double ground_fy(const struct ground *gr, long r);

/* A rectangle of a region, [x0, x1) x [y0, y1). */
struct rect {
	int x0, y0, x1, y1;
};

/* R grown by E cells on every side, within [0, W) x [0, H). */
struct rect rect_grow(struct rect r, int e, int w, int h);

/* Region index I along an axis (region at X0, N long, raster NR long)
 * of the value a blur reads: reflected at the raster's edges, then
 * clamped into the region. */
int grid_index(int i, int x0, int n, int nr);

/* Rows of a scale being made, as they are done (smooth_method.scale):
 * FN(DATA, Y0, Y1) once rows [Y0, Y1) of every channel of OUT are
 * final, from the thread that made them, each row once; CALLED is set
 * when a method did so (else the caller takes the rows when SCALE
 * returns). */
struct rows_done {
	void (*fn)(void *data, int y0, int y1);
	void *data;
	bool called;
};

/* Index I reflected half-sample symmetrically into 0..N-1
 * (... c b a | a b c ...), repeatedly when the kernel is wider than N. */
static inline int grid_reflect(int i, int n)
{
	int period = 2 * n;
	int m = i % period;
	if (m < 0)
		m += period;
	return m < n ? m : period - 1 - m;
}

#endif
