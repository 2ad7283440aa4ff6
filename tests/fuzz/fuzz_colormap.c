/* fuzz_colormap - libFuzzer target for the gdaldem colour-file parser: the
 * input is a colour file, parsed without a range and with one.  A parse
 * either fails with a message naming the file, or gives a map whose every
 * lookup (NaN, infinities, huge values included) is finite and in [0, 1].
 * The two parses agree unless the file has a percentage, and a file with
 * one never parses without a range.  Any crash, leak, undefined behaviour
 * or broken rule is a finding. */
#include <float.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "colormap.h"
#include "exshade.h"

static const double probes[] = {
	-1, 0, 0.5, 1, 2, 1e308, -1e308, 1e-300, -DBL_MIN, 50, 700, 3500,
	-100, 255, 0.25, 0.75,
};
#define NPROBES (sizeof probes / sizeof *probes)

static void check_failed(void)
{
	const char *e = error_message();
	if (strncmp(e, "fuzz.txt", 8) != 0 && strcmp(e, "out of memory") != 0) {
		fprintf(stderr, "message without the file name: %s\n", e);
		abort();
	}
}

static void check_colour(const float c[4], double v)
{
	for (int k = 0; k < 4; k++)
		if (!(isfinite(c[k]) && c[k] >= 0 && c[k] <= 1)) {
			fprintf(stderr, "lookup %g: component %d is %g\n", v, k,
			        (double)c[k]);
			abort();
		}
}

/* Look M up everywhere; store the colours in OUT (NPROBES + 3 of them). */
static void probe(const struct colormap *m, float out[][4])
{
	int i = 0;
	colormap_lookup(m, NAN, out[i]);
	check_colour(out[i++], NAN);
	colormap_lookup(m, INFINITY, out[i]);
	check_colour(out[i++], INFINITY);
	colormap_lookup(m, -INFINITY, out[i]);
	check_colour(out[i++], -INFINITY);
	for (size_t k = 0; k < NPROBES; k++, i++) {
		colormap_lookup(m, probes[k], out[i]);
		check_colour(out[i], probes[k]);
	}
	float nd[4];
	colormap_nodata(m, nd);
	check_colour(nd, NAN);
	if (memcmp(nd, out[0], sizeof nd) != 0) {
		fprintf(stderr, "lookup of NaN is not the nodata colour\n");
		abort();
	}
	if (colormap_is_gray(m)) {
		fprintf(stderr, "a file map claims to be grey\n");
		abort();
	}
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
	const char *text = (const char *)data;
	float a[NPROBES + 3][4], b[NPROBES + 3][4];
	bool pct = colormap_has_percent(text, size);

	struct colormap *m1 = colormap_parse(text, size, "fuzz.txt", false, 0, 0);
	if (m1)
		probe(m1, a);
	else
		check_failed();
	if (pct && m1) {
		fprintf(stderr, "a file with a percentage parsed without a range\n");
		abort();
	}

	struct colormap *m2 = colormap_parse(text, size, "fuzz.txt", true, -100,
	                                     5000);
	if (m2)
		probe(m2, b);
	else
		check_failed();
	if (!pct && (!m1 != !m2 || (m1 && memcmp(a, b, sizeof a) != 0))) {
		fprintf(stderr, "without a percentage, the range changed the map\n");
		abort();
	}
	colormap_free(m1);
	colormap_free(m2);
	return 0;
}
