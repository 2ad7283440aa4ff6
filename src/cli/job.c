/* job.c - the render job of the command line's options. */
#include <stdlib.h>
#include <string.h>

#include "exshade.h"
#include "job.h"
#include "plan.h"

int job_ground(const struct options *o, int w, int h, const struct spacing *sp,
               struct ground *gr, double *sigma1)
{
	ground_init(gr, w, h, sp->fx, sp->fy);
	*sigma1 = o->sigma_unit > 0 ? o->sigma * o->sigma_unit / sp->ref
	                            : o->sigma;
	if (!(*sigma1 > 0 && *sigma1 <= 1e6)) {
		error_set("--sigma %g%s is %g pixels of %g m: out of range "
		          "(greater than 0, at most 1e6 pixels)", o->sigma,
		          o->sigma_suffix, *sigma1, sp->ref);
		return -1;
	}
	return 0;
}

void job_make(const struct options *o, int w, int h, const struct spacing *sp,
              const struct ground *gr, double sigma1, const int win[4],
              struct render_job *job)
{
	memset(job, 0, sizeof *job);
	job->w = w;
	job->h = h;
	job->dx = sp->dx;
	job->dy = sp->dy;
	job->zfactor = o->zfactor * sp->zunit;   /* heights in metres */
	job->zt = o->zt;
	job->method = shade_find(o->method);
	job->smooth = smooth_find(o->smooth);
	job->sigma1 = sigma1;
	job->ground = ground_square(gr) ? NULL : gr;
	job->wx0 = win[0];
	job->wy0 = win[1];
	job->ww = win[2];
	job->wh = win[3];
	/* GDAL's block cache (its largest share, opt_copy_cache) and the
	 * process itself (libraries, about 64 MiB) come out of the same
	 * budget. */
	job->mem_limit = o->mem_limit - opt_copy_cache(o->mem_limit) -
	                 64.0 * 1024 * 1024;
	if (job->mem_limit < o->mem_limit / 2) /* small limits: tiles first */
		job->mem_limit = o->mem_limit / 2;
	struct shade_params *p = &job->shade;
	shade_light(o->azimuth, o->altitude, p->l);
	p->a = o->exaggeration;
	p->eps = 1e-3;
	if (sp->kind == SPACING_SCALE || sp->kind == SPACING_NONE)
		p->aspect_x = sp->dx[0] / sp->dy[0];   /* gdaldem's -igor aspect */
	/* The default b from the raster's ground size, in reference pixels
	 * (exactly W and H where the centre row's pixels are square). */
	int rc = h / 2;
	p->b = o->scales ? o->scales
	                 : plan_default_scales(w * (sp->dx[rc] / sp->ref),
	                                       h * (sp->dy[rc] / sp->ref),
	                                       sigma1);
	plan_weights(p->b, sigma1, o->power, o->contrast, p->k);
	job->lights = o->colormap2d ? 2 : 1;
	job->shade2 = job->shade;
	shade_light(o->azimuth2, o->altitude, job->shade2.l);
	job->heights = o->tint != NULL;
	job->layers = o->layers && job->method->multiscale;
	job->principal = o->principal;
}

void job_attention(const struct options *o, const double gt[6], int w, int h,
                   const struct spacing *sp, struct attention *a)
{
	memset(a, 0, sizeof *a);
	a->fx = (o->focus[0] - gt[0]) / gt[1];
	a->fy = (o->focus[1] - gt[3]) / gt[5];
	a->geographic = sp->kind == SPACING_GEOGRAPHIC;
	memcpy(a->gt, gt, sizeof a->gt);
	a->sphere = sp->a * (1.0 - sp->f / 3.0);
	a->dx = sp->dx[0];
	a->dy = sp->dy[0];
	double side = w < h ? w * sp->dx[h / 2] : h * sp->dy[h / 2];
	a->radius = o->focus_radius > 0 ? o->focus_radius : side / 4;
}

void job_compose(const struct options *o, const struct render_job *job,
                 const struct colours *c, bool alpha, struct compose *k)
{
	memset(k, 0, sizeof *k);
	k->map = c->map;
	k->map2d = c->map2d;
	k->tint = c->tint;
	k->blend = (enum compose_blend)o->blend;
	k->alpha = alpha;
	int n = job->lights == 2 ? 2 : 1;
	k->plane_c2 = 1;
	k->plane_z = job->heights ? n++ : -1;
	k->plane_extra = n;
	k->extra = render_planes(job) - n;
	k->rvt_byte = o->preset && strcmp(o->preset, "vat") == 0;
}

const float *job_composed(const struct compose *k, struct job_scratch *s,
                          const float *c, size_t stride, size_t plane, int w,
                          int h)
{
	size_t n = (size_t)w * (size_t)h * (size_t)compose_bands(k);
	if (n > s->cap) {
		free(s->v);
		s->cap = 0;
		if (!(s->v = malloc(n * sizeof(float)))) {
			error_set("out of memory");
			return NULL;
		}
		s->cap = n;
	}
	compose_block(k, c, stride, plane, w, h, s->v);
	return s->v;
}
