/* unit_shade.c - the light vector, the scales and weights of eq. 5, the
 * single-scale shading formulas, and the sampled Gaussian with its
 * reflecting border (method.md sections 3-5). */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "gauss.h"
#include "plan.h"
#include "shade.h"
#include "unit.h"

static void check_vec(const double l[3], double x, double y, double z,
                      double tol)
{
	CHECK_NEAR(l[0], x, tol);
	CHECK_NEAR(l[1], y, tol);
	CHECK_NEAR(l[2], z, tol);
}

static void case_light(void)
{
	double l[3];
	const double h = sqrt(0.5);
	CASE_BEGIN();
	shade_light(0, 0, l);
	check_vec(l, 0, 1, 0, 1e-15);
	CASE_END("light az 0 alt 0 = (0, 1, 0) (north)");
	CASE_BEGIN();
	shade_light(90, 0, l);
	check_vec(l, 1, 0, 0, 1e-15);
	CASE_END("light az 90 alt 0 = (1, 0, 0) (east)");
	CASE_BEGIN();
	shade_light(315, 45, l);
	check_vec(l, -0.5, 0.5, h, 1e-15);
	CASE_END("light az 315 alt 45 = (-1/2, 1/2, sqrt(1/2)) (north-west)");
	CASE_BEGIN();
	shade_light(123, 90, l);
	check_vec(l, 0, 0, 1, 1e-15);
	shade_light(180, 30, l);
	check_vec(l, 0, -sqrt(0.75), 0.5, 1e-15);
	shade_light(270, 60, l);
	check_vec(l, -0.5, 0, sqrt(0.75), 1e-15);
	for (double az = 0; az < 360; az += 37)
		for (double alt = 0; alt <= 90; alt += 13) {
			shade_light(az, alt, l);
			CHECK_NEAR(l[0] * l[0] + l[1] * l[1] + l[2] * l[2], 1, 1e-15);
		}
	CASE_END("light alt 90 = (0, 0, 1); az 180 alt 30; az 270 alt 60; "
	         "unit length");
}

static void case_sigma(void)
{
	CASE_BEGIN();
	CHECK_NEAR(plan_sigma(0, 1), sqrt(0.5), 1e-15);
	CHECK_NEAR(plan_sigma(1, 1), 1, 1e-15);
	CHECK_NEAR(plan_sigma(2, 1), sqrt(2), 1e-15);
	CHECK_NEAR(plan_sigma(3, 1), 2, 1e-15);
	CHECK_NEAR(plan_sigma(13, 1), 64, 1e-12);
	CHECK_NEAR(plan_sigma(0, 3), 3 * sqrt(0.5), 1e-15);
	CHECK_NEAR(plan_sigma(5, 1.5), 6, 1e-14);
	CASE_END("plan_sigma: sigma_0 = sigma1/sqrt 2, sigma_i = sigma1 "
	         "2^((i-1)/2)");
}

/* k_i = K sigma_i^P / sum_j sigma_j^P and sigma_i / sigma_0 = 2^(i/2),
 * so k_i = K r^i (1 - r) / (1 - r^(b+1)) with r = 2^(P/2), whatever
 * sigma1 is.  Default b = 2, P = -0.5, K = 1: r = 2^-0.25 and
 * k = 0.392464186, 0.330021727, 0.277514087. */
static void check_weights(int b, double sigma1, double P, double K)
{
	double k[XS_MAX_SCALES + 1];
	for (int i = 0; i <= XS_MAX_SCALES; i++)
		k[i] = -1;
	plan_weights(b, sigma1, P, K, k);
	double sum = 0, r = pow(2, P / 2);
	for (int i = 0; i <= b; i++) {
		CHECK(isfinite(k[i]) && k[i] > 0, "k[%d] = %g", i, k[i]);
		sum += k[i];
		double want = P == 0 ? K / (b + 1)
		                     : K * pow(r, i) * (1 - r) / (1 - pow(r, b + 1));
		if (want > 1e-300)
			CHECK_REL(k[i], want, 1e-12);
		for (int j = 0; j < i; j++) {
			double lr = log(k[i] / k[j]);
			CHECK_NEAR(lr, P * log(plan_sigma(i, sigma1) /
			                       plan_sigma(j, sigma1)), 1e-9);
		}
	}
	for (int i = b + 1; i <= XS_MAX_SCALES; i++)
		CHECK_NEAR(k[i], -1, 0);   /* nothing written past k_b */
	CHECK_REL(sum, K, 1e-13);
}

