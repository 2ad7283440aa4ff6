#!/bin/sh
# Web map tiles out (tiles_tool: DEM(z) as grey + alpha tiles): an MBTiles
# file read back by SQLite's own shell and Python's sqlite3 (the TMS row
# flip against the XYZ folder of the same run, application_id, the unique
# index) and by GDAL's MBTiles driver (bounds, zooms, and its pixels those
# of the zoom's mosaic); blocks merged into the single run's bytes; WebP;
# no tile for empty ground; a killed run leaves nothing under OUTPUT's
# name.
. "$SRCDIR/tests/lib.sh"

TT="$TOOLS/tiles_tool"
HILL="$SAMPLES/radial-hill.tif"
cd "$WORK" || exit 1

check "a pyramid z10-16 as MBTiles" "$TT" pyramid "$HILL" one.mbtiles 256 10 16 png
check "the same as an XYZ folder" "$TT" pyramid "$HILL" xyz 256 10 16 png
rows=$(find xyz -type f -name '*.png' | wc -l)
[ "$rows" -gt 40 ] && ok "the folder holds $rows tiles" || bad "the folder holds $rows tiles"
[ -z "$(find xyz -name '*.tmp-*')" ] && ok "no temporaries in the folder" || bad "temporaries left in the folder"

if command -v python3 > /dev/null; then
	cat > flip.py << 'EOF'
import os, sqlite3, sys
db = sqlite3.connect(sys.argv[1])
n = 0
for z, x, row, data in db.execute("SELECT zoom_level, tile_column, tile_row, tile_data FROM tiles"):
    y = (1 << z) - 1 - row
    with open(os.path.join(sys.argv[2], str(z), str(x), "%d.png" % y), "rb") as f:
        if f.read() != data:
            sys.exit("tile %d/%d/%d differs" % (z, x, y))
    n += 1
files = sum(len(f) for _, _, f in os.walk(sys.argv[2]))
if n != files:
    sys.exit("%d rows, %d files" % (n, files))
assert db.execute("PRAGMA application_id").fetchone()[0] == 0x4d504258
meta = dict(db.execute("SELECT name, value FROM metadata"))
for k in ("name", "format", "bounds", "center", "minzoom", "maxzoom", "type"):
    assert k in meta, k
assert meta["minzoom"] == "10" and meta["maxzoom"] == "16" and meta["format"] == "png"
print(n, "tiles")
EOF
	check "Python's sqlite3: every row is the folder's {z}/{x}/{2^z-1-tile_row}.png, application_id 0x4d504258, metadata" \
		python3 flip.py one.mbtiles xyz
else
	echo "# python3 not found: the TMS flip against the folder is not checked"
fi

if command -v sqlite3 > /dev/null; then
	[ "$(sqlite3 one.mbtiles 'PRAGMA application_id')" = 1297105496 ] &&
		ok "sqlite3: PRAGMA application_id = 1297105496 (0x4d504258)" ||
		bad "sqlite3: application_id $(sqlite3 one.mbtiles 'PRAGMA application_id')"
	[ "$(sqlite3 one.mbtiles "SELECT \"unique\" FROM pragma_index_list('tiles') WHERE name = 'tile_index'")" = 1 ] &&
		ok "sqlite3: unique index tile_index on tiles" || bad "sqlite3: no unique tile_index"
	[ "$(sqlite3 one.mbtiles 'SELECT count(*) FROM tiles')" = "$rows" ] &&
		ok "sqlite3: $rows rows, as many as the folder's files" || bad "sqlite3: row count"
else
	echo "# sqlite3 (the shell) not found: its checks are skipped"
fi

# GDAL's MBTiles driver: metadata, zooms, and its pixels at the largest
# zoom those of the zoom's mosaic, at GDAL's offset (the bounds' west and
# north edge in pixels of that zoom, rounded).
gdalinfo one.mbtiles > info.txt 2>&1
grep -q '^Driver: MBTiles' info.txt && grep -q 'ZOOM_LEVEL=16' info.txt &&
	grep -q 'minzoom=10' info.txt && grep -q 'maxzoom=16' info.txt &&
	grep -q 'bounds=15.000000000,45.15' info.txt &&
	ok "GDAL opens it: MBTiles driver, zoom 16, minzoom 10, maxzoom 16, bounds" ||
	{ bad "GDAL's view of the file"; sed 's/^/    /' info.txt | head -30; }
check "the z16 mosaic" "$TT" mosaic "$HILL" mosaic.tif 256 16
set -- $(gdalinfo mosaic.tif | sed -n 's/^Origin = (\(.*\),\(.*\))/\1 \2/p') \
	$(sed -n 's/^Origin = (\(.*\),\(.*\))/\1 \2/p' info.txt) \
	$(sed -n 's/^Size is \([0-9]*\), \([0-9]*\)/\1 \2/p' info.txt)
