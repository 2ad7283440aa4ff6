/* tilecut.c - a zoom's composed blocks cut into web map tiles. */
#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "exshade.h"
#include "output.h"
#include "tilecut.h"

struct tilecut {
	struct tilecut_spec s;
	int nb;                  /* components a pixel: colours + alpha */
	int width, height;       /* the window, pixels */
	/* Window rows from ROW0, the top of the first row of tiles not yet
	 * out, as 8-bit pixels, rows WIDTH * NB bytes apart; room for CAP
	 * rows. */
	unsigned char *px;
	int row0, cap;
	/* The band of blocks being taken in: rows [band_y, band_y + band_h),
	 * columns [0, band_x) of it in. */
	int band_y, band_h, band_x;
	long written, empty;
};

void tilecut_pixels(int colours, const float *c, size_t stride, size_t plane,
                    int w, int h, unsigned char *px, size_t px_stride)
{
	const int nb = colours + 1;
	for (int y = 0; y < h; y++) {
		const float *v = c + (size_t)y * stride;
		const float *a = v + (size_t)colours * plane;
		unsigned char *p = px + (size_t)y * px_stride;
		for (int x = 0; x < w; x++, p += nb) {
			if (v[x] != v[x]) {
				memset(p, 0, (size_t)nb);
				continue;
			}
			if (colours == 1) {
				p[0] = output_byte(v[x]);
			} else {
				for (int k = 0; k < colours; k++) {
					float u = v[x + (size_t)k * plane];
					u = u > 0 ? u < 1 ? u : 1 : 0;
					p[k] = (unsigned char)(int)(255.0 * u + 0.5);
				}
			}
			float al = a[x] > 0 ? a[x] < 1 ? a[x] : 1 : 0;
			p[colours] = (unsigned char)(int)(255.0 * al + 0.5);
		}
	}
}

struct tilecut *tilecut_new(const struct tilecut_spec *s)
{
	if ((s->tile_size != 256 && s->tile_size != 512) || s->ntx < 1 ||
	    s->nty < 1 || (s->colours != 1 && s->colours != 3) ||
	    (int64_t)s->ntx * s->tile_size > 0x7fffffff ||
	    (int64_t)s->nty * s->tile_size > 0x7fffffff) {
		error_set("tiles: %d x %d tiles of %d pixels, %d colours: not a "
		          "window that can be cut", s->ntx, s->nty, s->tile_size,
		          s->colours);
		return NULL;
	}
	struct tilecut *t = calloc(1, sizeof *t);
	if (!t) {
		error_set("out of memory");
		return NULL;
	}
	t->s = *s;
	t->nb = s->colours + 1;
	t->width = s->ntx * s->tile_size;
	t->height = s->nty * s->tile_size;
	t->band_x = t->width;       /* ready for the first band, at row 0 */
	return t;
}

void tilecut_free(struct tilecut *t)
{
	if (!t)
		return;
	free(t->px);
	free(t);
}

/* Room for window rows up to END (exclusive) in the pixel buffer. */
static int reserve(struct tilecut *t, int end)
{
	int need = end - t->row0;
	if (need <= t->cap)
		return 0;
	size_t row = (size_t)t->width * (size_t)t->nb;
	unsigned char *p = realloc(t->px, row * (size_t)need);
	if (!p) {
		error_set("out of memory (the rows of %d tiles across)", t->s.ntx);
		return -1;
	}
	t->px = p;
	t->cap = need;
	return 0;
}

/* Tile K of the N tiles of the K / NTX-th row of tiles at the buffer's
 * top: its pixels copied into TILE. */
static void tile_pixels(const struct tilecut *t, long k, unsigned char *tile)
{
	int ts = t->s.tile_size, row = (int)(k / t->s.ntx);
	int col = (int)(k % t->s.ntx);
	size_t line = (size_t)ts * (size_t)t->nb;
	size_t stride = (size_t)t->width * (size_t)t->nb;
	const unsigned char *src = t->px + (size_t)row * ts * stride +
	                           (size_t)col * line;
	for (int j = 0; j < ts; j++)
		memcpy(tile + (size_t)j * line, src + (size_t)j * stride, line);
}

/* The K rows of tiles at the buffer's top: cut, encoded on the encoders'
 * threads, and put out in the order y, x. */
