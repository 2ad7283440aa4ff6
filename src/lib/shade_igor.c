/* shade_igor.c - gdaldem hillshade -igor: Igor's hillshading, darker
 * with slope and with facing away from the light; the light's altitude
 * is not used.
 *
 * gdaldem computes, per pixel,
 *   slopeStrength  = atan(|g|) (180 / pi) / 90            in [0, 1)
 *   aspect         = atan2(dy, -dx) of the raw Horn sums (dx toward
 *                    east, dy toward south): the direction the slope
 *                    faces, (-zx, -zy) in exshade's slopes
 *   aspectDiff     = the angle, in [0, pi], between that direction and
 *                    3 pi / 2 - az, the direction the light travels
 *                    (fmod both into [0, 2 pi), |difference|, folded)
 *   aspectStrength = 1 - aspectDiff / pi                   in [0, 1]
 *   shadowness s   = 1 - slopeStrength aspectStrength      in (0, 1]
 * and writes 255 s (not 1 + 254 s as its other hillshades do).
 *
 * Here the direction the light travels is (-l_x, -l_y), l_x = sin az
 * cos alt and l_y = cos az cos alt, so the angle between it and (-zx,
 * -zy) is, without the azimuth itself and without fmod,
 *   aspectDiff = atan2(|zx l_y - zy l_x|, zx l_x + zy l_y)
 * (cross and dot product): two transcendental calls per pixel (atan,
 * atan2), as gdaldem's.  gdaldem's aspect uses the raw height
 * differences, ignoring the pixel size; on square pixels that is the
 * same direction.  Under gdaldem's own spacing rule (-s, -xscale and
 * -yscale, or no CRS) on pixels that are not square, p->aspect_x = dx /
 * dy turns (zx, zy) into the direction of the raw differences, as
 * gdaldem's; with a CRS exshade keeps the slopes' own direction.
 *
 * Encoding: exshade writes Byte 1 + round(254 c), so gdaldem's 255 s is
 * matched by the affine map
 *   c = (255 s - 1) / 254,
 * clamped to [0, 1], through shade_gdaldem_c() (which also makes the Byte
 * gdaldem's where 255 s is within float rounding of a half level).  A
 * flat pixel (s = 1) is white, c = 1.  Only where 255 s < 1/2 (slopes
 * over 89.8 degrees facing away from the light) gdaldem writes 0, its
 * nodata value; exshade writes 1 there. */
#include <math.h>

#include "shade.h"

static double igor_pixel(double zx, double zy, const struct shade_params *p)
{
	double lx = p->l[0], ly = p->l[1];
	double slope = atan(sqrt(zx * zx + zy * zy)) * (180.0 / M_PI) / 90;
	double ax = p->aspect_x > 0 ? zx * p->aspect_x : zx;
	double diff = atan2(fabs(ax * ly - zy * lx), ax * lx + zy * ly);
	double s = 1.0 - slope * (1 - diff / M_PI);
	return shade_gdaldem_c(255.0 * s);
}

const struct shade_method shade_igor = {
	.name = "igor",
	.summary = "1 - (slope / 90 deg) (1 - aspect off the light / 180 deg), "
	           "as gdaldem hillshade -igor",
	.pixel = igor_pixel,
};
