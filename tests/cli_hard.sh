#!/bin/sh
# Hard cases stay numerically stable: each case renders a synthetic DEM
# and asserts values, never just the exit status.  Every output is checked
# for NaN/Inf and range on top of what the case asserts.
. "$SRCDIR/tests/lib.sh"

# grid NAME W H SRS CELL EXPR: an ESRI ASCII grid (text) whose cell (c, r)
# (r = 0 north) is awk's EXPR, made a GeoTIFF with SRS (none: no CRS).
grid() {
	local name=$1 w=$2 h=$3 srs=$4 cell=$5 expr=$6
	awk -v W="$w" -v H="$h" -v S="$cell" 'BEGIN {
		printf "ncols %d\nnrows %d\nxllcorner 500000\nyllcorner 5000000\ncellsize %s\nNODATA_value -9999\n", W, H, S
		for (r = 0; r < H; r++) { line = ""
			for (c = 0; c < W; c++) { v = '"$expr"'; line = line sprintf(" %.9g", v) }
			print line } }' > "$WORK/$name.asc"
	if [ "$srs" = none ]; then
		gdal_translate -q -ot Float32 "$WORK/$name.asc" "$WORK/$name.tif"
	else
		gdal_translate -q -ot Float32 -a_srs "$srs" "$WORK/$name.asc" "$WORK/$name.tif"
	fi
}

# values FILE: the band's values, one a line ("nodata" for nodata).
values() {
	gdal_translate -q -of AAIGrid "$1" "$WORK/v.asc" 2> /dev/null
	awk 'NR == 6 && tolower($1) == "nodata_value" { nd = $2; next }
	     NR > 6 || (NR == 6 && tolower($1) != "nodata_value") {
	         for (i = 1; i <= NF; i++) print ($i == nd ? "nodata" : $i) }' "$WORK/v.asc"
}

# sane NAME FILE: Float32 values all finite and in [0, 1] (or nodata).
sane() {
	if values "$2" | awk '$1 == "nodata" { next }
	     tolower($1) ~ /nan|inf/ || $1 < 0 || $1 > 1 { bad = 1 } END { exit bad }'; then
		ok "$1: finite, in [0,1]"
	else
		bad "$1: NaN, Inf or out of [0,1]:"; values "$2" | sort | uniq -c | sort -rn | head -5
	fi
}

# all_equal NAME FILE VALUE TOL: every valid cell within TOL of VALUE.
all_equal() {
	values "$2" | awk -v v="$3" -v t="$4" '$1 != "nodata" { n++; d = $1 - v; if (d < 0) d = -d; if (d > t || tolower($1) ~ /nan/) { bad++; if (bad < 4) print "    got " $1 " expected " v } }
	     END { if (n == 0) { print "    no valid cell"; exit 1 } exit bad > 0 }' > "$WORK/eq" &&
		ok "$1: every cell = $3" || { bad "$1: cells differ from $3"; cat "$WORK/eq"; }
}

# run NAME OPTIONS... DEM: Float32 render into $WORK/o.tif, then sane,
# and nodata exactly where the DEM has none (NaN as nodata on a valid
# cell would hide from the value checks).
run() {
	local name=$1; shift
	local dem; for dem; do :; done
	if timeout 300 "$EXSHADE" -q -ot Float32 "$@" "$WORK/o.tif" 2> "$WORK/err"; then
		sane "$name" "$WORK/o.tif"
		"$TOOLS/rastercmp" -m "$dem" "$WORK/o.tif" > "$WORK/mask" ||
			{ bad "$name: nodata where the DEM has a value"; cat "$WORK/mask"; }
	else
		bad "$name: failed: $(cat "$WORK/err")"
	fi
}

# k_b for b scales, sigma1 = 1, P = -0.5, K = 1 (method.md section 5)
kb() { awk -v b="$1" -v P="${2:--0.5}" 'BEGIN { s = 0; for (i = 0; i <= b; i++) { sg = (i == 0) ? 1 / sqrt(2) : 2 ^ ((i - 1) / 2); s += sg ^ P; if (i == b) top = sg ^ P } print top / s }'; }
sin45=0.70710678118654752

# --- flat ground: n = (0,0,1), every detail term 0, c = 1/2 + 1/2 k_b sin(alt)
grid flat 40 30 EPSG:32633 10 "100"
grid flat8000 40 30 EPSG:32633 10 "8000"
c=$(awk -v k="$(kb 4)" -v s=$sin45 'BEGIN { printf "%.7f", 0.5 + 0.5 * k * s }')
for sm in pyramid exact; do
	run "flat, --smooth $sm" -n 4 --smooth $sm "$WORK/flat.tif"
	all_equal "flat, --smooth $sm (hand value 1/2 + 1/2 k_b sin 45)" "$WORK/o.tif" "$c" 1e-6
	run "flat at 8000 m, --smooth $sm" -n 4 --smooth $sm "$WORK/flat8000.tif"
	all_equal "flat at 8000 m, --smooth $sm" "$WORK/o.tif" "$c" 1e-6
