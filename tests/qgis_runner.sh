#!/bin/sh
# The QGIS plugin's runner without QGIS (qgis/tests/runner_test.py):
# exshade's progress and messages however stderr is cut, the error of a
# failing run, cancel by SIGTERM and by SIGKILL leaving no temporary.
. "$SRCDIR/tests/lib.sh"
export PYTHONDONTWRITEBYTECODE=1
PY=$(command -v /usr/bin/python3 || command -v python3) || {
	echo "SKIP: python3 is needed"; exit 77; }
"$PY" "$SRCDIR/qgis/tests/runner_test.py" "$SRCDIR"
