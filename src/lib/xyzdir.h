/* xyzdir.h - a folder of web map tiles, DIR/{z}/{x}/{y}.EXT, the layout
 * web maps (Leaflet, OpenLayers, MapLibre) read as an XYZ source.  Each
 * tile is written under a temporary name in its folder and renamed, so
 * that no half-written tile file carries a tile's name.  Not for two
 * threads at once on one folder. */
#ifndef XYZDIR_H
#define XYZDIR_H

#include <stddef.h>
#include <stdint.h>

struct xyzdir;

/* The folder DIR (made if missing, with its parents) for tiles of
 * extension EXT ("png", "webp"); NULL with a message. */
struct xyzdir *xyzdir_create(const char *dir, const char *ext);
/* Tile (Z, X, Y), XYZ indices, of N bytes; -1 with a message. */
int xyzdir_put(struct xyzdir *d, int z, int64_t x, int64_t y,
               const void *data, size_t n);
/* Free D (every tile is already in place). */
void xyzdir_close(struct xyzdir *d);

#endif
