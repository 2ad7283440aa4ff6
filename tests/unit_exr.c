/* unit_exr.c - the OpenEXR writer (src/exr.c): files written with every
 * compression, read back with OpenEXR's C core reading API and compared
 * bit for bit (NaN payloads included; pxr24 against its documented
 * 24-bit rounding), channel names and order, the GDAL georeferencing
 * attributes and free-form ones, and the failures: bad compression,
 * unwritable path, rows missing at close, /dev/full, a file size limit. */
#include <dirent.h>
#include <errno.h>
#include <float.h>
#include <math.h>
#include <signal.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <unistd.h>

#include <openexr.h>

#include "exshade.h"
#include "exr.h"
#include "unit.h"

static char tmpdir[64];

static const char *tmp_path(const char *name)
{
	static char buf[4][256];
	static int i;
	i = (i + 1) % 4;
	snprintf(buf[i], sizeof buf[i], "%s/%s", tmpdir, name);
	return buf[i];
}

static void clean_tmpdir(void)
{
	DIR *d = opendir(tmpdir);
	struct dirent *e;
	if (d) {
		while ((e = readdir(d)))
			if (strcmp(e->d_name, ".") && strcmp(e->d_name, ".."))
				unlink(tmp_path(e->d_name));
		closedir(d);
	}
	rmdir(tmpdir);
}

/* ---- test data ---------------------------------------------------- */

static float from_bits(uint32_t u)
{
	float f;
	memcpy(&f, &u, sizeof f);
	return f;
}

static uint32_t to_bits(float f)
{
	uint32_t u;
	memcpy(&u, &f, sizeof u);
	return u;
}

static uint32_t mix(uint32_t a)
{
	a ^= a >> 16;
	a *= 0x7feb352dU;
	a ^= a >> 15;
	a *= 0x846ca68bU;
	a ^= a >> 16;
	return a;
}

static const uint32_t specials[] = {
	0x7fc00000U,   /* quiet NaN */
	0xffc00000U,   /* negative quiet NaN */
	0x7fc12345U,   /* NaN with a payload */
	0x7f800001U,   /* signalling NaN */
	0x7f800000U,   /* +inf */
	0xff800000U,   /* -inf */
	0x80000000U,   /* -0 */
	0x00000001U,   /* smallest denormal */
	0x7f7fffffU,   /* FLT_MAX */
	0x00800000U,   /* FLT_MIN */
};
#define NSPECIAL (sizeof specials / sizeof *specials)

/* Channel K at (X, Y): a smooth surface, with (unless PLAIN) about one
 * pixel in 11 a special value and one in 11 random bits. */
static float sample(int k, int x, int y, int plain)
{
	uint32_t h = mix((uint32_t)k * 1000003U ^ (uint32_t)x * 7919U ^
	                 (uint32_t)y * 104729U ^ 0x9e3779b9U);
	if (!plain && h % 11 == 0)
		return from_bits(specials[(h / 11) % NSPECIAL]);
	if (!plain && h % 11 == 1)
		return from_bits(mix(h));
	return (float)(sin(x * 0.3 + k) * cos(y * 0.17) * 1000.0 + k * 0.5);
}

/* PXR24's FLOAT rounding (OpenEXR's float-to-float24: the significand
 * rounded to 15 bits, truncated where that would overflow; NaNs keep
 * their top 15 bits and at least one), back as a float's bits. */
static uint32_t pxr24_bits(uint32_t u)
{
	uint32_t s = u & 0x80000000U, e = u & 0x7f800000U, m = u & 0x007fffffU;
	uint32_t i;
	if (e == 0x7f800000U) {
		if (m) {
			m >>= 8;
			i = (e >> 8) | m | (m == 0);
		} else
			i = e >> 8;
	} else {
		i = ((e | m) + (m & 0x00000080U)) >> 8;
		if (i >= 0x7f8000U)
			i = (e | m) >> 8;
	}
	return ((s >> 8) | i) << 8;
}

/* ---- reading back with the C core --------------------------------- */

static char read_msg[512];