static void case_weights(void)
{
	double k[XS_MAX_SCALES + 1];
	CASE_BEGIN();
	plan_weights(2, 1, -0.5, 1, k);
	CHECK_NEAR(k[0], 0.392464186, 1e-9);
	CHECK_NEAR(k[1], 0.330021727, 1e-9);
	CHECK_NEAR(k[2], 0.277514087, 1e-9);
	check_weights(2, 1, -0.5, 1);
	CASE_END("plan_weights b 2 P -0.5 K 1 = 0.392464, 0.330022, 0.277514");

	CASE_BEGIN();
	check_weights(7, 1, -0.5, 1);
	check_weights(7, 2.5, -0.5, 1);
	check_weights(5, 1, 0, 2);
	check_weights(3, 1, 1, 0.5);
	check_weights(13, 0.7, -2, 3);
	CASE_END("plan_weights sum to K, k_i/k_j = (sigma_i/sigma_j)^P");

	CASE_BEGIN();
	check_weights(16, 1, -10, 1);
	check_weights(16, 1, 10, 1);
	/* sigma1 = 1e35: sigma^10 = 1e350 overflows a double, sigma^-10
	 * underflows; the weights do not depend on sigma1 at all. */
	check_weights(16, 1e35, 10, 1);
	check_weights(16, 1e35, -10, 1);
	double k1[XS_MAX_SCALES + 1], k2[XS_MAX_SCALES + 1];
	plan_weights(16, 1, 10, 1, k1);
	plan_weights(16, 1e35, 10, 1, k2);
	for (int i = 0; i <= 16; i++)
		CHECK_REL(k2[i], k1[i], 1e-9);
	/* P = 10: k_16 / k_0 = 2^80, the top weight is 1 - 2^-5 - ... */
	CHECK_REL(k1[16], (1 - pow(2, -5)) / (1 - pow(2, -85)), 1e-12);
	CASE_END("plan_weights b 16, P = -10 and 10, sigma1 1 and 1e35: "
	         "finite, no overflow");

	CASE_BEGIN();
	plan_weights(4, 1, -0.5, 0, k);
	for (int i = 0; i <= 4; i++)
		CHECK_NEAR(k[i], 0, 0);
	CASE_END("plan_weights K 0: all zero");
}

static void case_default_scales(void)
{
	CASE_BEGIN();
	/* b = round(1 + 2 log2(min side / (16 sigma1))), clamped to 2..13 */
	CHECK_INT(plan_default_scales(121, 121, 1), 7);   /* 6.838 */
	CHECK_INT(plan_default_scales(121, 121, 2), 5);   /* 4.838 */
	CHECK_INT(plan_default_scales(1000, 50, 1), 4);   /* 4.288 */
	CHECK_INT(plan_default_scales(50, 1000, 1), 4);
	CHECK_INT(plan_default_scales(64, 64, 1), 5);     /* 5 exactly */
	CHECK_INT(plan_default_scales(90, 200, 1), 6);    /* 5.984 */
	CHECK_INT(plan_default_scales(724, 724, 1), 12);  /* 11.9997 */
	CHECK_INT(plan_default_scales(1023, 2000, 1), 13);
	CASE_END("plan_default_scales: 121x121 -> 7, sigma1 2 -> 5, "
	         "1000x50 -> 4, 64 -> 5, 90 -> 6, 724 -> 12");
	CASE_BEGIN();
	CHECK_INT(plan_default_scales(16, 16, 1), 2);     /* 1 -> 2 */
	CHECK_INT(plan_default_scales(23, 23, 1), 2);     /* 2.05 */
	CHECK_INT(plan_default_scales(1, 1, 1), 2);       /* -7 */
	CHECK_INT(plan_default_scales(1, 100000, 1), 2);
	CHECK_INT(plan_default_scales(100000, 100000, 1), 13);  /* 26.2 */
	CHECK_INT(plan_default_scales(1024, 1024, 1), 13);
	CHECK_INT(plan_default_scales(100000, 100000, 1e6), 2);
	CASE_END("plan_default_scales clamps to 2..13");
}

/* n0 . l by hand: n0 = (-zx, -zy, 1) / sqrt(1 + zx^2 + zy^2). */
static double hand_dot(double zx, double zy, const double l[3])
{
	double n[3] = { -zx, -zy, 1 }, m = sqrt(1 + zx * zx + zy * zy);
	return (n[0] * l[0] + n[1] * l[1] + n[2] * l[2]) / m;
}

