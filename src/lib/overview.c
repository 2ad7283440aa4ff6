/* overview.c - averaging rows down by area (see overview.h).
 *
 * Along each axis a window pixel [x, x+1) meets at most two output
 * pixels (the scale is at least 1): the one that holds x, with weight
 * min(x + 1, b) - x where b is that pixel's far edge, and the next with
 * the rest.  So a window row adds into at most two output rows, which are
 * kept in a ring of two, and an output row is emitted once the window row
 * that reaches its far edge has come. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "exshade.h"
#include "overview.h"

struct overview {
	int in_w, in_h, out_w, out_h, bands;
	double sx, sy;
	int *col;              /* output column of window column x */
	double *wcol;          /* its weight there; 1 - wcol to col + 1 */
	double *sum[2], *wt[2];/* per output row in the ring: band-major */
	float *row;            /* the emitted row */
	int next;              /* the next output row to emit */
};

/* The output pixel holding window position X (scale S), and the weight
 * of window pixel [X, X+1) in it. */
static void split(int x, double s, int n, int *j, double *w)
{
	int k = (int)floor(x / s);
	k = k < 0 ? 0 : k >= n ? n - 1 : k;
	double edge = (k + 1) * s;
	*j = k;
	*w = x + 1 <= edge || k == n - 1 ? 1.0 : edge - x;
}

struct overview *overview_new(int in_w, int in_h, int out_w, int out_h,
                              int bands)
{
	struct overview *v = calloc(1, sizeof *v);
	if (!v)
		goto oom;
	v->in_w = in_w, v->in_h = in_h, v->out_w = out_w, v->out_h = out_h;
	v->bands = bands;
	v->sx = (double)in_w / out_w;
	v->sy = (double)in_h / out_h;
	size_t n = (size_t)out_w * bands;
	v->col = malloc(sizeof(int) * (size_t)in_w);
	v->wcol = malloc(sizeof(double) * (size_t)in_w);
	v->row = malloc(sizeof(float) * n);
	for (int r = 0; r < 2; r++) {
		v->sum[r] = calloc(n, sizeof(double));
		v->wt[r] = calloc(n, sizeof(double));
		if (!v->sum[r] || !v->wt[r])
			goto oom;
	}
	if (!v->col || !v->wcol || !v->row)
		goto oom;
	for (int x = 0; x < in_w; x++)
		split(x, v->sx, out_w, &v->col[x], &v->wcol[x]);
	return v;
oom:
	overview_free(v);
	error_set("out of memory");
	return NULL;
}

/* Add window row C with weight WY into ring row R. */
static void add_row(struct overview *v, int r, const float *c, size_t plane,
                    double wy)
{
	for (int k = 0; k < v->bands; k++) {
		const float *in = c + (size_t)k * plane;
		double *s = v->sum[r] + (size_t)k * v->out_w,
		       *w = v->wt[r] + (size_t)k * v->out_w;
		for (int x = 0; x < v->in_w; x++) {
			if (isnan(in[x]))
				continue;
			int j = v->col[x];
			double a = v->wcol[x] * wy, b = (1.0 - v->wcol[x]) * wy;
			s[j] += a * in[x];
			w[j] += a;
			if (b > 0) {
				s[j + 1] += b * in[x];
				w[j + 1] += b;
			}
		}
	}
}

static int emit_row(struct overview *v, overview_emit emit, void *data)
{
	int r = v->next & 1;
	size_t n = (size_t)v->out_w * v->bands;
	for (size_t i = 0; i < n; i++)
		v->row[i] = v->wt[r][i] > 0 ? (float)(v->sum[r][i] / v->wt[r][i])
		                            : NAN;
	memset(v->sum[r], 0, sizeof(double) * n);
	memset(v->wt[r], 0, sizeof(double) * n);
	return emit(data, v->next++, v->row, (size_t)v->out_w);
}

int overview_row(struct overview *v, int y, const float *c, size_t plane,
                 overview_emit emit, void *data)
{
	int j;
	double wy;
	split(y, v->sy, v->out_h, &j, &wy);
	add_row(v, j & 1, c, plane, wy);
	if (wy < 1.0)
		add_row(v, (j + 1) & 1, c, plane, 1.0 - wy);
	/* Output rows whose far edge this row reaches are complete. */
	while (v->next < v->out_h &&
	       ((v->next + 1) * v->sy <= y + 1 + 1e-9 || y == v->in_h - 1))
		if (emit_row(v, emit, data) < 0)
			return -1;
	return 0;
}

void overview_free(struct overview *v)
{
	if (!v)
		return;
	free(v->col);
	free(v->wcol);
	free(v->row);
	for (int r = 0; r < 2; r++) {
		free(v->sum[r]);
		free(v->wt[r]);
	}
	free(v);
}
