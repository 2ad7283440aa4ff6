/* tileimage.h - a web map tile's pixels as PNG or WebP bytes, through
 * GDAL's MEM dataset and its PNG and WEBP drivers (CreateCopy into
 * /vsimem/).  Deterministic: the same pixels and options give the same
 * bytes.  Safe on several threads at once (each call its own datasets). */
#ifndef TILEIMAGE_H
#define TILEIMAGE_H

#include <stdbool.h>
#include <stddef.h>

enum tileimage_format {
	TILEIMAGE_PNG,
	TILEIMAGE_WEBP,
};

/* The format named NAME ("png", "webp"), or -1 with a message. */
int tileimage_format_parse(const char *name, enum tileimage_format *f);
/* "png" or "webp": MBTiles' format and the folder's file extension. */
const char *tileimage_format_name(enum tileimage_format f);

/* Whether the tile is empty ground: it has alpha (NB 2 or 4) and every
 * pixel's alpha is 0.  Tiles without alpha are never empty. */
bool tileimage_empty(const unsigned char *px, int w, int h, int nb);

/* Encode W x H pixels of NB 8-bit components interleaved by pixel (1 grey,
 * 2 grey + alpha, 3 RGB, 4 RGBA; rows W * NB bytes apart) as F.  PNG keeps
 * the components as they are (zlib level 6); WebP takes 3 or 4 bands, so
 * grey is spread to RGB(A), QUALITY 1-100 is its lossy quality and 0
 * lossless.  The bytes go to *OUT (malloc'd, the caller frees them) and
 * their count to *SIZE; -1 with a message when GDAL lacks the driver or
 * fails. */
int tileimage_encode(enum tileimage_format f, const unsigned char *px, int w,
                     int h, int nb, int quality, unsigned char **out,
                     size_t *size);

#endif
