/* shade_multidirectional.c - gdaldem hillshade -multidirectional: four
 * lights at azimuths 225, 270, 315 and 360 degrees, weighted by aspect
 * (Mark 1992, USGS Open-File Report 92-422).
 *
 * Derivation, in exshade's slopes (zx toward east, zy toward north, z
 * factor included).  gdaldem's Horn slopes are x = -zx and y = zy (up to
 * the z factor, which it applies to the light terms and to the
 * denominator), and its aspect is the angle of (x, y).  With the aspect
 * A, Mark's weights are
 *   W225 = sin^2(A - 225) = 1/2 (1 - 2 sin A cos A)
 *   W270 = sin^2(A - 270) = cos^2 A
 *   W315 = sin^2(A - 315) = 1/2 (1 + 2 sin A cos A)
 *   W360 = sin^2(A - 360) = sin^2 A,
 * which sum to 2, and the shade is 1/2 sum_i W_i max(0, n0 . l_i).
 * With cos A = x / |g|, sin A = y / |g| and S = |g|^2 = zx^2 + zy^2, the
 * weights times S are
 *   w225 = S/2 - x y = S/2 + zx zy,  w270 = zx^2,
 *   w315 = S - w225,                 w360 = zy^2,
 * and each light l_i = (sin az_i cos alt, cos az_i cos alt, sin alt)
 * gives n0 . l_i = (sin alt - zx l_i,x - zy l_i,y) / sqrt(1 + S), with
 * r = cos alt / sqrt 2:
 *   225: sin alt + (zx + zy) r      270: sin alt + zx cos alt
 *   315: sin alt + (zx - zy) r      360: sin alt - zy cos alt.
 * So, as gdaldem computes it (numerators clamped at 0 first, the
 * weighted sum divided by S, then by sqrt(1 + S); gdaldem's values carry
 * a factor 127 and its Byte is 1 + that, i.e. 1 + 254 c):
 *   c = (sum_i w_i max(0, num_i)) / S / 2 / sqrt(1 + S),
 * and on a flat pixel (S = 0, where the weights are undefined)
 *   c = sin alt.
 * The light's azimuth is not used (gdaldem ignores -az here); the
 * altitude comes from the light vector: sin alt = l_z and
 * cos alt = |(l_x, l_y)|.  No trigonometry per pixel, like gdaldem's.
 * Each n0 . l_i is at most 1 and the weights are >= 0 and average 1,
 * so c is in [0, 1].  gdaldem's value 1 + 254 c goes through
 * shade_gdaldem_c(), so that the Byte is gdaldem's also where c is
 * within float rounding of a half level. */
#include <math.h>

#include "shade.h"

static double multidirectional_pixel(double zx, double zy,
                                     const struct shade_params *p)
{
	double sa = p->l[2];
	double ca = sqrt(p->l[0] * p->l[0] + p->l[1] * p->l[1]);
	double xx = zx * zx, yy = zy * zy, s = xx + yy;
	if (s == 0.0)
		return shade_gdaldem_c(1.0 + 254.0 * sa);
	double r = M_SQRT1_2 * ca;
	double v225 = fmax(0.0, sa + (zx + zy) * r);
	double v270 = fmax(0.0, sa + zx * ca);
	double v315 = fmax(0.0, sa + (zx - zy) * r);
	double v360 = fmax(0.0, sa - zy * ca);
	double w225 = 0.5 * s + zx * zy;
	double w315 = s - w225;
	double sum = w225 * v225 + xx * v270 + w315 * v315 + yy * v360;
	return shade_gdaldem_c(1.0 + 127.0 * (sum / s) / sqrt(1.0 + s));
}

const struct shade_method shade_multidirectional = {
	.name = "multidirectional",
	.summary = "four lights, 225 to 360 deg, weighted by aspect (Mark 1992), "
	           "as gdaldem hillshade -multidirectional",
	.pixel = multidirectional_pixel,
};
