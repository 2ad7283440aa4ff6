/* grid.c - a region's place in its raster, its ground, its edges. */
#include <math.h>
#include <stddef.h>

#include "grid.h"

int grid_index(int i, int x0, int n, int nr)
{
	int p = grid_reflect(x0 + i, nr) - x0;
	return p < 0 ? 0 : p >= n ? n - 1 : p;
}

struct rect rect_grow(struct rect r, int e, int w, int h)
{
	return (struct rect){ r.x0 - e > 0 ? r.x0 - e : 0,
		                  r.y0 - e > 0 ? r.y0 - e : 0,
		                  r.x1 + e < w ? r.x1 + e : w,
		                  r.y1 + e < h ? r.y1 + e : h };
}

void ground_init(struct ground *gr, int rw, int rh, const double *fx,
                 const double *fy)
{
	gr->rw = rw;
	gr->rh = rh;
	gr->fx = gr->fy = NULL;
	gr->uniform = true;
	gr->fmin = gr->fmax = 1.0;
	if (!fx || !fy)
		return;
	bool square = true;
	double lo = INFINITY, hi = 0;
	for (int r = 0; r < rh; r++) {
		square = square && fx[r] == 1.0 && fy[r] == 1.0;
		gr->uniform = gr->uniform && fx[r] == fx[0] && fy[r] == fy[0];
		lo = fmin(lo, fmin(fx[r], fy[r]));
		hi = fmax(hi, fmax(fx[r], fy[r]));
	}
	if (square)
		return;
	gr->fx = fx;
	gr->fy = fy;
	gr->fmin = lo;
	gr->fmax = hi;
}

static long clamp_row(const struct ground *gr, long r)
{
	return r < 0 ? 0 : r >= gr->rh ? gr->rh - 1 : r;
}

double ground_fx(const struct ground *gr, long r)
{
	return ground_square(gr) ? 1.0 : gr->fx[clamp_row(gr, r)];
}

double ground_fy(const struct ground *gr, long r)
{
	return ground_square(gr) ? 1.0 : gr->fy[clamp_row(gr, r)];
}
