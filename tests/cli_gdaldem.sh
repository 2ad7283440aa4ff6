#!/bin/sh
# exshade -m lambert as a drop-in for gdaldem hillshade: every gdaldem
# hillshade flag with gdaldem's meaning (GDAL's own checksums, a table of
# command lines each equal to gdaldem -compute_edges), -alg
# ZevenbergenThorne for every method (equal to gdaldem on every pixel of
# every real DEM, with holes too), gdaldem's and GDAL's other options
# named in the error, and heights in m, ft and us-ft from the band's unit.
. "$SRCDIR/tests/lib.sh"
command -v gdaldem > /dev/null || { echo "SKIP: gdaldem not installed"; exit 77; }
ZT=ZevenbergenThorne

expect_sum() { # NAME FILE SUM
	local sum; sum=$(checksum "$2")
	[ "$sum" = "$3" ] && ok "$1: checksum $3" || bad "$1: checksum $sum, expected $3"
}

# same METHOD-FLAG NAME DEM OPTIONS...: exshade -m lambert METHOD-FLAG
# OPTIONS (METHOD-FLAG "" for none) = gdaldem hillshade -compute_edges
# METHOD-FLAG OPTIONS, on every pixel, geotransform, CRS and nodata.
same() {
	local flag=$1 name=$2 dem=$3; shift 3
	# shellcheck disable=SC2086 # FLAG is one word or none
	if "$EXSHADE" -q -m lambert $flag "$@" "$dem" "$WORK/x.tif" 2> "$WORK/err" &&
	   gdaldem hillshade -q -compute_edges $flag "$@" "$dem" "$WORK/g.tif" > /dev/null 2>&1; then
		check "= gdaldem: $name $flag $*" "$TOOLS/rastercmp" -g -m -e 0 "$WORK/g.tif" "$WORK/x.tif"
	else
		bad "$name $flag $*: exshade or gdaldem failed: $(cat "$WORK/err")"
	fi
}

# Synthetic, always available: Int16 heights (exact in both programs).
gdal_translate -q -ot Int16 "$SAMPLES/radial-hill.tif" "$WORK/hill16.tif"
for flag in "" -combined -multidirectional -igor; do
	same "$flag" "radial hill (Int16)" "$WORK/hill16.tif" -alg $ZT
	same "$flag" "radial hill (Int16)" "$WORK/hill16.tif" -alg $ZT -z 3
done

# ---- gdaldem's and GDAL's options exshade does not take: named, never
# read as another option and its value.
D=$SAMPLES/radial-hill.tif
expect_error "-zero_for_flat (not -z ero_for_flat)" 2 \
	'^exshade: -zero_for_flat is a gdaldem option that exshade does not support' \
	-- -zero_for_flat "$D" "$WORK/o.tif"
expect_error "-trigonometric" 2 '^exshade: -trigonometric is a gdaldem option that exshade does not support' \
	-- -trigonometric "$D" "$WORK/o.tif"
expect_error "-exact_color_entry" 2 '^exshade: -exact_color_entry is a gdaldem option that exshade does not support' \
	-- -exact_color_entry "$D" "$WORK/o.tif"
expect_error "-nearest_color_entry" 2 '^exshade: -nearest_color_entry is a gdaldem option that exshade does not support' \
	-- -nearest_color_entry "$D" "$WORK/o.tif"
expect_error "--config (GDAL's)" 2 '^exshade: --config is a GDAL option that exshade does not support' \
	-- --config GDAL_CACHEMAX 64 "$D" "$WORK/o.tif"
expect_error "--debug (GDAL's)" 2 '^exshade: --debug is a GDAL option that exshade does not support' \
	-- --debug on "$D" "$WORK/o.tif"
expect_error "--no-edges (gdal raster hillshade's)" 2 \
	'^exshade: --no-edges is a gdal raster hillshade option that exshade does not support: exshade always computes the edges' \
	-- --no-edges "$D" "$WORK/o.tif"
expect_error "-alg of TRI" 2 "^exshade: -alg: 'Wilson' is not Horn or ZevenbergenThorne" \
	-- -alg Wilson "$D" "$WORK/o.tif"
expect_error "--variant other" 2 "^exshade: --variant: 'soft' is not regular, combined, multidirectional or Igor" \
	-- --variant soft "$D" "$WORK/o.tif"
