/* shade_slope.c - the slope in degrees (method.md 10), as gdaldem slope
 * -compute_edges computes it, float for float: the 3x3 window's sums in
 * single precision in gdaldem's order (exact for integer heights), then
 * in double
 *     Horn:  x = ((a + d + d + g) - (c + f + f + i)) / ewres
 *            y = ((g + h + h + i) - (a + b + b + c)) / nsres
 *            slope = degrees(atan(z sqrt(x^2 + y^2) / (8 scale)))
 *     ZT:    x = (d - f) / ewres,  y = (h - b) / nsres,  ... / (2 scale)
 * rounded to float once.  The signs are gdaldem's; only x^2 + y^2 is
 * used. */
#include <math.h>

#include "shade.h"

/* The window of cell C (a b c / d e f / g h i as W[0..8]) from the
 * padded rows, with gdaldem's rules: on the first and last rows the
 * missing column of a corner is the centre column, and a nodata
 * neighbour takes the centre's value; false at a nodata centre. */
static bool slope_window(const float *up, const float *mid, const float *down,
                         int c, int w, bool corner_rows, bool left, bool right,
                         float win[9])
{
	float e = mid[c + 1];
	if (isnan(e))
		return false;
	const float *row[3] = { up, mid, down };
	for (int k = 0; k < 9; k++)
		win[k] = row[k / 3][c + k % 3];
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

static float slope_of(const float *win, const struct shade_slope_params *p)
{
	static const double deg = 180.0 / M_PI;
	double x, y, k;
	if (p->zt) {
		x = (win[3] - win[5]) / p->ewres;
		y = (win[7] - win[1]) / p->nsres;
		k = 2 * p->scale;
	} else {
		x = ((win[0] + win[3] + win[3] + win[6]) -
		     (win[2] + win[5] + win[5] + win[8])) / p->ewres;
		y = ((win[6] + win[7] + win[7] + win[8]) -
		     (win[0] + win[1] + win[1] + win[2])) / p->nsres;
		k = 8 * p->scale;
	}
	double a = p->zfactor * sqrt(x * x + y * y) / k;
	/* heights near the float limits: inf - inf in the sums, vertical */
	return (float)(atan(a != a ? (double)INFINITY : a) * deg);
}

/* atan(x) for x >= 0 (and NaN, inf) in double, branch-free so that it
 * vectorises: Cephes' atan (S. L. Moshier), the argument reduced to
 * [0, 0.66] by atan(x) = pi/4 + atan((x - 1) / (x + 1)) above 0.66 and
 * pi/2 + atan(-1/x) above tan(3 pi / 8), then a rational function of
 * degree 4/5 in x^2; within 2.2e-16 relative of glibc's atan over
 * [0, 1e300] (measured by tests/unit_shade on 10^7 arguments). */
static inline double atan_fast(double x)
{
	static const double more = 6.123233995736765886130e-17; /* pi/2 - double */
	bool big = x > 2.41421356237309504880, mid = x > 0.66;
	double y0 = big ? M_PI_2 : mid ? M_PI_4 : 0.0;
	double num = big ? -1.0 : mid ? x - 1.0 : x;
	double den = big ? x : mid ? x + 1.0 : 1.0;
	double m = big ? more : mid ? 0.5 * more : 0.0;
	double t = num / den, z = t * t;
	double p = (((-8.750608600031904122785e-1 * z - 1.615753718733365076637e1) *
	             z - 7.500855792314704667340e1) * z - 1.228866684490136173410e2) *
	           z - 6.485021904942025371773e1;
	double q = ((((z + 2.485846490142306297962e1) * z +
	              1.650270098316988542046e2) * z + 4.328810604912902668951e2) *
	            z + 4.853903996359136964868e2) * z + 1.945506571482613964425e2;
	z = z * p / q;
	z = t * z + t;
	return y0 + (z + m);
}

double shade_slope_atan(double x)
{
	return atan_fast(x);
}

#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
#define HOT __attribute__((target_clones("avx512f", "avx2", "default")))
#else
#define HOT
#endif

/* The argument of the arctangent, z sqrt(x^2 + y^2) / k, of the cells
 * [1, N + 1) of the padded rows, where no corner rule applies: the
 * window's nodata neighbours replaced by the centre with selects, the
 * sums as slope_of() makes them (NaN at a nodata centre). */
HOT static void slope_args(const float *restrict up, const float *restrict mid,
                           const float *restrict down, int n,
                           const struct shade_slope_params *p,
                           double *restrict arg)
{
	const double ew = p->ewres, ns = p->nsres, zf = p->zfactor;
	const double k = (p->zt ? 2 : 8) * p->scale;
	if (p->zt) {
		for (int c = 1; c <= n; c++) {
			float e = mid[c + 1], b = up[c + 1], d = mid[c], f = mid[c + 2],
			      h = down[c + 1];
			b = b != b ? e : b;
			d = d != d ? e : d;
			f = f != f ? e : f;
			h = h != h ? e : h;
			double x = (d - f) / ew, y = (h - b) / ns;
			double a = zf * sqrt(x * x + y * y) / k;
			a = a != a ? (double)INFINITY : a;   /* inf - inf: vertical */
			arg[c - 1] = e != e ? (double)NAN : a;
		}
		return;
	}
	for (int c = 1; c <= n; c++) {
		float e = mid[c + 1];
		float w0 = up[c], w1 = up[c + 1], w2 = up[c + 2];
		float w3 = mid[c], w5 = mid[c + 2];
		float w6 = down[c], w7 = down[c + 1], w8 = down[c + 2];
		w0 = w0 != w0 ? e : w0;
		w1 = w1 != w1 ? e : w1;
		w2 = w2 != w2 ? e : w2;
		w3 = w3 != w3 ? e : w3;
		w5 = w5 != w5 ? e : w5;
		w6 = w6 != w6 ? e : w6;
		w7 = w7 != w7 ? e : w7;
		w8 = w8 != w8 ? e : w8;
		double x = ((w0 + w3 + w3 + w6) - (w2 + w5 + w5 + w8)) / ew;
		double y = ((w6 + w7 + w7 + w8) - (w0 + w1 + w1 + w2)) / ns;
		double a = zf * sqrt(x * x + y * y) / k;
		a = a != a ? (double)INFINITY : a;   /* inf - inf: vertical */
		arg[c - 1] = e != e ? (double)NAN : a;
	}
}

/* The degrees of N arguments into OUT by atan_fast(), and in FIX whether
 * a float rounding boundary lies within 1e-15 (relative) of the result:
 * there glibc's atan, which gdaldem calls, might round to the other
 * float (atan_fast is within 2.2e-16 of it). */
HOT static void slope_degrees(const double *restrict arg, int n,
                              float *restrict out, unsigned char *restrict fix)
{
	static const double deg = 180.0 / M_PI;
	for (int i = 0; i < n; i++) {
		double v = atan_fast(arg[i]) * deg, m = 1e-15 * v;
		float f = (float)v;
		out[i] = f;
		fix[i] = (float)(v - m) != (float)(v + m);
	}
}

void shade_slope_row(const float *up, const float *mid, const float *down,
                     int w, bool top, bool bottom, bool left, bool right,
                     const struct shade_slope_params *p, float *out)
{
	static const double deg = 180.0 / M_PI;
	enum { BLOCK = 256 };
	bool corner_rows = top || bottom;
	float win[9];
	/* the first and last cells by the general rule; the others in
	 * blocks: their arguments, their degrees, and glibc's atan where the
	 * fast one might round otherwise */
	out[0] = slope_window(up, mid, down, 0, w, corner_rows, left, right, win)
	         ? slope_of(win, p) : NAN;
	if (w > 1)
		out[w - 1] = slope_window(up, mid, down, w - 1, w, corner_rows, left,
		                          right, win) ? slope_of(win, p) : NAN;
	double arg[BLOCK];
	unsigned char fix[BLOCK];
	for (int c0 = 1; c0 < w - 1; c0 += BLOCK) {
		int n = w - 1 - c0 < BLOCK ? w - 1 - c0 : BLOCK;
		slope_args(up + c0 - 1, mid + c0 - 1, down + c0 - 1, n, p, arg);
		slope_degrees(arg, n, out + c0, fix);
		for (int i = 0; i < n; i++)
			if (fix[i])
				out[c0 + i] = (float)(atan(arg[i]) * deg);
	}
}

const struct shade_method shade_slope = {
	.name = "slope",
	.summary = "slope in degrees, as gdaldem slope (tone: 0..50 inverted, "
	           "steep dark)",
	.measure = SHADE_SLOPE,
};
