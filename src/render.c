/* render.c - the pipeline from heights to shaded values, tile by tile.
 *
 * A tile is a core rectangle of the window; its region adds a halo of
 * context on every side (shifted to stay inside the raster, so that all
 * regions have one size and their buffers are reused).  Each region is
 * rendered as if it were the raster, except that the edge rules (Horn's
 * extrapolation, the blurs' reflection) apply only at the raster's own
 * edges; the halo is wider than anything reaches, so the core comes out
 * exactly as in a render of the whole raster.  Cores are gathered into a
 * band of whole window rows, which goes to the sink in order. */
#include <math.h>
#include <pthread.h>
#ifdef _OPENMP
#include <omp.h>
#endif
#include <stdlib.h>
#include <string.h>

#include "exshade.h"
#include "mem.h"
#include "normals.h"
#include "plan.h"
#include "principal.h"
#include "render.h"
#include "team.h"
#include "timing.h"

struct prefetch;

/* One region being rendered. */
struct region {
	const struct render_job *job;
	struct grid g;
	int holes;
	float *hz;             /* heights with a 1-cell border: (w+2) x (h+2) */
	double steepest;       /* the largest |slope| seen, over all tiles */
	/* A multiscale region's heights are done with once its finest field
	 * is made: then NEXT (when set) starts reading the next region at
	 * (NEXT_X0, NEXT_Y0) into HZ, while this one is smoothed and shaded. */
	struct prefetch *next;
	int next_x0, next_y0;
};

static void heights_done(struct region *r);

/* Where each plane of render_planes() is. */
struct planes {
	int lights;            /* 1 or 2 */
	int z;                 /* heights, or -1 */
	int layers;            /* light L's terms from LAYERS + L (b + 1), or -1 */
	int n;
};

static struct planes planes_of(const struct render_job *job)
{
	struct planes p;
	p.lights = job->lights == 2 ? 2 : 1;
	p.n = p.lights;
	p.z = job->heights ? p.n++ : -1;
	p.layers = -1;
	if (job->layers && job->method->multiscale) {
		p.layers = p.n;
		p.n += p.lights * (job->shade.b + 1);
	}
	return p;
}

int render_planes(const struct render_job *job)
{
	return planes_of(job).n;
}

/* The shading parameters of light L. */
static const struct shade_params *light(const struct render_job *job, int l)
{
	return l == 0 ? &job->shade : &job->shade2;
}

/* The heights of the core's rows into plane Z, NaN at nodata. */
static void copy_heights(const struct region *r, int cx, int cy, int cw,
                         int ch, float *dst, size_t bstride)
{
	size_t hstride = (size_t)r->g.w + 2;
	for (int y = 0; y < ch; y++)
		memcpy(dst + (size_t)y * bstride,
		       r->hz + (size_t)(cy + y + 1) * hstride + cx + 1,
		       sizeof(float) * (size_t)cw);
}

/* Scratch of one thread computing slopes: 3 padded rows, one row out
 * (and the mean curvature per cell, for a method that uses it). */
struct slopes {
	float *rows;
	float *up, *mid, *down;    /* the three padded rows of ROWS */
	int last;                  /* the region row they are for, or -2 */
	double *zx, *zy, *hl;
};

static int slopes_open(struct slopes *s, int w)
{
	size_t pw = (size_t)w + 2;
	s->rows = malloc(sizeof(float) * pw * 3);
	s->up = s->rows;
	s->mid = s->rows + pw;
	s->down = s->rows + 2 * pw;
	s->last = -2;
	s->zx = malloc(sizeof(double) * pw);
	s->zy = malloc(sizeof(double) * pw);
	s->hl = malloc(sizeof(double) * pw);
	if (!s->rows || !s->zx || !s->zy || !s->hl) {
		free(s->rows);
		free(s->zx);
		free(s->zy);
		free(s->hl);
		error_set("out of memory");
		return -1;
	}
	return 0;
}

