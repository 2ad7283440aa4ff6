/* timing.c - per-stage time sums (timing.h). */
#include <time.h>
#ifdef _OPENMP
#include <omp.h>
#endif

#include "timing.h"

bool timing_on;
static double sums[TIMING_STAGES];

void timing_start(void)
{
	for (int i = 0; i < TIMING_STAGES; i++)
		sums[i] = 0;
	timing_on = true;
}

double timing_now(void)
{
	if (!timing_on)
		return 0;
	struct timespec ts;
	clock_gettime(CLOCK_MONOTONIC, &ts);
	return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

void timing_add(enum timing_stage stage, double since)
{
	if (!timing_on)
		return;
	/* Any thread adds (OpenMP's workers, the read-ahead thread). */
	timing_add_seconds(stage, timing_now() - since);
}

void timing_add_team(enum timing_stage stage, double since)
{
	if (!timing_on)
		return;
#ifdef _OPENMP
	timing_add_seconds(stage, (timing_now() - since) * omp_get_max_threads());
#else
	timing_add(stage, since);
#endif
}

void timing_add_seconds(enum timing_stage stage, double seconds)
{
	if (!timing_on)
		return;
#pragma omp atomic update
	sums[stage] += seconds;
}

double timing_sum(enum timing_stage stage)
{
	double s;
#pragma omp atomic read
	s = sums[stage];
	return s;
}

const char *timing_name(enum timing_stage stage)
{
	static const char *names[TIMING_STAGES] = { "read", "gradient",
		                                        "smoothing", "shading",
		                                        "write" };
	return names[stage];
}
