/* texture_bench - texture shading of a DEM file by the library alone, for
 * the benchmarks (tests/bench/texture): the exact global transform or
 * tiles within a memory limit, as texture_plan() chooses, the heights
 * read through GDAL a rectangle at a time and the tone written as raw
 * Byte rows (1 + round(254 c), 0 for nodata), so that the peak RSS is
 * the library's and GDAL's small cache, not an output driver's.
 *
 *   texture_bench [-d DETAIL] [-E ENHANCE] [-m|-M MIB] [-T TILE] DEM OUT.raw
 *   texture_bench -c A.raw B.raw      compare two outputs
 *
 * -m MIB: texture_plan()'s limit (as --mem-limit), 0 (the default) for
 * the global transform; -M MIB: the peak RSS the process may reach, the
 * library planned within it less what the process holds before the
 * render (its libraries) and GDAL's cache (16 MiB).  -T forces tiles of
 * TILE (halo 256).  Spacing: the CRS's metres, or for a raster in degrees the
 * geodesic spacing at its middle latitude on WGS 84.  Prints the plan,
 * the wall times of its passes and the peak RSS. */
#include <fcntl.h>
#include <geodesic.h>
#include <math.h>
#include <omp.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <unistd.h>

#include <cpl_conv.h>
#include <gdal.h>

#include "exshade.h"
#include "mem.h"
#include "texture.h"

struct source {
	GDALRasterBandH band;
	int has_nodata;
	double nodata;
};

static int read_rect(void *data, int x0, int y0, int w, int h, float *z,
                     size_t stride)
{
	const struct source *s = data;
	if (GDALRasterIO(s->band, GF_Read, x0, y0, w, h, z, w, h, GDT_Float32,
	                 0, (GSpacing)(stride * sizeof *z)) != CE_None) {
		error_set("cannot read %d x %d at %d, %d", w, h, x0, y0);
		return -1;
	}
	if (s->has_nodata)
		for (int i = 0; i < h; i++)
			for (int j = 0; j < w; j++)
				if (z[(size_t)i * stride + j] == (float)s->nodata)
					z[(size_t)i * stride + j] = NAN;
	return 0;
}

static double peak_mib(void)
{
	struct rusage u;
	getrusage(RUSAGE_SELF, &u);
	return u.ru_maxrss / 1024.0;
}

static void put_bytes(int fd, const float *c, int n, off_t at)
{
	unsigned char row[n > 0 ? n : 1];
	for (int j = 0; j < n; j++)
		row[j] = isnan(c[j]) ? 0 : (unsigned char)(1 + lroundf(254 * c[j]));
	if (pwrite(fd, row, (size_t)n, at) != (ssize_t)n)
		fprintf(stderr, "texture_bench: short write\n");
}

static int compare(const char *a, const char *b)
{
	FILE *fa = fopen(a, "rb"), *fb = fopen(b, "rb");
	if (!fa || !fb) {
		fprintf(stderr, "texture_bench: cannot open %s or %s\n", a, b);
		return 1;
	}
	unsigned char x[65536], y[65536];
	long n = 0, one = 0, beyond = 0, nodata = 0;
	int worst = 0;
	size_t k;
	while ((k = fread(x, 1, sizeof x, fa)) > 0) {
		if (fread(y, 1, k, fb) != k) {
			fprintf(stderr, "texture_bench: sizes differ\n");
			return 1;
		}
		for (size_t i = 0; i < k; i++) {
			if (!x[i] || !y[i]) {
				nodata += x[i] != y[i];
				continue;
			}
			int d = abs(x[i] - y[i]);
			n++;
			one += d == 1;
			beyond += d > 1;
			worst = d > worst ? d : worst;
		}
	}
	printf("compare: %ld pixels, %.4f %% differ by 1 level, %.4f %% by more, "
	       "max %d, nodata mismatches %ld\n", n, 100.0 * one / n,
	       100.0 * beyond / n, worst, nodata);
	fclose(fa);
	fclose(fb);
	return 0;
}

