/* unit_render.c - render_run on small grids in memory: planes, symmetry
 * under rotation and mirroring, nodata, invariance to a height offset,
 * the z factor and per-row spacing, and the sink/progress contract. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "exshade.h"
#include "mem.h"
#include "plan.h"
#include "render.h"
#include "shade.h"
#include "smooth.h"
#include "unit.h"

static const char *const METHODS[4] = { "lambert", "cosine", "toon",
                                        "exaggerated" };

/* The options of a run, as src/main.c's make_job turns them into a job. */
struct opts {
	const char *method;
	double az, alt, a, power, contrast, zfactor, sigma;
	int b;                    /* 0: plan_default_scales */
};

static struct opts defaults(const char *method)
{
	struct opts o = { method, 315, 45, 30, -0.5, 1, 1, 1, 0 };
	return o;
}

static void make_job(const struct opts *o, const float *z, int w, int h,
                     const double *dx, const double *dy,
                     struct render_job *job)
{
	memset(job, 0, sizeof *job);
	job->w = w;
	job->h = h;
	job->z = z;
	job->dx = dx;
	job->dy = dy;
	job->zfactor = o->zfactor;
	job->method = shade_find(o->method);
	job->smooth = &smooth_exact;
	job->sigma1 = o->sigma;
	struct shade_params *p = &job->shade;
	shade_light(o->az, o->alt, p->l);
	p->a = o->a;
	p->eps = 1e-3;
	p->b = o->b ? o->b : plan_default_scales(w, h, o->sigma);
	plan_weights(p->b, o->sigma, o->power, o->contrast, p->k);
}

struct collect {
	float *c;
	int w, h, next, bad_order;
};

static int collect_row(void *data, int y, const float *c, size_t plane)
{
	struct collect *s = data;
	if (y != s->next++ || y < 0 || y >= s->h) {
		s->bad_order = 1;
		return -1;
	}
	memcpy(s->c + (size_t)y * s->w, c, sizeof(float) * (size_t)s->w);
	return 0;
}

static double *constant_rows(int h, double v)
{
	double *d = malloc(sizeof(double) * (size_t)h);
	for (int r = 0; r < h; r++)
		d[r] = v;
	return d;
}

/* Shade W x H heights Z with spacings DX, DY per row (NULL: constant
 * SPACING).  Returns the W x H values (NaN at nodata), or NULL after
 * reporting the failure. */
static float *render_sp(const float *z, int w, int h, const double *dx,
                        const double *dy, const struct opts *o)
{
	struct render_job job;
	make_job(o, z, w, h, dx, dy, &job);
	struct collect s = { malloc(sizeof(float) * (size_t)w * h), w, h, 0, 0 };
	for (int k = 0; k < w * h; k++)
		s.c[k] = -7;   /* never a valid output */
	int rc = render_run(&job, collect_row, &s, NULL, NULL);
	if (!CHECK(rc == 0 && !s.bad_order && s.next == h,
	           "render_run %s: rc %d (%s), %d rows, order %s", o->method, rc,
	           rc ? error_message() : "", s.next,
	           s.bad_order ? "wrong" : "ok")) {
		free(s.c);
		return NULL;
	}
	return s.c;
}

static float *render(const float *z, int w, int h, double spacing,
                     const struct opts *o)
{
	double *dx = constant_rows(h, spacing), *dy = constant_rows(h, spacing);
	float *c = render_sp(z, w, h, dx, dy, o);
	free(dx);
	free(dy);
	return c;
}

/* n0 . l by hand, for slopes (zx, zy). */
static double hand_dot(double zx, double zy, const double l[3])
{
	return (-zx * l[0] - zy * l[1] + l[2]) / sqrt(1 + zx * zx + zy * zy);
}

/* The single-scale formulas of method.md 5, written out again. */
static double hand_pixel(const char *m, double zx, double zy,
                         const struct opts *o)
{
	double l[3];
	shade_light(o->az, o->alt, l);
	double d = hand_dot(zx, zy, l);
	if (!strcmp(m, "lambert"))
		return d > 0 ? d : 0;
	if (!strcmp(m, "cosine"))
		return 0.5 + 0.5 * d;
	double t = o->a * d;
	return 0.5 + 0.5 * (t > 1 ? 1 : t < -1 ? -1 : t);
}

/* k_b = K r^b (1 - r) / (1 - r^(b+1)), r = 2^(P/2) (closed form). */
static double hand_kb(int b, double P, double K)
{
	if (P == 0)
		return K / (b + 1);
	double r = pow(2, P / 2);
	return K * pow(r, b) * (1 - r) / (1 - pow(r, b + 1));
}

static int radius_b(int b, double sigma1)
{
	return (int)ceil(4 * sigma1 * pow(2, (b - 1) / 2.0));
}

/* Within Chebyshev reach R of one of the four corners. */
static int near_corner(int r, int c, int w, int h, int R)
{
	return (r <= R || r >= h - 1 - R) && (c <= R || c >= w - 1 - R);
}

