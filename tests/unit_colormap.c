/* unit_colormap.c - 1D colour maps (built-ins and gdaldem colour files,
 * good and bad) and 2D colour maps (built-ins and images written here
 * through GDAL), see colormap.h and colormap2d.h. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include <cpl_error.h>
#include <cpl_vsi.h>
#include <gdal.h>

#include "colormap.h"
#include "colormap2d.h"
#include "exshade.h"
#include "unit.h"

#define TOL 1e-6

static char tmpdir[] = "/tmp/unit_colormap.XXXXXX";

static void check_rgba(const float got[4], double r, double g, double b,
                       double a, double tol)
{
	CHECK_NEAR(got[0], r, tol);
	CHECK_NEAR(got[1], g, tol);
	CHECK_NEAR(got[2], b, tol);
	CHECK_NEAR(got[3], a, tol);
}

/* colormap_lookup(M, V) against R, G, B, A given in 0..255 units. */
#define CHECK_LOOKUP(m, v, r, g, b, a) \
	do { \
		float c_[4]; \
		colormap_lookup((m), (v), c_); \
		if (!CHECK(isfinite(c_[0]), "lookup %g", (double)(v))) \
			break; \
		check_rgba(c_, (r) / 255.0, (g) / 255.0, (b) / 255.0, (a) / 255.0, \
		           TOL); \
	} while (0)

/* The error message starts with PREFIX and contains WORD. */
#define CHECK_ERROR(prefix, word) \
	do { \
		const char *e_ = error_message(); \
		CHECK(strncmp(e_, (prefix), strlen(prefix)) == 0, \
		      "message '%s' should start with '%s'", e_, (prefix)); \
		CHECK(strstr(e_, (word)) != NULL, \
		      "message '%s' should contain '%s'", e_, (word)); \
	} while (0)

static char *write_file(const char *name, const char *text, size_t len)
{
	static char path[4][256];
	static int next;
	char *p = path[next++ % 4];
	snprintf(p, sizeof path[0], "%s/%s", tmpdir, name);
	FILE *f = fopen(p, "wb");
	if (!f || fwrite(text, 1, len, f) != len || fclose(f) != 0) {
		printf("# cannot write %s\n", p);
		exit(2);
	}
	return p;
}

/* ---- 1D built-ins ---- */

static void case_builtins(void)
{
	float c[4];
	CASE_BEGIN();
	struct colormap *m = colormap_builtin("gray", 0);
	if (CHECK(m != NULL, "%s", error_message())) {
		colormap_lookup(m, 0, c);
		check_rgba(c, 0, 0, 0, 1, 0);
		colormap_lookup(m, 0.5, c);
		check_rgba(c, 0.5, 0.5, 0.5, 1, 0);
		colormap_lookup(m, 1, c);
		check_rgba(c, 1, 1, 1, 1, 0);
		colormap_lookup(m, -3, c);
		check_rgba(c, 0, 0, 0, 1, 0);
		colormap_lookup(m, 7, c);
		check_rgba(c, 1, 1, 1, 1, 0);
		colormap_lookup(m, NAN, c);
		check_rgba(c, 0, 0, 0, 0, 0);
		colormap_nodata(m, c);
		check_rgba(c, 0, 0, 0, 0, 0);
		CHECK(colormap_is_gray(m), "gray is grey");
	}
	colormap_free(m);
	CASE_END("builtin gray: 0, 0.5, 1, clamped outside, NaN -> (0,0,0,0)");

	CASE_BEGIN();
	m = colormap_builtin("gamma", 2);
	if (CHECK(m != NULL, "%s", error_message())) {
		colormap_lookup(m, 0, c);
		check_rgba(c, 0, 0, 0, 1, 0);
		colormap_lookup(m, 0.5, c);
		check_rgba(c, (float)sqrt(0.5), (float)sqrt(0.5), (float)sqrt(0.5),
		           1, 0);
		colormap_lookup(m, 1, c);
		check_rgba(c, 1, 1, 1, 1, 0);
		colormap_lookup(m, 0.25, c);
		check_rgba(c, 0.5, 0.5, 0.5, 1, 0);
		CHECK(colormap_is_gray(m), "gamma is grey");
	}
	colormap_free(m);
	m = colormap_builtin("gamma", 0.5);
	if (CHECK(m != NULL, "%s", error_message())) {
		colormap_lookup(m, 0.5, c);
		check_rgba(c, 0.25, 0.25, 0.25, 1, 0);
	}
	colormap_free(m);
	CHECK(colormap_builtin("gamma", 0) == NULL, "gamma 0");
	CHECK_ERROR("colour map gamma:", "positive");
	CHECK(colormap_builtin("gamma", -1) == NULL, "gamma -1");
	CHECK(colormap_builtin("gamma", NAN) == NULL, "gamma NaN");
	CHECK(colormap_builtin("gamma", INFINITY) == NULL, "gamma inf");
	CASE_END("builtin gamma 2: 0, sqrt(1/2), 1; gamma 1/2 squares; "
	         "gamma <= 0 or not finite refused");

	CASE_BEGIN();
	m = colormap_builtin("gooch", 0);
	if (CHECK(m != NULL, "%s", error_message())) {
		colormap_lookup(m, 0, c);
		check_rgba(c, (float)0.16, (float)0.16, (float)0.56, 1, 0);
		colormap_lookup(m, 0.5, c);
		check_rgba(c, 0.52, 0.52, 0.52, 1, 1e-7);
		colormap_lookup(m, 1, c);
		check_rgba(c, (float)0.88, (float)0.88, (float)0.48, 1, 0);
		colormap_lookup(m, NAN, c);
		check_rgba(c, 0, 0, 0, 0, 0);
		CHECK(!colormap_is_gray(m), "gooch is coloured");
	}
	colormap_free(m);
	CASE_END("builtin gooch: cool (0.16,0.16,0.56), (0.52,0.52,0.52), "
	         "warm (0.88,0.88,0.48)");

	CASE_BEGIN();
	CHECK(colormap_builtin("grey", 1) == NULL, "unknown name");
	CHECK_ERROR("unknown colour map 'grey'", "gray, gamma, gooch");
	CHECK(colormap_builtin(NULL, 1) == NULL, "NULL name");
	CASE_END("builtin: unknown name refused, the message lists the names");
}

