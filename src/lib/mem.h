/* mem.h - allocation of large raster buffers. */
#ifndef MEM_H
#define MEM_H

#include <stddef.h>

/* SIZE bytes, 64-byte aligned.  Buffers of several MiB are offered to the
 * kernel as transparent huge pages and, once released, kept in a small
 * pool for the next request that fits, in whole huge pages (2 MiB):
 * tiles of one render ask for about the same buffers again and again, and
 * this way the pages are touched (and faulted in) once per run, not once
 * per tile.  NULL with
 * error_set() on failure. */
void *mem_alloc(size_t size);
void *mem_calloc(size_t size);
/* Give P (from mem_alloc, or NULL) back: to the pool, or to the system. */
void mem_release(void *p);
/* Free every pooled buffer (at the end of a render). */
void mem_drain(void);

#endif
