/* unit_texture.c - texture shading (src/lib/texture*.c) against the
 * double-precision restatement of method.md section 9 (ref_texture.c):
 * synthetic grids (643 rows, odd sizes, 1 x N, N x 1) and the real DEMs
 * of $SHARED_DATA, detail 0.5 to 1.5, square and non-square spacing
 * (lat/lon rasters at the geodesic spacing of their middle latitude);
 * Brown's texture and texture_image themselves when $TEXTURE_BROWN names
 * the directory that holds them; the fill of the holes; the tiles
 * against the global transform; the same floats on 1 and 2 threads;
 * texture_run(), the render of a job (windows, planes, sinks, the row
 * gains of a raster spaced by row). */
#include <errno.h>
#include <geodesic.h>
#include <math.h>
#include <omp.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include <cpl_conv.h>
#include <gdal.h>

#include "exshade.h"
#include "ref_texture.h"
#include "render.h"
#include "shade.h"
#include "texture.h"
#include "texture_fill.h"
#include "texture_run.h"
#include "unit.h"

/* Float32 output within this of the reference (and of Brown's). */
#define T_TOL 1e-4

struct tgrid {
	int w, h;
	float *z;                 /* NaN for nodata */
	double dx, dy;
	double gt[6];
	int geographic;
	char name[64];
};

static void grid_free(struct tgrid *g)
{
	free(g->z);
	g->z = NULL;
}

static void range_of(const float *z, size_t n, double *zmin, double *zmax)
{
	*zmin = INFINITY;
	*zmax = -INFINITY;
	for (size_t i = 0; i < n; i++)
		if (!isnan(z[i])) {
			if (z[i] < *zmin)
				*zmin = z[i];
			if (z[i] > *zmax)
				*zmax = z[i];
		}
}

static struct texture_params params_of(const struct tgrid *g, double alpha,
                                       int tone)
{
	struct texture_params p = { alpha, 2, g->dx, g->dy, 1, 0, 0, tone, NULL };
	range_of(g->z, (size_t)g->w * g->h, &p.zmin, &p.zmax);
	return p;
}

/* A deterministic terrain: two ridges systems and a random walk's
 * integral (a 1/f^2 spectrum, like real relief), SEED picking the walk. */
static void synthetic(struct tgrid *g, int w, int h, unsigned seed)
{
	memset(g, 0, sizeof *g);
	g->w = w;
	g->h = h;
	g->dx = g->dy = 30;
	g->z = malloc((size_t)w * h * sizeof *g->z);
	snprintf(g->name, sizeof g->name, "synthetic %dx%d", w, h);
	double *acc = calloc((size_t)w, sizeof *acc);
	uint64_t s = 0x9E3779B97F4A7C15ull * (seed + 1);
	double row = 0;
	for (int i = 0; i < h; i++) {
		row = 0;
		for (int j = 0; j < w; j++) {
			s = s * 6364136223846793005ull + 1442695040888963407ull;
			double u = (double)(s >> 11) / 9007199254740992.0 - 0.5;
			row += u;
			acc[j] += row;
			g->z[(size_t)i * w + j] = (float)(500 +
			        200 * sin(j / 37.0) * cos(i / 23.0) +
			        80 * sin((j + 2.0 * i) / 11.0) + 0.2 * acc[j]);
		}
	}
	free(acc);
}

/* The geodesic spacing at latitude LAT of a raster in degrees, on WGS 84
 * (method.md 1: DLON apart along the parallel, DLAT/2 north and south). */
static void geodesic_spacing(double lat, double dlon, double dlat,
                             double *dx, double *dy)
{
	struct geod_geodesic gd;
	geod_init(&gd, 6378137, 1 / 298.257223563);
	geod_inverse(&gd, lat, 0, lat, dlon, dx, NULL, NULL);
	geod_inverse(&gd, lat - dlat / 2, 0, lat + dlat / 2, 0, dy, NULL, NULL);
}

/* A real DEM of $SHARED_DATA, nodata as NaN; 0 when absent. */
static int real_dem(struct tgrid *g, const char *file)
{
	const char *dir = getenv("SHARED_DATA");
	char path[4096];
	memset(g, 0, sizeof *g);
	snprintf(path, sizeof path, "%s/%s", dir ? dir : "../shared/data",
	         file);
	if (access(path, R_OK) != 0)
		return 0;
	GDALDatasetH ds = GDALOpenEx(path, GDAL_OF_RASTER | GDAL_OF_READONLY,
	                             NULL, NULL, NULL);
	if (!ds)
		return 0;
	GDALRasterBandH b = GDALGetRasterBand(ds, 1);
	g->w = GDALGetRasterXSize(ds);
	g->h = GDALGetRasterYSize(ds);
	g->z = malloc((size_t)g->w * g->h * sizeof *g->z);
	snprintf(g->name, sizeof g->name, "%s", file);
	if (GDALRasterIO(b, GF_Read, 0, 0, g->w, g->h, g->z, g->w, g->h,
	                 GDT_Float32, 0, 0) != CE_None) {
		GDALClose(ds);
		grid_free(g);
		return 0;
	}
	int has = 0;
	double nd = GDALGetRasterNoDataValue(b, &has);
	if (has)
		for (size_t i = 0; i < (size_t)g->w * g->h; i++)
			if (g->z[i] == (float)nd)
				g->z[i] = NAN;
	GDALGetGeoTransform(ds, g->gt);
	const char *wkt = GDALGetProjectionRef(ds);
	g->geographic = wkt && strncmp(wkt, "GEOGCS", 6) == 0;
	if (!g->geographic && wkt && strstr(wkt, "GEOGCRS") == wkt)
		g->geographic = 1;
	if (g->geographic) {
		double ymid = g->gt[3] + g->gt[5] * g->h / 2;
		geodesic_spacing(ymid, fabs(g->gt[1]), fabs(g->gt[5]), &g->dx,
		                 &g->dy);
	} else {
		g->dx = fabs(g->gt[1]);
		g->dy = fabs(g->gt[5]);
	}
	GDALClose(ds);
	return 1;
}

