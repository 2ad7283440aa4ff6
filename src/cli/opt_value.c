/* opt_value.c - the strict parsing of option values: numbers, whole
 * numbers, sizes and lists of numbers, each the whole text or an error
 * naming the option. */
#include <errno.h>
#include <float.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "exshade.h"
#include "opt.h"

/* The largest size --mem-limit takes. */
#define MAX_SIZE (1024.0 * 1024 * 1024 * 1024 * 1024)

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
int opt_numbers(const char *option, const char *text, int want,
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
		if (opt_number(option, t, -OPT_BIG, OPT_BIG, &v[n]) < 0)
			return -1;
		t = comma ? comma + 1 : NULL;
	}
	if (n != want) {
		error_set("%s: needs %d values", option, want);
		return -1;
	}
	return 0;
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
int opt_positive(const char *option, const char *text, double hi,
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
