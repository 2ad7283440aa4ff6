/* stretch.h - from a quantity (sky-view factor, openness, slope) to a tone
 * c in 0..1 (method.md section 10):
 *     c = clamp((v - lo) / (hi - lo), 0, 1),   then c = 1 - c if inverted,
 * with --stretch LO,HI or, by default, RVT_py's ranges: svf 0.6375..1,
 * openness 60..95, negative openness 60..95 inverted, slope 0..50
 * inverted (steep dark).  The inversion belongs to the method: it stays
 * with a --stretch of its own.  Pure. */
#ifndef STRETCH_H
#define STRETCH_H

#include <stdbool.h>

struct stretch {
	double lo, hi;
	bool invert;
};

/* The default stretch of METHOD ("svf", "openness", "openness-negative",
 * "slope") into *S; -1 with error_set() for another name. */
int stretch_default(const char *method, struct stretch *s);

/* S's range set to LO..HI (its inversion kept); -1 with error_set() when
 * they are not finite or equal.  LO > HI is allowed and stretches the
 * other way round. */
int stretch_set_range(struct stretch *s, double lo, double hi);

/* The tone of V, in float as RVT_py's normalize_lin computes it (V
 * clamped into the range, then (V - lo) / (hi - lo), clamped into 0..1),
 * inverted if S says so; NaN stays NaN. */
float stretch_tone(const struct stretch *s, float v);

/* stretch_tone() of N values, in place. */
void stretch_row(const struct stretch *s, float *v, int n);

/* RVT_py's 8-bit encoding of a tone (vis.byte_scale with c_min 0, c_max
 * 1): truncate(255.9999 c) clamped to 0..255, 255 at NaN.  exshade's own
 * Byte output is 1 + round(254 c) (gdaldem's); the two differ by up to
 * two levels near black. */
unsigned char stretch_byte_rvt(float c);

#endif
