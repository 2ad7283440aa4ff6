#!/bin/sh
# The QGIS Processing provider through qgis_process (skips without QGIS):
# its algorithms are listed, and each, run with some settings, writes what
# exshade writes with the same options, bit for bit (the Tile pyramid's
# MBTiles file byte for byte), on the sample, on a
# DEM in degrees (n43) and on one with nodata (Luxembourg); a bad
# parameter fails with exshade's own message and leaves no output; the
# provider's setting for the program's path is used.
. "$SRCDIR/tests/lib.sh"
. "$SRCDIR/qgis/tests/qgis-env.sh"
SAME="$QGIS_PYTHON $SRCDIR/qgis/tests/samepixels.py"

qp list > "$WORK/list" 2>&1
for alg in shade colour2d tint svf openness slope layered texture tiles; do
	if grep -q "exshade:$alg" "$WORK/list"; then ok "qgis_process list: exshade:$alg"
	else bad "qgis_process list: no exshade:$alg"; sed 's/^/    /' "$WORK/list"; fi
done
qp help exshade:shade > "$WORK/help" 2>&1
missing=
for p in INPUT OUTPUT METHOD BAND AZIMUTH ALTITUDE ZFACTOR ALG SCALE EXAGGERATION \
	SCALES POWER SIGMA CONTRAST SMOOTH PRINCIPAL FOCUS FOCUS_RADIUS OUTPUT_TYPE \
	CREATION_OPTIONS; do
	grep -q "^$p:" "$WORK/help" || missing="$missing $p"
done
if [ -z "$missing" ]; then ok "qgis_process help exshade:shade: every parameter"
else bad "qgis_process help exshade:shade: missing$missing"; fi
qp help exshade:texture > "$WORK/help" 2>&1
missing=
for p in INPUT OUTPUT DETAIL ENHANCE BAND ZFACTOR SCALE COLORMAP TINT OUTPUT_TYPE; do
	grep -q "^$p:" "$WORK/help" || missing="$missing $p"
done
if [ -z "$missing" ]; then ok "qgis_process help exshade:texture: every parameter"
else bad "qgis_process help exshade:texture: missing$missing"; fi

# same NAME DEM ALG 'QGIS PARAMS' 'CLI OPTIONS' [EXT]: the plugin's output
# equals the command's, bit for bit (every band, types, georeferencing).
n=0
same() {
	local name=$1 dem=$2 alg=$3 qparams=$4 cli=$5 ext=${6:-tif}
	n=$((n + 1))
	local q="$WORK/q$n.$ext" c="$WORK/c$n.$ext"
	# shellcheck disable=SC2086
	if ! eval qp run "exshade:$alg" -- INPUT="$dem" $qparams OUTPUT="$q" > "$WORK/qp.out" 2>&1; then
		bad "$name: qgis_process run exshade:$alg failed"; sed 's/^/    /' "$WORK/qp.out"; return
	fi
	# shellcheck disable=SC2086
	if ! eval '"$EXSHADE" -q' $cli '"$dem" "$c"' > "$WORK/cli.out" 2>&1; then
		bad "$name: exshade $cli failed"; sed 's/^/    /' "$WORK/cli.out"; return
	fi
	check "$name: exshade:$alg $qparams = exshade $cli, bit for bit" $SAME "$q" "$c"
}

# a copy: QGIS may write statistics (.aux.xml) beside a layer it opens
cp "$SAMPLES/radial-hill.tif" "$WORK/radial-hill.tif"
S="$WORK/radial-hill.tif"
same "sample, defaults" "$S" shade "" ""
same "sample, lambert" "$S" shade "METHOD=lambert AZIMUTH=200 ALTITUDE=30" "-m lambert -az 200 -alt 30"
same "sample, curvature (a left to exshade: 3)" "$S" shade "METHOD=curvature" "-m curvature"
same "sample, PNG output" "$S" shade "" "-of PNG" png
same "sample, alpha, Float32" "$S" shade "ALPHA=true OUTPUT_TYPE=Float32" "-alpha -ot Float32"
same "sample, gooch colour map" "$S" shade "COLORMAP=gooch" "--colormap gooch"
same "sample, texture shading" "$S" texture "" "-m texture"
same "sample, texture, detail 1, enhance 4, Float32" "$S" texture \
	"DETAIL=1 ENHANCE=4 OUTPUT_TYPE=Float32" "-m texture --detail 1 --enhance 4 -ot Float32"
same "sample, texture, explicit defaults pass nothing" "$S" texture \
	"DETAIL=0.6666666666666666 ENHANCE=2 ZFACTOR=1 SCALE=0 BAND=1" "-m texture"
