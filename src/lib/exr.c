/* exr.c - the OpenEXR writer of exr.h, on OpenEXR's C core API only.
 *
 * The file descriptor is ours (a custom write function), not the core's
 * default file I/O: that one unlinks the file named by the path when a
 * write context is finished before every chunk went out, which for a
 * path such as /dev/full run as root would remove the device node, and
 * it reports I/O errors only as text.  With our own pwrite the errno of
 * a failed write is kept and becomes the message ("write error: No space
 * left on device"), and close(2) is checked too.
 *
 * The core's messages go to an error handler that keeps the first one
 * of each operation (the default handler prints to stderr).
 *
 * The last stage of the encoding pipeline is ours too (write_encoded):
 * a chunk is written compressed only when that is smaller than the raw
 * data.  OpenEXR 3.1's core writes a chunk's "compressed" bytes even when
 * they are exactly as many as the raw ones (zip/zips: deflate output of
 * the same length; b44/b44a with FLOAT channels: the raw floats
 * rearranged channel by channel), and since a chunk stored at its
 * unpacked size is raw data by the file format, C++ readers (GDAL, OIIO)
 * then decode garbage.
 *
 * Chunk order is increasing y and one chunk is encoded at a time, on the
 * caller's thread. */
#include <errno.h>
#include <fcntl.h>
#include <stdarg.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>
#include <sys/types.h>
#include <unistd.h>

#include <openexr.h>

#include "exshade.h"
#include "exr.h"

#define EXR_MAX_CHANNELS 64
#define SHORT_NAME_MAX 31          /* longer names need the long-name flag */

struct exr_writer {
	char *path;
	exr_context_t ctx;
	int fd;
	int io_errno;              /* first errno of a failed write, or 0 */
	int width, height, nch;
	int spc;                   /* scanlines per chunk */
	int next_y;                /* rows received so far */
	int chunk_y;               /* first row of the chunk being filled */
	size_t plane;              /* floats per channel in buf: spc * width */
	float *buf;                /* nch planes, the caller's channel order */
	int order[EXR_MAX_CHANNELS];   /* file channel i is caller's order[i] */
	exr_encode_pipeline_t enc;
	int enc_ready;
	char err[512];             /* the first failure, repeated later */
};

static const char *const compressions[] = {
	"none", "rle", "zips", "zip", "piz", "pxr24", "b44", "b44a", "dwaa",
	"dwab",
};
#define NCOMPRESSIONS (int)(sizeof compressions / sizeof *compressions)

/* The core's last word on the operation in progress (one thread runs a
 * writer's calls; the handler runs on the thread that failed). */
static _Thread_local char core_msg[512];

static void on_core_error(exr_const_context_t ctxt, exr_result_t code,
                          const char *msg)
{
	(void)ctxt;
	if (core_msg[0])
		return;
	snprintf(core_msg, sizeof core_msg, "%s",
	         msg && *msg ? msg : exr_get_default_error_message(code));
}

static const char *core_reason(exr_result_t rv)
{
	return core_msg[0] ? core_msg : exr_get_default_error_message(rv);
}

/* Record W's failure once and hand it to error_set. */
static void fail(struct exr_writer *w, const char *fmt, ...)
	__attribute__((format(printf, 2, 3)));
static void fail(struct exr_writer *w, const char *fmt, ...)
{
	if (!w->err[0]) {
		va_list ap;
		va_start(ap, fmt);
		vsnprintf(w->err, sizeof w->err, fmt, ap);
		va_end(ap);
	}
	error_set("%s", w->err);
}

/* A failed core call RV while doing WHAT: an I/O error if our write
 * function saw one, else the core's message. */
static void fail_core(struct exr_writer *w, const char *what,
                      exr_result_t rv)
{
	if (w->io_errno)
		fail(w, "%s: write error: %s", w->path, strerror(w->io_errno));
	else
		fail(w, "%s: %s: %s", w->path, what, core_reason(rv));
}

