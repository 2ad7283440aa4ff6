/* explain.c - what a run will do, on stdout, without doing it. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "explain.h"
#include "horizon.h"
#include "plan.h"
#include "texture_run.h"

static void spacing_range(const struct spacing *sp, const double *v,
                          double *lo, double *hi)
{
	*lo = INFINITY;
	*hi = -INFINITY;
	for (int r = 0; r < sp->height; r++) {
		*lo = fmin(*lo, v[r]);
		*hi = fmax(*hi, v[r]);
	}
}

static const char *spacing_how(const struct spacing *sp, char *buf, size_t n)
{
	switch (sp->kind) {
	case SPACING_PROJECTED:
		snprintf(buf, n, "projected, %.10g m per CRS unit", sp->unit);
		break;
	case SPACING_MERCATOR:
		snprintf(buf, n, "Mercator: rows are parallels, geodesic per row on "
		         "the CRS ellipsoid (a = %.3f m, 1/f = %.9g)", sp->a,
		         sp->f > 0 ? 1.0 / sp->f : 0.0);
		break;
	case SPACING_GEOGRAPHIC:
		snprintf(buf, n, "geodesic per row on the CRS ellipsoid "
		         "(a = %.3f m, 1/f = %.9g)", sp->a,
		         sp->f > 0 ? 1.0 / sp->f : 0.0);
		break;
	case SPACING_SCALE:
		if (sp->xscale == sp->yscale)
			snprintf(buf, n, "-s: pixel size times the scale");
		else
			snprintf(buf, n, "-xscale, -yscale: pixel width times %.10g, "
			         "height times %.10g", sp->xscale, sp->yscale);
		break;
	case SPACING_NONE:
		snprintf(buf, n, "no CRS and no -s: pixel units = height units");
		break;
	}
	return buf;
}

/* Each band's width on the ground and in pixels along x and y (3b): at
 * the first, centre and last rows where they differ by row. */
static void explain_widths(const struct spacing *sp,
                           const struct render_job *job)
{
	int h = sp->height, rows[3] = { 0, h / 2, h - 1 }, nr = 3;
	bool by_row = (sp->kind == SPACING_GEOGRAPHIC ||
	               sp->kind == SPACING_MERCATOR) && h > 1;
	const char *unit = sp->kind == SPACING_SCALE || sp->kind == SPACING_NONE
	                       ? "u" : "m";
	printf("widths     round on the ground: a pixel of sigma(px) is %.6g %s "
	       "(the finer direction of the centre row)%s\n", sp->ref,
	       strcmp(unit, "m") == 0 ? "m" : "height units",
	       by_row ? "; x and y in pixels at the first, centre and last row"
	              : "");
	if (!by_row) {
		rows[0] = h / 2;
		nr = 1;
	}
	printf("  band   sigma_i   ");
	for (int k = 0; k < nr; k++)
		if (by_row)
			printf("   x (row %d)      y (row %d)", rows[k], rows[k]);
		else
			printf("             x              y");
	printf("\n");
	for (int i = 0; i <= job->shade.b; i++) {
		double s = plan_sigma(i, job->sigma1);
		printf("  %4d  %8.4g %s", i, s * sp->ref, unit);
		for (int k = 0; k < nr; k++) {
			int r = rows[k];
			printf("  %9.4f px  %9.4f px", s * sp->fx[r], s * sp->fy[r]);
		}
		printf("\n");
	}
	for (int k = 0; k < nr; k++)
		if (sp->dx[rows[k]] * SPACING_ROUND_CAP < sp->dy[rows[k]] ||
		    sp->dy[rows[k]] * SPACING_ROUND_CAP < sp->dx[rows[k]]) {
			printf("  (pole cap: pixels more than %g times taller than "
			       "wide are taken as %g times, x at most %g times y in "
			       "pixels)\n", SPACING_ROUND_CAP, SPACING_ROUND_CAP,
			       SPACING_ROUND_CAP);
			break;
		}
}

