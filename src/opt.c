/* opt.c - the option table, parsing and --help. */
#include <errno.h>
#include <float.h>
#include <getopt.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

#include <cpl_string.h>
#include <gdal.h>

#include "compose.h"
#include "exshade.h"
#include "msg.h"
#include "opt.h"
#include "shade.h"
#include "smooth.h"

/* Numbers whose range is open at one end use the nearest double. */
#define BIG 1e300
/* The gain and the contrast multiply float terms: beyond this, a term
 * of 0 would become inf * 0. */
#define GAIN_MAX 1e9
#define MAX_SIZE (1024.0 * 1024 * 1024 * 1024 * 1024)

enum {
	O_METHOD = 'm', O_ZFACTOR = 'z', O_SCALE = 's', O_EXAG = 'a',
	O_SCALES = 'n', O_POWER = 'p', O_BAND = 'b', O_QUIET = 'q',
	O_HELP = 'h', O_THREADS = 'j',
	O_AZ = 256, O_ALT, O_SIGMA, O_CONTRAST, O_OF, O_CO, O_OT, O_EXPLAIN,
	O_VERSION, O_SMOOTH, O_MEMLIMIT, O_SRCWIN, O_PROJWIN,
	O_AZ2, O_COLORMAP, O_GAMMA, O_COLORMAP2D, O_TINT, O_BLEND, O_ALPHA,
	O_LAYERS, O_FOCUS, O_FOCUS_RADIUS, O_PRINCIPAL, O_OUTSIZE, O_TR,
	O_TUNE, O_TUNE_SIZE,
	O_ALG, O_XSCALE, O_YSCALE, O_COMBINED, O_MULTIDIRECTIONAL, O_IGOR,
	O_VARIANT, O_COMPUTE_EDGES, O_FOREIGN,
};

/* One table: getopt's names, the help text and the man page's order. */
struct opt_entry {
	const char *group;        /* non-NULL starts a group in --help */
	const char *names;        /* as shown in --help */
	const char *arg;          /* metavariable, NULL for a flag */
	const char *help;
	const char *longs[2];     /* getopt_long_only names */
	int id;
};

