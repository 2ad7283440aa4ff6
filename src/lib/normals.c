/* normals.c - Horn's and Zevenbergen-Thorne's gradients with gdaldem's
 * edge rule. */
#include <float.h>
#include <math.h>
#include <stddef.h>
#include <stdint.h>
#include <string.h>

#include "normals.h"

/* 2a - b, kept a finite float when a and b are (heights near the float
 * limits would otherwise extrapolate to infinity, and inf - inf is NaN);
 * NaN stays NaN. */
static inline float extrapolate(float a, float b)
{
	double v = 2.0 * a - b;
	return v > FLT_MAX ? FLT_MAX : v < -FLT_MAX ? -FLT_MAX : (float)v;
}

void normals_fill_edges(float *padded, int w, bool left, bool right,
                        bool one_column)
{
	if (left)
		padded[0] = one_column ? padded[1]
		                       : extrapolate(padded[1], padded[2]);
	if (right)
		padded[w + 1] = one_column ? padded[w]
		                           : extrapolate(padded[w], padded[w - 1]);
}

void normals_pad_row(const float *row, int w, float *padded)
{
	for (int c = 0; c < w; c++)
		padded[c + 1] = row[c];
	normals_fill_edges(padded, w, true, true, w == 1);
}

void normals_extrapolate_row(const float *edge, const float *inner, int w,
                             float *padded)
{
	for (int c = 0; c < w + 2; c++)
		padded[c] = extrapolate(edge[c], inner[c]);
}

/* The 3x3 window of cell C by the general rule (corner columns, NaN
 * neighbours replaced by the centre); false at a NaN centre. */
static bool window(const float *up, const float *mid, const float *down,
                   int c, int w, bool corner_rows, bool left, bool right,
                   double win[9])
{
	double e = mid[c + 1];
	if (isnan(e))
		return false;
	const float *row[3] = { up, mid, down };
	for (int k = 0; k < 9; k++)
		win[k] = row[k / 3][c + k % 3];
	/* gdaldem's corner rule: the missing column is the centre one. */
	if (corner_rows) {
		if (c == 0 && left)
			win[0] = win[1], win[3] = win[4], win[6] = win[7];
		if (c == w - 1 && right)
			win[2] = win[1], win[5] = win[4], win[8] = win[7];
	}
	for (int k = 0; k < 9; k++)
		if (isnan(win[k]))
			win[k] = e;
	return true;
}

/* One cell by the general rule. */
static void cell(const float *up, const float *mid, const float *down,
                 int c, int w, bool corner_rows, bool left, bool right,
                 double inv8dx, double inv8dy, double *zx, double *zy)
{
	double win[9];
	if (!window(up, mid, down, c, w, corner_rows, left, right, win)) {
		*zx = *zy = NAN;
		return;
	}
	normals_horn(win, inv8dx, inv8dy, zx, zy);
}

#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
#define HOT __attribute__((target_clones("avx512f", "avx2", "default")))
#else
#define HOT
#endif

/* The cells between the first and the last, where no corner rule applies:
 * branch-free (a NaN neighbour is replaced by the centre with a select),
 * so that it vectorises; the same arithmetic as cell(). */
HOT static void inner(const float *restrict up, const float *restrict mid,
                      const float *restrict down, int w, double inv8dx,
                      double inv8dy, double *restrict zx, double *restrict zy)
{
	for (int c = 1; c < w - 1; c++) {
		double e = mid[c + 1];
		double a = up[c], b = up[c + 1], cc = up[c + 2];
		double d = mid[c], f = mid[c + 2];
		double g = down[c], h = down[c + 1], i = down[c + 2];
		a = a != a ? e : a;
		b = b != b ? e : b;
		cc = cc != cc ? e : cc;
		d = d != d ? e : d;
		f = f != f ? e : f;
		g = g != g ? e : g;
		h = h != h ? e : h;
		i = i != i ? e : i;
		double x = ((cc + 2 * f + i) - (a + 2 * d + g)) * inv8dx;
		double y = ((a + 2 * b + cc) - (g + 2 * h + i)) * inv8dy;
		/* a NaN centre propagates through the sums: NaN slopes */
		zx[c] = x + 0 * e;
		zy[c] = y + 0 * e;
	}
}

