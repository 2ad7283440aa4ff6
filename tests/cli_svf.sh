#!/bin/sh
# -m svf, -m openness, -m openness-negative (Float32: the quantities)
# against tests/ref_relief, method.md 10 restated in double precision:
# every pixel, borders included, svf within 1e-5 and openness within
# 1e-3 degrees, for radii 5 to 20 pixels, 8 to 32 directions and every
# noise removal level, on synthetic terrain, real DEMs (projected, in
# degrees, with nodata) and a raster in degrees at 60 N; the nodata mask
# is the input's (never NaN on a valid pixel).  Then windows, tilings and
# threads bit for bit, and the tone of Byte output.
. "$SRCDIR/tests/lib.sh"

"$SAMPLES/make-sample" fractal "$WORK/fractal.tif" 97 ||
	{ bad "make-sample fractal"; finish; }

tol_of() { [ "$1" = svf ] && echo 1e-5 || echo 1e-3; }

# same_as_ref NAME DEM "EXSHADE OPTIONS" "REF OPTIONS" [QUANTITIES]
same_as_ref() {
	local name=$1 dem=$2 xo=$3 ro=$4 qs=${5:-svf openness openness-negative}
	for q in $qs; do
		# shellcheck disable=SC2086
		"$EXSHADE" -q -m $q -ot Float32 $xo "$dem" "$WORK/x.tif" &&
		"$TOOLS/ref_relief" $ro $q "$dem" "$WORK/r.tif" &&
		check "$q = reference within $(tol_of $q): $name $xo" \
			"$TOOLS/rastercmp" -g -m -e "$(tol_of $q)" "$WORK/r.tif" "$WORK/x.tif"
	done
}

# Synthetic terrain, the radius, the directions and the noise removal.
F=$WORK/fractal.tif
same_as_ref "fractal" "$F" "" ""
same_as_ref "fractal" "$F" "--radius 5 --directions 8 --noise-removal 1" "-r 5 -d 8 -l 1"
same_as_ref "fractal" "$F" "--radius 20 --directions 32 --noise-removal 3" "-r 20 -d 32 -l 3"
same_as_ref "fractal" "$F" "--radius 13 --directions 24 --noise-removal 2" "-r 13 -d 24 -l 2"
same_as_ref "fractal" "$F" "--radius 7.5 --directions 12" "-r 7.5 -d 12" "svf openness"
same_as_ref "fractal" "$F" "--radius 300m --directions 9 -z 2.5" "-r 300m -d 9 -z 2.5" "svf openness"
# A raster narrower than the search (the mirror repeats) and one row.
gdal_translate -q -srcwin 10 10 6 40 "$F" "$WORK/narrow.tif"
same_as_ref "6 x 40" "$WORK/narrow.tif" "--radius 12" "-r 12"
gdal_translate -q -srcwin 0 50 97 1 "$F" "$WORK/row.tif"
same_as_ref "97 x 1" "$WORK/row.tif" "--radius 6" "-r 6" "svf openness"
# The same terrain on pixels in degrees at 60 N: the search round on the
# ground, each row with its own geodesic spacing.
gdal_translate -q -a_srs EPSG:4326 -a_ullr 10 60.4 10.5 60 "$F" "$WORK/deg.tif"
same_as_ref "97 x 97 in degrees at 60 N" "$WORK/deg.tif" "--radius 8" "-r 8"
same_as_ref "97 x 97 in degrees at 60 N" "$WORK/deg.tif" "--radius 1500m --directions 20" "-r 1500m -d 20" svf

# Nodata: holes of NaN, skipped in the search, nodata in the output.
if [ -n "$PYTHON" ]; then
	"$PYTHON" - "$F" "$WORK/holes.tif" <<'EOF'
import sys
import numpy as np
from osgeo import gdal
src = gdal.Open(sys.argv[1])
z = src.ReadAsArray().astype(np.float32)
rng = np.random.default_rng(7)
z[rng.random(z.shape) < 0.05] = np.nan
z[40:52, 30:45] = np.nan
z[0:3, :] = np.nan
z[60, 60] = np.nan
out = gdal.GetDriverByName("GTiff").CreateCopy(sys.argv[2], src)
out.GetRasterBand(1).WriteArray(z)
out = None
EOF
	same_as_ref "fractal with NaN holes" "$WORK/holes.tif" "--radius 9 --noise-removal 1" "-r 9 -l 1"
else
	echo "note: no python3 with numpy and GDAL: NaN holes case skipped"
fi

