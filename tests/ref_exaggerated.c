/* ref_exaggerated - an independent, plain double-precision implementation
 * of method.md's exaggerated shading, for comparing exshade against.  It
 * shares no code with src/: its own spacing, Horn window, Gaussian and
 * shading, written straight from the definitions, with the weight channel
 * always blurred.
 *
 *   ref_exaggerated DEM OUT.tif A B AZ ALT Z S SIGMA1 P K [ALG]
 *
 * S = 0 takes the spacing from the CRS.  SIGMA1 is in pixels of the
 * reference spacing, or a ground width with a unit (90m, 1.5km, 100ft).
 * The smoothing is round on the ground (method.md 3b): per output row,
 * the rows around it blurred along y with that row's width, then the row
 * along x with its own, pixels taken as at least 1/8 as wide as they are
 * tall and as tall as wide (exshade's pole cap).  ALG is Horn (the
 * default) or ZevenbergenThorne, the finest slopes of gdaldem -alg (from
 * the same window: zx = (f - d) / (2 dx), zy = (b - h) / (2 dy)).  OUT is
 * a Byte GeoTIFF encoded as
 * 1 + round(254 c), 0 for nodata.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <gdal.h>
#include <geodesic.h>
#include <ogr_srs_api.h>

static int W, H;
static double *Z;            /* NaN = nodata */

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

static int reflect(int i, int n)
{
	while (i < 0 || i >= n)
		i = i < 0 ? -i - 1 : 2 * n - i - 1;
	return i;
}

/* Sampled Gaussian of width SIGMA to 4 sigma, normalised: taps -R..R. */
static double *kernel(double sigma, int *R)
{
	*R = (int)ceil(4 * sigma);
	double *k = malloc(sizeof(double) * (2 * *R + 1)), s = 0;
	for (int i = -*R; i <= *R; i++)
		s += k[i + *R] = exp(-(double)i * i / (2 * sigma * sigma));
	for (int i = 0; i <= 2 * *R; i++)
		k[i] /= s;
	return k;
}

static double *FX, *FY;      /* per row: pixels along x, y per sigma px */

/* Section 3b, straight from its formula, one output row at a time. */
static void blur(const double *in, double *out, double sigma)
{
	double *t = malloc(sizeof(double) * (size_t)W);
	for (int r = 0; r < H; r++) {
		int Ry, Rx;
		double *ky = kernel(sigma * FY[r], &Ry), *kx = kernel(sigma * FX[r], &Rx);
		for (int c = 0; c < W; c++) {
			double a = 0;
			for (int i = -Ry; i <= Ry; i++)
				a += ky[i + Ry] * in[(size_t)reflect(r + i, H) * W + c];
			t[c] = a;
		}
		for (int c = 0; c < W; c++) {
			double a = 0;
			for (int i = -Rx; i <= Rx; i++)
				a += kx[i + Rx] * t[reflect(c + i, W)];
			out[(size_t)r * W + c] = a;
		}
		free(kx);
		free(ky);
	}
	free(t);
}

static double clampd(double v, double lo, double hi)
{
	return v < lo ? lo : v > hi ? hi : v;
}

static void unit(const double *m[3], size_t j, double n[3])
{
	double len = sqrt(m[0][j] * m[0][j] + m[1][j] * m[1][j] + m[2][j] * m[2][j]);
	for (int k = 0; k < 3; k++)
		n[k] = m[k][j] / len;
}

