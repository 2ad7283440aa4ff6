#!/bin/sh
# The QGIS plugin's options table in step with exshade: flags, defaults and
# lists of names as `exshade --help` gives them (qgis/tests/options_sync.py;
# plain Python, no QGIS needed).
. "$SRCDIR/tests/lib.sh"
export PYTHONDONTWRITEBYTECODE=1
PY=$(command -v /usr/bin/python3 || command -v python3) || {
	echo "SKIP: python3 is needed"; exit 77; }
"$PY" "$SRCDIR/qgis/tests/options_sync.py" "$EXSHADE_REAL" "$SRCDIR"
