/* convolve_variant.h - the inner loops of the exact blur for one vector
 * width, included by gauss.c once per width with
 *     VARIANT  the suffix of the names made here,
 *     VEC      the vector type (a GCC vector of floats),
 *     TARGET   the function attribute that lets the compiler use it.
 * Each output cell is
 *     o = g0 c;  o += g_t (lo_t + hi_t)  for t = 1 .. r, in that order,
 * the taps folded (the kernel is symmetric), lane by lane whatever the
 * width, so every variant makes the same floats.  The loops run over
 * blocks of four vectors whose sums stay in registers while the taps go
 * by; a block narrower than that is made cell by cell.  It defines
 * convolver_VARIANT, a struct convolver of its three loops. */

#define CAT_(a, b) a##_##b
#define CAT(a, b) CAT_(a, b)
#define BLOCK CAT(convolve_block, VARIANT)
#define BLOCKS CAT(convolve_blocks, VARIANT)
/* An unaligned load of a vector (no vector crosses a call, which
 * -Wpsabi warns of in the baseline). */
#define LOAD(v, p) memcpy(&(v), (p), sizeof(VEC))

/* One block of CB cells (or N < CB of them) at OFF: with ROWS (2r + 1
 * row pointers, the centre at r), tap t reads ROWS[r -+ t] + OFF;
 * without, it reads C -+ t. */
TARGET static inline __attribute__((always_inline)) void
BLOCK(const float *const *rows, size_t off, const float *c,
      float *restrict out, int n, const float *restrict kern, int r)
{
	enum { V = sizeof(VEC) / sizeof(float), CB = 4 * V };
	const float g0 = kern[r];
	if (n == CB) {
		VEC a0, a1, a2, a3, l, h;
		LOAD(a0, c);
		LOAD(a1, c + V);
		LOAD(a2, c + 2 * V);
		LOAD(a3, c + 3 * V);
		a0 *= g0;
		a1 *= g0;
		a2 *= g0;
		a3 *= g0;
		for (int t = 1; t <= r; t++) {
			const float g = kern[r + t];
			const float *lo = rows ? rows[r - t] + off : c - t,
			            *hi = rows ? rows[r + t] + off : c + t;
#define TAP(a, k)                                                            \
	do {                                                                     \
		LOAD(l, lo + (k) * V);                                               \
		LOAD(h, hi + (k) * V);                                               \
		a += g * (l + h);                                                    \
	} while (0)
			TAP(a0, 0);
			TAP(a1, 1);
			TAP(a2, 2);
			TAP(a3, 3);
#undef TAP
		}
		memcpy(out, &a0, sizeof a0);
		memcpy(out + V, &a1, sizeof a1);
		memcpy(out + 2 * V, &a2, sizeof a2);
		memcpy(out + 3 * V, &a3, sizeof a3);
		return;
	}
	for (int x = 0; x < n; x++) {
		float o = g0 * c[x];
		for (int t = 1; t <= r; t++) {
			const float *lo = rows ? rows[r - t] + off : c - t,
			            *hi = rows ? rows[r + t] + off : c + t;
			o += kern[r + t] * (lo[x] + hi[x]);
		}
		out[x] = o;
	}
}

/* N cells in blocks from C (ROWS and C as for BLOCK, the offset into
 * the rows the cell's); ROWS is a constant at each call, so the test of
 * it is compiled away. */
TARGET static inline __attribute__((always_inline)) void
BLOCKS(const float *const *rows, const float *c, float *restrict out, int n,
       const float *restrict kern, int r)
{
	enum { CB = 4 * (int)(sizeof(VEC) / sizeof(float)) };
	int x = 0;
	for (; x + CB <= n; x += CB)
		BLOCK(rows, rows ? (size_t)x : 0, c + x, out + x, CB, kern, r);
	if (x < n)
		BLOCK(rows, rows ? (size_t)x : 0, c + x, out + x, n - x, kern, r);
}

/* OUT[x] = sum_t k[t] SRC[x + t - r], x = 0..n-1.  SRC[j] for j in
 * -r..n-1+r must be readable. */
TARGET static void CAT(convolve_row, VARIANT)(const float *restrict src,
                                              float *restrict out, int n,
                                              const float *restrict kern,
                                              int r)
{
	BLOCKS(NULL, src, out, n, kern, r);
}

/* One output row along y: OUT = sum_t k[t] ROWS[t], the rows already
 * reflected, as pairs folded about the centre row. */
TARGET static void CAT(convolve_rows, VARIANT)(const float *const *rows,
                                               float *restrict out, int n,
                                               const float *restrict kern,
                                               int r)
{
	BLOCKS(rows, rows[r], out, n, kern, r);
}

/* Four output rows along y at once, O[m] about ROWS[r + m] (ROWS: 2r + 4
 * rows): at tap t, O[m] reads rows r + m - t and r + m + t, so the four
 * lower rows of a tap are those of the tap before moved up by one, and
 * one new row is loaded below them and one above the upper four.  Each
 * row is loaded once for the four outputs (two output rows at a time
 * loaded it once for two).  Each cell is summed as convolve_rows sums
 * it; the cells past the last whole vector are BLOCK's, one by one. */
TARGET static void CAT(convolve_rows4, VARIANT)(const float *const *rows,
                                                float *const *o, int n,
                                                const float *restrict kern,
                                                int r)
{
	enum { V = sizeof(VEC) / sizeof(float) };
	const float g0 = kern[r];
	int x = 0;
	for (; x + V <= n; x += V) {
		/* l[m], h[m]: the rows O[m] reads below and above its centre at
		 * the current tap */
		VEC l0, l1, l2, l3, h0, h1, h2, h3, a0, a1, a2, a3;
		LOAD(l0, rows[r] + x);
		LOAD(l1, rows[r + 1] + x);
		LOAD(l2, rows[r + 2] + x);
		LOAD(l3, rows[r + 3] + x);
		a0 = g0 * l0;
		a1 = g0 * l1;
		a2 = g0 * l2;
		a3 = g0 * l3;
		h0 = l0;
		h1 = l1;
		h2 = l2;
		h3 = l3;
		for (int t = 1; t <= r; t++) {
			const float g = kern[r + t];
			l3 = l2;
			l2 = l1;
			l1 = l0;
			LOAD(l0, rows[r - t] + x);
			h0 = h1;
			h1 = h2;
			h2 = h3;
			LOAD(h3, rows[r + 3 + t] + x);
			a0 += g * (l0 + h0);
			a1 += g * (l1 + h1);
			a2 += g * (l2 + h2);
			a3 += g * (l3 + h3);
		}
		memcpy(o[0] + x, &a0, sizeof a0);
		memcpy(o[1] + x, &a1, sizeof a1);
		memcpy(o[2] + x, &a2, sizeof a2);
		memcpy(o[3] + x, &a3, sizeof a3);
	}
	if (x < n)
		for (int m = 0; m < 4; m++)
			BLOCK(rows + m, (size_t)x, rows[r + m] + x, o[m] + x, n - x, kern,
			      r);
}

/* This width's loops, for the dispatch in gauss.c. */
static const struct convolver CAT(convolver, VARIANT) = {
	CAT(convolve_row, VARIANT), CAT(convolve_rows, VARIANT),
	CAT(convolve_rows4, VARIANT),
};

#undef LOAD
#undef BLOCKS
#undef BLOCK
#undef CAT
#undef CAT_
#undef VARIANT
#undef VEC
#undef TARGET