/* (a) Planes.  z = 0.3 x + 0.2 y with x east, y north, dx = dy = 10:
 * heights 3c - 2r + 100 (exact in float), slopes exactly (0.3, 0.2) but
 * (0.15, 0.2) at the four corners (gdaldem's corner rule).  Light 315/45:
 *   n0 . l = (sqrt 1/2 + 0.15 - 0.1) / sqrt 1.13 = 0.712226149
 *   corners: (sqrt 1/2 + 0.075 - 0.1) / sqrt 1.0625 = 0.661740778
 * Exaggerated: where every smoothed normal equals n0, n_i . p_i =
 * n0 . l - (n0 . n0)(n0 . l) = 0, so every detail term vanishes and
 * c = 1/2 + 1/2 k_b (n0 . l); for 40 x 32, b = 3 and with P = -0.5
 * k_3 = 2 r^3 (1 - r), r = 2^-1/4: k_3 = 0.189207115, c = 0.567379127.
 * That holds outside the corner squares of reach R_3 = ceil(4 * 2) = 8,
 * which the halved corner slopes cannot affect. */
static void case_plane(void)
{
	enum { W = 40, H = 32 };
	float z[W * H];
	for (int r = 0; r < H; r++)
		for (int c = 0; c < W; c++)
			z[r * W + c] = (float)(3 * c - 2 * r + 100);
	for (int m = 0; m < 4; m++) {
		struct opts o = defaults(METHODS[m]);
		if (m == 2)
			o.a = 0.8;   /* toon unsaturated: 0.5 + 0.4 n0.l */
		CASE_BEGIN();
		float *c = render(z, W, H, 10.0, &o);
		if (c && m < 3) {
			double v = hand_pixel(METHODS[m], 0.3, 0.2, &o),
			       vc = hand_pixel(METHODS[m], 0.15, 0.2, &o);
			for (int k = 0; k < W * H; k++) {
				int r = k / W, x = k % W;
				double want = near_corner(r, x, W, H, 0) ? vc : v;
				if (!CHECK_NEAR(c[k], want, 1e-6)) {
					printf("#     at row %d col %d\n", r, x);
					break;
				}
			}
			if (m == 0) {
				CHECK_NEAR(c[W + 1], 0.712226149, 1e-6);
				CHECK_NEAR(c[0], 0.661740778, 1e-6);
			}
		} else if (c) {
			CHECK_NEAR(hand_kb(3, -0.5, 1), 0.189207115, 1e-9);
			double want = 0.5 + 0.5 * hand_kb(3, -0.5, 1) * 0.712226149;
			CHECK_NEAR(want, 0.567379127, 1e-9);
			int R = radius_b(3, 1), checked = 0;
			for (int k = 0; k < W * H; k++) {
				int r = k / W, x = k % W;
				CHECK(c[k] >= 0 && c[k] <= 1, "c[%d,%d] = %g", r, x, c[k]);
				if (near_corner(r, x, W, H, R))
					continue;
				checked++;
				if (!CHECK_NEAR(c[k], want, 1e-5)) {
					printf("#     at row %d col %d\n", r, x);
					break;
				}
			}
			CHECK(checked > W * H / 2, "only %d pixels compared", checked);
		}
		free(c);
		CASE_END("plane z = 0.3x + 0.2y, %s: constant %s", METHODS[m],
		         m < 3 ? "(corners: zx halved)"
		               : "1/2 + 1/2 k_b n0.l = 0.567379 outside the corner "
		                 "squares");
	}

	/* A plane without east-west slope, z = 0.25 y on dy = 4 (heights
	 * 50 - r): the corner rule changes nothing, every pixel of every
	 * method is the same, and exaggerated gives 1/2 + 1/2 k_3 n0.l with
	 * n0 . l = (sqrt 1/2 - 0.125) / sqrt 1.0625 = 0.564726528. */
	for (int r = 0; r < H; r++)
		for (int c = 0; c < W; c++)
			z[r * W + c] = (float)(50 - r);
	for (int m = 0; m < 4; m++) {
		struct opts o = defaults(METHODS[m]);
		if (m == 2)
			o.a = 0.8;
		CASE_BEGIN();
		float *c = render(z, W, H, 4.0, &o);
		double want = m < 3 ? hand_pixel(METHODS[m], 0, 0.25, &o)
		                    : 0.5 + 0.5 * hand_kb(3, -0.5, 1) * 0.564726528;
		for (int k = 0; c && k < W * H; k++)
			if (!CHECK_NEAR(c[k], want, m < 3 ? 1e-6 : 1e-5)) {
				printf("#     at row %d col %d\n", k / W, k % W);
				break;
			}
		free(c);
		CASE_END("plane z = 0.25y, %s: %.6f at every pixel, corners "
		         "included", METHODS[m], want);
	}
}

