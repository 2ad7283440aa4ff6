/* ref_relief - an independent, plain double-precision restatement of
 * method.md sections 10-12 for whole rasters, to compare exshade's CLI
 * against: sky-view factor, openness and negative openness (ref_svf.c),
 * slope and lambert from the 3x3 window with gdaldem's edge rule, the
 * stretches, the blend modes of the layers, and aerial perspective.  It
 * shares no code with src/.
 *
 *   ref_relief [OPTIONS] METHOD DEM OUT.tif
 *
 * METHOD: svf, openness, openness-negative, slope or lambert.  OUT is
 * Float32: the quantity (degrees, svf 0..1; lambert's tone), or with
 * -tone, -layer or -aerial the tone of the stack; with -byte E the tone
 * encoded as a Byte: E = exshade (1 + round(254 c)) or rvt
 * (max(1, trunc(255.9999 c))), 0 for nodata.  Options:
 *   -s S         gdaldem's scale (default: from the CRS, geodesic in
 *                degrees, as exshade)
 *   -z Z         z factor (default 1)
 *   -r R         radius in pixels of the reference spacing, or with a
 *                unit m, km, ft (default 10)
 *   -d N         directions (default 16)
 *   -l L         noise removal (default 0)
 *   -zt          Zevenbergen-Thorne's gradient (default Horn)
 *   -az A -alt A the light (default 315, 45)
 *   -stretch LO HI   the bottom's stretch (default RVT's, section 10)
 *   -layer M:MODE:O[:LO:HI]   a layer (repeatable, bottom to top)
 *   -aerial S    aerial perspective
 *   -w X Y W H   only this window of the raster (the rest is context)
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <gdal.h>
#include <geodesic.h>
#include <ogr_srs_api.h>

#include "ref_svf.h"

static int W, H;
static double *Z;                /* NaN = nodata, times the z factor */
static double *DX, *DY;          /* per row, metres */
static double REF;
static double AZ = 315, ALT = 45, ZF = 1, RADIUS = 10;
static int DIRS = 16, NOISE = 0, ZT = 0;

static double zat(int r, int c) { return Z[(size_t)r * W + c]; }

/* gdaldem -compute_edges window value for neighbour (r+dr, c+dc). */
static double neighbour(int r, int c, int dr, int dc)
{
	int rr = r + dr, cc = c + dc;
	double e = zat(r, c), v;
	if ((cc < 0 || cc >= W) && (rr < 0 || rr >= H || r == 0 || r == H - 1))
		cc = c;                         /* corner rule */
	if (rr < 0 || rr >= H) {
		int edge = rr < 0 ? 0 : H - 1, in = rr < 0 ? 1 : H - 2;
		v = H == 1 ? zat(edge, cc) : 2 * zat(edge, cc) - zat(in, cc);
	} else if (cc < 0 || cc >= W) {
		int edge = cc < 0 ? 0 : W - 1, in = cc < 0 ? 1 : W - 2;
		v = W == 1 ? zat(rr, edge) : 2 * zat(rr, edge) - zat(rr, in);
	} else {
		v = zat(rr, cc);
	}
	return isnan(v) ? e : v;
}

/* The slopes of cell (r, c), method.md 2. */
static void slopes(int r, int c, double *zx, double *zy)
{
	double v[3][3];
	for (int i = -1; i <= 1; i++)
		for (int k = -1; k <= 1; k++)
			v[i + 1][k + 1] = neighbour(r, c, i, k);
	if (ZT) {
		*zx = (v[1][2] - v[1][0]) / (2 * DX[r]);
		*zy = (v[0][1] - v[2][1]) / (2 * DY[r]);
	} else {
		*zx = ((v[0][2] + 2 * v[1][2] + v[2][2]) -
		       (v[0][0] + 2 * v[1][0] + v[2][0])) / (8 * DX[r]);
		*zy = ((v[0][0] + 2 * v[0][1] + v[0][2]) -
		       (v[2][0] + 2 * v[2][1] + v[2][2])) / (8 * DY[r]);
	}
}

enum method { SVF, OPENNESS, OPENNESS_NEGATIVE, SLOPE, LAMBERT };
static const char *const NAMES[] = { "svf", "openness", "openness-negative",
                                     "slope", "lambert" };

static int method_of(const char *s)
{
	for (int i = 0; i < 5; i++)
		if (strcmp(s, NAMES[i]) == 0)
			return i;
	return -1;
}