expect_error "-s with -xscale" 2 '^exshade: -s and -xscale/-yscale: choose one' \
	-- -s 2 -xscale 2 -yscale 2 "$D" "$WORK/o.tif"
expect_error "-xscale alone" 2 '^exshade: -xscale: give -xscale and -yscale together' \
	-- -xscale 2 "$D" "$WORK/o.tif"
expect_error "-yscale alone" 2 '^exshade: -yscale: give -xscale and -yscale together' \
	-- -yscale 2 "$D" "$WORK/o.tif"
expect_error "-xscale 0" 2 '^exshade: -xscale: must be greater than 0' \
	-- -xscale 0 -yscale 1 "$D" "$WORK/o.tif"
expect_error "-combined -igor" 2 '^exshade: -combined and -igor: choose one' \
	-- -combined -igor "$D" "$WORK/o.tif"
expect_error "-multidirectional with -m exaggerated" 2 \
	'^exshade: -multidirectional is -m multidirectional: not with -m exaggerated' \
	-- -m exaggerated -multidirectional "$D" "$WORK/o.tif"
[ ! -e "$WORK/o.tif" ] && ok "no output from a refused command line" || bad "a refused command line wrote output"

# ---- without -of the format follows OUTPUT's extension, as gdaldem's.
fmt() { gdalinfo "$1" 2> /dev/null | sed -n 's/^Driver: \([^/]*\)\/.*/\1/p'; }
"$EXSHADE" -q -m lambert "$WORK/hill16.tif" "$WORK/x.png" &&
	gdaldem hillshade -q -compute_edges "$WORK/hill16.tif" "$WORK/g.png" > /dev/null 2>&1
[ "$(fmt "$WORK/x.png")" = PNG ] && ok "out.png without -of is a PNG" ||
	bad "out.png without -of is $(fmt "$WORK/x.png")"
check "out.png = gdaldem's out.png" "$TOOLS/rastercmp" -m -e 0 "$WORK/g.png" "$WORK/x.png"
"$EXSHADE" -q -m lambert "$WORK/hill16.tif" "$WORK/x.img"
[ "$(fmt "$WORK/x.img")" = HFA ] && ok "out.img without -of is HFA (Erdas Imagine)" ||
	bad "out.img without -of is $(fmt "$WORK/x.img")"
"$EXSHADE" -q -m lambert "$WORK/hill16.tif" "$WORK/x.TIFF"
[ "$(fmt "$WORK/x.TIFF")" = GTiff ] && ok "out.TIFF without -of is a GeoTIFF" ||
	bad "out.TIFF without -of is $(fmt "$WORK/x.TIFF")"
"$EXSHADE" -q -m lambert -of GTiff "$WORK/hill16.tif" "$WORK/y.png"
[ "$(fmt "$WORK/y.png")" = GTiff ] && ok "-of GTiff wins over the extension" ||
	bad "-of GTiff out.png is $(fmt "$WORK/y.png")"
"$EXSHADE" -q -m lambert "$WORK/hill16.tif" "$WORK/x.foo" 2> "$WORK/err"
[ "$(fmt "$WORK/x.foo")" = GTiff ] && [ ! -s "$WORK/err" ] &&
	ok "an extension no driver lists: GTiff, nothing said" ||
	bad "out.foo: $(fmt "$WORK/x.foo"), $(cat "$WORK/err")"

# ---- the flags choose the methods; the long names of gdal raster
# hillshade are aliases; -compute_edges changes nothing.
same_file() { # NAME A B
	check "$1" "$TOOLS/rastercmp" -g -m -e 0 "$2" "$3"
}
for m in combined multidirectional igor; do
	"$EXSHADE" -q -m $m "$D" "$WORK/a.tif"
	"$EXSHADE" -q -$m "$D" "$WORK/b.tif"
	same_file "-$m without -m = -m $m" "$WORK/a.tif" "$WORK/b.tif"
	"$EXSHADE" -q -m lambert -$m "$D" "$WORK/b.tif"
	same_file "-m lambert -$m = -m $m" "$WORK/a.tif" "$WORK/b.tif"
