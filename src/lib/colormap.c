/* colormap.c - 1D colour maps: built-ins and gdaldem colour files (see
 * colormap.h for the format and the rules).  No GDAL here: the parser
 * reads the file itself, so it can be fuzzed on its own. */
#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "colormap.h"
#include "exshade.h"

enum kind { KIND_GRAY, KIND_GAMMA, KIND_GOOCH, KIND_TABLE };

struct entry {
	double v;
	size_t order;            /* line order, for a stable sort */
	unsigned char c[4];      /* R, G, B, A, 0..255 */
};

struct colormap {
	enum kind kind;
	double inv_gamma;        /* KIND_GAMMA */
	size_t n;                /* KIND_TABLE: entries, sorted by v */
	struct entry *e;
	float nodata[4];
};

static const double gooch_cool[3] = { 0.16, 0.16, 0.56 };
static const double gooch_warm[3] = { 0.88, 0.88, 0.48 };

/* ---- built-ins ---- */

struct colormap *colormap_builtin(const char *name, double gamma)
{
	static const struct {
		const char *name;
		enum kind kind;
	} builtins[] = {
		{ "gray", KIND_GRAY }, { "gamma", KIND_GAMMA },
		{ "gooch", KIND_GOOCH },
	};
	for (size_t i = 0; name && i < sizeof builtins / sizeof *builtins; i++) {
		if (strcmp(name, builtins[i].name) != 0)
			continue;
		if (builtins[i].kind == KIND_GAMMA &&
		    !(isfinite(gamma) && gamma > 0)) {
			error_set("colour map gamma: the gamma must be a positive "
			          "number, not %g", gamma);
			return NULL;
		}
		struct colormap *m = calloc(1, sizeof *m);
		if (!m) {
			error_set("out of memory");
			return NULL;
		}
		m->kind = builtins[i].kind;
		m->inv_gamma = m->kind == KIND_GAMMA ? 1.0 / gamma : 1.0;
		return m;
	}
	error_set("unknown colour map '%s' (built-ins: gray, gamma, gooch; "
	          "or a gdaldem colour file)", name ? name : "(null)");
	return NULL;
}

bool colormap_is_gray(const struct colormap *m)
{
	return m->kind == KIND_GRAY || m->kind == KIND_GAMMA;
}

void colormap_nodata(const struct colormap *m, float rgba[4])
{
	memcpy(rgba, m->nodata, sizeof m->nodata);
}

void colormap_free(struct colormap *m)
{
	if (!m)
		return;
	free(m->e);
	free(m);
}

/* ---- lookup ---- */

static float unit_float(double x)
{
	return (float)(x > 0 ? (x < 1 ? x : 1) : 0);
}

static void table_lookup(const struct colormap *m, double v, float rgba[4])
{
	/* i = the first entry with e[i].v >= v (as gdaldem's search). */
	size_t lo = 0, hi = m->n;
	while (lo < hi) {
		size_t mid = lo + (hi - lo) / 2;
		if (m->e[mid].v < v)
			lo = mid + 1;
		else
			hi = mid;
	}
	const struct entry *a, *b;
	if (lo == m->n || lo == 0 || m->e[lo].v == v) {
		a = &m->e[lo == m->n ? lo - 1 : lo];
		for (int k = 0; k < 4; k++)
			rgba[k] = (float)(a->c[k] / 255.0);
		return;
	}
	a = &m->e[lo - 1];        /* a->v < v < b->v */
	b = &m->e[lo];
	double d = b->v - a->v, t;
	if (isfinite(d))
		t = (v - a->v) / d;
	else                      /* the halves cannot overflow */
		t = (v * 0.5 - a->v * 0.5) / (b->v * 0.5 - a->v * 0.5);
	if (!(t >= 0))
		t = 0;
	else if (t > 1)
		t = 1;
	for (int k = 0; k < 4; k++)
		rgba[k] = unit_float((a->c[k] + t * (b->c[k] - a->c[k])) / 255.0);
}

void colormap_lookup(const struct colormap *m, double v, float rgba[4])
{
	if (isnan(v)) {
		colormap_nodata(m, rgba);
		return;
	}
	if (m->kind == KIND_TABLE) {
		table_lookup(m, v, rgba);
		return;
	}
	double x = v > 0 ? (v < 1 ? v : 1) : 0;
	switch (m->kind) {
	case KIND_GAMMA:
		x = pow(x, m->inv_gamma);
		/* fall through */
	case KIND_GRAY:
		rgba[0] = rgba[1] = rgba[2] = unit_float(x);
		break;
	default:
		for (int k = 0; k < 3; k++)
			rgba[k] = unit_float((1 - x) * gooch_cool[k] +
			                     x * gooch_warm[k]);
		break;
	}
	rgba[3] = 1;
}