if [ -d "$SHARED_DATA" ]; then
	D=$SHARED_DATA
	cp "$D/n43.tif" "$D/terra_elev_luxembourg.tif" "$D/olinda_dem_utm25s.tif" \
		"$D/volcano_maunga_whau.tif" "$D/jacksboro_fault_dem.tif" "$WORK/"
	same_as_ref "olinda (UTM)" "$WORK/olinda_dem_utm25s.tif" "" ""
	same_as_ref "olinda (UTM)" "$WORK/olinda_dem_utm25s.tif" "--radius 16 --directions 20 --noise-removal 2" "-r 16 -d 20 -l 2"
	same_as_ref "volcano (no CRS)" "$WORK/volcano_maunga_whau.tif" "--radius 6 --directions 10" "-r 6 -d 10"
	same_as_ref "n43 -s 111120" "$WORK/n43.tif" "-s 111120 --radius 11 --noise-removal 3" "-s 111120 -r 11 -l 3"
	same_as_ref "n43 (degrees, geodesic)" "$WORK/n43.tif" "--directions 14" "-d 14"
	same_as_ref "luxembourg (nodata)" "$WORK/terra_elev_luxembourg.tif" "--radius 8" "-r 8"
	same_as_ref "jacksboro window" "$WORK/jacksboro_fault_dem.tif" \
		"-srcwin 100 80 120 90 --radius 15 --directions 28" "-w 100 80 120 90 -r 15 -d 28"
else
	echo "note: $SHARED_DATA absent, real-DEM cases skipped"
fi

# Windows, tilings and threads: the whole render's pixels, bit for bit.
gdal_translate -q -a_srs EPSG:4326 -a_ullr 10 60.4 10.5 60 "$F" "$WORK/deg.tif"
for q in svf openness-negative; do
	"$EXSHADE" -q -m $q -ot Float32 --radius 15 --mem-limit 4G -j 1 "$WORK/deg.tif" "$WORK/one.tif"
	"$EXSHADE" -q -m $q -ot Float32 --radius 15 --mem-limit 16M -j 2 "$WORK/deg.tif" "$WORK/two.tif"
	check "$q: -j 1 one tile = -j 2" "$TOOLS/rastercmp" -e 0 "$WORK/one.tif" "$WORK/two.tif"
	"$EXSHADE" -q -m $q -ot Float32 --radius 15 -srcwin 3 61 50 30 "$WORK/deg.tif" "$WORK/win.tif"
	gdal_translate -q -srcwin 3 61 50 30 "$WORK/one.tif" "$WORK/cut.tif"
	check "$q: -srcwin = the whole render's pixels" "$TOOLS/rastercmp" -g -e 0 "$WORK/cut.tif" "$WORK/win.tif"
done
# Many tiles on a larger raster (the plan must cut it).
"$SAMPLES/make-sample" fractal "$WORK/big.tif" 1500
"$EXSHADE" -q -m svf --radius 20 --mem-limit 4G -j 1 "$WORK/big.tif" "$WORK/one.tif"
"$EXSHADE" -q -m svf --radius 20 --mem-limit 16M -j 2 "$WORK/big.tif" "$WORK/many.tif"
tiles=$("$EXSHADE" --explain -m svf --radius 20 --mem-limit 16M "$WORK/big.tif" | sed -n 's/^tiles *\([0-9]*\) x \([0-9]*\).*/\1 \2/p')
[ "$tiles" != "1 1" ] && ok "--mem-limit 16M cuts 1500^2 into tiles ($tiles)" || bad "one tile at 16M"
check "svf Byte: tiles and threads = one tile" "$TOOLS/rastercmp" -e 0 "$WORK/one.tif" "$WORK/many.tif"

# Byte: the stretched tone, 1 + round(254 c); --stretch moves the range.
"$EXSHADE" -q -m svf "$F" "$WORK/b.tif"
"$TOOLS/ref_relief" -byte exshade svf "$F" "$WORK/rb.tif"
check "svf Byte = reference tone within 1 level" "$TOOLS/rastercmp" -m -e 1 "$WORK/rb.tif" "$WORK/b.tif"
check "UInt16 output" "$EXSHADE" -q -m openness-negative --stretch 70,100 -ot UInt16 "$F" "$WORK/u.tif"
"$EXSHADE" -q -m openness-negative --stretch 70,100 --layers -ot Float32 "$F" "$WORK/t.tif"
"$TOOLS/ref_relief" -tone -stretch 70 100 openness-negative "$F" "$WORK/rt.tif"
gdal_translate -q -b 2 "$WORK/t.tif" "$WORK/t2.tif"
check "--layers: band 2 is the tone (inverted, --stretch 70,100)" \
	"$TOOLS/rastercmp" -m -e 1e-4 "$WORK/rt.tif" "$WORK/t2.tif"
gdal_translate -q -b 1 "$WORK/t.tif" "$WORK/t1.tif"
"$TOOLS/ref_relief" openness-negative "$F" "$WORK/rq.tif"
check "--layers: band 1 is still the quantity" "$TOOLS/rastercmp" -m -e 1e-3 "$WORK/rq.tif" "$WORK/t1.tif"
expect_error "--stretch needs an analytic method" 2 'stretch.*tone' -- -m lambert --stretch 0,1 "$F" "$WORK/e.tif"
expect_error "--radius needs a horizon method" 2 'radius.*horizon' -- -m slope --radius 5 "$F" "$WORK/e.tif"
expect_error "--radius in range" 2 'radius' -- -m svf --radius 0.5 "$F" "$WORK/e.tif"
expect_error "--directions in range" 2 'directions' -- -m svf --directions 361 "$F" "$WORK/e.tif"
expect_error "--noise-removal in range" 2 'noise-removal' -- -m svf --noise-removal 4 "$F" "$WORK/e.tif"
finish