/* RVT's default stretches (method.md 10); lambert's tone is itself. */
static void default_stretch(int m, double *lo, double *hi, int *inv)
{
	static const double t[5][3] = { { 0.6375, 1, 0 }, { 60, 95, 0 },
	                                { 60, 95, 1 }, { 0, 50, 1 }, { 0, 1, 0 } };
	*lo = t[m][0];
	*hi = t[m][1];
	*inv = (int)t[m][2];
}

static double tone(double v, double lo, double hi, int inv)
{
	if (isnan(v))
		return v;
	double c = (v - lo) / (hi - lo);
	c = c < 0 ? 0 : c > 1 ? 1 : c;
	return inv ? 1 - c : c;
}

/* The values of method M over the window (quantities; lambert's tone). */
static double *values(int m, int x0, int y0, int ww, int wh)
{
	double *out = malloc(sizeof(double) * (size_t)ww * wh);
	if (m <= OPENNESS_NEGATIVE) {
		/* the search with the row spacing capped as exshade caps it
		 * (method.md 3b: at most 8 times narrower than tall) */
		double *sx = malloc(sizeof(double) * H), *sy = malloc(sizeof(double) * H);
		for (int r = 0; r < H; r++) {
			sx[r] = fmax(DX[r], DY[r] / 8);
			sy[r] = fmax(DY[r], DX[r] / 8);
		}
		if (ref_svf_window(Z, W, H, sx, sy, REF, RADIUS, DIRS, NOISE,
		                   m == SVF ? REF_SVF : m == OPENNESS ? REF_OPENNESS
		                   : REF_OPENNESS_NEGATIVE, x0, y0, ww, wh, out) < 0) {
			fprintf(stderr, "ref_relief: bad search parameters\n");
			exit(2);
		}
		free(sx);
		free(sy);
		return out;
	}
	double az = AZ * M_PI / 180, alt = ALT * M_PI / 180;
	double l[3] = { sin(az) * cos(alt), cos(az) * cos(alt), sin(alt) };
	for (int r = y0; r < y0 + wh; r++)
		for (int c = x0; c < x0 + ww; c++) {
			double *o = out + (size_t)(r - y0) * ww + (c - x0);
			if (isnan(zat(r, c))) {
				*o = NAN;
				continue;
			}
			double zx, zy;
			slopes(r, c, &zx, &zy);
			if (m == SLOPE)
				*o = atan(sqrt(zx * zx + zy * zy)) * 180 / M_PI;
			else
				*o = fmax(0, (l[2] - zx * l[0] - zy * l[1]) /
				             sqrt(1 + zx * zx + zy * zy));
		}
	return out;
}

/* f(a, b) of method.md 11, a over b. */
static double blend(const char *mode, double a, double b)
{
	if (strcmp(mode, "normal") == 0 || strcmp(mode, "luminosity") == 0)
		return a;
	if (strcmp(mode, "multiply") == 0)
		return a * b;
	if (strcmp(mode, "screen") == 0)
		return 1 - (1 - a) * (1 - b);
	if (strcmp(mode, "overlay") == 0)
		return b > 0.5 ? 1 - (1 - 2 * (b - 0.5)) * (1 - a) : 2 * a * b;
	if (strcmp(mode, "soft") == 0) {
		/* W3C soft-light, source a over backdrop b */
		if (a <= 0.5)
			return b - (1 - 2 * a) * b * (1 - b);
		double d = b <= 0.25 ? ((16 * b - 12) * b + 4) * b : sqrt(b);
		return b + (2 * a - 1) * (d - b);
	}
	fprintf(stderr, "ref_relief: unknown mode %s\n", mode);
	exit(2);
}

struct layer {
	int m;
	char mode[32];
	double o, lo, hi;
	int inv;
};

