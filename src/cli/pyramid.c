/* pyramid.c - web map tile pyramids (method.md section 13).
 *
 * Zoom z is the render of DEM(z), the raster of the whole tiles of zoom
 * z that cover the DEM, each pixel the area average of the DEM's pixels
 * (zoomdem.h), with the options of an ordinary render: spacing per row
 * by the Mercator rule of section 1 on the zoom's EPSG:3857 geotransform,
 * the z factor times E^max(0, zn - z), sigma in pixels of that zoom, the
 * default b and the tint's range from DEM(z) as a whole.  The render's
 * read is zoomdem_read on the global zoom grid, so that a tile's halo
 * comes from DEM(z) around it and a window of DEM(z) (--block) renders
 * the pixels the whole zoom has there; its blocks are cut into tiles
 * (tilecut.h), put out in the order zoom, y, x. */
#include <limits.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>
#include <sys/stat.h>
#ifdef _OPENMP
#include <omp.h>
#endif

#include <cpl_conv.h>
#include <cpl_string.h>
#include <gdal.h>
#include <ogr_srs_api.h>

#include "colours.h"
#include "compose.h"
#include "exshade.h"
#include "explain.h"
#include "interrupt.h"
#include "job.h"
#include "msg.h"
#include "pyramid.h"
#include "render.h"
#include "spacing.h"
#include "tileblocks.h"
#include "tilecut.h"
#include "tileimage.h"
#include "tileout.h"
#include "webmerc.h"
#include "zoomdem.h"

/* What DEM(z)'s reading holds besides the blocks it keeps: the DEM's
 * strips and 64 bytes a pixel of a block (zoomdem.h). */
#define ZOOMDEM_BYTES \
	((double)ZOOMDEM_MEM_DEFAULT + 64.0 * ZOOMDEM_BLOCK * ZOOMDEM_BLOCK)

/* The blocks of DEM(z) kept, so that the halos where the render's tiles
 * overlap are computed once: a band of W pixels as tall as two halos
 * and three blocks, which holds what a band of tiles shares with the next
 * and a tile with the one beside it; at least 16 blocks, at most an
 * eighth of --mem-limit (64 MiB at the default). */
static double zoomdem_cache_bytes(const struct options *o, int w, int halo)
{
	double band = 4.0 * w * (2.0 * halo + 3.0 * ZOOMDEM_BLOCK);
	double least = 16.0 * 4 * ZOOMDEM_BLOCK * ZOOMDEM_BLOCK;
	return fmin(fmax(band, least), o->mem_limit / 8);
}

/* The largest side of DEM(z) a render takes, in pixels (8192 tiles of
 * 256): its spacing, four doubles a row, stays within 64 MiB. */
#define ZOOM_SIDE_MAX (1 << 21)

struct pyramid {
	const struct options *o;
	struct dem *d;
	struct webmerc_plan plan;
	int zmin, zmax, ts;
	enum tileimage_format format;
	OGRSpatialReferenceH merc;     /* EPSG:3857 */
	struct zoomdem *zd;
	int threads;
	bool warned_unit;
};

/* Zoom Z of the pyramid: the tiles that cover the DEM (ALL), DEM(z)'s
 * size and geotransform, the tiles rendered (WIN: ALL, or --block's part
 * of it) and the z factor's gain. */
struct zoom {
	int z;
	struct webmerc_range all, win;
	int w, h;
	double gt[6];
	double gain;
};

/* False when --block leaves nothing of zoom Z to render. */
static bool zoom_of(const struct pyramid *p, int z, struct zoom *zm)
{
	const double ext[4] = { p->plan.xmin, p->plan.ymin, p->plan.xmax,
	                        p->plan.ymax };
	const int ts = p->ts;
	zm->z = z;
	webmerc_tile_range(ext, z, ts, &zm->all);
	int64_t ntx = zm->all.x1 - zm->all.x0 + 1, nty = zm->all.y1 - zm->all.y0 + 1;
	zm->w = ntx * ts <= ZOOM_SIDE_MAX ? (int)(ntx * ts) : -1;
	zm->h = nty * ts <= ZOOM_SIDE_MAX ? (int)(nty * ts) : -1;
	double res = webmerc_res(z, ts);
	double gt[6] = { webmerc_col_x(z, ts, (double)(zm->all.x0 * ts)), res, 0,
	                 webmerc_row_y(z, ts, (double)(zm->all.y0 * ts)), 0, -res };
	memcpy(zm->gt, gt, sizeof gt);
	zm->gain = webmerc_zoom_gain(p->o->zoom_exaggeration, p->plan.zn, z);
	zm->win = zm->all;
	if (!p->o->has_block)
		return true;
	const long long *b = p->o->block;
	struct webmerc_range r = { (int)b[0], b[1], b[2], b[3], b[4] };
	return tileblocks_clip(&zm->all, &r, &zm->win);
}