done
"$EXSHADE" -q -n 4 "$WORK/flat.tif" "$WORK/flatb.tif"
cb=$(awk -v c="$c" 'BEGIN { printf "%d", 1 + int(254 * c + 0.5) }')
all_equal "flat, Byte 1 + round(254 c)" "$WORK/flatb.tif" "$cb" 0
run "flat, -m lambert" -m lambert "$WORK/flat.tif"
all_equal "flat, lambert = sin(alt)" "$WORK/o.tif" $sin45 1e-6

# --- the light at the zenith: the projected light has no direction
run "flat, -alt 90" -alt 90 -n 4 "$WORK/flat.tif"
c90=$(awk -v k="$(kb 4)" 'BEGIN { printf "%.7f", 0.5 + 0.5 * k }')
all_equal "flat, -alt 90 (detail terms 0)" "$WORK/o.tif" "$c90" 1e-6
# a dome under a zenith light: the normal passes through l at the top;
# neighbours must stay close (continuity), nothing NaN
grid dome 64 64 EPSG:32633 10 "2000 - ((c - 31.5)^2 + (r - 31.5)^2) * 0.8"
run "dome, -alt 90" -alt 90 -n 5 "$WORK/dome.tif"
# (away from the raster's edges, whose extrapolated slopes step anyway)
values "$WORK/o.tif" | awk '{ i = NR - 1; r = int(i / 64); c = i % 64 }
	r >= 8 && r < 56 && c > 8 && c < 56 { d = $1 - p; if (d < 0) d = -d; if (d > m) m = d }
	{ p = $1 } END { print "    largest step " m; exit !(m < 0.02) }' > "$WORK/step" &&
	ok "dome, -alt 90: continuous ($(tr -d '\n ' < "$WORK/step" | sed 's/largeststep/largest step between neighbours /') < 0.02, 5 Byte levels)" ||
	bad "dome, -alt 90: a jump between neighbours"

# --- a plane whose normal points exactly at the light (az 315, alt 45):
# zx = -l_x/l_z = sqrt(1/2), zy = -l_y/l_z = -sqrt(1/2); p_i = 0 everywhere
grid facing 48 40 EPSG:32633 10 "1000 + 7.0710678118654752 * c + 7.0710678118654752 * r"
run "plane facing the light" -n 4 "$WORK/facing.tif"
cf=$(awk -v k="$(kb 4)" 'BEGIN { printf "%.6f", 0.5 + 0.5 * k }')
# (within a Byte level: float normals are off by ~1e-7, and the guard eps
# = 1e-3 scales that by a / eps in the detail terms)
values "$WORK/o.tif" | sort | uniq -c | sort -rn | head -1 | awk -v v="$cf" '{ d = $2 - v; if (d < 0) d = -d; exit !(d < 1 / 254) }' &&
	ok "plane facing the light: c = 1/2 + 1/2 k_b (to a Byte level) away from the edges" ||
	bad "plane facing the light: wrong value $(values "$WORK/o.tif" | sort | uniq -c | sort -rn | head -1)"

# --- cliffs, spikes, extreme heights
grid cliff 50 40 EPSG:32633 10 "(c < 25) ? 0 : 1000"
run "1000 m vertical step" -n 5 "$WORK/cliff.tif"
grep -q 'slopes up to' "$WORK/err" && bad "1000 m step: warned of a spike" || ok "1000 m step (slope 25): no spike warning"
grid spike 50 40 EPSG:32633 10 "(c == 25 && r == 20) ? 1e6 : 10"
run "one pixel at 1e6 m" -n 5 "$WORK/spike.tif"
grep -q "^exshade: warning: .*spike.tif: slopes up to 2.5e+04 (a spike, or a nodata value not declared.*rendering with --smooth exact" "$WORK/err" &&
	ok "1e6 m spike: warned, and rendered with exact ($(cat "$WORK/err"))" || bad "spike: no warning: $(cat "$WORK/err")"
