/* unit_tilecut.c - a pyramid's jobs (tileblocks) and a zoom's render cut
 * into tiles (tilecut): blocks that partition every tile range once, on
 * the global grid; tile pixels against the encodings restated in double;
 * a window fed in blocks of any shape gives the tiles of its pixels, read
 * back through GDAL, none for empty ground, and an MBTiles file whose
 * bytes do not depend on the blocks. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include <gdal.h>

#include "exshade.h"
#include "tileblocks.h"
#include "tilecut.h"
#include "tileout.h"
#include "unit.h"

/* Every tile of R is in exactly one of its blocks, each block inside R and
 * inside one cell [k S, (k + 1) S) of the global grid. */
static void blocks_partition(void)
{
	CASE_BEGIN();
	const struct webmerc_range rs[] = {
		{ 3, 0, 0, 7, 7 }, { 12, 1109, 733, 1111, 735 },
		{ 14, 8870, 5880, 8903, 5921 }, { 9, 255, 0, 256, 511 },
	};
	for (int t = 0; t < 2; t++) {
		int ts = t ? 512 : 256, side = tileblocks_side(ts);
		CHECK(side == 4096 / ts, "side %d for %d-pixel tiles", side, ts);
		for (size_t i = 0; i < sizeof rs / sizeof rs[0]; i++) {
			const struct webmerc_range *r = &rs[i];
			int64_t nx = r->x1 - r->x0 + 1, ny = r->y1 - r->y0 + 1;
			int *seen = calloc((size_t)(nx * ny), sizeof *seen);
			int64_t n = tileblocks_count(r, side);
			int64_t want = (r->x1 / side - r->x0 / side + 1) *
			               (r->y1 / side - r->y0 / side + 1);
			CHECK(n == want, "%lld blocks, want %lld", (long long)n,
			      (long long)want);
			int64_t py = -1, px = -1;
			for (int64_t k = 0; k < n; k++) {
				struct webmerc_range b;
				tileblocks_get(r, side, k, &b);
				CHECK(b.z == r->z && b.x0 >= r->x0 && b.x1 <= r->x1 &&
				      b.y0 >= r->y0 && b.y1 <= r->y1 &&
				      b.x0 / side == b.x1 / side && b.y0 / side == b.y1 / side,
				      "block %lld: %lld-%lld x %lld-%lld", (long long)k,
				      (long long)b.x0, (long long)b.x1, (long long)b.y0,
				      (long long)b.y1);
				/* in the order y, then x */
				CHECK(b.y0 > py || (b.y0 == py && b.x0 > px), "order at %lld",
				      (long long)k);
				py = b.y0, px = b.x0;
				for (int64_t y = b.y0; y <= b.y1; y++)
					for (int64_t x = b.x0; x <= b.x1; x++)
						seen[(y - r->y0) * nx + (x - r->x0)]++;
			}
			int once = 1;
			for (int64_t j = 0; j < nx * ny; j++)
				once &= seen[j] == 1;
			CHECK(once, "range %zu: a tile in none or two blocks", i);
			free(seen);
		}
	}
	struct webmerc_range r = { 5, 3, 3, 9, 9 }, b = { 5, 8, 0, 20, 4 }, c;
	CHECK(tileblocks_clip(&r, &b, &c) && c.x0 == 8 && c.x1 == 9 &&
	      c.y0 == 3 && c.y1 == 4, "clip");
	b.x0 = 10;
	CHECK(!tileblocks_clip(&r, &b, &c), "clip outside");
	b.x0 = 8, b.z = 6;
	CHECK(!tileblocks_clip(&r, &b, &c), "clip of another zoom");
	CASE_END("tileblocks: blocks partition tile ranges once, on the global "
	         "grid of 4096-pixel cells, in the order y, x; clipping");
}

/* The encodings restated in double: grey 1 + floor(254 c + 1/2), colour
 * floor(255 v + 1/2), alpha floor(255 a + 1/2), 0 at nodata. */
static int grey_want(double c)
{
	return 1 + (int)floor(254.0 * c + 0.5);
}