static void quiet_handler(exr_const_context_t c, exr_result_t code,
                          const char *msg)
{
	(void)c;
	snprintf(read_msg, sizeof read_msg, "%s (%s)", msg ? msg : "",
	         exr_get_error_code_as_string(code));
}

struct image {
	int width, height, nch, spc;
	exr_compression_t compression;
	char names[64][256];       /* file order */
	float *data[64];           /* width * height each */
};

static void image_free(struct image *im)
{
	for (int c = 0; c < im->nch; c++)
		free(im->data[c]);
	im->nch = 0;
}

static int image_channel(const struct image *im, const char *name)
{
	for (int c = 0; c < im->nch; c++)
		if (strcmp(im->names[c], name) == 0)
			return c;
	return -1;
}

static exr_context_t open_read(const char *path)
{
	exr_context_t ctx = NULL;
	exr_context_initializer_t init = EXR_DEFAULT_CONTEXT_INITIALIZER;
	init.error_handler_fn = quiet_handler;
	read_msg[0] = 0;
	exr_result_t rv = exr_start_read(&ctx, path, &init);
	if (!CHECK(rv == EXR_ERR_SUCCESS, "exr_start_read %s: %s", path,
	           read_msg))
		return NULL;
	return ctx;
}

/* Read PATH whole; checks the structure on the way. */
static int read_image(const char *path, struct image *im)
{
	exr_context_t ctx = open_read(path);
	exr_attr_box2i_t dw, disp;
	exr_lineorder_t lo;
	exr_storage_t st;
	const exr_attr_chlist_t *cl;
	int nparts = 0, ok = 1;
	int32_t spc;

	memset(im, 0, sizeof *im);
	if (!ctx)
		return -1;
	ok &= CHECK(exr_get_count(ctx, &nparts) == 0 && nparts == 1,
	            "%d parts", nparts);
	ok &= CHECK(exr_get_storage(ctx, 0, &st) == 0 &&
	            st == EXR_STORAGE_SCANLINE, "storage %d", (int)st);
	ok &= CHECK(exr_get_data_window(ctx, 0, &dw) == 0 &&
	            dw.min.x == 0 && dw.min.y == 0, "data window");
	ok &= CHECK(exr_get_display_window(ctx, 0, &disp) == 0 &&
	            memcmp(&disp, &dw, sizeof dw) == 0, "display window");
	ok &= CHECK(exr_get_lineorder(ctx, 0, &lo) == 0 &&
	            lo == EXR_LINEORDER_INCREASING_Y, "line order %d", (int)lo);
	ok &= CHECK(exr_get_compression(ctx, 0, &im->compression) == 0,
	            "compression");
	ok &= CHECK(exr_get_scanlines_per_chunk(ctx, 0, &spc) == 0, "spc");
	ok &= CHECK(exr_get_channels(ctx, 0, &cl) == 0 && cl->num_channels >= 1
	            && cl->num_channels <= 64, "channels");
	if (!ok) {
		exr_finish(&ctx);
		return -1;
	}
	im->width = dw.max.x + 1;
	im->height = dw.max.y + 1;
	im->spc = spc;
	im->nch = cl->num_channels;
	size_t n = (size_t)im->width * (size_t)im->height;
	for (int c = 0; c < im->nch; c++) {
		const exr_attr_chlist_entry_t *e = &cl->entries[c];
		snprintf(im->names[c], sizeof im->names[c], "%s", e->name.str);
		ok &= CHECK(e->pixel_type == EXR_PIXEL_FLOAT, "%s: type %d",
		            e->name.str, (int)e->pixel_type);
		ok &= CHECK(e->x_sampling == 1 && e->y_sampling == 1,
		            "%s: sampling", e->name.str);
		im->data[c] = malloc(n * sizeof(float));
		/* a value no test writes, so unwritten pixels show */
		for (size_t i = 0; i < n; i++)
			im->data[c][i] = from_bits(0x7fbadbadU);
	}

	exr_decode_pipeline_t dec = EXR_DECODE_PIPELINE_INITIALIZER;
	int started = 0;
	for (int y = 0; ok && y < im->height; y += spc) {
		exr_chunk_info_t ci;
		read_msg[0] = 0;
		exr_result_t rv = exr_read_scanline_chunk_info(ctx, 0, y, &ci);
		if (rv == 0)
			rv = started ? exr_decoding_update(ctx, 0, &ci, &dec)
			             : exr_decoding_initialize(ctx, 0, &ci, &dec);
		started = 1;
		if (rv == 0 && dec.channel_count != im->nch)
			rv = EXR_ERR_UNKNOWN;
		for (int c = 0; rv == 0 && c < dec.channel_count; c++) {
			exr_coding_channel_info_t *ch = &dec.channels[c];
			int j = image_channel(im, ch->channel_name);
			if (j < 0) {
				rv = EXR_ERR_UNKNOWN;
				break;
			}
			ch->decode_to_ptr = (uint8_t *)(im->data[j] +
			                                (size_t)y * im->width);
			ch->user_pixel_stride = 4;
			ch->user_line_stride = 4 * im->width;
			ch->user_bytes_per_element = 4;
			ch->user_data_type = EXR_PIXEL_FLOAT;
		}
		if (rv == 0)
			rv = exr_decoding_choose_default_routines(ctx, 0, &dec);
		/* A chunk stored at its unpacked size is raw, as for the C++
		 * library and the file layout document; OpenEXR 3.1's core
		 * would run the B44 decoder on it anyway. */
		if (rv == 0 && ci.packed_size == ci.unpacked_size)
			dec.decompress_fn = NULL;
		if (rv == 0)
			rv = exr_decoding_run(ctx, 0, &dec);
		ok &= CHECK(rv == 0, "%s: decoding row %d: %s %s", path, y,
		            exr_get_error_code_as_string(rv), read_msg);
	}
	if (started)
		exr_decoding_destroy(ctx, &dec);
	exr_finish(&ctx);
	if (!ok)
		image_free(im);
	return ok ? 0 : -1;
}

