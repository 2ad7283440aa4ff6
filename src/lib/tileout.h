/* tileout.h - where a run's web map tiles go: an MBTiles file when the
 * output's name ends in ".mbtiles", else an XYZ folder {z}/{x}/{y}.EXT
 * (EXT the tiles' format).  Not for two threads at once. */
#ifndef TILEOUT_H
#define TILEOUT_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#include "mbtiles.h"

struct tileout;

/* Whether PATH names an MBTiles file (ends in ".mbtiles", any case). */
bool tileout_is_mbtiles(const char *path);

/* The output PATH for tiles described by M (the folder uses M->format as
 * the files' extension and ignores the rest); NULL with a message. */
struct tileout *tileout_create(const char *path, const struct mbtiles_meta *m);
/* Tile (Z, X, Y), XYZ indices, of N bytes; -1 with a message. */
int tileout_put(struct tileout *t, int z, int64_t x, int64_t y,
                const void *data, size_t n);
/* Finish (an MBTiles file takes its name now) and free T; -1 with a
 * message, nothing left under an MBTiles name. */
int tileout_close(struct tileout *t);
/* Give up and free T: an MBTiles file's temporary is removed (a folder
 * keeps the tiles written). */
void tileout_abort(struct tileout *t);
/* The MBTiles file's temporary name while T is open, NULL for a folder. */
const char *tileout_temp_path(const struct tileout *t);

#endif
