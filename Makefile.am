# exshade: one non-recursive Makefile for the core library, the CLI, the
# sample generator, the tests and the benchmarks.
ACLOCAL_AMFLAGS = -I m4

# OPT_CFLAGS: the vectorisation and floating-point flags the compiler
# accepts (configure.ac says why each).
AM_CFLAGS = -std=c11 -Wall -Wextra -Wno-unused-parameter $(OPENMP_CFLAGS) \
	$(OPT_CFLAGS) \
	$(SAN_FLAGS) $(GDAL_CFLAGS) $(PROJ_CFLAGS) $(OPENEXR_CFLAGS) $(FFTW_CFLAGS) \
	$(SQLITE_CFLAGS)
AM_CPPFLAGS = -D_GNU_SOURCE -I$(top_srcdir)/src/lib
AM_LDFLAGS = $(OPENMP_CFLAGS) $(SAN_FLAGS)
CORE_LIBS = libexshade.a $(GDAL_LIBS) $(PROJ_LIBS) $(OPENEXR_LIBS) $(FFTW_LIBS) \
	$(SQLITE_LIBS) -lm

# The shading core (src/lib): never prints, never exits, knows nothing of
# argv.  Its headers are the only ones the tests and the CLI include from
# it.
noinst_LIBRARIES = libexshade.a
libexshade_a_SOURCES = \
	src/lib/exshade.h src/lib/error.c src/lib/mem.h src/lib/mem.c \
	src/lib/dem.h src/lib/dem.c \
	src/lib/spacing.h src/lib/spacing.c \
	src/lib/normals.h src/lib/normals.c \
	src/lib/plan.h src/lib/plan.c \
	src/lib/shade.h src/lib/shade.c src/lib/shade_lambert.c src/lib/shade_cosine.c \
	src/lib/shade_toon.c src/lib/shade_exaggerated.c src/lib/shade_multidirectional.c \
	src/lib/shade_combined.c src/lib/shade_igor.c src/lib/shade_curvature.c \
	src/lib/shade_svf.c src/lib/shade_openness.c src/lib/shade_openness_negative.c \
	src/lib/shade_slope.c \
	src/lib/shade_texture.c \
	src/lib/grid.h src/lib/grid.c \
	src/lib/smooth.h src/lib/smooth.c src/lib/gauss.h src/lib/gauss.c \
	src/lib/convolve_variant.h src/lib/smooth_exact.c \
	src/lib/smooth_pyramid.h src/lib/smooth_pyramid.c \
	src/lib/tiles.h src/lib/tiles.c src/lib/team.h src/lib/team.c \
	src/lib/render.h src/lib/render.c src/lib/render_parts.h \
	src/lib/render_plan.c src/lib/render_single.c src/lib/render_multiscale.c \
	src/lib/render_stack.c \
	src/lib/region.h src/lib/region.c src/lib/prefetch.h src/lib/prefetch.c \
	src/lib/output.h src/lib/output.c src/lib/exr.h src/lib/exr.c \
	src/lib/colormap.h src/lib/colormap.c src/lib/colormap2d.h src/lib/colormap2d.c \
	src/lib/compose.h src/lib/compose.c src/lib/attention.h src/lib/attention.c \
	src/lib/principal.h src/lib/principal.c src/lib/overview.h src/lib/overview.c \
	src/lib/timing.h src/lib/timing.c \
	src/lib/horizon.h src/lib/horizon.c src/lib/stretch.h src/lib/stretch.c \
	src/lib/blend.h src/lib/blend.c src/lib/aerial.h src/lib/aerial.c \
	src/lib/texture.h src/lib/texture.c \
	src/lib/texture_transform.h src/lib/texture_transform.c \
	src/lib/texture_fill.h src/lib/texture_fill.c \
	src/lib/texture_tiles.c src/lib/texture_run.h src/lib/texture_run.c \
	src/lib/webmerc.h src/lib/webmerc.c src/lib/zoomdem.h src/lib/zoomdem.c \
	src/lib/tileimage.h src/lib/tileimage.c src/lib/mbtiles.h src/lib/mbtiles.c \
	src/lib/xyzdir.h src/lib/xyzdir.c src/lib/tileout.h src/lib/tileout.c \
	src/lib/tileblocks.h src/lib/tileblocks.c src/lib/tilecut.h src/lib/tilecut.c

