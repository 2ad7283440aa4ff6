/* stretch.c - a quantity's tone (method.md section 10). */
#include <math.h>
#include <string.h>

#include "exshade.h"
#include "stretch.h"

int stretch_default(const char *method, struct stretch *s)
{
	static const struct {
		const char *name;
		struct stretch s;
	} table[] = {
		{ "svf", { 0.6375, 1.0, false } },
		{ "openness", { 60.0, 95.0, false } },
		{ "openness-negative", { 60.0, 95.0, true } },
		{ "slope", { 0.0, 50.0, true } },
	};
	for (size_t i = 0; i < sizeof table / sizeof *table; i++)
		if (strcmp(method, table[i].name) == 0) {
			*s = table[i].s;
			return 0;
		}
	error_set("no stretch for method '%s'", method);
	return -1;
}

int stretch_set_range(struct stretch *s, double lo, double hi)
{
	if (!isfinite(lo) || !isfinite(hi) || lo == hi) {
		error_set("a stretch needs two different finite values, not %g,%g",
		          lo, hi);
		return -1;
	}
	s->lo = lo;
	s->hi = hi;
	return 0;
}

float stretch_tone(const struct stretch *s, float v)
{
	/* numpy's float32 arithmetic with the range as float32 scalars: v
	 * cut to the range, v - lo, divided by (hi - lo) rounded once.
	 * Every comparison with NaN is false, so NaN goes through. */
	float lo = (float)s->lo, hi = (float)s->hi, d = (float)(s->hi - s->lo);
	float a = lo < hi ? lo : hi, b = lo < hi ? hi : lo;
	v = v > b ? b : v < a ? a : v;
	float c = (v - lo) / d;
	c = c > 1.0f ? 1.0f : c < 0.0f ? 0.0f : c;
	return s->invert ? 1.0f - c : c;
}

/* stretch_tone()'s clamp and division of V, branch-free (it vectorises). */
static inline float stretch_cut(float v, float a, float b, float lo, float d)
{
	v = v > b ? b : v < a ? a : v;
	float c = (v - lo) / d;
	return c > 1.0f ? 1.0f : c < 0.0f ? 0.0f : c;
}

void stretch_row(const struct stretch *s, float *restrict v, int n)
{
	float lo = (float)s->lo, hi = (float)s->hi, d = (float)(s->hi - s->lo);
	float a = lo < hi ? lo : hi, b = lo < hi ? hi : lo;
	if (s->invert)
		for (int i = 0; i < n; i++)
			v[i] = 1.0f - stretch_cut(v[i], a, b, lo, d);
	else
		for (int i = 0; i < n; i++)
			v[i] = stretch_cut(v[i], a, b, lo, d);
}

unsigned char stretch_byte_rvt(float c)
{
	if (isnan(c))
		return 255;
	/* numpy: (255 + 0.9999) * c in float32, then astype(uint8). */
	float v = 255.9999f * c;
	return v >= 255.0f ? 255 : v <= 0.0f ? 0 : (unsigned char)v;
}
