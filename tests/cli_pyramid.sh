#!/bin/sh
# Web map tile pyramids (--tiles, method.md section 13) against the
# definition computed another way: each zoom's tiles against the ordinary
# exshade render of the DEM averaged onto that zoom's grid by gdalwarp
# itself (`gdalwarp -t_srs EPSG:3857 -r average -et 0` onto the zoom's
# whole tiles, from the DEM padded all round with nodata), rendered with
# the same options and -z times E^(zn - z): within 1 level on 99.9 % of the
# valid pixels and 2 at most, transparent exactly where the render is
# nodata, no tile file where it has no valid pixel.  Then: the default
# zooms by the formulas; jobs (--list-blocks, --block) merged out of order
# equal the single run byte for byte, as do other thread counts and
# memory limits; an XYZ folder holds the MBTiles file's tiles; metadata;
# progress; --explain; the errors; an interrupted run leaves nothing
# under OUTPUT's name.
. "$SRCDIR/tests/lib.sh"
need_python
if ! command -v gdalwarp > /dev/null; then
	echo "SKIP: gdalwarp not found (Debian gdal-bin)"
	exit 77
fi
ZT="$TOOLS/zoomdem_tool"
HILL="$SAMPLES/radial-hill.tif"
cd "$WORK" || exit 1

# sql FILE QUERY: the rows of an SQLite query, one a line, columns by |
sql() {
	"$PYTHON" -c 'import sqlite3, sys
for r in sqlite3.connect(sys.argv[1]).execute(sys.argv[2]): print("|".join(map(str, r)))' "$1" "$2"
}

# pad DEM: $WORK/pad.vrt, DEM padded all round by its own size with nodata
pad() {
	local size w h nd p
	size=$(gdalinfo "$1" | sed -n 's/^Size is \([0-9]*\), \([0-9]*\)/\1 \2/p')
	w=${size% *} h=${size#* }
	nd=$(gdalinfo "$1" | sed -n 's/.*NoData Value=//p' | head -1)
	[ -n "$nd" ] || nd=-9999
	p=$w; [ "$h" -gt "$p" ] && p=$h
	gdal_translate -q -of VRT -srcwin -$p -$p $((w + 2 * p)) $((h + 2 * p)) \
		-a_nodata "$nd" "$1" "$WORK/pad.vrt"
}

# against NAME DEM OUT T EXT ZMIN ZMAX [OPTIONS...]: the pyramid OUT (an
# XYZ folder, made here with OPTIONS, words without spaces) zoom by zoom
# against the render of gdalwarp's DEM(z) with the same OPTIONS and -z
# times E^(zn - z), E = 2^0.3
against() {
	local name=$1 dem=$2 out=$3 t=$4 ext=$5 za=$6 zb=$7 zn z x0 y0 w h g
	shift 7
	local opts="$*"
	"$EXSHADE" -q --tiles --zoom "$za-$zb" --tile-size "$t" --tile-format "$ext" \
		$opts "$dem" "$out" || { bad "$name: exshade --tiles failed"; return; }
	pad "$dem" || { bad "$name: padding failed"; return; }
	zn=$("$ZT" plan "$dem" "$t" | awk '{print $2}')
	# the options' own -z (default 1) and the others
	local zf rest
	zf=$(echo "$opts" | awk '{ z = 1; for (i = 1; i < NF; i++) if ($i == "-z") z = $(i + 1); print z }')
	rest=$(echo "$opts" | awk '{ for (i = 1; i <= NF; i++) { if ($i == "-z") { i++; continue }
		printf "%s ", $i } }')
	for z in $(seq "$za" "$zb"); do
		set -- $("$ZT" range "$dem" "$z" "$t")
		x0=$1 y0=$2 w=$3 h=$4
		rm -f warp.tif ref.tif
		gdalwarp -q -t_srs EPSG:3857 -r average -et 0 -te "$5" "$6" "$7" "$8" \
			-ts "$w" "$h" -ot Float32 -dstnodata nan pad.vrt warp.tif ||
			{ bad "$name z$z: gdalwarp failed"; continue; }
		g=$(awk -v zf="$zf" -v zn="$zn" -v z="$z" 'BEGIN {
			k = zn - z; if (k < 0) k = 0; printf "%.17g", zf * 2 ^ (0.3 * k) }')
		"$EXSHADE" -q $rest -alpha -z "$g" warp.tif ref.tif ||
			{ bad "$name z$z: the reference render failed"; continue; }
		"$PYTHON" "$SRCDIR/tests/tilecmp.py" "$out" "$z" $((x0 / t)) $((y0 / t)) \
			$((w / t)) $((h / t)) "$t" "$ext" ref.tif > cmp.out 2>&1
		case $(cat cmp.out) in
		"ok - "*) ok "$name: $(sed 's/^ok - //' cmp.out)" ;;
		*) bad "$name: $(sed 's/^FAIL - //' cmp.out)" ;;
		esac
	done
}

