/* zoomdem.c - DEM(z), the DEM averaged onto a zoom's Web Mercator grid
 * (method.md section 13; the kernel is GDAL's GWKAverageOrMode, see
 * zoomdem.h). */
#include <math.h>
#include <stdbool.h>
#include <stdlib.h>
#include <string.h>

#include <cpl_error.h>
#include <ogr_srs_api.h>
#ifdef _OPENMP
#include <omp.h>
#endif

#include "exshade.h"
#include "webmerc.h"
#include "zoomdem.h"

/* GDAL's slack on a window's edges, in source pixels. */
#define EDGE_EPS 1e-10

/* The cells of a window on one axis, clipped to the DEM: [k0, k1), the
 * first weighing w0, the last w1, those between 1. */
struct axis {
	int k0, k1;
	double w0, w1;
};

struct window {
	struct axis x, y;
};

struct zoomdem {
	GDALDatasetH ds;
	GDALRasterBandH band;
	int width, height, tile_size;
	double gt[6];
	bool use_nd;
	float nd;
	size_t mem;
	int threads;
	OGRCoordinateTransformationH *ct;  /* EPSG:3857 -> the DEM's CRS, one
	                                      per thread */
	/* One block's state. */
	double *cx, *cy;                   /* corners, then source pixel coords */
	int *cok;
	struct window *win;
	bool *has;                         /* the pixel has a window */
	double *sum, *wsum;
	float *strip;
	size_t strip_cap;
	/* Blocks of the global grid kept (zoomdem_set_cache): slot K holds
	 * block (bx[K], by[K]) of zoom bz[K] (-1: empty). */
	int nslots;
	float *cache;
	int *bz;
	int64_t *bx, *by;
};

static const char *gdal_reason(const char *fallback)
{
	const char *m = CPLGetLastErrorMsg();
	return (m && *m) ? m : fallback;
}

void zoomdem_free(struct zoomdem *zd)
{
	if (!zd)
		return;
	for (int t = 0; zd->ct && t < zd->threads; t++)
		if (zd->ct[t])
			OCTDestroyCoordinateTransformation(zd->ct[t]);
	free(zd->ct);
	free(zd->cx);
	free(zd->cy);
	free(zd->cok);
	free(zd->win);
	free(zd->has);
	free(zd->sum);
	free(zd->wsum);
	free(zd->strip);
	free(zd->cache);
	free(zd->bz);
	free(zd->bx);
	free(zd->by);
	free(zd);
}

int zoomdem_set_cache(struct zoomdem *zd, size_t bytes)
{
	size_t block = sizeof(float) * ZOOMDEM_BLOCK * ZOOMDEM_BLOCK;
	int n = (int)(bytes / block > 65536 ? 65536 : bytes / block);
	free(zd->cache);
	free(zd->bz);
	free(zd->bx);
	free(zd->by);
	zd->cache = NULL;
	zd->bz = NULL;
	zd->bx = zd->by = NULL;
	zd->nslots = 0;
	if (n == 0)
		return 0;
	zd->cache = malloc(block * (size_t)n);
	zd->bz = malloc(sizeof(int) * (size_t)n);
	zd->bx = malloc(sizeof(int64_t) * (size_t)n);
	zd->by = malloc(sizeof(int64_t) * (size_t)n);
	if (!zd->cache || !zd->bz || !zd->bx || !zd->by) {
		zoomdem_set_cache(zd, 0);
		error_set("out of memory (DEM(z)'s cache of %d blocks)", n);
		return -1;
	}
	for (int k = 0; k < n; k++)
		zd->bz[k] = -1;
	zd->nslots = n;
	return 0;
}

