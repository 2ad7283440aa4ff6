/* texture.h - texture shading (method.md section 9, Leland Brown's
 * texture 1.3): the fractional Laplacian of the heights, and its tone.
 *
 * With alpha the detail, heights z in metres on an R x C grid of spacing
 * dx, dy:
 *
 *   zn = z (2 / (zmax - zmin))^(1 - alpha) 2^(-alpha)
 *   t  = DCT-III(T) / (4 R C),  T = DCT-II(zn) (2 pi)^alpha
 *                                   (Sx(kc) + Sy(kr))^(alpha / 2),
 *        T[0][0] = 0
 *   Sx(k) = w(nu) (nu / dx)^2 + w(1 - nu) ((1 - nu) / dx)^2, nu = k / 2C
 *   w(nu) = ((1 + cos pi nu) / 2)^2 (cos pi nu + 2) / (2 cos^2 pi nu + 1)
 *   c  = 1/2 + 1/2 tanh(t 2^(E/2 - 1))
 *
 * (DCT-II and DCT-III unnormalised, FFTW's REDFT10 and REDFT01: a pair
 * is 2n times the identity on each axis.)  The global transform
 * computes it as Brown's texture does, float between the passes and
 * double within them (texture_transform.c), so that its floats are his
 * to some 1e-7 where the float rounding itself is 1e-4; the tiles take
 * zmid = (zmin + zmax) / 2 off first (T[0][0] = 0 makes t blind to a
 * constant), which makes their own rounding smaller.  The holes are
 * filled first (texture_fill.h) and are NaN in the output.
 *
 * Two ways to render:
 *   - texture_render(): the exact global transform of a whole grid in
 *     memory, in place (texture_render_bytes() more bytes);
 *   - tiles (texture_tiling, texture_low, texture_tile()): for a raster
 *     that does not fit, its low frequencies computed once from its rows
 *     read in strips, then tile by tile the rest over the tile and a
 *     halo; within 1 Byte level of the global transform (see
 *     texture_tiles.c for the derivation and the measured error).
 * texture_plan() chooses by a memory limit.
 *
 * Threads: the loops are OpenMP loops over rows and blocks of columns,
 * each row and column block transformed alike whatever thread takes it:
 * the output is the same on any number of threads. */
#ifndef TEXTURE_H
#define TEXTURE_H

#include <stddef.h>

#include "texture_fill.h"

struct texture_params {
	double alpha;        /* --detail, 2/3 by default */
	double enhance;      /* --enhance E, 2 by default */
	double dx, dy;       /* ground spacing in metres, the whole raster's */
	double zscale;       /* metres per unit of z (units and -z): not 0 */
	double zmin, zmax;   /* the whole raster's valid z (units of z) */
	int tone;            /* deliver c instead of t */
	/* Per raster row, a factor on t before the tone, or NULL for none
	 * (a Mercator raster's scale, texture_run.h). */
	const float *row_gain;
};

/* w(nu) of the formula (Brown's bicubic spline approximation). */
double texture_spline(double nu);
/* S(k) of an axis of N cells of spacing D, as Sx above. */
double texture_axis(int k, int n, double d);
/* zn = gain z: zscale (2 / (|zscale| (zmax - zmin)))^(1 - alpha)
 * 2^(-alpha), zmax - zmin in float as Brown takes it; 0 for a raster
 * without relief (t is then 0). */
double texture_gain(const struct texture_params *p);
/* c of t. */
float texture_tone(float t, double enhance);

/* t (or c, with P->tone) of the W x H grid Z (rows STRIDE floats apart,
 * NaN for nodata), in place; NaN at the holes; t rounded as Brown's
 * texture rounds it.  0, or -1 with error_set(). */
int texture_render(float *z, int w, int h, size_t stride,
                   const struct texture_params *p);
/* The bytes texture_render() allocates besides the grid, at most, on
 * THREADS threads; HOLES: whether the grid may have NaN. */