/* ---- 1D files ---- */

/* Every syntax: BOM, comments (#, //, indented), blank and
 * separator-only lines, spaces, tabs, commas, colons, alpha, colour names
 * in any case, %, nv twice (the first counts), a repeated value, CRLF, a
 * bare CR, no final newline, and the entries out of order. */
static const char all_syntax[] =
	"\xEF\xBB\xBF# colour file with every syntax\r\n"
	"// a C++-style comment, as gdaldem allows\n"
	"   # an indented comment 1 2 3\n"
	"\n"
	"100 white\r\n"
	"0,0,0,255\r\n"
	"\t25\t0\t255\t0\n"
	"   \t  \r\n"
	",, :: ,\n"
	"50:255:0:0:128\n"
	"nv 10 20 30 40\n"
	"75 AQUA 200\r"
	"-100 black\n"
	"1e2 Brown\n"
	"nv black\n"
	"50% orange";

static void check_all_syntax(struct colormap *m)
{
	/* sorted: -100 black, 0 blue, 25 green, 50 red/128, 75 aqua/200,
	 * 100 white, 100 brown, 200 (50% of 0..400) orange */
	CHECK(!colormap_is_gray(m), "a file is not grey");
	CHECK_LOOKUP(m, -INFINITY, 0, 0, 0, 255);
	CHECK_LOOKUP(m, -1e300, 0, 0, 0, 255);
	CHECK_LOOKUP(m, -100, 0, 0, 0, 255);
	CHECK_LOOKUP(m, -50, 0, 0, 127.5, 255);
	CHECK_LOOKUP(m, 0, 0, 0, 255, 255);
	CHECK_LOOKUP(m, 12.5, 0, 127.5, 127.5, 255);
	CHECK_LOOKUP(m, 25, 0, 255, 0, 255);
	CHECK_LOOKUP(m, 37.5, 127.5, 127.5, 0, 191.5);
	CHECK_LOOKUP(m, 50, 255, 0, 0, 128);
	CHECK_LOOKUP(m, 62.5, 127.5, 95.5, 95.5, 164);
	CHECK_LOOKUP(m, 75, 0, 191, 191, 200);
	CHECK_LOOKUP(m, 87.5, 127.5, 223, 223, 227.5);
	CHECK_LOOKUP(m, 100, 255, 255, 255, 255);   /* the first of the two */
	CHECK_LOOKUP(m, 150, 223, 127, 31.5, 255);  /* brown -> orange */
	CHECK_LOOKUP(m, 200, 255, 127, 0, 255);
	CHECK_LOOKUP(m, 1e300, 255, 127, 0, 255);
	CHECK_LOOKUP(m, INFINITY, 255, 127, 0, 255);
	float c[4];
	colormap_lookup(m, nextafter(100, 200), c);
	check_rgba(c, 191 / 255.0, 127 / 255.0, 63 / 255.0, 1, 1e-7);
	colormap_lookup(m, nextafter(100, 0), c);
	check_rgba(c, 1, 1, 1, 1, 1e-7);
	CHECK_LOOKUP(m, NAN, 10, 20, 30, 40);
	colormap_nodata(m, c);
	check_rgba(c, 10 / 255.0, 20 / 255.0, 30 / 255.0, 40 / 255.0, TOL);
}

