/* shade.h - the light and the shading methods (method.md sections 4-5).
 * Each method is one const struct in its own shade_*.c file; shade.c holds
 * the table and the lookup by name. */
#ifndef SHADE_H
#define SHADE_H

#include <math.h>
#include <stdbool.h>
#include <stddef.h>

#include "exshade.h"
#include "smooth.h"

struct shade_params {
	double l[3];              /* unit vector toward the light */
	double a;                 /* soft-toon gain */
	int b;                    /* number of smoothed scales */
	double k[XS_MAX_SCALES + 1]; /* band weights k_0..k_b */
	double eps;               /* guard of the projected light, 1e-3 */
	/* -m igor under gdaldem's spacing rule (-s, -xscale/-yscale, no CRS):
	 * dx / dy, and the aspect is gdaldem's, the direction of the raw
	 * height differences (zx dx / dy, zy); 0 (or 1): the slopes' own. */
	double aspect_x;
};

/* What a method measures.  A shading gives its tone c in [0, 1] itself;
 * the analytic methods of method.md 10 give a quantity (Float32 output),
 * whose tone is its stretch (stretch.h). */
enum shade_measure {
	SHADE_TONE,
	SHADE_SVF,                /* sky-view factor, 0..1 (horizon.h) */
	SHADE_OPENNESS,           /* positive openness, degrees */
	SHADE_OPENNESS_NEGATIVE,  /* negative openness, degrees */
	SHADE_SLOPE,              /* slope, degrees, as gdaldem slope */
};

/* The slope of a row as gdaldem slope computes it (shade_slope.c). */
struct shade_slope_params {
	bool zt;                  /* -alg ZevenbergenThorne */
	double ewres, nsres;      /* the divisors of the window's sums */
	double scale;             /* of sqrt(x^2 + y^2), with 8 (2 for zt) */
	double zfactor;
};

struct shade_method {
	const char *name;
	const char *summary;
	bool multiscale;          /* needs the smoothed normals n_1..n_b */
	/* Not SHADE_TONE: an analytic method (none of the functions below;
	 * the render computes it, render_stack.c). */
	enum shade_measure measure;
	/* Global: every pixel depends on the whole raster (texture shading,
	 * texture.h), which texture_run() renders instead of the tiles of
	 * render.c; it has none of the kernels below and no light. */
	bool global;
	/* Single-scale methods: c in [0,1] from the finest slopes. */
	double (*pixel)(double zx, double zy, const struct shade_params *p);
	/* Optionally the same for a row: OUT[x] = pixel(ZX[x], ZY[x]), NaN
	 * where ZX[x] is NaN (nodata), the same floats, vectorised. */
	void (*pixel_row)(const double *zx, const double *zy, int w,
	                  const struct shade_params *p, float *out);
	/* Or from HL alone, the mean curvature per cell of
	 * normals_mean_curvature(). */
	double (*curved)(double hl, const struct shade_params *p);
	/* Multiscale methods: add detail term I (k_i c_i, from n_i and
	 * n_{i+1}) of row Y into SUM, then turn SUM and n_b into c. */
	void (*detail)(const struct field *ni, const struct field *ni1,
	               int i, size_t off, int w, const struct shade_params *p,
	               float *sum);
	void (*finish)(const struct field *nb, size_t off, int w,
	               const struct shade_params *p, const float *sum,
	               float *c);
	/* As detail, with a light of its own for each of the W cells: LX,
	 * LY, LZ[0 .. W-1] (for --principal; need not be unit vectors). */
	void (*detail_lit)(const struct field *ni, const struct field *ni1,
	                   int i, size_t off, int w, const struct shade_params *p,
	                   const float *lx, const float *ly, const float *lz,
	                   float *sum);
	/* The base coat k_b (n_b . l) of row Y into OUT[0 .. W-1] (the
	 * term finish adds to SUM; for --layers). */
	void (*base)(const struct field *nb, size_t off, int w,
	             const struct shade_params *p, float *out);
};

extern const struct shade_method shade_lambert, shade_cosine, shade_toon,
	shade_exaggerated, shade_multidirectional, shade_combined, shade_igor,
	shade_curvature, shade_svf, shade_openness, shade_openness_negative,
	shade_slope, shade_texture;
extern const struct shade_method *const shade_methods[];

const struct shade_method *shade_find(const char *name);

/* Whether M is an analytic method (method.md 10), and whether it needs the
 * horizon search. */
static inline bool shade_analytic(const struct shade_method *m)
{
	return m->measure != SHADE_TONE;
}
static inline bool shade_horizon(const struct shade_method *m)
{
	return m->measure == SHADE_SVF || m->measure == SHADE_OPENNESS ||
	       m->measure == SHADE_OPENNESS_NEGATIVE;
}

/* The names of the methods, ", "-separated, "or" before the last, into
 * BUF (for messages). */
const char *shade_names(char *buf, size_t size);

/* The slope in degrees of the W cells of a row, from its padded rows UP,
 * MID, DOWN (normals.h: cell c at index c + 1; NaN = nodata), as gdaldem
 * slope -compute_edges computes it: the window's sums in float in
 * gdaldem's order, then in double
 *     x = sum_x / ewres,  y = sum_y / nsres,
 *     slope = degrees(atan(zfactor sqrt(x^2 + y^2) / (8 scale)))
 * (Horn; Zevenbergen-Thorne: the differences of the edge neighbours and
 * 2 scale), rounded to float.  TOP, BOTTOM, LEFT, RIGHT: the row is the
 * raster's first or last, its first cell the raster's first column, its
 * last the raster's last (gdaldem's corner rule); a nodata neighbour
 * takes the centre's value; NaN at nodata. */
/* The arctangent shade_slope_row() computes with, for x >= 0: within
 * 2.2e-16 (relative) of glibc's atan; shade_slope_row() calls atan()
 * itself where that could change the float. */
double shade_slope_atan(double x);

void shade_slope_row(const float *up, const float *mid, const float *down,
                     int w, bool top, bool bottom, bool left, bool right,
                     const struct shade_slope_params *p, float *out);

/* The c whose Byte encoding (output_byte) is gdaldem's Byte for its
 * hillshade value V (1 + 254 c for its hillshades, 255 s for -igor):
 * gdaldem casts V to float and GDAL rounds that to Byte as
 * (int)(V + 0.5f).  c is (V - 1) / 254 clamped to [0, 1], as a float,
 * moved by a float step or two where that float would round to the other
 * Byte (V within about 1e-5 of a half level).  V < 1.5 gives Byte 1
 * (gdaldem's -igor gives 0, its nodata, for V < 0.5). */
double shade_gdaldem_c(double v);

/* The Byte shade_gdaldem_c() aims at: gdaldem's for V given as the float
 * VF (a number), at least 1. */
static inline int shade_gdaldem_byte(float vf)
{
	return vf < 1.5f ? 1 : vf >= 254.5f ? 255 : (int)(vf + 0.5f);
}

/* l = (sin az cos alt, cos az cos alt, sin alt), angles in degrees. */
void shade_light(double az, double alt, double l[3]);

/* n0 . l for slopes (zx, zy). */
static inline double shade_n0_dot_l(double zx, double zy, const double l[3])
{
	return (l[2] - zx * l[0] - zy * l[1]) / sqrt(1.0 + zx * zx + zy * zy);
}

static inline double shade_clamp(double v, double lo, double hi)
{
	return v < lo ? lo : v > hi ? hi : v;
}

#endif