/* ---- the file format ---- */

/* gdaldem's colour names and values: int(255 x its fractions). */
static const struct {
	const char *name;
	unsigned char c[3];
} named_colours[] = {
	{ "white", { 255, 255, 255 } }, { "black", { 0, 0, 0 } },
	{ "red", { 255, 0, 0 } },       { "green", { 0, 255, 0 } },
	{ "blue", { 0, 0, 255 } },      { "yellow", { 255, 255, 0 } },
	{ "magenta", { 255, 0, 255 } }, { "cyan", { 0, 255, 255 } },
	{ "aqua", { 0, 191, 191 } },    { "grey", { 191, 191, 191 } },
	{ "gray", { 191, 191, 191 } },  { "orange", { 255, 127, 0 } },
	{ "brown", { 191, 127, 63 } },  { "purple", { 127, 0, 255 } },
	{ "violet", { 127, 0, 255 } },  { "indigo", { 0, 127, 255 } },
};
#define N_NAMED (sizeof named_colours / sizeof *named_colours)

struct tok {
	const char *p;
	size_t n;
};

#define MAX_TOKS 6   /* one more than a line may have, to say "extra" */

/* Iterate over the lines of [*P, END): on return [*S, *E) is the next
 * line without its terminator (LF, CRLF or CR). */
static bool next_line(const char **p, const char *end, const char **s,
                      const char **e)
{
	if (*p >= end)
		return false;
	const char *q = *p;
	while (q < end && *q != '\n' && *q != '\r')
		q++;
	*s = *p;
	*e = q;
	if (q < end && *q == '\r')
		q++;
	if (q < end && *q == '\n' && (q == *e || q[-1] == '\r'))
		q++;
	*p = q;
	return true;
}

static bool is_sep(char c)
{
	return c == ' ' || c == '\t' || c == ',' || c == ':';
}

/* Split [S, E) at runs of separators: the first MAX_TOKS fields go to T;
 * returns how many there are in all. */
static int tokenize(const char *s, const char *e, struct tok t[MAX_TOKS])
{
	int n = 0;
	while (s < e) {
		while (s < e && is_sep(*s))
			s++;
		if (s == e)
			break;
		const char *b = s;
		while (s < e && !is_sep(*s))
			s++;
		if (n < MAX_TOKS) {
			t[n].p = b;
			t[n].n = (size_t)(s - b);
		}
		if (n < 1000000)
			n++;
	}
	return n;
}

/* Skip a UTF-8 byte order mark. */
static const char *skip_bom(const char *text, size_t len)
{
	if (len >= 3 && (unsigned char)text[0] == 0xEF &&
	    (unsigned char)text[1] == 0xBB && (unsigned char)text[2] == 0xBF)
		return text + 3;
	return text;
}

/* A field made printable and short enough for a message. */
struct shown {
	char s[48];
};

static struct shown show(struct tok t)
{
	struct shown r;
	size_t n = t.n < 32 ? t.n : 32, i;
	for (i = 0; i < n; i++) {
		unsigned char c = (unsigned char)t.p[i];
		r.s[i] = (c >= 0x20 && c < 0x7f) ? (char)c : '?';
	}
	if (n < t.n)
		memcpy(r.s + i, "...", 3), i += 3;
	r.s[i] = '\0';
	return r;
}

static bool tok_is(struct tok t, const char *word)
{
	size_t n = strlen(word);
	if (t.n != n)
		return false;
	for (size_t i = 0; i < n; i++)
		if (tolower((unsigned char)t.p[i]) != word[i])
			return false;
	return true;
}

/* A decimal number: [+-] (D+ [. D*] | . D+) [(e|E) [+-] D+].  0 on
 * success, -1 when it is not one, -2 when it overflows. */
static int parse_decimal(const char *p, size_t n, double *out)
{
	char buf[128];
	size_t i = 0, digits = 0;
	if (n == 0 || n >= sizeof buf)
		return -1;
	if (p[i] == '+' || p[i] == '-')
		i++;
	while (i < n && isdigit((unsigned char)p[i]))
		i++, digits++;
	if (i < n && p[i] == '.') {
		i++;
		while (i < n && isdigit((unsigned char)p[i]))
			i++, digits++;
	}
	if (digits == 0)
		return -1;
	if (i < n && (p[i] == 'e' || p[i] == 'E')) {
		i++;
		if (i < n && (p[i] == '+' || p[i] == '-'))
			i++;
		size_t e0 = i;
		while (i < n && isdigit((unsigned char)p[i]))
			i++;
		if (i == e0)
			return -1;
	}
	if (i != n)
		return -1;
	memcpy(buf, p, n);
	buf[n] = '\0';
	char *end;
	errno = 0;
	double v = strtod(buf, &end);
	if (end != buf + n)       /* a locale with another decimal point */
		return -1;
	if (!isfinite(v))
		return -2;
	*out = v;
	return 0;
}

