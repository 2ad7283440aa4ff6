/* aerial.h - aerial perspective (method.md section 12): contrast fades
 * with lower ground toward the tone of level ground, as in Imhof's
 * relief.  With u = (z - zmin) / (zmax - zmin) over the whole raster's
 * valid heights,
 *     c' = c_flat + (c - c_flat) ((1 - S) + S u),
 * so the highest ground keeps its full contrast and the lowest 1 - S of
 * it.  Pure. */
#ifndef AERIAL_H
#define AERIAL_H

/* Whether S is in 0..1 (else -1 with error_set()). */
int aerial_check(double s);

/* The tone C of a cell at height Z with the level-ground tone C_FLAT,
 * strength S, heights ZMIN..ZMAX.  ZMAX <= ZMIN (a flat raster) keeps the
 * full contrast; u is clamped into 0..1; NaN C or Z gives C. */
float aerial_tone(float c, float c_flat, float z, double zmin, double zmax,
                  float s);

/* aerial_tone() of N cells, C in place. */
void aerial_row(float *c, const float *z, int n, float c_flat, double zmin,
                double zmax, float s);

#endif
