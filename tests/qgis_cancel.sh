#!/bin/sh
# The QGIS plugin from Python (qgis/tests/cancel.py): a run cancelled
# through QgsProcessingFeedback.cancel() ends exshade and leaves no output;
# a whole run's progress rises to 100 and its result loads as a raster
# layer.  On a synthetic 3000 x 3000 fractal DEM (skips without QGIS).
. "$SRCDIR/tests/lib.sh"
. "$SRCDIR/qgis/tests/qgis-env.sh"
"$TOOLS/../samples/make-sample" fractal "$WORK/fractal.tif" 3000
mkdir "$WORK/out"
"$QGIS_PYTHON" "$SRCDIR/qgis/tests/cancel.py" "$SRCDIR" "$WORK/fractal.tif" "$WORK/out"