int main(int argc, char **argv)
{
	if (argc != 12 && argc != 13) {
		fprintf(stderr, "usage: ref_exaggerated DEM OUT A B AZ ALT Z S SIGMA1 P K [ALG]\n");
		return 2;
	}
	int zt = argc == 13 && strcmp(argv[12], "ZevenbergenThorne") == 0;
	if (argc == 13 && !zt && strcmp(argv[12], "Horn") != 0) {
		fprintf(stderr, "ref_exaggerated: ALG is Horn or ZevenbergenThorne\n");
		return 2;
	}
	char *suffix;
	double a = atof(argv[3]), az = atof(argv[5]) * M_PI / 180,
	       alt = atof(argv[6]) * M_PI / 180, zf = atof(argv[7]),
	       S = atof(argv[8]), s1 = strtod(argv[9], &suffix), P = atof(argv[10]),
	       K = atof(argv[11]);
	int b = atoi(argv[4]);
	GDALAllRegister();
	GDALDatasetH ds = GDALOpen(argv[1], GA_ReadOnly);
	if (!ds)
		return 1;
	W = GDALGetRasterXSize(ds);
	H = GDALGetRasterYSize(ds);
	size_t n = (size_t)W * H;
	Z = malloc(n * sizeof(double));
	GDALRasterBandH band = GDALGetRasterBand(ds, 1);
	if (GDALRasterIO(band, GF_Read, 0, 0, W, H, Z, W, H, GDT_Float64, 0, 0) !=
	    CE_None) {
		fprintf(stderr, "ref_exaggerated: cannot read %s\n", argv[1]);
		return 1;
	}
	int has;
	double nd = GDALGetRasterNoDataValue(band, &has);
	for (size_t i = 0; i < n; i++)
		if (!isfinite(Z[i]) || (has && (float)Z[i] == (float)nd))
			Z[i] = NAN;
	double gt[6];
	GDALGetGeoTransform(ds, gt);
	double *dx = malloc(sizeof(double) * H), *dy = malloc(sizeof(double) * H);
	const char *wkt = GDALGetProjectionRef(ds);
	OGRSpatialReferenceH srs = *wkt ? OSRNewSpatialReference(wkt) : NULL;
	for (int r = 0; r < H; r++) {
		if (S > 0 || !srs) {
			dx[r] = fabs(gt[1]) * (S > 0 ? S : 1);
			dy[r] = fabs(gt[5]) * (S > 0 ? S : 1);
		} else if (OSRIsGeographic(srs)) {
			struct geod_geodesic g;
			double invf = OSRGetInvFlattening(srs, NULL), s12, a1, a2;
			geod_init(&g, OSRGetSemiMajor(srs, NULL), invf > 0 ? 1 / invf : 0);
			double lat = gt[3] + (r + 0.5) * gt[5];
			geod_inverse(&g, lat, 0, lat, fabs(gt[1]), &s12, &a1, &a2);
			dx[r] = s12;
			geod_inverse(&g, fmax(-90, lat - fabs(gt[5]) / 2), 0,
			             fmin(90, lat + fabs(gt[5]) / 2), 0, &s12, &a1, &a2);
			dy[r] = s12;
		} else {
			double u = OSRGetLinearUnits(srs, NULL);
			dx[r] = fabs(gt[1]) * u;
			dy[r] = fabs(gt[5]) * u;
		}
		if (!(dx[r] > 1e-6 * dy[r]))     /* the pole: as exshade */
			dx[r] = 1e-6 * dy[r];
	}
	/* 3b: the reference spacing, the finer direction of the centre row */
	/* pole cap: for the smoothing, pixels at least 1/8 as wide as tall */
	double *ex = malloc(sizeof(double) * H), *ey = malloc(sizeof(double) * H);
	for (int r = 0; r < H; r++) {
		ex[r] = fmax(dx[r], dy[r] / 8);
		ey[r] = fmax(dy[r], dx[r] / 8);
	}
	double ref = fmin(ex[H / 2], ey[H / 2]);
	FX = malloc(sizeof(double) * H);
	FY = malloc(sizeof(double) * H);
	for (int r = 0; r < H; r++) {
		FX[r] = ref / ex[r];
		FY[r] = ref / ey[r];
	}
	if (strcmp(suffix, "m") == 0)
		s1 /= ref;
	else if (strcmp(suffix, "km") == 0)
		s1 *= 1000 / ref;
	else if (strcmp(suffix, "ft") == 0)
		s1 *= 0.3048 / ref;
	/* m0 = (-w zx, -w zy, w) */
	double *m0[3], *mi[3], *mj[3];
	for (int k = 0; k < 3; k++) {
		m0[k] = calloc(n, sizeof(double));
		mi[k] = calloc(n, sizeof(double));
		mj[k] = calloc(n, sizeof(double));
	}
	for (int r = 0; r < H; r++)
		for (int c = 0; c < W; c++) {
			size_t j = (size_t)r * W + c;
			if (isnan(Z[j]))
				continue;
			double v[3][3];
			for (int i = -1; i <= 1; i++)
				for (int k = -1; k <= 1; k++)
					v[i + 1][k + 1] = neighbour(r, c, i, k) * zf;
			double zx = ((v[0][2] + 2 * v[1][2] + v[2][2]) -
			             (v[0][0] + 2 * v[1][0] + v[2][0])) / (8 * dx[r]);
			double zy = ((v[0][0] + 2 * v[0][1] + v[0][2]) -
			             (v[2][0] + 2 * v[2][1] + v[2][2])) / (8 * dy[r]);
			if (zt) {
				zx = (v[1][2] - v[1][0]) / (2 * dx[r]);
				zy = (v[0][1] - v[2][1]) / (2 * dy[r]);
			}
			m0[0][j] = -zx;
			m0[1][j] = -zy;
			m0[2][j] = 1;
		}
	double l[3] = { sin(az) * cos(alt), cos(az) * cos(alt), sin(alt) };
	double sig[64], kw[64], ksum = 0;
	sig[0] = s1 / sqrt(2);
	for (int i = 1; i <= b; i++)
		sig[i] = s1 * pow(2, (i - 1) / 2.0);
	for (int i = 0; i <= b; i++)
		ksum += pow(sig[i], P);
	for (int i = 0; i <= b; i++)
		kw[i] = K * pow(sig[i], P) / ksum;
	double *sum = calloc(n, sizeof(double));
	/* prev = n_i (mi), cur = n_{i+1} (mj) */
	for (int k = 0; k < 3; k++)
		for (size_t j = 0; j < n; j++)
			mi[k][j] = m0[k][j];
	for (int i = 0; i < b; i++) {
		for (int k = 0; k < 3; k++)
			blur(m0[k], mj[k], sig[i + 1]);
		for (size_t j = 0; j < n; j++) {
			if (isnan(Z[j]))
				continue;
			double ni[3], nj[3], p[3], pl2 = 0, d = 0, dot = 0;
			unit((const double **)mi, j, ni);
			unit((const double **)mj, j, nj);
			for (int k = 0; k < 3; k++)
				d += nj[k] * l[k];
			for (int k = 0; k < 3; k++) {
				p[k] = l[k] - nj[k] * d;
				pl2 += p[k] * p[k];
			}
			for (int k = 0; k < 3; k++)
				dot += ni[k] * p[k] / sqrt(pl2 + 1e-6);
			sum[j] += kw[i] * clampd(a * dot, -1, 1);
		}
		for (int k = 0; k < 3; k++) {
			double *t = mi[k];
			mi[k] = mj[k];
			mj[k] = t;
		}
	}
	unsigned char *out = malloc(n);
	for (size_t j = 0; j < n; j++) {
		if (isnan(Z[j])) {
			out[j] = 0;
			continue;
		}
		double nb[3], base = 0;
		unit((const double **)mi, j, nb);
		for (int k = 0; k < 3; k++)
			base += nb[k] * l[k];
		double c = clampd(0.5 + 0.5 * (kw[b] * base + sum[j]), 0, 1);
		out[j] = (unsigned char)(1 + floor(254 * c + 0.5));
	}
	GDALDatasetH o = GDALCreate(GDALGetDriverByName("GTiff"), argv[2], W, H,
	                            1, GDT_Byte, NULL);
	GDALSetGeoTransform(o, gt);
	GDALSetProjection(o, wkt);
	GDALSetRasterNoDataValue(GDALGetRasterBand(o, 1), 0);
	if (GDALRasterIO(GDALGetRasterBand(o, 1), GF_Write, 0, 0, W, H, out, W, H,
	                 GDT_Byte, 0, 0) != CE_None) {
		fprintf(stderr, "ref_exaggerated: cannot write %s\n", argv[2]);
		return 1;
	}
	GDALClose(o);
	GDALClose(ds);
	return 0;
}
