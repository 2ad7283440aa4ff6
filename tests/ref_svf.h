/* ref_svf.h - an independent, plain double-precision restatement of
 * method.md section 10 (sky-view factor, openness, negative openness),
 * for comparing the library's horizon search against.  It shares no code
 * with src/. */
#ifndef REF_SVF_H
#define REF_SVF_H

enum ref_svf_quantity {
	REF_SVF,                 /* 0..1 */
	REF_OPENNESS,            /* degrees */
	REF_OPENNESS_NEGATIVE,   /* degrees: openness of -h */
};

/* The quantity Q of every cell of a W x H raster of heights Z (row-major,
 * row 0 north, NaN = nodata) into OUT (W x H, NaN at nodata).  Spacing:
 * DX[r], DY[r] metres per row r, or both NULL for square pixels of size
 * REF; REF is the reference spacing (the finer direction of the centre
 * row) in which RADIUS counts.  N directions, noise removal NOISE 0..3.
 * Returns 0, or -1 on a parameter out of range. */
int ref_svf(const double *z, int w, int h, const double *dx, const double *dy,
            double ref, double radius, int n, int noise,
            enum ref_svf_quantity q, double *out);

/* The same for the cells of the WW x WH window at (X0, Y0) only, into
 * OUT (WW x WH), the raster around it read as context. */
int ref_svf_window(const double *z, int w, int h, const double *dx,
                   const double *dy, double ref, double radius, int n,
                   int noise, enum ref_svf_quantity q, int x0, int y0, int ww,
                   int wh, double *out);

/* numpy's reflect: index I of an axis of N cells mirrored about the edge
 * cells without repeating them, repeatedly (period 2 (N - 1)). */
int ref_svf_reflect(int i, int n);

#endif
