#!/bin/sh
# --tune: the tuning page, in a real browser (headless Chromium, software
# WebGL2).  For each URL fragment the page's picture (the PNG data URL it
# writes into #result) is compared with exshade's own render of the same
# settings and region by tests/tune_compare.py: within 1 Byte level on
# 99 % of the valid pixels, never more than 3 off.  Windows at full
# resolution on a DEM in degrees, one with holes and a projected one; the
# whole DEM averaged down against gdalwarp -r average -ts W H; bad
# fragments, refused inputs and options, an unwritable PAGE; escaping of
# the file name; no network in the page.  TUNE_SCREENSHOT=FILE saves a
# screenshot of a page there (doc/pictures.sh uses it for the README).
. "$SRCDIR/tests/lib.sh"
need_python
DATA=$SHARED_DATA
JACK=$DATA/jacksboro_fault_dem.tif
LUX=$DATA/terra_elev_luxembourg.tif
OLINDA=$DATA/olinda_dem_utm25s.tif
FORT=$DATA/pysheds_dem_fortworth.tif
COMPARE=$SRCDIR/tests/tune_compare.py
CLI_EXTRA=
WINPX=
unset CLI_FRAG

# ---- errors (no browser needed) ----
DEM=$SAMPLES/radial-hill.tif
expect_error "--tune -m igor" 2 'tune.*exaggerated, toon, cosine, lambert or texture' -- \
	--tune -m igor "$DEM" "$WORK/p.html"
expect_error "--tune-size without --tune" 2 'tune-size: applies only with --tune' -- \
	--tune-size 300 "$DEM" "$WORK/p.tif"
expect_error "--tune-size with a window" 2 'tune-size: a window' -- \
	--tune --tune-size 300 -srcwin 0 0 10 10 "$DEM" "$WORK/p.html"
expect_error "--tune --tint" 2 'tint is not on the page' -- \
	--tune --tint "$SRCDIR/doc/tint-jacksboro.txt" "$DEM" "$WORK/p.html"
expect_error "--tune --colormap FILE" 2 "colour maps are gray, gamma, gooch" -- \
	--tune --colormap "$SRCDIR/doc/tint-jacksboro.txt" "$DEM" "$WORK/p.html"
expect_error "--tune-size 8" 2 'tune-size: 8 is out of range' -- \
	--tune --tune-size 8 "$DEM" "$WORK/p.html"
expect_error "--tune to standard output" 2 'PAGE' -- --tune "$DEM" -
no_leftovers "$WORK/p.html" && ok "usage errors leave nothing" || bad "usage errors left files"
echo "not a raster" > "$WORK/text.tif"
expect_error "--tune on an input exshade refuses" 1 'text.tif' -- \
	--tune "$WORK/text.tif" "$WORK/p.html"
no_leftovers "$WORK/p.html" && ok "refused input leaves nothing" || bad "refused input left files"
expect_error "--tune on a missing input" 1 'no-such.tif' -- \
	--tune "$WORK/no-such.tif" "$WORK/p.html"
touch "$WORK/file"
expect_error "--tune, PAGE in a folder that is a file" 1 'cannot create the page' -- \
	--tune -q "$DEM" "$WORK/file/p.html"
expect_error "--tune, PAGE in a missing folder" 1 'p.html: cannot create the page: No such file' -- \
	--tune -q "$DEM" "$WORK/missing/p.html"
no_leftovers "$WORK/p.html" && ok "unwritable PAGE leaves nothing" || bad "unwritable PAGE left files"
expect_error "--tune -srcwin past the raster" 1 'srcwin window' -- \
	--tune -q -srcwin 500 500 100 100 "$DEM" "$WORK/p.html"
no_leftovers "$WORK/p.html" && ok "bad window leaves nothing" || bad "bad window left files"

# ---- the page itself (browser) ----
find_chromium
if [ -z "$CHROMIUM" ]; then
	echo "SKIP: no chromium (Debian: apt-get install chromium) for the page's cases ($CASES error cases ran, $FAILS failed)"
	exit 77
fi
need_shared_data

