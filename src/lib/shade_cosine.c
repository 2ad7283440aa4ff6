/* shade_cosine.c - unclamped cosine with ambient (paper eq. 1). */
#include <math.h>

#include "shade.h"

static double cosine_pixel(double zx, double zy, const struct shade_params *p)
{
	/* n0 . l is in [-1, 1] but may round just outside it (a normal
	 * opposite the light): keep c in [0, 1]. */
	return shade_clamp(0.5 + 0.5 * shade_n0_dot_l(zx, zy, p->l), 0.0, 1.0);
}

const struct shade_method shade_cosine = {
	.name = "cosine",
	.summary = "unclamped cosine, 1/2 + 1/2 n.l (paper eq. 1)",
	.pixel = cosine_pixel,
};
