/* texture_ref - texture shading of a DEM file by the independent
 * double-precision restatement of method.md section 9 (ref_texture.c),
 * for comparing exshade's -m texture against; and holes punched into a
 * DEM, for the tests of the fill.
 *
 *   texture_ref [-d DETAIL] [-E ENHANCE] [-z Z] [-s S] DEM T.tif [C8.tif [C16.tif]]
 *   texture_ref -p X,Y,R DEM OUT.tif
 *   texture_ref -c TONE.tif C8.tif C16.tif
 *
 * The first writes t as Float32, and the tone c as 1 + round(254 c)
 * (Byte) and 1 + round(65534 c) (UInt16), with DEM's georeferencing.
 * Its own spacing: -s S gives |pw| S by |ph| S (and the
 * heights' unit is the scale's); else a projected CRS's linear unit
 * times |pw|, |ph|; a CRS in degrees the geodesic distances (PROJ's
 * geod_inverse on the CRS's ellipsoid) across a pixel at the latitude of
 * the middle of the extent; no CRS |pw|, |ph|.  Heights in metres (a band
 * unit of ft or us-ft converted), times Z.  The DEM must have no nodata
 * (the fill of holes is exshade's own choice).
 *
 * The second copies DEM with the pixels within R of (X, Y) (pixel
 * centres, in pixels) set to nodata (the DEM's, or -9999 declared), as
 * Float32, and prints how many it set.
 *
 * The third turns a tone written as round(65535 c) (Brown's
 * texture_image) into section 6's Byte and UInt16 encodings of c.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>
#include <unistd.h>

#include <gdal.h>
#include <geodesic.h>
#include <ogr_srs_api.h>

#include "ref_texture.h"

static int fail(const char *what, const char *path)
{
	fprintf(stderr, "texture_ref: %s %s\n", what, path);
	return 1;
}

/* Metres of one unit of the band's heights. */
static double height_unit(GDALRasterBandH b)
{
	const char *u = GDALGetRasterUnitType(b);
	if (u && (strcasecmp(u, "ft") == 0 || strcasecmp(u, "foot") == 0 ||
	          strcasecmp(u, "feet") == 0))
		return 0.3048;
	if (u && (strcasecmp(u, "us-ft") == 0 ||
	          strcasecmp(u, "US survey foot") == 0))
		return 1200.0 / 3937.0;
	return 1;
}

/* The spacing of the whole raster in metres (see the top). */
static void spacing(GDALDatasetH ds, double s, double *dx, double *dy)
{
	double gt[6];
	GDALGetGeoTransform(ds, gt);
	*dx = fabs(gt[1]);
	*dy = fabs(gt[5]);
	if (s > 0) {
		*dx *= s;
		*dy *= s;
		return;
	}
	const char *wkt = GDALGetProjectionRef(ds);
	if (!wkt || !*wkt)
		return;
	OGRSpatialReferenceH srs = OSRNewSpatialReference(wkt);
	if (OSRIsGeographic(srs)) {
		OGRErr e;
		double a = OSRGetSemiMajor(srs, &e), inv = OSRGetInvFlattening(srs, &e);
		double lat = gt[3] + gt[5] * GDALGetRasterYSize(ds) / 2.0, s12;
		struct geod_geodesic g;
		geod_init(&g, a, inv > 0 ? 1 / inv : 0);
		geod_inverse(&g, lat, 0, lat, *dx, &s12, NULL, NULL);
		double h = *dy;
		*dx = s12;
		geod_inverse(&g, lat - h / 2, 0, lat + h / 2, 0, &s12, NULL, NULL);
		*dy = s12;
	} else {
		double u = OSRGetLinearUnits(srs, NULL);
		*dx *= u > 0 ? u : 1;
		*dy *= u > 0 ? u : 1;
	}
	OSRDestroySpatialReference(srs);
}