# The CLI options of a fragment's settings.
cli_args() {
	echo "$1" | tr '&' '\n' | while IFS='=' read -r k v; do
		case $k in
		az) echo "-az $v" ;; alt) echo "-alt $v" ;; a) echo "-a $v" ;;
		p) echo "-p $v" ;; contrast) echo "--contrast $v" ;; b) echo "-n $v" ;;
		z) echo "-z $v" ;; method) echo "-m $v" ;; az2) echo "-az2 $v" ;;
		gamma) echo "--gamma $v" ;; enhance) echo "--enhance $v" ;;
		colormap) case $v in
			duotone) echo "--colormap2d duotone" ;;
			*) echo "--colormap $v" ;;
			esac ;;
		esac
	done | tr '\n' ' '
}

# compare NAME PAGE FRAGMENT DEM WINDOW-OPTION...: exshade's render with
# the fragment's settings, and a line of the list that tune_compare.py
# checks the page's picture against it with (all pages in one browser,
# at the end).
LIST=$WORK/list
: > "$LIST"
renders=0
compare() {
	local name=$1 page=$2 frag=$3 dem=$4; shift 4
	local win="$*" out cli=${CLI_FRAG-$frag}
	renders=$((renders + 1))
	out=$WORK/render$renders.tif
	# shellcheck disable=SC2046,SC2086
	if ! "$EXSHADE" -q $CLI_EXTRA $(cli_args "$cli") $win "$dem" "$out" > "$WORK/cli.err" 2>&1; then
		bad "$name: exshade $(cli_args "$cli") failed"; sed 's/^/    /' "$WORK/cli.err"
		return
	fi
	set -- $win
	local xywh=$WINPX
	[ $# -eq 5 ] && [ "$1" = -srcwin ] && xywh="$2 $3 $4 $5"
	printf '%s\t%s\t%s\t%s\t%s\n' "$page" "$frag" "$out" "$dem" "$xywh" >> "$LIST"
}
# The list's results as test cases.
run_list() {
	"$PYTHON" "$COMPARE" "$@" "$LIST" > "$WORK/cmp.out" 2> "$WORK/cmp.err"
	while IFS= read -r line; do
		case $line in
		"ok - "*) ok "${line#ok - }" ;;
		*) bad "${line#FAIL - }" ;;
		esac
	done < "$WORK/cmp.out"
	n=$(wc -l < "$LIST"); got=$(wc -l < "$WORK/cmp.out")
	[ "$n" -eq "$got" ] || { bad "tune_compare.py: $got results for $n pages"; sed 's/^/    /' "$WORK/cmp.err"; }
	: > "$LIST"
}

# A window at full resolution on a DEM in degrees (geodesic spacing):
# every setting moved, one at a time, then several together.
WIN="-srcwin 60 50 280 230"
check "page for a window of $(basename "$JACK")" "$EXSHADE" -q --tune $WIN "$JACK" "$WORK/jack.html"
for frag in "" "az=300" "alt=20" "a=60" "p=-1.2" "contrast=1.6" "b=4" "z=2.5" \
	"method=toon&a=5" "method=cosine" "method=lambert&az=200&alt=35" \
	"colormap=gamma&gamma=1.8" "colormap=gooch" "colormap=duotone&az2=120" \
	"az=300&alt=40&a=25&p=-0.7&contrast=1.2&b=7&z=2&method=toon&colormap=gooch" \
	"az=10&alt=60&a=45&p=-0.3&contrast=0.8&b=6&z=1.7&colormap=duotone&az2=200"; do
	compare jacksboro "$WORK/jack.html" "$frag" "$JACK" $WIN
done

# -projwin: the window in map coordinates (pixels 16 159 120 120).
WIN="-projwin -84.4 36.6 -84.3 36.5"
check "page for a -projwin window" "$EXSHADE" -q --tune $WIN "$JACK" "$WORK/projwin.html"
WINPX="16 159 120 120"
compare projwin "$WORK/projwin.html" "b=8&alt=35" "$JACK" $WIN
WINPX=