static void case_methods(void)
{
	const struct shade_method *lam = shade_find("lambert"),
	                          *cos_ = shade_find("cosine"),
	                          *toon = shade_find("toon"),
	                          *ex = shade_find("exaggerated");
	CASE_BEGIN();
	CHECK(lam == &shade_lambert && cos_ == &shade_cosine &&
	      toon == &shade_toon && ex == &shade_exaggerated, "shade_find");
	CHECK(shade_find("gouraud") == NULL, "unknown name");
	CHECK(lam->pixel && cos_->pixel && toon->pixel && !lam->multiscale &&
	      !cos_->multiscale && !toon->multiscale, "single-scale");
	CHECK(ex->multiscale && ex->detail && ex->finish, "multiscale");
	CASE_END("shade_find: the four methods, NULL for an unknown name");
	if (!lam || !cos_ || !toon)
		return;

	struct shade_params p;
	memset(&p, 0, sizeof p);
	shade_light(315, 45, p.l);
	p.a = 30;

	/* zx = 0.5, zy = -0.25, light (-1/2, 1/2, sqrt 1/2):
	 * n0 . l = (0.25 + 0.125 + 0.70710678) / sqrt(1.3125) = 0.944540235 */
	CASE_BEGIN();
	double d = 0.944540235;
	CHECK_NEAR(hand_dot(0.5, -0.25, p.l), d, 1e-9);
	CHECK_NEAR(shade_n0_dot_l(0.5, -0.25, p.l), d, 1e-9);
	/* lambert gives the float whose Byte is gdaldem's: d to float precision */
	CHECK_NEAR(lam->pixel(0.5, -0.25, &p), d, 1e-7);
	CHECK_NEAR(cos_->pixel(0.5, -0.25, &p), 0.5 + 0.5 * d, 1e-9);
	CHECK_NEAR(toon->pixel(0.5, -0.25, &p), 1.0, 0);      /* 30 d > 1 */
	p.a = 0.5;
	CHECK_NEAR(toon->pixel(0.5, -0.25, &p), 0.5 + 0.25 * d, 1e-9);
	p.a = 30;
	CASE_END("lambert/cosine/toon on slopes (0.5, -0.25), light 315/45: "
	         "n0.l = 0.944540235");

	/* zx = -2, zy = 0 (falling east, facing away from the north-west
	 * light): n0 . l = (-1 + sqrt 1/2) / sqrt 5 = -0.130985829 */
	CASE_BEGIN();
	d = -0.130985829;
	CHECK_NEAR(hand_dot(-2, 0, p.l), d, 1e-9);
	CHECK_NEAR(lam->pixel(-2, 0, &p), 0.0, 0);
	CHECK_NEAR(cos_->pixel(-2, 0, &p), 0.5 + 0.5 * d, 1e-9);
	CHECK_NEAR(toon->pixel(-2, 0, &p), 0.0, 0);          /* 30 d < -1 */
	p.a = 2;
	CHECK_NEAR(toon->pixel(-2, 0, &p), 0.5 + d, 1e-9);
	p.a = 30;
	CASE_END("slope facing away: lambert 0, cosine 0.434507, toon clamps "
	         "to 0 (a 30) or 0.369014 (a 2)");

	/* Signs: zx = 1 rises to the east, so it faces west; a west light at
	 * 45 degrees hits it square on: n0 = (-1, 0, 1)/sqrt 2 = l.  Likewise
	 * zy = 1 rises to the north and faces a south light. */
	CASE_BEGIN();
	shade_light(270, 45, p.l);
	CHECK_NEAR(lam->pixel(1, 0, &p), 1.0, 1e-15);
	CHECK_NEAR(lam->pixel(-1, 0, &p), 0.0, 1e-15);
	CHECK_NEAR(cos_->pixel(-1, 0, &p), 0.5, 1e-15);
	shade_light(180, 45, p.l);
	CHECK_NEAR(lam->pixel(0, 1, &p), 1.0, 1e-15);
	CHECK_NEAR(lam->pixel(0, -1, &p), 0.0, 1e-15);
	CHECK_NEAR(lam->pixel(1, 0, &p), 0.5, 1e-15);
	CASE_END("sign: a slope rising east faces a west light, rising north "
	         "faces a south light");

	/* A flat pixel: n0 . l = sin(alt) for every method's base. */
	CASE_BEGIN();
	shade_light(10, 30, p.l);
	CHECK_NEAR(lam->pixel(0, 0, &p), 0.5, 1e-15);
	CHECK_NEAR(cos_->pixel(0, 0, &p), 0.75, 1e-15);
	p.a = 1.5;
	CHECK_NEAR(toon->pixel(0, 0, &p), 0.875, 1e-15);
	CASE_END("flat pixel, alt 30: lambert 0.5, cosine 0.75, toon a 1.5 "
	         "0.875");

	/* Near-vertical slopes straight towards or away from a horizon
	 * light: n0 . l rounds to just outside [-1, 1] (found by fuzzing);
	 * every single-pixel method still gives c in [0, 1]. */
	CASE_BEGIN();
	int bad = 0;
	for (int az = 0; az < 360; az += 5)
		for (int alt = 0; alt <= 90; alt += 30)
			for (double g = 1; g < 1e12; g *= 3.7) {
				double zz[4][2];
				shade_light(az, alt, p.l);
				for (int q = 0; q < 4; q++) {   /* along, across */
					double s = q & 1 ? -g : g;
					zz[q][0] = q & 2 ? -s * p.l[1] : s * p.l[0];
					zz[q][1] = q & 2 ? s * p.l[0] : s * p.l[1];
				}
				for (int mi = 0; shade_methods[mi]; mi++) {
					const struct shade_method *m = shade_methods[mi];
					if (!m->pixel)
						continue;
					for (int q = 0; q < 4; q++) {
						double c = m->pixel(zz[q][0], zz[q][1], &p);
						if (!(c >= 0 && c <= 1) && bad++ < 5)
							fprintf(stderr, "  %s az %d alt %d slope %g: "
							        "c = %.17g\n", m->name, az, alt, g, c);
					}
				}
			}
	p.a = 30;
	CHECK_INT(bad, 0);
	CASE_END("steep slopes along a horizon light: c in [0, 1] for every "
	         "single-pixel method");

	CASE_BEGIN();
	CHECK_NEAR(shade_clamp(2, -1, 1), 1, 0);
	CHECK_NEAR(shade_clamp(-3, -1, 1), -1, 0);
	CHECK_NEAR(shade_clamp(0.25, -1, 1), 0.25, 0);
	CASE_END("shade_clamp");
}

static void case_kernel(void)
{
	const double sig[6] = { 1, 1.5, 0.3, 2, M_SQRT2, 0.25 };
	const int rad[6] = { 4, 6, 2, 8, 6, 1 };
	for (int s = 0; s < 6; s++) {
		CASE_BEGIN();
		float *k = NULL;
		int r = gauss_kernel(sig[s], &k);
		CHECK_INT(r, rad[s]);
		if (r == rad[s] && k) {
			double sum = 0;
			for (int i = 0; i <= 2 * r; i++)
				sum += k[i];
			CHECK_NEAR(sum, 1.0, 1e-6);
			for (int i = 1; i <= r; i++) {
				CHECK(k[r + i] == k[r - i], "tap %d: %.9g vs %.9g", i,
				      k[r + i], k[r - i]);
				CHECK_REL(k[r + i] / k[r],
				          exp(-0.5 * i * i / (sig[s] * sig[s])), 1e-6);
				CHECK(k[r + i] < k[r + i - 1], "decreasing at %d", i);
			}
		}
		free(k);
		CASE_END("gauss_kernel sigma %g: radius ceil(4 sigma) = %d, sum 1, "
		         "symmetric, Gaussian ratios", sig[s], rad[s]);
	}
	CASE_BEGIN();
	float *k = NULL;
	int r = gauss_kernel(1, &k);
	if (CHECK(r == 4 && k, "r = %d", r))
		/* 1 / sum_{i=-4..4} exp(-i^2/2) = 1 / 2.506620804 */
		CHECK_NEAR(k[4], 0.398943469, 1e-7);
	free(k);
	CASE_END("gauss_kernel sigma 1: centre tap 0.398943469");
}