static int zoom_size_ok(const struct zoom *zm)
{
	if (zm->w > 0 && zm->h > 0)
		return 0;
	error_set("zoom %d: DEM(z) is %lld x %lld tiles, more than a render "
	          "takes (%d pixels a side); choose lower zooms", zm->z,
	          (long long)(zm->all.x1 - zm->all.x0 + 1),
	          (long long)(zm->all.y1 - zm->all.y0 + 1), ZOOM_SIDE_MAX);
	return -1;
}

/* The render's read: DEM(z) at the job's pixels, offset to the global
 * grid. */
struct zoom_reader {
	struct zoomdem *zd;
	int z;
	int64_t x0, y0;
};

static int zoom_read(void *data, int x0, int y0, int w, int h, float *z,
                     size_t stride)
{
	const struct zoom_reader *r = data;
	return zoomdem_read(r->zd, r->z, r->x0 + x0, r->y0 + y0, w, h, z, stride);
}

/* The render's blocks composed (colour, tint, alpha) and cut into tiles. */
struct zoom_sink {
	const struct compose *compose;
	struct tilecut *cut;
	struct job_scratch scratch;
};

static int zoom_sink_block(void *data, int x, int y, int w, int h,
                           const float *c, size_t stride, size_t plane)
{
	struct zoom_sink *s = data;
	const float *k = job_composed(s->compose, &s->scratch, c, stride, plane,
	                              w, h);
	return k ? tilecut_block(s->cut, x, y, w, h, k, (size_t)w,
	                         (size_t)w * (size_t)h)
	         : -1;
}

/* A zoom's render job, as for an ordinary render of DEM(z). */
struct zoom_job {
	struct spacing *sp;
	struct ground ground;
	struct render_job job;
	struct zoom_reader reader;
	struct compose compose;
	int nbands, colours;
	double cache;          /* bytes of DEM(z)'s blocks to keep */
};

static int zoom_job_make(struct pyramid *p, const struct zoom *zm,
                         const struct colours *c, struct zoom_job *zj)
{
	const struct options *o = p->o;
	const int ts = p->ts;
	memset(zj, 0, sizeof *zj);
	if (zoom_size_ok(zm) < 0)
		return -1;
	if (!(zj->sp = spacing_new_xy(zm->gt, zm->h, p->merc,
	                              o->scale > 0 ? o->scale : o->xscale,
	                              o->scale > 0 ? o->scale : o->yscale,
	                              p->d->unit)))
		return -1;
	if (zj->sp->kind != SPACING_SCALE &&
	    zj->sp->zkind == SPACING_Z_UNKNOWN && !p->warned_unit) {
		msg_warning("%s: band unit '%s' is not known: heights are taken as "
		            "metres (give -s to set the scale)", o->input, p->d->unit);
		p->warned_unit = true;
	}
	double sigma1;
	if (job_ground(o, zm->w, zm->h, zj->sp, &zj->ground, &sigma1) < 0)
		return -1;
	int win[4] = { (int)(zm->win.x0 - zm->all.x0) * ts,
	               (int)(zm->win.y0 - zm->all.y0) * ts,
	               (int)(zm->win.x1 - zm->win.x0 + 1) * ts,
	               (int)(zm->win.y1 - zm->win.y0 + 1) * ts };
	struct render_job *job = &zj->job;
	job_make(o, zm->w, zm->h, zj->sp, &zj->ground, sigma1, win, job);
	job->zfactor *= zm->gain;
	zj->reader = (struct zoom_reader){ p->zd, zm->z, zm->all.x0 * ts,
	                                   zm->all.y0 * ts };
	job->read = zoom_read;
	job->read_data = &zj->reader;
	job->read_parallel = true;
	/* DEM(z) has nodata round the DEM on its whole tiles: every tile
	 * carries the weight channel, as a render of gdalwarp's raster with
	 * its nodata declared does. */
	job->holes = true;
	struct tiles plan;
	render_plan(job, &plan);   /* its halo does not depend on the memory */
	zj->cache = zoomdem_cache_bytes(o, zm->w, plan.halo);
	job->mem_limit = fmax(job->mem_limit - ZOOMDEM_BYTES - zj->cache,
	                      o->mem_limit / 4);
	job->block_sink = zoom_sink_block;
	job->align_w = job->align_h = ts;
	job_compose(o, job, c, true, &zj->compose);
	zj->nbands = compose_bands(&zj->compose);
	zj->colours = compose_is_rgb(&zj->compose) ? 3 : 1;
	/* The composed block; the rows of 8-bit pixels and, at most as many
	 * bytes, their encoded tiles. */
	job->tile_bytes = 4.0 * zj->nbands;
	job->band_bytes = 2.0 * (zj->colours + 1);
	return 0;
}

