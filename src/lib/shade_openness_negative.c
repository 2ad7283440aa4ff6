/* shade_openness_negative.c - negative openness (method.md 10): the
 * openness of the terrain turned upside down (-h), as RVT computes it
 * (horizon.h); its tone is its stretch, 60..95 degrees inverted by
 * default (hollows dark). */
#include "shade.h"

const struct shade_method shade_openness_negative = {
	.name = "openness-negative",
	.summary = "negative openness, degrees: the openness of -h (RVT)",
	.measure = SHADE_OPENNESS_NEGATIVE,
};
