AC_PREREQ([2.69])
AC_INIT([exshade], [0.2.0], [], [exshade])
AC_CONFIG_SRCDIR([src/cli/main.c])
AC_CONFIG_AUX_DIR([build-aux])
AC_CONFIG_MACRO_DIR([m4])
AM_INIT_AUTOMAKE([foreign subdir-objects -Wall -Werror parallel-tests color-tests])
AM_SILENT_RULES([yes])

AC_PROG_CC
AM_PROG_AR
AC_PROG_RANLIB
PKG_PROG_PKG_CONFIG

AS_IF([test "x$ac_cv_prog_cc_c11" = xno],
      [AC_MSG_ERROR([a C11 compiler is required])])

# The libraries exshade is built on, all found through pkg-config.
PKG_CHECK_MODULES([GDAL], [gdal >= 3.0], [],
  [AC_MSG_ERROR([GDAL (C API) not found: install libgdal-dev (Debian) or set PKG_CONFIG_PATH])])
PKG_CHECK_MODULES([PROJ], [proj >= 6.0], [],
  [AC_MSG_ERROR([PROJ (for GeographicLib's geodesic.h) not found: install libproj-dev (Debian)])])
PKG_CHECK_MODULES([OPENEXR], [OpenEXR >= 3.1], [],
  [AC_MSG_ERROR([OpenEXR >= 3.1 (C core, openexr.h) not found: install libopenexr-dev (Debian)])])
# FFTW's DCTs (REDFT10 / REDFT01) in double for texture shading (as Brown's
# texture computes them, on float rows); the transforms are parallelised
# by exshade itself over rows and columns, so neither fftw3_threads nor
# fftw3_omp is linked.
PKG_CHECK_MODULES([FFTW], [fftw3 >= 3.3], [],
  [AC_MSG_ERROR([FFTW 3 (fftw3, double precision) not found: install libfftw3-dev (Debian)])])
# MBTiles, the web map tiles' file, is an SQLite database.
PKG_CHECK_MODULES([SQLITE], [sqlite3], [],
  [AC_MSG_ERROR([SQLite 3 (sqlite3.h, for MBTiles) not found: install libsqlite3-dev (Debian)])])

# geodesic.h ships with PROJ; make sure it is really there.
save_CPPFLAGS=$CPPFLAGS
CPPFLAGS="$CPPFLAGS $PROJ_CFLAGS"
AC_CHECK_HEADER([geodesic.h], [],
  [AC_MSG_ERROR([geodesic.h (GeographicLib's C routines, installed by PROJ) not found])])
CPPFLAGS="$CPPFLAGS $OPENEXR_CFLAGS"
AC_CHECK_HEADER([openexr.h], [],
  [AC_MSG_ERROR([openexr.h (OpenEXR's C core) not found: OpenEXR >= 3.1 is required])])
CPPFLAGS=$save_CPPFLAGS

AC_OPENMP

# EXSHADE_CFLAG(FLAG): append FLAG to OPT_CFLAGS if $CC accepts it.  A flag
# one compiler lacks is then left out rather than failing the build (clang
# has no -fvect-cost-model); -Werror because clang only warns on some
# unknown -f options.
AC_DEFUN([EXSHADE_CFLAG], [
  AS_VAR_PUSHDEF([cache], [exshade_cv_cflag_$1])
  AC_CACHE_CHECK([whether $CC accepts $1], [cache], [
    save_CFLAGS=$CFLAGS
    CFLAGS="$CFLAGS -Werror $1"
    AC_COMPILE_IFELSE([AC_LANG_PROGRAM([], [])],
      [AS_VAR_SET([cache], [yes])], [AS_VAR_SET([cache], [no])])
    CFLAGS=$save_CFLAGS])
  AS_VAR_IF([cache], [yes], [OPT_CFLAGS="$OPT_CFLAGS $1"])
  AS_VAR_POPDEF([cache])
])
# Inner loops are written to vectorise: ask for it at -O2 too, and let
# sqrtf be an instruction (no errno) and selects be blends (exshade never
# reads floating-point exception flags).  No contraction into FMA: the
# AVX2/AVX-512 clones must give the floats of the default one (GCC already
# does this in ISO C mode; clang contracts within an expression unless told).
OPT_CFLAGS=
EXSHADE_CFLAG([-ftree-vectorize])
EXSHADE_CFLAG([-fvect-cost-model=dynamic])
EXSHADE_CFLAG([-fno-math-errno])
EXSHADE_CFLAG([-fno-trapping-math])
EXSHADE_CFLAG([-ffp-contract=off])
AC_SUBST([OPT_CFLAGS])
AC_CHECK_LIB([m], [sqrt])

AC_ARG_ENABLE([asan],
  [AS_HELP_STRING([--enable-asan], [build with AddressSanitizer])],
  [], [enable_asan=no])
AC_ARG_ENABLE([ubsan],
  [AS_HELP_STRING([--enable-ubsan], [build with UndefinedBehaviorSanitizer])],
  [], [enable_ubsan=no])
SAN_FLAGS=
AS_IF([test "x$enable_asan" = xyes], [SAN_FLAGS="$SAN_FLAGS -fsanitize=address"])
AS_IF([test "x$enable_ubsan" = xyes],
      [SAN_FLAGS="$SAN_FLAGS -fsanitize=undefined,float-cast-overflow -fno-sanitize-recover=undefined,float-cast-overflow"])
AS_IF([test -n "$SAN_FLAGS"], [SAN_FLAGS="$SAN_FLAGS -fno-omit-frame-pointer -g"])
AC_SUBST([SAN_FLAGS])

AC_CONFIG_FILES([Makefile])
AC_OUTPUT

AC_MSG_NOTICE([
  exshade $PACKAGE_VERSION
  compiler:   $CC $CFLAGS
  opt flags: $OPT_CFLAGS
  GDAL:       $GDAL_LIBS
  PROJ:       $PROJ_LIBS
  OpenEXR:    $OPENEXR_LIBS
  FFTW:       $FFTW_LIBS
  SQLite:     $SQLITE_LIBS
  OpenMP:     ${OPENMP_CFLAGS:-no}
  sanitizers: ${SAN_FLAGS:-none}
])
