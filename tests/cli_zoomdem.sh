#!/bin/sh
# DEM(z) (method.md section 13) against gdalwarp itself:
# `gdalwarp -t_srs EPSG:3857 -r average -et 0` onto the whole tiles of a
# zoom, from the DEM padded all round with nodata.  The masks must be the
# same and at most 0.1 % of the pixels differ, by 1 mm at most (measured:
# a few pixels a zoom, by one float ulp).  Rasters: the sample (UTM 33N),
# the shared real DEMs (degrees with and without nodata, UTM 25S on
# GRS80), and an EPSG:3857 raster made from one.
. "$SRCDIR/tests/lib.sh"

if ! command -v gdalwarp > /dev/null; then
	echo "SKIP: gdalwarp not found (Debian gdal-bin)"
	exit 77
fi
ZT="$TOOLS/zoomdem_tool"

# against NAME DEM Z T: DEM(z) of DEM at tile size T against gdalwarp.
against() {
	local name=$1 dem=$2 z=$3 t=$4
	local size w h nd
	size=$(gdalinfo "$dem" | sed -n 's/^Size is \([0-9]*\), \([0-9]*\)/\1 \2/p')
	w=${size% *} h=${size#* }
	nd=$(gdalinfo "$dem" | sed -n 's/.*NoData Value=//p')
	[ -n "$nd" ] || nd=-9999
	# Padded by the raster's own size: wider than any window of a zoom
	# at which the DEM fills at least a pixel.
	local p=$w
	[ "$h" -gt "$p" ] && p=$h
	gdal_translate -q -of VRT -srcwin -$p -$p $((w + 2 * p)) $((h + 2 * p)) \
		-a_nodata "$nd" "$dem" "$WORK/pad.vrt" 2> /dev/null ||
		{ bad "$name: padding failed"; return; }
	set -- $("$ZT" range "$dem" "$z" "$t")
	[ $# -eq 8 ] || { bad "$name: no tile range"; return; }
	"$ZT" read "$dem" "$z" "$t" "$1" "$2" "$3" "$4" "$WORK/mine.tif" ||
		{ bad "$name: zoomdem_tool read failed"; return; }
	rm -f "$WORK/warp.tif"
	gdalwarp -q -t_srs EPSG:3857 -r average -et 0 -te "$5" "$6" "$7" "$8" \
		-ts "$3" "$4" -ot Float32 -dstnodata nan "$WORK/pad.vrt" "$WORK/warp.tif" ||
		{ bad "$name: gdalwarp failed"; return; }
	check "$name z$z T$t: DEM(z) = gdalwarp -r average -et 0 (masks equal, <= 0.1 % differ, by 1 mm at most)" \
		"$TOOLS/rastercmp" -g -m -e 0.001 -f 0:0.001 "$WORK/warp.tif" "$WORK/mine.tif"
}

HILL="$SAMPLES/radial-hill.tif"
for z in 10 12 14 15; do against "radial hill (UTM 33N)" "$HILL" $z 256; done
against "radial hill (UTM 33N)" "$HILL" 14 512

if [ -d "$SHARED_DATA" ]; then
	for f in n43.tif terra_elev_luxembourg.tif olinda_dem_utm25s.tif jacksboro_fault_dem.tif; do
		cp "$SHARED_DATA/$f" "$WORK/$f"
	done
	for z in 5 7 9 11; do against "n43 (degrees)" "$WORK/n43.tif" $z 256; done
	for z in 6 8 10; do against "Luxembourg (degrees, nodata)" "$WORK/terra_elev_luxembourg.tif" $z 256; done
	for z in 8 10 12; do against "Olinda (UTM 25S, GRS80)" "$WORK/olinda_dem_utm25s.tif" $z 256; done
	against "Jacksboro (degrees)" "$WORK/jacksboro_fault_dem.tif" 11 512
	# A raster already in EPSG:3857, off the zoom grid.
	gdalwarp -q -t_srs EPSG:3857 -tr 500 500 -r bilinear "$WORK/n43.tif" "$WORK/n43m.tif"
	for z in 7 8 9; do against "n43 in EPSG:3857, 500 m" "$WORK/n43m.tif" $z 256; done
else
	echo "# $SHARED_DATA not found: the real DEMs are skipped"
fi
finish
