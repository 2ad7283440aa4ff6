/* unit_webmerc.c - the zoom grids (method.md section 13) against the Web
 * Mercator formulas restated here in double, the slippy-map tile formulas,
 * the Mercator rule of section 1, and DEM(z) against an area average
 * computed here from the closed-form inverse, bit for bit across blocks,
 * strips and threads. */
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include <gdal.h>
#include <ogr_srs_api.h>

#include "exshade.h"
#include "webmerc.h"
#include "zoomdem.h"
#include "spacing.h"
#include "unit.h"

#define A 6378137.0
#define WGS84_F (1.0 / 298.257223563)
#define DEG (M_PI / 180.0)

/* Forward and inverse spherical Mercator, written the other way round
 * from webmerc.c: Y = a ln tan(pi/4 + lat/2), lat = 2 atan(e^(Y/a)) - pi/2. */
static double merc_y(double lat_deg)
{
	return A * log(tan(M_PI / 4 + lat_deg * DEG / 2));
}

static double merc_lat(double y)
{
	return (2 * atan(exp(y / A)) - M_PI / 2) / DEG;
}

/* A W x H Float32 MEM raster with geotransform GT in EPSG:EPSG, heights
 * f(c, r), NODATA where hole(c, r) (the band's nodata value). */
static double height_at(int c, int r)
{
	return 300 + 120 * sin(c * 0.11) * cos(r * 0.07) + 0.5 * c - 0.25 * r;
}

static int hole_at(int c, int r)
{
	return (c - 30) * (c - 30) + (r - 20) * (r - 20) < 60 || (c + 2 * r) % 97 == 0;
}

static GDALDatasetH mem_dem(int w, int h, const double gt[6], int epsg,
                            int holes)
{
	GDALDriverH drv = GDALGetDriverByName("MEM");
	GDALDatasetH ds = GDALCreate(drv, "", w, h, 1, GDT_Float32, NULL);
	GDALSetGeoTransform(ds, (double *)gt);
	OGRSpatialReferenceH s = OSRNewSpatialReference(NULL);
	OSRImportFromEPSG(s, epsg);
	GDALSetSpatialRef(ds, s);
	OSRDestroySpatialReference(s);
	GDALRasterBandH b = GDALGetRasterBand(ds, 1);
	float *v = malloc(sizeof(float) * (size_t)w * h);
	for (int r = 0; r < h; r++)
		for (int c = 0; c < w; c++)
			v[(size_t)r * w + c] = holes && hole_at(c, r) ? -9999.0f
			                                         : (float)height_at(c, r);
	if (holes)
		GDALSetRasterNoDataValue(b, -9999.0);
	if (GDALRasterIO(b, GF_Write, 0, 0, w, h, v, w, h, GDT_Float32, 0, 0) !=
	    CE_None)
		printf("# MEM raster not written\n");
	free(v);
	return ds;
}

static void case_res(void)
{
	CASE_BEGIN();
	for (int t = 256; t <= 512; t *= 2)
		for (int z = 0; z <= WEBMERC_MAX_ZOOM; z++) {
			double want = 2 * M_PI * 6378137.0 / (t * pow(2.0, z));
			if (!CHECK_REL(webmerc_res(z, t), want, 1e-15))
				break;
			CHECK_NEAR(webmerc_col_x(z, t, 0), -M_PI * A, 1e-8);
			CHECK_NEAR(webmerc_row_y(z, t, 0), M_PI * A, 1e-8);
			CHECK_NEAR(webmerc_col_x(z, t, t * pow(2.0, z)), M_PI * A, 1e-6);
			CHECK_NEAR(webmerc_row_y(z, t, t * pow(2.0, z)), -M_PI * A, 1e-6);
		}
	CHECK_NEAR(webmerc_res(0, 256), 156543.03392804097, 1e-8);
	CHECK_NEAR(webmerc_res(12, 512), 19.109257071294063, 1e-12);
	CASE_END("res(z) = 2 pi 6378137 / (T 2^z), z 0-30, T 256 and 512; the "
	         "grid's corners at +-20037508.342789244");
}