static int64_t write_fd(exr_const_context_t ctxt, void *userdata,
                        const void *buffer, uint64_t sz, uint64_t offset,
                        exr_stream_error_func_ptr_t error_cb)
{
	struct exr_writer *w = userdata;
	const char *p = buffer;
	uint64_t done = 0;
	(void)ctxt;
	(void)error_cb;
	while (done < sz) {
		size_t n = sz - done > ((size_t)1 << 30) ? (size_t)1 << 30
		                                         : (size_t)(sz - done);
		ssize_t r = pwrite(w->fd, p + done, n, (off_t)(offset + done));
		if (r < 0 && errno == EINTR)
			continue;
		if (r <= 0) {
			if (!w->io_errno)
				w->io_errno = r < 0 ? errno : EIO;
			return -1;
		}
		done += (uint64_t)r;
	}
	return (int64_t)done;
}

/* The pipeline's last stage, instead of the core's default_write_chunk:
 * the compressed bytes only when they are fewer than the packed (raw)
 * ones; the compressors leave the packed buffer as it is.  A chunk
 * stored at its unpacked size is raw data to every reader.  The core's
 * zip hands over its deflate output when that is exactly as long as the
 * input (OpenEXR issue #2306, found in 3.4.7), and its b44 with no HALF
 * channel a copy rearranged by channel of the same size. */
static exr_result_t write_encoded(exr_encode_pipeline_t *enc)
{
	struct exr_writer *w = enc->encoding_user_data;
	const void *data = enc->packed_buffer;
	uint64_t n = enc->packed_bytes;
	if (enc->compressed_buffer && enc->compressed_bytes > 0 &&
	    enc->compressed_bytes < enc->packed_bytes) {
		data = enc->compressed_buffer;
		n = enc->compressed_bytes;
	}
	return exr_write_scanline_chunk(w->ctx, enc->part_index,
	                                enc->chunk.start_y, data, n);
}

static int64_t discard(exr_const_context_t ctxt, void *userdata,
                       const void *buffer, uint64_t sz, uint64_t offset,
                       exr_stream_error_func_ptr_t error_cb)
{
	(void)ctxt;
	(void)userdata;
	(void)buffer;
	(void)offset;
	(void)error_cb;
	return (int64_t)sz;
}

/* Whether this C core can encode CTYPE: one 1 x 1 chunk into nowhere
 * (OpenEXR 3.1's core has no DWAA/DWAB encoder and says so only when the
 * first chunk is encoded).  0, or -1 with the reason in core_msg. */
static int probe_compression(exr_compression_t ctype)
{
	exr_context_t c = NULL;
	exr_context_initializer_t init = EXR_DEFAULT_CONTEXT_INITIALIZER;
	exr_encode_pipeline_t enc = EXR_ENCODE_PIPELINE_INITIALIZER;
	exr_chunk_info_t ci;
	float pixel = 0.5f;
	int part, started = 0;
	init.error_handler_fn = on_core_error;
	init.write_fn = discard;
	core_msg[0] = 0;
	exr_result_t rv = exr_start_write(&c, "probe", EXR_WRITE_FILE_DIRECTLY,
	                                  &init);
	if (rv == 0)
		rv = exr_add_part(c, NULL, EXR_STORAGE_SCANLINE, &part);
	if (rv == 0)
		rv = exr_initialize_required_attr_simple(c, 0, 1, 1, ctype);
	if (rv == 0)
		rv = exr_add_channel(c, 0, "probe", EXR_PIXEL_FLOAT,
		                     EXR_PERCEPTUALLY_LOGARITHMIC, 1, 1);
	if (rv == 0)
		rv = exr_write_header(c);
	if (rv == 0)
		rv = exr_write_scanline_chunk_info(c, 0, 0, &ci);
	if (rv == 0 && (rv = exr_encoding_initialize(c, 0, &ci, &enc)) == 0) {
		started = 1;
		enc.channels[0].user_bytes_per_element = sizeof(float);
		enc.channels[0].user_data_type = EXR_PIXEL_FLOAT;
		enc.channels[0].user_pixel_stride = sizeof(float);
		enc.channels[0].user_line_stride = sizeof(float);
		enc.channels[0].encode_from_ptr = (const uint8_t *)&pixel;
		rv = exr_encoding_choose_default_routines(c, 0, &enc);
	}
	if (rv == 0)
		rv = exr_encoding_run(c, 0, &enc);
	if (rv != 0 && !core_msg[0])
		snprintf(core_msg, sizeof core_msg, "%s",
		         exr_get_default_error_message(rv));
	if (started)
		exr_encoding_destroy(c, &enc);
	if (c)
		exr_finish(&c);
	return rv == 0 ? 0 : -1;
}

