/* texture_transform.c - the 2-D transform of texture shading by FFTW's
 * DCTs (REDFT10 forward, REDFT01 back), parallelised over rows and over
 * blocks of columns by OpenMP rather than by FFTW's threads: every row,
 * and every block of columns, is transformed by the same plan on a
 * buffer of the same alignment whatever thread takes it, so that the
 * floats do not depend on the number of threads. */
#include <fftw3.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "exshade.h"
#include "texture.h"
#include "texture_transform.h"

/* Columns are gathered BLOCK at a time into a contiguous buffer, so that
 * the column DCTs run on unit-stride data; 16 floats are one cache line
 * of each row. */
#define BLOCK 16

struct fftwf_plan_s *texture_plan_r2r(int n, int howmany, float *buf,
                                      int kind)
{
	fftwf_plan p;
	fftwf_r2r_kind k = (fftwf_r2r_kind)kind;
	/* HOWMANY transforms interleaved: element i of transform b at
	 * i * HOWMANY + b. */
#pragma omp critical(texture_fftw_planner)
	p = fftwf_plan_many_r2r(1, &n, howmany, buf, NULL, howmany, 1, buf,
	                        NULL, howmany, 1, &k, FFTW_ESTIMATE);
	if (!p)
		error_set("FFTW could not plan a DCT of %d x %d values", howmany,
		          n);
	return p;
}

void texture_plan_destroy(struct fftwf_plan_s *p)
{
	if (!p)
		return;
#pragma omp critical(texture_fftw_planner)
	fftwf_destroy_plan(p);
}

int texture_operator_init(struct texture_operator *op, int w, int h,
                          double alpha, double dx, double dy)
{
	op->w = w;
	op->h = h;
	op->sx = malloc((size_t)w * sizeof *op->sx);
	op->sy = malloc((size_t)h * sizeof *op->sy);
	if (!op->sx || !op->sy) {
		texture_operator_free(op);
		error_set("out of memory for the weights of a %d x %d transform",
		          w, h);
		return -1;
	}
	for (int k = 0; k < w; k++)
		op->sx[k] = texture_axis(k, w, dx);
	for (int k = 0; k < h; k++)
		op->sy[k] = texture_axis(k, h, dy);
	op->power = alpha / 2;
	op->factor = pow(2 * M_PI, alpha) / (4.0 * w * h);
	return 0;
}

void texture_operator_free(struct texture_operator *op)
{
	free(op->sx);
	free(op->sy);
	op->sx = op->sy = NULL;
}

double texture_operator_weight(const struct texture_operator *op, int kr,
                               int kc)
{
	if (kr == 0 && kc == 0)
		return 0;
	return op->factor * pow(op->sx[kc] + op->sy[kr], op->power);
}

/* Columns C0 .. C0 + N - 1 of G: copied into BUF row by row (H rows of
 * N floats, interleaved: FFTW transforms the N columns with stride N),
 * DCT-II, weighted, DCT-III, put back.  Interleaved rather than
 * transposed, the copies are N floats at a time each way. */
static void column_block(float *g, size_t stride,
                         const struct texture_operator *op, int c0, int n,
                         float *buf, fftwf_plan fwd, fftwf_plan inv)
{
	int h = op->h;
	for (int i = 0; i < h; i++)
		memcpy(buf + (size_t)i * n, g + (size_t)i * stride + c0,
		       (size_t)n * sizeof *buf);
	fftwf_execute_r2r(fwd, buf, buf);
	/* powf of the sum in float: its rounding, some 1e-7 of the weight,
	 * is that of the float transform; pow in double takes a third of the
	 * transform's time. */
	float factor = (float)op->factor, power = (float)op->power;
	for (int k = 0; k < h; k++) {
		float *row = buf + (size_t)k * n;
		double sy = op->sy[k];
		for (int b = 0; b < n; b++)
			row[b] *= factor * powf((float)(op->sx[c0 + b] + sy), power);
	}
	if (c0 == 0)
		buf[0] = 0;
	fftwf_execute_r2r(inv, buf, buf);
	for (int i = 0; i < h; i++)
		memcpy(g + (size_t)i * stride + c0, buf + (size_t)i * n,
		       (size_t)n * sizeof *buf);
}

