/* texture_fill.c - holes filled by a pyramid of biharmonic relaxations
 * (see texture_fill.h for the definition). */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "exshade.h"
#include "texture_fill.h"

#define OMEGA 1.5f
#define MAX_LEVELS 40
/* Hole cells below which a pass is not worth a parallel region. */
#define PARALLEL_HOLES 20000

/* One level of the pyramid over a region of the raster. */
struct level {
	int w, h;             /* cells of the region at this level */
	int ax, ay;           /* the raster's index of the region's cell (0, 0) */
	float *z;             /* rows STRIDE floats apart */
	size_t stride;
	unsigned char *hole;  /* rows W apart: 1 for a cell to fill */
	long holes;           /* cells still to fill */
	int own;              /* z and hole were allocated for it */
};

struct texture_fill_coarse {
	int w, h;             /* the raster */
	struct level top;     /* level TEXTURE_FILL_LEVEL, filled */
};

static void level_free(struct level *l)
{
	if (l->own) {
		free(l->z);
		free(l->hole);
	}
	l->z = NULL;
	l->hole = NULL;
	l->own = 0;
}

static int level_alloc(struct level *l, int w, int h, int ax, int ay)
{
	l->w = w;
	l->h = h;
	l->ax = ax;
	l->ay = ay;
	l->stride = (size_t)w;
	l->z = malloc((size_t)w * h * sizeof *l->z);
	l->hole = malloc((size_t)w * h);
	l->holes = 0;
	l->own = 1;
	if (!l->z || !l->hole) {
		level_free(l);
		error_set("out of memory for the fill of the holes (%d x %d cells)",
		          w, h);
		return -1;
	}
	return 0;
}

/* Level P from level A: each cell the mean of A's valid cells among its
 * 2 x 2 (A's origin is even, so P's cell j holds A's cells 2j, 2j+1),
 * in a fixed order; a hole where none is valid. */
static int level_down(const struct level *a, struct level *p)
{
	if (level_alloc(p, (a->w + 1) / 2, (a->h + 1) / 2, a->ax / 2,
	                a->ay / 2) < 0)
		return -1;
	long holes = 0;
#pragma omp parallel for schedule(static) reduction(+:holes) \
	if ((long)p->w * p->h > PARALLEL_HOLES)
	for (int i = 0; i < p->h; i++) {
		for (int j = 0; j < p->w; j++) {
			float s = 0;
			int n = 0;
			for (int di = 0; di < 2; di++) {
				int r = 2 * i + di;
				if (r >= a->h)
					break;
				for (int dj = 0; dj < 2; dj++) {
					int c = 2 * j + dj;
					if (c >= a->w)
						break;
					if (!a->hole[(size_t)r * a->w + c]) {
						s += a->z[(size_t)r * a->stride + c];
						n++;
					}
				}
			}
			p->z[(size_t)i * p->stride + j] = n ? s / (float)n : 0.0f;
			p->hole[(size_t)i * p->w + j] = n == 0;
			holes += n == 0;
		}
	}
	p->holes = holes;
	return 0;
}

/* The two cells of level l+1 whose centres bracket cell I of level l
 * (raster indices), as local indices of P's extent [P0, P0 + N), and the
 * weight of the first: a centre (I + 1/2) 2^l is at I/2 - 1/4 in level
 * l+1's index.  Beyond P's extent the nearest cell (the mirror). */
static void bracket(int I, int p0, int n, int *k0, int *k1, float *w0)
{
	int a, b;
	if (I % 2 == 0) {
		a = I / 2 - 1;
		b = I / 2;
		*w0 = 0.25f;
	} else {
		a = (I - 1) / 2;
		b = a + 1;
		*w0 = 0.75f;
	}
	a -= p0;
	b -= p0;
	*k0 = a < 0 ? 0 : a >= n ? n - 1 : a;
	*k1 = b < 0 ? 0 : b >= n ? n - 1 : b;
}

/* The hole cells of A start from the bilinear interpolation of P. */
static void level_prolong(const struct level *p, struct level *a)
{
#pragma omp parallel for schedule(static) if (a->holes > PARALLEL_HOLES)
	for (int i = 0; i < a->h; i++) {
		int r0, r1;
		float wr;
		bracket(a->ay + i, p->ay, p->h, &r0, &r1, &wr);
		const float *p0 = p->z + (size_t)r0 * p->stride;
		const float *p1 = p->z + (size_t)r1 * p->stride;
		for (int j = 0; j < a->w; j++) {
			if (!a->hole[(size_t)i * a->w + j])
				continue;
			int c0, c1;
			float wc;
			bracket(a->ax + j, p->ax, p->w, &c0, &c1, &wc);
			float top = wc * p0[c0] + (1 - wc) * p0[c1];
			float bot = wc * p1[c0] + (1 - wc) * p1[c1];
			a->z[(size_t)i * a->stride + j] = wr * top + (1 - wr) * bot;
		}
	}
}