/* Flat: n0 = (0, 0, 1) everywhere, c = 1/2 + 1/2 k_b sin(alt). */
static void case_flat(void)
{
	enum { W = 37, H = 29 };
	float z[W * H];
	for (int k = 0; k < W * H; k++)
		z[k] = 1234.0f;
	struct {
		double alt, P, K;
		int b;
		double want;
	} t[4] = {
		{ 45, -0.5, 1, 3, 0.566894817 },   /* k_3 = 0.189207 */
		{ 30, 1, 2, 4, 0.677894149 },      /* k_4 = 0.711577 */
		{ 90, 0, 1, 5, 0.5 + 0.5 / 6 },    /* k_5 = 1/6 */
		{ 45, 10, 10, 4, 1.0 },            /* 0.5 + 0.5 k_4 0.707 > 1 */
	};
	for (int i = 0; i < 4; i++) {
		CASE_BEGIN();
		struct opts o = defaults("exaggerated");
		o.alt = t[i].alt;
		o.power = t[i].P;
		o.contrast = t[i].K;
		o.b = t[i].b;
		double want = 0.5 + 0.5 * hand_kb(t[i].b, t[i].P, t[i].K) *
		                          sin(t[i].alt * M_PI / 180);
		if (want > 1)
			want = 1;
		CHECK_NEAR(want, t[i].want, 1e-9);
		float *c = render(z, W, H, 30.0, &o);
		for (int k = 0; c && k < W * H; k++)
			if (!CHECK_NEAR(c[k], want, 1e-6))
				break;
		free(c);
		CASE_END("flat, exaggerated alt %g P %g K %g b %d: 1/2 + 1/2 k_b "
		         "sin(alt) = %.6f", t[i].alt, t[i].P, t[i].K, t[i].b, want);
	}
}

/* A non-symmetric test surface: three bumps and a tilt, in metres on a
 * grid of N x N, 10 m pixels (slopes below about 0.35). */
static void bumps(float *z, int n, double quantum)
{
	for (int r = 0; r < n; r++)
		for (int c = 0; c < n; c++) {
			double x = c * 48.0 / n, y = r * 48.0 / n;
			double v = 25 * exp(-((x - 15) * (x - 15) +
			                      (y - 20) * (y - 20)) / 50) +
			           18 * exp(-((x - 33) * (x - 33) +
			                      (y - 12) * (y - 12)) / 30) -
			           15 * exp(-((x - 28) * (x - 28) +
			                      (y - 35) * (y - 35)) / 80) +
			           0.4 * x + 0.9 * y + 3 * sin(0.3 * x + 0.2 * y);
			z[r * n + c] = (float)(quantum > 0 ? round(v / quantum) *
			                                     quantum : v);
		}
}

/* (b) Symmetry.  Turning the DEM a quarter turn clockwise,
 * R[r][c] = Z[n-1-c][r] (north goes east), with the light's azimuth
 * turned by +90 degrees, turns the image: Horn's operator, the
 * extrapolated edges, the reflecting border and the separable sampled
 * Gaussian are all invariant under the quarter turn.  Not the corner
 * rule: it repeats a column, never a row, so the four corner pixels
 * differ, and for exaggerated everything the blur carries them to (the
 * squares of reach R_b at the corners) may differ too; the rest must agree
 * to float rounding.  Mirroring east-west (c -> n-1-c, az -> 360 - az)
 * and north-south (r -> n-1-r, az -> 180 - az) keeps even the corner rule,
 * so every pixel must agree. */
static void case_symmetry(void)
{
	enum { N = 48 };
	float z[N * N], zr[N * N], ze[N * N], zn[N * N];
	bumps(z, N, 0);
	for (int r = 0; r < N; r++)
		for (int c = 0; c < N; c++) {
			zr[r * N + c] = z[(N - 1 - c) * N + r];
			ze[r * N + c] = z[r * N + (N - 1 - c)];
			zn[r * N + c] = z[(N - 1 - r) * N + c];
		}
	const double az[2] = { 315, 200 }, alt[2] = { 45, 30 };
	const char *ms[2] = { "lambert", "exaggerated" };
	for (int mi = 0; mi < 2; mi++)
		for (int li = 0; li < 2; li++) {
			struct opts o = defaults(ms[mi]);
			o.az = az[li];
			o.alt = alt[li];
			int b = plan_default_scales(N, N, 1), R = radius_b(b, 1);
			int multi = mi == 1;
			double tol = multi ? 1e-5 : 1e-6;
			float *c0 = render(z, N, N, 10.0, &o);
			o.az = az[li] + 90;
			float *c1 = render(zr, N, N, 10.0, &o);
			o.az = 360 - az[li];
			float *c2 = render(ze, N, N, 10.0, &o);
			o.az = 180 - az[li];
			float *c3 = render(zn, N, N, 10.0, &o);

			CASE_BEGIN();
			double corner_max = 0, spread = 0;
			int checked = 0;
			for (int r = 0; c0 && c1 && r < N; r++)
				for (int c = 0; c < N; c++) {
					double got = c1[r * N + c],
					       want = c0[(N - 1 - c) * N + r];
					spread = fmax(spread, fabs(want - c0[0]));
					if (near_corner(r, c, N, N, multi ? R : 0)) {
						corner_max = fmax(corner_max, fabs(got - want));
						continue;
					}
					checked++;
					if (!CHECK_NEAR(got, want, tol)) {
						printf("#     rotated row %d col %d\n", r, c);
						r = N;
						break;
					}
				}
			CHECK(checked > N * N / 2, "only %d pixels compared", checked);
			/* the surface must really vary, and the corners really
			 * differ: the test would be vacuous otherwise */
			CHECK(spread > 0.2, "image spread %g", spread);
			CHECK(corner_max > 1e-4, "corners agree to %g", corner_max);
			CASE_END("quarter turn, %s, az %g alt %g: image turns (%d px; "
			         "corner %s differ by up to %.3g)", ms[mi], az[li],
			         alt[li], checked, multi ? "squares" : "pixels",
			         corner_max);

			CASE_BEGIN();
			for (int r = 0; c0 && c2 && c3 && r < N; r++)
				for (int c = 0; c < N; c++) {
					if (!CHECK_NEAR(c2[r * N + c], c0[r * N + N - 1 - c],
					                tol) ||
					    !CHECK_NEAR(c3[r * N + c],
					                c0[(N - 1 - r) * N + c], tol)) {
						printf("#     mirrored row %d col %d\n", r, c);
						r = N;
						break;
					}
				}
			CASE_END("mirror east-west and north-south, %s, az %g: every "
			         "pixel, corners included", ms[mi], az[li]);
			free(c0);
			free(c1);
			free(c2);
			free(c3);
		}
}

