/* shade_exaggerated.c - multiscale exaggerated shading (paper eqs. 3-5).
 *
 * For each band i = 0..b-1, with unit normals n_i and n_{i+1}:
 *     p_i  = l - n_{i+1} (n_{i+1} . l)         the light projected into the
 *                                              plane of the smoother normal
 *     c_i  = clamp(a n_i . p_i / sqrt(|p_i|^2 + eps^2), -1, 1)
 * and c = clamp(1/2 + 1/2 (k_b n_b . l + sum k_i c_i), 0, 1).
 * The fields hold unnormalised m = (-w zx, -w zy, w); each is
 * normalised here, once per use.  eps makes the detail term fade to 0
 * where n_{i+1} points straight at the light instead of dividing by 0. */
#include <math.h>
#include <string.h>

#include "shade.h"

/* One row of detail term i, in float so that it vectorises.  HAS_W is a
 * constant at each call, so each variant is compiled without the branch.
 * A zero weight (nodata) gives a zero vector, never a division by 0.
 * Branch-free, so that it vectorises (checked with -fopt-info-vec). */
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
#define HOT __attribute__((target_clones("avx512f", "avx2", "default")))
#else
#define HOT
#endif

HOT static void detail_row_w(const float *restrict p0, const float *restrict q0,
                             const float *restrict w0, const float *restrict p1,
                             const float *restrict q1, const float *restrict w1,
                             int n, const struct shade_params *prm,
                             float *restrict sum);
HOT static void detail_row_1(const float *restrict p0, const float *restrict q0,
                             const float *restrict p1, const float *restrict q1,
                             int n, const struct shade_params *prm,
                             float *restrict sum);

/* c_i of one cell (clamped, before its weight k_i), in three steps: m_i
 * = (P0, Q0, AZ0) and m_{i+1} = (P1, Q1, AZ1), light (LX, LY, LZ).  A
 * zero vector (nodata) gives 0 through a finite inverse, without a
 * branch.  First 1 / |m_{i+1}|: */
static inline __attribute__((always_inline)) float
detail_inverse(float p1, float q1, float az1)
{
	float m1 = p1 * p1 + q1 * q1 + az1 * az1;
	m1 = m1 > 1e-30f ? m1 : 1e-30f;
	return 1.0f / sqrtf(m1);
}

/* then, from I1 = detail_inverse(), the numerator a m_i . p and the
 * square of the denominator, |m_i|^2 (|p|^2 + eps^2): n_i . p / sqrt(|p|^2
 * + eps^2) with n_i = m_i / |m_i| takes one square root for both norms
 * (|p| <= 1, so |m_i|^2 |p|^2 stays finite); */
static inline __attribute__((always_inline)) void
detail_terms(float p0, float q0, float az0, float p1, float q1, float az1,
             float i1, float lx, float ly, float lz, float a, float eps2,
             float *num, float *den2)
{
	float m0 = p0 * p0 + q0 * q0 + az0 * az0;
	m0 = m0 > 1e-30f ? m0 : 1e-30f;
	float sx = p1 * i1, sy = q1 * i1, sz = az1 * i1;
	float sl = sx * lx + sy * ly + sz * lz;
	float px = lx - sx * sl, py = ly - sy * sl, pz = lz - sz * sl;
	float mp = p0 * px + q0 * py + az0 * pz;
	*num = a * mp;
	*den2 = m0 * (px * px + py * py + pz * pz + eps2);
}

/* and the clamped quotient. */
static inline __attribute__((always_inline)) float
detail_clamp(float num, float den2)
{
	float ci = num / sqrtf(den2);
	ci = ci > -1.0f ? ci : -1.0f;
	return ci < 1.0f ? ci : 1.0f;
}

static inline __attribute__((always_inline)) float
detail_cell(float p0, float q0, float az0, float p1, float q1, float az1,
            float lx, float ly, float lz, float a, float eps2)
{
	float num, den2;
	detail_terms(p0, q0, az0, p1, q1, az1, detail_inverse(p1, q1, az1), lx,
	             ly, lz, a, eps2, &num, &den2);
	return detail_clamp(num, den2);
}

/* detail_cell() over a row, in blocks of cells, as a pipeline of its
 * three steps: pass s takes the inverses of block s, the terms of block
 * s - 1 and the clamped sums of block s - 2, in one loop.  The cells of
 * the three are independent, so the square roots and divisions of the
 * first and third steps run beside the multiplications of the second
 * (one step per loop over a block, as before, left the divider idle in
 * the second).  Each cell's floats are the same either way.  Blocks of
 * 64 cells rather than 256: the pipeline needs three, and rows of 512
 * cells took 1.06 against 1.19 ns a cell in cache (rows of 2048 the
 * same).  A block's data between the steps: */
#define DETAIL_BLOCK 64

struct detail_block {
	float inv[DETAIL_BLOCK], num[DETAIL_BLOCK], den2[DETAIL_BLOCK];
};