grid huge 30 30 EPSG:32633 10 "(c + r) % 2 ? 3e38 : -3e38"
run "heights near the float limits" -n 3 "$WORK/huge.tif"
grid sentinel 40 30 EPSG:32633 30 "(c > 10 && c < 20) ? -32768 : 200 + c"
gdal_translate -q -ot Int16 "$WORK/sentinel.tif" "$WORK/int16.tif"
run "Int16 with undeclared -32768 sentinels" -n 4 "$WORK/int16.tif"
grep -q 'slopes up to.*nodata value not declared' "$WORK/err" && ok "undeclared sentinels: warned" || bad "sentinels: no warning"
gdal_translate -q -a_nodata -32768 "$WORK/int16.tif" "$WORK/int16nd.tif"
run "Int16 with -32768 declared nodata" -n 4 "$WORK/int16nd.tif"
[ -s "$WORK/err" ] && bad "declared sentinels: a message: $(cat "$WORK/err")" || ok "declared sentinels: no warning"
values "$WORK/o.tif" | awk '$1 == "nodata" { n++ } END { exit !(n == 9 * 30) }' &&
	ok "Int16 -32768 nodata: exactly the 270 sentinel cells are nodata" || bad "Int16 nodata count"

# --- nodata patterns
grid allnd 20 20 EPSG:32633 10 "-9999"
run "nodata everywhere" -n 3 "$WORK/allnd.tif"
values "$WORK/o.tif" | awk '$1 != "nodata" { bad = 1 } END { exit bad }' &&
	ok "nodata everywhere: output all nodata" || bad "nodata everywhere: valid cells appeared"
grid onecell 20 20 EPSG:32633 10 "(c == 7 && r == 9) ? 55 : -9999"
run "nodata everywhere but one pixel" -n 3 "$WORK/onecell.tif"
all_equal "one valid pixel: flat, 1/2 + 1/2 k_b sin 45" "$WORK/o.tif" "$(awk -v k="$(kb 3)" -v s=$sin45 'BEGIN { printf "%.7f", 0.5 + 0.5 * k * s }')" 1e-5
grid checker 30 30 EPSG:32633 10 "(c + r) % 2 ? -9999 : 100 + 3 * c"
run "checkerboard of nodata" -n 4 "$WORK/checker.tif"
values "$WORK/o.tif" | awk '$1 == "nodata" { n++ } END { exit !(n == 450) }' &&
	ok "checkerboard: 450 nodata cells in, 450 out" || bad "checkerboard nodata count"
# NaN and Inf without a declared nodata value
"$TOOLS/../samples/make-sample" nan "$WORK/nan.tif"
if gdalinfo "$WORK/nan.tif" | grep -q 'NoData'; then
	bad "NaN case: the test DEM declares a nodata value"
fi
"$EXSHADE" -q -ot Float32 -n 3 "$WORK/nan.tif" "$WORK/o.tif"
sane "NaN and Inf without declared nodata" "$WORK/o.tif"
values "$WORK/o.tif" | awk '$1 == "nodata" { n++ } END { exit !(n == 60) }' &&
	ok "NaN and Inf cells (60) are nodata out, nothing else" || bad "NaN/Inf cells: wrong nodata count"

# --- tiny rasters, and rasters smaller than the kernels
for s in "1 1" "1 9" "9 1" "2 2" "3 3"; do
	set -- $s
	grid "tiny$1x$2" $1 $2 EPSG:32633 10 "10 * c + 3 * r"
	for sm in pyramid exact; do
		run "$1 x $2 raster, -n 13, --smooth $sm" -n 13 --smooth $sm "$WORK/tiny$1x$2.tif"
	done
	run "$1 x $2 raster, lambert" -m lambert "$WORK/tiny$1x$2.tif"
done

# --- geographic tiles at the poles and across the antimeridian
gdal_translate -q -a_srs EPSG:4326 -a_ullr 10 90 11 89 "$WORK/dome.tif" "$WORK/pole.tif"
run "tile touching the north pole" -n 5 "$WORK/pole.tif"
gdal_translate -q -a_srs EPSG:4326 -a_ullr 10 -89 11 -90 "$WORK/dome.tif" "$WORK/spole.tif"
run "tile touching the south pole" -n 5 "$WORK/spole.tif"
"$EXSHADE" --explain "$WORK/pole.tif" | grep -q 'dx' && ok "pole: spacing planned" || bad "pole: no plan"
gdal_translate -q -a_srs EPSG:4326 -a_ullr 179.5 10 180.5 9 "$WORK/dome.tif" "$WORK/anti.tif"
gdal_translate -q -a_srs EPSG:4326 -a_ullr -0.5 10 0.5 9 "$WORK/dome.tif" "$WORK/green.tif"
run "tile across the antimeridian" -n 5 "$WORK/anti.tif"
cp "$WORK/o.tif" "$WORK/anti-o.tif"
run "the same tile at Greenwich" -n 5 "$WORK/green.tif"
check "antimeridian tile = the same tile at Greenwich (spacing depends on latitude only)" \
	"$TOOLS/rastercmp" -e 0 "$WORK/anti-o.tif" "$WORK/o.tif"

