# The Debian packaging (dpkg-buildpackage -us -uc -b), in the tarball too.
EXTRA_DIST += debian/changelog debian/control debian/copyright debian/rules \
	debian/source/format debian/docs debian/tests/control debian/tests/render \
	debian/tests/qgis-plugin debian/exshade.lintian-overrides debian/Makefile.inc
