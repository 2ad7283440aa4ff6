/* unit_compose.c - the render's planes into output bands (compose.c):
 * the blends against their formulas written out again, grey pass-through,
 * colour maps, the 2D map with identical lights against the 1D diagonal,
 * the tint, alpha on nodata, and the layers passed through. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "compose.h"
#include "exshade.h"
#include "unit.h"

/* W3C soft light, written from the specification's pseudo-code. */
static double soft(double cb, double cs)
{
	if (cs <= 0.5)
		return cb - (1 - 2 * cs) * cb * (1 - cb);
	double d = cb <= 0.25 ? ((16 * cb - 12) * cb + 4) * cb : sqrt(cb);
	return cb + (2 * cs - 1) * (d - cb);
}

static void case_blends(void)
{
	CASE_BEGIN();
	for (int i = 0; i <= 20; i++)
		for (int j = 0; j <= 20; j++) {
			float t = i / 20.0f, s = j / 20.0f;
			CHECK_NEAR(compose_blend_value(COMPOSE_MULTIPLY, t, s), t * s,
			           1e-7);
			CHECK_NEAR(compose_blend_value(COMPOSE_SOFT, t, s), soft(t, s),
			           2e-6);
		}
	/* soft light: 0.5 leaves the tint, 0 gives t^2, 1 gives D(t) */
	CHECK_NEAR(compose_blend_value(COMPOSE_SOFT, 0.3f, 0.5f), 0.3, 1e-7);
	CHECK_NEAR(compose_blend_value(COMPOSE_SOFT, 0.3f, 0.0f), 0.09, 1e-7);
	CHECK_NEAR(compose_blend_value(COMPOSE_SOFT, 0.64f, 1.0f), 0.8, 1e-6);
	CHECK_NEAR(compose_blend_value(COMPOSE_SOFT, 0.2f, 1.0f),
	           ((16 * 0.2 - 12) * 0.2 + 4) * 0.2, 1e-6);
	CASE_END("blends: multiply t s, soft light as W3C (0.5 keeps the tint)");
}

enum { W = 5, H = 3, N = W * H };

/* Planes c, c', z and two extras, each W x H, rows W apart. */
static void planes(float *in)
{
	for (int i = 0; i < N; i++) {
		in[i] = i / (float)(N - 1);               /* c from 0 to 1 */
		in[N + i] = 1 - in[i];                     /* c' */
		in[2 * N + i] = 100.0f * i;                /* heights */
		in[3 * N + i] = -0.25f * i;                /* layers */
		in[4 * N + i] = 0.5f + i;
	}
	in[7] = in[N + 7] = in[2 * N + 7] = in[3 * N + 7] = in[4 * N + 7] = NAN;
}

static void case_grey(void)
{
	float in[5 * N], out[5 * N];
	planes(in);
	CASE_BEGIN();
	struct compose k = { 0 };
	k.plane_extra = 1;
	CHECK(compose_is_identity(&k), "grey without alpha is the identity");
	CHECK_INT(compose_bands(&k), 1);
	k.alpha = true;
	k.extra = 2;
	k.plane_extra = 3;
	CHECK(!compose_is_identity(&k), "alpha is not the identity");
	CHECK_INT(compose_bands(&k), 4);
	struct output_band b[4];
	const char *names[2] = { "base", "detail00" };
	compose_describe(&k, names, b);
	CHECK(b[0].kind == OUTPUT_SHADE && b[1].kind == OUTPUT_ALPHA &&
	      b[2].kind == OUTPUT_RAW && !strcmp(b[3].name, "detail00"),
	      "bands: grey, alpha, raw layers");
	compose_block(&k, in, W, N, W, H, out);
	for (int i = 0; i < N; i++) {
		if (i == 7) {
			CHECK(isnan(out[i]) && out[N + i] == 0 && isnan(out[2 * N + i]),
			      "nodata: NaN grey, alpha 0, NaN layer");
			continue;
		}
		CHECK_NEAR(out[i], in[i], 0);
		CHECK_NEAR(out[N + i], 1, 0);
		CHECK_NEAR(out[2 * N + i], in[3 * N + i], 0);
		CHECK_NEAR(out[3 * N + i], in[4 * N + i], 0);
	}
	CASE_END("grey: c as it is, alpha 0 exactly at nodata, layers passed "
	         "through");
}