# Holes (nodata outside Luxembourg's border), in degrees.
WIN="-srcwin 4 3 86 84"
check "page for a window of $(basename "$LUX")" "$EXSHADE" -q --tune $WIN "$LUX" "$WORK/lux.html"
for frag in "" "a=50&b=5&z=3" "method=lambert" "colormap=duotone&az2=90&alt=30"; do
	compare luxembourg "$WORK/lux.html" "$frag" "$LUX" $WIN
done

# A projected DEM (UTM), Float32, with a --sigma of its own (fixed on the
# page: the CLI is given it too).
WIN="-srcwin 10 10 90 90"
check "page for a window of $(basename "$OLINDA")" "$EXSHADE" -q --tune --sigma 1.5 -n 5 $WIN "$OLINDA" "$WORK/olinda.html"
CLI_EXTRA="--sigma 1.5"
for frag in "b=3&a=40" "z=5&p=0"; do
	compare olinda "$WORK/olinda.html" "$frag" "$OLINDA" $WIN
done
CLI_EXTRA=

# The whole DEM averaged down by area: the same as the CLI's render of
# gdalwarp -r average -ts W H.
check "averaged page" "$EXSHADE" -q --tune --tune-size 200 "$FORT" "$WORK/fort.html"
size=$(grep -o '"width":[0-9]*,"height":[0-9]*' "$WORK/fort.html" | head -1 | tr -dc '0-9,' | tr ',' ' ')
set -- $size
if [ "$1" = 200 ] && [ "$2" = 196 ] && grep -q '"mode":"average"' "$WORK/fort.html"; then
	ok "averaged page: 367 x 359 to $1 x $2"
else
	bad "averaged page: size $size"
fi
gdalwarp -q -r average -ts "$1" "$2" "$FORT" "$WORK/fort-avg.tif"
for frag in "" "az=120&b=6&a=40"; do
	compare averaged "$WORK/fort.html" "$frag" "$WORK/fort-avg.tif"
done
# A DEM that fits is shown whole, at full resolution.
check "small DEM page" "$EXSHADE" -q --tune "$LUX" "$WORK/whole.html"
grep -q '"mode":"whole","width":95,"height":90' "$WORK/whole.html" &&
	ok "a DEM within --tune-size is shown whole" || bad "whole page: $(grep -o '"mode":"[a-z]*","width":[0-9]*,"height":[0-9]*' "$WORK/whole.html")"
compare whole "$WORK/whole.html" "method=toon" "$LUX"

# Texture shading: the page holds t (at its --detail, fixed) and shades
# its tone live, --enhance and the z factor moving; a window of a DEM in
# degrees, one with holes, the whole DEM averaged down.
WIN="-srcwin 60 50 280 230"
check "texture page for a window of $(basename "$JACK")" "$EXSHADE" -q --tune -m texture --detail 0.9 $WIN "$JACK" "$WORK/tex.html"
CLI_EXTRA="-m texture --detail 0.9"
for frag in "" "enhance=5" "enhance=-2.5" "z=2.5" "colormap=gooch" \
	"colormap=gamma&gamma=1.8&enhance=7&z=0.5"; do
	compare "texture, jacksboro" "$WORK/tex.html" "$frag" "$JACK" $WIN
done
check "texture page for Luxembourg (holes)" "$EXSHADE" -q --tune -m texture "$LUX" "$WORK/luxtex.html"
CLI_EXTRA="-m texture"
compare "texture, Luxembourg" "$WORK/luxtex.html" "enhance=3" "$LUX"
check "texture page averaged" "$EXSHADE" -q --tune -m texture --tune-size 200 "$FORT" "$WORK/forttex.html"
compare "texture, averaged" "$WORK/forttex.html" "enhance=4" "$WORK/fort-avg.tif"
CLI_EXTRA=
grep -q '"texture":true' "$WORK/tex.html" && ! grep -q 'id="n0"' "$WORK/tex.html" &&
	ok "a texture page holds t, no normals" || bad "texture page: no t, or normals"
expect_error "--tune -m texture --colormap2d" 2 'colormap2d: -m texture has no light' -- \
	--tune -m texture --colormap2d duotone "$JACK" "$WORK/p.html"

