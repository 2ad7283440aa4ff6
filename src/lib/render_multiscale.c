/* render_multiscale.c - a multiscale method's region: the finest field
 * from the heights, the smoothed scales made one after another (two live
 * at a time, or the coarse ones kept at a coarser level and brought to
 * full resolution a row at a time), each band's detail term shaded as its
 * rows are made, and the finish of eq. 5 (method.md section 5), with the
 * extensions' lights and weights (principal.h, attention.h). */
#include <math.h>
#include <pthread.h>
#ifdef _OPENMP
#include <omp.h>
#endif
#include <stdlib.h>
#include <string.h>

#include "exshade.h"
#include "mem.h"
#include "plan.h"
#include "prefetch.h"
#include "principal.h"
#include "render_parts.h"
#include "team.h"
#include "timing.h"

/* The finest field m_0 = (-w zx, -w zy, w) of the region, rows in
 * parallel, each thread with its own scratch. */
static int base_field(struct region *r, struct field *base)
{
	int w = r->g.w, failed = 0;
	double steepest = 0;
#pragma omp parallel reduction(max : steepest)
	{
		struct slopes s;
		double t0 = timing_now();
		int ok_s = region_slopes_open(&s, w) == 0;
		if (!ok_s) {
#pragma omp atomic write
			failed = 1;
		}
#pragma omp for schedule(dynamic, 32) nowait
		for (int y = 0; y < r->g.h; y++) {
			if (!ok_s)
				continue;
			size_t off = (size_t)y * (size_t)w;
			/* Rows by a pole, a hundredth as wide as high, are steep by
			 * their geometry: not counted. */
			int Y = r->g.y0 + y;
			bool count = r->job->dx[Y] >= 0.01 * r->job->dy[Y];
			double m = region_field_row(r, &s, y, count, base->p + off, base->q + off,
			                     base->w ? base->w + off : NULL);
			steepest = m > steepest ? m : steepest;
		}
		if (ok_s)
			region_slopes_close(&s);
		timing_add(TIMING_GRADIENT, t0);
	}
	r->steepest = fmax(r->steepest, steepest);
	return failed ? -1 : 0;
}

/* The finest field's rows for smooth_method.prepare_rows: each made
 * from the heights as base_field() makes it, the part of an owned row
 * inside F kept in BASE (F's cells, FW wide), and the steepest slope of
 * the owned rows. */
struct base_rows {
	struct region *r;
	struct field *base;
	struct rect f;
	pthread_mutex_t lock;
	double steepest, gradient;   /* merged as makers close */
};

struct base_maker {
	struct base_rows *br;
	struct slopes s;
	double steepest, gradient;
};

static void *base_rows_open(void *data)
{
	struct base_maker *m = calloc(1, sizeof *m);
	if (!m)
		return NULL;
	m->br = data;
	if (region_slopes_open(&m->s, m->br->r->g.w) < 0) {
		free(m);
		return NULL;
	}
	return m;
}

static void base_rows_row(void *maker, int y, bool owner, float *p, float *q,
                          float *wt)
{
	struct base_maker *m = maker;
	const struct base_rows *br = m->br;
	const struct region *r = br->r;
	double t0 = timing_now();
	int Y = r->g.y0 + y;
	bool count = owner && r->job->dx[Y] >= 0.01 * r->job->dy[Y];
	double st = region_field_row(r, &m->s, y, count, p, q, wt);
	m->steepest = st > m->steepest ? st : m->steepest;
	if (owner && y >= br->f.y0 && y < br->f.y1) {
		int fw = br->f.x1 - br->f.x0;
		size_t o = (size_t)(y - br->f.y0) * fw, n = sizeof(float) * fw;
		memcpy(br->base->p + o, p + br->f.x0, n);
		memcpy(br->base->q + o, q + br->f.x0, n);
		if (br->base->w)
			memcpy(br->base->w + o, wt + br->f.x0, n);
	}
	if (timing_on)
		m->gradient += timing_now() - t0;
}

