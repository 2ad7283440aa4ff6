/* render_single.c - the single-scale methods' rows: every core cell from
 * its own 3x3 window of slopes, no context beyond it. */
#include <math.h>
#ifdef _OPENMP
#include <omp.h>
#endif
#include <stdbool.h>

#include "render_parts.h"
#include "team.h"
#include "timing.h"

/* Core row Y of a single-scale method into O (its planes BPLANE
 * apart), from region row CY + Y. */
static void single_row(const struct region *r, struct slopes *s, int cx,
                       int cy, int cw, int y, float *o, size_t bplane)
{
	const struct render_job *j = r->job;
	struct planes pl = render_planes_of(j);
	double t0 = timing_now();
	region_slopes_row(r, s, cy + y);
	timing_add(TIMING_GRADIENT, t0);
	t0 = timing_now();
	for (int l = 0; l < pl.lights; l++, o += bplane) {
		const struct shade_params *sp = render_light(j, l);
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
int render_single_region(struct region *r, int cx, int cy, int cw, int ch,
                         float *band, size_t bstride, size_t bplane,
                         struct progress *pr)
{
	const struct render_job *j = r->job;
	struct planes pl = render_planes_of(j);
	int failed = 0, stop = 0, done = 0;
	if (pl.z >= 0)
		region_copy_heights(r, cx, cy, cw, ch, band + pl.z * bplane, bstride);
#pragma omp parallel
	{
		struct slopes s;
		bool ok = region_slopes_open(&s, r->g.w) == 0, first = true;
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
				if (render_report(pr, (double)n / ch) < 0) {
#pragma omp atomic write
					stop = 1;
				}
			}
		}
		if (ok)
			region_slopes_close(&s);
	}
	if (failed && !stop)
		error_set("out of memory");
	return failed || stop ? -1 : 0;
}