static void case_reflect(void)
{
	CASE_BEGIN();
	/* n = 5:  ... 1 0 | 0 1 2 3 4 | 4 3 ... */
	CHECK_INT(grid_reflect(-1, 5), 0);
	CHECK_INT(grid_reflect(-2, 5), 1);
	CHECK_INT(grid_reflect(0, 5), 0);
	CHECK_INT(grid_reflect(3, 5), 3);
	CHECK_INT(grid_reflect(4, 5), 4);
	CHECK_INT(grid_reflect(5, 5), 4);
	CHECK_INT(grid_reflect(6, 5), 3);
	CHECK_INT(grid_reflect(-5, 5), 4);
	CASE_END("grid_reflect: -1 -> 0, -2 -> 1, n -> n-1, n+1 -> n-2");
	CASE_BEGIN();
	/* n = 3, indices -6..8, repeated mirrors:
	 *   0 1 2 2 1 0 | 0 1 2 | 2 1 0 0 1 2 */
	const int want[] = { 0, 1, 2, 2, 1, 0, 0, 1, 2, 2, 1, 0, 0, 1, 2 };
	for (int i = -6; i <= 8; i++)
		CHECK_INT(grid_reflect(i, 3), want[i + 6]);
	for (int i = -9; i <= 9; i++)
		CHECK_INT(grid_reflect(i, 1), 0);
	CHECK_INT(grid_reflect(-1000001, 4), 0);   /* 2n periodic */
	CASE_END("grid_reflect repeats when the kernel is wider than the "
	         "raster (n 3, n 1)");
}

/* The reflected index by walking: step from inside, bouncing off the
 * half-sample mirrors at -1/2 and n - 1/2 (independent of the modulo
 * arithmetic of grid_reflect). */
static int walk_reflect(int i, int n)
{
	int pos = 0, dir = i >= 0 ? 1 : -1;
	for (int s = 0; s < abs(i); s++) {
		int next = pos + dir;
		if (next < 0 || next >= n)
			dir = -dir;   /* the mirror repeats the edge sample */
		else
			pos = next;
	}
	return pos;
}

static void case_blur(void)
{
	/* 5 x 3 grid, sigma 2 (radius 8: wider than both sides). */
	enum { W = 5, H = 3 };
	float in[W * H], out[W * H];
	for (int k = 0; k < W * H; k++)
		in[k] = (float)((k * 7) % 11) - 3.0f;
	float *kern = NULL;
	int r = gauss_kernel(2, &kern);
	CASE_BEGIN();
	int bad = 0;
	for (int i = -25; i <= 25; i++)
		bad += walk_reflect(i, W) != grid_reflect(i, W) ||
		       walk_reflect(i, 1) != grid_reflect(i, 1);
	CHECK_INT(bad, 0);
	/* the kernel (radius 8) is wider than the raster: folded per axis */
	struct gauss kx, ky;
	CHECK_INT(gauss_make(2, W, &kx), 0);
	CHECK_INT(gauss_make(2, H, &ky), 0);
	CHECK_INT(kx.r, W);
	CHECK_INT(ky.r, H);
	CHECK_INT(gauss_blur(in, out, &(struct grid){ W, H, 0, 0, W, H, NULL }, NULL,
	                     &kx, &ky), 0);
	double sin_ = 0, sout = 0;
	for (int y = 0; y < H; y++)
		for (int x = 0; x < W; x++) {
			double s = 0;
			for (int j = -r; j <= r; j++)
				for (int i = -r; i <= r; i++)
					s += (double)kern[j + r] * kern[i + r] *
					     in[walk_reflect(y + j, H) * W +
					        walk_reflect(x + i, W)];
			CHECK_NEAR(out[y * W + x], s, 2e-6);
			sin_ += in[y * W + x];
			sout += out[y * W + x];
		}
	/* symmetric reflection and a symmetric kernel conserve the sum */
	CHECK_NEAR(sout, sin_, 1e-4);
	CASE_END("gauss_blur 5x3, sigma 2 (kernel wider than the raster) = "
	         "direct 2D sum with mirrored indices; sum conserved");

	CASE_BEGIN();
	for (int k = 0; k < W * H; k++)
		in[k] = 1234.5f;
	CHECK_INT(gauss_blur(in, out, &(struct grid){ W, H, 0, 0, W, H, NULL }, NULL,
	                     &kx, &ky), 0);
	for (int k = 0; k < W * H; k++)
		CHECK_REL(out[k], 1234.5, 1e-6);
	CASE_END("gauss_blur keeps a constant");

	CASE_BEGIN();
	/* sigma far beyond the raster: the Poisson-summed fold is uniform,
	 * the blur is the mean */
	struct gauss hx, hy;
	CHECK_INT(gauss_make(1e8, W, &hx), 0);
	CHECK_INT(gauss_make(1e8, H, &hy), 0);
	for (int k = 0; k < W * H; k++)
		in[k] = (float)((k * 7) % 11) - 3.0f;
	CHECK_INT(gauss_blur(in, out, &(struct grid){ W, H, 0, 0, W, H, NULL }, NULL,
	                     &hx, &hy), 0);
	double mean = 0;
	for (int k = 0; k < W * H; k++)
		mean += in[k] / (double)(W * H);
	for (int k = 0; k < W * H; k++)
		CHECK_NEAR(out[k], mean, 1e-5);
	CASE_END("gauss_blur sigma 1e8 on 5x3 = the mean (folded kernel)");
	gauss_free(&hx);
	gauss_free(&hy);
	gauss_free(&kx);
	gauss_free(&ky);
	free(kern);
}

