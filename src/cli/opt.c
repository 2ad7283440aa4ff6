/* opt.c - the command line parsed: the option table's entries
 * (opt_table.c) through getopt_long_only, gdaldem's multi-value options
 * and the options of GDAL's front ends that exshade does not take, then
 * the checks of options that go together. */
#include <getopt.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

#include <cpl_string.h>
#include <gdal.h>

#include "blend.h"
#include "compose.h"
#include "exshade.h"
#include "msg.h"
#include "opt.h"
#include "opt_table.h"
#include "shade.h"

/* Options of gdaldem (and of GDAL's other front ends) that exshade does
 * not take: named in the error, never read by getopt_long_only as
 * another option and its value (-zero_for_flat as -z ero_for_flat). */
static const struct foreign {
	const char *name, *whose, *hint;
} foreign[] = {
	{ "trigonometric", "gdaldem", "it is gdaldem aspect's" },
	{ "zero_for_flat", "gdaldem", "it is gdaldem aspect's" },
	{ "exact_color_entry", "gdaldem", "it is gdaldem color-relief's" },
	{ "nearest_color_entry", "gdaldem", "it is gdaldem color-relief's" },
	{ "no-edges", "gdal raster hillshade",
	  "exshade always computes the edges" },
	{ "config", "GDAL", "set GDAL's configuration options in the "
	  "environment instead" },
	{ "debug", "GDAL", "set CPL_DEBUG=ON in the environment instead" },
	{ "optfile", "GDAL", NULL },
	{ "help-general", "GDAL", NULL },
	{ "formats", "GDAL", "gdalinfo --formats lists them" },
	{ "pause", "GDAL", NULL },
	{ "locale", "GDAL", NULL },
	{ "mempreload", "GDAL", NULL },
};
#define NFOREIGN (sizeof foreign / sizeof foreign[0])

static void defaults(struct options *o)
{
	memset(o, 0, sizeof *o);
	o->method = "exaggerated";
	o->smooth = "pyramid";
	o->azimuth = 315;
	o->altitude = 45;
	o->zfactor = 1;
	o->exaggeration = 30;
	o->sigma = 1;
	o->sigma_suffix = "";
	o->power = -0.5;
	o->contrast = 1;
	o->band = 1;
	o->format = "GTiff";
	o->type = GDT_Byte;
	o->mem_limit = 512.0 * 1024 * 1024;
	o->azimuth2 = 45;
	o->gamma = 2.2;
	o->blend = COMPOSE_MULTIPLY;
	o->tune_size = 1024;
	o->radius = 10;
	o->radius_suffix = "";
	o->directions = 16;
	o->detail = 2.0 / 3.0;
	o->enhance = 2;
	o->tile_size = 256;
	o->tile_format = "png";
	o->zoom_exaggeration = 1.2311444133449163;   /* 2^0.3 */
}

/* --preset vat: RVT's "Archaeological (VAT)" for general terrain
 * (method.md 11), every value one that an option given says otherwise
 * keeps: the bottom -m lambert at 315, 35, Zevenbergen-Thorne's
 * gradient; slope luminosity 0.5 over 0..50 (inverted), positive
 * openness overlay 1 over 68..93, svf multiply 0.25 over 0.7..1, below
 * the --layer ones; R 10, 16 directions, no noise removal (the
 * defaults). */
static int apply_preset(struct options *o)
{
	if (!o->preset)
		return 0;
	static const struct opt_layer vat[] = {
		{ "slope", BLEND_LUMINOSITY, 0.5, true, 0, 50 },
		{ "openness", BLEND_OVERLAY, 1.0, true, 68, 93 },
		{ "svf", BLEND_MULTIPLY, 0.25, true, 0.7, 1 },
	};
	int n = (int)(sizeof vat / sizeof vat[0]);
	if (o->nlayers + n > OPT_MAX_LAYERS) {
		error_set("--preset vat: its %d layers and %d --layer make more "
		          "than %d", n, o->nlayers, OPT_MAX_LAYERS);
		return -1;
	}
	memmove(o->layer + n, o->layer, sizeof o->layer[0] * (size_t)o->nlayers);
	memcpy(o->layer, vat, sizeof vat);
	o->nlayers += n;
	if (!o->has_method)
		o->method = "lambert";
	if (!o->has_azimuth)
		o->azimuth = 315;
	if (!o->has_altitude)
		o->altitude = 35;
	if (!o->has_alg)
		o->zt = true;
	return 0;
}

