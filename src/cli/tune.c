/* tune.c - exshade --tune: the tuning page (see tune.h and tune/README).
 *
 * The normals come from exshade's own render, through render.h: a
 * "capture" shading method stands in for the chosen one, and the render
 * hands it, band by band, the fields m_i that it would shade (the same
 * tiles, halo, smoothing and coarse rows as any render, so the page is
 * pixel for pixel the render of its region).  With two lights and
 * --layers, each band's plane of each light holds one component of a
 * unit normal: light 1 the x, light 2 the y of n_i (detail term i) and
 * of n_b (the base coat).  They are taken at z = 1, which loses nothing:
 * m_i is a blur of (-w zx, -w zy, w), linear in z in its first two
 * components, so n_i at z is normalize(z nx, z ny, nz) of n_i at 1.
 *
 * Encoding: each component as a 16-bit integer, round(8191 n) (an error of
 * at most 6.1e-5: at a = 30 about 95 % of the pixels have the CLI's Byte
 * and the others are 1 off; 32767 would give 99 % but a third more
 * bytes, and 1024^2 at b = 13 over 24 MB), predicted from its neighbours
 * (JPEG-LS's median predictor), zigzagged, split into low and high bytes
 * and deflated (zlib, through GDAL); heights as below; base64 in the
 * page.  The page undoes it with the
 * browser's DecompressionStream.
 *
 * -m texture (a global operator, texture_run.h) has no normals to
 * shade: the page holds t itself, the render's Float32 values at the
 * page's --detail, encoded as the heights are, and shades its tone live:
 * c = 1 / (1 + e^(-2^(E/2) t)), the logistic form of 1/2 + 1/2 tanh(t
 * 2^(E/2 - 1)), with t at another z factor F being t (F / F0)^alpha
 * (zn is linear in z over (zmax - zmin)^(1 - alpha)). */
#include <errno.h>
#include <stdarg.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include <cpl_conv.h>
#include <cpl_string.h>
#include <cpl_vsi.h>
#include <gdal_utils.h>

#include "exshade.h"
#include "msg.h"
#include "output.h"
#include "plan.h"
#include "tune.h"

/* The page's files (tune/), made into strings by tune/embed.awk. */
extern const char tune_page_html[], tune_tune_js[], tune_shade_glsl[],
	tune_colour_glsl[], tune_quad_glsl[];

#define QUANT 8191.0
#define STEEPEST_TERRAIN 100.0   /* as main.c: the fast smoothings' limit */

/* ---- options ---- */

int tune_check(const struct options *o)
{
	static const char *const methods[] = { "exaggerated", "toon", "cosine",
	                                       "lambert", "texture" };
	if (!o->tune) {
		if (o->has_tune_size) {
			error_set("--tune-size: applies only with --tune");
			return -1;
		}
		return 0;
	}
	bool known = false;
	for (size_t i = 0; i < sizeof methods / sizeof *methods; i++)
		known |= strcmp(o->method, methods[i]) == 0;
	if (!known) {
		error_set("--tune: the page shades -m exaggerated, toon, cosine, "
		          "lambert or texture, not %s", o->method);
		return -1;
	}
	if (o->colormap && strcmp(o->colormap, "gray") != 0 &&
	    strcmp(o->colormap, "gamma") != 0 && strcmp(o->colormap, "gooch") != 0) {
		error_set("--tune: the page's colour maps are gray, gamma, gooch "
		          "and duotone, not --colormap %s", o->colormap);
		return -1;
	}
	if (o->colormap2d && strcmp(o->colormap2d, "duotone") != 0) {
		error_set("--tune: the page's 2D colour map is duotone, not "
		          "--colormap2d %s", o->colormap2d);
		return -1;
	}
	const char *no = o->preset ? "--preset" : o->nlayers > 0 ? "--layer"
	               : o->aerial > 0 ? "--aerial" : o->tint ? "--tint"
	               : o->alpha ? "-alpha"
	               : o->layers ? "--layers" : o->has_focus ? "--focus"
	               : o->principal > 0 ? "--principal"
	               : o->has_outsize ? "-outsize" : o->has_tr ? "-tr"
	               : o->has_type ? "-ot" : o->create_options ? "-co"
	               : strcmp(o->format, "GTiff") != 0 ? "-of"
	               : o->explain ? "--explain" : NULL;
	if (no) {
		error_set("--tune: %s is not on the page; render it with the "
		          "command the page shows", no);
		return -1;
	}
	if (o->has_tune_size && (o->has_srcwin || o->has_projwin)) {
		error_set("--tune-size: a window (%s) is shown at full resolution; "
		          "give one or the other",
		          o->has_srcwin ? "-srcwin" : "-projwin");
		return -1;
	}
	if (o->output && strcmp(o->output, "-") == 0) {
		error_set("--tune: the page is written to a file; name PAGE.html");
		return -1;
	}
	return 0;
}