void normals_row(const float *up, const float *mid, const float *down,
                 int w, bool top, bool bottom, bool left, bool right,
                 double inv8dx, double inv8dy, double *zx, double *zy)
{
	bool corner_rows = top || bottom;
	cell(up, mid, down, 0, w, corner_rows, left, right, inv8dx, inv8dy,
	     &zx[0], &zy[0]);
	if (w > 1)
		cell(up, mid, down, w - 1, w, corner_rows, left, right, inv8dx,
		     inv8dy, &zx[w - 1], &zy[w - 1]);
	inner(up, mid, down, w, inv8dx, inv8dy, zx, zy);
}

/* One cell by the general rule, Zevenbergen and Thorne. */
static void zt_cell(const float *up, const float *mid, const float *down,
                    int c, int w, bool corner_rows, bool left, bool right,
                    double inv2dx, double inv2dy, double *zx, double *zy)
{
	double win[9];
	if (!window(up, mid, down, c, w, corner_rows, left, right, win)) {
		*zx = *zy = NAN;
		return;
	}
	normals_zt(win, inv2dx, inv2dy, zx, zy);
}

/* The cells between the first and the last, as inner(): the four
 * neighbours, a NaN one replaced by the centre with a select; the
 * differences in single precision, as zt_cell(). */
HOT static void zt_inner(const float *restrict up, const float *restrict mid,
                         const float *restrict down, int w, double inv2dx,
                         double inv2dy, double *restrict zx,
                         double *restrict zy)
{
	for (int c = 1; c < w - 1; c++) {
		float e = mid[c + 1];
		float b = up[c + 1], d = mid[c], f = mid[c + 2], h = down[c + 1];
		b = b != b ? e : b;
		d = d != d ? e : d;
		f = f != f ? e : f;
		h = h != h ? e : h;
		float x = f - d, y = b - h;
		/* a NaN centre: NaN slopes */
		zx[c] = (double)x * inv2dx + 0 * (double)e;
		zy[c] = (double)y * inv2dy + 0 * (double)e;
	}
}

void normals_zt_row(const float *up, const float *mid, const float *down,
                    int w, bool top, bool bottom, bool left, bool right,
                    double inv2dx, double inv2dy, double *zx, double *zy)
{
	bool corner_rows = top || bottom;
	zt_cell(up, mid, down, 0, w, corner_rows, left, right, inv2dx, inv2dy,
	        &zx[0], &zy[0]);
	if (w > 1)
		zt_cell(up, mid, down, w - 1, w, corner_rows, left, right, inv2dx,
		        inv2dy, &zx[w - 1], &zy[w - 1]);
	zt_inner(up, mid, down, w, inv2dx, inv2dy, zx, zy);
}

double normals_mean_curvature(const double win[9], double zfactor, double dx,
                              double dy, bool zt)
{
	double zx, zy;
	if (zt)
		normals_zt(win, zfactor / (2 * dx), zfactor / (2 * dy), &zx, &zy);
	else
		normals_horn(win, zfactor / (8 * dx), zfactor / (8 * dy), &zx, &zy);
	double zxx = zfactor * (win[3] - 2 * win[4] + win[5]) / (dx * dx);
	double zyy = zfactor * (win[1] - 2 * win[4] + win[7]) / (dy * dy);
	double zxy = zfactor * (win[2] + win[6] - win[0] - win[8]) / (4 * dx * dy);
	double g = 1 + zx * zx + zy * zy;
	double h = ((1 + zy * zy) * zxx - 2 * zx * zy * zxy + (1 + zx * zx) * zyy) /
	           (2 * g * sqrt(g));
	return h * sqrt(dx * dy);
}

void normals_curvature_row(const float *up, const float *mid,
                           const float *down, int w, bool top, bool bottom,
                           bool left, bool right, double zfactor, double dx,
                           double dy, bool zt, double *hl)
{
	for (int c = 0; c < w; c++) {
		double win[9];
		hl[c] = window(up, mid, down, c, w, top || bottom, left, right, win)
		        ? normals_mean_curvature(win, zfactor, dx, dy, zt) : NAN;
	}
}

/* Whether any of the W cells of ZX, ZY is steeper than NORMALS_STEEPEST:
 * a loop without an exit, so that it vectorises (NaN is not steeper). */
HOT static bool any_steeper(const double *restrict zx,
                            const double *restrict zy, int w)
{
	int any = 0;
	for (int x = 0; x < w; x++)
		any |= (fabs(zx[x]) > NORMALS_STEEPEST) |
		       (fabs(zy[x]) > NORMALS_STEEPEST);
	return any != 0;
}

