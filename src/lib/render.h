/* render.h - the pipeline: heights of a region, slopes, smoothed scales,
 * shading, delivered row by row, in order, to a sink.  A render is cut
 * into tiles whose regions carry a halo of context, so memory depends on
 * the tile size, not on the raster; a window of a raster renders exactly
 * the pixels the whole render has there. */
#ifndef RENDER_H
#define RENDER_H

#include <stdbool.h>
#include <gdal.h>

#include "attention.h"
#include "blend.h"
#include "horizon.h"
#include "shade.h"
#include "stretch.h"
#include "smooth.h"
#include "texture.h"
#include "tiles.h"

/* Fills the W x H rectangle at (X0, Y0) of the raster with heights, NaN
 * for nodata (the rectangle lies inside the raster), rows STRIDE floats
 * apart.  0 or -1 (with error_set()). */
typedef int (*render_reader)(void *data, int x0, int y0, int w, int h,
                             float *z, size_t stride);

/* Receives row Y (0 = the window's first) of the window, NaN for nodata:
 * plane K of the row (render_planes()) at C + K * PLANE; returns 0, or -1
 * to stop (with error_set()). */
typedef int (*render_sink)(void *data, int y, const float *c, size_t plane);

/* Receives the W x H block at (X, Y) of the window (rows STRIDE floats
 * apart, plane K at C + K * PLANE), tile by tile: left to right within a
 * band of tiles, bands top to bottom.  0 or -1.  With a flush, the sink
 * only takes the block in (C may be reused on return), and the flush,
 * called before the next block, writes it: possibly on another thread,
 * while the render goes on (one call at a time, in order). */
typedef int (*render_block_sink)(void *data, int x, int y, int w, int h,
                                 const float *c, size_t stride, size_t plane);
typedef int (*render_block_flush)(void *data);

/* A layer of the stack (method.md 11): METHOD's tone (its stretch for an
 * analytic method), lit by SHADE for a shading, over the result below
 * it by MODE at OPACITY. */
struct render_layer {
	const struct shade_method *method;   /* not a multiscale one */
	struct shade_params shade;
	struct stretch stretch;
	enum blend_mode mode;
	double opacity;
};

#define RENDER_MAX_LAYERS 16