/* Whether the stack (-m and the layers) has a method that searches the
 * horizon. */
static bool stack_searches(const struct options *o)
{
	if (shade_horizon(shade_find(o->method)))
		return true;
	for (int i = 0; i < o->nlayers; i++)
		if (shade_horizon(shade_find(o->layer[i].method)))
			return true;
	return false;
}

/* gdaldem's -combined, -multidirectional, -igor (or --variant) choose
 * the method, with -m lambert (gdaldem hillshade's own) or without -m. */
static int resolve_variant(struct options *o)
{
	if (!o->variant)
		return 0;
	if (o->has_method && strcmp(o->method, "lambert") != 0 &&
	    strcmp(o->method, o->variant) != 0) {
		error_set("%s is -m %s: not with -m %s", o->variant_flag, o->variant,
		          o->method);
		return -1;
	}
	o->method = o->variant;
	return 0;
}

/* Without -of, the format follows OUTPUT's extension, as gdaldem's:
 * GTiff for none, .tif and .tiff (and standard output), EXR for .exr,
 * else the first GDAL raster driver that writes and lists the extension;
 * none (a temporary's suffix, a folder's dot): GTiff, as without -of
 * before. */
static const char *format_for(const char *path)
{
	const char *base = strrchr(path, '/');
	const char *dot = strrchr(base ? base + 1 : path, '.');
	if (strcmp(path, "-") == 0 || !dot || !dot[1] ||
	    strcasecmp(dot + 1, "tif") == 0 || strcasecmp(dot + 1, "tiff") == 0)
		return "GTiff";
	const char *ext = dot + 1;
	if (strcasecmp(ext, "exr") == 0)
		return "EXR";
	for (int i = 0; i < GDALGetDriverCount(); i++) {
		GDALDriverH drv = GDALGetDriver(i);
		if (!GDALGetMetadataItem(drv, GDAL_DCAP_RASTER, NULL) ||
		    (!GDALGetMetadataItem(drv, GDAL_DCAP_CREATE, NULL) &&
		     !GDALGetMetadataItem(drv, GDAL_DCAP_CREATECOPY, NULL)))
			continue;
		const char *exts = GDALGetMetadataItem(drv, GDAL_DMD_EXTENSIONS, NULL);
		char **list = CSLTokenizeString(exts ? exts : "");
		bool hit = CSLFindString(list, ext) >= 0;   /* case-insensitive */
		CSLDestroy(list);
		if (hit)
			return GDALGetDriverShortName(drv);
	}
	return "GTiff";
}

