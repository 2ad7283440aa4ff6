/* unit_normals.c - Horn's slopes with gdaldem's edge, corner and nodata
 * rules (method.md section 2), through normals_pad_row,
 * normals_extrapolate_row and normals_row as the renderer drives them. */
#include <math.h>
#include <stdbool.h>
#include <stdlib.h>
#include <string.h>

#include "normals.h"
#include "unit.h"

/* Slopes of a whole W x H grid (row 0 north), built row by row the way
 * render.c's slopes_row does: real neighbour rows where they exist, an
 * extrapolated row (2 edge - inner) beyond the first and last rows, the
 * row itself when there is only one. */
static void grid_slopes_alg(const float *z, int w, int h, double dx,
                            double dy, double zfactor, bool zt, double *zx,
                            double *zy);
static void grid_slopes(const float *z, int w, int h, double dx, double dy,
                        double zfactor, double *zx, double *zy)
{
	grid_slopes_alg(z, w, h, dx, dy, zfactor, false, zx, zy);
}

/* The same with Zevenbergen and Thorne's slopes when ZT. */
static void grid_slopes_alg(const float *z, int w, int h, double dx,
                            double dy, double zfactor, bool zt, double *zx,
                            double *zy)
{
	size_t pw = (size_t)w + 2;
	float *up = malloc(sizeof(float) * pw), *mid = malloc(sizeof(float) * pw),
	      *down = malloc(sizeof(float) * pw),
	      *tmp = malloc(sizeof(float) * pw);
	if (!up || !mid || !down || !tmp)
		abort();
	for (int y = 0; y < h; y++) {
		const float *row = z + (size_t)y * w;
		normals_pad_row(row, w, mid);
		if (y > 0) {
			normals_pad_row(row - w, w, up);
		} else if (h > 1) {
			normals_pad_row(row + w, w, tmp);
			normals_extrapolate_row(mid, tmp, w, up);
		} else {
			memcpy(up, mid, sizeof(float) * pw);
		}
		if (y < h - 1) {
			normals_pad_row(row + w, w, down);
		} else if (h > 1) {
			normals_pad_row(row - w, w, tmp);
			normals_extrapolate_row(mid, tmp, w, down);
		} else {
			memcpy(down, mid, sizeof(float) * pw);
		}
		if (zt)
			normals_zt_row(up, mid, down, w, y == 0, y == h - 1, true, true,
			               zfactor / (2.0 * dx), zfactor / (2.0 * dy),
			               zx + (size_t)y * w, zy + (size_t)y * w);
		else
			normals_row(up, mid, down, w, y == 0, y == h - 1, true, true,
			            zfactor / (8.0 * dx), zfactor / (8.0 * dy),
			            zx + (size_t)y * w, zy + (size_t)y * w);
	}
	free(up);
	free(mid);
	free(down);
	free(tmp);
}

static bool is_corner(int r, int c, int w, int h)
{
	return (r == 0 || r == h - 1) && (c == 0 || c == w - 1);
}

/* z = A x + B y + C with x east (x = c dx) and y north (y = -r dy, since
 * row 0 is the northern edge).  Horn's slopes are then exactly zx = A,
 * zy = B at every interior and edge pixel (linear extrapolation reproduces
 * the plane).  At the four corners gdaldem's rule repeats the centre column
 * in place of the missing one, so the east-west difference spans one pixel
 * instead of two: zx = A/2 there, while zy = B stays exact.  All heights
 * are small multiples of 1/4, exact in float, so the tolerance is tight. */
