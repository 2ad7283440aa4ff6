/* shade_curvature.c - mean-curvature shading (the paper's Figure 13, as
 * Kindlmann et al. 2003 colour it): convex ground lighter, concave darker,
 * whatever the light.  c = 1/2 - 1/2 clamp(a H l, -1, 1), with H the mean
 * curvature and l = sqrt(dx dy) the cell size (normals.h), a the gain. */
#include <math.h>

#include "shade.h"

static double curvature_pixel(double hl, const struct shade_params *p)
{
	double v = p->a * hl;
	if (isnan(v))               /* overflowing slopes (inf / inf), or 0 inf */
		v = 0;
	return 0.5 - 0.5 * shade_clamp(v, -1.0, 1.0);
}

const struct shade_method shade_curvature = {
	.name = "curvature",
	.summary = "mean curvature, 1/2 - 1/2 clamp(a H sqrt(dx dy)): convex "
	           "lighter, concave darker (paper fig. 13)",
	.curved = curvature_pixel,
};
