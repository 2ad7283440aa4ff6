/* shade_lambert.c - gdaldem hillshade (Horn): c = max(0, n0 . l). */
#include <math.h>

#include "shade.h"

static double lambert_pixel(double zx, double zy, const struct shade_params *p)
{
	/* gdaldem's value 1 + 254 max(0, n0 . l), as the c whose Byte is
	 * gdaldem's (ties at half levels rounded as GDAL does). */
	return shade_gdaldem_c(1.0 + 254.0 * fmax(0.0, shade_n0_dot_l(zx, zy, p->l)));
}

const struct shade_method shade_lambert = {
	.name = "lambert",
	.summary = "Lambertian hillshade, max(0, n.l), as gdaldem hillshade",
	.pixel = lambert_pixel,
};
