/* main.c - exshade: exaggerated shaded relief from a DEM. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>
#ifdef _OPENMP
#include <omp.h>
#endif

#include <cpl_conv.h>
#include <cpl_string.h>
#include <cpl_vsi.h>
#include <gdal.h>

#include "colours.h"
#include "compose.h"
#include "dem.h"
#include "exshade.h"
#include "explain.h"
#include "horizon.h"
#include "interrupt.h"
#include "job.h"
#include "msg.h"
#include "opt.h"
#include "output.h"
#include "overview.h"
#include "plan.h"
#include "pyramid.h"
#include "render.h"
#include "spacing.h"
#include "texture_run.h"
#include "timing.h"
#include "tune.h"

/* OUTPUT may not be the INPUT file: it would be overwritten while read. */
static int same_file(const char *a, const char *b)
{
	struct stat sa, sb;
	if (stat(a, &sa) != 0 || stat(b, &sb) != 0)
		return 0;
	return sa.st_dev == sb.st_dev && sa.st_ino == sb.st_ino;
}

/* The --tune page's temporary file, for the signal handler. */
static void tune_temp(const char *path)
{
	if (path)
		interrupt_remove(path, NULL);
	else
		interrupt_clear();
}

/* The output grid (-outsize, -tr): OW x OH pixels over the window,
 * averaged down; the window itself without them. */
static int output_size(const struct options *o, const struct dem *d,
                       const int win[4], int *ow, int *oh)
{
	int ww = win[2], wh = win[3];
	*ow = ww, *oh = wh;
	if (o->has_outsize) {
		*ow = o->outsize[0], *oh = o->outsize[1];
		if (*ow == 0)
			*ow = (int)fmax(1, floor((double)*oh * ww / wh + 0.5));
		if (*oh == 0)
			*oh = (int)fmax(1, floor((double)*ow * wh / ww + 0.5));
	} else if (o->has_tr) {
		*ow = (int)fmax(1, floor(ww * fabs(d->gt[1]) / o->tr[0] + 0.5));
		*oh = (int)fmax(1, floor(wh * fabs(d->gt[5]) / o->tr[1] + 0.5));
	}
	if (*ow > ww || *oh > wh) {
		error_set("%s: %d x %d is larger than the %d x %d window; exshade "
		          "averages down, never up (use gdalwarp to enlarge)",
		          o->has_tr ? "-tr" : "-outsize", *ow, *oh, ww, wh);
		return -1;
	}
	return 0;
}

/* Where the render's tiles go: through the composer (colour maps, tint,
 * alpha) into the output. */
struct sink {
	const struct compose *compose;
	struct output *out;
	struct job_scratch scratch;   /* the composed bands of one tile */
};

/* A block composed and encoded (block_sink), then written (block_flush):
 * the render's job.block_sink and job.block_flush. */
static int block_sink(void *data, int x, int y, int w, int h,
                      const float *c, size_t stride, size_t plane)
{
	struct sink *s = data;
	if (compose_is_identity(s->compose))
		return output_put_block(s->out, x, y, w, h, c, stride, plane);
	const float *k = job_composed(s->compose, &s->scratch, c, stride, plane,
	                              w, h);
	return k ? output_put_block(s->out, x, y, w, h, k, (size_t)w,
	                            (size_t)w * (size_t)h)
	         : -1;
}

static int block_flush(void *data)
{
	struct sink *s = data;
	return output_flush(s->out);
}

/* Rows averaged down (-outsize, -tr): each full-resolution row composed,
 * then added into the output grid, whose finished rows are written. */
struct rows_down {
	struct sink *sink;
	struct overview *ov;
	int ww;
};

static int write_down(void *data, int y, const float *row, size_t plane)
{
	return output_write_row(data, y, row, plane);
}

static int row_down(void *data, int y, const float *c, size_t plane)
{
	struct rows_down *r = data;
	struct sink *s = r->sink;
	if (compose_is_identity(s->compose))
		return overview_row(r->ov, y, c, plane, write_down, s->out);
	const float *k = job_composed(s->compose, &s->scratch, c, plane, plane,
	                              r->ww, 1);
	return k ? overview_row(r->ov, y, k, (size_t)r->ww, write_down, s->out)
	         : -1;
}

