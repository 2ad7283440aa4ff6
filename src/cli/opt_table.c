/* opt_table.c - the option table and what each option's value does. */
#include <math.h>
#include <stdbool.h>
#include <stdio.h>
#include <string.h>
#include <strings.h>

#include <cpl_string.h>
#include <gdal.h>

#include "blend.h"
#include "compose.h"
#include "exshade.h"
#include "horizon.h"
#include "opt_table.h"
#include "shade.h"
#include "smooth.h"
#include "webmerc.h"

/* The gain and the contrast multiply float terms: beyond this, a term
 * of 0 would become inf * 0. */
#define GAIN_MAX 1e9

/* The field of O at offset AT. */
#define FIELD(type, o, at) ((type *)((char *)(o) + (at)))

/* Values of the generic kinds, into E's field. */
static int take_number(const struct opt_entry *e, const char *label,
                       const char *arg, struct options *o)
{
	return opt_number(label, arg, e->lo, e->hi, FIELD(double, o, e->at));
}

/* A number in (0, HI]. */
static int take_positive(const struct opt_entry *e, const char *label,
                         const char *arg, struct options *o)
{
	return opt_positive(label, arg, e->hi, FIELD(double, o, e->at));
}

static int take_integer(const struct opt_entry *e, const char *label,
                        const char *arg, struct options *o)
{
	return opt_integer(label, arg, (long)e->lo, (long)e->hi,
	                   FIELD(int, o, e->at));
}

/* A size in bytes, at least LO. */
static int take_size(const struct opt_entry *e, const char *label,
                     const char *arg, struct options *o)
{
	return opt_size(label, arg, e->lo, FIELD(double, o, e->at));
}

static int take_flag(const struct opt_entry *e, const char *label,
                     const char *arg, struct options *o)
{
	*FIELD(bool, o, e->at) = true;
	return 0;
}

/* The text itself (a name or a file, checked where it is used). */
static int take_string(const struct opt_entry *e, const char *label,
                       const char *arg, struct options *o)
{
	*FIELD(const char *, o, e->at) = arg;
	return 0;
}

/* Accepted for gdaldem's sake, and nothing to do. */
static int take_nothing(const struct opt_entry *e, const char *label,
                        const char *arg, struct options *o)
{
	return 0;
}

static int take_help(const struct opt_entry *e, const char *label,
                     const char *arg, struct options *o)
{
	opt_print_help();
	return 1;
}

static int take_version(const struct opt_entry *e, const char *label,
                        const char *arg, struct options *o)
{
	printf("exshade %s (GDAL %s)\n", PACKAGE_VERSION,
	       GDALVersionInfo("RELEASE_NAME"));
	return 1;
}

static int take_method(const struct opt_entry *e, const char *label,
                       const char *arg, struct options *o)
{
	char names[256];
	if (!shade_find(arg)) {
		error_set("-m: unknown method '%s' (%s)", arg,
		          shade_names(names, sizeof names));
		return -1;
	}
	o->method = arg;
	o->has_method = true;
	return 0;
}

/* A number in [LO, HI], or a fraction A/B of two (Brown's texture takes
 * its detail so: 2/3). */
static int take_ratio(const struct opt_entry *e, const char *label,
                      const char *arg, struct options *o)
{
	const char *slash = strchr(arg, '/');
	if (!slash)
		return take_number(e, label, arg, o);
	char a[64];
	double num, den;
	if ((size_t)(slash - arg) >= sizeof a ||
	    (snprintf(a, sizeof a, "%.*s", (int)(slash - arg), arg),
	     opt_number(label, a, -OPT_BIG, OPT_BIG, &num) < 0) ||
	    opt_positive(label, slash + 1, OPT_BIG, &den) < 0) {
		error_set("%s: '%s' is not a number or a fraction A/B", label, arg);
		return -1;
	}
	double v = num / den;
	if (!(v >= e->lo && v <= e->hi)) {
		error_set("%s: %s is out of range (%g to %g)", label, arg, e->lo,
		          e->hi);
		return -1;
	}
	*FIELD(double, o, e->at) = v;
	return 0;
}

