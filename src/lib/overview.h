/* overview.h - rendering at a coarser resolution than the DEM (-outsize,
 * -tr): the full-resolution rows of a render, averaged down by area into
 * the output grid as they arrive, so that only two output rows are kept.
 *
 * Output pixel (i, j) of an OUT_W x OUT_H grid over an IN_W x IN_H window
 * covers [i sx, (i+1) sx) x [j sy, (j+1) sy) in window pixels, sx = IN_W /
 * OUT_W >= 1, sy likewise; each window pixel counts with the area it
 * shares with it.  NaN (nodata) pixels do not count; an output pixel with
 * no valid pixel is NaN.  Pure: no I/O. */
#ifndef OVERVIEW_H
#define OVERVIEW_H

#include <stddef.h>

struct overview;

/* Receives output row Y, band K at ROW + K * PLANE; 0 or -1. */
typedef int (*overview_emit)(void *data, int y, const float *row,
                             size_t plane);

struct overview *overview_new(int in_w, int in_h, int out_w, int out_h,
                              int bands);
/* Window row Y (rows in order from 0), band K at C + K * PLANE. */
int overview_row(struct overview *v, int y, const float *c, size_t plane,
                 overview_emit emit, void *data);
void overview_free(struct overview *v);

#endif
