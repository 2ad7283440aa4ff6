/* smooth_pyramid.c - the default smoothing: a Gaussian pyramid.
 *
 * Level L samples the field every 2^L pixels.  It is made from level L-1
 * by Burt and Adelson's REDUCE: the 5-tap binomial [1 4 6 4 1]/16
 * (variance 1 in level L-1 pixels), then every other sample.  In full
 * resolution pixels level L therefore carries the blur variance
 *     V_L = 1 + 4 + ... + 4^(L-1) = (4^L - 1) / 3.
 * A scale sigma is taken at the coarsest level L that still leaves a
 * residual Gaussian of at least 1.5 level pixels; that residual is applied
 * exactly there, and the result is brought back to full resolution with
 * the cubic B-spline, which adds a known variance of 4^L / 3.  So
 *     sigma_r^2 = (sigma^2 - V_L - 4^L / 3) / 4^L            (level px)
 * and the total variance is sigma^2 exactly.  Scales with L = 0 (sigma
 * below about 3.4 px) are blurred at full resolution with the sampled
 * Gaussian, each from the one before: sigma_{i+1}^2 = 2 sigma_i^2, so the
 * increment is a Gaussian of width sigma_i, a kernel of 8 sigma_i + 1 taps
 * instead of 8 sigma_{i+1} + 1.
 *
 * Borders: level 1 is computed from the finest field with the reference's
 * half-sample reflection at the raster's edges, over a domain that extends
 * past the region held in memory by a margin where the region meets the
 * raster's edge (and stops at the region's other ends); levels 2 and up
 * clamp at that domain's edge, and the margin and the halo are wide
 * enough that nothing from there reaches a pixel the renderer keeps.
 * The domain starts at a multiple of 2^Lmax in raster coordinates, so
 * every level's samples sit at the same raster positions whatever the
 * region: tiles of a raster give bit for bit the pixels of the whole
 * render.
 *
 * Round on the ground (method.md 3b), where a scale is SX(r) = sigma
 * fx(r) pixels wide along x and SY(r) = sigma fy(r) along y: the level L
 * is the one of the narrowest width anywhere on the raster (sigma fmin),
 * shared by both axes and all rows, and the residual blur at that level
 * is made per direction and per level row from that row's own widths,
 *     r_x(j)^2 = (SX(Y_j)^2 - V_L - 4^L / 3) / 4^L     (Y_j: its raster row)
 * and likewise along y, so that each direction's variance is its target
 * (the widths change slowly from row to row, so a level row's own width
 * stands for the rows it feeds).  Square pixels take the code above as
 * it always was.
 */
#include <limits.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "exshade.h"
#include "gauss.h"
#include "mem.h"
#include "smooth.h"
#include "smooth_pyramid.h"
#include "team.h"

#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
#define HOT __attribute__((target_clones("avx512f", "avx2", "default")))
#else
#define HOT
#endif

#define MIN_RESIDUAL 1.5
#define MAX_LEVEL 24

/* The residual (level px) at level L >= 1 for a full-resolution width
 * SIGMA: pyramid_level's formula. */
static double residual_at(double sigma, int L)
{
	double s = ldexp(1.0, 2 * L);
	double v = sigma * sigma / s - (s - 1) / (3 * s) - 1.0 / 3.0;
	return sqrt(v > 0 ? v : 0);
}

int pyramid_level(double sigma, double *residual)
{
	int L = 0;
	double r2 = sigma * sigma;
	for (int l = 1; l <= MAX_LEVEL; l++) {
		double s = ldexp(1.0, 2 * l); /* 4^l */
		double v = sigma * sigma / s - (s - 1) / (3 * s) - 1.0 / 3.0;
		if (v < MIN_RESIDUAL * MIN_RESIDUAL)
			break;
		L = l;
		r2 = v;
	}
	*residual = sqrt(r2);
	return L;
}

/* Reach (full resolution pixels) of a pyramid scale: the residual kernel
 * (ceil(4 r) level samples), the B-spline (2 samples) and the REDUCE
 * chain below level L (2^(L+1) - 2 pixels), rounded up to whole
 * samples; one sample less measurably breaks seamless tiles. */
static long scale_margin(int L, double residual)
{
	return (long)((int)ceil(4.0 * residual) + 4) << L;
}

/* The level of scale SIGMA on ground GR (from its narrowest width) and
 * the largest residual anywhere (level px), which bounds its reach. */
static int level_of(double sigma, const struct ground *gr, double *res)
{
	if (ground_square(gr))
		return pyramid_level(sigma, res);
	int L = pyramid_level(sigma * gr->fmin, res);
	if (L > 0)
		*res = residual_at(sigma * gr->fmax, L);
	return L;
}

/* Whether scale SIGMA uses the pyramid on raster GR: when its reach is
 * more than the raster itself, the exact blur is cheaper anyway. */
static int use_pyramid(double sigma, const struct ground *gr, int *level,
                       double *res)
{
	*level = level_of(sigma, gr, res);
	long side = gr->rw > gr->rh ? gr->rw : gr->rh;
	return *level > 0 && scale_margin(*level, *res) <= side;
}

/* Width of the Gaussian that takes a field blurred by SIGMA_PREV to
 * SIGMA (sigma_prev for the sqrt 2 steps of the scales), computed one way
 * for the blur and for the reach it needs. */
static double increment(double sigma_prev, double sigma)
{
	return sqrt(sigma * sigma - sigma_prev * sigma_prev);
}

