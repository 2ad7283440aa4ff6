/* smooth.c - the table of smoothing methods and field storage. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "exshade.h"
#include "gauss.h"
#include "mem.h"
#include "smooth.h"

const struct smooth_method *const smooth_methods[] = {
	&smooth_pyramid, &smooth_exact, NULL,
};

int grid_index(int i, int x0, int n, int nr)
{
	int p = gauss_reflect(x0 + i, nr) - x0;
	return p < 0 ? 0 : p >= n ? n - 1 : p;
}

struct rect rect_grow(struct rect r, int e, int w, int h)
{
	return (struct rect){ r.x0 - e > 0 ? r.x0 - e : 0,
		                  r.y0 - e > 0 ? r.y0 - e : 0,
		                  r.x1 + e < w ? r.x1 + e : w,
		                  r.y1 + e < h ? r.y1 + e : h };
}

const struct smooth_method *smooth_find(const char *name)
{
	for (int i = 0; smooth_methods[i]; i++)
		if (strcmp(smooth_methods[i]->name, name) == 0)
			return smooth_methods[i];
	return NULL;
}

int field_alloc(struct field *f, size_t n, int with_weight)
{
	f->p = mem_alloc(n * sizeof(float));
	f->q = f->p ? mem_alloc(n * sizeof(float)) : NULL;
	f->w = with_weight && f->q ? mem_alloc(n * sizeof(float)) : NULL;
	if (!f->p || !f->q || (with_weight && !f->w)) {
		field_free(f);
		error_set("out of memory (%zu cells)", n);
		return -1;
	}
	return 0;
}

void field_free(struct field *f)
{
	mem_release(f->p);
	mem_release(f->q);
	mem_release(f->w);
	f->p = f->q = f->w = NULL;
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
