/* principal.c - the light nudged toward the first principal direction
 * (see principal.h).
 *
 * With H the Hessian [zxx zxy; zxy zyy], M = H^2 = [m11 m12; m12 m22] has
 * the eigenvalues k1^2 >= k2^2, k2^2 = (m11 + m22)/2 - r with
 * r = sqrt(((m11 - m22)/2)^2 + m12^2), so
 *
 *     M - k2^2 I = [ (m11 - m22)/2 + r    m12
 *                    m12                  r - (m11 - m22)/2 ]
 *
 * which is 0 exactly when H is a multiple of the identity or a symmetric
 * saddle (m11 = m22, m12 = 0), with no cancellation of large terms.  As
 * the slopes are floats, r within 1e-4 of (m11 + m22)/2 counts as 0
 * (continuously: the matrix shrinks by (r - 1e-4 (m11 + m22)/2) / r). */
#include <math.h>

#include "principal.h"

void principal_matrix(double zxx, double zxy, double zyy, double s,
                      double *a11, double *a12, double *a22)
{
	double m11 = zxx * zxx + zxy * zxy, m22 = zxy * zxy + zyy * zyy;
	double m12 = zxy * (zxx + zyy), hd = 0.5 * (m11 - m22);
	double r = sqrt(hd * hd + m12 * m12);
	/* Curvatures from float slopes are equal only to rounding where they
	 * are equal: r below 1e-4 of the mean m is taken as 0, continuously
	 * (the matrix is scaled by (r - 1e-4 t) / r, which goes to 0 with r). */
	double t = 0.5 * (m11 + m22), rho = r - 1e-4 * t;
	if (!(rho > 0)) {
		*a11 = *a12 = *a22 = 0;
		return;
	}
	double f = s * rho / r;
	*a11 = f * (hd + r);
	*a12 = f * m12;
	*a22 = f * (r - hd);
}

/* The smoothed slopes at region cell (X, Y): zx east, zy north; 0 where
 * the blurred weight vanishes (deep in a hole). */
static inline int slopes_at(const struct field *f, const struct grid *g,
                            int x, int y, double *zx, double *zy)
{
	size_t j = (size_t)y * g->w + x;
	double wz = f->w ? f->w[j] : 1.0;
	if (!(wz > 1e-6))
		return 0;
	*zx = -f->p[j] / wz;
	*zy = -f->q[j] / wz;
	return 1;
}

void principal_light_row(const struct field *f, const struct grid *g, int x,
                         int y, int w, double dx, double dy, double strength,
                         const double l[3], float *lx, float *ly, float *lz)
{
	/* Central differences, one-sided at the region's edges (which are the
	 * raster's wherever a core cell needs them: the halo is wider). */
	int yn = y > 0 ? y - 1 : y, ys = y < g->h - 1 ? y + 1 : y;
	for (int k = 0; k < w; k++) {
		int c = x + k, xw = c > 0 ? c - 1 : c, xe = c < g->w - 1 ? c + 1 : c;
		double ex, ey, wx, wy, nx, ny, sx, sy;
		lx[k] = (float)l[0];
		ly[k] = (float)l[1];
		lz[k] = (float)l[2];
		if (xe == xw || ys == yn ||
		    !slopes_at(f, g, xe, y, &ex, &ey) ||
		    !slopes_at(f, g, xw, y, &wx, &wy) ||
		    !slopes_at(f, g, c, yn, &nx, &ny) ||
		    !slopes_at(f, g, c, ys, &sx, &sy))
			continue;
		double hx = (xe - xw) * dx, hy = (ys - yn) * dy;
		double zxx = (ex - wx) / hx, zyy = (ny - sy) / hy;
		double zxy = 0.5 * ((nx - sx) / hy + (ey - wy) / hx);
		double a11, a12, a22;
		principal_matrix(zxx, zxy, zyy, strength, &a11, &a12, &a22);
		lx[k] = (float)(l[0] + a11 * l[0] + a12 * l[1]);
		ly[k] = (float)(l[1] + a12 * l[0] + a22 * l[1]);
	}
}
