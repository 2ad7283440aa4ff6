/* output.h - writing the shaded raster through GDAL (the only output
 * I/O).  The raster is written beside OUTPUT under a temporary name and
 * renamed onto it by output_commit(), so a failed run leaves no partial
 * file and an existing OUTPUT untouched.  Formats GDAL writes only by
 * CreateCopy (COG, PNG ..) and OUTPUT "-", standard output (GeoTIFF with
 * STREAMABLE_OUTPUT=YES), are first written to a tiled GeoTIFF on disk,
 * the stage, then copied: memory never holds the whole raster. */
#ifndef OUTPUT_H
#define OUTPUT_H

#include <stdbool.h>
#include <gdal.h>

#include "stretch.h"

/* What a band holds, which decides its encoding (method.md section 6):
 * values in [0, 1], NaN at nodata. */
enum output_kind {
	OUTPUT_SHADE,    /* grey shading: Byte 1 + round(254 v), 0 = nodata;
	                  * UInt16 1 + round(65534 v); Float32 v, NaN */
	OUTPUT_SHADE_RVT, /* as OUTPUT_SHADE but Byte in RVT's 8-bit encoding:
	                  * max(1, trunc(255.9999 v)), 0 = nodata */
	OUTPUT_COLOUR,   /* a colour component: round(255 v), round(65535 v),
	                  * v; at nodata FILL (integer types) or NaN (Float32) */
	OUTPUT_ALPHA,    /* 0 or 1: 0 / 255 / 65535, 0 / 1 */
	OUTPUT_RAW,      /* any float (layers): Float32 only, as it is */
};

struct output_band {
	enum output_kind kind;
	const char *name;          /* EXR channel name, GDAL band description */
	GDALColorInterp interp;
	float fill;
};

struct output_spec {
	const char *path;
	const char *format;        /* GDAL driver short name, or "EXR" */
	GDALDataType type;         /* Byte, UInt16 or Float32 */
	char **options;            /* creation options (not owned) */
	int width, height;
	int nbands;
	const struct output_band *bands;
	const double *gt;          /* NULL: none */
	const char *wkt;           /* "" or NULL: none */
	bool src_has_nodata;       /* Float32 keeps the input's nodata value */
	double src_nodata;
	/* Metadata items NAME=VALUE (GDAL metadata, EXR string attributes
	 * "exshade:NAME"); NULL-terminated, not owned. */
	char **metadata;
	/* GDAL's block cache for a conversion (CreateCopy) after the render,
	 * bytes; 0: unchanged. */
	double copy_cache;
};

/* Whether FORMAT is OpenEXR (written with OpenEXR's C core, not GDAL). */
bool output_is_exr(const char *format);

struct output;

/* Check FORMAT names a raster driver that can write; NULL otherwise. */
GDALDriverH output_driver(const char *format);

struct output *output_open(const struct output_spec *spec);
/* Row Y: band K's values at C + K * PLANE. */
int output_write_row(struct output *o, int y, const float *c, size_t plane);
/* A W x H block at (X, Y), rows STRIDE apart, band K at C + K * PLANE,
 * in two steps: the block encoded (C may be reused on return), then,
 * with output_flush(), written.  A tiled output (output_blocks()) takes
 * blocks as they come; else the blocks of one band of rows (same Y and
 * H) are kept, encoded, until the band is whole, and the flush after the
 * last writes it as whole rows, in order (a flush before is 0).  A block
 * put must be flushed before the next is put; a failed flush keeps its
 * block, so that it may be tried again.  output_flush() with nothing put
 * is 0. */
int output_put_block(struct output *o, int x, int y, int w, int h,
                     const float *c, size_t stride, size_t plane);
int output_flush(struct output *o);
/* The output's blocks (BW x BH pixels) when it is tiled and takes
 * blocks directly, or 0 x 0 when it needs bands of whole rows.  Render
 * tiles cut on block edges complete whole blocks, which GDAL writes once. */
void output_blocks(const struct output *o, int *bw, int *bh);
/* The same, foreseen before the output exists (for --explain and the
 * plan), for FORMAT with creation OPTIONS; TO_STDOUT for OUTPUT "-". */
void output_layout(const char *format, char **options, bool to_stdout,
                   int *bw, int *bh);
/* Bytes per pixel of one band (the output data type's size). */
int output_type_bytes(GDALDataType type);
int output_commit(struct output *o);      /* frees O */
/* The temporary file O writes (NULL for standard output), for a signal
 * handler to remove. */
const char *output_temp_path(const struct output *o);
/* The stage (output.c), or NULL, for the same handler. */
const char *output_stage_path(const struct output *o);
void output_abort(struct output *o);      /* frees O, removes the file */
/* The temporary name beside PATH that outputs are written under before
 * the rename (malloc'd; NULL when out of memory): for other files that
 * follow the same rule (the --tune page). */
char *output_temp_name(const char *path);

/* The encodings of method.md section 6. */
static inline unsigned char output_byte(float c)
{
	return c != c ? 0 : (unsigned char)(1 + (int)(254.0f * c + 0.5f));
}
/* RVT's 8-bit encoding (stretch_byte_rvt()), 0 for nodata, and 1 for
 * the valid tones RVT gives 0 (below 1/256), which would read as nodata. */
static inline unsigned char output_byte_rvt(float c)
{
	unsigned char b = stretch_byte_rvt(c);
	return c != c ? 0 : b < 1 ? 1 : b;
}
static inline unsigned short output_uint16(float c)
{
	return c != c ? 0 : (unsigned short)(1 + (int)(65534.0 * c + 0.5));
}

#endif
