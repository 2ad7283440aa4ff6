/* shade_texture.c - texture shading (Leland Brown's, method.md section 9)
 * in the table of methods: a global operator, with no kernel of its own
 * here; texture_run.c renders it (texture.h has the formula). */
#include <math.h>

#include "shade.h"

const struct shade_method shade_texture = {
	.name = "texture",
	.summary = "Leland Brown's texture shading: the fractional Laplacian "
	           "of order --detail of the heights, c = 1/2 + 1/2 tanh(t "
	           "2^(E/2 - 1)); no light",
	.global = true,
};