/* Options that make sense only together, checked once all are read. */
static int check_combinations(const struct options *o)
{
	if (o->scale > 0 && (o->xscale > 0 || o->yscale > 0)) {
		error_set("-s and -xscale/-yscale: choose one (as gdaldem)");
		return -1;
	}
	if ((o->xscale > 0) != (o->yscale > 0)) {
		error_set("%s: give -xscale and -yscale together (as gdaldem)",
		          o->xscale > 0 ? "-xscale" : "-yscale");
		return -1;
	}
	if (o->colormap && o->colormap2d) {
		error_set("--colormap and --colormap2d: choose one");
		return -1;
	}
	if (o->has_azimuth2 && !o->colormap2d) {
		error_set("-az2: the second light is used only by --colormap2d");
		return -1;
	}
	if (o->has_gamma && !(o->colormap && strcmp(o->colormap, "gamma") == 0)) {
		error_set("--gamma: applies only to --colormap gamma");
		return -1;
	}
	if (o->has_blend && !o->tint) {
		error_set("--blend: applies only with --tint");
		return -1;
	}
	bool exr = strcasecmp(o->format, "EXR") == 0;
	if (exr && o->has_type && o->type != GDT_Float32) {
		error_set("-of EXR: EXR output is Float32 (drop -ot)");
		return -1;
	}
	if (o->has_outsize && o->has_tr) {
		error_set("-outsize and -tr: choose one");
		return -1;
	}
	if (o->focus_radius > 0 && !o->has_focus) {
		error_set("--focus-radius: needs --focus");
		return -1;
	}
	if (o->principal > 0 && !shade_find(o->method)->multiscale) {
		error_set("--principal: -m %s has no bands to light; the "
		          "adjustment needs a multiscale method (exaggerated)",
		          o->method);
		return -1;
	}
	if (o->has_focus && !shade_find(o->method)->multiscale) {
		error_set("--focus: -m %s has no detail bands to fade; attention "
		          "needs a multiscale method (exaggerated)", o->method);
		return -1;
	}
	bool texture = shade_find(o->method)->global;
	if (o->has_detail && !texture) {
		error_set("--detail: applies only to -m texture");
		return -1;
	}
	if (o->has_enhance && !texture) {
		error_set("--enhance: applies only to -m texture");
		return -1;
	}
	if (texture && o->colormap2d) {
		error_set("--colormap2d: -m texture has no light; a 2D colour map "
		          "needs two lights (use --colormap)");
		return -1;
	}
	/* Texture shading is global (texture_run.c): no tile pass to share
	 * with layers, nor one of its own to stack. */
	if (texture && (o->nlayers > 0 || o->aerial > 0)) {
		error_set("%s: not with -m texture (its global transform has no "
		          "layers)", o->nlayers > 0 ? "--layer" : "--aerial");
		return -1;
	}
	for (int i = 0; i < o->nlayers; i++)
		if (shade_find(o->layer[i].method)->global) {
			error_set("--layer %s: a global method is not a layer",
			          o->layer[i].method);
			return -1;
		}
	const struct shade_method *m = shade_find(o->method);
	if (!stack_searches(o) &&
	    (o->has_radius || o->has_directions || o->has_noise)) {
		error_set("%s: applies only to the horizon search (-m or --layer "
		          "svf, openness, openness-negative)",
		          o->has_radius ? "--radius" : o->has_directions
		                      ? "--directions" : "--noise-removal");
		return -1;
	}
	if (o->has_stretch && !shade_analytic(m)) {
		error_set("--stretch: -m %s gives a tone, not a quantity to "
		          "stretch (svf, openness, openness-negative, slope)",
		          o->method);
		return -1;
	}
	if (o->colormap2d && (shade_analytic(m) || o->nlayers > 0 ||
	                      o->aerial > 0)) {
		error_set("--colormap2d: %s", shade_analytic(m)
		          ? "-m is not lit: the 2D map needs two lights"
		          : "the 2D map's two lights take no layers or aerial "
		            "perspective");
		return -1;
	}
	if (o->layers) {
		if (!m->multiscale && !shade_analytic(m) && o->nlayers == 0) {
			error_set("--layers: -m %s has a single term; layers need a "
			          "multiscale method (exaggerated), an analytic one or "
			          "--layer", o->method);
			return -1;
		}
		if (!exr && o->type != GDT_Float32) {
			error_set("--layers: the terms are signed floats; write -of EXR "
			          "or -ot Float32");
			return -1;
		}
	}
	return 0;
}

/* The options of a raster render that a web tile pyramid has no use
 * for (its tiles are 8-bit PNG or WebP of whole zooms), by whether one
 * was given. */
