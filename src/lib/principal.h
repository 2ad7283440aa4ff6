/* principal.h - the principal-direction light adjustment (paper eq. 9,
 * method.md section 8): the light of band i nudged toward the first
 * principal direction d1 of the surface smoothed at scale i+1,
 *
 *     l_eff = l + s (k1^2 - k2^2) (d1 . l) d1,     s = S sigma_i^2,
 *
 * written without eigenvectors as l + s (S^2 - k2^2 I) l for the shape
 * operator S (k2^2 the smaller eigenvalue of S^2), which is continuous
 * where k1^2 = k2^2 (umbilics, planes, symmetric saddles: there it is
 * exactly 0) and needs no sign for d1.  In image space S is the Hessian
 * of the smoothed heights (the derivatives of the smoothed slopes), in
 * the horizontal plane, so only l's horizontal part moves; eq. 4 then
 * projects l_eff into the plane of n_{i+1} as it does l. */
#ifndef PRINCIPAL_H
#define PRINCIPAL_H

#include "smooth.h"

/* The cells around a cell whose smoothed slopes its light reads (central
 * differences). */
#define PRINCIPAL_REACH 1

/* Lights for the W cells of region row Y from region column X, from the
 * smoothed field F (unnormalised m = (-w zx, -w zy, w)) of the region G,
 * with ground spacing DX, DY (of the row), strength s = STRENGTH (ground
 * units squared) and light L: into LX, LY, LZ. */
void principal_light_row(const struct field *f, const struct grid *g, int x,
                         int y, int w, double dx, double dy, double strength,
                         const double l[3], float *lx, float *ly, float *lz);

/* The adjustment's matrix s (S^2 - k2^2 I) from the Hessian (ZXX, ZXY,
 * ZYY) of the heights: A = [a11 a12; a12 a22]. */
void principal_matrix(double zxx, double zxy, double zyy, double s,
                      double *a11, double *a12, double *a22);

#endif
