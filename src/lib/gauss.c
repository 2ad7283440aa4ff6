/* gauss.c - sampled Gaussian blur with reflecting borders. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#ifdef _OPENMP
#include <omp.h>
#endif

#include "exshade.h"
#include "gauss.h"
#include "mem.h"
#include "team.h"

int gauss_kernel(double sigma, float **kern)
{
	int r = (int)ceil(4.0 * sigma);
	float *k = malloc(sizeof(float) * (size_t)(2 * r + 1));
	if (!k) {
		error_set("out of memory");
		return -1;
	}
	double sum = 0;
	for (int i = -r; i <= r; i++)
		sum += exp(-0.5 * (i / sigma) * (i / sigma));
	for (int i = -r; i <= r; i++)
		k[i + r] = (float)(exp(-0.5 * (i / sigma) * (i / sigma)) / sum);
	*kern = k;
	return r;
}

int gauss_make(double sigma, int n, struct gauss *g)
{
	double R = ceil(4.0 * sigma);
	g->k = NULL;
	if (R <= n) {
		g->r = gauss_kernel(sigma, &g->k);
		return g->r < 0 ? -1 : 0;
	}
	/* Folded: offsets -n..n, the weight of offset n (the same cell as -n
	 * on the period) split between the two ends to keep it symmetric. */
	g->r = n;
	g->k = malloc(sizeof(float) * (size_t)(2 * n + 1));
	double *G = malloc(sizeof(double) * (size_t)(2 * n));
	if (!g->k || !G) {
		free(g->k);
		free(G);
		g->k = NULL;
		error_set("out of memory");
		return -1;
	}
	double sum = 0;
	for (int d = -n; d < n; d++) {
		double v = 0;
		if (sigma < n) {         /* direct: the truncated kernel, folded */
			long m0 = (long)floor((-R - d) / (2.0 * n)),
			     m1 = (long)ceil((R - d) / (2.0 * n));
			for (long m = m0; m <= m1; m++) {
				double t = d + 2.0 * n * m;
				if (fabs(t) <= R)
					v += exp(-0.5 * (t / sigma) * (t / sigma));
			}
		} else {                 /* Poisson summation */
			v = 1.0;
			for (int k = 1; k < 64; k++) {
				double a = exp(-M_PI * M_PI * sigma * sigma * k * k /
				               (2.0 * n * n));
				if (a < 1e-17)
					break;
				v += 2.0 * a * cos(M_PI * k * d / n);
			}
		}
		G[d + n] = v;
		sum += v;
	}
	for (int d = -n + 1; d < n; d++)
		g->k[d + n] = (float)(G[d + n] / sum);
	g->k[0] = g->k[2 * n] = (float)(G[0] / sum / 2);
	free(G);
	return 0;
}

void gauss_free(struct gauss *g)
{
	free(g->k);
	g->k = NULL;
}

/* The inner loops of the blur, one variant per vector width: a vector
 * wider than the machine's is split by the compiler through memory, which
 * made the AVX2 clone of one 16-float loop five times slower than the
 * AVX-512 one. */
struct convolver {
	/* OUT[x] = sum_t k[t] SRC[x + t - r], x = 0..n-1; SRC[j] for j in
	 * -r..n-1+r must be readable */
	void (*row)(const float *restrict src, float *restrict out, int n,
	            const float *restrict kern, int r);
	/* one output row along y: OUT = sum_t k[t] ROWS[t] (2r + 1 rows) */
	void (*rows)(const float *const *rows, float *restrict out, int n,
	             const float *restrict kern, int r);
	/* four: O[m] about ROWS[r + m] (2r + 4 rows) */
	void (*rows4)(const float *const *rows, float *const *o, int n,
	              const float *restrict kern, int r);
};

typedef float vf4 __attribute__((vector_size(16)));
#define VARIANT base
#define VEC vf4
#define TARGET
#include "convolve_variant.h"

#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
typedef float vf8 __attribute__((vector_size(32)));
typedef float vf16 __attribute__((vector_size(64)));
#define VARIANT avx2
#define VEC vf8
#define TARGET __attribute__((target("avx2")))
#include "convolve_variant.h"
#define VARIANT avx512
#define VEC vf16
#define TARGET __attribute__((target("avx512f")))
#include "convolve_variant.h"
#endif

