/* render_stack.c - the stack's pass over a region's core (method.md
 * 10-12): the analytic methods (sky-view factor, openness, slope), the
 * layers blended over the bottom's tone, and aerial perspective, every
 * one of them from the region's heights, in one pass over its rows.
 *
 * The horizon search reads a view of the heights of its own: the core
 * and HALO cells around it (the search's reach), times the z factor,
 * mirrored about the raster's edges (numpy's reflect, as RVT pads),
 * whereas the slopes keep gdaldem's edge rule on the region's heights.
 * One search gives every quantity of the stack (svf, openness and
 * negative openness share their samples).  Rows run in parallel, each
 * thread with its own scratch and its own offsets, made again when the
 * row spacing changes (rows of a raster in degrees); a row's values
 * depend on its own cells only, so any tiling and any thread count give
 * the same floats. */
#include <math.h>
#ifdef _OPENMP
#include <omp.h>
#endif
#include <stdlib.h>
#include <string.h>

#include "aerial.h"
#include "mem.h"
#include "render_parts.h"
#include "spacing.h"
#include "team.h"
#include "timing.h"

bool render_stacked(const struct render_job *job)
{
	return shade_analytic(job->method) || job->nlayers > 0 ||
	       job->aerial > 0;
}

/* The method at level K of the stack: 0 the bottom, K the layer K - 1. */
static const struct shade_method *level_method(const struct render_job *job,
                                               int k)
{
	return k == 0 ? job->method : job->layer[k - 1].method;
}

/* Whether the pass computes the method at level K itself (the bottom
 * when it is not multiscale, every layer). */
static bool level_in_pass(const struct render_job *job, int k)
{
	return k > 0 || !job->method->multiscale;
}

/* Which horizon quantities the stack asks for, into OUT's slots as
 * non-NULL markers; whether any. */
static bool horizon_wanted(const struct render_job *job, bool want[3])
{
	want[0] = want[1] = want[2] = false;
	if (!render_stacked(job))
		return false;
	for (int k = 0; k <= job->nlayers; k++) {
		enum shade_measure m = level_method(job, k)->measure;
		if (m == SHADE_SVF)
			want[0] = true;
		else if (m == SHADE_OPENNESS)
			want[1] = true;
		else if (m == SHADE_OPENNESS_NEGATIVE)
			want[2] = true;
	}
	return want[0] || want[1] || want[2];
}

/* Whether the pass needs the slopes' padded rows: a shading or the slope
 * computed in it. */
static bool slopes_wanted(const struct render_job *job, bool *curved)
{
	bool any = false;
	*curved = false;
	for (int k = 0; k <= job->nlayers; k++) {
		const struct shade_method *m = level_method(job, k);
		if (!level_in_pass(job, k) || shade_horizon(m))
			continue;
		any = true;
		*curved = *curved || m->curved;
	}
	return any;
}

/* The spacing row Y's search is made for: the row's own, pixels taken
 * at most SPACING_ROUND_CAP times narrower than they are tall (and the
 * other way round), as the smoothing takes them (method.md 3b): the
 * true spacing but within a degree of the poles. */
static void search_spacing(const struct render_job *job, int y, double *dx,
                           double *dy)
{
	double x = job->dx[y], v = job->dy[y];
	*dx = fmax(x, v / SPACING_ROUND_CAP);
	*dy = fmax(v, x / SPACING_ROUND_CAP);
}

int render_horizon_halo(const struct render_job *job)
{
	bool want[3];
	if (!horizon_wanted(job, want))
		return 0;
	int halo = 0, rows = job->h;
	double pdx = NAN, pdy = NAN;
	for (int y = 0; y < rows; y++) {
		double dx, dy;
		int rx, ry;
		search_spacing(job, y, &dx, &dy);
		if (dx == pdx && dy == pdy)
			continue;
		if (horizon_reach(&job->horizon, job->ref, dx, dy, &rx, &ry) < 0)
			return -1;
		halo = rx > halo ? rx : halo;
		halo = ry > halo ? ry : halo;
		pdx = dx;
		pdy = dy;
	}
	return halo;
}