static void slopes_close(struct slopes *s)
{
	free(s->rows);
	free(s->zx);
	free(s->zy);
	free(s->hl);
}

/* Progress over the whole render: tiles done plus the part of this one. */
struct progress {
	GDALProgressFunc fn;
	void *data;
	double tile, tiles, parts, part;
};

static int report(struct progress *p, double part)
{
	p->part = part;
	double done = (p->tile + (p->parts > 0 ? p->part / p->parts : 1.0)) /
	              p->tiles;
	if (p->fn && !p->fn(done > 1 ? 1 : done, NULL, p->data)) {
		error_set("interrupted");
		return -1;
	}
	return 0;
}

static int read_heights(const struct render_job *job, int x0, int y0, int w,
                        int h, float *z, size_t stride)
{
	if (job->z) {
		for (int r = 0; r < h; r++)
			memcpy(z + (size_t)r * stride,
			       job->z + (size_t)(y0 + r) * job->w + x0,
			       sizeof(float) * (size_t)w);
		return 0;
	}
	return job->read(job->read_data, x0, y0, w, h, z, stride);
}

/* Padded rows FROM .. TO - 1 (0 .. h + 2) of the heights of the region
 * and of the cells around it that are in the raster; cells outside the
 * raster stay NaN (the edge rule replaces them). */
static int region_read_rows(struct region *r, int from, int to)
{
	const struct grid *g = &r->g;
	size_t stride = (size_t)g->w + 2;
	int x0 = g->x0 > 0 ? g->x0 - 1 : 0, y0 = g->y0 > 0 ? g->y0 - 1 : 0;
	int x1 = g->x0 + g->w < g->raster_w ? g->x0 + g->w + 1 : g->raster_w;
	int y1 = g->y0 + g->h < g->raster_h ? g->y0 + g->h + 1 : g->raster_h;
	/* NaN where the read does not reach: the rows above and below it,
	 * and the columns left and right of it in its rows. */
	int ra = y0 - g->y0 + 1, rb = y1 - g->y0 + 1;
	int ca = x0 - g->x0 + 1, cb = x1 - g->x0 + 1;
	for (int y = from; y < to; y++) {
		float *row = r->hz + (size_t)y * stride;
		bool out = y < ra || y >= rb;
		for (int x = 0; x < (out ? (int)stride : ca); x++)
			row[x] = NAN;
		for (int x = cb; !out && x < (int)stride; x++)
			row[x] = NAN;
	}
	int a = from > ra ? from : ra, b = to < rb ? to : rb;
	if (a >= b)
		return 0;
	float *dst = r->hz + (size_t)a * stride + ca;
	double t0 = timing_now();
	int rc = read_heights(r->job, x0, y0 + (a - ra), x1 - x0, b - a, dst,
	                      stride);
	timing_add(TIMING_READ, t0);
	return rc;
}

/* All of the region's heights (region_read_rows()). */
static int region_read(struct region *r)
{
	return region_read_rows(r, 0, r->g.h + 2);
}

/* Padded row for region row Y (-1..h): real neighbours inside the
 * raster, gdaldem's extrapolation at its edges. */
static void padded_row(const struct region *r, int y, float *out)
{
	const struct grid *g = &r->g;
	size_t stride = (size_t)g->w + 2;
	memcpy(out, r->hz + (size_t)(y + 1) * stride, sizeof(float) * stride);
	normals_fill_edges(out, g->w, g->x0 == 0, g->x0 + g->w == g->raster_w,
	                   g->raster_w == 1);
}

/* The padded rows above, at and below region row Y.  The row above:
 * real, extrapolated from the raster's rows 0 and 1, or (a single row)
 * the row itself; the same below. */
