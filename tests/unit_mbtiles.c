/* unit_mbtiles.c - web map tiles out: PNG and WebP bytes decoded back by
 * GDAL, MBTiles files read back with SQLite's own queries (schema,
 * application_id, the TMS row flip, metadata), the temporary-name
 * contract, merging parts into the single run's bytes, and XYZ folders. */
#include <errno.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cpl_string.h>
#include <cpl_vsi.h>
#include <gdal.h>
#include <sqlite3.h>

#include "exshade.h"
#include "mbtiles.h"
#include "tileimage.h"
#include "tileout.h"
#include "xyzdir.h"
#include "unit.h"

static char dir[256];

/* A 256 x 256 tile of NB components: a pattern of the tile's numbers,
 * alpha 0 on a disc (when it has alpha). */
static unsigned char *pattern(int nb, int seed)
{
	unsigned char *px = malloc((size_t)256 * 256 * nb);
	for (int j = 0; j < 256; j++)
		for (int i = 0; i < 256; i++) {
			unsigned char *p = px + ((size_t)j * 256 + i) * nb;
			for (int k = 0; k < nb; k++)
				p[k] = (unsigned char)(i * (k + 1) + j * 3 + seed * 17 + k * 50);
			if (nb == 2 || nb == 4) {
				int di = i - 100, dj = j - 140;
				p[nb - 1] = di * di + dj * dj < 900 ? 0
				          : (unsigned char)(128 + (i + j + seed) % 128);
			}
		}
	return px;
}

/* Decode BYTES with GDAL: bands and the W x H x NB interleaved pixels. */
static unsigned char *decode(const unsigned char *bytes, size_t n, int *nb)
{
	const char *name = "/vsimem/unit_mbtiles_decode";
	VSILFILE *f = VSIFileFromMemBuffer(name, (GByte *)bytes, n, FALSE);
	VSIFCloseL(f);
	GDALDatasetH ds = GDALOpen(name, GA_ReadOnly);
	unsigned char *px = NULL;
	*nb = 0;
	if (ds) {
		*nb = GDALGetRasterCount(ds);
		px = malloc((size_t)256 * 256 * *nb);
		if (GDALDatasetRasterIO(ds, GF_Read, 0, 0, 256, 256, px, 256, 256,
		                        GDT_Byte, *nb, NULL, *nb, 256 * *nb, 1) !=
		    CE_None) {
			free(px);
			px = NULL;
		}
		GDALClose(ds);
	}
	VSIUnlink(name);
	return px;
}

/* Whether /vsimem/ holds any file of tileimage's. */
static int vsimem_left(void)
{
	char **l = VSIReadDir("/vsimem/");
	int n = 0;
	for (char **p = l; p && *p; p++)
		n += strncmp(*p, "exshade-tile", 12) == 0;
	CSLDestroy(l);
	return n;
}

static void case_png(void)
{
	CASE_BEGIN();
	for (int nb = 1; nb <= 4; nb++) {
		unsigned char *px = pattern(nb, nb), *a = NULL, *b = NULL;
		size_t na = 0, nb2 = 0;
		if (!CHECK(tileimage_encode(TILEIMAGE_PNG, px, 256, 256, nb, 0, &a,
		                            &na) == 0, "%s", error_message()))
			break;
		tileimage_encode(TILEIMAGE_PNG, px, 256, 256, nb, 0, &b, &nb2);
		CHECK(na == nb2 && b && memcmp(a, b, na) == 0,
		      "%d bands: two encodings differ", nb);
		CHECK(na > 8 && memcmp(a, "\x89PNG\r\n\x1a\n", 8) == 0, "not a PNG");
		/* The IHDR colour type: 0 grey, 4 grey+alpha, 2 RGB, 6 RGBA. */
		static const int ctype[] = { 0, 4, 2, 6 };
		CHECK_INT(a[25], ctype[nb - 1]);
		int got = 0;
		unsigned char *d = decode(a, na, &got);
		CHECK_INT(got, nb);
		CHECK(d && memcmp(d, px, (size_t)256 * 256 * nb) == 0,
		      "%d bands: decoded pixels differ", nb);
		free(d);
		free(a);
		free(b);
		free(px);
	}
	CHECK_INT(vsimem_left(), 0);
	CASE_END("PNG grey, grey+alpha, RGB, RGBA: the colour type of each, "
	         "decoded by GDAL to the same pixels, the same bytes twice, "
	         "nothing left in /vsimem/");
}

