/* texture_tiles.c - texture shading of a raster too large for memory,
 * tile by tile.
 *
 * The operator K (texture.h) is global: t at a pixel depends on every
 * height of the raster, its kernel falling off only as 1 / r^(2 + alpha).
 * The heights are split in two by frequency, zn = L + H:
 *
 *   L = the DCT coefficients of zn below K on each axis, K = 4N / HALO,
 *       times G(kr) G(kc), where G(k) = 1 for k <= K/2, 0 from K on, and
 *       (1 + cos(pi (k - K/2) / (K/2))) / 2 between: L holds every
 *       wavelength longer than HALO pixels (2N / k), and none shorter
 *       than HALO / 2;
 *   H = zn - L: no wavelength longer than HALO.
 *
 * K L is computed once for the whole raster from its lowest
 * coefficients, exactly, and K H tile by tile over the tile and a halo
 * of HALO pixels (mirrored at the halo's edge, as the raster is at its
 * own).  This is where the split pays: H is all ups and downs on scales
 * below HALO, and seen from farther than that the kernel is smooth, so
 * that the parts of H beyond the halo cancel in the convolution: their
 * contribution falls off like the kernel's second derivative, 1 /
 * d^(4 + alpha), times the squared wavelength, where K zn's own tail
 * falls off as 1 / d^(2 + alpha).  So
 *
 *   t(tile) = K_box(zn - L)(tile) + (K L)(tile).
 *
 * G's step keeps the top of L's band soft, so that the splines below
 * need not carry a sharp band edge (a sharp step at K measured 5 times
 * the error at detail 1.5; a sharp step at K/2, with H down to
 * wavelengths of 2 HALO, 3 times at detail 2/3).
 *
 * The parts:
 *   - the low coefficients Z[kr][kc], kr < KR, kc < KC: the rows' DCTs
 *     (FFTW) of the whole raster read in strips, their first KC
 *     coefficients summed down the columns against 2 cos(pi (i + 1/2)
 *     kr / R), in double;
 *   - L and K L as cubic B-splines on an NR x NC grid (NR = 4 KR: eight
 *     nodes per shortest wavelength): node m at pixel (m + 1/2) R/NR -
 *     1/2, so that the DCT-III of size NR of the zero-padded coefficients
 *     gives the fields at the nodes exactly, and dividing the
 *     coefficients by the B-spline's response (2 + cos(pi k / NR)) / 3
 *     first gives the spline's coefficients instead of its samples (the
 *     interpolating cubic spline, mirrored at the raster's edges as the
 *     DCT is);
 *   - per tile, L and K L at its pixels from the splines (4 x 4 nodes),
 *     and the transform of the box (tile and halo) of zn - L.
 *
 * A tile at the raster's edge has the raster's own mirror there, exactly
 * the global transform's.  Measured against the exact global transform:
 * spectral fractals of 2048^2 (power ~ f^-3.6 and f^-4.2) in tiles of 512,
 * halo 64 and 128, detail 0.5 to 1.5: |c - c_global| at most 2.2e-4
 * (1/18 of a Byte level); tests/unit_texture.c (synthetic 700 x 643 with
 * and without holes, jacksboro, Luxembourg with its nodata): at most
 * 3e-4; make-sample's 8192^2 fractal: tiles of 2048 (the library in 64
 * MiB) 0.054 % of the pixels 1 Byte level apart, none more; tiles of 1024
 * (exshade --mem-limit 64M, tests/bench/texture) 0.099 %, none more.
 *
 * The holes are filled as texture_fill.h says: its coarse levels once
 * for the raster (one more pass), and each strip and tile fills its own
 * pixels read with a margin of MARGIN pixels more. */
#include <fftw3.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "exshade.h"
#include "texture.h"
#include "texture_fill.h"
#include "texture_transform.h"

/* Pixels of heights read around a tile or strip for its fill. */
#define MARGIN (4 << TEXTURE_FILL_LEVEL)
/* The halo used by texture_plan(). */
#define HALO 256

struct texture_low {
	struct texture_tiling t;
	struct texture_params p;
	double gain, zmid;
	float k2;                           /* 2^(E/2) */
	struct texture_fill_coarse *fill;   /* NULL: no holes */
	float *cl, *ck;                     /* the splines of L and K L */
};

static int min_int(int a, int b) { return a < b ? a : b; }
static int max_int(int a, int b) { return a > b ? a : b; }

