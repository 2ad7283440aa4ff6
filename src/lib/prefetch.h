/* prefetch.h - the read-ahead: the next tile's heights read while a tile
 * renders, after the tile before's write. */
#ifndef PREFETCH_H
#define PREFETCH_H

#include <pthread.h>
#include <stdbool.h>

#include "region.h"
#include "render.h"
#include "team.h"

/* A tile's write, behind the next tile's render: the block sink takes a
 * finished tile in at once (its band is then free for the next one), and
 * the flush, the write itself, is made with the next read and before it,
 * so that the input and the output are still used by one thread at a
 * time.  SET: a flush to make. */
struct tile_write {
	const struct render_job *job;
	void *data;
	int rc;
	bool set;
};

/* The heights of the next tile's region, read while a tile renders (the
 * tile before written first): on a thread
 * of their own, or with more than one thread as side work of the
 * render's own loops (team.h), in pieces.  These are the only reads of
 * the input then, so its GDAL handle is used by one thread at a time. */
struct prefetch {
	struct region r;       /* the next region: its grid, its own heights */
	struct tile_write w;   /* written before the read, when set */
	bool in_team;          /* as side work (else on a thread) */
	pthread_t thread;
	struct team_side side;
	bool running, posted;  /* started on the thread, or as side work */
	bool joined;           /* it finished, unclaimed */
	int rc;                /* of the read */
};

/* A tile's flush (the write itself): 0 or -1, also kept in T->rc. */
int prefetch_tile_write(struct tile_write *t);

/* Whether the reads run as side work of the render's team (more than one
 * thread), else on a thread of their own. */
bool prefetch_in_team_possible(void);

/* Start reading the region at (X0, Y0) into P, after P's write if it has
 * one. */
void prefetch_start(struct prefetch *p, int x0, int y0);

/* Region R's heights are used no more: its NEXT (when set) starts reading
 * into its buffer. */
void prefetch_heights_done(struct region *r);

/* P's write, if it has one, done (0 or -1); and whether P read the region
 * at (X0, Y0) (else, or on a read error, the caller reads). */
int prefetch_written(struct prefetch *p);
bool prefetch_wait(struct prefetch *p, int x0, int y0);

#endif