static void case_lonlat(void)
{
	CASE_BEGIN();
	for (double lat = -85; lat <= 85; lat += 2.5) {
		double lon, got;
		webmerc_lonlat(-1234567.0, merc_y(lat), &lon, &got);
		CHECK_NEAR(got, lat, 1e-11);
		CHECK_NEAR(lon, -1234567.0 / A / DEG, 1e-11);
	}
	double lon, lat;
	webmerc_lonlat(M_PI * A, M_PI * A, &lon, &lat);
	CHECK_NEAR(lon, 180, 1e-12);
	CHECK_NEAR(lat, 85.0511287798066, 1e-10);
	CASE_END("lon = X / a, lat = atan(sinh(Y / a)) against 2 atan(e^(Y/a)) "
	         "- pi/2; the world's corner at 85.0511287798 N");
}

/* Slippy-map tile of (lon, lat) at zoom z, the usual formulas. */
static void slippy(double lon, double lat, int z, int64_t *x, int64_t *y)
{
	double n = pow(2.0, z), l = lat * DEG;
	*x = (int64_t)floor((lon + 180) / 360 * n);
	*y = (int64_t)floor((1 - log(tan(l) + 1 / cos(l)) / M_PI) / 2 * n);
}

static void case_extent_and_tiles(void)
{
	/* Geographic, 1.3 x 0.9 degrees, 0.01-degree pixels. */
	double gt[6] = { -80.05, 0.01, 0, 44.15, 0, -0.01 };
	GDALDatasetH ds = mem_dem(130, 90, gt, 4326, 0);
	double ext[4];
	CASE_BEGIN();
	if (CHECK(webmerc_dem_extent(ds, ext) == 0, "%s", error_message())) {
		CHECK_NEAR(ext[0], -80.05 * DEG * A, 1e-6);
		CHECK_NEAR(ext[2], -78.75 * DEG * A, 1e-6);
		CHECK_NEAR(ext[1], merc_y(43.25), 1e-6);
		CHECK_NEAR(ext[3], merc_y(44.15), 1e-6);
		for (int z = 0; z <= 16; z++) {
			struct webmerc_range r;
			int64_t x0, y0, x1, y1;
			webmerc_tile_range(ext, z, 256, &r);
			slippy(-80.05, 44.15, z, &x0, &y0);
			slippy(-78.75, 43.25, z, &x1, &y1);
			CHECK_INT(r.x0, x0);
			CHECK_INT(r.y0, y0);
			CHECK_INT(r.x1, x1);
			CHECK_INT(r.y1, y1);
			double b[4];
			webmerc_tile_bounds(z, r.x0, r.y0, b);
			CHECK(b[0] <= ext[0] && b[3] >= ext[3] && b[2] > ext[0] &&
			      b[1] < ext[3], "z%d: tile %lld %lld misses the NW corner",
			      z, (long long)r.x0, (long long)r.y0);
		}
	}
	GDALClose(ds);
	CASE_END("a geographic DEM's extent is the Mercator of its corners; its "
	         "tiles at z0-16 are the slippy-map tiles of its corners");
}

/* Ground size of a parallel's arc and the meridian arc (as in
 * unit_spacing.c: N cos(lat) dlon, and Simpson's rule on M). */
static double parallel_arc(double lat, double dlon)
{
	double e2 = WGS84_F * (2 - WGS84_F), s = sin(lat * DEG);
	return A / sqrt(1 - e2 * s * s) * cos(lat * DEG) * dlon * DEG;
}

static double meridian_arc(double lat1, double lat2)
{
	double e2 = WGS84_F * (2 - WGS84_F), h = (lat2 - lat1) * DEG / 2000;
	double s = 0;
	for (int i = 0; i <= 2000; i++) {
		double p = lat1 * DEG + i * h, sp = sin(p);
		double m = A * (1 - e2) / pow(1 - e2 * sp * sp, 1.5);
		s += m * (i == 0 || i == 2000 ? 1 : i % 2 ? 4 : 2);
	}
	return s * h / 3;
}

