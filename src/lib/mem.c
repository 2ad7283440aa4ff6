/* mem.c - large buffers: huge pages, and a pool of released ones. */
#include <pthread.h>
#include <stdlib.h>
#include <string.h>
#include <sys/mman.h>

#include "exshade.h"
#include "mem.h"

#define HUGE_PAGE ((size_t)2 << 20)
#define POOLED (1 << 20)       /* buffers of at least this size are pooled */
#define POOL 64

/* Each buffer is preceded by a header giving its size. */
struct head {
	size_t size;
	size_t pad[7];             /* keep the data 64-byte aligned */
};

static struct {
	pthread_mutex_t lock;
	struct head *free[POOL];
	int n;
} pool = { PTHREAD_MUTEX_INITIALIZER, { 0 }, 0 };

/* The smallest pooled buffer of at least SIZE bytes and at most twice
 * that, or NULL. */
static struct head *pool_take(size_t size)
{
	int best = -1;
	pthread_mutex_lock(&pool.lock);
	for (int i = 0; i < pool.n; i++) {
		size_t s = pool.free[i]->size;
		if (s >= size && s / 2 <= size &&
		    (best < 0 || s < pool.free[best]->size))
			best = i;
	}
	struct head *h = best < 0 ? NULL : pool.free[best];
	if (h)
		pool.free[best] = pool.free[--pool.n];
	pthread_mutex_unlock(&pool.lock);
	return h;
}

void *mem_alloc(size_t size)
{
	/* A pooled buffer's size is rounded up to whole huge pages, and a
	 * request takes the smallest pooled buffer that holds it: the buffers
	 * of a kind differ from tile to tile (a pyramid level's extent
	 * depends on the tile's alignment, and is larger where the region
	 * meets the raster's edge), and would otherwise each stay in the
	 * pool, unused, for the rest of the run. */
	if (size >= POOLED) {
		size = (size + sizeof(struct head) + HUGE_PAGE - 1) / HUGE_PAGE *
		       HUGE_PAGE - sizeof(struct head);
		struct head *h = pool_take(size);
		if (h)
			return h + 1;
	}
	size_t total = size + sizeof(struct head);
	size_t align = total >= 2 * HUGE_PAGE ? HUGE_PAGE : 64;
	void *p = NULL;
	if (posix_memalign(&p, align, total) != 0) {
		error_set("out of memory (%zu MiB)", size >> 20);
		return NULL;
	}
#ifdef MADV_HUGEPAGE
	if (align == HUGE_PAGE)
		madvise(p, total & ~(HUGE_PAGE - 1), MADV_HUGEPAGE);
#endif
	struct head *h = p;
	h->size = size;
	return h + 1;
}

void *mem_calloc(size_t size)
{
	void *p = mem_alloc(size);
	if (p)
		memset(p, 0, size);
	return p;
}

void mem_release(void *p)
{
	if (!p)
		return;
	struct head *h = (struct head *)p - 1;
	if (h->size >= POOLED) {
		pthread_mutex_lock(&pool.lock);
		if (pool.n < POOL) {
			pool.free[pool.n++] = h;
			h = NULL;
		}
		pthread_mutex_unlock(&pool.lock);
	}
	free(h);
}

void mem_drain(void)
{
	pthread_mutex_lock(&pool.lock);
	for (int i = 0; i < pool.n; i++)
		free(pool.free[i]);
	pool.n = 0;
	pthread_mutex_unlock(&pool.lock);
}