double render_flat_tone(const struct shade_method *m,
                        const struct shade_params *p, const struct stretch *s)
{
	/* Level ground sees the whole sky (every horizon at 0 degrees), and
	 * has no slope. */
	switch (m->measure) {
	case SHADE_SVF:
		return stretch_tone(s, 1.0f);
	case SHADE_OPENNESS:
	case SHADE_OPENNESS_NEGATIVE:
		return stretch_tone(s, 90.0f);
	case SHADE_SLOPE:
		return stretch_tone(s, 0.0f);
	case SHADE_TONE:
		break;
	}
	if (m->multiscale) {
		/* the finish of eq. 5 with every detail term 0 and n_b = z */
		float zero = 0, sum = 0, c = 0;
		struct field nb = { &zero, &zero, NULL };
		m->finish(&nb, 0, 1, p, &sum, &c);
		return c;
	}
	if (m->curved)
		return m->curved(0.0, p);
	return m->pixel(0.0, 0.0, p);
}

/* The stack's tone of level ground: each level's, blended as the stack
 * blends. */
static float flat_of_stack(const struct render_job *job)
{
	float c = (float)render_flat_tone(job->method, &job->shade, &job->stretch);
	for (int k = 0; k < job->nlayers; k++) {
		const struct render_layer *l = &job->layer[k];
		float a = (float)render_flat_tone(l->method, &l->shade, &l->stretch);
		c = blend_over(l->mode, a, c, (float)l->opacity);
	}
	return c;
}

/* The view of the heights the search reads: the core CX, CY, CW x CH of
 * region R and HALO cells around it, times the z factor, mirrored about
 * the raster's edges; rows VW = CW + 2 HALO apart.  The mirror of every
 * cell out of the raster is in the region (its halo is at least HALO). */
static void view_row(const struct region *r, int cx, int cy, int cw,
                     int halo, int by, float *out)
{
	const struct grid *g = &r->g;
	size_t hs = (size_t)g->w + 2;
	float zf = (float)r->job->zfactor;
	int Y = horizon_reflect(g->y0 + cy - halo + by, g->raster_h) - g->y0;
	Y = Y < 0 ? 0 : Y >= g->h ? g->h - 1 : Y;
	const float *src = r->hz + (size_t)(Y + 1) * hs + 1;
	int X0 = g->x0 + cx - halo, vw = cw + 2 * halo;
	/* the cells inside the raster: one run */
	int a = X0 < 0 ? -X0 : 0;
	int b = X0 + vw > g->raster_w ? g->raster_w - X0 : vw;
	for (int x = a; x < b; x++)
		out[x] = src[X0 + x - g->x0] * zf;
	for (int x = 0; x < vw; x++) {
		if (x >= a && x < b)
			continue;
		int X = horizon_reflect(X0 + x, g->raster_w) - g->x0;
		X = X < 0 ? 0 : X >= g->w ? g->w - 1 : X;
		out[x] = src[X] * zf;
	}
}

/* One thread's scratch. */
struct stack_scratch {
	struct slopes s;
	bool have_s;
	struct horizon_offsets o;
	bool have_o;
	float *q[3];       /* svf, openness, negative openness of a row */
	float *tone;       /* a layer's tone */
};

static void scratch_close(struct stack_scratch *t)
{
	if (t->have_s)
		region_slopes_close(&t->s);
	if (t->have_o)
		horizon_offsets_free(&t->o);
	for (int i = 0; i < 3; i++)
		free(t->q[i]);
	free(t->tone);
}

