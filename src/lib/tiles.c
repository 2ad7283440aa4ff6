/* tiles.c - the tiling of a render. */
#include <math.h>
#include <stdbool.h>

#include "tiles.h"

#define MIN_CORE 64


int tiles_region_start(int c, int r, int halo, int nr)
{
	int s = c - halo;
	if (s > nr - r)
		s = nr - r;
	return s < 0 ? 0 : s;
}

/* Region length for cores of length CORE on an axis. */
static int region_len(int core, int halo, int nr)
{
	long r = (long)core + 2L * halo;
	return r > nr ? nr : (int)r;
}

static void fill(struct tiles *t, int rw_, int rh_, int ww, int wh, int tw,
                 int th, int halo, double bpp, double band)
{
	t->halo = halo;
	t->tw = tw;
	t->th = th;
	t->nx = (ww + tw - 1) / tw;
	t->ny = (wh + th - 1) / th;
	t->rw = region_len(tw, halo, rw_);
	t->rh = region_len(th, halo, rh_);
	t->bytes_per_px = bpp;
	t->peak = (double)t->rw * t->rh * bpp + (double)ww * th * band;
}

/* Pixels computed per pixel kept. */
static double redundancy(const struct tiles *t, int ww, int wh)
{
	return (double)t->nx * t->ny * t->rw * t->rh / ((double)ww * wh);
}

/* Cost model of a tiling, in seconds: computing every region pixel
 * (SEC_PER_PX each), plus touching the working memory once (the kernel's
 * page faults and zeroing, about 2 ms per MiB measured here), plus about
 * 0.2 ms a tile (its read and write calls and the start of its threads:
 * -m lambert on 8192^2 took about 0.2 s more in 1024 tiles than in 64).
 * Large tiles compute fewer halo pixels twice but fault in more memory
 * and miss the caches: the cheapest tiling is often well under the
 * limit. */
static double cost(const struct tiles *t, int ww, int wh, double sec_per_px)
{
	return redundancy(t, ww, wh) * (double)ww * wh * sec_per_px +
	       t->peak / (1024.0 * 1024.0) * 2e-3 + t->nx * t->ny * 2e-4;
}

/* Core length for N cores of a window of length W: balanced, then
 * rounded up to a multiple of ALIGN (not past W). */
static int core_len(int w, int n, int align)
{
	int c = (w + n - 1) / n;
	if (align > 1)
		c = (c + align - 1) / align * align;
	return c < w ? c : w;
}

/* Balanced tiling with cores of at most TW x TH (about, when aligned). */
static void balanced(struct tiles *c, int raster_w, int raster_h, int ww,
                     int wh, int tw, int th, int halo, double bpp, double band,
                     int ax, int ay)
{
	int nx = (ww + tw - 1) / tw, ny = (wh + th - 1) / th;
	fill(c, raster_w, raster_h, ww, wh, core_len(ww, nx, ax),
	     core_len(wh, ny, ay), halo, bpp, band);
}

/* The cheapest tiling whose peak is at most LIMIT (any when LIMIT <= 0)
 * into BEST; false when none is.  LEAST gets the one that needs the least
 * memory.  Full-width strips, then square tiles, from small to as large
 * as fits, in steps of about 10 %. */
static bool cheapest(int raster_w, int raster_h, int ww, int wh, int halo,
                     double bpp, double band, double limit, double sec_per_px,
                     int ax, int ay, struct tiles *best, struct tiles *least)
{
	struct tiles c;
	fill(&c, raster_w, raster_h, ww, wh, ww, wh, halo, bpp, band);
	*least = c;
	bool found = !(limit > 0 && c.peak > limit);
	double best_cost = found ? cost(&c, ww, wh, sec_per_px) : INFINITY;
	*best = c;
	for (int shape = 0; shape < 2; shape++) {
		int top = ww > wh ? ww : wh;
		for (double core = MIN_CORE; ; core *= 1.1) {
			int th = core > wh ? wh : (int)core;
			int tw = shape == 0 ? ww : core > ww ? ww : (int)core;
			balanced(&c, raster_w, raster_h, ww, wh, tw, th, halo, bpp, band,
			         ax, ay);
			if (c.peak < least->peak)
				*least = c;
			if (limit > 0 && c.peak > limit)
				break;          /* larger tiles need more */
			double k = cost(&c, ww, wh, sec_per_px);
			if (k < best_cost) {
				best_cost = k;
				*best = c;
				found = true;
			}
			if ((th >= wh && tw >= ww) || core > top)
				break;
		}
	}
	return found;
}

void tiles_plan(int raster_w, int raster_h, int ww, int wh, int halo,
                double bpp, double band, double mem, double sec_per_px,
                int align_w, int align_h, struct tiles *t)
{
	/* The cheapest tiling cut on the output's blocks that fits in MEM;
	 * else the cheapest cut anywhere that does; when none does (a halo
	 * too wide for the limit), the cheapest of those that need at most
	 * twice the least memory possible (the very least would recompute its
	 * halo hundreds of times). */
	struct tiles least;
	if ((align_w > 1 || align_h > 1) &&
	    cheapest(raster_w, raster_h, ww, wh, halo, bpp, band, mem, sec_per_px,
	             align_w, align_h, t, &least))
		return;
	if (cheapest(raster_w, raster_h, ww, wh, halo, bpp, band, mem, sec_per_px,
	             1, 1, t, &least))
		return;
	cheapest(raster_w, raster_h, ww, wh, halo, bpp, band, 2.0 * least.peak,
	         sec_per_px, 1, 1, t, &least);
}
