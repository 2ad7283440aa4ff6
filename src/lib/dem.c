/* dem.c - reading elevation rasters through GDAL. */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <cpl_conv.h>
#include <cpl_error.h>
#include <cpl_string.h>
#include <cpl_vsi.h>

#include "dem.h"
#include "exshade.h"

/* GDAL's last failure text, or a fallback, for one error_set() line. */
static const char *gdal_reason(const char *fallback)
{
	const char *m = CPLGetLastErrorMsg();
	return (m && *m) ? m : fallback;
}

static bool type_is_shadable(GDALDataType t)
{
	return t != GDT_Unknown && !GDALDataTypeIsComplex(t);
}

GDALDatasetH dem_open_raster(const char *path, const char *what)
{
	VSIStatBufL st;
	if (VSIStatL(path, &st) == 0 && VSI_ISDIR(st.st_mode)) {
		error_set("%s: is a directory, not %s", path, what);
		return NULL;
	}
	CPLErrorReset();
	GDALDatasetH ds = GDALOpenEx(path, GDAL_OF_RASTER | GDAL_OF_READONLY,
	                             NULL, NULL, NULL);
	if (!ds) {
		if (VSIStatL(path, &st) != 0)
			error_set("%s: no such file", path);
		else
			error_set("%s: cannot read as %s: %s", path, what,
			          gdal_reason("format not recognised"));
	}
	return ds;
}

struct dem *dem_open(const char *path, int band)
{
	GDALDatasetH ds = dem_open_raster(path, "a raster");
	if (!ds)
		return NULL;
	int nbands = GDALGetRasterCount(ds);
	if (nbands < 1) {
		error_set("%s: the raster has no bands", path);
		GDALClose(ds);
		return NULL;
	}
	if (band < 1 || band > nbands) {
		error_set("%s: band %d requested, the raster has %d", path, band,
		          nbands);
		GDALClose(ds);
		return NULL;
	}
	struct dem *d = calloc(1, sizeof *d);
	if (!d) {
		error_set("out of memory");
		GDALClose(ds);
		return NULL;
	}
	d->ds = ds;
	d->band_index = band;
	d->band = GDALGetRasterBand(ds, band);
	d->width = GDALGetRasterXSize(ds);
	d->height = GDALGetRasterYSize(ds);
	d->type = GDALGetRasterDataType(d->band);
	if (!type_is_shadable(d->type)) {
		error_set("%s: band %d has data type %s; elevations must be real "
		          "numbers", path, band, GDALGetDataTypeName(d->type));
		goto fail;
	}
	if (d->width < 1 || d->height < 1) {
		error_set("%s: the raster is empty (%d x %d)", path, d->width,
		          d->height);
		goto fail;
	}
	d->has_gt = GDALGetGeoTransform(ds, d->gt) == CE_None;
	if (!d->has_gt) {
		double id[6] = { 0, 1, 0, 0, 0, -1 };
		memcpy(d->gt, id, sizeof id);
	}
	if (d->gt[2] != 0 || d->gt[4] != 0) {
		error_set("%s: the geotransform is rotated or sheared (%g, %g); "
		          "warp it north-up first (gdalwarp)", path, d->gt[2],
		          d->gt[4]);
		goto fail;
	}
	if (!(d->gt[1] != 0 && d->gt[5] != 0 && isfinite(d->gt[1]) &&
	      isfinite(d->gt[5]))) {
		error_set("%s: the geotransform has a zero or invalid pixel size",
		          path);
		goto fail;
	}
	const char *wkt = GDALGetProjectionRef(ds);
	d->wkt = CPLStrdup(wkt ? wkt : "");
	if (*d->wkt) {
		d->srs = OSRNewSpatialReference(NULL);
		if (OSRImportFromWkt(d->srs, &(char *){ d->wkt }) != OGRERR_NONE) {
			OSRDestroySpatialReference(d->srs);
			d->srs = NULL;
		} else {
			OSRSetAxisMappingStrategy(d->srs, OAMS_TRADITIONAL_GIS_ORDER);
		}
	}
	const char *unit = GDALGetRasterUnitType(d->band);
	d->unit = CPLStrdup(unit ? unit : "");
	int has = 0;
	d->nodata = GDALGetRasterNoDataValue(d->band, &has);
	d->has_nodata = has != 0;
	return d;
fail:
	dem_close(d);
	return NULL;
}

void dem_close(struct dem *d)
{
	if (!d)
		return;
	if (d->srs)
		OSRDestroySpatialReference(d->srs);
	CPLFree(d->wkt);
	CPLFree(d->unit);
	if (d->ds)
		GDALClose(d->ds);
	free(d);
}

/* NaN for each of the W cells of ROW that is not finite (all exponent
 * bits set) or, with USE_ND, equal to ND; without a branch, so that it
 * vectorises. */
static void mark_nodata(float *row, int w, bool use_nd, float nd)
{
	const float nan = NAN;
	for (int c = 0; c < w; c++) {
		float v = row[c];
		uint32_t u;
		memcpy(&u, &v, sizeof u);
		bool bad = (u & 0x7f800000u) == 0x7f800000u || (use_nd && v == nd);
		row[c] = bad ? nan : v;
	}
}

