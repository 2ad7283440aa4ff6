#!/bin/sh
# A pyramid seen in a real web map: an XYZ tile folder served over HTTP
# (python3 -m http.server on 127.0.0.1, an ephemeral high port), shown by
# Leaflet (the npm package's own dist build, from a local folder) in
# headless Chromium at an integer zoom, and the screenshot compared with
# the mosaic built from the tile files by the Web Mercator formulas
# (tests/webmap/mosaic.py): equal pixel for pixel, and the page's pixel
# origin and the tiles it loaded and missed (404s for empty ground) equal
# the formulas'.  Views inside the DEM, over its edges and the empty
# ground around it, an odd-sized map, 512-pixel tiles, WebP tiles; the
# browser's compositing of grey+alpha PNG and RGBA WebP over the map's
# background checked first on all 65536 colour and alpha pairs; a mosaic
# one pixel off must be seen.  tests/webmap/README.md has the details.
. "$SRCDIR/tests/lib.sh"
need_python
WEBMAP=$SRCDIR/tests/webmap
LEAFLET=${LEAFLET_DIST:-$TOOLS/webmap/npm/node_modules/leaflet/dist}
BG=200,210,220          # the map's background, not a grey

find_chromium
if [ -z "$CHROMIUM" ]; then
	echo "SKIP: no chromium (Debian: apt-get install chromium)"
	exit 77
fi
if [ ! -f "$LEAFLET/leaflet.js" ] || [ ! -f "$LEAFLET/leaflet.css" ]; then
	echo "SKIP: no Leaflet in $LEAFLET (from the top of the build tree:"
	echo "  npm install --prefix tests/webmap/npm --no-save --no-package-lock --no-audit --no-fund leaflet@1.9.4"
	echo "or LEAFLET_DIST=the dist folder of an installed leaflet package)"
	exit 77
fi

# ---- the tiles under test --------------------------------------------
# make_tiles DEM OUT ZOOMS SIZE FORMAT: the XYZ folder OUT/{z}/{x}/{y}.FORMAT
# of DEM's shaded relief at zooms ZOOMS (MIN-MAX), tiles of SIZE pixels
# (256 or 512), FORMAT png (grey+alpha) or webp (RGBA).  TILE_MAKER says
# whose: gdal2tiles (gdaldem hillshade, then gdal2tiles.py --xyz) or
# exshade (its own pyramid).
TILE_MAKER=${TILE_MAKER:-exshade}
make_tiles_exshade() {
	"$EXSHADE" -q --tiles --zoom "$3" --tile-size "$4" --tile-format "$5" "$1" "$2"
}
make_tiles_gdal2tiles() {
	local src=$WORK/hillshade.tif
	gdaldem hillshade -q "$1" "$src" || return 1
	if [ "$5" = webp ]; then   # WebP takes 3 or 4 bands: grey thrice, nodata for the alpha
		gdal_translate -q -b 1 -b 1 -b 1 -a_nodata 0 "$src" "$WORK/hillshade3.tif" || return 1
		src=$WORK/hillshade3.tif
	fi
	gdal2tiles.py -q --xyz -w none --processes 1 -z "$3" --tilesize "$4" \
		--tiledriver "$(echo "$5" | tr a-z A-Z)" "$src" "$2"
}
make_tiles() { "make_tiles_$TILE_MAKER" "$@"; }
# ------------------------------------------------------------------------
if [ "$TILE_MAKER" = gdal2tiles ] && ! command -v gdal2tiles.py > /dev/null 2>&1; then
	echo "SKIP: no gdal2tiles.py (Debian: apt-get install python3-gdal)"
	exit 77
fi

# The site: the page, Leaflet's dist folder and the tile folders.
SITE=$WORK/site
mkdir "$SITE"
cp "$WEBMAP/map.html" "$SITE/"
ln -s "$LEAFLET" "$SITE/leaflet"
# Port 0: the kernel gives a free ephemeral port, which the server prints.
"$PYTHON" -u -m http.server --bind 127.0.0.1 --directory "$SITE" 0 \
	> "$WORK/http.out" 2> "$WORK/http.log" &
HTTP_PID=$!
trap 'kill "$HTTP_PID" 2> /dev/null; wait "$HTTP_PID" 2> /dev/null; rm -rf "$WORK"' EXIT
trap 'exit 1' HUP INT TERM
PORT=
for _ in $(seq 100); do
	PORT=$(sed -n 's/^Serving HTTP on 127\.0\.0\.1 port \([0-9]*\).*/\1/p' "$WORK/http.out")
	[ -n "$PORT" ] && break
	kill -0 "$HTTP_PID" 2> /dev/null || break
	sleep 0.1
done
if [ -n "$PORT" ]; then
	ok "http.server on 127.0.0.1 port $PORT (pid $HTTP_PID)"
else
	bad "http.server did not start"; sed 's/^/    /' "$WORK/http.log"; finish
fi