static void case_plane(double A, double B, double C, int w, int h,
                       double dx, double dy, double zfactor)
{
	CASE_BEGIN();
	float *z = malloc(sizeof(float) * (size_t)w * h);
	double *zx = malloc(sizeof(double) * (size_t)w * h),
	       *zy = malloc(sizeof(double) * (size_t)w * h);
	for (int r = 0; r < h; r++)
		for (int c = 0; c < w; c++)
			z[r * w + c] = (float)(A * c * dx + B * (-r * dy) + C);
	grid_slopes(z, w, h, dx, dy, zfactor, zx, zy);
	for (int r = 0; r < h; r++)
		for (int c = 0; c < w; c++) {
			double ex = zfactor * A * (is_corner(r, c, w, h) ? 0.5 : 1.0);
			if (!CHECK_NEAR(zx[r * w + c], ex, 1e-12) ||
			    !CHECK_NEAR(zy[r * w + c], zfactor * B, 1e-12)) {
				printf("#     at row %d col %d\n", r, c);
				r = h;
				break;
			}
		}
	CASE_END("horn slopes of plane z = %gx %+gy %+g on %dx%d, dx %g dy %g, "
	         "z factor %g: exact, zx halved at the 4 corners", A, B, C, w, h,
	         dx, dy, zfactor);
	free(z);
	free(zx);
	free(zy);
}

/* Horn on quadratics is exact (the 1-2-1 weights average a linear
 * function to its centre value):  z = x^2 + x y - 2 y^2 gives
 * zx = 2x + y and zy = x - 4y at every interior pixel.  On cubics Horn
 * shows its truncation error, worked out by hand:
 *   x^3:    zx = 4((x+dx)^3 - (x-dx)^3) / (8 dx) = 3x^2 + dx^2,  zy = 0
 *   x^2 y:  zx = 4 y ((x+dx)^2 - (x-dx)^2) / (8 dx) = 2xy,
 *           zy = ((x-dx)^2 + 2x^2 + (x+dx)^2) 2 dy / (8 dy) = x^2 + dx^2/2.
 * x = (c - 3) dx, y = (3 - r) dy on a 7 x 7 grid, dx = 2, dy = 1. */
static void case_quadratic_cubic(void)
{
	enum { N = 7 };
	const double dx = 2, dy = 1;
	float zq[N * N], zc[N * N];
	double qx[N * N], qy[N * N], cx[N * N], cy[N * N];
	for (int r = 0; r < N; r++)
		for (int c = 0; c < N; c++) {
			double x = (c - 3) * dx, y = (3 - r) * dy;
			zq[r * N + c] = (float)(x * x + x * y - 2 * y * y);
			zc[r * N + c] = (float)(x * x * x + x * x * y);
		}
	grid_slopes(zq, N, N, dx, dy, 1.0, qx, qy);
	grid_slopes(zc, N, N, dx, dy, 1.0, cx, cy);

	CASE_BEGIN();
	for (int r = 1; r < N - 1; r++)
		for (int c = 1; c < N - 1; c++) {
			double x = (c - 3) * dx, y = (3 - r) * dy;
			CHECK_NEAR(qx[r * N + c], 2 * x + y, 1e-12);
			CHECK_NEAR(qy[r * N + c], x - 4 * y, 1e-12);
		}
	CASE_END("horn slopes of z = x^2 + xy - 2y^2 exact at interior points "
	         "(zx = 2x + y, zy = x - 4y)");

	CASE_BEGIN();
	for (int r = 1; r < N - 1; r++)
		for (int c = 1; c < N - 1; c++) {
			double x = (c - 3) * dx, y = (3 - r) * dy;
			CHECK_NEAR(cx[r * N + c], 3 * x * x + dx * dx + 2 * x * y,
			           1e-12);
			CHECK_NEAR(cy[r * N + c], x * x + dx * dx / 2, 1e-12);
		}
	/* one value spelled out: x = 2, y = 1 (row 2, col 4): zx = 12 + 4 + 4 */
	CHECK_NEAR(cx[2 * N + 4], 20.0, 1e-12);
	CHECK_NEAR(cy[2 * N + 4], 6.0, 1e-12);
	CASE_END("horn on z = x^3 + x^2 y: zx = 3x^2 + dx^2 + 2xy, "
	         "zy = x^2 + dx^2/2 (truncation computed by hand)");
}