static void case_maps(void)
{
	float in[5 * N], out[5 * N];
	planes(in);
	CASE_BEGIN();
	struct colormap *gooch = colormap_builtin("gooch", 1);
	struct compose k = { .map = gooch, .alpha = true };
	CHECK(compose_is_rgb(&k), "gooch is RGB");
	CHECK_INT(compose_bands(&k), 4);
	compose_block(&k, in, W, N, W, H, out);
	const double cool[3] = { 0.16, 0.16, 0.56 }, warm[3] = { 0.88, 0.88, 0.48 };
	for (int i = 0; i < N; i++)
		for (int ch = 0; ch < 3; ch++) {
			if (i == 7) {
				CHECK(isnan(out[ch * N + i]), "nodata colour NaN");
				continue;
			}
			CHECK_NEAR(out[ch * N + i],
			           cool[ch] + in[i] * (warm[ch] - cool[ch]), 1e-6);
		}
	CHECK_NEAR(out[3 * N + 7], 0, 0);
	CHECK_NEAR(out[3 * N + 8], 1, 0);
	colormap_free(gooch);
	CASE_END("1D map gooch: cool + c (warm - cool) per component, alpha 1");

	CASE_BEGIN();
	/* 2D map with c' = c: the 1D map of its diagonal.  duotone's diagonal
	 * runs from black through (0.5, 0.5, 0.5) to white. */
	struct colormap2d *duo = colormap2d_builtin("duotone");
	for (int i = 0; i < N; i++)
		in[N + i] = in[i];
	k = (struct compose){ .map2d = duo, .plane_c2 = 1 };
	compose_block(&k, in, W, N, W, H, out);
	for (int i = 0; i < N; i++)
		for (int ch = 0; ch < 3 && i != 7; ch++)
			CHECK_NEAR(out[ch * N + i], in[i], 1e-6);
	/* and with c' = 1 - c, the anti-diagonal from blue to orange */
	for (int i = 0; i < N; i++)
		in[N + i] = 1 - in[i];
	compose_block(&k, in, W, N, W, H, out);
	CHECK_NEAR(out[0], 0, 1e-6);             /* c = 0, c' = 1: blue */
	CHECK_NEAR(out[N], 0.5, 1e-6);
	CHECK_NEAR(out[2 * N], 1, 1e-6);
	CHECK_NEAR(out[N - 1], 1, 1e-6);         /* c = 1, c' = 0: orange */
	CHECK_NEAR(out[2 * N - 1], 0.5, 1e-6);
	CHECK_NEAR(out[3 * N - 1], 0, 1e-6);
	colormap2d_free(duo);
	CASE_END("2D map duotone: identical lights give the diagonal (grey c), "
	         "opposite lights blue to orange");
}

static void case_tint(void)
{
	float in[5 * N], out[5 * N];
	planes(in);
	const char text[] = "0 0 0 0\n1400 255 128 0\nnv 10 20 30 0\n";
	struct colormap *tint = colormap_parse(text, strlen(text), "tint", false,
	                                       0, 0);
	CHECK(tint != NULL, "tint parses: %s", error_message());
	for (int blend = 0; tint && blend < 2; blend++) {
		CASE_BEGIN();
		struct compose k = { .tint = tint, .blend = blend, .plane_z = 2,
		                     .alpha = true };
		CHECK(compose_is_rgb(&k), "a tint makes RGB");
		compose_block(&k, in, W, N, W, H, out);
		for (int i = 0; i < N; i++) {
			if (i == 7) {
				CHECK(isnan(out[i]) && out[3 * N + i] == 0, "nodata");
				continue;
			}
			double f = in[2 * N + i] / 1400.0;
			double t[3] = { f, f * 128 / 255.0, 0 };
			for (int ch = 0; ch < 3; ch++) {
				double want = blend ? soft(t[ch], in[i]) : t[ch] * in[i];
				CHECK_NEAR(out[ch * N + i], want, 2e-6);
			}
			CHECK_NEAR(out[3 * N + i], 1, 0);
		}
		struct output_band b[4];
		compose_describe(&k, NULL, b);
		CHECK_NEAR(b[0].fill, 10 / 255.0, 1e-7);
		CHECK_NEAR(b[2].fill, 30 / 255.0, 1e-7);
		CASE_END("tint by height, %s: per component against the formula; "
		         "the tint's nv colour fills nodata",
		         blend ? "soft light" : "multiply");
	}
	colormap_free(tint);
}

int main(void)
{
	case_blends();
	case_grey();
	case_maps();
	case_tint();
	return unit_exit();
}
