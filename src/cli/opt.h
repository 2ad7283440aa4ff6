/* opt.h - the command line (CLI side). */
#ifndef OPT_H
#define OPT_H

#include <stdbool.h>
#include <gdal.h>

/* A --layer METHOD:MODE:OPACITY[:LO:HI] (method.md 11). */
struct opt_layer {
	const char *method;
	int mode;                   /* enum blend_mode */
	double opacity;
	bool has_range;
	double lo, hi;
};

#define OPT_MAX_LAYERS 16

struct options {
	const char *input, *output;
	const char *method;
	const char *smooth;
	double azimuth, altitude, zfactor;
	double scale;               /* 0: from the CRS */
	double xscale, yscale;      /* -xscale, -yscale; 0: not given */
	bool zt;                    /* -alg ZevenbergenThorne */
	bool has_alg, has_azimuth, has_altitude;
	bool has_method;            /* -m given */
	const char *variant;        /* the method a gdaldem flag names */
	const char *variant_flag;   /* that flag, for messages */
	double exaggeration;        /* a */
	bool has_exaggeration;
	int scales;                 /* b; 0: from the raster size */
	double sigma, power, contrast;
	double sigma_unit;          /* --sigma's metres per unit; 0: pixels */
	const char *sigma_suffix;   /* as given: "", "m", "km" or "ft" */
	int band;
	/* the analytic methods and the stack (method.md 10-12) */
	double radius;              /* --radius: pixels, or with RADIUS_UNIT */
	double radius_unit;         /* metres per unit; 0: pixels */
	const char *radius_suffix;  /* as given: "", "m", "km" or "ft" */
	bool has_radius;
	int directions, noise;
	bool has_directions, has_noise;
	double stretch[2];          /* --stretch LO,HI */
	bool has_stretch;
	struct opt_layer layer[OPT_MAX_LAYERS];   /* --layer, bottom to top */
	int nlayers;
	const char *preset;         /* --preset: "vat", or NULL */
	double aerial;              /* --aerial S; 0: off */
	/* colour */
	double azimuth2;            /* the second light (2D colour maps) */
	bool has_azimuth2;
	const char *colormap, *colormap2d, *tint;  /* NAME or FILE */
	double gamma;
	bool has_gamma;
	int blend;                  /* enum compose_blend */
	bool has_blend;
	bool alpha, layers;
	double principal;           /* --principal S; 0: off */
	/* -m texture */
	double detail, enhance;     /* alpha and E */
	bool has_detail, has_enhance;
	/* attention */
	bool has_focus;
	double focus[2];            /* map coordinates of the input CRS */
	double focus_radius;        /* ground units; 0: default */
	bool has_type;              /* -ot given */
	const char *format;
	bool has_format;            /* -of given (else from OUTPUT's name) */
	char **create_options;      /* CSL list, owned */
	GDALDataType type;
	bool quiet, explain;
	bool tune, has_tune_size;   /* --tune: OUTPUT is the tuning page */
	int tune_size;              /* its longer side without a window */
	double mem_limit;           /* bytes */
	int threads;                /* 0: one per core */
	bool has_srcwin, has_projwin;
	int srcwin[4];              /* x y w h */
	double projwin[4];          /* ulx uly lrx lry */
	bool has_outsize, has_tr;
	int outsize[2];             /* W H, one may be 0 */
	double tr[2];               /* XRES YRES, CRS units */
	/* web tile pyramids (method.md 13) */
	bool tiles;                 /* --tiles: OUTPUT is a pyramid */
	bool has_zoom;
	int zoom[2];                /* --zoom MIN-MAX */
	int tile_size;              /* --tile-size: 256 or 512 */
	bool has_tile_size;
	const char *tile_format;    /* --tile-format: "png" or "webp" */
	bool has_tile_format;
	double zoom_exaggeration;   /* E: the z factor's gain per zoom */
	bool has_zoom_exaggeration;
	const char *tile_name;      /* --tile-name; NULL: INPUT's name */
	bool list_blocks;           /* --list-blocks: print the jobs */
	bool has_block;
	long long block[5];         /* --block Z X0 Y0 X1 Y1 */
	const char *merge;          /* --merge OUT: the operands are parts */
	char **parts;               /* --merge's parts (in argv) */
	int nparts;
	char **joined;              /* argv with window values joined (owned) */
	char **joined_values;       /* the joined strings in it (owned) */
};

enum opt_result { OPT_RUN, OPT_EXIT_OK, OPT_EXIT_USAGE };

/* Parse ARGV into O.  Prints --help/--version to stdout and usage errors
 * (through msg) itself; the result says what main() does next. */
enum opt_result opt_parse(int argc, char **argv, struct options *o);
void opt_free(struct options *o);

/* Numbers whose range is open at one end use the nearest double. */
#define OPT_BIG 1e300

/* Strict number parsing (opt_value.c): the whole text, finite, within
 * [LO, HI] (OPT_POSITIVE: (0, HI]).  Returns 0, or -1 with error_set()
 * naming OPTION. */
int opt_number(const char *option, const char *text, double lo, double hi,
               double *out);
int opt_positive(const char *option, const char *text, double hi,
                 double *out);
int opt_integer(const char *option, const char *text, long lo, long hi,
                int *out);
/* WANT numbers "A,B,..." (as the parser joins a multi-value option's
 * values) into V. */
int opt_numbers(const char *option, const char *text, int want, double *v);
/* A size in bytes: a number with an optional K, M, G or T (powers of
 * 1024) and an optional B ("512M", "2GiB", "1048576"). */
int opt_size(const char *option, const char *text, double lo, double *out);
/* GDAL's block cache out of --mem-limit MEM_LIMIT (bytes): while
 * rendering a 32nd (it holds input blocks on their way to the tiles and
 * output blocks on their way to the file, and a larger one is mostly
 * full of blocks never read again), and for a conversion after the
 * render (the COG, PNG ... drivers' CreateCopy), when the tiles' buffers
 * are gone, an eighth, the share that the tiles leave to it. */
double opt_render_cache(double mem_limit);
double opt_copy_cache(double mem_limit);

#endif