void normals_bound_slopes(double *zx, double *zy, int w)
{
	if (!any_steeper(zx, zy, w))
		return;
	for (int x = 0; x < w; x++) {
		double a = zx[x], b = zy[x];
		if (!(fabs(a) > NORMALS_STEEPEST || fabs(b) > NORMALS_STEEPEST))
			continue;          /* also NaN */
		if (isinf(a) || isinf(b)) {
			a = isinf(a) ? copysign(1.0, a) : 0.0;
			b = isinf(b) ? copysign(1.0, b) : 0.0;
		}
		double g = fmax(fabs(a), fabs(b));
		zx[x] = a / g * NORMALS_STEEPEST;
		zy[x] = b / g * NORMALS_STEEPEST;
	}
}

/* A slope as the float the fields hold: at most 1e15 (vertical for every
 * purpose), so that sums and squares of slopes in the blurs and the
 * normalisation never overflow a float, whatever the heights. */
static inline float slope_float(double v)
{
	return (float)(v > 1e15 ? 1e15 : v < -1e15 ? -1e15 : v);
}

/* normals_field_row() with or without the weight (HAS_W a constant at
 * each call); branch-free, so that it vectorises. */
static inline __attribute__((always_inline)) void
field_cells(const double *restrict zx, const double *restrict zy, int w,
            float *restrict p, float *restrict q, float *restrict wt,
            int has_w)
{
	for (int x = 0; x < w; x++) {
		double a = zx[x], b = zy[x];
		bool ok = a == a;
		p[x] = ok ? slope_float(-a) : 0.0f;
		q[x] = ok ? slope_float(-b) : 0.0f;
		if (has_w)
			wt[x] = ok ? 1.0f : 0.0f;
	}
}

/* The largest |zx| or |zy| of the cells whose zx is not NaN, as the bits
 * of the doubles: those of doubles >= 0 order as integers do, and an
 * integer maximum vectorises where a double one does not. */
HOT static double steepest_row(const double *restrict zx,
                               const double *restrict zy, int w)
{
	const int64_t abs = INT64_MAX, inf = 0x7ff0000000000000;
	int64_t best = 0;
	for (int x = 0; x < w; x++) {
		int64_t u, v;
		memcpy(&u, zx + x, sizeof u);
		memcpy(&v, zy + x, sizeof v);
		u &= abs;
		v &= abs;
		int64_t m = u > v ? u : v;
		m = u <= inf ? m : 0;
		best = m > best ? m : best;
	}
	double d;
	memcpy(&d, &best, sizeof d);
	return d;
}

HOT static void field_row_w(const double *restrict zx,
                            const double *restrict zy, int w,
                            float *restrict p, float *restrict q,
                            float *restrict wt)
{
	field_cells(zx, zy, w, p, q, wt, 1);
}

HOT static void field_row_1(const double *restrict zx,
                            const double *restrict zy, int w,
                            float *restrict p, float *restrict q)
{
	field_cells(zx, zy, w, p, q, NULL, 0);
}

double normals_field_row(const double *zx, const double *zy, int w,
                         bool count, float *p, float *q, float *wt)
{
	if (wt)
		field_row_w(zx, zy, w, p, q, wt);
	else
		field_row_1(zx, zy, w, p, q);
	return count ? steepest_row(zx, zy, w) : 0.0;
}

/* The bits of the larger of |X| and |Y|: those of doubles >= 0 order as
 * integers do (steepest_row()'s), and a NaN's are larger than any
 * number's. */
static inline __attribute__((always_inline)) int64_t slope_bits(double x,
                                                                double y)
{
	int64_t u, v;
	memcpy(&u, &x, sizeof u);
	memcpy(&v, &y, sizeof v);
	u &= INT64_MAX;
	v &= INT64_MAX;
	return u > v ? u : v;
}

/* Horn's slopes of inner cell C as inner() makes them, without its
 * selects: a NaN neighbour gives NaN slopes. */
static inline __attribute__((always_inline)) void
horn_plain_cell(const float *restrict up, const float *restrict mid,
                const float *restrict down, int c, double inv8dx,
                double inv8dy, double *x, double *y)
{
	double e = mid[c + 1];
	double a = up[c], b = up[c + 1], cc = up[c + 2];
	double d = mid[c], f = mid[c + 2];
	double g = down[c], h = down[c + 1], i = down[c + 2];
	*x = ((cc + 2 * f + i) - (a + 2 * d + g)) * inv8dx + 0 * e;
	*y = ((a + 2 * b + cc) - (g + 2 * h + i)) * inv8dy + 0 * e;
}