/* ---- the region averaged down ---- */

/* The size of the DEM that tune_average() replaced (one per run: this is
 * the CLI). */
static struct {
	bool done;
	int w, h;
} averaged;

/* W x H for a W0 x H0 raster whose longer side becomes SIZE. */
static void averaged_size(int w0, int h0, int size, int *w, int *h)
{
	if (w0 >= h0) {
		*w = size;
		*h = (int)fmax(1, floor((double)size * h0 / w0 + 0.5));
	} else {
		*h = size;
		*w = (int)fmax(1, floor((double)size * w0 / h0 + 0.5));
	}
}

int tune_average(const struct options *o, struct dem **d)
{
	struct dem *src = *d;
	if (o->has_srcwin || o->has_projwin ||
	    (src->width <= o->tune_size && src->height <= o->tune_size))
		return 0;
	int w, h;
	averaged_size(src->width, src->height, o->tune_size, &w, &h);
	char path[128], ws[32], hs[32];
	snprintf(path, sizeof path, "/vsimem/exshade-tune-%ld.tif", (long)getpid());
	snprintf(ws, sizeof ws, "%d", w);
	snprintf(hs, sizeof hs, "%d", h);
	/* gdalwarp's own code, so that the test's gdalwarp makes the same
	 * raster. */
	char *argv[] = { "-r", "average", "-ts", ws, hs, "-of", "GTiff", NULL };
	GDALWarpAppOptions *wo = GDALWarpAppOptionsNew(argv, NULL);
	if (!wo) {
		error_set("--tune: cannot set up the averaging: %s",
		          CPLGetLastErrorMsg());
		return -1;
	}
	GDALDatasetH in = src->ds;
	int err = 0;
	CPLErrorReset();
	GDALDatasetH out = GDALWarp(path, NULL, 1, &in, wo, &err);
	GDALWarpAppOptionsFree(wo);
	if (!out || err) {
		error_set("%s: cannot average it down to %d x %d: %s", o->input, w,
		          h, CPLGetLastErrorMsg());
		if (out)
			GDALClose(out);
		VSIUnlink(path);
		return -1;
	}
	GDALClose(out);
	struct dem *small = dem_open(path, src->band_index);
	if (!small) {
		VSIUnlink(path);
		return -1;
	}
	averaged.done = true;
	averaged.w = src->width;
	averaged.h = src->height;
	dem_close(src);
	*d = small;
	return 0;
}

/* ---- the capture: unit normals out of the render ---- */

/* Component Y (0: x, 1: y) of the unit normals of field M's cells OFF ..
 * OFF + W - 1 into OUT[0 .. W-1]; 0 where the field is 0 (nodata). */
static void component(const struct field *m, size_t off, int w, int y,
                      float *out)
{
	for (int x = 0; x < w; x++) {
		size_t j = off + (size_t)x;
		double p = m->p[j], q = m->q[j], z = m->w ? m->w[j] : 1.0;
		double len = sqrt(p * p + q * q + z * z);
		out[x] = len > 0 ? (float)((y ? q : p) / len) : 0.0f;
	}
}

/* The light's gain a says which component its planes hold. */
static void capture_detail(const struct field *ni, const struct field *ni1,
                           int i, size_t off, int w,
                           const struct shade_params *p, float *sum)
{
	(void)ni1;
	(void)i;
	component(ni, off, w, p->a != 0, sum + off);
}

static void capture_base(const struct field *nb, size_t off, int w,
                         const struct shade_params *p, float *out)
{
	component(nb, off, w, p->a != 0, out);
}

