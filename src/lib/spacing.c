/* spacing.c - ground geometry (method.md section 1). */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

#include <cpl_conv.h>
#include <cpl_error.h>
#include <geodesic.h>

#include "exshade.h"
#include "spacing.h"

void spacing_geodesic_row(double a, double f, double lat, double dlon,
                          double dlat, double *dx, double *dy)
{
	struct geod_geodesic g;
	double s12, azi1, azi2;
	geod_init(&g, a, f);
	/* East-west: two points on the row's parallel, |pw| apart. */
	double l = fmax(-90.0, fmin(90.0, lat));
	geod_inverse(&g, l, 0.0, l, dlon, &s12, &azi1, &azi2);
	*dx = s12;
	/* North-south: half a pixel either side of the centre. */
	double n = fmin(90.0, lat + dlat / 2), s = fmax(-90.0, lat - dlat / 2);
	geod_inverse(&g, s, 0.0, n, 0.0, &s12, &azi1, &azi2);
	*dy = s12;
}

enum spacing_zunit spacing_vertical_unit(const char *unit, double *metres)
{
	static const struct {
		const char *name;
		enum spacing_zunit kind;
		double metres;
	} units[] = {
		{ "m", SPACING_Z_METRE, 1.0 },
		{ "metre", SPACING_Z_METRE, 1.0 },
		{ "meter", SPACING_Z_METRE, 1.0 },
		{ "ft", SPACING_Z_FOOT, 0.3048 },
		{ "foot", SPACING_Z_FOOT, 0.3048 },
		{ "feet", SPACING_Z_FOOT, 0.3048 },
		{ "foot (International)", SPACING_Z_FOOT, 0.3048 },
		{ "us-ft", SPACING_Z_US_FOOT, 1200.0 / 3937.0 },
		{ "Foot_US", SPACING_Z_US_FOOT, 1200.0 / 3937.0 },
		{ "US survey foot", SPACING_Z_US_FOOT, 1200.0 / 3937.0 },
	};
	*metres = 1.0;
	if (!unit || !*unit)
		return SPACING_Z_NONE;
	for (size_t i = 0; i < sizeof units / sizeof units[0]; i++)
		if (strcasecmp(unit, units[i].name) == 0) {
			*metres = units[i].metres;
			return units[i].kind;
		}
	return SPACING_Z_UNKNOWN;
}

/* Whether SRS is a Mercator projection (any +proj=merc: EPSG:3857, 3395,
 * ...). */
static bool is_mercator(OGRSpatialReferenceH srs)
{
	char *p4 = NULL;
	CPLPushErrorHandler(CPLQuietErrorHandler);
	bool merc = OSRIsProjected(srs) &&
	            OSRExportToProj4(srs, &p4) == OGRERR_NONE && p4 &&
	            strstr(p4, "+proj=merc ") != NULL;
	CPLPopErrorHandler();
	CPLFree(p4);
	return merc;
}

/* The Mercator rule (method.md 1): rows are parallels, so each is spaced
 * as a raster in degrees is.  The row's edges and centre are taken back to
 * latitude, its cells' width to longitude, by the CRS's own inverse
 * (EPSG:3857's spherical one gives WGS 84 degrees), and measured by
 * geodesics on the CRS's ellipsoid: dx_r across a cell along the parallel
 * of the row's centre, dy_r along a meridian between the row's edges.
 * Returns 0, or -1 when the CRS has no ellipsoid or its inverse fails (the
 * caller then spaces the raster as projected). */
