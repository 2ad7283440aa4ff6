/* spacing.h - ground geometry: pixel spacing in metres (method.md 1). */
#ifndef SPACING_H
#define SPACING_H

#include <stdbool.h>
#include <ogr_srs_api.h>

enum spacing_kind {
	SPACING_PROJECTED,   /* |pw| * linear unit */
	SPACING_GEOGRAPHIC,  /* geodesic, per row */
	SPACING_MERCATOR,    /* +proj=merc: geodesic per row, as in degrees */
	SPACING_SCALE,       /* -s given */
	SPACING_NONE,        /* no CRS, no -s: pixel units = vertical units */
};

/* The unit of the heights, from the band's unit type as GDAL 3.11's
 * gdaldem reads it (case-insensitive). */
enum spacing_zunit {
	SPACING_Z_NONE,      /* no unit type: metres */
	SPACING_Z_METRE,     /* m, metre, meter */
	SPACING_Z_FOOT,      /* ft, foot, feet, foot (International): 0.3048 m */
	SPACING_Z_US_FOOT,   /* us-ft, Foot_US, US survey foot: 1200/3937 m */
	SPACING_Z_UNKNOWN,   /* anything else: metres (the caller warns) */
};

struct spacing {
	enum spacing_kind kind;
	int height;
	double *dx, *dy;     /* per row, metres (or vertical units) */
	double unit;         /* metres per CRS unit (projected) */
	double a, f;         /* ellipsoid (geographic) */
	double xscale, yscale; /* SPACING_SCALE: -s, or -xscale and -yscale */
	/* The heights' unit and its length in metres, by which they are
	 * multiplied to match dx and dy (ZUNIT; 1 with a scale, which relates
	 * the units itself, or with no CRS, where pixel units are height
	 * units: then ZKIND is still the band's, for --explain). */
	enum spacing_zunit zkind;
	double zunit;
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

/* The kind of the unit type UNIT (NULL as "") and its length in metres
 * (1 for metres, none and unknown) in *METRES. */
enum spacing_zunit spacing_vertical_unit(const char *unit, double *metres);

/* Spacing for a north-up grid of HEIGHT rows with geotransform GT and
 * CRS SRS (may be NULL).  SCALE > 0 overrides the CRS as gdaldem's -s. */
struct spacing *spacing_new(const double gt[6], int height,
                            OGRSpatialReferenceH srs, double scale);
/* The same with gdaldem's -xscale and -yscale (both > 0, or both 0) and
 * the band's unit type ZUNIT (may be NULL), which sets zkind and zunit. */
struct spacing *spacing_new_xy(const double gt[6], int height,
                               OGRSpatialReferenceH srs, double xscale,
                               double yscale, const char *zunit);
void spacing_free(struct spacing *s);

/* Fills S->ref, S->fx, S->fy from S->dx, S->dy (spacing_new does). */
void spacing_round(struct spacing *s);

/* One row of a geographic grid: at latitude LAT (degrees, the row's
 * centre), DX = geodesic distance between points DLON degrees apart and DY
 * = between the points DLAT/2 north and south, on ellipsoid (A, F). */
void spacing_geodesic_row(double a, double f, double lat, double dlon,
                          double dlat, double *dx, double *dy);

/* The one spacing of an operator that cannot vary by row (texture
 * shading, method.md section 9), for the raster of S with geotransform GT
 * and CRS SRS: in degrees, section 1's at the latitude of the middle of
 * the raster's extent (ymin + ymax) / 2; else the spacing of its middle,
 * the middle row's (the mean of the two middle rows' for an even
 * count). */
void spacing_middle(const struct spacing *s, const double gt[6],
                    OGRSpatialReferenceH srs, double *dx, double *dy);

#endif
