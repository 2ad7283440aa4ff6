#!/bin/sh
# Smoothing round on the ground (method.md 3b): exact against the
# double-precision reference (ref_exaggerated.c, which does 3b) within 1
# level on every pixel, pyramid within 1 level on 99.9 % and never more
# than 3, on rasters in degrees at high latitude (generated, and a real
# DEM's heights placed there), non-square projected pixels, holes, a
# window of each, and a raster whose last row touches the pole; square
# pixels stay what they were bit for bit; --sigma in ground units.
. "$SRCDIR/tests/lib.sh"

# against NAME DEM B SIGMA [WINDOW x y w h]: exact and pyramid.
against() {
	local name=$1 dem=$2 b=$3 s1=$4; shift 4
	"$TOOLS/ref_exaggerated" "$dem" "$WORK/ref.tif" 30 $b 315 45 1 0 $s1 -0.5 1 ||
		{ bad "$name: reference failed"; return; }
	local win="" what="whole"
	if [ $# -eq 4 ]; then
		win="-srcwin $*"; what="window $*"
		gdal_translate -q -srcwin "$@" "$WORK/ref.tif" "$WORK/refw.tif"
		mv "$WORK/refw.tif" "$WORK/ref.tif"
	fi
	"$EXSHADE" -q --smooth exact -a 30 -n $b --sigma $s1 $win "$dem" "$WORK/e.tif" &&
	check "$name, $what, b=$b sigma $s1: exact = 3b reference within 1 level" \
		"$TOOLS/rastercmp" -g -m -e 1 "$WORK/ref.tif" "$WORK/e.tif"
	"$EXSHADE" -q --smooth pyramid -a 30 -n $b --sigma $s1 $win "$dem" "$WORK/p.tif" &&
	check "$name, $what, b=$b sigma $s1: pyramid = 3b reference within 1 on 99.9 %, 3 at most" \
		"$TOOLS/rastercmp" -g -m -e 3 -f 1:0.001 "$WORK/ref.tif" "$WORK/p.tif"
}

MS="$TOOLS/../samples/make-sample"
"$MS" fractal "$WORK/fractal.tif" 600
"$MS" fractal "$WORK/big.tif" 1200
"$MS" fractal "$WORK/f800.tif" 800
# generated, in degrees: 65 to 64.5 N (pixels about half as wide as tall)
# and 71 to 70.33 N over 800 x 800 (a third), where the coarse scales
# use the pyramid's levels
gdal_translate -q -a_srs EPSG:4326 -a_ullr 30 65 30.5 64.5 "$WORK/fractal.tif" "$WORK/f65.tif"
gdal_translate -q -a_srs EPSG:4326 -a_ullr 30 71 30.6666667 70.3333333 "$WORK/f800.tif" "$WORK/f70.tif"
# non-square projected pixels: 30 x 75 m in UTM 33N
gdal_translate -q -a_ullr 500000 7000000 518000 6955000 "$WORK/fractal.tif" "$WORK/rect.tif"
# the last row touches the south pole: 80 to 90 S, 1/60 degree
gdal_translate -q -a_srs EPSG:4326 -a_ullr 0 -80 10 -90 "$WORK/fractal.tif" "$WORK/pole.tif"

against "fractal at 65 N" "$WORK/f65.tif" 9 1
against "fractal at 65 N" "$WORK/f65.tif" 7 1.5 150 200 300 250
against "fractal 800 at 70 N" "$WORK/f70.tif" 10 1
against "fractal 800 at 70 N" "$WORK/f70.tif" 10 200m 500 100 300 650
against "30 x 75 m pixels" "$WORK/rect.tif" 10 1
against "30 x 75 m pixels" "$WORK/rect.tif" 8 60m 100 50 320 400
against "pole at the last row" "$WORK/pole.tif" 9 1
"$EXSHADE" --explain -n 9 "$WORK/pole.tif" > "$WORK/explain"
halo=$(sed -n 's/^tiles.*halo \([0-9]*\) px.*/\1/p' "$WORK/explain")
check "pole: the cap is named, the halo ($halo px) far from the raster's width" \
	sh -c "grep -q 'pole cap' '$WORK/explain' && [ '$halo' -lt 200 ]"

# --sigma in ground units: 90m on 30 m pixels is 3 pixels, bit for bit
"$EXSHADE" -q --sigma 3 -n 8 -ot Float32 "$WORK/fractal.tif" "$WORK/a.tif"
"$EXSHADE" -q --sigma 90m -n 8 -ot Float32 "$WORK/fractal.tif" "$WORK/b.tif"
check "--sigma 90m on 30 m UTM pixels = --sigma 3, bit for bit" \
	"$TOOLS/rastercmp" -g -m -e 0 "$WORK/a.tif" "$WORK/b.tif"
"$EXSHADE" -q --sigma 0.09km -n 8 -ot Float32 "$WORK/fractal.tif" "$WORK/b.tif"
check "--sigma 0.09km = --sigma 3, bit for bit" \
	"$TOOLS/rastercmp" -g -m -e 0 "$WORK/a.tif" "$WORK/b.tif"
# 1 px of the finer direction: 30 m along x on the 30 x 75 m pixels
"$EXSHADE" -q --sigma 1 -n 6 -ot Float32 "$WORK/rect.tif" "$WORK/a.tif"
"$EXSHADE" -q --sigma 30m -n 6 -ot Float32 "$WORK/rect.tif" "$WORK/b.tif"
check "--sigma 1 on 30 x 75 m pixels = --sigma 30m (the finer direction)" \
	"$TOOLS/rastercmp" -g -m -e 0 "$WORK/a.tif" "$WORK/b.tif"
expect_error "--sigma 0m" 2 "greater than 0" -- --sigma 0m "$WORK/fractal.tif" "$WORK/x.tif"
expect_error "--sigma 5mm" 2 "not a number" -- --sigma 5mm "$WORK/fractal.tif" "$WORK/x.tif"
expect_error "--sigma km" 2 "not a number" -- --sigma km "$WORK/fractal.tif" "$WORK/x.tif"
expect_error "--sigma 1e9km (pixels)" 1 "out of range" -- --sigma 1e9km "$WORK/fractal.tif" "$WORK/x.tif"

# --explain: each band's width in metres and in pixels along x and y, at
# the first, centre and last rows of a raster in degrees
"$EXSHADE" --explain -n 4 "$WORK/f65.tif" > "$WORK/explain"
check "--explain prints widths in m and px along x and y at rows 0, 300, 599" \
	sh -c "grep -q '^widths .*round on the ground' '$WORK/explain' &&
	       grep -q 'x (row 0) .*y (row 0) .*x (row 300) .*y (row 300) .*x (row 599) .*y (row 599)' '$WORK/explain' &&
	       grep -Eq '^ +4 +112.2 m +2.85[0-9]+ px +1.20[0-9]+ px +2.82[0-9]+ px' '$WORK/explain'"

# Square pixels: the output is what it was before 3b, bit for bit (band 1
# checksums of the renders made before the change)
sq() { # WANT NAME ARGS...
	local want=$1 name=$2; shift 2
	"$EXSHADE" -q "$@" "$WORK/x.tif" && got=$(checksum "$WORK/x.tif")
	check "square pixels unchanged: $name (checksum $got, before 3b $want)" [ "$got" = "$want" ]
}
SQ_FRACTAL_EXACT=32389
SQ_FRACTAL_PYRAMID=52428
SQ_RADIAL=42390
sq $SQ_FRACTAL_EXACT "fractal 600 UTM, exact, b=9" --smooth exact -n 9 "$WORK/fractal.tif"
sq $SQ_FRACTAL_PYRAMID "fractal 1200 UTM, pyramid, b=12" -n 12 "$WORK/big.tif"
sq $SQ_RADIAL "radial hill" "$SAMPLES/radial-hill.tif"

if [ -d "$SHARED_DATA" ]; then
	D=$SHARED_DATA
	# real heights in degrees at high latitude: Fort Worth's 3" DEM at 66 N
	# and Luxembourg (holes) at 70 N
	gdal_translate -q -a_srs EPSG:4326 -a_ullr 10 66 10.3058333333 65.7008333333 \
		"$D/pysheds_dem_fortworth.tif" "$WORK/fw66.tif"
	gdal_translate -q -a_srs EPSG:4326 -a_ullr 5 70 5.7916666667 69.25 \
		"$D/terra_elev_luxembourg.tif" "$WORK/lux70.tif"
	against "Fort Worth at 66 N" "$WORK/fw66.tif" 9 1
	against "Fort Worth at 66 N" "$WORK/fw66.tif" 8 150m 40 60 200 250
	against "Luxembourg at 70 N (holes)" "$WORK/lux70.tif" 6 1
	against "Luxembourg at 70 N (holes)" "$WORK/lux70.tif" 5 1 20 10 50 60
	sq 7974 "olinda UTM, pyramid" "$D/olinda_dem_utm25s.tif"
	sq 7977 "olinda UTM, exact, b=7" --smooth exact -n 7 "$D/olinda_dem_utm25s.tif"
	sq 63441 "volcano, no CRS" "$D/volcano_maunga_whau.tif"
	sq 57903 "jacksboro -s 111120" -s 111120 "$D/jacksboro_fault_dem.tif"
else
	echo "note: $SHARED_DATA absent, real-DEM cases skipped"
fi
finish