int texture_tiling_init(struct texture_tiling *t, int w, int h, int tile,
                        int halo, int holes)
{
	if (w <= 0 || h <= 0 || tile <= 0 || halo <= 0) {
		error_set("texture tiles: a %d x %d raster in tiles of %d and a "
		          "halo of %d", w, h, tile, halo);
		return -1;
	}
	memset(t, 0, sizeof *t);
	t->w = w;
	t->h = h;
	t->tile = tile;
	t->halo = halo;
	t->margin = holes ? MARGIN : 0;
	t->holes = holes;
	/* Wavelengths down to HALO / 2 pixels in the low part: K = 4N / HALO,
	 * at most N. */
	t->kc = min_int(w, max_int(1, (4 * w + halo - 1) / halo));
	t->kr = min_int(h, max_int(1, (4 * h + halo - 1) / halo));
	t->nc = min_int(w, 4 * t->kc);
	t->nr = min_int(h, 4 * t->kr);
	t->tx = (w + tile - 1) / tile;
	t->ty = (h + tile - 1) / tile;
	return 0;
}

/* The rows of heights a strip of the low pass reads at once. */
static int strip_rows(const struct texture_tiling *t)
{
	int side = t->tile + 2 * t->halo + 2 * t->margin;
	double cells = (double)side * side;
	int rows = (int)(cells / t->w) - 2 * t->margin;
	return max_int(rows, 16);
}

size_t texture_tiling_bytes(const struct texture_tiling *t, int threads)
{
	size_t side = (size_t)min_int(t->w, t->tile + 2 * t->halo + 2 * t->margin);
	size_t sideh = (size_t)min_int(t->h, t->tile + 2 * t->halo + 2 * t->margin);
	size_t box = (size_t)min_int(t->w, t->tile + 2 * t->halo);
	size_t boxh = (size_t)min_int(t->h, t->tile + 2 * t->halo);
	/* Held for the render: the splines, the coarse fill. */
	size_t low = 2 * (size_t)t->nr * t->nc * sizeof(float);
	if (t->holes)
		low += texture_fill_coarse_bytes(t->w, t->h);
	/* While the low pass runs: a strip of heights with its margin, its
	 * fill, the coefficients' sums and each thread's row buffer. */
	size_t rows = (size_t)min_int(t->h, strip_rows(t) + 2 * t->margin);
	size_t pass = rows * t->w * sizeof(float) +
	              (t->holes ? texture_fill_bytes(t->w, (int)rows) : 0) +
	              (size_t)t->kr * t->kc * sizeof(double) +
	              (size_t)strip_rows(t) * t->kc * sizeof(float) +
	              (size_t)(threads + 1) * t->w * sizeof(float) +
	              2 * (size_t)t->nr * t->nc * sizeof(float);
	/* A tile: its heights (with halo and margin), their fill, the
	 * transform's buffers, its output. */
	size_t one = side * sideh * sizeof(float) +
	             (t->holes ? texture_fill_bytes((int)side, (int)sideh) : 0) +
	             texture_transform_bytes((int)box, (int)boxh, threads) +
	             (size_t)t->tile * t->tile * sizeof(float) +
	             (box + boxh) * 6 * sizeof(float);
	return low + (pass > one ? pass : one);
}

int texture_plan_tiles(int w, int h, int holes, int threads,
                       double mem_limit, double band_bytes,
                       double tile_bytes, struct texture_tiling *t)
{
	for (int tile = 8192; tile >= 256; tile /= 2) {
		if (tile > w && tile > h && tile > 256)
			continue;
		if (texture_tiling_init(t, w, h, tile, HALO, holes) < 0)
			return -1;
		double band = (double)min_int(tile, h) * w * band_bytes +
		              (double)min_int(tile, h) * min_int(tile, w) *
		              tile_bytes;
		if (mem_limit <= 0 ||
		    (double)texture_tiling_bytes(t, threads) + band <= mem_limit)
			return 1;
	}
	error_set("texture shading of %d x %d needs more than %.0f MiB "
	          "(tiles of 256 take %.0f MiB)", w, h, mem_limit / 1048576,
	          (double)texture_tiling_bytes(t, threads) / 1048576);
	return -1;
}

int texture_plan(int w, int h, int holes, int threads, double mem_limit,
                 double band_bytes, double tile_bytes,
                 struct texture_tiling *t)
{
	double global = (double)w * h * sizeof(float) +
	                (double)texture_render_bytes(w, h, holes, threads);
	if (mem_limit <= 0 || global <= mem_limit)
		return 0;
	return texture_plan_tiles(w, h, holes, threads, mem_limit, band_bytes,
	                          tile_bytes, t);
}

