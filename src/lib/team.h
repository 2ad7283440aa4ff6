/* team.h - side work for a render's parallel loops.
 *
 * A job of pieces that must run one at a time, in order (the write of
 * the tile before and the reads of the next tile's heights: GDAL takes
 * a dataset on one thread at a time), posted by the thread that leads
 * the team; the loops' threads take its pieces between their own
 * iterations (team_side_step()), so that the work runs on the team's
 * cores instead of on a thread beside them, which would take a core from
 * the team while it runs and leave its threads waiting on each other.
 * One job at a time. */
#ifndef EXSHADE_TEAM_H
#define EXSHADE_TEAM_H

#include <stdatomic.h>

#include "timing.h"

struct team_side {
	int (*piece)(void *arg, int k);  /* piece K of N: 0, or -1 on error */
	void *arg;
	int n;
	atomic_int next;                 /* the next piece to run */
	atomic_int busy;                 /* a thread runs a piece */
	atomic_int failed;               /* a piece returned -1 */
};

/* Post S (its pieces set, not yet run), from outside the team's loops. */
void team_side_post(struct team_side *s, int (*piece)(void *arg, int k),
                    void *arg, int n);
/* From an iteration of a team's loop whose team time counts as STAGE
 * (or TIMING_STAGES for a loop whose iterations time themselves): run
 * the posted job's next piece, unless none is left or another thread runs
 * one.  The piece counts its own time; it is taken out of STAGE. */
void team_side_step(enum timing_stage stage);
/* From outside the team's loops: run the pieces no loop took, and end
 * the job.  -1 when a piece failed (its message is on the thread that
 * ran it), else 0; 0 also when no job is posted. */
int team_side_finish(void);

#endif