struct zoomdem *zoomdem_new(GDALDatasetH ds, int band, int tile_size,
                            size_t mem, int threads)
{
	const char *name = GDALGetDescription(ds);
	if (tile_size != 256 && tile_size != 512) {
		error_set("tile size %d: 256 or 512", tile_size);
		return NULL;
	}
	if (band < 1 || band > GDALGetRasterCount(ds)) {
		error_set("%s: band %d requested, the raster has %d", name, band,
		          GDALGetRasterCount(ds));
		return NULL;
	}
	struct zoomdem *zd = calloc(1, sizeof *zd);
	if (!zd) {
		error_set("out of memory");
		return NULL;
	}
	zd->ds = ds;
	zd->band = GDALGetRasterBand(ds, band);
	zd->width = GDALGetRasterXSize(ds);
	zd->height = GDALGetRasterYSize(ds);
	zd->tile_size = tile_size;
	zd->mem = mem ? mem : ZOOMDEM_MEM_DEFAULT;
	zd->threads = threads > 1 ? threads : 1;
	zd->ct = calloc((size_t)zd->threads, sizeof *zd->ct);
	if (!zd->ct) {
		error_set("out of memory");
		goto fail;
	}
	if (GDALDataTypeIsComplex(GDALGetRasterDataType(zd->band))) {
		error_set("%s: band %d is complex: heights are real", name, band);
		goto fail;
	}
	int has_nd = 0;
	double nd = GDALGetRasterNoDataValue(zd->band, &has_nd);
	/* The nodata value compared as the float it becomes once read, as
	 * dem_read does. */
	zd->use_nd = has_nd && !isnan(nd);
	zd->nd = (float)nd;
	if (GDALGetGeoTransform(ds, zd->gt) != CE_None) {
		error_set("%s: no geotransform: the raster cannot be placed on a "
		          "web map", name);
		goto fail;
	}
	if (zd->gt[2] != 0.0 || zd->gt[4] != 0.0 || zd->gt[1] == 0.0 ||
	    zd->gt[5] == 0.0) {
		error_set("%s: rotated, sheared or degenerate geotransform: not "
		          "supported", name);
		goto fail;
	}
	OGRSpatialReferenceH s = GDALGetSpatialRef(ds);
	if (!s) {
		error_set("%s: no CRS: the raster cannot be placed on a web map",
		          name);
		goto fail;
	}
	OGRSpatialReferenceH src = OSRClone(s), merc = OSRNewSpatialReference(NULL);
	CPLErrorReset();
	if (src && merc && OSRImportFromEPSG(merc, 3857) == OGRERR_NONE) {
		OSRSetAxisMappingStrategy(src, OAMS_TRADITIONAL_GIS_ORDER);
		OSRSetAxisMappingStrategy(merc, OAMS_TRADITIONAL_GIS_ORDER);
		for (int t = 0; t < zd->threads; t++)
			if (!(zd->ct[t] = OCTNewCoordinateTransformation(merc, src)))
				break;
	}
	OSRDestroySpatialReference(src);
	OSRDestroySpatialReference(merc);
	if (!zd->ct[zd->threads - 1]) {
		error_set("%s: no transformation from EPSG:3857 to the raster's "
		          "CRS: %s", name, gdal_reason("PROJ could not make one"));
		goto fail;
	}
	size_t nc = (size_t)(ZOOMDEM_BLOCK + 1) * (ZOOMDEM_BLOCK + 1);
	size_t np = (size_t)ZOOMDEM_BLOCK * ZOOMDEM_BLOCK;
	zd->cx = malloc(sizeof(double) * nc);
	zd->cy = malloc(sizeof(double) * nc);
	zd->cok = malloc(sizeof(int) * nc);
	zd->win = malloc(sizeof(struct window) * np);
	zd->has = malloc(sizeof(bool) * np);
	zd->sum = malloc(sizeof(double) * np);
	zd->wsum = malloc(sizeof(double) * np);
	if (!zd->cx || !zd->cy || !zd->cok || !zd->win || !zd->has || !zd->sum ||
	    !zd->wsum) {
		error_set("out of memory");
		goto fail;
	}
	return zd;
fail:
	zoomdem_free(zd);
	return NULL;
}

/* GDAL's weight of cell K of a window [S0, S1] whose cells are [F0, F1). */
static double cell_weight(double k, double s0, double s1, double f0, double f1)
{
	if (k == f0)
		return f0 + 1.0 == f1 ? 1.0 : 1.0 - (s0 - f0);
	if (k + 1.0 == f1)
		return 1.0 - (f1 - s1);
	return 1.0;
}

/* The cells of the window between source coordinates A and B on an axis
 * of N cells: false when none of them is inside the DEM (or A or B is not
 * a number). */
static bool axis_cells(double a, double b, int n, struct axis *ax)
{
	if (!(isfinite(a) && isfinite(b)))
		return false;
	if (a > b) {
		double t = a;
		a = b;
		b = t;
	}
	double f0 = floor(a + EDGE_EPS), f1 = ceil(b - EDGE_EPS);
	if (f1 == f0)
		f1 = f0 + 1.0;
	double k0 = fmax(f0, 0.0), k1 = fmin(f1, (double)n);
	if (!(k0 < k1))
		return false;
	ax->k0 = (int)k0;
	ax->k1 = (int)k1;
	ax->w0 = cell_weight(k0, a, b, f0, f1);
	ax->w1 = cell_weight(k1 - 1.0, a, b, f0, f1);
	return true;
}