/* Which unit the heights are in, and why. */
static const char *heights_how(const struct spacing *sp, const char *unit,
                               char *buf, size_t n)
{
	char band[160];
	if (*unit)
		snprintf(band, sizeof band, "band unit '%.100s'", unit);
	else
		snprintf(band, sizeof band, "the band has no unit");
	if (sp->kind == SPACING_SCALE)
		snprintf(buf, n, "in the unit the scale relates to the horizontal "
		         "(-s or -xscale/-yscale given; %s not used)", band);
	else if (sp->kind == SPACING_NONE)
		snprintf(buf, n, "in pixel units (no CRS; %s not used)", band);
	else if (sp->zkind == SPACING_Z_FOOT || sp->zkind == SPACING_Z_US_FOOT)
		snprintf(buf, n, "in %s (%s), times %.12g to metres",
		         sp->zkind == SPACING_Z_FOOT ? "feet" : "US survey feet", band,
		         sp->zunit);
	else if (sp->zkind == SPACING_Z_UNKNOWN)
		snprintf(buf, n, "in metres: %s is not known", band);
	else
		snprintf(buf, n, "in metres (%s)", band);
	return buf;
}

static void explain_stretch(const struct stretch *s)
{
	printf("tone %.6g..%.6g%s", s->lo, s->hi, s->invert ? " inverted" : "");
}

/* The analytic methods and the layers (method.md 10-12). */
static void explain_stack(const struct options *o, const struct render_job *job)
{
	if (!render_stacked(job))
		return;
	const double *l = job->shade.l;
	if (shade_analytic(job->method)) {
		printf("values     %s; ", job->quantity
		       ? "Float32: the quantity itself" : "the");
		explain_stretch(&job->stretch);
		printf("\n");
	}
	bool search = shade_horizon(job->method), lit = false;
	for (int k = 0; k < job->nlayers; k++) {
		search = search || shade_horizon(job->layer[k].method);
		lit = lit || !shade_analytic(job->layer[k].method);
	}
	if (search) {
		const struct horizon_params *h = &job->horizon;
		int steps = (int)floor(3 * (h->radius - horizon_rmin(h)) + 1e-9) + 1;
		printf("search     R = %.6g px of %.6g m (%.6g m), %d directions "
		       "counter-clockwise from north, noise removal %d: steps %g .. "
		       "%.6g px, %d per direction\n", h->radius, job->ref,
		       h->radius * job->ref, h->directions, h->noise,
		       horizon_rmin(h), h->radius, steps);
	}
	if (job->nlayers > 0) {
		printf("layers     over the bottom %s, bottom to top:\n",
		       job->method->name);
		for (int k = 0; k < job->nlayers; k++) {
			const struct render_layer *ly = &job->layer[k];
			printf("  %2d  %-17s %-10s opacity %-5g ", k + 1, ly->method->name,
			       blend_mode_name(ly->mode), ly->opacity);
			explain_stretch(&ly->stretch);
			printf("\n");
		}
		if (lit)
			printf("           shading layers lit at azimuth %g, altitude %g: "
			       "l = (%.6f, %.6f, %.6f)\n", o->azimuth, o->altitude, l[0],
			       l[1], l[2]);
	}
	if (job->aerial > 0)
		printf("aerial     S = %g: contrast times (1 - S) + S u, u = (z - zmin) "
		       "/ (zmax - zmin) over the whole raster's heights (read once "
		       "before the render)\n", job->aerial);
	if (o->preset)
		printf("preset     %s: RVT's VAT for general terrain%s\n", o->preset,
		       o->type == GDT_Byte && !output_is_exr(o->format)
		           ? "; Byte in RVT's encoding, max(1, trunc(255.9999 c))" : "");
}

/* The colour map, the tint and the output's bands. */
static void explain_colour(const struct options *o, const struct compose *k,
                           const struct output_band *bands, int nbands)
{
	if (k->map2d)
		printf("           colour: 2D map %s of (c, c')\n", o->colormap2d);
	else if (k->map)
		printf("           colour: map %s of c\n", o->colormap);
	if (k->tint)
		printf("           tint: %s by height, blended by %s\n", o->tint,
		       k->blend == COMPOSE_SOFT ? "soft light" : "multiply");
	printf("bands      ");
	for (int i = 0; i < nbands; i++)
		printf("%s%s", i ? " " : "", bands[i].name);
	printf("\n");
}

static void explain_window(const struct options *o,
                           const struct render_job *job)
{
	int ww = job->ww ? job->ww : job->w, wh = job->ww ? job->wh : job->h;
	if (ww != job->w || wh != job->h)
		printf("window     %d %d %d %d (pixels of %s)\n", job->wx0,
		       job->wy0, ww, wh, o->tiles ? "DEM(z)" : "the input");
}