static int put_rows(struct tilecut *t, int k)
{
	const int ts = t->s.tile_size;
	const long n = (long)k * t->s.ntx;
	unsigned char **bytes = calloc((size_t)n, sizeof *bytes);
	size_t *sizes = calloc((size_t)n, sizeof *sizes);
	signed char *state = calloc((size_t)n, 1);   /* 0 bytes, 1 empty, -1 */
	if (!bytes || !sizes || !state) {
		free(bytes);
		free(sizes);
		free(state);
		error_set("out of memory");
		return -1;
	}
	char msg[1024] = "";
	int threads = t->s.threads > 1 ? t->s.threads : 1;
#pragma omp parallel num_threads(threads) if (threads > 1 && n > 1)
	{
		unsigned char *tile = malloc((size_t)ts * ts * (size_t)t->nb);
#pragma omp for schedule(dynamic, 1)
		for (long i = 0; i < n; i++) {
			int rc = -1;
			if (!tile) {
				error_set("out of memory");
			} else {
				tile_pixels(t, i, tile);
				if (tileimage_empty(tile, ts, ts, t->nb))
					state[i] = 1, rc = 0;
				else
					rc = tileimage_encode(t->s.format, tile, ts, ts, t->nb, 0,
					                      &bytes[i], &sizes[i]);
			}
			if (rc != 0) {
				state[i] = -1;
#pragma omp critical(tilecut_message)
				if (!msg[0])
					snprintf(msg, sizeof msg, "%s", error_message());
			}
		}
		free(tile);
	}
	int rc = 0;
	int64_t ty = t->s.ty0 + t->row0 / ts;
	for (long i = 0; i < n && rc == 0; i++) {
		if (state[i] < 0) {
			error_set("%s", msg);
			rc = -1;
		} else if (state[i] == 1) {
			t->empty++;
		} else if (tileout_put(t->s.out, t->s.z, t->s.tx0 + i % t->s.ntx,
		                       ty + i / t->s.ntx, bytes[i], sizes[i]) != 0) {
			rc = -1;
		} else {
			t->written++;
		}
	}
	for (long i = 0; i < n; i++)
		free(bytes[i]);
	free(bytes);
	free(sizes);
	free(state);
	return rc;
}

int tilecut_block(struct tilecut *t, int x, int y, int w, int h,
                  const float *c, size_t stride, size_t plane)
{
	/* The next block of this band, or the first of the next band. */
	bool next_in_band = y == t->band_y && h == t->band_h && x == t->band_x;
	bool new_band = t->band_x == t->width && x == 0 &&
	                y == t->band_y + t->band_h;
	if (!(next_in_band || new_band) || w < 1 || h < 1 ||
	    x + w > t->width || y + h > t->height) {
		error_set("tiles: block %d %d %d %d out of order (band at row %d, "
		          "column %d)", x, y, w, h, t->band_y, t->band_x);
		return -1;
	}
	if (new_band) {
		t->band_y = y;
		t->band_h = h;
	}
	if (reserve(t, y + h) < 0)
		return -1;
	size_t stride_px = (size_t)t->width * (size_t)t->nb;
	tilecut_pixels(t->s.colours, c, stride, plane, w, h,
	               t->px + (size_t)(y - t->row0) * stride_px +
	                   (size_t)x * (size_t)t->nb,
	               stride_px);
	t->band_x = x + w;
	if (t->band_x < t->width)
		return 0;
	/* The band is whole: so are the rows of tiles above its end. */
	int ts = t->s.tile_size, end = y + h;
	int k = (end - t->row0) / ts;
	if (k == 0)
		return 0;
	if (put_rows(t, k) < 0)
		return -1;
	int left = end - (t->row0 + k * ts);
	if (left > 0)
		memmove(t->px, t->px + (size_t)k * ts * stride_px,
		        (size_t)left * stride_px);
	t->row0 += k * ts;
	return 0;
}

int tilecut_finish(const struct tilecut *t)
{
	if (t->row0 != t->height) {
		error_set("tiles: the render ended at row %d of %d", t->row0,
		          t->height);
		return -1;
	}
	return 0;
}

long tilecut_written(const struct tilecut *t)
{
	return t->written;
}

long tilecut_empty(const struct tilecut *t)
{
	return t->empty;
}