/* Whether a full-resolution scale SIGMA is blurred from SIGMA_PREV (by
 * the increment) rather than from the finest field.  Square pixels:
 * always.  Else only while the increment is at least a pixel wide in
 * both directions: a sampled Gaussian much narrower than a pixel has
 * much less than its variance (0.03 px^2 instead of 0.12 at 0.35 px, a
 * raster in degrees at 70 degrees north-south), and a chain of them
 * falls short of the scale's width. */
static bool chains(double sigma_prev, double sigma, const struct ground *gr)
{
	return ground_square(gr) || increment(sigma_prev, sigma) * gr->fmin >= 1.0;
}

/* The reach of scale I's blur when it is blurred at full resolution
 * from scale I-1 (both at level 0, as pyramid_scale chains them): the
 * increment's kernel radius; 0 when scale I does not chain. */
static long chain_reach(const double *sigma, int i, const struct ground *gr)
{
	double r;
	if (i < 2 || level_of(sigma[i - 1], gr, &r) != 0 ||
	    level_of(sigma[i], gr, &r) != 0 || !chains(sigma[i - 1], sigma[i], gr))
		return 0;
	double inc = increment(sigma[i - 1], sigma[i]);
	return smooth_exact_halo(ground_square(gr) ? inc : inc * gr->fmax);
}

/* One axis of the pyramid domain. */
struct axis {
	int x0, n, nr;       /* region start and length, raster length */
	long origin;         /* raster position of sample 0 of every level */
	int len[MAX_LEVEL + 1]; /* samples per level; len[0] = n */
};

struct pyramid {
	struct grid g;
	/* The full-resolution scales' grid: G, or after prepare_rows a part
	 * of it (smooth.h). */
	struct grid fine;
	struct ground gr;    /* the raster's ground (G's, or square) */
	int lmax, level, nch;
	struct axis ax, ay;
	float *cur[3];       /* the field at `level` (1..lmax), per channel */
	float *blurred, *utmp;
	double full_sigma;   /* blur of the last full-resolution scale made */
	/* Scales and, for each, how far beyond what the renderer needs its
	 * full-resolution result must reach: the next scales start from it. */
	int b;
	double sigma[XS_MAX_SCALES + 1];
	int reach[XS_MAX_SCALES + 1];
	int *ix, *iy;        /* REDUCE input indices */
	/* B-spline weights per phase of level L: wts + 2^L - 1, 2^L of them */
	float (*wts)[4];
	/* Scales kept at their level (smooth.h's coarse scales), by index. */
	struct {
		int level;
		int x0, y0, w, h;  /* the level samples kept: [x0, x0 + w) .. */
		float *c[3];
	} kept[XS_MAX_SCALES + 1];
};

static const float binom[5] = { 1 / 16.f, 4 / 16.f, 6 / 16.f, 4 / 16.f,
                                1 / 16.f };

static long floor_div(long a, long b)
{
	return a >= 0 ? a / b : -((-a + b - 1) / b);
}

/* The domain along one axis: the region, rounded out to whole samples of
 * level LMAX, and MARGIN more past each end of the region that is an end
 * of the raster: there the reference's reflection gives true values,
 * which the pixels near the raster's edge read.  Past an end inside the
 * raster a margin would hold only values made from the region's clamped
 * edge, which the halo already keeps away from every kept pixel
 * (smooth.h). */
static void axis_plan(struct axis *a, int x0, int n, int nr, long margin,
                      int lmax)
{
	long step = 1L << lmax;
	a->x0 = x0;
	a->n = n;
	a->nr = nr;
	a->origin = floor_div(x0 - (x0 == 0 ? margin : 0), step) * step;
	long last = x0 + n - 1 + (x0 + n >= nr ? margin : 0);
	long top = floor_div(last - a->origin + step - 1, step);
	a->len[0] = n;
	for (int l = 1; l <= lmax; l++)
		a->len[l] = (int)((top << (lmax - l)) + 1);
}

/* Cubic B-spline weights at fraction T of a level pixel, for samples
 * k-1, k, k+1, k+2. */
static void bspline(double t, float w[4])
{
	double u = 1 - t;
	w[0] = (float)(u * u * u / 6);
	w[1] = (float)((3 * t * t * t - 6 * t * t + 4) / 6);
	w[2] = (float)((-3 * t * t * t + 3 * t * t + 3 * t + 1) / 6);
	w[3] = (float)(t * t * t / 6);
}

static void pyramid_free(struct pyramid *s)
{
	if (!s)
		return;
	for (int c = 0; c < 3; c++) {
		mem_release(s->cur[c]);
		for (int i = 0; i <= XS_MAX_SCALES; i++)
			mem_release(s->kept[i].c[c]);
	}
	mem_release(s->blurred);
	mem_release(s->utmp);
	free(s->ix);
	free(s->iy);
	free(s->wts);
	free(s);
}

static long pyramid_margin(const double *sigma, int b, const struct ground *gr,
                           int *lmax)
{
	long margin = 0;
	*lmax = 0;
	for (int i = 1; i <= b; i++) {
		int L;
		double r;
		if (use_pyramid(sigma[i], gr, &L, &r)) {
			*lmax = L > *lmax ? L : *lmax;
			long m = scale_margin(L, r);
			margin = m > margin ? m : margin;
		}
	}
	return margin;
}