static void case_webp(void)
{
	CASE_BEGIN();
	if (!GDALGetDriverByName("WEBP")) {
		CASE_END("# SKIP WebP: GDAL has no WEBP driver");
		return;
	}
	for (int nb = 1; nb <= 4; nb++) {
		unsigned char *px = pattern(nb, 5), *a = NULL, *b = NULL;
		size_t na = 0, n2 = 0;
		if (!CHECK(tileimage_encode(TILEIMAGE_WEBP, px, 256, 256, nb, 0, &a,
		                            &na) == 0, "%s", error_message()))
			break;
		tileimage_encode(TILEIMAGE_WEBP, px, 256, 256, nb, 0, &b, &n2);
		CHECK(na == n2 && memcmp(a, b, na) == 0, "two encodings differ");
		CHECK(na > 12 && memcmp(a, "RIFF", 4) == 0 &&
		      memcmp(a + 8, "WEBP", 4) == 0, "not a WebP");
		int got = 0;
		unsigned char *d = decode(a, na, &got);
		int want = nb < 3 ? nb + 2 : nb;
		CHECK_INT(got, want);
		long bad = 0;
		for (size_t p = 0; d && got == want && p < 256 * 256; p++)
			for (int k = 0; k < want; k++) {
				int src = nb < 3 ? (k < 3 ? 0 : 1) : k;
				unsigned char v = px[p * nb + src], g = d[p * want + k];
				/* Lossless keeps every visible pixel; where alpha is
				 * 0 the encoder may drop the colour. */
				int alpha = nb == 2 || nb == 4 ? px[p * nb + nb - 1] : 255;
				bad += v != g && (alpha != 0 || k == want - 1);
			}
		CHECK(d && bad == 0, "%d bands: %ld components differ after "
		      "lossless WebP", nb, bad);
		free(d);
		free(a);
		free(b);
		/* Lossy: the same bytes twice, pixels near. */
		tileimage_encode(TILEIMAGE_WEBP, px, 256, 256, nb, 90, &a, &na);
		tileimage_encode(TILEIMAGE_WEBP, px, 256, 256, nb, 90, &b, &n2);
		CHECK(a && b && na == n2 && memcmp(a, b, na) == 0,
		      "lossy: two encodings differ");
		free(a);
		free(b);
		free(px);
	}
	CHECK_INT(vsimem_left(), 0);
	CASE_END("WebP lossless: grey spread to RGB(A), RGB, RGBA decoded to "
	         "the same pixels; lossless and lossy the same bytes twice");
}

static void case_empty(void)
{
	CASE_BEGIN();
	unsigned char *px = calloc((size_t)256 * 256, 4);
	CHECK(tileimage_empty(px, 256, 256, 4), "all-transparent RGBA is empty");
	CHECK(tileimage_empty(px, 256, 256, 2), "all-transparent GA is empty");
	CHECK(!tileimage_empty(px, 256, 256, 3), "RGB is never empty");
	px[(size_t)(255 * 256 + 255) * 4 + 3] = 1;
	CHECK(!tileimage_empty(px, 256, 256, 4), "one opaque pixel");
	free(px);
	enum tileimage_format f;
	CHECK(tileimage_format_parse("webp", &f) == 0 && f == TILEIMAGE_WEBP, "webp");
	CHECK(tileimage_format_parse("jpeg", &f) != 0, "jpeg refused");
	CASE_END("empty ground: a tile with alpha, all 0; formats by name");
}