static const char *raster_only(const struct options *o)
{
	if (o->has_format)
		return "-of";
	if (o->create_options)
		return "-co";
	if (o->has_type && o->type != GDT_Byte)
		return "-ot";
	if (o->has_srcwin)
		return "-srcwin";
	if (o->has_projwin)
		return "-projwin";
	if (o->has_outsize)
		return "-outsize";
	if (o->has_tr)
		return "-tr";
	if (o->layers)
		return "--layers";
	if (o->tune)
		return "--tune";
	if (o->has_focus)
		return "--focus";
	return NULL;
}

/* The pyramid's options (method.md 13), checked once all are read. */
static int check_tiles(const struct options *o)
{
	bool pyramid = o->tiles || o->list_blocks;
	const char *tile_only = o->has_zoom ? "--zoom"
	                      : o->has_tile_size ? "--tile-size"
	                      : o->has_tile_format ? "--tile-format"
	                      : o->has_zoom_exaggeration ? "--zoom-exaggeration"
	                      : o->tile_name ? "--tile-name" : NULL;
	if (!pyramid && tile_only) {
		error_set("%s: applies only with --tiles (or --list-blocks)",
		          tile_only);
		return -1;
	}
	if (o->has_block && !o->tiles) {
		error_set("--block: renders one job of a pyramid; give --tiles too");
		return -1;
	}
	/* A pyramid's zooms are rendered by the tile pass of the lit methods
	 * alone: not yet the global texture transform, the horizon search or
	 * the layers over it. */
	const struct shade_method *m = shade_find(o->method);
	if (pyramid && (m->global || shade_analytic(m) || o->nlayers > 0 ||
	                o->aerial > 0)) {
		error_set("--tiles: %s is not rendered as a tile pyramid (the "
		          "shading methods are: exaggerated, toon, cosine, lambert, "
		          "multidirectional, combined, igor, curvature)",
		          m->global || shade_analytic(m) ? o->method
		          : o->nlayers > 0 ? "--layer" : "--aerial");
		return -1;
	}
	if (o->has_block && o->list_blocks) {
		error_set("--block and --list-blocks: choose one");
		return -1;
	}
	if (!pyramid)
		return 0;
	const char *r = raster_only(o);
	if (r) {
		error_set("%s: not with %s (a pyramid's tiles are 8-bit %s of "
		          "whole zooms%s)", r, o->tiles ? "--tiles" : "--list-blocks",
		          "PNG or WebP", strcmp(r, "--focus") == 0
		              ? "; attention is for a single raster" : "");
		return -1;
	}
	if (o->output && strcmp(o->output, "-") == 0 && !o->list_blocks) {
		error_set("--tiles: OUTPUT is an MBTiles file (.mbtiles) or a "
		          "folder, not standard output");
		return -1;
	}
	return 0;
}

/* --merge: parts in, one MBTiles file out, nothing else. */
static int check_merge(const struct options *o)
{
	if (o->tiles || o->list_blocks || o->explain || o->tune) {
		error_set("--merge: joins parts only (not with %s)",
		          o->tiles ? "--tiles" : o->list_blocks ? "--list-blocks"
		          : o->explain ? "--explain" : "--tune");
		return -1;
	}
	size_t n = strlen(o->merge), k = strlen(".mbtiles");
	if (!(n > k && strcasecmp(o->merge + n - k, ".mbtiles") == 0)) {
		error_set("--merge %s: OUT must be an MBTiles file (.mbtiles); the "
		          "parts of an XYZ folder are joined by copying them into one "
		          "(cp -r, rsync)", o->merge);
		return -1;
	}
	return 0;
}

/* How many values an option takes, when more than one (gdal_translate's
 * and gdalwarp's habit), else 0. */