/* ---- writing ------------------------------------------------------ */

struct source {
	int width, height, nch, stride;
	float *plane[64];
};

static void source_make(struct source *s, int width, int height, int nch,
                        int plain)
{
	s->width = width;
	s->height = height;
	s->nch = nch;
	s->stride = width + 3;     /* padding between rows */
	for (int k = 0; k < nch; k++) {
		s->plane[k] = malloc((size_t)s->stride * height * sizeof(float));
		for (int y = 0; y < height; y++)
			for (int x = 0; x < s->stride; x++)
				s->plane[k][(size_t)y * s->stride + x] =
					x < width ? sample(k, x, y, plain)
					          : from_bits(0xdeadbeefU);
	}
}

static void source_free(struct source *s)
{
	for (int k = 0; k < s->nch; k++)
		free(s->plane[k]);
}

/* Give rows in calls of 1, 2, 3, 5, 8, 13, 1, 2 ... rows. */
static int feed(struct exr_writer *w, const struct source *s, int maxrows)
{
	static const int steps[] = { 1, 2, 3, 5, 8, 13, 21 };
	int y = 0, i = 0;
	if (maxrows > s->height)
		maxrows = s->height;
	while (y < maxrows) {
		int h = steps[i++ % 7];
		if (h > maxrows - y)
			h = maxrows - y;
		const float *p[64];
		for (int k = 0; k < s->nch; k++)
			p[k] = s->plane[k] + (size_t)y * s->stride;
		if (exr_writer_rows(w, y, h, p, (size_t)s->stride) < 0)
			return -1;
		y += h;
	}
	return 0;
}

static int write_file(const struct exr_spec *spec, const struct source *s)
{
	struct exr_writer *w = exr_writer_open(spec);
	if (!CHECK(w, "open %s: %s", spec->path, error_message()))
		return -1;
	if (!CHECK(feed(w, s, s->height) == 0, "rows: %s", error_message())) {
		exr_writer_abort(w);
		return -1;
	}
	return CHECK(exr_writer_close(w) == 0, "close: %s", error_message())
	       ? 0 : -1;
}

