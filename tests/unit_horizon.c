/* unit_horizon - the horizon search (src/lib/horizon.c) against the plain
 * double-precision restatement of method.md section 10 (tests/ref_svf.c)
 * on rough synthetic rasters with nodata holes, from 1 x 1 to larger than
 * the search, square and per-row spacing; its offsets against RVT_py's
 * own table; its tiling, threading and pole-free ground rule. */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "exshade.h"
#include "horizon.h"
#include "ref_svf.h"
#include "unit.h"

/* The contract: every pixel, borders included. */
#define TOL_SVF 1e-5
#define TOL_DEG 1e-3

static double hash01(int x, int y, int seed)
{
	uint32_t h = (uint32_t)x * 374761393u + (uint32_t)y * 668265263u +
	             (uint32_t)seed * 2246822519u;
	h = (h ^ (h >> 13)) * 1274126177u;
	h ^= h >> 16;
	return h / 4294967296.0;
}

/* Value noise: the lattice's hashes, bilinear with a smoothstep. */
static double noise(double x, double y, int seed)
{
	int x0 = (int)floor(x), y0 = (int)floor(y);
	double fx = x - x0, fy = y - y0;
	fx = fx * fx * (3 - 2 * fx);
	fy = fy * fy * (3 - 2 * fy);
	double a = hash01(x0, y0, seed), b = hash01(x0 + 1, y0, seed);
	double c = hash01(x0, y0 + 1, seed), d = hash01(x0 + 1, y0 + 1, seed);
	return (a + (b - a) * fx) + ((c + (d - c) * fx) - (a + (b - a) * fx)) * fy;
}

/* Rough fractal-ish terrain: six octaves of value noise (amplitude AMP
 * metres at 32 pixels, halving with the wavelength) plus pixel-scale
 * roughness; HOLES: about 4 % of the cells nodata, and a 3 x 4 block. */
static float *terrain(int w, int h, int seed, double amp, int holes)
{
	float *z = malloc(sizeof(float) * (size_t)w * h);
	for (int y = 0; y < h; y++)
		for (int x = 0; x < w; x++) {
			double v = 0, a = amp, l = 32;
			for (int o = 0; o < 6; o++, a /= 2, l /= 2)
				v += a * noise(x / l, y / l, seed + o);
			v += 0.3 * amp / 32 * hash01(x, y, seed + 77);
			if (holes && hash01(x, y, seed + 99) < 0.04)
				v = NAN;
			z[(size_t)y * w + x] = (float)v;
		}
	if (holes && w > 6 && h > 5)
		for (int y = h / 3; y < h / 3 + 3; y++)
			for (int x = w / 2; x < w / 2 + 4; x++)
				z[(size_t)y * w + x] = NAN;
	return z;
}

static double *to_double(const float *z, size_t n)
{
	double *d = malloc(sizeof(double) * n);
	for (size_t i = 0; i < n; i++)
		d[i] = z[i];
	return d;
}

/* Largest |kernel - reference| over the raster; a nodata mismatch or a
 * NaN on a valid cell counts as infinite. */
static double compare(const float *got, const double *want, size_t n)
{
	double worst = 0;
	for (size_t i = 0; i < n; i++) {
		if (isnan(want[i]) != isnan(got[i]))
			return INFINITY;
		if (!isnan(want[i]) && fabs(got[i] - want[i]) > worst)
			worst = fabs(got[i] - want[i]);
	}
	return worst;
}

static double worst_svf, worst_deg;

/* The kernel against the reference on one raster, every quantity (the
 * three from one search). */