/* The blur's floats, bit for bit: each cell of the x pass and then of
 * the y pass summed as g0 c + g1 (lo + hi) + g2 (lo + hi) ..., in float,
 * left to right, with mirrored indices.  Heights of 9 to 44 rows, in
 * runs of at most 32, give every count of rows left over after the
 * blocks of four the y pass makes, in the first run and in a second of 1
 * to 12 rows; a width past a whole number of vectors gives the cells
 * made one at a time. */
static void case_blur_bits(void)
{
	enum { W = 157, HMAX = 44 };
	static float in[W * HMAX], out[W * HMAX], xp[W * HMAX];
	for (int k = 0; k < W * HMAX; k++)
		in[k] = (float)sin(0.37 * k) * 100.0f + (float)(k % 13);
	const double sig[2] = { 1.0, 2.3 };
	for (int s = 0; s < 2; s++) {
		CASE_BEGIN();
		int bad = 0;
		for (int h = 9; h <= HMAX; h++) {
			struct gauss kx, ky;
			CHECK_INT(gauss_make(sig[s], W, &kx), 0);
			CHECK_INT(gauss_make(sig[s], h, &ky), 0);
			CHECK_INT(gauss_blur(in, out, &(struct grid){ W, h, 0, 0, W, h, NULL },
			                     NULL, &kx, &ky), 0);
			const float *k = kx.k;
			int r = kx.r;
			for (int y = 0; y < h; y++)
				for (int x = 0; x < W; x++) {
					const float *row = in + (size_t)y * W;
					float a = k[r] * row[x];
					for (int t = 1; t <= r; t++)
						a += k[r + t] * (row[grid_reflect(x - t, W)] +
						                 row[grid_reflect(x + t, W)]);
					xp[y * W + x] = a;
				}
			const float *ks = ky.k;   /* folded where the kernel is wider */
			int rs = ky.r;
			for (int y = 0; y < h; y++)
				for (int x = 0; x < W; x++) {
					float a = ks[rs] * xp[y * W + x];
					for (int t = 1; t <= rs; t++)
						a += ks[rs + t] * (xp[grid_reflect(y - t, h) * W + x] +
						                   xp[grid_reflect(y + t, h) * W + x]);
					float o = out[y * W + x];
					bad += memcmp(&a, &o, sizeof a) != 0;
				}
			gauss_free(&kx);
			gauss_free(&ky);
		}
		CHECK_INT(bad, 0);
		CASE_END("gauss_blur %d x 9..%d, sigma %g: every cell bit for bit the "
		         "x then y pass summed tap by tap in float", W, HMAX, sig[s]);
	}
}

/* Round on the ground (method.md 3b): each row its own widths, the rows
 * around it along y, then the row along x; against the direct sum, and a
 * region of the raster gives the whole raster's floats where its kernels
 * stay inside it. */
static void case_blur_rows(void)
{
	enum { W = 40, H = 30 };
	static float in[W * H], out[W * H], part[W * H];
	double sx[H], sy[H];
	for (int k = 0; k < W * H; k++)
		in[k] = (float)((k * 37) % 23) - 7.0f;
	for (int y = 0; y < H; y++) {
		sx[y] = 1.5 + 0.05 * y;
		sy[y] = 0.8 + 0.03 * y;
	}
	CASE_BEGIN();
	CHECK_INT(gauss_blur_rows(in, out, &(struct grid){ W, H, 0, 0, W, H, NULL },
	                          NULL, sx, sy), 0);
	for (int y = 0; y < H; y++) {
		float *kx, *ky;
		int rx = gauss_kernel(sx[y], &kx), ry = gauss_kernel(sy[y], &ky);
		for (int x = 0; x < W; x++) {
			double s = 0;
			for (int j = -ry; j <= ry; j++)
				for (int i = -rx; i <= rx; i++)
					s += (double)ky[j + ry] * kx[i + rx] *
					     in[walk_reflect(y + j, H) * W + walk_reflect(x + i, W)];
			CHECK_NEAR(out[y * W + x], s, 2e-5);
		}
		free(kx);
		free(ky);
	}
	CASE_END("gauss_blur_rows 40x30, widths per row (x 1.5..2.95, y "
	         "0.8..1.67) = the direct sum of 3b with mirrored indices");

	CASE_BEGIN();
	/* region [10, 34) x [6, 26): its rows' widths, indexed by region row */
	enum { X0 = 10, Y0 = 6, RW = 24, RH = 20 };
	static float rin[RW * RH];
	double rsx[RH], rsy[RH];
	for (int y = 0; y < RH; y++) {
		for (int x = 0; x < RW; x++)
			rin[y * RW + x] = in[(Y0 + y) * W + X0 + x];
		rsx[y] = sx[Y0 + y];
		rsy[y] = sy[Y0 + y];
	}
	struct rect need = { 11, 7, 13, 13 };  /* reach 11 x, 7 y: inside */
	CHECK_INT(gauss_blur_rows(rin, part, &(struct grid){ RW, RH, X0, Y0, W, H,
	                                                     NULL },
	                          &need, rsx, rsy), 0);
	int differ = 0;
	for (int y = need.y0; y < need.y1; y++)
		for (int x = need.x0; x < need.x1; x++)
			differ += part[y * RW + x] != out[(Y0 + y) * W + X0 + x];
	CHECK_INT(differ, 0);
	CASE_END("gauss_blur_rows on a region = the whole raster's floats "
	         "where its kernels stay inside it");
}