enum cmp { EXACT, PXR24, LOSSY };

/* Channel NAME of IM against source channel K, bit for bit (or after the
 * pxr24 rounding); LOSSY: finite, within TOL of the source. */
static void compare(const struct image *im, const char *name,
                    const struct source *s, int k, enum cmp how, double tol)
{
	int c = image_channel(im, name);
	if (!CHECK(c >= 0, "channel %s missing", name))
		return;
	for (int y = 0; y < s->height; y++)
		for (int x = 0; x < s->width; x++) {
			uint32_t want = to_bits(s->plane[k][(size_t)y * s->stride + x]);
			float gotf = im->data[c][(size_t)y * s->width + x];
			uint32_t got = to_bits(gotf);
			if (how == PXR24)
				want = pxr24_bits(want);
			if (how == LOSSY) {
				if (!CHECK(isfinite(gotf) && fabs(gotf - from_bits(want))
				           <= tol, "%s (%d,%d): %.9g, wrote %.9g (tol %g)",
				           name, x, y, gotf, from_bits(want), tol))
					return;
			} else if (!CHECK(got == want, "%s (%d,%d): bits %08x (%.9g), "
			                  "expected %08x (%.9g)", name, x, y, got, gotf,
			                  want, from_bits(want)))
				return;
		}
}

/* ---- cases -------------------------------------------------------- */

static void case_one_channel(void)
{
	struct source s;
	struct image im;
	const char *names[] = { "Y" };
	const char *path = tmp_path("y.exr");
	CASE_BEGIN();
	source_make(&s, 37, 23, 1, 0);
	struct exr_spec spec = { .path = path, .width = 37, .height = 23,
	                         .nchannels = 1, .names = names };
	if (write_file(&spec, &s) == 0 && read_image(path, &im) == 0) {
		CHECK_INT(im.width, 37);
		CHECK_INT(im.height, 23);
		CHECK_INT(im.nch, 1);
		CHECK(strcmp(im.names[0], "Y") == 0, "name %s", im.names[0]);
		CHECK_INT(im.compression, EXR_COMPRESSION_ZIP);
		CHECK_INT(im.spc, 16);
		compare(&im, "Y", &s, 0, EXACT, 0);
		image_free(&im);
	}
	source_free(&s);
	CASE_END("37x23, one channel Y, default compression zip, NaN "
	         "payloads, inf, denormals bit-exact");
}

static const char *const comp_names[] = {
	"none", "RLE", "zips", "Zip", "piz", "pxr24", "b44", "b44a", "dwaa",
	"DWAB",
};
static const int comp_spc[] = { 1, 1, 1, 16, 32, 16, 32, 32, 32, 256 };

/* DWAA/DWAB: OpenEXR 3.1's C core has no encoder for them; then the
 * writer must refuse them at open, naming the compression and creating
 * no file. */
static int dwa_available(const struct exr_spec *spec)
{
	struct exr_writer *w = exr_writer_open(spec);
	if (w) {
		exr_writer_abort(w);
		unlink(spec->path);
		return 1;
	}
	CHECK(strstr(error_message(), spec->path) &&
	      strcasestr(error_message(), spec->compression) &&
	      strstr(error_message(), "not available"), "%s", error_message());
	CHECK(access(spec->path, F_OK) != 0, "%s created", spec->path);
	return 0;
}

/* Five channels given as detail0, base, R, A, zz (stored A, R, base,
 * detail0, zz), every compression, heights around the chunk sizes. */