static void base_rows_close(void *maker)
{
	struct base_maker *m = maker;
	struct base_rows *br = m->br;
	pthread_mutex_lock(&br->lock);
	br->steepest = m->steepest > br->steepest ? m->steepest : br->steepest;
	br->gradient += m->gradient;
	pthread_mutex_unlock(&br->lock);
	region_slopes_close(&m->s);
	free(m);
}

/* Attention's end of eq. 5: with the weights renormalised per cell,
 * c = clamp(1/2 + 1/2 s (k_b (n_b . l) + sum), 0, 1), s = K / (k_b +
 * NORM), K = sum_{i<=b} k_i, NORM = sum_{i<b} k_i f_i; the layers (BASE
 * and the detail planes after it, BPLANE apart, or NULL) are scaled
 * alike. */
static bool attention_finish(const struct render_job *job,
                             const struct field *nb, size_t off, int w,
                             const struct shade_params *p, const float *sum,
                             const float *norm, float *c, float *layers,
                             size_t bplane)
{
	int b = p->b;
	double K = 0;
	for (int i = 0; i <= b; i++)
		K += p->k[i];
	/* The base coat: the layer when there is one, else scratch. */
	float *base = layers ? layers : malloc(sizeof(float) * (size_t)(w > 0 ? w : 1));
	if (!base) {               /* out of memory: the row is nodata */
		for (int x = 0; x < w; x++)
			c[x] = NAN;
		return false;
	}
	if (!layers)
		job->method->base(nb, off, w, p, base);
	for (int x = 0; x < w; x++) {
		double den = p->k[b] + norm[x];
		double s = den > 0 ? K / den : 0.0;
		c[x] = (float)shade_clamp(0.5 + 0.5 * s * (base[x] + sum[x]), 0.0,
		                          1.0);
		for (int k = 1; layers && k <= b; k++)
			layers[k * bplane + x] *= (float)s;
	}
	if (layers)
		for (int x = 0; x < w; x++)
			layers[x] *= (float)(p->k[b] + norm[x] > 0
			                     ? K / (p->k[b] + norm[x]) : 0.0);
	else
		free(base);
	return true;
}

/* A field's cells from OFF on, as a field of its own. */
static struct field field_at(const struct field *f, size_t off)
{
	return (struct field){ f->p + off, f->q + off, f->w ? f->w + off : NULL };
}

/* Detail term I of region row Y with eq. 9's lights, from the curvature
 * of N_{I+1} (NI1), into DEST (the row's first core cell); false when
 * out of memory. */
static bool band_lit(const struct render_job *job, const struct grid *g,
                     const struct field *ni, const struct field *ni1, int i,
                     const double *sigma, int cx, int y, int cw, size_t off,
                     const struct shade_params *sp, float *dest)
{
	float *l3 = malloc(sizeof(float) * 3 * (size_t)cw);
	if (!l3)
		return false;
	int Y = g->y0 + y;
	double dx = job->dx[Y], dy = job->dy[Y];
	double sg = sigma[i] * sqrt(dx * dy);
	principal_light_row(ni1, g, cx, y, cw, dx, dy, job->principal * sg * sg,
	                    sp->l, l3, l3 + cw, l3 + 2 * cw);
	struct field a = field_at(ni, off), b = field_at(ni1, off);
	job->method->detail_lit(&a, &b, i, 0, cw, sp, l3, l3 + cw, l3 + 2 * cw,
	                        dest);
	free(l3);
	return true;
}

bool render_scale_needed(const struct shade_params *p, int i)
{
	return p->k[i - 1] != 0 || p->k[i] != 0;
}

bool render_reuses_base(const struct render_job *job)
{
	const struct smooth_method *sm = job->smooth;
	int b = job->shade.b;
	if (!sm->frees_base || !sm->prepare)
		return false;
	double sigma[XS_MAX_SCALES + 1];
	for (int i = 0; i <= b; i++) {
		sigma[i] = plan_sigma(i, job->sigma1);
		if (i > 0 && !render_scale_needed(&job->shade, i))
			return false;
	}
	struct ground gr = render_ground(job);
	return sm->frees_base(sigma, b, &gr);
}