static int against_reference(const float *z, int w, int h, double ref,
                             const double *dx, const double *dy, double r,
                             int n, int noise_level, int threads)
{
	size_t cells = (size_t)w * h;
	double *zd = to_double(z, cells), *want = malloc(sizeof(double) * cells);
	float *got = malloc(sizeof(float) * cells * 3);
	struct horizon_params p = { r, n, noise_level };
	struct horizon_out out = { got, got + cells, got + 2 * cells };
	int ok = CHECK(horizon_raster(&p, z, w, h, ref, dx, dy, threads, &out) == 0,
	               "%dx%d R %g n %d noise %d: %s", w, h, r, n, noise_level,
	               error_message());
	for (int q = 0; q < 3 && ok; q++) {
		ref_svf(zd, w, h, dx, dy, ref, r, n, noise_level,
		        (enum ref_svf_quantity)q, want);
		double e = compare(got + q * cells, want, cells);
		double tol = q == 0 ? TOL_SVF : TOL_DEG;
		if (q == 0 && e > worst_svf)
			worst_svf = e;
		if (q != 0 && e > worst_deg)
			worst_deg = e;
		ok = CHECK(e <= tol, "%dx%d R %g n %d noise %d quantity %d: off by "
		           "%.3g", w, h, r, n, noise_level, q, e);
	}
	free(zd);
	free(want);
	free(got);
	return ok;
}

/* RVT_py's horizon_shift_vector(12, 5, 2) and four directions of
 * horizon_shift_vector(16, 10, 1): (row, column) shifts, by distance. */
static const int rvt12[12][8] = {
	{ 2, 0, 3, 0, 4, 0, 5, 0 },     { 2, 1, 3, 1, 3, 2, 4, 2 },
	{ 1, 2, 2, 3, 2, 4, 3, 4 },     { 0, 2, 0, 3, 0, 4, 0, 5 },
	{ -1, 2, -1, 3, -2, 3, -2, 4 }, { -2, 1, -3, 2, -4, 2, -4, 3 },
	{ -2, 0, -3, 0, -4, 0, -5, 0 }, { -2, -1, -3, -1, -3, -2, -4, -2 },
	{ -1, -2, -2, -3, -2, -4, -3, -4 }, { 0, -2, 0, -3, 0, -4, 0, -5 },
	{ 1, -2, 1, -3, 2, -3, 2, -4 }, { 2, -1, 3, -2, 4, -2, 4, -3 },
};
static const int rvt16_dir[4] = { 1, 2, 3, 13 };
static const int rvt16_len[4] = { 11, 7, 11, 11 };
static const int rvt16[4][22] = {
	{ 1, 0, 1, 1, 2, 1, 3, 1, 4, 2, 5, 2, 6, 2, 6, 3, 7, 3, 8, 3, 9, 4 },
	{ 1, 1, 2, 2, 3, 3, 4, 4, 5, 5, 6, 6, 7, 7 },
	{ 0, 1, 1, 1, 1, 2, 1, 3, 2, 4, 2, 5, 2, 6, 3, 6, 3, 7, 3, 8, 4, 9 },
	{ 0, -1, 1, -1, 1, -2, 1, -3, 2, -4, 2, -5, 2, -6, 3, -6, 3, -7, 3, -8,
	  4, -9 },
};

static int same_direction(const struct horizon_offsets *o, int k,
                          const int *want, int len)
{
	int ok = CHECK_INT(o->start[k + 1] - o->start[k], len);
	for (int i = 0; ok && i < len; i++) {
		int j = o->start[k] + i;
		ok = CHECK(o->a[j] == want[2 * i] && o->b[j] == want[2 * i + 1],
		           "direction %d sample %d: (%d, %d), RVT_py (%d, %d)", k, i,
		           o->a[j], o->b[j], want[2 * i], want[2 * i + 1]);
		ok = ok && CHECK_NEAR(o->d[j], hypot(want[2 * i], want[2 * i + 1]) * 2.5,
		                      1e-12);
	}
	return ok;
}

