/* zoomdem_tool - DEM(z) of a DEM as a GeoTIFF, for the shell tests that
 * compare it with gdalwarp.
 *
 *   zoomdem_tool plan DEM T
 *       prints "zn ZN zmin ZMIN lat_c LAT ground G" and the extent
 *   zoomdem_tool range DEM Z T
 *       prints the pixel window of the whole tiles covering the DEM at
 *       zoom Z and its EPSG:3857 bounds: "X0 Y0 W H XMIN YMIN XMAX YMAX"
 *   zoomdem_tool read DEM Z T X0 Y0 W H OUT.tif
 *       writes pixels [X0, X0 + W) x [Y0, Y0 + H) of DEM(Z) to OUT.tif
 *       (Float32, nodata NaN, EPSG:3857 on grid(Z))
 *   zoomdem_tool pyramid DEM T ZMIN ZMAX
 *       reads DEM(z) of every zoom over its whole tiles, a row of tiles
 *       at a time, and prints the time and pixels per zoom
 * ZOOMDEM_THREADS in the environment: threads for zoomdem_new (1).
 */
#include <inttypes.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include <gdal.h>
#include <ogr_srs_api.h>

#include "exshade.h"
#include "webmerc.h"
#include "zoomdem.h"

static int usage(void)
{
	fprintf(stderr, "usage: zoomdem_tool plan DEM T | range DEM Z T | "
	        "read DEM Z T X0 Y0 W H OUT.tif\n");
	return 2;
}

static int write_tif(const char *path, int z, int t, int64_t x0, int64_t y0,
                     int w, int h, const float *v)
{
	GDALDriverH drv = GDALGetDriverByName("GTiff");
	GDALDatasetH ds = GDALCreate(drv, path, w, h, 1, GDT_Float32, NULL);
	if (!ds)
		return -1;
	double res = webmerc_res(z, t);
	double gt[6] = { webmerc_col_x(z, t, (double)x0), res, 0,
	                 webmerc_row_y(z, t, (double)y0), 0, -res };
	GDALSetGeoTransform(ds, gt);
	OGRSpatialReferenceH srs = OSRNewSpatialReference(NULL);
	OSRImportFromEPSG(srs, 3857);
	GDALSetSpatialRef(ds, srs);
	OSRDestroySpatialReference(srs);
	GDALRasterBandH b = GDALGetRasterBand(ds, 1);
	GDALSetRasterNoDataValue(b, NAN);
	CPLErr e = GDALRasterIO(b, GF_Write, 0, 0, w, h, (void *)v, w, h,
	                        GDT_Float32, 0, 0);
	GDALClose(ds);
	return e == CE_None ? 0 : -1;
}

int main(int argc, char **argv)
{
	if (argc < 4)
		return usage();
	GDALAllRegister();
	GDALDatasetH ds = GDALOpen(argv[2], GA_ReadOnly);
	if (!ds) {
		fprintf(stderr, "zoomdem_tool: cannot open %s\n", argv[2]);
		return 1;
	}
	int rc = 0;
	const char *th = getenv("ZOOMDEM_THREADS");
	int threads = th ? atoi(th) : 1;
	if (strcmp(argv[1], "plan") == 0) {
		struct webmerc_plan p;
		if (webmerc_plan(ds, atoi(argv[3]), 0, &p) != 0)
			goto fail;
		printf("zn %d zmin %d lat_c %.10f ground %.6f\n", p.zn, p.zmin,
		       p.lat_c, p.ground);
		printf("extent %.6f %.6f %.6f %.6f\n", p.xmin, p.ymin, p.xmax,
		       p.ymax);
		printf("bounds %.9f %.9f %.9f %.9f\n", p.west, p.south, p.east,
		       p.north);
	} else if (strcmp(argv[1], "range") == 0 && argc == 5) {
		int z = atoi(argv[3]), t = atoi(argv[4]);
		double ext[4];
		if (webmerc_dem_extent(ds, ext) != 0)
			goto fail;
		struct webmerc_range r;
		webmerc_tile_range(ext, z, t, &r);
		int64_t px = r.x0 * t, py = r.y0 * t;
		int64_t w = (r.x1 - r.x0 + 1) * t, h = (r.y1 - r.y0 + 1) * t;
		printf("%" PRId64 " %" PRId64 " %" PRId64 " %" PRId64
		       " %.9f %.9f %.9f %.9f\n", px, py, w, h,
		       webmerc_col_x(z, t, (double)px),
		       webmerc_row_y(z, t, (double)(py + h)),
		       webmerc_col_x(z, t, (double)(px + w)),
		       webmerc_row_y(z, t, (double)py));
	} else if (strcmp(argv[1], "read") == 0 && argc == 10) {
		int z = atoi(argv[3]), t = atoi(argv[4]);
		int64_t x0 = strtoll(argv[5], NULL, 10), y0 = strtoll(argv[6], NULL, 10);
		int w = atoi(argv[7]), h = atoi(argv[8]);
		float *v = malloc(sizeof(float) * (size_t)w * (size_t)h);
		struct zoomdem *zd = zoomdem_new(ds, 1, t, 0, threads);
		if (!v || !zd || zoomdem_read(zd, z, x0, y0, w, h, v, (size_t)w) != 0 ||
		    write_tif(argv[9], z, t, x0, y0, w, h, v) != 0) {
			free(v);
			zoomdem_free(zd);
			goto fail;
		}
		free(v);
		zoomdem_free(zd);
	} else if (strcmp(argv[1], "pyramid") == 0 && argc == 6) {
		int t = atoi(argv[3]), za = atoi(argv[4]), zb = atoi(argv[5]);
		double ext[4];
		struct zoomdem *zd = zoomdem_new(ds, 1, t, 0, threads);
		if (!zd || webmerc_dem_extent(ds, ext) != 0) {
			zoomdem_free(zd);
			goto fail;
		}
		for (int z = za; z <= zb; z++) {
			struct timespec t0, t1;
			clock_gettime(CLOCK_MONOTONIC, &t0);
			struct webmerc_range r;
			webmerc_tile_range(ext, z, t, &r);
			int w = (int)(r.x1 - r.x0 + 1) * t;
			float *v = malloc(sizeof(float) * (size_t)w * t);
			double valid = 0, sum = 0;
			for (int64_t ty = r.y0; ty <= r.y1 && v; ty++) {
				if (zoomdem_read(zd, z, r.x0 * t, ty * t, w, t, v,
				                 (size_t)w) != 0) {
					free(v);
					zoomdem_free(zd);
					goto fail;
				}
				for (size_t i = 0; i < (size_t)w * t; i++)
					if (v[i] == v[i]) {
						valid++;
						sum += v[i];
					}
			}
			free(v);
			clock_gettime(CLOCK_MONOTONIC, &t1);
			printf("z%d %dx%" PRId64 " px, %.0f valid, mean %.4f, %.3f s\n",
			       z, w, (r.y1 - r.y0 + 1) * t, valid, sum / valid,
			       (double)(t1.tv_sec - t0.tv_sec) +
			       1e-9 * (double)(t1.tv_nsec - t0.tv_nsec));
		}
		zoomdem_free(zd);
	} else {
		rc = usage();
	}
	GDALClose(ds);
	return rc;
fail:
	fprintf(stderr, "zoomdem_tool: %s\n", error_message());
	GDALClose(ds);
	return 1;
}