static const struct opt_entry table[] = {
	{ "Shading", "-m, --method", "NAME",
	  "exaggerated (default), toon, cosine, lambert, multidirectional, "
	  "combined, igor or curvature",
	  { "method" }, O_METHOD },
	{ NULL, "-alg, --gradient-alg", "NAME",
	  "slopes of the finest normals: Horn (default) or ZevenbergenThorne, "
	  "as gdaldem", { "alg", "gradient-alg" }, O_ALG },
	{ NULL, "-az, --azimuth", "DEG",
	  "light azimuth, clockwise from north (default 315)",
	  { "az", "azimuth" }, O_AZ },
	{ NULL, "-alt, --altitude", "DEG",
	  "light altitude above the horizon, 0..90 (default 45)",
	  { "alt", "altitude" }, O_ALT },
	{ NULL, "-a, --exaggeration", "A",
	  "soft-toon gain a, 0..1e9 (default 30; 3 for -m curvature)",
	  { "exaggeration" }, O_EXAG },
	{ NULL, "-n, --scales", "N",
	  "number of smoothing scales b, 1..16 (default: from the raster size)",
	  { "scales" }, O_SCALES },
	{ NULL, "--sigma", "W",
	  "finest smoothing width sigma1: a ground width (30m, 1.5km, 100ft) "
	  "or pixels of the finer direction of the centre row (default 1)",
	  { "sigma" }, O_SIGMA },
	{ NULL, "-p, --power", "P",
	  "band weights k_i proportional to sigma_i^P, -10..10 (default -0.5)",
	  { "power" }, O_POWER },
	{ NULL, "--contrast", "K",
	  "sum of the band weights, 0..1e9 (default 1)", { "contrast" },
	  O_CONTRAST },
	{ NULL, "--smooth", "NAME",
	  "how the smoothed normals are computed: pyramid (default) or exact",
	  { "smooth" }, O_SMOOTH },
	{ NULL, "--principal", "S",
	  "nudge each band's light toward the principal direction, strength "
	  "S sigma_i^2, >= 0 (default 0: off)", { "principal" }, O_PRINCIPAL },
	{ NULL, "--focus", "X,Y",
	  "attention: detail falls off away from this point (input CRS)",
	  { "focus" }, O_FOCUS },
	{ NULL, "--focus-radius", "R",
	  "ground distance where the finest detail is gone (default: a "
	  "quarter of the smaller side)", { "focus-radius" }, O_FOCUS_RADIUS },
	{ "Colour", "--colormap", "NAME|FILE",
	  "colour map of the shading: gray, gamma, gooch, or a gdaldem "
	  "color-relief file of levels 0..1", { "colormap" }, O_COLORMAP },
	{ NULL, "--gamma", "G",
	  "the gamma map's exponent: c^(1/G), > 0 (default 2.2)",
	  { "gamma" }, O_GAMMA },
	{ NULL, "--colormap2d", "NAME|FILE",
	  "2D colour map of (c, c') from two lights: duotone, gray2d "
	  "or an image file", { "colormap2d" }, O_COLORMAP2D },
	{ NULL, "-az2, --azimuth2", "DEG",
	  "azimuth of the second light (default 45); needs --colormap2d",
	  { "az2", "azimuth2" }, O_AZ2 },
	{ NULL, "--tint", "FILE",
	  "hypsometric tint: a gdaldem color-relief file of heights, "
	  "blended with the shading", { "tint" }, O_TINT },
	{ NULL, "--blend", "MODE",
	  "how the tint and the shading combine: multiply (default) or soft",
	  { "blend" }, O_BLEND },
	{ NULL, "-alpha", NULL,
	  "add an alpha band: 0 on nodata, opaque elsewhere", { "alpha" },
	  O_ALPHA },
	{ NULL, "--layers", NULL,
	  "add one band per term of eq. 5 (EXR or -ot Float32)",
	  { "layers" }, O_LAYERS },
	{ "Geometry", "-z, --zfactor", "F",
	  "vertical exaggeration of the heights, > 0 (default 1)",
	  { "zfactor" }, O_ZFACTOR },
	{ NULL, "-s, --scale", "F",
	  "horizontal units times F give vertical units, as gdaldem "
	  "(default: from the CRS)", { "scale", "s" }, O_SCALE },
	{ NULL, "-xscale, --xscale", "F",
	  "as -s for the east-west spacing only; with -yscale", { "xscale" },
	  O_XSCALE },
	{ NULL, "-yscale, --yscale", "F",
	  "as -s for the north-south spacing only; with -xscale", { "yscale" },
	  O_YSCALE },
	{ NULL, "-b, --band", "N", "input band (default 1)", { "band", "b" },
	  O_BAND },
	{ "gdaldem hillshade", "-combined", NULL, "-m combined",
	  { "combined" }, O_COMBINED },
	{ NULL, "-multidirectional", NULL, "-m multidirectional",
	  { "multidirectional" }, O_MULTIDIRECTIONAL },
	{ NULL, "-igor", NULL, "-m igor", { "igor" }, O_IGOR },
	{ NULL, "--variant", "NAME",
	  "as gdal raster hillshade: regular (-m lambert), combined, "
	  "multidirectional or Igor", { "variant" }, O_VARIANT },
	{ NULL, "-compute_edges", NULL,
	  "accepted: the edges are always computed", { "compute_edges" },
	  O_COMPUTE_EDGES },
	{ "Output", "-of", "FORMAT",
	  "GTiff, COG, PNG ... any GDAL format that writes, or EXR (default: from "
	  "OUTPUT's extension, GTiff for .tif or none)",
	  { "of", "f" }, O_OF },
	{ NULL, "-co", "NAME=VALUE", "creation option, repeatable",
	  { "co" }, O_CO },
	{ NULL, "-ot", "TYPE", "Byte (default), UInt16 or Float32 (EXR: always Float32)",
	  { "ot" }, O_OT },
	{ NULL, "-srcwin", "X Y W H",
	  "render only this window (pixels), with the context around it",
	  { "srcwin" }, O_SRCWIN },
	{ NULL, "-projwin", "ULX ULY LRX LRY",
	  "render only this window (coordinates of the input CRS)",
	  { "projwin" }, O_PROJWIN },
	{ NULL, "-outsize", "W H",
	  "output size in pixels, at most the window's (0 for one: keep the "
	  "aspect); the render averaged down", { "outsize" }, O_OUTSIZE },
	{ NULL, "-tr", "XRES YRES",
	  "output pixel size in CRS units, at least the input's", { "tr" },
	  O_TR },
	{ "Resources", "--mem-limit", "SIZE",
	  "working memory for tiles, e.g. 512M, 2G (default 512M)",
	  { "mem-limit" }, O_MEMLIMIT },
	{ NULL, "-j, --threads", "N",
	  "threads (default: one per core); the output is the same for any N",
	  { "threads" }, O_THREADS },
	{ "Tuning page", "--tune", NULL,
	  "write OUTPUT as one self-contained HTML page that re-shades live "
	  "(WebGL2) as sliders move", { "tune" }, O_TUNE },
	{ NULL, "--tune-size", "N",
	  "without a window, the page's longer side: the DEM averaged down to "
	  "N pixels, 16..4096 (default 1024)", { "tune-size" }, O_TUNE_SIZE },
	{ "Other", "-q, --quiet", NULL, "no progress", { "quiet" }, O_QUIET },
	{ NULL, "--explain", NULL,
	  "print the plan to stdout and exit without rendering",
	  { "explain" }, O_EXPLAIN },
	{ NULL, "-h, --help", NULL, "this help, then exit", { "help" },
	  O_HELP },
	{ NULL, "--version", NULL, "the version, then exit", { "version" },
	  O_VERSION },
};
#define NOPT (sizeof table / sizeof table[0])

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