static void case_offsets(void)
{
	CASE_BEGIN();
	struct horizon_offsets o;
	/* R 5, noise 3: rmin = round(5 * 0.4) = 2. */
	struct horizon_params p = { 5, 12, 3 };
	CHECK_NEAR(horizon_rmin(&p), 2, 0);
	if (CHECK(horizon_offsets_make(&p, 2.5, 2.5, 2.5, &o) == 0, "%s",
	          error_message())) {
		for (int k = 0; k < 12; k++)
			same_direction(&o, k, rvt12[k], 4);
		CHECK_INT(o.reach_x, 5);
		CHECK_INT(o.reach_y, 5);
		horizon_offsets_free(&o);
	}
	p = (struct horizon_params){ 10, 16, 0 };
	if (CHECK(horizon_offsets_make(&p, 2.5, 2.5, 2.5, &o) == 0, "%s",
	          error_message())) {
		for (int i = 0; i < 4; i++)
			same_direction(&o, rvt16_dir[i], rvt16[i], rvt16_len[i]);
		for (int j = 0; j < o.start[o.n]; j++)
			CHECK_NEAR(o.inv_d[j], 1 / o.d[j], 1e-7 / o.d[j]);
		horizon_offsets_free(&o);
	}
	/* rmin: half to even (R 5, noise 1: 0.5 -> 0 -> 1; R 15: 1.5 -> 2;
	 * R 25: 2.5 -> 2). */
	p = (struct horizon_params){ 5, 16, 1 };
	CHECK_NEAR(horizon_rmin(&p), 1, 0);
	p.radius = 15;
	CHECK_NEAR(horizon_rmin(&p), 2, 0);
	p.radius = 25;
	CHECK_NEAR(horizon_rmin(&p), 2, 0);
	p.radius = 20, p.noise = 3;
	CHECK_NEAR(horizon_rmin(&p), 8, 0);
	/* Out of range. */
	p = (struct horizon_params){ 0.5, 16, 0 };
	CHECK(horizon_check(&p) == -1, "R 0.5 accepted");
	p = (struct horizon_params){ 10, 0, 0 };
	CHECK(horizon_check(&p) == -1, "0 directions accepted");
	p = (struct horizon_params){ 10, 16, 4 };
	CHECK(horizon_check(&p) == -1, "noise 4 accepted");
	/* A pixel 1e-6 as wide as the reference (a pole) would reach 1e7
	 * columns: refused, not overflowed. */
	p = (struct horizon_params){ 10, 16, 0 };
	CHECK(horizon_offsets_make(&p, 30, 30e-6, 30, &o) == -1,
	      "a reach of 1e7 pixels accepted");
	CHECK(horizon_halo(&p, 30, (double[]){ 30, 30e-6 }, (double[]){ 30, 30 }, 2) == -1,
	      "a halo of 1e7 pixels accepted");
	CASE_END("offsets: RVT_py's horizon_shift_vector(12, 5, 2) and (16, 10, 1)");
}

static void case_reflect(void)
{
	CASE_BEGIN();
	/* numpy: np.pad([1, 2, 3], 5, mode='reflect') is
	 * [2 1 2 3 2 1 2 3 2 1 2 3 2]; a single cell repeats. */
	static const int want[13] = { 1, 0, 1, 2, 1, 0, 1, 2, 1, 0, 1, 2, 1 };
	for (int i = -5; i < 8; i++)
		CHECK_INT(horizon_reflect(i, 3), want[i + 5]);
	for (int i = -4; i < 5; i++)
		CHECK_INT(horizon_reflect(i, 1), 0);
	for (int i = -30; i < 40; i++)
		CHECK_INT(horizon_reflect(i, 7), ref_svf_reflect(i, 7));
	CASE_END("reflect: numpy's, repeated past the raster");
}

static void case_elementary(void)
{
	CASE_BEGIN();
	double worst = 0, worst_s = 0;
	for (double t = -1e6; t <= 1e6;) {
		float f = (float)t;
		double e = fabs(horizon_atanf(f) - atan((double)f));
		if (e > worst)
			worst = e;
		if (f >= 0) {
			double es = fabs(horizon_sin_atanf(f) - sin(atan((double)f)));
			if (es > worst_s)
				worst_s = es;
		}
		double at = fabs(t);
		t += at < 1e-3 ? 1.3e-6 : at * 3.1e-4;
	}
	CHECK(worst < 2e-7, "atan off by %.3g", worst);
	CHECK(worst_s < 2e-7, "sin(atan) off by %.3g", worst_s);
	CHECK_NEAR(horizon_atanf(-1000), atan(-1000.0), 2e-7);
	CHECK_NEAR(horizon_sin_atanf(1e30f), 1, 1e-7);
	CHECK_NEAR(horizon_sin_atanf(0), 0, 0);
	CASE_END("elementary: float atan %.2g, sin(atan) %.2g from double",
	         worst, worst_s);
}