static void capture_finish(const struct field *nb, size_t off, int w,
                           const struct shade_params *p, const float *sum,
                           float *c)
{
	(void)nb;
	(void)off;
	(void)p;
	(void)sum;
	for (int x = 0; x < w; x++)
		c[x] = 0;
}

static const struct shade_method capture = {
	.name = "capture",
	.summary = "the unit normals n_0 .. n_b (exshade --tune)",
	.multiscale = true,
	.detail = capture_detail,
	.finish = capture_finish,
	.base = capture_base,
};

/* The page's data: W x H pixels, scales 0 .. B. */
struct normals {
	int w, h, b;
	int16_t *n;      /* component C of scale I at n + (2 I + C) N */
	float *t;        /* or -m texture's t (then no N) */
	float *z;        /* heights, NaN at nodata */
	double zmin, zmax;
	bool any;        /* a valid cell */
};

static int16_t quantised(float v)
{
	double q = (double)v * QUANT;
	q = q > QUANT ? QUANT : q < -QUANT ? -QUANT : q;
	return (int16_t)lround(q);
}

/* Window row Y of the capture's planes: c, c', heights, then light 1's
 * b + 1 layers (n_b, n_0 .. n_{b-1}) and light 2's. */
static int capture_row(void *data, int y, const float *c, size_t plane)
{
	struct normals *nm = data;
	int w = nm->w, b = nm->b;
	size_t n = (size_t)w * (size_t)nm->h, row = (size_t)y * (size_t)w;
	const float *z = c + 2 * plane;
	memcpy(nm->z + row, z, sizeof(float) * (size_t)w);
	for (int l = 0; l < 2; l++)
		for (int k = 0; k <= b; k++) {
			/* layer 0 is the base coat, n_b; layer k is n_{k-1} */
			int i = k == 0 ? b : k - 1;
			const float *src = c + (size_t)(3 + l * (b + 1) + k) * plane;
			int16_t *dst = nm->n + (size_t)(2 * i + l) * n + row;
			for (int x = 0; x < w; x++)
				dst[x] = isnan(z[x]) ? (i == 0 ? INT16_MIN : 0)
				                     : quantised(src[x]);
		}
	for (int x = 0; x < w; x++)
		if (!isnan(z[x])) {
			if (!nm->any || z[x] < nm->zmin)
				nm->zmin = z[x];
			if (!nm->any || z[x] > nm->zmax)
				nm->zmax = z[x];
			nm->any = true;
		}
	return 0;
}

static int capture_normals(const struct options *o, struct dem *d,
                           const struct render_job *job, struct normals *nm)
{
	struct render_job j = *job;
	int b = j.shade.b;
	j.method = &capture;
	j.zfactor = 1;
	j.lights = 2;
	j.heights = true;
	j.layers = true;
	j.attention = NULL;
	j.principal = 0;
	j.block_sink = NULL;
	j.band_bytes = j.tile_bytes = 0;
	j.align_w = j.align_h = 0;
	/* Every band has a weight, so every scale is made. */
	for (int i = 0; i <= b; i++)
		j.shade.k[i] = 1;
	j.shade.a = 0;
	j.shade2 = j.shade;
	j.shade2.a = 1;
	if (dem_may_have_holes(d, &j.holes) < 0)
		return -1;
	/* main.c's rule for spikes, at the z the page starts with: slopes past
	 * 100 there are rendered with the reference smoothing. */
	double steepest = 0;
	j.steepest = &steepest;
	j.steep_limit = strcmp(j.smooth->name, "exact") != 0
	              ? STEEPEST_TERRAIN / o->zfactor : 0;
	if (render_planes(&j) != 3 + 2 * (b + 1)) {
		error_set("internal: --tune's planes");
		return -1;
	}
	int rc, ticks = -1;
	while ((rc = render_run(&j, capture_row, nm, msg_progress, &ticks)) == 1) {
		msg_steep_fallback(o->input, steepest * o->zfactor, j.smooth->name,
		                   &ticks);
		j.smooth = smooth_find("exact");
		j.steep_limit = 0;
		nm->any = false;
	}
	if (ticks >= 0 && ticks < 40)
		fputc('\n', stderr);
	return rc;
}