static void case_file(void)
{
	CASE_BEGIN();
	size_t len = sizeof all_syntax - 1;
	struct colormap *m = colormap_parse(all_syntax, len, "all.txt", true, 0,
	                                    400);
	if (CHECK(m != NULL, "%s", error_message()))
		check_all_syntax(m);
	colormap_free(m);
	CHECK(colormap_has_percent(all_syntax, len), "has a %% entry");
	CASE_END("file with every syntax (parsed from memory): entries, "
	         "midpoints, outside, repeated value, nv");

	CASE_BEGIN();
	char *path = write_file("all.txt", all_syntax, len);
	m = colormap_read(path, true, 0, 400);
	if (CHECK(m != NULL, "%s", error_message()))
		check_all_syntax(m);
	colormap_free(m);
	unlink(path);
	CASE_END("file with every syntax (read from a file): the same");

	CASE_BEGIN();
	static const char one[] = "5 10 20 30\n";
	m = colormap_parse(one, sizeof one - 1, "one.txt", false, 0, 0);
	if (CHECK(m != NULL, "%s", error_message())) {
		CHECK_LOOKUP(m, -1e9, 10, 20, 30, 255);
		CHECK_LOOKUP(m, 5, 10, 20, 30, 255);
		CHECK_LOOKUP(m, 1e9, 10, 20, 30, 255);
		CHECK_LOOKUP(m, NAN, 0, 0, 0, 0);
	}
	colormap_free(m);
	CHECK(!colormap_has_percent(one, sizeof one - 1), "no %% entry");
	CASE_END("one entry: a constant map; no nv: no data is (0,0,0,0)");

	CASE_BEGIN();
	static const char pct[] = "100% white\n0% black\n";
	m = colormap_parse(pct, sizeof pct - 1, "pct.txt", true, 0, 1);
	if (CHECK(m != NULL, "%s", error_message())) {
		CHECK_LOOKUP(m, 0, 0, 0, 0, 255);
		CHECK_LOOKUP(m, 0.25, 63.75, 63.75, 63.75, 255);
		CHECK_LOOKUP(m, 1, 255, 255, 255, 255);
	}
	colormap_free(m);
	m = colormap_parse(pct, sizeof pct - 1, "pct.txt", true, 10, -10);
	if (CHECK(m != NULL, "%s", error_message())) {
		CHECK_LOOKUP(m, -10, 255, 255, 255, 255);
		CHECK_LOOKUP(m, 0, 127.5, 127.5, 127.5, 255);
		CHECK_LOOKUP(m, 10, 0, 0, 0, 255);
	}
	colormap_free(m);
	m = colormap_parse(pct, sizeof pct - 1, "pct.txt", true, -1e308, 1e308);
	if (CHECK(m != NULL, "%s", error_message())) {
		CHECK_LOOKUP(m, 0, 127.5, 127.5, 127.5, 255);
		CHECK_LOOKUP(m, 1e308, 255, 255, 255, 255);
	}
	colormap_free(m);
	CASE_END("percentages over the ranges 0..1 (shading levels), 10..-10 "
	         "and -1e308..1e308");

	CASE_BEGIN();
	static const char huge[] = "-1e308 black\n1e308 white\n";
	m = colormap_parse(huge, sizeof huge - 1, "huge.txt", false, 0, 0);
	if (CHECK(m != NULL, "%s", error_message())) {
		CHECK_LOOKUP(m, 0, 127.5, 127.5, 127.5, 255);
		CHECK_LOOKUP(m, 5e307, 191.25, 191.25, 191.25, 255);
	}
	colormap_free(m);
	CASE_END("entries 2e308 apart interpolate without overflow");
}

struct bad {
	const char *text;
	size_t len;         /* 0: strlen(text) */
	bool have_range;
	double lo, hi;
	const char *prefix, *word;
};