# A bad fragment value: the setting keeps its default and the page says
# why (the picture is the default render).  Opened by itself, as
# chromium --dump-dom 'file:///..#...&result'.
run_list
CLI_FRAG= compare "bad values" "$WORK/jack.html" "alt=95&method=igor&b=99&z=-1&az=north" "$JACK" -srcwin 60 50 280 230
unset CLI_FRAG
run_list --direct
if grep -q 'alt: 95 is out of range' "$WORK/cmp.out" && grep -q "method: 'igor' is not one of" "$WORK/cmp.out" &&
   grep -q 'b: 99 is out of range' "$WORK/cmp.out" && grep -q 'z: -1 is out of range' "$WORK/cmp.out" &&
   grep -q "az: 'north' is not a number" "$WORK/cmp.out"; then
	ok "bad fragment values keep the defaults and the page says why"
else
	bad "bad fragment values: the page's messages: $(cat "$WORK/cmp.out")"
fi

# The readout under the cursor: #probe=X,Y shows it for page pixel X, Y
# as if the cursor were there (the shader's own c, from a one-pixel
# draw); c, c' and the height against the CLI's Float32 renders of the
# window (c' is the second light's c) and the DEM itself.
probe() {
	local name=$1 frag=$2 x=$3 y=$4 out text want
	profile=$(mktemp -d "$WORK/chromium.XXXXXX")
	text=$("$CHROMIUM" --headless --no-sandbox --disable-gpu --disable-quic --no-first-run \
		--disable-background-networking --disable-component-update --disable-sync \
		--use-angle=swiftshader --enable-unsafe-swiftshader --user-data-dir="$profile" \
		--virtual-time-budget=600000 --dump-dom "file://$WORK/jack.html#$frag&probe=$x,$y" 2> /dev/null |
		sed -n 's/.*<div id="readout"[^>]*>\([^<]*\)<.*/\1/p')
	rm -rf "$profile"
	# shellcheck disable=SC2046
	"$EXSHADE" -q -ot Float32 $(cli_args "$frag") -srcwin 60 50 280 230 "$JACK" "$WORK/probe1.tif" &&
	"$EXSHADE" -q -ot Float32 $(cli_args "$frag" | sed 's/--colormap2d duotone//; s/-az2 /-az /') -srcwin 60 50 280 230 "$JACK" "$WORK/probe2.tif" || {
		bad "$name: the CLI renders failed"; return; }
	want=$("$PYTHON" - "$WORK/probe1.tif" "$WORK/probe2.tif" "$JACK" "$x" "$y" 60 50 <<'PY'
import sys
from osgeo import gdal
x, y, x0, y0 = (int(v) for v in sys.argv[4:8])
v = [float(gdal.Open(f).ReadAsArray(x, y, 1, 1)[0, 0]) for f in sys.argv[1:3]]
h = float(gdal.Open(sys.argv[3]).ReadAsArray(x0 + x, y0 + y, 1, 1)[0, 0])
print(v[0], v[1], h)
PY
)
	if echo "$text" | "$PYTHON" -c '
import re, sys
c1, c2, h = (float(v) for v in sys.argv[1].split())
t = sys.stdin.read()
m = re.search(r"c = ([0-9.]+)(?:, c. = ([0-9.]+))?, height (\S+)", t)
ok = m and abs(float(m.group(1)) - c1) <= 0.006 and abs(float(m.group(3)) - h) <= 1e-3 * max(1, abs(h))
if m and "duotone" in sys.argv[2]:
    ok = ok and m.group(2) is not None and abs(float(m.group(2)) - c2) <= 0.006
sys.exit(0 if ok else 1)' "$want" "$frag"; then
		ok "$name: readout '$text' (CLI: c, c2, height = $want)"
	else
		bad "$name: readout '$text', CLI: c, c2, height = $want"
	fi
}
probe "readout at 100,80" "b=6&z=2&a=40" 100 80
probe "readout at 7,200, duotone" "colormap=duotone&az2=120&alt=30" 7 200
probe "readout at 279,0, lambert" "method=lambert&az=200&alt=35" 279 0
# The texture page's readout: c and t against the CLI's Float32 t (at
# the fragment's z) and its tone.
tprobe() {
	local frag=$1 x=$2 y=$3 text want
	profile=$(mktemp -d "$WORK/chromium.XXXXXX")
	text=$("$CHROMIUM" --headless --no-sandbox --disable-gpu --disable-quic --no-first-run \
		--disable-background-networking --disable-component-update --disable-sync \
		--use-angle=swiftshader --enable-unsafe-swiftshader --user-data-dir="$profile" \
		--virtual-time-budget=600000 --dump-dom "file://$WORK/tex.html#$frag&probe=$x,$y" 2> /dev/null |
		sed -n 's/.*<div id="readout"[^>]*>\([^<]*\)<.*/\1/p')
	rm -rf "$profile"
	# shellcheck disable=SC2046
	"$EXSHADE" -q -ot Float32 -m texture --detail 0.9 $(cli_args "$frag") -srcwin 60 50 280 230 "$JACK" "$WORK/tprobe.tif" ||
		{ bad "texture readout: the CLI render failed"; return; }
	want=$("$PYTHON" - "$WORK/tprobe.tif" "$x" "$y" <<'PY'
import sys
from osgeo import gdal
x, y = int(sys.argv[2]), int(sys.argv[3])
print(float(gdal.Open(sys.argv[1]).ReadAsArray(x, y, 1, 1)[0, 0]))
PY
)
	if echo "$text" | "$PYTHON" -c '
import math, re, sys
t, frag = float(sys.argv[1]), sys.argv[2]
m = re.search(r"enhance=([-0-9.]+)", frag)
e = float(m.group(1)) if m else 2.0
c = 1 / (1 + math.exp(-2 ** (e / 2) * t))
m = re.search(r"c = ([0-9.]+), t = (\S+),", sys.stdin.read())
sys.exit(0 if m and abs(float(m.group(1)) - c) <= 0.0006 and
         abs(float(m.group(2)) - t) <= 1e-4 * max(1, abs(t)) else 1)' "$want" "$frag"; then
		ok "texture readout '$text' (CLI: t = $want)"
	else
		bad "texture readout '$text', CLI: t = $want"
	fi
}
tprobe "enhance=5" 100 80
tprobe "z=3&enhance=-1" 7 200