/* -m texture: window row Y of t and the heights. */
static int texture_row(void *data, int y, const float *c, size_t plane)
{
	struct normals *nm = data;
	size_t row = (size_t)y * (size_t)nm->w;
	memcpy(nm->t + row, c, sizeof(float) * (size_t)nm->w);
	memcpy(nm->z + row, c + plane, sizeof(float) * (size_t)nm->w);
	for (int x = 0; x < nm->w; x++) {
		float z = c[plane + x];
		if (!isnan(z)) {
			if (!nm->any || z < nm->zmin)
				nm->zmin = z;
			if (!nm->any || z > nm->zmax)
				nm->zmax = z;
			nm->any = true;
		}
	}
	return 0;
}

/* t of the window, as the render of -ot Float32 gives it. */
static int capture_texture(const struct render_job *job, struct normals *nm)
{
	struct render_job j = *job;
	j.texture.tone = 0;
	j.lights = 1;
	j.heights = true;
	j.layers = false;
	j.block_sink = NULL;
	j.block_flush = NULL;
	j.band_bytes = j.tile_bytes = 0;
	j.align_w = j.align_h = 0;
	int ticks = -1;
	int rc = render_run(&j, texture_row, nm, msg_progress, &ticks);
	if (ticks >= 0 && ticks < 40)
		fputc('\n', stderr);
	return rc;
}

/* ---- encoding ---- */

static int median3(int a, int b, int c)
{
	int lo = a < b ? a : b, hi = a < b ? b : a;
	return c < lo ? lo : c > hi ? hi : c;
}

/* Component plane V (W x H) into OUT (2 W H bytes: the low bytes, then the
 * high bytes, of the zigzagged residuals of the median predictor). */
static void predict(const int16_t *v, int w, int h, unsigned char *out)
{
	size_t n = (size_t)w * (size_t)h;
	for (int y = 0; y < h; y++)
		for (int x = 0; x < w; x++) {
			size_t i = (size_t)y * w + x;
			int a = x > 0 ? v[i - 1] : 0, b = y > 0 ? v[i - w] : 0;
			int c = x > 0 && y > 0 ? v[i - w - 1] : 0;
			/* JPEG-LS (LOCO-I): the median of a, b and a + b - c */
			int p = x == 0 ? b : y == 0 ? a : median3(a, b, a + b - c);
			uint16_t r = (uint16_t)(v[i] - p);
			uint16_t zz = (uint16_t)((r << 1) ^ (uint16_t)-(r >> 15));
			out[i] = (unsigned char)(zz & 0xff);
			out[n + i] = (unsigned char)(zz >> 8);
		}
}

/* ---- writing ---- */

struct page {
	FILE *f;
	int failed;              /* errno of the first failed write, or -1 */
};

static void put(struct page *pg, const char *s, size_t n)
{
	if (!pg->failed && fwrite(s, 1, n, pg->f) != n)
		pg->failed = errno ? errno : -1;
}

static void puts_(struct page *pg, const char *s)
{
	put(pg, s, strlen(s));
}

static void __attribute__((format(printf, 2, 3)))
putf(struct page *pg, const char *fmt, ...)
{
	va_list ap;
	va_start(ap, fmt);
	if (!pg->failed && vfprintf(pg->f, fmt, ap) < 0)
		pg->failed = errno ? errno : -1;
	va_end(ap);
}

/* TEXT as HTML text or attribute value. */
static void put_html(struct page *pg, const char *s)
{
	for (; *s; s++)
		switch (*s) {
		case '&': puts_(pg, "&amp;"); break;
		case '<': puts_(pg, "&lt;"); break;
		case '>': puts_(pg, "&gt;"); break;
		case '"': puts_(pg, "&quot;"); break;
		case '\'': puts_(pg, "&#39;"); break;
		default: put(pg, s, 1);
		}
}

/* The length of the valid UTF-8 sequence at S, or 0. */
static int utf8_length(const unsigned char *s)
{
	int n = s[0] < 0x80 ? 1 : (s[0] & 0xe0) == 0xc0 ? 2
	      : (s[0] & 0xf0) == 0xe0 ? 3 : (s[0] & 0xf8) == 0xf0 ? 4 : 0;
	if (n == 0 || (n == 2 && s[0] < 0xc2) || (n == 4 && s[0] > 0xf4))
		return 0;
	for (int i = 1; i < n; i++)
		if ((s[i] & 0xc0) != 0x80)
			return 0;
	if (n == 3 && ((s[0] == 0xe0 && s[1] < 0xa0) || (s[0] == 0xed && s[1] >= 0xa0)))
		return 0;
	if (n == 4 && ((s[0] == 0xf0 && s[1] < 0x90) || (s[0] == 0xf4 && s[1] >= 0x90)))
		return 0;
	return n;
}