static int mercator_rows(struct spacing *s, const double gt[6], int height,
                         OGRSpatialReferenceH srs)
{
	OGRErr e1 = OGRERR_NONE, e2 = OGRERR_NONE;
	double a = OSRGetSemiMajor(srs, &e1), invf = OSRGetInvFlattening(srs, &e2);
	if (e1 != OGRERR_NONE || !(a > 0))
		return -1;
	OGRSpatialReferenceH geo = OSRCloneGeogCS(srs);
	if (!geo)
		return -1;
	OSRSetAxisMappingStrategy(geo, OAMS_TRADITIONAL_GIS_ORDER);
	OGRSpatialReferenceH src = OSRClone(srs);
	OSRSetAxisMappingStrategy(src, OAMS_TRADITIONAL_GIS_ORDER);
	CPLPushErrorHandler(CPLQuietErrorHandler);
	OGRCoordinateTransformationH ct = OCTNewCoordinateTransformation(src, geo);
	CPLPopErrorHandler();
	double rad = OSRGetAngularUnits(geo, NULL);
	double deg = rad > 0 ? rad * 180.0 / M_PI : 1.0;
	OSRDestroySpatialReference(geo);
	OSRDestroySpatialReference(src);
	if (!ct)
		return -1;
	/* Points 0..2h: the row edges (even) and centres (odd) at the western
	 * edge; 2h+1: one cell east of point 0. */
	size_t n = 2 * (size_t)height + 2;
	double *x = malloc(sizeof(double) * n), *y = malloc(sizeof(double) * n);
	int *ok = malloc(sizeof(int) * n);
	int rc = -1;
	if (x && y && ok) {
		for (size_t k = 0; k + 1 < n; k++) {
			x[k] = gt[0];
			y[k] = gt[3] + 0.5 * (double)k * gt[5];
		}
		x[n - 1] = gt[0] + gt[1];
		y[n - 1] = gt[3];
		CPLPushErrorHandler(CPLQuietErrorHandler);
		int all = OCTTransformEx(ct, (int)n, x, y, NULL, ok);
		CPLPopErrorHandler();
		for (size_t k = 0; all && k < n; k++)
			all = ok[k] && isfinite(x[k]) && isfinite(y[k]);
		if (all) {
			struct geod_geodesic g;
			s->a = a;
			s->f = invf > 0 ? 1.0 / invf : 0.0;
			geod_init(&g, s->a, s->f);
			double dlon = fabs(x[n - 1] - x[0]) * deg, s12, az1, az2;
			for (int r = 0; r < height; r++) {
				double lc = fmax(-90.0, fmin(90.0, y[2 * r + 1] * deg));
				double l0 = fmax(-90.0, fmin(90.0, y[2 * r] * deg));
				double l1 = fmax(-90.0, fmin(90.0, y[2 * r + 2] * deg));
				geod_inverse(&g, lc, 0.0, lc, dlon, &s12, &az1, &az2);
				s->dx[r] = s12;
				geod_inverse(&g, l0, 0.0, l1, 0.0, &s12, &az1, &az2);
				s->dy[r] = s12;
				if (!(s->dx[r] > 1e-6 * s->dy[r]))
					s->dx[r] = 1e-6 * s->dy[r];
			}
			rc = 0;
		}
	}
	free(x);
	free(y);
	free(ok);
	OCTDestroyCoordinateTransformation(ct);
	return rc;
}

struct spacing *spacing_new(const double gt[6], int height,
                            OGRSpatialReferenceH srs, double scale)
{
	return spacing_new_xy(gt, height, srs, scale, scale, NULL);
}