static int has_nan(const struct tgrid *g)
{
	for (size_t i = 0; i < (size_t)g->w * g->h; i++)
		if (isnan(g->z[i]))
			return 1;
	return 0;
}

/* The library's t (or c) of G. */
static float *render(const struct tgrid *g, const struct texture_params *p)
{
	size_t n = (size_t)g->w * g->h;
	float *t = malloc(n * sizeof *t);
	memcpy(t, g->z, n * sizeof *t);
	if (texture_render(t, g->w, g->h, (size_t)g->w, p) < 0) {
		printf("# texture_render: %s\n", error_message());
		free(t);
		return NULL;
	}
	return t;
}

/* The reference's t of G (no NaN). */
static double *reference(const struct tgrid *g, const struct texture_params *p)
{
	size_t n = (size_t)g->w * g->h;
	double *z = malloc(n * sizeof *z), *t = malloc(n * sizeof *t);
	if (!z || !t) {
		free(z);
		free(t);
		return NULL;
	}
	for (size_t i = 0; i < n; i++)
		z[i] = g->z[i];
	if (ref_texture(z, g->w, g->h, p->alpha, p->dx, p->dy, p->zmin,
	                p->zmax, t) < 0) {
		free(t);
		t = NULL;
	}
	free(z);
	return t;
}

/* Float within T_TOL and the tone within 1 Byte level (E = 2 and 5) of
 * the reference on every pixel; returns the largest |t - ref|. */
static double against_reference(const struct tgrid *g, double alpha)
{
	struct texture_params p = params_of(g, alpha, 0);
	size_t n = (size_t)g->w * g->h;
	double *ref = reference(g, &p), worst = 0;
	float *t = render(g, &p);
	if (!t || !ref) {
		unit_fail(__FILE__, __LINE__, "%s: no render", g->name);
		free(t);
		free(ref);
		return INFINITY;
	}
	size_t at = 0;
	for (size_t i = 0; i < n; i++)
		if (!(fabs(t[i] - ref[i]) <= worst)) {
			worst = fabs(t[i] - ref[i]);
			at = i;
		}
	CHECK(worst <= T_TOL, "%s alpha %.3f: |t - ref| %.3g at %zu (t %g, "
	      "ref %g)", g->name, alpha, worst, at, t[at], ref[at]);
	free(t);
	for (int e = 0; e < 2; e++) {
		p.tone = 1;
		p.enhance = e ? 5 : 2;
		float *c = render(g, &p);
		int bad = 0;
		for (size_t i = 0; c && i < n; i++) {
			int b = 1 + (int)lroundf(254 * c[i]);
			int r = ref_texture_byte(ref_texture_tone(ref[i], p.enhance));
			bad += abs(b - r) > 1;
		}
		CHECK(c && bad == 0, "%s alpha %.3f E %g: %d pixels beyond 1 level",
		      g->name, alpha, p.enhance, bad);
		free(c);
	}
	free(ref);
	return worst;
}

static const double ALPHAS[] = { 0.5, 2.0 / 3, 1.0, 1.5 };

static void case_synthetic(void)
{
	static const int sizes[][2] = { { 97, 643 }, { 643, 61 }, { 1, 257 },
	                                { 211, 1 }, { 64, 63 }, { 2, 3 } };
	CASE_BEGIN();
	double worst = 0;
	for (size_t s = 0; s < sizeof sizes / sizeof *sizes; s++) {
		struct tgrid g;
		synthetic(&g, sizes[s][0], sizes[s][1], (unsigned)s);
		for (int sp = 0; sp < 2; sp++) {
			g.dx = sp ? 23.7 : 30;       /* a lat/lon-like aspect */
			g.dy = sp ? 30.9 : 30;
			for (size_t a = 0; a < sizeof ALPHAS / sizeof *ALPHAS; a++) {
				double e = against_reference(&g, ALPHAS[a]);
				worst = e > worst ? e : worst;
			}
		}
		grid_free(&g);
	}
	printf("# synthetic: max |t - ref| %.3g\n", worst);
	CASE_END("synthetic grids (643 rows, 1 x N, N x 1, odd) against the "
	         "double-precision reference, detail 0.5..1.5");
}

/* alpha = 0 is zn minus its mean: the normalisation of the DCTs and of
 * the heights, from the formula alone. */