void texture_tile_rects(const struct texture_tiling *t, int tx, int ty,
                        int tile[4], int read[4])
{
	int x0 = tx * t->tile, y0 = ty * t->tile;
	int x1 = min_int(t->w, x0 + t->tile), y1 = min_int(t->h, y0 + t->tile);
	int e = t->halo + t->margin;
	int rx0 = max_int(0, x0 - e), ry0 = max_int(0, y0 - e);
	if (t->holes) {
		/* The fill's regions start on its coarse cells. */
		rx0 &= ~((1 << TEXTURE_FILL_LEVEL) - 1);
		ry0 &= ~((1 << TEXTURE_FILL_LEVEL) - 1);
	}
	tile[0] = x0;
	tile[1] = y0;
	tile[2] = x1 - x0;
	tile[3] = y1 - y0;
	read[0] = rx0;
	read[1] = ry0;
	read[2] = min_int(t->w, x1 + e) - rx0;
	read[3] = min_int(t->h, y1 + e) - ry0;
}

/* G(k) of a low block of K coefficients: 1 up to K/2, 0 from K on, a
 * raised cosine between. */
static double step(int k, int K)
{
	double a = K / 2.0;
	if (k <= a)
		return 1;
	if (k >= K)
		return 0;
	return 0.5 * (1 + cos(M_PI * (k - a) / (K - a)));
}

/* A row of the raster's zn in ROW (W values, rounded to float as the
 * tiles take them), from its heights Z. */
static void zn_row(const struct texture_low *lo, const float *z, double *row)
{
	for (int j = 0; j < lo->t.w; j++)
		row[j] = (float)((z[j] - lo->zmid) * lo->gain);
}

/* Whether the N heights Z have a NaN, which a tiling without holes
 * cannot take (with error_set()). */
static int has_nan(const float *z, size_t n)
{
	for (size_t i = 0; i < n; i++)
		if (isnan(z[i])) {
			error_set("texture tiles: nodata in a raster tiled as having "
			          "none");
			return 1;
		}
	return 0;
}

/* Z[kr][kc] of the whole raster into SUM (kr x kc, row-major). */
static int low_coefficients(struct texture_low *lo, texture_reader read,
                            void *data, double *sum)
{
	const struct texture_tiling *t = &lo->t;
	int w = t->w, h = t->h, kr = t->kr, kc = t->kc;
	int rows = min_int(h, strip_rows(t)), m = t->margin;
	int cap = min_int(h, rows + 2 * m + (1 << TEXTURE_FILL_LEVEL));
	float *z = malloc((size_t)cap * w * sizeof *z);
	double *a = malloc((size_t)rows * kc * sizeof *a);
	double *probe = fftw_malloc((size_t)w * sizeof *probe);
	fftw_plan plan = NULL;
	int rc = -1;
	if (!z || !a || !probe) {
		error_set("out of memory for the low frequencies of a %d x %d "
		          "raster", w, h);
		goto cleanup;
	}
	if (!(plan = texture_plan_r2r(w, 1, probe, FFTW_REDFT10)))
		goto cleanup;
	memset(sum, 0, (size_t)kr * kc * sizeof *sum);
	for (int y0 = 0; y0 < h; y0 += rows) {
		int n = min_int(rows, h - y0);
		int ry0 = max_int(0, y0 - m), ry1 = min_int(h, y0 + n + m);
		if (lo->fill)
			ry0 &= ~((1 << TEXTURE_FILL_LEVEL) - 1);
		if (read(data, 0, ry0, w, ry1 - ry0, z, (size_t)w) < 0)
			goto cleanup;
		if (lo->fill &&
		    texture_fill_region(lo->fill, z, (size_t)w, 0, ry0, w,
		                        ry1 - ry0, NULL) < 0)
			goto cleanup;
		if (!lo->fill && has_nan(z, (size_t)(ry1 - ry0) * w))
			goto cleanup;
		int failed = 0;
#pragma omp parallel
		{
			double *buf = fftw_malloc((size_t)w * sizeof *buf);
			if (!buf) {
#pragma omp atomic write
				failed = 1;
			}
#pragma omp for schedule(static)
			for (int i = 0; i < n; i++) {
				if (!buf)
					continue;
				zn_row(lo, z + (size_t)(y0 - ry0 + i) * w, buf);
				fftw_execute_r2r(plan, buf, buf);
				for (int j = 0; j < kc; j++)
					a[(size_t)i * kc + j] = buf[j];
			}
			fftw_free(buf);
		}
		if (failed) {
			error_set("out of memory for a DCT buffer of %d floats", w);
			goto cleanup;
		}
		/* Down the columns, row by row in order (the same sums on any
		 * number of threads): Z[k][.] += 2 cos(pi (y + 1/2) k / h) a[y]. */
#pragma omp parallel for schedule(static)
		for (int k = 0; k < kr; k++) {
			double *s = sum + (size_t)k * kc;
			for (int i = 0; i < n; i++) {
				double c = 2 * cos(M_PI * (y0 + i + 0.5) * k / h);
				const double *ai = a + (size_t)i * kc;
				for (int j = 0; j < kc; j++)
					s[j] += c * ai[j];
			}
		}
	}
	rc = 0;
cleanup:
	texture_plan_destroy(plan);
	fftw_free(probe);
	free(a);
	free(z);
	return rc;
}