size_t texture_render_bytes(int w, int h, int holes, int threads);

/* Tiles: the raster cut into TILE x TILE tiles from its corner (the last
 * ones smaller), tile (tx, ty) at (tx TILE, ty TILE).  The tile grid is
 * the raster's, not the window's, so a pixel always comes from the same
 * tile and has the same value in any window of the raster. */
struct texture_tiling {
	int w, h;            /* the raster */
	int tile;            /* tile side */
	int halo;            /* each tile is transformed with HALO pixels
	                        around it (within the raster) */
	int margin;          /* and its holes filled from MARGIN more */
	int kr, kc;          /* the low frequencies: DCT coefficients
	                        kr < KR, kc < KC of the whole raster */
	int nr, nc;          /* their fields on an NR x NC grid */
	int holes;           /* the raster may have NaN */
	int tx, ty;          /* tiles across and down */
};

/* *T for tiles of side TILE with a halo HALO; the low frequencies follow
 * from the halo: every wavelength longer than HALO pixels, tapering to
 * none at HALO / 2.  HOLES: whether the raster may have NaN (without,
 * a NaN read is an error).  0, or -1 with error_set() for sizes that
 * cannot be tiled so. */
int texture_tiling_init(struct texture_tiling *t, int w, int h, int tile,
                        int halo, int holes);
/* The most bytes a render by T holds at once on THREADS threads: the low
 * frequencies and the coarse fill, and either the low pass's strip or
 * one tile's work: the heights of its READ rectangle (the caller's
 * buffer), their fill, the transform's buffers and TILE x TILE floats of
 * output (the caller's).  For one tile in flight at a time. */
size_t texture_tiling_bytes(const struct texture_tiling *t, int threads);
/* 0: the exact transform of the whole raster (texture_render()) fits in
 * MEM_LIMIT bytes (0: no limit) with the W x H floats of the grid;
 * 1: it does not, and *T is the tiling with the largest tiles that fit,
 * counting BAND_BYTES per pixel of a band of tiles (TILE rows of the
 * raster's width) and TILE_BYTES per pixel of a tile that the caller
 * holds for its output, 0 for none; -1 (with error_set()): not even the
 * smallest tiling fits, and *T is that tiling (tiles of 256). */
int texture_plan(int w, int h, int holes, int threads, double mem_limit,
                 double band_bytes, double tile_bytes,
                 struct texture_tiling *t);
/* Its second half: 1 and the tiling with the largest tiles that fit (any
 * with MEM_LIMIT 0: the largest), or -1 as texture_plan(). */
int texture_plan_tiles(int w, int h, int holes, int threads,
                       double mem_limit, double band_bytes,
                       double tile_bytes, struct texture_tiling *t);

/* The whole raster's share of a tiled render: its low frequencies (and
 * the coarse levels of its fill), from its rows read through READ in
 * strips (two passes when it has holes).  NULL with error_set(). */
struct texture_low;
struct texture_low *texture_low_new(const struct texture_tiling *t,
                                    const struct texture_params *p,
                                    texture_reader read, void *data);
void texture_low_free(struct texture_low *lo);

/* The rectangles (x0, y0, w, h) of tile (TX, TY): TILE, its pixels;
 * READ, the heights texture_tile() needs (the tile, its halo and fill
 * margin, within the raster). */
void texture_tile_rects(const struct texture_tiling *t, int tx, int ty,
                        int tile[4], int read[4]);
/* t (or c) of tile (TX, TY) into OUT (rows OSTRIDE floats apart), from
 * the heights of its READ rectangle in Z (rows ZSTRIDE apart, NaN for
 * nodata; Z is overwritten).  May run on several threads at once, each
 * on its own tile.  0, or -1 with error_set(). */
int texture_tile(const struct texture_low *lo, int tx, int ty, float *z,
                 size_t zstride, float *out, size_t ostride);

#endif