static void print_help(void)
{
	printf("Usage: exshade [OPTION]... INPUT OUTPUT\n"
	       "Shade the elevation raster INPUT (any format GDAL reads) into\n"
	       "the georeferenced relief image OUTPUT.\n");
	for (size_t i = 0; i < NOPT; i++) {
		const struct opt_entry *e = &table[i];
		char left[64];
		if (e->group)
			printf("\n%s:\n", e->group);
		snprintf(left, sizeof left, "%s%s%s", e->names, e->arg ? " " : "",
		         e->arg ? e->arg : "");
		printf("  %-26s %s\n", left, e->help);
	}
	printf("\nExit status: 0 success, 1 error, 2 bad command line.\n"
	       "See exshade(1) for the methods, their formulas and examples.\n");
}

int opt_number(const char *option, const char *text, double lo, double hi,
               double *out)
{
	char *end;
	errno = 0;
	double v = strtod(text, &end);
	/* Decimal only: strtod also reads hexadecimal ("0x10"). */
	if (*text == '\0' || *end != '\0' || end == text ||
	    strpbrk(text, "xX")) {
		error_set("%s: '%s' is not a number", option, text);
		return -1;
	}
	if (errno == ERANGE && fabs(v) < 1.0) {
		error_set("%s: %s is out of range (a value other than 0 must be at "
		          "least %g in size)", option, text, DBL_MIN);
		return -1;
	}
	if (!isfinite(v) || errno == ERANGE) {
		error_set("%s: '%s' is not a finite number", option, text);
		return -1;
	}
	if (v < lo || v > hi) {
		error_set("%s: %s is out of range (%g to %g)", option, text, lo, hi);
		return -1;
	}
	*out = v;
	return 0;
}