static void fill_rows(const struct region *r, int y, float *up, float *mid,
                      float *down, size_t pw)
{
	const struct grid *g = &r->g;
	int Y = g->y0 + y, H = g->raster_h;
	padded_row(r, y, mid);
	if (Y > 0) {
		padded_row(r, y - 1, up);
	} else if (H > 1) {
		padded_row(r, y + 1, down);
		normals_extrapolate_row(mid, down, g->w, up);
	} else {
		memcpy(up, mid, sizeof(float) * pw);
	}
	if (Y < H - 1) {
		padded_row(r, y + 1, down);
	} else if (H > 1) {
		padded_row(r, y - 1, down);
		normals_extrapolate_row(mid, down, g->w, down);
	} else {
		memcpy(down, mid, sizeof(float) * pw);
	}
}

/* The three padded rows of region row Y into S; rows taken in order
 * reuse the padded rows of the one before. */
static void slopes_rows(const struct region *r, struct slopes *s, int y)
{
	const struct grid *g = &r->g;
	int Y = g->y0 + y, H = g->raster_h;
	size_t pw = (size_t)g->w + 2;
	if (s->last == y - 1 && Y < H - 1) {
		/* The row after the last: its rows move up one, and only the row
		 * below is new (real, since Y < H - 1). */
		float *t = s->up;
		s->up = s->mid;
		s->mid = s->down;
		s->down = t;
		padded_row(r, y + 1, s->down);
	} else {
		fill_rows(r, y, s->up, s->mid, s->down, pw);
	}
	s->last = y;
}

/* The slopes of the row slopes_rows() holds, region row Y; Horn's in
 * one pass by normals_horn_row() first when PLAIN. */
static void slopes_of_rows(const struct region *r, struct slopes *s, int y,
                           bool plain)
{
	const struct grid *g = &r->g;
	const struct render_job *j = r->job;
	int Y = g->y0 + y, H = g->raster_h;
	float *up = s->up, *mid = s->mid, *down = s->down;
	double ix = j->zfactor / (8.0 * j->dx[Y]),
	       iy = j->zfactor / (8.0 * j->dy[Y]);
	bool left = g->x0 == 0, right = g->x0 + g->w == g->raster_w;
	if (j->zt) {
		normals_zt_row(up, mid, down, g->w, Y == 0, Y == H - 1, left, right,
		               j->zfactor / (2.0 * j->dx[Y]),
		               j->zfactor / (2.0 * j->dy[Y]), s->zx, s->zy);
		normals_bound_slopes(s->zx, s->zy, g->w);
	} else if (!plain || !normals_horn_row(up, mid, down, g->w, Y == 0,
	                                       Y == H - 1, left, right, ix, iy,
	                                       s->zx, s->zy)) {
		normals_row(up, mid, down, g->w, Y == 0, Y == H - 1, left, right, ix,
		            iy, s->zx, s->zy);
		normals_bound_slopes(s->zx, s->zy, g->w);
	}
	if (j->method->curved)
		normals_curvature_row(up, mid, down, g->w, Y == 0, Y == H - 1, left,
		                      right, j->zfactor, j->dx[Y], j->dy[Y], j->zt,
		                      s->hl);
}

/* The slopes of region row Y (Horn's, or Zevenbergen and Thorne's) into
 * s->zx, s->zy (NaN at nodata); rows taken in order reuse the padded rows
 * of the one before. */
static void slopes_row(const struct region *r, struct slopes *s, int y)
{
	slopes_rows(r, s, y);
	slopes_of_rows(r, s, y, true);
}

/* Region row Y of the finest field into P, Q (and WT, with holes):
 * slopes_row() and normals_field_row(), in one pass by
 * normals_horn_field_row() where the row allows it.  Returns the row's
 * steepest slope when COUNT, else 0. */
