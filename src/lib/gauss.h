/* gauss.h - the sampled Gaussian and its separable, reflecting blur. */
#ifndef GAUSS_H
#define GAUSS_H

#include "grid.h"

/* Sampled Gaussian of width SIGMA truncated at 4 sigma, normalised to sum
 * 1: taps kern[0..2R], centre kern[R].  Returns R, or -1 (error_set). */
int gauss_kernel(double sigma, float **kern);

/* The kernel of one axis of a blur: the sampled Gaussian, or, when it is
 * wider than the raster's N cells along that axis, the same kernel folded
 * onto the reflected signal's period 2N (radius N), which gives the same
 * result with at most 2N + 1 taps.  For sigma above N the fold is
 * computed by Poisson summation (the untruncated Gaussian: the two differ
 * by less than the truncation's 6e-5). */
struct gauss {
	float *k;
	int r;
};
int gauss_make(double sigma, int n, struct gauss *g);
void gauss_free(struct gauss *g);

/* OUT = IN blurred by KX along x then KY along y on grid G (see
 * smooth.h: reflecting at the raster's edges, clamping at the region's).
 * Only the cells within NEED (NULL: all) are computed.  IN and OUT may
 * not alias. */
/* The same for NP planes INS[k] -> OUTS[k] at once (one team for all). */
int gauss_blur_planes(const float *const *ins, float *const *outs, int np,
                      const struct grid *g, const struct rect *need,
                      const struct gauss *kx, const struct gauss *ky);
/* The same with output cell (x, y) at OUTS[k][(y - OY) OSTRIDE + x - OX]
 * (NEED's cells only, within those bounds); DONE (or NULL) is told of
 * the rows as every plane of them is made (smooth.h). */
int gauss_blur_into(const float *const *ins, float *const *outs, int np,
                    const struct grid *g, const struct rect *need,
                    const struct gauss *kx, const struct gauss *ky,
                    size_t ostride, int ox, int oy, struct rows_done *done);
int gauss_blur(const float *in, float *out, const struct grid *g,
               const struct rect *need, const struct gauss *kx,
               const struct gauss *ky);

/* OUT = IN blurred round on the ground (method.md 3b): each region row Y
 * within NEED (NULL: all) by the Gaussian of SY[Y] pixels along y (the
 * rows around it), then that row by the one of SX[Y] pixels along x;
 * borders as gauss_blur.  SX, SY: one width per region row. */
int gauss_blur_rows(const float *in, float *out, const struct grid *g,
                    const struct rect *need, const double *sx,
                    const double *sy);

#endif
