/* output.c - writing the shaded raster through GDAL. */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include <cpl_conv.h>
#include <cpl_error.h>
#include <cpl_string.h>
#include <cpl_vsi.h>
#ifdef _OPENMP
#include <omp.h>
#endif

#include "exr.h"
#include "exshade.h"
#include "output.h"

/* The stage's tiles (256 x 256, GeoTIFF's default). */
#define STAGE_BLOCK 256

struct output {
	struct output_spec spec;
	GDALDriverH driver;    /* NULL for EXR */
	GDALDatasetH ds;       /* the temporary file, or the stage */
	struct exr_writer *exr;
	bool via_copy;         /* driver has CreateCopy only (COG, PNG ...),
	                        * or OUTPUT is standard output */
	bool to_stdout;        /* OUTPUT "-": streamed to standard output */
	char *tmp;             /* temporary name beside the output */
	char *stage;           /* via_copy: the tiled GeoTIFF written first */
	bool direct;           /* DS is tiled: blocks go straight to it */
	int block_w, block_h;  /* its blocks, when direct */
	unsigned char *tile;   /* direct: one block of the render, encoded */
	size_t tile_cap;
	double nodata;         /* of the float bands */
	int tb;                /* bytes per sample */
	unsigned char *band;   /* encoded rows of the band of rows being
	                        * filled, band-sequential */
	size_t band_cap;
	int band_y, band_h;
	long band_filled;      /* pixels of the band received */
	/* What output_put_block() encoded and output_flush() writes: a
	 * block from TILE at (X, Y), W x H (direct), or the whole band of
	 * rows from BAND at row Y, H high. */
	enum { PUT_NONE, PUT_TILE, PUT_ROWS } put;
	int put_x, put_y, put_w, put_h;
};

bool output_is_exr(const char *format)
{
	return EQUAL(format, "EXR");
}

static const char *gdal_reason(const char *fallback)
{
	const char *m = CPLGetLastErrorMsg();
	return (m && *m) ? m : fallback;
}

GDALDriverH output_driver(const char *format)
{
	if (output_is_exr(format)) {
		error_set("internal: EXR is not a GDAL driver here");
		return NULL;
	}
	GDALDriverH d = GDALGetDriverByName(format);
	if (!d || !GDALGetMetadataItem(d, GDAL_DCAP_RASTER, NULL)) {
		error_set("-of %s: no such GDAL raster format (gdalinfo --formats "
		          "lists them)", format);
		return NULL;
	}
	if (!GDALGetMetadataItem(d, GDAL_DCAP_CREATE, NULL) &&
	    !GDALGetMetadataItem(d, GDAL_DCAP_CREATECOPY, NULL)) {
		error_set("-of %s: GDAL can read this format but not write it",
		          format);
		return NULL;
	}
	return d;
}

/* "dir/.exshade-PID-name.ext": same folder (so rename is atomic), same
 * extension (so drivers that look at it behave). */
static char *temp_name(const char *path)
{
	const char *slash = strrchr(path, '/');
	size_t dirlen = slash ? (size_t)(slash - path + 1) : 0;
	size_t n = strlen(path) + 64;
	char *t = malloc(n);
	if (t)
		snprintf(t, n, "%.*s.exshade-%ld-%s", (int)dirlen, path,
		         (long)getpid(), path + dirlen);
	return t;
}

char *output_temp_name(const char *path)
{
	return temp_name(path);
}

/* The stage of a via_copy output: beside OUTPUT, or in the temporary
 * folder ($TMPDIR, else /tmp) for standard output. */
static char *stage_name(const struct output *o)
{
	char *t;
	if (o->to_stdout) {
		const char *dir = getenv("TMPDIR");
		dir = dir && *dir ? dir : "/tmp";
		size_t n = strlen(dir) + 64;
		if ((t = malloc(n)))
			snprintf(t, n, "%s/.exshade-%ld-stdout.tif", dir, (long)getpid());
	} else {
		size_t n = strlen(o->tmp) + 16;
		if ((t = malloc(n)))
			snprintf(t, n, "%s.stage.tif", o->tmp);
	}
	return t;
}