static double field_row(const struct region *r, struct slopes *s, int y,
                        bool count, float *p, float *q, float *wt)
{
	const struct grid *g = &r->g;
	const struct render_job *j = r->job;
	int Y = g->y0 + y, H = g->raster_h;
	slopes_rows(r, s, y);
	double st;
	if (!j->zt && !j->method->curved &&
	    normals_horn_field_row(s->up, s->mid, s->down, g->w, Y == 0,
	                           Y == H - 1, g->x0 == 0,
	                           g->x0 + g->w == g->raster_w,
	                           j->zfactor / (8.0 * j->dx[Y]),
	                           j->zfactor / (8.0 * j->dy[Y]), count, p, q, wt,
	                           &st))
		return st;
	slopes_of_rows(r, s, y, false);
	return normals_field_row(s->zx, s->zy, g->w, count, p, q, wt);
}

/* A region of tiling T; with HEIGHTS, its own heights buffer (else it
 * reads into one it is given). */
static int region_open(struct region *r, const struct render_job *job,
                       const struct tiles *t, int holes, bool heights)
{
	memset(r, 0, sizeof *r);
	r->job = job;
	r->holes = holes;
	r->g = (struct grid){ t->rw, t->rh, 0, 0, job->w, job->h, job->ground };
	if (!heights)
		return 0;
	size_t pw = (size_t)t->rw + 2;
	r->hz = mem_alloc(sizeof(float) * pw * ((size_t)t->rh + 2));
	return r->hz ? 0 : -1;
}

static void region_close(struct region *r)
{
	mem_release(r->hz);
}

/* Core row Y of a single-scale method into O (its planes BPLANE
 * apart), from region row CY + Y. */
static void single_row(const struct region *r, struct slopes *s, int cx,
                       int cy, int cw, int y, float *o, size_t bplane)
{
	const struct render_job *j = r->job;
	struct planes pl = planes_of(j);
	double t0 = timing_now();
	slopes_row(r, s, cy + y);
	timing_add(TIMING_GRADIENT, t0);
	t0 = timing_now();
	for (int l = 0; l < pl.lights; l++, o += bplane) {
		const struct shade_params *sp = light(j, l);
		if (j->method->pixel_row) {
			j->method->pixel_row(s->zx + cx, s->zy + cx, cw, sp, o);
			continue;
		}
		for (int x = 0; x < cw; x++) {
			double zx = s->zx[cx + x], zy = s->zy[cx + x];
			o[x] = isnan(zx) ? NAN
			       : j->method->curved
			       ? (float)j->method->curved(s->hl[cx + x], sp)
			       : (float)j->method->pixel(zx, zy, sp);
		}
	}
	timing_add(TIMING_SHADE, t0);
}

/* Single-scale methods: every core cell from its own 3x3 window, rows in
 * parallel, each thread with its own scratch (a row is the same floats
 * on any thread), taking the posted side work (team.h) between rows.
 * Progress is reported by the team's first thread, the caller's, which
 * also has the error record. */
