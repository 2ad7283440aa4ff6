/* exr.h - a self-contained OpenEXR writer on OpenEXR's C core API
 * (<openexr.h>, no C++): scanline, FLOAT channels, written band by band.
 *
 * The file has one part, every channel FLOAT with sampling 1, data and
 * display window (0,0)-(width-1,height-1), line order INCREASING_Y.
 * Georeferencing follows GDAL's EXR driver (frmts/exr/exrdataset.cpp), so
 * GDAL reads it back: a string attribute "gdal:crsWkt" and an m33d
 * attribute "gdal:geoTransform" holding, row by row,
 *     gt[1] gt[2] gt[0] / gt[4] gt[5] gt[3] / 0 0 1.
 *
 * EXR stores channels sorted by name; the channel order in this API is
 * the caller's (planes[k] is names[k]) and is mapped to the file's.
 *
 * Compressions: pxr24 is lossy for FLOAT (rounded to 24 bits, a 15-bit
 * significand; NaN stays NaN); b44/b44a only compress HALF channels, so
 * they store these FLOAT ones losslessly (and uncompressed); none, rle,
 * zips, zip and piz are lossless.  dwaa/dwab have no encoder in the C
 * core of OpenEXR 3.1 (Debian 12): exr_writer_open refuses them there,
 * before creating the file, with the core's reason.  (Where a core has
 * them, DWA quantises the channels it takes for colour or luminance,
 * R, G, B, Y ..., and is lossless for other names.)
 *
 * Errors follow exshade.h: -1 or NULL and one error_set() message that
 * starts with the path.  The C core never prints (its messages are
 * captured). */
#ifndef EXR_H
#define EXR_H

#include <stddef.h>

struct exr_spec {
	const char *path;          /* file to create (the caller passes a
	                              temporary name and renames it later) */
	int width, height;
	int nchannels;             /* 1..64 */
	const char *const *names;  /* channel names, e.g. "Y", or "R", "G",
	                              "B", "A", "base", "detail0" ... */
	const double *gt;          /* 6 GDAL geotransform coefficients, or
	                              NULL */
	const char *wkt;           /* CRS as WKT, or NULL / "" */
	const char *compression;   /* NULL = "zip"; else one of none, rle,
	                              zips, zip, piz, pxr24, b44, b44a, dwaa,
	                              dwab (case-insensitive) */
	/* free-form string attributes to add: pairs name, value */
	const char *const *attr_names;
	const char *const *attr_values;
	int nattrs;
};

struct exr_writer;

/* Creates the file (truncating it) and writes the header. */
struct exr_writer *exr_writer_open(const struct exr_spec *s);

/* Rows Y .. Y+H-1; rows must come in increasing order, contiguous from
 * 0.  Channel k of row r (0 <= r < H) is the W floats at
 * planes[k] + r * stride (STRIDE in floats, >= width when H > 1).  NaN
 * values are written as they are.  Rows are buffered until a whole chunk
 * (exr_get_scanlines_per_chunk: 1 for none/rle/zips, 16 zip/pxr24, 32
 * piz/b44/b44a/dwaa, 256 dwab) is there, then encoded and written. */
int exr_writer_rows(struct exr_writer *w, int y, int h,
                    const float *const *planes, size_t stride);

/* Writes the last (short) chunk and finishes the file.  Fails if not
 * every row was given or on an I/O error (disk full ...).  Frees W in
 * every case; after a failure the file is left for the caller to
 * delete. */
int exr_writer_close(struct exr_writer *w);

/* Frees W (NULL is fine); leaves the file for the caller to delete. */
void exr_writer_abort(struct exr_writer *w);

#endif