/* The corner rule on a non-planar grid, dx = dy = 1 (inv8 = 1/8):
 *
 *        1  2  4
 *        3  7  5
 *        6  8 13
 *
 * (0,0): missing row extrapolated: 2*(1,2) - (3,7) = (-1,-3); missing left
 *        column = the centre column (-1, 1, 3):
 *           -1 -1 -3 /  1 1 2 /  3 3 7
 *        zx = ((-3 + 4 + 7) - (-1 + 2 + 3)) / 8 = 0.5
 *        zy = ((-1 - 2 - 3) - (3 + 6 + 7)) / 8 = -2.75
 * (0,2): extrapolated row (-3, 3), right column = centre (3, 4, 5):
 *           -3 3 3 / 2 4 4 / 7 5 5
 *        zx = ((3 + 8 + 5) - (-3 + 4 + 7)) / 8 = 1
 *        zy = ((-3 + 6 + 3) - (7 + 10 + 5)) / 8 = -2
 * (2,2): extrapolated row 2*(8,13) - (7,5) = (9,21), right column = centre:
 *           7 5 5 / 8 13 13 / 9 21 21
 *        zx = ((5 + 26 + 21) - (7 + 16 + 9)) / 8 = 2.5
 *        zy = ((7 + 10 + 5) - (9 + 42 + 21)) / 8 = -6.25
 * (2,0): extrapolated row 2*(6,8) - (3,7) = (9,9), left = centre (3,6,9):
 *           3 3 7 / 6 6 8 / 9 9 9
 *        zx = ((7 + 16 + 9) - (3 + 12 + 9)) / 8 = 1
 *        zy = ((3 + 6 + 7) - (9 + 18 + 9)) / 8 = -2.5
 * and, for contrast, edge pixels that are not corners extrapolate both:
 * (0,1): -1 -3 3 / 1 2 4 / 3 7 5   zx = (16 - 4) / 8 = 1.5,
 *                                  zy = (-4 - 22) / 8 = -3.25
 * (1,0):  0 1 2 / -1 3 7 / 4 6 8   zx = (24 - 2) / 8 = 2.75,
 *                                  zy = (4 - 24) / 8 = -2.5
 * (1,1):  plain Horn               zx = (27 - 13) / 8 = 1.75,
 *                                  zy = (9 - 35) / 8 = -3.25 */
static void case_corner_rule(void)
{
	const float z[9] = { 1, 2, 4, 3, 7, 5, 6, 8, 13 };
	const double ex[9] = { 0.5, 1.5, 1.0, 2.75, 1.75, 0.75, 1.0, 3.5, 2.5 };
	const double ey[9] = { -2.75, -3.25, -2.0, -2.5, -3.25, -4.5,
	                       -2.5, -3.25, -6.25 };
	double zx[9], zy[9];
	CASE_BEGIN();
	grid_slopes(z, 3, 3, 1.0, 1.0, 1.0, zx, zy);
	for (int k = 0; k < 9; k++) {
		if (!CHECK_NEAR(zx[k], ex[k], 1e-12) |
		    !CHECK_NEAR(zy[k], ey[k], 1e-12))
			printf("#     at row %d col %d\n", k / 3, k % 3);
	}
	CASE_END("gdaldem corner rule on a non-planar 3x3 grid (corners repeat "
	         "the centre column, edges extrapolate)");

	/* The same grid with dx = 2, dy = 0.5 and z factor 3: every slope
	 * scales by 3/2 (east) and 6 (north). */
	CASE_BEGIN();
	grid_slopes(z, 3, 3, 2.0, 0.5, 3.0, zx, zy);
	for (int k = 0; k < 9; k++) {
		CHECK_NEAR(zx[k], ex[k] * 1.5, 1e-12);
		CHECK_NEAR(zy[k], ey[k] * 6.0, 1e-12);
	}
	CASE_END("slopes scale by z / dx and z / dy (dx 2, dy 0.5, z 3)");
}

/* The nodata rule on the plane z = 3c - 2r + 10 (zx = 3, zy = 2 with
 * dx = dy = 1) with a hole at row 1, col 1:
 *   (1,1): NaN centre -> NaN slopes.
 *   (0,1): the extrapolated row above col 1 is 2*13 - NaN = NaN, and the
 *          cell below is NaN: both take the centre 13:
 *             12 13 18 / 10 13 16 / 8 13 14
 *          zx = (64 - 40) / 8 = 3,  zy = (56 - 48) / 8 = 1
 *   (1,2): left neighbour NaN -> 14:
 *             13 16 19 / 14 14 17 / 9 12 15
 *          zx = (68 - 50) / 8 = 2.25,  zy = (64 - 48) / 8 = 2
 *   (2,2): upper-left NaN -> 12:
 *             12 14 17 / 9 12 15 / 7 10 13
 *          zx = (60 - 37) / 8 = 2.875,  zy = (57 - 40) / 8 = 2.125
 *   (3,3): a corner away from the hole: zx = 1.5, zy = 2. */
