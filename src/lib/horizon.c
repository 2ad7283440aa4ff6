/* horizon.c - the horizon search (method.md section 10).
 *
 * Per direction k of n, with gamma_k = atan(t_k) the elevation of the
 * horizon and t_k the steepest (h_sample - h) / d over the direction's
 * samples (from -1000, nodata skipped):
 *     svf      = (1/n) sum_k (1 - sin(max(gamma_k, 0)))
 *              = 1 - (1/n) sum_k s(max(t_k, 0)),   s(t) = t / sqrt(1 + t^2)
 *     openness = degrees(pi/2 - (1/n) sum_k gamma_k)
 * since sin(atan(t)) = t / sqrt(1 + t^2): the sky-view factor needs no
 * trigonometry, openness one arctangent per direction and cell (of the
 * maximum, not per sample: atan is increasing).  Negative openness is
 * openness of -h: its steepest (h - h_sample) / d is minus the least
 * (h_sample - h) / d, from the same samples in the same pass, and the
 * same floats as negating the heights (negation is exact).
 *
 * The row kernel runs over chunks of HORIZON_CHUNK cells so that the
 * running maximum and the sums stay in L1 while every sample row goes by;
 * for one offset the inner loop is max(t, (s[x] - h[x]) * inv_d) over a
 * contiguous segment, which vectorises (a select: a NaN sample loses, as
 * numpy's fmax has it).  Heights and tangents are floats: a tangent is a
 * difference of two float heights (exact when they are within a factor
 * of two) times a rounded 1/d, within 2 float roundings of the exact
 * one; the sums over directions are floats too (n terms of at most pi/2
 * each, then divided by n).  Measured against the double-precision
 * definition (tests/unit_horizon.c) this stays within 1e-6 for svf and
 * 1e-4 degrees for openness. */
#include <math.h>
#include <stdbool.h>
#include <stdlib.h>
#include <string.h>
#ifdef _OPENMP
#include <omp.h>
#endif

#include "exshade.h"
#include "horizon.h"

#define HORIZON_CHUNK 256

int horizon_check(const struct horizon_params *p)
{
	if (!(p->radius >= 1 && p->radius <= HORIZON_MAX_RADIUS)) {
		error_set("the search radius must be between 1 and %g pixels, "
		          "not %g", HORIZON_MAX_RADIUS, p->radius);
		return -1;
	}
	if (p->directions < 1 || p->directions > HORIZON_MAX_DIRECTIONS) {
		error_set("the number of directions must be between 1 and %d, "
		          "not %d", HORIZON_MAX_DIRECTIONS, p->directions);
		return -1;
	}
	if (p->noise < 0 || p->noise > 3) {
		error_set("the noise removal level must be 0, 1, 2 or 3, not %d",
		          p->noise);
		return -1;
	}
	return 0;
}

double horizon_rmin(const struct horizon_params *p)
{
	static const double percent[4] = { 0, 10, 20, 40 };
	/* nearbyint: half to even in the default rounding mode, as numpy's
	 * round; RVT_py forms R * percent * 0.01, which is the same double
	 * as R * percent / 100 for every integer R up to 10000. */
	return fmax(nearbyint(p->radius * percent[p->noise] / 100), 1);
}

/* The number of steps rmin, rmin + 1/3, ... up to R (the 1e-9 keeps a
 * radius that is a whole number of thirds, as 10, from losing its last
 * step to rounding). */
static int steps_of(const struct horizon_params *p, double rmin)
{
	return (int)floor(3 * (p->radius - rmin) + 1e-9) + 1;
}

struct sample {
	int a, b;
	double d;
};

static int sample_cmp(const void *x, const void *y)
{
	const struct sample *s = x, *t = y;
	if (s->d != t->d)
		return s->d < t->d ? -1 : 1;
	if (s->a != t->a)
		return s->a < t->a ? -1 : 1;
	return (s->b > t->b) - (s->b < t->b);
}

void horizon_offsets_free(struct horizon_offsets *o)
{
	if (!o)
		return;
	free(o->start);
	free(o->a);
	free(o->b);
	free(o->d);
	free(o->inv_d);
	memset(o, 0, sizeof(*o));
}

