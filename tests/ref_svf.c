/* ref_svf.c - method.md section 10 written out plainly, in double
 * precision, one cell at a time: for every cell, every direction, every
 * step of the search, the offset is rounded, the sample read (reflected
 * at the raster's edges), and the steepest elevation kept.  No offsets
 * table, no duplicates removed (the maximum is the same with them), no
 * vectorisation.  It shares no code with src/. */
#include <math.h>
#include <stddef.h>

#include "ref_svf.h"

int ref_svf_reflect(int i, int n)
{
	if (n == 1)
		return 0;
	int period = 2 * (n - 1);
	int m = i % period;
	if (m < 0)
		m += period;
	return m < n ? m : period - m;
}

int ref_svf(const double *z, int w, int h, const double *dx, const double *dy,
            double ref, double radius, int n, int noise,
            enum ref_svf_quantity q, double *out)
{
	return ref_svf_window(z, w, h, dx, dy, ref, radius, n, noise, q, 0, 0, w,
	                      h, out);
}

int ref_svf_window(const double *z, int w, int h, const double *dx,
                   const double *dy, double ref, double radius, int n,
                   int noise, enum ref_svf_quantity q, int x0, int y0, int ww,
                   int wh, double *out)
{
	static const double percent[4] = { 0, 10, 20, 40 };
	if (w < 1 || h < 1 || !(ref > 0) || !(radius >= 1) || n < 1 ||
	    noise < 0 || noise > 3 || (!dx) != (!dy) || x0 < 0 || y0 < 0 ||
	    ww < 1 || wh < 1 || x0 + ww > w || y0 + wh > h)
		return -1;
	/* rmin = max(round_half_even(R * percent / 100), 1); nearbyint rounds
	 * half to even in the default rounding mode. */
	double rmin = fmax(nearbyint(radius * percent[noise] / 100), 1);
	/* The steps rmin, rmin + 1/3, ... up to R. */
	int steps = (int)floor(3 * (radius - rmin) + 1e-9) + 1;
	double sign = q == REF_OPENNESS_NEGATIVE ? -1 : 1;
	for (int i = y0; i < y0 + wh; i++) {
		double sx = dx ? dx[i] : ref, sy = dy ? dy[i] : ref;
		/* Ground offsets (in reference pixels) to pixels: REF / spacing,
		 * exactly 1 on square pixels. */
		double fx = ref / sx, fy = ref / sy;
		for (int j = x0; j < x0 + ww; j++) {
			double *o = out + (size_t)(i - y0) * ww + (j - x0);
			double hc = sign * z[(size_t)i * w + j];
			if (isnan(hc)) {
				*o = NAN;
				continue;
			}
			double svf = 0, sum_gamma = 0;
			for (int k = 0; k < n; k++) {
				/* theta as numpy forms it: (2 pi / n) * k; counter-
				 * clockwise from north: row offset a along cos, column
				 * offset b along sin, the sample at (i - a, j - b). */
				double theta = (2 * M_PI / n) * k;
				double c = cos(theta), s = sin(theta);
				double t = -1000;
				for (int st = 0; st < steps; st++) {
					double r = st / 3.0 + rmin;
					double a = nearbyint(c * r * fy);
					double b = nearbyint(s * r * fx);
					if (a == 0 && b == 0)
						continue;   /* the cell itself */
					double d = sqrt((a * sy) * (a * sy) + (b * sx) * (b * sx));
					int ii = ref_svf_reflect(i - (int)a, h);
					int jj = ref_svf_reflect(j - (int)b, w);
					double hs = sign * z[(size_t)ii * w + jj];
					if (isnan(hs))
						continue;   /* nodata: skipped */
					double tt = (hs - hc) / d;
					if (tt > t)
						t = tt;
				}
				double gamma = atan(t);
				svf += 1 - sin(fmax(gamma, 0));
				sum_gamma += gamma;
			}
			*o = q == REF_SVF ? svf / n :
			    (M_PI / 2 - sum_gamma / n) * 180 / M_PI;
		}
	}
	return 0;
}