static void case_normalisation(void)
{
	CASE_BEGIN();
	struct tgrid g;
	synthetic(&g, 50, 41, 7);
	struct texture_params p = params_of(&g, 0, 0);
	float *t = render(&g, &p);
	double mean = 0, scale = 2 / (p.zmax - p.zmin), worst = 0;
	size_t n = (size_t)g.w * g.h;
	for (size_t i = 0; i < n; i++)
		mean += g.z[i] * scale;
	mean /= n;
	for (size_t i = 0; t && i < n; i++) {
		double e = fabs(t[i] - (g.z[i] * scale - mean));
		worst = e > worst ? e : worst;
	}
	CHECK(t && worst < 1e-5, "alpha 0: |t - (zn - mean)| %.3g", worst);
	/* zscale: heights in feet with their unit are metres times 0.3048. */
	struct tgrid m = g;
	m.z = malloc(n * sizeof *m.z);
	for (size_t i = 0; i < n; i++)
		m.z[i] = g.z[i] * 0.3048f;
	p = params_of(&m, 2.0 / 3, 0);
	struct texture_params q = params_of(&g, 2.0 / 3, 0);
	q.zscale = 0.3048;
	float *a = render(&m, &p), *b = render(&g, &q);
	worst = 0;
	for (size_t i = 0; a && b && i < n; i++) {
		double e = fabs(a[i] - b[i]);
		worst = e > worst ? e : worst;
	}
	CHECK(a && b && worst < 1e-5, "zscale 0.3048 against metres: %.3g",
	      worst);
	/* No relief: t = 0; no valid pixel: all NaN. */
	for (size_t i = 0; i < n; i++)
		m.z[i] = 42;
	p = params_of(&m, 2.0 / 3, 0);
	float *c = render(&m, &p);
	int bad = 0;
	for (size_t i = 0; c && i < n; i++)
		bad += c[i] != 0;
	CHECK(c && bad == 0, "a flat raster: %d pixels not 0", bad);
	for (size_t i = 0; i < n; i++)
		m.z[i] = NAN;
	free(c);
	c = render(&m, &p);
	bad = 0;
	for (size_t i = 0; c && i < n; i++)
		bad += !isnan(c[i]);
	CHECK(c && bad == 0, "all nodata: %d pixels not NaN", bad);
	free(a);
	free(b);
	free(c);
	free(t);
	free(m.z);
	grid_free(&g);
	CASE_END("the normalisation: detail 0 gives zn minus its mean; "
	         "zscale; no relief; no data");
}

/* Brown's float rounding: on heights far above their relief (the rows'
 * sums large), t against the reference rounded where Brown's texture
 * stores floats, to 1e-6, where the exact reference is farther. */
static void case_rounding(void)
{
	CASE_BEGIN();
	static const int sizes[][2] = { { 97, 643 }, { 256, 200 } };
	double near = 0, far = 0;
	for (size_t s = 0; s < sizeof sizes / sizeof *sizes; s++) {
		struct tgrid g;
		synthetic(&g, sizes[s][0], sizes[s][1], (unsigned)s + 20);
		size_t n = (size_t)g.w * g.h;
		double *z = malloc(n * sizeof *z), *rs = malloc(n * sizeof *rs),
		       *re = malloc(n * sizeof *re);
		for (size_t i = 0; i < n; i++) {
			g.z[i] += 4000;
			z[i] = g.z[i];
		}
		for (int a = 0; a < 2; a++) {
			struct texture_params p = params_of(&g, a ? 1.5 : 2.0 / 3, 0);
			float *t = render(&g, &p);
			ref_texture_stored(z, g.w, g.h, p.alpha, p.dx, p.dy, p.zmin,
			                   p.zmax, rs);
			ref_texture(z, g.w, g.h, p.alpha, p.dx, p.dy, p.zmin, p.zmax,
			            re);
			for (size_t i = 0; t && i < n; i++) {
				near = fabs(t[i] - rs[i]) > near ? fabs(t[i] - rs[i]) : near;
				far = fabs(rs[i] - re[i]) > far ? fabs(rs[i] - re[i]) : far;
			}
			CHECK(t != NULL, "render");
			free(t);
		}
		free(z);
		free(rs);
		free(re);
		grid_free(&g);
	}
	printf("# heights 4000 m up: |t - stored reference| %.3g, the stored "
	       "reference against the exact one %.3g\n", near, far);
	CHECK(near <= 1e-6 && far > 10 * near, "t is %.3g from Brown's rounding "
	      "(which is %.3g from the exact t)", near, far);
	CASE_END("Brown's float rounding: t within 1e-6 of the reference "
	         "rounded where his program stores floats");
}

static const char *const REAL[] = {
	"jacksboro_fault_dem.tif", "olinda_dem_utm25s.tif",
	"volcano_maunga_whau.tif", "n43.tif", "pysheds_dem_fortworth.tif"
};

static void case_real(void)
{
	CASE_BEGIN();
	int found = 0;
	double worst = 0;
	for (size_t f = 0; f < sizeof REAL / sizeof *REAL; f++) {
		struct tgrid g;
		if (!real_dem(&g, REAL[f]))
			continue;
		found++;
		if (has_nan(&g)) {
			grid_free(&g);
			continue;
		}
		for (size_t a = 0; a < sizeof ALPHAS / sizeof *ALPHAS; a++) {
			double e = against_reference(&g, ALPHAS[a]);
			worst = e > worst ? e : worst;
		}
		grid_free(&g);
	}
	if (!found) {
		printf("# skip: no DEM of $SHARED_DATA found\n");
		CASE_END("real DEMs against the reference # SKIP no shared data");
		return;
	}
	printf("# real DEMs: max |t - ref| %.3g\n", worst);
	CASE_END("real DEMs (lat/lon at the middle latitude's geodesic "
	         "spacing, UTM, local) against the reference, detail 0.5..1.5");
}

/* Brown's formats: .flt (float32, little-endian) with an ESRI .hdr. */
static int write_flt(const char *stem, const struct tgrid *g)
{
	char path[4200];
	snprintf(path, sizeof path, "%s.hdr", stem);
	FILE *h = fopen(path, "w");
	if (!h)
		return -1;
	double x0 = g->gt[0], y0 = g->gt[3] + g->gt[5] * g->h;
	double cell = fabs(g->gt[1]);
	if (!g->geographic && fabs(x0) < 182 && fabs(y0) < 92) {
		/* Brown guesses the projection from the numbers: a small local
		 * grid near the origin would look like degrees to him. */
		x0 += 500000;
		y0 += 4000000;
	}
	fprintf(h, "ncols %d\nnrows %d\nxllcorner %.12f\nyllcorner %.12f\n"
	        "cellsize %.15g\nNODATA_value -9999\nbyteorder LSBFIRST\n",
	        g->w, g->h, x0, y0, cell);
	fclose(h);
	snprintf(path, sizeof path, "%s.flt", stem);
	FILE *f = fopen(path, "wb");
	if (!f)
		return -1;
	size_t n = (size_t)g->w * g->h;
	int ok = fwrite(g->z, sizeof *g->z, n, f) == n;
	return fclose(f) == 0 && ok ? 0 : -1;
}