/* The row's arrays and constants, for the steps. */
struct detail_args {
	const float *restrict p0, *restrict q0, *restrict w0;
	const float *restrict p1, *restrict q1, *restrict w1;
	float lx, ly, lz, a, eps2, k;
	float *restrict sum;
};

/* The three steps for cell X of the row; HAS_W as in detail_row. */
static inline __attribute__((always_inline)) float
cell_inverse(const struct detail_args *d, int has_w, int x)
{
	return detail_inverse(d->p1[x], d->q1[x], has_w ? d->w1[x] : 1.0f);
}

static inline __attribute__((always_inline)) void
cell_terms(const struct detail_args *d, int has_w, int x, float inv,
           float *num, float *den2)
{
	float az0 = has_w ? d->w0[x] : 1.0f, az1 = has_w ? d->w1[x] : 1.0f;
	detail_terms(d->p0[x], d->q0[x], az0, d->p1[x], d->q1[x], az1, inv,
	             d->lx, d->ly, d->lz, d->a, d->eps2, num, den2);
}

static inline __attribute__((always_inline)) void
cell_sum(const struct detail_args *d, int x, float num, float den2)
{
	d->sum[x] += d->k * detail_clamp(num, den2);
}

/* One step over the M cells of a block from cell X (STEP 0, 1 or 2: the
 * inverses, the terms, the sums), a loop of its own. */
static inline __attribute__((always_inline)) void
step_one(const struct detail_args *d, int has_w, int step, int x, int m,
         struct detail_block *restrict b)
{
	for (int j = 0; j < m; j++) {
		if (step == 0)
			b->inv[j] = cell_inverse(d, has_w, x + j);
		else if (step == 1)
			cell_terms(d, has_w, x + j, b->inv[j], &b->num[j], &b->den2[j]);
		else
			cell_sum(d, x + j, b->num[j], b->den2[j]);
	}
}

/* One pass of the pipeline over whole blocks, in one loop: the inverses
 * of block B2 at cell X2, the terms of B1 at X1 and the sums of B0 at
 * X0. */
static inline __attribute__((always_inline)) void
step_all(const struct detail_args *d, int has_w, int x2,
         struct detail_block *restrict b2, int x1,
         struct detail_block *restrict b1, int x0,
         const struct detail_block *restrict b0)
{
	for (int j = 0; j < DETAIL_BLOCK; j++) {
		b2->inv[j] = cell_inverse(d, has_w, x2 + j);
		cell_terms(d, has_w, x1 + j, b1->inv[j], &b1->num[j], &b1->den2[j]);
		cell_sum(d, x0 + j, b0->num[j], b0->den2[j]);
	}
}

static inline __attribute__((always_inline)) void
detail_row(const float *restrict p0, const float *restrict q0,
           const float *restrict w0, const float *restrict p1,
           const float *restrict q1, const float *restrict w1, int has_w,
           int n, const struct shade_params *prm, float *restrict sum)
{
	const struct detail_args d = {
		p0, q0, w0, p1, q1, w1, (float)prm->l[0], (float)prm->l[1],
		(float)prm->l[2], (float)prm->a, (float)(prm->eps * prm->eps),
		(float)prm->k[0], sum
	};
	/* whole block s in blk[s % 3]; a last, partial one after them */
	struct detail_block blk[3] __attribute__((aligned(64)));
	const int B = DETAIL_BLOCK, nb = n / B;
	for (int s = 0; s < nb + 2; s++) {
		struct detail_block *b2 = &blk[s % 3], *b1 = &blk[(s + 2) % 3],
		                    *b0 = &blk[(s + 1) % 3];
		if (s >= 2 && s < nb) {
			step_all(&d, has_w, s * B, b2, (s - 1) * B, b1, (s - 2) * B, b0);
			continue;
		}
		if (s < nb)
			step_one(&d, has_w, 0, s * B, B, b2);
		if (s >= 1 && s <= nb)
			step_one(&d, has_w, 1, (s - 1) * B, B, b1);
		if (s >= 2)
			step_one(&d, has_w, 2, (s - 2) * B, B, b0);
	}
	int x = nb * B, m = n - x;
	for (int step = 0; step < 3 && m > 0; step++)
		step_one(&d, has_w, step, x, m, &blk[0]);
}

HOT static void detail_row_w(const float *restrict p0, const float *restrict q0,
                             const float *restrict w0, const float *restrict p1,
                             const float *restrict q1, const float *restrict w1,
                             int n, const struct shade_params *prm,
                             float *restrict sum)
{
	detail_row(p0, q0, w0, p1, q1, w1, 1, n, prm, sum);
}

HOT static void detail_row_1(const float *restrict p0, const float *restrict q0,
                             const float *restrict p1, const float *restrict q1,
                             int n, const struct shade_params *prm,
                             float *restrict sum)
{
	detail_row(p0, q0, NULL, p1, q1, NULL, 0, n, prm, sum);
}