/* The widest variant the CPU runs (a test of a word libgcc fills at
 * load time). */
static const struct convolver *convolver(void)
{
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
	if (__builtin_cpu_supports("avx512f"))
		return &convolver_avx512;
	if (__builtin_cpu_supports("avx2"))
		return &convolver_avx2;
#endif
	return &convolver_base;
}

/* PAD[i - LO] for columns i in [A, B) of region row ROW: the row's own
 * cell inside the region, else the reflected, clamped one. */
static void pad_columns(const float *row, const struct grid *g, int a, int b,
                        int lo, float *pad)
{
	int w = g->w;
	for (int i = a; i < b; i++)
		pad[i - lo] = i >= 0 && i < w ? row[i]
		                       : row[grid_index(i, g->x0, w, g->raster_w)];
}

/* The x pass of input row T (reflected, clamped) into O: columns
 * XA - RX .. XA + NW - 1 + RX of it, the cells [XL, XR) straight from the
 * row, those nearer its ends than RX from a padded copy (PAD) of the
 * columns they read. */
static void x_pass_row(const struct convolver *cv, const float *in,
                       const struct grid *g, int t, int xa, int nw,
                       const struct gauss *kx, int xl, int xr, float *pad,
                       float *o)
{
	int rx = kx->r, lo = xa - rx;
	const float *row =
	    in + (size_t)grid_index(t, g->y0, g->h, g->raster_h) * g->w;
	if (xr > xl)
		cv->row(row + xa + xl, o + xl, xr - xl, kx->k, rx);
	if (xl > 0)
		pad_columns(row, g, lo, xa + xl + rx, lo, pad);
	if (xr < nw)
		pad_columns(row, g, xa + xr - rx, xa + nw + rx, lo, pad);
	if (xl > 0)
		cv->row(pad + rx, o, xl, kx->k, rx);
	if (xr < nw)
		cv->row(pad + rx + xr, o + xr, nw - xr, kx->k, rx);
}

/* A work item is a run of output rows, made top to bottom, four at a
 * time: the x pass of each input row goes into a ring of 2r + 4 rows,
 * once, and the y pass reads the ring while it is in cache; no
 * raster-sized scratch is needed.  Runs of at most RUN_MAX rows, fewer
 * where that leaves too few items to share among the threads (the floats
 * are the same either way).  128 rather than 256: the rows a run makes
 * are still in cache when rows_done shades them (b = 9 on 8192^2 with 2
 * threads, best and median of 6 runs: 1.92 and 2.09 s against 2.21 and
 * 2.33 s; b = 13, of 5: 2.83 and 3.04 s against 2.90 and 3.24 s).
 * Four rows at a time rather than two (convolve_rows4 loads each ring row
 * once for four outputs): b = 9, medians of 8 and of 6 alternated runs,
 * 1.32 and 1.38 s against 1.375 and 1.42 s; b = 13, of 6 and of 8, 1.96
 * and 2.06 s against 1.955 and 2.16 s. */
#define RUN_MAX 128
#define RUN_MIN 32

/* The floats from one ring row to the next, at least NW: an odd number of
 * 64-byte lines, so that the rows' cells of a column fall in different
 * sets of the first-level cache.  A stride of a multiple of 4 KiB (a
 * span 2048 wide, as a tile's core is) put the rows the y pass reads in
 * one set, more than its ways: at r = 12 that pass took 1.8 times as
 * long in a microbenchmark. */
static size_t ring_stride(int nw)
{
	size_t lines = ((size_t)nw + 15) / 16;
	return (lines | 1) * 16;
}