done
"$EXSHADE" -q -m igor "$D" "$WORK/a.tif"
"$EXSHADE" -q --variant Igor "$D" "$WORK/b.tif"
same_file "--variant Igor = -m igor" "$WORK/a.tif" "$WORK/b.tif"
"$EXSHADE" -q -m lambert "$D" "$WORK/a.tif"
"$EXSHADE" -q --variant regular "$D" "$WORK/b.tif"
same_file "--variant regular = -m lambert" "$WORK/a.tif" "$WORK/b.tif"
"$EXSHADE" -q -m lambert -compute_edges "$D" "$WORK/b.tif"
same_file "-compute_edges changes nothing" "$WORK/a.tif" "$WORK/b.tif"
"$EXSHADE" -q -m lambert -alg Horn "$D" "$WORK/b.tif"
same_file "-alg Horn is the default" "$WORK/a.tif" "$WORK/b.tif"
"$EXSHADE" -q -alg zevenbergenthorne "$D" "$WORK/a.tif"
"$EXSHADE" -q --gradient-alg=$ZT "$D" "$WORK/b.tif"
same_file "--gradient-alg = -alg (its value in any case, as gdaldem)" "$WORK/a.tif" "$WORK/b.tif"
"$EXSHADE" -q -m lambert -s 3 "$D" "$WORK/a.tif"
"$EXSHADE" -q -m lambert --xscale 3 --yscale=3 "$D" "$WORK/b.tif"
same_file "--xscale 3 --yscale 3 = -s 3" "$WORK/a.tif" "$WORK/b.tif"
"$EXSHADE" -q -m lambert --s 3 --b 1 "$D" "$WORK/b.tif"
same_file "gdaldem's hidden --s and --b" "$WORK/a.tif" "$WORK/b.tif"
"$EXSHADE" -q -m lambert -f GTiff "$D" "$WORK/b.tif"
"$EXSHADE" -q -m lambert "$D" "$WORK/a.tif"
same_file "-f as -of (gdaldem takes both)" "$WORK/a.tif" "$WORK/b.tif"
# -alg ZevenbergenThorne changes every method, the multiscale ones too,
# and its tiles join bit for bit (the edge rule at region borders).
for m in exaggerated toon cosine lambert curvature; do
	"$EXSHADE" -q -m $m -ot Float32 "$D" "$WORK/a.tif"
	"$EXSHADE" -q -m $m -ot Float32 -alg $ZT "$D" "$WORK/b.tif"
	if "$TOOLS/rastercmp" -e 0 "$WORK/a.tif" "$WORK/b.tif" > /dev/null; then
		bad "-m $m: -alg $ZT gives the same as Horn"
	else
		ok "-m $m: -alg $ZT is not Horn"
	fi
done
"$TOOLS/../samples/make-sample" fractal "$WORK/fractal.tif" 600
for sm in pyramid exact; do
	rm -f "$WORK/one.tif" "$WORK/many.tif" "$WORK/win.tif"   # no stale outputs
	"$EXSHADE" -q -alg $ZT --smooth $sm -n 9 -ot Float32 --mem-limit 4G "$WORK/fractal.tif" "$WORK/one.tif"
	"$EXSHADE" -q -alg $ZT --smooth $sm -n 9 -ot Float32 --mem-limit 16M --threads 2 "$WORK/fractal.tif" "$WORK/many.tif"
	same_file "-alg $ZT --smooth $sm: --mem-limit 16M tiles = one tile" "$WORK/one.tif" "$WORK/many.tif"
	"$EXSHADE" -q -alg $ZT --smooth $sm -n 9 -ot Float32 -srcwin 201 150 233 301 "$WORK/fractal.tif" "$WORK/win.tif"
	gdal_translate -q -srcwin 201 150 233 301 "$WORK/one.tif" "$WORK/crop.tif"
	same_file "-alg $ZT --smooth $sm: -srcwin = the crop of the whole render" "$WORK/crop.tif" "$WORK/win.tif"
done
"$EXSHADE" --explain -alg $ZT "$D" | grep -q '^passes  *slopes (Zevenbergen-Thorne)' &&
	ok "--explain names the gradient" || bad "--explain does not name Zevenbergen-Thorne"