same "sample, explicit defaults pass nothing" "$S" shade \
	"METHOD=exaggerated AZIMUTH=315 ALTITUDE=45 ZFACTOR=1 SCALE=0 SCALES=0 POWER=-0.5 SIGMA=1 CONTRAST=1 SMOOTH=pyramid PRINCIPAL=0 OUTPUT_TYPE=Byte BAND=1 ALG=Horn" ""
# Sky-view factor, Openness, Slope (Float32 by default: the quantity)
# and Layered relief (the vat preset as a choice).
same "sample, sky-view factor" "$S" svf "" "-m svf -ot Float32"
same "sample, sky-view factor, every option" "$S" svf \
	"RADIUS=300m DIRECTIONS=24 NOISE=2 STRETCH=0.7,1 AERIAL=0.5 ZFACTOR=2 OUTPUT_TYPE=Byte" \
	"-m svf --radius 300m --directions 24 --noise-removal 2 --stretch 0.7,1 --aerial 0.5 -z 2"
same "sample, openness" "$S" openness "" "-m openness -ot Float32"
same "sample, negative openness, Byte" "$S" openness "OPENNESS=openness-negative RADIUS=12 OUTPUT_TYPE=Byte" \
	"-m openness-negative --radius 12"
same "sample, slope" "$S" slope "" "-m slope -ot Float32"
same "sample, slope, ZT, UInt16" "$S" slope "ALG=ZevenbergenThorne OUTPUT_TYPE=UInt16 STRETCH=0,30" \
	"-m slope -alg ZevenbergenThorne -ot UInt16 --stretch 0,30"
same "sample, layered relief (vat)" "$S" layered "PRESET=vat" "--preset vat"
same "sample, layered relief, nothing set" "$S" layered "" ""
same "sample, layered relief, Horn under the preset" "$S" layered "PRESET=vat ALG=Horn ALTITUDE=45" "--preset vat -alg Horn -alt 45"
same "sample, layers over exaggerated shading, aerial" "$S" layered \
	"BOTTOM=exaggerated LAYERS='svf:multiply:0.5 slope:soft:0.3:0:40' AERIAL=0.6 RADIUS=15" \
	"-m exaggerated --layer svf:multiply:0.5 --layer slope:soft:0.3:0:40 --aerial 0.6 --radius 15"