/* TEXT as a JSON string that is safe inside a <script> element: no <, >
 * or & (so no "</script>" and no "<!--"), no line separators U+2028 and
 * U+2029, and bytes that are not UTF-8 as U+FFFD. */
static void put_json_string(struct page *pg, const char *text)
{
	const unsigned char *s = (const unsigned char *)text;
	puts_(pg, "\"");
	while (*s) {
		int n = utf8_length(s);
		if (n == 0) {
			puts_(pg, "\\ufffd");
			s++;
		} else if (n > 1) {
			if (n == 3 && s[0] == 0xe2 && s[1] == 0x80 &&
			    (s[2] == 0xa8 || s[2] == 0xa9))
				putf(pg, "\\u%04x", s[2] == 0xa8 ? 0x2028 : 0x2029);
			else
				put(pg, (const char *)s, (size_t)n);
			s += n;
		} else {
			unsigned char c = *s++;
			if (c == '"' || c == '\\')
				putf(pg, "\\%c", c);
			else if (c < 0x20 || c == '<' || c == '>' || c == '&' ||
			         c == 0x7f)
				putf(pg, "\\u%04x", c);
			else
				put(pg, (const char *)&c, 1);
		}
	}
	puts_(pg, "\"");
}

/* TEXT as one word of a POSIX shell command line. */
static char *shell_word(const char *text)
{
	bool plain = *text != '\0';
	for (const char *s = text; *s; s++)
		if (!strchr("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ"
		            "0123456789_./-+,:=@%", *s))
			plain = false;
	size_t n = strlen(text);
	char *w = malloc(4 * n + 3);
	if (!w)
		return NULL;
	if (plain) {
		memcpy(w, text, n + 1);
		return w;
	}
	char *o = w;
	*o++ = '\'';
	for (const char *s = text; *s; s++) {
		if (*s == '\'') {
			memcpy(o, "'\\''", 4);
			o += 4;
		} else {
			*o++ = *s;
		}
	}
	*o++ = '\'';
	*o = '\0';
	return w;
}

static void put_json_shell(struct page *pg, const char *text)
{
	char *w = shell_word(text);
	if (!w) {
		pg->failed = ENOMEM;
		return;
	}
	put_json_string(pg, w);
	free(w);
}

static void put_base64(struct page *pg, const unsigned char *p, size_t n)
{
	static const char t[] =
		"ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
	char buf[4096];
	size_t k = 0;
	for (size_t i = 0; i < n; i += 3) {
		unsigned v = (unsigned)p[i] << 16;
		if (i + 1 < n)
			v |= (unsigned)p[i + 1] << 8;
		if (i + 2 < n)
			v |= p[i + 2];
		buf[k++] = t[v >> 18 & 63];
		buf[k++] = t[v >> 12 & 63];
		buf[k++] = i + 1 < n ? t[v >> 6 & 63] : '=';
		buf[k++] = i + 2 < n ? t[v & 63] : '=';
		if (k + 4 > sizeof buf) {
			put(pg, buf, k);
			k = 0;
		}
	}
	put(pg, buf, k);
}

/* The N bytes at P deflated (zlib format) into the page as the base64
 * text of a script element with id ID; the deflated size added to
 * *BYTES. */
static int put_blob(struct page *pg, const char *id, const void *p, size_t n,
                    double *bytes)
{
	size_t zn = 0;
	void *z = CPLZLibDeflate(p, n, 6, NULL, 0, &zn);
	if (!z) {
		error_set("--tune: out of memory compressing the page's data");
		return -1;
	}
	putf(pg, "<script type=\"application/octet-stream\" id=\"%s\" "
	     "data-bytes=\"%zu\">", id, n);
	put_base64(pg, z, zn);
	puts_(pg, "</script>\n");
	*bytes += (double)zn;
	CPLFree(z);
	return 0;
}