/* Room for CAP samples in O's arrays (keeping the first M). */
static int offsets_grow(struct horizon_offsets *o, size_t cap)
{
	int *a = realloc(o->a, sizeof(int) * cap);
	if (a)
		o->a = a;
	int *b = a ? realloc(o->b, sizeof(int) * cap) : NULL;
	if (b)
		o->b = b;
	double *d = b ? realloc(o->d, sizeof(double) * cap) : NULL;
	if (d)
		o->d = d;
	float *inv = d ? realloc(o->inv_d, sizeof(float) * cap) : NULL;
	if (inv)
		o->inv_d = inv;
	return inv ? 0 : -1;
}

int horizon_offsets_make(const struct horizon_params *p, double ref,
                         double dx, double dy, struct horizon_offsets *o)
{
	memset(o, 0, sizeof(*o));
	if (horizon_check(p) < 0)
		return -1;
	if (!(ref > 0) || !(dx > 0) || !(dy > 0) || !isfinite(ref) ||
	    !isfinite(dx) || !isfinite(dy)) {
		error_set("the pixel spacing must be positive and finite");
		return -1;
	}
	int n = p->directions;
	double rmin = horizon_rmin(p);
	int steps = steps_of(p, rmin);
	/* Pixels per reference pixel; exactly 1 on square pixels, so that the
	 * products below are RVT_py's to the last bit there. */
	double fx = ref / dx, fy = ref / dy;
	if (p->radius * fmax(fx, fy) > HORIZON_MAX_REACH) {
		error_set("the horizon search would reach %.0f pixels (pixels of "
		          "%g x %g m, reference %g m): at most %d", p->radius *
		          fmax(fx, fy), dx, dy, ref, HORIZON_MAX_REACH);
		return -1;
	}
	struct sample *s = malloc(sizeof(*s) * (size_t)steps);
	size_t cap = (size_t)steps;
	o->n = n;
	o->start = malloc(sizeof(int) * (size_t)(n + 1));
	if (!s || !o->start || offsets_grow(o, cap) < 0)
		goto oom;
	o->ref = ref;
	o->dx = dx;
	o->dy = dy;
	size_t m = 0;
	for (int k = 0; k < n; k++) {
		/* The angle as numpy forms it, (2 pi / n) * k, and its cosine
		 * and sine correctly rounded (glibc); the rounding below is
		 * half to even, as numpy's. */
		double theta = (2 * M_PI / n) * k;
		double c = cos(theta), sn = sin(theta);
		int ns = 0;
		for (int st = 0; st < steps; st++) {
			double r = st / 3.0 + rmin;
			double a = nearbyint(c * r * fy), b = nearbyint(sn * r * fx);
			if (a == 0 && b == 0)
				continue;
			s[ns].a = (int)a;
			s[ns].b = (int)b;
			s[ns].d = sqrt((a * dy) * (a * dy) + (b * dx) * (b * dx));
			ns++;
		}
		qsort(s, (size_t)ns, sizeof(*s), sample_cmp);
		if (m + (size_t)ns > cap) {
			cap = 2 * cap > m + (size_t)ns ? 2 * cap : m + (size_t)ns;
			if (offsets_grow(o, cap) < 0)
				goto oom;
		}
		o->start[k] = (int)m;
		for (int i = 0; i < ns; i++) {
			if (i > 0 && s[i].a == s[i - 1].a && s[i].b == s[i - 1].b)
				continue;
			o->a[m] = s[i].a;
			o->b[m] = s[i].b;
			o->d[m] = s[i].d;
			o->inv_d[m] = (float)(1.0 / s[i].d);
			int ax = abs(s[i].b), ay = abs(s[i].a);
			if (ax > o->reach_x)
				o->reach_x = ax;
			if (ay > o->reach_y)
				o->reach_y = ay;
			m++;
		}
	}
	o->start[n] = (int)m;
	free(s);
	return 0;
oom:
	free(s);
	horizon_offsets_free(o);
	error_set("out of memory");
	return -1;
}