static void case_compressions(void)
{
	const char *names[] = { "detail0", "base", "R", "A", "zz" };
	static const int heights[] = { 1, 23, 64, 257 };
	for (int ci = 0; ci < 10; ci++)
		for (int hi = 0; hi < 4; hi++) {
			struct source s;
			struct image im;
			int height = heights[hi];
			int dwa = ci >= 8;
			char file[64];
			snprintf(file, sizeof file, "c%d-%d.exr", ci, height);
			const char *path = tmp_path(file);
			CASE_BEGIN();
			/* DWA quantises R: give it specials-free data there */
			source_make(&s, 37, height, 5, 0);
			if (dwa)
				for (int y = 0; y < height; y++)
					for (int x = 0; x < 37; x++)
						s.plane[2][(size_t)y * s.stride + x] =
							sample(2, x, y, 1);
			struct exr_spec spec = { .path = path, .width = 37,
			                         .height = height, .nchannels = 5,
			                         .names = names,
			                         .compression = comp_names[ci] };
			if (dwa && !dwa_available(&spec)) {
				source_free(&s);
				CASE_END("5 channels, compression %s: not in this C core, "
				         "refused at open (%s)", comp_names[ci],
				         error_message());
				continue;
			}
			if (write_file(&spec, &s) == 0 && read_image(path, &im) == 0) {
				static const char *sorted[] = { "A", "R", "base", "detail0",
				                                "zz" };
				CHECK_INT(im.nch, 5);
				for (int c = 0; c < 5 && c < im.nch; c++)
					CHECK(strcmp(im.names[c], sorted[c]) == 0,
					      "file channel %d is %s, expected %s", c,
					      im.names[c], sorted[c]);
				CHECK_INT(im.compression, ci);
				CHECK_INT(im.spc, comp_spc[ci]);
				CHECK_INT(im.height, height);
				for (int k = 0; k < 5; k++) {
					enum cmp how = ci == EXR_COMPRESSION_PXR24 ? PXR24
					               : dwa && k == 2 ? LOSSY : EXACT;
					/* R under DWA: a half-float DCT (not checked on
					 * OpenEXR 3.1, whose core has no DWA encoder) */
					compare(&im, names[k], &s, k, how, 20.0);
				}
				image_free(&im);
			}
			source_free(&s);
			CASE_END("5 channels, compression %s (%d rows a chunk), "
			         "height %d: %s", comp_names[ci], comp_spc[ci], height,
			         ci == EXR_COMPRESSION_PXR24 ? "pxr24 rounding exact"
			         : dwa ? "R within 20 of 1000, others bit-exact"
			               : "bit-exact");
		}
}

/* Random bits everywhere: no chunk compresses, each is stored raw (the
 * packed data, which the compressors must have left intact). */
static void case_incompressible(void)
{
	const char *names[] = { "Y", "X", "W" };
	for (int ci = 0; ci < 8; ci++) {
		struct source s;
		struct image im;
		char file[64];
		snprintf(file, sizeof file, "rand%d.exr", ci);
		const char *path = tmp_path(file);
		CASE_BEGIN();
		source_make(&s, 19, 70, 3, 0);
		for (int k = 0; k < 3; k++)
			for (int i = 0; i < 19 * 70; i++) {
				size_t at = (size_t)(i / 19) * s.stride + i % 19;
				s.plane[k][at] = from_bits(mix((uint32_t)(k * 7919 + i)));
			}
		struct exr_spec spec = { .path = path, .width = 19, .height = 70,
		                         .nchannels = 3, .names = names,
		                         .compression = comp_names[ci] };
		if (write_file(&spec, &s) == 0 && read_image(path, &im) == 0) {
			for (int k = 0; k < 3; k++)
				compare(&im, names[k], &s, k,
				        ci == EXR_COMPRESSION_PXR24 ? PXR24 : EXACT, 0);
			image_free(&im);
		}
		source_free(&s);
		CASE_END("random bits, compression %s: %s", comp_names[ci],
		         ci == EXR_COMPRESSION_PXR24 ? "pxr24 rounding exact"
		                                     : "bit-exact");
	}
}