# ---- heights in feet: the band's unit converts them to metres, as GDAL
# 3.11's gdaldem reads it (m, metre, ft, foot, us-ft, US survey foot ...).
# unit_copy IN OUT UNIT DIVISOR: IN's heights / DIVISOR as Float32, with
# unit type UNIT (a VRT: no Python needed).
unit_copy() {
	local w h
	read -r w h <<EOF
$(gdalinfo "$1" | sed -n 's/^Size is \([0-9]*\), *\([0-9]*\)$/\1 \2/p')
EOF
	gdal_translate -q -of VRT -ot Float32 -scale 0 1 0 "$(awk -v d="$4" 'BEGIN { printf "%.17g", 1 / d }')" \
		"$1" "$WORK/scaled.vrt"
	sed "s|<VRTRasterBand \([^>]*\)>|<VRTRasterBand \1><UnitType>$3</UnitType>|" "$WORK/scaled.vrt" > "$2.vrt"
	gdal_translate -q "$2.vrt" "$2"
}
# metres, projected: the radial hill (UTM), its heights in feet and in US
# survey feet.
gdal_translate -q -ot Float32 "$D" "$WORK/hill_m.tif"
unit_copy "$WORK/hill_m.tif" "$WORK/hill_metre.tif" metre 1
unit_copy "$WORK/hill_m.tif" "$WORK/hill_ft.tif" ft 0.3048
unit_copy "$WORK/hill_m.tif" "$WORK/hill_foot.tif" foot 0.3048
unit_copy "$WORK/hill_m.tif" "$WORK/hill_usft.tif" us-ft 0.30480060960121919
unit_copy "$WORK/hill_m.tif" "$WORK/hill_ussf.tif" "US survey foot" 0.30480060960121919
unit_copy "$WORK/hill_m.tif" "$WORK/hill_odd.tif" furlong 1
gdalinfo "$WORK/hill_ft.tif" | grep -q 'Unit Type: ft' && ok "unit_copy: unit type ft" || bad "unit_copy: no unit type"
# The heights differ in their last float bit: at most one level, in at
# most 0.1 % of the cells.
# -m curvature, a second derivative, is the most sensitive: 0.3 %.
units_equal() { # NAME OPTIONS...
	local name=$1 u frac=0.001; shift
	case $* in *curvature*) frac=0.003 ;; esac
	"$EXSHADE" -q "$@" "$WORK/hill_m.tif" "$WORK/m.tif"
	for u in metre ft foot usft ussf; do
		"$EXSHADE" -q "$@" "$WORK/hill_$u.tif" "$WORK/u.tif"
		check "heights in $u = in metres: $name $*" "$TOOLS/rastercmp" -g -m -e 1 -f 0:$frac "$WORK/m.tif" "$WORK/u.tif"
	done
}
for m in exaggerated toon cosine lambert multidirectional combined igor curvature; do
	units_equal "radial hill" -m $m -z 3
done
units_equal "radial hill, ZT" -alg $ZT -z 2
"$EXSHADE" -q -m lambert -z 3 "$WORK/hill_ft.tif" "$WORK/u.tif"
"$EXSHADE" -q -m lambert -z 3 -s 1 "$WORK/hill_ft.tif" "$WORK/s.tif"
"$EXSHADE" -q -m lambert -z 3 "$WORK/hill_m.tif" "$WORK/m.tif"
if "$TOOLS/rastercmp" -e 1 "$WORK/m.tif" "$WORK/s.tif" > /dev/null; then
	bad "-s 1 on heights in ft: shaded as metres"
else
	ok "-s overrides the band's unit (heights in ft shaded as the scale says)"
fi
"$EXSHADE" -q -m lambert -z 3 -xscale 1 -yscale 1 "$WORK/hill_ft.tif" "$WORK/x.tif"
same_file "-xscale/-yscale override the band's unit" "$WORK/s.tif" "$WORK/x.tif"
"$EXSHADE" -q -m lambert -z 3 "$WORK/hill_odd.tif" "$WORK/o.tif" 2> "$WORK/err"
grep -q "^exshade: warning: .*band unit 'furlong' is not known: heights are taken as metres" "$WORK/err" &&
	ok "an unknown unit: a warning ($(cat "$WORK/err"))" || bad "an unknown unit: no warning: $(cat "$WORK/err")"
