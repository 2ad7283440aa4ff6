/* smooth.c - the table of smoothing methods and field storage. */
#include <stdlib.h>
#include <string.h>

#include "exshade.h"
#include "mem.h"
#include "smooth.h"

const struct smooth_method *const smooth_methods[] = {
	&smooth_pyramid, &smooth_exact, NULL,
};

const struct smooth_method *smooth_find(const char *name)
{
	for (int i = 0; smooth_methods[i]; i++)
		if (strcmp(smooth_methods[i]->name, name) == 0)
			return smooth_methods[i];
	return NULL;
}

int field_alloc(struct field *f, size_t n, int with_weight)
{
	f->p = mem_alloc(n * sizeof(float));
	f->q = f->p ? mem_alloc(n * sizeof(float)) : NULL;
	f->w = with_weight && f->q ? mem_alloc(n * sizeof(float)) : NULL;
	if (!f->p || !f->q || (with_weight && !f->w)) {
		field_free(f);
		error_set("out of memory (%zu cells)", n);
		return -1;
	}
	return 0;
}

void field_free(struct field *f)
{
	mem_release(f->p);
	mem_release(f->q);
	mem_release(f->w);
	f->p = f->q = f->w = NULL;
}
