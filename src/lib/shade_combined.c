/* shade_combined.c - gdaldem hillshade -combined: the angle of incidence
 * times the slope angle, c = 1 - (theta / 90 deg) (slope / 90 deg).
 *
 * Derivation, as gdaldem computes it.  Its Lambertian term
 *   d = (sin alt - (y cos az cos alt - x sin az cos alt)) / sqrt(1 + S)
 * with its Horn slopes x = -zx, y = zy (z factor included) is exactly
 * n0 . l = (l_z - zx l_x - zy l_y) / sqrt(1 + S), S = zx^2 + zy^2, and it
 * is not clamped: acos(d) is the angle theta in [0, pi] between the
 * normal and the light.  The slope angle is atan(sqrt S) in [0, pi/2).
 * gdaldem then takes
 *   t = 1 - acos(d) atan(sqrt S) / (pi^2 / 4)
 * (the product first, then times 1 / ((pi pi) / 4)), and writes 1 for
 * t <= 0, else 1 + 254 t, i.e. Byte 1 + round(254 c) with
 *   c = max(0, t).
 * t <= 1 always (both angles are >= 0); it goes below 0 where the light
 * hits a steep slope from behind (theta > 90 deg), hence the clamp.  A
 * flat pixel is white (c = 1) whatever the light.  d is clamped to
 * [-1, 1] before acos only against rounding (|n0 . l| <= 1 exactly).
 * Two transcendental calls per pixel (acos, atan), as in gdaldem.
 * gdaldem's value (1, or 1 + 254 t) goes through shade_gdaldem_c(), so
 * that the Byte is gdaldem's also where t is within float rounding of a
 * half level. */
#include <math.h>

#include "shade.h"

static double combined_pixel(double zx, double zy, const struct shade_params *p)
{
	double s = zx * zx + zy * zy;
	double d = shade_clamp(shade_n0_dot_l(zx, zy, p->l), -1.0, 1.0);
	double t = 1.0 - acos(d) * atan(sqrt(s)) * (1.0 / ((M_PI * M_PI) / 4));
	return shade_gdaldem_c(t <= 0.0 ? 1.0 : 1.0 + 254.0 * t);
}

const struct shade_method shade_combined = {
	.name = "combined",
	.summary = "1 - (acos(n.l) / 90 deg) (slope / 90 deg), as gdaldem "
	           "hillshade -combined",
	.pixel = combined_pixel,
};