static float *read_raster(const char *path, int w, int h)
{
	GDALDatasetH ds = GDALOpen(path, GA_ReadOnly);
	if (!ds)
		return NULL;
	float *v = malloc((size_t)w * h * sizeof *v);
	int ok = GDALGetRasterXSize(ds) == w && GDALGetRasterYSize(ds) == h &&
	         GDALRasterIO(GDALGetRasterBand(ds, 1), GF_Read, 0, 0, w, h, v, w,
	                      h, GDT_Float32, 0, 0) == CE_None;
	GDALClose(ds);
	if (!ok) {
		free(v);
		return NULL;
	}
	return v;
}

/* Brown's texture and texture_image on G, against ours. */
static void against_brown(const char *bin, const char *dir, struct tgrid *g,
                          double alpha, double *worst)
{
	char stem[4096], cmd[16384];
	snprintf(stem, sizeof stem, "%s/in", dir);
	if (write_flt(stem, g) < 0) {
		unit_fail(__FILE__, __LINE__, "cannot write %s", stem);
		return;
	}
	snprintf(cmd, sizeof cmd, "cd '%s' && '%s/texture' %.17g in.flt tex.flt"
	         " > log 2>&1 && '%s/texture_image' 2 tex.flt img.tif >> log 2>&1",
	         dir, bin, alpha, bin);
	if (!CHECK(system(cmd) == 0, "%s failed", cmd))
		return;
	snprintf(stem, sizeof stem, "%s/tex.flt", dir);
	float *bt = read_raster(stem, g->w, g->h);
	snprintf(stem, sizeof stem, "%s/img.tif", dir);
	float *bc = read_raster(stem, g->w, g->h);
	struct texture_params p = params_of(g, alpha, 0);
	float *t = render(g, &p);
	p.tone = 1;
	float *c = render(g, &p);
	if (!CHECK(bt && bc && t && c, "%s: Brown's or our output missing",
	           g->name))
		goto done;
	double e = 0;
	int bad = 0;
	for (size_t i = 0; i < (size_t)g->w * g->h; i++) {
		double d = fabs(t[i] - bt[i]);
		e = d > e ? d : e;
		int ours = 1 + (int)lroundf(254 * c[i]);
		int his = 1 + (int)lround(254 * (bc[i] / 65535.0));
		bad += abs(ours - his) > 1;
	}
	CHECK(e <= T_TOL, "%s alpha %.3f: |t - Brown's| %.3g", g->name, alpha, e);
	CHECK(bad == 0, "%s alpha %.3f: %d tones beyond 1 level of Brown's",
	      g->name, alpha, bad);
	*worst = e > *worst ? e : *worst;
done:
	free(bt);
	free(bc);
	free(t);
	free(c);
}

static void case_brown(void)
{
	const char *bin = getenv("TEXTURE_BROWN");
	CASE_BEGIN();
	if (!bin || !*bin) {
		printf("# skip: set TEXTURE_BROWN to the directory of Brown's "
		       "texture and texture_image\n");
		CASE_END("Brown's texture 1.3 # SKIP TEXTURE_BROWN not set");
		return;
	}
	char dir[] = "/tmp/unit_texture.XXXXXX";
	if (!CHECK(mkdtemp(dir), "mkdtemp: %s", strerror(errno))) {
		CASE_END("Brown's texture 1.3");
		return;
	}
	double worst = 0;
	struct tgrid g;
	synthetic(&g, 331, 643, 3);
	double gt[6] = { 500000, 30, 0, 4000000, 0, -30 };
	memcpy(g.gt, gt, sizeof gt);
	for (size_t a = 0; a < sizeof ALPHAS / sizeof *ALPHAS; a++)
		against_brown(bin, dir, &g, ALPHAS[a], &worst);
	grid_free(&g);
	for (size_t f = 0; f < sizeof REAL / sizeof *REAL; f++) {
		if (!real_dem(&g, REAL[f]))
			continue;
		if (!has_nan(&g))
			for (size_t a = 0; a < sizeof ALPHAS / sizeof *ALPHAS; a++)
				against_brown(bin, dir, &g, ALPHAS[a], &worst);
		grid_free(&g);
	}
	printf("# Brown's texture: max |t - Brown| %.3g\n", worst);
	char cmd[256];
	snprintf(cmd, sizeof cmd, "rm -rf '%s'", dir);
	if (system(cmd) != 0)
		printf("# could not remove %s\n", dir);
	CASE_END("Brown's texture and texture_image: Float within %g, tone "
	         "within 1 level", T_TOL);
}

static void case_threads(void)
{
	CASE_BEGIN();
	struct tgrid g;
	synthetic(&g, 509, 643, 11);
	for (int i = 200; i < 230; i++)
		for (int j = 100; j < 170; j++)
			g.z[(size_t)i * g.w + j] = NAN;
	struct texture_params p = params_of(&g, 2.0 / 3, 0);
	int nt = omp_get_max_threads();
	omp_set_num_threads(1);
	float *a = render(&g, &p);
	omp_set_num_threads(2);
	float *b = render(&g, &p);
	omp_set_num_threads(nt);
	CHECK(a && b && memcmp(a, b, (size_t)g.w * g.h * sizeof *a) == 0,
	      "1 and 2 threads differ");
	free(a);
	free(b);
	grid_free(&g);
	CASE_END("the same floats on 1 and 2 threads");
}