int horizon_reach(const struct horizon_params *p, double ref, double dx,
                  double dy, int *rx, int *ry)
{
	*rx = *ry = 0;
	if (horizon_check(p) < 0)
		return -1;
	if (!(ref > 0) || !(dx > 0) || !(dy > 0) || !isfinite(ref) ||
	    !isfinite(dx) || !isfinite(dy)) {
		error_set("the pixel spacing must be positive and finite");
		return -1;
	}
	double fx = ref / dx, fy = ref / dy;
	if (p->radius * fmax(fx, fy) > HORIZON_MAX_REACH) {
		error_set("the horizon search would reach %.0f pixels (pixels of "
		          "%g x %g m, reference %g m): at most %d", p->radius *
		          fmax(fx, fy), dx, dy, ref, HORIZON_MAX_REACH);
		return -1;
	}
	/* |rint(v)| grows with |v|, and |r cos theta| with r: the farthest
	 * step reaches farthest, in every direction, as in
	 * horizon_offsets_make() (the same products). */
	double rmin = horizon_rmin(p);
	double r = (steps_of(p, rmin) - 1) / 3.0 + rmin;
	int n = p->directions;
	for (int k = 0; k < n; k++) {
		double theta = (2 * M_PI / n) * k;
		double a = fabs(nearbyint(cos(theta) * r * fy)),
		       b = fabs(nearbyint(sin(theta) * r * fx));
		if (a == 0 && b == 0)
			continue;
		*ry = a > *ry ? (int)a : *ry;
		*rx = b > *rx ? (int)b : *rx;
	}
	return 0;
}

int horizon_halo(const struct horizon_params *p, double ref, const double *dx,
                 const double *dy, int rows)
{
	if ((!dx) != (!dy)) {
		error_set("the spacing must give both dx and dy");
		return -1;
	}
	int halo = 0;
	double pdx = NAN, pdy = NAN;
	for (int r = 0; r < (dx ? rows : 1); r++) {
		double sx = dx ? dx[r] : ref, sy = dy ? dy[r] : ref;
		if (sx == pdx && sy == pdy)
			continue;
		int rx, ry;
		if (horizon_reach(p, ref, sx, sy, &rx, &ry) < 0)
			return -1;
		halo = rx > halo ? rx : halo;
		halo = ry > halo ? ry : halo;
		pdx = sx;
		pdy = sy;
	}
	return halo;
}

/* atan(t), branch-free, after Cephes' atanf: the argument reduced to
 * |x| <= tan(pi/8) by atan(t) = pi/4 + atan((t - 1) / (t + 1)) above
 * tan(pi/8) and pi/2 + atan(-1/t) above tan(3 pi/8) (one division for
 * all three), then an odd polynomial of degree 9. */
static inline float atan_f(float t)
{
	float ax = fabsf(t);
	bool big = ax > 2.414213562373095f, mid = ax > 0.4142135623730950f;
	float num = big ? -1.0f : mid ? ax - 1.0f : ax;
	float den = big ? ax : mid ? ax + 1.0f : 1.0f;
	float y0 = big ? 1.5707963267948966f : mid ? 0.7853981633974483f : 0.0f;
	float x = num / den, z = x * x;
	float y = (((8.05374449538e-2f * z - 1.38776856032e-1f) * z +
	            1.99777106478e-1f) * z - 3.33329491539e-1f) * z * x + x;
	return copysignf(y0 + y, t);
}

/* sin(atan(t)) = t / sqrt(1 + t^2) for t >= 0; t is capped at 1e18
 * (where the value is 1 in float) so that t^2 never overflows. */
static inline float sin_atan_f(float t)
{
	t = t < 1e18f ? t : 1e18f;
	return t / sqrtf(1.0f + t * t);
}

float horizon_atanf(float t)
{
	return atan_f(t);
}

float horizon_sin_atanf(float t)
{
	return sin_atan_f(t);
}

#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
#define HOT __attribute__((target_clones("avx512f", "avx2", "default")))
#else
#define HOT
#endif