static int reflect(int i, int n)
{
	while (i < 0 || i >= n)
		i = i < 0 ? -i - 1 : 2 * n - i - 1;
	return i;
}

/* Laplacian^2 of A at cell (I, J), the 13-cell stencil, A mirrored about
 * its edges. */
static float bilaplacian(const struct level *a, int i, int j)
{
	const float *z = a->z;
	ptrdiff_t s = (ptrdiff_t)a->stride;
	if (i >= 2 && j >= 2 && i + 2 < a->h && j + 2 < a->w) {
		const float *p = z + i * s + j;
		float c4 = (p[-1] + p[1]) + (p[-s] + p[s]);
		float d4 = (p[-s - 1] + p[-s + 1]) + (p[s - 1] + p[s + 1]);
		float f4 = (p[-2] + p[2]) + (p[-2 * s] + p[2 * s]);
		return 20 * p[0] - 8 * c4 + 2 * d4 + f4;
	}
#define AT(di, dj) z[reflect(i + (di), a->h) * s + reflect(j + (dj), a->w)]
	float c4 = (AT(0, -1) + AT(0, 1)) + (AT(-1, 0) + AT(1, 0));
	float d4 = (AT(-1, -1) + AT(-1, 1)) + (AT(1, -1) + AT(1, 1));
	float f4 = (AT(0, -2) + AT(0, 2)) + (AT(-2, 0) + AT(2, 0));
	return 20 * AT(0, 0) - 8 * c4 + 2 * d4 + f4;
#undef AT
}

/* TEXTURE_FILL_SWEEPS sweeps of over-relaxed Gauss-Seidel on A's hole
 * cells, colour by colour: colour (I + 2 J) mod 5 of raster indices, so
 * that row I holds its colour C at J = 3 (C - I) mod 5, every fifth. */
static void level_relax(struct level *a)
{
	for (int sweep = 0; sweep < TEXTURE_FILL_SWEEPS; sweep++) {
		for (int colour = 0; colour < 5; colour++) {
#pragma omp parallel for schedule(static) if (a->holes > PARALLEL_HOLES)
			for (int i = 0; i < a->h; i++) {
				int J = (3 * (colour - (a->ay + i))) % 5;
				int j = (J - a->ax) % 5;
				if (j < 0)
					j += 5;
				const unsigned char *hole = a->hole + (size_t)i * a->w;
				float *z = a->z + (size_t)i * a->stride;
				for (; j < a->w; j += 5)
					if (hole[j])
						z[j] -= OMEGA * bilaplacian(a, i, j) / 20;
			}
		}
	}
}

/* Levels LV[1..] built from LV[0] until one has no hole or is level MAX,
 * then filled back down to LV[0]: each level's holes from the one above,
 * relaxed.  PARENT, when not NULL, stands for level MAX + 1 (the
 * raster's coarse fill), from which level MAX's holes start; without it
 * the pyramid also ends at a single cell, a hole only where the raster
 * has no valid pixel at all.  The levels built here are freed. */
static int cascade(struct level *lv, int max, const struct level *parent)
{
	int n = 1, rc = 0;
	while (lv[n - 1].holes > 0 && n - 1 < max &&
	       (parent || lv[n - 1].w > 1 || lv[n - 1].h > 1)) {
		if (level_down(&lv[n - 1], &lv[n]) < 0) {
			rc = -1;
			goto cleanup;
		}
		n++;
	}
	struct level *top = &lv[n - 1];
	if (top->holes > 0) {
		if (parent && n - 1 == max) {
			level_prolong(parent, top);
			level_relax(top);
		} else {
			/* No valid cell anywhere. */
			for (int i = 0; i < top->h; i++)
				for (int j = 0; j < top->w; j++)
					top->z[(size_t)i * top->stride + j] = 0;
		}
	}
	for (int l = n - 2; l >= 0; l--) {
		if (lv[l].holes == 0)
			continue;
		level_prolong(&lv[l + 1], &lv[l]);
		level_relax(&lv[l]);
	}
cleanup:
	for (int l = 1; l < n; l++)
		level_free(&lv[l]);
	return rc;
}