/* (c) Nodata.  Holes: a 3x3 block inside, a cell on the north edge, the
 * south-east corner.  They come out NaN, everything else finite in
 * [0, 1], and pixels out of reach of every hole are unchanged: Horn's
 * window reaches 1 pixel (lambert must agree there exactly), and the
 * exaggerated bands reach 1 + R_b pixels more (agreement to 1e-5). */
static void case_nodata(void)
{
	enum { N = 64 };
	float z[N * N], zh[N * N];
	bumps(z, N, 0);
	memcpy(zh, z, sizeof z);
	static unsigned char hole[N * N];
	for (int r = 30; r <= 32; r++)
		for (int c = 20; c <= 22; c++)
			hole[r * N + c] = 1;
	hole[0 * N + 45] = 1;
	hole[(N - 1) * N + N - 1] = 1;
	for (int k = 0; k < N * N; k++)
		if (hole[k])
			zh[k] = NAN;
	for (int mi = 0; mi < 4; mi++) {
		struct opts o = defaults(METHODS[mi]);
		o.b = 3;
		if (mi == 2)
			o.a = 1.5;   /* unsaturated toon, so that holes show */
		int multi = mi == 3;
		int reach = multi ? 1 + radius_b(3, 1) : 1;
		double tol = multi ? 1e-5 : 1e-7;
		CASE_BEGIN();
		float *c0 = render(z, N, N, 10.0, &o), *c1 = render(zh, N, N, 10.0, &o);
		int far = 0, near = 0, nan = 0;
		for (int r = 0; c0 && c1 && r < N; r++)
			for (int c = 0; c < N; c++) {
				float v = c1[r * N + c];
				if (hole[r * N + c]) {
					nan++;
					CHECK_NAN(v);
					continue;
				}
				if (!CHECK(isfinite(v) && v >= 0 && v <= 1,
				           "row %d col %d: %g", r, c, v))
					continue;
				int d = N;   /* Chebyshev distance to the nearest hole */
				for (int k = 0; k < N * N; k++)
					if (hole[k]) {
						int dd = abs(k / N - r), dc = abs(k % N - c);
						int m = dd > dc ? dd : dc;
						if (m < d)
							d = m;
					}
				if (d <= reach) {
					near += fabs(v - c0[r * N + c]) > 1e-3;
					continue;
				}
				far++;
				if (!CHECK_NEAR(v, c0[r * N + c], tol))
					printf("#     row %d col %d, %d from a hole\n", r, c, d);
			}
		CHECK_INT(nan, 11);
		CHECK(far > N * N / 2, "only %d far pixels", far);
		CHECK(near > 0, "the holes changed nothing near them");
		free(c0);
		free(c1);
		CASE_END("nodata, %s: holes NaN, others in [0,1], unchanged beyond "
		         "%d px of a hole (%d px)", METHODS[mi], reach, far);
	}

	/* All nodata: every value NaN.  One valid cell among holes: it is
	 * flat (its neighbours take its own height), and so is every
	 * smoothed normal (only it has weight): 1/2 + 1/2 k_b sin(alt) for
	 * exaggerated, sin(alt) for lambert. */
	CASE_BEGIN();
	float g[9 * 9];
	for (int k = 0; k < 81; k++)
		g[k] = NAN;
	for (int mi = 0; mi < 4; mi++) {
		struct opts o = defaults(METHODS[mi]);
		float *c = render(g, 9, 9, 10.0, &o);
		for (int k = 0; c && k < 81; k++)
			CHECK_NAN(c[k]);
		free(c);
	}
	g[4 * 9 + 4] = 100;
	struct opts o = defaults("exaggerated");
	o.b = 2;
	float *c = render(g, 9, 9, 10.0, &o);
	if (c) {
		CHECK_NEAR(c[40], 0.5 + 0.5 * hand_kb(2, -0.5, 1) * sqrt(0.5),
		           1e-6);
		for (int k = 0; k < 81; k++)
			if (k != 40)
				CHECK_NAN(c[k]);
	}
	free(c);
	o = defaults("lambert");
	c = render(g, 9, 9, 10.0, &o);
	if (c)
		CHECK_NEAR(c[40], sqrt(0.5), 1e-6);
	free(c);
	CASE_END("all-nodata grid gives NaN; a lone valid cell is flat "
	         "(exaggerated 1/2 + 1/2 k_2 sin 45, lambert sin 45)");
}

