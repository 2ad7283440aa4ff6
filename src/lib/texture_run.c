/* texture_run.c - texture shading as a render (texture_run.h): the plan,
 * the whole raster's pass or passes, and the window's pixels delivered
 * to the job's sinks. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "exshade.h"
#include "mem.h"
#include "render_parts.h"
#include "texture_run.h"
#include "timing.h"

/* Rows of a delivered block of the exact transform without the output's
 * own blocks, and its widest. */
#define BLOCK_ROWS 256
#define BLOCK_COLS 1024
/* Progress: where each pass ends, as a share of the render. */
#define SCAN_END 0.05
#define READ_END 0.2
#define GLOBAL_END 0.85
#define LOW_END 0.25

static int min_int(int a, int b) { return a < b ? a : b; }
static int max_int(int a, int b) { return a > b ? a : b; }

/* A render in progress. */
struct run {
	const struct render_job *job;
	struct planes pl;
	int wx, wy, ww, wh;         /* the window */
	GDALProgressFunc fn;
	void *fn_data;
	/* The reading pass under way: its share of the progress from P0 to
	 * P1, the rows it reads in all and so far. */
	double p0, p1, rows, done;
};

static int report(const struct run *r, double f)
{
	if (r->fn && !r->fn(f > 1 ? 1 : f, NULL, r->fn_data)) {
		error_set("interrupted");
		return -1;
	}
	return 0;
}

/* The heights of a rectangle of the raster, from the job's grid or its
 * reader. */
static int read_z(const struct run *r, int x0, int y0, int w, int h,
                  float *z, size_t stride)
{
	const struct render_job *j = r->job;
	double t0 = timing_now();
	int rc = 0;
	if (j->z)
		for (int i = 0; i < h; i++)
			memcpy(z + (size_t)i * stride,
			       j->z + (size_t)(y0 + i) * j->w + x0,
			       sizeof(float) * (size_t)w);
	else
		rc = j->read(j->read_data, x0, y0, w, h, z, stride);
	timing_add(TIMING_READ, t0);
	return rc;
}

/* read_z() for a pass that reads whole rows, its progress reported. */
static int pass_read(void *data, int x0, int y0, int w, int h, float *z,
                     size_t stride)
{
	struct run *r = data;
	if (read_z(r, x0, y0, w, h, z, stride) < 0)
		return -1;
	r->done += h;
	double f = r->rows > 0 ? fmin(1.0, r->done / r->rows) : 1.0;
	return report(r, r->p0 + (r->p1 - r->p0) * f);
}

static void pass_begin(struct run *r, double p0, double p1, double rows)
{
	r->p0 = p0;
	r->p1 = p1;
	r->rows = rows;
	r->done = 0;
}

/* Whether the job's output takes any block as it comes (a tiled one),
 * which it is then given in pieces of at most PIECE x PIECE pixels, on
 * its own blocks' edges; else whole bands of rows, in pieces of at most
 * BLOCK_COLS across. */
static bool direct(const struct render_job *job)
{
	return job->block_sink && job->align_w > 0 && job->align_h > 0;
}

#define PIECE 256
/* What a piece for a tiled output holds at most, per pixel: two planes
 * (c and the heights of a tint), the composed RGBA and its encoding in
 * UInt16 (render.h's tile_bytes). */
#define PIECE_BYTES (4.0 * 2 + 4.0 * 4 + 2.0 * 4)

/* The pieces of the window that a block sink takes: a tiled output's
 * blocks (cut to PIECE), else bands of BLOCK_ROWS rows in pieces of at
 * most BLOCK_COLS. */
static void piece_size(const struct render_job *job, int ww, int *bw,
                       int *bh)
{
	*bw = direct(job) ? min_int(job->align_w, PIECE) : min_int(ww, BLOCK_COLS);
	*bh = direct(job) ? min_int(job->align_h, PIECE) : BLOCK_ROWS;
}