static int take_alg(const struct opt_entry *e, const char *label,
                    const char *arg, struct options *o)
{
	o->has_alg = true;
	if (strcasecmp(arg, "Horn") == 0)
		o->zt = false;
	else if (strcasecmp(arg, "ZevenbergenThorne") == 0)
		o->zt = true;
	else {
		error_set("-alg: '%s' is not Horn or ZevenbergenThorne", arg);
		return -1;
	}
	return 0;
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

/* gdaldem's -combined, -multidirectional, -igor: E's method.  The flag
 * is kept for later messages: its names, which are the flag alone (the
 * label is the parser's buffer). */
static int take_gdaldem_flag(const struct opt_entry *e, const char *label,
                             const char *arg, struct options *o)
{
	return variant(o, e->names, e->method);
}

/* gdal raster hillshade's --variant NAME. */
static int take_variant(const struct opt_entry *e, const char *label,
                        const char *arg, struct options *o)
{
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

static int take_smooth(const struct opt_entry *e, const char *label,
                       const char *arg, struct options *o)
{
	if (!smooth_find(arg)) {
		error_set("--smooth: unknown smoothing '%s' (pyramid, exact)", arg);
		return -1;
	}
	o->smooth = arg;
	return 0;
}

/* A bare number (pixels of the reference spacing, at most PIXELS), or a
 * ground width with its unit: m, km, ft (method.md 3b), for OPTION:
 * *VALUE, *UNIT (metres per unit, 0 for pixels) and *SUFFIX. */
static int ground_width(const char *option, const char *arg, double pixels,
                        double *value, double *unit, const char **suffix)
{
	static const struct { const char *suffix; double metres; } units[] = {
		{ "km", 1000.0 }, { "ft", 0.3048 }, { "m", 1.0 },
	};
	size_t n = strlen(arg);
	*unit = 0;
	*suffix = "";
	for (size_t i = 0; i < sizeof units / sizeof units[0]; i++) {
		size_t k = strlen(units[i].suffix);
		if (n > k && strcmp(arg + n - k, units[i].suffix) == 0) {
			char num[64];
			if (n - k >= sizeof num) {
				error_set("%s: '%s' is not a number", option, arg);
				return -1;
			}
			memcpy(num, arg, n - k);
			num[n - k] = '\0';
			*unit = units[i].metres;
			*suffix = units[i].suffix;
			if (opt_number(option, num, -1e12, 1e12, value) < 0) {
				error_set("%s: '%s' is not a number of pixels, or of "
				          "m, km or ft", option, arg);
				return -1;
			}
			return opt_positive(option, num, 1e12, value);
		}
	}
	return opt_positive(option, arg, pixels, value);
}

/* --sigma: a bare number (pixels of the reference spacing), or a ground
 * width with its unit: m, km, ft (method.md 3b). */
static int take_sigma(const struct opt_entry *e, const char *label,
                      const char *arg, struct options *o)
{
	return ground_width("--sigma", arg, 1e6, &o->sigma, &o->sigma_unit,
	                    &o->sigma_suffix);
}

/* --radius: the same, the horizon search's (method.md 10). */
static int take_radius(const struct opt_entry *e, const char *label,
                       const char *arg, struct options *o)
{
	if (ground_width("--radius", arg, HORIZON_MAX_RADIUS, &o->radius,
	                 &o->radius_unit, &o->radius_suffix) < 0)
		return -1;
	if (o->radius_unit == 0 && o->radius < 1) {
		error_set("--radius: %s is out of range (1 to %g pixels)", arg,
		          HORIZON_MAX_RADIUS);
		return -1;
	}
	return 0;
}

/* --stretch LO,HI. */
static int take_stretch(const struct opt_entry *e, const char *label,
                        const char *arg, struct options *o)
{
	if (opt_numbers("--stretch", arg, 2, o->stretch) < 0)
		return -1;
	if (o->stretch[0] == o->stretch[1]) {
		error_set("--stretch: %g,%g is no range (LO and HI must differ)",
		          o->stretch[0], o->stretch[1]);
		return -1;
	}
	return 0;
}

/* --layer METHOD:MODE:OPACITY[:LO:HI] (method.md 11). */
static int take_layer(const struct opt_entry *e, const char *label,
                      const char *arg, struct options *o)
{
	char buf[256], *part[6];
	int n = 0;
	if (o->nlayers >= OPT_MAX_LAYERS) {
		error_set("--layer: at most %d layers", OPT_MAX_LAYERS);
		return -1;
	}
	if (strlen(arg) >= sizeof buf) {
		error_set("--layer: '%.40s...' is too long", arg);
		return -1;
	}
	strcpy(buf, arg);
	for (char *t = buf; t && n < 6; n++) {
		part[n] = t;
		t = strchr(t, ':');
		if (t)
			*t++ = '\0';
	}
	if (n != 3 && n != 5) {
		error_set("--layer: '%s' is not METHOD:MODE:OPACITY or "
		          "METHOD:MODE:OPACITY:LO:HI", arg);
		return -1;
	}
	struct opt_layer *l = &o->layer[o->nlayers];
	const struct shade_method *m = shade_find(part[0]);
	char names[256];
	if (!m) {
		error_set("--layer: unknown method '%s' (%s)", part[0],
		          shade_names(names, sizeof names));
		return -1;
	}
	if (m->multiscale) {
		error_set("--layer: -m %s is multiscale and can only be the bottom "
		          "of the stack: give it as -m and the others as --layer",
		          m->name);
		return -1;
	}
	enum blend_mode mode;
	if (blend_mode_parse(part[1], &mode) < 0) {
		error_set("--layer: '%s' is not a blend mode (normal, multiply, "
		          "screen, overlay, soft, luminosity)", part[1]);
		return -1;
	}
	double v[2];
	if (opt_number("--layer opacity", part[2], 0, 1, &l->opacity) < 0)
		return -1;
	l->has_range = n == 5;
	if (n == 5) {
		if (opt_number("--layer LO", part[3], -OPT_BIG, OPT_BIG, &v[0]) < 0 ||
		    opt_number("--layer HI", part[4], -OPT_BIG, OPT_BIG, &v[1]) < 0)
			return -1;
		if (v[0] == v[1]) {
			error_set("--layer: %g:%g is no range (LO and HI must differ)",
			          v[0], v[1]);
			return -1;
		}
		l->lo = v[0];
		l->hi = v[1];
	}
	l->method = m->name;
	l->mode = (int)mode;
	o->nlayers++;
	return 0;
}

/* --preset NAME: vat (RVT's VAT for general terrain, method.md 11). */
static int take_preset(const struct opt_entry *e, const char *label,
                       const char *arg, struct options *o)
{
	if (strcmp(arg, "vat") != 0) {
		error_set("--preset: '%s' is not a preset (vat)", arg);
		return -1;
	}
	o->preset = "vat";
	return 0;
}

static int take_co(const struct opt_entry *e, const char *label,
                   const char *arg, struct options *o)
{
	if (!strchr(arg, '=')) {
		error_set("-co: '%s' is not NAME=VALUE", arg);
		return -1;
	}
	o->create_options = CSLAddString(o->create_options, arg);
	return 0;
}

static int take_ot(const struct opt_entry *e, const char *label,
                   const char *arg, struct options *o)
{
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
}

/* -srcwin X Y W H (joined "X,Y,W,H" by the parser), whole pixels. */
static int take_srcwin(const struct opt_entry *e, const char *label,
                       const char *arg, struct options *o)
{
	double v[4];
	if (opt_numbers("-srcwin", arg, 4, v) < 0)
		return -1;
	for (int i = 0; i < 4; i++) {
		if (v[i] != floor(v[i]) || fabs(v[i]) > 2e9) {
			error_set("-srcwin: %g is not a whole number of pixels", v[i]);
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

static int take_outsize(const struct opt_entry *e, const char *label,
                        const char *arg, struct options *o)
{
	double v[2];
	if (opt_numbers("-outsize", arg, 2, v) < 0)
		return -1;
	for (int i = 0; i < 2; i++) {
		if (v[i] != floor(v[i]) || v[i] < 0 || v[i] > 2e9) {
			error_set("-outsize: %g is not a whole number of pixels", v[i]);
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

static int take_tr(const struct opt_entry *e, const char *label,
                   const char *arg, struct options *o)
{
	if (opt_numbers("-tr", arg, 2, o->tr) < 0)
		return -1;
	if (!(o->tr[0] > 0 && o->tr[1] > 0)) {
		error_set("-tr: the resolution must be greater than 0");
		return -1;
	}
	o->has_tr = true;
	return 0;
}

static int take_projwin(const struct opt_entry *e, const char *label,
                        const char *arg, struct options *o)
{
	if (opt_numbers("-projwin", arg, 4, o->projwin) < 0)
		return -1;
	o->has_projwin = true;
	return 0;
}

static int take_blend(const struct opt_entry *e, const char *label,
                      const char *arg, struct options *o)
{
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
}

/* --focus X,Y. */
static int take_focus(const struct opt_entry *e, const char *label,
                      const char *arg, struct options *o)
{
	const char *comma = strchr(arg, ',');
	char x[256];
	if (!comma || (size_t)(comma - arg) >= sizeof x) {
		error_set("--focus: '%s' is not X,Y", arg);
		return -1;
	}
	snprintf(x, sizeof x, "%.*s", (int)(comma - arg), arg);
	if (opt_number("--focus", x, -OPT_BIG, OPT_BIG, &o->focus[0]) < 0 ||
	    opt_number("--focus", comma + 1, -OPT_BIG, OPT_BIG, &o->focus[1]) < 0)
		return -1;
	o->has_focus = true;
	return 0;
}

/* --zoom MIN-MAX, or Z alone (MIN = MAX = Z), zooms 0 to 30. */
static int take_zoom(const struct opt_entry *e, const char *label,
                     const char *arg, struct options *o)
{
	const char *dash = strchr(arg, '-');
	char a[32];
	if (dash == arg || (dash && (size_t)(dash - arg) >= sizeof a)) {
		error_set("--zoom: '%s' is not MIN-MAX (two zooms, 0 to %d)", arg,
		          WEBMERC_MAX_ZOOM);
		return -1;
	}
	snprintf(a, sizeof a, "%.*s", dash ? (int)(dash - arg) : (int)strlen(arg),
	         arg);
	if (opt_integer("--zoom", a, 0, WEBMERC_MAX_ZOOM, &o->zoom[0]) < 0 ||
	    opt_integer("--zoom", dash ? dash + 1 : a, 0, WEBMERC_MAX_ZOOM,
	                &o->zoom[1]) < 0)
		return -1;
	if (o->zoom[0] > o->zoom[1]) {
		error_set("--zoom %s: MIN %d is above MAX %d", arg, o->zoom[0],
		          o->zoom[1]);
		return -1;
	}
	return 0;
}

static int take_tile_size(const struct opt_entry *e, const char *label,
                          const char *arg, struct options *o)
{
	if (strcmp(arg, "256") == 0)
		o->tile_size = 256;
	else if (strcmp(arg, "512") == 0)
		o->tile_size = 512;
	else {
		error_set("--tile-size: '%s' is not 256 or 512", arg);
		return -1;
	}
	return 0;
}

static int take_tile_format(const struct opt_entry *e, const char *label,
                            const char *arg, struct options *o)
{
	if (strcmp(arg, "png") != 0 && strcmp(arg, "webp") != 0) {
		error_set("--tile-format: '%s' is not png or webp", arg);
		return -1;
	}
	o->tile_format = arg;
	return 0;
}

/* --block Z X0 Y0 X1 Y1 (joined "Z,X0,Y0,X1,Y1" by the parser): a zoom
 * and an inclusive range of its tiles. */
static int take_block(const struct opt_entry *e, const char *label,
                      const char *arg, struct options *o)
{
	double v[5];
	if (opt_numbers("--block", arg, 5, v) < 0)
		return -1;
	for (int i = 0; i < 5; i++) {
		double top = i == 0 ? WEBMERC_MAX_ZOOM : ldexp(1.0, WEBMERC_MAX_ZOOM) - 1;
		if (v[i] != floor(v[i]) || v[i] < 0 || v[i] > top) {
			error_set("--block: %g is not a %s (0 to %.0f)", v[i],
			          i == 0 ? "zoom" : "tile index", top);
			return -1;
		}
		o->block[i] = (long long)v[i];
	}
	if (o->block[1] > o->block[3] || o->block[2] > o->block[4]) {
		error_set("--block: tiles %lld-%lld x %lld-%lld: X0 Y0 is not the "
		          "top-left of X1 Y1", o->block[1], o->block[3], o->block[2],
		          o->block[4]);
		return -1;
	}
	return 0;
}

/* One table: getopt's names, the help text and the man page's order. */
const struct opt_entry opt_table[] = {
	{ "Shading", "-m, --method", "NAME",
	  "exaggerated (default), toon, cosine, lambert, multidirectional, "
	  "combined, igor, curvature, svf, openness, openness-negative, slope "
	  "or texture",
	  { "method" }, 'm',
	  .take = take_method },
	{ NULL, "-alg, --gradient-alg", "NAME",
	  "slopes of the finest normals: Horn (default) or ZevenbergenThorne, "
	  "as gdaldem", { "alg", "gradient-alg" }, 0,
	  .take = take_alg },
	{ NULL, "-az, --azimuth", "DEG",
	  "light azimuth, clockwise from north (default 315)",
	  { "az", "azimuth" }, 0,
	  .take = take_number, .at = OPT_AT(azimuth), .lo = -OPT_BIG, .hi = OPT_BIG,
	  .has = OPT_HAS(has_azimuth) },
	{ NULL, "-alt, --altitude", "DEG",
	  "light altitude above the horizon, 0..90 (default 45)",
	  { "alt", "altitude" }, 0,
	  .take = take_number, .at = OPT_AT(altitude), .lo = 0, .hi = 90,
	  .has = OPT_HAS(has_altitude) },
	{ NULL, "-a, --exaggeration", "A",
	  "soft-toon gain a, 0..1e9 (default 30; 3 for -m curvature)",
	  { "exaggeration" }, 'a',
	  .take = take_number, .at = OPT_AT(exaggeration), .lo = 0,
	  .hi = GAIN_MAX, .has = OPT_HAS(has_exaggeration) },
	{ NULL, "-n, --scales", "N",
	  "number of smoothing scales b, 1..16 (default: from the raster size)",
	  { "scales" }, 'n',
	  .take = take_integer, .at = OPT_AT(scales), .lo = 1,
	  .hi = XS_MAX_SCALES },
	{ NULL, "--sigma", "W",
	  "finest smoothing width sigma1: a ground width (30m, 1.5km, 100ft) "
	  "or pixels of the finer direction of the centre row (default 1)",
	  { "sigma" }, 0,
	  .take = take_sigma },
	{ NULL, "-p, --power", "P",
	  "band weights k_i proportional to sigma_i^P, -10..10 (default -0.5)",
	  { "power" }, 'p',
	  .take = take_number, .at = OPT_AT(power), .lo = -10, .hi = 10 },
	{ NULL, "--contrast", "K",
	  "sum of the band weights, 0..1e9 (default 1)", { "contrast" }, 0,
	  .take = take_number, .at = OPT_AT(contrast), .lo = 0,
	  .hi = GAIN_MAX },
	{ NULL, "--smooth", "NAME",
	  "how the smoothed normals are computed: pyramid (default) or exact",
	  { "smooth" }, 0,
	  .take = take_smooth },
	{ NULL, "--principal", "S",
	  "nudge each band's light toward the principal direction, strength "
	  "S sigma_i^2, >= 0 (default 0: off)", { "principal" }, 0,
	  .take = take_number, .at = OPT_AT(principal), .lo = 0, .hi = 1e6 },
	{ NULL, "--focus", "X,Y",
	  "attention: detail falls off away from this point (input CRS)",
	  { "focus" }, 0,
	  .take = take_focus },
	{ NULL, "--focus-radius", "R",
	  "ground distance where the finest detail is gone (default: a "
	  "quarter of the smaller side)", { "focus-radius" }, 0,
	  .take = take_positive, .at = OPT_AT(focus_radius),
	  .hi = OPT_BIG },
	{ "Sky-view factor, openness, slope, layers", "--radius", "R",
	  "the horizon search's radius: pixels of the finer direction of the "
	  "centre row, or a ground distance (300m, 1.5km, 1000ft) (default 10)",
	  { "radius" }, 0,
	  .take = take_radius, .has = OPT_HAS(has_radius) },
	{ NULL, "--directions", "N",
	  "directions of the horizon search, 1..360 (default 16)",
	  { "directions" }, 0,
	  .take = take_integer, .at = OPT_AT(directions), .lo = 1,
	  .hi = HORIZON_MAX_DIRECTIONS, .has = OPT_HAS(has_directions) },
	{ NULL, "--noise-removal", "L",
	  "ignore the nearest 0, 10, 20 or 40 % of the radius: level 0..3 "
	  "(default 0)", { "noise-removal" }, 0,
	  .take = take_integer, .at = OPT_AT(noise), .lo = 0, .hi = 3,
	  .has = OPT_HAS(has_noise) },
	{ NULL, "--stretch", "LO,HI",
	  "the values of -m's quantity that map to black and white (default "
	  "RVT's: svf 0.6375,1; openness 60,95; slope 0,50)", { "stretch" }, 0,
	  .take = take_stretch, .has = OPT_HAS(has_stretch) },
	{ NULL, "--layer", "SPEC",
	  "METHOD:MODE:OPACITY[:LO:HI]: METHOD's tone (stretched LO..HI) "
	  "blended over the render by MODE (normal, multiply, screen, overlay, "
	  "soft, luminosity) at OPACITY 0..1; repeatable, bottom to top",
	  { "layer" }, 0,
	  .take = take_layer },
	{ NULL, "--preset", "NAME",
	  "a stack of layers by name: vat (RVT's VAT for general terrain: "
	  "hillshade, slope, openness, svf)", { "preset" }, 0,
	  .take = take_preset },
	{ NULL, "--aerial", "S",
	  "aerial perspective: contrast fades toward lower ground, 0..1 "
	  "(default 0: off)", { "aerial" }, 0,
	  .take = take_number, .at = OPT_AT(aerial), .lo = 0, .hi = 1 },
	{ "Texture shading", "--detail", "ALPHA",
	  "-m texture: the order of the fractional Laplacian, 0..2, or a "
	  "fraction (default 2/3); higher shows finer detail", { "detail" }, 0,
	  .take = take_ratio, .at = OPT_AT(detail), .lo = 0, .hi = 2,
	  .has = OPT_HAS(has_detail) },
	{ NULL, "--enhance", "E",
	  "-m texture: the tone's contrast, c = 1/2 + 1/2 tanh(t 2^(E/2 - 1)), "
	  "-20..20 (default 2)", { "enhance" }, 0,
	  .take = take_number, .at = OPT_AT(enhance), .lo = -20, .hi = 20,
	  .has = OPT_HAS(has_enhance) },
	{ "Colour", "--colormap", "NAME|FILE",
	  "colour map of the shading: gray, gamma, gooch, or a gdaldem "
	  "color-relief file of levels 0..1", { "colormap" }, 0,
	  .take = take_string, .at = OPT_AT(colormap) },
	{ NULL, "--gamma", "G",
	  "the gamma map's exponent: c^(1/G), > 0 (default 2.2)",
	  { "gamma" }, 0,
	  .take = take_positive, .at = OPT_AT(gamma), .hi = 1e6,
	  .has = OPT_HAS(has_gamma) },
	{ NULL, "--colormap2d", "NAME|FILE",
	  "2D colour map of (c, c') from two lights: duotone, gray2d "
	  "or an image file", { "colormap2d" }, 0,
	  .take = take_string, .at = OPT_AT(colormap2d) },
	{ NULL, "-az2, --azimuth2", "DEG",
	  "azimuth of the second light (default 45); needs --colormap2d",
	  { "az2", "azimuth2" }, 0,
	  .take = take_number, .at = OPT_AT(azimuth2), .lo = -OPT_BIG,
	  .hi = OPT_BIG, .has = OPT_HAS(has_azimuth2) },
	{ NULL, "--tint", "FILE",
	  "hypsometric tint: a gdaldem color-relief file of heights, "
	  "blended with the shading", { "tint" }, 0,
	  .take = take_string, .at = OPT_AT(tint) },
	{ NULL, "--blend", "MODE",
	  "how the tint and the shading combine: multiply (default) or soft",
	  { "blend" }, 0,
	  .take = take_blend },
	{ NULL, "-alpha", NULL,
	  "add an alpha band: 0 on nodata, opaque elsewhere", { "alpha" }, 0,
	  .take = take_flag, .at = OPT_AT(alpha) },
	{ NULL, "--layers", NULL,
	  "add one band per term of eq. 5 and per layer's tone (EXR or -ot "
	  "Float32)",
	  { "layers" }, 0,
	  .take = take_flag, .at = OPT_AT(layers) },
	{ "Geometry", "-z, --zfactor", "F",
	  "vertical exaggeration of the heights, > 0 (default 1)",
	  { "zfactor" }, 'z',
	  .take = take_positive, .at = OPT_AT(zfactor), .hi = OPT_BIG },
	{ NULL, "-s, --scale", "F",
	  "horizontal units times F give vertical units, as gdaldem "
	  "(default: from the CRS)", { "scale", "s" }, 's',
	  .take = take_positive, .at = OPT_AT(scale), .hi = OPT_BIG },
	{ NULL, "-xscale, --xscale", "F",
	  "as -s for the east-west spacing only; with -yscale", { "xscale" }, 0,
	  .take = take_positive, .at = OPT_AT(xscale), .hi = OPT_BIG },
	{ NULL, "-yscale, --yscale", "F",
	  "as -s for the north-south spacing only; with -xscale", { "yscale" }, 0,
	  .take = take_positive, .at = OPT_AT(yscale), .hi = OPT_BIG },
	{ NULL, "-b, --band", "N", "input band (default 1)", { "band", "b" }, 'b',
	  .take = take_integer, .at = OPT_AT(band), .lo = 1, .hi = 1000000 },
	{ "gdaldem hillshade", "-combined", NULL, "-m combined",
	  { "combined" }, 0,
	  .take = take_gdaldem_flag, .method = "combined" },
	{ NULL, "-multidirectional", NULL, "-m multidirectional",
	  { "multidirectional" }, 0,
	  .take = take_gdaldem_flag, .method = "multidirectional" },
	{ NULL, "-igor", NULL, "-m igor", { "igor" }, 0,
	  .take = take_gdaldem_flag, .method = "igor" },
	{ NULL, "--variant", "NAME",
	  "as gdal raster hillshade: regular (-m lambert), combined, "
	  "multidirectional or Igor", { "variant" }, 0,
	  .take = take_variant },
	{ NULL, "-compute_edges", NULL,
	  "accepted: the edges are always computed", { "compute_edges" }, 0,
	  .take = take_nothing },
	{ "Output", "-of", "FORMAT",
	  "GTiff, COG, PNG ... any GDAL format that writes, or EXR (default: from "
	  "OUTPUT's extension, GTiff for .tif or none)",
	  { "of", "f" }, 0,
	  .take = take_string, .at = OPT_AT(format), .has = OPT_HAS(has_format) },
	{ NULL, "-co", "NAME=VALUE", "creation option, repeatable",
	  { "co" }, 0,
	  .take = take_co },
	{ NULL, "-ot", "TYPE", "Byte (default), UInt16 or Float32 (EXR: always Float32)",
	  { "ot" }, 0,
	  .take = take_ot },
	{ NULL, "-srcwin", "X Y W H",
	  "render only this window (pixels), with the context around it",
	  { "srcwin" }, 0,
	  .take = take_srcwin },
	{ NULL, "-projwin", "ULX ULY LRX LRY",
	  "render only this window (coordinates of the input CRS)",
	  { "projwin" }, 0,
	  .take = take_projwin },
	{ NULL, "-outsize", "W H",
	  "output size in pixels, at most the window's (0 for one: keep the "
	  "aspect); the render averaged down", { "outsize" }, 0,
	  .take = take_outsize },
	{ NULL, "-tr", "XRES YRES",
	  "output pixel size in CRS units, at least the input's", { "tr" }, 0,
	  .take = take_tr },
	{ "Web tiles", "--tiles", NULL,
	  "write OUTPUT as a web map tile pyramid (Web Mercator), every zoom "
	  "rendered from the DEM: an MBTiles file (.mbtiles) or an XYZ folder",
	  { "tiles" }, 0,
	  .take = take_flag, .at = OPT_AT(tiles) },
	{ NULL, "--zoom", "MIN-MAX",
	  "the pyramid's zooms, 0..30 (default: the DEM's native zoom down to "
	  "the one where it fits in a tile)", { "zoom" }, 0,
	  .take = take_zoom, .has = OPT_HAS(has_zoom) },
	{ NULL, "--tile-size", "N", "tile side in pixels, 256 or 512 (default 256)",
	  { "tile-size" }, 0,
	  .take = take_tile_size, .has = OPT_HAS(has_tile_size) },
	{ NULL, "--tile-format", "NAME",
	  "the tiles' image format: png (default) or webp (lossless)",
	  { "tile-format" }, 0,
	  .take = take_tile_format, .has = OPT_HAS(has_tile_format) },
	{ NULL, "--zoom-exaggeration", "E",
	  "the z factor times E per zoom below the native one, > 0 (default "
	  "2^0.3, MapLibre's hillshade gain)", { "zoom-exaggeration" }, 0,
	  .take = take_positive, .at = OPT_AT(zoom_exaggeration), .hi = 1000,
	  .has = OPT_HAS(has_zoom_exaggeration) },
	{ NULL, "--tile-name", "NAME",
	  "the pyramid's name in its metadata (default: INPUT's file name)",
	  { "tile-name" }, 0,
	  .take = take_string, .at = OPT_AT(tile_name) },
	{ NULL, "--list-blocks", NULL,
	  "print the pyramid's jobs to stdout, one a line: Z X0 Y0 X1 Y1",
	  { "list-blocks" }, 0,
	  .take = take_flag, .at = OPT_AT(list_blocks) },
	{ NULL, "--block", "Z X0 Y0 X1 Y1",
	  "with --tiles, render only these tiles of zoom Z (a job of "
	  "--list-blocks)", { "block" }, 0,
	  .take = take_block, .has = OPT_HAS(has_block) },
	{ NULL, "--merge", "OUT PARTS...",
	  "join the MBTiles files PARTS of --block runs into OUT (.mbtiles)",
	  { "merge" }, 0,
	  .take = take_string, .at = OPT_AT(merge) },
	{ "Resources", "--mem-limit", "SIZE",
	  "working memory for tiles, e.g. 512M, 2G (default 512M)",
	  { "mem-limit" }, 0,
	  .take = take_size, .at = OPT_AT(mem_limit),
	  .lo = 16.0 * 1024 * 1024 },
	{ NULL, "-j, --threads", "N",
	  "threads (default: one per core); the output is the same for any N",
	  { "threads" }, 'j',
	  .take = take_integer, .at = OPT_AT(threads), .lo = 1, .hi = 1024,
	  .label = "--threads" },
	{ "Tuning page", "--tune", NULL,
	  "write OUTPUT as one self-contained HTML page that re-shades live "
	  "(WebGL2) as sliders move", { "tune" }, 0,
	  .take = take_flag, .at = OPT_AT(tune) },
	{ NULL, "--tune-size", "N",
	  "without a window, the page's longer side: the DEM averaged down to "
	  "N pixels, 16..4096 (default 1024)", { "tune-size" }, 0,
	  .take = take_integer, .at = OPT_AT(tune_size), .lo = 16,
	  .hi = 4096, .has = OPT_HAS(has_tune_size) },
	{ "Other", "-q, --quiet", NULL, "no progress", { "quiet" }, 'q',
	  .take = take_flag, .at = OPT_AT(quiet) },
	{ NULL, "--explain", NULL,
	  "print the plan to stdout and exit without rendering",
	  { "explain" }, 0,
	  .take = take_flag, .at = OPT_AT(explain) },
	{ NULL, "-h, --help", NULL, "this help, then exit", { "help" }, 'h',
	  .take = take_help },
	{ NULL, "--version", NULL, "the version, then exit", { "version" }, 0,
	  .take = take_version },
};
const size_t opt_table_size = sizeof opt_table / sizeof opt_table[0];

void opt_print_help(void)
{
	printf("Usage: exshade [OPTION]... INPUT OUTPUT\n"
	       "  or:  exshade --tiles [OPTION]... INPUT OUTPUT\n"
	       "  or:  exshade --list-blocks [OPTION]... INPUT\n"
	       "  or:  exshade --merge OUT.mbtiles PARTS...\n"
	       "Shade the elevation raster INPUT (any format GDAL reads) into\n"
	       "the georeferenced relief image OUTPUT, or into the tiles of a\n"
	       "web map.\n");
	for (size_t i = 0; i < opt_table_size; i++) {
		const struct opt_entry *e = &opt_table[i];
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