static void pixels(void)
{
	CASE_BEGIN();
	enum { W = 1000 };
	float c[4 * W];
	unsigned char px[4 * W];
	for (int i = 0; i < W; i++) {
		c[i] = (float)i / (W - 1);
		c[W + i] = (float)((i * 7) % W) / (W - 1);
		c[2 * W + i] = (float)((i * 13) % W) / (W - 1);
		c[3 * W + i] = i % 3 ? 1.0f : 0.5f;
	}
	c[17] = NAN;
	tilecut_pixels(1, c, W, 3 * W, W, 1, px, 2 * W);   /* alpha at c + 3 W */
	int bad = 0;
	for (int i = 0; i < W; i++) {
		int g = i == 17 ? 0 : grey_want(c[i]);
		int a = i == 17 ? 0 : (int)floor(255.0 * c[3 * W + i] + 0.5);
		bad += px[2 * i] != g || px[2 * i + 1] != a;
	}
	CHECK(bad == 0, "grey + alpha: %d of %d pixels", bad, W);
	tilecut_pixels(3, c, W, W, W, 1, px, 4 * W);
	bad = 0;
	for (int i = 0; i < W; i++)
		for (int k = 0; k < 4; k++) {
			int want = i == 17 ? 0 : (int)floor(255.0 * c[k * W + i] + 0.5);
			bad += px[4 * i + k] != want;
		}
	CHECK(bad == 0, "RGBA: %d of %d components", bad, 4 * W);
	CASE_END("tilecut_pixels: grey 1 + round(254 c), colour round(255 v), "
	         "alpha round(255 a), all 0 at nodata");
}

/* The composed window of the cut test: grey and alpha planes of W x H. */
enum { TS = 256, NTX = 3, NTY = 2, WW = NTX * TS, WH = NTY * TS };

static float grey_of(int x, int y)
{
	/* tile (2, 0) is empty ground; tile (0, 1) has one valid pixel */
	if (x >= 2 * TS && y < TS)
		return NAN;
	if (x < TS && y >= TS && !(x == 5 && y == TS + 9))
		return NAN;
	return (float)((x * 3 + y * 5) % 997) / 996.0f;
}

/* The window fed in blocks of BW x BH (the last ones smaller) into PATH. */
static int cut(const char *path, int bw, int bh, const float *planes)
{
	struct mbtiles_meta m = { .name = "unit", .format = "png",
	                          .bounds = { 0, 0, 1, 1 }, .minzoom = 4,
	                          .maxzoom = 4 };
	struct tileout *o = tileout_create(path, &m);
	if (!o)
		return -1;
	struct tilecut_spec s = { o, TILEIMAGE_PNG, 4, TS, 5, 7, NTX, NTY, 1, 3 };
	struct tilecut *t = tilecut_new(&s);
	int rc = t ? 0 : -1;
	for (int y = 0; y < WH && rc == 0; y += bh)
		for (int x = 0; x < WW && rc == 0; x += bw) {
			int w = x + bw <= WW ? bw : WW - x, h = y + bh <= WH ? bh : WH - y;
			rc = tilecut_block(t, x, y, w, h, planes + (size_t)y * WW + x, WW,
			                   (size_t)WW * WH);
		}
	if (rc == 0)
		rc = tilecut_finish(t);
	if (rc == 0 && (tilecut_written(t) != 5 || tilecut_empty(t) != 1)) {
		error_set("%ld written, %ld empty", tilecut_written(t),
		          tilecut_empty(t));
		rc = -1;
	}
	tilecut_free(t);
	if (rc == 0)
		return tileout_close(o);
	tileout_abort(o);
	return -1;
}

static char *slurp(const char *path, size_t *n)
{
	FILE *f = fopen(path, "rb");
	if (!f)
		return NULL;
	fseek(f, 0, SEEK_END);
	*n = (size_t)ftell(f);
	rewind(f);
	char *b = malloc(*n ? *n : 1);
	if (b && fread(b, 1, *n, f) != *n) {
		free(b);
		b = NULL;
	}
	fclose(f);
	return b;
}

