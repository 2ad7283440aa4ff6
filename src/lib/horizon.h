/* horizon.h - the horizon search of method.md section 10: sky-view
 * factor, openness and negative openness, one output row at a time.
 *
 * For each of n directions the search walks out from a cell along a
 * fixed list of pixel offsets (a, b) (the samples of that direction) and
 * keeps the steepest elevation t = (h_sample - h) / d; a row's offsets
 * depend only on its spacing, so they are made once per spacing
 * (horizon_offsets_make) and every cell of the row uses them: for one
 * offset the samples of a whole row of cells are one contiguous segment
 * of the source row, and the search is vectorised along it.
 *
 * The kernel reads a padded block: the caller gives, around the output
 * row, the heights of the raster and, outside the raster, the heights
 * mirrored about its edge cells (numpy's reflect, ... c b | a b c ...,
 * repeated on rasters narrower than the search):
 * horizon_reflect_edges() fills that border in place.  NaN is nodata:
 * a nodata sample is skipped, a nodata cell is NaN in the output.
 *
 * Spacing: dx, dy are the ground size of a row's pixels and ref the
 * reference spacing, the finer direction of the raster's centre row; the
 * radius and the steps count in pixels of ref and are turned into pixel
 * offsets with each row's own dx, dy (round on the ground).  On square
 * pixels dx = dy = ref and the offsets are RVT_py's exactly. */
#ifndef HORIZON_H
#define HORIZON_H

#include <stddef.h>

enum horizon_quantity {
	HORIZON_SVF,                 /* sky-view factor, 0..1 */
	HORIZON_OPENNESS,            /* positive openness, degrees */
	HORIZON_OPENNESS_NEGATIVE,   /* openness of -h, degrees */
};

struct horizon_params {
	double radius;    /* R, pixels of the reference spacing, >= 1 */
	int directions;   /* n, 1 .. HORIZON_MAX_DIRECTIONS */
	int noise;        /* noise removal 0..3 */
};

#define HORIZON_MAX_DIRECTIONS 360
#define HORIZON_MAX_RADIUS 10000.0
/* The farthest a search may reach, in pixels along x or y. */
#define HORIZON_MAX_REACH 20000

/* Whether P is in range (else -1 with error_set()). */
int horizon_check(const struct horizon_params *p);

/* The search's first radius: max(round_half_even(R * {0, 10, 20,
 * 40}[noise] / 100), 1). */
double horizon_rmin(const struct horizon_params *p);

/* The samples of one row spacing.  Direction k's samples are
 * [start[k], start[k + 1]): sample j of cell (i, c) is the cell
 * (i - a[j], c - b[j]), at ground distance d[j] (metres), ordered by d;
 * inv_d[j] = 1 / d[j] as a float.  REACH_X, REACH_Y: the largest |b|,
 * |a|. */
struct horizon_offsets {
	int n;
	int *start;       /* n + 1 */
	int *a, *b;
	double *d;
	float *inv_d;
	int reach_x, reach_y;
	double ref, dx, dy;   /* the spacing they were made for */
};

/* The offsets of P for pixels DX x DY (metres) with reference spacing REF
 * (method.md 10): for direction k, theta = 2 pi k / n counter-clockwise
 * from north, and r = rmin, rmin + 1/3, ... up to R,
 *     a = rint(r cos theta * REF / DY),  b = rint(r sin theta * REF / DX),
 * duplicates and (0, 0) removed, d = sqrt((a DY)^2 + (b DX)^2).  0, or
 * -1 with error_set() (also where R REF / DX or R REF / DY exceeds
 * HORIZON_MAX_REACH: pixels far narrower than the reference, as at a
 * pole, are the caller's to cap).  Free with horizon_offsets_free(). */
int horizon_offsets_make(const struct horizon_params *p, double ref,
                         double dx, double dy, struct horizon_offsets *o);
