/* region.c - a region's heights and the slopes of its rows.  The heights
 * are read with a one-cell border of the raster's cells around the
 * region; outside the raster the border is NaN and each row is padded by
 * gdaldem's extrapolation (normals.h), so that the slopes at the raster's
 * edges are gdaldem's -compute_edges ones. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "exshade.h"
#include "mem.h"
#include "normals.h"
#include "region.h"
#include "timing.h"

/* The heights of the core's rows into plane Z, NaN at nodata. */
void region_copy_heights(const struct region *r, int cx, int cy, int cw,
                         int ch, float *dst, size_t bstride)
{
	size_t hstride = (size_t)r->g.w + 2;
	for (int y = 0; y < ch; y++)
		memcpy(dst + (size_t)y * bstride,
		       r->hz + (size_t)(cy + y + 1) * hstride + cx + 1,
		       sizeof(float) * (size_t)cw);
}

int region_slopes_open(struct slopes *s, int w)
{
	size_t pw = (size_t)w + 2;
	s->rows = malloc(sizeof(float) * pw * 3);
	s->up = s->rows;
	s->mid = s->rows + pw;
	s->down = s->rows + 2 * pw;
	s->last = -2;
	s->curved = false;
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

void region_slopes_close(struct slopes *s)
{
	free(s->rows);
	free(s->zx);
	free(s->zy);
	free(s->hl);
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
int region_read_rows(struct region *r, int from, int to)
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
int region_read(struct region *r)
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
	if (j->method->curved || s->curved)
		normals_curvature_row(up, mid, down, g->w, Y == 0, Y == H - 1, left,
		                      right, j->zfactor, j->dx[Y], j->dy[Y], j->zt,
		                      s->hl);
}

/* The slopes of region row Y (Horn's, or Zevenbergen and Thorne's) into
 * s->zx, s->zy (NaN at nodata); rows taken in order reuse the padded rows
 * of the one before. */
void region_slopes_row(const struct region *r, struct slopes *s, int y)
{
	slopes_rows(r, s, y);
	slopes_of_rows(r, s, y, true);
}

/* Region row Y of the finest field into P, Q (and WT, with holes):
 * region_slopes_row() and normals_field_row(), in one pass by
 * normals_horn_field_row() where the row allows it.  Returns the row's
 * steepest slope when COUNT, else 0. */
double region_field_row(const struct region *r, struct slopes *s, int y,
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
int region_open(struct region *r, const struct render_job *job,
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

void region_close(struct region *r)
{
	mem_release(r->hz);
}