static void zoom_job_free(struct zoom_job *zj)
{
	spacing_free(zj->sp);
	zj->sp = NULL;
}

/* The lowest and highest height of DEM(z) as a whole (0, 0 when it has
 * none): the tint's "%" entries. */
static int zoom_range(struct pyramid *p, const struct zoom *zm,
                      double range[2])
{
	const int ts = p->ts, cols = 4096;
	float *v = malloc(sizeof(float) * (size_t)cols * (size_t)ts);
	if (!v) {
		error_set("out of memory");
		return -1;
	}
	float lo = INFINITY, hi = -INFINITY;
	int rc = 0;
	for (int y = 0; y < zm->h && rc == 0; y += ts)
		for (int x = 0; x < zm->w && rc == 0; x += cols) {
			int w = zm->w - x < cols ? zm->w - x : cols;
			rc = zoomdem_read(p->zd, zm->z, zm->all.x0 * ts + x,
			                  zm->all.y0 * ts + y, w, ts, v, (size_t)w);
			for (size_t i = 0; rc == 0 && i < (size_t)w * ts; i++)
				if (v[i] == v[i]) {
					lo = v[i] < lo ? v[i] : lo;
					hi = v[i] > hi ? v[i] : hi;
				}
		}
	free(v);
	range[0] = lo <= hi ? lo : 0;
	range[1] = lo <= hi ? hi : 0;
	return rc;
}

/* Progress over the whole pyramid: a zoom's share of the pixels. */
struct progress {
	int *ticks;
	double base, span;
};

static int zoom_progress(double done, const char *text, void *data)
{
	const struct progress *pr = data;
	return msg_progress(pr->base + pr->span * done, text, pr->ticks);
}

/* Zoom ZM rendered into OUT. */
static int render_zoom(struct pyramid *p, const struct zoom *zm,
                       const struct colours *shared, struct tileout *out,
                       struct progress *pr, long *written)
{
	const struct options *o = p->o;
	struct colours own = { 0 };
	const struct colours *c = shared;
	if (colours_need_range(o)) {
		double range[2];
		if (zoom_size_ok(zm) < 0 || zoom_range(p, zm, range) < 0 ||
		    colours_load_range(o, range, &own) < 0)
			return -1;
		c = &own;
	}
	struct zoom_job zj;
	struct tilecut *cut = NULL;
	struct zoom_sink sink = { 0 };
	int rc = -1;
	if (zoom_job_make(p, zm, c, &zj) < 0 ||
	    zoomdem_set_cache(p->zd, (size_t)zj.cache) < 0)
		goto done;
	struct tilecut_spec spec = {
		.out = out, .format = p->format, .z = zm->z, .tile_size = p->ts,
		.tx0 = zm->win.x0, .ty0 = zm->win.y0,
		.ntx = (int)(zm->win.x1 - zm->win.x0 + 1),
		.nty = (int)(zm->win.y1 - zm->win.y0 + 1),
		.colours = zj.colours, .threads = p->threads,
	};
	if (!(cut = tilecut_new(&spec)))
		goto done;
	sink = (struct zoom_sink){ &zj.compose, cut, { NULL, 0 } };
	/* Spikes: the render goes on with the smoothing asked for (falling
	 * back to exact as a raster render does would make a block's tiles
	 * depend on the block), and says so. */
	double steepest = 0;
	zj.job.steepest = &steepest;
	zj.job.steep_limit = 0;
	if (render_run(&zj.job, NULL, &sink, zoom_progress, pr) != 0 ||
	    tilecut_finish(cut) < 0)
		goto done;
	*written += tilecut_written(cut);
	if (zj.job.method->multiscale && steepest > JOB_STEEPEST_TERRAIN &&
	    strcmp(zj.job.smooth->name, "exact") != 0) {
		if (*pr->ticks >= 0 && *pr->ticks < 40)
			fputc('\n', stderr);
		*pr->ticks = -1;
		msg_warning("zoom %d: slopes up to %.3g (a spike, or a nodata value "
		            "not declared as such?), near which --smooth %s differs "
		            "from the reference by several levels; --smooth exact "
		            "avoids it", zm->z, steepest, zj.job.smooth->name);
	}
	rc = 0;
done:
	tilecut_free(cut);
	free(sink.scratch.v);
	zoom_job_free(&zj);
	colours_free(&own);
	return rc;
}