int texture_run_plan(const struct render_job *job, int holes,
                     struct texture_run_plan *p)
{
	int wx, wy, ww, wh;
	render_window(job, &wx, &wy, &ww, &wh);
	struct planes pl = render_planes_of(job);
	memset(p, 0, sizeof *p);
	p->holes = holes;
	p->limit = job->mem_limit;
	/* What the delivery holds besides the tiles: for a tiled output, a
	 * piece, the same for any bands and colours, so that the plan (and
	 * the pixels) do not change with them; for an output of rows, its
	 * band of them (BAND per pixel across the raster, over a band of
	 * ROWS) and the pieces that make it up (PIECE_PX per pixel of a
	 * tile); for the row sink (-outsize), a band of float planes. */
	double reserve = 0, band = 0, piece_px = 0;
	int rows = BLOCK_ROWS;
	if (direct(job)) {
		reserve = (double)PIECE * PIECE * PIECE_BYTES;
	} else if (job->block_sink) {
		band = job->band_bytes;
		piece_px = 4.0 * pl.n + job->tile_bytes;
	} else {
		band = 4.0 * pl.n;
		rows = 1;
	}
	double limit = p->limit > 0 ? fmax(1, p->limit - reserve) : 0;
	/* The exact transform: the grid, the transform's buffers and one
	 * band of the delivery. */
	double global = 4.0 * job->w * job->h + reserve +
	                (double)rows * job->w * band +
	                (double)rows * min_int(ww, BLOCK_COLS) * piece_px +
	                (double)texture_render_bytes(job->w, job->h, holes,
	                                             TEXTURE_RUN_THREADS);
	if (p->limit <= 0 || global <= p->limit) {
		p->bytes = global;
		return 0;
	}
	p->tiled = 1;
	if (texture_plan_tiles(job->w, job->h, holes, TEXTURE_RUN_THREADS,
	                       limit, band, piece_px, &p->t) < 0 &&
	    p->t.tile <= 0)
		return -1;
	double trows = min_int(p->t.tile, job->h);
	p->bytes = (double)texture_tiling_bytes(&p->t, TEXTURE_RUN_THREADS) +
	           reserve + trows * job->w * band +
	           trows * min_int(p->t.tile, job->w) * piece_px;
	return 0;
}

float *texture_run_row_gains(const double *dx, int h, double dx_mid,
                             double alpha, int *failed)
{
	*failed = 0;
	int varies = 0;
	for (int r = 0; r < h && !varies; r++)
		varies = dx[r] != dx_mid;
	if (!varies || !(dx_mid > 0))
		return NULL;
	float *g = malloc(sizeof *g * (size_t)(h > 0 ? h : 1));
	if (!g) {
		error_set("out of memory");
		*failed = 1;
		return NULL;
	}
	for (int r = 0; r < h; r++)
		g[r] = (float)pow(dx_mid / dx[r], alpha);
	return g;
}

/* The planes of a block besides the first (that is in place at C): the
 * other lights' (there is no light: c again), and the heights read. */
static int fill_planes(const struct run *r, int x, int y, int w, int h,
                       float *c, size_t stride, size_t plane)
{
	for (int l = 1; l < r->pl.lights; l++)
		for (int i = 0; i < h; i++)
			memcpy(c + l * plane + (size_t)i * stride, c + (size_t)i * stride,
			       sizeof(float) * (size_t)w);
	if (r->pl.z < 0)
		return 0;
	return read_z(r, r->wx + x, r->wy + y, w, h, c + r->pl.z * plane, stride);
}

/* Block (X, Y, W, H) of the window, plane 0 at C (rows STRIDE apart, the
 * other planes PLANE after it), to the job's block sink and flushed. */
static int put_block(const struct run *r, void *data, int x, int y, int w,
                     int h, const float *c, size_t stride, size_t plane)
{
	const struct render_job *j = r->job;
	double t0 = timing_now();
	int rc = j->block_sink(data, x, y, w, h, c, stride, plane);
	if (rc == 0 && j->block_flush)
		rc = j->block_flush(data);
	timing_add(TIMING_WRITE, t0);
	return rc;
}

/* Where the delivery's pieces are made: PLANES x CAP floats. */
struct pieces {
	float *buf;
	size_t cap;
};

/* The part (X, Y, W, H) of the window, plane 0 at C (rows STRIDE apart),
 * to the block sink in pieces (piece_size()): a tiled output's blocks,
 * else bands of BAND rows cut across; the other planes made beside. */