/* The spacing of method.md 1 and the reference of 3b. */
static void spacing(GDALDatasetH ds, double s)
{
	double gt[6];
	GDALGetGeoTransform(ds, gt);
	DX = malloc(sizeof(double) * H);
	DY = malloc(sizeof(double) * H);
	const char *wkt = GDALGetProjectionRef(ds);
	OGRSpatialReferenceH srs = *wkt ? OSRNewSpatialReference(wkt) : NULL;
	for (int r = 0; r < H; r++) {
		if (s > 0 || !srs) {
			DX[r] = fabs(gt[1]) * (s > 0 ? s : 1);
			DY[r] = fabs(gt[5]) * (s > 0 ? s : 1);
		} else if (OSRIsGeographic(srs)) {
			struct geod_geodesic g;
			double invf = OSRGetInvFlattening(srs, NULL), s12, a1, a2;
			geod_init(&g, OSRGetSemiMajor(srs, NULL), invf > 0 ? 1 / invf : 0);
			double lat = gt[3] + (r + 0.5) * gt[5];
			geod_inverse(&g, lat, 0, lat, fabs(gt[1]), &s12, &a1, &a2);
			DX[r] = s12;
			geod_inverse(&g, fmax(-90, lat - fabs(gt[5]) / 2), 0,
			             fmin(90, lat + fabs(gt[5]) / 2), 0, &s12, &a1, &a2);
			DY[r] = s12;
		} else {
			double u = OSRGetLinearUnits(srs, NULL);
			DX[r] = fabs(gt[1]) * u;
			DY[r] = fabs(gt[5]) * u;
		}
	}
	int c = H / 2;
	REF = fmin(fmax(DX[c], DY[c] / 8), fmax(DY[c], DX[c] / 8));
}

static void usage(void)
{
	fprintf(stderr, "usage: ref_relief [-s S] [-z Z] [-r R] [-d N] [-l L] "
	        "[-zt] [-az A] [-alt A] [-stretch LO HI] [-layer SPEC]... "
	        "[-aerial S] [-tone] [-byte exshade|rvt] [-w X Y W H] METHOD DEM "
	        "OUT.tif\n");
	exit(2);
}

