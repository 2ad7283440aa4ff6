/* Unit tests of team.c: side work taken by a team's loop iterations, one
 * piece at a time and in order, the rest by team_side_finish(). */
#include <stdatomic.h>
#include <stdbool.h>
#include <string.h>

#include "team.h"
#include "unit.h"

enum { N = 40 };

/* What the pieces saw: the order they ran in and how many ran at once. */
struct log {
	int order[N], ran;
	atomic_int inside, most;
	int fail_at;                /* the piece that fails, or -1 */
};

static int piece(void *arg, int k)
{
	struct log *g = arg;
	int now = atomic_fetch_add(&g->inside, 1) + 1;
	int m = atomic_load(&g->most);
	while (now > m && !atomic_compare_exchange_weak(&g->most, &m, now))
		;
	volatile double x = 0;      /* a little work, so that threads meet */
	for (int i = 0; i < 20000; i++)
		x += i;
	g->order[g->ran++] = k;
	atomic_fetch_sub(&g->inside, 1);
	return k == g->fail_at ? -1 : 0;
}

/* A job of N pieces logged in G (piece FAIL_AT fails), posted as S. */
static void start(struct team_side *s, struct log *g, int fail_at)
{
	memset(g->order, -1, sizeof g->order);
	g->ran = 0;
	atomic_store(&g->inside, 0);
	atomic_store(&g->most, 0);
	g->fail_at = fail_at;
	team_side_post(s, piece, g, N);
}

/* Every piece once, in order, never two at once. */
static void check_log(const struct log *g)
{
	CHECK_INT(g->ran, N);
	for (int k = 0; k < N; k++)
		CHECK(g->order[k] == k, "piece %d ran as number %d", g->order[k], k);
	CHECK(atomic_load(&g->most) == 1, "%d pieces ran at once",
	      atomic_load(&g->most));
}

static void case_loop_takes(void)
{
	CASE_BEGIN();
	struct team_side s;
	struct log g;
	start(&s, &g, -1);
	/* more iterations than pieces: the loop takes them all */
#pragma omp parallel for schedule(dynamic, 1) num_threads(2)
	for (int i = 0; i < 4 * N; i++) {
		team_side_step(TIMING_SMOOTH);
		volatile double x = 0;
		for (int j = 0; j < 50000; j++)
			x += j;
	}
	/* how many the loop took depends on the scheduler (a thread that is
	 * preempted while it runs a piece holds the others off): some */
	int taken = g.ran;
	CHECK_INT(team_side_finish(), 0);
	check_log(&g);
	CHECK(taken >= 1, "the loop took %d of %d pieces", taken, N);
	/* nothing posted any more: steps do nothing, finish is 0 */
	team_side_step(TIMING_SMOOTH);
	CHECK_INT(team_side_finish(), 0);
	CHECK_INT(g.ran, N);
	CASE_END("side work: a team's loop takes pieces, in order, one at a time");
}

/* One thread: each step runs exactly the next piece. */
static void case_steps(void)
{
	CASE_BEGIN();
	struct team_side s;
	struct log g;
	start(&s, &g, -1);
	for (int i = 0; i < N; i++) {
		team_side_step(TIMING_SMOOTH);
		CHECK(g.ran == i + 1, "step %d: %d pieces ran", i, g.ran);
	}
	team_side_step(TIMING_SMOOTH);     /* none left: nothing */
	check_log(&g);
	CHECK_INT(team_side_finish(), 0);
	check_log(&g);
	CASE_END("side work: each step runs the next piece, one thread");
}

static void case_finish_rest(void)
{
	CASE_BEGIN();
	struct team_side s;
	struct log g;
	start(&s, &g, -1);
	/* a short loop takes some; finish runs the rest */
#pragma omp parallel for schedule(dynamic, 1) num_threads(2)
	for (int i = 0; i < 5; i++)
		team_side_step(TIMING_SHADE);
	CHECK(g.ran <= 5, "5 steps ran %d pieces", g.ran);
	CHECK_INT(team_side_finish(), 0);
	check_log(&g);
	CASE_END("side work: team_side_finish runs the pieces no loop took");
}

static void case_failure(void)
{
	CASE_BEGIN();
	struct team_side s;
	struct log g;
	start(&s, &g, 17);
#pragma omp parallel for schedule(dynamic, 1) num_threads(3)
	for (int i = 0; i < 2 * N; i++)
		team_side_step(TIMING_SMOOTH);
	CHECK_INT(team_side_finish(), -1);
	check_log(&g);
	/* the next job starts clean */
	start(&s, &g, -1);
	CHECK_INT(team_side_finish(), 0);
	check_log(&g);
	CASE_END("side work: a failed piece fails the job, not the next one");
}

int main(void)
{
	case_steps();
	case_loop_takes();
	case_finish_rest();
	case_failure();
	return unit_exit();
}
