/* team.c - side work for a render's parallel loops (team.h). */
#include <stddef.h>

#include "team.h"

static struct team_side *_Atomic posted;

void team_side_post(struct team_side *s, int (*piece)(void *arg, int k),
                    void *arg, int n)
{
	s->piece = piece;
	s->arg = arg;
	s->n = n;
	atomic_store(&s->next, 0);
	atomic_store(&s->busy, 0);
	atomic_store(&s->failed, 0);
	atomic_store_explicit(&posted, s, memory_order_release);
}

/* Piece K of S on this thread, S's pieces held by it. */
static void run_piece(struct team_side *s, int k)
{
	if (s->piece(s->arg, k) < 0)
		atomic_store(&s->failed, 1);
	atomic_store_explicit(&s->next, k + 1, memory_order_release);
}

void team_side_step(enum timing_stage stage)
{
	struct team_side *s = atomic_load_explicit(&posted, memory_order_acquire);
	if (!s || atomic_load_explicit(&s->next, memory_order_relaxed) >= s->n)
		return;
	int idle = 0;
	if (!atomic_compare_exchange_strong_explicit(&s->busy, &idle, 1,
	                                             memory_order_acquire,
	                                             memory_order_relaxed))
		return;
	int k = atomic_load_explicit(&s->next, memory_order_relaxed);
	if (k < s->n) {
		double t0 = timing_now();
		run_piece(s, k);
		/* the piece counts its own time (as a read or a write), which
		 * is then not the loop's */
		if (stage < TIMING_STAGES)
			timing_add_seconds(stage, -(timing_now() - t0));
	}
	atomic_store_explicit(&s->busy, 0, memory_order_release);
}

int team_side_finish(void)
{
	struct team_side *s = atomic_load_explicit(&posted, memory_order_acquire);
	if (!s)
		return 0;
	for (int k = atomic_load(&s->next); k < s->n; k++)
		run_piece(s, k);
	atomic_store_explicit(&posted, NULL, memory_order_release);
	return atomic_load(&s->failed) ? -1 : 0;
}