static void *pyramid_start(const struct grid *g, const double *sigma, int b)
{
	struct pyramid *s = calloc(1, sizeof *s);
	if (!s) {
		error_set("out of memory");
		return NULL;
	}
	s->g = *g;
	s->fine = *g;
	if (g->gr)
		s->gr = *g->gr;
	else
		ground_init(&s->gr, g->raster_w, g->raster_h, NULL, NULL);
	s->b = b;
	for (int i = 0; i <= b; i++)
		s->sigma[i] = sigma[i];
	/* Full-resolution scales (L = 0) are chained: scale i feeds i + 1,
	 * so it must reach as far beyond what is kept as all the later
	 * increments' kernels together. */
	for (int i = b; i >= 1; i--) {
		long next = i < b ? chain_reach(sigma, i + 1, &s->gr) : 0;
		s->reach[i] = next ? s->reach[i + 1] + (int)next : 0;
	}
	long margin = pyramid_margin(sigma, b, &s->gr, &s->lmax);
	if (s->lmax == 0)
		return s;
	axis_plan(&s->ax, g->x0, g->w, g->raster_w, margin, s->lmax);
	axis_plan(&s->ay, g->y0, g->h, g->raster_h, margin, s->lmax);
	int n1x = s->ax.len[1], n1y = s->ay.len[1];
	s->ix = malloc(sizeof(int) * 5 * (size_t)n1x);
	s->iy = malloc(sizeof(int) * 5 * (size_t)n1y);
	s->wts = malloc(sizeof(float[4]) << (s->lmax + 1));
	if (!s->ix || !s->iy || !s->wts) {
		pyramid_free(s);
		error_set("out of memory");
		return NULL;
	}
	for (int L = 0; L <= s->lmax; L++)
		for (int ph = 0; ph < 1 << L; ph++)
			bspline((double)ph / (1 << L), s->wts[(1 << L) - 1 + ph]);
	return s;
}

/* The 5 taps of REDUCE output sample K from input samples I[0..4]. */
static inline __attribute__((always_inline)) float
reduce5(float a, float b, float c, float d, float e)
{
	return binom[0] * a + binom[1] * b + binom[2] * c + binom[3] * d +
	       binom[4] * e;
}

/* Along x, output samples [K0, K1) whose taps are input samples
 * J0 + 2 (k - K0) - 0 .. 4 (no reflection or clamp): stride-2 reads, so
 * that it vectorises; the same floats as the indexed taps. */
HOT static void reduce_run(const float *restrict r, int j0, int k0, int k1,
                           float *restrict t)
{
	const float *q = r + j0;
	for (int m = 0; m < k1 - k0; m++)
		t[k0 + m] = reduce5(q[2 * m], q[2 * m + 1], q[2 * m + 2],
		                    q[2 * m + 3], q[2 * m + 4]);
}

/* The x pass of REDUCE on input row R into T (OUTW samples): the run
 * [KA, KB) of consecutive taps (reduce_run), the rest indexed. */
static void reduce_row_x(const float *r, const int *ix, int outw, int ka,
                         int kb, float *t)
{
	for (int k = 0; k < ka; k++) {
		const int *i = ix + 5 * k;
		t[k] = reduce5(r[i[0]], r[i[1]], r[i[2]], r[i[3]], r[i[4]]);
	}
	if (kb > ka)
		reduce_run(r, ix[5 * ka], ka, kb, t);
	for (int k = kb; k < outw; k++) {
		const int *i = ix + 5 * k;
		t[k] = reduce5(r[i[0]], r[i[1]], r[i[2]], r[i[3]], r[i[4]]);
	}
}

/* Output rows made together by reduce_strips: the x pass of the input
 * rows they read (about 2 STRIP + 3) goes to a small buffer that the y
 * pass reads while it is in cache, and no plane-sized scratch is held. */
#define REDUCE_STRIP 32

/* The longest run of output samples whose taps are consecutive input
 * samples, two apart from sample to sample: [*KA, *KB). */
static void reduce_span(const int *ix, int outw, int *ka, int *kb)
{
	*ka = *kb = 0;
	for (int k = 0; k < outw;) {
		int e = k;
		while (e < outw && ix[5 * e + 1] == ix[5 * e] + 1 &&
		       ix[5 * e + 2] == ix[5 * e] + 2 &&
		       ix[5 * e + 3] == ix[5 * e] + 3 &&
		       ix[5 * e + 4] == ix[5 * e] + 4 &&
		       (e == k || ix[5 * e] == ix[5 * (e - 1)] + 2))
			e++;
		if (e - k > *kb - *ka) {
			*ka = k;
			*kb = e;
		}
		k = e > k ? e : k + 1;
	}
}

/* The input rows output rows [K0, K1) read: *LO .. *HI (a contiguous
 * span but at the reflected or clamped ends, where it is short). */
static void strip_rows(const int *iy, int k0, int k1, int *lo, int *hi)
{
	*lo = *hi = iy[5 * k0];
	for (int k = k0; k < k1; k++)
		for (int t = 0; t < 5; t++) {
			int j = iy[5 * k + t];
			*lo = j < *lo ? j : *lo;
			*hi = j > *hi ? j : *hi;
		}
}

/* The y pass of output rows [K0, K1) from BUF, the x pass of input rows
 * LO .. (OUTW samples each). */
static void reduce_strip_y(const float *buf, int lo, const int *iy, int k0,
                           int k1, int outw, float *out)
{
	for (int k = k0; k < k1; k++) {
		const int *i = iy + 5 * k;
		const float *r0 = buf + (size_t)(i[0] - lo) * outw,
		            *r1 = buf + (size_t)(i[1] - lo) * outw,
		            *r2 = buf + (size_t)(i[2] - lo) * outw,
		            *r3 = buf + (size_t)(i[3] - lo) * outw,
		            *r4 = buf + (size_t)(i[4] - lo) * outw;
		float *o = out + (size_t)k * outw;
		for (int x = 0; x < outw; x++)
			o[x] = binom[0] * r0[x] + binom[1] * r1[x] + binom[2] * r2[x] +
			       binom[3] * r3[x] + binom[4] * r4[x];
	}
}