/* Tiles of a small pyramid, in the order z, y, x: zooms 0-3, at z2 and
 * z3 a block of them, one in every three left out. */
struct tile {
	int z;
	int64_t x, y;
	unsigned char data[40];
	size_t n;
};

static int pyramid(struct tile *t)
{
	int n = 0;
	for (int z = 0; z <= 3; z++) {
		int64_t m = (int64_t)1 << z;
		for (int64_t y = 0; y < m; y++)
			for (int64_t x = 0; x < m; x++) {
				if ((x + 2 * y + z) % 3 == 2 && z >= 2)
					continue;
				t[n].z = z;
				t[n].x = x;
				t[n].y = y;
				t[n].n = (size_t)snprintf((char *)t[n].data, sizeof t[n].data,
				                          "tile %d/%lld/%lld", z, (long long)x,
				                          (long long)y);
				n++;
			}
	}
	return n;
}

static const struct mbtiles_meta meta = {
	.name = "unit pyramid", .format = "png",
	.bounds = { -79.5, 43.25, -78.75, 44.125 },
	.minzoom = 0, .maxzoom = 3, .attribution = "heights: a test pattern",
	.description = "tiles of unit_mbtiles",
};

static int exists(const char *p)
{
	struct stat st;
	return stat(p, &st) == 0;
}

static char *slurp(const char *path, size_t *n)
{
	FILE *f = fopen(path, "rb");
	if (!f)
		return NULL;
	fseek(f, 0, SEEK_END);
	long len = ftell(f);
	fseek(f, 0, SEEK_SET);
	char *b = malloc((size_t)len + 1);
	*n = fread(b, 1, (size_t)len, f);
	fclose(f);
	return b;
}

static int sql_int(sqlite3 *db, const char *q)
{
	sqlite3_stmt *st;
	int v = -1;
	if (sqlite3_prepare_v2(db, q, -1, &st, NULL) == SQLITE_OK &&
	    sqlite3_step(st) == SQLITE_ROW)
		v = sqlite3_column_int(st, 0);
	sqlite3_finalize(st);
	return v;
}