/* The N floats V, rows of W, into the page as blob ID: rounded to 16
 * bits of mantissa (whole numbers exact to 131072), their bits less those
 * of the cell to the left (or above, in column 0), the four bytes plane
 * by plane; BUF holds 4 N bytes. */
static int put_floats(struct page *pg, const char *id, const float *v,
                      size_t n, size_t w, unsigned char *buf, double *bytes)
{
	uint32_t prev = 0, first = 0;
	for (size_t i = 0; i < n; i++) {
		uint32_t u;
		memcpy(&u, &v[i], 4);
		if (isfinite(v[i]))
			u = (u + 0x40u) & ~(uint32_t)0x7f;
		if (i % w == 0) {
			prev = first;
			first = u;
		}
		uint32_t r = u - prev;
		prev = u;
		for (int k = 0; k < 4; k++)
			buf[k * n + i] = (unsigned char)(r >> (8 * k));
	}
	return put_blob(pg, id, buf, 4 * n, bytes);
}

static int put_data(struct page *pg, const struct normals *nm)
{
	size_t n = (size_t)nm->w * (size_t)nm->h;
	unsigned char *buf = malloc(4 * n);
	if (!buf) {
		error_set("out of memory");
		return -1;
	}
	double bytes = 0;
	int rc = 0;
	if (nm->t)
		rc = put_floats(pg, "t", nm->t, n, (size_t)nm->w, buf, &bytes);
	for (int i = 0; !nm->t && i <= nm->b && rc == 0; i++) {
		char id[32];
		predict(nm->n + (size_t)(2 * i) * n, nm->w, nm->h, buf);
		predict(nm->n + (size_t)(2 * i + 1) * n, nm->w, nm->h, buf + 2 * n);
		snprintf(id, sizeof id, "n%d", i);
		rc = put_blob(pg, id, buf, 4 * n, &bytes);
	}
	if (rc == 0)
		rc = put_floats(pg, "heights", nm->z, n, (size_t)nm->w, buf,
		                &bytes);
	free(buf);
	return rc;
}

/* V as the shortest of %.15g, %.16g, %.17g that reads back as V. */
static const char *num(char buf[32], double v)
{
	for (int p = 15; p <= 17; p++) {
		snprintf(buf, 32, "%.*g", p, v);
		if (strtod(buf, NULL) == v)
			break;
	}
	return buf;
}

/* The page's description of itself: what it holds, where from, and the
 * options it starts with (JSON). */