/* Rasters from 1 x 1 to larger than the search, with holes, against the
 * reference for several R, directions and noise levels. */
static void case_square(void)
{
	CASE_BEGIN();
	static const int sizes[][2] = { { 1, 1 }, { 1, 17 }, { 23, 1 }, { 2, 2 },
	                                { 7, 5 },  { 12, 9 }, { 37, 29 },
	                                { 64, 61 } };
	static const double radii[] = { 5, 10, 13, 20 };
	static const int dirs[] = { 8, 16, 13, 32 };
	int cases = 0;
	worst_svf = worst_deg = 0;
	for (size_t s = 0; s < sizeof sizes / sizeof *sizes; s++) {
		int w = sizes[s][0], h = sizes[s][1];
		float *z = terrain(w, h, (int)s + 1, 40, w * h > 20);
		for (int i = 0; i < 4; i++)
			for (int nl = 0; nl < 4; nl++, cases++)
				if (!against_reference(z, w, h, 1.5, NULL, NULL, radii[i],
				                       dirs[(i + nl) % 4], nl, 1))
					break;
		free(z);
	}
	CASE_END("square pixels: %d rasters 1x1..64x61 with holes, every quantity: "
	         "svf within %.2g, openness within %.2g degrees", cases,
	         worst_svf, worst_deg);
}

/* Every R 5..20, directions 8..32, noise 0..3 on one raster with holes
 * (each R with a few direction counts). */
static void case_sweep(void)
{
	CASE_BEGIN();
	int w = 41, h = 33, cases = 0;
	float *z = terrain(w, h, 11, 25, 1);
	worst_svf = worst_deg = 0;
	for (int r = 5; r <= 20; r++)
		for (int n = 8 + r % 3; n <= 32; n += 7)
			for (int nl = 0; nl < 4; nl++, cases++)
				if (!against_reference(z, w, h, 2.0, NULL, NULL, r, n, nl, 1))
					goto done;
done:
	free(z);
	CASE_END("R 5..20, 8..32 directions, noise 0..3: %d runs, svf within "
	         "%.2g, openness within %.2g degrees", cases, worst_svf, worst_deg);
}

/* A raster in degrees around 60 N: per-row spacing on a sphere (the
 * kernel takes any dx, dy per row; the geodesic ones come from
 * spacing.c). */
#define EARTH 6371008.8
static void latlon_spacing(int h, double lat_c, double dlat, double dlon,
                           double *dx, double *dy)
{
	for (int r = 0; r < h; r++) {
		double lat = lat_c + (h / 2 - r) * dlat;
		dy[r] = EARTH * dlat * M_PI / 180;
		dx[r] = EARTH * cos(lat * M_PI / 180) * dlon * M_PI / 180;
	}
}

