/* job.h - the render job a command line asks for (CLI side), shared by
 * the raster render (main.c) and the web tile pyramid (pyramid.c): the
 * smoothing's ground, the job's shading parameters, the attention and the
 * composer of its planes. */
#ifndef JOB_H
#define JOB_H

#include <stdbool.h>

#include "colours.h"
#include "compose.h"
#include "dem.h"
#include "grid.h"
#include "opt.h"
#include "render.h"
#include "spacing.h"

/* The steepest |slope| real terrain has, with margin: beyond it, a
 * spike or an undeclared nodata value (see msg_steep_fallback()). */
#define JOB_STEEPEST_TERRAIN 100.0

/* The smoothing's ground (method.md 3b) of a W x H raster of spacing SP:
 * the widths round on the ground, and sigma1 in pixels of its reference
 * spacing (--sigma in ground units divided by it).  0, or -1 with
 * error_set() when sigma1 is out of range. */
int job_ground(const struct options *o, int w, int h, const struct spacing *sp,
               struct ground *gr, double *sigma1);

/* The job of the options over a W x H raster of spacing SP, window WIN
 * (x y w h), the default b from the raster's ground size.  The caller
 * sets what it reads (read, read_data, holes) and where it goes. */
void job_make(const struct options *o, int w, int h, const struct spacing *sp,
              const struct ground *gr, double sigma1, const int win[4],
              struct render_job *job);

/* Attention (--focus): the focus in pixels of a raster of geotransform
 * GT, W x H, and how distances are measured (attention.h). */
void job_attention(const struct options *o, const double gt[6], int w, int h,
                   const struct spacing *sp, struct attention *a);

/* The composer of the job's planes (compose.h) for the maps in C, with
 * an alpha band when ALPHA. */
void job_compose(const struct options *o, const struct render_job *job,
                 const struct colours *c, bool alpha, struct compose *k);

/* A buffer of floats for composed blocks, grown as needed. */
struct job_scratch {
	float *v;
	size_t cap;
};

/* The W x H block of the render's planes (plane P at C + P * PLANE, rows
 * STRIDE apart) composed by K into S: its bands W * H floats apart, rows
 * W apart; NULL (error_set()) when out of memory.  free(s->v) at the
 * end. */
const float *job_composed(const struct compose *k, struct job_scratch *s,
                          const float *c, size_t stride, size_t plane, int w,
                          int h);

#endif
