# Unit tests of the pure parts of the core (tests/unit_*.c).
UNIT_TESTS = tests/unit_normals tests/unit_spacing tests/unit_shade \
	tests/unit_render tests/unit_colormap tests/unit_exr tests/unit_compose \
	tests/unit_team tests/unit_horizon tests/unit_blend tests/unit_texture \
	tests/unit_webmerc tests/unit_mbtiles tests/unit_tilecut
TESTS += $(UNIT_TESTS)
check_PROGRAMS += $(UNIT_TESTS)

tests_unit_normals_SOURCES = tests/unit_normals.c tests/unit.h
tests_unit_normals_LDADD = $(CORE_LIBS)
tests_unit_spacing_SOURCES = tests/unit_spacing.c tests/unit.h
tests_unit_spacing_LDADD = $(CORE_LIBS)
tests_unit_shade_SOURCES = tests/unit_shade.c tests/unit.h
tests_unit_shade_LDADD = $(CORE_LIBS)
tests_unit_render_SOURCES = tests/unit_render.c tests/unit.h
tests_unit_render_LDADD = $(CORE_LIBS)
tests_unit_colormap_SOURCES = tests/unit_colormap.c tests/unit.h
tests_unit_colormap_LDADD = $(CORE_LIBS)
tests_unit_exr_SOURCES = tests/unit_exr.c tests/unit.h
tests_unit_exr_LDADD = $(CORE_LIBS)
tests_unit_compose_SOURCES = tests/unit_compose.c tests/unit.h
tests_unit_compose_LDADD = $(CORE_LIBS)
tests_unit_team_SOURCES = tests/unit_team.c tests/unit.h
tests_unit_team_LDADD = $(CORE_LIBS)

tests_unit_horizon_SOURCES = tests/unit_horizon.c tests/unit.h \
	tests/ref_svf.c tests/ref_svf.h
tests_unit_horizon_LDADD = $(CORE_LIBS)
tests_unit_blend_SOURCES = tests/unit_blend.c tests/unit.h
tests_unit_blend_LDADD = $(CORE_LIBS)
tests_unit_texture_SOURCES = tests/unit_texture.c tests/ref_texture.c \
	tests/ref_texture.h tests/unit.h
tests_unit_texture_LDADD = $(CORE_LIBS)
tests_unit_webmerc_SOURCES = tests/unit_webmerc.c tests/unit.h
tests_unit_webmerc_LDADD = $(CORE_LIBS)
tests_unit_mbtiles_SOURCES = tests/unit_mbtiles.c tests/unit.h
tests_unit_mbtiles_LDADD = $(CORE_LIBS)
tests_unit_tilecut_SOURCES = tests/unit_tilecut.c tests/unit.h
tests_unit_tilecut_LDADD = $(CORE_LIBS)