/* The 8-neighbour ring around the holes of MASK (1 = hole). */
static int ring(const unsigned char *mask, int w, int h, int i, int j)
{
	if (mask[(size_t)i * w + j])
		return 0;
	for (int di = -1; di <= 1; di++)
		for (int dj = -1; dj <= 1; dj++) {
			int r = i + di, c = j + dj;
			if (r >= 0 && r < h && c >= 0 && c < w &&
			    mask[(size_t)r * w + c])
				return 1;
		}
	return 0;
}

/* The pixels next to a hole against the same DEM without it: the
 * largest Byte difference, with the raster's range of the DEM with the
 * hole for both. */
static int hole_rim(const struct tgrid *g, int y0, int x0, int side,
                    double alpha)
{
	size_t n = (size_t)g->w * g->h;
	struct tgrid holed = *g;
	unsigned char *mask = calloc(n, 1);
	holed.z = malloc(n * sizeof *holed.z);
	memcpy(holed.z, g->z, n * sizeof *holed.z);
	for (int i = y0; i < y0 + side; i++)
		for (int j = x0; j < x0 + side; j++) {
			holed.z[(size_t)i * g->w + j] = NAN;
			mask[(size_t)i * g->w + j] = 1;
		}
	struct texture_params p = params_of(&holed, alpha, 1);
	float *a = render(g, &p), *b = render(&holed, &p);
	int worst = 0, nan_ok = 1;
	for (int i = 0; a && b && i < g->h; i++)
		for (int j = 0; j < g->w; j++) {
			size_t k = (size_t)i * g->w + j;
			if (mask[k] != (unsigned char)isnan(b[k]))
				nan_ok = 0;
			if (!ring(mask, g->w, g->h, i, j))
				continue;
			int d = abs((int)lroundf(254 * a[k]) - (int)lroundf(254 * b[k]));
			worst = d > worst ? d : worst;
		}
	CHECK(a && b && nan_ok, "%s: the holes are not exactly the NaN of the "
	      "output", g->name);
	free(a);
	free(b);
	free(holed.z);
	free(mask);
	return worst;
}

static void case_holes(void)
{
	CASE_BEGIN();
	struct tgrid g;
	synthetic(&g, 200, 180, 5);
	int s3 = hole_rim(&g, 90, 100, 3, 2.0 / 3);
	int s12 = hole_rim(&g, 60, 50, 12, 2.0 / 3);
	int s12h = hole_rim(&g, 60, 50, 12, 1.0);
	printf("# synthetic, rim of a hole against no hole: 3x3 %d, 12x12 %d "
	       "levels (detail 1: %d)\n", s3, s12, s12h);
	CHECK(s3 <= 2 && s12 <= 4 && s12h <= 7, "synthetic rims %d %d %d", s3,
	      s12, s12h);
	grid_free(&g);
	if (real_dem(&g, "jacksboro_fault_dem.tif")) {
		int r3 = hole_rim(&g, 170, 200, 3, 2.0 / 3);
		int r12 = hole_rim(&g, 166, 196, 12, 2.0 / 3);
		printf("# jacksboro, rim of a hole against no hole: 3x3 %d, 12x12 "
		       "%d levels\n", r3, r12);
		CHECK(r3 <= 2 && r12 <= 6, "jacksboro rims %d %d", r3, r12);
		grid_free(&g);
	} else {
		printf("# jacksboro_fault_dem.tif absent: synthetic only\n");
	}
	CASE_END("a hole's rim within a few levels of the DEM without it; the "
	         "holes NaN in the output");
}

/* texture_fill_region() on regions with a margin equals texture_fill()
 * on the whole raster. */
struct mem_reader {
	const float *z;
	int w;
};

static int read_mem(void *data, int x0, int y0, int w, int h, float *z,
                    size_t stride)
{
	const struct mem_reader *m = data;
	for (int i = 0; i < h; i++)
		memcpy(z + (size_t)i * stride, m->z + (size_t)(y0 + i) * m->w + x0,
		       (size_t)w * sizeof *z);
	return 0;
}

