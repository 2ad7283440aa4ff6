/* mbtiles.h - MBTiles 1.3 files: web map tiles in an SQLite database.
 *
 * The file has the two tables of the specification and its index,
 *
 *   metadata (name text, value text), unique on name
 *   tiles (zoom_level integer, tile_column integer, tile_row integer,
 *          tile_data blob), unique index tile_index on
 *          (zoom_level, tile_column, tile_row)
 *
 * with PRAGMA application_id = 0x4d504258 ("MPBX").  Tiles are given in
 * the XYZ scheme of web maps (y from the north) and stored in the TMS
 * scheme of the specification: tile_row = 2^z - 1 - y.
 *
 * A file is written under a temporary name beside its path (PATH.tmp-PID-N)
 * and renamed to PATH only when complete: a run that fails or is killed
 * leaves nothing under PATH (a killed one leaves the temporary, which
 * mbtiles_temp_path names for a signal handler to unlink).  The whole
 * file is one SQLite transaction without a journal: the same metadata and
 * the same tiles put in the same order give the same bytes.  The order
 * of a run and of mbtiles_merge is zoom, then y, then x, ascending.
 *
 * Not for two threads at once on one file. */
#ifndef MBTILES_H
#define MBTILES_H

#include <stddef.h>
#include <stdint.h>

#define MBTILES_APPLICATION_ID 0x4d504258

struct mbtiles_meta {
	const char *name;          /* metadata "name" (required) */
	const char *format;        /* "png" or "webp" (required) */
	double bounds[4];          /* west, south, east, north, degrees WGS 84 */
	int minzoom, maxzoom;
	const char *type;          /* "overlay" or "baselayer"; NULL: overlay */
	const char *attribution;   /* NULL: none written */
	const char *description;   /* NULL: none written */
	const char *version;       /* NULL: none written */
};

struct mbtiles;

/* Start the MBTiles file PATH (replacing one there once complete) with the
 * metadata M, written in this order: name, format, bounds "W,S,E,N"
 * (%.9f), center "LON,LAT,MINZOOM" (the middle of the bounds), minzoom,
 * maxzoom, type, then attribution, description and version where given.
 * NULL with a message. */
struct mbtiles *mbtiles_create(const char *path, const struct mbtiles_meta *m);
/* Tile (Z, X, Y), XYZ indices, of N bytes.  -1 with a message when it is
 * outside zoom Z's tiles, was put before, or SQLite fails. */
int mbtiles_put(struct mbtiles *mb, int z, int64_t x, int64_t y,
                const void *data, size_t n);
/* Commit, close, flush to disk and rename into place; frees MB.  On -1
 * (message set) the temporary is removed and PATH left as it was. */
int mbtiles_close(struct mbtiles *mb);
/* Give up: close, remove the temporary, free MB; PATH is left as it was. */
void mbtiles_abort(struct mbtiles *mb);
/* The temporary's name while MB is open. */
const char *mbtiles_temp_path(const struct mbtiles *mb);

/* Join the N MBTiles files PARTS into a new one at OUT: their tiles (a
 * tile in two parts must be the same bytes in both), and metadata united,
 * bounds the union, minzoom the least, maxzoom the largest, the other
 * rows the first part's; the parts' formats must agree.  Tiles go in the
 * order zoom, y, x, so that parts of one pyramid give the file its single
 * run gives.  -1 with a message (and nothing at OUT) on failure. */
int mbtiles_merge(const char *out, const char *const *parts, int n);
/* The same, STARTED (when not NULL) called with the output's temporary
 * name once it exists, for a signal handler to unlink.  Parts whose names
 * or descriptions differ are parts of different pyramids: refused. */
int mbtiles_merge_to(const char *out, const char *const *parts, int n,
                     void (*started)(const char *temp, void *arg), void *arg);

/* Read the metadata of the MBTiles file PATH into M, its strings in BUF
 * (SIZE bytes): -1 with a message when it is not an MBTiles file or lacks
 * name, format, bounds, minzoom or maxzoom. */
int mbtiles_read_meta(const char *path, struct mbtiles_meta *m, char *buf,
                      size_t size);

#endif
