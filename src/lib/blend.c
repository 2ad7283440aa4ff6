/* blend.c - blend modes (method.md section 11).  Each formula is written
 * in the order RVT_py's blend_func.py evaluates it (numpy float32), so
 * that a preset equal to one of RVT's combinations gives its floats but
 * for the last bit. */
#include <math.h>
#include <string.h>

#include "blend.h"
#include "exshade.h"

static const char *const names[] = {
	[BLEND_NORMAL] = "normal",     [BLEND_MULTIPLY] = "multiply",
	[BLEND_SCREEN] = "screen",     [BLEND_OVERLAY] = "overlay",
	[BLEND_SOFT] = "soft",         [BLEND_LUMINOSITY] = "luminosity",
};

int blend_mode_parse(const char *name, enum blend_mode *m)
{
	for (int i = 0; i < (int)(sizeof names / sizeof *names); i++)
		if (strcmp(name, names[i]) == 0) {
			*m = (enum blend_mode)i;
			return 0;
		}
	error_set("unknown blend mode '%s' (normal, multiply, screen, overlay, "
	          "soft, luminosity)", name);
	return -1;
}

const char *blend_mode_name(enum blend_mode m)
{
	return names[m];
}

float blend_soft(float b, float s)
{
	/* W3C: s <= 1/2: b - (1 - 2s) b (1 - b); else b + (2s - 1)(D(b) - b)
	 * with D(b) = ((16 b - 12) b + 4) b for b <= 1/4, sqrt(b) above. */
	if (s <= 0.5f)
		return b - (1 - 2 * s) * b * (1 - b);
	float d = b <= 0.25f ? ((16 * b - 12) * b + 4) * b : sqrtf(b);
	return b + (2 * s - 1) * (d - b);
}

float blend_grey(enum blend_mode m, float a, float b)
{
	switch (m) {
	case BLEND_MULTIPLY:
		return a * b;
	case BLEND_SCREEN:
		return 1 - (1 - a) * (1 - b);
	case BLEND_OVERLAY:
		return b > 0.5f ? 1 - (1 - 2 * (b - 0.5f)) * (1 - a) : 2 * b * a;
	case BLEND_SOFT:
		return blend_soft(b, a);
	case BLEND_NORMAL:
	case BLEND_LUMINOSITY:
	default:
		return a;
	}
}

float blend_over(enum blend_mode m, float a, float b, float o)
{
	/* RVT_py's apply_opacity: active * opacity + background * (1 - o). */
	return blend_grey(m, a, b) * o + b * (1 - o);
}

/* blend_over() of N cells with the mode known: a loop per mode, which
 * vectorises (the same floats as blend_over()). */
#define BLEND_LOOP(M)                                                   \
	for (int i = 0; i < n; i++)                                        \
		b[i] = blend_grey(M, a[i], b[i]) * o + b[i] * (1 - o)

void blend_row(enum blend_mode m, const float *restrict a, float *restrict b,
               int n, float o)
{
	switch (m) {
	case BLEND_MULTIPLY:
		BLEND_LOOP(BLEND_MULTIPLY);
		break;
	case BLEND_SCREEN:
		BLEND_LOOP(BLEND_SCREEN);
		break;
	case BLEND_OVERLAY:
		BLEND_LOOP(BLEND_OVERLAY);
		break;
	case BLEND_SOFT:
		BLEND_LOOP(BLEND_SOFT);
		break;
	default:
		BLEND_LOOP(BLEND_NORMAL);
		break;
	}
}

static float lum(const float c[3])
{
	return 0.3f * c[0] + 0.59f * c[1] + 0.11f * c[2];
}

/* W3C's SetLum(C, L): C moved to luminosity L, then ClipColor. */
static void set_lum(const float c[3], float l, float out[3])
{
	float d = l - lum(c), t[3];
	for (int i = 0; i < 3; i++)
		t[i] = c[i] + d;
	float L = lum(t);
	float n = fminf(t[0], fminf(t[1], t[2])), x = fmaxf(t[0], fmaxf(t[1], t[2]));
	for (int i = 0; i < 3; i++) {
		float v = t[i];
		if (n < 0)
			v = L + (v - L) * L / (L - n);
		if (x > 1)
			v = L + (v - L) * (1 - L) / (x - L);
		out[i] = v;
	}
}

void blend_colour(enum blend_mode m, const float a[3], const float b[3],
                  float o, float out[3])
{
	float f[3];
	if (m == BLEND_LUMINOSITY)
		set_lum(b, lum(a), f);
	else
		for (int i = 0; i < 3; i++)
			f[i] = blend_grey(m, a[i], b[i]);
	for (int i = 0; i < 3; i++)
		out[i] = f[i] * o + b[i] * (1 - o);
}