void horizon_offsets_free(struct horizon_offsets *o);

/* The reach of the offsets horizon_offsets_make() would make for P, REF,
 * DX, DY, without making them: the largest |b| and |a| into *RX, *RY (the
 * last step's, since rounding is monotonic), in O(n).  0, or -1 with
 * error_set() where horizon_offsets_make() fails on the parameters. */
int horizon_reach(const struct horizon_params *p, double ref, double dx,
                  double dy, int *rx, int *ry);

/* The halo P needs on a raster of ROWS rows spaced DX[r] x DY[r] (both
 * NULL: square pixels of size REF): the largest reach of any row's
 * offsets, x or y, in pixels (R itself on square pixels with an integer
 * R).  -1 with error_set() on bad parameters. */
int horizon_halo(const struct horizon_params *p, double ref, const double *dx,
                 const double *dy, int rows);

/* Where the quantities go, each W floats for a row (W x H for a raster),
 * NaN at nodata; NULL: not computed.  One search gives svf and openness
 * (the steepest sample of each direction), and negative openness from
 * the same samples (the least steep). */
struct horizon_out {
	float *svf, *openness, *openness_negative;
};

/* The slot of quantity Q in *OUT. */
static inline float **horizon_out_slot(struct horizon_out *out,
                                       enum horizon_quantity q)
{
	return q == HORIZON_SVF ? &out->svf :
	       q == HORIZON_OPENNESS ? &out->openness : &out->openness_negative;
}

/* The quantities OUT asks for, of W cells of one row.  C points at the
 * row's first cell in a padded block whose rows are STRIDE floats apart:
 * every C[-a STRIDE - b + x] for x in [0, W) and (a, b) in O must be
 * readable and hold the height there (raster or
 * mirrored, NaN at nodata): rows -O->reach_y .. +O->reach_y around the
 * row, columns -O->reach_x .. W - 1 + O->reach_x.  The result of a cell
 * depends on its own samples only, never on W or on which thread runs
 * which row. */
void horizon_row(const struct horizon_offsets *o, const float *c,
                 ptrdiff_t stride, int w, const struct horizon_out *out);

/* Fills the cells of a block that lie outside the raster with the
 * heights mirrored about its edges (numpy's reflect).  The block is BW x
 * BH cells, rows STRIDE apart, its cell (0, 0) raster cell (BX0, BY0)
 * (negative or beyond the raster where the block pads it) of an RW x RH
 * raster; its cells inside the raster are read already.  The mirror of
 * a cell must be in the block, which holds when the block reaches as far
 * into the raster from an edge as it reaches out of it (or the whole
 * raster along that axis); a mirror outside the block takes the nearest
 * block cell instead. */
void horizon_reflect_edges(float *block, ptrdiff_t stride, int bx0, int by0,
                           int bw, int bh, int rw, int rh);

/* numpy's reflect: I mirrored into 0 .. N-1 without repeating the edge
 * cells, repeatedly (period 2 (N - 1); N = 1 gives 0). */
int horizon_reflect(int i, int n);

/* The quantities OUT asks for (W x H each) of a whole W x H raster Z
 * (row-major, NaN = nodata), with THREADS threads (OpenMP over rows; 0: OpenMP's default):
 * pads a copy by reflection, makes the offsets of each row spacing (DX,
 * DY per row, or both NULL for square pixels of size REF) and runs
 * horizon_row() on every row.  0, or -1 with error_set(). */
int horizon_raster(const struct horizon_params *p, const float *z, int w,
                   int h, double ref, const double *dx, const double *dy,
                   int threads, const struct horizon_out *out);

/* The elementary functions of the kernel, in float and branch-free (they
 * vectorise): atan within 2e-7 of the true value over all floats, and
 * sin(atan(t)) for t >= 0 as t / sqrt(1 + t^2). */
float horizon_atanf(float t);
float horizon_sin_atanf(float t);

#endif