/* The pyramid's name: --tile-name, else INPUT's file name without its
 * extension. */
static void pyramid_name(const struct options *o, char *buf, size_t size)
{
	if (o->tile_name) {
		snprintf(buf, size, "%s", o->tile_name);
		return;
	}
	if (strcmp(o->input, "-") == 0) {
		snprintf(buf, size, "relief");
		return;
	}
	const char *base = strrchr(o->input, '/');
	base = base ? base + 1 : o->input;
	snprintf(buf, size, "%s", base);
	char *dot = strrchr(buf, '.');
	if (dot && dot != buf)
		*dot = '\0';
}

/* TEXT appended to the CPL string S with HTML's special characters
 * escaped (web maps show the attribution as HTML). */
static char *append_html(char *s, const char *text)
{
	for (const char *c = text; *c; c++) {
		const char *e = *c == '&' ? "&amp;" : *c == '<' ? "&lt;"
		              : *c == '>' ? "&gt;" : *c == '"' ? "&quot;" : NULL;
		char one[2] = { *c, '\0' };
		char *t = CPLStrdup(CPLSPrintf("%s%s", s, e ? e : one));
		CPLFree(s);
		s = t;
	}
	return s;
}

/* The attribution: the pyramid's name, and the DEM's own credit where its
 * metadata has one (ATTRIBUTION, COPYRIGHT, TIFFTAG_COPYRIGHT, LICENSE,
 * SOURCE: each value once). */
static char *pyramid_attribution(const char *name, GDALDatasetH ds)
{
	static const char *const keys[] = { "ATTRIBUTION", "COPYRIGHT",
	                                     "TIFFTAG_COPYRIGHT", "LICENSE",
	                                     "LICENCE", "SOURCE" };
	char *s = append_html(CPLStrdup(""), name);
	char *t = CPLStrdup(CPLSPrintf("%s, relief shaded by exshade", s));
	CPLFree(s);
	s = t;
	char **md = GDALGetMetadata(ds, NULL);
	const char *seen[sizeof keys / sizeof keys[0]];
	int nseen = 0;
	for (size_t k = 0; k < sizeof keys / sizeof keys[0]; k++) {
		const char *v = CSLFetchNameValue(md, keys[k]);   /* any case */
		bool again = false;
		for (int i = 0; v && i < nseen; i++)
			again = again || strcmp(seen[i], v) == 0;
		if (!v || !*v || again)
			continue;
		seen[nseen++] = v;
		t = CPLStrdup(CPLSPrintf("%s; ", s));
		CPLFree(s);
		s = append_html(t, v);
	}
	return s;
}

/* The file name of PATH (its folder is where it was, not what it is). */
static const char *base_name(const char *path)
{
	const char *b = strrchr(path, '/');
	return b ? b + 1 : path;
}

/* How the tiles were made, the same for every part of one pyramid (no
 * paths, nothing of --block, -j or --mem-limit): merging checks it. */
