/* aerial.c - aerial perspective (method.md section 12). */
#include <math.h>

#include "aerial.h"
#include "exshade.h"

int aerial_check(double s)
{
	if (!(s >= 0 && s <= 1)) {
		error_set("the aerial perspective strength must be in 0..1, not %g", s);
		return -1;
	}
	return 0;
}

float aerial_tone(float c, float c_flat, float z, double zmin, double zmax,
                  float s)
{
	if (isnan(c) || isnan(z) || !(zmax > zmin))
		return c;
	float u = (float)((z - zmin) / (zmax - zmin));
	u = u < 0 ? 0 : u > 1 ? 1 : u;
	return c_flat + (c - c_flat) * ((1 - s) + s * u);
}

void aerial_row(float *c, const float *z, int n, float c_flat, double zmin,
                double zmax, float s)
{
	for (int i = 0; i < n; i++)
		c[i] = aerial_tone(c[i], c_flat, z[i], zmin, zmax, s);
}