/* The spline of a field on the NR x NC grid from its coefficients U
 * (kr x kc, normalised: the field is their DCT-III): zero-padded,
 * divided by the B-spline's response, DCT-III'd along the rows (only the
 * first kr are not 0) and then the columns, in double, into OUT. */
static int spline_field(const struct texture_tiling *t, const double *u,
                        float *out)
{
	int nr = t->nr, nc = t->nc, n = nr > nc ? nr : nc, rc = -1;
	double *line = fftw_malloc((size_t)n * sizeof *line);
	fftw_plan pr = NULL, pc = NULL;
	if (!line) {
		error_set("out of memory for the low frequencies' grid");
		return -1;
	}
	if (!(pr = texture_plan_r2r(nc, 1, line, FFTW_REDFT01)) ||
	    !(pc = texture_plan_r2r(nr, 1, line, FFTW_REDFT01)))
		goto cleanup;
	memset(out, 0, (size_t)nr * nc * sizeof *out);
	for (int i = 0; i < t->kr; i++) {
		double br = (2 + cos(M_PI * i / nr)) / 3;
		for (int j = 0; j < nc; j++)
			line[j] = j < t->kc ? u[(size_t)i * t->kc + j] /
			                      (br * (2 + cos(M_PI * j / nc)) / 3) : 0;
		fftw_execute_r2r(pr, line, line);
		for (int j = 0; j < nc; j++)
			out[(size_t)i * nc + j] = (float)line[j];
	}
	for (int j = 0; j < nc; j++) {
		for (int i = 0; i < nr; i++)
			line[i] = out[(size_t)i * nc + j];
		fftw_execute_r2r(pc, line, line);
		for (int i = 0; i < nr; i++)
			out[(size_t)i * nc + j] = (float)line[i];
	}
	rc = 0;
cleanup:
	texture_plan_destroy(pr);
	texture_plan_destroy(pc);
	fftw_free(line);
	return rc;
}

struct texture_low *texture_low_new(const struct texture_tiling *t,
                                    const struct texture_params *p,
                                    texture_reader read, void *data)
{
	struct texture_low *lo = calloc(1, sizeof *lo);
	double *sum = NULL, *u = NULL;
	struct texture_operator op = { 0 };
	if (!lo) {
		error_set("out of memory for texture tiles");
		return NULL;
	}
	lo->t = *t;
	lo->p = *p;
	lo->gain = texture_gain(p);
	lo->zmid = 0.5 * (p->zmin + p->zmax);
	lo->k2 = (float)pow(2, p->enhance / 2);
	size_t cells = (size_t)t->nr * t->nc, low = (size_t)t->kr * t->kc;
	lo->cl = malloc(cells * sizeof *lo->cl);
	lo->ck = malloc(cells * sizeof *lo->ck);
	sum = malloc(low * sizeof *sum);
	u = malloc(low * sizeof *u);
	if (!lo->cl || !lo->ck || !sum || !u) {
		error_set("out of memory for the low frequencies of texture tiles");
		goto fail;
	}
	if (t->holes) {
		int holes = 0;
		lo->fill = texture_fill_coarse_new(t->w, t->h, read, data, &holes);
		if (!lo->fill)
			goto fail;
		if (!holes) {
			texture_fill_coarse_free(lo->fill);
			lo->fill = NULL;
		}
	}
	if (low_coefficients(lo, read, data, sum) < 0)
		goto fail;
	if (texture_operator_init(&op, t->w, t->h, p->alpha, p->dx, p->dy) < 0)
		goto fail;
	/* L = DCT-III(G Z) / (4 R C); K L = DCT-III(G Z weight). */
	for (int i = 0; i < t->kr; i++)
		for (int j = 0; j < t->kc; j++) {
			size_t k = (size_t)i * t->kc + j;
			double g = step(i, t->kr) * step(j, t->kc) * sum[k];
			u[k] = g / (4.0 * t->w * t->h);
			sum[k] = g * texture_operator_weight(&op, i, j);
		}
	if (spline_field(t, u, lo->cl) < 0 || spline_field(t, sum, lo->ck) < 0)
		goto fail;
	texture_operator_free(&op);
	free(sum);
	free(u);
	return lo;
fail:
	texture_operator_free(&op);
	free(sum);
	free(u);
	texture_low_free(lo);
	return NULL;
}