/* Level 0 of a region: Z itself, its holes the NaN cells. */
static int level_zero(struct level *l, float *z, size_t stride, int x0,
                      int y0, int w, int h, unsigned char *hole)
{
	memset(l, 0, sizeof *l);
	l->w = w;
	l->h = h;
	l->ax = x0;
	l->ay = y0;
	l->z = z;
	l->stride = stride;
	l->hole = hole ? hole : malloc((size_t)w * h);
	if (!l->hole) {
		error_set("out of memory for the holes' mask (%d x %d)", w, h);
		return -1;
	}
	long holes = 0;
	for (int i = 0; i < h; i++)
		for (int j = 0; j < w; j++) {
			int nan = isnan(z[(size_t)i * stride + j]);
			l->hole[(size_t)i * w + j] = (unsigned char)nan;
			holes += nan;
		}
	l->holes = holes;
	return 0;
}

int texture_fill_region(const struct texture_fill_coarse *c, float *z,
                        size_t stride, int x0, int y0, int w, int h,
                        unsigned char *hole)
{
	struct level lv[MAX_LEVELS];
	if (w <= 0 || h <= 0)
		return 0;
	if (level_zero(&lv[0], z, stride, x0, y0, w, h, hole) < 0)
		return -1;
	int rc = 0;
	if (lv[0].holes > 0)
		rc = cascade(lv, c ? TEXTURE_FILL_LEVEL - 1 : MAX_LEVELS - 1,
		             c ? &c->top : NULL);
	if (!hole)
		free(lv[0].hole);
	return rc;
}

int texture_fill(float *z, int w, int h, size_t stride, unsigned char *hole)
{
	return texture_fill_region(NULL, z, stride, 0, 0, w, h, hole);
}

struct texture_fill_coarse *texture_fill_coarse_new(int w, int h,
                                                    texture_reader read,
                                                    void *data, int *holes)
{
	const int side = 1 << TEXTURE_FILL_LEVEL;
	struct texture_fill_coarse *c = calloc(1, sizeof *c);
	float *strip = malloc((size_t)side * w * sizeof *strip);
	struct level lv[TEXTURE_FILL_LEVEL + 1];
	int any = 0;
	if (!c || !strip) {
		error_set("out of memory for the coarse fill of the holes");
		goto fail;
	}
	c->w = w;
	c->h = h;
	struct level *top = &c->top;
	if (level_alloc(top, (w + side - 1) / side, (h + side - 1) / side, 0,
	                0) < 0)
		goto fail;
	/* Each strip of SIDE rows makes one row of the level, the same cells
	 * (in the same order of sums) as the whole raster's pyramid. */
	for (int y0 = 0, row = 0; y0 < h; y0 += side, row++) {
		int sh = h - y0 < side ? h - y0 : side;
		if (read(data, 0, y0, w, sh, strip, (size_t)w) < 0)
			goto fail;
		if (level_zero(&lv[0], strip, (size_t)w, 0, y0, w, sh, NULL) < 0)
			goto fail;
		int n = 1, rc = 0;
		any |= lv[0].holes > 0;
		while (n <= TEXTURE_FILL_LEVEL && rc == 0) {
			rc = level_down(&lv[n - 1], &lv[n]);
			n += rc == 0;
		}
		if (rc == 0) {
			const struct level *l = &lv[TEXTURE_FILL_LEVEL];
			memcpy(top->z + (size_t)row * top->stride, l->z,
			       (size_t)top->w * sizeof *top->z);
			memcpy(top->hole + (size_t)row * top->w, l->hole,
			       (size_t)top->w);
			top->holes += l->holes;
		}
		free(lv[0].hole);
		for (int l = 1; l < n; l++)
			level_free(&lv[l]);
		if (rc < 0)
			goto fail;
	}
	/* The levels above, and this one's holes filled from them, as the
	 * whole raster's fill does. */
	{
		struct level up[MAX_LEVELS];
		up[0] = *top;
		up[0].own = 0;
		if (top->holes > 0 && cascade(up, MAX_LEVELS - 1, NULL) < 0)
			goto fail;
	}
	free(strip);
	if (holes)
		*holes = any;
	return c;
fail:
	free(strip);
	texture_fill_coarse_free(c);
	return NULL;
}

void texture_fill_coarse_free(struct texture_fill_coarse *c)
{
	if (!c)
		return;
	level_free(&c->top);
	free(c);
}

size_t texture_fill_coarse_bytes(int w, int h)
{
	const int side = 1 << TEXTURE_FILL_LEVEL;
	size_t cw = (size_t)(w + side - 1) / side, ch = (size_t)(h + side - 1) / side;
	/* The level, the levels above it while it is filled (a third more),
	 * and one strip of rows with its levels. */
	return cw * ch * (sizeof(float) + 1) * 4 / 3 +
	       (size_t)side * w * (sizeof(float) + 1) * 4 / 3;
}

size_t texture_fill_bytes(int w, int h)
{
	/* The mask of level 0, and the levels above (a third of it). */
	return (size_t)w * h + (size_t)w * h * (sizeof(float) + 1) / 3 + 4096;
}