static void put_meta(struct page *pg, const struct options *o,
                     const struct dem *d, const struct spacing *sp,
                     const struct render_job *job, const int win[4],
                     const struct normals *nm, int src_w, int src_h,
                     const char *mode)
{
	char crs[512], buf[256];
	dem_crs_name(d, crs, sizeof crs);
	const char *input = strcmp(o->input, "-") == 0 ? "standard input"
	                                               : o->input;
	puts_(pg, "{\"exshade\":");
	put_json_string(pg, PACKAGE_VERSION);
	puts_(pg, ",\"input\":");
	put_json_string(pg, input);
	puts_(pg, ",\"input_sh\":");
	put_json_shell(pg, o->input);
	puts_(pg, ",\"page\":");
	put_json_string(pg, o->output);
	puts_(pg, ",\"page_sh\":");
	put_json_shell(pg, o->output);
	/* OUTPUT of the command the page shows: PAGE with .tif for .html */
	size_t len = strlen(o->output);
	char *tif = malloc(len + 5);
	if (!tif) {
		pg->failed = ENOMEM;
		return;
	}
	memcpy(tif, o->output, len + 1);
	char *dot = strrchr(tif, '.'), *slash = strrchr(tif, '/');
	if (dot && (!slash || dot > slash))
		*dot = '\0';
	strcat(tif, ".tif");
	puts_(pg, ",\"render_sh\":");
	put_json_shell(pg, tif);
	free(tif);
	puts_(pg, ",\"crs\":");
	put_json_string(pg, crs);
	const char *spacing = sp->kind == SPACING_GEOGRAPHIC
	                    ? "geographic: geodesic spacing per row"
	                    : sp->kind == SPACING_MERCATOR
	                    ? "Mercator: geodesic spacing per row"
	                    : sp->kind == SPACING_PROJECTED ? "projected"
	                    : sp->kind == SPACING_SCALE ? "-s scale"
	                    : "none: pixel units as height units";
	int rc = d->height / 2;
	snprintf(buf, sizeof buf, "%s, %.6g x %.6g m at the centre row", spacing,
	         sp->dx[rc], sp->dy[rc]);
	puts_(pg, ",\"spacing\":");
	put_json_string(pg, buf);
	putf(pg, ",\"mode\":\"%s\",\"width\":%d,\"height\":%d,"
	     "\"source_width\":%d,\"source_height\":%d,\"window\":[%d,%d,%d,%d]",
	     mode, nm->w, nm->h, src_w, src_h, win[0], win[1], win[2], win[3]);
	/* The options the page cannot change, as command-line words. */
	char fixed[512] = "", window[256] = "", n1[32], n2[32], n3[32], n4[32];
	bool texture = job->method->global;
	if (texture)
		snprintf(fixed, sizeof fixed, "--detail %s", num(n1, o->detail));
	else
		snprintf(fixed, sizeof fixed, "--sigma %s --smooth %s",
		         num(n1, o->sigma), o->smooth);
	if (o->band != 1)
		snprintf(fixed + strlen(fixed), sizeof fixed - strlen(fixed),
		         " -b %d", o->band);
	if (o->scale > 0)
		snprintf(fixed + strlen(fixed), sizeof fixed - strlen(fixed),
		         " -s %s", num(n1, o->scale));
	if (o->has_srcwin)
		snprintf(window, sizeof window, "-srcwin %d %d %d %d", o->srcwin[0],
		         o->srcwin[1], o->srcwin[2], o->srcwin[3]);
	else if (o->has_projwin)
		snprintf(window, sizeof window, "-projwin %s %s %s %s",
		         num(n1, o->projwin[0]), num(n2, o->projwin[1]),
		         num(n3, o->projwin[2]), num(n4, o->projwin[3]));
	puts_(pg, ",\"fixed\":");
	put_json_string(pg, fixed);
	puts_(pg, ",\"window_opt\":");
	put_json_string(pg, window);
	putf(pg, ",\"sigma\":%.17g,\"scales\":%d,\"quant\":%.17g,\"holes\":%s,"
	     "\"zmin\":%.17g,\"zmax\":%.17g,\"tune_size\":%d",
	     o->sigma, nm->b, QUANT, job->holes ? "true" : "false",
	     nm->any ? nm->zmin : 0, nm->any ? nm->zmax : 0, o->tune_size);
	puts_(pg, ",\"smooth\":");
	put_json_string(pg, o->smooth);
	putf(pg, ",\"texture\":%s,\"detail\":%.17g,\"z0\":%.17g",
	     texture ? "true" : "false", o->detail, o->zfactor);
	const char *map = o->colormap2d ? "duotone"
	                : o->colormap ? o->colormap : "gray";
	putf(pg, ",\"start\":{\"method\":\"%s\",\"az\":%.17g,\"alt\":%.17g,"
	     "\"a\":%.17g,\"p\":%.17g,\"contrast\":%.17g,\"b\":%d,\"z\":%.17g,"
	     "\"colormap\":\"%s\",\"az2\":%.17g,\"gamma\":%.17g,"
	     "\"enhance\":%.17g}}",
	     o->method, o->azimuth, o->altitude, o->exaggeration, o->power,
	     o->contrast, nm->b, o->zfactor, map, o->azimuth2, o->gamma,
	     o->enhance);
}

/* The template up to the marker "<!--exshade:NAME-->" (from *AT), then
 * *AT past it; the rest of the template when there is no marker. */
static void put_until(struct page *pg, const char **at, const char *name)
{
	char marker[64];
	snprintf(marker, sizeof marker, "<!--exshade:%s-->", name);
	const char *m = strstr(*at, marker);
	if (!m) {
		puts_(pg, *at);
		*at += strlen(*at);
		return;
	}
	put(pg, *at, (size_t)(m - *at));
	*at = m + strlen(marker);
}

static void put_shader(struct page *pg, const char *id, const char *text)
{
	putf(pg, "<script type=\"x-shader/x-%s\" id=\"%s\">", 
	     strcmp(id, "quad") == 0 ? "vertex" : "fragment", id);
	puts_(pg, text);
	puts_(pg, "</script>\n");
}