# The file name is escaped in the HTML and in the script's data.
NAME='x<script>alert(1)<!--&"q'"'"'.tif'
mkdir -p "$WORK/esc"
cp "$LUX" "$WORK/esc/$NAME"
check "page for a hostile file name" "$EXSHADE" -q --tune "$WORK/esc/$NAME" "$WORK/esc.html"
if grep -q '<script>alert' "$WORK/esc.html"; then
	bad "file name not escaped"
else
	ok "file name escaped in the page"
fi
compare "hostile name" "$WORK/esc.html" "" "$WORK/esc/$NAME"
run_list

# Self-contained: nothing fetched from elsewhere.
if grep -Eiq '<(link|img|iframe)|src=|https?://' "$WORK/jack.html"; then
	bad "the page refers to something outside it: $(grep -Eio '<(link|img|iframe)[^>]*|src=[^ >]*|https?://[^ "]*' "$WORK/jack.html" | head -3)"
else
	ok "the page refers to nothing outside it"
fi

# A screenshot (the README's picture, with TUNE_SCREENSHOT).
shot=${TUNE_SCREENSHOT:-$WORK/tune.png}
profile=$(mktemp -d "$WORK/chromium.XXXXXX")
"$CHROMIUM" --headless --no-sandbox --disable-gpu --disable-quic --no-first-run \
	--disable-background-networking --disable-component-update --disable-sync \
	--use-angle=swiftshader --enable-unsafe-swiftshader --hide-scrollbars \
	--user-data-dir="$profile" --virtual-time-budget=60000 --window-size=1100,640 \
	--screenshot="$shot" "file://$WORK/jack.html#az=300&a=40&colormap=gray" > /dev/null 2>&1
if [ -s "$shot" ] && gdalinfo "$shot" 2> /dev/null | grep -q 'Size is 1100, 640'; then
	ok "screenshot $shot"
else
	bad "no screenshot"
fi
finish
