/* mbtiles.c - MBTiles 1.3 files written and joined with SQLite. */
#include <errno.h>
#include <fcntl.h>
#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include <sqlite3.h>

#include "exshade.h"
#include "mbtiles.h"

#define MAX_ZOOM 30

struct mbtiles {
	sqlite3 *db;
	sqlite3_stmt *put;
	char *path, *tmp;
};

/* The schema and the settings of a file written once: no journal (a
 * failed file is removed, never rolled back), no syncs until the end,
 * one transaction for the whole file. */
static const char schema[] =
	"PRAGMA page_size = 4096;"
	"PRAGMA journal_mode = OFF;"
	"PRAGMA synchronous = OFF;"
	"PRAGMA locking_mode = EXCLUSIVE;"
	"PRAGMA application_id = 1297105496;"   /* 0x4d504258, "MPBX" */
	"CREATE TABLE metadata (name text, value text);"
	"CREATE UNIQUE INDEX name ON metadata (name);"
	"CREATE TABLE tiles (zoom_level integer, tile_column integer, "
	"tile_row integer, tile_data blob);"
	"CREATE UNIQUE INDEX tile_index ON tiles "
	"(zoom_level, tile_column, tile_row);"
	"BEGIN;";

static int sql_error(sqlite3 *db, const char *path, const char *what)
{
	error_set("%s: %s: %s", path, what, db ? sqlite3_errmsg(db)
	                                       : "out of memory");
	return -1;
}