/* JOB rendered into SINK: tile by tile, or (-outsize, -tr) averaged down
 * to OW x OH.  0, -1 (error_set()), or 1 when it stopped at a slope past
 * the job's steep_limit. */
static int render_to(struct render_job *job, struct sink *sink,
                     const int win[4], int ow, int oh, int nbands, int *ticks)
{
	if (ow == win[2] && oh == win[3])
		return render_run(job, NULL, sink, msg_progress, ticks);
	/* averaged down: whole rows, in order, through the overview */
	struct render_job rows = *job;
	rows.block_sink = NULL;
	struct rows_down rd = { sink, overview_new(win[2], win[3], ow, oh, nbands),
	                        win[2] };
	int rc = rd.ov ? render_run(&rows, row_down, &rd, msg_progress, ticks) : -1;
	overview_free(rd.ov);
	return rc;
}

static int reader(void *data, int x0, int y0, int w, int h, float *z,
                  size_t stride)
{
	return dem_read(data, x0, y0, w, h, z, stride);
}

/* The window to render: -srcwin, or -projwin through the geotransform
 * (gdal_translate's rounding), checked against the raster. */
static int window(const struct options *o, const struct dem *d, int win[4])
{
	win[0] = 0, win[1] = 0, win[2] = d->width, win[3] = d->height;
	if (o->has_srcwin) {
		memcpy(win, o->srcwin, sizeof o->srcwin);
	} else if (o->has_projwin) {
		const double *gt = d->gt, *p = o->projwin;
		double x0 = (p[0] - gt[0]) / gt[1], y0 = (p[1] - gt[3]) / gt[5];
		double x1 = (p[2] - gt[0]) / gt[1], y1 = (p[3] - gt[3]) / gt[5];
		if (!(x1 > x0 && y1 > y0)) {
			error_set("-projwin: %g %g %g %g is not upper-left then "
			          "lower-right in the input CRS", p[0], p[1], p[2], p[3]);
			return -1;
		}
		win[0] = (int)floor(x0 + 0.001);
		win[1] = (int)floor(y0 + 0.001);
		win[2] = (int)floor(x1 - x0 + 0.5);
		win[3] = (int)floor(y1 - y0 + 0.5);
	} else {
		return 0;
	}
	if (win[0] < 0 || win[1] < 0 || win[2] < 1 || win[3] < 1 ||
	    win[0] > d->width - win[2] || win[1] > d->height - win[3]) {
		error_set("%s window %d %d %d %d (pixels) is not inside the %d x %d "
		          "raster", o->has_srcwin ? "-srcwin" : "-projwin", win[0],
		          win[1], win[2], win[3], d->width, d->height);
		return -1;
	}
	return 0;
}

/* -m texture's parameters (method.md 9): one spacing for the whole
 * raster, from its middle. */
static void texture_params(const struct options *o, const struct dem *d,
                           const struct spacing *sp, struct render_job *job)
{
	job->texture.alpha = o->detail;
	job->texture.enhance = o->enhance;
	job->texture.tone = 1;
	if (job->method->global)
		spacing_middle(sp, d->gt, d->srs, &job->texture.dx,
		               &job->texture.dy);
}

/* -m texture on a conformal raster whose rows the spacing measures on
 * the ground one by one (the Mercator rule, method.md 1; a raster in
 * degrees is not conformal, and takes the middle's spacing alone): t of
 * each row times the ratio of its scale to the middle's, to the power
 * alpha (texture_run.h), as Brown's texture -mercator.  The gains
 * (malloc'd, NULL for none) into the job.  0 or -1. */
static int texture_gains(const struct spacing *sp, struct render_job *job,
                         float **gains)
{
	int failed = 0;
	*gains = NULL;
	if (!job->method->global || sp->kind == SPACING_GEOGRAPHIC)
		return 0;
	*gains = texture_run_row_gains(sp->dx, sp->height, job->texture.dx,
	                               job->texture.alpha, &failed);
	job->texture.row_gain = *gains;
	return failed ? -1 : 0;
}