static void case_mbtiles(void)
{
	char path[300];
	snprintf(path, sizeof path, "%s/one.mbtiles", dir);
	struct tile *t = malloc(sizeof *t * 100);
	int n = pyramid(t);
	CASE_BEGIN();
	/* A file already there keeps its bytes until the new one is done. */
	FILE *old = fopen(path, "w");
	fputs("old", old);
	fclose(old);
	struct mbtiles *mb = mbtiles_create(path, &meta);
	if (!CHECK(mb != NULL, "%s", error_message())) {
		free(t);
		return;
	}
	char tmp[400];
	snprintf(tmp, sizeof tmp, "%s", mbtiles_temp_path(mb));
	CHECK(strncmp(tmp, path, strlen(path)) == 0 && exists(tmp),
	      "the temporary %s is beside %s", tmp, path);
	for (int i = 0; i < n; i++)
		CHECK(mbtiles_put(mb, t[i].z, t[i].x, t[i].y, t[i].data, t[i].n) == 0,
		      "%s", error_message());
	size_t len = 0;
	char *b = slurp(path, &len);
	CHECK(b && len == 3 && memcmp(b, "old", 3) == 0, "PATH kept until close");
	free(b);
	CHECK(mbtiles_put(mb, 0, 0, 0, "x", 1) != 0 &&
	      strstr(error_message(), "written twice"), "%s", error_message());
	CHECK(mbtiles_put(mb, 2, 4, 0, "x", 1) != 0 &&
	      strstr(error_message(), "not a tile"), "%s", error_message());
	CHECK(mbtiles_close(mb) == 0, "%s", error_message());
	CHECK(!exists(tmp), "the temporary is gone");
	/* Read back with SQLite itself. */
	sqlite3 *db = NULL;
	sqlite3_open_v2(path, &db, SQLITE_OPEN_READONLY, NULL);
	CHECK_INT(sql_int(db, "PRAGMA application_id"), 0x4d504258);
	CHECK_INT(sql_int(db, "SELECT count(*) FROM tiles"), n);
	CHECK_INT(sql_int(db, "SELECT \"unique\" FROM pragma_index_list('tiles') "
	                      "WHERE name = 'tile_index'"), 1);
	CHECK_INT(sql_int(db, "SELECT count(*) FROM pragma_index_info('tile_index')"), 3);
	sqlite3_stmt *st;
	sqlite3_prepare_v2(db, "SELECT tile_data FROM tiles WHERE zoom_level = ? "
	                   "AND tile_column = ? AND tile_row = ?", -1, &st, NULL);
	long found = 0;
	for (int i = 0; i < n; i++) {
		sqlite3_reset(st);
		sqlite3_bind_int(st, 1, t[i].z);
		sqlite3_bind_int64(st, 2, t[i].x);
		sqlite3_bind_int64(st, 3, (1 << t[i].z) - 1 - t[i].y);  /* TMS */
		if (sqlite3_step(st) == SQLITE_ROW &&
		    (size_t)sqlite3_column_bytes(st, 0) == t[i].n &&
		    memcmp(sqlite3_column_blob(st, 0), t[i].data, t[i].n) == 0)
			found++;
	}
	sqlite3_finalize(st);
	CHECK(found == n, "%ld of %d tiles at tile_row = 2^z - 1 - y", found, n);
	static const char *const want[][2] = {
		{ "name", "unit pyramid" }, { "format", "png" },
		{ "bounds", "-79.500000000,43.250000000,-78.750000000,44.125000000" },
		{ "center", "-79.125000000,43.687500000,0" },
		{ "minzoom", "0" }, { "maxzoom", "3" }, { "type", "overlay" },
		{ "attribution", "heights: a test pattern" },
		{ "description", "tiles of unit_mbtiles" },
	};
	sqlite3_prepare_v2(db, "SELECT name, value FROM metadata", -1, &st, NULL);
	int rows = 0;
	while (sqlite3_step(st) == SQLITE_ROW) {
		const char *k = (const char *)sqlite3_column_text(st, 0);
		const char *v = (const char *)sqlite3_column_text(st, 1);
		CHECK(rows < 9 && strcmp(k, want[rows][0]) == 0 &&
		      strcmp(v, want[rows][1]) == 0, "metadata row %d: %s = %s",
		      rows, k, v);
		rows++;
	}
	sqlite3_finalize(st);
	CHECK_INT(rows, 9);
	sqlite3_close(db);
	struct mbtiles_meta m;
	char buf[1024];
	CHECK(mbtiles_read_meta(path, &m, buf, sizeof buf) == 0, "%s", error_message());
	CHECK(strcmp(m.name, "unit pyramid") == 0 && m.minzoom == 0 &&
	      m.maxzoom == 3 && m.bounds[2] == -78.75, "read back");
	free(t);
	CASE_END("MBTiles: %d tiles at tile_row = 2^z - 1 - y, unique tile_index "
	         "on 3 columns, application_id 0x4d504258, metadata rows in "
	         "order, written beside the path and renamed at the end", n);
}