/* The steepest tangents of one direction over M cells, its samples
 * [J0, J1) of O: TMAX[x] the largest v = (h_sample - h) * inv_d (from
 * -1000) and TMIN[x] the smallest (from +1000: negative openness takes
 * -TMIN, the steepest of -h).  A NaN sample (or centre) never wins a
 * comparison, so it is skipped.  Four samples go by per pass over the
 * cells, so that the running extremes are loaded and stored once per
 * four; the maximum is exact, so the grouping changes no bit. */
#define UP(v, t) ((v) > (t) ? (v) : (t))
#define DOWN(v, t) ((v) < (t) ? (v) : (t))

/* Sample J's row of cells: the segment of the block it reads for the
 * cells from H on. */
static inline const float *sample_at(const struct horizon_offsets *o, int j,
                                     const float *h, ptrdiff_t stride)
{
	return h - (ptrdiff_t)o->a[j] * stride - o->b[j];
}

HOT static void direction_max(const struct horizon_offsets *o, int j0, int j1,
                              const float *restrict h, ptrdiff_t stride, int m,
                              float *restrict tmax)
{
	for (int x = 0; x < m; x++)
		tmax[x] = -1000.0f;
	int j = j0;
	for (; j + 4 <= j1; j += 4) {
		const float *restrict s0 = sample_at(o, j, h, stride),
		                      *restrict s1 = sample_at(o, j + 1, h, stride),
		                      *restrict s2 = sample_at(o, j + 2, h, stride),
		                      *restrict s3 = sample_at(o, j + 3, h, stride);
		float i0 = o->inv_d[j], i1 = o->inv_d[j + 1], i2 = o->inv_d[j + 2],
		      i3 = o->inv_d[j + 3];
		for (int x = 0; x < m; x++) {
			float hx = h[x], t = tmax[x], v;
			v = (s0[x] - hx) * i0;
			t = UP(v, t);
			v = (s1[x] - hx) * i1;
			t = UP(v, t);
			v = (s2[x] - hx) * i2;
			t = UP(v, t);
			v = (s3[x] - hx) * i3;
			tmax[x] = UP(v, t);
		}
	}
	for (; j < j1; j++) {
		const float *restrict s = sample_at(o, j, h, stride);
		float id = o->inv_d[j];
		for (int x = 0; x < m; x++) {
			float v = (s[x] - h[x]) * id;
			tmax[x] = UP(v, tmax[x]);
		}
	}
}

HOT static void direction_min(const struct horizon_offsets *o, int j0, int j1,
                              const float *restrict h, ptrdiff_t stride, int m,
                              float *restrict tmin)
{
	for (int x = 0; x < m; x++)
		tmin[x] = 1000.0f;
	int j = j0;
	for (; j + 4 <= j1; j += 4) {
		const float *restrict s0 = sample_at(o, j, h, stride),
		                      *restrict s1 = sample_at(o, j + 1, h, stride),
		                      *restrict s2 = sample_at(o, j + 2, h, stride),
		                      *restrict s3 = sample_at(o, j + 3, h, stride);
		float i0 = o->inv_d[j], i1 = o->inv_d[j + 1], i2 = o->inv_d[j + 2],
		      i3 = o->inv_d[j + 3];
		for (int x = 0; x < m; x++) {
			float hx = h[x], t = tmin[x], v;
			v = (s0[x] - hx) * i0;
			t = DOWN(v, t);
			v = (s1[x] - hx) * i1;
			t = DOWN(v, t);
			v = (s2[x] - hx) * i2;
			t = DOWN(v, t);
			v = (s3[x] - hx) * i3;
			tmin[x] = DOWN(v, t);
		}
	}
	for (; j < j1; j++) {
		const float *restrict s = sample_at(o, j, h, stride);
		float id = o->inv_d[j];
		for (int x = 0; x < m; x++) {
			float v = (s[x] - h[x]) * id;
			tmin[x] = DOWN(v, tmin[x]);
		}
	}
}