static void case_attributes(void)
{
	struct source s;
	const char *names[] = { "Y" };
	const char *path = tmp_path("attrs.exr");
	const double gt[6] = { 487000.5, 2.5, 0.125, 5420000.25, -0.0625,
	                       -2.5 };
	const char *wkt = "PROJCRS[\"ETRS89 / UTM zone 32N\",BASEGEOGCRS["
	                  "\"ETRS89\"],ID[\"EPSG\",25832]]";
	const char *an[] = { "exshade:command", "exshade:empty",
	                     "exshade:a_name_longer_than_31_characters" };
	const char *av[] = { "exshade -z 2 dem.tif out.exr", "",
	                     "caf\xc3\xa9, 100 \xc2\xb0" };
	CASE_BEGIN();
	source_make(&s, 5, 3, 1, 0);
	struct exr_spec spec = { .path = path, .width = 5, .height = 3,
	                         .nchannels = 1, .names = names, .gt = gt,
	                         .wkt = wkt, .compression = "none",
	                         .attr_names = an, .attr_values = av,
	                         .nattrs = 3 };
	exr_context_t ctx;
	if (write_file(&spec, &s) == 0 && (ctx = open_read(path))) {
		exr_attr_m33d_t m;
		int32_t len;
		const char *str;
		const double want[9] = { gt[1], gt[2], gt[0], gt[4], gt[5], gt[3],
		                         0, 0, 1 };
		if (CHECK(exr_attr_get_m33d(ctx, 0, "gdal:geoTransform", &m) == 0,
		          "gdal:geoTransform: %s", read_msg))
			for (int i = 0; i < 9; i++)
				CHECK(m.m[i] == want[i], "m[%d] = %.17g, expected %.17g", i,
				      m.m[i], want[i]);
		if (CHECK(exr_attr_get_string(ctx, 0, "gdal:crsWkt", &len, &str)
		          == 0, "gdal:crsWkt: %s", read_msg))
			CHECK(len == (int32_t)strlen(wkt) && strcmp(str, wkt) == 0,
			      "gdal:crsWkt = %s", str);
		for (int i = 0; i < 3; i++)
			if (CHECK(exr_attr_get_string(ctx, 0, an[i], &len, &str) == 0,
			          "%s: %s", an[i], read_msg))
				CHECK(len == (int32_t)strlen(av[i]) &&
				      memcmp(str, av[i], (size_t)len) == 0,
				      "%s = \"%.*s\"", an[i], (int)len, str);
		exr_finish(&ctx);
	}
	source_free(&s);
	CASE_END("gdal:geoTransform (m33d, GDAL's layout), gdal:crsWkt, "
	         "free-form strings (empty, UTF-8, a 39-character name)");

	/* none given: none written */
	CASE_BEGIN();
	path = tmp_path("noattrs.exr");
	source_make(&s, 5, 3, 1, 0);
	struct exr_spec bare = { .path = path, .width = 5, .height = 3,
	                         .nchannels = 1, .names = names, .wkt = "" };
	if (write_file(&bare, &s) == 0 && (ctx = open_read(path))) {
		exr_attr_m33d_t m;
		int32_t len, n = -1;
		const char *str;
		CHECK(exr_attr_get_m33d(ctx, 0, "gdal:geoTransform", &m) ==
		      EXR_ERR_NO_ATTR_BY_NAME, "gdal:geoTransform present");
		CHECK(exr_attr_get_string(ctx, 0, "gdal:crsWkt", &len, &str) ==
		      EXR_ERR_NO_ATTR_BY_NAME, "gdal:crsWkt present");
		/* channels compression dataWindow displayWindow lineOrder
		 * pixelAspectRatio screenWindowCenter screenWindowWidth, and
		 * the C core adds type = "scanlineimage" */
		exr_get_attribute_count(ctx, 0, &n);
		CHECK_INT(n, 9);
		CHECK(exr_attr_get_string(ctx, 0, "type", &len, &str) == 0 &&
		      strcmp(str, "scanlineimage") == 0, "type");
		exr_finish(&ctx);
	}
	source_free(&s);
	CASE_END("no georeferencing given: only the required attributes "
	         "(and type)");
}

static void case_long_channel_names(void)
{
	struct source s;
	struct image im;
	const char *names[] = { "a_channel_name_longer_than_31_chars", "b" };
	const char *path = tmp_path("long.exr");
	CASE_BEGIN();
	source_make(&s, 9, 40, 2, 0);
	struct exr_spec spec = { .path = path, .width = 9, .height = 40,
	                         .nchannels = 2, .names = names,
	                         .compression = "piz" };
	if (write_file(&spec, &s) == 0 && read_image(path, &im) == 0) {
		compare(&im, names[0], &s, 0, EXACT, 0);
		compare(&im, names[1], &s, 1, EXACT, 0);
		image_free(&im);
	}
	source_free(&s);
	CASE_END("a 35-character channel name (long-name flag)");
}

