/* error.c - the core's one error record (see exshade.h). */
#include <stdarg.h>
#include <stdio.h>

#include "exshade.h"

static _Thread_local char error_text[1024] = "unknown error";

void error_set(const char *fmt, ...)
{
	va_list ap;
	va_start(ap, fmt);
	vsnprintf(error_text, sizeof error_text, fmt, ap);
	va_end(ap);
}

const char *error_message(void)
{
	return error_text;
}