win=$(awk -v mx="$1" -v my="$2" -v gx="$3" -v gy="$4" 'BEGIN {
	r = 2 * 20037508.342789244 / 256 / 2^16
	printf "%d %d", int((gx - mx) / r + 0.5), int((my - gy) / r + 0.5) }')
gdal_translate -q -srcwin $win "$5" "$6" mosaic.tif window.tif
gdal_translate -q -b 1 -b 4 one.mbtiles gdal.tif
sum_mine=$(gdalinfo -checksum window.tif | grep Checksum | tr -d ' \n')
sum_gdal=$(gdalinfo -checksum gdal.tif | grep Checksum | tr -d ' \n')
[ -n "$sum_mine" ] && [ "$sum_mine" = "$sum_gdal" ] &&
	ok "GDAL reads the z16 tiles as the mosaic's pixels (grey and alpha, window $win)" ||
	bad "GDAL's pixels differ from the mosaic's: $sum_gdal against $sum_mine"

# Blocks: z10-13 whole, z14-16 each in two halves by tile rows and
# columns, given to the merge out of order.
parts=""
for z in 10 11 12 13; do
	"$TT" pyramid "$HILL" "p$z.mbtiles" 256 10 16 png $z 0 0 99999 99999 &&
		parts="p$z.mbtiles $parts"
done
for z in 14 15 16; do
	set -- $("$TOOLS/zoomdem_tool" range "$HILL" $z 256)
	x0=$(($1 / 256)) y0=$(($2 / 256)) x1=$((($1 + $3) / 256 - 1)) y1=$((($2 + $4) / 256 - 1))
	ym=$(((y0 + y1) / 2)) xm=$(((x0 + x1) / 2))
	"$TT" pyramid "$HILL" "p$z-a.mbtiles" 256 10 16 png $z $x0 $y0 $x1 $ym
	"$TT" pyramid "$HILL" "p$z-b.mbtiles" 256 10 16 png $z $x0 $((ym + 1)) $xm $y1
	"$TT" pyramid "$HILL" "p$z-c.mbtiles" 256 10 16 png $z $((xm + 1)) $((ym + 1)) $x1 $y1
	parts="p$z-c.mbtiles $parts p$z-a.mbtiles p$z-b.mbtiles"
done
check "merge of 13 parts" "$TT" merge merged.mbtiles $parts
check "the merged file is the single run's, byte for byte" cmp merged.mbtiles one.mbtiles

check "a WebP pyramid (MBTiles and folder)" sh -c \
	"'$TT' pyramid '$HILL' w.mbtiles 256 12 14 webp && '$TT' pyramid '$HILL' wdir 256 12 14 webp"
f=$(find wdir -name '*.webp' | head -1)
[ -n "$f" ] && [ "$(head -c 4 "$f")" = RIFF ] && gdalinfo w.mbtiles | grep -q 'format=webp' &&
	ok "WebP tiles: RIFF files, format=webp, GDAL opens the MBTiles" || bad "WebP tiles"

# An interrupted run: killed after 3 tiles, nothing under OUTPUT's name.
TILES_TOOL_KILL_AFTER=3 "$TT" pyramid "$HILL" killed.mbtiles 256 10 16 png 2> /dev/null
rc=$?
[ $rc -ne 0 ] && [ ! -e killed.mbtiles ] && ls killed.mbtiles.tmp-* > /dev/null 2>&1 &&
	ok "killed after 3 tiles (exit $rc): no killed.mbtiles, only its temporary" ||
	bad "a killed run left killed.mbtiles (exit $rc)"
cp one.mbtiles keep.mbtiles
TILES_TOOL_KILL_AFTER=3 "$TT" pyramid "$HILL" keep.mbtiles 256 10 16 png 2> /dev/null
cmp -s keep.mbtiles one.mbtiles && ok "a killed run leaves the file it would replace as it was" ||
	bad "a killed run changed the file it would replace"

# Empty ground: Luxembourg's nodata outside its border leaves tiles out.
if [ -d "$SHARED_DATA" ]; then
	cp "$SHARED_DATA/terra_elev_luxembourg.tif" lux.tif
	"$TT" pyramid lux.tif luxdir 256 11 11 png
	set -- $("$TOOLS/zoomdem_tool" range lux.tif 11 256)
	all=$((($3 / 256) * ($4 / 256)))
	n=$(find luxdir -name '*.png' | wc -l)
	empty=0
	for f in $(find luxdir -name '*.png'); do
		gdalinfo -stats "$f" 2> /dev/null | grep -q 'STATISTICS_MAXIMUM=0$' && empty=$((empty + 1))
		rm -f "$f.aux.xml"
	done
	[ "$n" -lt "$all" ] && [ "$empty" -eq 0 ] &&
		ok "Luxembourg z11: $n of the $all tiles written, none all transparent" ||
		bad "Luxembourg z11: $n of $all tiles, $empty all transparent"
fi
finish