struct render_job {
	int w, h;                  /* the raster */
	const double *dx, *dy;     /* ground spacing per raster row */
	double zfactor;
	/* The finest slopes by Zevenbergen and Thorne (gdaldem -alg
	 * ZevenbergenThorne) instead of Horn (normals.h). */
	bool zt;
	const struct shade_method *method;
	const struct smooth_method *smooth;
	struct shade_params shade;
	double sigma1;
	/* The smoothing's ground (smooth.h, method.md 3b): sigma1 is in
	 * pixels of the reference spacing; NULL: square pixels. */
	const struct ground *ground;
	/* What is delivered for each pixel, in planes, in this order: c lit by
	 * SHADE; c' lit by SHADE2 when LIGHTS is 2 (same normals, another
	 * light); the heights when HEIGHTS; then with LAYERS (multiscale
	 * methods) each light's terms of eq. 5, k_b (n_b . l) then k_i c_i for
	 * i = 0 .. b-1, whose sum gives c before its clamp. */
	int lights;                /* 1 (or 0) or 2 */
	struct shade_params shade2;
	bool heights, layers;
	/* The analytic methods (method.md 10): the bottom's stretch, the
	 * horizon search's parameters (R in pixels of REF, the reference
	 * spacing, the finer direction of the raster's centre row) and the
	 * slope's (SLOPE's ewres and nsres 0: each row's dx, dy).  QUANTITY:
	 * plane 0 is the bottom's quantity itself, not its tone (Float32
	 * output of an analytic method alone). */
	struct stretch stretch;
	struct horizon_params horizon;
	double ref;
	struct shade_slope_params slope;
	bool quantity;
	/* The stack over the bottom's tone, bottom to top (method.md 11),
	 * and with LAYER_TONES each layer's tone as a plane of its own (the
	 * bottom's first). */
	const struct render_layer *layer;
	int nlayers;
	bool layer_tones;
	/* Aerial perspective (method.md 12): strength 0..1 (0: off) and the
	 * whole raster's valid heights ZMIN..ZMAX (as read, before -z). */
	double aerial, zmin, zmax;
	/* Principal-direction light adjustment (principal.h): the strength S
	 * (s = S sigma_i^2, sigma_i in ground units); 0 for none. */
	double principal;
	/* Attention (attention.h): NULL for none; its band radii are set per
	 * render from the scales. */
	const struct attention *attention;
	/* Heights: the whole raster in memory (Z, row-major, NaN = nodata),
	 * or READ when Z is NULL. */
	const float *z;
	render_reader read;
	void *read_data;
	/* READ computes its heights on the threads itself (zoomdem.h): each
	 * tile's are then read on the calling thread before it renders, not
	 * beside the render (prefetch.h), whose loops would wait on its long
	 * pieces. */
	bool read_parallel;
	/* Whether any cell may be nodata: then the weight channel is carried
	 * everywhere, so that every tile computes alike.  Ignored with Z, which
	 * is scanned. */
	bool holes;
	/* The window to render (the whole raster when ww == 0). */
	int wx0, wy0, ww, wh;
	double mem_limit;          /* bytes for tiles; 0: one tile */
	/* Tiles go to BLOCK_SINK when set (then the row sink of render_run is
	 * not used), which keeps BAND_BYTES per pixel of a band of tiles (the
	 * output's own row buffer) and TILE_BYTES per pixel of a tile; else
	 * render_run gathers float rows.  Tiles are cut on multiples of
	 * ALIGN_W x ALIGN_H pixels of the window where that fits (the
	 * output's blocks; 0: anywhere). */
	/* When set, receives the largest |zx| or |zy| of the cells the
	 * multiscale methods smoothed (a measure of spikes and undeclared
	 * nodata values). */
	double *steepest;
	/* When above 0: a tile with a slope steeper than this ends the render
	 * (render_run() gives 1). */
	double steep_limit;
	render_block_sink block_sink;
	render_block_flush block_flush;   /* or NULL: the sink writes */
	double band_bytes, tile_bytes;
	int align_w, align_h;
	/* A global method (texture shading, texture_run.h): its detail,
	 * enhancement, spacing (dx, dy 0: the middle rows' of DX, DY), tone
	 * (else plane 0 is t) and row gains; the render sets zscale (the z
	 * factor), zmin and zmax (the whole raster's). */
	struct texture_params texture;
};

/* Whether smoothed scale I (1 .. b) is needed: some term that uses n_I
 * has a weight (k_{I-1} or k_I not 0); the others are not computed. */
bool render_scale_needed(const struct shade_params *p, int i);

/* Whether the finest field's storage holds n_2, n_3 .. once band 0 is
 * shaded (smooth.h, frees_base): every scale computed, in order, and a
 * smoothing that reads the finest field no more.  The same pixels
 * either way, in about 2/3 of the fields' memory. */
bool render_reuses_base(const struct render_job *job);

/* The first of the scales FIRST .. b that are coarse (smooth.h): kept
 * at a coarser level and shaded row by row, never as full-resolution
 * fields; b + 1 when there are none (the smoothing has none, a scale is
 * skipped, or --principal, which needs the neighbours of n_{i+1}). */
int render_first_coarse(const struct render_job *job);

/* The number of planes delivered per pixel. */
int render_planes(const struct render_job *job);

/* Whether the render's tones pass through the stack (render_stack.c):
 * an analytic method, layers or aerial perspective. */
bool render_stacked(const struct render_job *job);

/* The tone of level ground of method M lit by P (stretched by S for an
 * analytic method): what aerial perspective fades toward. */
double render_flat_tone(const struct shade_method *m,
                        const struct shade_params *p, const struct stretch *s);

/* The reach of the job's horizon search, pixels (0 without one), and
 * how many planes a pixel carries for the stack's layers. */
int render_horizon_halo(const struct render_job *job);

/* The tiling a job will use (for --explain and the tests). */
void render_plan(const struct render_job *job, struct tiles *t);

/* 0, -1 (with error_set()), or 1: stopped at a slope past steep_limit. */
int render_run(const struct render_job *job, render_sink sink, void *data,
               GDALProgressFunc progress, void *progress_data);

#endif