/* REDUCE's input: NCH planes INW wide (PLANES), or the finest field's
 * rows made on demand (ROWS; a region row Y is owned by the strip of
 * output row (Y - O) / 2, O being where level row 0 sits: its centre
 * tap). */
struct reduce_in {
	int nch, inw;
	const float *const *planes;
	const struct field_rows *rows;
	long o;
};

/* REDUCE every channel of IN along both axes into OUT[c] (OUTW x OUTH).
 * IX/IY give, for each output sample, the 5 input indices.  An input row
 * read by two strips is made twice, the same floats both times. */
static int reduce_strips(const struct reduce_in *in, float *const *out,
                         int outw, int outh, const int *ix, const int *iy)
{
	int ka, kb, nch = in->nch, inw = in->inw;
	reduce_span(ix, outw, &ka, &kb);
	int nstrips = (outh + REDUCE_STRIP - 1) / REDUCE_STRIP, failed = 0;
#pragma omp parallel
	{
		const struct field_rows *fr = in->rows;
		void *m = fr ? fr->open(fr->data) : NULL;
		float *made = m ? malloc(sizeof(float) * 3 * (size_t)inw) : NULL;
		float *buf = NULL;
		size_t cap = 0;            /* rows of each channel BUF holds */
		if (fr && !made) {
#pragma omp atomic write
			failed = 1;
		}
#pragma omp for schedule(dynamic, 1) nowait
		for (int st = 0; st < nstrips; st++) {
			team_side_step(TIMING_SMOOTH);
			if (fr && !made)
				continue;
			int k0 = st * REDUCE_STRIP;
			int k1 = k0 + REDUCE_STRIP < outh ? k0 + REDUCE_STRIP : outh;
			int lo, hi;
			strip_rows(iy, k0, k1, &lo, &hi);
			size_t nr = (size_t)(hi - lo + 1), plane = nr * (size_t)outw;
			if (nr > cap) {
				float *nb = realloc(buf, sizeof(float) * plane * nch);
				if (!nb) {
#pragma omp atomic write
					failed = 1;
					continue;
				}
				buf = nb;
				cap = nr;
			}
			for (int y = lo; y <= hi; y++) {
				const float *ch[3];
				if (fr) {
					long k = floor_div(y - in->o, 2);
					float *w = nch > 2 ? made + 2 * inw : NULL;
					fr->row(m, y, k >= k0 && k < k1, made, made + inw, w);
					ch[0] = made;
					ch[1] = made + inw;
					ch[2] = w;
				} else {
					for (int c = 0; c < nch; c++)
						ch[c] = in->planes[c] + (size_t)y * inw;
				}
				for (int c = 0; c < nch; c++)
					reduce_row_x(ch[c], ix, outw, ka, kb,
					             buf + c * plane + (size_t)(y - lo) * outw);
			}
			for (int c = 0; c < nch; c++)
				reduce_strip_y(buf + c * plane, lo, iy, k0, k1, outw, out[c]);
		}
		free(buf);
		free(made);
		if (m)
			fr->close(m);
	}
	if (failed) {
		error_set("out of memory");
		return -1;
	}
	return 0;
}

/* Input indices of REDUCE to level L+1 along axis A: from the region with
 * the raster's reflection (L = 0), or from level L clamped to its domain. */
static void reduce_index(const struct axis *a, int L, int *idx)
{
	for (int k = 0; k < a->len[L + 1]; k++)
		for (int t = 0; t < 5; t++) {
			int j;
			if (L == 0) {
				long p = a->origin + 2L * k + t - 2;
				j = grid_index((int)(p - a->x0), a->x0, a->n, a->nr);
			} else {
				j = 2 * k + t - 2;
				j = j < 0 ? 0 : j >= a->len[L] ? a->len[L] - 1 : j;
			}
			idx[5 * k + t] = j;
		}
}

/* Move the held field one level down (coarser), from IN: the finest
 * field's (to level 1) or level L's (to L + 1). */
static int descend_from(struct pyramid *s, const struct reduce_in *in)
{
	int L = s->level, nch = in->nch;
	int nx = s->ax.len[L + 1], ny = s->ay.len[L + 1];
	reduce_index(&s->ax, L, s->ix);
	reduce_index(&s->ay, L, s->iy);
	float *out[3] = { NULL, NULL, NULL };
	int rc = 0;
	for (int c = 0; c < nch && rc == 0; c++)
		if (!(out[c] = mem_alloc(sizeof(float) * (size_t)nx * (size_t)ny)))
			rc = -1;
	if (rc == 0)
		rc = reduce_strips(in, out, nx, ny, s->ix, s->iy);
	for (int c = 0; c < nch; c++) {
		float *keep = rc == 0 ? out[c] : s->cur[c];
		mem_release(rc == 0 ? s->cur[c] : out[c]);
		s->cur[c] = keep;
	}
	if (rc == 0)
		s->level = L + 1;
	return rc;
}

/* From BASE to level 1, or from level L to L + 1. */
static int pyramid_descend(struct pyramid *s, const struct field *base)
{
	const float *planes[3] = { base->p, base->q, base->w };
	if (s->level > 0)
		for (int c = 0; c < 3; c++)
			planes[c] = s->cur[c];
	struct reduce_in in = { s->nch, s->ax.len[s->level], planes, NULL, 0 };
	return descend_from(s, &in);
}

/* The cubic B-spline's two passes, one code for a whole scale and for
 * one row (the same floats either way).  Along x: cells [X0, X1) of the
 * region from level-L row R, whose first sample is level column C0,
 * into O. */