# The command line front end (src/cli): the only code that prints.
bin_PROGRAMS = exshade
exshade_CPPFLAGS = $(AM_CPPFLAGS) -I$(top_srcdir)/src/cli
exshade_SOURCES = src/cli/main.c src/cli/opt.h src/cli/opt.c \
	src/cli/opt_table.h src/cli/opt_table.c src/cli/opt_value.c \
	src/cli/msg.h src/cli/msg.c \
	src/cli/explain.h src/cli/explain.c src/cli/colours.h src/cli/colours.c \
	src/cli/tune.h src/cli/tune.c src/cli/job.h src/cli/job.c \
	src/cli/interrupt.h src/cli/interrupt.c src/cli/pyramid.h src/cli/pyramid.c
nodist_exshade_SOURCES = src/cli/tune_files.c
exshade_LDADD = $(CORE_LIBS)

# The tuning page (--tune): its HTML, script and shaders are files of
# tune/, built into exshade as C strings by tune/embed.awk.
TUNE_FILES = $(srcdir)/tune/page.html $(srcdir)/tune/tune.js \
	$(srcdir)/tune/quad.glsl $(srcdir)/tune/shade.glsl \
	$(srcdir)/tune/colour.glsl
src/cli/tune_files.c: $(TUNE_FILES) $(srcdir)/tune/embed.awk
	$(AM_V_GEN)$(MKDIR_P) src/cli && \
	$(AWK) -f $(srcdir)/tune/embed.awk $(TUNE_FILES) > $@-t && mv $@-t $@
CLEANFILES = src/cli/tune_files.c
EXTRA_DIST = $(TUNE_FILES) tune/embed.awk tune/README.md

dist_man_MANS = man/exshade.1

# The shipped sample: generated, not committed as a binary.
noinst_PROGRAMS = samples/make-sample
samples_make_sample_SOURCES = samples/make-sample.c
samples_make_sample_LDADD = $(GDAL_LIBS) -lm
noinst_DATA = samples/radial-hill.tif
samples/radial-hill.tif: samples/make-sample$(EXEEXT)
	$(AM_V_GEN)samples/make-sample$(EXEEXT) radial-hill $@
CLEANFILES += samples/radial-hill.tif

EXTRA_DIST += COPYING README.md samples/README.md

include tests/Makefile.inc
include tests/recipe.mk
include qgis/Makefile.inc
include debian/Makefile.inc

# Benchmarks: speed and memory as ratios to gdaldem, never in make check.
# Each writes its table into doc/benchmarks.md (tests/bench/markdown.sh).
bench: all $(check_PROGRAMS)
	$(srcdir)/tests/bench/targets
	$(srcdir)/tests/bench/accuracy
	$(srcdir)/tests/bench/scale
	$(srcdir)/tests/bench/effects
	$(srcdir)/tests/bench/tune
	$(srcdir)/tests/bench/ground
	$(srcdir)/tests/bench/rvt
	$(srcdir)/tests/bench/texture
	$(srcdir)/tests/bench/tiles
.PHONY: bench
EXTRA_DIST += tests/bench/accuracy tests/bench/scale tests/bench/effects \
	tests/bench/tune tests/bench/targets tests/bench/machine.sh tests/bench/ground tests/bench/bitexact \
	tests/bench/markdown.sh tests/bench/rvt tests/bench/texture tests/bench/tiles doc/benchmarks.md \
	doc/pictures.sh doc/tint-jacksboro.txt

# The CLI tests with exshade under valgrind's memcheck (slow: about
# 20 times the plain run).  Build without --enable-asan first: the two
# do not mix.
check-valgrind: all $(check_PROGRAMS)
	$(MAKE) $(AM_MAKEFLAGS) check TESTS="$(CLI_TESTS)" \
		EXSHADE=$(abs_top_srcdir)/tests/valgrind-exshade
.PHONY: check-valgrind
EXTRA_DIST += tests/valgrind-exshade tests/valgrind.supp tests/valgrind-features