int render_first_coarse(const struct render_job *job)
{
	const struct smooth_method *sm = job->smooth;
	int b = job->shade.b, f = b + 1;
	if (!sm->coarse || !sm->keep || !sm->rows_open || job->principal > 0 ||
	    !job->method->multiscale)
		return f;
	for (int i = 1; i <= b; i++)
		if (!render_scale_needed(&job->shade, i))
			return f;
	struct ground gr = render_ground(job);
	while (f > 1 && sm->coarse(plan_sigma(f - 1, job->sigma1), &gr))
		f--;
	return f;
}

/* The shading of a region's core (CX, CY, CW x CH, in a region W wide),
 * and where it goes. */
struct shading {
	const struct render_job *job;
	struct planes pl;
	int cx, cy, cw, ch, w;
	/* The full-resolution fields' grid: region cells [FX0, FX0 + FW) x
	 * [FY0, ...), rows FW floats apart (the region, or the part of it
	 * they are read in). */
	int fx0, fy0, fw;
	float *band;               /* the core's planes, BSTRIDE, BPLANE */
	size_t bstride, bplane;
	float *term;               /* layers, attention: per core cell */
	float *dist, *norm;        /* attention, per core cell */
	struct attention att;
	/* Per core cell, whether it is nodata (NULL: the raster has none). */
	unsigned char *nodata;
};

/* Where region row Y's first core cell is in the full-resolution
 * fields. */
static size_t fine_off(const struct shading *sh, int y)
{
	return (size_t)(y - sh->fy0) * sh->fw + (size_t)(sh->cx - sh->fx0);
}

/* The sum of the detail terms of region row Y for light L: light L's
 * plane of the core, which finish_row() turns into c in place. */
static float *sum_row(const struct shading *sh, int l, int y)
{
	return sh->band + l * sh->bplane + (size_t)(y - sh->cy) * sh->bstride;
}

/* Where detail term I of region row Y goes for light L: straight into the
 * sum, or (layers, attention) into a zeroed term row for band_add(). */
static float *band_dest(const struct shading *sh, int l, int i, int y)
{
	if (sh->pl.layers < 0 && !sh->job->attention)
		return sum_row(sh, l, y);
	float *t = sh->term + (size_t)(y - sh->cy) * sh->cw;
	memset(t, 0, sizeof(float) * (size_t)sh->cw);
	return t;
}

/* The term row of band_dest(), weighted by attention, kept as its layer
 * and added to the sum.  A layer is the term alone (0 + t is t exactly,
 * so the sum is the same as without layers). */
static void band_add(const struct shading *sh, int l, int i, int y)
{
	const struct render_job *job = sh->job;
	if (sh->pl.layers < 0 && !job->attention)
		return;
	int cw = sh->cw, b = job->shade.b;
	size_t k = (size_t)(y - sh->cy);
	float *t = sh->term + k * cw, *s = sum_row(sh, l, y);
	float *o = sh->pl.layers < 0 ? NULL
	         : sh->band + (sh->pl.layers + l * (b + 1) + i + 1) * sh->bplane +
	           k * sh->bstride;
	if (job->attention) {
		const float *d = sh->dist + k * cw;
		float *nm = sh->norm + k * cw;
		float ki = (float)job->shade.k[i];
		for (int x = 0; x < cw; x++) {
			float f = attention_falloff(&sh->att, i, d[x]);
			t[x] *= f;
			if (l == 0)
				nm[x] += ki * f;
		}
	}
	for (int x = 0; x < cw; x++) {
		if (o)
			o[x] = t[x];
		s[x] += t[x];
	}
}

/* Whether band I is shaded on this tile: a weight, and with attention a
 * weight somewhere in the core. */
static bool band_shaded(const struct shading *sh, int i)
{
	if (sh->job->shade.k[i] == 0)
		return false;
	if (!sh->job->attention)
		return true;
	for (size_t k = 0; k < (size_t)sh->cw * sh->ch; k++)
		if (attention_falloff(&sh->att, i, sh->dist[k]) > 0.0f)
			return true;
	return false;
}

/* Core row Y (region row) finished from its sum and n_b (NB, from the
 * row's first core cell): c, the base coat's layer, nodata.  False when
 * out of memory. */