static int scratch_open(struct stack_scratch *t, const struct region *r,
                        int cw, bool slopes, bool curved, const bool want[3])
{
	memset(t, 0, sizeof *t);
	if (slopes) {
		if (region_slopes_open(&t->s, r->g.w) < 0)
			return -1;
		t->have_s = true;
		t->s.curved = curved;
	}
	bool ok = (t->tone = malloc(sizeof(float) * (size_t)cw)) != NULL;
	for (int i = 0; i < 3; i++)
		if (want[i] && !(t->q[i] = malloc(sizeof(float) * (size_t)cw)))
			ok = false;
	return ok ? 0 : -1;
}

/* Level K's values of core row Y into OUT: a shading's tone, an analytic
 * method's quantity, stretched into its tone unless QUANTITY.  T holds
 * the row's slopes and searched quantities. */
static void level_row(const struct region *r, struct stack_scratch *t, int k,
                      int cx, int cy, int cw, int y, bool quantity, float *out)
{
	const struct render_job *j = r->job;
	const struct grid *g = &r->g;
	const struct shade_method *m = level_method(j, k);
	const struct shade_params *sp = k == 0 ? &j->shade : &j->layer[k - 1].shade;
	const struct stretch *st = k == 0 ? &j->stretch : &j->layer[k - 1].stretch;
	const struct slopes *s = &t->s;
	int Y = g->y0 + cy + y;
	switch (m->measure) {
	case SHADE_TONE:
		if (m->pixel_row) {
			m->pixel_row(s->zx + cx, s->zy + cx, cw, sp, out);
			return;
		}
		for (int x = 0; x < cw; x++) {
			double zx = s->zx[cx + x], zy = s->zy[cx + x];
			out[x] = isnan(zx) ? NAN
			         : m->curved ? (float)m->curved(s->hl[cx + x], sp)
			         : (float)m->pixel(zx, zy, sp);
		}
		return;
	case SHADE_SLOPE: {
		struct shade_slope_params p = j->slope;
		if (!(p.ewres > 0)) {
			p.ewres = j->dx[Y];
			p.nsres = j->dy[Y];
			p.scale = 1;
		}
		shade_slope_row(s->up + cx, s->mid + cx, s->down + cx, cw, Y == 0,
		                Y == g->raster_h - 1, g->x0 + cx == 0,
		                g->x0 + cx + cw == g->raster_w, &p, out);
		break;
	}
	case SHADE_SVF:
	case SHADE_OPENNESS:
	case SHADE_OPENNESS_NEGATIVE:
		memcpy(out, t->q[m->measure - SHADE_SVF], sizeof(float) * (size_t)cw);
		break;
	}
	if (!quantity)
		stretch_row(st, out, cw);
}

/* Core row Y: the slopes and the search it needs, the bottom (unless
 * multiscale: then plane 0 holds it already), each layer over it, then
 * aerial perspective; O is the row's plane 0, its planes BPLANE apart. */