static void case_abort(void)
{
	char path[300];
	snprintf(path, sizeof path, "%s/aborted.mbtiles", dir);
	CASE_BEGIN();
	struct mbtiles *mb = mbtiles_create(path, &meta);
	char tmp[400];
	snprintf(tmp, sizeof tmp, "%s", mb ? mbtiles_temp_path(mb) : "");
	if (mb)
		mbtiles_put(mb, 0, 0, 0, "t", 1);
	mbtiles_abort(mb);
	CHECK(!exists(path) && !exists(tmp), "nothing left after abort");
	snprintf(path, sizeof path, "%s/no/such/dir/x.mbtiles", dir);
	CHECK(mbtiles_create(path, &meta) == NULL &&
	      strstr(error_message(), "cannot create"), "%s", error_message());
	struct mbtiles_meta bad = meta;
	bad.minzoom = 4;
	snprintf(path, sizeof path, "%s/bad.mbtiles", dir);
	CHECK(mbtiles_create(path, &bad) == NULL && !exists(path),
	      "zooms 4-3 refused");
	CASE_END("abort leaves neither the file nor its temporary; errors for "
	         "a missing folder and reversed zooms");
}

/* Write tiles T[A..B) with metadata M into PATH. */
static int write_part(const char *path, const struct mbtiles_meta *m,
                      const struct tile *t, const int *pick, int n)
{
	struct mbtiles *mb = mbtiles_create(path, m);
	if (!mb)
		return -1;
	for (int i = 0; i < n; i++)
		if (mbtiles_put(mb, t[pick[i]].z, t[pick[i]].x, t[pick[i]].y,
		                t[pick[i]].data, t[pick[i]].n) != 0) {
			mbtiles_abort(mb);
			return -1;
		}
	return mbtiles_close(mb);
}

static void case_merge(void)
{
	struct tile *t = malloc(sizeof *t * 100);
	int n = pyramid(t);
	int *all = malloc(sizeof(int) * n), *pa = malloc(sizeof(int) * n);
	int *pb = malloc(sizeof(int) * n), *pc = malloc(sizeof(int) * n);
	int na = 0, nb = 0, nc = 0, shared = -1;
	for (int i = 0; i < n; i++) {
		all[i] = i;
		if (t[i].z < 2)
			pa[na++] = i;
		else if (t[i].z == 2 && t[i].x < 2)
			pb[nb++] = i;
		else
			pc[nc++] = i;
		/* One tile in two parts, the same bytes. */
		if (t[i].z == 2 && t[i].x == 2 && t[i].y == 0)
			pb[nb++] = shared = i;
	}
	char one[300], a[300], b[300], c[300], out[300], bad[300];
	snprintf(one, sizeof one, "%s/single.mbtiles", dir);
	snprintf(a, sizeof a, "%s/part-a.mbtiles", dir);
	snprintf(b, sizeof b, "%s/part-b.mbtiles", dir);
	snprintf(c, sizeof c, "%s/part-c.mbtiles", dir);
	snprintf(out, sizeof out, "%s/merged.mbtiles", dir);
	snprintf(bad, sizeof bad, "%s/bad.mbtiles", dir);
	struct mbtiles_meta ma = meta, mb = meta, mc = meta;
	ma.maxzoom = 1;
	mb.minzoom = mb.maxzoom = 2;
	mb.bounds[2] = -79.0;
	mc.minzoom = 2;
	mc.bounds[0] = -79.25;
	CASE_BEGIN();
	CHECK(write_part(one, &meta, t, all, n) == 0, "%s", error_message());
	CHECK(write_part(a, &ma, t, pa, na) == 0, "%s", error_message());
	CHECK(write_part(b, &mb, t, pb, nb) == 0, "%s", error_message());
	CHECK(write_part(c, &mc, t, pc, nc) == 0, "%s", error_message());
	const char *parts[] = { c, a, b };
	CHECK(mbtiles_merge(out, parts, 3) == 0, "%s", error_message());
	size_t l1 = 0, l2 = 0;
	char *s1 = slurp(one, &l1), *s2 = slurp(out, &l2);
	CHECK(s1 && s2 && l1 == l2 && memcmp(s1, s2, l1) == 0,
	      "merged (%zu bytes) and single run (%zu bytes) differ", l2, l1);
	free(s1);
	free(s2);
	/* A tile that differs between parts, and formats that differ. */
	t[shared].data[0] = 'T';
	CHECK(write_part(b, &mb, t, pb, nb) == 0, "%s", error_message());
	CHECK(mbtiles_merge(bad, parts, 3) != 0 &&
	      strstr(error_message(), "different tiles 2/2/0") && !exists(bad),
	      "%s", error_message());
	mb.format = "webp";
	write_part(b, &mb, t, pb, nb);
	CHECK(mbtiles_merge(bad, parts, 3) != 0 &&
	      strstr(error_message(), "one format") && !exists(bad), "%s",
	      error_message());
	const char *missing[] = { a, "/nonexistent/x.mbtiles" };
	CHECK(mbtiles_merge(bad, missing, 2) != 0 && !exists(bad), "missing part");
	free(t);
	free(all);
	free(pa);
	free(pb);
	free(pc);
	CASE_END("merge: 3 parts given out of order (one tile in two of them) "
	         "give the single run's bytes, bounds and zooms united; parts "
	         "that disagree on a tile or the format are refused, nothing "
	         "written");
}