static int setup_bands(struct output *o)
{
	const struct output_spec *s = &o->spec;
	if (s->gt && GDALSetGeoTransform(o->ds, (double *)s->gt) != CE_None)
		return -1;
	if (s->wkt && *s->wkt && GDALSetProjection(o->ds, s->wkt) != CE_None)
		return -1;
	for (int i = 0; s->metadata && s->metadata[i]; i++) {
		char *key = NULL;
		const char *v = CPLParseNameValue(s->metadata[i], &key);
		if (key && v)
			GDALSetMetadataItem(o->ds, key, v, NULL);
		CPLFree(key);
	}
	for (int k = 0; k < s->nbands; k++) {
		const struct output_band *b = &s->bands[k];
		GDALRasterBandH band = GDALGetRasterBand(o->ds, k + 1);
		/* Formats without these (PNG's grey, nodata) are not fatal. */
		CPLPushErrorHandler(CPLQuietErrorHandler);
		GDALSetRasterColorInterpretation(band, b->interp);
		if (b->kind == OUTPUT_RAW && b->name)
			GDALSetDescription(band, b->name);
		if (s->type == GDT_Float32 && b->kind != OUTPUT_ALPHA)
			GDALSetRasterNoDataValue(band, o->nodata);
		else if (b->kind == OUTPUT_SHADE || b->kind == OUTPUT_SHADE_RVT)
			GDALSetRasterNoDataValue(band, 0);
		CPLPopErrorHandler();
		CPLErrorReset();
	}
	return 0;
}

/* Creation options with what a colour image needs in GeoTIFF, unless the
 * user said otherwise: RGB photometry, an alpha band marked as alpha. */
static char **colour_options(const struct output *o, const char *drv,
                             char **opts)
{
	const struct output_spec *s = &o->spec;
	int colour = 0, alpha = 0;
	for (int k = 0; k < s->nbands; k++) {
		colour += s->bands[k].kind == OUTPUT_COLOUR;
		alpha += s->bands[k].kind == OUTPUT_ALPHA;
	}
	if (EQUAL(drv, "GTiff") && colour == 3 &&
	    !CSLFetchNameValue(opts, "PHOTOMETRIC"))
		opts = CSLSetNameValue(opts, "PHOTOMETRIC", "RGB");
	if (EQUAL(drv, "GTiff") && alpha && !CSLFetchNameValue(opts, "ALPHA"))
		opts = CSLSetNameValue(opts, "ALPHA", "YES");
	return opts;
}

/* GeoTIFF is written tiled (256 x 256) unless the user chose a layout,
 * so that each tile of the render completes whole blocks and no band of
 * rows as wide as the raster is held. */
/* NUM_THREADS for a driver that takes it (GTiff, COG): compression on
 * as many threads as the render, unless -co gives it.  Lossless codecs
 * on threads encode each block as one thread would: the same values. */
static char **threads_option(GDALDriverH drv, char **opts)
{
	const char *list = GDALGetMetadataItem(drv, GDAL_DMD_CREATIONOPTIONLIST,
	                                       NULL);
	if (!list || !strstr(list, "NUM_THREADS") ||
	    CSLFetchNameValue(opts, "NUM_THREADS"))
		return opts;
	int threads = 1;
#ifdef _OPENMP
	threads = omp_get_max_threads();
#endif
	return threads > 1 ? CSLSetNameValue(opts, "NUM_THREADS",
	                                     CPLSPrintf("%d", threads))
	                   : opts;
}

static char **creation_options(const struct output *o)
{
	char **opts = CSLDuplicate(o->spec.options);
	const char *drv = GDALGetDriverShortName(o->driver);
	int bw, bh;
	output_layout(o->spec.format, o->spec.options, o->to_stdout, &bw, &bh);
	if (EQUAL(drv, "GTiff") && bw > 0 && !CSLFetchNameValue(opts, "TILED"))
		opts = CSLSetNameValue(opts, "TILED", "YES");
	return colour_options(o, drv, threads_option(o->driver, opts));
}

