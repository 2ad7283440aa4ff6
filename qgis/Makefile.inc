# The QGIS Processing provider (qgis/exshade, a Python plugin), installed
# where Debian's QGIS finds system plugins ($(datadir)/qgis/python/plugins:
# /usr/share/... with --prefix=/usr, as the Debian package builds;
# `make install qgisplugindir=DIR` puts it elsewhere), its zip for QGIS's
# "Install from ZIP", and its tests.
qgisplugindir = $(datadir)/qgis/python/plugins/exshade
dist_qgisplugin_DATA = qgis/exshade/metadata.txt \
	qgis/exshade/icon.svg qgis/exshade/__init__.py qgis/exshade/plugin.py \
	qgis/exshade/provider.py qgis/exshade/executable.py qgis/exshade/options.py \
	qgis/exshade/runner.py qgis/exshade/algorithm.py qgis/exshade/shade.py \
	qgis/exshade/colour2d.py qgis/exshade/tint.py qgis/exshade/svf.py \
	qgis/exshade/openness.py qgis/exshade/slope.py qgis/exshade/layered.py \
	qgis/exshade/texture.py \
	qgis/exshade/tiles.py

QGIS_ZIP = exshade-qgis-$(PACKAGE_VERSION).zip
qgis-plugin: $(QGIS_ZIP)
# The licence goes in the zip (QGIS's plugin repository wants it), not in
# the system plugin (the package has its copyright file).
QGIS_ZIP_FILES = $(dist_qgisplugin_DATA) qgis/exshade/LICENSE
$(QGIS_ZIP): $(QGIS_ZIP_FILES)
	$(AM_V_GEN)rm -rf qgis-zip && $(MKDIR_P) qgis-zip/exshade && \
	for f in $(QGIS_ZIP_FILES); do cp $(srcdir)/$$f qgis-zip/exshade/ || exit 1; done && \
	(cd qgis-zip && python3 -m zipfile -c ../$@.tmp exshade) && \
	mv $@.tmp $@ && rm -rf qgis-zip
.PHONY: qgis-plugin
CLEANFILES += $(QGIS_ZIP)

QGIS_TESTS = tests/qgis_options.sh tests/qgis_runner.sh tests/qgis_provider.sh tests/qgis_cancel.sh
TESTS += $(QGIS_TESTS)
EXTRA_DIST += qgis/exshade/LICENSE $(QGIS_TESTS) qgis/tests/qgis-env.sh qgis/tests/samepixels.py \
	qgis/tests/options_sync.py qgis/tests/runner_test.py qgis/tests/cancel.py qgis/tests/screenshot.py
EXTRA_DIST += qgis/Makefile.inc