static char *pyramid_description(const struct pyramid *p)
{
	const struct options *o = p->o;
	const struct shade_method *m = shade_find(o->method);
	char *s = CPLStrdup(CPLSPrintf("exshade %s --tiles: -m %s", PACKAGE_VERSION,
	                               m->name));
	char more[512] = "";
	size_t n = 0;
#define ADD(...) (n += (size_t)snprintf(more + n, n < sizeof more ? sizeof more - n : 0, __VA_ARGS__))
	if (!m->curved)
		ADD(", light %.9g/%.9g", o->azimuth, o->altitude);
	if (m->multiscale || m == &shade_toon || m->curved)
		ADD(", -a %.9g", o->exaggeration);
	if (m->multiscale) {
		if (o->scales)
			ADD(", -n %d", o->scales);
		else
			ADD(", b from each zoom's size");
		ADD(", --sigma %.9g%s, -p %.9g, --contrast %.9g, --smooth %s",
		    o->sigma, o->sigma_suffix, o->power, o->contrast, o->smooth);
		if (o->principal > 0)
			ADD(", --principal %.9g", o->principal);
	}
	if (o->zt)
		ADD(", -alg ZevenbergenThorne");
	ADD(", -z %.9g times %.9g^(%d - z) below zoom %d, %d-pixel tiles",
	    o->zfactor, o->zoom_exaggeration, p->plan.zn, p->plan.zn, p->ts);
#undef ADD
	char *t = CPLStrdup(CPLSPrintf("%s%s", s, more));
	CPLFree(s);
	s = t;
	const char *maps[][2] = { { "--colormap", o->colormap },
	                          { "--colormap2d", o->colormap2d },
	                          { "--tint", o->tint } };
	for (int i = 0; i < 3; i++)
		if (maps[i][1]) {
			t = CPLStrdup(CPLSPrintf("%s, %s %s", s, maps[i][0],
			                         base_name(maps[i][1])));
			CPLFree(s);
			s = t;
		}
	return s;
}

/* The pyramid of D for the options (not yet its zoom grid's reader). */
static int pyramid_open(const struct options *o, struct dem *d,
                        struct pyramid *p)
{
	memset(p, 0, sizeof *p);
	p->o = o;
	p->d = d;
	p->ts = o->tile_size;
	p->threads = o->threads;
#ifdef _OPENMP
	if (p->threads < 1)
		p->threads = omp_get_max_threads();
#endif
	if (p->threads < 1)
		p->threads = 1;
	if (tileimage_format_parse(o->tile_format, &p->format) < 0)
		return -1;
	if (!d->srs) {
		error_set("%s has no CRS: a pyramid needs to know where the DEM "
		          "lies on the earth", o->input);
		return -1;
	}
	if (webmerc_plan(d->ds, p->ts, 0, &p->plan) < 0)
		return -1;
	p->zmin = o->has_zoom ? o->zoom[0] : p->plan.zmin;
	p->zmax = o->has_zoom ? o->zoom[1] : p->plan.zn;
	if (o->has_block) {
		struct zoom zm;
		int z = (int)o->block[0];
		if (z < p->zmin || z > p->zmax) {
			error_set("--block: zoom %d is not one of the pyramid's zooms "
			          "%d-%d", z, p->zmin, p->zmax);
			return -1;
		}
		if (!zoom_of(p, z, &zm)) {
			const long long *b = o->block;
			error_set("--block %lld %lld %lld %lld %lld: outside the "
			          "pyramid (zoom %d's tiles are x %lld-%lld, y %lld-%lld)",
			          b[0], b[1], b[2], b[3], b[4], z,
			          (long long)zm.all.x0, (long long)zm.all.x1,
			          (long long)zm.all.y0, (long long)zm.all.y1);
			return -1;
		}
	}
	p->merc = OSRNewSpatialReference(NULL);
	if (!p->merc || OSRImportFromEPSG(p->merc, 3857) != OGRERR_NONE) {
		error_set("EPSG:3857 is not known to PROJ");
		return -1;
	}
	return 0;
}

static void pyramid_close(struct pyramid *p)
{
	zoomdem_free(p->zd);
	if (p->merc)
		OSRDestroySpatialReference(p->merc);
}