# ---- every zoom from the DEM ------------------------------------------
against "radial hill, UTM 33N" "$HILL" hill 256 png 10 13
against "radial hill, -m lambert -z 2" "$HILL" hill-l 256 png 12 13 -m lambert -z 2
against "radial hill, 512-pixel tiles" "$HILL" hill512 512 png 11 12
against "radial hill, --colormap gooch (RGB)" "$HILL" gooch 256 png 12 13 --colormap gooch
against "radial hill, webp" "$HILL" webp 256 webp 13 13
if [ -d "$SHARED_DATA" ]; then
	for f in n43.tif terra_elev_luxembourg.tif olinda_dem_utm25s.tif jacksboro_fault_dem.tif; do
		cp "$SHARED_DATA/$f" "$WORK/$f"
	done
	against "n43, degrees" n43.tif n43 256 png 5 7
	against "Luxembourg, degrees with nodata" terra_elev_luxembourg.tif lux 256 png 6 7
	against "Olinda, UTM 25S, -n 4 --sigma 60m" olinda_dem_utm25s.tif olinda 256 png 9 10 -n 4 --sigma 60m
	against "Jacksboro, tint by DEM(z)'s range" jacksboro_fault_dem.tif tint 256 png 9 10 \
		--tint "$SRCDIR/doc/tint-jacksboro.txt"
	# No tile for empty ground: Luxembourg's outline leaves some of its
	# tiles empty (their pixels nodata in the render: the masks above).
	"$EXSHADE" -q --tiles --zoom 10 terra_elev_luxembourg.tif lux10 2> /dev/null
	set -- $("$ZT" range terra_elev_luxembourg.tif 10 256)
	have=$(find lux10/10 -name '*.png' | wc -l)
	[ "$have" -lt $(($3 / 256 * $4 / 256)) ] &&
		ok "Luxembourg z10: $have tile files of the $(($3 / 256 * $4 / 256)) covering the DEM" ||
		bad "Luxembourg z10: $have tile files, every one of the range"
else
	echo "# $SHARED_DATA not found: the real DEMs are skipped"
fi

