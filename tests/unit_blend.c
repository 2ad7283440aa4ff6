/* unit_blend - the tones and blends of layered reliefs: the stretch
 * (src/lib/stretch.c), the blend modes (src/lib/blend.c) and aerial
 * perspective (src/lib/aerial.c), against the formulas of method.md
 * sections 10-12 evaluated in double, and RVT_py's own VAT render of a
 * few layer values. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "aerial.h"
#include "blend.h"
#include "compose.h"
#include "exshade.h"
#include "stretch.h"
#include "unit.h"

static double clampd(double v)
{
	return v < 0 ? 0 : v > 1 ? 1 : v;
}

static void case_stretch(void)
{
	CASE_BEGIN();
	static const struct {
		const char *method;
		double lo, hi;
		int invert;
	} want[] = { { "svf", 0.6375, 1, 0 },
		         { "openness", 60, 95, 0 },
		         { "openness-negative", 60, 95, 1 },
		         { "slope", 0, 50, 1 } };
	for (int m = 0; m < 4; m++) {
		struct stretch s;
		if (!CHECK(stretch_default(want[m].method, &s) == 0, "%s", want[m].method))
			continue;
		CHECK_NEAR(s.lo, want[m].lo, 0);
		CHECK_NEAR(s.hi, want[m].hi, 0);
		CHECK_INT(s.invert, want[m].invert);
		for (int i = -20; i <= 120; i++) {
			double v = s.lo + (s.hi - s.lo) * i / 100.0;
			double c = clampd((v - s.lo) / (s.hi - s.lo));
			if (s.invert)
				c = 1 - c;
			CHECK_NEAR(stretch_tone(&s, (float)v), c, 3e-7);
		}
		CHECK_NAN(stretch_tone(&s, NAN));
	}
	struct stretch s;
	stretch_default("slope", &s);
	CHECK(stretch_set_range(&s, 10, 30) == 0, "10,30");
	CHECK_NEAR(stretch_tone(&s, 15), 0.75, 0);   /* inverted still */
	CHECK(stretch_set_range(&s, 30, 10) == 0, "30,10");
	CHECK_NEAR(stretch_tone(&s, 15), 0.25, 1e-7);
	CHECK(stretch_set_range(&s, 5, 5) == -1, "5,5 accepted");
	CHECK(stretch_set_range(&s, 5, NAN) == -1, "5,nan accepted");
	CHECK(stretch_default("lambert", &s) == -1, "lambert has a stretch");
	/* RVT's bytes: truncate(255.9999 c). */
	CHECK_INT(stretch_byte_rvt(0), 0);
	CHECK_INT(stretch_byte_rvt(0.5f), 127);
	CHECK_INT(stretch_byte_rvt(1), 255);
	CHECK_INT(stretch_byte_rvt(1.5f), 255);
	CHECK_INT(stretch_byte_rvt(-1), 0);
	CHECK_INT(stretch_byte_rvt(NAN), 255);
	CASE_END("stretch: RVT's ranges and inversions, --stretch, RVT's bytes");
}

/* Section 11's f(a, b), in double. */
static double f_of(enum blend_mode m, double a, double b)
{
	switch (m) {
	case BLEND_MULTIPLY:
		return a * b;
	case BLEND_SCREEN:
		return 1 - (1 - a) * (1 - b);
	case BLEND_OVERLAY:
		return b > 0.5 ? 1 - (1 - 2 * (b - 0.5)) * (1 - a) : 2 * a * b;
	case BLEND_SOFT: {
		if (a <= 0.5)
			return b - (1 - 2 * a) * b * (1 - b);
		double d = b <= 0.25 ? ((16 * b - 12) * b + 4) * b : sqrt(b);
		return b + (2 * a - 1) * (d - b);
	}
	default:
		return a;
	}
}

