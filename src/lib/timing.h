/* timing.h - where a render's time goes: monotonic-clock sums per stage.
 *
 * Off unless timing_start() is called (exshade does when EXSHADE_TIMES is
 * set in the environment); then each stage's intervals, taken per tile or
 * per row block on whichever thread runs them, are added up, so a stage
 * run on two threads counts its time on both (thread-seconds).  When off,
 * timing_now() is one load and a branch and timing_add() does nothing. */
#ifndef EXSHADE_TIMING_H
#define EXSHADE_TIMING_H

#include <stdbool.h>

enum timing_stage {
	TIMING_READ,       /* heights from the input (read-ahead thread too) */
	TIMING_GRADIENT,   /* Horn's slopes into the finest field */
	TIMING_SMOOTH,     /* the scales' blurs, levels and upsampling */
	TIMING_SHADE,      /* the terms of the shading and their finish */
	TIMING_WRITE,      /* composing, encoding and writing the output */
	TIMING_STAGES
};

extern bool timing_on;

/* Start counting (all sums to 0). */
void timing_start(void);
/* The monotonic clock in seconds, or 0 when timing is off. */
double timing_now(void);
/* Add the time since SINCE (from timing_now()) to STAGE. */
void timing_add(enum timing_stage stage, double since);
/* The same for work on the calling thread that runs a parallel region
 * inside: the interval times the threads of the team (they are all busy
 * with STAGE, or waiting for its end). */
void timing_add_team(enum timing_stage stage, double since);
/* Add SECONDS to STAGE. */
void timing_add_seconds(enum timing_stage stage, double seconds);
/* Thread-seconds counted in STAGE so far. */
double timing_sum(enum timing_stage stage);
/* The stage's name: read, gradient, smoothing, shading, write. */
const char *timing_name(enum timing_stage stage);

#endif