# ThreadSanitizer: `make check-tsan` builds exshade a second time, with
# clang -fsanitize=thread and clang's OpenMP runtime (libomp, whose tool
# interface lets TSan's OpenMP support, archer, see the barriers that
# libgomp hides), into tests/tsan/, and runs the threaded CLI tests with it:
# tiles and halos, -j, the read-ahead thread, the fall-back to exact, every
# output format (GeoTIFF, COG, PNG, EXR, AAIGrid, pipes).  No target_clones
# there (their resolvers run before TSan is set up): the clones are GCC-only
# already (see the HOT macros).  Needs clang, libomp-14-dev and
# libclang-rt-14-dev (Debian 12).
TSAN_CC = clang
TSAN_FLAGS = -g -O1 -fsanitize=thread -fopenmp -fno-omit-frame-pointer -std=c11 \
	-D_GNU_SOURCE -DPACKAGE_VERSION='"$(PACKAGE_VERSION)"' -I$(top_srcdir)/src/lib -I$(top_srcdir)/src/cli \
	-fno-math-errno -fno-trapping-math -ffp-contract=off \
	$(GDAL_CFLAGS) $(PROJ_CFLAGS) $(OPENEXR_CFLAGS) $(FFTW_CFLAGS) $(SQLITE_CFLAGS)
TSAN_TESTS = tests/cli_threaded.sh tests/cli_georef.sh tests/cli_pipes.sh
tests/tsan/exshade: $(libexshade_a_SOURCES) $(exshade_SOURCES) $(nodist_exshade_SOURCES)
	@mkdir -p tests/tsan
	$(AM_V_CC)$(TSAN_CC) $(TSAN_FLAGS) -o $@ \
		$(addprefix $(srcdir)/,$(filter %.c,$(libexshade_a_SOURCES) $(exshade_SOURCES))) \
		$(nodist_exshade_SOURCES) \
		$(GDAL_LIBS) $(PROJ_LIBS) $(OPENEXR_LIBS) $(FFTW_LIBS) $(SQLITE_LIBS) -lm
check-tsan: all $(check_PROGRAMS) tests/tsan/exshade
	@archer="$$($(TSAN_CC) -print-resource-dir)/../../libarcher.so"; \
	test -f "$$archer" || { echo "check-tsan: $$archer not found (install libomp-14-dev)"; exit 1; }; \
	echo "check-tsan: archer is $$archer"; \
	ARCHER_OPTIONS=verbose=1 SRCDIR=$(abs_top_srcdir) ARCHER_LIB="$$archer" \
		TSAN_EXSHADE=tests/tsan/exshade $(srcdir)/tests/tsan-exshade -q \
		$(abs_top_builddir)/samples/radial-hill.tif tests/tsan/probe.tif > tests/tsan/probe.err 2>&1 \
		&& grep -q 'Archer detected OpenMP application with TSan' tests/tsan/probe.err || \
		{ echo "check-tsan: the probe run failed or archer was not loaded:"; \
		  cat tests/tsan/probe.err; exit 1; }; \
	$(MAKE) $(AM_MAKEFLAGS) check TESTS="$(TSAN_TESTS)" \
		EXSHADE=$(abs_top_srcdir)/tests/tsan-exshade \
		TSAN_EXSHADE=$(abs_top_builddir)/tests/tsan/exshade ARCHER_LIB="$$archer"
.PHONY: check-tsan
EXTRA_DIST += tests/tsan-exshade tests/tsan.supp
CLEANFILES += tests/tsan/exshade tests/tsan/probe.tif tests/tsan/probe.err

# Fuzzing (libFuzzer, clang): `make fuzz` builds the targets of tests/fuzz
# with ASan and UBSan and runs each for FUZZ_SECONDS (seeds in
# tests/fuzz/corpus, copied to a scratch corpus so the repository's stay
# as they are).  Render seeds are made here: small rasters of text-free
# bytes would be opaque binaries in the repository.
FUZZ_SECONDS = 60
FUZZ_CC = clang
FUZZ_FLAGS = -g -O1 -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined \
	-D_GNU_SOURCE -DPACKAGE_VERSION='"$(PACKAGE_VERSION)"' -I$(top_srcdir)/src/lib -I$(top_srcdir)/src/cli \
	$(GDAL_CFLAGS) -Wno-unknown-pragmas
