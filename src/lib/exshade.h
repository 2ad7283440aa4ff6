/* exshade.h - the shading core of exshade, shared by the CLI and the tests.
 *
 * Ownership: whatever a *_open, *_new or *_read function returns belongs to
 * the caller and is released with the matching *_close or *_free; no core
 * function keeps a pointer to its arguments after it returns.
 *
 * Errors: core functions return 0 (or a non-NULL pointer) on success and -1
 * (or NULL) on failure.  The function that detects a failure records one
 * message with error_set(); its callers pass the failure up without adding
 * another, and the front end prints error_message().  The core never
 * prints and never exits.
 */
#ifndef EXSHADE_H
#define EXSHADE_H

#include <stddef.h>

#define XS_MAX_SCALES 16      /* largest b accepted by -n */

/* error.c */
void error_set(const char *fmt, ...) __attribute__((format(printf, 1, 2)));
const char *error_message(void);

#endif