static int parse_compression(const char *name, exr_compression_t *out)
{
	if (!name)
		name = "zip";
	for (int i = 0; i < NCOMPRESSIONS; i++)
		if (strcasecmp(name, compressions[i]) == 0) {
			*out = (exr_compression_t)i;
			return 0;
		}
	return -1;
}

/* Everything about S that the core would otherwise reject less clearly. */
static int check_spec(const struct exr_spec *s, exr_compression_t *ctype)
{
	const char *path = s->path;
	if (!path || !*path) {
		error_set("EXR output: no file name");
		return -1;
	}
	if (s->width <= 0 || s->height <= 0) {
		error_set("%s: invalid size %d x %d", path, s->width, s->height);
		return -1;
	}
	if (s->nchannels < 1 || s->nchannels > EXR_MAX_CHANNELS || !s->names) {
		error_set("%s: %d channels (1 to %d are possible)", path,
		          s->nchannels, EXR_MAX_CHANNELS);
		return -1;
	}
	for (int k = 0; k < s->nchannels; k++) {
		const char *n = s->names[k];
		if (!n || !*n) {
			error_set("%s: channel %d has no name", path, k + 1);
			return -1;
		}
		if (strlen(n) > 255) {
			error_set("%s: channel name \"%.40s...\" is longer than 255 "
			          "characters", path, n);
			return -1;
		}
		for (int j = 0; j < k; j++)
			if (strcmp(s->names[j], n) == 0) {
				error_set("%s: channel name \"%s\" given twice", path, n);
				return -1;
			}
	}
	if (s->nattrs < 0 || (s->nattrs > 0 && (!s->attr_names ||
	                                        !s->attr_values))) {
		error_set("%s: invalid attribute list", path);
		return -1;
	}
	for (int i = 0; i < s->nattrs; i++) {
		const char *n = s->attr_names[i];
		if (!n || !*n || strlen(n) > 255) {
			error_set("%s: attribute %d: the name must have 1 to 255 "
			          "characters", path, i + 1);
			return -1;
		}
		if (!s->attr_values[i]) {
			error_set("%s: attribute \"%s\" has no value", path, n);
			return -1;
		}
	}
	if (parse_compression(s->compression, ctype) < 0) {
		error_set("%s: unknown EXR compression \"%s\" (valid: none, rle, "
		          "zips, zip, piz, pxr24, b44, b44a, dwaa, dwab)", path,
		          s->compression);
		return -1;
	}
	if (probe_compression(*ctype) < 0) {
		int maj = 0, min = 0, patch = 0;
		const char *extra = NULL;
		exr_get_library_version(&maj, &min, &patch, &extra);
		error_set("%s: EXR compression %s is not available in OpenEXR "
		          "%d.%d.%d's C core: %s", path, compressions[*ctype], maj,
		          min, patch, core_msg);
		return -1;
	}
	return 0;
}

static int needs_long_names(const struct exr_spec *s)
{
	for (int k = 0; k < s->nchannels; k++)
		if (strlen(s->names[k]) > SHORT_NAME_MAX)
			return 1;
	for (int i = 0; i < s->nattrs; i++)
		if (strlen(s->attr_names[i]) > SHORT_NAME_MAX)
			return 1;
	return 0;
}