static void case_bad(void)
{
	static const struct bad bad[] = {
		{ "0 0 0 0\n1 256 0 0\n", 0, 0, 0, 0, "bad.txt:2: ", "0 to 255" },
		{ "0 0 0 0\n\n# c\n1 1.5 0 0\n", 0, 0, 0, 0, "bad.txt:4: ",
		  "'1.5' is not an integer" },
		{ "0 0 0 0\n1 +5 0 0\n", 0, 0, 0, 0, "bad.txt:2: ", "'+5'" },
		{ "0 0 0 0\n1 0 -0 0\n", 0, 0, 0, 0, "bad.txt:2: ", "'-0'" },
		{ "abc 0 0 0\n", 0, 0, 0, 0, "bad.txt:1: ", "not a number" },
		{ "1x 0 0 0\n", 0, 0, 0, 0, "bad.txt:1: ", "'1x'" },
		{ "0x10 0 0 0\n", 0, 0, 0, 0, "bad.txt:1: ", "not a number" },
		{ "1e 0 0 0\n", 0, 0, 0, 0, "bad.txt:1: ", "not a number" },
		{ ". 0 0 0\n", 0, 0, 0, 0, "bad.txt:1: ", "not a number" },
		{ "0 0 0 0\nnan 0 0 0\n", 0, 0, 0, 0, "bad.txt:2: ", "'nan'" },
		{ "inf 0 0 0\n", 0, 0, 0, 0, "bad.txt:1: ", "'inf'" },
		{ "-infinity red\n", 0, 0, 0, 0, "bad.txt:1: ", "not a number" },
		{ "1e999 0 0 0\n", 0, 0, 0, 0, "bad.txt:1: ", "not a finite" },
		{ "0 0 0\n", 0, 0, 0, 0, "bad.txt:1: ", "3 fields" },
		{ "0 0\n", 0, 0, 0, 0, "bad.txt:1: ", "2 fields" },
		{ "0\n", 0, 0, 0, 0, "bad.txt:1: ", "alone" },
		{ "nv\n", 0, 0, 0, 0, "bad.txt:1: ", "alone" },
		{ "0 0 0 0 0 0\n", 0, 0, 0, 0, "bad.txt:1: ", "too many" },
		{ "0 1 2 3 4 # comment\n", 0, 0, 0, 0, "bad.txt:1: ", "too many" },
		{ "0 red 1 2\n", 0, 0, 0, 0, "bad.txt:1: ", "colour name" },
		{ "0 red 300\n", 0, 0, 0, 0, "bad.txt:1: ", "alpha '300'" },
		{ "0 0 0 0 -1\n", 0, 0, 0, 0, "bad.txt:1: ", "alpha '-1'" },
		{ "0 0 0 0\n9 chartreuse\n", 0, 0, 0, 0, "bad.txt:2: ",
		  "unknown colour name 'chartreuse'" },
		{ "nv 0 0 300\n0 red\n", 0, 0, 0, 0, "bad.txt:1: ", "0 to 255" },
		{ "0 red\n50% blue\n", 0, false, 0, 0, "bad.txt:2: ",
		  "percentages need" },
		{ "150% red\n", 0, true, 0, 1, "bad.txt:1: ", "0% to 100%" },
		{ "-5% red\n", 0, true, 0, 1, "bad.txt:1: ", "0% to 100%" },
		{ "% red\n", 0, true, 0, 1, "bad.txt:1: ", "not a number" },
		{ "x% red\n", 0, true, 0, 1, "bad.txt:1: ", "not a number" },
		{ "50% red\n", 0, true, 0, NAN, "bad.txt:1: ", "not a finite" },
		{ "50% red\n", 0, true, 0, INFINITY, "bad.txt:1: ",
		  "not a finite" },
		{ "0 1 2 3\n1 4 5\0 6\n", 17, 0, 0, 0, "bad.txt:2: ", "NUL" },
		{ "\xff\xfe\0\x01\x02garbage", 12, 0, 0, 0, "bad.txt:1: ", "NUL" },
		{ "\x7f\x80\xff 1 2 3\n", 0, 0, 0, 0, "bad.txt:1: ",
		  "'?\?\?' is not a number" },
		{ "0 0 0 0\r\n1 0 0 0\r\nbad\r\n", 0, 0, 0, 0, "bad.txt:3: ",
		  "'bad' alone" },
		{ "0 0 0 0\r1 0 0 0\rx 1 1 1\r", 0, 0, 0, 0, "bad.txt:3: ",
		  "'x'" },
		{ "0 0 0 0\n\r\n\n2 0 0 0 0 0\n", 0, 0, 0, 0, "bad.txt:4: ",
		  "too many" },
		{ "", 0, 0, 0, 0, "bad.txt: ", "no colour entries" },
		{ "# only a comment\n\n  \r\n", 0, 0, 0, 0, "bad.txt: ",
		  "no colour entries" },
		{ "nv 1 2 3\n", 0, 0, 0, 0, "bad.txt: ", "nv alone" },
	};
	for (size_t i = 0; i < sizeof bad / sizeof *bad; i++) {
		const struct bad *b = &bad[i];
		size_t len = b->len ? b->len : strlen(b->text);
		CASE_BEGIN();
		struct colormap *m = colormap_parse(b->text, len, "bad.txt",
		                                    b->have_range, b->lo, b->hi);
		CHECK(m == NULL, "should be refused");
		colormap_free(m);
		CHECK_ERROR(b->prefix, b->word);
		CASE_END("bad file %zu refused: %s... %s", i, b->prefix, b->word);
	}

	CASE_BEGIN();
	char *big = malloc(COLORMAP_MAX_BYTES + 2);
	memset(big, '#', COLORMAP_MAX_BYTES + 1);
	memcpy(big, "0 red\n", 6);
	CHECK(colormap_parse(big, COLORMAP_MAX_BYTES + 1, "big.txt", false, 0,
	                     0) == NULL, "over the size limit");
	CHECK_ERROR("big.txt: ", "more than");
	char *path = write_file("big.txt", big, COLORMAP_MAX_BYTES + 1);
	CHECK(colormap_read(path, false, 0, 0) == NULL, "over the size limit");
	char want[300];
	snprintf(want, sizeof want, "%s: ", path);
	CHECK_ERROR(want, "larger than");
	unlink(path);
	/* at the limit exactly: fine */
	path = write_file("limit.txt", big, COLORMAP_MAX_BYTES);
	struct colormap *m = colormap_read(path, false, 0, 0);
	CHECK(m != NULL, "at the limit: %s", error_message());
	colormap_free(m);
	unlink(path);
	free(big);
	CASE_END("bad file: more than COLORMAP_MAX_BYTES refused, from memory "
	         "or a file");

	CASE_BEGIN();
	snprintf(want, sizeof want, "%s/none.txt", tmpdir);
	CHECK(colormap_read(want, false, 0, 0) == NULL, "no such file");
	strcat(want, ": cannot open: ");
	CHECK_ERROR(want, "No such file or directory");
	CHECK(colormap_read(tmpdir, false, 0, 0) == NULL, "a directory");
	snprintf(want, sizeof want, "%s: cannot read: ", tmpdir);
	CHECK_ERROR(want, "directory");
	path = write_file("bad.txt", "0 red\n1 blue\n2 0 0\n", 19);
	CHECK(colormap_read(path, false, 0, 0) == NULL, "a bad file");
	snprintf(want, sizeof want, "%s:3: ", path);
	CHECK_ERROR(want, "3 fields");
	unlink(path);
	CASE_END("bad file on disk: missing, a directory, line 3 of a file");
}