void output_layout(const char *format, char **options, bool to_stdout,
                   int *bw, int *bh)
{
	*bw = *bh = 0;
	if (output_is_exr(format))
		return;
	GDALDriverH d = GDALGetDriverByName(format);
	if (!d)
		return;
	const char *drv = GDALGetDriverShortName(d);
	if (to_stdout || !GDALGetMetadataItem(d, GDAL_DCAP_CREATE, NULL)) {
		*bw = *bh = STAGE_BLOCK;   /* the stage */
		return;
	}
	if (!EQUAL(drv, "GTiff"))
		return;
	const char *tiled = CSLFetchNameValue(options, "TILED");
	if (tiled ? !CPLTestBool(tiled) : CSLFetchNameValue(options, "BLOCKYSIZE") != NULL)
		return;
	*bw = atoi(CSLFetchNameValueDef(options, "BLOCKXSIZE", "256"));
	*bh = atoi(CSLFetchNameValueDef(options, "BLOCKYSIZE", "256"));
}

/* GDAL's block cache for a streamed GeoTIFF (standard output), bytes:
 * at least four swaths of the stage's tile rows and 8 MiB.  With less,
 * GDAL's copy writes a strip only partly, lets the cache drop it, and then
 * cannot read it back from a stream ("TIFFReadEncodedStrip: Read error";
 * measured with gdal_translate -co STREAMABLE_OUTPUT=YES from a tiled
 * GeoTIFF: 403 x 344 failed at a 3 MiB cache, 30000 x 600 at 8 MiB, and
 * this bound held on 6 sizes of 1 and 3 bands). */
static double stream_cache(const struct output *o)
{
	return 4.0 * STAGE_BLOCK * o->spec.width * o->spec.nbands *
	       GDALGetDataTypeSizeBytes(o->spec.type) + 8.0 * 1024 * 1024;
}

/* The stage: an uncompressed tiled GeoTIFF, which CreateCopy then turns
 * into OUTPUT's format; memory stays that of the tiles, whatever the
 * raster's size. */
static char **stage_options(const struct output *o)
{
	char **opts = NULL;
	opts = CSLSetNameValue(opts, "TILED", "YES");
	opts = CSLSetNameValue(opts, "BIGTIFF", "IF_SAFER");
	return colour_options(o, "GTiff", opts);
}

/* The EXR writer's messages name the file it writes, the temporary:
 * say OUTPUT instead. */
static void exr_name_output(const struct output *o)
{
	const char *m = error_message();
	size_t n = strlen(o->tmp);
	if (strncmp(m, o->tmp, n) != 0)
		return;
	char *copy = strdup(m + n);
	if (copy) {
		error_set("%s%s", o->spec.path, copy);
		free(copy);
	}
}

/* EXR: creation options are COMPRESS=NAME only. */
static int exr_open(struct output *o)
{
	const struct output_spec *s = &o->spec;
	const char *compression = NULL;
	for (int i = 0; s->options && s->options[i]; i++) {
		char *key = NULL;
		const char *v = CPLParseNameValue(s->options[i], &key);
		int ok = key && v && EQUAL(key, "COMPRESS");
		CPLFree(key);
		if (!ok) {
			error_set("-co %s: EXR output takes only COMPRESS=NAME",
			          s->options[i]);
			return -1;
		}
		compression = v;
	}
	static const char *const ok[] = { "none", "rle", "zips", "zip", "piz",
	                                  "pxr24", "b44", "b44a", NULL };
	bool known = !compression;
	for (int i = 0; ok[i] && !known; i++)
		known = EQUAL(compression, ok[i]);
	if (!known) {
		if (EQUAL(compression, "dwaa") || EQUAL(compression, "dwab"))
			error_set("-co COMPRESS=%s: OpenEXR's C core (3.1) has no DWA "
			          "encoder; use zip, piz or another", compression);
		else
			error_set("-co COMPRESS=%s: not an EXR compression (none, rle, "
			          "zips, zip, piz, pxr24, b44, b44a)", compression);
		return -1;
	}
	const char *names[64], *attr_names[32], *attr_values[32];
	char *keys[32] = { 0 };
	int nattrs = 0;
	if (s->nbands > 64) {
		error_set("EXR output: %d channels, at most 64", s->nbands);
		return -1;
	}
	for (int k = 0; k < s->nbands; k++)
		names[k] = s->bands[k].name;
	for (int i = 0; s->metadata && s->metadata[i] && nattrs < 32; i++) {
		char *key = NULL;
		const char *v = CPLParseNameValue(s->metadata[i], &key);
		if (key && v) {
			keys[nattrs] = CPLStrdup(CPLSPrintf("exshade:%s", key));
			attr_names[nattrs] = keys[nattrs];
			attr_values[nattrs++] = v;
		}
		CPLFree(key);
	}
	struct exr_spec es = {
		.path = o->tmp, .width = s->width, .height = s->height,
		.nchannels = s->nbands, .names = names, .gt = s->gt, .wkt = s->wkt,
		.compression = compression, .attr_names = attr_names,
		.attr_values = attr_values, .nattrs = nattrs,
	};
	o->exr = exr_writer_open(&es);
	for (int i = 0; i < nattrs; i++)
		CPLFree(keys[i]);
	if (!o->exr)
		exr_name_output(o);
	return o->exr ? 0 : -1;
}