static int stack_row(const struct region *r, struct stack_scratch *t,
                     const float *view, int halo, const bool want[3], float flat,
                     int cx, int cy, int cw, int y, float *o, size_t bplane)
{
	const struct render_job *j = r->job;
	const struct grid *g = &r->g;
	struct planes pl = render_planes_of(j);
	int Y = g->y0 + cy + y;
	if (t->have_s) {
		double t0 = timing_now();
		region_slopes_row(r, &t->s, cy + y);
		timing_add(TIMING_GRADIENT, t0);
	}
	double t0 = timing_now();
	if (want[0] || want[1] || want[2]) {
		double dx, dy;
		search_spacing(j, Y, &dx, &dy);
		if (!t->have_o || t->o.dx != dx || t->o.dy != dy) {
			if (t->have_o)
				horizon_offsets_free(&t->o);
			t->have_o = horizon_offsets_make(&j->horizon, j->ref, dx, dy,
			                                 &t->o) == 0;
			if (!t->have_o)
				return -1;
		}
		size_t vw = (size_t)cw + 2 * (size_t)halo;
		struct horizon_out out = { t->q[0], t->q[1], t->q[2] };
		horizon_row(&t->o, view + (size_t)(y + halo) * vw + halo,
		            (ptrdiff_t)vw, cw, &out);
	}
	if (level_in_pass(j, 0))
		level_row(r, t, 0, cx, cy, cw, y, j->quantity, o);
	if (pl.tones >= 0) {
		memcpy(o + pl.tones * bplane, o, sizeof(float) * (size_t)cw);
		if (j->quantity)
			stretch_row(&j->stretch, o + pl.tones * bplane, cw);
	}
	for (int k = 1; k <= j->nlayers; k++) {
		const struct render_layer *l = &j->layer[k - 1];
		level_row(r, t, k, cx, cy, cw, y, false, t->tone);
		if (pl.tones >= 0)
			memcpy(o + (pl.tones + k) * bplane, t->tone,
			       sizeof(float) * (size_t)cw);
		blend_row(l->mode, t->tone, o, cw, (float)l->opacity);
	}
	if (j->aerial > 0) {
		size_t hs = (size_t)g->w + 2;
		aerial_row(o, r->hz + (size_t)(cy + y + 1) * hs + cx + 1, cw, flat,
		           j->zmin, j->zmax, (float)j->aerial);
	}
	timing_add(TIMING_SHADE, t0);
	return 0;
}

int render_stack_region(struct region *r, int cx, int cy, int cw, int ch,
                        float *band, size_t bstride, size_t bplane,
                        struct progress *pr)
{
	const struct render_job *j = r->job;
	struct planes pl = render_planes_of(j);
	bool want[3], curved;
	bool search = horizon_wanted(j, want);
	bool slopes = slopes_wanted(j, &curved);
	int halo = search ? render_horizon_halo(j) : 0;
	if (halo < 0)
		return -1;
	float flat = j->aerial > 0 ? flat_of_stack(j) : 0;
	if (pl.z >= 0 && !j->method->multiscale)
		region_copy_heights(r, cx, cy, cw, ch, band + pl.z * bplane, bstride);
	int vw = cw + 2 * halo, vh = ch + 2 * halo;
	float *view = NULL;
	if (search &&
	    !(view = mem_alloc(sizeof(float) * (size_t)vw * (size_t)vh)))
		return -1;
	int failed = 0, stop = 0, done = 0;
#pragma omp parallel
	{
		struct stack_scratch t;
		bool ok = scratch_open(&t, r, cw, slopes, curved, want) == 0, first = true;
		int next = 64;
#ifdef _OPENMP
		first = omp_get_thread_num() == 0;
#endif
		if (!ok) {
#pragma omp atomic write
			failed = 1;
		}
		if (search) {
			double t0 = timing_now();
#pragma omp for schedule(static)
			for (int by = 0; by < vh; by++)
				view_row(r, cx, cy, cw, halo, by, view + (size_t)by * vw);
			timing_add(TIMING_SHADE, t0);
		}
#pragma omp for schedule(dynamic, 4) nowait
		for (int y = 0; y < ch; y++) {
			team_side_step(TIMING_STAGES);
			int quit;
#pragma omp atomic read
			quit = stop;
			if (!ok || quit)
				continue;
			if (stack_row(r, &t, view, halo, want, flat, cx, cy, cw, y,
			              band + (size_t)y * bstride, bplane) < 0) {
#pragma omp atomic write
				failed = 1;
				continue;
			}
			int n;
#pragma omp atomic capture
			n = ++done;
			if (first && n >= next && !j->method->multiscale) {
				next = n + 64;
				if (render_report(pr, (double)n / ch) < 0) {
#pragma omp atomic write
					stop = 1;
				}
			}
		}
		scratch_close(&t);
	}
	mem_release(view);
	if (failed && !stop)
		error_set("out of memory");
	return failed || stop ? -1 : 0;
}
