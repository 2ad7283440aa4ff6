/* xyzdir.c - web map tiles as files DIR/{z}/{x}/{y}.EXT. */
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "exshade.h"
#include "xyzdir.h"

struct xyzdir {
	char *dir, *ext;
	char *path;            /* room for DIR/z/x/y.EXT.tmp-PID */
	size_t size;
	int z;                 /* the folder made last, DIR/z/x */
	int64_t x;
};

/* mkdir -p of PATH (modified in place and restored). */
static int make_dirs(char *path)
{
	for (char *p = path + 1;; p++) {
		if (*p != '/' && *p != '\0')
			continue;
		char c = *p;
		*p = '\0';
		int rc = mkdir(path, 0777);
		int e = errno;
		*p = c;
		if (rc != 0 && e != EEXIST) {
			*p = '\0';
			error_set("%s: cannot make the folder: %s", path, strerror(e));
			*p = c;
			return -1;
		}
		if (c == '\0')
			return 0;
	}
}

struct xyzdir *xyzdir_create(const char *dir, const char *ext)
{
	struct xyzdir *d = calloc(1, sizeof *d);
	if (!d || !(d->dir = strdup(dir)) || !(d->ext = strdup(ext))) {
		if (d)
			free(d->dir);
		free(d);
		error_set("out of memory");
		return NULL;
	}
	/* Without its trailing slashes ("out/" is "out"). */
	size_t n = strlen(d->dir);
	while (n > 1 && d->dir[n - 1] == '/')
		d->dir[--n] = '\0';
	/* DIR/z/x/y.EXT, then its temporary DIR/z/x/y.EXT.tmp-PID after it. */
	d->size = 2 * (n + strlen(ext)) + 160;
	d->z = -1;
	if (!(d->path = malloc(d->size))) {
		xyzdir_close(d);
		error_set("out of memory");
		return NULL;
	}
	snprintf(d->path, d->size, "%s", d->dir);
	if (make_dirs(d->path) != 0) {
		xyzdir_close(d);
		return NULL;
	}
	struct stat st;
	if (stat(d->dir, &st) != 0 || !S_ISDIR(st.st_mode)) {
		error_set("%s: not a folder", d->dir);
		xyzdir_close(d);
		return NULL;
	}
	return d;
}

int xyzdir_put(struct xyzdir *d, int z, int64_t x, int64_t y,
               const void *data, size_t n)
{
	if (z < 0 || z > 30 || x < 0 || y < 0 || x >> z || y >> z) {
		error_set("%s: tile %d/%lld/%lld is not a tile of zoom %d", d->dir, z,
		          (long long)x, (long long)y, z);
		return -1;
	}
	if (z != d->z || x != d->x) {
		snprintf(d->path, d->size, "%s/%d/%lld", d->dir, z, (long long)x);
		if (make_dirs(d->path) != 0)
			return -1;
		d->z = z;
		d->x = x;
	}
	int k = snprintf(d->path, d->size, "%s/%d/%lld/%lld.%s", d->dir, z,
	                 (long long)x, (long long)y, d->ext);
	char *tmp = d->path + k + 1;
	snprintf(tmp, d->size - (size_t)k - 1, "%s.tmp-%ld", d->path,
	         (long)getpid());
	FILE *f = fopen(tmp, "wb");
	if (!f) {
		error_set("%s: cannot write: %s", tmp, strerror(errno));
		return -1;
	}
	size_t w = fwrite(data, 1, n, f);
	int e = errno;
	if (fclose(f) != 0 && w == n) {
		w = 0;
		e = errno;
	}
	if (w != n || rename(tmp, d->path) != 0) {
		if (w == n)
			e = errno;
		unlink(tmp);
		error_set("%s: cannot write: %s", d->path, strerror(e));
		return -1;
	}
	return 0;
}

void xyzdir_close(struct xyzdir *d)
{
	if (!d)
		return;
	free(d->dir);
	free(d->ext);
	free(d->path);
	free(d);
}