static bool finish_row(const struct shading *sh, const struct field *nb, int y)
{
	const struct render_job *job = sh->job;
	const struct shade_method *m = job->method;
	int cw = sh->cw, b = job->shade.b;
	size_t k = (size_t)(y - sh->cy);
	const unsigned char *nd = sh->nodata ? sh->nodata + k * cw : NULL;
	bool ok = true;
	for (int l = 0; l < sh->pl.lights; l++) {
		const struct shade_params *sp = render_light(job, l);
		float *o = sh->band + l * sh->bplane + k * sh->bstride;
		float *base = NULL;
		if (sh->pl.layers >= 0) {
			base = sh->band + (sh->pl.layers + l * (b + 1)) * sh->bplane +
			       k * sh->bstride;
			m->base(nb, 0, cw, sp, base);
		}
		if (job->attention)
			ok = attention_finish(job, nb, 0, cw, sp, o,
			                      sh->norm + k * cw, o, base, sh->bplane) &&
			     ok;
		else
			m->finish(nb, 0, cw, sp, o, o);
		/* Nodata stays nodata in every plane. */
		for (int x = 0; x < cw && nd; x++)
			if (nd[x]) {
				o[x] = NAN;
				for (int j = 0; base && j <= b; j++)
					base[j * sh->bplane + x] = NAN;
			}
	}
	return ok;
}

/* Bands F-1 .. b-1 and the finish, a row at a time: the coarse scales
 * F .. b are kept by the smoothing (smooth.h), each row of each is
 * brought to full resolution into a row buffer and shaded there, and
 * n_{F-1} is the full-resolution field PREV.  No full-resolution field of
 * a coarse scale is ever made. */
static int coarse_rows(const struct shading *sh, void *state,
                       const struct field *prev, int f)
{
	const struct render_job *job = sh->job;
	const struct smooth_method *sm = job->smooth;
	const struct shade_method *m = job->method;
	int b = job->shade.b, cw = sh->cw, failed = 0;
	bool shaded[XS_MAX_SCALES + 1], holes = prev->w != NULL;
	for (int i = f; i <= b; i++)
		shaded[i] = band_shaded(sh, i - 1);
#pragma omp parallel
	{
		float *rows = malloc(sizeof(float) * 12 * (size_t)cw);
		void *reader = sm->rows_open(state, sh->cx, sh->cx + cw);
		if (!rows || !reader) {
#pragma omp atomic write
			failed = 1;
		}
		/* r[k][n]: scale i's row y + n, k alternating with i */
		struct field r[2][2];
		for (int k = 0; k < 4 && rows && reader; k++)
			r[k / 2][k % 2] =
				(struct field){ rows + (3 * k) * (size_t)cw,
			                    rows + (3 * k + 1) * (size_t)cw,
			                    holes ? rows + (3 * k + 2) * (size_t)cw : NULL };
		/* rows in pairs where the method makes two at once (ROW2) */
		int per = sm->row2 ? 2 : 1, units = (sh->ch + per - 1) / per;
#pragma omp for schedule(dynamic, 64 / per) nowait
		for (int u = 0; u < units; u++) {
			team_side_step(TIMING_SHADE);
			if (!rows || !reader)
				continue;
			int y = sh->cy + u * per;
			int nr = y + per <= sh->cy + sh->ch ? per : 1;
			struct field ni[2];
			const struct field *a[2];
			for (int n = 0; n < nr; n++) {
				ni[n] = field_at(prev, fine_off(sh, y + n));
				a[n] = &ni[n];
			}
			double smooth = 0, t0 = timing_now(), t1;
			for (int i = f; i <= b; i++) {
				struct field *c = r[(i - f) & 1];
				t1 = timing_now();
				if (nr == 2)
					sm->row2(reader, i, y, c);
				else
					sm->row(reader, i, y, c[0].p, c[0].q, c[0].w);
				smooth += timing_now() - t1;
				for (int n = 0; n < nr; n++) {
					for (int l = 0; l < sh->pl.lights && shaded[i]; l++) {
						m->detail(a[n], &c[n], i - 1, 0, cw, render_light(job, l),
						          band_dest(sh, l, i - 1, y + n));
						band_add(sh, l, i - 1, y + n);
					}
					a[n] = &c[n];
				}
			}
			for (int n = 0; n < nr; n++)
				if (!finish_row(sh, a[n], y + n)) {
#pragma omp atomic write
					failed = 1;
				}
			/* the rows' time: their upsampling, and the rest shading */
			timing_add(TIMING_SHADE, t0 + smooth);
			timing_add_seconds(TIMING_SMOOTH, smooth);
		}
		free(rows);
		if (reader)
			sm->rows_close(reader);
	}
	if (failed)
		error_set("out of memory");
	return failed ? -1 : 0;
}