static GDALDatasetH create(const char *path, GDALDatasetH like,
                           GDALDataType t)
{
	int w = GDALGetRasterXSize(like), h = GDALGetRasterYSize(like);
	GDALDatasetH o = GDALCreate(GDALGetDriverByName("GTiff"), path, w, h, 1,
	                            t, NULL);
	double gt[6];
	if (!o)
		return NULL;
	if (GDALGetGeoTransform(like, gt) == CE_None)
		GDALSetGeoTransform(o, gt);
	const char *wkt = GDALGetProjectionRef(like);
	if (wkt && *wkt)
		GDALSetProjection(o, wkt);
	return o;
}

static int punch(const char *spec, const char *in, const char *out)
{
	double cx, cy, r;
	if (sscanf(spec, "%lf,%lf,%lf", &cx, &cy, &r) != 3)
		return fail("-p wants X,Y,R, not", spec);
	GDALDatasetH ds = GDALOpen(in, GA_ReadOnly);
	if (!ds)
		return fail("cannot open", in);
	int w = GDALGetRasterXSize(ds), h = GDALGetRasterYSize(ds), has;
	GDALRasterBandH b = GDALGetRasterBand(ds, 1);
	double nodata = GDALGetRasterNoDataValue(b, &has);
	if (!has)
		nodata = -9999;
	float *z = malloc(sizeof *z * (size_t)w * h);
	if (!z || GDALRasterIO(b, GF_Read, 0, 0, w, h, z, w, h, GDT_Float32, 0,
	                       0) != CE_None)
		return fail("cannot read", in);
	long n = 0;
	for (int i = 0; i < h; i++)
		for (int j = 0; j < w; j++)
			if (hypot(j - cx, i - cy) <= r) {
				z[(size_t)i * w + j] = (float)nodata;
				n++;
			}
	GDALDatasetH o = create(out, ds, GDT_Float32);
	if (!o)
		return fail("cannot create", out);
	GDALRasterBandH ob = GDALGetRasterBand(o, 1);
	GDALSetRasterNoDataValue(ob, nodata);
	const char *unit = GDALGetRasterUnitType(b);
	if (unit && *unit)
		GDALSetRasterUnitType(ob, unit);
	if (GDALRasterIO(ob, GF_Write, 0, 0, w, h, z, w, h, GDT_Float32, 0, 0) !=
	    CE_None)
		return fail("cannot write", out);
	GDALClose(o);
	GDALClose(ds);
	free(z);
	printf("%ld\n", n);
	return 0;
}

/* BAND's values V (W x H) into a new GTiff PATH like DS of type T. */
static int write_tif(const char *path, GDALDatasetH ds, GDALDataType t,
                 const double *v)
{
	int w = GDALGetRasterXSize(ds), h = GDALGetRasterYSize(ds);
	GDALDatasetH o = create(path, ds, t);
	if (!o || GDALRasterIO(GDALGetRasterBand(o, 1), GF_Write, 0, 0, w, h,
	                       (void *)v, w, h, GDT_Float64, 0, 0) != CE_None)
		return fail("cannot write", path);
	GDALClose(o);
	return 0;
}

/* The Byte and UInt16 encodings of tones C (N of them) into PATHS (NULL:
 * none), in V. */
static int tones(GDALDatasetH ds, const double *c, size_t n, double *v,
                 const char *byte_path, const char *uint16_path)
{
	for (size_t i = 0; byte_path && i < n; i++)
		v[i] = ref_texture_byte(c[i]);
	if (byte_path && write_tif(byte_path, ds, GDT_Byte, v))
		return 1;
	for (size_t i = 0; uint16_path && i < n; i++)
		v[i] = 1 + lround(65534 * c[i]);
	if (uint16_path && write_tif(uint16_path, ds, GDT_UInt16, v))
		return 1;
	return 0;
}