/* Holes never leak into the smoothing.  One valid column in a sea of
 * nodata, heights 2r + 7 on 4 m pixels: in each cell's window the six
 * missing neighbours take the centre value, so
 *   zx = 0,  zy = 2 (z[r-1] - z[r+1]) / (8 dy) = 2 * -4 / 32 = -0.25
 * for every cell, the ends included (the extrapolated rows continue the
 * column, their NaN neighbours take the centre too).  Averaging only the
 * valid cells, every smoothed normal is that same n0, so exaggerated
 * gives 1/2 + 1/2 k_b n0.l, n0 . l = (sqrt 1/2 + 0.125) / sqrt 1.0625 =
 * 0.807262; a hole counted as a flat cell would tilt them toward
 * vertical. */
static void case_strip(void)
{
	enum { W = 21, H = 30 };
	float z[W * H];
	for (int k = 0; k < W * H; k++)
		z[k] = NAN;
	for (int r = 0; r < H; r++)
		z[r * W + 10] = (float)(2 * r + 7);
	for (int mi = 0; mi < 4; mi += 3) {
		CASE_BEGIN();
		struct opts o = defaults(METHODS[mi]);
		o.b = 4;
		double l[3];
		shade_light(o.az, o.alt, l);
		CHECK_NEAR(hand_dot(0, -0.25, l), 0.807262153, 1e-9);
		double want = mi == 0 ? hand_dot(0, -0.25, l)
		                      : 0.5 + 0.5 * hand_kb(4, -0.5, 1) *
		                                    hand_dot(0, -0.25, l);
		float *c = render(z, W, H, 4.0, &o);
		for (int k = 0; c && k < W * H; k++) {
			if (k % W != 10) {
				CHECK_NAN(c[k]);
				continue;
			}
			if (!CHECK_NEAR(c[k], want, 1e-5)) {
				printf("#     at row %d\n", k / W);
				break;
			}
		}
		free(c);
		CASE_END("one valid column among holes, %s: every cell %.6f (holes "
		         "do not enter the smoothing)", METHODS[mi], want);
	}
}

/* (d) Adding 8000 m changes nothing: the surface is quantised to 1/1024
 * m so that it and it + 8000 are both exact in float (below 2^14 floats
 * have a 1/1024 step), which isolates the algorithm from the input's
 * float rounding. */
static void case_offset(void)
{
	enum { N = 48 };
	float z[N * N], z8[N * N];
	bumps(z, N, 1.0 / 1024);
	for (int k = 0; k < N * N; k++) {
		z8[k] = z[k] + 8000.0f;
		if ((double)z8[k] - 8000.0 != (double)z[k])
			abort();
	}
	for (int mi = 0; mi < 4; mi++) {
		CASE_BEGIN();
		struct opts o = defaults(METHODS[mi]);
		float *c0 = render(z, N, N, 10.0, &o), *c1 = render(z8, N, N, 10.0, &o);
		double worst = 0;
		for (int k = 0; c0 && c1 && k < N * N; k++)
			worst = fmax(worst, fabs(c1[k] - c0[k]));
		CHECK_NEAR(worst, 0, 1e-4);
		free(c0);
		free(c1);
		CASE_END("heights + 8000 m, %s: output changes by %.3g (< 1e-4)",
		         METHODS[mi], worst);
	}
}

/* The z factor multiplies the heights: heights x 2.5 (exact: multiples
 * of 1/4 times 2.5) with factor 1 equal heights with factor 2.5. */
static void case_zfactor(void)
{
	enum { N = 40 };
	float z[N * N], z25[N * N];
	bumps(z, N, 0.25);
	for (int k = 0; k < N * N; k++)
		z25[k] = z[k] * 2.5f;
	for (int mi = 0; mi < 4; mi += 3) {
		CASE_BEGIN();
		struct opts o = defaults(METHODS[mi]);
		float *c0 = render(z25, N, N, 10.0, &o);
		o.zfactor = 2.5;
		float *c1 = render(z, N, N, 10.0, &o);
		double worst = 0, diff1 = 0;
		o.zfactor = 1;
		float *c2 = render(z, N, N, 10.0, &o);
		for (int k = 0; c0 && c1 && c2 && k < N * N; k++) {
			worst = fmax(worst, fabs(c1[k] - c0[k]));
			diff1 = fmax(diff1, fabs(c2[k] - c0[k]));
		}
		CHECK_NEAR(worst, 0, 1e-6);
		CHECK(diff1 > 0.05, "z factor has no visible effect (%g)", diff1);
		free(c0);
		free(c1);
		free(c2);
		CASE_END("z factor 2.5 equals heights x 2.5, %s", METHODS[mi]);
	}
}

/* Spacing per row: z = 6c with dx_r = 2 (r + 1) gives zx = 6 / dx_r at
 * row r (3 / dx_r at the corners), dy irrelevant (zy = 0). */
static void case_row_spacing(void)
{
	enum { W = 7, H = 5 };
	float z[W * H];
	double dx[H], dy[H];
	for (int r = 0; r < H; r++) {
		dx[r] = 2.0 * (r + 1);
		dy[r] = 13;
		for (int c = 0; c < W; c++)
			z[r * W + c] = (float)(6 * c);
	}
	CASE_BEGIN();
	struct opts o = defaults("lambert");
	o.az = 270;   /* from the west: the slope faces it */
	float *c = render_sp(z, W, H, dx, dy, &o);
	for (int r = 0; c && r < H; r++)
		for (int x = 0; x < W; x++) {
			double zx = 6 / dx[r] * (near_corner(r, x, W, H, 0) ? 0.5 : 1);
			CHECK_NEAR(c[r * W + x], hand_pixel("lambert", zx, 0, &o), 1e-6);
		}
	/* row 0: zx = 3, n0 . l = (3 + 1) sqrt(1/2) / sqrt 10 = 0.894427191 */
	if (c)
		CHECK_NEAR(c[1], 0.894427191, 1e-6);
	free(c);
	CASE_END("per-row dx: row r uses dx[r] (lambert, z = 6c, dx = 2(r+1))");
}