# --- extreme parameters
grid bumps 80 60 EPSG:32633 10 "300 * sin(c / 7) * cos(r / 5) + 2 * c"
run "-a 0" -a 0 -n 5 "$WORK/bumps.tif"
"$EXSHADE" -q -ot Float32 -a 0 -n 5 -p 0 --contrast 1 "$WORK/flat.tif" "$WORK/a0flat.tif"
all_equal "-a 0 on flat ground" "$WORK/a0flat.tif" "$(awk -v s=$sin45 'BEGIN { printf "%.7f", 0.5 + 0.5 * s / 6 }')" 1e-6
# -a 0: every detail term is 0 (the layers say so), not only on flat ground
"$EXSHADE" -q -ot Float32 -a 0 -n 5 --layers "$WORK/bumps.tif" "$WORK/a0.tif"
for k in 3 4 5 6 7; do
	gdal_translate -q -b $k "$WORK/a0.tif" "$WORK/a0-$k.tif"
	all_equal "-a 0 on bumps: detail layer $((k - 3)) exactly 0" "$WORK/a0-$k.tif" 0 0
done
run "-a 1e6" -a 1e6 -n 5 "$WORK/bumps.tif"
run "-a 1e9 (the largest)" -a 1e9 -n 5 "$WORK/bumps.tif"
run "--contrast 1e9 (the largest)" --contrast 1e9 -n 5 "$WORK/bumps.tif"
# heights times -z far beyond any slope: every method stays finite
for m in exaggerated lambert cosine toon multidirectional combined igor curvature; do
	for z in 1e200 1e300; do
		run "-m $m -z $z" -m $m -z $z -n 5 "$WORK/bumps.tif"
	done
done
run "-n 1" -n 1 "$WORK/bumps.tif"
run "-n 13 on 80 x 60" -n 13 "$WORK/bumps.tif"
run "-n 16" -n 16 "$WORK/bumps.tif"
run "-p -3" -p -3 -n 13 "$WORK/bumps.tif"
run "-p 3" -p 3 -n 13 "$WORK/bumps.tif"
run "-p 10 --sigma 1e6" -p 10 --sigma 1e6 -n 16 "$WORK/tiny3x3.tif"
run "--sigma larger than the raster" --sigma 200 -n 4 "$WORK/bumps.tif"
run "-z 1e6" -z 1e6 "$WORK/bumps.tif"
run "-alt 0" -alt 0 "$WORK/bumps.tif"

