/* spacing.h - ground geometry: pixel spacing in metres (method.md 1). */
#ifndef SPACING_H
#define SPACING_H

#include <stdbool.h>
#include <ogr_srs_api.h>

enum spacing_kind {
	SPACING_PROJECTED,   /* |pw| * linear unit */
	SPACING_GEOGRAPHIC,  /* geodesic, per row */
	SPACING_SCALE,       /* -s given */
	SPACING_NONE,        /* no CRS, no -s: pixel units = vertical units */
};

struct spacing {
	enum spacing_kind kind;
	int height;
	double *dx, *dy;     /* per row, metres (or vertical units) */
	double unit;         /* metres per CRS unit (projected) */
	double a, f;         /* ellipsoid (geographic) */
	/* Smoothing round on the ground (method.md 3b): the reference spacing
	 * (the finer direction of the whole raster's centre row), in which a
	 * bare --sigma counts pixels, and per row the factors that turn a
	 * width in reference pixels into pixels along x and y, REF / dx and
	 * REF / dy, where dx and dy are taken at least 1/SPACING_ROUND_CAP of
	 * each other (the reference too). */
	double ref;
	double *fx, *fy;
};

/* Where a pixel is more than this many times taller than it is wide on
 * the ground (above 82.8 degrees of latitude on a raster in degrees, and
 * at the pole, where dx is 0), the smoothing takes it as 1/CAP as wide as
 * it is tall: its width along x stays at most CAP times its width along
 * y, in pixels, so that the halo stays within CAP times the halo along y
 * whatever the latitude; the smoothing there is narrower east-west than
 * north-south on the ground.  Likewise the other way round. */
#define SPACING_ROUND_CAP 8.0

/* Spacing for a north-up grid of HEIGHT rows with geotransform GT and
 * CRS SRS (may be NULL).  SCALE > 0 overrides the CRS as gdaldem's -s. */
struct spacing *spacing_new(const double gt[6], int height,
                            OGRSpatialReferenceH srs, double scale);
void spacing_free(struct spacing *s);

/* Fills S->ref, S->fx, S->fy from S->dx, S->dy (spacing_new does). */
void spacing_round(struct spacing *s);

/* One row of a geographic grid: at latitude LAT (degrees, the row's
 * centre), DX = geodesic distance between points DLON degrees apart and DY
 * = between the points DLAT/2 north and south, on ellipsoid (A, F). */
void spacing_geodesic_row(double a, double f, double lat, double dlon,
                          double dlat, double *dx, double *dy);

#endif
