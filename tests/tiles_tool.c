/* tiles_tool - a pyramid of grey height tiles of a DEM, for the
 * shell tests of the tile outputs (MBTiles, XYZ folders, merging).
 *
 *   tiles_tool pyramid DEM OUT T ZMIN ZMAX FORMAT [Z X0 Y0 X1 Y1]
 *       every zoom's tiles of DEM(z) as grey + alpha (heights from the
 *       DEM's least to its largest as 1..255, nodata transparent; empty
 *       tiles left out) into OUT (.mbtiles or a folder), in the order
 *       zoom, y, x; with Z X0 Y0 X1 Y1 only that block of tiles (the
 *       metadata stays the whole pyramid's)
 *   tiles_tool merge OUT PARTS...
 *   tiles_tool mosaic DEM OUT.tif T Z
 *       the same grey of zoom Z's whole tiles as one GeoTIFF (EPSG:3857,
 *       band 1 grey, band 2 alpha)
 * TILES_TOOL_KILL_AFTER=N in the environment: SIGKILL itself after N
 * tiles, to leave an interrupted run.
 */
#include <inttypes.h>
#include <math.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <stdbool.h>
#include <string.h>

#include <gdal.h>
#include <ogr_srs_api.h>

#include "exshade.h"
#include "mbtiles.h"
#include "tileimage.h"
#include "tileout.h"
#include "webmerc.h"
#include "zoomdem.h"

static int usage(void)
{
	fprintf(stderr, "usage: tiles_tool pyramid DEM OUT T ZMIN ZMAX FORMAT "
	        "[Z X0 Y0 X1 Y1] | merge OUT PARTS... | mosaic DEM OUT.tif T Z\n");
	return 2;
}

/* Grey and alpha of height V between LO and HI. */
static void grey(float v, double lo, double hi, unsigned char *p)
{
	if (v != v) {
		p[0] = p[1] = 0;
		return;
	}
	double g = hi > lo ? (v - lo) / (hi - lo) : 0.5;
	p[0] = (unsigned char)(1 + lround(fmin(fmax(g, 0), 1) * 254));
	p[1] = 255;
}

/* Band of tile rows: DEM(z) of tiles X0..X1 of tile row TY as grey. */
static int grey_band(struct zoomdem *zd, int z, int t, int64_t x0, int64_t x1,
                     int64_t ty, double lo, double hi, float *v,
                     unsigned char *ga)
{
	int w = (int)(x1 - x0 + 1) * t;
	if (zoomdem_read(zd, z, x0 * t, ty * t, w, t, v, (size_t)w) != 0)
		return -1;
	for (size_t i = 0; i < (size_t)w * t; i++)
		grey(v[i], lo, hi, ga + 2 * i);
	return 0;
}

static int pyramid(GDALDatasetH ds, const char *dem, const char *out, int t,
                   int za, int zb, const char *fmt, const int64_t *block)
{
	enum tileimage_format f;
	struct webmerc_plan p;
	if (tileimage_format_parse(fmt, &f) != 0 || webmerc_plan(ds, t, 0, &p) != 0)
		return -1;
	double mm[2];
	GDALComputeRasterMinMax(GDALGetRasterBand(ds, 1), FALSE, mm);
	const char *base = strrchr(dem, '/') ? strrchr(dem, '/') + 1 : dem;
	struct mbtiles_meta m = {
		.name = base, .format = tileimage_format_name(f),
		.bounds = { p.west, p.south, p.east, p.north },
		.minzoom = za, .maxzoom = zb, .description = "heights as grey",
	};
	struct zoomdem *zd = zoomdem_new(ds, 1, t, 0, 1);
	struct tileout *o = zd ? tileout_create(out, &m) : NULL;
	if (!o) {
		zoomdem_free(zd);
		return -1;
	}
	const char *ka = getenv("TILES_TOOL_KILL_AFTER");
	long kill_after = ka ? atol(ka) : -1, written = 0;
	double ext[4] = { p.xmin, p.ymin, p.xmax, p.ymax };
	unsigned char *tile = malloc((size_t)t * t * 2);
	int rc = tile ? 0 : -1;
	for (int z = za; z <= zb && rc == 0; z++) {
		struct webmerc_range r;
		webmerc_tile_range(ext, z, t, &r);
		if (block) {
			if (block[0] != z)
				continue;
			r.x0 = block[1] > r.x0 ? block[1] : r.x0;
			r.y0 = block[2] > r.y0 ? block[2] : r.y0;
			r.x1 = block[3] < r.x1 ? block[3] : r.x1;
			r.y1 = block[4] < r.y1 ? block[4] : r.y1;
		}
		if (r.x1 < r.x0 || r.y1 < r.y0)
			continue;
		int w = (int)(r.x1 - r.x0 + 1) * t;
		float *v = malloc(sizeof(float) * (size_t)w * t);
		unsigned char *ga = malloc((size_t)w * t * 2);
		if (!v || !ga)
			rc = -1;
		for (int64_t ty = r.y0; ty <= r.y1 && rc == 0; ty++) {
			rc = grey_band(zd, z, t, r.x0, r.x1, ty, mm[0], mm[1], v, ga);
			for (int64_t tx = r.x0; tx <= r.x1 && rc == 0; tx++) {
				for (int j = 0; j < t; j++)
					memcpy(tile + (size_t)j * t * 2,
					       ga + ((size_t)j * w + (size_t)(tx - r.x0) * t) * 2,
					       (size_t)t * 2);
				if (tileimage_empty(tile, t, t, 2))
					continue;
				unsigned char *bytes = NULL;
				size_t n = 0;
				rc = tileimage_encode(f, tile, t, t, 2, 0, &bytes, &n);
				if (rc == 0)
					rc = tileout_put(o, z, tx, ty, bytes, n);
				free(bytes);
				if (++written == kill_after)
					raise(SIGKILL);
			}
		}
		free(v);
		free(ga);
	}
	free(tile);
	if (rc == 0)
		rc = tileout_close(o);
	else
		tileout_abort(o);
	zoomdem_free(zd);
	return rc;
}

