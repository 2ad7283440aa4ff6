/* msg.h - the one module that writes to stderr (CLI side). */
#ifndef MSG_H
#define MSG_H

#include <stdbool.h>

enum exit_status {
	EXIT_OK = 0,      /* the output was written (or --explain, --help) */
	EXIT_ERROR = 1,   /* the run failed: input, output, memory */
	EXIT_USAGE = 2,   /* bad command line */
};

/* Route GDAL's messages through here: warnings are printed, failures are
 * left for the core to report once, in context. */
void msg_init(void);
void msg_set_quiet(bool quiet);
void msg_error(const char *fmt, ...) __attribute__((format(printf, 1, 2)));
void msg_warning(const char *fmt, ...) __attribute__((format(printf, 1, 2)));
/* The warning that a render with SMOOTH stopped at a slope of SLOPE and
 * is made again with exact; ends a progress line TICKS left open and
 * sets *TICKS to -1 (progress starts again). */
void msg_steep_fallback(const char *input, double slope, const char *smooth,
                        int *ticks);
/* GDAL-style "0...10...20..." progress on stderr; a GDALProgressFunc. */
/* The stage sums of timing.h, as one line, for a run of WALL seconds. */
void msg_times(double wall);
int msg_progress(double done, const char *text, void *data);

#endif
