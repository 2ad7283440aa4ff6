/* ref_texture.c - method.md section 9 in double precision, from the
 * formulas (see ref_texture.h). */
#include <math.h>
#include <stdlib.h>

#include "ref_texture.h"

/* w(nu) = ((1 + cos(pi nu)) / 2)^2 (cos(pi nu) + 2) / (2 cos^2(pi nu) + 1) */
static double w_of(double nu)
{
	double c = cos(M_PI * nu);
	double a = (1 + c) / 2;
	return a * a * (c + 2) / (2 * c * c + 1);
}

/* S = w(nu) (nu / d)^2 + w(1 - nu) ((1 - nu) / d)^2, nu = k / (2 n). */
static double s_of(int k, int n, double d)
{
	double nu = (double)k / (2 * n);
	return w_of(nu) * (nu / d) * (nu / d) +
	       w_of(1 - nu) * ((1 - nu) / d) * ((1 - nu) / d);
}

/* The DCT-II of N values X (stride XS) into Y (stride YS), FFTW's
 * REDFT10: Y_k = 2 sum_n x_n cos(pi (n + 1/2) k / N). */
static void dct2(const double *x, int xs, double *y, int ys, int n,
                 const double *cosines)
{
	for (int k = 0; k < n; k++) {
		double s = 0;
		for (int i = 0; i < n; i++)
			s += x[(size_t)i * xs] * cosines[(size_t)k * n + i];
		y[(size_t)k * ys] = 2 * s;
	}
}

/* The DCT-III, FFTW's REDFT01:
 * x_n = Y_0 + 2 sum_{k>=1} Y_k cos(pi (n + 1/2) k / N); after a DCT-II,
 * 2N times the values. */
static void dct3(const double *y, int ys, double *x, int xs, int n,
                 const double *cosines)
{
	for (int i = 0; i < n; i++) {
		double s = 0;
		for (int k = 1; k < n; k++)
			s += y[(size_t)k * ys] * cosines[(size_t)k * n + i];
		x[(size_t)i * xs] = y[0] + 2 * s;
	}
}

/* cos(pi (i + 1/2) k / n) at [k][i]. */
static double *cosine_table(int n)
{
	double *c = malloc((size_t)n * n * sizeof *c);
	if (c)
		for (int k = 0; k < n; k++)
			for (int i = 0; i < n; i++)
				c[(size_t)k * n + i] = cos(M_PI * (i + 0.5) * k / n);
	return c;
}

/* X rounded to float when ROUND (Brown's stores), else X. */
static double stored(double x, int round)
{
	return round ? (double)(float)x : x;
}

static int texture(const double *z, int w, int h, double alpha, double dx,
                   double dy, double zmin, double zmax, int round,
                   double *t)
{
	size_t cells = (size_t)w * h;
	double *a = malloc(cells * sizeof *a), *b = malloc(cells * sizeof *b);
	double *cw = cosine_table(w), *ch = cosine_table(h);
	int rc = -1;
	if (!a || !b || !cw || !ch)
		goto done;
	double range = round ? (double)((float)zmax - (float)zmin) : zmax - zmin;
	double scale = range > 0 ?
	        pow(2 / range, 1 - alpha) * pow(2, -alpha) : 0;
	for (size_t i = 0; i < cells; i++)
		a[i] = stored(z[i] * scale, round);
	/* Z: rows, then columns. */
	for (int r = 0; r < h; r++)
		dct2(a + (size_t)r * w, 1, b + (size_t)r * w, 1, w, cw);
	for (size_t i = 0; i < cells; i++)
		b[i] = stored(b[i], round);
	for (int c = 0; c < w; c++)
		dct2(b + c, w, a + c, w, h, ch);
	/* T, with the pair of DCTs' 1 / (4 w h). */
	for (int kr = 0; kr < h; kr++)
		for (int kc = 0; kc < w; kc++) {
			double s = s_of(kc, w, dx) + s_of(kr, h, dy);
			double f = pow(2 * M_PI, alpha) * pow(s, alpha / 2) /
			           (4.0 * w * h);
			size_t k = (size_t)kr * w + kc;
			a[k] = kr == 0 && kc == 0 ? 0 :
			       stored(stored(a[k], round) * f, round);
		}
	/* t: columns, then rows. */
	for (int c = 0; c < w; c++)
		dct3(a + c, w, b + c, w, h, ch);
	for (size_t i = 0; i < cells; i++)
		b[i] = stored(b[i], round);
	for (int r = 0; r < h; r++)
		dct3(b + (size_t)r * w, 1, t + (size_t)r * w, 1, w, cw);
	for (size_t i = 0; i < cells; i++)
		t[i] = stored(t[i], round);
	rc = 0;
done:
	free(a);
	free(b);
	free(cw);
	free(ch);
	return rc;
}

int ref_texture(const double *z, int w, int h, double alpha, double dx,
                double dy, double zmin, double zmax, double *t)
{
	return texture(z, w, h, alpha, dx, dy, zmin, zmax, 0, t);
}

int ref_texture_stored(const double *z, int w, int h, double alpha,
                       double dx, double dy, double zmin, double zmax,
                       double *t)
{
	return texture(z, w, h, alpha, dx, dy, zmin, zmax, 1, t);
}

double ref_texture_tone(double t, double enhance)
{
	return 0.5 + 0.5 * tanh(t * pow(2, enhance / 2 - 1));
}

int ref_texture_byte(double c)
{
	return 1 + (int)lround(254 * c);
}
