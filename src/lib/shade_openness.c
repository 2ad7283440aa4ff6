/* shade_openness.c - positive openness (method.md 10): 90 degrees less
 * the mean elevation of the horizon over --directions directions within
 * --radius, as RVT computes it (horizon.h); its tone is its stretch,
 * 60..95 degrees by default. */
#include "shade.h"

const struct shade_method shade_openness = {
	.name = "openness",
	.summary = "positive openness, degrees: 90 less the mean horizon "
	           "elevation (RVT)",
	.measure = SHADE_OPENNESS,
};
