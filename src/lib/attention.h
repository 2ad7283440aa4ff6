/* attention.h - the paper's attention (Figure 9): each detail band's
 * weight falls off with ground distance d from a point of interest, the
 * finer bands faster, and the weights are renormalised to their
 * unmodulated sum K, so that far away the base coat and the coarse bands
 * carry the whole contrast:
 *
 *     f_i(d) = (1 - (d / R_i)^2)^2 for d < R_i, else 0    i = 0 .. b-2
 *     R_i    = R sqrt(sigma_i / sigma_0)
 *     f_{b-1} = f_b = 1          (the coarsest detail band and the base)
 *     k_i'   = k_i f_i K / (sum_{j<=b} k_j f_j),   K = sum_{j<=b} k_j
 *
 * At the focus (d = 0) every weight is the unmodulated one; the finest
 * band is gone at R, band i at R 2^(i/4); beyond R_{b-2} only the base
 * coat and the coarsest detail band are left.  d is the ground distance
 * in the units of the pixel spacing: planar for projected grids (and -s,
 * or no CRS), on the sphere of the ellipsoid's mean radius a (1 - f/3)
 * (haversine) for geographic ones. */
#ifndef ATTENTION_H
#define ATTENTION_H

#include <stdbool.h>

#include "exshade.h"

struct attention {
	double fx, fy;           /* the focus, in raster pixels (0,0 = corner) */
	double radius;           /* R, ground units */
	bool geographic;
	double gt[6];            /* geographic: pixel -> lon/lat (degrees) */
	double sphere;           /* geographic: radius in metres */
	double dx, dy;           /* planar: ground size of a pixel */
	double R[XS_MAX_SCALES]; /* R_i, set by attention_prepare() */
	int b;
};

/* R_i for the b bands of SIGMA (sigma_0 .. sigma_b). */
void attention_prepare(struct attention *a, const double *sigma, int b);

/* Ground distances from the focus of the W cells of raster row Y from
 * column X0. */
void attention_distances(const struct attention *a, int x0, int y, int w,
                         float *d);

/* f_i at distance D. */
static inline float attention_falloff(const struct attention *a, int i,
                                      float d)
{
	if (i >= a->b - 1)
		return 1.0f;
	float t = d / (float)a->R[i];
	float u = 1.0f - t * t;
	return t < 1.0f ? u * u : 0.0f;
}

#endif