/* The inner cells of normals_horn_field_row(): inner(), the bound and
 * field_cells() at once, without inner()'s selects (a NaN neighbour
 * gives a NaN slope here).  Returns the largest slope_bits() of the
 * cells: more than those of NORMALS_STEEPEST when a cell is NaN or too
 * steep. */
static inline __attribute__((always_inline)) int64_t
horn_field_cells(const float *restrict up, const float *restrict mid,
                 const float *restrict down, int w, double inv8dx,
                 double inv8dy, float *restrict p, float *restrict q,
                 float *restrict wt, int has_w)
{
	int64_t m = 0;
	for (int c = 1; c < w - 1; c++) {
		double x, y;
		horn_plain_cell(up, mid, down, c, inv8dx, inv8dy, &x, &y);
		p[c] = (float)-x;
		q[c] = (float)-y;
		if (has_w)
			wt[c] = 1.0f;
		int64_t k = slope_bits(x, y);
		m = k > m ? k : m;
	}
	return m;
}

HOT static int64_t horn_field_1(const float *restrict up,
                                const float *restrict mid,
                                const float *restrict down, int w,
                                double inv8dx, double inv8dy,
                                float *restrict p, float *restrict q)
{
	return horn_field_cells(up, mid, down, w, inv8dx, inv8dy, p, q, NULL, 0);
}

HOT static int64_t horn_field_w(const float *restrict up,
                                const float *restrict mid,
                                const float *restrict down, int w,
                                double inv8dx, double inv8dy,
                                float *restrict p, float *restrict q,
                                float *restrict wt)
{
	return horn_field_cells(up, mid, down, w, inv8dx, inv8dy, p, q, wt, 1);
}

bool normals_horn_field_row(const float *up, const float *mid,
                            const float *down, int w, bool top, bool bottom,
                            bool left, bool right, double inv8dx,
                            double inv8dy, bool count, float *p, float *q,
                            float *wt, double *steepest)
{
	const double steep = NORMALS_STEEPEST;
	int64_t best, limit;
	memcpy(&limit, &steep, sizeof limit);
	best = wt ? horn_field_w(up, mid, down, w, inv8dx, inv8dy, p, q, wt)
	          : horn_field_1(up, mid, down, w, inv8dx, inv8dy, p, q);
	/* the first and the last cell by the general rule, as normals_row() */
	for (int k = 0; best <= limit && k < (w > 1 ? 2 : 1); k++) {
		int c = k ? w - 1 : 0;
		double x, y;
		cell(up, mid, down, c, w, top || bottom, left, right, inv8dx, inv8dy,
		     &x, &y);
		p[c] = (float)-x;
		q[c] = (float)-y;
		if (wt)
			wt[c] = 1.0f;
		int64_t k = slope_bits(x, y);
		best = k > best ? k : best;
	}
	double d;
	memcpy(&d, &best, sizeof d);
	*steepest = count ? d : 0.0;
	return best <= limit;
}

/* The inner cells of normals_horn_row(): inner() without its selects (a
 * NaN neighbour gives a NaN slope here), the same arithmetic; returns the
 * largest slope_bits() of the cells. */
HOT static int64_t horn_plain(const float *restrict up,
                              const float *restrict mid,
                              const float *restrict down, int w,
                              double inv8dx, double inv8dy,
                              double *restrict zx, double *restrict zy)
{
	int64_t m = 0;
	for (int c = 1; c < w - 1; c++) {
		double x, y;
		horn_plain_cell(up, mid, down, c, inv8dx, inv8dy, &x, &y);
		zx[c] = x;
		zy[c] = y;
		int64_t k = slope_bits(x, y);
		m = k > m ? k : m;
	}
	return m;
}

bool normals_horn_row(const float *up, const float *mid, const float *down,
                      int w, bool top, bool bottom, bool left, bool right,
                      double inv8dx, double inv8dy, double *zx, double *zy)
{
	const double steep = NORMALS_STEEPEST;
	int64_t best, limit;
	memcpy(&limit, &steep, sizeof limit);
	best = horn_plain(up, mid, down, w, inv8dx, inv8dy, zx, zy);
	/* the first and the last cell by the general rule, as normals_row() */
	for (int k = 0; best <= limit && k < (w > 1 ? 2 : 1); k++) {
		int c = k ? w - 1 : 0;
		cell(up, mid, down, c, w, top || bottom, left, right, inv8dx, inv8dy,
		     &zx[c], &zy[c]);
		int64_t bits = slope_bits(zx[c], zy[c]);
		best = bits > best ? bits : best;
	}
	return best <= limit;
}