static void case_native_zoom(void)
{
	/* 30" at 43.5 N (n43's grid): ground = the finer direction, the
	 * parallel's 674 m; res(z) cos(43.5) >= 674 m / 1.01 first at z7. */
	double gt[6] = { -80.0, 1.0 / 120, 0, 44.0, 0, -1.0 / 120 };
	GDALDatasetH ds = mem_dem(120, 120, gt, 4326, 0);
	struct webmerc_plan p;
	CASE_BEGIN();
	if (CHECK(webmerc_plan(ds, 256, 0, &p) == 0, "%s", error_message())) {
		double ground = parallel_arc(43.5 - 1.0 / 240, 1.0 / 120);
		CHECK_REL(p.ground, ground, 1e-6);
		CHECK_NEAR(p.lat_c, 43.5, 1e-12);
		int zn = (int)floor(log2(2 * M_PI * A * cos(43.5 * DEG) * 1.01 /
		                         (256 * ground)));
		CHECK_INT(p.zn, zn);
		CHECK_INT(p.zn, 7);
		double side = fmax(p.xmax - p.xmin, p.ymax - p.ymin);
		int zmin = (int)floor(log2(2 * M_PI * A / side));
		CHECK_INT(p.zmin, zmin < zn ? zmin : zn);
		CHECK_NEAR(p.west, -80.0, 1e-9);
		CHECK_NEAR(p.north, 44.0, 1e-9);
		CHECK_NEAR(p.east, -79.0, 1e-9);
		CHECK_NEAR(p.south, 43.0, 1e-9);
		struct webmerc_plan q;
		webmerc_plan(ds, 512, 0, &q);
		CHECK_INT(q.zn, zn - 1);
	}
	GDALClose(ds);
	CHECK_INT(webmerc_native_zoom(1e9, 0, 256), 0);
	CHECK_INT(webmerc_native_zoom(1e-9, 0, 256), WEBMERC_MAX_ZOOM);
	CASE_END("native zoom of 30\" at 43.5 N: 7 at 256 (6 at 512), "
	         "floor(log2(2 pi a cos(lat) 1.01 / (T ground))); default lowest "
	         "zoom where the DEM fits in a tile");
}

static void case_mercator_rule(void)
{
	/* An EPSG:3857 raster on the z10 grid (152.87 m pixels) at 60 N: on
	 * the ground its pixels are half as wide, and its native zoom is
	 * z10, its own. */
	int z = 10, h = 64;
	double res = webmerc_res(z, 256);
	double y0 = webmerc_row_y(z, 256, floor((M_PI * A - merc_y(60.0)) / res));
	double x0 = webmerc_col_x(z, 256, 1000);
	double gt[6] = { x0, res, 0, y0, 0, -res };
	OGRSpatialReferenceH srs = OSRNewSpatialReference(NULL);
	OSRImportFromEPSG(srs, 3857);
	struct spacing *s = spacing_new(gt, h, srs, 0);
	CASE_BEGIN();
	if (CHECK(s != NULL, "%s", error_message())) {
		CHECK_INT(s->kind, SPACING_MERCATOR);
		for (int r = 0; r < h; r += 9) {
			double yc = y0 - (r + 0.5) * res;
			double lat = merc_lat(yc);
			double dlon = res / A / DEG;
			CHECK_REL(s->dx[r], parallel_arc(lat, dlon), 1e-9);
			double l0 = merc_lat(y0 - r * res), l1 = merc_lat(y0 - (r + 1) * res);
			CHECK_REL(s->dy[r], meridian_arc(l1, l0), 1e-9);
			CHECK_NEAR(s->dx[r] / res, cos(lat * DEG), 0.004);
		}
		spacing_free(s);
	}
	s = spacing_new(gt, h, srs, 1.0);
	if (CHECK(s != NULL, "%s", error_message())) {
		CHECK_INT(s->kind, SPACING_SCALE);
		CHECK_NEAR(s->dx[0], res, 1e-9);
		spacing_free(s);
	}
	GDALDatasetH ds = mem_dem(200, h, gt, 3857, 0);
	struct webmerc_plan p;
	if (CHECK(webmerc_plan(ds, 256, 0, &p) == 0, "%s", error_message()))
		CHECK_INT(p.zn, z);
	GDALClose(ds);
	OSRDestroySpatialReference(srs);
	CASE_END("Mercator rule: an EPSG:3857 raster at 60 N spaced as in "
	         "degrees on WGS 84 (dx = N cos(lat) dlon, dy the meridian arc), "
	         "half its projected width; -s turns it off; native zoom its own");
}

