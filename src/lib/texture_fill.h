/* texture_fill.h - the holes of a raster filled smoothly, for texture
 * shading (method.md section 9: the filter needs a value everywhere).
 *
 * The fill is a pyramid solution of the biharmonic equation on the hole
 * cells, the valid cells held fixed (a thin-plate surface: it continues
 * the slopes around a hole, so the rim has neither a cliff nor a kink):
 *
 *   level 0 is the raster; a cell of level l+1 is the mean of the valid
 *   ones of its 2 x 2 cells of level l (a hole where all four are), up to
 *   the first level without a hole;
 *   from there down, a hole cell of level l starts from the bilinear
 *   interpolation of level l+1 (cell centres: weights 3/4, 1/4), then
 *   TEXTURE_FILL_SWEEPS sweeps of over-relaxed Gauss-Seidel on
 *   Laplacian^2 f = 0 update the hole cells of level l:
 *
 *     f <- f - omega (20 f - 8 (N + S + E + W) + 2 (NE + NW + SE + SW)
 *                     + (NN + SS + EE + WW)) / 20,      omega = 3/2,
 *
 *   the raster mirrored about its outer edges.  A sweep takes the cells
 *   in five colours, (row + 2 column) mod 5 in the raster's own cell
 *   indices, so that no cell of a colour is in the 13-cell stencil of
 *   another: the cells of one colour are independent, the sweep is the
 *   same on any number of threads and in any region that holds the
 *   cells.
 *
 * The work is bounded (a fixed number of sweeps per level, about
 * 4/3 * 8 * 13 reads per hole pixel), and a pixel's fill depends on the
 * valid pixels near it at the fine levels and on the whole raster only
 * through the coarse levels.  That is what lets a raster too large for
 * memory be filled region by region: the levels from TEXTURE_FILL_LEVEL
 * up are made once for the whole raster from its rows read in strips
 * (texture_fill_coarse_new), and a region then makes its finer levels
 * from its own pixels; its fill equals the whole raster's except for
 * holes that reach its edges (a region's edge is mirrored where the
 * raster has more pixels), so a region is read with a margin. */
#ifndef TEXTURE_FILL_H
#define TEXTURE_FILL_H

#include <stddef.h>

#define TEXTURE_FILL_SWEEPS 8
#define TEXTURE_FILL_LEVEL 4     /* cells of 16 x 16 pixels */

/* Fills the W x H rectangle at (X0, Y0) of the raster with heights, NaN
 * for nodata (the rectangle lies inside the raster), rows STRIDE floats
 * apart.  0 or -1 (with error_set()).  (The same as render.h's
 * render_reader.) */
typedef int (*texture_reader)(void *data, int x0, int y0, int w, int h,
                              float *z, size_t stride);

/* The fill of a whole raster at TEXTURE_FILL_LEVEL and above. */
struct texture_fill_coarse;

/* Fills the NaN cells of the W x H raster Z (rows STRIDE floats apart) in
 * place.  HOLE, when not NULL, receives W * H bytes (row-major, rows W
 * apart): 1 where Z was NaN, else 0.  A raster without a valid pixel is
 * filled with 0.  0, or -1 with error_set(). */
int texture_fill(float *z, int w, int h, size_t stride,
                 unsigned char *hole);

/* The coarse levels of the fill of the W x H raster read through READ in
 * strips of rows (2^TEXTURE_FILL_LEVEL rows at a time).  *HOLES (when
 * not NULL) is set to whether the raster has any NaN.  NULL with
 * error_set(). */
struct texture_fill_coarse *texture_fill_coarse_new(int w, int h,
                                                    texture_reader read,
                                                    void *data, int *holes);
void texture_fill_coarse_free(struct texture_fill_coarse *c);
/* Bytes held by a coarse fill of a W x H raster. */
size_t texture_fill_coarse_bytes(int w, int h);

/* Fills the NaN cells of the W x H region at (X0, Y0) of the raster of C,
 * held in Z (rows STRIDE apart), in place; HOLE as for texture_fill().
 * X0 and Y0 are multiples of 2^TEXTURE_FILL_LEVEL.  0, or -1 with
 * error_set(). */
int texture_fill_region(const struct texture_fill_coarse *c, float *z,
                        size_t stride, int x0, int y0, int w, int h,
                        unsigned char *hole);

/* Bytes texture_fill() or texture_fill_region() allocates for a W x H
 * grid with holes (the pyramid and the masks), at most. */
size_t texture_fill_bytes(int w, int h);

#endif