static void case_per_row(void)
{
	CASE_BEGIN();
	int w = 47, h = 39;
	double *dx = malloc(sizeof(double) * h), *dy = malloc(sizeof(double) * h);
	/* 3 arc-seconds: pixels about 46 m wide and 93 m tall. */
	latlon_spacing(h, 60, 1.0 / 1200, 1.0 / 1200, dx, dy);
	double ref = fmin(dx[h / 2], dy[h / 2]);
	float *z = terrain(w, h, 5, 60, 1);
	worst_svf = worst_deg = 0;
	for (int r = 5; r <= 20; r += 5)
		for (int nl = 0; nl < 4; nl++)
			against_reference(z, w, h, ref, dx, dy, r, r == 15 ? 24 : 16, nl,
			                  2);
	struct horizon_params p = { 10, 16, 0 };
	int halo = horizon_halo(&p, ref, dx, dy, h);
	/* Along x, ref / dx is about 1 (above 1 north of the centre row), so
	 * 10 or 11 columns; along y about 5 rows. */
	CHECK(halo == 10 || halo == 11, "halo %d", halo);
	struct horizon_offsets o;
	if (CHECK(horizon_offsets_make(&p, ref, dx[h / 2], dy[h / 2], &o) == 0,
	          "%s", error_message())) {
		CHECK_INT(o.reach_x, 10);
		CHECK_INT(o.reach_y, 5);
		horizon_offsets_free(&o);
	}
	free(z);
	free(dx);
	free(dy);
	CASE_END("per-row spacing at 60 N (3\" pixels): svf within %.2g, openness "
	         "within %.2g degrees", worst_svf, worst_deg);
}

/* Smooth terrain in ground metres (X east, Y north). */
static double ground_height(double X, double Y)
{
	return 40 * sin(X / 620.0 + 0.4) * cos(Y / 540.0 - 0.3) +
	       25 * sin((X + 0.6 * Y) / 380.0) + 12 * cos((X - Y) / 260.0);
}

/* The same terrain on square projected pixels: the svf of a square
 * raster of size S around (X, Y), from the reference. */
static double square_svf(double X, double Y, double s, int r, int n)
{
	int m = 2 * r + 1;
	double *z = malloc(sizeof(double) * m * m), *out = malloc(sizeof(double) * m * m);
	for (int i = 0; i < m; i++)
		for (int j = 0; j < m; j++)
			z[i * m + j] = ground_height(X + (j - r) * s, Y - (i - r) * s);
	ref_svf(z, m, m, NULL, NULL, s, r, n, 0, REF_SVF, out);
	double v = out[r * m + r];
	free(z);
	free(out);
	return v;
}

/* At 60 N a raster in degrees gives the same as the same terrain on
 * square projected pixels, within the offsets' rounding: its pixels are
 * twice as tall as the reference, so a sample's north-south position is
 * rounded to two reference pixels instead of one and the search's reach
 * differs by up to a reference pixel (0.005 in svf measured on this
 * terrain, where 1 - svf is 0.04 on average).  Taking its pixels as
 * square (as RVT_py does) is ten times farther off. */
static void case_latlon_equivalence(void)
{
	CASE_BEGIN();
	int w = 61, h = 61, r = 10, n = 16;
	double dlat = 1.0 / 1200, *dx = malloc(sizeof(double) * h),
	       *dy = malloc(sizeof(double) * h);
	latlon_spacing(h, 60, dlat, dlat, dx, dy);
	double ref = fmin(dx[h / 2], dy[h / 2]);
	float *z = malloc(sizeof(float) * w * h), *got = malloc(sizeof(float) * w * h),
	      *naive = malloc(sizeof(float) * w * h);
	/* Ground position of cell (i, j): north of the centre row by the
	 * meridian arc, east by the parallel's arc at the row's latitude. */
	for (int i = 0; i < h; i++)
		for (int j = 0; j < w; j++) {
			double Y = (h / 2 - i) * dy[i], X = (j - w / 2) * dx[i];
			z[i * w + j] = (float)ground_height(X, Y);
		}
	struct horizon_params p = { r, n, 0 };
	struct horizon_out o_got = { got, NULL, NULL }, o_naive = { naive, NULL, NULL };
	int ok = CHECK(horizon_raster(&p, z, w, h, ref, dx, dy, 1, &o_got) == 0,
	               "%s", error_message());
	double *sq = malloc(sizeof(double) * h), *sq_dy = malloc(sizeof(double) * h);
	for (int i = 0; i < h; i++)
		sq[i] = sq_dy[i] = dx[i];
	ok = ok && CHECK(horizon_raster(&p, z, w, h, ref, sq, sq_dy, 1, &o_naive) == 0,
	                 "%s", error_message());
	double worst = 0, worst_naive = 0, mean_dev = 0;
	int cells = 0;
	for (int i = r; ok && i < h - r; i += 3)
		for (int j = r; j < w - r; j += 3) {
			double Y = (h / 2 - i) * dy[i], X = (j - w / 2) * dx[i];
			double want = square_svf(X, Y, ref, r, n);
			double e = fabs(got[i * w + j] - want), en = fabs(naive[i * w + j] - want);
			if (e > worst)
				worst = e;
			if (en > worst_naive)
				worst_naive = en;
			mean_dev += 1 - want;
			cells++;
		}
	mean_dev /= cells;
	CHECK(worst < 0.01, "lat/lon off the square raster by %.3g", worst);
	CHECK(worst_naive > 4 * worst, "naive %.3g, ground %.3g", worst_naive, worst);
	free(z);
	free(got);
	free(naive);
	free(sq);
	free(sq_dy);
	free(dx);
	free(dy);
	CASE_END("60 N in degrees = square projected pixels within %.2g (1 - svf "
	         "%.2g on average; pixels taken as square: %.2g)", worst, mean_dev,
	         worst_naive);
}

