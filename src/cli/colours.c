/* colours.c - loading the colour maps of the command line.
 *
 * NAME|FILE: a built-in's name means the built-in (write ./gray for a file
 * called gray); anything else is a file.  Shading maps are indexed by the
 * shading level, so their "%" entries are percentages of 0..1; the tint
 * is indexed by height, its "%" entries are percentages of the DEM's
 * range (its whole band, not the window, so that tiles agree), as in
 * gdaldem color-relief. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "colours.h"
#include "exshade.h"

/* Whether the tint file has "%" entries (then the DEM's range is
 * needed).  A file that cannot be read says no: colormap_read() then
 * reports why. */
static bool file_has_percent(const char *path)
{
	FILE *f = fopen(path, "rb");
	if (!f)
		return false;
	char *buf = malloc(COLORMAP_MAX_BYTES);
	size_t n = buf ? fread(buf, 1, COLORMAP_MAX_BYTES, f) : 0;
	fclose(f);
	bool yes = buf && colormap_has_percent(buf, n);
	free(buf);
	return yes;
}

static bool is_builtin(struct colormap *(*make)(const char *, double),
                       const char *name)
{
	struct colormap *m = make(name, 1.0);
	colormap_free(m);
	return m != NULL;
}

static struct colormap *load_1d(const char *arg, double gamma)
{
	if (is_builtin(colormap_builtin, arg))
		return colormap_builtin(arg, gamma);
	if (access(arg, F_OK) != 0) {
		error_set("--colormap %s: no such file, nor a built-in map (gray, "
		          "gamma, gooch)", arg);
		return NULL;
	}
	return colormap_read(arg, true, 0.0, 1.0);
}

static struct colormap2d *load_2d(const char *arg)
{
	struct colormap2d *m = colormap2d_builtin(arg);
	if (m)
		return m;
	if (access(arg, F_OK) != 0) {
		error_set("--colormap2d %s: no such file, nor a built-in map "
		          "(duotone, gray2d)", arg);
		return NULL;
	}
	return colormap2d_read(arg);
}

bool colours_need_range(const struct options *o)
{
	return o->tint && file_has_percent(o->tint);
}

int colours_load_range(const struct options *o, const double range[2],
                       struct colours *c)
{
	memset(c, 0, sizeof *c);
	if (o->colormap && !(c->map = load_1d(o->colormap, o->gamma)))
		goto fail;
	if (o->colormap2d && !(c->map2d = load_2d(o->colormap2d)))
		goto fail;
	if (o->tint && !(c->tint = colormap_read(o->tint, range != NULL,
	                                         range ? range[0] : 0,
	                                         range ? range[1] : 0)))
		goto fail;
	return 0;
fail:
	colours_free(c);
	return -1;
}

int colours_load(const struct options *o, struct dem *d, struct colours *c)
{
	double range[2] = { 0, 0 };
	bool need = colours_need_range(o);
	memset(c, 0, sizeof *c);
	if (need && dem_range(d, &range[0], &range[1]) < 0)
		return -1;
	return colours_load_range(o, need ? range : NULL, c);
}

void colours_free(struct colours *c)
{
	colormap_free(c->map);
	colormap2d_free(c->map2d);
	colormap_free(c->tint);
	memset(c, 0, sizeof *c);
}
