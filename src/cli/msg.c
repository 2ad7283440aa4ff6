/* msg.c - messages on stderr: "exshade: ..." lines and progress. */
#include <stdarg.h>
#include <stdio.h>

#include <cpl_error.h>

#include "msg.h"
#include "timing.h"
#ifdef _OPENMP
#include <omp.h>
#endif

static bool quiet;

static void vmsg(const char *kind, const char *fmt, va_list ap)
{
	fputs("exshade: ", stderr);
	if (kind)
		fputs(kind, stderr);
	vfprintf(stderr, fmt, ap);
	fputc('\n', stderr);
}

void msg_error(const char *fmt, ...)
{
	va_list ap;
	va_start(ap, fmt);
	vmsg(NULL, fmt, ap);
	va_end(ap);
}

void msg_warning(const char *fmt, ...)
{
	va_list ap;
	va_start(ap, fmt);
	vmsg("warning: ", fmt, ap);
	va_end(ap);
}

static void gdal_handler(CPLErr level, CPLErrorNum num, const char *text)
{
	(void)num;
	if (level == CE_Warning)
		msg_warning("GDAL: %s", text);
	/* CE_Failure and CE_Fatal: CPLGetLastErrorMsg() keeps the text and the
	 * core function that sees the failure reports it, once, in context. */
}

void msg_steep_fallback(const char *input, double slope, const char *smooth,
                        int *ticks)
{
	if (*ticks >= 0 && *ticks < 40)
		fputc('\n', stderr);
	*ticks = -1;
	msg_warning("%s: slopes up to %.3g (a spike, or a nodata value not "
	            "declared as such?), near which --smooth %s would differ "
	            "from the reference by several levels: rendering with "
	            "--smooth exact", input, slope, smooth);
}

void msg_init(void)
{
	CPLSetErrorHandler(gdal_handler);
}

void msg_times(double wall)
{
	int threads = 1;
#ifdef _OPENMP
	threads = omp_get_max_threads();
#endif
	double sum = 0;
	for (int i = 0; i < TIMING_STAGES; i++)
		sum += timing_sum(i);
	fputs("exshade: times (thread-seconds):", stderr);
	for (int i = 0; i < TIMING_STAGES; i++)
		fprintf(stderr, " %s %.3f (%.1f %%)%s", timing_name(i), timing_sum(i),
		        sum > 0 ? 100 * timing_sum(i) / sum : 0.0,
		        i + 1 < TIMING_STAGES ? "," : ";");
	/* The rest: set-up, idle threads while one writes, and what overlaps
	 * (the read-ahead) taken off. */
	fprintf(stderr, " %.3f s wall on %d threads, %.3f thread-seconds "
	        "not in a stage\n", wall, threads, wall * threads - sum);
}

void msg_set_quiet(bool q)
{
	quiet = q;
}

int msg_progress(double done, const char *text, void *data)
{
	(void)text;
	int *last = data;     /* last tick drawn, -1 before the first */
	if (quiet)
		return 1;
	int tick = (int)(done * 40.0);
	tick = tick < 0 ? 0 : tick > 40 ? 40 : tick;
	while (*last < tick) {
		++*last;
		if (*last % 4 == 0)
			fprintf(stderr, "%d", *last / 4 * 10);
		else
			fputc('.', stderr);
		if (*last == 40)
			fputs(" - done.\n", stderr);
	}
	fflush(stderr);
	return 1;
}