static int deliver_part(const struct run *r, void *data, struct pieces *pc,
                        const float *c, size_t stride, int x, int y, int w,
                        int h, int band)
{
	const struct render_job *j = r->job;
	int bw, bh;
	piece_size(j, r->ww, &bw, &bh);
	if (!direct(j))
		bh = band;
	for (int py = y - (direct(j) ? y % bh : 0); py < y + h; py += bh) {
		int y0 = max_int(py, y), y1 = min_int(py + bh, y + h);
		for (int px = x - (direct(j) ? x % bw : 0); px < x + w; px += bw) {
			int x0 = max_int(px, x), x1 = min_int(px + bw, x + w);
			const float *p = c + (size_t)(y0 - y) * stride + (x0 - x);
			size_t ps = stride, plane = 0;
			if (r->pl.n > 1) {
				size_t n = (size_t)(x1 - x0) * (y1 - y0);
				if (n * r->pl.n > pc->cap) {
					mem_release(pc->buf);
					pc->cap = 0;
					if (!(pc->buf = mem_alloc(sizeof(float) * n * r->pl.n)))
						return -1;
					pc->cap = n * r->pl.n;
				}
				for (int i = 0; i < y1 - y0; i++)
					memcpy(pc->buf + (size_t)i * (x1 - x0),
					       p + (size_t)i * stride,
					       sizeof(float) * (size_t)(x1 - x0));
				p = pc->buf;
				ps = (size_t)(x1 - x0);
				plane = n;
				if (fill_planes(r, x0, y0, x1 - x0, y1 - y0, pc->buf, ps,
				                plane) < 0)
					return -1;
			}
			if (put_block(r, data, x0, y0, x1 - x0, y1 - y0, p, ps,
			              plane) < 0)
				return -1;
		}
	}
	return 0;
}

/* The window's pixels of the whole raster's result G (rows W apart) to
 * the sinks, from GLOBAL_END to 1. */
static int deliver_grid(const struct run *r, const float *g,
                        render_sink sink, void *data)
{
	const struct render_job *j = r->job;
	size_t gw = (size_t)j->w;
	struct pieces pc = { NULL, 0 };
	float *row = NULL;
	int rc = -1;
	if (!j->block_sink && r->pl.n > 1 &&
	    !(row = mem_alloc(sizeof(float) * r->ww * r->pl.n)))
		return -1;
	for (int y = 0; y < r->wh; y += BLOCK_ROWS) {
		int h = min_int(BLOCK_ROWS, r->wh - y);
		const float *c = g + (size_t)(r->wy + y) * gw + r->wx;
		if (j->block_sink) {
			if (deliver_part(r, data, &pc, c, gw, 0, y, r->ww, h,
			                 BLOCK_ROWS) < 0)
				goto cleanup;
		}
		for (int i = 0; i < h && !j->block_sink; i++) {
			const float *p = c + (size_t)i * gw;
			if (row) {
				memcpy(row, p, sizeof(float) * (size_t)r->ww);
				if (fill_planes(r, 0, y + i, r->ww, 1, row, (size_t)r->ww,
				                (size_t)r->ww) < 0)
					goto cleanup;
				p = row;
			}
			double t0 = timing_now();
			int s = sink(data, y + i, p, (size_t)r->ww);
			timing_add(TIMING_WRITE, t0);
			if (s < 0)
				goto cleanup;
		}
		if (report(r, GLOBAL_END + (1 - GLOBAL_END) * (y + h) / r->wh) < 0)
			goto cleanup;
	}
	rc = 0;
cleanup:
	mem_release(pc.buf);
	mem_release(row);
	return rc;
}

/* The valid range and the holes of N heights Z. */
static void range_of(const float *z, size_t n, double *zmin, double *zmax,
                     int *holes)
{
	float lo = INFINITY, hi = -INFINITY;
	int nan = 0;
#pragma omp parallel for schedule(static) reduction(min:lo) reduction(max:hi) \
	reduction(|:nan)
	for (size_t i = 0; i < n; i++) {
		float v = z[i];
		if (isnan(v)) {
			nan = 1;
			continue;
		}
		lo = v < lo ? v : lo;
		hi = v > hi ? v : hi;
	}
	*zmin = fmin(*zmin, lo);
	*zmax = fmax(*zmax, hi);
	*holes |= nan;
}

/* The exact global transform: the raster read whole (its range taken
 * there), transformed, the window delivered. */
static int run_global(struct run *r, struct texture_params *p,
                      double read0, render_sink sink, void *data)
{
	const struct render_job *j = r->job;
	size_t n = (size_t)j->w * (size_t)j->h;
	float *g = mem_alloc(sizeof(float) * (n > 0 ? n : 1));
	int rc = -1, holes = 0;
	if (!g)
		return -1;
	pass_begin(r, read0, READ_END, j->h);
	for (int y = 0; y < j->h; y += BLOCK_ROWS) {
		int h = min_int(BLOCK_ROWS, j->h - y);
		if (pass_read(r, 0, y, j->w, h, g + (size_t)y * j->w,
		              (size_t)j->w) < 0)
			goto cleanup;
	}
	p->zmin = INFINITY;
	p->zmax = -INFINITY;
	range_of(g, n, &p->zmin, &p->zmax, &holes);
	double t0 = timing_now();
	int t = texture_render(g, j->w, j->h, (size_t)j->w, p);
	timing_add(TIMING_SHADE, t0);
	if (t < 0 || report(r, GLOBAL_END) < 0)
		goto cleanup;
	rc = deliver_grid(r, g, sink, data);
cleanup:
	mem_release(g);
	return rc;
}