static int mosaic(GDALDatasetH ds, const char *out, int t, int z)
{
	double ext[4], mm[2];
	if (webmerc_dem_extent(ds, ext) != 0)
		return -1;
	GDALComputeRasterMinMax(GDALGetRasterBand(ds, 1), FALSE, mm);
	struct webmerc_range r;
	webmerc_tile_range(ext, z, t, &r);
	int w = (int)(r.x1 - r.x0 + 1) * t, h = (int)(r.y1 - r.y0 + 1) * t;
	float *v = malloc(sizeof(float) * (size_t)w * t);
	unsigned char *ga = malloc((size_t)w * t * 2);
	struct zoomdem *zd = zoomdem_new(ds, 1, t, 0, 1);
	GDALDatasetH o = GDALCreate(GDALGetDriverByName("GTiff"), out, w, h, 2,
	                            GDT_Byte, NULL);
	int rc = v && ga && zd && o ? 0 : -1;
	if (o) {
		double res = webmerc_res(z, t);
		double gt[6] = { webmerc_col_x(z, t, (double)(r.x0 * t)), res, 0,
		                 webmerc_row_y(z, t, (double)(r.y0 * t)), 0, -res };
		GDALSetGeoTransform(o, gt);
		OGRSpatialReferenceH srs = OSRNewSpatialReference(NULL);
		OSRImportFromEPSG(srs, 3857);
		GDALSetSpatialRef(o, srs);
		OSRDestroySpatialReference(srs);
		GDALSetRasterColorInterpretation(GDALGetRasterBand(o, 2), GCI_AlphaBand);
	}
	for (int64_t ty = r.y0; ty <= r.y1 && rc == 0; ty++) {
		rc = grey_band(zd, z, t, r.x0, r.x1, ty, mm[0], mm[1], v, ga);
		if (rc == 0 &&
		    GDALDatasetRasterIO(o, GF_Write, 0, (int)(ty - r.y0) * t, w, t, ga,
		                        w, t, GDT_Byte, 2, NULL, 2, 2 * w, 1) != CE_None)
			rc = -1;
	}
	if (o)
		GDALClose(o);
	zoomdem_free(zd);
	free(v);
	free(ga);
	return rc;
}

int main(int argc, char **argv)
{
	if (argc < 3)
		return usage();
	GDALAllRegister();
	if (strcmp(argv[1], "merge") == 0) {
		if (mbtiles_merge(argv[2], (const char *const *)argv + 3, argc - 3) != 0) {
			fprintf(stderr, "tiles_tool: %s\n", error_message());
			return 1;
		}
		return 0;
	}
	bool pyr = strcmp(argv[1], "pyramid") == 0;
	if (!(pyr && (argc == 8 || argc == 13)) &&
	    !(strcmp(argv[1], "mosaic") == 0 && argc == 6))
		return usage();
	GDALDatasetH ds = GDALOpen(argv[2], GA_ReadOnly);
	if (!ds) {
		fprintf(stderr, "tiles_tool: cannot open %s\n", argv[2]);
		return 1;
	}
	int rc;
	if (pyr) {
		int64_t block[5];
		for (int i = 0; i < 5 && argc == 13; i++)
			block[i] = strtoll(argv[8 + i], NULL, 10);
		rc = pyramid(ds, argv[2], argv[3], atoi(argv[4]), atoi(argv[5]),
		             atoi(argv[6]), argv[7], argc == 13 ? block : NULL);
	} else
		rc = mosaic(ds, argv[3], atoi(argv[4]), atoi(argv[5]));
	GDALClose(ds);
	if (rc != 0) {
		fprintf(stderr, "tiles_tool: %s\n", error_message());
		return 1;
	}
	return 0;
}