/* Whole groups of STEP cells (phases 0 .. STEP-1) from level sample K
 * of R on: a constant STEP makes the phases' stores one interleaved
 * group, so that the groups vectorise. */
static inline __attribute__((always_inline)) void
upsample_groups(const float *restrict r, int groups,
                const float (*restrict wts)[4], int step, float *restrict o)
{
	float g[32][4];
	for (int ph = 0; ph < step; ph++)
		for (int t = 0; t < 4; t++)
			g[ph][t] = wts[ph][t];
	for (int m = 0; m < groups; m++) {
		const float *q = r + m;
		for (int ph = 0; ph < step; ph++)
			o[(size_t)m * step + ph] = g[ph][0] * q[0] + g[ph][1] * q[1] +
			                           g[ph][2] * q[2] + g[ph][3] * q[3];
	}
}

HOT static void upsample_x(const struct pyramid *s, const float *r, int c0,
                           int L, int x0, int x1, float *restrict o)
{
	int step = 1 << L;
	const float (*wts)[4] = (const float (*)[4])s->wts + step - 1;
	long ox = s->ax.x0 - s->ax.origin;
	int x = x0;
	/* cells before the first whole group, one by one */
	for (; x < x1 && ((x + ox) & (step - 1)) != 0; x++) {
		long p = x + ox;
		int k = (int)(p >> L) - 1 - c0;
		const float *g = wts[p & (step - 1)];
		o[x - x0] = g[0] * r[k] + g[1] * r[k + 1] + g[2] * r[k + 2] +
		            g[3] * r[k + 3];
	}
	int groups = (x1 - x) >> L;
	if (groups > 0 && step <= 32) {
		const float *rk = r + ((int)((x + ox) >> L) - 1 - c0);
		float *ok = o + (x - x0);
		switch (L) {
		case 1: upsample_groups(rk, groups, wts, 2, ok); break;
		case 2: upsample_groups(rk, groups, wts, 4, ok); break;
		case 3: upsample_groups(rk, groups, wts, 8, ok); break;
		default: upsample_groups(rk, groups, wts, step, ok); break;
		}
		x += groups << L;
	}
	for (; x < x1; x++) {
		long p = x + ox;
		int k = (int)(p >> L) - 1 - c0;
		const float *g = wts[p & (step - 1)];
		o[x - x0] = g[0] * r[k] + g[1] * r[k + 1] + g[2] * r[k + 2] +
		            g[3] * r[k + 3];
	}
}

/* Along y: N cells of the rows R0..R3 (level rows k-1 .. k+2 upsampled
 * along x) with weights G, into O. */
HOT static void upsample_y(const float *g, const float *restrict r0,
                           const float *restrict r1, const float *restrict r2,
                           const float *restrict r3, int n, float *restrict o)
{
	for (int x = 0; x < n; x++)
		o[x] = g[0] * r0[x] + g[1] * r1[x] + g[2] * r2[x] + g[3] * r3[x];
}

/* upsample_y() of two rows that read the same level rows R0..R3, with
 * weights G0 and G1, into O0 and O1: each level row loaded once. */
HOT static void upsample_y2(const float *g0, const float *g1,
                            const float *restrict r0, const float *restrict r1,
                            const float *restrict r2, const float *restrict r3,
                            int n, float *restrict o0, float *restrict o1)
{
	for (int x = 0; x < n; x++) {
		float a = r0[x], b = r1[x], c = r2[x], d = r3[x];
		o0[x] = g0[0] * a + g0[1] * b + g0[2] * c + g0[3] * d;
		o1[x] = g1[0] * a + g1[1] * b + g1[2] * c + g1[3] * d;
	}
}

/* The level row (k - 1 of upsample_y) and the weights of region row Y. */
static int upsample_at(const struct pyramid *s, int L, int y,
                       const float **g)
{
	int step = 1 << L;
	long p = y + s->ay.x0 - s->ay.origin;
	*g = s->wts[step - 1 + (p & (step - 1))];
	return (int)(p >> L) - 1;
}

/* OUT (the region, within N) = cubic B-spline of level-L plane LEV. */
static void upsample_plane(const struct pyramid *s, const float *lev, int L,
                           const struct rect *n, float *out)
{
	int nx = s->ax.len[L], w = s->g.w;
	int xa = n->x0, nw = n->x1 - n->x0;
	float *t = s->utmp;
	const float *g;
	/* Level rows the wanted output rows read: k(y0) .. k(y1 - 1) + 3 */
	int j0 = upsample_at(s, L, n->y0, &g);
	int j1 = upsample_at(s, L, n->y1 - 1, &g) + 3;
#pragma omp parallel for schedule(dynamic, 16)
	for (int j = j0; j <= j1; j++) {
		team_side_step(TIMING_SMOOTH);
		upsample_x(s, lev + (size_t)j * nx, 0, L, xa, n->x1,
		           t + (size_t)(j - j0) * nw);
	}
#pragma omp parallel for schedule(dynamic, 16)
	for (int y = n->y0; y < n->y1; y++) {
		team_side_step(TIMING_SMOOTH);
		const float *gy;
		int k = upsample_at(s, L, y, &gy) - j0;
		const float *r0 = t + (size_t)k * nw;
		upsample_y(gy, r0, r0 + nw, r0 + 2 * nw, r0 + 3 * nw, nw,
		           out + (size_t)y * w + xa);
	}
}

/* Round on the ground with factors that change from row to row: the
 * level rows' residuals along x and y, each from its own raster row. */
