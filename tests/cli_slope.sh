#!/bin/sh
# -m slope -ot Float32 equals gdaldem slope -compute_edges on every pixel
# (Horn and -alg ZevenbergenThorne, -s), float for float; its Byte output
# is the tone 0..50 degrees inverted (steep dark).
. "$SRCDIR/tests/lib.sh"
command -v gdaldem > /dev/null || { echo "SKIP: gdaldem not installed"; exit 77; }

same_as_gdaldem() { # NAME DEM OPTIONS...
	local name=$1 dem=$2; shift 2
	"$EXSHADE" -q -m slope -ot Float32 "$@" "$dem" "$WORK/x.tif" &&
	gdaldem slope -q -compute_edges "$@" "$dem" "$WORK/g.tif" &&
	check "slope = gdaldem slope: $name $*" "$TOOLS/rastercmp" -g -m -e 0 "$WORK/g.tif" "$WORK/x.tif"
}

"$SAMPLES/make-sample" fractal "$WORK/fractal.tif" 101
for alg in Horn ZevenbergenThorne; do
	same_as_gdaldem "radial hill" "$SAMPLES/radial-hill.tif" -alg $alg
	same_as_gdaldem "fractal (Float32)" "$WORK/fractal.tif" -alg $alg
	same_as_gdaldem "fractal -s 0.3" "$WORK/fractal.tif" -alg $alg -s 0.3
done
# two columns (gdaldem computes no edges on a raster of one row or one
# column: exshade does, method.md 2)
gdal_translate -q -srcwin 7 0 2 101 "$WORK/fractal.tif" "$WORK/col.tif"
same_as_gdaldem "2 x 101" "$WORK/col.tif" -alg ZevenbergenThorne
same_as_gdaldem "2 x 101" "$WORK/col.tif"

if [ -d "$SHARED_DATA" ]; then
	D=$SHARED_DATA
	cp "$D/n43.tif" "$D/terra_elev_luxembourg.tif" "$D/olinda_dem_utm25s.tif" \
		"$D/volcano_maunga_whau.tif" "$D/N10W110.hgt" "$D/jacksboro_fault_dem.tif" "$WORK/"
	for alg in Horn ZevenbergenThorne; do
		same_as_gdaldem "olinda (UTM, Float32)" "$WORK/olinda_dem_utm25s.tif" -alg $alg
		same_as_gdaldem "n43" "$WORK/n43.tif" -s 111120 -alg $alg
		same_as_gdaldem "luxembourg (nodata)" "$WORK/terra_elev_luxembourg.tif" -s 111120 -alg $alg
		same_as_gdaldem "volcano (Float64, no CRS)" "$WORK/volcano_maunga_whau.tif" -alg $alg
		same_as_gdaldem "jacksboro" "$WORK/jacksboro_fault_dem.tif" -s 111120 -alg $alg
	done
	same_as_gdaldem "SRTM .hgt" "$WORK/N10W110.hgt" -s 111120
else
	echo "note: $SHARED_DATA absent, real-DEM cases skipped"
fi

# Tiles and threads; Byte is the tone, against the reference's.
"$EXSHADE" -q -m slope -j 1 "$WORK/fractal.tif" "$WORK/a.tif"
"$EXSHADE" -q -m slope -j 2 --mem-limit 16M -srcwin 10 20 60 70 "$WORK/fractal.tif" "$WORK/b.tif"
gdal_translate -q -srcwin 10 20 60 70 "$WORK/a.tif" "$WORK/a2.tif"
check "slope Byte: -srcwin -j 2 = the whole render" "$TOOLS/rastercmp" -g -e 0 "$WORK/a2.tif" "$WORK/b.tif"
"$TOOLS/ref_relief" -byte exshade slope "$WORK/fractal.tif" "$WORK/r.tif"
check "slope Byte = 1 + round(254 (1 - slope / 50)) within 1 level" \
	"$TOOLS/rastercmp" -m -e 1 "$WORK/r.tif" "$WORK/a.tif"
# gdaldem slope's -p (percent) is not taken: -p is exshade's --power.
expect_error "-p is --power, not gdaldem's percent" 2 "^exshade: -p: '.*' is not a number" -- -m slope -p "$WORK/fractal.tif" "$WORK/e.tif"
finish
