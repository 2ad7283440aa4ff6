/* unit_spacing.c - pixel spacing in metres (method.md section 1):
 * geodesic rows on ellipsoids against published lengths and independent
 * formulas, and spacing_new for every kind of CRS. */
#include <math.h>
#include <stdlib.h>

#include <ogr_srs_api.h>

#include "spacing.h"
#include "unit.h"

#define WGS84_A 6378137.0
#define WGS84_F (1.0 / 298.257223563)
#define DEG (M_PI / 180.0)
#define US_FOOT (1200.0 / 3937.0)

/* Independent references (no GeographicLib):
 * the meridian arc between two latitudes, by Simpson's rule on the
 * meridional radius of curvature M = a (1 - e2) / (1 - e2 sin^2)^(3/2);
 * 2000 intervals over a degree are exact to far below a micrometre. */
static double meridian_arc(double a, double f, double lat1, double lat2)
{
	double e2 = f * (2 - f), h = (lat2 - lat1) * DEG / 2000;
	double s = 0;
	for (int i = 0; i <= 2000; i++) {
		double p = lat1 * DEG + i * h, sp = sin(p);
		double m = a * (1 - e2) / pow(1 - e2 * sp * sp, 1.5);
		s += m * (i == 0 || i == 2000 ? 1 : i % 2 ? 4 : 2);
	}
	return s * h / 3;
}

/* The arc along the parallel, N cos(lat) dlon, is exact; the geodesic
 * between its ends is shorter.  The ratio geodesic / parallel arc of the
 * sphere, 2 asin(cos lat sin(dlon/2)) / (cos lat dlon), carries that over
 * to the ellipsoid to within millimetres for a degree (the ellipsoidal
 * correction to a 0.5 m shortening is of order e2 * 0.5 m). */
static double parallel_arc(double a, double f, double lat, double dlon)
{
	double e2 = f * (2 - f), s = sin(lat * DEG);
	return a / sqrt(1 - e2 * s * s) * cos(lat * DEG) * dlon * DEG;
}

static double parallel_geodesic(double a, double f, double lat, double dlon)
{
	double c = cos(lat * DEG), t = dlon * DEG;
	return parallel_arc(a, f, lat, dlon) * 2 * asin(c * sin(t / 2)) / (c * t);
}