void texture_low_free(struct texture_low *lo)
{
	if (!lo)
		return;
	texture_fill_coarse_free(lo->fill);
	free(lo->cl);
	free(lo->ck);
	free(lo);
}

/* The cubic B-spline's 4 nodes and weights at pixel I of an axis of N
 * pixels and NG nodes: at node coordinate (I + 1/2) NG / N - 1/2, the
 * nodes mirrored about the axis' ends. */
static void spline_taps(int i, int n, int ng, int idx[4], float wt[4])
{
	double x = (i + 0.5) * ng / n - 0.5;
	int f = (int)floor(x);
	double s = x - f, r = 1 - s;
	wt[0] = (float)(r * r * r / 6);
	wt[1] = (float)((3 * s * s * s - 6 * s * s + 4) / 6);
	wt[2] = (float)((-3 * s * s * s + 3 * s * s + 3 * s + 1) / 6);
	wt[3] = (float)(s * s * s / 6);
	for (int k = 0; k < 4; k++) {
		int m = f - 1 + k;
		while (m < 0 || m >= ng)
			m = m < 0 ? -m - 1 : 2 * ng - m - 1;
		idx[k] = m;
	}
}

/* The columns' taps of a run of pixels X0 .. X0 + N - 1, and the span of
 * nodes they use. */
struct taps {
	int n;
	int (*idx)[4];
	float (*wt)[4];
	int lo, hi;              /* nodes lo .. hi - 1 */
};

static int taps_init(struct taps *tp, int x0, int n, int axis, int ng)
{
	tp->n = n;
	tp->idx = malloc((size_t)n * sizeof *tp->idx);
	tp->wt = malloc((size_t)n * sizeof *tp->wt);
	if (!tp->idx || !tp->wt) {
		free(tp->idx);
		free(tp->wt);
		error_set("out of memory for a tile's spline taps");
		return -1;
	}
	tp->lo = ng;
	tp->hi = 0;
	for (int j = 0; j < n; j++) {
		spline_taps(x0 + j, axis, ng, tp->idx[j], tp->wt[j]);
		for (int k = 0; k < 4; k++) {
			tp->lo = min_int(tp->lo, tp->idx[j][k]);
			tp->hi = max_int(tp->hi, tp->idx[j][k] + 1);
		}
	}
	return 0;
}

static void taps_free(struct taps *tp)
{
	free(tp->idx);
	free(tp->wt);
}

/* Row Y of a spline field C at the pixels of TP into OUT; MIX is a
 * scratch of the grid's width. */
static void spline_row(const struct texture_tiling *t, const float *c,
                       const struct taps *tp, int y, float *mix, float *out)
{
	int ir[4];
	float wr[4];
	spline_taps(y, t->h, t->nr, ir, wr);
	for (int m = tp->lo; m < tp->hi; m++) {
		float s = 0;
		for (int k = 0; k < 4; k++)
			s += wr[k] * c[(size_t)ir[k] * t->nc + m];
		mix[m] = s;
	}
	for (int j = 0; j < tp->n; j++) {
		const int *idx = tp->idx[j];
		const float *wt = tp->wt[j];
		out[j] = (wt[0] * mix[idx[0]] + wt[1] * mix[idx[1]]) +
		         (wt[2] * mix[idx[2]] + wt[3] * mix[idx[3]]);
	}
}