/* -m texture: plane 0 is t where the output holds the values themselves
 * (Float32 or EXR, grey, no colour map or tint), else the tone c. */
static void texture_values(const struct options *o, const struct compose *k,
                         struct render_job *job)
{
	bool values = output_is_exr(o->format) || o->type == GDT_Float32;
	job->texture.tone = !(values && !k->map && !k->map2d && !k->tint);
}

/* The analytic methods and the stack (method.md 10-12) into JOB: the
 * search's radius in reference pixels, the stretches, the layers (into
 * LAYERS, which must outlive the job), and whether plane 0 is the
 * quantity itself.  0 or -1. */
static int make_stack(const struct options *o, struct dem *d,
                      const struct spacing *sp, struct render_job *job,
                      struct render_layer *layers)
{
	job->ref = sp->ref;
	job->horizon.radius = o->radius_unit > 0
	                    ? o->radius * o->radius_unit / sp->ref : o->radius;
	job->horizon.directions = o->directions;
	job->horizon.noise = o->noise;
	if (o->radius_unit > 0 && !(job->horizon.radius >= 1 &&
	                            job->horizon.radius <= HORIZON_MAX_RADIUS)) {
		error_set("--radius %g%s is %g pixels of %g m: out of range (1 to "
		          "%g pixels)", o->radius, o->radius_suffix,
		          job->horizon.radius, sp->ref, HORIZON_MAX_RADIUS);
		return -1;
	}
	if (horizon_check(&job->horizon) < 0)
		return -1;
	/* gdaldem slope's own divisors under -s (the pixel size, then the
	 * scale), so that -m slope is its floats; else each row's spacing. */
	job->slope.zt = job->zt;
	job->slope.zfactor = job->zfactor;
	if (sp->kind == SPACING_SCALE && sp->xscale == sp->yscale) {
		job->slope.ewres = fabs(d->gt[1]);
		job->slope.nsres = fabs(d->gt[5]);
		job->slope.scale = sp->xscale;
	}
	if (shade_analytic(job->method)) {
		stretch_default(job->method->name, &job->stretch);
		if (o->has_stretch &&
		    stretch_set_range(&job->stretch, o->stretch[0], o->stretch[1]) < 0)
			return -1;
	}
	for (int i = 0; i < o->nlayers; i++) {
		const struct opt_layer *ol = &o->layer[i];
		struct render_layer *l = &layers[i];
		memset(l, 0, sizeof *l);
		l->method = shade_find(ol->method);
		l->shade = job->shade;
		l->stretch = (struct stretch){ 0, 1, false };
		if (shade_analytic(l->method))
			stretch_default(l->method->name, &l->stretch);
		if (ol->has_range &&
		    stretch_set_range(&l->stretch, ol->lo, ol->hi) < 0)
			return -1;
		l->mode = (enum blend_mode)ol->mode;
		l->opacity = ol->opacity;
	}
	job->layer = layers;
	job->nlayers = o->nlayers;
	job->layer_tones = o->layers && (o->nlayers > 0 ||
	                                 shade_analytic(job->method));
	bool float_out = output_is_exr(o->format) || o->type == GDT_Float32;
	job->quantity = shade_analytic(job->method) && float_out &&
	                o->nlayers == 0 && o->aerial == 0 && !o->colormap &&
	                !o->colormap2d && !o->tint;
	job->aerial = o->aerial;
	if (o->aerial > 0 && !o->explain &&
	    dem_range(d, &job->zmin, &job->zmax) < 0)
		return -1;
	return 0;
}

/* INPUT "-": standard input, read whole into GDAL's memory file system
 * (GDAL's /vsistdin/ can seek only within its first megabyte, and most
 * formats seek). */
static const char *stdin_path = "/vsimem/exshade-stdin";

static int slurp_stdin(void)
{
	VSILFILE *f = VSIFOpenL(stdin_path, "wb");
	if (!f) {
		error_set("cannot buffer standard input");
		return -1;
	}
	char buf[1 << 16];
	size_t n, total = 0;
	while ((n = fread(buf, 1, sizeof buf, stdin)) > 0) {
		if (VSIFWriteL(buf, 1, n, f) != n) {
			VSIFCloseL(f);
			error_set("out of memory buffering standard input");
			return -1;
		}
		total += n;
	}
	int err = ferror(stdin);
	VSIFCloseL(f);
	if (err) {
		error_set("standard input: read error");
		return -1;
	}
	if (total == 0) {
		error_set("standard input: empty, no raster to read");
		return -1;
	}
	return 0;
}