static void case_published(void)
{
	double dx, dy;
	/* 1 degree of longitude on the equator is the equatorial arc,
	 * pi a / 180 = 111319.491 m (published to the millimetre). */
	CASE_BEGIN();
	spacing_geodesic_row(WGS84_A, WGS84_F, 0.0, 1.0, 1.0, &dx, &dy);
	CHECK_NEAR(dx, 111319.491, 1e-3);
	CHECK_NEAR(dx, M_PI * WGS84_A / 180, 1e-6);
	CASE_END("WGS84: 1 degree of longitude at the equator = 111319.491 m");

	/* 1 degree of latitude centred on LAT (LAT - 0.5 to LAT + 0.5).
	 * Published: Wikipedia's table of degree lengths (WGS84) gives
	 * 110.574 km at 0, 111.132 km at 45, 111.412 km at 60 degrees (to
	 * 0.5 m); its series 111132.92 - 559.82 cos 2p + 1.175 cos 4p
	 * - 0.0023 cos 6p gives 110574.27, 111131.75, 111412.24 m (it is low
	 * by about 3 cm); the meridian arc integrated here gives 110574.304,
	 * 111131.778, 111412.273 m, which the geodesic must match to 1 mm. */
	const double lat[3] = { 0, 45, 60 }, km[3] = { 110574, 111132, 111412 };
	for (int k = 0; k < 3; k++) {
		CASE_BEGIN();
		double p = lat[k] * DEG;
		double series = 111132.92 - 559.82 * cos(2 * p) +
		                1.175 * cos(4 * p) - 0.0023 * cos(6 * p);
		spacing_geodesic_row(WGS84_A, WGS84_F, lat[k], 1.0, 1.0, &dx, &dy);
		CHECK_NEAR(dy, km[k], 0.5);
		CHECK_NEAR(dy, series, 0.05);
		CHECK_NEAR(dy, meridian_arc(WGS84_A, WGS84_F, lat[k] - 0.5,
		                            lat[k] + 0.5), 1e-3);
		CASE_END("WGS84: 1 degree of latitude centred on %g = %.3f m",
		         lat[k], dy);
	}
	CASE_BEGIN();
	CHECK_NEAR(meridian_arc(WGS84_A, WGS84_F, -0.5, 0.5), 110574.304, 1e-3);
	CASE_END("reference meridian arc at the equator = 110574.304 m");

	/* 1 degree of longitude at 60: the parallel arc is 55800.0016 m
	 * (published 55.800 km); the geodesic between the same two points is
	 * shorter, by less than 0.6 m for one degree (Wikipedia), here about
	 * 0.53 m: 55799.470 m. */
	CASE_BEGIN();
	spacing_geodesic_row(WGS84_A, WGS84_F, 60.0, 1.0, 1.0, &dx, &dy);
	double par = parallel_arc(WGS84_A, WGS84_F, 60.0, 1.0);
	CHECK_NEAR(par, 55800.0, 0.01);
	CHECK(dx < par, "geodesic %.4f not shorter than the parallel %.4f", dx,
	      par);
	CHECK_NEAR(dx, par, 0.6);
	CHECK_NEAR(dx, parallel_geodesic(WGS84_A, WGS84_F, 60.0, 1.0), 5e-3);
	CHECK_NEAR(dx, 55799.470, 5e-3);
	CASE_END("WGS84: 1 degree of longitude at 60 = 55799.470 m (geodesic; "
	         "parallel arc 55800.002 m)");

	CASE_BEGIN();
	double dx2, dy2;
	spacing_geodesic_row(WGS84_A, WGS84_F, -60.0, 1.0, 1.0, &dx2, &dy2);
	CHECK_NEAR(dx2, dx, 1e-6);
	CHECK_NEAR(dy2, dy, 1e-6);
	spacing_geodesic_row(WGS84_A, WGS84_F, 45.0, 1.0, 1.0, &dx, &dy);
	CHECK_NEAR(dx, parallel_geodesic(WGS84_A, WGS84_F, 45.0, 1.0), 5e-3);
	CHECK_NEAR(dx, 78846.335, 5e-3);
	CASE_END("WGS84: -60 mirrors 60; 1 degree of longitude at 45 = "
	         "78846.335 m");

	/* Small pixels: the geodesic equals the radii of curvature times the
	 * angle (relative 1e-9 for 3 arc-seconds). */
	CASE_BEGIN();
	const double arcsec3 = 3.0 / 3600;
	for (double l = -80; l <= 80; l += 20) {
		spacing_geodesic_row(WGS84_A, WGS84_F, l, arcsec3, arcsec3, &dx, &dy);
		double e2 = WGS84_F * (2 - WGS84_F), s = sin(l * DEG);
		double m = WGS84_A * (1 - e2) / pow(1 - e2 * s * s, 1.5);
		CHECK_REL(dx, parallel_arc(WGS84_A, WGS84_F, l, arcsec3), 1e-9);
		CHECK_REL(dy, m * arcsec3 * DEG, 1e-9);
	}
	CASE_END("WGS84: 3 arc-second pixels = N cos(lat) dlon and M dlat "
	         "(lat -80..80, rel 1e-9)");
}

/* On a sphere (f = 0) the geodesic is the great circle: exactly
 * dx = 2 R asin(cos lat sin(dlon / 2)) and dy = R dlat. */
static void case_sphere(void)
{
	CASE_BEGIN();
	const double R = 6371000;
	const double lats[4] = { 0, 30, -47.5, 75 };
	for (int k = 0; k < 4; k++) {
		double dx, dy, l = lats[k];
		spacing_geodesic_row(R, 0.0, l, 2.0, 0.5, &dx, &dy);
		CHECK_NEAR(dx, 2 * R * asin(cos(l * DEG) * sin(1.0 * DEG)), 1e-6);
		CHECK_NEAR(dy, R * 0.5 * DEG, 1e-6);
	}
	CASE_END("sphere: great-circle dx and R dlat dy (to 1 micrometre)");
}

static OGRSpatialReferenceH epsg(int code)
{
	OGRSpatialReferenceH h = OSRNewSpatialReference(NULL);
	if (!h || OSRImportFromEPSG(h, code) != OGRERR_NONE) {
		printf("# cannot build EPSG:%d (PROJ database?)\n", code);
		if (h)
			OSRDestroySpatialReference(h);
		return NULL;
	}
	return h;
}

