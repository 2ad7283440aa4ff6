/* attention.c - distances from the focus and the band radii (see
 * attention.h for the formulas). */
#include <math.h>

#include "attention.h"

void attention_prepare(struct attention *a, const double *sigma, int b)
{
	a->b = b;
	for (int i = 0; i < b; i++)
		a->R[i] = a->radius * sqrt(sigma[i] / sigma[0]);
}

void attention_distances(const struct attention *a, int x0, int y, int w,
                         float *d)
{
	if (!a->geographic) {
		double ey = (y + 0.5 - a->fy) * a->dy;
		for (int x = 0; x < w; x++) {
			double ex = (x0 + x + 0.5 - a->fx) * a->dx;
			d[x] = (float)sqrt(ex * ex + ey * ey);
		}
		return;
	}
	/* haversine: hav(d/r) = hav(dlat) + cos lat1 cos lat2 hav(dlon) */
	const double rad = M_PI / 180.0, *g = a->gt;
	double lat1 = (g[3] + a->fy * g[5]) * rad, lon1 = g[0] + a->fx * g[1];
	double lat2 = (g[3] + (y + 0.5) * g[5]) * rad;
	double sl = sin(0.5 * (lat2 - lat1));
	double hl = sl * sl, cc = cos(lat1) * cos(lat2);
	for (int x = 0; x < w; x++) {
		double lon2 = g[0] + (x0 + x + 0.5) * g[1];
		double s = sin(0.5 * (lon2 - lon1) * rad);
		double h = hl + cc * s * s;
		h = h < 0 ? 0 : h > 1 ? 1 : h;
		d[x] = (float)(2.0 * a->sphere * asin(sqrt(h)));
	}
}