static int option_values(const char *a)
{
	if (*a == '-')
		a++;
	if (*a == '-')
		a++;
	if (strcmp(a, "srcwin") == 0 || strcmp(a, "projwin") == 0)
		return 4;
	if (strcmp(a, "outsize") == 0 || strcmp(a, "tr") == 0)
		return 2;
	if (strcmp(a, "block") == 0)
		return 5;
	return 0;
}

/* -srcwin and -projwin take four values, as in gdal_translate; getopt
 * takes one, so the four are joined into "A,B,C,D" first (values may be
 * negative, and getopt would take them for options).  The new vector
 * and the joined strings (listed in *VALUES) are freed by opt_free(). */
static char **join_windows(int *argc, char **argv, char ***values)
{
	char **out = calloc((size_t)*argc + 1, sizeof *out);
	*values = calloc((size_t)*argc + 1, sizeof **values);
	if (!out || !*values) {
		free(out);
		free(*values);
		*values = NULL;
		return NULL;
	}
	int n = 0, nv = 0;
	for (int i = 0; i < *argc; i++) {
		if (strcmp(argv[i], "--") == 0) {
			while (i < *argc)
				out[n++] = argv[i++];
			break;
		}
		out[n++] = argv[i];
		int nvals = option_values(argv[i]);
		if (nvals == 0 || i + nvals >= *argc)
			continue;
		size_t len = (size_t)nvals;
		for (int k = 1; k <= nvals; k++)
			len += strlen(argv[i + k]);
		char *j = malloc(len);
		if (!j)
			continue;
		j[0] = '\0';
		for (int k = 1; k <= nvals; k++) {
			strcat(j, argv[i + k]);
			if (k < nvals)
				strcat(j, ",");
		}
		out[n++] = j;
		(*values)[nv++] = j;
		i += nvals;
	}
	out[n] = NULL;
	*argc = n;
	return out;
}

/* The entry getopt's value C stands for: entry C - FIRST, or the one
 * whose letter C is. */
static const struct opt_entry *entry_of(int c, int first)
{
	if (c >= first && c < first + (int)opt_table_size)
		return &opt_table[c - first];
	for (size_t i = 0; i < opt_table_size; i++)
		if (opt_table[i].letter == c)
			return &opt_table[i];
	return NULL;
}

/* E's name in messages: its label, or the first of its names ("-az" of
 * "-az, --azimuth"). */
static void label_of(const struct opt_entry *e, char *buf, size_t size)
{
	const char *names = e->label ? e->label : e->names;
	size_t n = strcspn(names, ",");
	snprintf(buf, size, "%.*s", (int)n, names);
}

