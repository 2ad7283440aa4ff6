/* smooth_recursive.c - O(1) per pixel: Deriche's fourth-order recursive
 * Gaussian (Deriche 1993), a causal and an anticausal part, each a sum of
 * two pairs of complex-conjugate exponentials, run as first-order complex
 * recursions in double precision (in float these filters break down at
 * large sigma: their poles approach 1), along x and then y.  With sigma
 * scaled into the coefficients its impulse response is within about
 * 1e-4 of the Gaussian's peak at every sigma (Getreuer 2013, "A Survey of
 * Gaussian Convolution Algorithms", IPOL); it is normalised to unit DC
 * gain.  Scales under 3 pixels, whose exact kernels have at most 25 taps,
 * use those instead.
 *
 * Borders: each line is extended by half-sample reflection, repeated when
 * the line is short, by 6 sigma + 16 samples each side before filtering,
 * and each recursion starts in the steady state of its first sample, so
 * the start-up transient has died out by the time it reaches the raster.
 * A recursive filter's reach is infinite; blocks anchored to the raster
 * (blur_plane) make it finite, so that tiles agree with the whole render
 * bit for bit. */
#include <complex.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "exshade.h"
#include "mem.h"
#include "gauss.h"
#include "smooth.h"

#define EXACT_BELOW 3.0      /* sigma (px) under which the kernel is used */
#define STRIP 128            /* columns filtered together along y */

/* h(n) = sum_k Re(alpha_k z_k^|n|) over two poles z_k (and, through Re,
 * their conjugates), for all n: the causal part takes n >= 0, the
 * anticausal n >= 1. */
struct deriche {
	double complex z[2], alpha[2];
	int pad;
};

static struct deriche deriche_coefficients(double sigma)
{
	/* Deriche's fit of the unit Gaussian: (a0 cos w0 t + a1 sin w0 t)
	 * e^(-b0 t) + (c0 cos w1 t + c1 sin w1 t) e^(-b1 t), t = n / sigma;
	 * a cos + b sin = Re((a - i b) e^(i w t)). */
	static const double a0 = 1.6800, a1 = 3.7350, b0 = 1.7830, w0 = 0.6318,
	                    c0 = -0.6803, c1 = -0.2598, b1 = 1.7230, w1 = 1.9970;
	struct deriche d;
	d.z[0] = cexp((-b0 + w0 * I) / sigma);
	d.z[1] = cexp((-b1 + w1 * I) / sigma);
	d.alpha[0] = a0 - a1 * I;
	d.alpha[1] = c0 - c1 * I;
	/* DC gain h(0) + 2 sum_{n>=1} h(n) = sum Re(alpha (1 + z) / (1 - z)). */
	double gain = 0;
	for (int k = 0; k < 2; k++)
		gain += creal(d.alpha[k] * (1.0 + d.z[k]) / (1.0 - d.z[k]));
	for (int k = 0; k < 2; k++)
		d.alpha[k] /= gain;
	d.pad = (int)ceil(6.0 * sigma) + 16;
	return d;
}

/* The filter over N values of V, in place, each a vector of M doubles (M =
 * 1 for a row, STRIP columns along y); CAUSAL holds N x M doubles. */
static void deriche_run(double *v, double *causal, int n, int m,
                        const struct deriche *c)
{
	const double complex z0 = c->z[0], z1 = c->z[1], a0 = c->alpha[0],
	                     a1 = c->alpha[1];
	for (int j = 0; j < m; j++) {
		/* u_k[i] = x[i] + z_k u_k[i-1]; causal[i] = Re sum alpha_k u_k[i],
		 * from the steady state of a constant x[0]. */
		double x0 = v[j];
		double complex u0 = x0 / (1.0 - z0), u1 = x0 / (1.0 - z1);
		for (int i = 0; i < n; i++) {
			double x = v[(size_t)i * m + j];
			u0 = x + z0 * u0;
			u1 = x + z1 * u1;
			causal[(size_t)i * m + j] = creal(a0 * u0 + a1 * u1);
		}
		/* s_k[i] = x[i+1] + z_k s_k[i+1]; the anticausal part is
		 * Re sum alpha_k z_k s_k[i]. */
		double xn = v[(size_t)(n - 1) * m + j];
		double complex s0 = xn / (1.0 - z0), s1 = xn / (1.0 - z1);
		double next = xn;
		for (int i = n - 1; i >= 0; i--) {
			double *x = v + (size_t)i * m + j;
			s0 = next + z0 * s0;
			s1 = next + z1 * s1;
			next = *x;
			*x = causal[(size_t)i * m + j] +
			     creal(a0 * z0 * s0 + a1 * z1 * s1);
		}
	}
}

static int floor_div(int a, int b)
{
	return a >= 0 ? a / b : -((-a + b - 1) / b);
}

/* Blocks of B = P samples, anchored at raster position 0: the recursion
 * for block k runs over [kB - P, (k+1)B + P) from a steady start, so a
 * pixel's value depends only on the raster within 2P of it, whatever the
 * region.  That costs 3 recursions per sample, and makes tiles agree with
 * the whole render bit for bit. */
