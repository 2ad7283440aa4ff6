#!/bin/sh
# Pipelines: "-" as INPUT reads standard input, "-" as OUTPUT writes
# standard output, and a raster is never written to a terminal.
. "$SRCDIR/tests/lib.sh"
DEM=$SAMPLES/radial-hill.tif
"$EXSHADE" -q "$DEM" "$WORK/file.tif"

"$EXSHADE" -q - "$WORK/in.tif" < "$DEM" &&
	check "stdin to file = file to file" "$TOOLS/rastercmp" -g -m -e 0 "$WORK/file.tif" "$WORK/in.tif"
"$EXSHADE" -q "$DEM" - > "$WORK/out.tif" &&
	check "file to stdout (streamed GeoTIFF) = file to file" "$TOOLS/rastercmp" -g -m -e 0 "$WORK/file.tif" "$WORK/out.tif"
# A streamed GeoTIFF with a small --mem-limit (a small block cache): GDAL
# needs the cache to hold whole strips of a stream, which it cannot read
# back ("cannot write" before).  Widths that do not divide 256 (403 failed)
# and 1 or 3 bands.
gdal_translate -q -outsize 403 344 "$DEM" "$WORK/w403.tif"
"$EXSHADE" -q "$WORK/w403.tif" "$WORK/w403-file.tif"
"$EXSHADE" -q --mem-limit 16M "$WORK/w403.tif" - > "$WORK/w403-out.tif" &&
	check "stdout with --mem-limit 16M = file to file" "$TOOLS/rastercmp" -g -m -e 0 "$WORK/w403-file.tif" "$WORK/w403-out.tif" ||
	bad "stdout with --mem-limit 16M failed"
"$EXSHADE" -q --colormap gooch "$WORK/w403.tif" "$WORK/w403-rgb.tif"
"$EXSHADE" -q --mem-limit 16M --colormap gooch "$WORK/w403.tif" - > "$WORK/w403-rgbout.tif" &&
	check "stdout RGB with --mem-limit 16M = file to file" "$TOOLS/rastercmp" -g -m -e 0 "$WORK/w403-rgb.tif" "$WORK/w403-rgbout.tif" ||
	bad "stdout RGB with --mem-limit 16M failed"
cat "$DEM" | "$EXSHADE" -q -m lambert - - | "$EXSHADE" -q -m cosine - "$WORK/chain.tif" &&
	check "stdin to stdout in a chain keeps the georeferencing" "$TOOLS/rastercmp" -g "$DEM" "$WORK/chain.tif"
"$EXSHADE" -q -of PNG "$DEM" - > "$WORK/out.png" &&
	check "PNG to stdout" "$TOOLS/rastercmp" -e 0 "$WORK/file.tif" "$WORK/out.png"
mkdir -p "$WORK/stage"
TMPDIR=$WORK/stage "$EXSHADE" -q "$DEM" - > "$WORK/out2.tif" &&
	[ -z "$(ls -A "$WORK/stage")" ] && ok "stdout: the stage in TMPDIR is removed" \
	|| bad "stdout left a stage in TMPDIR: $(ls -A "$WORK/stage")"
TMPDIR=$WORK/missing expect_error "stdout, TMPDIR missing" 1 "standard output: cannot create its stage in TMPDIR: .*missing/" -- -q "$DEM" -
expect_error "empty stdin" 1 "standard input: empty" -- -q - "$WORK/x.tif" < /dev/null
if command -v script > /dev/null; then
	script -qc "$EXSHADE -q $DEM -" /dev/null > "$WORK/tty" 2>&1 || true
	grep -q "^exshade: refusing to write a raster to a terminal" "$WORK/tty" &&
		ok "refuses to write a raster to a terminal" || { bad "wrote to a terminal"; cat "$WORK/tty"; }
else
	echo "note: script(1) absent, terminal case skipped"
fi
finish