/* The whole raster's range and holes, in strips of rows. */
static int scan(struct run *r, double *zmin, double *zmax, int *holes)
{
	const struct render_job *j = r->job;
	int rows = max_int(16, (int)((4 << 20) / (4.0 * j->w)));
	rows = min_int(rows, j->h);
	float *z = mem_alloc(sizeof(float) * (size_t)rows * j->w);
	if (!z)
		return -1;
	*zmin = INFINITY;
	*zmax = -INFINITY;
	*holes = 0;
	pass_begin(r, 0, SCAN_END, j->h);
	int rc = 0;
	for (int y = 0; y < j->h && rc == 0; y += rows) {
		int h = min_int(rows, j->h - y);
		rc = pass_read(r, 0, y, j->w, h, z, (size_t)j->w);
		if (rc == 0)
			range_of(z, (size_t)h * j->w, zmin, zmax, holes);
	}
	mem_release(z);
	return rc;
}

/* Tile (TX, TY) of tiling T: its read rectangle into Z, the heights of
 * its part of the window copied out first when ZOUT is set (rows
 * ZSTRIDE apart, from the part's first pixel), then t or c into OUT
 * (rows T->tile apart). */
static int one_tile(const struct run *r, const struct texture_low *lo,
                    const struct texture_tiling *t, int tx, int ty, float *z,
                    float *out, float *zout, size_t zstride)
{
	int tl[4], rd[4];
	texture_tile_rects(t, tx, ty, tl, rd);
	if (read_z(r, rd[0], rd[1], rd[2], rd[3], z, (size_t)rd[2]) < 0)
		return -1;
	if (zout) {
		int x0 = max_int(tl[0], r->wx), y0 = max_int(tl[1], r->wy);
		int x1 = min_int(tl[0] + tl[2], r->wx + r->ww);
		int y1 = min_int(tl[1] + tl[3], r->wy + r->wh);
		for (int y = y0; y < y1; y++)
			memcpy(zout + (size_t)(y - y0) * zstride,
			       z + (size_t)(y - rd[1]) * rd[2] + (x0 - rd[0]),
			       sizeof(float) * (size_t)(x1 - x0));
	}
	double t0 = timing_now();
	int rc = texture_tile(lo, tx, ty, z, (size_t)rd[2], out,
	                      (size_t)t->tile);
	timing_add(TIMING_SHADE, t0);
	return rc;
}

/* Tiles: the low pass, then every tile that meets the window, delivered
 * as it is made (block sink) or a band of them at a time (rows). */