static int convert(const char *in, const char *byte_path,
                   const char *uint16_path)
{
	GDALDatasetH ds = GDALOpen(in, GA_ReadOnly);
	if (!ds)
		return fail("cannot open", in);
	int w = GDALGetRasterXSize(ds), h = GDALGetRasterYSize(ds);
	size_t n = (size_t)w * h;
	double *c = malloc(n * sizeof *c), *v = malloc(n * sizeof *v);
	if (!c || !v || GDALRasterIO(GDALGetRasterBand(ds, 1), GF_Read, 0, 0, w,
	                             h, c, w, h, GDT_Float64, 0, 0) != CE_None)
		return fail("cannot read", in);
	for (size_t i = 0; i < n; i++)
		c[i] /= 65535;
	int rc = tones(ds, c, n, v, byte_path, uint16_path);
	GDALClose(ds);
	free(c);
	free(v);
	return rc;
}

int main(int argc, char **argv)
{
	double alpha = 2.0 / 3, enhance = 2, zf = 1, scale = 0;
	const char *hole = NULL;
	int opt, conv = 0;
	while ((opt = getopt(argc, argv, "d:E:z:s:p:c")) != -1) {
		switch (opt) {
		case 'd': alpha = atof(optarg); break;
		case 'E': enhance = atof(optarg); break;
		case 'z': zf = atof(optarg); break;
		case 's': scale = atof(optarg); break;
		case 'p': hole = optarg; break;
		case 'c': conv = 1; break;
		default: return 2;
		}
	}
	int nargs = argc - optind;
	if (nargs < 2 || nargs > 4 || ((hole || conv) && nargs != 2 + conv)) {
		fprintf(stderr, "usage: texture_ref [-d DETAIL] [-E ENHANCE] [-z Z] "
		        "[-s S] DEM T.tif [C8.tif [C16.tif]] | -p X,Y,R DEM OUT.tif "
		        "| -c TONE.tif C8.tif C16.tif\n");
		return 2;
	}
	const char *in = argv[optind], *out = argv[optind + 1];
	const char *c8 = nargs > 2 ? argv[optind + 2] : NULL;
	const char *c16 = nargs > 3 ? argv[optind + 3] : NULL;
	GDALAllRegister();
	if (hole)
		return punch(hole, in, out);
	if (conv)
		return convert(in, out, c8);
	GDALDatasetH ds = GDALOpen(in, GA_ReadOnly);
	if (!ds)
		return fail("cannot open", in);
	int w = GDALGetRasterXSize(ds), h = GDALGetRasterYSize(ds), has;
	GDALRasterBandH b = GDALGetRasterBand(ds, 1);
	double nodata = GDALGetRasterNoDataValue(b, &has);
	size_t n = (size_t)w * h;
	double *z = malloc(n * sizeof *z), *t = malloc(n * sizeof *t);
	if (!z || !t || GDALRasterIO(b, GF_Read, 0, 0, w, h, z, w, h,
	                             GDT_Float64, 0, 0) != CE_None)
		return fail("cannot read", in);
	double unit = scale > 0 ? 1 : height_unit(b), zmin = INFINITY,
	       zmax = -INFINITY;
	for (size_t i = 0; i < n; i++) {
		if (isnan(z[i]) || (has && z[i] == nodata))
			return fail("has nodata (not for the reference):", in);
		z[i] *= unit * zf;
		zmin = fmin(zmin, z[i]);
		zmax = fmax(zmax, z[i]);
	}
	double dx, dy;
	spacing(ds, scale, &dx, &dy);
	if (ref_texture(z, w, h, alpha, dx, dy, zmin, zmax, t) < 0)
		return fail("out of memory for", in);
	if (write_tif(out, ds, GDT_Float32, t))
		return 1;
	for (size_t i = 0; i < n; i++)
		t[i] = ref_texture_tone(t[i], enhance);
	int rc = tones(ds, t, n, z, c8, c16);
	GDALClose(ds);
	free(z);
	free(t);
	return rc;
}
