/* webmerc.c - zoom grids in Web Mercator and a DEM's place on them
 * (method.md section 13). */
#include <math.h>
#include <stdlib.h>

#include <cpl_error.h>
#include <ogr_srs_api.h>

#include "exshade.h"
#include "spacing.h"
#include "webmerc.h"

/* Outline points per edge at most (one per pixel below this). */
#define OUTLINE_MAX 4096

double webmerc_res(int z, int tile_size)
{
	/* 2 pi a / (T 2^z): the world's side over its pixels.  T and 2^z are
	 * powers of two, so every zoom's res is the same double scaled
	 * exactly. */
	return 2.0 * WEBMERC_ORIGIN / ((double)tile_size * ldexp(1.0, z));
}

double webmerc_col_x(int z, int tile_size, double i)
{
	return -WEBMERC_ORIGIN + i * webmerc_res(z, tile_size);
}

double webmerc_row_y(int z, int tile_size, double j)
{
	return WEBMERC_ORIGIN - j * webmerc_res(z, tile_size);
}

void webmerc_lonlat(double x, double y, double *lon, double *lat)
{
	/* The inverse of X = a lon, Y = a ln tan(pi/4 + lat/2): the
	 * Gudermannian, lat = atan(sinh(Y / a)). */
	*lon = x / WEBMERC_A * (180.0 / M_PI);
	*lat = atan(sinh(y / WEBMERC_A)) * (180.0 / M_PI);
}

void webmerc_tile_bounds(int z, int64_t x, int64_t y, double b[4])
{
	double side = 2.0 * WEBMERC_ORIGIN / ldexp(1.0, z);
	b[0] = -WEBMERC_ORIGIN + (double)x * side;
	b[2] = -WEBMERC_ORIGIN + (double)(x + 1) * side;
	b[3] = WEBMERC_ORIGIN - (double)y * side;
	b[1] = WEBMERC_ORIGIN - (double)(y + 1) * side;
}

/* The dataset's north-up geotransform and its CRS (a clone in the
 * traditional GIS axis order, x = easting or longitude, owned by the
 * caller), or -1 with a message. */
static int dataset_georef(GDALDatasetH ds, double gt[6],
                          OGRSpatialReferenceH *srs)
{
	const char *name = GDALGetDescription(ds);
	if (GDALGetGeoTransform(ds, gt) != CE_None) {
		error_set("%s: no geotransform: the raster cannot be placed on "
		          "a web map", name);
		return -1;
	}
	if (gt[2] != 0.0 || gt[4] != 0.0) {
		error_set("%s: rotated or sheared geotransform: not supported",
		          name);
		return -1;
	}
	OGRSpatialReferenceH s = GDALGetSpatialRef(ds);
	if (!s) {
		error_set("%s: no CRS: the raster cannot be placed on a web map",
		          name);
		return -1;
	}
	*srs = OSRClone(s);
	OSRSetAxisMappingStrategy(*srs, OAMS_TRADITIONAL_GIS_ORDER);
	return 0;
}

/* The coordinate transformation from FROM to the EPSG code TO (traditional
 * axis order), or NULL with a message. */
static OGRCoordinateTransformationH transform_to_epsg(OGRSpatialReferenceH from,
                                                      int to)
{
	OGRSpatialReferenceH t = OSRNewSpatialReference(NULL);
	OGRCoordinateTransformationH ct = NULL;
	CPLErrorReset();
	if (t && OSRImportFromEPSG(t, to) == OGRERR_NONE) {
		OSRSetAxisMappingStrategy(t, OAMS_TRADITIONAL_GIS_ORDER);
		ct = OCTNewCoordinateTransformation(from, t);
	}
	if (!ct) {
		const char *m = CPLGetLastErrorMsg();
		error_set("no transformation from the raster's CRS to EPSG:%d: %s",
		          to, m && *m ? m : "PROJ could not make one");
	}
	OSRDestroySpatialReference(t);
	return ct;
}