/* Names of the layer planes (--layers): each light's base coat then its
 * detail terms, "base", "detail00" ... (the second light's end in
 * "_az2"); zero-padded so that EXR's alphabetical order is the bands'
 * order. */
#define MAX_NAMES (2 * (XS_MAX_SCALES + 1) + RENDER_MAX_LAYERS + 1)
#define MAX_META 12

struct names {
	char text[MAX_NAMES][40];
	const char *names[MAX_NAMES];
	char *meta[MAX_META];
	char **metadata;
};

static void make_names(const struct options *o, const struct render_job *job,
                       struct names *n)
{
	int k = 0, b = job->shade.b;
	for (int l = 0; job->layers && l < job->lights; l++)
		for (int i = -1; i < b; i++, k++) {
			const char *suffix = l ? "_az2" : "";
			if (i < 0)
				snprintf(n->text[k], sizeof n->text[k], "base%s", suffix);
			else
				snprintf(n->text[k], sizeof n->text[k], "detail%02d%s", i,
				         suffix);
			n->names[k] = n->text[k];
		}
	/* The stack's tones: "layer00_lambert" (the bottom), "layer01_..",
	 * after the terms in EXR's alphabetical order too. */
	for (int i = 0; job->layer_tones && i <= job->nlayers; i++, k++) {
		snprintf(n->text[k], sizeof n->text[k], "layer%02d_%s", i,
		         i == 0 ? job->method->name : job->layer[i - 1].method->name);
		n->names[k] = n->text[k];
	}
	/* Provenance, so that a layered file can be re-weighted knowingly:
	 * with --layers and in every EXR. */
	memset(n->meta, 0, sizeof n->meta);
	n->metadata = NULL;
	if (!job->layers && !job->layer_tones && !output_is_exr(o->format))
		return;
	char w[64 * (XS_MAX_SCALES + 1)] = "";
	for (int i = 0; job->method->multiscale && i <= b; i++)
		snprintf(w + strlen(w), sizeof w - strlen(w), "%s%.9g", i ? " " : "",
		         job->shade.k[i]);
	int m = 0;
	n->meta[m++] = CPLStrdup(CPLSPrintf("method=%s", job->method->name));
	if (job->method->global) {
		n->meta[m++] = CPLStrdup(CPLSPrintf(
			"texture=detail %.9g enhance %.9g; %s", job->texture.alpha,
			job->texture.enhance, job->texture.tone
			? "c = 1/2 + 1/2 tanh(t 2^(E/2 - 1))" : "t"));
		n->metadata = n->meta;
		return;
	}
	n->meta[m++] = CPLStrdup(CPLSPrintf("light=azimuth %.9g altitude %.9g",
	                                     o->azimuth, o->altitude));
	if (job->lights == 2)
		n->meta[m++] = CPLStrdup(CPLSPrintf(
			"light2=azimuth %.9g altitude %.9g", o->azimuth2, o->altitude));
	if (job->method->multiscale) {
		n->meta[m++] = CPLStrdup(CPLSPrintf("weights=%s", w));
		n->meta[m++] = CPLStrdup(CPLSPrintf(
			"gain=%.9g", job->shade.a));
	}
	if (job->layers)
		n->meta[m++] = CPLStrdup(
			"layers=base = k_b (n_b . l), detailNN = k_i c_i for i = NN; "
			"c = clamp(1/2 + 1/2 (base + sum of detailNN), 0, 1); "
			"weights lists k_0 .. k_b");
	if (render_stacked(job)) {
		char st[1024] = "";
		for (int i = 0; i < job->nlayers; i++) {
			const struct render_layer *l = &job->layer[i];
			snprintf(st + strlen(st), sizeof st - strlen(st),
			         "%s%s %s %.9g over %.9g..%.9g%s", i ? "; " : "",
			         l->method->name, blend_mode_name(l->mode), l->opacity,
			         l->stretch.lo, l->stretch.hi,
			         l->stretch.invert ? " inverted" : "");
		}
		if (job->nlayers)
			n->meta[m++] = CPLStrdup(CPLSPrintf("stack=%s", st));
		n->meta[m++] = CPLStrdup(CPLSPrintf(
			"horizon=radius %.9g px of %.9g m, %d directions, noise removal %d",
			job->horizon.radius, job->ref, job->horizon.directions,
			job->horizon.noise));
		if (shade_analytic(job->method))
			n->meta[m++] = CPLStrdup(CPLSPrintf(
				"stretch=%.9g..%.9g%s%s", job->stretch.lo, job->stretch.hi,
				job->stretch.invert ? " inverted" : "",
				job->quantity ? " (band 1 is the quantity itself)" : ""));
		if (job->aerial > 0)
			n->meta[m++] = CPLStrdup(CPLSPrintf(
				"aerial=%.9g over heights %.9g..%.9g", job->aerial, job->zmin,
				job->zmax));
	}
	n->metadata = n->meta;
}

