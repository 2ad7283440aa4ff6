/* render_parts.h - what the parts of the render share: the planes a job
 * delivers, its lights and ground, progress over the whole render, and
 * the renderers of one region's core (render_single.c for single-scale
 * methods, render_multiscale.c for the multiscale ones), which render.c's
 * tile loop calls. */
#ifndef RENDER_PARTS_H
#define RENDER_PARTS_H

#include <gdal.h>

#include "exshade.h"
#include "region.h"
#include "render.h"

/* Where each plane of render_planes() is. */
struct planes {
	int lights;            /* 1 or 2 */
	int z;                 /* heights, or -1 */
	int layers;            /* light L's terms from LAYERS + L (b + 1), or -1 */
	int tones;             /* the stack's tones, bottom first, or -1 */
	int n;
};

static inline struct planes render_planes_of(const struct render_job *job)
{
	struct planes p;
	p.lights = job->lights == 2 ? 2 : 1;
	p.n = p.lights;
	p.z = job->heights ? p.n++ : -1;
	p.layers = -1;
	if (job->layers && job->method->multiscale) {
		p.layers = p.n;
		p.n += p.lights * (job->shade.b + 1);
	}
	p.tones = -1;
	if (job->layer_tones) {
		p.tones = p.n;
		p.n += 1 + job->nlayers;
	}
	return p;
}

/* The shading parameters of light L. */
static inline const struct shade_params *
render_light(const struct render_job *job, int l)
{
	return l == 0 ? &job->shade : &job->shade2;
}

/* The job's ground (method.md 3b), square when it has none. */
static inline struct ground render_ground(const struct render_job *job)
{
	struct ground gr;
	if (job->ground)
		return *job->ground;
	ground_init(&gr, job->w, job->h, NULL, NULL);
	return gr;
}

/* Progress over the whole render: tiles done plus the part of this one. */
struct progress {
	GDALProgressFunc fn;
	void *data;
	double tile, tiles, parts, part;
};

static inline int render_report(struct progress *p, double part)
{
	p->part = part;
	double done = (p->tile + (p->parts > 0 ? p->part / p->parts : 1.0)) /
	              p->tiles;
	if (p->fn && !p->fn(done > 1 ? 1 : done, NULL, p->data)) {
		error_set("interrupted");
		return -1;
	}
	return 0;
}

/* The core CX, CY, CW x CH of region R (region cells) rendered into BAND
 * (rows BSTRIDE floats apart, planes BPLANE apart), progress through PR:
 * single-scale methods, every cell from its own 3x3 window, and the
 * multiscale ones.  0 or -1 (with error_set()). */
int render_single_region(struct region *r, int cx, int cy, int cw, int ch,
                         float *band, size_t bstride, size_t bplane,
                         struct progress *pr);
int render_multiscale_region(struct region *r, int cx, int cy, int cw,
                             int ch, float *band, size_t bstride,
                             size_t bplane, struct progress *pr);

/* The stack's pass over the core (render_stack.c): the analytic bottom,
 * the layers and aerial perspective, after the bottom's own renderer
 * (none for an analytic bottom).  0 or -1. */
int render_stack_region(struct region *r, int cx, int cy, int cw, int ch,
                        float *band, size_t bstride, size_t bplane,
                        struct progress *pr);

/* The window a job renders: the whole raster when it has none. */
void render_window(const struct render_job *job, int *x0, int *y0, int *w,
                   int *h);

#endif