struct spacing *spacing_new_xy(const double gt[6], int height,
                               OGRSpatialReferenceH srs, double xscale,
                               double yscale, const char *zunit)
{
	struct spacing *s = calloc(1, sizeof *s);
	if (s) {
		s->dx = malloc(sizeof(double) * (size_t)height);
		s->dy = malloc(sizeof(double) * (size_t)height);
		s->fx = malloc(sizeof(double) * (size_t)height);
		s->fy = malloc(sizeof(double) * (size_t)height);
	}
	if (!s || !s->dx || !s->dy || !s->fx || !s->fy) {
		spacing_free(s);
		error_set("out of memory");
		return NULL;
	}
	s->height = height;
	s->zkind = spacing_vertical_unit(zunit, &s->zunit);
	double pw = fabs(gt[1]), ph = fabs(gt[5]);
	double cx = pw, cy = ph;
	if (xscale > 0) {
		s->kind = SPACING_SCALE;
		s->xscale = xscale;
		s->yscale = yscale;
		s->zunit = 1.0;
		cx = pw * xscale;
		cy = ph * yscale;
	} else if (srs && OSRIsGeographic(srs)) {
		s->kind = SPACING_GEOGRAPHIC;
		OGRErr e1 = OGRERR_NONE, e2 = OGRERR_NONE;
		s->a = OSRGetSemiMajor(srs, &e1);
		double invf = OSRGetInvFlattening(srs, &e2);
		if (e1 != OGRERR_NONE || !(s->a > 0)) {
			error_set("the geographic CRS has no usable ellipsoid; "
			          "give the spacing with -s");
			spacing_free(s);
			return NULL;
		}
		s->f = invf > 0 ? 1.0 / invf : 0.0;
		/* Angles of the geotransform in degrees, whatever the CRS's
		 * angular unit (degrees almost always, grads exist). */
		double rad = OSRGetAngularUnits(srs, NULL);
		double deg = rad > 0 ? rad * 180.0 / M_PI : 1.0;
		for (int r = 0; r < height; r++) {
			double lat = (gt[3] + (r + 0.5) * gt[5]) * deg;
			spacing_geodesic_row(s->a, s->f, lat, pw * deg, ph * deg,
			                     &s->dx[r], &s->dy[r]);
			/* At a pole the parallel is a point: keep Horn's division
			 * finite, the east-west slope then dominates harmlessly. */
			if (!(s->dx[r] > 1e-6 * s->dy[r]))
				s->dx[r] = 1e-6 * s->dy[r];
		}
		spacing_round(s);
		return s;
	} else if (srs && is_mercator(srs) && mercator_rows(s, gt, height, srs) == 0) {
		s->kind = SPACING_MERCATOR;
		s->unit = OSRGetLinearUnits(srs, NULL);
		spacing_round(s);
		return s;
	} else if (srs && OSRIsProjected(srs)) {
		s->kind = SPACING_PROJECTED;
		s->unit = OSRGetLinearUnits(srs, NULL);
		if (!(s->unit > 0))
			s->unit = 1.0;
		cx = pw * s->unit;
		cy = ph * s->unit;
	} else if (srs) {
		/* Local or engineering CRS: its linear unit, if it has one. */
		s->kind = SPACING_PROJECTED;
		s->unit = OSRGetLinearUnits(srs, NULL);
		if (!(s->unit > 0))
			s->unit = 1.0;
		cx = pw * s->unit;
		cy = ph * s->unit;
	} else {
		s->kind = SPACING_NONE;
		s->zunit = 1.0;
	}
	for (int r = 0; r < height; r++) {
		s->dx[r] = cx;
		s->dy[r] = cy;
	}
	spacing_round(s);
	return s;
}

void spacing_round(struct spacing *s)
{
	/* The pole cap: for the smoothing, a pixel is at least 1/CAP as wide
	 * as it is tall, and as tall as it is wide. */
	const double c = SPACING_ROUND_CAP;
	int rc = s->height / 2;
	s->ref = fmin(fmax(s->dx[rc], s->dy[rc] / c), fmax(s->dy[rc], s->dx[rc] / c));
	for (int r = 0; r < s->height; r++) {
		/* REF / dx is exactly 1 where dx is REF: square pixels keep
		 * section 3's widths to the last bit. */
		s->fx[r] = s->ref / fmax(s->dx[r], s->dy[r] / c);
		s->fy[r] = s->ref / fmax(s->dy[r], s->dx[r] / c);
	}
}

void spacing_free(struct spacing *s)
{
	if (!s)
		return;
	free(s->dx);
	free(s->dy);
	free(s->fx);
	free(s->fy);
	free(s);
}

void spacing_middle(const struct spacing *s, const double gt[6],
                    OGRSpatialReferenceH srs, double *dx, double *dy)
{
	int h = s->height, a = (h - 1) / 2, b = h / 2;
	if (s->kind == SPACING_GEOGRAPHIC) {
		double rad = OSRGetAngularUnits(srs, NULL);
		double deg = rad > 0 ? rad * 180.0 / M_PI : 1.0;
		double lat = (gt[3] + 0.5 * h * gt[5]) * deg;
		spacing_geodesic_row(s->a, s->f, lat, fabs(gt[1]) * deg,
		                     fabs(gt[5]) * deg, dx, dy);
		if (!(*dx > 1e-6 * *dy))
			*dx = 1e-6 * *dy;
		return;
	}
	*dx = (s->dx[a] + s->dx[b]) / 2;
	*dy = (s->dy[a] + s->dy[b]) / 2;
}