static void case_nodata(void)
{
	enum { N = 4 };
	float z[N * N];
	double zx[N * N], zy[N * N];
	for (int r = 0; r < N; r++)
		for (int c = 0; c < N; c++)
			z[r * N + c] = (float)(3 * c - 2 * r + 10);
	z[1 * N + 1] = NAN;
	grid_slopes(z, N, N, 1.0, 1.0, 1.0, zx, zy);
	CASE_BEGIN();
	CHECK_NAN(zx[1 * N + 1]);
	CHECK_NAN(zy[1 * N + 1]);
	CHECK_NEAR(zx[0 * N + 1], 3.0, 1e-12);
	CHECK_NEAR(zy[0 * N + 1], 1.0, 1e-12);
	CHECK_NEAR(zx[1 * N + 2], 2.25, 1e-12);
	CHECK_NEAR(zy[1 * N + 2], 2.0, 1e-12);
	CHECK_NEAR(zx[2 * N + 2], 2.875, 1e-12);
	CHECK_NEAR(zy[2 * N + 2], 2.125, 1e-12);
	CHECK_NEAR(zx[3 * N + 3], 1.5, 1e-12);
	CHECK_NEAR(zy[3 * N + 3], 2.0, 1e-12);
	int nans = 0;
	for (int k = 0; k < N * N; k++)
		nans += isnan(zx[k]) + isnan(zy[k]);
	CHECK_INT(nans, 2);
	CASE_END("nodata: a NaN neighbour (also through extrapolation) takes "
	         "the centre value; a NaN centre gives NaN slopes");

	/* An all-nodata 3x3 grid and a lone valid cell among holes. */
	CASE_BEGIN();
	float h[9];
	for (int k = 0; k < 9; k++)
		h[k] = NAN;
	double hx[9], hy[9];
	grid_slopes(h, 3, 3, 1.0, 1.0, 1.0, hx, hy);
	for (int k = 0; k < 9; k++)
		CHECK_NAN(hx[k]), CHECK_NAN(hy[k]);
	h[4] = 42;
	grid_slopes(h, 3, 3, 1.0, 1.0, 1.0, hx, hy);
	CHECK_NEAR(hx[4], 0.0, 0.0);
	CHECK_NEAR(hy[4], 0.0, 0.0);
	CHECK_NAN(hx[0]);
	CASE_END("nodata: all-NaN grid gives NaN; a lone valid cell is flat");
}

/* One row: the rows above and below are the row itself, so zy = 0; the
 * interior gives the central difference (z[c+1] - z[c-1]) / (2 dx); the
 * two end pixels are corners, where the missing column repeats the centre:
 * (z[1] - z[0]) / (2 dx) and (z[w-1] - z[w-2]) / (2 dx).
 *   z = 1 4 2 8 5, dx = 1: zx = 1.5, 0.5, 2, 1.5, -1.5.
 * One column: zx = 0; the interior gives (z[r-1] - z[r+1]) / (2 dy) and
 * the ends the one-sided difference (extrapolated neighbour):
 *   z = 1 4 2 8 5 (top to bottom), dy = 1:
 *   zy = (-2 - 4)/2 = -3, -0.5, -2, -1.5, (8 - 2)/2 = 3.
 * One cell: flat. */