static void explain_file(const struct options *o)
{
	if (o->output)
		printf("output     %s: %s, %s\n", o->output, o->format,
		       GDALGetDataTypeName(output_is_exr(o->format) ? GDT_Float32
		                                                    : o->type));
}

/* What a global method's run ends with: colour, bands, window. */
static void explain_output(const struct options *o,
                           const struct render_job *job,
                           const struct compose *k,
                           const struct output_band *bands, int nbands)
{
	explain_colour(o, k, bands, nbands);
	explain_window(o, job);
}

/* -m texture: the operator, its spacing, and the passes of the plan. */
static void explain_texture(const struct options *o, const struct dem *d,
                            const struct spacing *sp,
                            const struct render_job *job)
{
	const struct texture_params *p = &job->texture;
	const char *u = sp->kind == SPACING_SCALE || sp->kind == SPACING_NONE
	                    ? "height units" : "m";
	printf("texture    detail alpha = %g, enhance E = %g: t = the fractional "
	       "Laplacian of order alpha of zn = z (2 / (zmax - zmin))^(1 - "
	       "alpha) 2^(-alpha), c = 1/2 + 1/2 tanh(t 2^(E/2 - 1))\n",
	       p->alpha, p->enhance);
	printf("           plane 0: %s\n", p->tone
	       ? "c (the tone, section 6's encoding)"
	       : "t itself (Float32: Brown's texture output)");
	printf("           one spacing for every row, dx = %.6g %s, dy = %.6g "
	       "%s (%s)\n", p->dx, u, p->dy, u,
	       sp->kind == SPACING_GEOGRAPHIC
	       ? "geodesic at the latitude of the middle of the extent"
	       : "the middle of the raster");
	if (p->row_gain)
		printf("           rows scaled on the ground: t of row r times "
		       "(dx_mid / dx_r)^alpha, %.6g to %.6g\n", p->row_gain[0],
		       p->row_gain[sp->height - 1]);
	struct texture_run_plan with, without;
	if (texture_run_plan(job, 1, &with) < 0 ||
	    texture_run_plan(job, 0, &without) < 0) {
		printf("texture    no plan: %s\n", error_message());
		return;
	}
	const struct texture_run_plan *pl = &with;
	if (with.tiled && !without.tiled) {
		printf("texture    the exact global transform if the scan finds no "
		       "holes (%.1f MiB), else tiles:\n", without.bytes / 1048576.0);
	}
	double mib = 1048576.0;
	if (!pl->tiled) {
		printf("texture    the exact global transform of the whole %d x %d "
		       "raster in memory\n", job->w, job->h);
		printf("passes     read the whole raster (%.1f MiB of floats): its "
		       "range and holes\n", 4.0 * job->w * job->h / mib);
		printf("           fill the holes, if any: biharmonic, a pyramid of "
		       "%d sweeps a level\n", TEXTURE_FILL_SWEEPS);
		printf("           the transform: rows and columns DCT-II, the "
		       "weights, columns and rows DCT-III (FFTW, in double)\n");
		printf("           %s, the window's pixels out\n",
		       p->tone ? "the tone" : "t");
	} else {
		const struct texture_tiling *t = &pl->t;
		int x0 = job->ww ? job->wx0 : 0, y0 = job->ww ? job->wy0 : 0;
		int ww = job->ww ? job->ww : job->w, wh = job->ww ? job->wh : job->h;
		int n = ((x0 + ww - 1) / t->tile - x0 / t->tile + 1) *
		        ((y0 + wh - 1) / t->tile - y0 / t->tile + 1);
		printf("texture    tiles of %d x %d (%d x %d over the raster, %d "
		       "meet the window), halo %d px: the whole raster's low "
		       "frequencies and each tile's own transform\n", t->tile,
		       t->tile, t->tx, t->ty, n, t->halo);
		printf("passes     scan the whole raster in strips: its range and "
		       "holes\n");
		if (d->has_nodata || d->type == GDT_Float32 || d->type == GDT_Float64)
			printf("           if it has holes: the fill's coarse levels "
			       "(cells of %d px), one more read\n",
			       1 << TEXTURE_FILL_LEVEL);
		printf("           the low pass: DCT coefficients %d x %d of the "
		       "whole raster (wavelengths above %d px) from its rows, as "
		       "splines on %d x %d nodes\n", t->kc, t->kr, t->halo / 2,
		       t->nc, t->nr);
		printf("           %d tiles: each read with its halo%s, "
		       "transformed less the low frequencies, which are added "
		       "back; %s out\n", n,
		       t->holes ? " and the fill's margin" : "",
		       p->tone ? "the tone" : "t");
	}
	printf("memory     about %.1f MiB for the texture (--mem-limit %.0f MiB: "
	       "%.1f MiB for the render, at most %d threads' buffers) and %.1f "
	       "MiB of GDAL block cache\n", pl->bytes / mib,
	       o->mem_limit / mib, pl->limit / mib, TEXTURE_RUN_THREADS,
	       opt_render_cache(o->mem_limit) / mib);
	if (pl->limit > 0 && pl->bytes > pl->limit)
		printf("           (more than the limit: the smallest tiles)\n");
}