int opt_size(const char *option, const char *text, double lo, double *out)
{
	char *end;
	errno = 0;
	double v = strtod(text, &end);
	if (*text == '\0' || end == text || !isfinite(v) || v < 0) {
		error_set("%s: '%s' is not a size (such as 512M or 2G)", option,
		          text);
		return -1;
	}
	double mult = 1;
	switch (*end) {
	case 'k': case 'K': mult = 1024.0; end++; break;
	case 'm': case 'M': mult = 1024.0 * 1024; end++; break;
	case 'g': case 'G': mult = 1024.0 * 1024 * 1024; end++; break;
	case 't': case 'T': mult = 1024.0 * 1024 * 1024 * 1024; end++; break;
	}
	if (mult > 1 && *end == 'i')
		end++;
	if (*end == 'b' || *end == 'B')
		end++;
	if (*end != '\0') {
		error_set("%s: '%s' is not a size (such as 512M or 2G)", option,
		          text);
		return -1;
	}
	v *= mult;
	if (v > MAX_SIZE) {
		error_set("%s: %s is too large (at most 1024T)", option, text);
		return -1;
	}
	if (v < lo) {
		error_set("%s: %s is too small (at least %.0f MiB)", option, text,
		          lo / (1024.0 * 1024));
		return -1;
	}
	*out = v;
	return 0;
}

/* "A,B,C,D" (what join_windows makes of the N values) into V; an empty
 * value is a value that is not a number. */
static int n_numbers(const char *option, const char *text, int want,
                     double *v)
{
	char buf[512];
	int n = 0;
	snprintf(buf, sizeof buf, "%s", text);
	for (char *t = buf; t; n++) {
		char *comma = strchr(t, ',');
		if (comma)
			*comma = '\0';
		if (n == want) {
			n++;
			break;
		}
		if (opt_number(option, t, -BIG, BIG, &v[n]) < 0)
			return -1;
		t = comma ? comma + 1 : NULL;
	}
	if (n != want) {
		error_set("%s: needs %d values", option, want);
		return -1;
	}
	return 0;
}

static int four_numbers(const char *option, const char *text, double v[4])
{
	return n_numbers(option, text, 4, v);
}

int opt_integer(const char *option, const char *text, long lo, long hi,
                int *out)
{
	char *end;
	errno = 0;
	long v = strtol(text, &end, 10);
	if (*text == '\0' || *end != '\0') {
		error_set("%s: '%s' is not a whole number", option, text);
		return -1;
	}
	if (errno == ERANGE || v < lo || v > hi) {
		error_set("%s: %s is out of range (%ld to %ld)", option, text, lo,
		          hi);
		return -1;
	}
	*out = (int)v;
	return 0;
}


/* A number in (0, HI]. */
static int positive(const char *option, const char *text, double hi,
                    double *out)
{
	if (opt_number(option, text, 0, hi, out) < 0)
		return -1;
	if (*out <= 0) {
		error_set("%s: must be greater than 0", option);
		return -1;
	}
	return 0;
}

/* --sigma: a bare number (pixels of the reference spacing), or a ground
 * width with its unit: m, km, ft (method.md 3b). */
static int opt_sigma(const char *arg, struct options *o)
{
	static const struct { const char *suffix; double metres; } units[] = {
		{ "km", 1000.0 }, { "ft", 0.3048 }, { "m", 1.0 },
	};
	size_t n = strlen(arg);
	o->sigma_unit = 0;
	o->sigma_suffix = "";
	for (size_t i = 0; i < sizeof units / sizeof units[0]; i++) {
		size_t k = strlen(units[i].suffix);
		if (n > k && strcmp(arg + n - k, units[i].suffix) == 0) {
			char num[64];
			if (n - k >= sizeof num) {
				error_set("--sigma: '%s' is not a number", arg);
				return -1;
			}
			memcpy(num, arg, n - k);
			num[n - k] = '\0';
			o->sigma_unit = units[i].metres;
			o->sigma_suffix = units[i].suffix;
			if (opt_number("--sigma", num, -1e12, 1e12, &o->sigma) < 0) {
				error_set("--sigma: '%s' is not a number of pixels, or of "
				          "m, km or ft", arg);
				return -1;
			}
			return positive("--sigma", num, 1e12, &o->sigma);
		}
	}
	return positive("--sigma", arg, 1e6, &o->sigma);
}