/* A colour component: decimal digits only, 0..255. */
static bool parse_component(struct tok t, unsigned char *out)
{
	unsigned v = 0;
	if (t.n == 0)
		return false;
	for (size_t i = 0; i < t.n; i++) {
		if (!isdigit((unsigned char)t.p[i]))
			return false;
		v = v * 10 + (unsigned)(t.p[i] - '0');
		if (v > 255)
			return false;
	}
	*out = (unsigned char)v;
	return true;
}

static bool is_comment(const struct tok *t, int ntok)
{
	return ntok >= 1 && (t[0].p[0] == '#' || t[0].p[0] == '/');
}

static bool is_percent(struct tok t)
{
	return t.n > 1 && t.p[t.n - 1] == '%';
}

bool colormap_has_percent(const char *text, size_t len)
{
	if (!text)
		return false;
	const char *p = skip_bom(text, len), *end = text + len, *s, *e;
	struct tok t[MAX_TOKS];
	while (next_line(&p, end, &s, &e)) {
		int n = tokenize(s, e, t);
		if (n >= 1 && !is_comment(t, n) && is_percent(t[0]))
			return true;
	}
	return false;
}

struct parse {
	const char *name;
	int line;
	bool have_range;
	double range_min, range_max;
};

#define FORMS "VALUE R G B [A] or VALUE NAME [A]"

/* The colour in fields T[1..N-1] into C; -1 with a message if bad. */
static int parse_colour(const struct parse *ps, const struct tok *t, int n,
                        unsigned char c[4])
{
	int alpha_at;
	if (isalpha((unsigned char)t[1].p[0])) {
		size_t k;
		for (k = 0; k < N_NAMED; k++)
			if (tok_is(t[1], named_colours[k].name))
				break;
		if (k == N_NAMED) {
			error_set("%s:%d: unknown colour name '%s' (known: white, "
			          "black, red, green, blue, yellow, magenta, cyan, "
			          "aqua, grey, gray, orange, brown, purple, violet, "
			          "indigo)", ps->name, ps->line, show(t[1]).s);
			return -1;
		}
		if (n > 3) {
			error_set("%s:%d: %d fields; a colour name takes at most an "
			          "alpha after it (" FORMS ")", ps->name, ps->line, n);
			return -1;
		}
		memcpy(c, named_colours[k].c, 3);
		alpha_at = 2;
	} else {
		if (n < 4) {
			error_set("%s:%d: %d field%s; expected " FORMS, ps->name,
			          ps->line, n, n == 1 ? "" : "s");
			return -1;
		}
		if (n > 5) {
			error_set("%s:%d: %d fields, too many; expected " FORMS,
			          ps->name, ps->line, n);
			return -1;
		}
		for (int k = 0; k < 3; k++)
			if (!parse_component(t[1 + k], &c[k])) {
				error_set("%s:%d: colour component '%s' is not an "
				          "integer from 0 to 255", ps->name, ps->line,
				          show(t[1 + k]).s);
				return -1;
			}
		alpha_at = 4;
	}
	c[3] = 255;
	if (n > alpha_at && !parse_component(t[alpha_at], &c[3])) {
		error_set("%s:%d: alpha '%s' is not an integer from 0 to 255",
		          ps->name, ps->line, show(t[alpha_at]).s);
		return -1;
	}
	return 0;
}

/* The value in field T into *V; -1 with a message if bad. */
static int parse_value(const struct parse *ps, struct tok t, double *v)
{
	bool pct = is_percent(t);
	int r = parse_decimal(t.p, pct ? t.n - 1 : t.n, v);
	if (r == -2) {
		error_set("%s:%d: '%s' is not a finite number", ps->name, ps->line,
		          show(t).s);
		return -1;
	}
	if (r < 0) {
		error_set("%s:%d: '%s' is not a number, a percentage or nv",
		          ps->name, ps->line, show(t).s);
		return -1;
	}
	if (!pct)
		return 0;
	if (!ps->have_range) {
		error_set("%s:%d: '%s': percentages need a range of values, and "
		          "there is none here", ps->name, ps->line, show(t).s);
		return -1;
	}
	if (*v < 0 || *v > 100) {
		error_set("%s:%d: percentage '%s' is not from 0%% to 100%%",
		          ps->name, ps->line, show(t).s);
		return -1;
	}
	double f = *v / 100;
	double x = ps->range_min + f * (ps->range_max - ps->range_min);
	if (!isfinite(x))         /* max - min overflowed? */
		x = (1 - f) * ps->range_min + f * ps->range_max;
	if (!isfinite(x)) {
		error_set("%s:%d: '%s' of the range %g to %g is not a finite "
		          "number", ps->name, ps->line, show(t).s, ps->range_min,
		          ps->range_max);
		return -1;
	}
	*v = x;
	return 0;
}

