/* shade.c - the table of shading methods and the light vector. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "output.h"
#include "shade.h"

const struct shade_method *const shade_methods[] = {
	&shade_exaggerated, &shade_toon, &shade_cosine, &shade_lambert,
	&shade_multidirectional, &shade_combined, &shade_igor, &shade_curvature,
	&shade_svf, &shade_openness, &shade_openness_negative, &shade_slope,
	&shade_texture, NULL,
};

const struct shade_method *shade_find(const char *name)
{
	for (int i = 0; shade_methods[i]; i++)
		if (strcmp(shade_methods[i]->name, name) == 0)
			return shade_methods[i];
	return NULL;
}

const char *shade_names(char *buf, size_t size)
{
	size_t n = 0;
	buf[0] = '\0';
	for (int i = 0; shade_methods[i] && n < size; i++)
		n += (size_t)snprintf(buf + n, size - n, "%s%s",
		                      i == 0 ? "" : shade_methods[i + 1] ? ", " : " or ",
		                      shade_methods[i]->name);
	return buf;
}

void shade_light(double az, double alt, double l[3])
{
	double a = az * M_PI / 180.0, e = alt * M_PI / 180.0;
	l[0] = sin(a) * cos(e);
	l[1] = cos(a) * cos(e);
	l[2] = sin(e);
}

double shade_gdaldem_c(double v)
{
	if (v != v)
		return v;
	float vf = (float)v;
	int b = shade_gdaldem_byte(vf);
	float c = (float)shade_clamp((v - 1.0) / 254.0, 0.0, 1.0);
	while (output_byte(c) < b && c < 1.0f)
		c = nextafterf(c, 2.0f);
	while (output_byte(c) > b && c > 0.0f)
		c = nextafterf(c, -1.0f);
	return c;
}
