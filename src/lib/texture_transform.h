/* texture_transform.h - the fractional Laplacian of texture shading on a
 * grid, by FFTW's DCTs in single precision (see texture.h for the
 * formula): rows DCT-II, columns DCT-II, the weights, columns DCT-III,
 * rows DCT-III, in double, the grid in float between them. */
#ifndef TEXTURE_TRANSFORM_H
#define TEXTURE_TRANSFORM_H

#include <stddef.h>

/* The weights of a W x H grid: T = Z factor (sx[kc] + sy[kr])^power,
 * T[0][0] = 0, with the DCTs' 1 / (4 W H) in the factor. */
struct texture_operator {
	int w, h;
	double *sx, *sy;     /* S(kc) and S(kr) (texture_axis()) */
	double power;        /* alpha / 2 */
	double factor;       /* (2 pi)^alpha / (4 W H) */
};

/* 0, or -1 with error_set(). */
int texture_operator_init(struct texture_operator *op, int w, int h,
                          double alpha, double dx, double dy);
void texture_operator_free(struct texture_operator *op);
/* The weight of coefficient (KR, KC), with the normalisation. */
double texture_operator_weight(const struct texture_operator *op, int kr,
                               int kc);

/* Writes row I of the input (W floats) into ROW, a buffer of the
 * thread. */
typedef void (*texture_row_source)(void *arg, int i, float *row);
/* Receives row I of the result (W floats, in a buffer of the thread). */
typedef void (*texture_row_sink)(void *arg, int i, const float *row);

/* The operator OP applied to the grid G (rows STRIDE floats apart) in
 * place, except that each row of the input is taken from SOURCE (when
 * not NULL) rather than G, and the last pass (the rows' DCT-III) is made
 * for rows R0 .. R1 - 1 only, each to SINK instead of G.  0, or -1 with
 * error_set(). */
int texture_transform(float *g, size_t stride,
                      const struct texture_operator *op,
                      texture_row_source source, int r0, int r1,
                      texture_row_sink sink, void *arg);

/* Bytes texture_transform() allocates on THREADS threads for a W x H
 * grid. */
size_t texture_transform_bytes(int w, int h, int threads);

/* FFTW's planner is not thread-safe: these make and destroy a plan under
 * one lock, for any caller in the library: HOWMANY DCTs of N values
 * interleaved in BUF (value i of transform b at i * HOWMANY + b), KIND
 * FFTW_REDFT10 or FFTW_REDFT01, in place.  The plans are made with
 * FFTW_ESTIMATE, so they do not depend on timings: the same sizes and
 * alignments give the same plan, hence the same floats. */
struct fftw_plan_s;
struct fftw_plan_s *texture_plan_r2r(int n, int howmany, double *buf,
                                     int kind);
void texture_plan_destroy(struct fftw_plan_s *p);

#endif