static void case_single_row_column(void)
{
	const float z[5] = { 1, 4, 2, 8, 5 };
	double zx[5], zy[5];
	CASE_BEGIN();
	const double erow[5] = { 1.5, 0.5, 2.0, 1.5, -1.5 };
	grid_slopes(z, 5, 1, 1.0, 1.0, 1.0, zx, zy);
	for (int k = 0; k < 5; k++) {
		CHECK_NEAR(zx[k], erow[k], 1e-12);
		CHECK_NEAR(zy[k], 0.0, 0.0);
	}
	CASE_END("single-row raster: zy = 0, central differences, halved ends");

	CASE_BEGIN();
	const double ecol[5] = { -3.0, -0.5, -2.0, -1.5, 3.0 };
	grid_slopes(z, 1, 5, 1.0, 1.0, 1.0, zx, zy);
	for (int k = 0; k < 5; k++) {
		CHECK_NEAR(zx[k], 0.0, 0.0);
		CHECK_NEAR(zy[k], ecol[k], 1e-12);
	}
	CASE_END("single-column raster: zx = 0, one-sided differences at ends");

	CASE_BEGIN();
	grid_slopes(z + 3, 1, 1, 1.0, 1.0, 1.0, zx, zy);
	CHECK_NEAR(zx[0], 0.0, 0.0);
	CHECK_NEAR(zy[0], 0.0, 0.0);
	CASE_END("1x1 raster is flat");
}

/* The padding helpers themselves. */
static void case_padding(void)
{
	CASE_BEGIN();
	const float row[4] = { 5, 7, 4, 10 };
	float p[6], q[6];
	normals_pad_row(row, 4, p);
	const float ep[6] = { 3, 5, 7, 4, 10, 16 };
	for (int k = 0; k < 6; k++)
		CHECK_NEAR(p[k], ep[k], 0.0);
	const float one = 9;
	float p1[3];
	normals_pad_row(&one, 1, p1);
	for (int k = 0; k < 3; k++)
		CHECK_NEAR(p1[k], 9.0, 0.0);
	const float row2[4] = { 1, 1, 6, 8 };
	normals_pad_row(row2, 4, q);   /* 1 1 1 6 8 10 */
	float e[6];
	normals_extrapolate_row(p, q, 4, e);
	const float ee[6] = { 5, 9, 13, 2, 12, 22 };
	for (int k = 0; k < 6; k++)
		CHECK_NEAR(e[k], ee[k], 0.0);
	float nrow[2] = { 3, NAN };
	float pn[4];
	normals_pad_row(nrow, 2, pn);
	CHECK_NAN(pn[0]);
	CHECK_NAN(pn[3]);
	CASE_END("normals_pad_row / normals_extrapolate_row: 2a - b, a itself "
	         "with one column, NaN stays NaN");
}

/* Zevenbergen and Thorne (gdaldem -alg ZevenbergenThorne): exact on a
 * plane at every pixel but the corners, where the corner rule makes the
 * missing one of d, f the centre (zx = A/2); exact on the quadratic
 * z = x^2 + x y - 2 y^2 inside (central differences: zx = 2x + y,
 * zy = x - 4y); a NaN neighbour takes the centre value; the differences
 * in single precision, as gdaldem takes them on float heights. */