/* The input's lines. */
static void explain_input(const struct options *o, const struct dem *d)
{
	char buf[512];
	printf("input      %s: %d x %d, band %d, %s", o->input, d->width,
	       d->height, d->band_index, GDALGetDataTypeName(d->type));
	if (d->has_nodata)
		printf(", nodata %.10g", d->nodata);
	printf("\ncrs        %s\n", dem_crs_name(d, buf, sizeof buf));
}

/* The render's lines: spacing, heights, method, passes, bands, tiles and
 * memory; D's band unit. */
static void explain_render(const struct options *o, const struct dem *d,
                           const struct spacing *sp,
                           const struct render_job *job,
                           bool scales_from_size, const struct compose *k,
                           const struct output_band *bands, int nbands)
{
	char buf[512];
	double lo, hi;
	printf("spacing    %s\n", spacing_how(sp, buf, sizeof buf));
	spacing_range(sp, sp->dx, &lo, &hi);
	printf("  dx       %.6g to %.6g\n", lo, hi);
	spacing_range(sp, sp->dy, &lo, &hi);
	printf("  dy       %.6g to %.6g\n", lo, hi);
	printf("heights    %s\n", heights_how(sp, d->unit, buf, sizeof buf));
	printf("           times z factor %g\n", o->zfactor);
	const double *l = job->shade.l;
	printf("method     %s: %s\n", job->method->name, job->method->summary);
	if (job->method->global) {
		explain_texture(o, d, sp, job);
		explain_output(o, job, k, bands, nbands);
		return;
	}
	if (shade_analytic(job->method))
		; /* not lit: explain_stack() says what it measures */
	else if (job->method->curved)
		printf("gain       a = %g (the light is not used)\n", job->shade.a);
	else
		printf("light      azimuth %g, altitude %g: l = (%.6f, %.6f, %.6f)\n",
		       o->azimuth, o->altitude, l[0], l[1], l[2]);
	if (job->lights == 2) {
		const double *l2 = job->shade2.l;
		printf("light 2    azimuth %g, altitude %g: l = (%.6f, %.6f, %.6f)\n",
		       o->azimuth2, o->altitude, l2[0], l2[1], l2[2]);
	}
	if (job->method->multiscale) {
		const struct shade_params *p = &job->shade;
		printf("gain       a = %g, eps = %g\n", p->a, p->eps);
		printf("smoothing  %s: %s\n", job->smooth->name,
		       job->smooth->summary);
		printf("scales     b = %d (%s), power P = %g, contrast K = %g\n",
		       p->b, scales_from_size ? "from the raster size" : "-n",
		       o->power, o->contrast);
		printf("  band  sigma(px)  weight k_i  term\n");
		for (int i = 0; i <= p->b; i++)
			printf("  %4d  %9.4f  %10.6f  %s\n", i,
			       plan_sigma(i, job->sigma1), p->k[i],
			       i < p->b ? "detail c_i (n_i lit by n_{i+1})"
			                : "base coat n_b . l");
		explain_widths(sp, job);
		printf("  scale  smoothed how\n");
		for (int i = 1; i <= p->b; i++) {
			if (!render_scale_needed(p, i)) {
				printf("  %5d  skipped: the terms that use it have no weight\n",
				       i);
				continue;
			}
			struct ground gr;
			if (job->ground)
				gr = *job->ground;
			else
				ground_init(&gr, d->width, d->height, NULL, NULL);
			if (job->smooth->describe)
				job->smooth->describe(plan_sigma(i, job->sigma1), &gr, buf,
				                      sizeof buf);
			else
				snprintf(buf, sizeof buf, "%s", job->smooth->name);
			printf("  %5d  %s\n", i, buf);
		}
	} else if (job->method == &shade_toon) {
		printf("gain       a = %g\n", job->shade.a);
	}
	explain_stack(o, job);
	/* The passes over each tile, in order. */
	int lights = job->lights == 2 ? 2 : 1;
	bool slopes = !shade_horizon(job->method);
	for (int k = 0; k < job->nlayers; k++)
		slopes = slopes || !shade_horizon(job->layer[k].method);
	if (slopes)
		printf("passes     slopes (%s)%s once\n",
		       job->zt ? "Zevenbergen-Thorne" : "Horn",
		       job->method->curved ? " and second differences" : "");
	else
		printf("passes     no slopes\n");
	if (job->method->multiscale) {
		int scales = 0, terms = 0;
		for (int i = 1; i <= job->shade.b; i++) {
			scales += render_scale_needed(&job->shade, i);
			terms += job->shade.k[i - 1] != 0;
		}
		printf("           smoothing: %d scales, once%s\n", scales,
		       lights == 2 ? " (shared by both lights)" : "");
		for (int i = 1; i <= lights; i++)
			printf("           shading light %d: %d detail terms and the "
			       "base coat%s\n", i, terms,
			       job->layers ? ", each kept as a layer" : "");
	} else if (!shade_analytic(job->method)) {
		for (int i = 1; i <= lights; i++)
			printf("           shading light %d: %s\n", i, job->method->name);
	}
	if (render_stacked(job)) {
		bool q[3] = { false, false, false };
		for (int k = 0; k <= job->nlayers; k++) {
			const struct shade_method *m = k ? job->layer[k - 1].method
			                                 : job->method;
			if (shade_horizon(m))
				q[m->measure - SHADE_SVF] = true;
		}
		if (q[0] || q[1] || q[2])
			printf("           horizon search, once for%s%s%s, on the heights "
			       "mirrored at the raster's edges\n", q[0] ? " svf" : "",
			       q[1] ? " openness" : "", q[2] ? " openness-negative" : "");
		printf("           the stack, row by row: %s%d layer%s%s\n",
		       shade_analytic(job->method) || !job->method->multiscale
		           ? "the bottom, " : "", job->nlayers,
		       job->nlayers == 1 ? "" : "s",
		       job->aerial > 0 ? ", aerial perspective" : "");
	}
	if (job->principal > 0 && job->method->multiscale)
		printf("           principal directions: curvature of each n_{i+1}, "
		       "light nudged with s = %g sigma_i^2 (ground units)\n",
		       job->principal);
	if (job->attention) {
		struct attention a = *job->attention;
		double sigma[XS_MAX_SCALES + 1];
		for (int i = 0; i <= job->shade.b; i++)
			sigma[i] = plan_sigma(i, job->sigma1);
		attention_prepare(&a, sigma, job->shade.b);
		printf("           attention: focus %.10g,%.10g (pixel %.2f, %.2f), "
		       "%s distances; band radii", o->focus[0], o->focus[1], a.fx,
		       a.fy, a.geographic ? "great-circle" : "planar");
		for (int i = 0; i + 1 < job->shade.b; i++)
			printf(" %.6g", a.R[i]);
		printf(", band %d kept\n", job->shade.b - 1);
	}
	explain_colour(o, k, bands, nbands);
	struct tiles t;
	render_plan(job, &t);
	explain_window(o, job);
	printf("tiles      %d x %d of %d x %d, halo %d px, regions %d x %d\n",
	       t.nx, t.ny, t.tw, t.th, t.halo, t.rw, t.rh);
	int hh = render_horizon_halo(job);
	if (hh > 0)
		printf("  halo     the horizon search reaches %d px%s\n", hh,
		       job->method->multiscale ? "; the halo is the wider of it and "
		                                 "the smoothing's" : "");
	if (o->tiles || o->list_blocks)
		return;
	printf("memory     about %.1f MiB for tiles and %.1f MiB of GDAL block "
	       "cache (--mem-limit %.0f MiB)\n", t.peak / (1024.0 * 1024.0),
	       opt_render_cache(o->mem_limit) / (1024.0 * 1024.0),
	       o->mem_limit / (1024.0 * 1024.0));
}

