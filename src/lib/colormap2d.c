/* colormap2d.c - 2D colour maps: built-in 2 x 2 images and images read
 * through GDAL, looked up bilinearly (see colormap2d.h). */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include <cpl_error.h>
#include <cpl_vsi.h>
#include <gdal.h>

#include "colormap2d.h"
#include "dem.h"
#include "exshade.h"

struct colormap2d {
	int w, h;
	int nch;          /* 1 grey, 2 grey + alpha, 3 RGB, 4 RGBA */
	float *px;        /* h rows of w pixels of nch floats in [0, 1] */
};

static struct colormap2d *map_new(int w, int h, int nch)
{
	struct colormap2d *m = calloc(1, sizeof *m);
	float *px = malloc((size_t)w * (size_t)h * (size_t)nch * sizeof *px);
	if (!m || !px) {
		free(m);
		free(px);
		error_set("out of memory");
		return NULL;
	}
	m->w = w;
	m->h = h;
	m->nch = nch;
	m->px = px;
	return m;
}

struct colormap2d *colormap2d_builtin(const char *name)
{
	static const float duotone[] = {
		0, 0, 0,     1, 0.5f, 0,     /* row c' = 0: c = 0, c = 1 */
		0, 0.5f, 1,  1, 1, 1,        /* row c' = 1 */
	};
	static const float gray2d[] = { 0, 0.5f, 0.5f, 1 };
	static const struct {
		const char *name;
		int nch;
		const float *px;
	} builtins[] = {
		{ "duotone", 3, duotone },
		{ "gray2d", 1, gray2d },
	};
	for (size_t i = 0; name && i < sizeof builtins / sizeof *builtins; i++)
		if (strcmp(name, builtins[i].name) == 0) {
			struct colormap2d *m = map_new(2, 2, builtins[i].nch);
			if (m)
				memcpy(m->px, builtins[i].px,
				       4 * (size_t)builtins[i].nch * sizeof *m->px);
			return m;
		}
	error_set("unknown 2D colour map '%s' (built-ins: duotone, gray2d; or "
	          "an image file)", name ? name : "(null)");
	return NULL;
}

bool colormap2d_is_gray(const struct colormap2d *m)
{
	return m->nch == 1;
}

void colormap2d_free(struct colormap2d *m)
{
	if (!m)
		return;
	free(m->px);
	free(m);
}

/* Position C in [0, 1] along N pixels: the lower pixel *I0, the upper
 * *I1 and the weight *F of the upper. */
static void axis(double c, int n, int *i0, int *i1, double *f)
{
	c = c > 0 ? (c < 1 ? c : 1) : 0;
	double x = c * (n - 1);
	int i = (int)x;
	if (i > n - 2)
		i = n > 1 ? n - 2 : 0;
	*i0 = i;
	*i1 = n > 1 ? i + 1 : 0;
	*f = n > 1 ? x - i : 0;
}

void colormap2d_lookup(const struct colormap2d *m, double c, double c2,
                       float rgba[4])
{
	if (isnan(c) || isnan(c2)) {
		rgba[0] = rgba[1] = rgba[2] = rgba[3] = 0;
		return;
	}
	int x0, x1, y0, y1;
	double fx, fy;
	axis(c, m->w, &x0, &x1, &fx);
	axis(c2, m->h, &y0, &y1, &fy);
	const int n = m->nch;
	const float *r0 = m->px + (size_t)y0 * m->w * n;
	const float *r1 = m->px + (size_t)y1 * m->w * n;
	float v[4] = { 0, 0, 0, 1 };
	for (int k = 0; k < n; k++) {
		double a = (1 - fx) * r0[x0 * n + k] + fx * r0[x1 * n + k];
		double b = (1 - fx) * r1[x0 * n + k] + fx * r1[x1 * n + k];
		double x = (1 - fy) * a + fy * b;
		v[k] = (float)(x > 0 ? (x < 1 ? x : 1) : 0);
	}
	if (n <= 2) {
		rgba[0] = rgba[1] = rgba[2] = v[0];
		rgba[3] = n == 2 ? v[1] : 1;
	} else {
		memcpy(rgba, v, 3 * sizeof *v);
		rgba[3] = n == 4 ? v[3] : 1;
	}
}

/* ---- reading ---- */

static const char *gdal_reason(const char *fallback)
{
	const char *m = CPLGetLastErrorMsg();
	return (m && *m) ? m : fallback;
}

/* How band B's values become [0, 1]: divided by *SCALE (1 for real
 * types), bytes first made signed when *SIGNED8.  -1 with a message for
 * types that cannot. */