/* Eqs. 3-5 through the method's own detail and finish functions, on
 * hand-made fields (unnormalised m = (-w zx, -w zy, w)), light 315/45:
 *   n_i from m = (0.3, -0.1, 1), n_{i+1} from (0.1, 0.05, 1):
 *   p = l - n_{i+1} (n_{i+1} . l), c_i = a n_i . p / sqrt(|p|^2 + eps^2)
 *   = -0.475767651 for a = 2 (and -7.14, clamped to -1, for a = 30);
 *   n_i from (-0.2, 0.25, 1) with a = 30: +10.24, clamped to +1.
 * Scaling m (a smaller blurred weight) changes nothing, a zero weight
 * (a hole) contributes 0, and n_{i+1} pointing at the light makes the
 * detail fade to 0 (eps) instead of dividing by 0.
 * finish: n_b from (0.1, 0.05, 1), n_b . l = 0.677883169; with k_b = 0.3
 * and sum 0.1: c = 1/2 + 1/2 (0.3 * 0.677883169 + 0.1) = 0.651682475. */
static double hand_ci(const double mi[3], const double mi1[3],
                      const double l[3], double a, double eps)
{
	double n[3], s[3], p[3], nn = 0, ss = 0, sl = 0, np = 0, pp = 0;
	for (int k = 0; k < 3; k++) {
		nn += mi[k] * mi[k];
		ss += mi1[k] * mi1[k];
	}
	for (int k = 0; k < 3; k++) {
		n[k] = mi[k] / sqrt(nn);
		s[k] = mi1[k] / sqrt(ss);
		sl += s[k] * l[k];
	}
	for (int k = 0; k < 3; k++) {
		p[k] = l[k] - s[k] * sl;
		np += n[k] * p[k];
		pp += p[k] * p[k];
	}
	return a * np / sqrt(pp + eps * eps);
}

/* The light 315/45 and eps = 1e-3, every other parameter 0. */
static struct shade_params light_nw(void)
{
	struct shade_params sp;
	memset(&sp, 0, sizeof sp);
	shade_light(315, 45, sp.l);
	sp.eps = 1e-3;
	return sp;
}

static void case_exaggerated_terms(void)
{
	const struct shade_method *ex = &shade_exaggerated;
	struct shade_params sp = light_nw();
	sp.b = 3;
	sp.k[0] = 0.1;
	sp.k[1] = 0.4;   /* the band tested: i = 1 */
	sp.k[2] = 0.2;
	sp.k[3] = 0.3;
	/* cells: 0 unused (off = 1), 1 the basic pair, 2 n_i flipped,
	 * 3 n_{i+1} scaled by 1/4, 4 a hole (w = 0), 5 n_{i+1} = l */
	float ip[6] = { 9, 0.3f, -0.2f, 0.3f, 0, 0.3f },
	      iq[6] = { 9, -0.1f, 0.25f, -0.1f, 0, -0.1f },
	      iw[6] = { 9, 1, 1, 1, 0, 1 };
	float jp[6] = { 9, 0.1f, 0.1f, 0.025f, 0,
	                (float)(sp.l[0] / sp.l[2]) },
	      jq[6] = { 9, 0.05f, 0.05f, 0.0125f, 0,
	                (float)(sp.l[1] / sp.l[2]) },
	      jw[6] = { 9, 1, 1, 0.25f, 0, 1 };
	struct field ni = { ip, iq, iw }, ni1 = { jp, jq, jw };
	const double m1[3] = { 0.3, -0.1, 1 }, m2[3] = { -0.2, 0.25, 1 },
	             s1[3] = { 0.1, 0.05, 1 };

	CASE_BEGIN();
	float sum[6] = { 0, 0, 0, 0, 0, 0 };
	sp.a = 2;
	ex->detail(&ni, &ni1, 1, 1, 5, &sp, sum);
	CHECK_NEAR(hand_ci(m1, s1, sp.l, 2, 1e-3), -0.475767651, 1e-9);
	CHECK_NEAR(sum[1], 0.4 * -0.475767651, 1e-6);
	CHECK_NEAR(sum[2], 0.4 * hand_ci(m2, s1, sp.l, 2, 1e-3), 1e-6);
	CHECK_NEAR(sum[3], sum[1], 1e-6);
	CHECK_NEAR(sum[4], 0, 0);
	CHECK(fabs(sum[5]) < 1e-4, "detail toward the light: %g", sum[5]);
	CHECK_NEAR(sum[0], 0, 0);   /* before OFF: untouched */
	/* accumulates: a second band (i = 0, k_0 = 0.1) adds to the sum */
	ex->detail(&ni, &ni1, 0, 1, 1, &sp, sum);
	CHECK_NEAR(sum[1], 0.5 * -0.475767651, 1e-6);
	CHECK_NEAR(sum[2], 0.4 * hand_ci(m2, s1, sp.l, 2, 1e-3), 1e-6);
	CASE_END("exaggerated detail: k_i clamp(a n_i . p / sqrt(|p|^2 + "
	         "eps^2)) = 0.4 * -0.475768 (a 2); scale-free; hole 0; "
	         "toward the light 0");

	CASE_BEGIN();
	float sum2[6] = { 0, 0, 0, 0, 0, 0 };
	sp.a = 30;
	ex->detail(&ni, &ni1, 1, 1, 5, &sp, sum2);
	CHECK_NEAR(hand_ci(m1, s1, sp.l, 30, 1e-3), -7.136514764, 1e-8);
	CHECK_NEAR(sum2[1], -0.4, 1e-7);
	CHECK_NEAR(hand_ci(m2, s1, sp.l, 30, 1e-3), 10.239559643, 1e-8);
	CHECK_NEAR(sum2[2], 0.4, 1e-7);
	CHECK(fabs(sum2[5]) < 1e-3, "detail toward the light: %g", sum2[5]);
	CASE_END("exaggerated detail, a 30: c_i clamped to -1 and +1");

	CASE_BEGIN();
	float bp[3] = { 0.1f, 0.1f, 0.1f }, bq[3] = { 0.05f, 0.05f, 0.05f };
	struct field nb = { bp, bq, NULL };
	float s3[3] = { 0.1f, 2.0f, -3.0f }, c[3];
	ex->finish(&nb, 0, 3, &sp, s3, c);
	CHECK_NEAR(c[0], 0.651682475, 1e-6);
	CHECK_NEAR(c[1], 1.0, 0);
	CHECK_NEAR(c[2], 0.0, 0);
	CASE_END("exaggerated finish: 1/2 + 1/2 (k_b n_b.l + sum) = "
	         "0.651682, clamped to [0, 1]");
}

