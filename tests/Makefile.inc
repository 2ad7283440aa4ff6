# Tests: run by `make check` through automake's parallel harness.  A test
# exits 0 to pass, 77 to skip (with the reason on stdout), anything else
# to fail.  Unit tests are C programs linking libexshade.a; CLI tests are
# shell scripts that run the built exshade.
TESTS =
check_PROGRAMS =
AM_TESTS_ENVIRONMENT = \
	EXSHADE=$${EXSHADE:-$(abs_top_builddir)/exshade}; export EXSHADE; \
	EXSHADE_REAL=$(abs_top_builddir)/exshade; export EXSHADE_REAL; \
	TOOLS=$(abs_top_builddir)/tests; export TOOLS; \
	SRCDIR=$(abs_top_srcdir); export SRCDIR; \
	SAMPLES=$(abs_top_builddir)/samples; export SAMPLES; \
	SHARED_DATA=$${SHARED_DATA:-$(abs_top_srcdir)/../shared/data}; export SHARED_DATA; \
	ASAN_OPTIONS=detect_leaks=0:$${ASAN_OPTIONS:-}; export ASAN_OPTIONS;

include tests/unit.mk
include tests/cli.mk
