/* tiles.h - cutting a window of a raster into tiles with a halo. */
#ifndef TILES_H
#define TILES_H

struct tiles {
	int halo;              /* context pixels each side of a tile */
	int tw, th;            /* core size of a tile (the last ones smaller) */
	int nx, ny;            /* tiles across and down */
	int rw, rh;            /* region size: core + halo, within the raster */
	double bytes_per_px;   /* working memory per region pixel */
	double peak;           /* expected working memory, bytes */
};

/* Tiles for a WW x WH window of a RW x RH raster, each region costing
 * BYTES_PER_PX per pixel plus BAND_BYTES_PER_PX per pixel of a row band
 * of the window, within MEM bytes (0: no limit), with HALO context.  The
 * cut chosen is the cheapest by a cost model (tiles.c) with SEC_PER_PX
 * seconds of work per region pixel; cores are multiples of ALIGN_W x
 * ALIGN_H (the output's blocks; 0 or 1: any) where such a cut fits. */
void tiles_plan(int raster_w, int raster_h, int ww, int wh, int halo,
                double bytes_per_px, double band_bytes_per_px, double mem,
                double sec_per_px, int align_w, int align_h, struct tiles *t);

/* Start of the region of the tile whose core starts at C (length N) on an
 * axis of length NR: halo before it, shifted to stay inside the raster so
 * that every region has the same size R. */
int tiles_region_start(int c, int r, int halo, int nr);

#endif
