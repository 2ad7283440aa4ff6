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
	return (float)(atan(p->zfactor * sqrt(x * x + y * y) / k) * deg);
}

void shade_slope_row(const float *up, const float *mid, const float *down,
                     int w, bool top, bool bottom, bool left, bool right,
                     const struct shade_slope_params *p, float *out)
{
	bool corner_rows = top || bottom;
	for (int c = 0; c < w; c++) {
		float win[9];
		out[c] = slope_window(up, mid, down, c, w, corner_rows, left, right,
		                      win) ? slope_of(win, p) : NAN;
	}
}

const struct shade_method shade_slope = {
	.name = "slope",
	.summary = "slope in degrees, as gdaldem slope (tone: 0..50 inverted, "
	           "steep dark)",
	.measure = SHADE_SLOPE,
};