same_file "an unknown unit: metres" "$WORK/m.tif" "$WORK/o.tif"
"$EXSHADE" -q -m lambert -z 3 -s 1 "$WORK/hill_odd.tif" "$WORK/o.tif" 2> "$WORK/err"
[ ! -s "$WORK/err" ] && ok "an unknown unit with -s: no warning" || bad "an unknown unit with -s warned: $(cat "$WORK/err")"
explains() { # NAME REGEX FILE OPTIONS...
	local name=$1 re=$2 f=$3; shift 3
	"$EXSHADE" --explain "$@" "$f" > "$WORK/plan" 2> /dev/null
	grep -Eq "$re" "$WORK/plan" && ok "--explain: $name ($(grep '^heights' "$WORK/plan"))" ||
		bad "--explain: $name: $(grep '^heights' "$WORK/plan")"
}
explains "feet" "^heights +in feet \(band unit 'ft'\), times 0.3048 to metres" "$WORK/hill_ft.tif"
explains "US survey feet" "^heights +in US survey feet \(band unit 'us-ft'\), times 0.3048006096" "$WORK/hill_usft.tif"
explains "metres" "^heights +in metres \(band unit 'metre'\)" "$WORK/hill_metre.tif"
explains "no unit" "^heights +in metres \(the band has no unit\)" "$WORK/hill_m.tif"
explains "unknown" "^heights +in metres: band unit 'furlong' is not known" "$WORK/hill_odd.tif"
explains "-s" "^heights +in the unit the scale relates .*band unit 'ft' not used" "$WORK/hill_ft.tif" -s 1
explains "-xscale" "^spacing +-xscale, -yscale: pixel width times 2, height times 3" "$WORK/hill_ft.tif" -xscale 2 -yscale 3

if [ ! -d "$SHARED_DATA" ]; then
	echo "note: $SHARED_DATA absent, real-DEM cases skipped"
	finish
fi
S=$SHARED_DATA

# ---- GDAL's own checksums (autotest/utilities/test_gdaldem.py), with
# gdaldem's flags given to exshade.
for f in n43.tif n43.dt0; do
	"$EXSHADE" -q -m lambert -s 111120 -z 30 "$S/$f" "$WORK/x.tif"
	expect_sum "$f -m lambert -s 111120 -z 30" "$WORK/x.tif" 50239
	"$EXSHADE" -q -m lambert -xscale 111120 -yscale 111120 -z 30 "$S/$f" "$WORK/y.tif"
	expect_sum "$f -m lambert -xscale 111120 -yscale 111120 -z 30" "$WORK/y.tif" 50239
	same_file "$f: -xscale 111120 -yscale 111120 = -s 111120" "$WORK/x.tif" "$WORK/y.tif"
	"$EXSHADE" -q -multidirectional -s 111120 -z 30 "$S/$f" "$WORK/x.tif"
	expect_sum "$f -multidirectional -s 111120 -z 30" "$WORK/x.tif" 51784
	"$EXSHADE" -q -igor -s 111120 -z 30 "$S/$f" "$WORK/x.tif"
	expect_sum "$f -igor -s 111120 -z 30" "$WORK/x.tif" 48830
	"$EXSHADE" -q -multidirectional -alg $ZT -s 111120 -z 30 "$S/$f" "$WORK/x.tif"
	expect_sum "$f -multidirectional -alg $ZT -s 111120 -z 30" "$WORK/x.tif" 50860
	"$EXSHADE" -q -igor -alg $ZT -s 111120 -z 30 "$S/$f" "$WORK/x.tif"
	expect_sum "$f -igor -alg $ZT -s 111120 -z 30" "$WORK/x.tif" 49014
done

# ---- every method with -alg ZevenbergenThorne = gdaldem on every pixel
# of every real DEM, and with holes: a nodata value that the DEM holds
# (n43's lake at 75 m, a height of each of the others).
# The holes get the nodata value -32768: an extrapolated edge neighbour
# that equals the nodata value is nodata for gdaldem 3.6 (the centre),
# nudged by a unit in later GDAL, taken as it is by exshade (man page,
# BUGS), and -32768 is far from every height here.
with_holes() { # DEM VALUE OUT
	gdalwarp -q -srcnodata "$2" -dstnodata -32768 "$1" "$3"
}
gdal_value() { gdallocationinfo -valonly "$1" "$2" "$3"; }
with_holes "$S/n43.tif" 75 "$WORK/n43_holes.tif"
with_holes "$S/jacksboro_fault_dem.tif" "$(gdal_value "$S/jacksboro_fault_dem.tif" 200 170)" "$WORK/jacksboro_holes.tif"
with_holes "$S/pysheds_dem_fortworth.tif" "$(gdal_value "$S/pysheds_dem_fortworth.tif" 180 180)" "$WORK/fortworth_holes.tif"
with_holes "$S/olinda_dem_utm25s.tif" "$(gdal_value "$S/olinda_dem_utm25s.tif" 55 55)" "$WORK/olinda_holes.tif"
with_holes "$S/volcano_maunga_whau.tif" "$(gdal_value "$S/volcano_maunga_whau.tif" 30 40)" "$WORK/volcano_holes.tif"
holes=$("$TOOLS/rastercmp" -m "$S/n43.tif" "$WORK/n43_holes.tif" | sed -n 's/.*mask differs \([0-9]*\).*/\1/p')
[ "${holes:-0}" -gt 1000 ] && ok "n43 with the lake as nodata: $holes holes" || bad "n43 holes: ${holes:-none}"
for f in n43 jacksboro fortworth olinda volcano; do
	"$TOOLS/rastercmp" -g "$WORK/${f}_holes.tif" "$WORK/${f}_holes.tif" > /dev/null &&
	gdalinfo "$WORK/${f}_holes.tif" | grep -q 'NoData Value=-32768' && ok "$f with holes: nodata -32768" ||
		bad "$f with holes: no nodata -32768"