/* Whether DRV lists TYPE among the data types it creates (a driver that
 * lists none is trusted). */
static bool type_supported(GDALDriverH drv, GDALDataType type)
{
	const char *types = GDALGetMetadataItem(drv, GDAL_DMD_CREATIONDATATYPES,
	                                        NULL);
	if (!types || !*types)
		return true;
	char **list = CSLTokenizeString(types);
	bool ok = CSLFindString(list, GDALGetDataTypeName(type)) >= 0;
	CSLDestroy(list);
	return ok;
}

struct output *output_open(const struct output_spec *spec)
{
	bool exr = output_is_exr(spec->format);
	GDALDriverH drv = exr ? NULL : output_driver(spec->format);
	if (!exr && !drv)
		return NULL;
	struct output *o = calloc(1, sizeof *o);
	if (!o) {
		error_set("out of memory");
		return NULL;
	}
	o->spec = *spec;
	o->driver = drv;
	o->to_stdout = strcmp(spec->path, "-") == 0;
	o->tb = exr ? 4 : output_type_bytes(spec->type);
	o->nodata = spec->src_has_nodata && spec->type == GDT_Float32 && !exr
	          ? spec->src_nodata : NAN;
	if (exr && o->to_stdout) {
		error_set("EXR cannot be written to standard output (its chunk "
		          "table is written last); name an OUTPUT file");
		goto fail;
	}
	if (!exr && !type_supported(drv, spec->type)) {
		error_set("-of %s cannot hold %s data (it writes %s); choose "
		          "another -ot or -of", spec->format,
		          GDALGetDataTypeName(spec->type),
		          GDALGetMetadataItem(drv, GDAL_DMD_CREATIONDATATYPES, NULL));
		goto fail;
	}
	o->via_copy = !exr && (o->to_stdout ||
	              !GDALGetMetadataItem(drv, GDAL_DCAP_CREATE, NULL));
	o->tmp = o->to_stdout ? strdup("/vsistdout/") : temp_name(spec->path);
	if (!o->tmp) {
		error_set("out of memory");
		goto fail;
	}
	if (exr) {
		if (exr_open(o) < 0)
			goto fail;
		return o;
	}
	CPLErrorReset();
	char **opts;
	if (o->via_copy) {
		if (!(o->stage = stage_name(o))) {
			error_set("out of memory");
			goto fail;
		}
		opts = stage_options(o);
		o->ds = GDALCreate(GDALGetDriverByName("GTiff"), o->stage,
		                   spec->width, spec->height, spec->nbands,
		                   spec->type, opts);
	} else {
		opts = creation_options(o);
		o->ds = GDALCreate(drv, o->tmp, spec->width, spec->height,
		                   spec->nbands, spec->type, opts);
	}
	int pw, ph;
	output_layout(spec->format, spec->options, o->to_stdout, &pw, &ph);
	o->direct = pw > 0;
	CSLDestroy(opts);
	if (!o->ds) {
		if (o->to_stdout)
			error_set("standard output: cannot create its stage in TMPDIR: "
			          "%s", gdal_reason("unknown error"));
		else
			error_set("%s: cannot create: %s", spec->path,
			          gdal_reason("unknown error"));
		goto fail;
	}
	if (o->direct)
		GDALGetBlockSize(GDALGetRasterBand(o->ds, 1), &o->block_w,
		                 &o->block_h);
	if (setup_bands(o) < 0) {
		error_set("%s: cannot write georeferencing: %s", spec->path,
		          gdal_reason("unknown error"));
		goto fail;
	}
	return o;
fail:
	output_abort(o);
	return NULL;
}