/* ---- 2D maps ---- */

static void check2d(const struct colormap2d *m, double c, double c2,
                    double r, double g, double b, double a, double tol)
{
	float out[4];
	colormap2d_lookup(m, c, c2, out);
	check_rgba(out, r, g, b, a, tol);
}

static void case_2d_builtins(void)
{
	CASE_BEGIN();
	struct colormap2d *m = colormap2d_builtin("duotone");
	if (CHECK(m != NULL, "%s", error_message())) {
		check2d(m, 0, 0, 0, 0, 0, 1, 0);
		check2d(m, 1, 0, 1, 0.5, 0, 1, 0);
		check2d(m, 0, 1, 0, 0.5, 1, 1, 0);
		check2d(m, 1, 1, 1, 1, 1, 1, 0);
		check2d(m, 0.5, 0.5, 0.5, 0.5, 0.5, 1, 0);
		check2d(m, 0.5, 0, 0.5, 0.25, 0, 1, 0);
		check2d(m, -1, 2, 0, 0.5, 1, 1, 0);
		check2d(m, NAN, 0.5, 0, 0, 0, 0, 0);
		check2d(m, 0.5, NAN, 0, 0, 0, 0, 0);
		CHECK(!colormap2d_is_gray(m), "duotone is coloured");
	}
	colormap2d_free(m);
	CASE_END("2D builtin duotone: 4 corners, centre, an edge, clamping, NaN");

	CASE_BEGIN();
	m = colormap2d_builtin("gray2d");
	if (CHECK(m != NULL, "%s", error_message())) {
		check2d(m, 0, 0, 0, 0, 0, 1, 0);
		check2d(m, 1, 0, 0.5, 0.5, 0.5, 1, 0);
		check2d(m, 0, 1, 0.5, 0.5, 0.5, 1, 0);
		check2d(m, 1, 1, 1, 1, 1, 1, 0);
		check2d(m, 0.5, 0.5, 0.5, 0.5, 0.5, 1, 0);
		check2d(m, 0.2, 0.6, 0.4, 0.4, 0.4, 1, 1e-7);
		CHECK(colormap2d_is_gray(m), "gray2d is grey");
	}
	colormap2d_free(m);
	CHECK(colormap2d_builtin("gooch") == NULL, "unknown");
	CHECK_ERROR("unknown 2D colour map 'gooch'", "duotone, gray2d");
	CASE_END("2D builtin gray2d: (c + c')/2 at the corners and inside; "
	         "unknown names refused");
}

/* Write a W x H raster of NB bands of TYPE to PATH with DRIVER, the
 * values V band after band (row-major); nodata ND unless NaN. */
static int write_image(const char *path, const char *driver, int w, int h,
                       int nb, GDALDataType type, const double *v, double nd)
{
	bool direct = strcmp(driver, "GTiff") == 0;
	GDALDriverH drv = GDALGetDriverByName(direct ? driver : "MEM");
	if (!drv)
		return -1;
	GDALDatasetH ds = GDALCreate(drv, direct ? path : "", w, h, nb, type,
	                             NULL);
	if (!ds)
		return -1;
	for (int b = 0; b < nb; b++) {
		GDALRasterBandH band = GDALGetRasterBand(ds, b + 1);
		if (!isnan(nd))
			GDALSetRasterNoDataValue(band, nd);
		if (GDALRasterIO(band, GF_Write, 0, 0, w, h,
		                 (void *)(v + (size_t)b * w * h), w, h, GDT_Float64,
		                 0, 0) != CE_None) {
			GDALClose(ds);
			return -1;
		}
	}
	if (!direct) {
		GDALDatasetH out = GDALCreateCopy(GDALGetDriverByName(driver), path,
		                                  ds, FALSE, NULL, NULL, NULL);
		GDALClose(ds);
		if (!out)
			return -1;
		ds = out;
	}
	GDALClose(ds);
	return 0;
}

/* The bilinear value at (C, C2) of channel K of a W x H, NB-band image
 * (values V band after band, scaled by 1/SCALE), written out again
 * independently of colormap2d.c. */
static double bilinear(const double *v, int w, int h, int k, double scale,
                       double c, double c2)
{
	double x = c * (w - 1), y = c2 * (h - 1);
	int x0 = (int)floor(x), y0 = (int)floor(y);
	if (x0 >= w - 1)
		x0 = w > 1 ? w - 2 : 0;
	if (y0 >= h - 1)
		y0 = h > 1 ? h - 2 : 0;
	int x1 = w > 1 ? x0 + 1 : 0, y1 = h > 1 ? y0 + 1 : 0;
	double fx = x - x0, fy = y - y0;
	const double *p = v + (size_t)k * w * h;
	double r = (1 - fx) * (1 - fy) * p[y0 * w + x0] +
	           fx * (1 - fy) * p[y0 * w + x1] +
	           (1 - fx) * fy * p[y1 * w + x0] + fx * fy * p[y1 * w + x1];
	r /= scale;
	return r < 0 ? 0 : r > 1 ? 1 : r;
}

