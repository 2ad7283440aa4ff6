/* tileblocks.c - a zoom's tiles cut into blocks on the global grid. */
#include "tileblocks.h"

int tileblocks_side(int tile_size)
{
	int s = TILEBLOCKS_PIXELS / (tile_size > 0 ? tile_size : 256);
	return s > 0 ? s : 1;
}

/* The global block index of tile I: floor(I / SIDE) (I >= 0). */
static int64_t block_of(int64_t i, int side)
{
	return i / side;
}

int64_t tileblocks_count(const struct webmerc_range *r, int side)
{
	int64_t nx = block_of(r->x1, side) - block_of(r->x0, side) + 1;
	int64_t ny = block_of(r->y1, side) - block_of(r->y0, side) + 1;
	return nx * ny;
}

void tileblocks_get(const struct webmerc_range *r, int side, int64_t k,
                    struct webmerc_range *b)
{
	int64_t bx0 = block_of(r->x0, side), by0 = block_of(r->y0, side);
	int64_t nx = block_of(r->x1, side) - bx0 + 1;
	int64_t bx = bx0 + k % nx, by = by0 + k / nx;
	struct webmerc_range whole = { r->z, bx * side, by * side,
	                               bx * side + side - 1, by * side + side - 1 };
	tileblocks_clip(r, &whole, b);
}

static int64_t max64(int64_t a, int64_t b)
{
	return a > b ? a : b;
}

static int64_t min64(int64_t a, int64_t b)
{
	return a < b ? a : b;
}

bool tileblocks_clip(const struct webmerc_range *r,
                     const struct webmerc_range *b, struct webmerc_range *out)
{
	struct webmerc_range c = { r->z, max64(r->x0, b->x0), max64(r->y0, b->y0),
	                           min64(r->x1, b->x1), min64(r->y1, b->y1) };
	if (r->z != b->z || c.x0 > c.x1 || c.y0 > c.y1)
		return false;
	*out = c;
	return true;
}