static void free_names(struct names *n)
{
	for (int i = 0; i < MAX_META; i++)
		CPLFree(n->meta[i]);
}

static int run(const struct options *o)
{
	int status = EXIT_ERROR, win[4];
	struct dem *d = NULL;
	struct spacing *sp = NULL;
	struct output *out = NULL;
	struct render_job job;
	struct colours colours = { 0 };
	struct compose compose;
	struct names names = { 0 };
	struct sink sink = { 0 };
	float *gains = NULL;
	int ticks = -1;

	/* Refuse early what cannot work: a raster onto a terminal. */
	if (o->output && strcmp(o->output, "-") == 0 && !o->explain &&
	    isatty(STDOUT_FILENO)) {
		error_set("refusing to write a raster to a terminal; redirect "
		          "standard output or name an OUTPUT file");
		goto fail;
	}
	/* Open and check the input before anything is created. */
	bool from_stdin = strcmp(o->input, "-") == 0;
	if (from_stdin && slurp_stdin() < 0)
		goto fail;
	if (!(d = dem_open(from_stdin ? stdin_path : o->input, o->band))) {
		if (from_stdin) {       /* say "standard input", not the buffer */
			char msg[1024];
			const char *m = error_message();
			size_t n = strlen(stdin_path);
			if (strncmp(m, stdin_path, n) == 0) {
				snprintf(msg, sizeof msg, "standard input%s", m + n);
				error_set("%s", msg);
			}
		}
		goto fail;
	}
	if (o->output && same_file(o->input, o->output)) {
		error_set("%s: OUTPUT is the INPUT file; choose another name",
		          o->output);
		goto fail;
	}
	/* A web tile pyramid, its jobs or its plan (pyramid.c). */
	if (o->tiles || o->list_blocks) {
		if (pyramid_run(o, d, &ticks) < 0)
			goto fail;
		status = EXIT_OK;
		goto done;
	}
	/* Written beside OUTPUT then renamed onto it: a device or a folder
	 * there would be replaced, not written to. */
	struct stat st;
	if (o->output && strcmp(o->output, "-") != 0 && !o->explain &&
	    stat(o->output, &st) == 0 && !S_ISREG(st.st_mode)) {
		error_set("%s: exists and is not a regular file (for standard "
		          "output, name OUTPUT -)", o->output);
		goto fail;
	}
	/* --tune without a window: the page shades the DEM averaged down. */
	if (o->tune && tune_average(o, &d) < 0)
		goto fail;
	if (window(o, d, win) < 0)
		goto fail;
	if (!(sp = spacing_new_xy(d->gt, d->height, d->srs,
	                          o->scale > 0 ? o->scale : o->xscale,
	                          o->scale > 0 ? o->scale : o->yscale, d->unit)))
		goto fail;
	if (sp->kind == SPACING_NONE)
		msg_warning("%s has no CRS: pixel units are taken as height units "
		            "(give -s to set the scale)", o->input);
	else if (sp->kind != SPACING_SCALE && sp->zkind == SPACING_Z_UNKNOWN)
		msg_warning("%s: band unit '%s' is not known: heights are taken as "
		            "metres (give -s to set the scale)", o->input, d->unit);
	struct ground ground;
	double sigma1;
	if (job_ground(o, d->width, d->height, sp, &ground, &sigma1) < 0)
		goto fail;
	job_make(o, d->width, d->height, sp, &ground, sigma1, win, &job);
	job.read = reader;
	job.read_data = d;
	job.holes = d->has_nodata;
	job.block_sink = block_sink;
	job.block_flush = block_flush;
	texture_params(o, d, sp, &job);
	struct render_layer layers[RENDER_MAX_LAYERS];
	if (make_stack(o, d, sp, &job, layers) < 0 ||
	    texture_gains(sp, &job, &gains) < 0)
		goto fail;
	struct attention attention;
	if (o->has_focus) {
		job_attention(o, d->gt, d->width, d->height, sp, &attention);
		job.attention = &attention;
	}
	if (colours_load(o, d, &colours) < 0)
		goto fail;
	job_compose(o, &job, &colours, o->alpha, &compose);
	texture_values(o, &compose, &job);
	make_names(o, &job, &names);
	int nbands = compose_bands(&compose);
	struct output_band bands[3 + 1 + MAX_NAMES];
	compose_describe(&compose, names.names, bands);
	/* The composed tile, and the output's band of rows, encoded (or its
	 * encoded tile, when it is tiled and tiles are cut on its blocks). */
	double encoded = nbands * (output_is_exr(o->format) ? 4.0
	                           : output_type_bytes(o->type));
	output_layout(o->format, o->create_options,
	              o->output && strcmp(o->output, "-") == 0, &job.align_w,
	              &job.align_h);
	job.tile_bytes = compose_is_identity(&compose) ? 0 : 4.0 * nbands;
	if (job.align_w > 0)
		job.tile_bytes += encoded;
	else
		job.band_bytes = encoded;
	int ow, oh;
	if (output_size(o, d, win, &ow, &oh) < 0)
		goto fail;
	if (o->tune) {
		msg_set_quiet(o->quiet);
		if (tune_write(o, d, sp, &job, win, tune_temp) < 0)
			goto fail;
		status = EXIT_OK;
		goto done;
	}
	if (o->explain) {
		explain_print(o, d, sp, &job, o->scales == 0, &compose, bands,
		              nbands);
		if (ow != win[2] || oh != win[3])
			printf("resolution %d x %d output pixels: the render's rows "
			       "averaged down by area (%.4g x %.4g pixels each)\n", ow,
			       oh, (double)win[2] / ow, (double)win[3] / oh);
		status = EXIT_OK;
		goto done;
	}
	/* Output is checked (format, folder) before the long work. */
	double gt[6];
	memcpy(gt, d->gt, sizeof gt);
	gt[0] += win[0] * gt[1];
	gt[3] += win[1] * gt[5];
	gt[1] *= (double)win[2] / ow;
	gt[2] *= (double)win[2] / ow;
	gt[4] *= (double)win[3] / oh;
	gt[5] *= (double)win[3] / oh;
	struct output_spec spec = {
		.path = o->output, .format = o->format,
		.type = output_is_exr(o->format) ? GDT_Float32 : o->type,
		.options = o->create_options, .width = ow, .height = oh,
		.nbands = nbands, .bands = bands,
		.gt = d->has_gt ? gt : NULL, .wkt = d->wkt,
		.src_has_nodata = d->has_nodata, .src_nodata = d->nodata,
		.metadata = names.metadata,
		.copy_cache = opt_copy_cache(o->mem_limit),
	};
	if (!(out = output_open(&spec)))
		goto fail;
	sink = (struct sink){ &compose, out, { NULL, 0 } };
	interrupt_remove(output_temp_path(out), output_stage_path(out));
	output_blocks(out, &job.align_w, &job.align_h);
	/* Tiles must all carry the weight channel if any cell is nodata. */
	double t0 = timing_now();
	if (job.method->multiscale && dem_may_have_holes(d, &job.holes) < 0)
		goto fail;
	timing_add(TIMING_READ, t0);
	double steepest = 0;
	job.steepest = &steepest;
	/* Slopes past 100 (89.4 degrees) are no terrain: a spike or an
	 * undeclared nodata value, near which the fast smoothings' kernel
	 * tails (about 1e-4 of the peak off the Gaussian's) outweigh the
	 * terrain around.  The render stops at the first tile that has one
	 * and is made again with the reference. */
	if (job.method->multiscale && strcmp(job.smooth->name, "exact") != 0)
		job.steep_limit = JOB_STEEPEST_TERRAIN;
	if (job.method->global) {
		struct texture_run_plan tp;
		if (texture_run_plan(&job, 1, &tp) < 0)
			goto fail;
		if (tp.limit > 0 && tp.bytes > tp.limit)
			msg_warning("--mem-limit %.0f MiB is too small for texture "
			            "shading of %d x %d in tiles of %d: using about "
			            "%.0f MiB", o->mem_limit / 1048576.0, job.w, job.h,
			            tp.t.tile, tp.bytes / 1048576.0);
	} else {
		struct tiles plan;
		render_plan(&job, &plan);
		if (job.mem_limit > 0 && plan.peak > job.mem_limit)
			msg_warning("--mem-limit %.0f MiB is too small for tiles with "
			            "a halo of %d px (b = %d): using about %.0f MiB",
			            o->mem_limit / 1048576.0, plan.halo, job.shade.b,
			            plan.peak / 1048576.0);
	}
	msg_set_quiet(o->quiet);
	int rendered;
	while ((rendered = render_to(&job, &sink, win, ow, oh, nbands, &ticks)) ==
	       1) {
		msg_steep_fallback(o->input, steepest, job.smooth->name, &ticks);
		output_abort(out);
		if (!(out = output_open(&spec)))
			goto fail;
		sink.out = out;
		interrupt_remove(output_temp_path(out), output_stage_path(out));
		job.smooth = smooth_find("exact");
		job.steep_limit = 0;
	}
	if (rendered < 0)
		goto fail;
	struct output *o2 = out;
	out = NULL;
	t0 = timing_now();
	int rc = output_commit(o2);
	timing_add(TIMING_WRITE, t0);
	interrupt_clear();
	if (rc < 0)
		goto fail;
	status = EXIT_OK;
	goto done;
fail:
	if (ticks >= 0 && ticks < 40)
		fputc('\n', stderr);
	msg_error("%s", error_message());
done:
	if (out)
		output_abort(out);
	free(sink.scratch.v);
	free(gains);
	free_names(&names);
	colours_free(&colours);
	spacing_free(sp);
	dem_close(d);
	VSIUnlink(stdin_path);
	return status;
}