int texture_transform(float *g, size_t stride,
                      const struct texture_operator *op,
                      texture_row_source source, int r0, int r1,
                      texture_row_sink sink, void *arg)
{
	int w = op->w, h = op->h, rest = w % BLOCK;
	int blocks = w / BLOCK + (rest > 0);
	size_t cap = (size_t)BLOCK * h > (size_t)w ? (size_t)BLOCK * h : (size_t)w;
	float *probe = fftwf_malloc(cap * sizeof *probe);
	fftwf_plan rf = NULL, ri = NULL, cf = NULL, ci = NULL, lf = NULL,
	           li = NULL;
	int rc = -1;
	if (!probe) {
		error_set("out of memory for a DCT buffer of %zu floats", cap);
		return -1;
	}
	/* The plans, made on a buffer from fftwf_malloc (SIMD-aligned) as
	 * each thread's are: fftwf_execute_r2r() needs the same alignment. */
	if (!(rf = texture_plan_r2r(w, 1, probe, FFTW_REDFT10)) ||
	    !(ri = texture_plan_r2r(w, 1, probe, FFTW_REDFT01)) ||
	    (w >= BLOCK &&
	     (!(cf = texture_plan_r2r(h, BLOCK, probe, FFTW_REDFT10)) ||
	      !(ci = texture_plan_r2r(h, BLOCK, probe, FFTW_REDFT01)))) ||
	    (rest &&
	     (!(lf = texture_plan_r2r(h, rest, probe, FFTW_REDFT10)) ||
	      !(li = texture_plan_r2r(h, rest, probe, FFTW_REDFT01)))))
		goto cleanup;
	int failed = 0;
#pragma omp parallel
	{
		float *buf = fftwf_malloc(cap * sizeof *buf);
		if (!buf) {
#pragma omp atomic write
			failed = 1;
		}
#pragma omp barrier
		int stop;
#pragma omp atomic read
		stop = failed;
		if (!stop) {
#pragma omp for schedule(static)
			for (int i = 0; i < h; i++) {
				float *row = g + (size_t)i * stride;
				if (source)
					source(arg, i, buf);
				else
					memcpy(buf, row, (size_t)w * sizeof *buf);
				fftwf_execute_r2r(rf, buf, buf);
				memcpy(row, buf, (size_t)w * sizeof *buf);
			}
#pragma omp for schedule(dynamic, 1)
			for (int b = 0; b < blocks; b++) {
				int last = rest && b == blocks - 1;
				column_block(g, stride, op, b * BLOCK, last ? rest : BLOCK,
				             buf, last ? lf : cf, last ? li : ci);
			}
#pragma omp for schedule(static)
			for (int i = r0; i < r1; i++) {
				memcpy(buf, g + (size_t)i * stride, (size_t)w * sizeof *buf);
				fftwf_execute_r2r(ri, buf, buf);
				sink(arg, i, buf);
			}
		}
		fftwf_free(buf);
	}
	if (failed) {
		error_set("out of memory for a DCT buffer of %zu floats", cap);
		goto cleanup;
	}
	rc = 0;
cleanup:
	texture_plan_destroy(rf);
	texture_plan_destroy(ri);
	texture_plan_destroy(cf);
	texture_plan_destroy(ci);
	texture_plan_destroy(lf);
	texture_plan_destroy(li);
	fftwf_free(probe);
	return rc;
}

size_t texture_transform_bytes(int w, int h, int threads)
{
	size_t cap = (size_t)BLOCK * h > (size_t)w ? (size_t)BLOCK * h : (size_t)w;
	return (size_t)(threads + 1) * cap * sizeof(float) +
	       ((size_t)w + h) * sizeof(double) + 65536;
}
