/* colormap2d.h - 2D colour maps (method.md section 7): a pair of shading
 * levels (c, c'), each in [0, 1], to an RGBA colour by bilinear lookup in
 * a W x H image: c runs along the columns (x), c' along the rows (y).
 * Column x stands for c = x / (W - 1) and row y for c' = y / (H - 1), so
 * the corner pixels' centres are at exactly 0 and 1 and row 0 is c' = 0;
 * a dimension of one pixel is constant. */
#ifndef COLORMAP2D_H
#define COLORMAP2D_H

#include <stdbool.h>

#define COLORMAP2D_MAX_SIDE 4096   /* largest width or height read */

struct colormap2d;

/* Built-ins, 2 x 2 images:
 * "duotone"  (0,0) black, (1,0) orange (1, 0.5, 0), (0,1) blue
 *            (0, 0.5, 1), (1,1) white; its diagonal c = c' = t is grey t;
 * "gray2d"   grey (c + c') / 2: black, 0.5, 0.5, white.
 * NULL with a message listing the names for an unknown NAME. */
struct colormap2d *colormap2d_builtin(const char *name);

/* Any raster GDAL reads (call GDALAllRegister() first): 1 band is grey,
 * 2 grey and alpha, 3 RGB, 4 RGBA; one band with an RGB or grey colour
 * table (a palette PNG, say) is expanded through it.  Values are scaled
 * to [0, 1] by the band's data type (an integer type by its largest
 * value: Byte /255, UInt16 /65535, Int16 /32767, ..., negatives clamp to
 * 0; real types as they are, clamped to [0, 1]).  Refused, with a message
 * naming PATH: complex types, other band counts, more than
 * COLORMAP2D_MAX_SIDE pixels along either side, and NaN or nodata
 * pixels. */
struct colormap2d *colormap2d_read(const char *path);

/* Whether M's colours are grey and opaque (one output channel holds
 * them): "gray2d" and single-band images without a colour table. */
bool colormap2d_is_gray(const struct colormap2d *m);

/* The colour at (C, C2), each clamped to [0, 1]: bilinear between the
 * four nearest pixel centres.  NaN in either gives (0, 0, 0, 0). */
void colormap2d_lookup(const struct colormap2d *m, double c, double c2,
                       float rgba[4]);

void colormap2d_free(struct colormap2d *m);

#endif