enum opt_result opt_parse(int argc, char **argv, struct options *o)
{
	/* getopt's value of entry I is FIRST_ENTRY + I (its letter for a
	 * short option); a foreign option's, FOREIGN. */
	enum { FIRST_ENTRY = 256 };
	const int foreign_val = FIRST_ENTRY + (int)opt_table_size;
	struct option longopts[2 * opt_table_size + NFOREIGN + 1];
	size_t n = 0;
	char shorts[64] = ":";
	defaults(o);
	for (size_t i = 0; i < opt_table_size; i++) {
		const struct opt_entry *e = &opt_table[i];
		for (int k = 0; k < 2 && e->longs[k]; k++)
			longopts[n++] = (struct option){ e->longs[k],
				e->arg ? required_argument : no_argument, NULL,
				FIRST_ENTRY + (int)i };
		if (e->letter) {
			size_t l = strlen(shorts);
			shorts[l] = (char)e->letter;
			shorts[l + 1] = e->arg ? ':' : '\0';
			shorts[l + 2] = '\0';
		}
	}
	size_t first_foreign = n;
	for (size_t i = 0; i < NFOREIGN; i++)
		longopts[n++] = (struct option){ foreign[i].name, no_argument, NULL,
		                                 foreign_val };
	longopts[n] = (struct option){ 0 };
	char **joined = join_windows(&argc, argv, &o->joined_values);
	if (joined)
		argv = o->joined = joined;
	opterr = 0;
	optind = 0;   /* 0, not 1: GNU getopt then forgets a previous scan's
	               * position inside an argument (found by fuzzing) */
	int c, li = -1;
	while ((c = getopt_long_only(argc, argv, shorts, longopts, &li)) != -1) {
		if (c == foreign_val) {
			const struct foreign *f = &foreign[li - first_foreign];
			const char *bad = argv[optind - 1];
			msg_error("%s%s is a %s option that exshade does not "
			          "support%s%s", bad[1] == '-' ? "--" : "-", f->name,
			          f->whose, f->hint ? ": " : "", f->hint ? f->hint : "");
			return OPT_EXIT_USAGE;
		}
		if (c == '?' || c == ':') {
			const char *bad = argv[optind - 1];
			if (c == ':')
				msg_error("%s needs a value; try 'exshade --help'", bad);
			else
				msg_error("unknown option '%s'; try 'exshade --help'", bad);
			return OPT_EXIT_USAGE;
		}
		const struct opt_entry *e = entry_of(c, FIRST_ENTRY);
		if (!e) {
			msg_error("internal: option %d", c);
			return OPT_EXIT_USAGE;
		}
		char label[32];
		label_of(e, label, sizeof label);
		if (e->has)
			*((bool *)((char *)o + e->has - 1)) = true;
		int t = e->take(e, label, optarg, o);
		if (t > 0)
			return OPT_EXIT_OK;
		if (t < 0) {
			msg_error("%s", error_message());
			return OPT_EXIT_USAGE;
		}
	}
	int rest = argc - optind;
	if (o->merge) {
		if (rest < 1) {
			msg_error("--merge %s: no PARTS; usage: exshade --merge "
			          "OUT.mbtiles PARTS...", o->merge);
			return OPT_EXIT_USAGE;
		}
		o->parts = argv + optind;
		o->nparts = rest;
		if (check_merge(o) < 0) {
			msg_error("%s", error_message());
			return OPT_EXIT_USAGE;
		}
		return OPT_RUN;
	}
	if (o->list_blocks && rest != 1) {
		msg_error("--list-blocks: %s; usage: exshade --list-blocks "
		          "[OPTION]... INPUT", rest < 1 ? "INPUT is required"
		                                        : "INPUT only, no OUTPUT");
		return OPT_EXIT_USAGE;
	}
	if (rest != 2 && !((o->explain || o->list_blocks) && rest == 1)) {
		msg_error("%s; usage: exshade [OPTION]... INPUT OUTPUT "
		          "(try 'exshade --help')",
		          rest < 2 ? "INPUT and OUTPUT are required"
		                   : "too many arguments");
		return OPT_EXIT_USAGE;
	}
	o->input = argv[optind];
	o->output = rest == 2 ? argv[optind + 1] : NULL;
	if (!o->has_format && !o->tune && !o->tiles && o->output)
		o->format = format_for(o->output);
	if (resolve_variant(o) < 0 || apply_preset(o) < 0 ||
	    check_combinations(o) < 0 || check_tiles(o) < 0) {
		msg_error("%s", error_message());
		return OPT_EXIT_USAGE;
	}
	/* Curvature per cell is a few hundredths on rough 30-90 m DEMs: 30
	 * would saturate most of them. */
	if (!o->has_exaggeration && strcmp(o->method, "curvature") == 0)
		o->exaggeration = 3;
	return OPT_RUN;
}

void opt_free(struct options *o)
{
	CSLDestroy(o->create_options);
	o->create_options = NULL;
	for (int i = 0; o->joined_values && o->joined_values[i]; i++)
		free(o->joined_values[i]);
	free(o->joined_values);
	free(o->joined);
	o->joined_values = NULL;
	o->joined = NULL;
}

double opt_render_cache(double mem_limit)
{
	return mem_limit / 32;
}

double opt_copy_cache(double mem_limit)
{
	return mem_limit / 8;
}