done
for flag in "" -combined -multidirectional -igor; do
	same "$flag" "n43" "$S/n43.tif" -alg $ZT -s 111120 -z 30
	same "$flag" "n43 (DTED)" "$S/n43.dt0" -alg $ZT -s 111120 -z 30
	same "$flag" "n43, lake as holes" "$WORK/n43_holes.tif" -alg $ZT -s 111120 -z 30
	same "$flag" "luxembourg (nodata)" "$S/terra_elev_luxembourg.tif" -alg $ZT -s 111120 -z 5
	same "$flag" "olinda (UTM, Float32)" "$S/olinda_dem_utm25s.tif" -alg $ZT -z 3
	same "$flag" "olinda with holes" "$WORK/olinda_holes.tif" -alg $ZT -z 4
	same "$flag" "fort worth" "$S/pysheds_dem_fortworth.tif" -alg $ZT -s 111120 -z 10
	same "$flag" "fort worth with holes" "$WORK/fortworth_holes.tif" -alg $ZT -s 111120 -z 10
	same "$flag" "jacksboro" "$S/jacksboro_fault_dem.tif" -alg $ZT -s 111120 -z 2
	same "$flag" "jacksboro with holes" "$WORK/jacksboro_holes.tif" -alg $ZT -s 111120
	same "$flag" "volcano (Float64, no CRS)" "$S/volcano_maunga_whau.tif" -alg $ZT -z 2
	same "$flag" "volcano with holes" "$WORK/volcano_holes.tif" -alg $ZT
	same "$flag" "SRTM .hgt" "$S/N10W110.hgt" -alg $ZT -s 111120 -z 50
done