/* Channels, attributes, header.  Returns 0 or -1 (error set). */
static int define_part(struct exr_writer *w, const struct exr_spec *s,
                       exr_compression_t ctype)
{
	exr_result_t rv;
	int part = -1;

	core_msg[0] = 0;
	if (needs_long_names(s) &&
	    (rv = exr_set_longname_support(w->ctx, 1)) != EXR_ERR_SUCCESS) {
		fail_core(w, "long names", rv);
		return -1;
	}
	rv = exr_add_part(w->ctx, NULL, EXR_STORAGE_SCANLINE, &part);
	if (rv != EXR_ERR_SUCCESS || part != 0) {
		fail_core(w, "cannot add the image part", rv);
		return -1;
	}
	rv = exr_initialize_required_attr_simple(w->ctx, 0, s->width,
	                                         s->height, ctype);
	if (rv != EXR_ERR_SUCCESS) {
		fail_core(w, "cannot set up the header", rv);
		return -1;
	}
	for (int k = 0; k < s->nchannels; k++) {
		core_msg[0] = 0;
		rv = exr_add_channel(w->ctx, 0, s->names[k], EXR_PIXEL_FLOAT,
		                     EXR_PERCEPTUALLY_LOGARITHMIC, 1, 1);
		if (rv != EXR_ERR_SUCCESS) {
			char what[300];
			snprintf(what, sizeof what, "channel \"%s\"", s->names[k]);
			fail_core(w, what, rv);
			return -1;
		}
	}
	if (s->gt) {
		/* GDAL's layout: the affine part and the origin by rows. */
		exr_attr_m33d_t m = { {
			s->gt[1], s->gt[2], s->gt[0],
			s->gt[4], s->gt[5], s->gt[3],
			0, 0, 1,
		} };
		core_msg[0] = 0;
		rv = exr_attr_set_m33d(w->ctx, 0, "gdal:geoTransform", &m);
		if (rv != EXR_ERR_SUCCESS) {
			fail_core(w, "attribute gdal:geoTransform", rv);
			return -1;
		}
	}
	if (s->wkt && *s->wkt) {
		core_msg[0] = 0;
		rv = exr_attr_set_string(w->ctx, 0, "gdal:crsWkt", s->wkt);
		if (rv != EXR_ERR_SUCCESS) {
			fail_core(w, "attribute gdal:crsWkt", rv);
			return -1;
		}
	}
	for (int i = 0; i < s->nattrs; i++) {
		core_msg[0] = 0;
		rv = exr_attr_set_string(w->ctx, 0, s->attr_names[i],
		                         s->attr_values[i]);
		if (rv != EXR_ERR_SUCCESS) {
			char what[300];
			snprintf(what, sizeof what, "attribute \"%s\"",
			         s->attr_names[i]);
			fail_core(w, what, rv);
			return -1;
		}
	}

	/* The core keeps channels sorted by name: file channel i is the
	 * caller's order[i]. */
	const exr_attr_chlist_t *cl = NULL;
	core_msg[0] = 0;
	rv = exr_get_channels(w->ctx, 0, &cl);
	if (rv != EXR_ERR_SUCCESS || !cl || cl->num_channels != s->nchannels) {
		fail_core(w, "channel list", rv);
		return -1;
	}
	for (int i = 0; i < cl->num_channels; i++) {
		w->order[i] = -1;
		for (int k = 0; k < s->nchannels; k++)
			if (strcmp(cl->entries[i].name.str, s->names[k]) == 0)
				w->order[i] = k;
		if (w->order[i] < 0) {
			fail(w, "%s: channel \"%s\" not in the list given", w->path,
			     cl->entries[i].name.str);
			return -1;
		}
	}

	core_msg[0] = 0;
	rv = exr_write_header(w->ctx);
	if (rv != EXR_ERR_SUCCESS) {
		fail_core(w, "cannot write the header", rv);
		return -1;
	}
	int32_t spc = 0;
	rv = exr_get_scanlines_per_chunk(w->ctx, 0, &spc);
	if (rv != EXR_ERR_SUCCESS || spc < 1) {
		fail_core(w, "scanlines per chunk", rv);
		return -1;
	}
	w->spc = spc;
	return 0;
}

