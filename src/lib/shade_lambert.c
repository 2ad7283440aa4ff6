/* shade_lambert.c - gdaldem hillshade (Horn): c = max(0, n0 . l). */
#include <math.h>
#include <stdint.h>

#include "output.h"
#include "shade.h"

static double lambert_pixel(double zx, double zy, const struct shade_params *p)
{
	/* gdaldem's value 1 + 254 max(0, n0 . l), as the c whose Byte is
	 * gdaldem's (ties at half levels rounded as GDAL does). */
	return shade_gdaldem_c(1.0 + 254.0 * fmax(0.0, shade_n0_dot_l(zx, zy, p->l)));
}

#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
#define HOT __attribute__((target_clones("avx512f", "avx2", "default")))
#else
#define HOT
#endif

/* Whether C encodes to another Byte than gdaldem's for V (as the float
 * VF); NaN (nodata, Byte 0) always does. */
static inline int lambert_misses(float vf, float c)
{
	return output_byte(c) != shade_gdaldem_byte(vf);
}

/* lambert_pixel for a row, in blocks: the first loop is shade_gdaldem_c's
 * first guess, branch-free so that it vectorises, with the same double
 * operations in the same order (so the same floats); the second finds
 * whether a cell's guess encodes to another Byte than gdaldem's (V within
 * about 1e-5 of a half level, a few a row), and the third makes those
 * again by lambert_pixel itself.  Three loops of one type each, so that
 * each vectorises without spilling.  fmax(0, d) is d > 0 ? d : 0 here:
 * both give 0 for NaN (a slope of inf) and 1 + 254 * 0 either way for
 * -0.  So V >= 1 and T = (V - 1) / 254 >= +0: shade_gdaldem_c's clamp
 * of T below 0 never applies, and its clamp above 1 and the nodata
 * select are taken in double, before the one conversion (converting
 * the double NaN gives the float NAN's bits). */
HOT static void lambert_row(const double *zx, const double *zy, int w,
                            const struct shade_params *p, float *out)
{
	const double l0 = p->l[0], l1 = p->l[1], l2 = p->l[2];
	enum { BLOCK = 256 };
	float vf[BLOCK];
	for (int x0 = 0; x0 < w; x0 += BLOCK) {
		int n = w - x0 < BLOCK ? w - x0 : BLOCK;
		const double *ax = zx + x0, *ay = zy + x0;
		float *o = out + x0;
		for (int x = 0; x < n; x++) {
			double gx = ax[x], gy = ay[x];
			double d = (l2 - gx * l0 - gy * l1) / sqrt(1.0 + gx * gx + gy * gy);
			double v = 1.0 + 254.0 * (d > 0.0 ? d : 0.0);
			vf[x] = (float)v;
			double t = (v - 1.0) / 254.0;
			double c = t > 1.0 ? 1.0 : t;
			o[x] = (float)(gx != gx ? NAN : c);
		}
		int any = 0;    /* a nodata cell is never made again */
		for (int x = 0; x < n; x++)
			any |= lambert_misses(vf[x], o[x]) & (o[x] == o[x]);
		for (int x = 0; any && x < n; x++)
			if (lambert_misses(vf[x], o[x]) && o[x] == o[x])
				o[x] = (float)lambert_pixel(ax[x], ay[x], p);
	}
}

const struct shade_method shade_lambert = {
	.name = "lambert",
	.summary = "Lambertian hillshade, max(0, n.l), as gdaldem hillshade",
	.pixel = lambert_pixel,
	.pixel_row = lambert_row,
};