static int region_single(struct region *r, int cx, int cy, int cw, int ch,
                         float *band, size_t bstride, size_t bplane,
                         struct progress *pr)
{
	const struct render_job *j = r->job;
	struct planes pl = planes_of(j);
	int failed = 0, stop = 0, done = 0;
	if (pl.z >= 0)
		copy_heights(r, cx, cy, cw, ch, band + pl.z * bplane, bstride);
#pragma omp parallel
	{
		struct slopes s;
		bool ok = slopes_open(&s, r->g.w) == 0, first = true;
		int next = 256;
#ifdef _OPENMP
		first = omp_get_thread_num() == 0;
#endif
		if (!ok) {
#pragma omp atomic write
			failed = 1;
		}
#pragma omp for schedule(dynamic, 16) nowait
		for (int y = 0; y < ch; y++) {
			/* a row times its own stages: no team time to move */
			team_side_step(TIMING_STAGES);
			int quit;
#pragma omp atomic read
			quit = stop;
			if (!ok || quit)
				continue;
			single_row(r, &s, cx, cy, cw, y, band + (size_t)y * bstride,
			           bplane);
			int n;
#pragma omp atomic capture
			n = ++done;
			if (first && n >= next) {
				next = n + 256;
				if (report(pr, (double)n / ch) < 0) {
#pragma omp atomic write
					stop = 1;
				}
			}
		}
		if (ok)
			slopes_close(&s);
	}
	if (failed && !stop)
		error_set("out of memory");
	return failed || stop ? -1 : 0;
}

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
		int ok_s = slopes_open(&s, w) == 0;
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
			double m = field_row(r, &s, y, count, base->p + off, base->q + off,
			                     base->w ? base->w + off : NULL);
			steepest = m > steepest ? m : steepest;
		}
		if (ok_s)
			slopes_close(&s);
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
	if (slopes_open(&m->s, m->br->r->g.w) < 0) {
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
	double st = field_row(r, &m->s, y, count, p, q, wt);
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
	slopes_close(&m->s);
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

/* The job's ground (method.md 3b), square when it has none. */
static struct ground ground_of(const struct render_job *job)
{
	struct ground gr;
	if (job->ground)
		return *job->ground;
	ground_init(&gr, job->w, job->h, NULL, NULL);
	return gr;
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
	struct ground gr = ground_of(job);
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
	struct ground gr = ground_of(job);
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
		const struct shade_params *sp = light(job, l);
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
						m->detail(a[n], &c[n], i - 1, 0, cw, light(job, l),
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
			job->method->detail(&p, &c, fb->i - 1, 0, sh->cw, light(job, l),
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

static int region_multiscale(struct region *r, int cx, int cy, int cw,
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
	struct shading sh = { .job = job, .pl = planes_of(job), .cx = cx,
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
		copy_heights(r, cx, cy, cw, ch, band + pl.z * bplane, bstride);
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
	heights_done(r);
	t0 = timing_now();
	if ((!rows_fine && reuse && sm->prepare(state, &base) < 0) ||
	    report(pr, done) < 0)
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
			if (report(pr, done += sm->cost(sigma[i])) < 0)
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
			const struct shade_params *sp = light(job, l);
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
		if (report(pr, done += sm->cost(sigma[i])) < 0)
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
		if (report(pr, done) < 0)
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

/* Bytes of working memory per region pixel: measured peaks, divided out
 * (tests/bench/scale reports them). */
static double bytes_per_px(const struct render_job *job)
{
	/* heights (and the next tile's, read meanwhile), and the tile's core
	 * buffer (at most the region) and what the sink holds of it */
	double common = 8.0 + (job->block_sink ? 4.0 * planes_of(job).n +
	                                         job->tile_bytes : 0.0);
	if (!job->method->multiscale)
		return common;
	/* base and two live scales (2 channels, 3 with holes; two fields in
	 * all when the base's storage is reused), the term row of layers and
	 * attention, and the pyramid's scratch: level 1 over the region and
	 * its margin, the coarser levels and the kept coarse scales, about
	 * 5.5 planes in all (measured, peak RSS less that of -m lambert, on
	 * 4096 x 1796 regions, when REDUCE still had a buffer of half a plane).
	 * A bound now: with coarse scales (render_first_coarse) the fields
	 * cover only the core and its fine reach, the pyramid's domain stops
	 * at the region's inner ends and the heights have one buffer, which
	 * measured 35 and 29 bytes a region pixel at b = 9 and 13 (8192^2,
	 * default limit: peak RSS less 54 MB for the process and its block
	 * cache, over the region's pixels); kept, so that the tiles are
	 * those whose speed was measured (larger ones were no faster, smaller
	 * ones no slower at b = 9, 7 % slower at b = 13). */
	double ch = job->holes ? 3 : 2, fields = render_reuses_base(job) ? 2 : 3;
	double term = planes_of(job).layers >= 0 || job->attention ? 1 : 0;
	return common + 4.0 * (fields * ch + term + 5.5);
}

static int job_halo(const struct render_job *job)
{
	if (!job->method->multiscale)
		return 0;
	double sigma[XS_MAX_SCALES + 1];
	for (int i = 0; i <= job->shade.b; i++)
		sigma[i] = plan_sigma(i, job->sigma1);
	struct ground gr = ground_of(job);
	return job->smooth->halo(sigma, job->shade.b, &gr) + 2;
}

static void window(const struct render_job *job, int *x0, int *y0, int *w,
                   int *h)
{
	*x0 = job->ww ? job->wx0 : 0;
	*y0 = job->ww ? job->wy0 : 0;
	*w = job->ww ? job->ww : job->w;
	*h = job->ww ? job->wh : job->h;
}

void render_plan(const struct render_job *job, struct tiles *t)
{
	int wx, wy, ww, wh;
	window(job, &wx, &wy, &ww, &wh);
	(void)wx;
	(void)wy;
	double mem = job->mem_limit;
	/* Single-scale methods stream: strips of at most 512 rows. */
	if (!job->method->multiscale && (mem <= 0 || mem > 512.0 * 12 * ww))
		mem = 512.0 * 12 * ww;
	/* Work per region pixel: about 5 ns per term of eq. 5 (measured on
	 * one core); single-scale methods only stream. */
	double sec = job->method->multiscale ? 5e-9 * (job->shade.b + 4) : 1e-9;
	tiles_plan(job->w, job->h, ww, wh, job_halo(job), bytes_per_px(job),
	           job->block_sink ? job->band_bytes : 4.0 * planes_of(job).n, mem,
	           sec, job->block_sink ? job->align_w : 0,
	           job->block_sink ? job->align_h : 0, t);
}

/* A tile's write, behind the next tile's render: the block sink takes a
 * finished tile in at once (its band is then free for the next one), and
 * the flush, the write itself, is made with the next read and before it,
 * so that the input and the output are still used by one thread at a
 * time.  SET: a flush to make. */
struct tile_write {
	const struct render_job *job;
	void *data;
	int rc;
	bool set;
};

/* The heights of the next tile's region, read while a tile renders (the
 * tile before written first): on a thread
 * of their own, or with more than one thread as side work of the
 * render's own loops (team.h), in pieces.  These are the only reads of
 * the input then, so its GDAL handle is used by one thread at a time. */
struct prefetch {
	struct region r;       /* the next region: its grid, its own heights */
	struct tile_write w;   /* written before the read, when set */
	bool in_team;          /* as side work (else on a thread) */
	pthread_t thread;
	struct team_side side;
	bool running, posted;  /* started on the thread, or as side work */
	bool joined;           /* it finished, unclaimed */
	int rc;                /* of the read */
};

/* Padded rows of the heights a piece of side work reads. */
#define READ_PIECE 256

static int tile_write_run(struct tile_write *t)
{
	double t0 = timing_now();
	t->rc = t->job->block_flush(t->data);
	timing_add(TIMING_WRITE, t0);
	return t->rc;
}

/* P's work in pieces: the write, when P has one, then its read in
 * pieces of READ_PIECE padded rows. */
static int prefetch_pieces(const struct prefetch *p)
{
	return (p->w.set ? 1 : 0) + (p->r.g.h + 2 + READ_PIECE - 1) / READ_PIECE;
}

/* Piece K of prefetch_pieces(): 0, or -1 when a read failed (a write
 * error is the write's own, seen by prefetch_written()). */
static int prefetch_piece(void *arg, int k)
{
	struct prefetch *p = arg;
	if (p->w.set && k-- == 0) {
		tile_write_run(&p->w);
		return 0;
	}
	int from = k * READ_PIECE, all = p->r.g.h + 2;
	return region_read_rows(&p->r, from,
	                        from + READ_PIECE < all ? from + READ_PIECE : all);
}

/* The same work on a thread of its own, the read in one piece: in
 * prefetch_pieces() -m lambert on 8192^2 on one thread took 1-5 % longer
 * (medians of two sets of 8 and 10 alternated runs). */
static void *prefetch_main(void *arg)
{
	struct prefetch *p = arg;
	if (p->w.set)
		tile_write_run(&p->w);
	p->rc = region_read(&p->r);
	return NULL;
}

/* Start reading the region at (X0, Y0) into P, after P's write if it
 * has one. */
static void prefetch_start(struct prefetch *p, int x0, int y0)
{
	p->r.g.x0 = x0;
	p->r.g.y0 = y0;
	p->w.rc = 1;
	if (p->in_team) {
		p->posted = true;
		team_side_post(&p->side, prefetch_piece, p, prefetch_pieces(p));
		return;
	}
	p->running = pthread_create(&p->thread, NULL, prefetch_main, p) == 0;
}

/* Whether the render's team has more than one thread, so that side work
 * can run between its loops' iterations while the others go on. */
static bool in_team_possible(void)
{
#ifdef _OPENMP
	return omp_get_max_threads() > 1;
#else
	return false;
#endif
}

static void heights_done(struct region *r)
{
	if (r->next) {
		r->next->r.hz = r->hz;
		prefetch_start(r->next, r->next_x0, r->next_y0);
	}
}

/* Let P's read finish (if one runs): before anything else uses GDAL,
 * since a read that fills the block cache may write out another
 * dataset's blocks (the output's) on its thread. */
static void prefetch_join(struct prefetch *p)
{
	if (p->posted) {           /* the pieces no loop took, here */
		p->rc = team_side_finish();
		p->posted = false;
		p->joined = true;
		return;
	}
	if (!p->running)
		return;
	pthread_join(p->thread, NULL);
	p->running = false;
	p->joined = true;
}

/* P's write, if it has one, done: made here when its thread did not make
 * it or it failed there (the message is then this thread's). */
static int prefetch_written(struct prefetch *p)
{
	prefetch_join(p);
	if (!p->w.set)
		return 0;
	int rc = p->w.rc == 0 ? 0 : tile_write_run(&p->w);
	p->w.set = false;
	return rc;
}

/* Wait for P; whether it read the region at (X0, Y0) (else, or on a read
 * error, which has its message on that thread, the caller reads). */
static bool prefetch_wait(struct prefetch *p, int x0, int y0)
{
	prefetch_join(p);
	if (!p->joined)
		return false;
	p->joined = false;
	return p->rc == 0 && p->r.g.x0 == x0 && p->r.g.y0 == y0;
}

int render_run(const struct render_job *job, render_sink sink, void *data,
               GDALProgressFunc progress, void *progress_data)
{
	struct prefetch pf = { 0 };
	struct render_job j = *job;
	struct tiles t;
	struct region r = { 0 };
	int wx, wy, ww, wh, rc = -1;
	if (j.z) {
		size_t n = (size_t)j.w * (size_t)j.h;
		j.holes = false;
		for (size_t i = 0; i < n && !j.holes; i++)
			j.holes = isnan(j.z[i]);
	}
	window(&j, &wx, &wy, &ww, &wh);
	render_plan(&j, &t);
	/* Cores go to a float band of whole rows, or one tile at a time to
	 * the block sink. */
	size_t bw = j.block_sink ? (size_t)t.tw : (size_t)ww;
	size_t bplane = bw * (size_t)t.th;
	float *band = mem_alloc(sizeof(float) * bplane * planes_of(&j).n);
	/* The next tile's heights are read while this one renders: into a
	 * buffer of their own for single-scale methods, which read the
	 * heights to the end; into the same buffer for multiscale ones, once
	 * their finest field is made (heights_done()). */
	bool share = j.method->multiscale, ahead = t.nx * t.ny > 1;
	/* Each tile is flushed while the next renders (tile_write). */
	struct tile_write pending = { 0 };
	if (!band ||
	    region_open(&r, &j, &t, j.holes, true) < 0 ||
	    (ahead && region_open(&pf.r, &j, &t, j.holes, !share) < 0))
		goto cleanup;
	pf.in_team = in_team_possible();
	struct progress pr = { progress, progress_data, 0, (double)t.nx * t.ny,
	                       1.0, 0 };
	if (j.method->multiscale) {
		pr.parts = 2.0;
		for (int i = 1; i <= j.shade.b; i++)
			pr.parts += j.smooth->cost(plan_sigma(i, j.sigma1));
	}
	for (int ty = 0; ty < t.ny; ty++) {
		int cy0 = wy + ty * t.th;
		int ch = cy0 + t.th <= wy + wh ? t.th : wy + wh - cy0;
		for (int tx = 0; tx < t.nx; tx++) {
			int cx0 = wx + tx * t.tw;
			int cw = cx0 + t.tw <= wx + ww ? t.tw : wx + ww - cx0;
			r.g.x0 = tiles_region_start(cx0, t.rw, t.halo, j.w);
			r.g.y0 = tiles_region_start(cy0, t.rh, t.halo, j.h);
			if (prefetch_wait(&pf, r.g.x0, r.g.y0)) {
				if (!share) {
					float *hz = r.hz;
					r.hz = pf.r.hz;
					pf.r.hz = hz;
				}
			} else if (region_read(&r) < 0) {
				goto cleanup;
			}
			/* The next tile's heights, while this one renders, after the
			 * tile before's flush. */
			int next = tx + 1 < t.nx ? 0 : 1, nx0 = next ? wx : cx0 + t.tw;
			int rx0 = tiles_region_start(nx0, t.rw, t.halo, j.w),
			    ry0 = tiles_region_start(cy0 + next * t.th, t.rh, t.halo, j.h);
			r.next = NULL;
			bool more = tx + 1 < t.nx || ty + 1 < t.ny;
			if (ahead && more) {
				pf.w = pending;
				pending.set = false;
				if (share) {
					r.next = &pf;
					r.next_x0 = rx0;
					r.next_y0 = ry0;
				} else {
					prefetch_start(&pf, rx0, ry0);
				}
			} else if (pending.set) {   /* the last tile: no read */
				if (tile_write_run(&pending) < 0)
					goto cleanup;
				pending.set = false;
			}
			float *dst = j.block_sink ? band : band + (cx0 - wx);
			int c = j.method->multiscale
			      ? region_multiscale(&r, cx0 - r.g.x0, cy0 - r.g.y0, cw, ch,
			                          dst, bw, bplane, &pr)
			      : region_single(&r, cx0 - r.g.x0, cy0 - r.g.y0, cw, ch,
			                      dst, bw, bplane, &pr);
			if (c < 0)
				goto cleanup;
			if (j.steep_limit > 0 && r.steepest > j.steep_limit) {
				rc = 1;
				if (job->steepest)
					*job->steepest = r.steepest;
				goto cleanup;
			}
			/* The read and the tile before's flush done (the output is
			 * used by one thread at a time), this tile taken in, to be
			 * flushed while the next renders. */
			if (prefetch_written(&pf) < 0)
				goto cleanup;
			if (j.block_sink) {
				double t0 = timing_now();
				c = j.block_sink(data, cx0 - wx, cy0 - wy, cw, ch, band, bw,
				                 bplane);
				timing_add(TIMING_WRITE, t0);
				if (c < 0)
					goto cleanup;
				pending = (struct tile_write){ &j, data, 1,
				                               j.block_flush != NULL };
			}
			pr.tile++;
			if (report(&pr, 0) < 0)
				goto cleanup;
		}
		double t0 = timing_now();
		for (int y = 0; y < ch && !j.block_sink; y++)
			if (sink(data, cy0 - wy + y, band + (size_t)y * ww, bplane) < 0)
				goto cleanup;
		timing_add(TIMING_WRITE, t0);
	}
	if (pending.set && tile_write_run(&pending) < 0)
		goto cleanup;
	rc = 0;
	if (job->steepest)
		*job->steepest = r.steepest;
cleanup:
	prefetch_wait(&pf, 0, 0);
	if (pf.r.hz && pf.r.hz != r.hz)
		region_close(&pf.r);
	region_close(&r);
	mem_release(band);
	mem_drain();
	return rc;
}