static int level_blur_rows(const struct pyramid *s, int L, double sigma,
                           const float *in, const struct grid *lg,
                           const struct rect *need, float *out)
{
	struct rect all = { 0, 0, lg->w, lg->h };
	const struct rect *n = need ? need : &all;
	double *rx = malloc(sizeof(double) * 2 * (size_t)lg->h);
	if (!rx) {
		error_set("out of memory");
		return -1;
	}
	double *ry = rx + lg->h;
	for (int j = n->y0; j < n->y1; j++) {
		long Y = s->ay.origin + ((long)j << L);
		rx[j] = residual_at(sigma * ground_fx(&s->gr, Y), L);
		ry[j] = residual_at(sigma * ground_fy(&s->gr, Y), L);
	}
	int rc = gauss_blur_rows(in, out, lg, n, rx, ry);
	free(rx);
	return rc;
}

/* The held field brought to level L (made from BASE as needed), and
 * that level's plane as its own little raster LG: its edges are the
 * clamped zone, farther out than anything kept. */
static int level_reach(struct pyramid *s, const struct field *base, int L,
                       struct grid *lg)
{
	s->nch = base->w ? 3 : 2;
	while (s->level < L)
		if (pyramid_descend(s, base) < 0)
			return -1;
	*lg = (struct grid){ s->ax.len[L], s->ay.len[L], 0, 0, s->ax.len[L],
	                     s->ay.len[L], NULL };
	return 0;
}

/* The residual blur's kernels at level L, one per axis, on square or
 * uniform ground: RES (square pixels), else each direction's from
 * SIGMA. */
static int level_kernels(const struct pyramid *s, int L, double sigma,
                         double res, struct gauss *kx, struct gauss *ky)
{
	double resx = res, resy = res;
	if (!ground_square(&s->gr)) {
		resx = residual_at(sigma * s->gr.fx[0], L);
		resy = residual_at(sigma * s->gr.fy[0], L);
	}
	if (gauss_make(resx, s->ax.len[L], kx) < 0)
		return -1;
	if (gauss_make(resy, s->ay.len[L], ky) < 0) {
		gauss_free(kx);
		return -1;
	}
	return 0;
}

/* Channel C of the field at level L (made from BASE as needed) blurred
 * by the residual RES (square pixels; else each direction's and row's
 * from SIGMA) into the level plane OUT. */
static int level_blur(struct pyramid *s, const struct field *base, int L,
                      double sigma, double res, int c, const struct rect *need,
                      float *out)
{
	struct grid lg;
	if (level_reach(s, base, L, &lg) < 0)
		return -1;
	if (!ground_square(&s->gr) && !s->gr.uniform)
		return level_blur_rows(s, L, sigma, s->cur[c], &lg, need, out);
	struct gauss kx, ky;
	if (level_kernels(s, L, sigma, res, &kx, &ky) < 0)
		return -1;
	int rc = gauss_blur(s->cur[c], out, &lg, need, &kx, &ky);
	gauss_free(&kx);
	gauss_free(&ky);
	return rc;
}

/* The blurred level plane, as large as level 1. */
static float *blurred_plane(const struct pyramid *s)
{
	return mem_alloc(sizeof(float) * (size_t)s->ax.len[1] *
	                 (size_t)s->ay.len[1]);
}

static int pyramid_scale(void *state, const struct field *base,
                         const struct field *prev, double sigma_prev,
                         double sigma, const struct rect *need,
                         struct field *out, struct rows_done *done)
{
	struct pyramid *s = state;
	const struct grid *fg = &s->fine;
	struct rect all = { 0, 0, fg->w, fg->h }, n = need ? *need : all;
	for (int i = 1; i <= s->b; i++)
		if (s->sigma[i] == sigma)
			n = rect_grow(n, s->reach[i], fg->w, fg->h);
	int L;
	double res;
	if (!use_pyramid(sigma, &s->gr, &L, &res)) {
		/* From the previous full-resolution scale when that is PREV. */
		int chain = L == 0 && sigma_prev > 0 && sigma_prev == s->full_sigma &&
		            sigma > sigma_prev && chains(sigma_prev, sigma, &s->gr);
		const struct field *from = chain ? prev : base;
		double inc = chain ? increment(sigma_prev, sigma) : sigma;
		s->full_sigma = sigma;
		return smooth_exact_field(from, inc, fg, &n, out, done);
	}
	if (fg->w != s->g.w || fg->h != s->g.h) {
		error_set("internal: a pyramid scale on a part of the region");
		return -1;
	}
	/* Scratch for a scale brought back whole: its rows upsampled along
	 * x. */
	if ((!s->blurred && !(s->blurred = blurred_plane(s))) ||
	    (!s->utmp && !(s->utmp = mem_alloc(sizeof(float) * (size_t)s->g.w *
	                                       (size_t)s->ay.len[1]))))
		return -1;
	float *dst[3] = { out->p, out->q, out->w };
	int rc = 0;
	for (int c = 0; c < (base->w ? 3 : 2) && rc == 0; c++) {
		rc = level_blur(s, base, L, sigma, res, c, NULL, s->blurred);
		if (rc == 0)
			upsample_plane(s, s->blurred, L, &n, dst[c]);
	}
	return rc;
}

static bool pyramid_coarse(double sigma, const struct ground *gr)
{
	int L;
	double r;
	return use_pyramid(sigma, gr, &L, &r);
}