struct exr_writer *exr_writer_open(const struct exr_spec *s)
{
	exr_compression_t ctype;
	if (!s) {
		error_set("EXR output: no specification");
		return NULL;
	}
	if (check_spec(s, &ctype) < 0)
		return NULL;

	struct exr_writer *w = calloc(1, sizeof *w);
	if (!w || !(w->path = strdup(s->path))) {
		free(w);
		error_set("%s: out of memory", s->path);
		return NULL;
	}
	w->width = s->width;
	w->height = s->height;
	w->nch = s->nchannels;
	w->fd = open(s->path, O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666);
	if (w->fd < 0) {
		fail(w, "%s: cannot create: %s", w->path, strerror(errno));
		exr_writer_abort(w);
		return NULL;
	}

	exr_context_initializer_t init = EXR_DEFAULT_CONTEXT_INITIALIZER;
	init.error_handler_fn = on_core_error;
	init.user_data = w;
	init.write_fn = write_fd;
	init.destroy_fn = NULL;    /* the descriptor is closed by us */
	core_msg[0] = 0;
	exr_result_t rv = exr_start_write(&w->ctx, w->path,
	                                  EXR_WRITE_FILE_DIRECTLY, &init);
	if (rv != EXR_ERR_SUCCESS) {
		w->ctx = NULL;
		fail(w, "%s: cannot create: %s", w->path, core_reason(rv));
		exr_writer_abort(w);
		return NULL;
	}
	if (define_part(w, s, ctype) < 0) {
		exr_writer_abort(w);
		return NULL;
	}

	/* One chunk of every channel; the sizes fit in the chunk's int32
	 * byte count or the core refuses the chunk later. */
	size_t width = (size_t)w->width;
	w->plane = (size_t)w->spc * width;
	if (w->plane / width != (size_t)w->spc ||
	    w->plane > SIZE_MAX / sizeof(float) / (size_t)w->nch ||
	    !(w->buf = malloc(w->plane * (size_t)w->nch * sizeof(float)))) {
		fail(w, "%s: out of memory (a chunk of %d rows of %d x %d floats)",
		     w->path, w->spc, w->width, w->nch);
		exr_writer_abort(w);
		return NULL;
	}
	return w;
}

/* Encode and write the buffered rows chunk_y .. chunk_y+h-1. */
static int write_chunk(struct exr_writer *w, int h)
{
	exr_chunk_info_t ci;
	exr_result_t rv;

	core_msg[0] = 0;
	rv = exr_write_scanline_chunk_info(w->ctx, 0, w->chunk_y, &ci);
	if (rv != EXR_ERR_SUCCESS) {
		fail_core(w, "chunk info", rv);
		return -1;
	}
	if (ci.height != h || ci.width != w->width) {
		fail(w, "%s: chunk at row %d is %d x %d, expected %d x %d",
		     w->path, w->chunk_y, ci.width, ci.height, w->width, h);
		return -1;
	}
	if (!w->enc_ready) {
		rv = exr_encoding_initialize(w->ctx, 0, &ci, &w->enc);
		if (rv != EXR_ERR_SUCCESS) {
			fail_core(w, "cannot start encoding", rv);
			return -1;
		}
		w->enc_ready = 1;
		/* The pipeline lists the file's channels in the file's order. */
		const exr_attr_chlist_t *cl = NULL;
		int ok = exr_get_channels(w->ctx, 0, &cl) == EXR_ERR_SUCCESS &&
		         w->enc.channel_count == w->nch;
		for (int i = 0; ok && i < w->nch; i++)
			ok = strcmp(w->enc.channels[i].channel_name,
			            cl->entries[i].name.str) == 0;
		if (!ok) {
			fail(w, "%s: the encoder's channels differ from the header's",
			     w->path);
			return -1;
		}
	} else {
		rv = exr_encoding_update(w->ctx, 0, &ci, &w->enc);
		if (rv != EXR_ERR_SUCCESS) {
			fail_core(w, "cannot encode", rv);
			return -1;
		}
	}
	for (int i = 0; i < w->nch; i++) {
		exr_coding_channel_info_t *c = &w->enc.channels[i];
		c->user_bytes_per_element = sizeof(float);
		c->user_data_type = EXR_PIXEL_FLOAT;
		c->user_pixel_stride = sizeof(float);
		c->user_line_stride = (int32_t)(sizeof(float) * (size_t)w->width);
		c->encode_from_ptr =
			(const uint8_t *)(w->buf + (size_t)w->order[i] * w->plane);
	}
	/* Chosen again for each chunk: the last one may be shorter. */
	rv = exr_encoding_choose_default_routines(w->ctx, 0, &w->enc);
	if (rv == EXR_ERR_SUCCESS) {
		w->enc.encoding_user_data = w;
		w->enc.write_fn = write_encoded;
		rv = exr_encoding_run(w->ctx, 0, &w->enc);
	}
	if (rv != EXR_ERR_SUCCESS) {
		char what[64];
		snprintf(what, sizeof what, "cannot write rows %d to %d",
		         w->chunk_y, w->chunk_y + h - 1);
		fail_core(w, what, rv);
		return -1;
	}
	return 0;
}

