/* texture_run.h - texture shading (texture.h, method.md section 9) as a
 * render: a job of render.h whose method is global, read through the
 * job's reader and delivered to its sinks like any other render, so that
 * every output, window, colour map, tint and alpha band works as for the
 * other methods.
 *
 * The passes:
 *   - the plan (texture_run_plan()): the exact global transform when the
 *     whole raster and its transform fit in the job's memory limit, else
 *     tiles (texture_plan());
 *   - the exact transform: the whole raster read into memory once (its
 *     range and holes taken there), filled, transformed, and the window's
 *     pixels delivered in blocks;
 *   - tiles: a scan of the whole raster for its range and holes (the
 *     operator needs zmin and zmax of the whole raster, so that a window
 *     equals those pixels of the whole render), the low pass (the whole
 *     raster's low frequencies, with the coarse levels of the fill when
 *     it has holes), then every tile of the raster's tiling that meets
 *     the window, each delivered as it is made.
 * The plan depends on the raster's size, its holes and the job's limit
 * and output only, never on the number of threads, and the transforms
 * give the same floats on any number: the output is the same for any.
 *
 * Plane 0 is t (job->texture.tone 0) or c; the heights follow as
 * render_planes() says (for a tint).  Holes are NaN. */
#ifndef TEXTURE_RUN_H
#define TEXTURE_RUN_H

#include <gdal.h>

#include "render.h"
#include "texture.h"

/* The thread count the plans budget for: each thread's buffers are
 * small (about 16 rows of the transform), and a fixed count keeps the
 * plan, hence the pixels, independent of the threads. */
#define TEXTURE_RUN_THREADS 8

struct texture_run_plan {
	int tiled;                  /* 0: the exact global transform */
	struct texture_tiling t;    /* the tiles, when TILED */
	int holes;                  /* planned for holes */
	double bytes;               /* the most the render holds, about */
	double limit;               /* the limit it was planned in */
};

/* The plan of JOB (a global method) for a raster with HOLES (or that may
 * have them): always one, at the smallest tiles when nothing fits (then
 * BYTES is above LIMIT).  0, or -1 with error_set(). */
int texture_run_plan(const struct render_job *job, int holes,
                     struct texture_run_plan *p);

/* As render_run() for a job whose method is global.  0, or -1 (with
 * error_set()). */
int texture_run(const struct render_job *job, render_sink sink, void *data,
                GDALProgressFunc progress, void *progress_data);

/* The row gains of a conformal raster whose rows are spaced DX[0 .. H-1]
 * on the ground (the Mercator rule of method.md section 1), filtered with
 * the one spacing DX_MID: (DX_MID / DX[r])^ALPHA, the ratio of the local
 * scale to the filter's raised to the operator's order (t scales as
 * length^-alpha; Brown's texture -mercator).  NULL when every row has
 * DX_MID (nothing to correct) or out of memory (with error_set(); *FAILED
 * then set). */
float *texture_run_row_gains(const double *dx, int h, double dx_mid,
                             double alpha, int *failed);

#endif