static void case_fill_regions(void)
{
	CASE_BEGIN();
	struct tgrid g;
	synthetic(&g, 300, 260, 9);
	size_t n = (size_t)g.w * g.h;
	/* Holes of all sizes, one across region edges, one at the border. */
	for (int i = 0; i < g.h; i++)
		for (int j = 0; j < g.w; j++) {
			int a = (i - 130) * (i - 130) + (j - 128) * (j - 128) < 900;
			int b = i > 20 && i < 26 && j > 40 && j < 47;
			int c = j < 12 && i > 200;
			int d = (i * 7 + j * 13) % 97 == 0;
			if (a || b || c || d)
				g.z[(size_t)i * g.w + j] = NAN;
		}
	float *whole = malloc(n * sizeof *whole);
	memcpy(whole, g.z, n * sizeof *whole);
	CHECK(texture_fill(whole, g.w, g.h, (size_t)g.w, NULL) == 0, "fill");
	struct mem_reader m = { g.z, g.w };
	int holes = 0;
	struct texture_fill_coarse *c = texture_fill_coarse_new(g.w, g.h,
	                                                        read_mem, &m,
	                                                        &holes);
	CHECK(c && holes, "coarse fill");
	double worst = 0;
	const int side = 96, margin = 64;
	float *buf = malloc((size_t)(side + 2 * margin + 16) *
	                    (side + 2 * margin + 16) * sizeof *buf);
	for (int y = 0; c && y < g.h; y += side)
		for (int x = 0; x < g.w; x += side) {
			int rx = (x - margin > 0 ? x - margin : 0) & ~15;
			int ry = (y - margin > 0 ? y - margin : 0) & ~15;
			int rw = (x + side + margin < g.w ? x + side + margin : g.w) - rx;
			int rh = (y + side + margin < g.h ? y + side + margin : g.h) - ry;
			read_mem(&m, rx, ry, rw, rh, buf, (size_t)rw);
			CHECK(texture_fill_region(c, buf, (size_t)rw, rx, ry, rw, rh,
			                          NULL) == 0, "region fill");
			for (int i = y; i < y + side && i < g.h; i++)
				for (int j = x; j < x + side && j < g.w; j++) {
					double e = fabs(buf[(size_t)(i - ry) * rw + (j - rx)] -
					                whole[(size_t)i * g.w + j]);
					worst = e > worst ? e : worst;
				}
		}
	printf("# fill by regions of %d with a margin of %d against the whole: "
	       "max %.3g m\n", side, margin, worst);
	CHECK(worst < 0.01, "region fill differs by %.3g m", worst);
	/* The fill is smooth: no value beyond the valid range by more than
	 * the relief does. */
	double zmin, zmax;
	range_of(g.z, n, &zmin, &zmax);
	double fmin, fmax;
	range_of(whole, n, &fmin, &fmax);
	CHECK(fmin > zmin - 0.5 * (zmax - zmin) && fmax < zmax + 0.5 * (zmax - zmin),
	      "fill range %g..%g for heights %g..%g", fmin, fmax, zmin, zmax);
	texture_fill_coarse_free(c);
	free(buf);
	free(whole);
	grid_free(&g);
	CASE_END("the fill by regions with a margin equals the whole raster's");
}

/* Tiles of T with halo H against the global transform: Byte levels of c
 * (E = 2 and 5). */
static void tiled(const struct tgrid *g, int tile, int halo, double alpha,
                  double enhance)
{
	size_t n = (size_t)g->w * g->h;
	struct texture_params p = params_of(g, alpha, 1);
	p.enhance = enhance;
	float *ref = render(g, &p);
	struct texture_tiling t;
	int holes = has_nan(g);
	if (!CHECK(ref && texture_tiling_init(&t, g->w, g->h, tile, halo,
	                                      holes) == 0, "tiling"))
		return;
	struct mem_reader m = { g->z, g->w };
	struct texture_low *lo = texture_low_new(&t, &p, read_mem, (void *)&m);
	float *out = malloc(n * sizeof *out);
	int side = tile + 2 * halo + 2 * t.margin + 16;
	float *buf = malloc((size_t)side * side * sizeof *buf);
	CHECK(lo != NULL, "texture_low_new: %s", error_message());
	for (int ty = 0; lo && ty < t.ty; ty++)
		for (int tx = 0; tx < t.tx; tx++) {
			int r[4], rd[4];
			texture_tile_rects(&t, tx, ty, r, rd);
			read_mem(&m, rd[0], rd[1], rd[2], rd[3], buf, (size_t)rd[2]);
			CHECK(texture_tile(lo, tx, ty, buf, (size_t)rd[2],
			                   out + (size_t)r[1] * g->w + r[0],
			                   (size_t)g->w) == 0, "tile: %s",
			      error_message());
		}
	long beyond = 0, valid = 0;
	int worst = 0, nan_bad = 0;
	double dc = 0;
	for (size_t i = 0; lo && i < n; i++) {
		if (isnan(ref[i]) || isnan(out[i])) {
			nan_bad += isnan(ref[i]) != isnan(out[i]);
			continue;
		}
		valid++;
		int d = abs((int)lroundf(254 * ref[i]) - (int)lroundf(254 * out[i]));
		beyond += d > 1;
		worst = d > worst ? d : worst;
		dc = fabs(ref[i] - out[i]) > dc ? fabs(ref[i] - out[i]) : dc;
	}
	printf("# %s tiles %d halo %d detail %.2f E %g: max |dc| %.2g, %ld of "
	       "%ld beyond 1 level, max %d\n", g->name, tile, halo, alpha,
	       enhance, dc, beyond, valid, worst);
	CHECK(nan_bad == 0, "%d NaN misplaced", nan_bad);
	CHECK(beyond <= valid / 1000 && worst <= 2, "%ld beyond 1 level, max %d",
	      beyond, worst);
	texture_low_free(lo);
	free(buf);
	free(out);
	free(ref);
}

static void case_tiles(void)
{
	CASE_BEGIN();
	struct tgrid g;
	synthetic(&g, 700, 643, 13);
	tiled(&g, 256, 64, 2.0 / 3, 2);
	tiled(&g, 200, 100, 0.5, 5);
	tiled(&g, 300, 64, 1.5, 2);
	for (int i = 0; i < g.h; i++)
		for (int j = 0; j < g.w; j++)
			if ((i - 250) * (i - 250) + (j - 260) * (j - 260) < 2500 ||
			    (j > 640 && i > 500))
				g.z[(size_t)i * g.w + j] = NAN;
	snprintf(g.name, sizeof g.name, "synthetic 700x643 with holes");
	tiled(&g, 256, 64, 2.0 / 3, 2);
	grid_free(&g);
	if (real_dem(&g, "jacksboro_fault_dem.tif")) {
		tiled(&g, 128, 64, 2.0 / 3, 2);
		tiled(&g, 100, 50, 1.5, 2);
		grid_free(&g);
	}
	if (real_dem(&g, "terra_elev_luxembourg.tif")) {
		tiled(&g, 32, 16, 2.0 / 3, 2);
		grid_free(&g);
	}
	CASE_END("tiles against the global transform: 99.9 %% within 1 Byte "
	         "level, none beyond 2");
}