static const double probe[] = { 0, 0.1, 0.25, 1.0 / 3, 0.5, 0.6, 0.75,
                                 0.9, 1 };
#define NPROBE (sizeof probe / sizeof *probe)

static void case_2d_images(void)
{
	char path[300];
	/* 3 x 2 RGB Byte GTiff: R rises along x, G along y, B mixed */
	static const double rgb[3 * 6] = {
		0, 100, 255, 10, 110, 245,      /* R */
		20, 30, 40, 200, 210, 220,      /* G */
		255, 0, 128, 64, 192, 32,       /* B */
	};
	CASE_BEGIN();
	const char *vsi = "/vsimem/unit_colormap_rgb.tif";
	if (CHECK(write_image(vsi, "GTiff", 3, 2, 3, GDT_Byte, rgb, NAN) == 0,
	          "write %s", vsi)) {
		struct colormap2d *m = colormap2d_read(vsi);
		if (CHECK(m != NULL, "%s", error_message())) {
			CHECK(!colormap2d_is_gray(m), "RGB is coloured");
			for (int y = 0; y < 2; y++)
				for (int x = 0; x < 3; x++) {
					int i = y * 3 + x;
					check2d(m, x / 2.0, y, rgb[i] / 255, rgb[6 + i] / 255,
					        rgb[12 + i] / 255, 1, 1e-7);
				}
			for (size_t i = 0; i < NPROBE; i++)
				for (size_t j = 0; j < NPROBE; j++) {
					double c = probe[i], c2 = probe[j];
					check2d(m, c, c2, bilinear(rgb, 3, 2, 0, 255, c, c2),
					        bilinear(rgb, 3, 2, 1, 255, c, c2),
					        bilinear(rgb, 3, 2, 2, 255, c, c2), 1, TOL);
				}
			check2d(m, -5, 9, 10 / 255.0, 200 / 255.0, 64 / 255.0, 1, 1e-7);
		}
		colormap2d_free(m);
	}
	VSIUnlink(vsi);
	CASE_END("2D map from a 3 x 2 RGB GTiff in /vsimem: pixel centres and "
	         "between, against bilinear()");

	/* 4 x 3 one-band PNG on disk */
	static const double grey[12] = {
		0, 50, 100, 150,
		255, 200, 128, 64,
		7, 77, 177, 250,
	};
	CASE_BEGIN();
	snprintf(path, sizeof path, "%s/grey.png", tmpdir);
	if (CHECK(write_image(path, "PNG", 4, 3, 1, GDT_Byte, grey, NAN) == 0,
	          "write %s", path)) {
		struct colormap2d *m = colormap2d_read(path);
		if (CHECK(m != NULL, "%s", error_message())) {
			CHECK(colormap2d_is_gray(m), "one band is grey");
			for (int y = 0; y < 3; y++)
				for (int x = 0; x < 4; x++) {
					double g = grey[y * 4 + x] / 255;
					check2d(m, x / 3.0, y / 2.0, g, g, g, 1, 1e-7);
				}
			for (size_t i = 0; i < NPROBE; i++)
				for (size_t j = 0; j < NPROBE; j++) {
					double c = probe[i], c2 = probe[j];
					double g = bilinear(grey, 4, 3, 0, 255, c, c2);
					check2d(m, c, c2, g, g, g, 1, TOL);
				}
		}
		colormap2d_free(m);
	}
	unlink(path);
	CASE_END("2D map from a 4 x 3 one-band PNG: pixel centres and between");

	/* grey + alpha UInt16; a 3 x 1 strip: c' is ignored */
	static const double ga[6] = { 0, 65535, 30000, 65535, 0, 32768 };
	CASE_BEGIN();
	vsi = "/vsimem/unit_colormap_ga.tif";
	if (CHECK(write_image(vsi, "GTiff", 3, 1, 2, GDT_UInt16, ga, NAN) == 0,
	          "write %s", vsi)) {
		struct colormap2d *m = colormap2d_read(vsi);
		if (CHECK(m != NULL, "%s", error_message())) {
			CHECK(!colormap2d_is_gray(m), "grey + alpha needs alpha");
			check2d(m, 0, 0.7, 0, 0, 0, 1, 1e-7);
			check2d(m, 0.5, 0, 1, 1, 1, 0, 1e-7);
			check2d(m, 0.75, 1, 47767.5 / 65535, 47767.5 / 65535,
			        47767.5 / 65535, 16384 / 65535.0, TOL);
		}
		colormap2d_free(m);
	}
	VSIUnlink(vsi);
	CASE_END("2D map from grey + alpha UInt16 (scaled by 65535), 3 x 1");

	/* Float32 clamped; Int16 scaled by 32767, negatives to 0 */
	static const double fl[4] = { -0.5, 0.25, 2, 0.75 };
	static const double i16[4] = { -32768, 32767, 0, 16384 };
	CASE_BEGIN();
	vsi = "/vsimem/unit_colormap_f.tif";
	if (CHECK(write_image(vsi, "GTiff", 2, 2, 1, GDT_Float32, fl, NAN) == 0,
	          "write")) {
		struct colormap2d *m = colormap2d_read(vsi);
		if (CHECK(m != NULL, "%s", error_message())) {
			check2d(m, 0, 0, 0, 0, 0, 1, 0);
			check2d(m, 1, 0, 0.25, 0.25, 0.25, 1, 0);
			check2d(m, 0, 1, 1, 1, 1, 1, 0);
			check2d(m, 0.5, 0.5, 0.5, 0.5, 0.5, 1, 1e-7);
		}
		colormap2d_free(m);
	}
	VSIUnlink(vsi);
	vsi = "/vsimem/unit_colormap_i16.tif";
	if (CHECK(write_image(vsi, "GTiff", 2, 2, 1, GDT_Int16, i16, NAN) == 0,
	          "write")) {
		struct colormap2d *m = colormap2d_read(vsi);
		if (CHECK(m != NULL, "%s", error_message())) {
			check2d(m, 0, 0, 0, 0, 0, 1, 0);
			check2d(m, 1, 0, 1, 1, 1, 1, 0);
			check2d(m, 1, 1, 16384 / 32767.0, 16384 / 32767.0,
			        16384 / 32767.0, 1, 1e-7);
		}
		colormap2d_free(m);
	}
	VSIUnlink(vsi);
	CASE_END("2D map from Float32 (clamped to [0, 1]) and Int16 (/32767)");

	/* a palette PNG: indices through an RGBA colour table */
	CASE_BEGIN();
	vsi = "/vsimem/unit_colormap_pal.png";
	GDALDatasetH ds = GDALCreate(GDALGetDriverByName("MEM"), "", 2, 1, 1,
	                             GDT_Byte, NULL);
	if (CHECK(ds != NULL, "create")) {
		GDALColorTableH ct = GDALCreateColorTable(GPI_RGB);
		GDALColorEntry e0 = { 255, 0, 0, 255 }, e1 = { 0, 0, 255, 51 };
		GDALSetColorEntry(ct, 0, &e0);
		GDALSetColorEntry(ct, 1, &e1);
		GDALRasterBandH band = GDALGetRasterBand(ds, 1);
		GDALSetRasterColorTable(band, ct);
		GDALDestroyColorTable(ct);
		unsigned char px[2] = { 1, 0 };
		CHECK(GDALRasterIO(band, GF_Write, 0, 0, 2, 1, px, 2, 1, GDT_Byte,
		                   0, 0) == CE_None, "write");
		GDALDatasetH png = GDALCreateCopy(GDALGetDriverByName("PNG"), vsi,
		                                  ds, FALSE, NULL, NULL, NULL);
		GDALClose(ds);
		if (CHECK(png != NULL, "write %s", vsi))
			GDALClose(png);
		struct colormap2d *m = colormap2d_read(vsi);
		if (CHECK(m != NULL, "%s", error_message())) {
			CHECK(!colormap2d_is_gray(m), "a palette is coloured");
			check2d(m, 0, 0, 0, 0, 1, 0.2, 1e-7);
			check2d(m, 1, 0, 1, 0, 0, 1, 0);
			check2d(m, 0.5, 0.5, 0.5, 0, 0.5, 0.6, 1e-7);
		}
		colormap2d_free(m);
	}
	VSIUnlink(vsi);
	CASE_END("2D map from a palette PNG with an RGBA colour table");
}