void explain_print(const struct options *o, const struct dem *d,
                   const struct spacing *sp, const struct render_job *job,
                   bool scales_from_size, const struct compose *k,
                   const struct output_band *bands, int nbands)
{
	explain_input(o, d);
	explain_render(o, d, sp, job, scales_from_size, k, bands, nbands);
	explain_file(o);
}

void explain_pyramid(const struct options *o, const struct dem *d,
                     const struct explain_pyramid *p,
                     const struct spacing *sp, const struct render_job *job,
                     bool scales_from_size, const struct compose *k,
                     const struct output_band *bands, int nbands)
{
	const double mib = 1024.0 * 1024.0;
	explain_input(o, d);
	printf("pyramid    Web Mercator (EPSG:3857) tiles of %d px, every zoom "
	       "rendered from DEM(z), the DEM averaged onto its grid\n",
	       p->tile_size);
	printf("  bounds   %.6f to %.6f E, %.6f to %.6f N (WGS 84)\n", p->west,
	       p->east, p->south, p->north);
	printf("  native   zoom %d: the largest z with res(z) cos(%.4f) >= %.6g m, "
	       "the ground pixel at the centre\n", p->zn, p->lat_c, p->ground);
	printf("  zooms    %d-%d%s\n", p->zmin, p->zmax,
	       o->has_zoom ? " (--zoom)"
	                   : " (default: the native zoom down to the one where "
	                     "the DEM fits in a tile)");
	printf("  z factor -z %g times E^(%d - z) below zoom %d, E = %.10g%s\n",
	       o->zfactor, p->zn, p->zn, p->e,
	       o->has_zoom_exaggeration ? " (--zoom-exaggeration)"
	                                : " (2^0.3, MapLibre's gain per zoom)");
	printf("  zoom  res m/px  tiles x         tiles y          tiles  "
	       "DEM(z) px        gain       b  halo  render tiles     blocks\n");
	long long all = 0, blocks = 0;
	double peak = 0;
	for (int i = 0; i < p->nzooms; i++) {
		const struct explain_zoom *z = &p->zooms[i];
		long long n = (z->wx1 - z->wx0 + 1) * (z->wy1 - z->wy0 + 1);
		char tx[40], ty[40], rt[40], px[40];
		snprintf(tx, sizeof tx, "%lld-%lld", z->wx0, z->wx1);
		snprintf(ty, sizeof ty, "%lld-%lld", z->wy0, z->wy1);
		snprintf(px, sizeof px, "%d x %d", z->w, z->h);
		snprintf(rt, sizeof rt, "%d x %d of %d", z->plan.nx, z->plan.ny,
		         z->plan.tw);
		printf("  %4d  %8.3f  %-14s  %-15s  %5lld  %-15s  %7.4f  %4d  %4d  "
		       "%-15s  %6lld\n", z->z, z->res, tx, ty, n, px, z->gain, z->b,
		       z->plan.halo, rt, z->blocks);
		all += n;
		blocks += z->blocks;
		peak = z->plan.peak > peak ? z->plan.peak : peak;
	}
	printf("  tiles    %lld at most (no tile is written for empty ground)%s\n",
	       all, p->block ? ", of --block's range" : "");
	printf("blocks     %lld jobs of at most %d x %d tiles (--list-blocks "
	       "prints them)\n", blocks, p->block_side, p->block_side);
	if (job) {
		printf("render     of zoom %d (the deepest), as of every zoom with "
		       "its own size:\n", p->zmax);
		explain_render(o, d, sp, job, scales_from_size, k, bands, nbands);
	}
	printf("memory     about %.1f MiB for the largest zoom's render tiles "
	       "and rows of tiles, %.1f MiB for reading DEM(z), %.1f MiB of "
	       "GDAL block cache (--mem-limit %.0f MiB)\n", peak / mib,
	       p->strips / mib, opt_render_cache(o->mem_limit) / mib,
	       o->mem_limit / mib);
	if (o->output)
		printf("output     %s: %s of %s tiles%s\n", o->output,
		       p->mbtiles ? "an MBTiles 1.3 file" : "an XYZ folder "
		                                            "{z}/{x}/{y}",
		       p->format, p->mbtiles ? ", written under a temporary name "
		                               "and renamed when complete" : "");
}