if [ -d "$SHARED_DATA" ]; then
	# copies, as for the sample: QGIS wrote n43.tif.aux.xml into the
	# shared folder
	cp "$SHARED_DATA/n43.tif" "$SHARED_DATA/terra_elev_luxembourg.tif" "$WORK/"
	N43="$WORK/n43.tif"
	LUX="$WORK/terra_elev_luxembourg.tif"
	same "n43 (degrees), defaults" "$N43" shade "" ""
	same "n43, every shading option" "$N43" shade \
		"AZIMUTH=280.5 ALTITUDE=35 ZFACTOR=2 EXAGGERATION=12 SCALES=6 POWER=-1 SIGMA=1.5 CONTRAST=2 SMOOTH=exact PRINCIPAL=1e-4 OUTPUT_TYPE=UInt16 CREATION_OPTIONS=COMPRESS=DEFLATE\|PREDICTOR=2" \
		"-az 280.5 -alt 35 -z 2 -a 12 -n 6 -p -1 --sigma 1.5 --contrast 2 --smooth exact --principal 1e-4 -ot UInt16 -co COMPRESS=DEFLATE -co PREDICTOR=2"
	same "n43, Zevenbergen-Thorne, sigma on the ground" "$N43" shade \
		"ALG=ZevenbergenThorne SIGMA=120m METHOD=exaggerated" "-alg ZevenbergenThorne --sigma 120m"
	same "n43, scale and focus (a point in EPSG:4326)" "$N43" shade \
		"SCALE=111120 FOCUS='-79.5,43.4 [EPSG:4326]' FOCUS_RADIUS=20000" \
		"-s 111120 --focus -79.5,43.4 --focus-radius 20000"
	same "n43, focus given in EPSG:3857, converted to the DEM's CRS" "$N43" shade \
		"FOCUS='-8849679.0,5373897.0 [EPSG:3857]'" \
		"--focus $($QGIS_PYTHON -c 'from osgeo import osr; s=osr.SpatialReference(); s.ImportFromEPSG(3857); t=osr.SpatialReference(); t.ImportFromEPSG(4326); t.SetAxisMappingStrategy(osr.OAMS_TRADITIONAL_GIS_ORDER); s.SetAxisMappingStrategy(osr.OAMS_TRADITIONAL_GIS_ORDER); x,y,_=osr.CoordinateTransformation(s,t).TransformPoint(-8849679.0,5373897.0); print(repr(x)+","+repr(y))')"
	same "n43, two lights, duotone" "$N43" colour2d "" "--colormap2d duotone"
	same "n43, two lights, gray2d, -az2 100" "$N43" colour2d "COLORMAP2D=gray2d AZIMUTH2=100 METHOD=toon" \
		"--colormap2d gray2d -az2 100 -m toon"
	cat > "$WORK/tint.txt" <<-TINT
	nv 0 0 0 0
	0 70 120 160
	80 110 160 90
	200 200 180 120
	400 255 255 255
	TINT
	same "n43, tint" "$N43" tint "TINT=$WORK/tint.txt" "--tint $WORK/tint.txt"
	same "n43, tint, soft light, alpha" "$N43" tint "TINT=$WORK/tint.txt BLEND=soft ALPHA=true" \
		"--tint $WORK/tint.txt --blend soft -alpha"
	same "Luxembourg (nodata), defaults" "$LUX" shade "" ""
	same "Luxembourg, alpha, Float32, exact" "$LUX" shade "ALPHA=1 OUTPUT_TYPE=Float32 SMOOTH=exact" \
		"-alpha -ot Float32 --smooth exact"
	same "Luxembourg, two lights" "$LUX" colour2d "AZIMUTH=300 AZIMUTH2=30" "--colormap2d duotone -az 300 -az2 30"
	same "Luxembourg, tint" "$LUX" tint "TINT=$WORK/tint.txt" "--tint $WORK/tint.txt"
	same "n43, sky-view factor" "$N43" svf "DIRECTIONS=12" "-m svf --directions 12 -ot Float32"
	same "n43, slope, scale" "$N43" slope "SCALE=111120" "-m slope -s 111120 -ot Float32"
	same "Luxembourg (nodata), vat" "$LUX" layered "PRESET=vat" "--preset vat"
	same "Luxembourg, negative openness" "$LUX" openness "OPENNESS=openness-negative" "-m openness-negative -ot Float32"
	same "n43, texture, detail 1.5, UInt16" "$N43" texture "DETAIL=1.5 OUTPUT_TYPE=UInt16" \
		"-m texture --detail 1.5 -ot UInt16"
	same "Luxembourg (nodata), texture, alpha, Float32" "$LUX" texture \
		"ALPHA=true OUTPUT_TYPE=Float32" "-m texture -alpha -ot Float32"
	same "Luxembourg, texture, tint" "$LUX" texture "TINT=$WORK/tint.txt ENHANCE=3" \
		"-m texture --tint $WORK/tint.txt --enhance 3"
else
	echo "# $SHARED_DATA not found: the n43 and Luxembourg cases are not run"
fi

# Tile pyramid: the MBTiles file exshade --tiles writes, byte for byte.
# tiles NAME 'QGIS PARAMS' 'CLI OPTIONS'
tiles() {
	local name=$1 qparams=$2 cli=$3
	n=$((n + 1))
	local q="$WORK/q$n.mbtiles" c="$WORK/c$n.mbtiles"
	# shellcheck disable=SC2086
	if ! eval qp run exshade:tiles -- INPUT="$S" $qparams OUTPUT="$q" > "$WORK/qp.out" 2>&1; then
		bad "$name: qgis_process run exshade:tiles failed"; sed 's/^/    /' "$WORK/qp.out"; return
	fi
	# shellcheck disable=SC2086
	if ! eval '"$EXSHADE" -q --tiles' $cli '"$S" "$c"' > "$WORK/cli.out" 2>&1; then
		bad "$name: exshade --tiles $cli failed"; sed 's/^/    /' "$WORK/cli.out"; return
	fi
	if cmp -s "$q" "$c"; then
		ok "$name: exshade:tiles $qparams = exshade --tiles $cli, byte for byte"
	else
		bad "$name: exshade:tiles $qparams and exshade --tiles $cli differ"
	fi
}
tiles "sample pyramid, defaults" "" ""
tiles "sample pyramid, zooms, 512 px, webp, name, E, lambert" \
	"ZOOM=11-13 TILE_SIZE=512 TILE_FORMAT=webp TILE_NAME=hill ZOOM_EXAGGERATION=1.5 METHOD=lambert AZIMUTH=300" \
	"--zoom 11-13 --tile-size 512 --tile-format webp --tile-name hill --zoom-exaggeration 1.5 -m lambert -az 300"