int dem_read(struct dem *d, int x0, int y0, int w, int h, float *z,
             size_t stride)
{
	CPLErrorReset();
	if (GDALRasterIO(d->band, GF_Read, x0, y0, w, h, z, w, h, GDT_Float32, 0,
	                 (GSpacing)(stride * sizeof(float))) != CE_None) {
		error_set("%s: read error at rows %d-%d: %s",
		          GDALGetDescription(d->ds), y0, y0 + h - 1,
		          gdal_reason("I/O error"));
		return -1;
	}
	/* The nodata value compared as the float it becomes once read. */
	bool use_nd = d->has_nodata && !isnan(d->nodata);
	for (int r = 0; r < h; r++)
		mark_nodata(z + (size_t)r * stride, w, use_nd, (float)d->nodata);
	return 0;
}

/* Whether any of the N floats at Z is a NaN or an infinity (all exponent
 * bits set), without an early exit so that it vectorises. */
static bool any_not_finite(const float *z, size_t n)
{
	const uint32_t *u = (const uint32_t *)z;
	uint32_t bad = 0;
	for (size_t i = 0; i < n; i++)
		bad |= (u[i] & 0x7f800000u) == 0x7f800000u;
	return bad != 0;
}

/* Blocks of more cells than this are scanned the general way, in bands
 * of rows: a GeoTIFF written as one strip would otherwise be read whole. */
#define SCAN_BLOCK_MAX ((size_t)4 << 20)

/* dem_may_have_holes() for a Float32 GeoTIFF band: block by block
 * straight from the driver into one buffer (what RasterIO would copy out
 * of the block cache, without the cache's fresh pages and the copy),
 * only the valid part of edge blocks.  1 when the band is not such a
 * band, or its blocks are too large (the caller reads it the general
 * way). */
static int holes_by_block(struct dem *d, bool *holes)
{
	GDALDriverH drv = GDALGetDatasetDriver(d->ds);
	if (d->type != GDT_Float32 || !drv ||
	    strcmp(GDALGetDriverShortName(drv), "GTiff") != 0)
		return 1;
	int bw, bh;
	GDALGetBlockSize(d->band, &bw, &bh);
	if (bw < 1 || bh < 1 || (size_t)bw * (size_t)bh > SCAN_BLOCK_MAX)
		return 1;
	float *z = malloc(sizeof(float) * (size_t)bw * (size_t)bh);
	if (!z)
		return 1;
	int nbx = (d->width + bw - 1) / bw, nby = (d->height + bh - 1) / bh;
	int rc = 0;
	for (int by = 0; by < nby && !*holes && rc == 0; by++)
		for (int bx = 0; bx < nbx && !*holes && rc == 0; bx++) {
			CPLErrorReset();
			if (GDALReadBlock(d->band, bx, by, z) != CE_None) {
				error_set("%s: read error at rows %d-%d: %s",
				          GDALGetDescription(d->ds), by * bh,
				          (by + 1) * bh - 1, gdal_reason("I/O error"));
				rc = -1;
				break;
			}
			int vw = d->width - bx * bw < bw ? d->width - bx * bw : bw;
			int vh = d->height - by * bh < bh ? d->height - by * bh : bh;
			if (vw == bw)
				*holes = any_not_finite(z, (size_t)bw * vh);
			else
				for (int r = 0; r < vh && !*holes; r++)
					*holes = any_not_finite(z + (size_t)r * bw, (size_t)vw);
		}
	free(z);
	return rc;
}

int dem_may_have_holes(struct dem *d, bool *holes)
{
	*holes = d->has_nodata;
	if (*holes || !GDALDataTypeIsFloating(d->type))
		return 0;
	int rb = holes_by_block(d, holes);
	if (rb <= 0)
		return rb;
	int rows = 256;
	float *z = malloc(sizeof(float) * (size_t)d->width * rows);
	if (!z) {
		error_set("out of memory");
		return -1;
	}
	int rc = 0;
	for (int y = 0; y < d->height && !*holes && rc == 0; y += rows) {
		int n = y + rows <= d->height ? rows : d->height - y;
		rc = dem_read(d, 0, y, d->width, n, z, (size_t)d->width);
		if (rc == 0)
			*holes = any_not_finite(z, (size_t)d->width * n);
	}
	free(z);
	return rc;
}

int dem_range(struct dem *d, double *lo, double *hi)
{
	int rows = 256;
	float *z = malloc(sizeof(float) * (size_t)d->width * rows);
	if (!z) {
		error_set("out of memory");
		return -1;
	}
	float mn = INFINITY, mx = -INFINITY;
	int rc = 0;
	for (int y = 0; y < d->height && rc == 0; y += rows) {
		int n = y + rows <= d->height ? rows : d->height - y;
		rc = dem_read(d, 0, y, d->width, n, z, (size_t)d->width);
		for (size_t i = 0; rc == 0 && i < (size_t)d->width * n; i++)
			if (!isnan(z[i])) {
				mn = z[i] < mn ? z[i] : mn;
				mx = z[i] > mx ? z[i] : mx;
			}
	}
	free(z);
	*lo = mn <= mx ? mn : 0;
	*hi = mn <= mx ? mx : 0;
	return rc;
}

const char *dem_crs_name(const struct dem *d, char *buf, size_t size)
{
	if (!d->srs) {
		snprintf(buf, size, "none");
		return buf;
	}
	const char *name = OSRGetName(d->srs);
	const char *auth = OSRGetAuthorityName(d->srs, NULL);
	const char *code = OSRGetAuthorityCode(d->srs, NULL);
	if (auth && code)
		snprintf(buf, size, "%s:%s (%s)", auth, code, name ? name : "?");
	else
		snprintf(buf, size, "%s", name ? name : "unnamed CRS");
	return buf;
}