# --- the fast smoothings agree with exact on these cases (the bounds the
# man page states: 99.9 % within 1 level, none beyond 3).  Where one
# cell's slope outweighs its neighbourhood's by 10^3 or more (the spike,
# the float limits, undeclared sentinels) the smoothed normals around it
# depend on the kernels' tails, where any approximation differs from the
# truncated Gaussian: there exshade renders with exact itself, and says so.
for spec in "spike|-n 5" "huge|-n 3" "int16|-n 4"; do
	dem=${spec%%|*}; opts=${spec#*|}
	# shellcheck disable=SC2086
	"$EXSHADE" -q -ot Float32 --smooth exact $opts "$WORK/$dem.tif" "$WORK/ex.tif" 2> "$WORK/err"
	[ -s "$WORK/err" ] && bad "$dem: --smooth exact warned: $(cat "$WORK/err")"
	for sm in pyramid; do
		# shellcheck disable=SC2086
		"$EXSHADE" -q -ot Float32 --smooth $sm $opts "$WORK/$dem.tif" "$WORK/sm.tif" 2> "$WORK/err"
		grep -q "rendering with --smooth exact" "$WORK/err" &&
			check "$dem $opts: --smooth $sm falls back to exact, bit for bit" \
				"$TOOLS/rastercmp" -g -m -e 0 "$WORK/ex.tif" "$WORK/sm.tif" ||
			bad "$dem: --smooth $sm did not fall back: $(cat "$WORK/err")"
	done
done
for dem in bumps cliff checker dome; do
	"$EXSHADE" -q --smooth exact -n 6 "$WORK/$dem.tif" "$WORK/ex.tif"
	for sm in pyramid; do
		"$EXSHADE" -q --smooth $sm -n 6 "$WORK/$dem.tif" "$WORK/sm.tif"
		check "$dem: --smooth $sm within 3 levels of exact, 99.9 % within 1" \
			"$TOOLS/rastercmp" -m -e 3 -f 1:0.001 "$WORK/ex.tif" "$WORK/sm.tif"
	done
done
# the same when the spike is in the last of many tiles, to COG (a stage)
# and averaged down (-outsize): the output restarts cleanly
if [ -n "$PYTHON" ]; then
	"$TOOLS/../samples/make-sample" fractal "$WORK/fs.tif" 700
	"$PYTHON" -c "
from osgeo import gdal
ds = gdal.Open('$WORK/fs.tif', gdal.GA_Update)
b = ds.GetRasterBand(1); a = b.ReadAsArray(); a[690, 695] = 1e6; b.WriteArray(a)" &&
	"$EXSHADE" -q -n 9 --smooth exact "$WORK/fs.tif" "$WORK/fs-ex.tif" &&
	"$EXSHADE" -q -n 9 --smooth exact -outsize 100 100 "$WORK/fs.tif" "$WORK/fs-exs.tif"
	mkdir -p "$WORK/fsout"
	"$EXSHADE" -q -n 9 --mem-limit 16M -of COG "$WORK/fs.tif" "$WORK/fsout/cog.tif" 2> "$WORK/err" &&
		grep -q "rendering with --smooth exact" "$WORK/err" &&
		check "spike in the last of many tiles, COG: falls back to exact, bit for bit" \
			"$TOOLS/rastercmp" -g -m -e 0 "$WORK/fs-ex.tif" "$WORK/fsout/cog.tif" ||
		bad "spike in the last tile: $(cat "$WORK/err")"
	"$EXSHADE" -q -n 9 --mem-limit 16M -outsize 100 100 "$WORK/fs.tif" "$WORK/fsout/small.tif" 2> "$WORK/err" &&
		check "spike, -outsize: falls back to exact, bit for bit" \
			"$TOOLS/rastercmp" -g -m -e 0 "$WORK/fs-exs.tif" "$WORK/fsout/small.tif"
	[ "$(ls -a "$WORK/fsout" | grep -c exshade)" -eq 0 ] && ok "fallback: no stage or temporary left" ||
		bad "fallback left: $(ls -a "$WORK/fsout")"
fi
# and on the small, polar and extreme-parameter cases.  Not on bumps under
# a zenith light: where n_{i+1} points at the light the eps guard turns a
# normal's error into a / eps = 3e4 times as much c_i.
for spec in "tiny1x9|-n 13" "tiny9x1|-n 13" "tiny2x2|-n 13" "tiny3x3|-n 13" "onecell|-n 3" "checker|-n 13" \
            "pole|-n 5" "spole|-n 5" "bumps|-a 1e6 -n 5" "bumps|-p -3 -n 13" "bumps|-p 3 -n 13" \
            "bumps|--sigma 200 -n 4" "dome|-alt 90 -n 9"; do
	dem=${spec%%|*}; opts=${spec#*|}
	# shellcheck disable=SC2086
	"$EXSHADE" -q --smooth exact $opts "$WORK/$dem.tif" "$WORK/ex.tif"
	for sm in pyramid; do
		# shellcheck disable=SC2086
		"$EXSHADE" -q --smooth $sm $opts "$WORK/$dem.tif" "$WORK/sm.tif"
		check "$dem $opts: --smooth $sm within 3 levels of exact, 99.9 % within 1" \
			"$TOOLS/rastercmp" -m -e 3 -f 1:0.001 "$WORK/ex.tif" "$WORK/sm.tif"
	done
done
# wide scales against exact: sigma = 128, 256, 300 and 380 (the fold
# beyond the raster on 800 x 800, and a pyramid deeper than it on 1200)
"$TOOLS/../samples/make-sample" fractal "$WORK/f.tif" 800
"$TOOLS/../samples/make-sample" fractal "$WORK/f1200.tif" 1200
for s in "128 -n 2|f" "256 -n 1|f" "300 -n 1|f1200" "380 -n 1|f1200"; do
	dem=$WORK/${s#*|}.tif; s=${s%|*}
	"$EXSHADE" -q --smooth exact --sigma $s "$dem" "$WORK/ex.tif"
	"$EXSHADE" -q --smooth pyramid --sigma $s "$dem" "$WORK/sm.tif"
	check "pyramid at --sigma $s within the bounds of exact ($(basename "$dem"))" \
		"$TOOLS/rastercmp" -m -e 3 -f 1:0.001 "$WORK/ex.tif" "$WORK/sm.tif"
done
run "pyramid at sigma 1e4, beyond the raster" --smooth pyramid --sigma 1e4 -n 2 "$WORK/f.tif"
finish