static void exaggerated_detail(const struct field *ni, const struct field *ni1,
                               int i, size_t off, int w,
                               const struct shade_params *p, float *sum)
{
	struct shade_params pk = *p;
	pk.k[0] = p->k[i];
	if (ni->w && ni1->w)
		detail_row_w(ni->p + off, ni->q + off, ni->w + off, ni1->p + off,
		             ni1->q + off, ni1->w + off, w, &pk, sum + off);
	else
		detail_row_1(ni->p + off, ni->q + off, ni1->p + off, ni1->q + off,
		             w, &pk, sum + off);
}

/* Detail term I with a light per cell (eq. 9's l_eff): detail_row's
 * cell formula, so that an unchanged light gives the same floats (it runs
 * only with --principal). */
static void exaggerated_detail_lit(const struct field *ni,
                                   const struct field *ni1, int i, size_t off,
                                   int w, const struct shade_params *prm,
                                   const float *lxs, const float *lys,
                                   const float *lzs, float *sum)
{
	const float a = (float)prm->a, eps2 = (float)(prm->eps * prm->eps);
	const float k = (float)prm->k[i];
	const float *p0 = ni->p + off, *q0 = ni->q + off, *p1 = ni1->p + off,
	            *q1 = ni1->q + off;
	const float *w0 = ni->w ? ni->w + off : NULL,
	            *w1 = ni1->w ? ni1->w + off : NULL;
	for (int x = 0; x < w; x++) {
		float az0 = w0 ? w0[x] : 1.0f, az1 = w1 ? w1[x] : 1.0f;
		sum[off + (size_t)x] += k * detail_cell(p0[x], q0[x], az0, p1[x],
		                                        q1[x], az1, lxs[x], lys[x],
		                                        lzs[x], a, eps2);
	}
}

/* n_b . l at cell J, from the unnormalised m_b (0 at nodata). */
static inline double base_dot(const struct field *nb, size_t j,
                              const double *l)
{
	double z = nb->w ? nb->w[j] : 1.0;
	double m2 = (double)nb->p[j] * nb->p[j] + (double)nb->q[j] * nb->q[j] +
	            z * z;
	return m2 > 0 ? (nb->p[j] * l[0] + nb->q[j] * l[1] + z * l[2]) / sqrt(m2)
	              : 0.0;
}

/* exaggerated_finish() in place on C (the sum in, c out): base_dot()'s
 * and shade_clamp()'s doubles, written without branches so that the row
 * vectorises; HAS_W as in detail_row. */
static inline __attribute__((always_inline)) void
finish_cells(const float *restrict P, const float *restrict Q,
             const float *restrict W, int has_w, int n, const double *l,
             double kb, float *restrict c)
{
	const double l0 = l[0], l1 = l[1], l2 = l[2];
	for (int x = 0; x < n; x++) {
		double z = has_w ? W[x] : 1.0;
		double m2 = (double)P[x] * P[x] + (double)Q[x] * Q[x] + z * z;
		double d = P[x] * l0 + Q[x] * l1 + z * l2;
		double base = m2 > 0 ? d / sqrt(m2 > 0 ? m2 : 1.0) : 0.0;
		double v = 0.5 + 0.5 * (kb * base + c[x]);
		c[x] = (float)(v < 0.0 ? 0.0 : v > 1.0 ? 1.0 : v);
	}
}

HOT static void finish_row_w(const float *restrict p, const float *restrict q,
                             const float *restrict w, int n, const double *l,
                             double kb, float *restrict c)
{
	finish_cells(p, q, w, 1, n, l, kb, c);
}

HOT static void finish_row_1(const float *restrict p, const float *restrict q,
                             int n, const double *l, double kb,
                             float *restrict c)
{
	finish_cells(p, q, NULL, 0, n, l, kb, c);
}

static void exaggerated_finish(const struct field *nb, size_t off, int w,
                               const struct shade_params *p, const float *sum,
                               float *c)
{
	if (c != sum + off)
		memmove(c, sum + off, sizeof(float) * (size_t)w);
	if (nb->w)
		finish_row_w(nb->p + off, nb->q + off, nb->w + off, w, p->l,
		             p->k[p->b], c);
	else
		finish_row_1(nb->p + off, nb->q + off, w, p->l, p->k[p->b], c);
}

static void exaggerated_base(const struct field *nb, size_t off, int w,
                             const struct shade_params *p, float *out)
{
	for (int x = 0; x < w; x++)
		out[x] = (float)(p->k[p->b] * base_dot(nb, off + (size_t)x, p->l));
}

const struct shade_method shade_exaggerated = {
	.name = "exaggerated",
	.summary = "multiscale exaggerated shading (paper eqs. 3-5), the default",
	.multiscale = true,
	.detail = exaggerated_detail,
	.finish = exaggerated_finish,
	.base = exaggerated_base,
	.detail_lit = exaggerated_detail_lit,
};