static int entry_cmp(const void *pa, const void *pb)
{
	const struct entry *a = pa, *b = pb;
	if (a->v != b->v)
		return a->v < b->v ? -1 : 1;
	return a->order < b->order ? -1 : a->order > b->order;
}

struct colormap *colormap_parse(const char *text, size_t len,
                                const char *name, bool have_range,
                                double range_min, double range_max)
{
	struct parse ps = { name ? name : "(colour map)", 0, have_range,
	                    range_min, range_max };
	if (len > COLORMAP_MAX_BYTES) {
		error_set("%s: %zu bytes, more than a colour file may have (%d)",
		          ps.name, len, COLORMAP_MAX_BYTES);
		return NULL;
	}
	if (!text)
		len = 0, text = "";
	struct colormap *m = calloc(1, sizeof *m);
	if (!m) {
		error_set("out of memory");
		return NULL;
	}
	m->kind = KIND_TABLE;
	bool have_nv = false;
	size_t cap = 0;
	const char *p = skip_bom(text, len), *end = text + len, *s, *e;
	struct tok t[MAX_TOKS];
	while (next_line(&p, end, &s, &e)) {
		ps.line++;
		if (memchr(s, '\0', (size_t)(e - s))) {
			error_set("%s:%d: NUL byte: not a text file", ps.name, ps.line);
			goto fail;
		}
		int n = tokenize(s, e, t);
		if (n == 0 || is_comment(t, n))
			continue;
		if (n == 1) {
			error_set("%s:%d: '%s' alone; expected " FORMS, ps.name,
			          ps.line, show(t[0]).s);
			goto fail;
		}
		unsigned char c[4];
		if (tok_is(t[0], "nv")) {
			if (parse_colour(&ps, t, n, c) < 0)
				goto fail;
			if (!have_nv)   /* the first nv counts, as in gdaldem */
				for (int k = 0; k < 4; k++)
					m->nodata[k] = (float)(c[k] / 255.0);
			have_nv = true;
			continue;
		}
		double v;
		if (parse_value(&ps, t[0], &v) < 0 ||
		    parse_colour(&ps, t, n, c) < 0)
			goto fail;
		if (m->n == cap) {
			size_t ncap = cap ? 2 * cap : 16;
			struct entry *ne = realloc(m->e, ncap * sizeof *ne);
			if (!ne) {
				error_set("out of memory");
				goto fail;
			}
			m->e = ne;
			cap = ncap;
		}
		m->e[m->n].v = v;
		m->e[m->n].order = m->n;
		memcpy(m->e[m->n].c, c, 4);
		m->n++;
	}
	if (m->n == 0) {
		error_set("%s: no colour entries (expected lines " FORMS ")%s",
		          ps.name, have_nv ? "; nv alone is not a map" : "");
		goto fail;
	}
	qsort(m->e, m->n, sizeof *m->e, entry_cmp);
	return m;
fail:
	colormap_free(m);
	return NULL;
}

struct colormap *colormap_read(const char *path, bool have_range,
                               double range_min, double range_max)
{
	FILE *f = fopen(path, "rb");
	if (!f) {
		error_set("%s: cannot open: %s", path, strerror(errno));
		return NULL;
	}
	char *buf = malloc(COLORMAP_MAX_BYTES + 1);
	if (!buf) {
		fclose(f);
		error_set("out of memory");
		return NULL;
	}
	size_t len = fread(buf, 1, COLORMAP_MAX_BYTES + 1, f);
	int err = ferror(f) ? errno : 0;
	fclose(f);
	struct colormap *m = NULL;
	if (err)
		error_set("%s: cannot read: %s", path, strerror(err));
	else if (len > COLORMAP_MAX_BYTES)
		error_set("%s: larger than %d bytes: not a colour file", path,
		          COLORMAP_MAX_BYTES);
	else
		m = colormap_parse(buf, len, path, have_range, range_min,
		                   range_max);
	free(buf);
	return m;
}
