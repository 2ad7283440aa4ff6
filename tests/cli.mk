# CLI and reference tests (tests/*.sh and their helper programs).
check_PROGRAMS += tests/rastercmp tests/ref_exaggerated tests/ref_relief \
	tests/zoomdem_tool tests/tiles_tool
tests_rastercmp_SOURCES = tests/rastercmp.c
tests_rastercmp_LDADD = $(GDAL_LIBS) -lm
tests_ref_exaggerated_SOURCES = tests/ref_exaggerated.c
tests_ref_exaggerated_LDADD = $(GDAL_LIBS) $(PROJ_LIBS) -lm
tests_ref_relief_SOURCES = tests/ref_relief.c tests/ref_svf.c tests/ref_svf.h
tests_ref_relief_LDADD = $(GDAL_LIBS) $(PROJ_LIBS) -lm
check_PROGRAMS += tests/texture_ref
tests_texture_ref_SOURCES = tests/texture_ref.c tests/ref_texture.c \
	tests/ref_texture.h
tests_texture_ref_LDADD = $(GDAL_LIBS) $(PROJ_LIBS) -lm
tests_zoomdem_tool_SOURCES = tests/zoomdem_tool.c
tests_zoomdem_tool_LDADD = $(CORE_LIBS)
tests_tiles_tool_SOURCES = tests/tiles_tool.c
tests_tiles_tool_LDADD = $(CORE_LIBS)

CLI_TESTS = tests/cli_errors.sh tests/cli_lambert.sh tests/cli_georef.sh \
	tests/cli_reference.sh tests/cli_explain.sh tests/cli_options.sh \
	tests/cli_tiles.sh tests/cli_pipes.sh tests/cli_hard.sh tests/cli_accuracy.sh \
	tests/cli_colour.sh tests/cli_peers.sh tests/cli_extensions.sh \
	tests/cli_curvature.sh tests/cli_tune.sh tests/cli_threaded.sh \
	tests/cli_ground.sh tests/cli_gdaldem.sh tests/cli_svf.sh tests/cli_slope.sh \
	tests/cli_layers.sh tests/cli_texture.sh tests/cli_webmap.sh \
	tests/cli_pyramid.sh
TESTS += $(CLI_TESTS)
# The library's own tools against their peers (no exshade run).
TOOL_TESTS = tests/cli_zoomdem.sh tests/cli_mbtiles.sh
TESTS += $(TOOL_TESTS)
EXTRA_DIST += $(CLI_TESTS) $(TOOL_TESTS) tests/lib.sh tests/tune_compare.py \
	tests/rvt_reference.py tests/tilecmp.py \
	tests/webmap/README.md tests/webmap/map.html tests/webmap/mosaic.py \
	tests/webmap/shot.py
check_DATA = samples/radial-hill.tif