static void case_modes(void)
{
	CASE_BEGIN();
	static const char *const names[6] = { "normal", "multiply", "screen",
		                                  "overlay", "soft", "luminosity" };
	for (int m = 0; m < 6; m++) {
		enum blend_mode mode;
		if (!CHECK(blend_mode_parse(names[m], &mode) == 0, "%s", names[m]))
			continue;
		CHECK_INT(mode, m);
		CHECK(strcmp(blend_mode_name(mode), names[m]) == 0, "%s", names[m]);
		double worst = 0;
		for (int i = 0; i <= 20; i++)
			for (int j = 0; j <= 20; j++)
				for (int k = 0; k <= 4; k++) {
					double a = i / 20.0, b = j / 20.0, o = k / 4.0;
					double want = o * f_of(mode, a, b) + (1 - o) * b;
					double e = fabs(blend_over(mode, (float)a, (float)b,
					                           (float)o) - want);
					if (e > worst)
						worst = e;
				}
		CHECK(worst < 4e-7, "%s off by %.3g", names[m], worst);
	}
	enum blend_mode mode;
	CHECK(blend_mode_parse("soft_light", &mode) == -1, "soft_light accepted");
	/* Soft is --tint's soft, float for float. */
	int same = 1;
	for (int i = 0; i <= 64; i++)
		for (int j = 0; j <= 64; j++)
			if (blend_soft(i / 64.0f, j / 64.0f) !=
			    compose_blend_value(COMPOSE_SOFT, i / 64.0f, j / 64.0f))
				same = 0;
	CHECK(same, "soft differs from compose_blend_value's");
	/* Rows are cells. */
	float a[5] = { 0, 0.2f, 0.5f, 0.9f, 1 }, b[5] = { 1, 0.7f, 0.5f, 0.1f, 0 };
	float r[5];
	memcpy(r, b, sizeof r);
	blend_row(BLEND_OVERLAY, a, r, 5, 0.5f);
	for (int i = 0; i < 5; i++)
		CHECK_NEAR(r[i], blend_over(BLEND_OVERLAY, a[i], b[i], 0.5f), 0);
	CASE_END("modes: section 11 in double within 4e-7, soft = --tint's");
}

static void case_colour(void)
{
	CASE_BEGIN();
	/* Luminosity of grey 0.5 over red: SetLum((1, 0, 0), 0.5) = (1.2,
	 * 0.2, 0.2), L 0.5, max 1.2 > 1: L + (C - L) (1 - L) / (1.2 - L). */
	float red[3] = { 1, 0, 0 }, grey[3] = { 0.5f, 0.5f, 0.5f }, out[3];
	blend_colour(BLEND_LUMINOSITY, grey, red, 1, out);
	double k = 0.5 / 0.7;
	CHECK_NEAR(out[0], 0.5 + 0.7 * k, 2e-7);
	CHECK_NEAR(out[1], 0.5 - 0.3 * k, 2e-7);
	CHECK_NEAR(out[2], 0.5 - 0.3 * k, 2e-7);
	CHECK_NEAR(0.3 * out[0] + 0.59 * out[1] + 0.11 * out[2], 0.5, 3e-7);
	/* Dark grey over a light colour: min below 0 is clipped. */
	float light[3] = { 0.9f, 0.3f, 0.95f }, dark[3] = { 0.05f, 0.05f, 0.05f };
	blend_colour(BLEND_LUMINOSITY, dark, light, 1, out);
	double L = 0.3 * 0.9 + 0.59 * 0.3 + 0.11 * 0.95, d = 0.05 - L;
	double t[3] = { 0.9 + d, 0.3 + d, 0.95 + d }, n = t[1];
	for (int i = 0; i < 3; i++)
		CHECK_NEAR(out[i], 0.05 + (t[i] - 0.05) * 0.05 / (0.05 - n), 1e-6);
	/* Half opacity, and the separable modes per component. */
	blend_colour(BLEND_LUMINOSITY, grey, red, 0.5f, out);
	CHECK_NEAR(out[0], 0.5 * (0.5 + 0.7 * k) + 0.5, 2e-7);
	float a[3] = { 0.2f, 0.6f, 0.9f }, b[3] = { 0.7f, 0.4f, 0.1f };
	for (int m = BLEND_NORMAL; m <= BLEND_SOFT; m++) {
		blend_colour((enum blend_mode)m, a, b, 0.75f, out);
		for (int i = 0; i < 3; i++)
			CHECK_NEAR(out[i], blend_over((enum blend_mode)m, a[i], b[i], 0.75f), 0);
	}
	CASE_END("colour: W3C luminosity (SetLum, ClipColor), separable modes");
}

/* RVT_py 2.2.3's render_all_images with settings/blender_VAT.json and the
 * general terrain settings, given these layer values (hillshade, slope
 * degrees, openness degrees, svf): its float and its 8-bit render. */
static const float vat[][6] = {
	{ 0, 0, 68, 0.699999988f, 0, 0 },
	{ 1, 50, 93, 1, 1, 255 },
	{ 0.5f, 25, 80.5f, 0.850000024f, 0.4375f, 111 },
	{ 0.25f, 70, 100, 0.5f, 0.1875f, 47 },
	{ 0.094128646f, 0.0894050077f, 71.3302002f, 0.879370511f, 0.191811457f, 49 },
	{ 0.433126926f, 58.4076157f, 88.1867523f, 0.716791451f, 0.267196625f, 68 },
	{ 0.479051292f, 17.9040737f, 87.4422607f, 0.948455632f, 0.770023346f, 197 },
	{ 0.159738913f, 18.8391609f, 68.3111877f, 0.710149765f, 0.00739181833f, 1 },
	{ 0.734577179f, 53.5026627f, 91.5356979f, 0.824723899f, 0.590541124f, 151 },
	{ 0.113672018f, 35.1097755f, 84.9907837f, 0.759862483f, 0.223689809f, 57 },
	{ 0.391228199f, 28.2785797f, 85.9463577f, 0.845163822f, 0.516224802f, 132 },
	{ 0.516740203f, 46.3966217f, 91.1628799f, 0.678655684f, 0.409154534f, 104 },
	{ 0.430628031f, 1.82076049f, 76.2857666f, 0.672115028f, 0.446241975f, 114 },
	{ 0.586798549f, 42.4179039f, 88.8308105f, 0.898744166f, 0.563374162f, 144 },
	{ 0.737837791f, 22.4546299f, 93.3822479f, 0.900889397f, 0.91740787f, 234 },
	{ 0.956267238f, 5.45116282f, 63.8881569f, 0.826791167f, 0.724952221f, 185 },
};