tiles "sample pyramid, gooch colour map, explicit defaults pass nothing" \
	"ZOOM=12-13 COLORMAP=gooch TILE_SIZE=256 TILE_FORMAT=png ZOOM_EXAGGERATION=0" \
	"--zoom 12-13 --colormap gooch"
if GDAL_PAM_ENABLED=NO gdalinfo "$WORK/q$n.mbtiles" 2> /dev/null | grep -q '^Driver: MBTiles'; then
	ok "the pyramid opens as a raster (GDAL's MBTiles driver)"
else
	bad "GDAL does not open the pyramid"
fi
rc=0
qp run exshade:tiles -- INPUT="$S" OUTPUT="$WORK/pyramid.tif" > "$WORK/qp.out" 2>&1 || rc=$?
if [ "$rc" -ne 0 ] && grep -q 'name it NAME.mbtiles' "$WORK/qp.out" && [ ! -e "$WORK/pyramid.tif" ]; then
	ok "exshade:tiles into a .tif: refused, saying so"
else
	bad "exshade:tiles into a .tif: status $rc:"; sed 's/^/    /' "$WORK/qp.out"
fi

# A bad parameter: exshade's own message, exit status not 0, no output.
"$EXSHADE" -q -alt 100 "$S" "$WORK/x.tif" 2> "$WORK/cli.err" || true
msg=$(head -1 "$WORK/cli.err")
rc=0
qp run exshade:shade -- INPUT="$S" ALTITUDE=100 OUTPUT="$WORK/bad.tif" > "$WORK/qp.out" 2>&1 || rc=$?
if [ "$rc" -ne 0 ] && [ -n "$msg" ] && grep -qF -- "$msg" "$WORK/qp.out" && [ ! -e "$WORK/bad.tif" ]; then
	ok "ALTITUDE=100: fails (status $rc) with exshade's message ($msg), no output"
else
	bad "ALTITUDE=100: status $rc, expected exshade's '$msg':"; sed 's/^/    /' "$WORK/qp.out"
fi
rc=0
qp run exshade:tint -- INPUT="$S" TINT="$WORK/none.txt" OUTPUT="$WORK/bad.tif" > "$WORK/qp.out" 2>&1 || rc=$?
"$EXSHADE" -q --tint "$WORK/none.txt" "$S" "$WORK/x.tif" 2> "$WORK/cli.err" || true
msg=$(head -1 "$WORK/cli.err")
if [ "$rc" -ne 0 ] && grep -qF -- "$msg" "$WORK/qp.out" && [ ! -e "$WORK/bad.tif" ]; then
	ok "a missing tint file: fails with exshade's message ($msg)"
else
	bad "a missing tint file: status $rc, expected '$msg':"; sed 's/^/    /' "$WORK/qp.out"
fi

# The provider's setting: exshade off PATH, its path in the settings.
# An installed exshade beside the shell's tools (the package's
# /usr/bin/exshade) cannot be taken off PATH without them: then skip.
installed=$(command -v grep | sed 's|/grep$||')
if [ -x "$installed/exshade" ]; then
	echo "skip: an exshade is installed in $installed, beside grep and sed: the off-PATH cases need a PATH without it"
else
PATH_SAVED=$PATH
PATH=$(echo "$PATH" | tr ':' '\n' | while read -r d; do
	[ -x "$d/exshade" ] || printf '%s:' "$d"; done)
PATH=${PATH%:}
rc=0
qp run exshade:shade -- INPUT="$S" OUTPUT="$WORK/nopath.tif" > "$WORK/qp.out" 2>&1 || rc=$?
if [ "$rc" -ne 0 ] && grep -q 'exshade not found on PATH' "$WORK/qp.out"; then
	ok "exshade off PATH, no setting: fails saying so"
else
	bad "exshade off PATH: status $rc:"; sed 's/^/    /' "$WORK/qp.out"
fi
printf '\n[Processing]\nConfiguration\\EXSHADE_PATH=%s\n' "$EXSHADE_REAL" >> "$QGIS_INI"
if qp run exshade:shade -- INPUT="$S" OUTPUT="$WORK/setting.tif" > "$WORK/qp.out" 2>&1 &&
	grep -qF "$EXSHADE_REAL" "$WORK/qp.out"; then
	check "exshade off PATH, its path in Processing's settings: runs it" $SAME "$WORK/setting.tif" "$WORK/c1.tif"
else
	bad "the EXSHADE_PATH setting: not used:"; sed 's/^/    /' "$WORK/qp.out"
fi
PATH=$PATH_SAVED
fi
finish
