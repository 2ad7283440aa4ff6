/* tune.h - exshade --tune: the tuning page (CLI side).
 *
 * The page is one self-contained HTML file (tune/ holds its HTML, script
 * and shaders, built into the binary): the normals n_0 .. n_b of a region
 * as exshade's own render computes them, at z = 1, quantised and deflated
 * into it, and a WebGL2 shader that shades them live (method.md section
 * 5); for -m texture, texture shading's t of the region and its tone.
 * The region is a window at full resolution, or the whole DEM averaged
 * down by area (gdalwarp -r average -ts) to fit --tune-size. */
#ifndef TUNE_H
#define TUNE_H

#include "dem.h"
#include "opt.h"
#include "render.h"
#include "spacing.h"

/* The page's limit on either side, in pixels (GPU memory, page size). */
#define TUNE_MAX_SIDE 4096

/* Whether the options make sense with --tune (and --tune-size only with
 * it): 0, or -1 with error_set() (a usage error). */
int tune_check(const struct options *o);

/* Without a window, a DEM larger than o->tune_size on its longer side is
 * replaced in *D by itself averaged down by area to fit it, exactly as
 * gdalwarp -r average -ts W H makes it (in memory); the page then shades
 * that raster.  0 or -1 (error_set()). */
int tune_average(const struct options *o, struct dem **d);

/* Render the normals of window WIN of D with main's JOB for the options
 * (its smoothing, scales and window) and write the page o->output:
 * beside it under a temporary name first, renamed onto it at the end,
 * removed on failure.  TEMP is told the temporary file's path (and NULL
 * once it is gone), for a signal handler.  0 or -1 (error_set()). */
int tune_write(const struct options *o, struct dem *d,
               const struct spacing *sp, const struct render_job *job,
               const int win[4], void (*temp)(const char *path));

#endif
