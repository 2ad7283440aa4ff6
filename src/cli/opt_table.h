/* opt_table.h - the option table: one entry an option, with what its
 * value does.  --help, the parser (opt.c) and the man page's order follow
 * it; adding an option is adding an entry (and, for a value of a new
 * kind, a taker in opt_table.c). */
#ifndef OPT_TABLE_H
#define OPT_TABLE_H

#include <stddef.h>

#include "opt.h"

struct opt_entry;

/* Takes the value ARG (NULL for a flag) of entry E, named LABEL in
 * messages, into O: 0, -1 with error_set(), or 1 when it has printed what
 * was asked (--help, --version) and the program is to exit with success. */
typedef int (*opt_take)(const struct opt_entry *e, const char *label,
                        const char *arg, struct options *o);

/* Where in struct options a value goes, and a flag "given" that is set
 * with it (OPT_HAS: offset + 1, so that 0 is none). */
#define OPT_AT(member) offsetof(struct options, member)
#define OPT_HAS(member) (offsetof(struct options, member) + 1)

struct opt_entry {
	const char *group;        /* non-NULL starts a group in --help */
	const char *names;        /* as shown in --help */
	const char *arg;          /* metavariable, NULL for a flag */
	const char *help;
	const char *longs[2];     /* getopt_long_only names */
	int letter;               /* the short option, or 0 */
	opt_take take;
	size_t at;                /* OPT_AT() of the value, for generic takers */
	double lo, hi;            /* the value's range, for numbers */
	size_t has;               /* OPT_HAS() of the flag "given", or 0 */
	const char *method;       /* the method a gdaldem flag names */
	const char *label;        /* name in messages (default: NAMES's first) */
};

extern const struct opt_entry opt_table[];
extern const size_t opt_table_size;

/* --help, to stdout. */
void opt_print_help(void);

#endif