static int file_exists(const char *path)
{
	struct stat st;
	return stat(path, &st) == 0;
}

static void case_errors(void)
{
	const char *names[] = { "Y" };
	const char *path = tmp_path("err.exr");
	struct exr_spec spec = { .path = path, .width = 4, .height = 4,
	                         .nchannels = 1, .names = names,
	                         .compression = "lzw" };
	struct exr_writer *w;

	CASE_BEGIN();
	error_set("-");
	CHECK(!exr_writer_open(&spec), "opened");
	CHECK(strstr(error_message(), path) &&
	      strstr(error_message(), "\"lzw\"") &&
	      strstr(error_message(), "none, rle, zips, zip, piz, pxr24, b44, "
	                              "b44a, dwaa, dwab"), "%s", error_message());
	CHECK(!file_exists(path), "%s created", path);
	CASE_END("bad compression name: %s", error_message());

	CASE_BEGIN();
	spec.compression = NULL;
	spec.path = "/nonexistent/x.exr";
	error_set("-");
	CHECK(!exr_writer_open(&spec), "opened");
	CHECK(strcmp(error_message(), "/nonexistent/x.exr: cannot create: No "
	             "such file or directory") == 0, "%s", error_message());
	CASE_END("unwritable path: %s", error_message());

	/* /dev/full: the header cannot be written, and the device node
	 * survives (the core's own file I/O would unlink the path) */
	CASE_BEGIN();
	spec.path = "/dev/full";
	error_set("-");
	w = exr_writer_open(&spec);
	if (w) {
		float row[4] = { 0 };
		const float *p[1] = { row };
		int rc = 0;
		for (int y = 0; y < 4 && rc == 0; y++)
			rc = exr_writer_rows(w, y, 1, p, 4);
		if (rc == 0)
			rc = exr_writer_close(w);
		else
			exr_writer_abort(w);
		CHECK(rc < 0, "writing to /dev/full succeeded");
	}
	CHECK(strstr(error_message(), "/dev/full: write error: No space left "
	             "on device"), "%s", error_message());
	struct stat st;
	CHECK(stat("/dev/full", &st) == 0 && S_ISCHR(st.st_mode),
	      "/dev/full is gone");
	CASE_END("/dev/full: %s", error_message());

	CASE_BEGIN();
	spec.path = path;
	w = exr_writer_open(&spec);
	if (CHECK(w, "%s", error_message())) {
		float rows[4 * 3] = { 0 };
		const float *p[1] = { rows };
		CHECK(exr_writer_rows(w, 0, 3, p, 4) == 0, "%s", error_message());
		error_set("-");
		CHECK(exr_writer_close(w) == -1, "close succeeded");
		CHECK(strstr(error_message(), path) &&
		      strstr(error_message(), "3 of 4 rows"), "%s",
		      error_message());
		CHECK(file_exists(path), "file removed");
	}
	CASE_END("close before all rows: %s", error_message());
	unlink(path);

	CASE_BEGIN();
	w = exr_writer_open(&spec);
	if (CHECK(w, "%s", error_message())) {
		float rows[4 * 4] = { 0 };
		const float *p[1] = { rows };
		error_set("-");
		CHECK(exr_writer_rows(w, 1, 1, p, 4) == -1, "row 1 first accepted");
		CHECK(strstr(error_message(), "expected rows from 0"), "%s",
		      error_message());
		CHECK(exr_writer_rows(w, 0, 5, p, 4) == -1, "5 rows of 4 accepted");
		CHECK(exr_writer_rows(w, 0, 2, p, 3) == -1, "stride 3 accepted");
		CHECK(exr_writer_rows(w, 0, 4, p, 4) == 0, "%s", error_message());
		CHECK(exr_writer_rows(w, 3, 1, p, 4) == -1, "row 3 again accepted");
		CHECK(exr_writer_close(w) == 0, "%s", error_message());
	}
	CASE_END("rows out of order or too many are refused, the writer goes "
	         "on");
	unlink(path);

	CASE_BEGIN();
	{
		const char *dup[] = { "Y", "Y" };
		struct exr_spec bad = spec;
		bad.nchannels = 0;
		CHECK(!exr_writer_open(&bad), "0 channels");
		bad.nchannels = 65;
		CHECK(!exr_writer_open(&bad), "65 channels");
		bad.nchannels = 2;
		bad.names = dup;
		CHECK(!exr_writer_open(&bad), "duplicate names");
		CHECK(strstr(error_message(), "\"Y\" given twice"), "%s",
		      error_message());
		bad = spec;
		bad.width = 0;
		CHECK(!exr_writer_open(&bad), "width 0");
		const char *an[] = { "compression" }, *av[] = { "fast" };
		bad = spec;
		bad.attr_names = an;
		bad.attr_values = av;
		bad.nattrs = 1;
		error_set("-");
		CHECK(!exr_writer_open(&bad), "string attribute 'compression'");
		CHECK(strstr(error_message(), "attribute \"compression\""), "%s",
		      error_message());
		CASE_END("invalid specifications refused (%s)", error_message());
		unlink(path);
	}
}