int gauss_blur_into(const float *const *ins, float *const *outs, int np,
                    const struct grid *g, const struct rect *need,
                    const struct gauss *kx, const struct gauss *ky,
                    size_t ostride, int ox, int oy, struct rows_done *done)
{
	int failed = 0, w = g->w, r = ky->r, rx = kx->r;
	const struct convolver *cv = convolver();
	struct rect all = { 0, 0, w, g->h };
	const struct rect *n = need ? need : &all;
	int xa = n->x0, nw = n->x1 - n->x0, ya = n->y0, nh = n->y1 - n->y0;
	if (nw <= 0 || nh <= 0)
		return 0;
#ifdef _OPENMP
	int nt = omp_get_max_threads();
#else
	int nt = 1;
#endif
	/* With DONE, a work item makes every plane of its run, so that the
	 * rows can be handed over. */
	int items_per_run = done ? 1 : np, planes_per_item = done ? np : 1;
	long run = (long)nh * items_per_run / (4L * nt);
	run = run > RUN_MAX ? RUN_MAX : run < RUN_MIN ? RUN_MIN : run;
	/* the ring holds the 2r + 4 rows four output rows read */
	int nruns = (int)((nh + run - 1) / run), ring = 2 * r + 4;
	/* Each thread's ring and padded row, in one buffer of the pool: made
	 * once per run, not faulted in afresh at every call. */
	size_t rs = ring_stride(nw);
	size_t per = (rs * ring + (size_t)(nw + 2 * rx) + 15) / 16 * 16;
	float *scratch = mem_alloc(sizeof(float) * per * (size_t)nt);
	if (!scratch)
		return -1;
	/* The cells [xl, xr) of the x pass that read no column past the
	 * region's ends. */
	int xl = rx - xa > 0 ? rx - xa : 0, xr = w - xa - rx;
	xl = xl < nw ? xl : nw;
	xr = xr < nw ? xr : nw;
	xr = xr > xl ? xr : xl;
#pragma omp parallel
	{
#ifdef _OPENMP
		int id = omp_get_thread_num();
#else
		int id = 0;
#endif
		bool own = id >= nt;
		float *buf = own ? malloc(sizeof(float) * per) : scratch + per * id;
		float *pad = buf ? buf + rs * ring : NULL;
		const float **rows = malloc(sizeof(float *) * (size_t)ring);
		if (!buf || !rows) {
#pragma omp atomic write
			failed = 1;
		}
#pragma omp for schedule(dynamic, 1) nowait
		for (int it = 0; it < items_per_run * nruns; it++) {
			team_side_step(TIMING_SMOOTH);
			if (!buf || !rows)
				continue;
			int s = it % nruns;
			int y0 = ya + s * (int)run;
			int y1 = y0 + run < ya + nh ? y0 + (int)run : ya + nh;
			for (int pk = 0; pk < planes_per_item; pk++) {
				int c = it / nruns + pk;    /* the plane */
				const float *in = ins[c];
				float *out = outs[c];
				/* input row t is in slot (t - y0 + r) mod ring */
#define SLOT(t) (buf + (size_t)(((t) - y0 + r) % ring) * rs)
				for (int t = y0 - r; t < y0 + r; t++)
					x_pass_row(cv, in, g, t, xa, nw, kx, xl, xr, pad, SLOT(t));
				for (int y = y0, m; y < y1; y += m) {
					float *o = out + (size_t)(y - oy) * ostride + (xa - ox);
					m = y1 - y >= 4 ? 4 : 1;  /* the last rows of a run singly */
					for (int t = y + r; t < y + r + m; t++)
						x_pass_row(cv, in, g, t, xa, nw, kx, xl, xr, pad, SLOT(t));
					for (int k = 0; k < 2 * r + m; k++)
						rows[k] = SLOT(y - r + k);
					if (m == 4) {
						float *const os[4] = { o, o + ostride, o + 2 * ostride,
							                   o + 3 * ostride };
						cv->rows4(rows, os, nw, ky->k, r);
					} else {
						cv->rows(rows, o, nw, ky->k, r);
					}
				}
#undef SLOT
			}
			if (done)
				done->fn(done->data, y0, y1);
		}
		if (own)
			free(buf);
		free(rows);
	}
	mem_release(scratch);
	if (failed) {
		error_set("out of memory");
		return -1;
	}
	if (done)
		done->called = true;
	return 0;
}

int gauss_blur_planes(const float *const *ins, float *const *outs, int np,
                      const struct grid *g, const struct rect *need,
                      const struct gauss *kx, const struct gauss *ky)
{
	return gauss_blur_into(ins, outs, np, g, need, kx, ky, (size_t)g->w, 0, 0,
	                       NULL);
}