/* The detail term over a row (blocks of cells in a pipeline of steps)
 * gives each cell the floats of the term taken for that cell alone, bit
 * for bit, at every row length that meets the blocks differently (none
 * to 17 whole blocks of 64, with and without cells after them), with and
 * without weights, and adds to what the sum held. */
static void case_detail_rows(void)
{
	enum { N = 1104 };   /* the longest row, 1099, from cell 2 */
	const struct shade_method *ex = &shade_exaggerated;
	struct shade_params sp = light_nw();
	sp.a = 30;
	sp.b = 2;
	sp.k[0] = 0.3;
	static float p0[N], q0[N], w0[N], p1[N], q1[N], w1[N], row[N], one[N];
	srand(16);
	for (int x = 0; x < N; x++) {
		p0[x] = (rand() / (float)RAND_MAX - 0.5f) * 0.2f;
		q0[x] = (rand() / (float)RAND_MAX - 0.5f) * 0.2f;
		p1[x] = p0[x] * 0.9f + (rand() / (float)RAND_MAX - 0.5f) * 0.01f;
		q1[x] = q0[x] * 0.9f + (rand() / (float)RAND_MAX - 0.5f) * 0.01f;
		w0[x] = x % 13 ? 1.0f - (x % 3) * 0.25f : 0.0f;
		w1[x] = x % 11 ? 1.0f - (x % 4) * 0.2f : 0.0f;
	}
	const int lens[] = { 1, 63, 64, 65, 130, 200, 255, 256, 257, 511, 512,
	                     513, 767, 768, 1000, 1024, 1099 };
	for (int weighted = 0; weighted < 2; weighted++) {
		CASE_BEGIN();
		struct field ni = { p0, q0, weighted ? w0 : NULL },
		             ni1 = { p1, q1, weighted ? w1 : NULL };
		int differ = 0, changed = 0;
		for (size_t t = 0; t < sizeof lens / sizeof lens[0]; t++) {
			int n = lens[t], off = (int)(t % 3);
			for (int x = 0; x < N; x++)
				row[x] = one[x] = 0.125f * (x % 5);
			ex->detail(&ni, &ni1, 0, (size_t)off, n, &sp, row);
			for (int x = 0; x < n; x++)
				ex->detail(&ni, &ni1, 0, (size_t)(off + x), 1, &sp,
				           one);
			for (int x = 0; x < N; x++) {
				differ += memcmp(&row[x], &one[x], sizeof(float)) != 0;
				changed += x >= off && x < off + n &&
				           row[x] != 0.125f * (x % 5);
			}
		}
		CHECK_INT(differ, 0);
		CHECK(changed > 1000, "the terms changed %d cells", changed);
		CASE_END(weighted ? "exaggerated detail over rows of 1 to 1099 "
		                    "cells with weights = cell by cell, bit for bit"
		                  : "exaggerated detail over rows of 1 to 1099 "
		                    "cells = cell by cell, bit for bit");
	}
}

/* Row kernels (pixel_row) give pixel()'s floats bit for bit: random
 * slopes, slopes whose value sits on a half level (where the float guess
 * is moved), flat, vertical (inf), nodata (NaN), for several lights. */