static void case_gain(void)
{
	CASE_BEGIN();
	double e = pow(2.0, 0.3);
	CHECK_REL(webmerc_zoom_gain(e, 12, 8), pow(2.0, 1.2), 1e-15);
	CHECK_REL(webmerc_zoom_gain(e, 12, 11), e, 1e-15);
	CHECK_NEAR(webmerc_zoom_gain(e, 12, 12), 1, 0);
	CHECK_NEAR(webmerc_zoom_gain(e, 12, 14), 1, 0);
	CASE_END("z factor gain E^max(0, zn - z): 2^1.2 four zooms below native");
}

/* DEM(z) of a geographic raster restated: the pixel's corners by the
 * closed-form inverse, the cells' weights their overlaps with the window
 * (GDAL's weights are these, up to a factor per axis where the window is
 * one cell, which the normalisation removes). */
static double ref_pixel(GDALDatasetH ds, const float *v, int w, int h,
                        const double gt[6], int z, int64_t i, int64_t j)
{
	(void)ds;
	double res = 2 * M_PI * A / (256 * pow(2.0, z));
	double lon0 = (-M_PI * A + i * res) / A / DEG;
	double lon1 = (-M_PI * A + (i + 1) * res) / A / DEG;
	double lat0 = merc_lat(M_PI * A - j * res);
	double lat1 = merc_lat(M_PI * A - (j + 1) * res);
	double sx0 = (lon0 - gt[0]) / gt[1], sx1 = (lon1 - gt[0]) / gt[1];
	double sy0 = (lat0 - gt[3]) / gt[5], sy1 = (lat1 - gt[3]) / gt[5];
	double sum = 0, wsum = 0;
	for (int r = (int)floor(sy0); r < ceil(sy1); r++) {
		double oy = fmin(r + 1, sy1) - fmax(r, sy0);
		if (r < 0 || r >= h || !(oy > 0))
			continue;
		for (int c = (int)floor(sx0); c < ceil(sx1); c++) {
			double ox = fmin(c + 1, sx1) - fmax(c, sx0);
			if (c < 0 || c >= w || !(ox > 0) || hole_at(c, r))
				continue;
			sum += ox * oy * v[(size_t)r * w + c];
			wsum += ox * oy;
		}
	}
	return wsum > 0 ? sum / wsum : NAN;
}

static void case_zoomdem_reference(void)
{
	/* 0.002-degree pixels (about 180 x 220 m) at 45 N: z8-z9 average many
	 * cells, z10 a few, z12-z13 split each cell. */
	int w = 160, h = 120;
	double gt[6] = { 7.013, 0.002, 0, 45.117, 0, -0.002 };
	GDALDatasetH ds = mem_dem(w, h, gt, 4326, 1);
	float *v = malloc(sizeof(float) * (size_t)w * h);
	for (int r = 0; r < h; r++)
		for (int c = 0; c < w; c++)
			v[(size_t)r * w + c] = (float)height_at(c, r);
	struct zoomdem *zd = zoomdem_new(ds, 1, 256, 0, 1);
	double ext[4];
	webmerc_dem_extent(ds, ext);
	CASE_BEGIN();
	long checked = 0, valid = 0;
	double worst = 0;
	for (int z = 8; z <= 13 && zd; z++) {
		struct webmerc_range r;
		webmerc_tile_range(ext, z, 256, &r);
		int64_t px = r.x0 * 256, py = r.y0 * 256;
		int tw = (int)(r.x1 - r.x0 + 1) * 256, th = (int)(r.y1 - r.y0 + 1) * 256;
		float *out = malloc(sizeof(float) * (size_t)tw * th);
		if (!CHECK(zoomdem_read(zd, z, px, py, tw, th, out, (size_t)tw) == 0,
		           "%s", error_message())) {
			free(out);
			break;
		}
		for (int j = 0; j < th; j += 3)
			for (int i = 0; i < tw; i += 3) {
				double want = ref_pixel(ds, v, w, h, gt, z, px + i, py + j);
				float got = out[(size_t)j * tw + i];
				checked++;
				if (!CHECK(isnan(want) == isnan(got), "z%d pixel %lld %lld: "
				           "%g, expected %g", z, (long long)(px + i),
				           (long long)(py + j), got, want)) {
					j = th;
					break;
				}
				if (isnan(want))
					continue;
				valid++;
				worst = fmax(worst, fabs(got - want));
				if (!CHECK_NEAR(got, want, 1e-4 + 1e-6 * fabs(want))) {
					j = th;
					break;
				}
			}
		free(out);
	}
	CHECK(valid > 10000, "only %ld valid pixels checked", valid);
	zoomdem_free(zd);
	free(v);
	GDALClose(ds);
	CASE_END("DEM(z) of a geographic DEM with holes, z8-z13: the area "
	         "average by the closed-form inverse (%ld pixels, %ld valid, "
	         "max diff %.2g m), nodata where no cell is valid", checked,
	         valid, worst);
}

