/* prefetch.c - the read-ahead.  These are the only reads of the input
 * while a tile renders, so its GDAL handle is used by one thread at a
 * time; a tile's flush runs first, with them. */
#include <pthread.h>
#ifdef _OPENMP
#include <omp.h>
#endif
#include <stdbool.h>

#include "prefetch.h"
#include "timing.h"

/* Padded rows of the heights a piece of side work reads. */
#define READ_PIECE 256

int prefetch_tile_write(struct tile_write *t)
{
	double t0 = timing_now();
	t->rc = t->job->block_flush(t->data);
	timing_add(TIMING_WRITE, t0);
	return t->rc;
}

/* P's work in pieces: the write, when P has one, then its read in
 * pieces of READ_PIECE padded rows. */
static int prefetch_pieces(const struct prefetch *p)
{
	return (p->w.set ? 1 : 0) + (p->r.g.h + 2 + READ_PIECE - 1) / READ_PIECE;
}

/* Piece K of prefetch_pieces(): 0, or -1 when a read failed (a write
 * error is the write's own, seen by prefetch_written()). */
static int prefetch_piece(void *arg, int k)
{
	struct prefetch *p = arg;
	if (p->w.set && k-- == 0) {
		prefetch_tile_write(&p->w);
		return 0;
	}
	int from = k * READ_PIECE, all = p->r.g.h + 2;
	return region_read_rows(&p->r, from,
	                        from + READ_PIECE < all ? from + READ_PIECE : all);
}

/* The same work on a thread of its own, the read in one piece: in
 * prefetch_pieces() -m lambert on 8192^2 on one thread took 1-5 % longer
 * (medians of two sets of 8 and 10 alternated runs). */
static void *prefetch_main(void *arg)
{
	struct prefetch *p = arg;
	if (p->w.set)
		prefetch_tile_write(&p->w);
	p->rc = region_read(&p->r);
	return NULL;
}

/* Start reading the region at (X0, Y0) into P, after P's write if it
 * has one. */
void prefetch_start(struct prefetch *p, int x0, int y0)
{
	p->r.g.x0 = x0;
	p->r.g.y0 = y0;
	p->w.rc = 1;
	if (p->in_team) {
		p->posted = true;
		team_side_post(&p->side, prefetch_piece, p, prefetch_pieces(p));
		return;
	}
	p->running = pthread_create(&p->thread, NULL, prefetch_main, p) == 0;
}

/* Whether the render's team has more than one thread, so that side work
 * can run between its loops' iterations while the others go on. */
bool prefetch_in_team_possible(void)
{
#ifdef _OPENMP
	return omp_get_max_threads() > 1;
#else
	return false;
#endif
}

void prefetch_heights_done(struct region *r)
{
	if (r->next) {
		r->next->r.hz = r->hz;
		prefetch_start(r->next, r->next_x0, r->next_y0);
	}
}

/* Let P's read finish (if one runs): before anything else uses GDAL,
 * since a read that fills the block cache may write out another
 * dataset's blocks (the output's) on its thread. */
static void prefetch_join(struct prefetch *p)
{
	if (p->posted) {           /* the pieces no loop took, here */
		p->rc = team_side_finish();
		p->posted = false;
		p->joined = true;
		return;
	}
	if (!p->running)
		return;
	pthread_join(p->thread, NULL);
	p->running = false;
	p->joined = true;
}

/* P's write, if it has one, done: made here when its thread did not make
 * it or it failed there (the message is then this thread's). */
int prefetch_written(struct prefetch *p)
{
	prefetch_join(p);
	if (!p->w.set)
		return 0;
	int rc = p->w.rc == 0 ? 0 : prefetch_tile_write(&p->w);
	p->w.set = false;
	return rc;
}

/* Wait for P; whether it read the region at (X0, Y0) (else, or on a read
 * error, which has its message on that thread, the caller reads). */
bool prefetch_wait(struct prefetch *p, int x0, int y0)
{
	prefetch_join(p);
	if (!p->joined)
		return false;
	p->joined = false;
	return p->rc == 0 && p->r.g.x0 == x0 && p->r.g.y0 == y0;
}