int output_type_bytes(GDALDataType type)
{
	return GDALGetDataTypeSizeBytes(type);
}

static inline float encode_float(const struct output_band *b, float v,
                                 float nodata)
{
	return b->kind == OUTPUT_ALPHA || v == v ? v : nodata;
}

/* N values of band B into the output's type at DST (method.md section
 * 6, and enum output_kind). */
static void encode(const struct output *o, const struct output_band *b,
                   const float *c, int n, void *dst)
{
	GDALDataType t = o->exr ? GDT_Float32 : o->spec.type;
	if (t == GDT_Float32) {
		float nodata = (float)o->nodata;
		for (int x = 0; x < n; x++)
			((float *)dst)[x] = encode_float(b, c[x], nodata);
		return;
	}
	/* The shading itself, the bulk of every render: a loop of its own,
	 * which vectorises (the same values as the general one below). */
	if (b->kind == OUTPUT_SHADE && t == GDT_Byte) {
		unsigned char *d = dst;
		for (int x = 0; x < n; x++)
			d[x] = output_byte(c[x]);
		return;
	}
	if (b->kind == OUTPUT_SHADE && t == GDT_UInt16) {
		unsigned short *d = dst;
		for (int x = 0; x < n; x++)
			d[x] = output_uint16(c[x]);
		return;
	}
	double full = t == GDT_Byte ? 255.0 : 65535.0;
	for (int x = 0; x < n; x++) {
		double v;
		switch (b->kind) {
		case OUTPUT_SHADE: /* the rounding gdaldem's Byte output has */
			v = t == GDT_Byte ? output_byte(c[x]) : output_uint16(c[x]);
			break;
		case OUTPUT_SHADE_RVT: /* RVT's, kept off nodata's 0 */
			v = t == GDT_Byte ? output_byte_rvt(c[x]) : output_uint16(c[x]);
			break;
		case OUTPUT_COLOUR:
			v = (int)(full * (c[x] != c[x] ? b->fill : c[x]) + 0.5);
			break;
		default: /* alpha, and raw (never integer: refused before) */
			v = (int)(full * (c[x] > 0 ? c[x] < 1 ? c[x] : 1 : 0) + 0.5);
			break;
		}
		if (t == GDT_Byte)
			((unsigned char *)dst)[x] = (unsigned char)v;
		else
			((unsigned short *)dst)[x] = (unsigned short)v;
	}
}

static int write_rows(struct output *o, int y, int h, void *data)
{
	int w = o->spec.width, nb = o->spec.nbands, tb = o->tb;
	size_t plane = (size_t)w * (size_t)h;
	if (o->exr) {
		const float *planes[64];
		for (int k = 0; k < nb; k++)
			planes[k] = (const float *)data + (size_t)k * plane;
		int rc = exr_writer_rows(o->exr, y, h, planes, (size_t)w);
		if (rc < 0)
			exr_name_output(o);
		return rc;
	}
	CPLErrorReset();
	if (GDALDatasetRasterIO(o->ds, GF_Write, 0, y, w, h, data, w, h,
	                        o->spec.type, nb, NULL, tb, (GSpacing)w * tb,
	                        (GSpacing)(plane * (size_t)tb)) != CE_None) {
		error_set("%s: write error: %s", o->spec.path,
		          gdal_reason("I/O error"));
		return -1;
	}
	return 0;
}

int output_write_row(struct output *o, int y, const float *c, size_t plane)
{
	if (output_put_block(o, 0, y, o->spec.width, 1, c, (size_t)o->spec.width,
	                     plane) < 0)
		return -1;
	return output_flush(o);
}

/* A tiled dataset takes any block as it comes: GDAL keeps its blocks
 * until they are written whole (render tiles are cut on block edges). */