int main(int argc, char **argv)
{
	struct options o;
	msg_init();
	GDALAllRegister();
	switch (opt_parse(argc, argv, &o)) {
	case OPT_EXIT_OK:
		opt_free(&o);
		return fclose(stdout) == 0 ? EXIT_OK : EXIT_ERROR;
	case OPT_EXIT_USAGE:
		opt_free(&o);
		return EXIT_USAGE;
	case OPT_RUN:
		break;
	}
	if (tune_check(&o) < 0) {
		msg_error("%s", error_message());
		opt_free(&o);
		return EXIT_USAGE;
	}
#ifdef _OPENMP
	if (o.threads > 0)
		omp_set_num_threads(o.threads);
#endif
	/* GDAL's block cache counts against the memory a user allows. */
	GDALSetCacheMax64((GIntBig)opt_render_cache(o.mem_limit));
	/* EXSHADE_TIMES: where the time went, on stderr at the end
	 * (tests/bench/scale reads it). */
	if (getenv("EXSHADE_TIMES"))
		timing_start();
	double t0 = timing_now();
	int status = o.merge ? pyramid_merge(&o) : run(&o);
	if (timing_on)
		msg_times(timing_now() - t0);
	opt_free(&o);
	if (fclose(stdout) != 0 && status == EXIT_OK) {
		msg_error("error writing to standard output");
		status = EXIT_ERROR;
	}
	GDALDestroyDriverManager();
	return status;
}