int gauss_blur(const float *in, float *out, const struct grid *g,
               const struct rect *need, const struct gauss *kx,
               const struct gauss *ky)
{
	return gauss_blur_planes(&in, &out, 1, g, need, kx, ky);
}

/* A kernel per row, made once for the rows that share a width. */
static int row_kernel(double sigma, int n, double *have, struct gauss *k)
{
	if (k->k && *have == sigma)
		return 0;
	gauss_free(k);
	*have = sigma;
	return gauss_make(sigma, n, k);
}

/* Column J (region index) of the y pass of one output row: the sum over
 * the row's kernel of the reflected, clamped rows, for a column outside
 * the span the row pass made (a reflection far past it: rare). */
static float column_y(const float *in, const struct grid *g, int y, int j,
                      const struct gauss *ky)
{
	float a = 0;
	for (int t = -ky->r; t <= ky->r; t++)
		a += ky->k[ky->r + t] *
		     in[(size_t)grid_index(y + t, g->y0, g->h, g->raster_h) * g->w + j];
	return a;
}

int gauss_blur_rows(const float *in, float *out, const struct grid *g,
                    const struct rect *need, const double *sx,
                    const double *sy)
{
	int failed = 0, w = g->w, h = g->h;
	const struct convolver *cv = convolver();
	struct rect all = { 0, 0, w, h };
	const struct rect *n = need ? need : &all;
	int xa = n->x0, nw = n->x1 - n->x0;
	if (nw <= 0 || n->y1 <= n->y0)
		return 0;
#pragma omp parallel
	{
		struct gauss kx = { 0 }, ky = { 0 };
		double hx = -1, hy = -1;
		float *span = NULL, *pad = NULL;
		const float **rows = NULL;
		int cap = -1;
		span = malloc(sizeof(float) * (size_t)w);
		if (!span) {
#pragma omp atomic write
			failed = 1;
		}
#pragma omp for schedule(dynamic, 8) nowait
		for (int y = n->y0; y < n->y1; y++) {
			team_side_step(TIMING_SMOOTH);
			if (!span)
				continue;
			if (row_kernel(sx[y], g->raster_w, &hx, &kx) < 0 ||
			    row_kernel(sy[y], g->raster_h, &hy, &ky) < 0) {
#pragma omp atomic write
				failed = 1;
				continue;
			}
			int r = ky.r, rx = kx.r;
			if (r > cap || !pad) {
				free(rows);
				free(pad);
				cap = r > cap ? r : cap;
				rows = malloc(sizeof(float *) * (size_t)(2 * cap + 1));
				pad = NULL;
			}
			float *np = realloc(pad, sizeof(float) * (size_t)(nw + 2 * rx));
			if (!rows || !np) {
#pragma omp atomic write
				failed = 1;
				continue;
			}
			pad = np;
			/* y first (3b: the rows around Y with Y's kernel), over the
			 * columns the x pass reads that lie in the region ... */
			int lo = xa - rx, hi = xa + nw + rx;
			int ia = lo < 0 ? 0 : lo, ib = hi > w ? w : hi;
			for (int k = 0; k <= 2 * r; k++)
				rows[k] = in + (size_t)grid_index(y + k - r, g->y0, h,
				                                  g->raster_h) * w + ia;
			cv->rows(rows, span + ia, ib - ia, ky.k, r);
			/* ... then that one row along x, with Y's kernel. */
			memcpy(pad + (ia - lo), span + ia, sizeof(float) * (size_t)(ib - ia));
			for (int i = lo; i < ia; i++) {
				int j = grid_index(i, g->x0, w, g->raster_w);
				pad[i - lo] = j >= ia && j < ib ? span[j]
				                                : column_y(in, g, y, j, &ky);
			}
			for (int i = ib; i < hi; i++) {
				int j = grid_index(i, g->x0, w, g->raster_w);
				pad[i - lo] = j >= ia && j < ib ? span[j]
				                                : column_y(in, g, y, j, &ky);
			}
			cv->row(pad + rx, out + (size_t)y * w + xa, nw, kx.k, rx);
		}
		gauss_free(&kx);
		gauss_free(&ky);
		free(span);
		free(pad);
		free(rows);
	}
	if (failed) {
		error_set("out of memory");
		return -1;
	}
	return 0;
}
