#!/bin/sh
# Seamless tiles: a 3 x 3 grid of -srcwin windows (sizes not multiples of
# anything) mosaicked with gdalbuildvrt reproduces the single render bit
# for bit, for every --smooth; so do small --mem-limit tilings and any
# number of threads.
. "$SRCDIR/tests/lib.sh"

# mosaic_equals NAME DEM OPTIONS...
mosaic_equals() {
	local name=$1 dem=$2; shift 2
	local w h
	w=$(gdalinfo "$dem" | sed -n 's/^Size is \([0-9]*\), \([0-9]*\)/\1/p')
	h=$(gdalinfo "$dem" | sed -n 's/^Size is \([0-9]*\), \([0-9]*\)/\2/p')
	"$EXSHADE" -q "$@" "$dem" "$WORK/whole.tif" || { bad "$name: whole render failed"; return; }
	rm -f "$WORK"/tile-*.tif
	# cuts at 0, ~0.34 and ~0.67 of each side, off any power of two
	local xs="0 $((w * 34 / 100 + 1)) $((w * 67 / 100 - 1)) $w"
	local ys="0 $((h * 33 / 100 - 1)) $((h * 68 / 100 + 1)) $h"
	local i=0 j x0 x1 y0 y1
	set -- "$@"
	for yi in 1 2 3; do
		y0=$(echo $ys | cut -d' ' -f$yi); y1=$(echo $ys | cut -d' ' -f$((yi + 1)))
		for xi in 1 2 3; do
			x0=$(echo $xs | cut -d' ' -f$xi); x1=$(echo $xs | cut -d' ' -f$((xi + 1)))
			"$EXSHADE" -q "$@" -srcwin $x0 $y0 $((x1 - x0)) $((y1 - y0)) "$dem" \
				"$WORK/tile-$yi$xi.tif" || { bad "$name: tile $yi$xi failed"; return; }
		done
	done
	gdalbuildvrt -q "$WORK/mosaic.vrt" "$WORK"/tile-*.tif
	check "$name: 3x3 -srcwin mosaic = whole render, bit for bit ($*)" \
		"$TOOLS/rastercmp" -g -m -e 0 "$WORK/whole.tif" "$WORK/mosaic.vrt"
}

# tiled_equals NAME DEM OPTIONS...: --mem-limit 16M (many tiles) and
# threads 1 and 2 give the same file values as one tile.
tiled_equals() {
	local name=$1 dem=$2; shift 2
	"$EXSHADE" -q "$@" --mem-limit 4G --threads 1 "$dem" "$WORK/one.tif"
	"$EXSHADE" -q "$@" --mem-limit 16M --threads 2 "$dem" "$WORK/many.tif"
	"$EXSHADE" --explain "$@" --mem-limit 16M "$dem" | grep '^tiles' > "$WORK/plan"
	check "$name: --mem-limit 16M, 2 threads ($(cat "$WORK/plan" | tr -s ' ')) = one tile, 1 thread ($*)" \
		"$TOOLS/rastercmp" -g -m -e 0 "$WORK/one.tif" "$WORK/many.tif"
}

"$TOOLS/../samples/make-sample" fractal "$WORK/fractal.tif" 1500
for sm in pyramid exact; do
	mosaic_equals "radial hill" "$SAMPLES/radial-hill.tif" --smooth $sm
done
mosaic_equals "radial hill, lambert" "$SAMPLES/radial-hill.tif" -m lambert
mosaic_equals "fractal 1500, b=11, Float32" "$WORK/fractal.tif" -n 11 -ot Float32
tiled_equals "fractal 1500, b=11" "$WORK/fractal.tif" -n 11 -ot Float32
# few scales: all at full resolution, each blurred from the one before,
# so the halo is the sum of their increments' reach (b = 4 had a halo
# 8 px short and its tiles differed by 1e-6)
for b in 2 3 4 5 6 7; do
	tiled_equals "fractal 1500, b=$b" "$WORK/fractal.tif" -n $b -ot Float32
done
tiled_equals "fractal 1500, b=9, exact" "$WORK/fractal.tif" -n 9 --smooth exact -ot Float32
# --principal's lights read the next scale one cell around each core cell
# (that ring was once left unmade: stale memory, different per tiling)
tiled_equals "fractal 1500, b=9, --principal 2" "$WORK/fractal.tif" -n 9 --principal 2 -ot Float32
tiled_equals "fractal 1500, b=5, --principal 2, exact" "$WORK/fractal.tif" -n 5 --principal 2 --smooth exact -ot Float32
mosaic_equals "fractal 1500, b=9, --principal 2" "$WORK/fractal.tif" -n 9 --principal 2 -ot Float32
# round on the ground (method.md 3b): a raster in degrees at 70-71 N,
# widths per row and per direction, and one whose last row is the pole
gdal_translate -q -a_srs EPSG:4326 -a_ullr 30 71 31.25 69.75 "$WORK/fractal.tif" "$WORK/f70.tif"
gdal_translate -q -a_srs EPSG:4326 -a_ullr 0 -77.5 25 -90 "$WORK/fractal.tif" "$WORK/pole.tif"
for sm in pyramid exact; do
	mosaic_equals "fractal 1500 at 70 N, $sm" "$WORK/f70.tif" -n 11 --smooth $sm -ot Float32
	tiled_equals "fractal 1500 at 70 N, b=11, $sm" "$WORK/f70.tif" -n 11 --smooth $sm -ot Float32