FUZZ_CORE = src/lib/error.c src/lib/mem.c src/lib/normals.c src/lib/plan.c \
	src/lib/shade.c src/lib/shade_lambert.c src/lib/shade_cosine.c \
	src/lib/shade_toon.c src/lib/shade_exaggerated.c \
	src/lib/shade_multidirectional.c src/lib/shade_combined.c \
	src/lib/shade_igor.c src/lib/shade_curvature.c src/lib/shade_svf.c \
	src/lib/shade_openness.c src/lib/shade_openness_negative.c \
	src/lib/shade_slope.c src/lib/grid.c \
	src/lib/smooth.c src/lib/gauss.c src/lib/smooth_exact.c \
	src/lib/smooth_pyramid.c src/lib/tiles.c src/lib/team.c \
	src/lib/render.c src/lib/render_plan.c src/lib/render_single.c \
	src/lib/render_multiscale.c src/lib/render_stack.c src/lib/region.c \
	src/lib/prefetch.c src/lib/attention.c src/lib/principal.c src/lib/timing.c \
	src/lib/horizon.c src/lib/stretch.c src/lib/blend.c src/lib/aerial.c \
	src/lib/shade_texture.c src/lib/texture.c src/lib/texture_transform.c \
	src/lib/texture_fill.c src/lib/texture_tiles.c src/lib/texture_run.c
fuzz:
	mkdir -p tests/fuzz/bin tests/fuzz/run/options tests/fuzz/run/render \
		tests/fuzz/run/colormap
	$(FUZZ_CC) $(FUZZ_FLAGS) -o tests/fuzz/bin/fuzz_options \
		$(srcdir)/tests/fuzz/fuzz_options.c $(srcdir)/src/cli/opt.c \
		$(srcdir)/src/cli/opt_table.c $(srcdir)/src/cli/opt_value.c $(srcdir)/src/cli/msg.c \
		$(addprefix $(srcdir)/,$(FUZZ_CORE)) $(GDAL_LIBS) $(FFTW_LIBS) -lm
	$(FUZZ_CC) $(FUZZ_FLAGS) -o tests/fuzz/bin/fuzz_render \
		$(srcdir)/tests/fuzz/fuzz_render.c $(addprefix $(srcdir)/,$(FUZZ_CORE)) \
		$(GDAL_LIBS) $(FFTW_LIBS) -lm
	$(FUZZ_CC) $(FUZZ_FLAGS) -o tests/fuzz/bin/fuzz_colormap \
		$(srcdir)/tests/fuzz/fuzz_colormap.c $(srcdir)/src/lib/colormap.c \
		$(srcdir)/src/lib/error.c -lm
	cp $(srcdir)/tests/fuzz/corpus/options/* tests/fuzz/run/options/
	cp $(srcdir)/tests/fuzz/corpus/colormap/* tests/fuzz/run/colormap/
	cp $(srcdir)/tests/fuzz/corpus/render/* tests/fuzz/run/render/
	for i in 0 1 2 3 4 5 6 7; do \
		awk -v s=$$i 'BEGIN { srand(s); for (k = 0; k < 16 + 4 * 64; k++) printf "%c", int(rand() * 256) }' \
			> tests/fuzz/run/render/seed$$i; done
	tests/fuzz/bin/fuzz_options -max_total_time=$(FUZZ_SECONDS) -print_final_stats=1 \
		-close_fd_mask=3 tests/fuzz/run/options
	tests/fuzz/bin/fuzz_render -max_total_time=$(FUZZ_SECONDS) -print_final_stats=1 \
		tests/fuzz/run/render
	tests/fuzz/bin/fuzz_colormap -max_total_time=$(FUZZ_SECONDS) -print_final_stats=1 \
		tests/fuzz/run/colormap
.PHONY: fuzz
EXTRA_DIST += tests/fuzz/fuzz_options.c tests/fuzz/fuzz_render.c \
	tests/fuzz/fuzz_colormap.c tests/fuzz/corpus
