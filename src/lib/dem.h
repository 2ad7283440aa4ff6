/* dem.h - reading elevation rasters through GDAL (the only input I/O). */
#ifndef DEM_H
#define DEM_H

#include <stdbool.h>
#include <gdal.h>
#include <ogr_srs_api.h>

struct dem {
	GDALDatasetH ds;
	GDALRasterBandH band;
	int width, height, band_index;
	double gt[6];           /* geotransform; identity-like when absent */
	bool has_gt;
	OGRSpatialReferenceH srs; /* NULL when the raster has no CRS */
	char *wkt;               /* CRS as WKT, "" when none (owned) */
	bool has_nodata;
	double nodata;
	GDALDataType type;
	char *unit;              /* the band's unit type, "" when none (owned) */
};

/* GDAL's dataset of the raster file PATH, read-only, or NULL with a
 * message: a folder, no such file, or not readable as WHAT ("a raster",
 * "an image"). */
GDALDatasetH dem_open_raster(const char *path, const char *what);

/* Open PATH, pick band BAND (1-based) and check that it can be shaded:
 * a real-valued band and a north-up (unrotated) geotransform. */
struct dem *dem_open(const char *path, int band);
void dem_close(struct dem *d);

/* Read the W x H window at (X0, Y0) into Z, rows STRIDE floats apart.
 * Nodata, NaN and infinite cells become NaN, so the rest of the core has
 * one "no value". */
int dem_read(struct dem *d, int x0, int y0, int w, int h, float *z,
             size_t stride);

/* Whether any cell may be nodata: a declared nodata value, or a
 * floating-point band that holds a NaN or an infinity (read once to see). */
int dem_may_have_holes(struct dem *d, bool *holes);

/* The smallest and largest height of the whole band (0, 0 when it has
 * none), reading it once. */
int dem_range(struct dem *d, double *lo, double *hi);

/* Short human description of the CRS ("EPSG:4326 WGS 84", "none"). */
const char *dem_crs_name(const struct dem *d, char *buf, size_t size);

#endif