done
tiled_equals "fractal 1500 at 70 N, b=5 (full resolution, chained)" "$WORK/f70.tif" -n 5 -ot Float32
tiled_equals "fractal 1500 at 70 N, b=5, --principal 2" "$WORK/f70.tif" -n 5 --principal 2 -ot Float32
tiled_equals "fractal 1500 to the pole, b=11" "$WORK/pole.tif" -n 11 -ot Float32
mosaic_equals "fractal 1500 to the pole, b=10, 200m" "$WORK/pole.tif" -n 10 --sigma 200m -ot Float32
# Output layouts.  GeoTIFF is tiled 256 x 256 by default and tiles are
# cut on its blocks (written as they come); a striped one gets bands of
# whole rows; odd blocks are followed; COG goes through a tiled stage.
block() { gdalinfo "$1" | sed -n 's/.*Block=\([0-9]*x[0-9]*\).*/\1/p' | head -1; }
"$EXSHADE" -q -n 7 -ot Float32 "$WORK/fractal.tif" "$WORK/default.tif"
[ "$(block "$WORK/default.tif")" = 256x256 ] && ok "GeoTIFF output is tiled 256 x 256 by default" \
	|| bad "default GeoTIFF blocks are $(block "$WORK/default.tif")"
"$EXSHADE" --explain -n 7 --mem-limit 16M "$WORK/fractal.tif" | grep '^tiles' > "$WORK/plan"
grep -q ' of 256 x 256,' "$WORK/plan" && ok "tiles are cut on the output's blocks ($(tr -s ' ' < "$WORK/plan"))" \
	|| bad "tiles not on the blocks: $(cat "$WORK/plan")"
"$EXSHADE" --explain -n 7 --mem-limit 16M -co TILED=YES -co BLOCKXSIZE=48 -co BLOCKYSIZE=80 "$WORK/fractal.tif" |
	grep '^tiles' > "$WORK/plan"
core=$(sed -n 's/.* of \([0-9]*\) x \([0-9]*\),.*/\1 \2/p' "$WORK/plan")
[ $(( ${core% *} % 48 )) -eq 0 ] && [ $(( ${core#* } % 80 )) -eq 0 ] &&
	ok "tiles follow 48 x 80 blocks ($(tr -s ' ' < "$WORK/plan"))" || bad "tiles $core not on 48 x 80 blocks"
tiled_equals "fractal 1500, b=7, striped output" "$WORK/fractal.tif" -n 7 -ot Float32 -co TILED=NO
[ "$(block "$WORK/many.tif")" = 1500x1 ] && ok "-co TILED=NO writes strips" || bad "TILED=NO blocks $(block "$WORK/many.tif")"
check "striped output = tiled output" "$TOOLS/rastercmp" -g -m -e 0 "$WORK/default.tif" "$WORK/many.tif"
tiled_equals "fractal 1500, b=7, 48 x 80 blocks" "$WORK/fractal.tif" -n 7 -ot Float32 -co TILED=YES -co BLOCKXSIZE=48 -co BLOCKYSIZE=80
check "48 x 80 blocks = default blocks" "$TOOLS/rastercmp" -g -m -e 0 "$WORK/default.tif" "$WORK/many.tif"
mkdir -p "$WORK/cog"
"$EXSHADE" -q -n 7 -ot Float32 -of COG --mem-limit 16M "$WORK/fractal.tif" "$WORK/cog/out.tif" &&
	check "COG (through a tiled stage, many tiles) = GeoTIFF" "$TOOLS/rastercmp" -g -m -e 0 "$WORK/default.tif" "$WORK/cog/out.tif"
gdalinfo "$WORK/cog/out.tif" | grep -q 'LAYOUT=COG' && ok "COG output is a COG" || bad "COG output lacks LAYOUT=COG"
[ "$(ls -a "$WORK/cog" | grep -c exshade)" -eq 0 ] && ok "COG: no stage or temporary left beside OUTPUT" \
	|| bad "COG left: $(ls -a "$WORK/cog")"

# threads alone give identical files
"$EXSHADE" -q -n 9 --threads 1 "$WORK/fractal.tif" "$WORK/t1.tif"
"$EXSHADE" -q -n 9 --threads 2 "$WORK/fractal.tif" "$WORK/t2.tif"
cmp -s "$WORK/t1.tif" "$WORK/t2.tif" && ok "--threads 1 and --threads 2 write identical files" \
	|| bad "--threads 1 and 2 differ"

if [ -d "$SHARED_DATA" ]; then
	D=$SHARED_DATA
	for sm in pyramid exact; do
		mosaic_equals "jacksboro" "$D/jacksboro_fault_dem.tif" --smooth $sm
	done
	mosaic_equals "luxembourg (nodata)" "$D/terra_elev_luxembourg.tif" -n 6
	mosaic_equals "n43 (geodesic)" "$D/n43.tif" -ot Float32
	tiled_equals "SRTM hgt" "$D/N10W110.hgt" -n 9
else
	echo "note: $SHARED_DATA absent, real-DEM cases skipped"
fi
finish