static int blur_plane(const float *in, float *out, float *tmp,
                      const struct grid *g, const struct deriche *c)
{
	int failed = 0, p = c->pad, B = c->pad, len = B + 2 * p, w = g->w,
	    h = g->h;
#pragma omp parallel
	{
		double *line = malloc(sizeof(double) * (size_t)len * STRIP * 2);
		double *causal = line ? line + (size_t)len * STRIP : NULL;
		if (!line) {
#pragma omp atomic write
			failed = 1;
		}
#pragma omp for schedule(static)
		for (int y = 0; y < h; y++) {
			if (!line)
				continue;
			const float *r = in + (size_t)y * w;
			float *o = tmp + (size_t)y * w;
			int k0 = floor_div(g->x0, B), k1 = floor_div(g->x0 + w - 1, B);
			for (int k = k0; k <= k1; k++) {
				int start = k * B - p;
				for (int i = 0; i < len; i++)
					line[i] = r[grid_index(start + i - g->x0, g->x0, w,
					                       g->raster_w)];
				deriche_run(line, causal, len, 1, c);
				int a = k * B > g->x0 ? k * B : g->x0;
				int e = (k + 1) * B < g->x0 + w ? (k + 1) * B : g->x0 + w;
				for (int x = a; x < e; x++)
					o[x - g->x0] = (float)line[x - start];
			}
		}
#pragma omp for schedule(static)
		for (int x0 = 0; x0 < w; x0 += STRIP) {
			if (!line)
				continue;
			int m = w - x0 < STRIP ? w - x0 : STRIP;
			int k0 = floor_div(g->y0, B), k1 = floor_div(g->y0 + h - 1, B);
			for (int k = k0; k <= k1; k++) {
				int start = k * B - p;
				for (int i = 0; i < len; i++) {
					const float *r = tmp + (size_t)grid_index(start + i - g->y0,
					                     g->y0, h, g->raster_h) * w + x0;
					double *d = line + (size_t)i * m;
					for (int j = 0; j < m; j++)
						d[j] = r[j];
				}
				deriche_run(line, causal, len, m, c);
				int a = k * B > g->y0 ? k * B : g->y0;
				int e = (k + 1) * B < g->y0 + h ? (k + 1) * B : g->y0 + h;
				for (int y = a; y < e; y++) {
					float *o = out + (size_t)(y - g->y0) * w + x0;
					const double *d = line + (size_t)(y - start) * m;
					for (int j = 0; j < m; j++)
						o[j] = (float)d[j];
				}
			}
		}
		free(line);
	}
	if (failed) {
		error_set("out of memory");
		return -1;
	}
	return 0;
}

struct recursive {
	struct grid g;
	float *tmp;          /* scratch of the exact kernel, for small sigma */
};


/* Scales done with the exact kernel instead: small ones (see above), and
 * those whose recursion would run longer than the raster is wide many
 * times over (the exact kernel is then folded to the raster's size). */
static int recursive_exact(double sigma, int rw, int rh)
{
	int side = rw > rh ? rw : rh;
	return sigma < EXACT_BELOW || 6.0 * sigma + 16 > 2.0 * side;
}

static void *recursive_start(const struct grid *g, const double *sigma,
                             int b)
{
	(void)sigma;
	(void)b;
	struct recursive *s = malloc(sizeof *s);
	if (!s) {
		error_set("out of memory");
		return NULL;
	}
	s->g = *g;
	if (!(s->tmp = mem_alloc(sizeof(float) * (size_t)g->w * (size_t)g->h))) {
		free(s);
		return NULL;
	}
	return s;
}

static int recursive_scale(void *state, const struct field *base,
                           const struct field *prev, double sigma_prev,
                           double sigma, const struct rect *need,
                           struct field *out)
{
	(void)prev;
	(void)sigma_prev;
	struct recursive *s = state;
	if (recursive_exact(sigma, s->g.raster_w, s->g.raster_h))
		return smooth_exact_field(base, sigma, &s->g, need, out);
	struct deriche c = deriche_coefficients(sigma);
	int rc = blur_plane(base->p, out->p, s->tmp, &s->g, &c);
	if (rc == 0)
		rc = blur_plane(base->q, out->q, s->tmp, &s->g, &c);
	if (rc == 0 && base->w)
		rc = blur_plane(base->w, out->w, s->tmp, &s->g, &c);
	return rc;
}

static void recursive_stop(void *state)
{
	struct recursive *s = state;
	if (s)
		mem_release(s->tmp);
	free(s);
}

static int recursive_halo(const double *sigma, int b, int rw, int rh)
{
	int h = 0;
	for (int i = 1; i <= b; i++) {
		double s = sigma[i];
		int hi = recursive_exact(s, rw, rh) ? smooth_exact_halo(s)
		                                     : 2 * ((int)ceil(6.0 * s) + 16);
		h = hi > h ? hi : h;
	}
	return h;
}

static double recursive_cost(double sigma)
{
	(void)sigma;
	return 1.0;
}

static void recursive_describe(double sigma, int rw, int rh, char *buf,
                               size_t n)
{
	if (sigma < EXACT_BELOW)
		snprintf(buf, n, "exact kernel (sigma under %g px)", EXACT_BELOW);
	else if (recursive_exact(sigma, rw, rh))
		snprintf(buf, n, "exact kernel (the recursion would be longer than "
		         "twice the raster)");
	else
		snprintf(buf, n, "recursive, blocks of %d px", (int)ceil(6.0 * sigma) + 16);
}

const struct smooth_method smooth_recursive = {
	.name = "recursive",
	.summary = "fourth-order recursive Gaussian (Deriche) in double, O(1) "
	           "per pixel; exact kernel below 3 px",
	.start = recursive_start,
	.scale = recursive_scale,
	.stop = recursive_stop,
	.cost = recursive_cost,
	.halo = recursive_halo,
	.describe = recursive_describe,
};