/* A tile of a larger raster, padded by horizon_reflect_edges(), gives the
 * whole raster's cells bit for bit, at every edge and in the middle; two
 * threads give one thread's floats; each quantity alone, or any two,
 * the floats of the three computed together. */
static void case_tiles(void)
{
	CASE_BEGIN();
	int w = 53, h = 44;
	size_t cells = (size_t)w * h;
	float *z = terrain(w, h, 21, 50, 1);
	float *all = malloc(sizeof(float) * cells * 3), *two = malloc(sizeof(float) * cells * 3);
	struct horizon_params p = { 9, 16, 1 };
	struct horizon_out o_all = { all, all + cells, all + 2 * cells };
	struct horizon_out o_two = { two, two + cells, two + 2 * cells };
	horizon_raster(&p, z, w, h, 1, NULL, NULL, 1, &o_all);
	horizon_raster(&p, z, w, h, 1, NULL, NULL, 2, &o_two);
	CHECK(memcmp(all, two, sizeof(float) * cells * 3) == 0, "two threads differ");
	/* Every subset of the quantities (bit q of SET). */
	for (int set = 1; set < 7; set++) {
		struct horizon_out sub = { NULL, NULL, NULL };
		for (int q = 0; q < 3; q++)
			if (set & (1 << q))
				*horizon_out_slot(&sub, (enum horizon_quantity)q) = two + q * cells;
		memset(two, 0, sizeof(float) * cells * 3);
		horizon_raster(&p, z, w, h, 1, NULL, NULL, 1, &sub);
		for (int q = 0; q < 3; q++)
			if (set & (1 << q))
				CHECK(memcmp(two + q * cells, all + q * cells,
				             sizeof(float) * cells) == 0,
				      "quantity %d computed with set %d differs", q, set);
	}
	struct horizon_offsets o;
	int ok = CHECK(horizon_offsets_make(&p, 1, 1, 1, &o) == 0, "%s",
	               error_message());
	static const int cores[][4] = { { 0, 0, 10, 7 }, { 40, 30, 53, 44 },
	                                { 5, 20, 48, 23 }, { 0, 43, 53, 44 },
	                                { 52, 0, 53, 44 } };
	for (int t = 0; ok && t < 5; t++) {
		int cx0 = cores[t][0], cy0 = cores[t][1], cx1 = cores[t][2],
		    cy1 = cores[t][3], e = 9, cw = cx1 - cx0;
		int bw = cw + 2 * e, bh = cy1 - cy0 + 2 * e;
		float *b = malloc(sizeof(float) * bw * bh), *row = malloc(sizeof(float) * cw * 3);
		/* The cells of the block inside the raster, then the mirror. */
		for (int y = 0; y < bh; y++)
			for (int x = 0; x < bw; x++) {
				int ry = cy0 - e + y, rx = cx0 - e + x;
				b[y * bw + x] = ry >= 0 && ry < h && rx >= 0 && rx < w ?
				                z[ry * w + rx] : -12345.f;
			}
		horizon_reflect_edges(b, bw, cx0 - e, cy0 - e, bw, bh, w, h);
		struct horizon_out r = { row, row + cw, row + 2 * cw };
		for (int y = cy0; y < cy1; y++) {
			horizon_row(&o, b + (y - cy0 + e) * bw + e, bw, cw, &r);
			for (int q = 0; q < 3; q++)
				CHECK(memcmp(row + q * cw, all + q * cells + y * w + cx0,
				             sizeof(float) * cw) == 0,
				      "quantity %d tile %d row %d differs", q, t, y);
		}
		free(b);
		free(row);
	}
	if (ok)
		horizon_offsets_free(&o);
	free(z);
	free(all);
	free(two);
	CASE_END("tiles, threads and subsets: bit for bit the whole raster");
}