static void window_cut(const char *dir)
{
	CASE_BEGIN();
	float *planes = malloc(sizeof(float) * 2 * WW * WH);
	for (int y = 0; y < WH; y++)
		for (int x = 0; x < WW; x++) {
			float g = grey_of(x, y);
			planes[y * WW + x] = g;
			planes[WW * WH + y * WW + x] = g == g ? 1.0f : 0.0f;
		}
	char folder[300], a[300], b[300], c[300];
	snprintf(folder, sizeof folder, "%s/xyz", dir);
	snprintf(a, sizeof a, "%s/aligned.mbtiles", dir);
	snprintf(b, sizeof b, "%s/odd.mbtiles", dir);
	snprintf(c, sizeof c, "%s/strips.mbtiles", dir);
	CHECK(cut(folder, 77, 100, planes) == 0, "%s", error_message());
	CHECK(cut(a, 2 * TS, TS, planes) == 0, "%s", error_message());
	CHECK(cut(b, 77, 100, planes) == 0, "%s", error_message());
	CHECK(cut(c, WW, 37, planes) == 0, "%s", error_message());
	size_t na = 0, nb = 0, nc = 0;
	char *sa = slurp(a, &na), *sb = slurp(b, &nb), *sc = slurp(c, &nc);
	CHECK(sa && sb && sc && na == nb && na == nc && memcmp(sa, sb, na) == 0 &&
	      memcmp(sa, sc, na) == 0, "MBTiles of other blocks differ (%zu, %zu, "
	      "%zu bytes)", na, nb, nc);
	free(sa);
	free(sb);
	free(sc);
	/* The folder's tiles, read back, are the window's pixels. */
	int bad = 0, files = 0;
	for (int ty = 0; ty < NTY; ty++)
		for (int tx = 0; tx < NTX; tx++) {
			char p[400];
			snprintf(p, sizeof p, "%s/4/%d/%d.png", folder, 5 + tx, 7 + ty);
			bool there = access(p, F_OK) == 0;
			if (tx == 2 && ty == 0) {
				CHECK(!there, "empty tile %s written", p);
				continue;
			}
			GDALDatasetH ds = there ? GDALOpen(p, GA_ReadOnly) : NULL;
			CHECK(ds && GDALGetRasterCount(ds) == 2, "%s", p);
			if (!ds)
				continue;
			files++;
			unsigned char *px = malloc(2 * TS * TS);
			CHECK(GDALDatasetRasterIO(ds, GF_Read, 0, 0, TS, TS, px, TS, TS,
			                          GDT_Byte, 2, NULL, 2, 2 * TS, 1) ==
			      CE_None, "%s: read", p);
			for (int j = 0; j < TS; j++)
				for (int i = 0; i < TS; i++) {
					float g = grey_of(tx * TS + i, ty * TS + j);
					int wg = g == g ? grey_want(g) : 0, wa = g == g ? 255 : 0;
					const unsigned char *q = px + 2 * (j * TS + i);
					bad += q[0] != wg || q[1] != wa;
				}
			free(px);
			GDALClose(ds);
		}
	CHECK(files == 5 && bad == 0, "%d files, %d pixels differ", files, bad);
	/* Out of order: refused. */
	struct tilecut_spec s = { NULL, TILEIMAGE_PNG, 4, TS, 0, 0, NTX, NTY, 1, 1 };
	struct tilecut *t = tilecut_new(&s);
	CHECK(t && tilecut_block(t, 10, 0, 10, 10, planes, WW, WW * WH) != 0 &&
	      strstr(error_message(), "out of order"), "a block out of order");
	CHECK(t && tilecut_finish(t) != 0, "an unfinished window");
	tilecut_free(t);
	free(planes);
	CASE_END("tilecut: blocks of 77 x 100, 512 x 256 and full-width strips of "
	         "37 rows give the same MBTiles bytes; the folder's tiles read "
	         "back are the window's pixels, none for empty ground");
}

int main(void)
{
	GDALAllRegister();
	char dir[] = "/tmp/unit_tilecut.XXXXXX";
	if (!mkdtemp(dir))
		return 1;
	blocks_partition();
	pixels();
	window_cut(dir);
	char cmd[400];
	snprintf(cmd, sizeof cmd, "rm -rf '%s'", dir);
	if (system(cmd) != 0)
		printf("# could not remove %s\n", dir);
	return unit_exit();
}