int main(int argc, char **argv)
{
	double alpha = 2.0 / 3, enhance = 2, mib = 0, peak = 0;
	int forced = 0, opt;
	while ((opt = getopt(argc, argv, "d:E:m:M:T:c")) != -1) {
		switch (opt) {
		case 'd': alpha = atof(optarg); break;
		case 'E': enhance = atof(optarg); break;
		case 'm': mib = atof(optarg); break;
		case 'M': peak = atof(optarg); break;
		case 'T': forced = atoi(optarg); break;
		case 'c':
			if (argc - optind != 2)
				return 2;
			return compare(argv[optind], argv[optind + 1]);
		default: return 2;
		}
	}
	if (argc - optind != 2) {
		fprintf(stderr, "usage: texture_bench [-d DETAIL] [-E ENHANCE] "
		        "[-m|-M MIB] [-T TILE] DEM OUT.raw | -c A B\n");
		return 2;
	}
	GDALAllRegister();
	CPLSetConfigOption("GDAL_CACHEMAX", "16");
	CPLSetConfigOption("GDAL_PAM_ENABLED", "NO");
	GDALDatasetH ds = GDALOpen(argv[optind], GA_ReadOnly);
	if (!ds) {
		fprintf(stderr, "texture_bench: cannot open %s\n", argv[optind]);
		return 1;
	}
	int w = GDALGetRasterXSize(ds), h = GDALGetRasterYSize(ds);
	struct source src = { GDALGetRasterBand(ds, 1), 0, 0 };
	src.nodata = GDALGetRasterNoDataValue(src.band, &src.has_nodata);
	double gt[6];
	GDALGetGeoTransform(ds, gt);
	const char *wkt = GDALGetProjectionRef(ds);
	struct texture_params p = { alpha, enhance, fabs(gt[1]), fabs(gt[5]),
	                            1, 0, 0, 1 };
	if (wkt && (strncmp(wkt, "GEOGCS", 6) == 0 ||
	            strncmp(wkt, "GEOGCRS", 7) == 0)) {
		struct geod_geodesic g;
		double lat = gt[3] + gt[5] * h / 2;
		geod_init(&g, 6378137, 1 / 298.257223563);
		geod_inverse(&g, lat, 0, lat, fabs(gt[1]), &p.dx, NULL, NULL);
		geod_inverse(&g, lat - fabs(gt[5]) / 2, 0, lat + fabs(gt[5]) / 2, 0,
		             &p.dy, NULL, NULL);
	}
	double t0 = omp_get_wtime();
	/* The range and the holes: one pass of strips. */
	int holes = 0, rows = 64;
	float *strip = malloc((size_t)rows * w * sizeof *strip);
	p.zmin = INFINITY;
	p.zmax = -INFINITY;
	for (int y = 0; y < h; y += rows) {
		int n = h - y < rows ? h - y : rows;
		if (read_rect(&src, 0, y, w, n, strip, (size_t)w) < 0)
			return 1;
		for (size_t i = 0; i < (size_t)n * w; i++) {
			if (isnan(strip[i]))
				holes = 1;
			else {
				p.zmin = strip[i] < p.zmin ? strip[i] : p.zmin;
				p.zmax = strip[i] > p.zmax ? strip[i] : p.zmax;
			}
		}
	}
	free(strip);
	double t1 = omp_get_wtime();
	int fd = open(argv[optind + 1], O_WRONLY | O_CREAT | O_TRUNC, 0644);
	if (fd < 0 || ftruncate(fd, (off_t)w * h) < 0) {
		fprintf(stderr, "texture_bench: cannot write %s\n", argv[optind + 1]);
		return 1;
	}
	int threads = omp_get_max_threads();
	struct texture_tiling t;
	double limit = peak > 0 ? (peak - peak_mib() - 16) * 1048576
	                        : mib * 1048576;
	if (peak > 0 && limit <= 0) {
		fprintf(stderr, "texture_bench: %.0f MiB leaves nothing for the "
		        "render\n", peak);
		return 1;
	}
	int mode = forced ? (texture_tiling_init(&t, w, h, forced, 256, holes),
	                     1)
	                  : texture_plan(w, h, holes, threads, limit, 0, 0, &t);
	if (mode < 0) {
		fprintf(stderr, "texture_bench: %s\n", error_message());
		return 1;
	}
	double t2, t3;
	if (mode == 0) {
		float *z = mem_alloc((size_t)w * h * sizeof *z);
		if (!z || read_rect(&src, 0, 0, w, h, z, (size_t)w) < 0)
			return 1;
		t2 = omp_get_wtime();
		if (texture_render(z, w, h, (size_t)w, &p) < 0) {
			fprintf(stderr, "texture_bench: %s\n", error_message());
			return 1;
		}
		t3 = omp_get_wtime();
		for (int i = 0; i < h; i++)
			put_bytes(fd, z + (size_t)i * w, w, (off_t)i * w);
		mem_release(z);
		printf("global %d x %d, %d threads\n", w, h, threads);
	} else {
		struct texture_low *lo = texture_low_new(&t, &p, read_rect, &src);
		if (!lo) {
			fprintf(stderr, "texture_bench: %s\n", error_message());
			return 1;
		}
		t2 = omp_get_wtime();
		int tl[4], rd[4];
		texture_tile_rects(&t, 0, 0, tl, rd);
		size_t side = (size_t)(t.tile + 2 * (t.halo + t.margin) + 32);
		float *z = malloc(side * side * sizeof *z);
		float *out = malloc((size_t)t.tile * t.tile * sizeof *out);
		for (int ty = 0; ty < t.ty; ty++)
			for (int tx = 0; tx < t.tx; tx++) {
				texture_tile_rects(&t, tx, ty, tl, rd);
				if (read_rect(&src, rd[0], rd[1], rd[2], rd[3], z,
				              (size_t)rd[2]) < 0 ||
				    texture_tile(lo, tx, ty, z, (size_t)rd[2], out,
				                 (size_t)t.tile) < 0) {
					fprintf(stderr, "texture_bench: %s\n", error_message());
					return 1;
				}
				for (int i = 0; i < tl[3]; i++)
					put_bytes(fd, out + (size_t)i * t.tile, tl[2],
					          (off_t)(tl[1] + i) * w + tl[0]);
			}
		t3 = omp_get_wtime();
		free(z);
		free(out);
		texture_low_free(lo);
		printf("tiles %d x %d of %d (halo %d, low %d x %d on %d x %d), "
		       "%d x %d, %d threads, estimate %.1f MiB of %.1f\n", t.tx,
		       t.ty, t.tile, t.halo, t.kc, t.kr, t.nc, t.nr, w, h, threads,
		       texture_tiling_bytes(&t, threads) / 1048576.0,
		       limit / 1048576);
	}
	close(fd);
	GDALClose(ds);
	printf("scan %.2f s, %s %.2f s, %s %.2f s, total %.2f s; peak RSS "
	       "%.1f MiB\n", t1 - t0, mode ? "low pass" : "read", t2 - t1,
	       mode ? "tiles" : "transform", t3 - t2, omp_get_wtime() - t0,
	       peak_mib());
	return 0;
}
