/* render.c - the pipeline from heights to shaded values, tile by tile.
 *
 * A tile is a core rectangle of the window; its region adds a halo of
 * context on every side (shifted to stay inside the raster, so that all
 * regions have one size and their buffers are reused).  Each region is
 * rendered as if it were the raster, except that the edge rules (Horn's
 * extrapolation, the blurs' reflection) apply only at the raster's own
 * edges; the halo is wider than anything reaches, so the core comes out
 * exactly as in a render of the whole raster.  Cores are gathered into a
 * band of whole window rows, which goes to the sink in order, or go one
 * tile at a time to a block sink.  The next tile's heights are read, and
 * the tile before written, while a tile renders (prefetch.h). */
#include <math.h>
#include <stdlib.h>

#include "exshade.h"
#include "mem.h"
#include "plan.h"
#include "prefetch.h"
#include "render_parts.h"
#include "texture_run.h"
#include "timing.h"

int render_planes(const struct render_job *job)
{
	return render_planes_of(job).n;
}

int render_run(const struct render_job *job, render_sink sink, void *data,
               GDALProgressFunc progress, void *progress_data)
{
	if (job->method->global)
		return texture_run(job, sink, data, progress, progress_data);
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
	render_window(&j, &wx, &wy, &ww, &wh);
	render_plan(&j, &t);
	/* Cores go to a float band of whole rows, or one tile at a time to
	 * the block sink. */
	size_t bw = j.block_sink ? (size_t)t.tw : (size_t)ww;
	size_t bplane = bw * (size_t)t.th;
	float *band = mem_alloc(sizeof(float) * bplane * render_planes_of(&j).n);
	/* The next tile's heights are read while this one renders: into a
	 * buffer of their own for single-scale methods, which read the
	 * heights to the end; into the same buffer for multiscale ones, once
	 * their finest field is made (prefetch_heights_done()). */
	bool stacked = render_stacked(&j);
	bool share = j.method->multiscale && !stacked;
	bool ahead = t.nx * t.ny > 1 && !j.read_parallel;
	/* Each tile is flushed while the next renders (tile_write). */
	struct tile_write pending = { 0 };
	if (stacked && render_horizon_halo(&j) < 0)
		goto cleanup;
	if (!band ||
	    region_open(&r, &j, &t, j.holes, true) < 0 ||
	    (ahead && region_open(&pf.r, &j, &t, j.holes, !share) < 0))
		goto cleanup;
	pf.in_team = prefetch_in_team_possible();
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
				if (prefetch_tile_write(&pending) < 0)
					goto cleanup;
				pending.set = false;
			}
			float *dst = j.block_sink ? band : band + (cx0 - wx);
			/* The bottom's renderer, then the stack's pass (which
			 * makes a single-scale bottom itself). */
			int rcx = cx0 - r.g.x0, rcy = cy0 - r.g.y0;
			int c = j.method->multiscale
			      ? render_multiscale_region(&r, rcx, rcy, cw, ch, dst, bw,
			                                 bplane, &pr)
			      : stacked ? 0
			      : render_single_region(&r, rcx, rcy, cw, ch, dst, bw, bplane,
			                             &pr);
			if (c == 0 && stacked)
				c = render_stack_region(&r, rcx, rcy, cw, ch, dst, bw, bplane,
				                        &pr);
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
			if (render_report(&pr, 0) < 0)
				goto cleanup;
		}
		double t0 = timing_now();
		for (int y = 0; y < ch && !j.block_sink; y++)
			if (sink(data, cy0 - wy + y, band + (size_t)y * ww, bplane) < 0)
				goto cleanup;
		timing_add(TIMING_WRITE, t0);
	}
	if (pending.set && prefetch_tile_write(&pending) < 0)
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