/* A new empty file beside PATH, PATH.tmp-PID-N, its name malloc'd. */
static char *temp_file(const char *path)
{
	size_t n = strlen(path) + 48;
	char *tmp = malloc(n);
	if (!tmp) {
		error_set("out of memory");
		return NULL;
	}
	for (int k = 0; k < 1000; k++) {
		snprintf(tmp, n, "%s.tmp-%ld-%d", path, (long)getpid(), k);
		int fd = open(tmp, O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
		if (fd >= 0) {
			close(fd);
			return tmp;
		}
		if (errno != EEXIST)
			break;
	}
	error_set("%s: cannot create: %s", tmp, strerror(errno));
	free(tmp);
	return NULL;
}

static void mb_free(struct mbtiles *mb)
{
	if (!mb)
		return;
	sqlite3_finalize(mb->put);
	sqlite3_close(mb->db);
	free(mb->path);
	free(mb->tmp);
	free(mb);
}

void mbtiles_abort(struct mbtiles *mb)
{
	if (!mb)
		return;
	sqlite3_finalize(mb->put);
	mb->put = NULL;
	sqlite3_close(mb->db);
	mb->db = NULL;
	if (mb->tmp)
		unlink(mb->tmp);
	mb_free(mb);
}

const char *mbtiles_temp_path(const struct mbtiles *mb)
{
	return mb->tmp;
}

/* One metadata row. */
static int put_meta(struct mbtiles *mb, sqlite3_stmt *st, const char *name,
                    const char *value)
{
	sqlite3_reset(st);
	if (sqlite3_bind_text(st, 1, name, -1, SQLITE_STATIC) != SQLITE_OK ||
	    sqlite3_bind_text(st, 2, value, -1, SQLITE_STATIC) != SQLITE_OK ||
	    sqlite3_step(st) != SQLITE_DONE)
		return sql_error(mb->db, mb->tmp, "metadata not written");
	return 0;
}

static int write_meta(struct mbtiles *mb, const struct mbtiles_meta *m)
{
	sqlite3_stmt *st = NULL;
	if (sqlite3_prepare_v2(mb->db, "INSERT INTO metadata VALUES (?, ?)", -1,
	                       &st, NULL) != SQLITE_OK)
		return sql_error(mb->db, mb->tmp, "metadata not written");
	const double *mb4 = m->bounds;
	char bounds[160], center[120], zmin[16], zmax[16];
	snprintf(bounds, sizeof bounds, "%.9f,%.9f,%.9f,%.9f", mb4[0], mb4[1],
	         mb4[2], mb4[3]);
	/* The centre from the bounds as written, so that a file made from
	 * files (mbtiles_merge, which reads them back) has the same centre. */
	double b[4];
	if (sscanf(bounds, "%lf,%lf,%lf,%lf", &b[0], &b[1], &b[2], &b[3]) != 4)
		memcpy(b, mb4, sizeof b);
	snprintf(center, sizeof center, "%.9f,%.9f,%d", (b[0] + b[2]) / 2,
	         (b[1] + b[3]) / 2, m->minzoom);
	snprintf(zmin, sizeof zmin, "%d", m->minzoom);
	snprintf(zmax, sizeof zmax, "%d", m->maxzoom);
	const char *rows[][2] = {
		{ "name", m->name },
		{ "format", m->format },
		{ "bounds", bounds },
		{ "center", center },
		{ "minzoom", zmin },
		{ "maxzoom", zmax },
		{ "type", m->type ? m->type : "overlay" },
		{ "attribution", m->attribution },
		{ "description", m->description },
		{ "version", m->version },
	};
	int rc = 0;
	for (size_t i = 0; rc == 0 && i < sizeof rows / sizeof rows[0]; i++)
		if (rows[i][1])
			rc = put_meta(mb, st, rows[i][0], rows[i][1]);
	sqlite3_finalize(st);
	return rc;
}

struct mbtiles *mbtiles_create(const char *path, const struct mbtiles_meta *m)
{
	if (!m->name || !m->format) {
		error_set("%s: MBTiles needs a name and a format", path);
		return NULL;
	}
	if (m->minzoom < 0 || m->maxzoom > MAX_ZOOM || m->minzoom > m->maxzoom) {
		error_set("%s: zooms %d-%d: 0 to %d, the first at most the last",
		          path, m->minzoom, m->maxzoom, MAX_ZOOM);
		return NULL;
	}
	struct mbtiles *mb = calloc(1, sizeof *mb);
	if (!mb || !(mb->path = strdup(path))) {
		free(mb);
		error_set("out of memory");
		return NULL;
	}
	if (!(mb->tmp = temp_file(path))) {
		mb_free(mb);
		return NULL;
	}
	if (sqlite3_open_v2(mb->tmp, &mb->db, SQLITE_OPEN_READWRITE, NULL) !=
	    SQLITE_OK) {
		sql_error(mb->db, mb->tmp, "cannot open");
		goto fail;
	}
	if (sqlite3_exec(mb->db, schema, NULL, NULL, NULL) != SQLITE_OK) {
		sql_error(mb->db, mb->tmp, "cannot make the tables");
		goto fail;
	}
	if (write_meta(mb, m) != 0)
		goto fail;
	if (sqlite3_prepare_v2(mb->db, "INSERT INTO tiles VALUES (?, ?, ?, ?)",
	                       -1, &mb->put, NULL) != SQLITE_OK) {
		sql_error(mb->db, mb->tmp, "cannot write tiles");
		goto fail;
	}
	return mb;
fail:
	mbtiles_abort(mb);
	return NULL;
}

int mbtiles_put(struct mbtiles *mb, int z, int64_t x, int64_t y,
                const void *data, size_t n)
{
	if (z < 0 || z > MAX_ZOOM || x < 0 || y < 0 || x >> z || y >> z) {
		error_set("%s: tile %d/%lld/%lld is not a tile of zoom %d", mb->path,
		          z, (long long)x, (long long)y, z);
		return -1;
	}
	int64_t row = ((int64_t)1 << z) - 1 - y;   /* XYZ to TMS */
	sqlite3_stmt *st = mb->put;
	sqlite3_reset(st);
	int rc = sqlite3_bind_int(st, 1, z);
	if (rc == SQLITE_OK)
		rc = sqlite3_bind_int64(st, 2, x);
	if (rc == SQLITE_OK)
		rc = sqlite3_bind_int64(st, 3, row);
	if (rc == SQLITE_OK)
		rc = sqlite3_bind_blob64(st, 4, data, (sqlite3_uint64)n,
		                         SQLITE_STATIC);
	if (rc == SQLITE_OK)
		rc = sqlite3_step(st);
	sqlite3_clear_bindings(st);
	if (rc == SQLITE_DONE)
		return 0;
	if (rc == SQLITE_CONSTRAINT) {
		error_set("%s: tile %d/%lld/%lld written twice", mb->path, z,
		          (long long)x, (long long)y);
		return -1;
	}
	return sql_error(mb->db, mb->tmp, "tile not written");
}

int mbtiles_close(struct mbtiles *mb)
{
	sqlite3_finalize(mb->put);
	mb->put = NULL;
	if (sqlite3_exec(mb->db, "COMMIT;", NULL, NULL, NULL) != SQLITE_OK) {
		sql_error(mb->db, mb->tmp, "cannot finish the file");
		mbtiles_abort(mb);
		return -1;
	}
	if (sqlite3_close(mb->db) != SQLITE_OK) {
		sql_error(mb->db, mb->tmp, "cannot close");
		mb->db = NULL;
		mbtiles_abort(mb);
		return -1;
	}
	mb->db = NULL;
	/* On disk before it takes PATH's name. */
	int fd = open(mb->tmp, O_RDONLY | O_CLOEXEC);
	if (fd < 0 || fsync(fd) != 0 || close(fd) != 0 ||
	    rename(mb->tmp, mb->path) != 0) {
		error_set("%s: cannot write: %s", mb->path, strerror(errno));
		if (fd >= 0)
			close(fd);
		mbtiles_abort(mb);
		return -1;
	}
	free(mb->tmp);
	mb->tmp = NULL;
	mb_free(mb);
	return 0;
}

/* A copy of string S into the buffer at *BUF (*LEFT bytes), or NULL. */
static const char *keep(const unsigned char *s, char **buf, size_t *left)
{
	size_t n = strlen((const char *)s) + 1;
	if (n > *left)
		return NULL;
	char *p = memcpy(*buf, s, n);
	*buf += n;
	*left -= n;
	return p;
}

/* Open the MBTiles file PATH read-only. */
static sqlite3 *open_part(const char *path)
{
	sqlite3 *db = NULL;
	if (access(path, R_OK) != 0) {
		error_set("%s: %s", path, strerror(errno));
		return NULL;
	}
	if (sqlite3_open_v2(path, &db, SQLITE_OPEN_READONLY, NULL) != SQLITE_OK) {
		sql_error(db, path, "cannot open");
		sqlite3_close(db);
		return NULL;
	}
	return db;
}

int mbtiles_read_meta(const char *path, struct mbtiles_meta *m, char *buf,
                      size_t size)
{
	memset(m, 0, sizeof *m);
	sqlite3 *db = open_part(path);
	if (!db)
		return -1;
	sqlite3_stmt *st = NULL;
	int rc = -1;
	bool bounds = false, zmin = false, zmax = false;
	if (sqlite3_prepare_v2(db, "SELECT name, value FROM metadata", -1, &st,
	                       NULL) != SQLITE_OK) {
		error_set("%s: not an MBTiles file: %s", path, sqlite3_errmsg(db));
		goto done;
	}
	int step;
	while ((step = sqlite3_step(st)) == SQLITE_ROW) {
		const unsigned char *k = sqlite3_column_text(st, 0);
		const unsigned char *v = sqlite3_column_text(st, 1);
		if (!k || !v)
			continue;
		const char *key = (const char *)k, **dst = NULL;
		if (strcmp(key, "bounds") == 0)
			bounds = sscanf((const char *)v, "%lf,%lf,%lf,%lf", &m->bounds[0],
			                &m->bounds[1], &m->bounds[2], &m->bounds[3]) == 4;
		else if (strcmp(key, "minzoom") == 0)
			zmin = sscanf((const char *)v, "%d", &m->minzoom) == 1;
		else if (strcmp(key, "maxzoom") == 0)
			zmax = sscanf((const char *)v, "%d", &m->maxzoom) == 1;
		else if (strcmp(key, "name") == 0)
			dst = &m->name;
		else if (strcmp(key, "format") == 0)
			dst = &m->format;
		else if (strcmp(key, "type") == 0)
			dst = &m->type;
		else if (strcmp(key, "attribution") == 0)
			dst = &m->attribution;
		else if (strcmp(key, "description") == 0)
			dst = &m->description;
		else if (strcmp(key, "version") == 0)
			dst = &m->version;
		if (dst && !(*dst = keep(v, &buf, &size))) {
			error_set("%s: metadata '%s' too long", path, key);
			goto done;
		}
	}
	if (step != SQLITE_DONE) {
		sql_error(db, path, "cannot read the metadata");
		goto done;
	}
	if (!m->name || !m->format || !bounds || !zmin || !zmax) {
		error_set("%s: the MBTiles metadata lacks %s", path,
		          !m->name ? "name" : !m->format ? "format"
		          : !bounds ? "bounds" : !zmin ? "minzoom" : "maxzoom");
		goto done;
	}
	rc = 0;
done:
	sqlite3_finalize(st);
	sqlite3_close(db);
	return rc;
}

/* A part being read in the order zoom, y, x. */
struct part {
	const char *path;
	sqlite3 *db;
	sqlite3_stmt *st;
	int z;
	int64_t x, y;
};

/* Step part P to its next tile: 1, 0 at its end, -1 on error. */
static int part_next(struct part *p)
{
	int rc = sqlite3_step(p->st);
	if (rc == SQLITE_DONE)
		return 0;
	if (rc != SQLITE_ROW)
		return sql_error(p->db, p->path, "cannot read the tiles");
	p->z = sqlite3_column_int(p->st, 0);
	p->x = sqlite3_column_int64(p->st, 1);
	int64_t row = sqlite3_column_int64(p->st, 2);
	if (p->z < 0 || p->z > MAX_ZOOM) {
		error_set("%s: a tile of zoom %d", p->path, p->z);
		return -1;
	}
	p->y = ((int64_t)1 << p->z) - 1 - row;
	return 1;
}

static bool part_before(const struct part *a, const struct part *b)
{
	if (a->z != b->z)
		return a->z < b->z;
	if (a->y != b->y)
		return a->y < b->y;
	return a->x < b->x;
}

static bool same_tile(const struct part *a, const struct part *b)
{
	return a->z == b->z && a->y == b->y && a->x == b->x;
}

/* A binary min-heap of the parts that have a tile left. */
static void heap_down(struct part **h, int n, int i)
{
	for (;;) {
		int l = 2 * i + 1, r = l + 1, m = i;
		if (l < n && part_before(h[l], h[m]))
			m = l;
		if (r < n && part_before(h[r], h[m]))
			m = r;
		if (m == i)
			return;
		struct part *t = h[i];
		h[i] = h[m];
		h[m] = t;
		i = m;
	}
}

/* Advance the heap's top: stepped and sifted, or dropped at its end. */
static int heap_advance(struct part **h, int *n)
{
	int rc = part_next(h[0]);
	if (rc < 0)
		return -1;
	if (rc == 0)
		h[0] = h[--*n];
	heap_down(h, *n, 0);
	return 0;
}

/* The united metadata of the N parts into *U, strings in BUF. */
static int unite_meta(const char *const *parts, int n, struct mbtiles_meta *u,
                      char *buf, size_t size)
{
	char other[4096];
	if (mbtiles_read_meta(parts[0], u, buf, size) != 0)
		return -1;
	for (int i = 1; i < n; i++) {
		struct mbtiles_meta m;
		if (mbtiles_read_meta(parts[i], &m, other, sizeof other) != 0)
			return -1;
		if (strcmp(m.format, u->format) != 0) {
			error_set("%s: tiles in %s, %s's in %s: parts of one pyramid "
			          "have one format", parts[i], m.format, parts[0],
			          u->format);
			return -1;
		}
		/* Parts of one pyramid have one name and one description (which
		 * says how the tiles were made). */
		bool same_desc = (!m.description && !u->description) ||
		                 (m.description && u->description &&
		                  strcmp(m.description, u->description) == 0);
		if (strcmp(m.name, u->name) != 0 || !same_desc) {
			error_set("%s: a part of another pyramid than %s (%s '%s', "
			          "not '%s')", parts[i], parts[0],
			          strcmp(m.name, u->name) != 0 ? "name" : "description",
			          strcmp(m.name, u->name) != 0 ? m.name
			          : m.description ? m.description : "",
			          strcmp(m.name, u->name) != 0 ? u->name
			          : u->description ? u->description : "");
			return -1;
		}
		u->bounds[0] = m.bounds[0] < u->bounds[0] ? m.bounds[0] : u->bounds[0];
		u->bounds[1] = m.bounds[1] < u->bounds[1] ? m.bounds[1] : u->bounds[1];
		u->bounds[2] = m.bounds[2] > u->bounds[2] ? m.bounds[2] : u->bounds[2];
		u->bounds[3] = m.bounds[3] > u->bounds[3] ? m.bounds[3] : u->bounds[3];
		u->minzoom = m.minzoom < u->minzoom ? m.minzoom : u->minzoom;
		u->maxzoom = m.maxzoom > u->maxzoom ? m.maxzoom : u->maxzoom;
	}
	return 0;
}

int mbtiles_merge(const char *out, const char *const *parts, int n)
{
	return mbtiles_merge_to(out, parts, n, NULL, NULL);
}

int mbtiles_merge_to(const char *out, const char *const *parts, int n,
                     void (*started)(const char *temp, void *arg), void *arg)
{
	if (n < 1) {
		error_set("%s: no parts to merge", out);
		return -1;
	}
	char buf[4096];
	struct mbtiles_meta u;
	if (unite_meta(parts, n, &u, buf, sizeof buf) != 0)
		return -1;
	struct part *ps = calloc((size_t)n, sizeof *ps);
	struct part **heap = calloc((size_t)n, sizeof *heap);
	struct mbtiles *mb = NULL;
	int rc = -1, live = 0;
	if (!ps || !heap) {
		error_set("out of memory");
		goto done;
	}
	for (int i = 0; i < n; i++) {
		ps[i].path = parts[i];
		if (!(ps[i].db = open_part(parts[i])))
			goto done;
		if (sqlite3_prepare_v2(ps[i].db,
		                       "SELECT zoom_level, tile_column, tile_row, "
		                       "tile_data FROM tiles ORDER BY zoom_level, "
		                       "tile_row DESC, tile_column", -1, &ps[i].st,
		                       NULL) != SQLITE_OK) {
			sql_error(ps[i].db, parts[i], "not an MBTiles file");
			goto done;
		}
		int r = part_next(&ps[i]);
		if (r < 0)
			goto done;
		if (r > 0)
			heap[live++] = &ps[i];
	}
	for (int i = live / 2 - 1; i >= 0; i--)
		heap_down(heap, live, i);
	if (!(mb = mbtiles_create(out, &u)))
		goto done;
	if (started)
		started(mbtiles_temp_path(mb), arg);
	while (live > 0) {
		struct part *p = heap[0];
		const void *data = sqlite3_column_blob(p->st, 3);
		size_t len = (size_t)sqlite3_column_bytes(p->st, 3);
		if (mbtiles_put(mb, p->z, p->x, p->y, data, len) != 0)
			goto done;
		/* Take P out of the way and drop the same tile from the
		 * others, which must hold the same bytes. */
		heap[0] = heap[--live];
		heap_down(heap, live, 0);
		while (live > 0 && same_tile(heap[0], p)) {
			struct part *q = heap[0];
			size_t ql = (size_t)sqlite3_column_bytes(q->st, 3);
			const void *qd = sqlite3_column_blob(q->st, 3);
			if (ql != len || (len && memcmp(qd, data, len) != 0)) {
				error_set("%s and %s hold different tiles %d/%lld/%lld",
				          p->path, q->path, p->z, (long long)p->x,
				          (long long)p->y);
				goto done;
			}
			if (heap_advance(heap, &live) != 0)
				goto done;
		}
		int r = part_next(p);
		if (r < 0)
			goto done;
		if (r > 0) {
			/* Back in at the bottom, sifted up. */
			int i = live++;
			heap[i] = p;
			while (i > 0 && part_before(heap[i], heap[(i - 1) / 2])) {
				struct part *t = heap[i];
				heap[i] = heap[(i - 1) / 2];
				heap[(i - 1) / 2] = t;
				i = (i - 1) / 2;
			}
		}
	}
	rc = mbtiles_close(mb);
	mb = NULL;
done:
	if (mb)
		mbtiles_abort(mb);
	for (int i = 0; ps && i < n; i++) {
		sqlite3_finalize(ps[i].st);
		sqlite3_close(ps[i].db);
	}
	free(ps);
	free(heap);
	return rc;
}