/* Detail term I - 1 of core rows, from n_{I-1} (PREV) and n_I (CUR),
 * for every light: as a scale's rows are made (rows_done), so that they
 * are shaded while in cache. */
struct fine_band {
	const struct shading *sh;
	const struct field *prev, *cur;
	int i;
	double seconds;            /* thread-seconds spent here */
};

static void fine_band_rows(void *data, int y0, int y1)
{
	struct fine_band *fb = data;
	const struct shading *sh = fb->sh;
	const struct render_job *job = sh->job;
	double t0 = timing_now();
	/* rows of the fine grid to region rows, within the core */
	int a = y0 + sh->fy0, b = y1 + sh->fy0;
	a = a > sh->cy ? a : sh->cy;
	b = b < sh->cy + sh->ch ? b : sh->cy + sh->ch;
	for (int y = a; y < b; y++) {
		size_t off = fine_off(sh, y);
		struct field p = field_at(fb->prev, off), c = field_at(fb->cur, off);
		for (int l = 0; l < sh->pl.lights; l++) {
			job->method->detail(&p, &c, fb->i - 1, 0, sh->cw, render_light(job, l),
			                    band_dest(sh, l, fb->i - 1, y));
			band_add(sh, l, fb->i - 1, y);
		}
	}
	if (timing_on) {
		double dt = timing_now() - t0;
#pragma omp atomic update
		fb->seconds += dt;
	}
}

