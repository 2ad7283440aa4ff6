/* normals.h - finest slopes by Horn's 3x3 gradient (method.md section 2)
 * or by Zevenbergen and Thorne's 4-neighbour one (gdaldem -alg
 * ZevenbergenThorne). */
#ifndef NORMALS_H
#define NORMALS_H

#include <stdbool.h>

/* The edge and nodata policy, in one place.  A padded row holds W+2
 * values: column -1, the W cells, column W.  Missing columns are
 * extrapolated linearly (2a - b; a itself with one column), missing rows
 * likewise with normals_extrapolate_row().  NaN is "no value"; arithmetic
 * keeps an extrapolation from a nodata cell NaN, and normals_row() then
 * gives that neighbour the centre value. */
void normals_pad_row(const float *row, int w, float *padded);
/* The same on a padded row whose columns -1 and W hold real neighbours
 * (a region inside the raster): only the edges that are raster edges
 * (LEFT, RIGHT) are extrapolated; ONE_COLUMN says the raster is a single
 * column wide. */
void normals_fill_edges(float *padded, int w, bool left, bool right,
                        bool one_column);
void normals_extrapolate_row(const float *edge, const float *inner, int w,
                             float *padded);

/* Slopes steeper than 1e15 (vertical for every purpose) brought down to
 * 1e15 in the same direction, an infinite one taken as the direction of
 * its sign, for the W cells of ZX, ZY (NaN stays NaN): squares and sums of
 * slopes then never overflow, whatever the heights and -z. */
#define NORMALS_STEEPEST 1e15
void normals_bound_slopes(double *zx, double *zy, int w);

/* The finest field's row m_0 = (-w zx, -w zy, w) from the W slopes ZX,
 * ZY (after normals_bound_slopes; NaN at nodata): P = -zx and Q = -zy as
 * floats of at most 1e15 in magnitude, 0 at nodata, and the weight WT (1,
 * or 0 at nodata) unless WT is NULL.  Returns the largest |zx| or |zy| of
 * the row's cells with data when COUNT, else 0. */
double normals_field_row(const double *zx, const double *zy, int w,
                         bool count, float *p, float *q, float *wt);

/* normals_row() (Horn), normals_bound_slopes() and normals_field_row()
 * of one row in one pass, the same floats into P, Q, WT and *STEEPEST,
 * where that is the same: false when a cell's slope is NaN (a nodata
 * cell or neighbour) or steeper than NORMALS_STEEPEST, and the row is
 * then to be made the general way (what was written is overwritten). */
bool normals_horn_field_row(const float *up, const float *mid,
                            const float *down, int w, bool top, bool bottom,
                            bool left, bool right, double inv8dx,
                            double inv8dy, bool count, float *p, float *q,
                            float *wt, double *steepest);

/* normals_row() and normals_bound_slopes() of one row in one pass, the
 * same doubles into ZX, ZY where that is the same: false when a cell's
 * slope is NaN (a nodata cell or neighbour) or steeper than
 * NORMALS_STEEPEST, and the row is then to be made the general way (what
 * was written is overwritten). */
bool normals_horn_row(const float *up, const float *mid, const float *down,
                      int w, bool top, bool bottom, bool left, bool right,
                      double inv8dx, double inv8dy, double *zx, double *zy);

/* Horn's slopes of one row from three padded rows (UP is north).  TOP and
 * BOTTOM say that UP or DOWN is an extrapolated row, LEFT and RIGHT that
 * the row's first or last cell is on the raster's edge; at the four
 * corners of the raster the missing column then repeats the centre
 * column, as gdaldem -compute_edges does.  ZX is the slope toward east and ZY toward
 * north, already multiplied by the z factor through the inverse spacings
 * INV8DX = z / (8 dx) and INV8DY = z / (8 dy).  A NaN centre gives
 * NaN slopes. */
void normals_row(const float *up, const float *mid, const float *down,
                 int w, bool top, bool bottom, bool left, bool right,
                 double inv8dx, double inv8dy, double *zx, double *zy);

/* Zevenbergen and Thorne's slopes of one row, as gdaldem -alg
 * ZevenbergenThorne computes them: the same padded rows, edge, corner and
 * nodata rules and arguments as normals_row(), except that the inverse
 * spacings are INV2DX = z / (2 dx) and INV2DY = z / (2 dy).  Of the
 * window only b, d, f and h count:
 *   zx = (f - d) / (2 dx),   zy = (b - h) / (2 dy),
 * each difference taken in single precision, as gdaldem takes it on
 * float heights (on integer heights it is exact either way).  At the
 * corners of the raster, the corner rule makes d (left corners) or f
 * (right corners) the centre e: a one-sided difference over half the
 * width. */
void normals_zt_row(const float *up, const float *mid, const float *down,
                    int w, bool top, bool bottom, bool left, bool right,
                    double inv2dx, double inv2dy, double *zx, double *zy);

/* Zevenbergen and Thorne on one 3x3 window (every value present). */
static inline void normals_zt(const double win[9], double inv2dx,
                              double inv2dy, double *zx, double *zy)
{
	*zx = (double)((float)win[5] - (float)win[3]) * inv2dx;
	*zy = (double)((float)win[1] - (float)win[7]) * inv2dy;
}

/* Horn on one 3x3 window (a b c / d e f / g h i, top row north), with
 * every value present. */
static inline void normals_horn(const double win[9], double inv8dx,
                                double inv8dy, double *zx, double *zy)
{
	*zx = ((win[2] + 2 * win[5] + win[8]) - (win[0] + 2 * win[3] + win[6])) *
	      inv8dx;
	*zy = ((win[0] + 2 * win[1] + win[2]) - (win[6] + 2 * win[7] + win[8])) *
	      inv8dy;
}

/* The mean curvature H of the surface z times zfactor over one window
 * (spacings DX, DY), times the cell size sqrt(DX DY): curvature per cell,
 * dimensionless.  Horn's slopes zx, zy (Zevenbergen and Thorne's with ZT,
 * whose quadratic fit these second differences are) and the second
 * differences
 *   zxx = (d - 2e + f) / dx^2, zyy = (b - 2e + h) / dy^2,
 *   zxy = (c + g - a - i) / (4 dx dy)
 * give H = ((1 + zy^2) zxx - 2 zx zy zxy + (1 + zx^2) zyy)
 *          / (2 (1 + zx^2 + zy^2)^(3/2)),
 * positive where the surface is concave (a valley), negative where it is
 * convex (a ridge). */
double normals_mean_curvature(const double win[9], double zfactor, double dx,
                              double dy, bool zt);

/* normals_mean_curvature() of every cell of a row, with the windows of
 * normals_row() (the same edge and nodata rules, the same arguments);
 * NaN at a NaN centre.  ZT: the slopes in H by Zevenbergen and Thorne. */
void normals_curvature_row(const float *up, const float *mid,
                           const float *down, int w, bool top, bool bottom,
                           bool left, bool right, double zfactor, double dx,
                           double dy, bool zt, double *hl);

#endif