/* --list-blocks: the jobs, one a line, "Z X0 Y0 X1 Y1". */
static int list_blocks(const struct pyramid *p)
{
	int side = tileblocks_side(p->ts);
	for (int z = p->zmin; z <= p->zmax; z++) {
		struct zoom zm;
		zoom_of(p, z, &zm);
		int64_t n = tileblocks_count(&zm.all, side);
		for (int64_t k = 0; k < n; k++) {
			struct webmerc_range b;
			tileblocks_get(&zm.all, side, k, &b);
			printf("%d %lld %lld %lld %lld\n", z, (long long)b.x0,
			       (long long)b.y0, (long long)b.x1, (long long)b.y1);
		}
	}
	return 0;
}

/* --explain: the zooms, their tiles, renders and jobs, and the deepest
 * zoom's render in full. */
static int explain(struct pyramid *p)
{
	const struct options *o = p->o;
	int nz = p->zmax - p->zmin + 1, side = tileblocks_side(p->ts), rc = -1;
	struct explain_zoom *zs = calloc((size_t)nz, sizeof *zs);
	struct colours c = { 0 };
	struct zoom_job deepest = { 0 };
	struct zoom last;
	double reading = 0;
	/* The plan leaves the tint's range out: its "%" entries of 0 .. 1. */
	const double unit[2] = { 0, 1 };
	if (!zs) {
		error_set("out of memory");
		goto done;
	}
	if (colours_load_range(o, colours_need_range(o) ? unit : NULL, &c) < 0)
		goto done;
	int k = 0;
	for (int z = p->zmin; z <= p->zmax; z++) {
		struct zoom zm;
		if (!zoom_of(p, z, &zm))
			continue;
		struct zoom_job zj;
		if (zoom_job_make(p, &zm, &c, &zj) < 0) {
			zoom_job_free(&zj);
			goto done;
		}
		struct explain_zoom *e = &zs[k++];
		e->z = z;
		e->res = webmerc_res(z, p->ts);
		e->gain = zm.gain;
		e->wx0 = zm.win.x0, e->wy0 = zm.win.y0;
		e->wx1 = zm.win.x1, e->wy1 = zm.win.y1;
		e->w = zm.w, e->h = zm.h;
		e->b = zj.job.method->multiscale ? zj.job.shade.b : 0;
		render_plan(&zj.job, &e->plan);
		e->blocks = o->has_block ? 1 : tileblocks_count(&zm.all, side);
		reading = fmax(reading, ZOOMDEM_BYTES + zj.cache);
		zoom_job_free(&zj);
		last = zm;
	}
	if (k > 0 && zoom_job_make(p, &last, &c, &deepest) < 0)
		goto done;
	struct output_band bands[8];
	const char *names[1] = { NULL };
	if (k > 0)
		compose_describe(&deepest.compose, names, bands);
	struct explain_pyramid ep = {
		.tile_size = p->ts, .format = tileimage_format_name(p->format),
		.mbtiles = o->output && tileout_is_mbtiles(o->output),
		.west = p->plan.west, .south = p->plan.south,
		.east = p->plan.east, .north = p->plan.north,
		.lat_c = p->plan.lat_c, .ground = p->plan.ground,
		.zn = p->plan.zn, .zmin = p->zmin, .zmax = p->zmax,
		.e = o->zoom_exaggeration, .block_side = side, .block = o->has_block,
		.strips = reading, .zooms = zs, .nzooms = k,
	};
	explain_pyramid(o, p->d, &ep, deepest.sp, k > 0 ? &deepest.job : NULL,
	                o->scales == 0, &deepest.compose, bands,
	                k > 0 ? deepest.nbands : 0);
	rc = 0;
done:
	zoom_job_free(&deepest);
	colours_free(&c);
	free(zs);
	return rc;
}

/* OUTPUT must be a folder (or nothing) for an XYZ folder, a regular file
 * (or nothing) for an MBTiles file. */
static int output_ok(const char *path)
{
	struct stat st;
	if (stat(path, &st) != 0)
		return 0;
	bool mb = tileout_is_mbtiles(path);
	if (mb && !S_ISREG(st.st_mode)) {
		error_set("%s: exists and is not a regular file (an MBTiles file "
		          "is written here)", path);
		return -1;
	}
	if (!mb && !S_ISDIR(st.st_mode)) {
		error_set("%s: exists and is not a folder (an XYZ folder is "
		          "written here; name an MBTiles file OUT.mbtiles)", path);
		return -1;
	}
	return 0;
}