# ---- default zooms: native down to where the DEM fits in a tile -------
# zn: the largest z with res(z) cos(lat_c) (1 + 1 %) >= the ground pixel
# (10 m for the hill); zmin: the largest z <= zn at which the extent's
# larger side is at most one tile, 2 pi a / 2^z.
set -- $(gdalinfo "$HILL" | sed -n 's/^Center *( *\([0-9.]*\), *\([0-9.]*\)).*/\1 \2/p')
lat=$(echo "$1 $2" | gdaltransform -s_srs EPSG:32633 -t_srs EPSG:4326 -output_xy | awk '{print $2}')
gdalwarp -q -t_srs EPSG:3857 -overwrite "$HILL" hill3857.tif
side=$(gdalinfo hill3857.tif | awk '/^Upper Left/ { gsub(/[(),]/, " "); x0 = $3; y0 = $4 }
	/^Lower Right/ { gsub(/[(),]/, " "); x1 = $3; y1 = $4 }
	END { a = x1 - x0; b = y0 - y1; print (a > b ? a : b) }')
set -- $(awk -v lat="$lat" -v side="$side" 'BEGIN {
	pi = atan2(0, -1); c = 2 * pi * 6378137
	for (z = 0; z <= 30; z++) if (c / (256 * 2 ^ z) * cos(lat * pi / 180) * 1.01 >= 10) zn = z
	for (z = 0; z <= zn; z++) if (side <= c / 2 ^ z) zmin = z
	print zmin, zn }')
"$EXSHADE" -q --tiles "$HILL" default.mbtiles
meta=$(sql default.mbtiles "SELECT value FROM metadata WHERE name IN ('minzoom', 'maxzoom') ORDER BY name DESC" 2> /dev/null | tr '\n' ' ')
[ "$meta" = "$1 $2 " ] &&
	ok "default zooms $1-$2 (native $2 at $lat N, 10 m; the DEM fits a tile at $1)" ||
	bad "default zooms: metadata says '$meta', the formulas $1-$2"
levels=$(sql default.mbtiles "SELECT DISTINCT zoom_level FROM tiles ORDER BY 1" | tr '\n' ' ')
[ "$levels" = "$(seq -s ' ' "$1" "$2") " ] && ok "tiles of zooms $levels" || bad "tiles of zooms '$levels'"

# ---- jobs merged = the single run -------------------------------------
Z=8-11
FRACTAL=$WORK/fractal.tif
"$SAMPLES/make-sample" fractal "$FRACTAL" 1024
"$EXSHADE" -q --tiles --zoom $Z "$FRACTAL" single.mbtiles
"$EXSHADE" --list-blocks --zoom $Z "$FRACTAL" > jobs
[ "$(wc -l < jobs)" -eq 4 ] && awk 'NF != 5 { exit 1 }' jobs &&
	ok "--list-blocks: $(wc -l < jobs) jobs, Z X0 Y0 X1 Y1 each" || bad "--list-blocks: $(cat jobs)"
i=0
while read -r z x0 y0 x1 y1; do
	i=$((i + 1))
	"$EXSHADE" -q --tiles --zoom $Z --block "$z" "$x0" "$y0" "$x1" "$y1" "$FRACTAL" part-$i.mbtiles ||
		bad "--block $z $x0 $y0 $x1 $y1 failed"
done < jobs
# finer blocks than the list's, off its grid: zoom 11 in three
set -- $(awk '$1 == 11' jobs)
mid=$((($3 + $5) / 2)) midx=$((($2 + $4) / 2))
"$EXSHADE" -q --tiles --zoom $Z --block 11 "$2" "$3" "$4" "$mid" "$FRACTAL" z11a.mbtiles &&
"$EXSHADE" -q -j 1 --tiles --zoom $Z --block 11 "$2" $((mid + 1)) "$midx" "$5" "$FRACTAL" z11b.mbtiles &&
"$EXSHADE" -q --mem-limit 16M --tiles --zoom $Z --block 11 $((midx + 1)) $((mid + 1)) "$4" "$5" "$FRACTAL" z11c.mbtiles ||
	bad "the zoom 11 thirds failed"
parts=$(ls part-*.mbtiles | sort -r | grep -v "part-$i.mbtiles")
"$EXSHADE" -q --merge merged.mbtiles z11c.mbtiles $parts z11a.mbtiles z11b.mbtiles
cmp -s single.mbtiles merged.mbtiles &&
	ok "$((i - 1)) jobs and zoom 11 in three blocks (one at -j 1, one at --mem-limit 16M), merged out of order: the single run's bytes" ||
	bad "the merged parts differ from the single run"
"$EXSHADE" -q --merge merged2.mbtiles $(ls part-*.mbtiles)
cmp -s single.mbtiles merged2.mbtiles && ok "the --list-blocks jobs merged: the single run's bytes" ||
	bad "the --list-blocks jobs merged differ from the single run"
"$EXSHADE" -q -j 1 --mem-limit 16M --tiles --zoom $Z "$FRACTAL" small.mbtiles
cmp -s single.mbtiles small.mbtiles && ok "-j 1 --mem-limit 16M: the same bytes" ||
	bad "-j 1 --mem-limit 16M: other bytes"
n=$("$EXSHADE" --explain --mem-limit 16M --tiles --zoom $Z "$FRACTAL" | awk '$1 == 11 && / of / { print $(NF - 5) * $(NF - 3); exit }')
[ "${n:-0}" -gt 1 ] 2> /dev/null && ok "(at 16M zoom 11 renders in $n tiles)" || bad "16M: zoom 11 in one tile ($n)"

# An XYZ folder of the same run: its files are the MBTiles rows, y flipped.
"$EXSHADE" -q --tiles --zoom $Z "$FRACTAL" single-xyz
"$PYTHON" - single.mbtiles single-xyz > flip.out 2>&1 << 'EOF'
import os, sqlite3, sys
db = sqlite3.connect(sys.argv[1])
n = 0
for z, x, row, data in db.execute("SELECT zoom_level, tile_column, tile_row, tile_data FROM tiles"):
    with open(os.path.join(sys.argv[2], str(z), str(x), "%d.png" % ((1 << z) - 1 - row)), "rb") as f:
        assert f.read() == data, (z, x, row)
    n += 1
assert n == sum(len(f) for _, _, f in os.walk(sys.argv[2])), n
print(n)
EOF
[ $? -eq 0 ] && ok "the XYZ folder's $(cat flip.out) files are the MBTiles file's tiles" ||
	bad "XYZ folder and MBTiles differ: $(cat flip.out)"

# ---- metadata -------------------------------------------------------------
if [ -d "$SHARED_DATA" ]; then
	"$EXSHADE" -q --tiles --zoom 9-10 --tile-name 'Jacksboro <fault>' jacksboro_fault_dem.tif named.mbtiles
	m=$(sql named.mbtiles "SELECT name || '=' || value FROM metadata")
	echo "$m" | grep -qx 'name=Jacksboro <fault>' &&
	echo "$m" | grep -q '^attribution=Jacksboro &lt;fault&gt;, relief shaded by exshade; matplotlib sample_data' &&
	echo "$m" | grep -qx 'format=png' && echo "$m" | grep -qx 'type=overlay' &&
	echo "$m" | grep -qx 'minzoom=9' && echo "$m" | grep -qx 'maxzoom=10' &&
	echo "$m" | grep -q '^description=exshade .* -m exaggerated' &&
		ok "metadata: name from --tile-name, attribution from it and the DEM's SOURCE (HTML escaped), zooms, description" ||
		{ bad "metadata:"; echo "$m" | sed 's/^/    /'; }
	gdalinfo named.mbtiles > info.txt 2>&1
	grep -q '^Driver: MBTiles' info.txt && grep -q 'ZOOM_LEVEL=10' info.txt &&
		ok "GDAL's MBTiles driver opens it (zoom 10)" || { bad "GDAL's view:"; head -20 info.txt | sed 's/^/    /'; }
fi

# ---- progress, --explain --------------------------------------------------
"$EXSHADE" --tiles --zoom $Z "$FRACTAL" progress.mbtiles 2> progress.err
[ "$(grep -c 'done\.' progress.err)" -eq 1 ] && grep -q '^0\.\.\.10\.\.\.20.*100 - done\.$' progress.err &&
	ok "one progress line over the whole pyramid" || { bad "progress:"; sed 's/^/    /' progress.err; }
"$EXSHADE" --explain --tiles --zoom $Z "$FRACTAL" single.mbtiles > explain.txt
all=$(awk '$1 ~ /^[0-9]+$/ && NF >= 12 { n += $5 } END { print n }' explain.txt)
jobs=$(sed -n 's/^blocks *\([0-9]*\) jobs.*/\1/p' explain.txt)
rows=$(sql single.mbtiles 'SELECT count(*) FROM tiles')
grep -q '^  zooms    8-11' explain.txt && grep -q '^memory ' explain.txt &&
	[ "$jobs" = "$(wc -l < jobs)" ] && [ "$all" -ge "$rows" ] &&
	ok "--explain: zooms, $all tiles at most ($rows written), $jobs jobs as --list-blocks, memory" ||
	{ bad "--explain:"; sed 's/^/    /' explain.txt | head -30; }

# ---- errors ---------------------------------------------------------------
expect_error "--zoom 14-11" 2 'MIN 14 is above MAX 11' -- --tiles --zoom 14-11 "$HILL" e.mbtiles
expect_error "--zoom 31" 2 '--zoom' -- --tiles --zoom 3-31 "$HILL" e.mbtiles
expect_error "--zoom x" 2 'not MIN-MAX|--zoom' -- --tiles --zoom x "$HILL" e.mbtiles
expect_error "zooms too deep for a render" 1 'zoom 2[0-9]: DEM\(z\) is .* more than a render takes' -- --tiles --zoom 24-27 "$HILL" e.mbtiles
expect_error "--tile-size 300" 2 'not 256 or 512' -- --tiles --tile-size 300 "$HILL" e.mbtiles
expect_error "--tile-format jpg" 2 'not png or webp' -- --tiles --tile-format jpg "$HILL" e.mbtiles
expect_error "--zoom without --tiles" 2 'applies only with --tiles' -- --zoom 3-4 "$HILL" e.tif
expect_error "--block without --tiles" 2 'give --tiles' -- --block 13 1 1 1 1 "$HILL" e.mbtiles
expect_error "--block outside the pyramid" 1 'outside the pyramid' -- --tiles --zoom $Z --block 11 0 0 3 3 "$FRACTAL" e.mbtiles
expect_error "--block of another zoom" 1 'not one of the pyramid' -- --tiles --zoom $Z --block 12 0 0 3 3 "$FRACTAL" e.mbtiles
expect_error "--block X1 < X0" 2 'top-left' -- --tiles --block 13 9 0 3 3 "$HILL" e.mbtiles
expect_error "--tiles -of PNG" 2 '-of: not with --tiles' -- --tiles -of PNG "$HILL" e.mbtiles
expect_error "--tiles -srcwin" 2 '-srcwin: not with --tiles' -- --tiles -srcwin 0 0 10 10 "$HILL" e.mbtiles
expect_error "--tiles to standard output" 2 'not standard output' -- --tiles "$HILL" -
expect_error "--tiles onto a file for a folder" 1 'not a folder' -- --tiles --zoom 11 "$HILL" jobs
expect_error "--list-blocks with OUTPUT" 2 'INPUT only' -- --list-blocks "$HILL" e.mbtiles
if [ -d "$SHARED_DATA" ]; then
	cp "$SHARED_DATA/volcano_maunga_whau.tif" volcano.tif
	expect_error "a DEM without a CRS" 1 'no CRS' -- --tiles volcano.tif e.mbtiles
fi
"$EXSHADE" -q --tiles --zoom $Z --tile-format webp --block 11 $(awk '$1 == 11 { print $2, $3, $4, $5 }' jobs) "$FRACTAL" webp.mbtiles
"$EXSHADE" -q --tiles --zoom $Z -m lambert --block 11 $(awk '$1 == 11 { print $2, $3, $4, $5 }' jobs) "$FRACTAL" lambert.mbtiles
expect_error "--merge png and webp parts" 1 'one format' -- --merge e.mbtiles part-1.mbtiles webp.mbtiles
expect_error "--merge parts of another pyramid" 1 'another pyramid' -- --merge e.mbtiles part-1.mbtiles lambert.mbtiles
expect_error "--merge into a folder" 2 'must be an MBTiles' -- --merge e part-1.mbtiles
expect_error "--merge without parts" 2 'no PARTS' -- --merge e.mbtiles
expect_error "--merge a missing part" 1 'e-missing.mbtiles' -- --merge e.mbtiles part-1.mbtiles e-missing.mbtiles
expect_error "--merge onto a part" 1 'OUT is one of the PARTS' -- --merge part-1.mbtiles part-1.mbtiles part-2.mbtiles
ls e.mbtiles* > /dev/null 2>&1 && bad "a failed run left $(ls e.mbtiles*)" || ok "no failed run left e.mbtiles or a temporary"

# ---- interrupted --------------------------------------------------------
"$SAMPLES/make-sample" fractal big.tif 2048
"$EXSHADE" -q -j 1 --tiles --zoom 8-12 big.tif killed.mbtiles &
pid=$!
for _ in $(seq 100); do ls killed.mbtiles.tmp-* > /dev/null 2>&1 && break; sleep 0.05; done
sleep 0.3
kill -INT "$pid"
wait "$pid"; rc=$?
if [ "$rc" -ne 0 ] && ! ls killed.mbtiles* > /dev/null 2>&1; then
	ok "SIGINT during the render (exit $rc): nothing under killed.mbtiles, no temporary"
else
	bad "SIGINT: exit $rc, left $(ls killed.mbtiles* 2> /dev/null)"
fi
finish