/* A gdaldem flag FLAG (-combined ...) that names method METHOD. */
static int variant(struct options *o, const char *flag, const char *method)
{
	if (o->variant && strcmp(o->variant, method) != 0) {
		error_set("%s and %s: choose one (as gdaldem)", o->variant_flag,
		          flag);
		return -1;
	}
	o->variant = method;
	o->variant_flag = flag;
	return 0;
}

static int take(int id, const char *arg, struct options *o)
{
	switch (id) {
	case O_METHOD:
		if (!shade_find(arg)) {
			error_set("-m: unknown method '%s' (exaggerated, toon, cosine, "
			          "lambert, multidirectional, combined, igor, curvature)",
			          arg);
			return -1;
		}
		o->method = arg;
		o->has_method = true;
		return 0;
	case O_ALG:
		if (strcasecmp(arg, "Horn") == 0)
			o->zt = false;
		else if (strcasecmp(arg, "ZevenbergenThorne") == 0)
			o->zt = true;
		else {
			error_set("-alg: '%s' is not Horn or ZevenbergenThorne", arg);
			return -1;
		}
		return 0;
	case O_XSCALE:
		return positive("-xscale", arg, BIG, &o->xscale);
	case O_YSCALE:
		return positive("-yscale", arg, BIG, &o->yscale);
	case O_COMBINED:
		return variant(o, "-combined", "combined");
	case O_MULTIDIRECTIONAL:
		return variant(o, "-multidirectional", "multidirectional");
	case O_IGOR:
		return variant(o, "-igor", "igor");
	case O_VARIANT: {
		static const char *const names[][2] = {
			{ "regular", "lambert" }, { "combined", "combined" },
			{ "multidirectional", "multidirectional" }, { "Igor", "igor" },
		};
		for (size_t i = 0; i < sizeof names / sizeof names[0]; i++)
			if (strcasecmp(arg, names[i][0]) == 0)
				return variant(o, "--variant", names[i][1]);
		error_set("--variant: '%s' is not regular, combined, multidirectional "
		          "or Igor", arg);
		return -1;
	}
	case O_COMPUTE_EDGES:
		return 0;
	case O_SMOOTH:
		if (!smooth_find(arg)) {
			error_set("--smooth: unknown smoothing '%s' (pyramid, exact)",
			          arg);
			return -1;
		}
		o->smooth = arg;
		return 0;
	case O_AZ:
		return opt_number("-az", arg, -BIG, BIG, &o->azimuth);
	case O_ALT:
		return opt_number("-alt", arg, 0, 90, &o->altitude);
	case O_ZFACTOR:
		return positive("-z", arg, BIG, &o->zfactor);
	case O_SCALE:
		return positive("-s", arg, BIG, &o->scale);
	case O_EXAG:
		o->has_exaggeration = true;
		return opt_number("-a", arg, 0, GAIN_MAX, &o->exaggeration);
	case O_SCALES:
		return opt_integer("-n", arg, 1, XS_MAX_SCALES, &o->scales);
	case O_SIGMA:
		return opt_sigma(arg, o);
	case O_POWER:
		return opt_number("-p", arg, -10, 10, &o->power);
	case O_CONTRAST:
		return opt_number("--contrast", arg, 0, GAIN_MAX, &o->contrast);
	case O_BAND:
		return opt_integer("-b", arg, 1, 1000000, &o->band);
	case O_OF:
		o->format = arg;
		o->has_format = true;
		return 0;
	case O_CO:
		if (!strchr(arg, '=')) {
			error_set("-co: '%s' is not NAME=VALUE", arg);
			return -1;
		}
		o->create_options = CSLAddString(o->create_options, arg);
		return 0;
	case O_OT:
		o->has_type = true;
		if (strcmp(arg, "Byte") == 0)
			o->type = GDT_Byte;
		else if (strcmp(arg, "UInt16") == 0)
			o->type = GDT_UInt16;
		else if (strcmp(arg, "Float32") == 0)
			o->type = GDT_Float32;
		else {
			error_set("-ot: '%s' is not Byte, UInt16 or Float32", arg);
			return -1;
		}
		return 0;
	case O_MEMLIMIT:
		return opt_size("--mem-limit", arg, 16.0 * 1024 * 1024, &o->mem_limit);
	case O_THREADS:
		return opt_integer("--threads", arg, 1, 1024, &o->threads);
	case O_SRCWIN: {
		double v[4];
		if (four_numbers("-srcwin", arg, v) < 0)
			return -1;
		for (int i = 0; i < 4; i++) {
			if (v[i] != floor(v[i]) || fabs(v[i]) > 2e9) {
				error_set("-srcwin: %g is not a whole number of pixels",
				          v[i]);
				return -1;
			}
			o->srcwin[i] = (int)v[i];
		}
		if (o->srcwin[2] < 1 || o->srcwin[3] < 1) {
			error_set("-srcwin: the window is empty");
			return -1;
		}
		o->has_srcwin = true;
		return 0;
	}
	case O_OUTSIZE: {
		double v[2];
		if (n_numbers("-outsize", arg, 2, v) < 0)
			return -1;
		for (int i = 0; i < 2; i++) {
			if (v[i] != floor(v[i]) || v[i] < 0 || v[i] > 2e9) {
				error_set("-outsize: %g is not a whole number of pixels",
				          v[i]);
				return -1;
			}
			o->outsize[i] = (int)v[i];
		}
		if (o->outsize[0] == 0 && o->outsize[1] == 0) {
			error_set("-outsize: 0 0 is no size");
			return -1;
		}
		o->has_outsize = true;
		return 0;
	}
	case O_TR:
		if (n_numbers("-tr", arg, 2, o->tr) < 0)
			return -1;
		if (!(o->tr[0] > 0 && o->tr[1] > 0)) {
			error_set("-tr: the resolution must be greater than 0");
			return -1;
		}
		o->has_tr = true;
		return 0;
	case O_PROJWIN:
		if (four_numbers("-projwin", arg, o->projwin) < 0)
			return -1;
		o->has_projwin = true;
		return 0;
	case O_AZ2:
		o->has_azimuth2 = true;
		return opt_number("-az2", arg, -BIG, BIG, &o->azimuth2);
	case O_COLORMAP:
		o->colormap = arg;
		return 0;
	case O_COLORMAP2D:
		o->colormap2d = arg;
		return 0;
	case O_TINT:
		o->tint = arg;
		return 0;
	case O_GAMMA:
		o->has_gamma = true;
		return positive("--gamma", arg, 1e6, &o->gamma);
	case O_BLEND:
		o->has_blend = true;
		if (strcmp(arg, "multiply") == 0)
			o->blend = COMPOSE_MULTIPLY;
		else if (strcmp(arg, "soft") == 0)
			o->blend = COMPOSE_SOFT;
		else {
			error_set("--blend: '%s' is not multiply or soft", arg);
			return -1;
		}
		return 0;
	case O_ALPHA:
		o->alpha = true;
		return 0;
	case O_FOCUS: {
		const char *comma = strchr(arg, ',');
		char x[256];
		if (!comma || (size_t)(comma - arg) >= sizeof x) {
			error_set("--focus: '%s' is not X,Y", arg);
			return -1;
		}
		snprintf(x, sizeof x, "%.*s", (int)(comma - arg), arg);
		if (opt_number("--focus", x, -BIG, BIG, &o->focus[0]) < 0 ||
		    opt_number("--focus", comma + 1, -BIG, BIG, &o->focus[1]) < 0)
			return -1;
		o->has_focus = true;
		return 0;
	}
	case O_PRINCIPAL:
		return opt_number("--principal", arg, 0, 1e6, &o->principal);
	case O_FOCUS_RADIUS:
		return positive("--focus-radius", arg, BIG, &o->focus_radius);
	case O_LAYERS:
		o->layers = true;
		return 0;
	case O_QUIET:
		o->quiet = true;
		return 0;
	case O_EXPLAIN:
		o->explain = true;
		return 0;
	case O_TUNE:
		o->tune = true;
		return 0;
	case O_TUNE_SIZE:
		o->has_tune_size = true;
		return opt_integer("--tune-size", arg, 16, 4096, &o->tune_size);
	}
	error_set("internal: option %d", id);
	return -1;
}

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
	if (o->layers) {
		if (!shade_find(o->method)->multiscale) {
			error_set("--layers: -m %s has a single term; layers need a "
			          "multiscale method (exaggerated)", o->method);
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

enum opt_result opt_parse(int argc, char **argv, struct options *o)
{
	struct option longopts[2 * NOPT + NFOREIGN + 1];
	size_t n = 0;
	char shorts[64] = ":";
	defaults(o);
	for (size_t i = 0; i < NOPT; i++) {
		for (int k = 0; k < 2 && table[i].longs[k]; k++)
			longopts[n++] = (struct option){ table[i].longs[k],
				table[i].arg ? required_argument : no_argument, NULL,
				table[i].id };
		if (table[i].id < 256) {
			size_t l = strlen(shorts);
			shorts[l] = (char)table[i].id;
			shorts[l + 1] = table[i].arg ? ':' : '\0';
			shorts[l + 2] = '\0';
		}
	}
	size_t first_foreign = n;
	for (size_t i = 0; i < NFOREIGN; i++)
		longopts[n++] = (struct option){ foreign[i].name, no_argument, NULL,
		                                 O_FOREIGN };
	longopts[n] = (struct option){ 0 };
	char **joined = join_windows(&argc, argv, &o->joined_values);
	if (joined)
		argv = o->joined = joined;
	opterr = 0;
	optind = 0;   /* 0, not 1: GNU getopt then forgets a previous scan's
	               * position inside an argument (found by fuzzing) */
	int c, li = -1;
	while ((c = getopt_long_only(argc, argv, shorts, longopts, &li)) != -1) {
		if (c == O_FOREIGN) {
			const struct foreign *f = &foreign[li - first_foreign];
			const char *bad = argv[optind - 1];
			msg_error("%s%s is a %s option that exshade does not "
			          "support%s%s", bad[1] == '-' ? "--" : "-", f->name,
			          f->whose, f->hint ? ": " : "", f->hint ? f->hint : "");
			return OPT_EXIT_USAGE;
		}
		if (c == O_HELP) {
			print_help();
			return OPT_EXIT_OK;
		}
		if (c == O_VERSION) {
			printf("exshade %s (GDAL %s)\n", PACKAGE_VERSION,
			       GDALVersionInfo("RELEASE_NAME"));
			return OPT_EXIT_OK;
		}
		if (c == '?' || c == ':') {
			const char *bad = argv[optind - 1];
			if (c == ':')
				msg_error("%s needs a value; try 'exshade --help'", bad);
			else
				msg_error("unknown option '%s'; try 'exshade --help'", bad);
			return OPT_EXIT_USAGE;
		}
		if (take(c, optarg, o) < 0) {
			msg_error("%s", error_message());
			return OPT_EXIT_USAGE;
		}
	}
	int rest = argc - optind;
	if (rest != 2 && !(o->explain && rest == 1)) {
		msg_error("%s; usage: exshade [OPTION]... INPUT OUTPUT "
		          "(try 'exshade --help')",
		          rest < 2 ? "INPUT and OUTPUT are required"
		                   : "too many arguments");
		return OPT_EXIT_USAGE;
	}
	o->input = argv[optind];
	o->output = rest == 2 ? argv[optind + 1] : NULL;
	if (!o->has_format && !o->tune && o->output)
		o->format = format_for(o->output);
	if (resolve_variant(o) < 0 || check_combinations(o) < 0) {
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