int main(int argc, char **argv)
{
	double s = 0, slo = NAN, shi = NAN, aerial = 0;
	const char *radius = "10", *byte = NULL;
	int win[4] = { -1 }, as_tone = 0, nl = 0, i;
	struct layer layer[16];
	for (i = 1; i < argc && argv[i][0] == '-'; i++) {
		const char *a = argv[i];
		int more = argc - i - 1;
		if (strcmp(a, "-s") == 0 && more > 0)
			s = atof(argv[++i]);
		else if (strcmp(a, "-z") == 0 && more > 0)
			ZF = atof(argv[++i]);
		else if (strcmp(a, "-r") == 0 && more > 0)
			radius = argv[++i];
		else if (strcmp(a, "-d") == 0 && more > 0)
			DIRS = atoi(argv[++i]);
		else if (strcmp(a, "-l") == 0 && more > 0)
			NOISE = atoi(argv[++i]);
		else if (strcmp(a, "-zt") == 0)
			ZT = 1;
		else if (strcmp(a, "-az") == 0 && more > 0)
			AZ = atof(argv[++i]);
		else if (strcmp(a, "-alt") == 0 && more > 0)
			ALT = atof(argv[++i]);
		else if (strcmp(a, "-stretch") == 0 && more > 1) {
			slo = atof(argv[++i]);
			shi = atof(argv[++i]);
		} else if (strcmp(a, "-aerial") == 0 && more > 0)
			aerial = atof(argv[++i]);
		else if (strcmp(a, "-tone") == 0)
			as_tone = 1;
		else if (strcmp(a, "-byte") == 0 && more > 0)
			byte = argv[++i];
		else if (strcmp(a, "-w") == 0 && more > 3)
			for (int k = 0; k < 4; k++)
				win[k] = atoi(argv[++i]);
		else if (strcmp(a, "-layer") == 0 && more > 0 && nl < 16) {
			char m[64];
			struct layer *l = &layer[nl];
			int n = sscanf(argv[++i], "%63[^:]:%31[^:]:%lf:%lf:%lf", m,
			               l->mode, &l->o, &l->lo, &l->hi);
			if ((n != 3 && n != 5) || (l->m = method_of(m)) < 0)
				usage();
			double lo, hi;
			default_stretch(l->m, &lo, &hi, &l->inv);
			if (n == 3) {
				l->lo = lo;
				l->hi = hi;
			}
			nl++;
		} else
			usage();
	}
	if (argc - i != 3)
		usage();
	int m = method_of(argv[i]);
	if (m < 0)
		usage();
	GDALAllRegister();
	GDALDatasetH ds = GDALOpen(argv[i + 1], GA_ReadOnly);
	if (!ds)
		return 1;
	W = GDALGetRasterXSize(ds);
	H = GDALGetRasterYSize(ds);
	size_t n = (size_t)W * H;
	Z = malloc(n * sizeof(double));
	GDALRasterBandH band = GDALGetRasterBand(ds, 1);
	if (GDALRasterIO(band, GF_Read, 0, 0, W, H, Z, W, H, GDT_Float64, 0, 0) !=
	    CE_None)
		return 1;
	int has;
	double nd = GDALGetRasterNoDataValue(band, &has);
	double zmin = INFINITY, zmax = -INFINITY;
	for (size_t k = 0; k < n; k++) {
		/* heights as exshade reads them: floats */
		Z[k] = (float)Z[k];
		if (!isfinite(Z[k]) || (has && (float)Z[k] == (float)nd))
			Z[k] = NAN;
		if (!isnan(Z[k])) {
			zmin = fmin(zmin, Z[k]);
			zmax = fmax(zmax, Z[k]);
		}
		Z[k] *= ZF;
	}
	spacing(ds, s);
	char *unit;
	RADIUS = strtod(radius, &unit);
	if (strcmp(unit, "m") == 0)
		RADIUS /= REF;
	else if (strcmp(unit, "km") == 0)
		RADIUS *= 1000 / REF;
	else if (strcmp(unit, "ft") == 0)
		RADIUS *= 0.3048 / REF;
	if (win[0] < 0) {
		win[0] = win[1] = 0;
		win[2] = W;
		win[3] = H;
	}
	int ww = win[2], wh = win[3];
	size_t wn = (size_t)ww * wh;
	double *v = values(m, win[0], win[1], ww, wh);
	if (as_tone || nl > 0 || aerial > 0 || byte) {
		double lo, hi, flat;
		int inv;
		default_stretch(m, &lo, &hi, &inv);
		if (!isnan(slo)) {
			lo = slo;
			hi = shi;
		}
		double az = AZ * M_PI / 180, alt = ALT * M_PI / 180;
		(void)az;
		/* level ground: svf 1, openness 90, slope 0, lambert sin alt */
		static const double level[5] = { 1, 90, 90, 0, NAN };
		flat = m == LAMBERT ? sin(alt) : tone(level[m], lo, hi, inv);
		for (size_t k = 0; k < wn; k++)
			v[k] = m == LAMBERT ? v[k] : tone(v[k], lo, hi, inv);
		for (int k = 0; k < nl; k++) {
			struct layer *l = &layer[k];
			double *a = values(l->m, win[0], win[1], ww, wh);
			double af = l->m == LAMBERT ? sin(alt) : level[l->m];
			af = tone(af, l->lo, l->hi, l->inv);
			for (size_t j = 0; j < wn; j++) {
				double t = tone(a[j], l->lo, l->hi, l->inv);
				v[j] = l->o * blend(l->mode, t, v[j]) + (1 - l->o) * v[j];
			}
			flat = l->o * blend(l->mode, af, flat) + (1 - l->o) * flat;
			free(a);
		}
		for (int y = 0; aerial > 0 && y < wh; y++)
			for (int x = 0; x < ww; x++) {
				double z = zat(win[1] + y, win[0] + x) / ZF;
				double u = zmax > zmin ? (z - zmin) / (zmax - zmin) : 1;
				u = u < 0 ? 0 : u > 1 ? 1 : u;
				double *c = v + (size_t)y * ww + x;
				*c = flat + (*c - flat) * ((1 - aerial) + aerial * u);
			}
	}
	GDALDriverH drv = GDALGetDriverByName("GTiff");
	GDALDataType type = byte ? GDT_Byte : GDT_Float32;
	GDALDatasetH out = GDALCreate(drv, argv[i + 2], ww, wh, 1, type, NULL);
	double gt[6];
	GDALGetGeoTransform(ds, gt);
	gt[0] += win[0] * gt[1];
	gt[3] += win[1] * gt[5];
	GDALSetGeoTransform(out, gt);
	GDALSetProjection(out, GDALGetProjectionRef(ds));
	GDALRasterBandH ob = GDALGetRasterBand(out, 1);
	float *f = malloc(sizeof(float) * wn);
	for (size_t k = 0; k < wn; k++) {
		double c = v[k];
		if (!byte)
			f[k] = (float)c;
		else if (isnan(c))
			f[k] = 0;
		else if (strcmp(byte, "rvt") == 0) {
			double b = floor(255.9999 * c);
			f[k] = (float)(b < 1 ? 1 : b > 255 ? 255 : b);
		} else
			f[k] = (float)(1 + floor(254 * c + 0.5));
	}
	if (byte)
		GDALSetRasterNoDataValue(ob, 0);
	else
		GDALSetRasterNoDataValue(ob, NAN);
	if (GDALRasterIO(ob, GF_Write, 0, 0, ww, wh, f, ww, wh, GDT_Float32, 0, 0) !=
	    CE_None)
		return 1;
	GDALClose(out);
	GDALClose(ds);
	return 0;
}