/* Bits of DEM(z) over [X0, X0 + W) x [Y0, Y0 + H) read by ZD. */
static float *read_window(struct zoomdem *zd, int z, int64_t x0, int64_t y0,
                          int w, int h)
{
	float *out = malloc(sizeof(float) * (size_t)w * h);
	if (out && zoomdem_read(zd, z, x0, y0, w, h, out, (size_t)w) != 0) {
		free(out);
		return NULL;
	}
	return out;
}

static void case_zoomdem_blocks(int epsg, double x0, double y0,
                                const char *what)
{
	/* A UTM raster (the transform is not separable: every corner is
	 * PROJ's) with holes, read as one window and again in pieces of
	 * every size and offset, with 1-row source strips, and on 2
	 * threads: the same bits. */
	int w = 300, h = 260;
	double gt[6] = { x0, 30, 0, y0, 0, -30 };
	GDALDatasetH ds = mem_dem(w, h, gt, epsg, 1);
	struct zoomdem *a = zoomdem_new(ds, 1, 256, 0, 1);
	struct zoomdem *b = zoomdem_new(ds, 1, 256, 64, 1);   /* 1-row strips */
	struct zoomdem *c = zoomdem_new(ds, 1, 256, 0, 2);
	/* Blocks kept: 3 of them (most reads evict), and 64 MiB (none). */
	struct zoomdem *d = zoomdem_new(ds, 1, 256, 0, 1);
	struct zoomdem *e = zoomdem_new(ds, 1, 256, 0, 2);
	double ext[4];
	webmerc_dem_extent(ds, ext);
	CASE_BEGIN();
	CHECK(d && e && zoomdem_set_cache(d, 3 * 256 * 256 * sizeof(float)) == 0 &&
	      zoomdem_set_cache(e, (size_t)64 << 20) == 0, "%s", error_message());
	long pieces = 0, differ = 0;
	int z = 13;
	struct webmerc_range r;
	webmerc_tile_range(ext, z, 256, &r);
	int64_t px = r.x0 * 256 - 40, py = r.y0 * 256 - 40;
	int tw = (int)(r.x1 - r.x0 + 1) * 256 + 80;
	int th = (int)(r.y1 - r.y0 + 1) * 256 + 80;
	float *whole = a && b && c ? read_window(a, z, px, py, tw, th) : NULL;
	CHECK(whole != NULL, "%s", error_message());
	long valid = 0;
	for (size_t k = 0; whole && k < (size_t)tw * th; k++)
		valid += !isnan(whole[k]);
	CHECK(valid > 50000, "only %ld valid pixels", valid);
	unsigned seed = 12345;
	for (int n = 0; whole && d && e && n < 100; n++) {
		seed = seed * 1103515245u + 12345u;
		int pw = 1 + (int)(seed >> 8) % 300;
		seed = seed * 1103515245u + 12345u;
		int ph = 1 + (int)(seed >> 8) % 300;
		seed = seed * 1103515245u + 12345u;
		int ox = (int)(seed >> 8) % (tw - pw + 1);
		seed = seed * 1103515245u + 12345u;
		int oy = (int)(seed >> 8) % (th - ph + 1);
		struct zoomdem *zd = n % 5 == 0 ? a : n % 5 == 1 ? b : n % 5 == 2 ? c
		                   : n % 5 == 3 ? d : e;
		float *part = read_window(zd, z, px + ox, py + oy, pw, ph);
		if (!CHECK(part != NULL, "%s", error_message()))
			break;
		for (int j = 0; j < ph; j++)
			differ += memcmp(part + (size_t)j * pw,
			                 whole + (size_t)(oy + j) * tw + ox,
			                 sizeof(float) * (size_t)pw) != 0;
		pieces++;
		free(part);
	}
	CHECK(differ == 0, "%ld rows of pieces differ from the whole", differ);
	/* Across the world's edge at z1: outside NaN, inside the same. */
	float *w1 = read_window(a, 1, 0, 0, 512, 512);
	float *e1 = read_window(e, 1, -7, -5, 530, 520);
	if (CHECK(w1 && e1, "%s", error_message())) {
		long bad = 0;
		for (int j = 0; j < 520; j++)
			for (int i = 0; i < 530; i++) {
				int gi = i - 7, gj = j - 5;
				float g = e1[(size_t)j * 530 + i];
				if (gi < 0 || gj < 0 || gi >= 512 || gj >= 512)
					bad += !isnan(g);
				else
					bad += memcmp(&g, &w1[(size_t)gj * 512 + gi], 4) != 0;
			}
		CHECK(bad == 0, "%ld pixels differ across the world's edge", bad);
	}
	free(w1);
	free(e1);
	free(whole);
	zoomdem_free(a);
	zoomdem_free(b);
	zoomdem_free(c);
	zoomdem_free(d);
	zoomdem_free(e);
	GDALClose(ds);
	CASE_END("DEM(z) of %s bit for bit: %ld random windows (1-300 px, "
	         "1-row strips, 2 threads, through a cache of 3 blocks and of "
	         "64 MiB) equal the one window; outside the world NaN", what,
	         pieces);
}

