/* smooth_pyramid.h - the pyramid's choice of level, for tests and plans. */
#ifndef SMOOTH_PYRAMID_H
#define SMOOTH_PYRAMID_H

/* The coarsest pyramid level L whose residual Gaussian for SIGMA (full
 * resolution pixels) is at least 1.5 level pixels, and that residual. */
int pyramid_level(double sigma, double *residual);

#endif