static int run_tiles(struct run *r, const struct texture_params *p,
                     const struct texture_tiling *t, render_sink sink,
                     void *data)
{
	const struct render_job *j = r->job;
	int tx0 = r->wx / t->tile, tx1 = (r->wx + r->ww - 1) / t->tile;
	int ty0 = r->wy / t->tile, ty1 = (r->wy + r->wh - 1) / t->tile;
	int e = t->halo + t->margin + (1 << TEXTURE_FILL_LEVEL);
	size_t side = (size_t)min_int(j->w, t->tile + 2 * e);
	size_t sideh = (size_t)min_int(j->h, t->tile + 2 * e);
	size_t tplane = (size_t)t->tile * t->tile;
	size_t bplane = (size_t)r->ww * t->tile;
	struct texture_low *lo = NULL;
	struct pieces pc = { NULL, 0 };
	float *z = NULL, *out = NULL, *band = NULL;
	int rc = -1;
	pass_begin(r, SCAN_END, LOW_END, (t->holes ? 2.0 : 1.0) * j->h);
	if (!(lo = texture_low_new(t, p, pass_read, r)))
		goto cleanup;
	if (!(z = mem_alloc(sizeof(float) * side * sideh)) ||
	    !(out = mem_alloc(sizeof(float) * tplane)) ||
	    (!j->block_sink &&
	     !(band = mem_alloc(sizeof(float) * bplane * r->pl.n))))
		goto cleanup;
	double tiles = (double)(tx1 - tx0 + 1) * (ty1 - ty0 + 1), done = 0;
	for (int ty = ty0; ty <= ty1; ty++) {
		int y0 = max_int(ty * t->tile, r->wy);
		int y1 = min_int(ty * t->tile + t->tile, min_int(j->h, r->wy + r->wh));
		for (int tx = tx0; tx <= tx1; tx++) {
			int x0 = max_int(tx * t->tile, r->wx);
			int x1 = min_int(tx * t->tile + t->tile,
			                 min_int(j->w, r->wx + r->ww));
			/* the part of the tile in the window: from OUT at (OX, OY) */
			int ox = x0 - tx * t->tile, oy = y0 - ty * t->tile;
			float *zout = !j->block_sink && r->pl.z >= 0
			            ? band + r->pl.z * bplane + (x0 - r->wx) : NULL;
			if (one_tile(r, lo, t, tx, ty, z, out, zout, (size_t)r->ww) < 0)
				goto cleanup;
			const float *c = out + (size_t)oy * t->tile + ox;
			if (j->block_sink) {
				if (deliver_part(r, data, &pc, c, (size_t)t->tile,
				                 x0 - r->wx, y0 - r->wy, x1 - x0, y1 - y0,
				                 y1 - y0) < 0)
					goto cleanup;
			} else {
				for (int l = 0; l < r->pl.lights; l++)
					for (int i = 0; i < y1 - y0; i++)
						memcpy(band + l * bplane + (size_t)i * r->ww +
						           (x0 - r->wx),
						       c + (size_t)i * t->tile,
						       sizeof(float) * (size_t)(x1 - x0));
			}
			done++;
			if (report(r, LOW_END + (1 - LOW_END) * done / tiles) < 0)
				goto cleanup;
		}
		for (int y = y0; y < y1 && !j->block_sink; y++) {
			double t0 = timing_now();
			int s = sink(data, y - r->wy, band + (size_t)(y - y0) * r->ww,
			             bplane);
			timing_add(TIMING_WRITE, t0);
			if (s < 0)
				goto cleanup;
		}
	}
	rc = 0;
cleanup:
	mem_release(pc.buf);
	mem_release(band);
	mem_release(out);
	mem_release(z);
	texture_low_free(lo);
	return rc;
}

/* The one spacing of the operator: the job's, else that of the middle
 * of the rows' (the middle row's, or the mean of the two middle rows'). */
static void middle_spacing(const struct render_job *j, double *dx,
                           double *dy)
{
	*dx = j->texture.dx;
	*dy = j->texture.dy;
	if (*dx > 0 && *dy > 0)
		return;
	int a = (j->h - 1) / 2, b = j->h / 2;
	*dx = (j->dx[a] + j->dx[b]) / 2;
	*dy = (j->dy[a] + j->dy[b]) / 2;
}

int texture_run(const struct render_job *job, render_sink sink, void *data,
                GDALProgressFunc progress, void *progress_data)
{
	struct run r = { job, render_planes_of(job), 0, 0, 0, 0, progress,
	                 progress_data, 0, 0, 0, 0 };
	struct texture_params p = job->texture;
	struct texture_run_plan plan;
	int rc = -1;
	render_window(job, &r.wx, &r.wy, &r.ww, &r.wh);
	if (job->steepest)
		*job->steepest = 0;
	if (job->w <= 0 || job->h <= 0 || r.ww <= 0 || r.wh <= 0)
		return 0;
	middle_spacing(job, &p.dx, &p.dy);
	p.zscale = job->zfactor;
	if (!(p.dx > 0 && p.dy > 0 && isfinite(p.dx) && isfinite(p.dy)) ||
	    !(p.zscale != 0 && isfinite(p.zscale))) {
		error_set("texture shading: the spacing %g x %g and the z factor %g "
		          "must be finite and not 0", p.dx, p.dy, p.zscale);
		return -1;
	}
	if (report(&r, 0) < 0)
		return -1;
	/* The exact transform if it fits even with holes: one read; else the
	 * scan first, and the plan for the holes it found. */
	if (texture_run_plan(job, 1, &plan) < 0)
		return -1;
	if (!plan.tiled) {
		rc = run_global(&r, &p, 0, sink, data);
	} else {
		int holes;
		if (scan(&r, &p.zmin, &p.zmax, &holes) < 0 ||
		    texture_run_plan(job, holes, &plan) < 0)
			goto done;
		if (!(p.zmin <= p.zmax))
			p.zmin = p.zmax = 0;   /* all nodata: t = 0, NaN out */
		if (!plan.tiled)
			rc = run_global(&r, &p, SCAN_END, sink, data);
		else
			rc = run_tiles(&r, &p, &plan.t, sink, data);
	}
done:
	mem_drain();
	return rc;
}