/* Nodata: NaN exactly at nodata; a cell whose every sample is nodata
 * sees no horizon (t = -1000: svf 1, openness 180 - 0.057 degrees). */
static void case_nodata(void)
{
	CASE_BEGIN();
	int w = 25, h = 25;
	float *z = malloc(sizeof(float) * w * h), *out = malloc(sizeof(float) * w * h);
	for (int i = 0; i < w * h; i++)
		z[i] = NAN;
	z[12 * w + 12] = 100;
	struct horizon_params p = { 10, 16, 0 };
	struct horizon_out o = { out, NULL, NULL };
	horizon_raster(&p, z, w, h, 1, NULL, NULL, 1, &o);
	CHECK_NEAR(out[12 * w + 12], 1, 0);
	int nan_ok = 1;
	for (int i = 0; i < w * h; i++)
		if (i != 12 * w + 12 && !isnan(out[i]))
			nan_ok = 0;
	CHECK(nan_ok, "a nodata cell is not NaN");
	o = (struct horizon_out){ NULL, out, NULL };
	horizon_raster(&p, z, w, h, 1, NULL, NULL, 1, &o);
	CHECK_NEAR(out[12 * w + 12], 90 - atan(-1000.0) * 180 / M_PI, 2e-5);
	free(z);
	free(out);
	CASE_END("nodata: skipped, NaN in the output, never on a valid cell");
}


/* horizon_reach() against the offsets' own reach, over radii (whole and
 * not), directions, noise levels and pixel shapes. */
static void case_reach(void)
{
	CASE_BEGIN();
	int cases = 0, bad = 0;
	static const double shapes[][2] = { { 30, 30 }, { 30, 92.7 }, { 92.7, 30 },
	                                    { 15.2, 15.2 * 1.7 }, { 5, 40 } };
	for (int si = 0; si < 5; si++)
		for (double r = 1; r <= 23; r += 1.7)
			for (int n = 1; n <= 40; n += 3)
				for (int noise = 0; noise <= 3; noise++) {
					struct horizon_params p = { r, n, noise };
					struct horizon_offsets o;
					double dx = shapes[si][0], dy = shapes[si][1];
					double ref = dx < dy ? dx : dy;
					int rx, ry;
					if (horizon_offsets_make(&p, ref, dx, dy, &o) < 0 ||
					    horizon_reach(&p, ref, dx, dy, &rx, &ry) < 0) {
						bad++;
						continue;
					}
					cases++;
					bad += rx != o.reach_x || ry != o.reach_y;
					horizon_offsets_free(&o);
				}
	CHECK(bad == 0, "%d of %d differ", bad, cases);
	CASE_END("horizon_reach = the offsets' reach (%d parameter sets)", cases);
}

int main(void)
{
	case_offsets();
	case_reach();
	case_reflect();
	case_elementary();
	case_square();
	case_sweep();
	case_per_row();
	case_latlon_equivalence();
	case_tiles();
	case_nodata();
	return unit_exit();
}
