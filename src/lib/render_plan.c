/* render_plan.c - how a job is cut into tiles: the halo its smoothing
 * needs, the memory a region pixel takes, and the planner's cost model
 * (tiles.h). */
#include "plan.h"
#include "render_parts.h"

/* The tiles' memory of a single-scale render with the horizon search. */
#define STACK_MEM (96.0 * 1024 * 1024)

/* Bytes of working memory per region pixel: measured peaks, divided out
 * (tests/bench/scale reports them). */
static double bytes_per_px(const struct render_job *job)
{
	/* heights (and the next tile's, read meanwhile), and the tile's core
	 * buffer (at most the region) and what the sink holds of it */
	double common = 8.0 + (job->block_sink ? 4.0 * render_planes_of(job).n +
	                                         job->tile_bytes : 0.0);
	/* the horizon search's view of the heights (the core and its reach) */
	if (render_horizon_halo(job) > 0)
		common += 4.0;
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
	double term = render_planes_of(job).layers >= 0 || job->attention ? 1 : 0;
	return common + 4.0 * (fields * ch + term + 5.5);
}

/* The context a region needs around its core: the smoothing's, and the
 * horizon search's reach (its view is mirrored from the region's cells
 * at the raster's edges); the widest of the stack's levels. */
static int job_halo(const struct render_job *job)
{
	int halo = render_horizon_halo(job);
	if (halo < 0)
		halo = 0;     /* bad parameters: render_run() says so */
	if (!job->method->multiscale)
		return halo;
	double sigma[XS_MAX_SCALES + 1];
	for (int i = 0; i <= job->shade.b; i++)
		sigma[i] = plan_sigma(i, job->sigma1);
	struct ground gr = render_ground(job);
	int h = job->smooth->halo(sigma, job->shade.b, &gr) + 2;
	return h > halo ? h : halo;
}

void render_window(const struct render_job *job, int *x0, int *y0, int *w,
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
	render_window(job, &wx, &wy, &ww, &wh);
	(void)wx;
	(void)wy;
	double mem = job->mem_limit;
	/* Single-scale methods stream: strips of at most 512 rows; with the
	 * horizon search, tiles of at most STACK_MEM, whose halo the cost
	 * model weighs against its work. */
	int hh = render_horizon_halo(job);
	if (!job->method->multiscale && hh <= 0 &&
	    (mem <= 0 || mem > 512.0 * 12 * ww))
		mem = 512.0 * 12 * ww;
	if (!job->method->multiscale && hh > 0 && (mem <= 0 || mem > STACK_MEM))
		mem = STACK_MEM;
	/* Work per region pixel: about 5 ns per term of eq. 5 (measured on
	 * one core); single-scale methods only stream; the search about
	 * 0.03 ns per sample of a direction. */
	double sec = job->method->multiscale ? 5e-9 * (job->shade.b + 4) : 1e-9;
	if (hh > 0)
		sec += 3e-11 * job->horizon.directions * 3 * job->horizon.radius;
	tiles_plan(job->w, job->h, ww, wh, job_halo(job), bytes_per_px(job),
	           job->block_sink ? job->band_bytes : 4.0 * render_planes_of(job).n, mem,
	           sec, job->block_sink ? job->align_w : 0,
	           job->block_sink ? job->align_h : 0, t);
}