int render_multiscale_region(struct region *r, int cx, int cy, int cw,
                             int ch, float *band, size_t bstride,
                             size_t bplane, struct progress *pr)
{
	const struct render_job *job = r->job;
	const struct shade_method *m = job->method;
	const struct smooth_method *sm = job->smooth;
	const struct grid *g = &r->g;
	int w = g->w, h = g->h, b = job->shade.b, rc = -1;
	struct field base = { 0 }, fa = { 0 }, fb = { 0 };
	void *state = NULL;
	double sigma[XS_MAX_SCALES + 1], done = 1.0;
	struct rect core = { cx, cy, cx + cw, cy + ch };
	for (int i = 0; i <= b; i++)
		sigma[i] = plan_sigma(i, job->sigma1);
	struct shading sh = { .job = job, .pl = render_planes_of(job), .cx = cx,
	                      .cy = cy, .cw = cw, .ch = ch, .w = w, .band = band,
	                      .bstride = bstride, .bplane = bplane };
	struct planes pl = sh.pl;

	bool reuse = render_reuses_base(job);
	int first = render_first_coarse(job);
	if (!(state = sm->start(g, sigma, b)))
		goto cleanup;
	/* With coarse scales and a smoothing that makes its first level from
	 * rows (rows_fine), the finest field is made in one pass with that
	 * level, and the full-resolution fields are held only where those
	 * scales read them: F, the core and their reach around it.  Else
	 * they cover the region. */
	bool rows_fine = reuse && first <= b && sm->prepare_rows && sm->fine_reach;
	struct rect f = { 0, 0, w, h };
	if (rows_fine)
		f = rect_grow(core, sm->fine_reach(state), w, h);
	sh.fx0 = f.x0;
	sh.fy0 = f.y0;
	sh.fw = f.x1 - f.x0;
	struct grid gf = { f.x1 - f.x0, f.y1 - f.y0, g->x0 + f.x0, g->y0 + f.y0,
	                   g->raster_w, g->raster_h, g->gr };
	struct rect core_f = { cx - f.x0, cy - f.y0, cx - f.x0 + cw,
	                       cy - f.y0 + ch };
	size_t n = (size_t)gf.w * (size_t)gf.h;
	if (field_alloc(&base, n, r->holes) < 0 ||
	    (first > 1 && field_alloc(&fa, n, r->holes) < 0) ||
	    (first > 1 && !reuse && field_alloc(&fb, n, r->holes) < 0) ||
	    ((pl.layers >= 0 || job->attention) &&
	     !(sh.term = mem_alloc(sizeof(float) * (size_t)cw * ch))) ||
	    (job->attention &&
	     (!(sh.dist = mem_alloc(sizeof(float) * (size_t)cw * ch)) ||
	      !(sh.norm = mem_calloc(sizeof(float) * (size_t)cw * ch)))))
		goto cleanup;
	if (!rows_fine && base_field(r, &base) < 0)
		goto cleanup;
	/* What the rest needs of the heights: the core's own (a plane) and
	 * which of its cells are nodata; then the buffer takes the next
	 * region's. */
	if (pl.z >= 0)
		region_copy_heights(r, cx, cy, cw, ch, band + pl.z * bplane, bstride);
	if (r->holes) {
		if (!(sh.nodata = mem_alloc((size_t)cw * ch)))
			goto cleanup;
		size_t hs = (size_t)w + 2;
		for (int y = 0; y < ch; y++)
			for (int x = 0; x < cw; x++)
				sh.nodata[(size_t)y * cw + x] =
				    isnan(r->hz[(size_t)(cy + y + 1) * hs + cx + x + 1]);
	}
	double t0 = timing_now();
	if (rows_fine) {
		struct base_rows br = { .r = r, .base = &base, .f = f };
		struct field_rows fr = { base_rows_open, base_rows_row,
		                         base_rows_close, &br, r->holes ? 3 : 2 };
		pthread_mutex_init(&br.lock, NULL);
		int c = sm->prepare_rows(state, &fr, &gf);
		pthread_mutex_destroy(&br.lock);
		if (c < 0)
			goto cleanup;
		r->steepest = fmax(r->steepest, br.steepest);
		/* the rows' slopes are the gradient, the rest smoothing */
		timing_add_seconds(TIMING_GRADIENT, br.gradient);
		timing_add_team(TIMING_SMOOTH, t0);
		timing_add_seconds(TIMING_SMOOTH, -br.gradient);
	}
	prefetch_heights_done(r);
	t0 = timing_now();
	if ((!rows_fine && reuse && sm->prepare(state, &base) < 0) ||
	    render_report(pr, done) < 0)
		goto cleanup;
	timing_add_team(TIMING_SMOOTH, t0);
	/* The sums start at 0, and so do the layers: a band that is not
	 * shaded (no weight, or none on this tile) is a layer of zeros. */
	for (int k = 0; k < pl.lights; k++)
		for (int y = 0; y < ch; y++)
			memset(band + k * bplane + (size_t)y * bstride, 0,
			       sizeof(float) * (size_t)cw);
	for (int k = 0; pl.layers >= 0 && k < pl.lights * (b + 1); k++)
		for (int y = 0; y < ch; y++)
			memset(band + (pl.layers + k) * bplane + (size_t)y * bstride, 0,
			       sizeof(float) * (size_t)cw);
	/* Attention: the core's distances from the focus, once. */
	if (job->attention) {
		sh.att = *job->attention;
		attention_prepare(&sh.att, sigma, b);
		for (int y = 0; y < ch; y++)
			attention_distances(&sh.att, g->x0 + cx, g->y0 + cy + y, cw,
			                    sh.dist + (size_t)y * cw);
	}

	/* Full-resolution scales 1 .. FIRST-1, band by band.  Two live
	 * scales: PREV = n_i and CUR = n_{i+1}, then swap; BASE stays n_0 for
	 * later scales, or (REUSE) takes n_2 after band 0. */
	const struct field *prev = &base;
	struct field *cur = &fa, *spare = &fb;
	bool have_prev = true;     /* PREV is n_{i-1} (not skipped) */
	int lit_failed = 0;
	for (int i = 1; i < first; i++) {
		if (!render_scale_needed(&job->shade, i)) {
			have_prev = false;
			if (render_report(pr, done += sm->cost(sigma[i])) < 0)
				goto cleanup;
			continue;
		}
		/* From PREV when it is n_{i-1}; else from BASE, with no blur
		 * behind it (as for the first scale). */
		double sp = i == 1 || !have_prev ? 0.0 : sigma[i - 1];
		/* Shading is needed only where the tile keeps its pixels: as
		 * the scale's rows are made where the smoothing says when, and
		 * the terms with eq. 9's lights (which read the rows around)
		 * once it is whole. */
		bool lit = job->principal > 0 && m->detail_lit;
		bool shade = have_prev && band_shaded(&sh, i - 1);
		struct fine_band fband = { &sh, prev, cur, i, 0 };
		struct rows_done rd = { fine_band_rows, &fband, false };
		/* Eq. 9's lights read n_{i+1} around each core cell: the scale
		 * is made there too, within F. */
		struct rect need =
		    lit ? rect_grow(core_f, PRINCIPAL_REACH, gf.w, gf.h) : core_f;
		t0 = timing_now();
		if (sm->scale(state, &base, have_prev ? prev : &base, sp, sigma[i],
		              &need, cur, shade && !lit ? &rd : NULL) < 0)
			goto cleanup;
		timing_add_team(TIMING_SMOOTH, t0);
		timing_add_seconds(TIMING_SMOOTH, -fband.seconds);
		timing_add_seconds(TIMING_SHADE, fband.seconds);
		t0 = timing_now();
		for (int l = 0; l < pl.lights && shade && !rd.called; l++) {
			const struct shade_params *sp = render_light(job, l);
#pragma omp parallel for schedule(dynamic, 32)
			for (int y = cy; y < cy + ch; y++) {
				team_side_step(TIMING_SHADE);
				size_t off = fine_off(&sh, y);
				float *dest = band_dest(&sh, l, i - 1, y);
				struct field a = field_at(prev, off), c = field_at(cur, off);
				if (lit && !band_lit(job, &gf, prev, cur, i - 1, sigma,
				                     cx - f.x0, y - f.y0, cw, off, sp, dest)) {
#pragma omp atomic write
					lit_failed = 1;
					continue;
				}
				if (!lit)
					m->detail(&a, &c, i - 1, 0, cw, sp, dest);
				band_add(&sh, l, i - 1, y);
			}
		}
		if (lit_failed) {
			error_set("out of memory");
			goto cleanup;
		}
		timing_add_team(TIMING_SHADE, t0);
		struct field *next = prev == &base && !reuse ? spare
		                                            : (struct field *)prev;
		prev = cur;
		cur = next;
		have_prev = true;
		if (render_report(pr, done += sm->cost(sigma[i])) < 0)
			goto cleanup;
	}
	if (first <= b) {
		/* The coarse scales, kept, then shaded row by row with the
		 * finish. */
		t0 = timing_now();
		for (int i = first; i <= b; i++)
			if (sm->keep(state, &base, i, sigma[i], &core) < 0)
				goto cleanup;
		timing_add_team(TIMING_SMOOTH, t0);
		if (coarse_rows(&sh, state, prev, first) < 0)
			goto cleanup;
		for (int i = first; i <= b; i++)
			done += sm->cost(sigma[i]);
		if (render_report(pr, done) < 0)
			goto cleanup;
	} else {
		t0 = timing_now();
#pragma omp parallel for schedule(dynamic, 32)
		for (int y = cy; y < cy + ch; y++) {
			team_side_step(TIMING_SHADE);
			struct field nb = field_at(prev, fine_off(&sh, y));
			if (!finish_row(&sh, &nb, y)) {
#pragma omp atomic write
				lit_failed = 1;
			}
		}
		if (lit_failed) {
			error_set("out of memory");
			goto cleanup;
		}
		timing_add_team(TIMING_SHADE, t0);
	}
	rc = 0;
cleanup:
	if (state)
		sm->stop(state);
	field_free(&base);
	field_free(&fa);
	field_free(&fb);
	mem_release(sh.term);
	mem_release(sh.dist);
	mem_release(sh.norm);
	mem_release(sh.nodata);
	return rc;
}