static void case_zt(void)
{
	enum { W = 6, H = 5 };
	float z[W * H];
	double zx[W * H], zy[W * H];
	const double A = 3, B = -2, dx = 2, dy = 0.5, zf = 1.5;
	for (int r = 0; r < H; r++)
		for (int c = 0; c < W; c++)
			z[r * W + c] = (float)(A * c * dx + B * (-r * dy) + 7);
	grid_slopes_alg(z, W, H, dx, dy, zf, true, zx, zy);
	CASE_BEGIN();
	for (int r = 0; r < H; r++)
		for (int c = 0; c < W; c++) {
			double ex = zf * A * (is_corner(r, c, W, H) ? 0.5 : 1.0);
			if (!CHECK_NEAR(zx[r * W + c], ex, 1e-12) ||
			    !CHECK_NEAR(zy[r * W + c], zf * B, 1e-12)) {
				printf("#     at row %d col %d\n", r, c);
				r = H;
				break;
			}
		}
	CASE_END("ZT slopes of a plane: exact, zx halved at the 4 corners");

	CASE_BEGIN();
	for (int r = 0; r < H; r++)
		for (int c = 0; c < W; c++) {
			double x = (c - 2) * dx, y = (2 - r) * dy;
			z[r * W + c] = (float)(x * x + x * y - 2 * y * y);
		}
	grid_slopes_alg(z, W, H, dx, dy, 1, true, zx, zy);
	for (int r = 1; r < H - 1; r++)
		for (int c = 1; c < W - 1; c++) {
			double x = (c - 2) * dx, y = (2 - r) * dy;
			CHECK_NEAR(zx[r * W + c], 2 * x + y, 1e-12);
			CHECK_NEAR(zy[r * W + c], x - 4 * y, 1e-12);
		}
	/* first row, column 2: b extrapolated, zy = (e - h) / dy */
	CHECK_NEAR(zy[0 * W + 2], (z[0 * W + 2] - z[1 * W + 2]) / dy, 1e-12);
	/* left column, row 2: d extrapolated, zx = (f - e) / dx */
	CHECK_NEAR(zx[2 * W + 0], (z[2 * W + 1] - z[2 * W + 0]) / dx, 1e-12);
	CASE_END("ZT on a quadratic: exact central differences inside, "
	         "one-sided differences on the edges");

	CASE_BEGIN();
	enum { N = 4 };
	float q[N * N];
	double qx[N * N], qy[N * N];
	for (int r = 0; r < N; r++)
		for (int c = 0; c < N; c++)
			q[r * N + c] = (float)(3 * c - 2 * r + 10);
	q[1 * N + 1] = NAN;
	grid_slopes_alg(q, N, N, 1.0, 1.0, 1.0, true, qx, qy);
	CHECK_NAN(qx[1 * N + 1]);
	CHECK_NAN(qy[1 * N + 1]);
	/* (1,2): d is the hole -> e = 14: zx = (15 - 14) / 2 */
	CHECK_NEAR(qx[1 * N + 2], 1.5, 1e-12);
	CHECK_NEAR(qy[1 * N + 2], 2.0, 1e-12);
	/* (2,1): b is the hole -> e = 9: zy = (9 - 7) / 2 */
	CHECK_NEAR(qx[2 * N + 1], 3.0, 1e-12);
	CHECK_NEAR(qy[2 * N + 1], 1.0, 1e-12);
	CASE_END("ZT nodata: a NaN neighbour takes the centre value, a NaN "
	         "centre gives NaN slopes");

	CASE_BEGIN();
	/* 1e8 - 1 is not a float: gdaldem's float difference gives 1e8 */
	const float row[3] = { 1.0f, 5.0f, 1e8f };
	double rx[3], ry[3];
	grid_slopes_alg(row, 3, 1, 1.0, 1.0, 1.0, true, rx, ry);
	CHECK_NEAR(rx[1], 1e8 / 2, 0);
	double win[9] = { 0, 0, 0, 1, 5, 1e8, 0, 0, 0 }, wx, wy;
	normals_zt(win, 0.5, 0.5, &wx, &wy);
	CHECK_NEAR(wx, 1e8 / 2, 0);
	CASE_END("ZT differences in single precision, as gdaldem's on floats");
}

/* normals_field_row against the field written out cell by cell: p =
 * -zx, q = -zy as floats bounded at 1e15, 0 and weight 0 at nodata, and
 * the steepest |zx| or |zy| of the cells with data (0 when not counted),
 * on rows of every length up to 70 (the vector loops' tails). */