static void case_tiles_threads(void)
{
	CASE_BEGIN();
	struct tgrid g;
	synthetic(&g, 300, 280, 17);
	for (int i = 100; i < 140; i++)
		for (int j = 90; j < 150; j++)
			g.z[(size_t)i * g.w + j] = NAN;
	struct texture_params p = params_of(&g, 2.0 / 3, 0);
	struct texture_tiling t;
	texture_tiling_init(&t, g.w, g.h, 128, 64, 1);
	struct mem_reader m = { g.z, g.w };
	float *out[2];
	size_t n = (size_t)g.w * g.h;
	int side = t.tile + 2 * t.halo + 2 * t.margin + 16;
	float *buf = malloc((size_t)side * side * sizeof *buf);
	int nt = omp_get_max_threads();
	for (int k = 0; k < 2; k++) {
		omp_set_num_threads(k + 1);
		out[k] = malloc(n * sizeof *out[k]);
		struct texture_low *lo = texture_low_new(&t, &p, read_mem, &m);
		for (int ty = 0; lo && ty < t.ty; ty++)
			for (int tx = 0; tx < t.tx; tx++) {
				int r[4], rd[4];
				texture_tile_rects(&t, tx, ty, r, rd);
				read_mem(&m, rd[0], rd[1], rd[2], rd[3], buf, (size_t)rd[2]);
				texture_tile(lo, tx, ty, buf, (size_t)rd[2],
				             out[k] + (size_t)r[1] * g.w + r[0], (size_t)g.w);
			}
		CHECK(lo != NULL, "texture_low_new");
		texture_low_free(lo);
	}
	omp_set_num_threads(nt);
	CHECK(memcmp(out[0], out[1], n * sizeof *out[0]) == 0,
	      "tiles differ on 1 and 2 threads");
	free(out[0]);
	free(out[1]);
	free(buf);
	grid_free(&g);
	CASE_END("tiles: the same floats on 1 and 2 threads");
}

static void case_plan(void)
{
	CASE_BEGIN();
	struct texture_tiling t;
	CHECK(texture_plan(4096, 4096, 0, 2, 0, 1, 0, &t) == 0, "no limit: global");
	CHECK(texture_plan(4096, 4096, 0, 2, 1e9, 1, 0, &t) == 0, "1 GB: global");
	int r = texture_plan(8192, 8192, 1, 2, 64 << 20, 1, 0, &t);
	CHECK(r == 1 && texture_tiling_bytes(&t, 2) <= (size_t)64 << 20,
	      "8192^2 in 64 MiB: tiles (%d), %zu bytes", r,
	      r == 1 ? texture_tiling_bytes(&t, 2) : 0);
	printf("# 8192^2 in 64 MiB: tiles of %d, halo %d, %.1f MiB\n", t.tile,
	       t.halo, texture_tiling_bytes(&t, 2) / 1048576.0);
	r = texture_plan(32768, 32768, 1, 2, 256 << 20, 1, 0, &t);
	CHECK(r == 1, "32768^2 in 256 MiB");
	printf("# 32768^2 in 256 MiB: tiles of %d, halo %d, %.1f MiB\n", t.tile,
	       t.halo, texture_tiling_bytes(&t, 2) / 1048576.0);
	CHECK(texture_plan(32768, 32768, 1, 2, 1 << 20, 1, 0, &t) == -1,
	      "1 MiB is too little");
	CASE_END("the plan: global when it fits, else the largest tiles that do");
}


/* texture_run() through render_run(): what its sinks receive. */
struct collect {
	int ww, wh, planes;
	float *v;                  /* PLANES x WW x WH, NaN until delivered */
	int puts, bad;             /* blocks taken, blocks out of order */
	int band_y, band_h, next_x;
};

static int collect_row(void *data, int y, const float *c, size_t plane)
{
	struct collect *k = data;
	for (int p = 0; p < k->planes; p++)
		memcpy(k->v + ((size_t)p * k->wh + y) * k->ww, c + p * plane,
		       sizeof(float) * (size_t)k->ww);
	k->puts++;
	return 0;
}

/* Blocks: left to right within a band of the same rows, bands in order,
 * each pixel once. */
static int collect_block(void *data, int x, int y, int w, int h,
                         const float *c, size_t stride, size_t plane)
{
	struct collect *k = data;
	if (k->puts == 0) {
		k->band_y = y;
		k->band_h = h;
		k->bad += y != 0;
	} else if (y != k->band_y) {
		k->bad += k->next_x != k->ww || y != k->band_y + k->band_h;
		k->band_y = y;
		k->band_h = h;
		k->next_x = 0;
	}
	k->bad += h != k->band_h || x != k->next_x;
	k->next_x = x + w;
	for (int p = 0; p < k->planes; p++)
		for (int i = 0; i < h; i++)
			for (int j = 0; j < w; j++) {
				float *o = k->v + ((size_t)p * k->wh + y + i) * k->ww + x + j;
				k->bad += !isnan(*o) && p == 0;
				*o = c[p * plane + (size_t)i * stride + j];
			}
	k->puts++;
	return 0;
}

/* A job of G's heights in memory for -m texture: rows spaced DX, DY,
 * window (X0, Y0, W, H), t with a heights plane. */
static void texture_job(const struct tgrid *g, const double *dx,
                        const double *dy, const int win[4], double alpha,
                        struct render_job *job)
{
	memset(job, 0, sizeof *job);
	job->w = g->w;
	job->h = g->h;
	job->dx = dx;
	job->dy = dy;
	job->zfactor = 1;
	job->method = &shade_texture;
	job->z = g->z;
	job->lights = 1;
	job->heights = true;
	job->wx0 = win[0];
	job->wy0 = win[1];
	job->ww = win[2];
	job->wh = win[3];
	job->texture.alpha = alpha;
	job->texture.enhance = 2;
}