static int put_direct(struct output *o, int x, int y, int w, int h,
                      const float *c, size_t stride, size_t plane)
{
	int tb = o->tb, nb = o->spec.nbands;
	size_t tplane = (size_t)w * (size_t)h * (size_t)tb;
	if (tplane * (size_t)nb > o->tile_cap) {
		free(o->tile);
		o->tile_cap = 0;
		if (!(o->tile = malloc(tplane * (size_t)nb))) {
			error_set("out of memory");
			return -1;
		}
		o->tile_cap = tplane * (size_t)nb;
	}
	for (int k = 0; k < nb; k++)
		for (int r = 0; r < h; r++)
			encode(o, &o->spec.bands[k],
			       c + (size_t)k * plane + (size_t)r * stride, w,
			       o->tile + (size_t)k * tplane + (size_t)r * w * (size_t)tb);
	o->put = PUT_TILE;
	o->put_x = x;
	o->put_y = y;
	o->put_w = w;
	o->put_h = h;
	return 0;
}

static int write_direct(struct output *o)
{
	int tb = o->tb, nb = o->spec.nbands, w = o->put_w, h = o->put_h;
	size_t tplane = (size_t)w * (size_t)h * (size_t)tb;
	CPLErrorReset();
	if (GDALDatasetRasterIO(o->ds, GF_Write, o->put_x, o->put_y, w, h,
	                        o->tile, w, h, o->spec.type, nb, NULL, tb,
	                        (GSpacing)w * tb, (GSpacing)tplane) != CE_None) {
		error_set("%s: write error: %s", o->spec.path,
		          gdal_reason("I/O error"));
		return -1;
	}
	return 0;
}

void output_blocks(const struct output *o, int *bw, int *bh)
{
	*bw = o->direct ? o->block_w : 0;
	*bh = o->direct ? o->block_h : 0;
}

int output_put_block(struct output *o, int x, int y, int w, int h,
                     const float *c, size_t stride, size_t plane)
{
	if (o->put != PUT_NONE) {
		error_set("internal: a block put before the last was written");
		return -1;
	}
	if (o->direct)
		return put_direct(o, x, y, w, h, c, stride, plane);
	int tb = o->tb, W = o->spec.width, nb = o->spec.nbands;
	size_t bplane = (size_t)W * (size_t)h * (size_t)tb;
	if (o->band_filled == 0) {
		size_t need = bplane * (size_t)nb;
		if (need > o->band_cap) {
			free(o->band);
			o->band_cap = 0;
			if (!(o->band = malloc(need))) {
				error_set("out of memory");
				return -1;
			}
			o->band_cap = need;
		}
		o->band_y = y;
		o->band_h = h;
	}
	if (y != o->band_y || h != o->band_h) {
		error_set("internal: block %d,%d outside the band at row %d", x, y,
		          o->band_y);
		return -1;
	}
	for (int k = 0; k < nb; k++)
		for (int r = 0; r < h; r++)
			encode(o, &o->spec.bands[k],
			       c + (size_t)k * plane + (size_t)r * stride, w,
			       o->band + (size_t)k * bplane +
			           ((size_t)r * W + (size_t)x) * (size_t)tb);
	o->band_filled += (long)w * h;
	if (o->band_filled < (long)W * h)
		return 0;
	o->band_filled = 0;
	o->put = PUT_ROWS;
	o->put_y = y;
	o->put_h = h;
	return 0;
}

int output_flush(struct output *o)
{
	int rc = o->put == PUT_TILE   ? write_direct(o)
	       : o->put == PUT_ROWS ? write_rows(o, o->put_y, o->put_h, o->band)
	                            : 0;
	if (rc == 0)
		o->put = PUT_NONE;
	return rc;
}

/* The stage, once copied or on failure. */
static void delete_stage(struct output *o)
{
	VSIStatBufL st;
	if (o->stage && VSIStatL(o->stage, &st) == 0) {
		CPLPushErrorHandler(CPLQuietErrorHandler);
		if (GDALDeleteDataset(GDALGetDriverByName("GTiff"), o->stage) !=
		    CE_None)
			VSIUnlink(o->stage);
		CPLPopErrorHandler();
	}
}

static void delete_temp(struct output *o)
{
	VSIStatBufL st;
	delete_stage(o);
	if (o->to_stdout)
		return;
	if (o->tmp && VSIStatL(o->tmp, &st) == 0) {
		CPLPushErrorHandler(CPLQuietErrorHandler);
		if (!o->driver || GDALDeleteDataset(o->driver, o->tmp) != CE_None)
			VSIUnlink(o->tmp);
		CPLPopErrorHandler();
	}
}