/* Read DEM rows [R0, R1), columns [C0, C1) into the strip, nodata, NaN
 * and infinities as NaN. */
static int read_strip(struct zoomdem *zd, int c0, int c1, int r0, int r1)
{
	size_t nc = (size_t)(c1 - c0), n = nc * (size_t)(r1 - r0);
	if (n > zd->strip_cap) {
		float *s = realloc(zd->strip, sizeof(float) * n);
		if (!s) {
			error_set("out of memory");
			return -1;
		}
		zd->strip = s;
		zd->strip_cap = n;
	}
	CPLErrorReset();
	if (GDALRasterIO(zd->band, GF_Read, c0, r0, c1 - c0, r1 - r0, zd->strip,
	                 c1 - c0, r1 - r0, GDT_Float32, 0, 0) != CE_None) {
		error_set("%s: read error at rows %d-%d: %s",
		          GDALGetDescription(zd->ds), r0, r1 - 1,
		          gdal_reason("I/O error"));
		return -1;
	}
	float *v = zd->strip;
	for (size_t i = 0; i < n; i++)
		if (!isfinite(v[i]) || (zd->use_nd && v[i] == zd->nd))
			v[i] = NAN;
	return 0;
}

/* Add the strip's rows [S0, S1) (NC columns from C0) to the sums of
 * pixel P, cell by cell in GDAL's order: rows from the north, west to
 * east in each. */
static void accumulate(struct zoomdem *zd, size_t p, int c0, size_t nc,
                       int s0, int s1)
{
	const struct axis *ax = &zd->win[p].x, *ay = &zd->win[p].y;
	int r0 = ay->k0 > s0 ? ay->k0 : s0;
	int r1 = ay->k1 < s1 ? ay->k1 : s1;
	double sum = zd->sum[p], wsum = zd->wsum[p];
	for (int r = r0; r < r1; r++) {
		double wy = r == ay->k0 ? ay->w0 : r == ay->k1 - 1 ? ay->w1 : 1.0;
		const float *row = zd->strip + (size_t)(r - s0) * nc;
		for (int c = ax->k0; c < ax->k1; c++) {
			float v = row[c - c0];
			if (v != v)
				continue;
			double wx = c == ax->k0 ? ax->w0 : c == ax->k1 - 1 ? ax->w1 : 1.0;
			double w = wy * wx;
			sum += (double)v * w;
			wsum += w;
		}
	}
	zd->sum[p] = sum;
	zd->wsum[p] = wsum;
}

/* The corners of the BW x BH pixels at (X0, Y0) of grid(Z), all inside
 * the world, in the DEM's pixel coordinates.  They are transformed in
 * batches of the global grid, corners [k SEG, (k + 1) SEG) of one corner
 * row, whatever the block: OCTTransform picks its operation, where the
 * CRSs have several, by the mean of the batch's points, so that a corner
 * must always come from the same batch to be the same bits. */
#define SEG 64
static void block_corners(struct zoomdem *zd, int z, int64_t x0, int64_t y0,
                          int bw, int bh)
{
	const double res = webmerc_res(z, zd->tile_size), *gt = zd->gt;
	const int64_t last = (int64_t)zd->tile_size << z;   /* the east edge */
	const size_t cw = (size_t)bw + 1;
	const int64_t ka = x0 / SEG, kb = (x0 + bw) / SEG;
	const long nseg = (long)(kb - ka + 1), jobs = nseg * (bh + 1);
#pragma omp parallel num_threads(zd->threads) if (zd->threads > 1)
	{
		int t = 0;
#ifdef _OPENMP
		t = omp_get_thread_num();
#endif
		double bx[SEG], by[SEG];
		int ok[SEG];
		CPLPushErrorHandler(CPLQuietErrorHandler);
#pragma omp for schedule(static)
		for (long job = 0; job < jobs; job++) {
			int j = (int)(job / nseg);
			int64_t c0 = (ka + job % nseg) * SEG;
			int64_t c1 = c0 + SEG <= last + 1 ? c0 + SEG : last + 1;
			int n = (int)(c1 - c0);
			double y = WEBMERC_ORIGIN - (double)(y0 + j) * res;
			for (int i = 0; i < n; i++) {
				bx[i] = -WEBMERC_ORIGIN + (double)(c0 + i) * res;
				by[i] = y;
			}
			OCTTransformEx(zd->ct[t], n, bx, by, NULL, ok);
			int64_t a = c0 > x0 ? c0 : x0;
			int64_t b = c1 < x0 + bw + 1 ? c1 : x0 + bw + 1;
			for (int64_t c = a; c < b; c++) {
				size_t k = (size_t)j * cw + (size_t)(c - x0);
				int i = (int)(c - c0);
				zd->cok[k] = ok[i];
				zd->cx[k] = (bx[i] - gt[0]) / gt[1];
				zd->cy[k] = (by[i] - gt[3]) / gt[5];
			}
		}
		CPLPopErrorHandler();
	}
}

