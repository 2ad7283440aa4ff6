/* explain.h - the plan printed by --explain (CLI side). */
#ifndef EXPLAIN_H
#define EXPLAIN_H

#include "compose.h"
#include "dem.h"
#include "opt.h"
#include "render.h"
#include "spacing.h"

void explain_print(const struct options *o, const struct dem *d,
                   const struct spacing *sp, const struct render_job *job,
                   bool scales_from_size, const struct compose *k,
                   const struct output_band *bands, int nbands);

#endif