static int pyramid_keep(void *state, const struct field *base, int i,
                        double sigma, const struct rect *need)
{
	struct pyramid *s = state;
	int L;
	double res;
	if (i < 0 || i > XS_MAX_SCALES ||
	    !use_pyramid(sigma, &s->gr, &L, &res)) {
		error_set("internal: scale %d is not a pyramid scale", i);
		return -1;
	}
	/* The level samples the cells of NEED read: upsample_x's columns
	 * k - 1 .. k + 2 and upsample_y's rows, from the first cell's to the
	 * last's. */
	long ox = s->ax.x0 - s->ax.origin, oy = s->ay.x0 - s->ay.origin;
	struct rect lr = { (int)((need->x0 + ox) >> L) - 1,
	                   (int)((need->y0 + oy) >> L) - 1,
	                   (int)((need->x1 - 1 + ox) >> L) + 3,
	                   (int)((need->y1 - 1 + oy) >> L) + 3 };
	int kw = lr.x1 - lr.x0, kh = lr.y1 - lr.y0, nx = s->ax.len[L];
	s->kept[i].level = L;
	s->kept[i].x0 = lr.x0;
	s->kept[i].y0 = lr.y0;
	s->kept[i].w = kw;
	s->kept[i].h = kh;
	int nch = base->w ? 3 : 2;
	for (int c = 0; c < nch; c++) {
		mem_release(s->kept[i].c[c]);
		if (!(s->kept[i].c[c] = mem_alloc(sizeof(float) * (size_t)kw * kh)))
			return -1;
	}
	/* One kernel per axis (square or uniform ground): all channels
	 * blurred at once straight into the kept samples. */
	if (ground_square(&s->gr) || s->gr.uniform) {
		struct grid lg;
		struct gauss kx, ky;
		if (level_reach(s, base, L, &lg) < 0 ||
		    level_kernels(s, L, sigma, res, &kx, &ky) < 0)
			return -1;
		const float *ins[3] = { s->cur[0], s->cur[1], s->cur[2] };
		int rc = gauss_blur_into(ins, s->kept[i].c, nch, &lg, &lr, &kx, &ky,
		                         (size_t)kw, lr.x0, lr.y0, NULL);
		gauss_free(&kx);
		gauss_free(&ky);
		return rc;
	}
	if (!s->blurred && !(s->blurred = blurred_plane(s)))
		return -1;
	for (int c = 0; c < nch; c++) {
		if (level_blur(s, base, L, sigma, res, c, &lr, s->blurred) < 0)
			return -1;
		for (int y = 0; y < kh; y++)
			memcpy(s->kept[i].c[c] + (size_t)y * kw,
			       s->blurred + (size_t)(lr.y0 + y) * nx + lr.x0,
			       sizeof(float) * (size_t)kw);
	}
	return 0;
}

/* A thread's reader of kept scales' rows: for each kept scale and
 * channel, the last four level rows upsampled along x (the cells
 * [X0, X1)), so that consecutive rows upsample each level row once. */
struct pyramid_rows {
	const struct pyramid *s;
	int x0, n;
	float *ring[XS_MAX_SCALES + 1][3]; /* 4 rows of N each */
	int tag[XS_MAX_SCALES + 1][3][4];  /* the level row each holds */
};

static void pyramid_rows_close(void *reader)
{
	struct pyramid_rows *r = reader;
	if (!r)
		return;
	for (int i = 0; i <= XS_MAX_SCALES; i++)
		for (int c = 0; c < 3; c++)
			free(r->ring[i][c]);
	free(r);
}

static void *pyramid_rows_open(const void *state, int x0, int x1)
{
	const struct pyramid *s = state;
	struct pyramid_rows *r = calloc(1, sizeof *r);
	if (!r)
		return NULL;
	r->s = s;
	r->x0 = x0;
	r->n = x1 - x0;
	for (int i = 0; i <= XS_MAX_SCALES; i++)
		for (int c = 0; c < 3; c++) {
			for (int k = 0; k < 4; k++)
				r->tag[i][c][k] = INT_MIN;
			if (s->kept[i].c[c] &&
			    !(r->ring[i][c] = malloc(sizeof(float) * 4 * (size_t)r->n))) {
				pyramid_rows_close(r);
				return NULL;
			}
		}
	return r;
}

/* The level rows K .. K + 3 of kept scale I's channel C upsampled along
 * x, from the reader's ring (made there when missing), into ROWS. */
static void ring_rows(struct pyramid_rows *r, int i, int c, int k,
                      const float *rows[4])
{
	const struct pyramid *s = r->s;
	int L = s->kept[i].level, n = r->n;
	for (int t = 0; t < 4; t++) {
		int j = k + t, slot = j & 3;
		float *dst = r->ring[i][c] + (size_t)slot * n;
		if (r->tag[i][c][slot] != j) {
			upsample_x(s, s->kept[i].c[c] +
			                  (size_t)(j - s->kept[i].y0) * s->kept[i].w,
			           s->kept[i].x0, L, r->x0, r->x0 + n, dst);
			r->tag[i][c][slot] = j;
		}
		rows[t] = dst;
	}
}

static void pyramid_row(void *reader, int i, int y, float *p, float *q,
                        float *w)
{
	struct pyramid_rows *r = reader;
	const struct pyramid *s = r->s;
	const float *g;
	int k = upsample_at(s, s->kept[i].level, y, &g);
	float *out[3] = { p, q, w };
	for (int c = 0; c < 3; c++) {
		if (!out[c] || !s->kept[i].c[c])
			continue;
		const float *rows[4];
		ring_rows(r, i, c, k, rows);
		upsample_y(g, rows[0], rows[1], rows[2], rows[3], r->n, out[c]);
	}
}

/* Rows Y and Y + 1: where both read the same level rows (at level 1
 * and up, all but one row in 2^L), upsample_y2(); else one at a time. */