static int put_page(struct page *pg, const struct options *o,
                    const struct dem *d, const struct spacing *sp,
                    const struct render_job *job, const int win[4],
                    const struct normals *nm, int src_w, int src_h,
                    const char *mode)
{
	const char *at = tune_page_html;
	put_until(pg, &at, "title");
	put_html(pg, strcmp(o->input, "-") == 0 ? "standard input" : o->input);
	put_until(pg, &at, "meta");
	puts_(pg, "<script type=\"application/json\" id=\"meta\">");
	put_meta(pg, o, d, sp, job, win, nm, src_w, src_h, mode);
	puts_(pg, "</script>\n");
	if (put_data(pg, nm) < 0)
		return -1;
	put_until(pg, &at, "shaders");
	put_shader(pg, "quad", tune_quad_glsl);
	put_shader(pg, "shade", tune_shade_glsl);
	put_shader(pg, "colour", tune_colour_glsl);
	put_until(pg, &at, "script");
	puts_(pg, "<script>\n");
	puts_(pg, tune_tune_js);
	puts_(pg, "</script>\n");
	put_until(pg, &at, "end");
	return 0;
}

int tune_write(const struct options *o, struct dem *d,
               const struct spacing *sp, const struct render_job *job,
               const int win[4], void (*temp)(const char *path))
{
	int rc = -1;
	bool texture = job->method->global;
	struct normals nm = { .w = win[2], .h = win[3],
	                      .b = texture ? 0 : job->shade.b };
	struct page pg = { NULL, 0 };
	char *tmp = NULL;
	if (nm.w > TUNE_MAX_SIDE || nm.h > TUNE_MAX_SIDE) {
		error_set("--tune: the %d x %d window is larger than the page's "
		          "limit of %d pixels a side; choose a smaller window, or "
		          "none (the page then averages the DEM down)", nm.w, nm.h,
		          TUNE_MAX_SIDE);
		return -1;
	}
	size_t n = (size_t)nm.w * (size_t)nm.h;
	/* The page is created before the long work, so that a folder that
	 * cannot take it fails at once. */
	if (!(tmp = output_temp_name(o->output))) {
		error_set("out of memory");
		return -1;
	}
	if (!(pg.f = fopen(tmp, "wbx"))) {
		error_set("%s: cannot create the page: %s", o->output,
		          strerror(errno));
		free(tmp);
		return -1;
	}
	temp(tmp);
	if (texture)
		nm.t = malloc(sizeof(float) * n);
	else
		nm.n = malloc(sizeof(int16_t) * 2 * (size_t)(nm.b + 1) * n);
	nm.z = malloc(sizeof(float) * n);
	if ((!nm.n && !nm.t) || !nm.z) {
		error_set("out of memory");
		goto cleanup;
	}
	/* Where the page's pixels come from. */
	const char *mode = o->has_srcwin || o->has_projwin ? "window"
	                 : averaged.done ? "average" : "whole";
	int src_w = averaged.done ? averaged.w : d->width;
	int src_h = averaged.done ? averaged.h : d->height;
	if (texture ? capture_texture(job, &nm) < 0
	            : capture_normals(o, d, job, &nm) < 0)
		goto cleanup;
	if (put_page(&pg, o, d, sp, job, win, &nm, src_w, src_h, mode) < 0)
		goto cleanup;
	if (pg.failed || fflush(pg.f) != 0) {
		error_set("%s: write error: %s", o->output,
		          strerror(pg.failed > 0 ? pg.failed : errno));
		goto cleanup;
	}
	FILE *f = pg.f;
	pg.f = NULL;
	if (fclose(f) != 0) {
		error_set("%s: write error: %s", o->output, strerror(errno));
		goto cleanup;
	}
	if (rename(tmp, o->output) != 0) {
		error_set("%s: cannot rename %s onto it: %s", o->output, tmp,
		          strerror(errno));
		goto cleanup;
	}
	rc = 0;
cleanup:
	if (pg.f)
		fclose(pg.f);
	if (rc < 0)
		unlink(tmp);
	temp(NULL);
	free(tmp);
	free(nm.n);
	free(nm.t);
	free(nm.z);
	return rc;
}