/* A constant spacing for every row. */
static void check_constant(const struct spacing *s, int h, double dx,
                           double dy, double tol)
{
	CHECK_INT(s->height, h);
	for (int r = 0; r < h; r++) {
		CHECK_NEAR(s->dx[r], dx, tol);
		CHECK_NEAR(s->dy[r], dy, tol);
	}
}

static void case_spacing_new(void)
{
	const double gt[6] = { 500000, 30, 0, 4100000, 0, -20 };
	struct spacing *s;

	CASE_BEGIN();
	s = spacing_new(gt, 3, NULL, 0);
	if (CHECK(s != NULL, "spacing_new failed")) {
		CHECK_INT(s->kind, SPACING_NONE);
		check_constant(s, 3, 30, 20, 0);
		spacing_free(s);
	}
	CASE_END("no CRS: SPACING_NONE, dx = |pw| = 30, dy = |ph| = 20");

	CASE_BEGIN();
	s = spacing_new(gt, 2, NULL, 2.5);
	if (CHECK(s != NULL, "spacing_new failed")) {
		CHECK_INT(s->kind, SPACING_SCALE);
		check_constant(s, 2, 75, 50, 1e-12);
		spacing_free(s);
	}
	OGRSpatialReferenceH wgs = epsg(4326);
	const double ggt[6] = { 10, 0.25, 0, 61, 0, -0.5 };
	CHECK(wgs != NULL, "EPSG:4326");
	if (wgs) {
		s = spacing_new(ggt, 4, wgs, 111120);
		if (CHECK(s != NULL, "spacing_new failed")) {
			CHECK_INT(s->kind, SPACING_SCALE);
			check_constant(s, 4, 0.25 * 111120, 0.5 * 111120, 1e-9);
			spacing_free(s);
		}
	}
	CASE_END("-s overrides: dx = |pw| * SCALE, dy = |ph| * SCALE, also "
	         "over a geographic CRS");

	CASE_BEGIN();
	OGRSpatialReferenceH utm = epsg(32633);
	CHECK(utm != NULL, "EPSG:32633");
	if (utm) {
		s = spacing_new(gt, 5, utm, 0);
		if (CHECK(s != NULL, "spacing_new failed")) {
			CHECK_INT(s->kind, SPACING_PROJECTED);
			CHECK_NEAR(s->unit, 1.0, 1e-15);
			check_constant(s, 5, 30, 20, 1e-12);
			spacing_free(s);
		}
		OSRDestroySpatialReference(utm);
	}
	CASE_END("UTM 33N (EPSG:32633, metres): dx = 30, dy = 20");

	CASE_BEGIN();
	OGRSpatialReferenceH ftus = epsg(2229);
	CHECK(ftus != NULL, "EPSG:2229");
	if (ftus) {
		const double fgt[6] = { 6e6, 10, 0, 2e6, 0, -10 };
		s = spacing_new(fgt, 3, ftus, 0);
		if (CHECK(s != NULL, "spacing_new failed")) {
			CHECK_INT(s->kind, SPACING_PROJECTED);
			CHECK_NEAR(s->unit, US_FOOT, 1e-12);
			check_constant(s, 3, 3.048006096, 3.048006096, 1e-9);
			spacing_free(s);
		}
		OSRDestroySpatialReference(ftus);
	}
	CASE_END("California V (EPSG:2229, US survey feet): 10 ft = "
	         "3.048006096 m");

	CASE_BEGIN();
	OGRSpatialReferenceH ft = epsg(2222);
	CHECK(ft != NULL, "EPSG:2222");
	if (ft) {
		const double fgt[6] = { 7e5, 5, 0, 1e6, 0, -2 };
		s = spacing_new(fgt, 1, ft, 0);
		if (CHECK(s != NULL, "spacing_new failed")) {
			CHECK_INT(s->kind, SPACING_PROJECTED);
			CHECK_NEAR(s->unit, 0.3048, 1e-15);
			check_constant(s, 1, 1.524, 0.6096, 1e-12);
			spacing_free(s);
		}
		OSRDestroySpatialReference(ft);
	}
	CASE_END("Arizona East (EPSG:2222, international feet): 5 x 2 ft = "
	         "1.524 x 0.6096 m");

	CASE_BEGIN();
	OGRSpatialReferenceH loc = OSRNewSpatialReference(NULL);
	OSRSetLocalCS(loc, "site grid");
	OSRSetLinearUnits(loc, "foot", 0.3048);
	s = spacing_new(gt, 2, loc, 0);
	if (CHECK(s != NULL, "spacing_new failed")) {
		CHECK_INT(s->kind, SPACING_PROJECTED);
		check_constant(s, 2, 30 * 0.3048, 20 * 0.3048, 1e-12);
		spacing_free(s);
	}
	OSRDestroySpatialReference(loc);
	CASE_END("local CRS in feet: its linear unit");

	/* Geographic: rows at 60.75, 60.25, 59.75, 59.25 degrees north,
	 * 0.25 x 0.5 degree pixels.  Each row against the independent
	 * references, and the trend: dx grows toward the equator (southward,
	 * with r), dy shrinks. */
	CASE_BEGIN();
	if (wgs) {
		s = spacing_new(ggt, 4, wgs, 0);
		if (CHECK(s != NULL, "spacing_new failed")) {
			CHECK_INT(s->kind, SPACING_GEOGRAPHIC);
			CHECK_NEAR(s->a, WGS84_A, 1e-6);
			CHECK_NEAR(s->f, WGS84_F, 1e-15);
			for (int r = 0; r < 4; r++) {
				double l = 61 - 0.5 * (r + 0.5);
				CHECK_NEAR(s->dx[r], parallel_geodesic(WGS84_A, WGS84_F,
				                                       l, 0.25), 2e-3);
				CHECK_NEAR(s->dy[r], meridian_arc(WGS84_A, WGS84_F,
				                                  l - 0.25, l + 0.25),
				           1e-3);
				if (r > 0) {
					CHECK(s->dx[r] > s->dx[r - 1] + 100, "dx row %d", r);
					CHECK(s->dy[r] < s->dy[r - 1], "dy row %d", r);
				}
			}
			/* row 0 (60.75): spelled out */
			CHECK_NEAR(s->dx[0], 13633.041, 2e-3);
			spacing_free(s);
		}
		/* One 1-degree row centred on 60: the published values again. */
		const double g1[6] = { 0, 1, 0, 60.5, 0, -1 };
		s = spacing_new(g1, 1, wgs, 0);
		if (CHECK(s != NULL, "spacing_new failed")) {
			CHECK_NEAR(s->dx[0], 55799.470, 5e-3);
			CHECK_NEAR(s->dy[0], 111412.273, 2e-3);
			spacing_free(s);
		}
		/* A row centred on the pole: dx stays positive and finite. */
		const double gp[6] = { 0, 1, 0, 90.5, 0, -1 };
		s = spacing_new(gp, 1, wgs, 0);
		if (CHECK(s != NULL, "spacing_new failed")) {
			CHECK(s->dx[0] > 0 && isfinite(s->dx[0]), "dx = %g",
			      s->dx[0]);
			CHECK(s->dy[0] > 0 && isfinite(s->dy[0]), "dy = %g",
			      s->dy[0]);
			spacing_free(s);
		}
	}
	CASE_END("WGS84 geographic grid (EPSG:4326): per-row geodesic dx, dy");

	/* Another ellipsoid from the CRS: NAD27 on Clarke 1866
	 * (a = 6378206.4, 1/f = 294.978698214); on the equator 0.5 degree
	 * of longitude is pi a / 360 = 55660.351 m. */
	CASE_BEGIN();
	OGRSpatialReferenceH nad27 = epsg(4267);
	CHECK(nad27 != NULL, "EPSG:4267");
	if (nad27) {
		const double ge[6] = { -80, 0.5, 0, 0.25, 0, -0.5 };
		s = spacing_new(ge, 1, nad27, 0);
		if (CHECK(s != NULL, "spacing_new failed")) {
			CHECK_INT(s->kind, SPACING_GEOGRAPHIC);
			CHECK_NEAR(s->a, 6378206.4, 1e-6);
			CHECK_NEAR(1 / s->f, 294.978698214, 1e-6);
			CHECK_NEAR(s->dx[0], M_PI * 6378206.4 / 360, 1e-6);
			CHECK_NEAR(s->dx[0], 55660.351, 1e-3);
			CHECK_NEAR(s->dy[0], meridian_arc(6378206.4,
			                                  1 / 294.978698214, -0.25,
			                                  0.25), 1e-3);
			spacing_free(s);
		}
		OSRDestroySpatialReference(nad27);
	}
	CASE_END("NAD27 (EPSG:4267): the CRS's own ellipsoid, Clarke 1866");
	if (wgs)
		OSRDestroySpatialReference(wgs);
}