static void case_field_row(void)
{
	CASE_BEGIN();
	unsigned seed = 12345;
	for (int w = 1; w <= 70; w++) {
		double zx[70], zy[70];
		float p[70], q[70], wt[70], p1[70], q1[70];
		double want = 0;
		for (int x = 0; x < w; x++) {
			seed = seed * 1103515245u + 12345u;
			int kind = (int)(seed >> 16) % 7;
			double a = ((int)(seed >> 8 & 0xffff) - 32768) / 97.0;
			double b = ((int)(seed & 0xffff) - 32768) / 131.0;
			if (kind == 0)
				a = b = NAN;               /* nodata */
			else if (kind == 1)
				a *= 1e14, b = -2e15;      /* past the bound */
			else if (kind == 2)
				a = -0.0, b = 0.0;
			zx[x] = a;
			zy[x] = b;
			if (!isnan(a) && fmax(fabs(a), fabs(b)) > want)
				want = fmax(fabs(a), fabs(b));
		}
		double got = normals_field_row(zx, zy, w, true, p, q, wt);
		double none = normals_field_row(zx, zy, w, false, p1, q1, NULL);
		CHECK_NEAR(got, want, 0);
		CHECK_NEAR(none, 0, 0);
		for (int x = 0; x < w; x++) {
			bool ok = !isnan(zx[x]);
			double ca = -zx[x] > 1e15 ? 1e15 : -zx[x] < -1e15 ? -1e15 : -zx[x];
			double cb = -zy[x] > 1e15 ? 1e15 : -zy[x] < -1e15 ? -1e15 : -zy[x];
			float ep = ok ? (float)ca : 0.0f, eq = ok ? (float)cb : 0.0f;
			CHECK(memcmp(&p[x], &ep, sizeof ep) == 0 &&
			      memcmp(&q[x], &eq, sizeof eq) == 0 &&
			      memcmp(&p1[x], &ep, sizeof ep) == 0 &&
			      memcmp(&q1[x], &eq, sizeof eq) == 0,
			      "w %d cell %d: p %g q %g, want %g %g", w, x, p[x], q[x],
			      ep, eq);
			CHECK_NEAR(wt[x], ok ? 1.0 : 0.0, 0);
		}
	}
	CASE_END("the finest field's row and its steepest slope, cell by cell");
}

/* A row for the one-pass cases: TRIAL's padded rows (ROWS, 3 rows of
 * WMAX + 2): random heights, W = 1 + TRIAL % WMAX wide, with a NaN (kind
 * 3) or a spike (kind 4, with large inverse spacings) in one cell; its
 * edge flags and inverse spacings; and the general way's slopes
 * (normals_row(), then normals_bound_slopes()) into GX, GY, BAD when a
 * cell of them was NaN or steeper than NORMALS_STEEPEST before the
 * bound: the rows the one-pass ways refuse. */
struct trial_row {
	int trial, w, kind;        /* kind 0-2 plain, 3 a NaN, 4 a spike */
	bool top, bottom, left, right, bad;
	double ix, iy;
};

static void trial_row(int trial, int wmax, unsigned *seed, float *rows,
                      double *gx, double *gy, struct trial_row *t)
{
	int w = 1 + trial % wmax, pw = wmax + 2;
	t->trial = trial;
	t->w = w;
	t->kind = trial % 5;
	for (int r = 0; r < 3; r++)
		for (int c = 0; c < w + 2; c++) {
			*seed = *seed * 1103515245u + 12345u;
			rows[r * pw + c] = (float)((*seed >> 8) % 100000) / 7.0f - 5000.0f;
		}
	*seed = *seed * 1103515245u + 12345u;
	int at = (int)(*seed >> 8) % (w + 2), row = (int)(*seed >> 4) % 3;
	if (t->kind == 3)
		rows[row * pw + at] = NAN;
	if (t->kind == 4)
		rows[row * pw + at] = 3e38f;
	t->top = trial % 7 == 0;
	t->bottom = trial % 11 == 0;
	t->left = trial % 3 == 0;
	t->right = trial % 4 == 0;
	t->ix = (trial % 9 + 1) / 240.0;
	t->iy = (trial % 5 + 1) / 180.0;
	if (t->kind == 4)
		t->ix *= 1e3, t->iy *= 1e3;
	normals_row(rows, rows + pw, rows + 2 * pw, w, t->top, t->bottom, t->left,
	            t->right, t->ix, t->iy, gx, gy);
	t->bad = false;
	for (int x = 0; x < w; x++)
		t->bad |= isnan(gx[x]) || isnan(gy[x]) ||
		          fabs(gx[x]) > NORMALS_STEEPEST ||
		          fabs(gy[x]) > NORMALS_STEEPEST;
	normals_bound_slopes(gx, gy, w);
}

/* A one-pass way made T's row (OK) only if its general way has no bad
 * cell, and made every plain row; counted in MADE or REFUSED.  Returns
 * OK. */
static bool made_as_it_should(bool ok, const struct trial_row *t, int *made,
                              int *refused)
{
	CHECK(!(ok && t->bad), "trial %d (w %d, kind %d): made a row whose "
	      "general way has NaN or steep cells", t->trial, t->w, t->kind);
	CHECK(ok || t->kind >= 3, "trial %d (w %d): a plain row refused",
	      t->trial, t->w);
	*(ok ? made : refused) += 1;
	return ok;
}

