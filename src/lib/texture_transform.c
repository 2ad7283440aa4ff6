/* texture_transform.c - the 2-D transform of texture shading by FFTW's
 * DCTs (REDFT10 forward, REDFT01 back), parallelised over rows and over
 * blocks of columns by OpenMP rather than by FFTW's threads: every row,
 * and every block of columns, is transformed by the same plan on a
 * buffer of the same alignment whatever thread takes it, so that the
 * floats do not depend on the number of threads.
 *
 * The grid holds floats between the passes and each DCT runs in double,
 * as in Brown's texture (FFTPACK in double on float rows), and the
 * values are rounded to float where his are, from values that agree to
 * some 1e-16: they round alike nearly always, and t carries his float
 * rounding rather than another.  That rounding is not small: the rows'
 * first coefficients are the rows' sums, and their rounding, spread over
 * every frequency by the column DCTs and amplified by the weights, is
 * 2.3e-4 of t at detail 1.5 on a 4096^2 fractal of heights 3070..5545 m
 * (his t against a transform in double throughout).  Measured there:
 * |t - Brown's| at most 9e-8, 37 % of the pixels the same float; with
 * the transform in float, or zmid taken off the heights first, 2.2e-4.
 */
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

struct fftw_plan_s *texture_plan_r2r(int n, int howmany, double *buf,
                                     int kind)
{
	fftw_plan p;
	fftw_r2r_kind k = (fftw_r2r_kind)kind;
	/* HOWMANY transforms interleaved: element i of transform b at
	 * i * HOWMANY + b. */
#pragma omp critical(texture_fftw_planner)
	p = fftw_plan_many_r2r(1, &n, howmany, buf, NULL, howmany, 1, buf,
	                       NULL, howmany, 1, &k, FFTW_ESTIMATE);
	if (!p)
		error_set("FFTW could not plan a DCT of %d x %d values", howmany,
		          n);
	return p;
}

void texture_plan_destroy(struct fftw_plan_s *p)
{
	if (!p)
		return;
#pragma omp critical(texture_fftw_planner)
	fftw_destroy_plan(p);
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
 * N values, interleaved: FFTW transforms the N columns with stride N),
 * DCT-II, weighted, DCT-III, put back.  Interleaved rather than
 * transposed, the copies are N floats at a time each way.  The values
 * are rounded to float after the DCT-II and after the weights, where
 * Brown's texture stores them. */
static void column_block(float *g, size_t stride,
                         const struct texture_operator *op, int c0, int n,
                         double *buf, fftw_plan fwd, fftw_plan inv)
{
	int h = op->h;
	for (int i = 0; i < h; i++) {
		const float *row = g + (size_t)i * stride + c0;
		double *b = buf + (size_t)i * n;
		for (int j = 0; j < n; j++)
			b[j] = row[j];
	}
	fftw_execute_r2r(fwd, buf, buf);
	/* The weight by powf: its rounding, some 1e-7 of the weight, shifts
	 * each coefficient by an ulp where it rounds; pow in double takes a
	 * third of the transform's time. */
	float power = (float)op->power;
	for (int k = 0; k < h; k++) {
		double *row = buf + (size_t)k * n, sy = op->sy[k];
		for (int j = 0; j < n; j++) {
			double wt = op->factor *
			            (double)powf((float)(op->sx[c0 + j] + sy), power);
			row[j] = (float)((double)(float)row[j] * wt);
		}
	}
	if (c0 == 0)
		buf[0] = 0;
	fftw_execute_r2r(inv, buf, buf);
	for (int i = 0; i < h; i++) {
		float *row = g + (size_t)i * stride + c0;
		const double *b = buf + (size_t)i * n;
		for (int j = 0; j < n; j++)
			row[j] = (float)b[j];
	}
}

int texture_transform(float *g, size_t stride,
                      const struct texture_operator *op,
                      texture_row_source source, int r0, int r1,
                      texture_row_sink sink, void *arg)
{
	int w = op->w, h = op->h, rest = w % BLOCK;
	int blocks = w / BLOCK + (rest > 0);
	size_t cap = (size_t)BLOCK * h > (size_t)w ? (size_t)BLOCK * h : (size_t)w;
	double *probe = fftw_malloc(cap * sizeof *probe);
	fftw_plan rf = NULL, ri = NULL, cf = NULL, ci = NULL, lf = NULL,
	          li = NULL;
	int rc = -1;
	if (!probe) {
		error_set("out of memory for a DCT buffer of %zu values", cap);
		return -1;
	}
	/* The plans, made on a buffer from fftw_malloc (SIMD-aligned) as
	 * each thread's are: fftw_execute_r2r() needs the same alignment. */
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
		double *buf = fftw_malloc(cap * sizeof *buf);
		float *line = malloc((size_t)w * sizeof *line);
		if (!buf || !line) {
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
				const float *in = row;
				if (source) {
					source(arg, i, line);
					in = line;
				}
				for (int j = 0; j < w; j++)
					buf[j] = in[j];
				fftw_execute_r2r(rf, buf, buf);
				for (int j = 0; j < w; j++)
					row[j] = (float)buf[j];
			}
#pragma omp for schedule(dynamic, 1)
			for (int b = 0; b < blocks; b++) {
				int last = rest && b == blocks - 1;
				column_block(g, stride, op, b * BLOCK, last ? rest : BLOCK,
				             buf, last ? lf : cf, last ? li : ci);
			}
#pragma omp for schedule(static)
			for (int i = r0; i < r1; i++) {
				const float *row = g + (size_t)i * stride;
				for (int j = 0; j < w; j++)
					buf[j] = row[j];
				fftw_execute_r2r(ri, buf, buf);
				for (int j = 0; j < w; j++)
					line[j] = (float)buf[j];
				sink(arg, i, line);
			}
		}
		fftw_free(buf);
		free(line);
	}
	if (failed) {
		error_set("out of memory for a DCT buffer of %zu values", cap);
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
	fftw_free(probe);
	return rc;
}

size_t texture_transform_bytes(int w, int h, int threads)
{
	size_t cap = (size_t)BLOCK * h > (size_t)w ? (size_t)BLOCK * h : (size_t)w;
	return (size_t)(threads + 1) * cap * sizeof(double) +
	       (size_t)threads * w * sizeof(float) +
	       ((size_t)w + h) * sizeof(double) + 65536;
}
