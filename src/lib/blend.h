/* blend.h - the blend modes of layered reliefs (method.md section 11).
 * A layer of tone a goes over the result b below it with opacity o:
 *     result = o f(a, b) + (1 - o) b
 *     normal       f = a
 *     multiply     f = a b
 *     screen       f = 1 - (1 - a)(1 - b)
 *     overlay      f = b > 1/2 ? 1 - (1 - 2 (b - 1/2))(1 - a) : 2 a b
 *     soft         W3C soft light of source a over backdrop b (--tint's)
 *     luminosity   f = a on grey; on colour W3C's SetLum(b, Lum(a))
 * Tones are in 0..1; NaN (nodata) goes through.  Pure. */
#ifndef BLEND_H
#define BLEND_H

enum blend_mode {
	BLEND_NORMAL,
	BLEND_MULTIPLY,
	BLEND_SCREEN,
	BLEND_OVERLAY,
	BLEND_SOFT,
	BLEND_LUMINOSITY,
};

/* The mode named NAME ("normal", "multiply", "screen", "overlay", "soft",
 * "luminosity") into *M; -1 with error_set() for another name. */
int blend_mode_parse(const char *name, enum blend_mode *m);
const char *blend_mode_name(enum blend_mode m);

/* W3C compositing's soft light, backdrop B, source S: the formula of
 * compose.c's --tint soft, float for float. */
float blend_soft(float b, float s);

/* f(a, b) of a grey layer A over grey B. */
float blend_grey(enum blend_mode m, float a, float b);

/* o f(a, b) + (1 - o) b, grey. */
float blend_over(enum blend_mode m, float a, float b, float o);

/* The same for N cells: B[i] = blend_over(M, A[i], B[i], O). */
void blend_row(enum blend_mode m, const float *restrict a, float *restrict b,
               int n, float o);

/* A colour layer A over colour B (RGB, 0..1) into OUT (may be B): every
 * mode but luminosity per component; luminosity W3C's (Lum = 0.3 R +
 * 0.59 G + 0.11 B, then ClipColor), as RVT_py's blend_luminosity. */
void blend_colour(enum blend_mode m, const float a[3], const float b[3],
                  float o, float out[3]);

#endif
