/* webmerc.h - the web map's zoom grids in Web Mercator (EPSG:3857) and
 * where a DEM falls on them (method.md section 13).
 *
 * Zoom z of tile size T cuts the square world of side 2 pi a (a = 6378137
 * m, the sphere of EPSG:3857) into 2^z x 2^z tiles of T x T pixels.  Pixel
 * column i of grid(z) spans X = -O + i res(z) .. -O + (i + 1) res(z) and
 * pixel row j spans Y = O - j res(z) .. O - (j + 1) res(z), O = pi a: row
 * 0 is the northern edge, as in the XYZ tile scheme (x east, y south).
 * Pixel and tile indices are int64_t: at zoom 30 with 512-pixel tiles a
 * row of the world has 2^39 pixels. */
#ifndef WEBMERC_H
#define WEBMERC_H

#include <stdint.h>

#include <gdal.h>
#include <ogr_srs_api.h>

#define WEBMERC_A 6378137.0                  /* sphere radius, metres */
#define WEBMERC_ORIGIN 20037508.342789244    /* pi a: half the world's side */
#define WEBMERC_MAX_ZOOM 30

/* Tolerance of the native zoom's "at least" (webmerc_native_zoom). */
#define WEBMERC_NATIVE_TOL 0.01

/* Metres per pixel of zoom Z with tiles of T pixels: 2 pi a / (T 2^z). */
double webmerc_res(int z, int tile_size);

/* X of the western edge of pixel column I of grid(Z), Y of the northern
 * edge of pixel row J (fractional indices give points inside pixels). */
double webmerc_col_x(int z, int tile_size, double i);
double webmerc_row_y(int z, int tile_size, double j);

/* Longitude and latitude (degrees, read on WGS 84) of the EPSG:3857 point
 * (X, Y): lon = X / a, lat = atan(sinh(Y / a)), the spherical inverse. */
void webmerc_lonlat(double x, double y, double *lon, double *lat);

/* A DEM's place on the zoom grids. */
struct webmerc_plan {
	int tile_size;                 /* T: 256 or 512 */
	/* The DEM's extent in EPSG:3857 metres, clipped to the world. */
	double xmin, ymin, xmax, ymax;
	/* The same extent in degrees (MBTiles bounds): webmerc_lonlat of its
	 * corners. */
	double west, south, east, north;
	double lat_c;                  /* latitude of the DEM's centre, degrees */
	double ground;                 /* its ground pixel size there, metres */
	int zn;                        /* native zoom */
	int zmin;                      /* default lowest zoom */
};

/* A range of whole tiles of zoom Z, inclusive, XYZ indices (y from the
 * north). */
struct webmerc_range {
	int z;
	int64_t x0, y0, x1, y1;
};

/* The DEM's extent in EPSG:3857: its outline (the edges of its outer
 * pixels, SAMPLES points per edge, at least one per pixel up to 4096)
 * transformed with OCTTransform, the bounding box of the points that
 * transform (a projection's extremes lie on the outline), clipped to
 * [-O, O]^2.  Fails when the DEM has no CRS, a rotated geotransform, or no
 * point of its outline transforms. */
int webmerc_dem_extent(GDALDatasetH ds, double ext[4]);

/* Latitude (degrees, WGS 84) of the DEM's centre, the middle of its
 * geotransformed extent. */
int webmerc_dem_centre_lat(GDALDatasetH ds, double *lat);

/* The native zoom: the largest z <= WEBMERC_MAX_ZOOM with
 * res(z) cos(lat_c) (1 + WEBMERC_NATIVE_TOL) >= GROUND, 0 when none.  The
 * tolerance lets a raster already on a zoom's grid get that zoom: its
 * ground pixel size, measured on WGS 84's ellipsoid, differs from the
 * sphere's res(z) cos(lat) by at most 0.7 %. */
int webmerc_native_zoom(double ground, double lat_c, int tile_size);

/* The default lowest zoom: the largest z <= ZN at which the extent's
 * larger side is at most one tile's side, T res(z) (the DEM fits in one
 * tile); 0 when none. */
int webmerc_fit_zoom(const double ext[4], int tile_size, int zn);

/* The whole tiles of zoom Z that cover the extent EXT (xmin, ymin, xmax,
 * ymax; at least one tile). */
void webmerc_tile_range(const double ext[4], int z, int tile_size,
                        struct webmerc_range *r);

/* The z factor's gain at zoom Z: E^max(0, zn - z). */
double webmerc_zoom_gain(double e, int zn, int z);

/* The DEM's ground pixel size at its centre (method.md section 1: the
 * spacing's reference, the finer direction of the centre row) of a raster
 * with geotransform GT, HEIGHT rows and CRS SRS. */
int webmerc_ground_pixel(const double gt[6], int height,
                         OGRSpatialReferenceH srs, double *ground);

/* All of the above for tile size T: extent, centre latitude, ground pixel
 * size (GROUND > 0 given, else webmerc_ground_pixel), zn and zmin. */
int webmerc_plan(GDALDatasetH ds, int tile_size, double ground,
                 struct webmerc_plan *p);

/* The EPSG:3857 bounds (xmin, ymin, xmax, ymax) of tile (Z, X, Y). */
void webmerc_tile_bounds(int z, int64_t x, int64_t y, double b[4]);

#endif