static void case_2d_bad(void)
{
	char want[400];
	struct {
		const char *path;
		int w, h, nb;
		GDALDataType type;
		double nd;
		int nan_at;          /* pixel set to NaN, -1 none */
		const char *word;
	} bad[] = {
		{ "/vsimem/cm_5.tif", 2, 2, 5, GDT_Byte, NAN, -1, "5 bands" },
		{ "/vsimem/cm_wide.tif", 4097, 1, 1, GDT_Byte, NAN, -1,
		  "4097 x 1 pixels" },
		{ "/vsimem/cm_tall.tif", 1, 4097, 1, GDT_Byte, NAN, -1,
		  "1 x 4097 pixels" },
		{ "/vsimem/cm_nan.tif", 2, 2, 1, GDT_Float32, NAN, 3,
		  "NaN pixel at column 1, row 1" },
		{ "/vsimem/cm_nd.tif", 2, 2, 3, GDT_Byte, 0, -1,
		  "nodata pixel at column 0, row 0" },
		{ "/vsimem/cm_ndf.tif", 2, 2, 1, GDT_Float32, 0.1, -1,
		  "nodata pixel at column 0, row 0" },
		{ "/vsimem/cm_cplx.tif", 2, 2, 1, GDT_CFloat32, NAN, -1,
		  "data type CFloat32" },
	};
	for (size_t i = 0; i < sizeof bad / sizeof *bad; i++) {
		CASE_BEGIN();
		size_t n = (size_t)bad[i].w * bad[i].h * bad[i].nb;
		double *v = calloc(n, sizeof *v);
		if (bad[i].nan_at >= 0)
			v[bad[i].nan_at] = NAN;
		if (!isnan(bad[i].nd))
			v[0] = bad[i].nd;
		if (CHECK(write_image(bad[i].path, "GTiff", bad[i].w, bad[i].h,
		                      bad[i].nb, bad[i].type, v, bad[i].nd) == 0,
		          "write %s", bad[i].path)) {
			struct colormap2d *m = colormap2d_read(bad[i].path);
			CHECK(m == NULL, "should be refused");
			colormap2d_free(m);
			snprintf(want, sizeof want, "%s: ", bad[i].path);
			CHECK_ERROR(want, bad[i].word);
		}
		free(v);
		VSIUnlink(bad[i].path);
		CASE_END("bad 2D map refused: %s", bad[i].word);
	}

	CASE_BEGIN();
	snprintf(want, sizeof want, "%s/none.png", tmpdir);
	CHECK(colormap2d_read(want) == NULL, "missing");
	strcat(want, ": ");
	CHECK_ERROR(want, "no such file");
	char *path = write_file("text.png", "0 red\n1 blue\n", 13);
	CHECK(colormap2d_read(path) == NULL, "not an image");
	snprintf(want, sizeof want, "%s: cannot read as an image", path);
	CHECK_ERROR(want, "image");
	unlink(path);
	CHECK(colormap2d_read(tmpdir) == NULL, "a directory");
	snprintf(want, sizeof want, "%s: ", tmpdir);
	CHECK_ERROR(want, "directory");
	CASE_END("bad 2D map refused: missing file, a text file, a directory");
}

