/* ref_texture.h - an independent, plain double-precision restatement of
 * method.md section 9 (texture shading), for comparing exshade against.
 * It shares no code with src/: the DCTs are the sums of their
 * definitions (O(N^2) per row and column, for the small grids of the
 * tests), the weights written again from the formulas. */
#ifndef REF_TEXTURE_H
#define REF_TEXTURE_H

/* t of the W x H grid Z (row-major, no NaN) into T, for detail ALPHA,
 * spacing DX, DY metres, and the raster's range ZMIN .. ZMAX:
 *
 *   zn = z (2 / (zmax - zmin))^(1 - alpha) 2^(-alpha)
 *   Z  = DCT-II of zn along both axes
 *   T  = Z (2 pi)^alpha (Sx + Sy)^(alpha / 2), T[0,0] = 0
 *   t  = the inverse DCT of T (alpha = 0 gives zn minus its mean).
 * 0, or -1 when out of memory. */
int ref_texture(const double *z, int w, int h, double alpha, double dx,
                double dy, double zmin, double zmax, double *t);

/* The same with the values rounded to float where Brown's texture
 * stores them (the heights times the scale, the rows' DCT-II, the
 * columns' DCT-II, the weighted coefficients, the columns' DCT-III, t),
 * zmax - zmin taken in float, each DCT computed in double between: his
 * float rounding, which is what "Brown's t" holds. */
int ref_texture_stored(const double *z, int w, int h, double alpha,
                       double dx, double dy, double zmin, double zmax,
                       double *t);

/* c = 1/2 + 1/2 tanh(t 2^(E/2 - 1)). */
double ref_texture_tone(double t, double enhance);

/* Byte output of a tone: 1 + round(254 c) (method.md section 6). */
int ref_texture_byte(double c);

#endif