static int band_scale(const char *path, int b, GDALRasterBandH band,
                      double *scale, bool *signed8)
{
	GDALDataType t = GDALGetRasterDataType(band);
	*scale = 1;
	*signed8 = false;
	if (t == GDT_Unknown || GDALDataTypeIsComplex(t)) {
		error_set("%s: band %d has data type %s; a 2D colour map needs "
		          "real values", path, b, GDALGetDataTypeName(t));
		return -1;
	}
	if (!GDALDataTypeIsInteger(t))
		return 0;
	int bits = GDALGetDataTypeSizeBits(t);
	bool sig = GDALDataTypeIsSigned(t);
	if (t == GDT_Byte) {
		const char *pt = GDALGetMetadataItem(band, "PIXELTYPE",
		                                     "IMAGE_STRUCTURE");
		if (pt && strcmp(pt, "SIGNEDBYTE") == 0)
			sig = *signed8 = true;
	}
	*scale = sig ? ldexp(1, bits - 1) - 1 : ldexp(1, bits) - 1;
	return 0;
}

struct colormap2d *colormap2d_read(const char *path)
{
	GDALDatasetH ds = dem_open_raster(path, "an image");
	if (!ds)
		return NULL;
	struct colormap2d *m = NULL;
	double *row = NULL;
	int w = GDALGetRasterXSize(ds), h = GDALGetRasterYSize(ds);
	int nb = GDALGetRasterCount(ds);
	if (w < 1 || h < 1) {
		error_set("%s: the image is empty (%d x %d)", path, w, h);
		goto fail;
	}
	if (w > COLORMAP2D_MAX_SIDE || h > COLORMAP2D_MAX_SIDE) {
		error_set("%s: %d x %d pixels; a 2D colour map may have at most "
		          "%d x %d", path, w, h, COLORMAP2D_MAX_SIDE,
		          COLORMAP2D_MAX_SIDE);
		goto fail;
	}
	if (nb < 1 || nb > 4) {
		error_set("%s: %d bands; a 2D colour map has 1 (grey), 2 (grey, "
		          "alpha), 3 (RGB) or 4 (RGBA)", path, nb);
		goto fail;
	}
	/* One band with a colour table: indices into it. */
	GDALColorTableH ct = NULL;
	int nct = 0;
	int nch = nb;
	if (nb == 1 && (ct = GDALGetRasterColorTable(GDALGetRasterBand(ds, 1)))) {
		GDALPaletteInterp pi = GDALGetPaletteInterpretation(ct);
		if (pi != GPI_RGB && pi != GPI_Gray) {
			error_set("%s: the colour table is %s; only RGB and grey "
			          "tables are read", path,
			          GDALGetPaletteInterpretationName(pi));
			goto fail;
		}
		nct = GDALGetColorEntryCount(ct);
		nch = pi == GPI_RGB ? 4 : 1;
	}
	if (!(m = map_new(w, h, nch)) || !(row = malloc((size_t)w * sizeof *row))) {
		if (m)
			error_set("out of memory");
		goto fail;
	}
	for (int b = 1; b <= nb; b++) {
		GDALRasterBandH band = GDALGetRasterBand(ds, b);
		double scale;
		bool signed8;
		if (band_scale(path, b, band, &scale, &signed8) < 0)
			goto fail;
		int has_nd = 0;
		double nd = GDALGetRasterNoDataValue(band, &has_nd);
		/* a Float32 band holds its nodata value rounded to float */
		bool nd_float = GDALGetRasterDataType(band) == GDT_Float32;
		for (int y = 0; y < h; y++) {
			CPLErrorReset();
			if (GDALRasterIO(band, GF_Read, 0, y, w, 1, row, w, 1,
			                 GDT_Float64, 0, 0) != CE_None) {
				error_set("%s: read error at row %d: %s", path, y,
				          gdal_reason("unknown error"));
				goto fail;
			}
			float *out = m->px + (size_t)y * w * nch;
			for (int x = 0; x < w; x++) {
				double v = row[x];
				if (isnan(v) ||
				    (has_nd && (nd_float ? (float)v == (float)nd
				                         : v == nd))) {
					error_set("%s: band %d has a %s pixel at column %d, "
					          "row %d; a 2D colour map must be complete",
					          path, b, isnan(v) ? "NaN" : "nodata", x, y);
					goto fail;
				}
				if (ct) {
					const GDALColorEntry *e = NULL;
					if (v >= 0 && v < nct && v == floor(v))
						e = GDALGetColorEntry(ct, (int)v);
					if (!e) {
						error_set("%s: pixel value %g at column %d, row %d "
						          "is not in the colour table (%d entries)",
						          path, v, x, y, nct);
						goto fail;
					}
					const short c[4] = { e->c1, e->c2, e->c3, e->c4 };
					for (int k = 0; k < nch; k++) {
						double q = c[k] / 255.0;
						out[x * nch + k] = (float)(q > 0 ? (q < 1 ? q : 1)
						                                 : 0);
					}
					continue;
				}
				if (signed8 && v > 127)
					v -= 256;
				v /= scale;
				out[x * nch + b - 1] = (float)(v > 0 ? (v < 1 ? v : 1) : 0);
			}
		}
	}
	free(row);
	GDALClose(ds);
	return m;
fail:
	free(row);
	colormap2d_free(m);
	GDALClose(ds);
	return NULL;
}