static void case_xyzdir(void)
{
	char root[300], p[400];
	snprintf(root, sizeof root, "%s/xyz/", dir);
	struct tile *t = malloc(sizeof *t * 100);
	int n = pyramid(t);
	struct mbtiles_meta m = meta;
	CASE_BEGIN();
	struct tileout *o = tileout_create(root, &m);
	CHECK(o && tileout_temp_path(o) == NULL, "a folder");
	for (int i = 0; o && i < n; i++)
		CHECK(tileout_put(o, t[i].z, t[i].x, t[i].y, t[i].data, t[i].n) == 0,
		      "%s", error_message());
	if (o)
		CHECK(tileout_close(o) == 0, "%s", error_message());
	long good = 0;
	for (int i = 0; i < n; i++) {
		char full[700];
		snprintf(full, sizeof full, "%s/xyz/%d/%lld/%lld.png", dir, t[i].z,
		         (long long)t[i].x, (long long)t[i].y);
		size_t len = 0;
		char *b = slurp(full, &len);
		good += b && len == t[i].n && memcmp(b, t[i].data, len) == 0;
		free(b);
	}
	CHECK(good == n, "%ld of %d tile files hold their tile", good, n);
	snprintf(p, sizeof p, "%s/xyz/2/1", dir);
	char **l = VSIReadDir(p);
	int files = 0, want = 0;
	for (char **q = l; q && *q; q++)
		files += (*q)[0] != '.';
	CSLDestroy(l);
	for (int i = 0; i < n; i++)
		want += t[i].z == 2 && t[i].x == 1;
	CHECK_INT(files, want);   /* no temporaries beside the tiles */
	CHECK(tileout_is_mbtiles("a/b.MBTiles") && !tileout_is_mbtiles("x.mbtiles/") &&
	      !tileout_is_mbtiles(".mbtiles"), "names");
	struct xyzdir *d = xyzdir_create(root, "png");
	CHECK(d && xyzdir_put(d, 1, 2, 0, "x", 1) != 0, "1/2/0 is not a tile");
	xyzdir_close(d);
	free(t);
	CASE_END("XYZ folder: %d tiles at {z}/{x}/{y}.png, no temporaries left; "
	         "the output is MBTiles by its name", n);
}

int main(void)
{
	GDALAllRegister();
	snprintf(dir, sizeof dir, "%s/unit_mbtiles.XXXXXX",
	         getenv("TMPDIR") ? getenv("TMPDIR") : "/tmp");
	if (!mkdtemp(dir)) {
		printf("# mkdtemp: %s\n", strerror(errno));
		return 1;
	}
	case_png();
	case_webp();
	case_empty();
	case_mbtiles();
	case_abort();
	case_merge();
	case_xyzdir();
	char cmd[300];
	snprintf(cmd, sizeof cmd, "rm -rf '%s'", dir);
	if (system(cmd) != 0)
		printf("# could not remove %s\n", dir);
	return unit_exit();
}
