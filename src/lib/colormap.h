/* colormap.h - 1D colour maps: a value (a shading level, an elevation)
 * to an RGBA colour, each component in [0, 1].
 *
 * A map is a built-in or a colour file in the text format of
 * "gdaldem color-relief".  Each line of such a file is
 *
 *     VALUE R G B [A]        R, G, B, A integers 0..255 (A default 255)
 *     VALUE NAME [A]         NAME one of GDAL's colour names (below)
 *
 * where VALUE is a decimal number, a percentage "P%" (P from 0 to 100,
 * meaning RANGE_MIN + P/100 (RANGE_MAX - RANGE_MIN)), or "nv" for the
 * colour of no data (NaN).  Fields are separated by any run of spaces,
 * tabs, commas and colons.  Blank lines and lines whose first field
 * starts with '#' or '/' are skipped; lines end in LF, CRLF or CR; a
 * UTF-8 byte order mark at the start is skipped.  GDAL's colour names
 * (case-insensitive), with GDAL's values (int(255 x fraction)):
 *     white 255 255 255   black 0 0 0       red 255 0 0     green 0 255 0
 *     blue 0 0 255        yellow 255 255 0  magenta 255 0 255
 *     cyan 0 255 255      aqua 0 191 191    grey, gray 191 191 191
 *     orange 255 127 0    brown 191 127 63  purple, violet 127 0 255
 *     indigo 0 127 255
 *
 * Lookup sorts the entries by value (stably: entries with equal values
 * keep their order in the file), interpolates linearly between
 * neighbours and clamps to the first and last colours outside them; one
 * entry is a constant map.  Several entries with the same value make a
 * step: the map comes from below to the first of them and leaves from
 * the last, and the value itself takes the first.  NaN takes the nv
 * colour, (0, 0, 0, 0) when the file has none; when a file has several
 * nv lines the first one counts (as in gdaldem).
 *
 * Parsing is strict where gdaldem is lenient: every line must be exactly
 * one of the forms above, or the whole file is refused with one message
 * "FILE:LINE: ..." (FILE is the path or the NAME given).  Refused: bad or
 * non-finite numbers, components that are not integers 0..255, missing
 * or extra fields (so no trailing comments), unknown colour names,
 * percentages outside 0..100 or without a range, NUL bytes, files with
 * no entry other than nv, and files over COLORMAP_MAX_BYTES.  GMT .cpt
 * palettes (which gdaldem also reads) are not supported. */
#ifndef COLORMAP_H
#define COLORMAP_H

#include <stdbool.h>
#include <stddef.h>

#define COLORMAP_MAX_BYTES (1024 * 1024)   /* largest colour file read */

struct colormap;

/* Built-ins, for shading levels in [0, 1] (inputs are clamped to it):
 * "gray"  v -> (v, v, v, 1);
 * "gamma" v -> grey v^(1/GAMMA), GAMMA > 0 and finite (ignored by the
 *         others);
 * "gooch" linear from cool (0.16, 0.16, 0.56) at 0 to warm
 *         (0.88, 0.88, 0.48) at 1: Gooch et al. 1998 with b = y = 0.4,
 *         alpha = 0.2, beta = 0.6 and a diffuse colour of 0.8 grey.
 * No data is (0, 0, 0, 0).  NULL with a message listing the names for an
 * unknown NAME. */
struct colormap *colormap_builtin(const char *name, double gamma);

/* Read the colour file PATH (see above).  HAVE_RANGE false makes "P%"
 * values an error; true gives them RANGE_MIN..RANGE_MAX. */
struct colormap *colormap_read(const char *path, bool have_range,
                               double range_min, double range_max);

/* The same from the LEN bytes at TEXT (not necessarily NUL-terminated,
 * may hold any bytes); NAME stands for the file in messages. */
struct colormap *colormap_parse(const char *text, size_t len,
                                const char *name, bool have_range,
                                double range_min, double range_max);

/* Whether M is the "gray" or "gamma" built-in: its colours are grey and
 * opaque, so one output channel holds them.  False for every file. */
bool colormap_is_gray(const struct colormap *m);

/* Whether the LEN bytes at TEXT have an entry whose value is a
 * percentage, so that the caller knows it must find a range first.
 * Only looks at the first field of each line; parse for the rest. */
bool colormap_has_percent(const char *text, size_t len);

/* The colour of V, each component finite and in [0, 1]; a NaN V gives
 * the no-data colour. */
void colormap_lookup(const struct colormap *m, double v, float rgba[4]);
void colormap_nodata(const struct colormap *m, float rgba[4]);

void colormap_free(struct colormap *m);

#endif