/* A tile's transform: its box's rows in, its own rows out. */
struct tile_job {
	const struct texture_low *lo;
	float *z;                  /* the box's first height */
	size_t zstride;
	int bx, by, bw;            /* the box in the raster */
	int x0, y0, tw;            /* the tile in the raster */
	struct taps box, tile;     /* columns of the box, of the tile */
	const unsigned char *hole; /* the read rectangle's, or NULL */
	size_t hstride;
	int hx, hy;                /* the read rectangle's origin */
	float *out;
	size_t ostride;
};

static void tile_source(void *arg, int i, float *row)
{
	const struct tile_job *j = arg;
	const struct texture_low *lo = j->lo;
	float mix[j->lo->t.nc], l[j->bw];
	const float *z = j->z + (size_t)i * j->zstride;
	spline_row(&lo->t, lo->cl, &j->box, j->by + i, mix, l);
	for (int x = 0; x < j->bw; x++)
		row[x] = (float)((z[x] - lo->zmid) * lo->gain) - l[x];
}

static void tile_sink(void *arg, int i, const float *row)
{
	const struct tile_job *j = arg;
	const struct texture_low *lo = j->lo;
	int y = j->by + i;
	float mix[lo->t.nc], kl[j->tw];
	spline_row(&lo->t, lo->ck, &j->tile, y, mix, kl);
	float *out = j->out + (size_t)(y - j->y0) * j->ostride;
	const float *t = row + (j->x0 - j->bx);
	float g = lo->p.row_gain ? lo->p.row_gain[y] : 1.0f;
	for (int x = 0; x < j->tw; x++) {
		float v = t[x] + kl[x];
		if (lo->p.row_gain)
			v *= g;
		out[x] = lo->p.tone ? 1.0f / (1.0f + expf(-lo->k2 * v)) : v;
	}
	if (j->hole) {
		const unsigned char *hole = j->hole +
		        (size_t)(y - j->hy) * j->hstride + (j->x0 - j->hx);
		for (int x = 0; x < j->tw; x++)
			if (hole[x])
				out[x] = NAN;
	}
}

int texture_tile(const struct texture_low *lo, int tx, int ty, float *z,
                 size_t zstride, float *out, size_t ostride)
{
	const struct texture_tiling *t = &lo->t;
	int tile[4], rd[4], rc = -1;
	texture_tile_rects(t, tx, ty, tile, rd);
	int bx = max_int(0, tile[0] - t->halo), by = max_int(0, tile[1] - t->halo);
	int bw = min_int(t->w, tile[0] + tile[2] + t->halo) - bx;
	int bh = min_int(t->h, tile[1] + tile[3] + t->halo) - by;
	unsigned char *hole = NULL;
	struct texture_operator op = { 0 };
	struct tile_job j = { 0 };
	if (lo->fill) {
		hole = malloc((size_t)rd[2] * rd[3]);
		if (!hole) {
			error_set("out of memory for a tile's holes");
			return -1;
		}
		if (texture_fill_region(lo->fill, z, zstride, rd[0], rd[1], rd[2],
		                        rd[3], hole) < 0)
			goto cleanup;
	} else {
		for (int i = 0; i < rd[3]; i++)
			if (has_nan(z + (size_t)i * zstride, (size_t)rd[2]))
				return -1;
	}
	j.lo = lo;
	j.z = z + (size_t)(by - rd[1]) * zstride + (bx - rd[0]);
	j.zstride = zstride;
	j.bx = bx;
	j.by = by;
	j.bw = bw;
	j.x0 = tile[0];
	j.y0 = tile[1];
	j.tw = tile[2];
	j.hole = hole;
	j.hstride = (size_t)rd[2];
	j.hx = rd[0];
	j.hy = rd[1];
	j.out = out;
	j.ostride = ostride;
	if (taps_init(&j.box, bx, bw, t->w, t->nc) < 0)
		goto cleanup;
	if (taps_init(&j.tile, tile[0], tile[2], t->w, t->nc) < 0)
		goto cleanup;
	if (texture_operator_init(&op, bw, bh, lo->p.alpha, lo->p.dx,
	                          lo->p.dy) < 0)
		goto cleanup;
	rc = texture_transform(j.z, zstride, &op, tile_source, tile[1] - by,
	                       tile[1] - by + tile[3], tile_sink, &j);
cleanup:
	texture_operator_free(&op);
	taps_free(&j.box);
	taps_free(&j.tile);
	free(hole);
	return rc;
}