static struct collect run_job(const struct render_job *job, int blocks)
{
	struct collect k = { job->ww, job->wh, render_planes(job), NULL, 0, 0,
	                     0, 0, 0 };
	size_t n = (size_t)k.planes * k.ww * k.wh;
	k.v = malloc(n * sizeof *k.v);
	for (size_t i = 0; i < n; i++)
		k.v[i] = NAN;
	struct render_job j = *job;
	if (blocks)
		j.block_sink = collect_block;
	if (render_run(&j, collect_row, &k, NULL, NULL) < 0) {
		printf("# render_run: %s\n", error_message());
		k.bad++;
	}
	k.bad += blocks && k.next_x != k.ww;
	return k;
}

static void case_run(void)
{
	CASE_BEGIN();
	struct tgrid g;
	synthetic(&g, 301, 257, 4);
	int h = g.h, win[4] = { 37, 50, 200, 150 };
	double alpha = 0.8;
	/* rows spaced as a Mercator raster from 40 to 60 N is: 30 m on the
	 * ground at the equator, times cos(latitude) */
	double *dx = malloc(sizeof *dx * h), *dy = malloc(sizeof *dy * h);
	for (int r = 0; r < h; r++) {
		double lat = (60 - 20.0 * (r + 0.5) / h) * M_PI / 180;
		dx[r] = dy[r] = 30 * cos(lat);
	}
	double mid = (dx[(h - 1) / 2] + dx[h / 2]) / 2;
	int failed;
	float *gain = texture_run_row_gains(dx, h, mid, alpha, &failed);
	CHECK(gain && !failed, "row gains");
	CHECK(texture_run_row_gains(dy, 1, dy[0], alpha, &failed) == NULL &&
	      !failed, "no gains for one spacing");
	/* the reference: t of the whole raster at the middle's spacing, each
	 * row times (dx_mid / dx_r)^alpha */
	struct tgrid m = g;
	m.dx = m.dy = mid;
	struct texture_params p = params_of(&m, alpha, 0);
	double *ref = reference(&m, &p);
	struct render_job job;
	texture_job(&g, dx, dy, win, alpha, &job);
	job.texture.row_gain = gain;
	double worst[3] = { 0, 0, 0 };
	int zbad = 0;
	struct collect k[3];
	for (int mode = 0; mode < 3; mode++) {
		/* the exact transform by rows, by blocks; tiles of 256 */
		job.mem_limit = mode == 2 ? 65536 : 0;
		k[mode] = run_job(&job, mode == 1);
		CHECK(k[mode].bad == 0, "mode %d: %d blocks out of order", mode,
		      k[mode].bad);
		for (int y = 0; y < win[3]; y++)
			for (int x = 0; x < win[2]; x++) {
				size_t i = (size_t)(win[1] + y) * g.w + win[0] + x;
				size_t o = (size_t)y * win[2] + x;
				double e = fabs(k[mode].v[o] -
				                ref[i] * pow(mid / dx[win[1] + y], alpha));
				if (!(e <= worst[mode]))
					worst[mode] = e;
				zbad += k[mode].v[(size_t)win[2] * win[3] + o] != g.z[i];
			}
	}
	printf("# 301 x 257 rows spaced 30 cos(lat), 40..60 N, window 200 x 150: "
	       "|t - ref (dx_mid/dx_r)^alpha| %.3g (rows), %.3g (blocks), %.3g "
	       "(tiles)\n", worst[0], worst[1], worst[2]);
	CHECK(worst[0] <= T_TOL && worst[1] <= T_TOL, "exact: %g, %g", worst[0],
	      worst[1]);
	CHECK(worst[2] <= 2e-3, "tiles: %g", worst[2]);
	CHECK(zbad == 0, "%d heights of the plane differ", zbad);
	CHECK(memcmp(k[0].v, k[1].v, sizeof(float) * k[0].planes * win[2] *
	             win[3]) == 0, "rows and blocks differ");
	/* the tone, and a hole: NaN there, and nowhere else */
	job.texture.tone = 1;
	job.texture.row_gain = NULL;
	job.mem_limit = 0;
	g.z[(size_t)120 * g.w + 100] = NAN;
	struct collect c = run_job(&job, 0);
	int nan = 0, out = 0;
	for (size_t i = 0; i < (size_t)win[2] * win[3]; i++) {
		nan += isnan(c.v[i]);
		out += !(c.v[i] >= 0 && c.v[i] <= 1) && !isnan(c.v[i]);
	}
	CHECK(nan == 1 && isnan(c.v[(size_t)(120 - win[1]) * win[2] + 100 -
	                            win[0]]) && out == 0,
	      "tone: %d NaN, %d out of [0, 1]", nan, out);
	for (int i = 0; i < 3; i++)
		free(k[i].v);
	free(c.v);
	free(ref);
	free(gain);
	free(dx);
	free(dy);
	grid_free(&g);
	CASE_END("texture_run: a window of the exact transform by rows and by "
	         "blocks and of tiles, the row gains of a raster spaced by row, "
	         "the heights plane, the tone, a hole");
}

int main(void)
{
	GDALAllRegister();
	CPLSetConfigOption("GDAL_PAM_ENABLED", "NO");
	case_synthetic();
	case_normalisation();
	case_rounding();
	case_real();
	case_brown();
	case_threads();
	case_holes();
	case_fill_regions();
	case_tiles();
	case_tiles_threads();
	case_plan();
	case_run();
	return unit_exit();
}