static void case_pixel_rows(void)
{
	CASE_BEGIN();
	enum { N = 4099 };
	static double zx[N], zy[N];
	static float row[N];
	int checked = 0, differ = 0;
	srand(15);
	for (int m = 0; shade_methods[m]; m++) {
		const struct shade_method *sm = shade_methods[m];
		if (!sm->pixel_row)
			continue;
		for (int li = 0; li < 3; li++) {
			struct shade_params p = { .b = 0 };
			shade_light(315.0 - 100 * li, 45.0 - 15 * li, p.l);
			for (int x = 0; x < N; x++) {
				zx[x] = (rand() / (double)RAND_MAX - 0.5) * (x % 7 ? 2 : 40);
				zy[x] = (rand() / (double)RAND_MAX - 0.5) * (x % 5 ? 2 : 40);
			}
			/* slopes along x whose V = 1 + 254 n0.l sits on a half level
			 * (where the first float guess can encode to the other Byte):
			 * n0.l falls from its peak at t = -l0/l2 as t moves away from
			 * it on the side of l0's sign; bisection on that side */
			double t0 = -p.l[0] / p.l[2], dir = p.l[0] > 0 ? 1 : -1;
			for (int x = 0; x < 400; x++) {
				/* within about 4e-6 of the half level, either side */
				double off = ((x * 7919) % 2000 - 1000) * 4e-9;
				double want = (0.5 + (x % 254) + off) / 254.0, lo = 0, hi = 1e3;
				for (int it = 0; it < 200; it++) {
					double m = 0.5 * (lo + hi), t = t0 + dir * m;
					double d = (p.l[2] - t * p.l[0]) / sqrt(1.0 + t * t);
					if (d > want)
						lo = m;
					else
						hi = m;
				}
				zx[x] = t0 + dir * 0.5 * (lo + hi);
				zy[x] = 0;
			}
			zx[400] = zy[400] = 0;
			zx[401] = NAN;
			zx[402] = INFINITY;
			zy[403] = -INFINITY;
			sm->pixel_row(zx, zy, N, &p, row);
			for (int x = 0; x < N; x++) {
				float want = isnan(zx[x]) ? NAN : (float)sm->pixel(zx[x], zy[x], &p);
				checked++;
				if (memcmp(&want, &row[x], sizeof want) != 0 &&
				    !(isnan(want) && isnan(row[x])))
					differ++;
			}
		}
	}
	CHECK_NEAR(differ, 0, 0);
	CHECK_NEAR(checked > 0, 1, 0);
	CASE_END("pixel_row = pixel bit for bit (%d cells: random, on half "
	         "levels, flat, inf, NaN)", checked);
}


/* gdaldem slope's arithmetic for one inner cell, written out: the sums in
 * float in its order, then double, glibc's atan. */
static float gdaldem_slope(const float w[9], bool zt, double ew, double ns)
{
	double x, y, k;
	if (zt) {
		x = (w[3] - w[5]) / ew;
		y = (w[7] - w[1]) / ns;
		k = 2;
	} else {
		x = ((w[0] + w[3] + w[3] + w[6]) - (w[2] + w[5] + w[5] + w[8])) / ew;
		y = ((w[6] + w[7] + w[7] + w[8]) - (w[0] + w[1] + w[1] + w[2])) / ns;
		k = 8;
	}
	return (float)(atan(sqrt(x * x + y * y) / k) * (180.0 / M_PI));
}

static void case_slope(void)
{
	CASE_BEGIN();
	unsigned s = 5;
	double worst = 0;
	for (int i = 0; i < 1000000; i++) {
		s = s * 1103515245u + 12345u;
		double u = (s >> 8) / 16777216.0;
		double x = i % 2 ? 4 * u : pow(10, -30 + 330 * u);
		double r = fabs(shade_slope_atan(x) - atan(x)) / atan(x);
		worst = r > worst ? r : worst;
	}
	CHECK(worst <= 2.3e-16, "atan within %.3g of glibc's", worst);
	CHECK(shade_slope_atan(0) == 0 && shade_slope_atan(INFINITY) == atan(INFINITY),
	      "atan(0), atan(inf)");
	CASE_END("slope: the fast arctangent within 2.3e-16 of glibc's (measured %.3g)",
	         worst);
	/* Rows of random heights with nodata, every cell against gdaldem's
	 * arithmetic, float for float (the fast path and its fix-ups). */
	CASE_BEGIN();
	enum { W = 700 };
	static float rows[3][W + 2];
	float out[W];
	int bad = 0, cells = 0;
	for (int t = 0; t < 200; t++) {
		for (int r = 0; r < 3; r++)
			for (int c = 0; c < W + 2; c++) {
				s = s * 1103515245u + 12345u;
				float v = (float)((s >> 8) % 100000) / (t % 2 ? 7.0f : 1.0f);
				rows[r][c] = (s & 31) == 0 ? NAN : v;
			}
		struct shade_slope_params p = { t % 3 == 0, 30 + t, 17.5 + t, 1, 1 };
		shade_slope_row(rows[0], rows[1], rows[2], W, false, false, false,
		                false, &p, out);
		for (int c = 0; c < W; c++, cells++) {
			float e = rows[1][c + 1], w[9];
			for (int k = 0; k < 9; k++) {
				float v = rows[k / 3][c + k % 3];
				w[k] = isnan(v) ? e : v;
			}
			float want = isnan(e) ? NAN : gdaldem_slope(w, p.zt, p.ewres, p.nsres);
			bad += !(out[c] == want || (isnan(out[c]) && isnan(want)));
		}
	}
	CHECK(bad == 0, "%d of %d cells differ", bad, cells);
	CASE_END("slope rows: gdaldem slope's floats on every cell (Horn and ZT, "
	         "nodata neighbours and centres)");
}

int main(void)
{
	case_light();
	case_sigma();
	case_weights();
	case_default_scales();
	case_methods();
	case_exaggerated_terms();
	case_detail_rows();
	case_kernel();
	case_reflect();
	case_blur();
	case_blur_bits();
	case_pixel_rows();
	case_blur_rows();
	case_slope();
	return unit_exit();
}