static int stop_at_half(double done, const char *msg, void *data)
{
	(void)msg;
	int *calls = data;
	++*calls;
	return done < 0.5;
}

static int count_progress(double done, const char *msg, void *data)
{
	(void)msg;
	double *last = data;
	if (done < last[0] || done > 1)
		last[1] = 1;   /* not monotonic, or beyond 1 */
	last[0] = done;
	return 1;
}

static int failing_sink(void *data, int y, const float *c, size_t plane)
{
	(void)c;
	int *rows = data;
	++*rows;
	if (y == 3) {
		error_set("sink failed at row %d", y);
		return -1;
	}
	return 0;
}

/* The contract: rows in order (collect_row checks), a failing sink stops
 * the run with -1, progress ends at 1 and a FALSE from it interrupts. */
static void case_contract(void)
{
	enum { W = 20, H = 70 };   /* more rows than one progress stride */
	float z[W * H];
	for (int k = 0; k < W * H; k++)
		z[k] = (float)(k % 17);
	double *dx = constant_rows(H, 5), *dy = constant_rows(H, 5);
	for (int mi = 0; mi < 4; mi += 3) {
		CASE_BEGIN();
		struct opts o = defaults(METHODS[mi]);
		struct render_job job;
		make_job(&o, z, W, H, dx, dy, &job);
		int rows = 0;
		CHECK_INT(render_run(&job, failing_sink, &rows, NULL, NULL), -1);
		CHECK_INT(rows, 4);
		CHECK(strstr(error_message(), "sink failed at row 3") != NULL,
		      "message '%s'", error_message());

		float out[W * H];
		struct collect s = { out, W, H, 0, 0 };
		double last[2] = { 0, 0 };
		CHECK_INT(render_run(&job, collect_row, &s, count_progress, last), 0);
		CHECK_INT(s.next, H);
		CHECK_NEAR(last[0], 1.0, 0);
		CHECK(last[1] == 0, "progress not monotonic in [0, 1]");

		int calls = 0;
		s.next = 0;
		CHECK_INT(render_run(&job, collect_row, &s, stop_at_half, &calls),
		          -1);
		CHECK(strstr(error_message(), "interrupted") != NULL,
		      "message '%s'", error_message());
		CHECK(s.next < H, "all %d rows written after an interrupt", s.next);
		CASE_END("render_run %s: failing sink and interrupting progress "
		         "return -1 with a message; progress ends at 1",
		         METHODS[mi]);
	}
	free(dx);
	free(dy);
}

/* All planes of a job, plane-major: PL planes of W x H. */
struct collect_planes {
	float *c;
	int w, h, planes, next;
};

static int collect_all(void *data, int y, const float *c, size_t plane)
{
	struct collect_planes *s = data;
	if (y != s->next++)
		return -1;
	for (int k = 0; k < s->planes; k++)
		memcpy(s->c + ((size_t)k * s->h + y) * s->w, c + k * plane,
		       sizeof(float) * (size_t)s->w);
	return 0;
}

/* The planes of section 7 and --layers: a second light equal to the
 * first gives c' = c bit for bit; a second light elsewhere gives what a
 * render lit from there gives; the heights plane is the input (NaN at
 * nodata); the layers add up to c before its clamp, and the base coat is
 * k_b (n_b . l). */
