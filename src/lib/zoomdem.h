/* zoomdem.h - DEM(z): a DEM averaged onto the Web Mercator grid of a zoom
 * (method.md section 13).
 *
 * Each pixel of grid(z) is the area average of the DEM's pixels it covers,
 * as GDAL's warper computes it for `gdalwarp -t_srs EPSG:3857 -r average
 * -et 0` (GWKAverageOrMode) from a source padded with nodata all round:
 *
 *   - the pixel's north-west and south-east corners are transformed
 *     exactly (OCTTransform, EPSG:3857 to the DEM's CRS) and taken to the
 *     DEM's pixel coordinates (sx, sy) = ((X - x0) / pw, (Y - y0) / ph);
 *     the window is the box they span, [sx0, sx1] x [sy0, sy1] (the two
 *     swapped where the transform reverses an axis);
 *   - on each axis its cells are k0 = floor(s0 + 1e-10) ..
 *     k1 = ceil(s1 - 1e-10) - 1 (k1 = k0 when the box is thinner than the
 *     1e-10); the first cell weighs 1 - (s0 - k0), the last
 *     1 - (k1 + 1 - s1), the others 1, and a window of one cell 1;
 *   - a cell weighs the product of its two axes' weights; cells outside
 *     the DEM, nodata, NaN and infinite cells are left out; the pixel is
 *     sum(w v) / sum(w) over the rest, in double, the cells taken row by
 *     row from the north, west to east in each row, then rounded to float;
 *     NaN when no cell is left, when a corner does not transform, and
 *     outside the world (columns and rows outside [0, T 2^z)).
 *
 * A pixel depends only on its own corners, which depend only on (z, i,
 * j): any window of the grid gives the same bits for the pixels it shares
 * with any other, whatever the blocks, their order or the process.
 *
 * The corners are transformed in batches fixed on the global grid (64
 * corners of one corner row): where the CRSs have several candidate
 * operations, GDAL picks one per batch by the batch's mean point.
 *
 * Memory: the DEM is read through GDAL in strips of its rows, at most
 * MEM bytes of floats at a time (one row at least), under each block of at
 * most ZOOMDEM_BLOCK x ZOOMDEM_BLOCK pixels of the window asked for, plus
 * 64 bytes per pixel of such a block. */
#ifndef ZOOMDEM_H
#define ZOOMDEM_H

#include <stddef.h>
#include <stdint.h>

#include <gdal.h>

#define ZOOMDEM_BLOCK 256
#define ZOOMDEM_MEM_DEFAULT ((size_t)16 << 20)

struct zoomdem;

/* DEM(z) of band BAND (1-based) of DS for tiles of TILE_SIZE pixels, the
 * source strips at most MEM bytes (0: ZOOMDEM_MEM_DEFAULT), the corners'
 * transforms and the sums on THREADS threads (OpenMP, each with its own
 * OGRCoordinateTransformation; 1 or less: the calling thread only; called
 * from inside a parallel region, OpenMP's default of one active level runs
 * it on that thread alone; the bits are the same whatever THREADS).  DS
 * stays the caller's and must outlive the result; it is read
 * (GDALRasterIO) by zoomdem_read, on the thread that calls it.  NULL with
 * a message when the band is missing or complex, the geotransform
 * rotated, there is no CRS or no transformation from EPSG:3857 to it. */
struct zoomdem *zoomdem_new(GDALDatasetH ds, int band, int tile_size,
                            size_t mem, int threads);
void zoomdem_free(struct zoomdem *zd);

/* Pixels [X0, X0 + W) x [Y0, Y0 + H) of DEM(Z), global indices of grid(Z)
 * (any: outside the world they are NaN), into OUT, rows STRIDE floats
 * apart.  -1 with a message on a read error or out of memory.  Not for two
 * threads at once on one ZD. */
int zoomdem_read(struct zoomdem *zd, int z, int64_t x0, int64_t y0, int w,
                 int h, float *out, size_t stride);

/* Keep up to BYTES of computed blocks (ZOOMDEM_BLOCK^2 floats each, the
 * blocks of the global grid: [k B, (k + 1) B) on each axis) and reuse
 * them, those of other zooms, then those furthest up, then furthest left
 * given up first: windows that overlap and come down and to the right
 * (a render's tiles and their halos) are then computed once where the
 * cache holds what one band of windows shares with the next.  Reads go through whole
 * blocks of the grid, which a window at DEM(z)'s whole tiles never
 * wastes; the pixels are the same bits with or without.  0 (the default)
 * keeps none; -1 with a message when out of memory. */
int zoomdem_set_cache(struct zoomdem *zd, size_t bytes);

#endif
