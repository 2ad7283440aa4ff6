/* shade_toon.c - single-scale soft toon (paper eq. 2). */
#include <math.h>

#include "shade.h"

static double toon_pixel(double zx, double zy, const struct shade_params *p)
{
	return 0.5 + 0.5 * shade_clamp(p->a * shade_n0_dot_l(zx, zy, p->l),
	                               -1.0, 1.0);
}

const struct shade_method shade_toon = {
	.name = "toon",
	.summary = "soft toon, 1/2 + 1/2 clamp(a n.l) (paper eq. 2)",
	.pixel = toon_pixel,
};