/* --tiles: every zoom's tiles (or --block's) into o->output. */
static int render_pyramid(struct pyramid *p, int *ticks)
{
	const struct options *o = p->o;
	if (output_ok(o->output) < 0)
		return -1;
	/* Each zoom's share of the progress: its pixels; every zoom checked
	 * before anything is written. */
	double total = 0, part[WEBMERC_MAX_ZOOM + 1] = { 0 };
	for (int z = p->zmin; z <= p->zmax; z++) {
		struct zoom zm;
		if (!zoom_of(p, z, &zm))
			continue;
		if (zoom_size_ok(&zm) < 0)
			return -1;
		part[z] = (double)(zm.win.x1 - zm.win.x0 + 1) *
		          (double)(zm.win.y1 - zm.win.y0 + 1);
		total += part[z];
	}
	if (p->zmax > p->plan.zn)
		msg_warning("--zoom %d-%d: zooms above %d, the DEM's native zoom, "
		            "have pixels finer than the DEM's", p->zmin, p->zmax,
		            p->plan.zn);
	char name[256];
	pyramid_name(o, name, sizeof name);
	char *attribution = pyramid_attribution(name, p->d->ds);
	char *description = pyramid_description(p);
	struct mbtiles_meta meta = {
		.name = name, .format = tileimage_format_name(p->format),
		.bounds = { p->plan.west, p->plan.south, p->plan.east,
		            p->plan.north },
		.minzoom = p->zmin, .maxzoom = p->zmax, .type = "overlay",
		.attribution = attribution, .description = description,
	};
	struct colours shared = { 0 };
	struct tileout *out = NULL;
	int rc = -1;
	if (!colours_need_range(o) && colours_load_range(o, NULL, &shared) < 0)
		goto done;
	if (!(p->zd = zoomdem_new(p->d->ds, p->d->band_index, p->ts, 0,
	                          p->threads)))
		goto done;
	if (!(out = tileout_create(o->output, &meta)))
		goto done;
	interrupt_remove(tileout_temp_path(out), NULL);
	msg_set_quiet(o->quiet);
	struct progress pr = { ticks, 0, 0 };
	long written = 0;
	for (int z = p->zmin; z <= p->zmax; z++) {
		struct zoom zm;
		if (!zoom_of(p, z, &zm))
			continue;
		pr.span = part[z] / total;
		if (render_zoom(p, &zm, &shared, out, &pr, &written) < 0)
			goto done;
		pr.base += pr.span;
	}
	rc = tileout_close(out);
	out = NULL;
	interrupt_clear();
	if (rc == 0)
		msg_progress(1.0, NULL, ticks);
done:
	if (out) {
		tileout_abort(out);
		interrupt_clear();
	}
	colours_free(&shared);
	CPLFree(attribution);
	CPLFree(description);
	return rc;
}

int pyramid_run(const struct options *o, struct dem *d, int *ticks)
{
	struct pyramid p;
	int rc = pyramid_open(o, d, &p);
	if (rc == 0) {
		if (o->list_blocks)
			rc = list_blocks(&p);
		else if (o->explain)
			rc = explain(&p);
		else
			rc = render_pyramid(&p, ticks);
	}
	pyramid_close(&p);
	return rc;
}

static void merge_started(const char *temp, void *arg)
{
	(void)arg;
	interrupt_remove(temp, NULL);
}

int pyramid_merge(const struct options *o)
{
	for (int i = 0; i < o->nparts; i++) {
		struct stat a, b;
		if (stat(o->parts[i], &a) == 0 && stat(o->merge, &b) == 0 &&
		    a.st_dev == b.st_dev && a.st_ino == b.st_ino) {
			msg_error("--merge %s: OUT is one of the PARTS; choose another "
			          "name", o->merge);
			return EXIT_ERROR;
		}
	}
	int rc = mbtiles_merge_to(o->merge, (const char *const *)o->parts,
	                          o->nparts, merge_started, NULL);
	interrupt_clear();
	if (rc != 0) {
		msg_error("--merge: %s", error_message());
		return EXIT_ERROR;
	}
	return EXIT_OK;
}