static void output_free(struct output *o)
{
	free(o->tmp);
	free(o->stage);
	free(o->band);
	free(o->tile);
	free(o);
}

const char *output_temp_path(const struct output *o)
{
	return o->to_stdout ? NULL : o->tmp;
}

const char *output_stage_path(const struct output *o)
{
	return o->stage;
}

/* EXR: finish the file, then rename it onto OUTPUT. */
static int exr_commit(struct output *o)
{
	struct exr_writer *w = o->exr;
	o->exr = NULL;
	if (exr_writer_close(w) < 0) {
		exr_name_output(o);
		return -1;
	}
	if (rename(o->tmp, o->spec.path) != 0) {
		error_set("%s: cannot rename %s onto it: %s", o->spec.path, o->tmp,
		          strerror(errno));
		return -1;
	}
	return 0;
}

int output_commit(struct output *o)
{
	int rc = -1;
	if (output_flush(o) < 0) {   /* a block put and not yet written */
		output_abort(o);
		return -1;
	}
	if (o->exr) {
		rc = exr_commit(o);
		goto cleanup;
	}
	CPLErrorReset();
	if (o->via_copy) {
		char **opts = CSLDuplicate(o->spec.options);
		/* GeoTIFF can be written to a pipe only as a streamable file. */
		if (o->to_stdout && EQUAL(GDALGetDriverShortName(o->driver), "GTiff") &&
		    !CSLFetchNameValue(opts, "STREAMABLE_OUTPUT"))
			opts = CSLSetNameValue(opts, "STREAMABLE_OUTPUT", "YES");
		opts = threads_option(o->driver, opts);
		/* The stage's last blocks, before it is read; the render's
		 * buffers are gone, and the copy may have more of the cache. */
		GDALFlushCache(o->ds);
		double cache = o->spec.copy_cache;
		if (o->to_stdout && EQUAL(GDALGetDriverShortName(o->driver), "GTiff") &&
		    cache < stream_cache(o))
			cache = stream_cache(o);
		if (cache > 0)
			GDALSetCacheMax64((GIntBig)cache);
		bool staged = CPLGetLastErrorType() < CE_Failure;
		GDALDatasetH copy = staged ? GDALCreateCopy(o->driver, o->tmp, o->ds,
		                                            FALSE, opts, NULL, NULL)
		                           : NULL;
		CSLDestroy(opts);
		GDALClose(o->ds);
		o->ds = NULL;
		delete_stage(o);
		if (!copy || CPLGetLastErrorType() >= CE_Failure) {
			if (copy)
				GDALClose(copy);
			error_set("%s: cannot write: %s", o->spec.path,
			          gdal_reason("unknown error"));
			goto cleanup;
		}
		o->ds = copy;
	}
	/* Closing flushes the last blocks: a full disk shows up here. */
	CPLErrorReset();
	GDALClose(o->ds);
	o->ds = NULL;
	if (CPLGetLastErrorType() >= CE_Failure) {
		error_set("%s: write error: %s", o->spec.path,
		          gdal_reason("I/O error"));
		goto cleanup;
	}
	if (o->to_stdout) {
		rc = 0;
		goto cleanup;
	}
	/* A stale sidecar of an earlier OUTPUT would override what we wrote. */
	char *aux = CPLStrdup(CPLSPrintf("%s.aux.xml", o->spec.path));
	VSIUnlink(aux);
	CPLFree(aux);
	if (GDALRenameDataset(o->driver, o->spec.path, o->tmp) != CE_None) {
		error_set("%s: cannot rename %s onto it: %s", o->spec.path, o->tmp,
		          gdal_reason("rename failed"));
		goto cleanup;
	}
	rc = 0;
cleanup:
	if (rc < 0)
		delete_temp(o);
	output_free(o);
	return rc;
}

void output_abort(struct output *o)
{
	if (!o)
		return;
	if (o->exr) {
		exr_writer_abort(o->exr);
		o->exr = NULL;
	}
	if (o->ds) {
		CPLPushErrorHandler(CPLQuietErrorHandler);
		GDALClose(o->ds);
		CPLPopErrorHandler();
		o->ds = NULL;
	}
	delete_temp(o);
	output_free(o);
}
