/* tileimage.c - web map tiles as PNG or WebP bytes through GDAL. */
#include <stdatomic.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <cpl_conv.h>
#include <cpl_error.h>
#include <cpl_string.h>
#include <cpl_vsi.h>
#include <gdal.h>

#include "exshade.h"
#include "tileimage.h"

static const char *gdal_reason(const char *fallback)
{
	const char *m = CPLGetLastErrorMsg();
	return (m && *m) ? m : fallback;
}

int tileimage_format_parse(const char *name, enum tileimage_format *f)
{
	if (strcmp(name, "png") == 0)
		*f = TILEIMAGE_PNG;
	else if (strcmp(name, "webp") == 0)
		*f = TILEIMAGE_WEBP;
	else {
		error_set("tile format '%s': png or webp", name);
		return -1;
	}
	return 0;
}

const char *tileimage_format_name(enum tileimage_format f)
{
	return f == TILEIMAGE_WEBP ? "webp" : "png";
}

bool tileimage_empty(const unsigned char *px, int w, int h, int nb)
{
	if (nb != 2 && nb != 4)
		return false;
	size_t n = (size_t)w * (size_t)h;
	unsigned any = 0;
	for (size_t i = 0; i < n; i++)
		any |= px[i * (size_t)nb + (size_t)(nb - 1)];
	return any == 0;
}

/* A MEM dataset of the W x H x NB interleaved pixels, grey spread to RGB
 * when SPREAD (NB 1 or 2 becoming 3 or 4 bands). */
static GDALDatasetH mem_dataset(const unsigned char *px, int w, int h, int nb,
                                bool spread)
{
	int bands = spread ? nb + 2 : nb;
	GDALDriverH mem = GDALGetDriverByName("MEM");
	GDALDatasetH ds = mem ? GDALCreate(mem, "", w, h, bands, GDT_Byte, NULL)
	                      : NULL;
	if (!ds)
		return NULL;
	int ok = 1;
	GSpacing ps = nb, ls = (GSpacing)w * nb;
	for (int b = 0; b < bands && ok; b++) {
		/* Source component of band B: grey for R, G and B when spread. */
		int k = spread ? (b < 3 ? 0 : 1) : b;
		GDALRasterBandH band = GDALGetRasterBand(ds, b + 1);
		ok = GDALRasterIOEx(band, GF_Write, 0, 0, w, h,
		                    (void *)(px + k), w, h, GDT_Byte, ps, ls,
		                    NULL) == CE_None;
		GDALColorInterp ci = bands <= 2
		    ? (b == 0 ? GCI_GrayIndex : GCI_AlphaBand)
		    : (GDALColorInterp)(GCI_RedBand + b);
		GDALSetRasterColorInterpretation(band, ci);
	}
	if (!ok) {
		GDALClose(ds);
		return NULL;
	}
	return ds;
}

int tileimage_encode(enum tileimage_format f, const unsigned char *px, int w,
                     int h, int nb, int quality, unsigned char **out,
                     size_t *size)
{
	static atomic_ulong serial;
	const char *drvname = f == TILEIMAGE_WEBP ? "WEBP" : "PNG";
	*out = NULL;
	*size = 0;
	if (nb < 1 || nb > 4 || w < 1 || h < 1) {
		error_set("a tile of %d x %d pixels of %d components", w, h, nb);
		return -1;
	}
	GDALDriverH drv = GDALGetDriverByName(drvname);
	if (!drv) {
		error_set("GDAL has no %s driver: it cannot write %s tiles",
		          drvname, tileimage_format_name(f));
		return -1;
	}
	CPLErrorReset();
	GDALDatasetH mem = mem_dataset(px, w, h, nb, f == TILEIMAGE_WEBP && nb < 3);
	if (!mem) {
		error_set("tile of %d x %d pixels: %s", w, h,
		          gdal_reason("out of memory"));
		return -1;
	}
	char name[96];
	snprintf(name, sizeof name, "/vsimem/exshade-tile-%lu.%s",
	         (unsigned long)atomic_fetch_add(&serial, 1),
	         tileimage_format_name(f));
	char **opts = NULL;
	char q[16];
	if (f == TILEIMAGE_WEBP && quality <= 0)
		opts = CSLSetNameValue(opts, "LOSSLESS", "YES");
	else if (f == TILEIMAGE_WEBP) {
		snprintf(q, sizeof q, "%d", quality > 100 ? 100 : quality);
		opts = CSLSetNameValue(opts, "QUALITY", q);
	} else
		opts = CSLSetNameValue(opts, "ZLEVEL", "6");
	GDALDatasetH ds = GDALCreateCopy(drv, name, mem, FALSE, opts, NULL, NULL);
	CSLDestroy(opts);
	GDALClose(mem);
	int rc = -1;
	if (ds) {
		GDALClose(ds);
		vsi_l_offset len = 0;
		GByte *buf = VSIGetMemFileBuffer(name, &len, TRUE);
		if (buf && len > 0 && (*out = malloc((size_t)len))) {
			memcpy(*out, buf, (size_t)len);
			*size = (size_t)len;
			rc = 0;
		} else
			error_set("out of memory");
		CPLFree(buf);
	} else
		error_set("%s tile of %d x %d pixels: %s", tileimage_format_name(f),
		          w, h, gdal_reason("GDAL could not write it"));
	/* Neither the tile nor a side file stays in /vsimem/. */
	VSIUnlink(name);
	char aux[128];
	snprintf(aux, sizeof aux, "%s.aux.xml", name);
	VSIUnlink(aux);
	return rc;
}