# ---- a table of gdaldem hillshade command lines (every flag, alone and
# combined): each runs with exshade -m lambert in place of gdaldem
# hillshade, and its output equals gdaldem's with -compute_edges.
# Debian's gdaldem (3.6) has no -xscale/-yscale: there it is given -s
# for equal scales, or a copy with the pixel size times the scales and
# -s 1 for unequal ones.
N=$S/n43.tif
# a second band: n43's heights times 3
gdal_translate -q -scale 0 1000 0 3000 -ot Int16 "$N" "$WORK/n43x3.tif"
gdalbuildvrt -q -separate "$WORK/two.vrt" "$N" "$WORK/n43x3.tif"
# scaled_copy IN XS YS OUT: IN with its pixel size times XS and YS, no CRS
scaled_copy() {
	local gt
	gt=$(gdalinfo "$1" | sed -n 's/^Pixel Size = (\(.*\),\(.*\))$/\1 \2/p')
	local ulx uly
	ulx=$(gdalinfo "$1" | sed -n 's/^Upper Left *( *\([-0-9.]*\), *\([-0-9.]*\)).*/\1/p')
	uly=$(gdalinfo "$1" | sed -n 's/^Upper Left *( *\([-0-9.]*\), *\([-0-9.]*\)).*/\2/p')
	set -- "$1" "$2" "$3" "$4" $gt
	gdal_translate -q -of VRT "$1" "$WORK/sc.vrt"
	sed -e '/<SRS.*<\/SRS>/d' -e "s|<GeoTransform>.*</GeoTransform>|<GeoTransform>0, $(awk -v a="$5" -v s="$2" 'BEGIN { printf "%.17g", a * s }'), 0, 0, 0, $(awk -v a="$6" -v s="$3" 'BEGIN { printf "%.17g", a * s }')</GeoTransform>|" \
		"$WORK/sc.vrt" > "$4"
}
row=0
while IFS='|' read -r dem args; do
	[ -z "$dem" ] && continue
	case $dem in \#*) continue ;; esac
	row=$((row + 1))
	case $dem in n43) dem=$N ;; two) dem=$WORK/two.vrt ;; lux) dem=$S/terra_elev_luxembourg.tif ;;
		olinda) dem=$S/olinda_dem_utm25s.tif ;; volcano) dem=$S/volcano_maunga_whau.tif ;; esac
	# gdaldem 3.6's arguments: -xscale X -yscale Y made -s, or a scaled copy
	# shellcheck disable=SC2086 # ARGS is words without spaces
	set -- $args
	xs= ys= gargs=
	while [ $# -gt 0 ]; do
		case $1 in
		-xscale) xs=$2; shift 2 ;;
		-yscale) ys=$2; shift 2 ;;
		*) gargs="$gargs $1"; shift ;;
		esac
	done
	gdem=$dem
	if [ -n "$xs" ] && [ "$xs" = "$ys" ]; then
		gargs="$gargs -s $xs"
	elif [ -n "$xs" ]; then
		scaled_copy "$dem" "$xs" "$ys" "$WORK/scaled-$row.vrt"
		gdem=$WORK/scaled-$row.vrt
		gargs="$gargs -s 1"
	fi
	ext=tif
	case $args in *PNG*) ext=png ;; esac
	rm -f "$WORK/x.$ext" "$WORK/g.$ext"
	# shellcheck disable=SC2086
	if "$EXSHADE" -m lambert $args "$dem" "$WORK/x.$ext" > "$WORK/xo" 2> "$WORK/err" &&
	   gdaldem hillshade -compute_edges $gargs "$gdem" "$WORK/g.$ext" > "$WORK/go" 2>&1; then
		cmpg=-g
		[ "$gdem" != "$dem" ] && cmpg=
		case $args in *PNG*) cmpg= ;; esac
		check "table $row: exshade -m lambert $args = gdaldem hillshade -compute_edges$gargs" \
			"$TOOLS/rastercmp" $cmpg -m -e 0 "$WORK/g.$ext" "$WORK/x.$ext"
		case $args in *-q*)
			[ ! -s "$WORK/xo" ] && [ ! -s "$WORK/err" ] && ok "table $row: -q prints nothing" ||
				bad "table $row: -q printed: $(cat "$WORK/xo" "$WORK/err")" ;;
		esac
	else
		bad "table $row: exshade -m lambert $args or gdaldem failed: $(cat "$WORK/err" "$WORK/go")"
	fi
done <<'EOF'
# DEM | gdaldem hillshade's arguments
n43|-s 111120
n43|-s 111120 -z 30
n43|-z 30 -s 111120 -az 90
n43|-s 111120 -alt 20
n43|-s 111120 -az 200 -alt 70 -z 5
n43|-xscale 111120 -yscale 111120 -z 30
n43|-xscale 80000 -yscale 111120 -z 30
n43|-xscale 80000 -yscale 111120 -z 30 -alg ZevenbergenThorne -multidirectional
n43|-s 111120 -alg Horn
n43|-s 111120 -alg ZevenbergenThorne
n43|-s 111120 -z 30 -alg ZevenbergenThorne -az 45 -alt 30
n43|-s 111120 -combined
n43|-s 111120 -combined -alg ZevenbergenThorne -az 100
n43|-s 111120 -multidirectional -z 30
n43|-s 111120 -multidirectional -alt 60 -alg ZevenbergenThorne
n43|-s 111120 -igor -z 30
n43|-s 111120 -igor -az 10 -alg ZevenbergenThorne
n43|-s 111120 -compute_edges
n43|-s 111120 -z 30 -q
n43|-s 111120 -of GTiff -co COMPRESS=DEFLATE -co TILED=YES
n43|-s 111120 -of PNG -z 10
two|-s 111120 -b 1 -z 30
two|-s 111120 -b 2 -z 30
two|-b 2 -s 111120 -igor -alg ZevenbergenThorne -q
lux|-s 111120 -z 5 -multidirectional -compute_edges -q
olinda|-z 3 -alg ZevenbergenThorne -combined
olinda|-xscale 1 -yscale 1 -z 3
volcano|-z 2 -az 135 -alt 35
volcano|-xscale 2 -yscale 1 -igor
EOF
[ "$row" -gt 25 ] && ok "the table has $row command lines" || bad "the table has only $row command lines"
finish