HOT static void direction_both(const struct horizon_offsets *o, int j0, int j1,
                               const float *restrict h, ptrdiff_t stride, int m,
                               float *restrict tmax, float *restrict tmin)
{
	for (int x = 0; x < m; x++) {
		tmax[x] = -1000.0f;
		tmin[x] = 1000.0f;
	}
	int j = j0;
	for (; j + 4 <= j1; j += 4) {
		const float *restrict s0 = sample_at(o, j, h, stride),
		                      *restrict s1 = sample_at(o, j + 1, h, stride),
		                      *restrict s2 = sample_at(o, j + 2, h, stride),
		                      *restrict s3 = sample_at(o, j + 3, h, stride);
		float i0 = o->inv_d[j], i1 = o->inv_d[j + 1], i2 = o->inv_d[j + 2],
		      i3 = o->inv_d[j + 3];
		for (int x = 0; x < m; x++) {
			float hx = h[x], t = tmax[x], u = tmin[x], v;
			v = (s0[x] - hx) * i0;
			t = UP(v, t);
			u = DOWN(v, u);
			v = (s1[x] - hx) * i1;
			t = UP(v, t);
			u = DOWN(v, u);
			v = (s2[x] - hx) * i2;
			t = UP(v, t);
			u = DOWN(v, u);
			v = (s3[x] - hx) * i3;
			tmax[x] = UP(v, t);
			tmin[x] = DOWN(v, u);
		}
	}
	for (; j < j1; j++) {
		const float *restrict s = sample_at(o, j, h, stride);
		float id = o->inv_d[j];
		for (int x = 0; x < m; x++) {
			float v = (s[x] - h[x]) * id;
			tmax[x] = UP(v, tmax[x]);
			tmin[x] = DOWN(v, tmin[x]);
		}
	}
}

/* The sums over directions: of sin(atan(max(t, 0))) (svf), of atan(t)
 * (openness), of atan(-t) for the smallest t (negative openness). */
HOT static void add_sin(const float *restrict t, int m, float *restrict acc)
{
	for (int x = 0; x < m; x++)
		acc[x] += sin_atan_f(t[x] > 0.0f ? t[x] : 0.0f);
}

HOT static void add_atan(const float *restrict t, int m, float sign,
                         float *restrict acc)
{
	for (int x = 0; x < m; x++)
		acc[x] += atan_f(sign * t[x]);
}

void horizon_row(const struct horizon_offsets *o, const float *c,
                 ptrdiff_t stride, int w, const struct horizon_out *out)
{
	float tmax[HORIZON_CHUNK], tmin[HORIZON_CHUNK];
	float sum_sin[HORIZON_CHUNK], sum_up[HORIZON_CHUNK], sum_down[HORIZON_CHUNK];
	bool up = out->svf || out->openness, down = out->openness_negative;
	float inv_n = 1.0f / (float)o->n;
	for (int x0 = 0; x0 < w; x0 += HORIZON_CHUNK) {
		int m = w - x0 < HORIZON_CHUNK ? w - x0 : HORIZON_CHUNK;
		const float *h = c + x0;
		for (int x = 0; x < m; x++)
			sum_sin[x] = sum_up[x] = sum_down[x] = 0.0f;
		for (int k = 0; k < o->n; k++) {
			int j0 = o->start[k], j1 = o->start[k + 1];
			if (up && down)
				direction_both(o, j0, j1, h, stride, m, tmax, tmin);
			else if (up)
				direction_max(o, j0, j1, h, stride, m, tmax);
			else if (down)
				direction_min(o, j0, j1, h, stride, m, tmin);
			if (out->svf)
				add_sin(tmax, m, sum_sin);
			if (out->openness)
				add_atan(tmax, m, 1.0f, sum_up);
			if (down)
				add_atan(tmin, m, -1.0f, sum_down);
		}
		/* svf = 1 - mean sin; openness = degrees(pi/2 - mean gamma). */
		const float half_pi = 1.5707963267948966f, deg = 57.295779513082323f;
		for (int x = 0; x < m; x++) {
			bool nodata = isnan(h[x]);
			if (out->svf)
				out->svf[x0 + x] = nodata ? NAN : 1.0f - sum_sin[x] * inv_n;
			if (out->openness)
				out->openness[x0 + x] =
				    nodata ? NAN : (half_pi - sum_up[x] * inv_n) * deg;
			if (out->openness_negative)
				out->openness_negative[x0 + x] =
				    nodata ? NAN : (half_pi - sum_down[x] * inv_n) * deg;
		}
	}
}