/* The windows of the block's pixels, each from its north-west and
 * south-east corners, and their sums cleared. */
static void block_windows(struct zoomdem *zd, int z, int64_t x0, int64_t y0,
                          int bw, int bh)
{
	block_corners(zd, z, x0, y0, bw, bh);
	size_t cw = (size_t)bw + 1;
	for (int j = 0; j < bh; j++)
		for (int i = 0; i < bw; i++) {
			size_t p = (size_t)j * bw + (size_t)i;
			size_t a = (size_t)j * cw + (size_t)i, b = a + cw + 1;
			struct window *wn = &zd->win[p];
			zd->has[p] = zd->cok[a] && zd->cok[b] &&
			             axis_cells(zd->cx[a], zd->cx[b], zd->width, &wn->x) &&
			             axis_cells(zd->cy[a], zd->cy[b], zd->height, &wn->y);
			zd->sum[p] = 0.0;
			zd->wsum[p] = 0.0;
		}
}

/* One block of at most ZOOMDEM_BLOCK x ZOOMDEM_BLOCK pixels, inside the
 * world. */
static int read_block(struct zoomdem *zd, int z, int64_t x0, int64_t y0,
                      int bw, int bh, float *out, size_t stride)
{
	block_windows(zd, z, x0, y0, bw, bh);
	size_t np = (size_t)bw * (size_t)bh;
	int c0 = zd->width, c1 = 0, r0 = zd->height, r1 = 0;
	for (size_t p = 0; p < np; p++)
		if (zd->has[p]) {
			const struct window *wn = &zd->win[p];
			c0 = wn->x.k0 < c0 ? wn->x.k0 : c0;
			c1 = wn->x.k1 > c1 ? wn->x.k1 : c1;
			r0 = wn->y.k0 < r0 ? wn->y.k0 : r0;
			r1 = wn->y.k1 > r1 ? wn->y.k1 : r1;
		}
	if (c0 < c1 && r0 < r1) {
		size_t nc = (size_t)(c1 - c0);
		size_t rows = zd->mem / (sizeof(float) * nc);
		int step = rows < 1 ? 1 : rows > (size_t)(r1 - r0) ? r1 - r0 : (int)rows;
		for (int s0 = r0; s0 < r1; s0 += step) {
			int s1 = s0 + step < r1 ? s0 + step : r1;
			if (read_strip(zd, c0, c1, s0, s1) != 0)
				return -1;
			long n = (long)np;
#pragma omp parallel for num_threads(zd->threads) schedule(dynamic, 1024) \
	if (zd->threads > 1)
			for (long p = 0; p < n; p++)
				if (zd->has[p] && zd->win[p].y.k0 < s1 &&
				    zd->win[p].y.k1 > s0)
					accumulate(zd, (size_t)p, c0, nc, s0, s1);
		}
	}
	for (int j = 0; j < bh; j++)
		for (int i = 0; i < bw; i++) {
			size_t p = (size_t)j * bw + (size_t)i;
			out[(size_t)j * stride + (size_t)i] =
			    zd->has[p] && zd->wsum[p] > 0.0
			        ? (float)(zd->sum[p] / zd->wsum[p]) : NAN;
		}
	return 0;
}

/* Whether slot A is given up before slot B when a block of zoom Z is
 * computed: an empty slot first, then a block of another zoom, then the
 * block furthest up, and of those the one furthest left.  Windows read
 * in a render's order, down and to the right, need those least: an LRU
 * order would evict, block by block, the rows that the next window is
 * about to read again when it holds fewer than a window's blocks. */
static bool evict_before(const struct zoomdem *zd, int a, int b, int z)
{
	if (zd->bz[a] < 0 || zd->bz[b] < 0)
		return zd->bz[a] < 0 && zd->bz[b] >= 0;
	if ((zd->bz[a] != z) != (zd->bz[b] != z))
		return zd->bz[a] != z;
	if (zd->by[a] != zd->by[b])
		return zd->by[a] < zd->by[b];
	return zd->bx[a] < zd->bx[b];
}