int webmerc_dem_extent(GDALDatasetH ds, double ext[4])
{
	double gt[6];
	OGRSpatialReferenceH srs;
	if (dataset_georef(ds, gt, &srs) != 0)
		return -1;
	OGRCoordinateTransformationH ct = transform_to_epsg(srs, 3857);
	OSRDestroySpatialReference(srs);
	if (!ct)
		return -1;
	int w = GDALGetRasterXSize(ds), h = GDALGetRasterYSize(ds);
	int nx = w < OUTLINE_MAX ? w : OUTLINE_MAX;
	int ny = h < OUTLINE_MAX ? h : OUTLINE_MAX;
	if (nx < 1)
		nx = 1;
	if (ny < 1)
		ny = 1;
	size_t n = 2 * (size_t)(nx + 1) + 2 * (size_t)(ny + 1);
	double *x = malloc(sizeof(double) * n), *y = malloc(sizeof(double) * n);
	int *ok = malloc(sizeof(int) * n);
	if (!x || !y || !ok) {
		free(x);
		free(y);
		free(ok);
		OCTDestroyCoordinateTransformation(ct);
		error_set("out of memory");
		return -1;
	}
	/* The outline in pixel coordinates: top and bottom edges, then left
	 * and right, corners included on every edge. */
	size_t k = 0;
	for (int e = 0; e < 2; e++)
		for (int i = 0; i <= nx; i++, k++) {
			double px = (double)w * i / nx, py = e ? h : 0;
			x[k] = gt[0] + px * gt[1];
			y[k] = gt[3] + py * gt[5];
		}
	for (int e = 0; e < 2; e++)
		for (int j = 0; j <= ny; j++, k++) {
			double px = e ? w : 0, py = (double)h * j / ny;
			x[k] = gt[0] + px * gt[1];
			y[k] = gt[3] + py * gt[5];
		}
	CPLPushErrorHandler(CPLQuietErrorHandler);
	OCTTransformEx(ct, (int)n, x, y, NULL, ok);
	CPLPopErrorHandler();
	OCTDestroyCoordinateTransformation(ct);
	double e0 = INFINITY, e1 = INFINITY, e2 = -INFINITY, e3 = -INFINITY;
	for (size_t i = 0; i < n; i++)
		if (ok[i] && isfinite(x[i]) && isfinite(y[i])) {
			e0 = fmin(e0, x[i]);
			e1 = fmin(e1, y[i]);
			e2 = fmax(e2, x[i]);
			e3 = fmax(e3, y[i]);
		}
	free(x);
	free(y);
	free(ok);
	const double o = WEBMERC_ORIGIN;
	ext[0] = fmax(e0, -o);
	ext[1] = fmax(e1, -o);
	ext[2] = fmin(e2, o);
	ext[3] = fmin(e3, o);
	if (!(ext[0] <= ext[2] && ext[1] <= ext[3])) {
		error_set("%s: the raster's outline does not fall on the Web "
		          "Mercator world", GDALGetDescription(ds));
		return -1;
	}
	return 0;
}

int webmerc_dem_centre_lat(GDALDatasetH ds, double *lat)
{
	double gt[6];
	OGRSpatialReferenceH srs;
	if (dataset_georef(ds, gt, &srs) != 0)
		return -1;
	OGRCoordinateTransformationH ct = transform_to_epsg(srs, 4326);
	OSRDestroySpatialReference(srs);
	if (!ct)
		return -1;
	double x = gt[0] + 0.5 * GDALGetRasterXSize(ds) * gt[1];
	double y = gt[3] + 0.5 * GDALGetRasterYSize(ds) * gt[5];
	int ok = 0;
	CPLPushErrorHandler(CPLQuietErrorHandler);
	OCTTransformEx(ct, 1, &x, &y, NULL, &ok);
	CPLPopErrorHandler();
	OCTDestroyCoordinateTransformation(ct);
	if (!ok || !isfinite(y)) {
		error_set("%s: the raster's centre has no longitude and latitude",
		          GDALGetDescription(ds));
		return -1;
	}
	*lat = y;
	return 0;
}