static void case_planes(void)
{
	enum { W = 29, H = 23 };
	float z[W * H];
	for (int y = 0; y < H; y++)
		for (int x = 0; x < W; x++)
			z[y * W + x] = (float)(40 * sin(0.31 * x) * cos(0.23 * y) +
			                       3 * x + ((x * 7 + y * 3) % 5));
	z[5 * W + 7] = NAN;
	double *dx = constant_rows(H, 10), *dy = constant_rows(H, 10);
	for (int mi = 0; mi < 4; mi++) {
		CASE_BEGIN();
		struct opts o = defaults(METHODS[mi]);
		o.b = 4;
		struct render_job job;
		make_job(&o, z, W, H, dx, dy, &job);
		float *one = render_sp(z, W, H, dx, dy, &o);
		struct opts o2 = o;
		o2.az = 45;
		float *ne = render_sp(z, W, H, dx, dy, &o2);
		job.lights = 2;
		job.shade2 = job.shade;
		shade_light(45, 45, job.shade2.l);
		job.heights = true;
		job.layers = true;
		int multi = job.method->multiscale, np = render_planes(&job);
		CHECK_INT(np, 3 + (multi ? 2 * 5 : 0));
		struct collect_planes s = { malloc(sizeof(float) * W * H * np), W, H,
		                            np, 0 };
		CHECK_INT(render_run(&job, collect_all, &s, NULL, NULL), 0);
		size_t n = (size_t)W * H;
		int bad = 0;
		for (size_t i = 0; one && ne && i < n && bad < 5; i++) {
			float c = s.c[i], c2 = s.c[n + i], h = s.c[2 * n + i];
			int same = (isnan(c) && isnan(one[i])) || c == one[i];
			int same2 = (isnan(c2) && isnan(ne[i])) || c2 == ne[i];
			int sameh = (isnan(h) && isnan(z[i])) || h == z[i];
			if (!same || !same2 || !sameh) {
				(void)CHECK(0, "cell %zu: c %g (alone %g), c' %g (alone %g), z %g "
				      "(input %g)", i, c, one[i], c2, ne[i], h, z[i]);
				bad++;
			}
			for (int l = 0; multi && l < 2; l++) {
				const float *lay = s.c + (3 + 5 * l) * n;
				double sum = 0;
				for (int k = 0; k < 5; k++)
					sum += lay[k * n + i];
				double want = l ? c2 : c;
				double got = isnan(sum) ? NAN
				           : shade_clamp(0.5 + 0.5 * sum, 0, 1);
				if (!((isnan(got) && isnan(want)) || fabs(got - want) < 2e-6)) {
					(void)CHECK(0, "cell %zu light %d: layers give %g, c %g", i,
					      l + 1, got, want);
					bad++;
				}
			}
		}
		free(s.c);
		/* no weight at all (--contrast 0): no scale is smoothed, c = 1/2
		 * and every layer is 0 (found by fuzzing: they were unset) */
		plan_weights(job.shade.b, 1, -0.5, 0, job.shade.k);
		job.shade2 = job.shade;
		shade_light(45, 45, job.shade2.l);
		s = (struct collect_planes){ malloc(sizeof(float) * W * H * np), W,
		                             H, np, 0 };
		for (size_t k = 0; k < (size_t)W * H * np; k++)
			s.c[k] = -7;
		CHECK_INT(render_run(&job, collect_all, &s, NULL, NULL), 0);
		for (size_t k = 0; multi && k < n; k++) {
			if (isnan(z[k]))
				continue;
			if (!CHECK(s.c[k] == 0.5f && s.c[n + k] == 0.5f,
			           "contrast 0: c %g, c' %g at %zu", s.c[k], s.c[n + k], k))
				break;
			for (int p = 3; p < np; p++)
				if (!CHECK(s.c[p * n + k] == 0, "contrast 0: layer %d is %g",
				           p, s.c[p * n + k]))
					break;
		}
		free(s.c);
		free(one);
		free(ne);
		CASE_END("planes %s: c' with the second light equals a render lit "
		         "from there, heights pass through%s", METHODS[mi],
		         multi ? ", 1/2 + 1/2 (sum of layers) = c; with no weight "
		                 "c = 1/2 and the layers 0" : "");
	}
	free(dx);
	free(dy);
}

/* JOB rendered with its smoothing and again with OTHER: the number of
 * planes' floats that differ (NaN equal to NaN), and into *NAN (when not
 * NULL) the NaN floats of the first render.  -1 when a render fails. */
static long renders_differ(struct render_job *job,
                           const struct smooth_method *other, size_t *nan)
{
	int np = render_planes(job);
	size_t n = (size_t)job->w * job->h * np;
	struct collect_planes a = { malloc(sizeof(float) * n), job->w, job->h, np,
	                            0 },
	                      k = { malloc(sizeof(float) * n), job->w, job->h, np,
	                            0 };
	long diff = -1;
	const struct smooth_method *first = job->smooth;
	if (a.c && k.c && render_run(job, collect_all, &a, NULL, NULL) == 0) {
		job->smooth = other;
		if (render_run(job, collect_all, &k, NULL, NULL) == 0) {
			diff = 0;
			for (size_t i = 0; i < n; i++) {
				diff += !((isnan(a.c[i]) && isnan(k.c[i])) || a.c[i] == k.c[i]);
				if (nan)
					*nan += isnan(a.c[i]);
			}
		}
	}
	job->smooth = first;
	free(a.c);
	free(k.c);
	return diff;
}

/* The finest field's storage reused for n_2, n_3 .. (the pyramid) gives
 * the very floats of a render that keeps it: with and without holes, two
 * lights and the layers, in one tile and in many. */