# shoot NAME FOLDER EXT SIZE Z W H LAT LON: the page's screenshot
# $WORK/NAME.png of the map of SITE/FOLDER; its report in $WORK/NAME.json
shoot() {
	"$PYTHON" "$WEBMAP/shot.py" "http://127.0.0.1:$PORT/map.html?tiles=$2/{z}/{x}/{y}.$3&size=$4&z=$5&lat=$8&lon=$9&bg=$BG" \
		"$6" "$7" "$WORK/$1.png" > "$WORK/$1.json" 2> "$WORK/shot.err" && return 0
	bad "$1: no screenshot"; sed 's/^/    /' "$WORK/shot.err"
	return 1
}
# results NAME: mosaic.py's lines in $WORK/cmp.out as cases
results() {
	while IFS= read -r line; do
		case $line in
		"ok - "*) ok "$1: ${line#ok - }" ;;
		*) bad "$1: ${line#FAIL - }" ;;
		esac
	done < "$WORK/cmp.out"
	[ -s "$WORK/cmp.out" ] || { bad "$1: mosaic.py said nothing"; sed 's/^/    /' "$WORK/cmp.err"; }
}
# show NAME FOLDER EXT SIZE Z W H FX FY: the map of SITE/FOLDER (tiles of
# SIZE pixels) at zoom Z, W x H, centred at fractions FX, FY of the DEM's
# extent, against the mosaic of the tile files
show() {
	local name=$1 folder=$2 ext=$3 size=$4 z=$5 w=$6 h=$7 lat lon
	set -- $("$PYTHON" "$WEBMAP/mosaic.py" place "$DEM" "$z" "$w" "$h" "$8" "$9")
	lat=$1 lon=$2
	shoot "$name" "$folder" "$ext" "$size" "$z" "$w" "$h" "$lat" "$lon" || return
	"$PYTHON" "$WEBMAP/mosaic.py" compare "$SITE/$folder" "$WORK/$name.png" "$lat" "$lon" "$z" \
		--tile "$size" --ext "$ext" --bg "$BG" --page "$(cat "$WORK/$name.json")" \
		> "$WORK/cmp.out" 2> "$WORK/cmp.err"
	results "$name"
	last_args="$SITE/$folder|$WORK/$name.png|$lat|$lon|$z|--tile|$size|--ext|$ext"
}

# The browser's compositing: one tile of every colour and alpha pair.
for ext in png webp; do
	"$PYTHON" "$WEBMAP/mosaic.py" calibration "$SITE/cal-$ext" "$ext"
	set -- $("$PYTHON" "$WEBMAP/mosaic.py" place - 2 256 256)
	if shoot "compositing $ext" "cal-$ext" "$ext" 256 2 256 256 "$1" "$2"; then
		"$PYTHON" "$WEBMAP/mosaic.py" composite "$WORK/compositing $ext.png" "$BG" "$ext" \
			> "$WORK/cmp.out" 2> "$WORK/cmp.err"
		results "compositing $ext"
	fi
done

# A fractal DEM, 1024 x 1024 at 30 m (about 45.3 N, 15.2 E): native zoom
# 11 (res(11) cos(45.3) = 53.7 m, res(12) cos(45.3) = 26.9 m < 30 m),
# whole in a map at zoom 10.
DEM=$WORK/fractal.tif
"$SAMPLES/make-sample" fractal "$DEM" 1024
check "$TILE_MAKER: png tiles, zooms 10-11" make_tiles "$DEM" "$SITE/png" 10-11 256 png
check "$TILE_MAKER: 512-pixel png tiles, zooms 10-11" make_tiles "$DEM" "$SITE/png512" 10-11 512 png
check "$TILE_MAKER: webp tiles, zoom 11" make_tiles "$DEM" "$SITE/webp" 11 256 webp

show "inside, z11" png png 256 11 800 600 0.5 0.5
show "whole DEM and the empty ground around, z10" png png 256 10 1024 768 0.5 0.5
show "a corner, odd size, z11" png png 256 11 801 601 0.02 0.97
show "512-pixel tiles, z12" png512 png 512 12 900 700 0.8 0.3
show "webp, z11" webp webp 256 11 640 480 0.3 0.2

# The comparison sees a mosaic one pixel off (the last view's).
IFS='|'; set -- $last_args; unset IFS
"$PYTHON" "$WEBMAP/mosaic.py" compare "$@" --bg "$BG" --shift 1,0 > "$WORK/cmp.out" 2> "$WORK/cmp.err"
if grep -q '^FAIL - screenshot = mosaic.*pixels differ' "$WORK/cmp.out"; then
	ok "a mosaic one pixel to the right is seen: $(sed -n 's/^FAIL - [^:]*: //p' "$WORK/cmp.out")"
else
	bad "a mosaic one pixel to the right passed: $(cat "$WORK/cmp.out" "$WORK/cmp.err")"
fi

# The server answered every request with the file (200) or its absence (404).
if grep -q '" [0-9][0-9][0-9] ' "$WORK/http.log" &&
   ! grep '" [0-9][0-9][0-9] ' "$WORK/http.log" | grep -qv '" \(200\|404\) '; then
	ok "http.server: $(grep -c '" 200 ' "$WORK/http.log") files served, $(grep -c '" 404 ' "$WORK/http.log") absent"
else
	bad "http.server's answers: $(grep '" [0-9][0-9][0-9] ' "$WORK/http.log" | grep -v '" \(200\|404\) ' | head -3)"
fi
kill "$HTTP_PID" && wait "$HTTP_PID" 2> /dev/null
kill -0 "$HTTP_PID" 2> /dev/null && bad "http.server still running" || ok "http.server stopped"
finish