static void case_vat(void)
{
	CASE_BEGIN();
	/* Method.md 11's vat: lambert at the bottom; slope luminosity 0.5,
	 * 0..50 inverted; openness overlay 68..93 at opacity 1 (RVT's 50 %
	 * has no effect on its overlay); svf multiply 0.25, 0.7..1. */
	struct stretch hs = { 0, 1, false }, sl = { 0, 50, true },
	               op = { 68, 93, false }, sv = { 0.7, 1, false };
	double worst = 0;
	int half_differs = 0;
	for (size_t i = 0; i < sizeof vat / sizeof *vat; i++) {
		float c = stretch_tone(&hs, vat[i][0]);
		c = blend_over(BLEND_LUMINOSITY, stretch_tone(&sl, vat[i][1]), c, 0.5f);
		float below = c;
		c = blend_over(BLEND_OVERLAY, stretch_tone(&op, vat[i][2]), c, 1);
		float half = blend_over(BLEND_OVERLAY, stretch_tone(&op, vat[i][2]),
		                        below, 0.5f);
		c = blend_over(BLEND_MULTIPLY, stretch_tone(&sv, vat[i][3]), c, 0.25f);
		if (fabs(c - vat[i][4]) > worst)
			worst = fabs(c - vat[i][4]);
		CHECK_INT(stretch_byte_rvt(c), (int)vat[i][5]);
		if (fabsf(half - c) > 1e-3f)
			half_differs++;
	}
	CHECK(worst <= 1.2e-7, "VAT off RVT_py's by %.3g", worst);
	CHECK(half_differs > 5, "the opacity of the overlay matters in %d cases",
	      half_differs);
	CASE_END("vat: RVT_py's own render within %.2g, its bytes exactly", worst);
}

static void case_aerial(void)
{
	CASE_BEGIN();
	CHECK(aerial_check(0) == 0 && aerial_check(1) == 0, "0 and 1 refused");
	CHECK(aerial_check(-0.1) == -1 && aerial_check(1.5) == -1 &&
	      aerial_check(NAN) == -1, "out of range accepted");
	double zmin = 120, zmax = 870, cf = sin(45 * M_PI / 180);
	for (int i = 0; i <= 10; i++)
		for (int j = 0; j <= 10; j++)
			for (int k = 0; k <= 4; k++) {
				double c = i / 10.0, z = zmin + (zmax - zmin) * j / 10.0, S = k / 4.0;
				double u = (z - zmin) / (zmax - zmin);
				double want = cf + (c - cf) * ((1 - S) + S * u);
				CHECK_NEAR(aerial_tone((float)c, (float)cf, (float)z, zmin, zmax,
				                       (float)S), want, 3e-7);
			}
	/* The top keeps its contrast, the bottom 1 - S of it. */
	CHECK_NEAR(aerial_tone(0.9f, 0.5f, 870, zmin, zmax, 0.6f), 0.9, 1e-7);
	CHECK_NEAR(aerial_tone(0.9f, 0.5f, 120, zmin, zmax, 0.6f), 0.5 + 0.4 * 0.4, 1e-7);
	CHECK_NEAR(aerial_tone(0.9f, 0.5f, 500, 500, 500, 0.6f), 0.9f, 0);
	CHECK_NAN(aerial_tone(NAN, 0.5f, 500, zmin, zmax, 0.6f));
	float c[3] = { 0.1f, 0.9f, 0.3f }, z[3] = { 120, 870, 495 };
	aerial_row(c, z, 3, 0.5f, zmin, zmax, 1);
	CHECK_NEAR(c[0], 0.5, 0);
	CHECK_NEAR(c[1], 0.9, 1e-7);
	CHECK_NEAR(c[2], 0.5 - 0.2 * 0.5, 1e-7);
	CASE_END("aerial: section 12 in double within 3e-7");
}

int main(void)
{
	case_stretch();
	case_modes();
	case_colour();
	case_vat();
	case_aerial();
	return unit_exit();
}
