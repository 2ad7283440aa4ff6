/* fuzz_render - libFuzzer target for the shading core: the input's first
 * 16 bytes choose a small raster's size, the method, the smoothing and the
 * parameters (gain, scales, sigma, power, light, z factor, a second
 * light, the heights and layer planes); the rest are
 * its heights as raw floats (NaN, Inf and huge values included).  Every
 * plane must be NaN exactly where the height is not finite; shading in
 * [0, 1], the heights as given and the layers finite everywhere else;
 * anything else aborts. */
#include <math.h>
#include <stdio.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "exshade.h"
#include "plan.h"
#include "render.h"
#include "stretch.h"

struct check {
	const float *z;
	int w, lights, heights, planes;
};

/* Shaded planes in [0, 1], the heights plane the input, the layers
 * finite: all NaN exactly at holes. */
static int sink(void *data, int y, const float *c, size_t plane)
{
	const struct check *k = data;
	for (int p = 0; p < k->planes; p++) {
		const float *v = c + p * plane;
		for (int x = 0; x < k->w; x++) {
			float z = k->z[(size_t)y * k->w + x];
			int hole = !isfinite(z), ok;
			if (p < k->lights)
				ok = hole ? isnan(v[x]) : v[x] >= 0 && v[x] <= 1;
			else if (p == k->lights && k->heights)
				ok = hole ? isnan(v[x]) : v[x] == z;
			else
				ok = hole ? isnan(v[x]) : isfinite(v[x]);
			if (!ok) {
				fprintf(stderr, "cell %d,%d plane %d: height %g, value %g\n",
				        x, y, p, z, v[x]);
				abort();
			}
		}
	}
	return 0;
}

int LLVMFuzzerTestOneInput(const uint8_t *d, size_t size)
{
	if (size < 16)
		return 0;
	int w = 1 + d[0] % 24, h = 1 + d[1] % 24;
	int nm = 0;
	while (shade_methods[nm])
		nm++;
	const struct shade_method *m = shade_methods[d[2] % nm];
	if (m->global)
		return 0;   /* texture shading: texture_run's, not render_run's */
	int nsm = 0;
	while (smooth_methods[nsm])
		nsm++;
	const struct smooth_method *sm = smooth_methods[d[3] % nsm];
	double a = d[4] == 255 ? 1e6 : d[4] / 4.0;
	int b = 1 + d[5] % XS_MAX_SCALES;
	double sigma1 = 0.25 + d[6] / 16.0, power = (d[7] - 128) / 12.8;
	double az = d[8] * 360.0 / 256, alt = d[9] * 90.0 / 255;
	double zf = d[10] ? d[10] / 16.0 : 1e-3, contrast = d[11] / 64.0;
	double mem = (d[12] & 1) ? 16.0 * 1024 : 0; /* tiny: many tiles */
	int lights = (d[12] & 2) ? 2 : 1, heights = !!(d[12] & 4),
	    layers = !!(d[12] & 8);
	double az2 = d[13] * 360.0 / 256;
	/* the horizon search: radius 1..12, 1..32 directions, noise 0..3 */
	struct horizon_params hz = { 1 + d[14] % 12, 1 + d[15] % 32,
	                             (d[14] >> 6) & 3 };
	d += 16;
	size -= 16;
	size_t n = (size_t)w * h;
	float *z = calloc(n, sizeof(float));
	double *dx = malloc(sizeof(double) * h), *dy = malloc(sizeof(double) * h);
	if (!z || !dx || !dy)
		goto done;
	for (size_t i = 0; i < n && (i + 1) * 4 <= size; i++)
		memcpy(&z[i], d + 4 * i, 4);
	for (int r = 0; r < h; r++) {
		dx[r] = 1.0 + r % 3;
		dy[r] = 2.0;
	}
	/* The renderer's input contract: NaN is the one "no value". */
	float *zin = malloc(n * sizeof(float));
	if (!zin)
		goto done;
	for (size_t i = 0; i < n; i++)
		zin[i] = isfinite(z[i]) ? z[i] : NAN;
	struct render_job job = {
		.w = w, .h = h, .dx = dx, .dy = dy, .zfactor = zf, .method = m,
		.smooth = sm, .sigma1 = sigma1, .z = zin,
		.mem_limit = mem, .lights = lights, .heights = heights,
		.layers = layers,
	};
	if (shade_analytic(m)) {
		/* as the command line makes them: one light (no 2D map), no
		 * terms of eq. 5 */
		job.lights = lights = 1;
		job.layers = false;
		job.horizon = hz;
		job.ref = fmin(dx[h / 2], dy[h / 2]);
		job.slope.zfactor = zf;
		stretch_default(m->name, &job.stretch);
	}
	shade_light(az, alt, job.shade.l);
	job.shade.a = a;
	job.shade.eps = 1e-3;
	job.shade.b = b;
	plan_weights(b, sigma1, power, contrast, job.shade.k);
	job.shade2 = job.shade;
	shade_light(az2, alt, job.shade2.l);
	struct check k = { z, w, lights, heights, render_planes(&job) };
	if (render_run(&job, sink, &k, NULL, NULL) < 0)
		abort();            /* in memory, nothing may fail */
	free(zin);
done:
	free(z);
	free(dx);
	free(dy);
	return 0;
}