static void case_errors(void)
{
	double gt[6] = { 0, 1, 0, 0, 0, -1 };
	GDALDriverH drv = GDALGetDriverByName("MEM");
	GDALDatasetH ds = GDALCreate(drv, "", 10, 10, 1, GDT_Float32, NULL);
	GDALSetGeoTransform(ds, gt);
	CASE_BEGIN();
	struct zoomdem *zd = zoomdem_new(ds, 1, 256, 0, 1);
	CHECK(zd == NULL, "a raster without a CRS is refused");
	CHECK(strstr(error_message(), "no CRS") != NULL, "%s", error_message());
	double ext[4];
	CHECK(webmerc_dem_extent(ds, ext) != 0, "no extent without a CRS");
	zd = zoomdem_new(ds, 2, 256, 0, 1);
	CHECK(zd == NULL && strstr(error_message(), "band 2") != NULL, "%s",
	      error_message());
	CHECK(zoomdem_new(ds, 1, 300, 0, 1) == NULL, "tile size 300 refused");
	GDALClose(ds);
	CASE_END("errors: no CRS, a missing band, a tile size other than 256 "
	         "and 512");
}

int main(void)
{
	GDALAllRegister();
	case_res();
	case_lonlat();
	case_extent_and_tiles();
	case_native_zoom();
	case_mercator_rule();
	case_gain();
	case_zoomdem_reference();
	case_zoomdem_blocks(32633, 480000, 5010000, "UTM 33N");
	/* NAD27 to WGS 84 has several candidate operations, which GDAL
	 * chooses among by the mean of each batch of points. */
	case_zoomdem_blocks(26717, 480000, 4010000, "NAD27 / UTM 17N");
	case_errors();
	return unit_exit();
}
