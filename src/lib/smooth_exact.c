/* smooth_exact.c - the reference: every scale blurred from the finest
 * normals with the sampled Gaussian truncated at 4 sigma. */
#include <math.h>
#include <stdlib.h>

#include "exshade.h"
#include "gauss.h"
#include "mem.h"
#include "smooth.h"

void smooth_row_widths(const struct grid *g, double sigma, const struct rect *n,
                       double *sx, double *sy)
{
	for (int y = n->y0; y < n->y1; y++) {
		sx[y] = sigma * ground_fx(g->gr, g->y0 + y);
		sy[y] = sigma * ground_fy(g->gr, g->y0 + y);
	}
}

/* Round on the ground where the factors change from row to row: each
 * row its own kernels (3b's per-row definition, y then x). */
static int exact_rows(const struct field *base, double sigma,
                      const struct grid *g, const struct rect *need,
                      struct field *out)
{
	struct rect all = { 0, 0, g->w, g->h };
	const struct rect *n = need ? need : &all;
	double *sx = malloc(sizeof(double) * 2 * (size_t)(g->h > 0 ? g->h : 1));
	if (!sx) {
		error_set("out of memory");
		return -1;
	}
	double *sy = sx + g->h;
	smooth_row_widths(g, sigma, n, sx, sy);
	int rc = gauss_blur_rows(base->p, out->p, g, n, sx, sy);
	if (rc == 0)
		rc = gauss_blur_rows(base->q, out->q, g, n, sx, sy);
	if (rc == 0 && base->w)
		rc = gauss_blur_rows(base->w, out->w, g, n, sx, sy);
	free(sx);
	return rc;
}

int smooth_exact_field(const struct field *base, double sigma,
                       const struct grid *g, const struct rect *need,
                       struct field *out, struct rows_done *done)
{
	if (!ground_square(g->gr) && !g->gr->uniform)
		return exact_rows(base, sigma, g, need, out);
	/* One kernel per axis: square pixels (section 3), or the same
	 * non-square pixels on every row (projected), separable as a whole. */
	struct gauss kx, ky = { 0 };
	if (gauss_make(sigma * ground_fx(g->gr, 0), g->raster_w, &kx) < 0)
		return -1;
	int rc = gauss_make(sigma * ground_fy(g->gr, 0), g->raster_h, &ky);
	const float *ins[3] = { base->p, base->q, base->w };
	float *outs[3] = { out->p, out->q, out->w };
	if (rc == 0)
		rc = gauss_blur_into(ins, outs, base->w ? 3 : 2, g, need, &kx, &ky,
		                     (size_t)g->w, 0, 0, done);
	gauss_free(&kx);
	gauss_free(&ky);
	return rc;
}

int smooth_exact_halo(double sigma)
{
	double r = ceil(4.0 * sigma);
	return r < 1e9 ? (int)r : 1000000000;
}

struct exact {
	struct grid g;
};

static void *exact_start(const struct grid *g, const double *sigma, int b)
{
	(void)sigma;
	(void)b;
	struct exact *s = malloc(sizeof *s);
	if (!s) {
		error_set("out of memory");
		return NULL;
	}
	s->g = *g;
	return s;
}

static int exact_scale(void *state, const struct field *base,
                       const struct field *prev, double sigma_prev,
                       double sigma, const struct rect *need,
                       struct field *out, struct rows_done *done)
{
	(void)prev;
	(void)sigma_prev;
	struct exact *s = state;
	return smooth_exact_field(base, sigma, &s->g, need, out, done);
}

static void exact_stop(void *state)
{
	free(state);
}

static double exact_cost(double sigma)
{
	return 1.0 + sigma;
}

static int exact_halo(const double *sigma, int b, const struct ground *gr)
{
	return smooth_exact_halo(ground_square(gr) ? sigma[b] : sigma[b] * gr->fmax);
}

const struct smooth_method smooth_exact = {
	.name = "exact",
	.summary = "sampled Gaussian to 4 sigma, from the finest normals "
	           "(the reference)",
	.start = exact_start,
	.scale = exact_scale,
	.stop = exact_stop,
	.cost = exact_cost,
	.halo = exact_halo,
};