static void pyramid_row2(void *reader, int i, int y, const struct field out[2])
{
	struct pyramid_rows *r = reader;
	const struct pyramid *s = r->s;
	int L = s->kept[i].level;
	const float *g0, *g1;
	int k = upsample_at(s, L, y, &g0);
	if (upsample_at(s, L, y + 1, &g1) != k) {
		pyramid_row(reader, i, y, out[0].p, out[0].q, out[0].w);
		pyramid_row(reader, i, y + 1, out[1].p, out[1].q, out[1].w);
		return;
	}
	float *o0[3] = { out[0].p, out[0].q, out[0].w },
	      *o1[3] = { out[1].p, out[1].q, out[1].w };
	for (int c = 0; c < 3; c++) {
		if (!o0[c] || !s->kept[i].c[c])
			continue;
		const float *rows[4];
		ring_rows(r, i, c, k, rows);
		upsample_y2(g0, g1, rows[0], rows[1], rows[2], rows[3], r->n, o0[c],
		            o1[c]);
	}
}

static void pyramid_stop(void *state)
{
	pyramid_free(state);
}

/* Scales at full resolution chain from the one before (the first from
 * BASE); pyramid scales start from level 1, which prepare() makes at
 * once.  Only a coarse scale too wide for the pyramid on this raster
 * (blurred exactly from BASE instead) reads BASE later. */
static bool pyramid_frees_base(const double *sigma, int b,
                               const struct ground *gr)
{
	for (int i = 2; i <= b; i++) {
		int L;
		double r;
		if (!use_pyramid(sigma[i], gr, &L, &r) &&
		    (L > 0 || !chains(sigma[i - 1], sigma[i], gr)))
			return false;
	}
	return true;
}

static int pyramid_prepare(void *state, const struct field *base)
{
	struct pyramid *s = state;
	s->nch = base->w ? 3 : 2;
	return s->lmax > 0 && s->level == 0 ? pyramid_descend(s, base) : 0;
}

/* How far around the kept cells the full-resolution scales read BASE:
 * scale 1's kernel from it, and the later increments' (reach[1]). */
static int pyramid_fine_reach(const void *state)
{
	const struct pyramid *s = state;
	int L;
	double r;
	if (s->b < 1 || use_pyramid(s->sigma[1], &s->gr, &L, &r))
		return 0;
	double w = ground_square(&s->gr) ? s->sigma[1] : s->sigma[1] * s->gr.fmax;
	return s->reach[1] + smooth_exact_halo(w);
}

/* Level 1 from the rows ROWS makes (reduce_in): pyramid_descend's REDUCE
 * from the finest field, all its channels a strip at a time, each row
 * made for the strips that read it.  Only for a fresh state with pyramid
 * scales (the renderer's coarse scales). */
static int pyramid_prepare_rows(void *state, const struct field_rows *rows,
                                const struct grid *fine)
{
	struct pyramid *s = state;
	if (s->lmax == 0 || s->level != 0) {
		error_set("internal: prepare_rows without a pyramid to start");
		return -1;
	}
	s->fine = *fine;
	s->nch = rows->nch;
	struct reduce_in in = { rows->nch, s->g.w, NULL, rows,
	                        s->ay.origin - s->ay.x0 };
	return descend_from(s, &in);
}

static double pyramid_cost(double sigma)
{
	double r;
	return pyramid_level(sigma, &r) == 0 ? 1.0 + sigma : 1.0;
}

static void pyramid_describe(double sigma, const struct ground *gr, char *buf,
                             size_t size)
{
	int L;
	double r;
	if (!use_pyramid(sigma, gr, &L, &r))
		snprintf(buf, size, "exact at full resolution");
	else if (ground_square(gr))
		snprintf(buf, size, "pyramid level %d (1/%d), residual %.3f level px",
		         L, 1 << L, r);
	else
		snprintf(buf, size, "pyramid level %d (1/%d), residual %.3f to %.3f "
		         "level px (by direction and row)", L, 1 << L,
		         residual_at(sigma * gr->fmin, L), r);
}

static int pyramid_halo(const double *sigma, int b, const struct ground *gr)
{
	int lmax;
	long m = pyramid_margin(sigma, b, gr, &lmax);
	/* Scales blurred exactly at full resolution reach 4 sigma from BASE;
	 * chained (L = 0), each from the one before, they reach the sum of
	 * their increments' 4 sigma, which is more (sum of the increments >=
	 * sqrt of the sum of their squares).  Assuming every L = 0 scale
	 * chained bounds the reach when some scale is skipped. */
	long chain = 0;
	for (int i = 1; i <= b; i++) {
		int L;
		double r;
		if (use_pyramid(sigma[i], gr, &L, &r))
			continue;
		long c = chain_reach(sigma, i, gr);
		chain = c ? chain + c
		          : smooth_exact_halo(ground_square(gr) ? sigma[i]
		                                                : sigma[i] * gr->fmax);
		if (chain > m)
			m = chain;
	}
	return (int)m;
}

const struct smooth_method smooth_pyramid = {
	.name = "pyramid",
	.summary = "Gaussian pyramid (5-tap binomial REDUCE), exact residual "
	           "blur, cubic B-spline back to full resolution (the default)",
	.start = pyramid_start,
	.scale = pyramid_scale,
	.stop = pyramid_stop,
	.frees_base = pyramid_frees_base,
	.prepare = pyramid_prepare,
	.fine_reach = pyramid_fine_reach,
	.prepare_rows = pyramid_prepare_rows,
	.cost = pyramid_cost,
	.describe = pyramid_describe,
	.halo = pyramid_halo,
	.coarse = pyramid_coarse,
	.keep = pyramid_keep,
	.rows_open = pyramid_rows_open,
	.row = pyramid_row,
	.row2 = pyramid_row2,
	.rows_close = pyramid_rows_close,
};