/* Block (BX, BY) of zoom Z (pixels BX * ZOOMDEM_BLOCK .. of the global
 * grid, inside the world), from the cache or computed into the slot
 * given up first (evict_before()); its ZOOMDEM_BLOCK x ZOOMDEM_BLOCK pixels, rows
 * ZOOMDEM_BLOCK apart, or NULL on an error. */
static const float *cached_block(struct zoomdem *zd, int z, int64_t bx,
                                 int64_t by)
{
	int free_slot = 0;
	for (int k = 0; k < zd->nslots; k++) {
		if (zd->bz[k] == z && zd->bx[k] == bx && zd->by[k] == by)
			return zd->cache + (size_t)k * ZOOMDEM_BLOCK * ZOOMDEM_BLOCK;
		if (evict_before(zd, k, free_slot, z))
			free_slot = k;
	}
	float *px = zd->cache + (size_t)free_slot * ZOOMDEM_BLOCK * ZOOMDEM_BLOCK;
	zd->bz[free_slot] = -1;
	if (read_block(zd, z, bx * ZOOMDEM_BLOCK, by * ZOOMDEM_BLOCK,
	               ZOOMDEM_BLOCK, ZOOMDEM_BLOCK, px, ZOOMDEM_BLOCK) != 0)
		return NULL;
	zd->bz[free_slot] = z;
	zd->bx[free_slot] = bx;
	zd->by[free_slot] = by;
	return px;
}

/* The window's pixels inside the world, [IA, IB) x [JA, JB), through
 * the cache's blocks. */
static int read_cached(struct zoomdem *zd, int z, int64_t x0, int64_t y0,
                       int64_t ia, int64_t ib, int64_t ja, int64_t jb,
                       float *out, size_t stride)
{
	const int64_t B = ZOOMDEM_BLOCK;
	for (int64_t by = ja / B; by * B < jb; by++)
		for (int64_t bx = ia / B; bx * B < ib; bx++) {
			const float *px = cached_block(zd, z, bx, by);
			if (!px)
				return -1;
			int64_t c0 = bx * B > ia ? bx * B : ia;
			int64_t c1 = (bx + 1) * B < ib ? (bx + 1) * B : ib;
			int64_t r0 = by * B > ja ? by * B : ja;
			int64_t r1 = (by + 1) * B < jb ? (by + 1) * B : jb;
			for (int64_t r = r0; r < r1; r++)
				memcpy(out + (size_t)(r - y0) * stride + (size_t)(c0 - x0),
				       px + (size_t)(r - by * B) * B + (size_t)(c0 - bx * B),
				       sizeof(float) * (size_t)(c1 - c0));
		}
	return 0;
}

int zoomdem_read(struct zoomdem *zd, int z, int64_t x0, int64_t y0, int w,
                 int h, float *out, size_t stride)
{
	if (z < 0 || z > WEBMERC_MAX_ZOOM) {
		error_set("zoom %d: 0 to %d", z, WEBMERC_MAX_ZOOM);
		return -1;
	}
	for (int j = 0; j < h; j++)
		for (int i = 0; i < w; i++)
			out[(size_t)j * stride + (size_t)i] = NAN;
	/* The part of the window inside the world, in blocks. */
	int64_t n = (int64_t)zd->tile_size << z;
	int64_t ia = x0 > 0 ? x0 : 0, ib = x0 + w < n ? x0 + w : n;
	int64_t ja = y0 > 0 ? y0 : 0, jb = y0 + h < n ? y0 + h : n;
	if (zd->nslots > 0 && ia < ib && ja < jb)
		return read_cached(zd, z, x0, y0, ia, ib, ja, jb, out, stride);
	for (int64_t by = ja; by < jb; by += ZOOMDEM_BLOCK)
		for (int64_t bx = ia; bx < ib; bx += ZOOMDEM_BLOCK) {
			int bw = (int)(ib - bx < ZOOMDEM_BLOCK ? ib - bx : ZOOMDEM_BLOCK);
			int bh = (int)(jb - by < ZOOMDEM_BLOCK ? jb - by : ZOOMDEM_BLOCK);
			float *o = out + (size_t)(by - y0) * stride + (size_t)(bx - x0);
			if (read_block(zd, z, bx, by, bw, bh, o, stride) != 0)
				return -1;
		}
	return 0;
}