int exr_writer_rows(struct exr_writer *w, int y, int h,
                    const float *const *planes, size_t stride)
{
	if (w->err[0]) {
		error_set("%s", w->err);
		return -1;
	}
	if (y != w->next_y || h < 1 || h > w->height - y) {
		error_set("%s: rows %d to %d given, expected rows from %d on "
		          "(of %d)", w->path, y, y + h - 1, w->next_y, w->height);
		return -1;
	}
	if (h > 1 && stride < (size_t)w->width) {
		error_set("%s: row stride %zu is less than the width %d", w->path,
		          stride, w->width);
		return -1;
	}
	if (!planes) {
		error_set("%s: no rows given", w->path);
		return -1;
	}
	for (int k = 0; k < w->nch; k++)
		if (!planes[k]) {
			error_set("%s: no data for channel %d", w->path, k + 1);
			return -1;
		}

	size_t rowbytes = (size_t)w->width * sizeof(float);
	for (int r = 0; r < h; r++) {
		size_t slot = (size_t)(w->next_y - w->chunk_y) * (size_t)w->width;
		for (int k = 0; k < w->nch; k++)
			memcpy(w->buf + (size_t)k * w->plane + slot,
			       planes[k] + (size_t)r * stride, rowbytes);
		w->next_y++;
		int filled = w->next_y - w->chunk_y;
		if (filled == w->spc || w->next_y == w->height) {
			if (write_chunk(w, filled) < 0)
				return -1;
			w->chunk_y = w->next_y;
		}
	}
	return 0;
}

/* Finish the context, close the file, free W.  With CHECK, a failure
 * of exr_finish or close(2) is reported and returns -1. */
static int release(struct exr_writer *w, int check)
{
	int ret = 0;
	if (w->ctx) {
		exr_result_t rv;
		if (w->enc_ready)
			exr_encoding_destroy(w->ctx, &w->enc);
		core_msg[0] = 0;
		rv = exr_finish(&w->ctx);
		if (check && rv != EXR_ERR_SUCCESS) {
			fail_core(w, "cannot finish the file", rv);
			ret = -1;
		}
	}
	if (w->fd >= 0) {
		if (close(w->fd) < 0 && check && ret == 0) {
			fail(w, "%s: write error: %s", w->path, strerror(errno));
			ret = -1;
		}
		w->fd = -1;
	}
	free(w->buf);
	free(w->path);
	free(w);
	return ret;
}

int exr_writer_close(struct exr_writer *w)
{
	if (!w) {
		error_set("EXR output: nothing to close");
		return -1;
	}
	if (w->err[0]) {
		error_set("%s", w->err);
		release(w, 0);
		return -1;
	}
	if (w->next_y != w->height) {
		fail(w, "%s: incomplete: %d of %d rows were written", w->path,
		     w->next_y, w->height);
		release(w, 0);
		return -1;
	}
	return release(w, 1);
}

void exr_writer_abort(struct exr_writer *w)
{
	if (w)
		release(w, 0);
}