int webmerc_native_zoom(double ground, double lat_c, int tile_size)
{
	double c = cos(lat_c * (M_PI / 180.0)) * (1.0 + WEBMERC_NATIVE_TOL);
	int zn = 0;
	for (int z = 0; z <= WEBMERC_MAX_ZOOM; z++)
		if (webmerc_res(z, tile_size) * c >= ground)
			zn = z;
	return zn;
}

int webmerc_fit_zoom(const double ext[4], int tile_size, int zn)
{
	double side = fmax(ext[2] - ext[0], ext[3] - ext[1]);
	int zmin = 0;
	for (int z = 0; z <= zn; z++)
		if (side <= tile_size * webmerc_res(z, tile_size))
			zmin = z;
	return zmin;
}

/* Tiles [*I0, *I1] of N covering [A, B] on an axis where tile k spans
 * [k S, (k + 1) S). */
static void cover(double a, double b, double s, int64_t n, int64_t *i0,
                  int64_t *i1)
{
	double f0 = floor(a / s), f1 = ceil(b / s) - 1.0;
	f0 = fmin(fmax(f0, 0.0), (double)(n - 1));
	f1 = fmin(fmax(f1, f0), (double)(n - 1));
	*i0 = (int64_t)f0;
	*i1 = (int64_t)f1;
}

void webmerc_tile_range(const double ext[4], int z, int tile_size,
                        struct webmerc_range *r)
{
	(void)tile_size;  /* tiles are the same ground whatever their pixels */
	const double o = WEBMERC_ORIGIN;
	double side = 2.0 * o / ldexp(1.0, z);
	int64_t n = (int64_t)1 << z;
	r->z = z;
	cover(ext[0] + o, ext[2] + o, side, n, &r->x0, &r->x1);
	cover(o - ext[3], o - ext[1], side, n, &r->y0, &r->y1);
}

double webmerc_zoom_gain(double e, int zn, int z)
{
	return z < zn ? pow(e, zn - z) : 1.0;
}

int webmerc_ground_pixel(const double gt[6], int height,
                         OGRSpatialReferenceH srs, double *ground)
{
	struct spacing *s = spacing_new(gt, height, srs, 0.0);
	if (!s)
		return -1;
	*ground = s->ref;
	spacing_free(s);
	return 0;
}

int webmerc_plan(GDALDatasetH ds, int tile_size, double ground,
                 struct webmerc_plan *p)
{
	if (tile_size != 256 && tile_size != 512) {
		error_set("tile size %d: 256 or 512", tile_size);
		return -1;
	}
	double ext[4], gt[6];
	OGRSpatialReferenceH srs;
	if (webmerc_dem_extent(ds, ext) != 0 ||
	    webmerc_dem_centre_lat(ds, &p->lat_c) != 0)
		return -1;
	if (!(ground > 0)) {
		if (dataset_georef(ds, gt, &srs) != 0)
			return -1;
		int rc = webmerc_ground_pixel(gt, GDALGetRasterYSize(ds), srs,
		                              &ground);
		OSRDestroySpatialReference(srs);
		if (rc != 0)
			return -1;
	}
	p->tile_size = tile_size;
	p->xmin = ext[0];
	p->ymin = ext[1];
	p->xmax = ext[2];
	p->ymax = ext[3];
	webmerc_lonlat(ext[0], ext[1], &p->west, &p->south);
	webmerc_lonlat(ext[2], ext[3], &p->east, &p->north);
	p->ground = ground;
	p->zn = webmerc_native_zoom(ground, p->lat_c, tile_size);
	p->zmin = webmerc_fit_zoom(ext, tile_size, p->zn);
	return 0;
}
