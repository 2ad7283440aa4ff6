/* tileout.c - an MBTiles file or an XYZ folder, chosen by the name. */
#include <stdlib.h>
#include <string.h>
#include <strings.h>

#include "exshade.h"
#include "tileout.h"
#include "xyzdir.h"

struct tileout {
	struct mbtiles *mb;
	struct xyzdir *dir;
};

bool tileout_is_mbtiles(const char *path)
{
	size_t n = strlen(path), k = strlen(".mbtiles");
	return n > k && strcasecmp(path + n - k, ".mbtiles") == 0;
}

struct tileout *tileout_create(const char *path, const struct mbtiles_meta *m)
{
	struct tileout *t = calloc(1, sizeof *t);
	if (!t) {
		error_set("out of memory");
		return NULL;
	}
	if (tileout_is_mbtiles(path))
		t->mb = mbtiles_create(path, m);
	else
		t->dir = xyzdir_create(path, m->format);
	if (!t->mb && !t->dir) {
		free(t);
		return NULL;
	}
	return t;
}

int tileout_put(struct tileout *t, int z, int64_t x, int64_t y,
                const void *data, size_t n)
{
	return t->mb ? mbtiles_put(t->mb, z, x, y, data, n)
	             : xyzdir_put(t->dir, z, x, y, data, n);
}

int tileout_close(struct tileout *t)
{
	int rc = 0;
	if (t->mb)
		rc = mbtiles_close(t->mb);
	else
		xyzdir_close(t->dir);
	free(t);
	return rc;
}

void tileout_abort(struct tileout *t)
{
	if (!t)
		return;
	if (t->mb)
		mbtiles_abort(t->mb);
	else
		xyzdir_close(t->dir);
	free(t);
}

const char *tileout_temp_path(const struct tileout *t)
{
	return t->mb ? mbtiles_temp_path(t->mb) : NULL;
}
