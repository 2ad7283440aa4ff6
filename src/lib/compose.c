/* compose.c - the render's planes into the output's bands.
 *
 * For each pixel: the shade colour S is c through the 1D map, or (c, c')
 * through the 2D map, or c itself as grey.  With a tint, T is the tint
 * map's colour at the pixel's height and the colour is blend(T, S) per
 * component.  Alpha is 0 at nodata and elsewhere the product of the maps'
 * alphas (1 for the built-ins).  At nodata every colour component is NaN:
 * the output writes the nodata colour (integer types) or its nodata value
 * (Float32, EXR) there. */
#include <math.h>
#include <string.h>

#include "compose.h"

bool compose_is_rgb(const struct compose *k)
{
	return k->tint || (k->map2d && !colormap2d_is_gray(k->map2d)) ||
	       (!k->map2d && k->map && !colormap_is_gray(k->map));
}

int compose_bands(const struct compose *k)
{
	return (compose_is_rgb(k) ? 3 : 1) + (k->alpha ? 1 : 0) + k->extra;
}

bool compose_is_identity(const struct compose *k)
{
	return !k->map && !k->map2d && !k->tint && !k->alpha &&
	       (k->extra == 0 || k->plane_extra == 1);
}

void compose_describe(const struct compose *k, const char *const *names,
                      struct output_band *bands)
{
	int n = 0;
	float nv[4] = { 0, 0, 0, 0 };
	/* The nodata colour of integer outputs: the tint's, else the map's. */
	if (k->tint)
		colormap_nodata(k->tint, nv);
	else if (k->map && !k->map2d)
		colormap_nodata(k->map, nv);
	if (compose_is_rgb(k)) {
		static const char *const rgb[3] = { "R", "G", "B" };
		static const GDALColorInterp ci[3] = { GCI_RedBand, GCI_GreenBand,
		                                       GCI_BlueBand };
		for (int i = 0; i < 3; i++)
			bands[n++] = (struct output_band){ OUTPUT_COLOUR, rgb[i], ci[i],
			                                   nv[i] };
	} else {
		bands[n++] = (struct output_band){ k->rvt_byte ? OUTPUT_SHADE_RVT
		                                               : OUTPUT_SHADE, "Y",
		                                   GCI_GrayIndex, 0 };
	}
	if (k->alpha)
		bands[n++] = (struct output_band){ OUTPUT_ALPHA, "A",
		                                   GCI_AlphaBand, 0 };
	for (int i = 0; i < k->extra; i++)
		bands[n++] = (struct output_band){ OUTPUT_RAW, names[i],
		                                   GCI_Undefined, 0 };
}

float compose_blend_value(enum compose_blend blend, float t, float s)
{
	if (blend == COMPOSE_MULTIPLY)
		return t * s;
	/* W3C compositing, soft-light, with the tint as backdrop. */
	if (s <= 0.5f)
		return t - (1 - 2 * s) * t * (1 - t);
	float d = t <= 0.25f ? ((16 * t - 12) * t + 4) * t : sqrtf(t);
	return t + (2 * s - 1) * (d - t);
}

/* The colour of one valid pixel into RGBA. */
static void pixel(const struct compose *k, float c, float c2, float z,
                  float rgba[4])
{
	if (k->map2d)
		colormap2d_lookup(k->map2d, c, c2, rgba);
	else if (k->map)
		colormap_lookup(k->map, c, rgba);
	else
		rgba[0] = rgba[1] = rgba[2] = c, rgba[3] = 1;
	if (k->tint) {
		float t[4];
		colormap_lookup(k->tint, z, t);
		for (int i = 0; i < 3; i++)
			rgba[i] = compose_blend_value(k->blend, t[i], rgba[i]);
		rgba[3] *= t[3];
	}
}

void compose_block(const struct compose *k, const float *in, size_t in_stride,
                   size_t in_plane, int w, int h, float *out)
{
	size_t plane = (size_t)w * (size_t)h;
	int rgb = compose_is_rgb(k), ncol = rgb ? 3 : 1;
	for (int y = 0; y < h; y++) {
		const float *c = in + (size_t)y * in_stride;
		const float *c2 = k->map2d ? c + k->plane_c2 * in_plane : NULL;
		const float *z = k->tint ? c + k->plane_z * in_plane : NULL;
		float *o = out + (size_t)y * w;
		for (int x = 0; x < w; x++) {
			float rgba[4];
			if (isnan(c[x])) {
				for (int i = 0; i < ncol; i++)
					o[i * plane + x] = NAN;
				if (k->alpha)
					o[ncol * plane + x] = 0;
				continue;
			}
			pixel(k, c[x], c2 ? c2[x] : 0, z ? z[x] : 0, rgba);
			for (int i = 0; i < ncol; i++)
				o[i * plane + x] = rgba[i];
			if (k->alpha)
				o[ncol * plane + x] = rgba[3];
		}
		int first = ncol + (k->alpha ? 1 : 0);
		for (int e = 0; e < k->extra; e++)
			memcpy(o + (first + e) * plane,
			       c + (k->plane_extra + e) * in_plane,
			       sizeof(float) * (size_t)w);
	}
}
