/* shade_svf.c - the sky-view factor (method.md 10): the share of the sky
 * seen from a cell, over --directions directions of the horizon within
 * --radius, as RVT computes it.  The render's horizon search gives it
 * (horizon.h); its tone is its stretch, 0.6375..1 by default. */
#include "shade.h"

const struct shade_method shade_svf = {
	.name = "svf",
	.summary = "sky-view factor, the share of the sky seen within the "
	           "radius (RVT)",
	.measure = SHADE_SVF,
};