static void case_reuse(void)
{
	/* large enough that the halo of b = 9 (98) leaves tiles worth
	 * cutting: at 211 x 157 every region is about the raster, and the
	 * planner's cost per tile makes that one tile */
	enum { W = 611, H = 457 };
	static float z[W * H];
	for (int y = 0; y < H; y++)
		for (int x = 0; x < W; x++)
			z[y * W + x] = (float)(60 * sin(0.071 * x) * cos(0.053 * y) +
			                       0.4 * x + ((x * 7 + y * 3) % 11));
	double *dx = constant_rows(H, 10), *dy = constant_rows(H, 10);
	struct smooth_method keep = smooth_pyramid;
	keep.frees_base = NULL;
	keep.prepare = NULL;
	for (int t = 0; t < 4; t++) {
		CASE_BEGIN();
		if (t >= 2)
			for (int y = 60; y < 75; y++)
				for (int x = 100; x < 130; x++)
					z[y * W + x] = NAN;
		struct opts o = defaults("exaggerated");
		o.b = 9;                /* sigma_9 = 16: pyramid levels 1 to 3 */
		struct render_job job;
		make_job(&o, z, W, H, dx, dy, &job);
		job.smooth = &smooth_pyramid;
		job.lights = 2;
		job.shade2 = job.shade;
		shade_light(45, 45, job.shade2.l);
		job.layers = true;
		job.mem_limit = t % 2 ? 256.0 * 1024 : 0;      /* tiles, or one */
		struct tiles plan;
		render_plan(&job, &plan);
		CHECK(t % 2 == 0 || plan.nx * plan.ny > 1, "%d x %d tiles", plan.nx,
		      plan.ny);
		CHECK(render_reuses_base(&job), "the pyramid reuses the base");
		job.smooth = &keep;
		CHECK(!render_reuses_base(&job), "without frees_base, no reuse");
		job.smooth = &smooth_pyramid;
		CHECK_INT(renders_differ(&job, &keep, NULL), 0);
		/* a scale skipped (no weight on bands 3 and 4) keeps the base */
		job.shade.k[3] = job.shade.k[4] = 0;
		CHECK(!render_reuses_base(&job), "a skipped scale: no reuse");
		CASE_END("pyramid reusing the finest field = keeping it, bit for bit "
		         "(%s, %s)", t >= 2 ? "holes" : "no holes",
		         t % 2 ? "tiles" : "one tile");
	}
	free(dx);
	free(dy);
}

/* Coarse scales shaded row by row from the levels they are kept at give
 * the very floats of a render that brings each back as a whole field:
 * with and without holes, two lights, layers and attention, in one tile
 * and in many. */
static void case_coarse(void)
{
	enum { W = 203, H = 149 };
	static float z[W * H];
	for (int y = 0; y < H; y++)
		for (int x = 0; x < W; x++)
			z[y * W + x] = (float)(50 * sin(0.067 * x) * cos(0.059 * y) +
			                       0.3 * y + ((x * 5 + y * 7) % 13));
	double *dx = constant_rows(H, 10), *dy = constant_rows(H, 10);
	struct smooth_method whole = smooth_pyramid;
	whole.coarse = NULL;
	for (int t = 0; t < 8; t++) {
		CASE_BEGIN();
		if (t == 4)
			for (int y = 40; y < 52; y++)
				for (int x = 90; x < 121; x++)
					z[y * W + x] = NAN;
		struct opts o = defaults("exaggerated");
		o.b = 10;               /* scales 5 .. 10 coarse, levels 1 to 3 */
		struct render_job job;
		make_job(&o, z, W, H, dx, dy, &job);
		job.smooth = &smooth_pyramid;
		CHECK_INT(render_first_coarse(&job), 5);
		job.lights = 2;
		job.shade2 = job.shade;
		shade_light(45, 45, job.shade2.l);
		job.layers = t & 2;
		struct attention att = { .fx = 120, .fy = 60, .radius = 400,
		                         .dx = 10, .dy = 10 };
		if (t & 4 && !(t & 2))
			job.attention = &att;
		job.mem_limit = t & 1 ? 256.0 * 1024 : 0;      /* tiles, or one */
		job.smooth = &whole;
		CHECK_INT(render_first_coarse(&job), o.b + 1);
		job.smooth = &smooth_pyramid;
		size_t nan = 0;
		CHECK_INT(renders_differ(&job, &whole, &nan), 0);
		CHECK(t < 4 || nan > 0, "the hole is nodata");
		/* the comparison sees a difference where there is one */
		CHECK(t > 0 || renders_differ(&job, &smooth_exact, NULL) > 0,
		      "pyramid and exact differ somewhere");
		CASE_END("coarse scales by rows = whole fields, bit for bit (%s%s%s, "
		         "%s)", t >= 4 ? "holes" : "no holes",
		         t & 2 ? ", layers" : "", job.attention ? ", attention" : "",
		         t & 1 ? "tiles" : "one tile");
	}
	free(dx);
	free(dy);
}

/* Tile after tile, buffers of a kind differ by a row: the pool gives
 * the released one back for a request of the same size in whole huge
 * pages, instead of keeping both (RSS grew by a quarter at 8192^2). */
static void case_pool(void)
{
	CASE_BEGIN();
	mem_drain();               /* nothing left from the other cases */
	size_t mib = 1024 * 1024;
	char *a = mem_alloc(5 * mib + 100);
	CHECK(a != NULL, "mem_alloc");
	memset(a, 1, 5 * mib + 100);
	mem_release(a);
	char *b = mem_alloc(5 * mib + 100 + 4 * 2884);   /* a row more */
	CHECK(b == a, "the same buffer again for a row more");
	char *c = mem_alloc(9 * mib);                    /* another class */
	CHECK(c != NULL && c != b, "a larger one is another buffer");
	memset(b, 2, 5 * mib + 100 + 4 * 2884);
	memset(c, 3, 9 * mib);
	mem_release(b);
	mem_release(c);
	mem_drain();
	CASE_END("mem pool: a buffer a row larger reuses the released one");
}

int main(void)
{
	case_planes();
	case_plane();
	case_flat();
	case_symmetry();
	case_nodata();
	case_strip();
	case_offset();
	case_zfactor();
	case_row_spacing();
	case_contract();
	case_reuse();
	case_coarse();
	case_pool();
	return unit_exit();
}