int horizon_reflect(int i, int n)
{
	if (n <= 1)
		return 0;
	int period = 2 * (n - 1);
	int m = i % period;
	if (m < 0)
		m += period;
	return m < n ? m : period - m;
}

/* Block index of the mirror of block index I (raster index I + B0) of
 * an axis of N raster cells, clamped into the block's BN cells. */
static int mirror(int i, int b0, int n, int bn)
{
	int k = horizon_reflect(i + b0, n) - b0;
	return k < 0 ? 0 : k >= bn ? bn - 1 : k;
}

void horizon_reflect_edges(float *block, ptrdiff_t stride, int bx0, int by0,
                           int bw, int bh, int rw, int rh)
{
	/* Rows inside the raster first (their columns outside it), then the
	 * rows outside it, copied whole from their mirrors. */
	for (int y = 0; y < bh; y++) {
		int ry = by0 + y;
		if (ry < 0 || ry >= rh)
			continue;
		float *row = block + (ptrdiff_t)y * stride;
		for (int x = 0; x < bw; x++) {
			int rx = bx0 + x;
			if (rx < 0 || rx >= rw)
				row[x] = row[mirror(x, bx0, rw, bw)];
		}
	}
	for (int y = 0; y < bh; y++) {
		int ry = by0 + y;
		if (ry >= 0 && ry < rh)
			continue;
		int sy = mirror(y, by0, rh, bh);
		memcpy(block + (ptrdiff_t)y * stride, block + (ptrdiff_t)sy * stride,
		       sizeof(float) * (size_t)bw);
	}
}

int horizon_raster(const struct horizon_params *p, const float *z, int w,
                   int h, double ref, const double *dx, const double *dy,
                   int threads, const struct horizon_out *out)
{
	if (w < 1 || h < 1) {
		error_set("empty raster");
		return -1;
	}
	int halo = horizon_halo(p, ref, dx, dy, h);
	if (halo < 0)
		return -1;
	int bw = w + 2 * halo, bh = h + 2 * halo;
	float *block = malloc(sizeof(float) * (size_t)bw * (size_t)bh);
	if (!block) {
		error_set("out of memory");
		return -1;
	}
	for (int y = 0; y < h; y++)
		memcpy(block + (size_t)(y + halo) * bw + halo, z + (size_t)y * w,
		       sizeof(float) * (size_t)w);
	horizon_reflect_edges(block, bw, -halo, -halo, bw, bh, w, h);
	int failed = 0;
#ifdef _OPENMP
	int nt = threads > 0 ? threads : omp_get_max_threads();
#pragma omp parallel num_threads(nt) reduction(| : failed)
#endif
	{
		struct horizon_offsets o;
		bool have = false;
#ifdef _OPENMP
#pragma omp for schedule(dynamic, 4)
#endif
		for (int y = 0; y < h; y++) {
			double sx = dx ? dx[y] : ref, sy = dy ? dy[y] : ref;
			if (failed)
				continue;
			if (!have || sx != o.dx || sy != o.dy) {
				if (have)
					horizon_offsets_free(&o);
				have = horizon_offsets_make(p, ref, sx, sy, &o) == 0;
				if (!have) {
					failed = 1;
					continue;
				}
			}
			size_t at = (size_t)y * w;
			struct horizon_out row = { NULL, NULL, NULL };
			if (out->svf)
				row.svf = out->svf + at;
			if (out->openness)
				row.openness = out->openness + at;
			if (out->openness_negative)
				row.openness_negative = out->openness_negative + at;
			horizon_row(&o, block + (size_t)(y + halo) * bw + halo, bw, w,
			            &row);
		}
		if (have)
			horizon_offsets_free(&o);
	}
	(void)threads;
	free(block);
	if (failed) {
		/* The worker's message is its own thread's. */
		error_set("out of memory");
		return -1;
	}
	return 0;
}
