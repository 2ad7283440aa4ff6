# exshade: one non-recursive Makefile for the core library, the CLI, the
# sample generator, the tests and the benchmarks.
ACLOCAL_AMFLAGS = -I m4

# Inner loops are written to vectorise: ask for it at -O2 too, and let
# sqrtf be an instruction (no errno) and selects be blends (exshade never
# reads floating-point exception flags).
AM_CFLAGS = -std=c11 -Wall -Wextra -Wno-unused-parameter $(OPENMP_CFLAGS) \
	-ftree-vectorize -fvect-cost-model=dynamic -fno-math-errno -fno-trapping-math \
	$(SAN_FLAGS) $(GDAL_CFLAGS) $(PROJ_CFLAGS) $(OPENEXR_CFLAGS)
AM_CPPFLAGS = -D_GNU_SOURCE -I$(top_srcdir)/src
AM_LDFLAGS = $(OPENMP_CFLAGS) $(SAN_FLAGS)
CORE_LIBS = libexshade.a $(GDAL_LIBS) $(PROJ_LIBS) $(OPENEXR_LIBS) -lm

# The shading core: never prints, never exits, knows nothing of argv.
noinst_LIBRARIES = libexshade.a
libexshade_a_SOURCES = \
	src/exshade.h src/error.c src/mem.h src/mem.c \
	src/dem.h src/dem.c \
	src/spacing.h src/spacing.c \
	src/normals.h src/normals.c \
	src/plan.h src/plan.c \
	src/shade.h src/shade.c src/shade_lambert.c src/shade_cosine.c \
	src/shade_toon.c src/shade_exaggerated.c src/shade_multidirectional.c \
	src/shade_combined.c src/shade_igor.c src/shade_curvature.c \
	src/smooth.h src/smooth.c src/gauss.h src/gauss.c src/smooth_exact.c \
	src/smooth_pyramid.h src/smooth_pyramid.c \
	src/tiles.h src/tiles.c src/render.h src/render.c \
	src/output.h src/output.c src/exr.h src/exr.c \
	src/colormap.h src/colormap.c src/colormap2d.h src/colormap2d.c \
	src/compose.h src/compose.c src/attention.h src/attention.c \
	src/principal.h src/principal.c src/overview.h src/overview.c

# The command line front end.
bin_PROGRAMS = exshade
exshade_SOURCES = src/main.c src/opt.h src/opt.c src/msg.h src/msg.c \
	src/explain.h src/explain.c src/colours.h src/colours.c
exshade_LDADD = $(CORE_LIBS)

dist_man_MANS = man/exshade.1

# The shipped sample: generated, not committed as a binary.
noinst_PROGRAMS = samples/make-sample
samples_make_sample_SOURCES = samples/make-sample.c
samples_make_sample_LDADD = $(GDAL_LIBS) -lm
noinst_DATA = samples/radial-hill.tif
samples/radial-hill.tif: samples/make-sample$(EXEEXT)
	$(AM_V_GEN)samples/make-sample$(EXEEXT) radial-hill $@
CLEANFILES = samples/radial-hill.tif

EXTRA_DIST = COPYING README.md samples/README.md

include tests/Makefile.inc

# Benchmarks: speed and memory as ratios to gdaldem, never in make check.
bench: all $(check_PROGRAMS)
	$(srcdir)/tests/bench/accuracy
	$(srcdir)/tests/bench/scale
	$(srcdir)/tests/bench/effects
	$(srcdir)/tests/bench/ground
.PHONY: bench
EXTRA_DIST += tests/bench/accuracy tests/bench/scale tests/bench/effects \
	tests/bench/ground \
	doc/pictures.sh

# The CLI tests with exshade under valgrind's memcheck (slow: about
# 20 times the plain run).  Build without --enable-asan first: the two
# do not mix.
check-valgrind: all $(check_PROGRAMS)
	$(MAKE) $(AM_MAKEFLAGS) check TESTS="$(CLI_TESTS)" \
		EXSHADE=$(abs_top_srcdir)/tests/valgrind-exshade
.PHONY: check-valgrind
EXTRA_DIST += tests/valgrind-exshade tests/valgrind.supp tests/valgrind-features

# Fuzzing (libFuzzer, clang): `make fuzz` builds the targets of tests/fuzz
# with ASan and UBSan and runs each for FUZZ_SECONDS (seeds in
# tests/fuzz/corpus, copied to a scratch corpus so the repository's stay
# as they are).  Render seeds are made here: small rasters of text-free
# bytes would be opaque binaries in the repository.
FUZZ_SECONDS = 60
FUZZ_CC = clang
FUZZ_FLAGS = -g -O1 -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined \
	-D_GNU_SOURCE -DPACKAGE_VERSION='"$(PACKAGE_VERSION)"' -I$(top_srcdir)/src \
	$(GDAL_CFLAGS) -Wno-unknown-pragmas
FUZZ_CORE = src/error.c src/mem.c src/normals.c src/plan.c src/shade.c \
	src/shade_lambert.c src/shade_cosine.c src/shade_toon.c \
	src/shade_exaggerated.c src/shade_multidirectional.c src/shade_combined.c \
	src/shade_igor.c src/shade_curvature.c src/smooth.c src/gauss.c src/smooth_exact.c \
	src/smooth_pyramid.c src/tiles.c src/render.c src/attention.c src/principal.c
fuzz:
	mkdir -p tests/fuzz/bin tests/fuzz/run/options tests/fuzz/run/render \
		tests/fuzz/run/colormap
	$(FUZZ_CC) $(FUZZ_FLAGS) -o tests/fuzz/bin/fuzz_options \
		$(srcdir)/tests/fuzz/fuzz_options.c $(srcdir)/src/opt.c $(srcdir)/src/msg.c \
		$(addprefix $(srcdir)/,$(FUZZ_CORE)) $(GDAL_LIBS) -lm
	$(FUZZ_CC) $(FUZZ_FLAGS) -o tests/fuzz/bin/fuzz_render \
		$(srcdir)/tests/fuzz/fuzz_render.c $(addprefix $(srcdir)/,$(FUZZ_CORE)) \
		$(GDAL_LIBS) -lm
	$(FUZZ_CC) $(FUZZ_FLAGS) -o tests/fuzz/bin/fuzz_colormap \
		$(srcdir)/tests/fuzz/fuzz_colormap.c $(srcdir)/src/colormap.c \
		$(srcdir)/src/error.c -lm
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