/* A file size limit (RLIMIT_FSIZE, EFBIG) makes a write fail after the
 * header: in the middle, and at the very last byte. */
static void case_size_limit(void)
{
	const char *names[] = { "Y", "Z" };
	const char *path = tmp_path("limit.exr");
	struct rlimit old, lim;
	struct source s;
	struct stat st;
	void (*oldsig)(int) = signal(SIGXFSZ, SIG_IGN);
	getrlimit(RLIMIT_FSIZE, &old);
	source_make(&s, 64, 100, 2, 0);
	struct exr_spec spec = { .path = path, .width = 64, .height = 100,
	                         .nchannels = 2, .names = names,
	                         .compression = "none" };
	off_t full = 0;
	if (write_file(&spec, &s) == 0 && stat(path, &st) == 0)
		full = st.st_size;

	off_t limits[] = { 4096, full - 1 };
	for (int i = 0; i < 2; i++) {
		CASE_BEGIN();
		lim = old;
		lim.rlim_cur = (rlim_t)limits[i];
		CHECK(full > 4096 && setrlimit(RLIMIT_FSIZE, &lim) == 0,
		      "file size %ld, setrlimit", (long)full);
		error_set("-");
		struct exr_writer *w = exr_writer_open(&spec);
		int rc = -1;
		if (CHECK(w, "open: %s", error_message())) {
			rc = feed(w, &s, s.height);
			if (rc == 0)
				rc = exr_writer_close(w);
			else
				exr_writer_abort(w);
		}
		setrlimit(RLIMIT_FSIZE, &old);
		CHECK(rc == -1, "written in spite of the limit");
		CHECK(strstr(error_message(), path) &&
		      strstr(error_message(), ": write error: File too large"),
		      "%s", error_message());
		CASE_END("file size limit %ld of %ld bytes: %s", (long)limits[i],
		         (long)full, error_message());
		unlink(path);
	}
	source_free(&s);
	signal(SIGXFSZ, oldsig);
}

int main(int argc, char **argv)
{
	snprintf(tmpdir, sizeof tmpdir, "/tmp/unit_exr.XXXXXX");
	if (!mkdtemp(tmpdir)) {
		perror("mkdtemp");
		return 1;
	}
	case_one_channel();
	case_compressions();
	case_incompressible();
	case_attributes();
	case_long_channel_names();
	case_errors();
	case_size_limit();
	/* KEEP=1 leaves the files for a look with other readers */
	if (argc > 1 && strcmp(argv[1], "-k") == 0)
		printf("# files kept in %s\n", tmpdir);
	else
		clean_tmpdir();
	return unit_exit();
}
