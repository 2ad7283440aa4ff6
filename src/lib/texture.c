/* texture.c - texture shading of a grid in memory: the exact global
 * transform (method.md section 9; the formula is in texture.h). */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "exshade.h"
#include "texture.h"
#include "texture_transform.h"

double texture_spline(double nu)
{
	double c = cos(M_PI * nu), h = 0.5 * c + 0.5;
	return h * h * ((c + 2) / (2 * c * c + 1));
}

/* S(k) = w(nu) (nu / d)^2 + w(1 - nu) ((1 - nu) / d)^2, nu = k / 2n:
 * the spline-weighted squared frequency in cycles per metre and its
 * image across the Nyquist frequency (Brown's separablex). */
double texture_axis(int k, int n, double d)
{
	double nu = k / (2.0 * n), mu = 1 - nu;
	double f = nu / d, g = mu / d;
	return texture_spline(nu) * f * f + texture_spline(mu) * g * g;
}

double texture_gain(const struct texture_params *p)
{
	float span = (float)p->zmax - (float)p->zmin;
	double range = fabs(p->zscale) * span;
	if (!(range > 0) || !isfinite(range))
		return 0;
	return p->zscale * pow(2 / range, 1 - p->alpha) * pow(2, -p->alpha);
}

/* 1/2 + 1/2 tanh(x) = 1 / (1 + e^(-2x)): one expf, a third of tanhf's
 * time, and the same float to within an ulp or two. */
static inline float tone(float t, float k2)
{
	return 1.0f / (1.0f + expf(-k2 * t));
}

float texture_tone(float t, double enhance)
{
	return tone(t, (float)pow(2, enhance / 2));
}

/* The last pass of texture_render(): row I of t, to t or c, NaN at the
 * holes. */
struct finish {
	float *z;
	size_t stride;
	int w;
	const unsigned char *hole;   /* or NULL */
	int tone;
	float k2;                    /* 2^(E/2) = twice the tanh's factor */
	double gain;
	const float *row_gain;       /* or NULL */
};

/* The first pass of texture_render(): row I of zn, rounded to float. */
static void source_row(void *arg, int i, float *zn)
{
	const struct finish *f = arg;
	const float *z = f->z + (size_t)i * f->stride;
	for (int j = 0; j < f->w; j++)
		zn[j] = (float)(z[j] * f->gain);
}

static void finish_row(void *arg, int i, const float *t)
{
	const struct finish *f = arg;
	float *out = f->z + (size_t)i * f->stride;
	if (f->row_gain) {
		float g = f->row_gain[i];
		for (int j = 0; j < f->w; j++)
			out[j] = f->tone ? tone(t[j] * g, f->k2) : t[j] * g;
	} else if (f->tone) {
		for (int j = 0; j < f->w; j++)
			out[j] = tone(t[j], f->k2);
	} else {
		memcpy(out, t, (size_t)f->w * sizeof *out);
	}
	if (f->hole) {
		const unsigned char *hole = f->hole + (size_t)i * f->w;
		for (int j = 0; j < f->w; j++)
			if (hole[j])
				out[j] = NAN;
	}
}

int texture_render(float *z, int w, int h, size_t stride,
                   const struct texture_params *p)
{
	struct texture_operator op = { 0 };
	unsigned char *hole = NULL;
	int rc = -1, holes = 0, valid = 0;
	if (w <= 0 || h <= 0)
		return 0;
#pragma omp parallel for schedule(static) reduction(|:holes, valid)
	for (int i = 0; i < h; i++)
		for (int j = 0; j < w; j++) {
			int nan = isnan(z[(size_t)i * stride + j]);
			holes |= nan;
			valid |= !nan;
		}
	if (!valid)
		return 0;               /* all nodata: nothing to shade */
	if (holes) {
		hole = malloc((size_t)w * h);
		if (!hole) {
			error_set("out of memory for the holes' mask (%d x %d)", w, h);
			return -1;
		}
		if (texture_fill(z, w, h, stride, hole) < 0)
			goto cleanup;
	}
	if (texture_operator_init(&op, w, h, p->alpha, p->dx, p->dy) < 0)
		goto cleanup;
	struct finish f = { z, stride, w, hole, p->tone,
	                    (float)pow(2, p->enhance / 2), texture_gain(p),
	                    p->row_gain };
	rc = texture_transform(z, stride, &op, source_row, 0, h, finish_row, &f);
cleanup:
	texture_operator_free(&op);
	free(hole);
	return rc;
}

size_t texture_render_bytes(int w, int h, int holes, int threads)
{
	size_t b = texture_transform_bytes(w, h, threads);
	if (holes)
		b += texture_fill_bytes(w, h);
	return b;
}