/* Where a 2D map's diagonal is linear in t (p10 + p01 = p00 + p11 in
 * every channel), the map at (t, t) is the 1D map from p00 to p11. */
static void case_diagonal(void)
{
	static const double t_list[] = { 0, 1.0 / 16, 0.1, 0.2, 0.25, 1.0 / 3,
	                                 0.5, 0.6180339887, 0.75, 0.9, 1 };
	float a[4], b[4];
	CASE_BEGIN();
	struct colormap2d *g2 = colormap2d_builtin("gray2d");
	struct colormap2d *duo = colormap2d_builtin("duotone");
	struct colormap *g1 = colormap_builtin("gray", 0);
	static const char bw[] = "0 black\n1 white\n";
	struct colormap *f1 = colormap_parse(bw, sizeof bw - 1, "bw.txt", false,
	                                     0, 0);
	if (CHECK(g2 && duo && g1 && f1, "%s", error_message()))
		for (size_t i = 0; i < sizeof t_list / sizeof *t_list; i++) {
			double t = t_list[i];
			colormap_lookup(g1, t, a);
			colormap2d_lookup(g2, t, t, b);
			check_rgba(b, a[0], a[1], a[2], a[3], 2e-7);
			colormap2d_lookup(duo, t, t, b);
			check_rgba(b, a[0], a[1], a[2], a[3], 2e-7);
			colormap_lookup(f1, t, a);
			check_rgba(b, a[0], a[1], a[2], a[3], 2e-7);
		}
	colormap2d_free(g2);
	colormap2d_free(duo);
	colormap_free(g1);
	colormap_free(f1);
	CASE_END("diagonal: gray2d and duotone at (t, t) = gray(t) = the file "
	         "'0 black, 1 white' at t");

	CASE_BEGIN();
	/* p00 (0,50,100), p10 (20,100,0), p01 (180,200,130), p11 (200,250,30) */
	static const double img[12] = {
		0, 20, 180, 200,
		50, 100, 200, 250,
		100, 0, 130, 30,
	};
	static const char line[] = "0 0 50 100\n1 200 250 30\n";
	const char *vsi = "/vsimem/unit_colormap_diag.tif";
	struct colormap2d *m2 = NULL;
	struct colormap *m1 = colormap_parse(line, sizeof line - 1, "line.txt",
	                                     false, 0, 0);
	if (CHECK(write_image(vsi, "GTiff", 2, 2, 3, GDT_Byte, img, NAN) == 0,
	          "write") &&
	    CHECK((m2 = colormap2d_read(vsi)) != NULL, "%s", error_message()) &&
	    CHECK(m1 != NULL, "%s", error_message()))
		for (size_t i = 0; i < sizeof t_list / sizeof *t_list; i++) {
			double t = t_list[i];
			colormap_lookup(m1, t, a);
			colormap2d_lookup(m2, t, t, b);
			check_rgba(b, a[0], a[1], a[2], a[3], 1e-6);
		}
	colormap2d_free(m2);
	colormap_free(m1);
	VSIUnlink(vsi);
	CASE_END("diagonal: a bilinear-consistent RGB image at (t, t) = its "
	         "1D map p00 -> p11");
}

int main(void)
{
	if (!mkdtemp(tmpdir)) {
		perror("mkdtemp");
		return 2;
	}
	GDALAllRegister();
	CPLSetErrorHandler(CPLQuietErrorHandler);
	case_builtins();
	case_file();
	case_bad();
	case_2d_builtins();
	case_2d_images();
	case_2d_bad();
	case_diagonal();
	GDALDestroyDriverManager();
	rmdir(tmpdir);
	return unit_exit();
}