/* normals_horn_field_row() against the general way (normals_row(),
 * normals_bound_slopes(), normals_field_row()): bit for bit where it
 * says it made the row, false on every row whose general way has a
 * nodata cell or a slope steeper than NORMALS_STEEPEST, and made on
 * every row without NaN or spike. */
static void case_horn_field_row(void)
{
	CASE_BEGIN();
	enum { W = 67 };
	float rows[3][W + 2];
	double gx[W], gy[W];
	float p[W], q[W], wt[W], gp[W], gq[W], gw[W];
	unsigned seed = 12345;
	int made = 0, refused = 0;
	for (int trial = 0; trial < 400; trial++) {
		struct trial_row t;
		trial_row(trial, W, &seed, &rows[0][0], gx, gy, &t);
		double st = -1;
		bool ok = normals_horn_field_row(rows[0], rows[1], rows[2], t.w,
		                                 t.top, t.bottom, t.left, t.right,
		                                 t.ix, t.iy, true, p, q, wt, &st);
		double gst = normals_field_row(gx, gy, t.w, true, gp, gq, gw);
		if (!made_as_it_should(ok, &t, &made, &refused))
			continue;
		CHECK(memcmp(&st, &gst, sizeof st) == 0, "trial %d: steepest %.17g, "
		      "the general way %.17g", trial, st, gst);
		CHECK(memcmp(p, gp, sizeof(float) * t.w) == 0 &&
		      memcmp(q, gq, sizeof(float) * t.w) == 0 &&
		      memcmp(wt, gw, sizeof(float) * t.w) == 0,
		      "trial %d (w %d): cells differ from the general way", trial, t.w);
	}
	/* both outcomes were exercised: plain rows made, NaN rows refused */
	CHECK(made >= 200 && refused >= 80, "made %d, refused %d", made, refused);
	CASE_END("the one-pass finest field row equals the general way, bit for bit");
}

/* normals_horn_row() against the general way (normals_row(),
 * normals_bound_slopes()): bit for bit where it says it made the row,
 * false on every row whose general way has a nodata cell or a slope
 * steeper than NORMALS_STEEPEST, and made on every row without NaN or
 * spike. */
static void case_horn_row(void)
{
	CASE_BEGIN();
	enum { W = 67 };
	float rows[3][W + 2];
	double zx[W], zy[W], gx[W], gy[W];
	unsigned seed = 54321;
	int made = 0, refused = 0;
	for (int trial = 0; trial < 400; trial++) {
		struct trial_row t;
		trial_row(trial, W, &seed, &rows[0][0], gx, gy, &t);
		bool ok = normals_horn_row(rows[0], rows[1], rows[2], t.w, t.top,
		                           t.bottom, t.left, t.right, t.ix, t.iy, zx,
		                           zy);
		if (!made_as_it_should(ok, &t, &made, &refused))
			continue;
		CHECK(memcmp(zx, gx, sizeof(double) * t.w) == 0 &&
		      memcmp(zy, gy, sizeof(double) * t.w) == 0,
		      "trial %d (w %d): slopes differ from the general way", trial,
		      t.w);
	}
	/* both outcomes were exercised: plain rows made, NaN rows refused */
	CHECK(made >= 200 && refused >= 80, "made %d, refused %d", made, refused);
	CASE_END("the one-pass row of Horn's slopes equals the general way, bit for bit");
}

int main(void)
{
	case_zt();
	/* rising east and north, unequal spacings */
	case_plane(3, 2, 5, 5, 4, 2.0, 0.5, 1.0);
	/* falling east, falling north (rising south), z factor */
	case_plane(-0.5, -4, 20, 3, 3, 1.0, 1.0, 2.5);
	/* 2 x 2: every pixel is a corner */
	case_plane(1.25, -0.75, 0, 2, 2, 4.0, 4.0, 1.0);
	case_quadratic_cubic();
	case_corner_rule();
	case_nodata();
	case_single_row_column();
	case_padding();
	case_field_row();
	case_horn_field_row();
	case_horn_row();
	return unit_exit();
}