/* The heights' unit from the band's unit type, as GDAL 3.11's gdaldem
 * reads it, and when spacing_new_xy applies it. */
static void case_vertical_unit(void)
{
	static const struct {
		const char *unit;
		enum spacing_zunit kind;
		double metres;
	} u[] = {
		{ NULL, SPACING_Z_NONE, 1 }, { "", SPACING_Z_NONE, 1 },
		{ "m", SPACING_Z_METRE, 1 }, { "metre", SPACING_Z_METRE, 1 },
		{ "Meter", SPACING_Z_METRE, 1 }, { "ft", SPACING_Z_FOOT, 0.3048 },
		{ "FOOT", SPACING_Z_FOOT, 0.3048 }, { "feet", SPACING_Z_FOOT, 0.3048 },
		{ "foot (International)", SPACING_Z_FOOT, 0.3048 },
		{ "us-ft", SPACING_Z_US_FOOT, 1200.0 / 3937 },
		{ "Foot_US", SPACING_Z_US_FOOT, 1200.0 / 3937 },
		{ "US survey foot", SPACING_Z_US_FOOT, 1200.0 / 3937 },
		{ "furlong", SPACING_Z_UNKNOWN, 1 }, { "meters", SPACING_Z_UNKNOWN, 1 },
	};
	CASE_BEGIN();
	for (size_t i = 0; i < sizeof u / sizeof u[0]; i++) {
		double m = -1;
		CHECK_INT(spacing_vertical_unit(u[i].unit, &m), u[i].kind);
		CHECK_NEAR(m, u[i].metres, 1e-15);
	}
	CASE_END("vertical units: m, metre, meter; ft, foot, feet, foot "
	         "(International) = 0.3048 m; us-ft, Foot_US, US survey foot = "
	         "1200/3937 m; case-insensitive; anything else unknown");

	const double gt[6] = { 500000, 30, 0, 4100000, 0, -20 };
	struct spacing *s;
	CASE_BEGIN();
	OGRSpatialReferenceH utm = epsg(32633);
	CHECK(utm != NULL, "EPSG:32633");
	if (utm) {
		s = spacing_new_xy(gt, 2, utm, 0, 0, "ft");
		if (CHECK(s != NULL, "spacing_new_xy failed")) {
			CHECK_INT(s->zkind, SPACING_Z_FOOT);
			CHECK_NEAR(s->zunit, 0.3048, 0);
			check_constant(s, 2, 30, 20, 1e-12);
			spacing_free(s);
		}
		s = spacing_new_xy(gt, 2, utm, 0, 0, "furlong");
		if (CHECK(s != NULL, "spacing_new_xy failed")) {
			CHECK_INT(s->zkind, SPACING_Z_UNKNOWN);
			CHECK_NEAR(s->zunit, 1, 0);
			spacing_free(s);
		}
		s = spacing_new_xy(gt, 2, utm, 2, 3, "us-ft");
		if (CHECK(s != NULL, "spacing_new_xy failed")) {
			CHECK_INT(s->kind, SPACING_SCALE);
			CHECK_INT(s->zkind, SPACING_Z_US_FOOT);
			CHECK_NEAR(s->zunit, 1, 0);
			CHECK_NEAR(s->xscale, 2, 0);
			CHECK_NEAR(s->yscale, 3, 0);
			check_constant(s, 2, 60, 60, 1e-12);
			spacing_free(s);
		}
		OSRDestroySpatialReference(utm);
	}
	s = spacing_new_xy(gt, 2, NULL, 0, 0, "ft");
	if (CHECK(s != NULL, "spacing_new_xy failed")) {
		CHECK_INT(s->kind, SPACING_NONE);
		CHECK_NEAR(s->zunit, 1, 0);
		spacing_free(s);
	}
	CASE_END("spacing_new_xy: the band's unit converts the heights with a "
	         "CRS and no scale; -xscale/-yscale set dx, dy apart and the "
	         "unit is not used; nor without a CRS");
}

int main(void)
{
	case_published();
	case_sphere();
	case_spacing_new();
	case_vertical_unit();
	return unit_exit();
}
