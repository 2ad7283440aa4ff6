#!/bin/sh
# -m multidirectional, combined and igor equal gdaldem hillshade
# -compute_edges -multidirectional, -combined and -igor, pixel for pixel,
# and reproduce the checksums of GDAL's own test suite on n43.
. "$SRCDIR/tests/lib.sh"
command -v gdaldem > /dev/null || { echo "SKIP: gdaldem not installed"; exit 77; }

# gdaldem refuses -az with -multidirectional and -alt with -igor (they do
# not use them); exshade takes them and must ignore them, so they are
# given to exshade and left out for gdaldem.
gdaldem_args() { # METHOD OPTIONS...: the OPTIONS gdaldem accepts
	local m=$1 skip=; shift
	case $m in multidirectional) skip=-az ;; igor) skip=-alt ;; esac
	while [ $# -gt 0 ]; do
		if [ "$1" = "$skip" ]; then shift 2; continue; fi
		printf '%s\n' "$1"; shift
	done
}

# run METHOD DEM OPTIONS...: exshade to x.tif, gdaldem to g.tif
run() {
	local m=$1 dem=$2; shift 2
	"$EXSHADE" -q -m "$m" "$@" "$dem" "$WORK/x.tif" || return 1
	# shellcheck disable=SC2046 # one option or value per line, no spaces
	set -- $(gdaldem_args "$m" "$@")
	gdaldem hillshade -q -compute_edges "-$m" "$@" "$dem" "$WORK/g.tif"
}

same_as_gdaldem() { # METHOD NAME DEM OPTIONS...
	local m=$1 name=$2 dem=$3; shift 3
	if run "$m" "$dem" "$@"; then
		check "$m = gdaldem: $name $*" "$TOOLS/rastercmp" -g -m -e 0 "$WORK/g.tif" "$WORK/x.tif"
	else
		bad "$m: $name $*: exshade or gdaldem failed"
	fi
}

# On float heights gdaldem adds the Horn sums in single precision, exshade
# in double, so a cell within about 1e-4 of a half level can round the
# other way: at most one level, in at most 0.05 % of the cells.
close_to_gdaldem() { # METHOD NAME DEM OPTIONS...
	local m=$1 name=$2 dem=$3; shift 3
	if run "$m" "$dem" "$@"; then
		check "$m ~ gdaldem (float heights): $name $*" "$TOOLS/rastercmp" -g -m -e 1 -f 0:0.0005 \
			"$WORK/g.tif" "$WORK/x.tif"
	else
		bad "$m: $name $*: exshade or gdaldem failed"
	fi
}

# zero_border IN OUT: IN with its outermost row and column set to 0
# (nodata), as a VRT: what gdaldem writes without -compute_edges.
zero_border() {
	local w h
	read -r w h <<EOF
$(gdalinfo "$1" | sed -n 's/^Size is \([0-9]*\), *\([0-9]*\)$/\1 \2/p')
EOF
	cat > "$2" <<EOF
<VRTDataset rasterXSize="$w" rasterYSize="$h">
  <VRTRasterBand dataType="Byte" band="1">
    <NoDataValue>0</NoDataValue>
    <SimpleSource>
      <SourceFilename relativeToVRT="0">$1</SourceFilename>
      <SourceBand>1</SourceBand>
      <SrcRect xOff="1" yOff="1" xSize="$((w - 2))" ySize="$((h - 2))"/>
      <DstRect xOff="1" yOff="1" xSize="$((w - 2))" ySize="$((h - 2))"/>
    </SimpleSource>
  </VRTRasterBand>
</VRTDataset>
EOF
}

expect_sum() { # NAME FILE SUM
	local sum; sum=$(checksum "$2")
	[ "$sum" = "$3" ] && ok "$1: checksum $3" || bad "$1: checksum $sum, expected $3"
}

# Synthetic, always available (projected CRS: same spacing for both).  Its
# heights are fractional floats: bit-exact on a copy rounded to Int16.
S=$SAMPLES/radial-hill.tif
gdal_translate -q -ot Int16 "$S" "$WORK/hill16.tif"
for m in multidirectional combined igor; do
	same_as_gdaldem $m "radial hill (Int16)" "$WORK/hill16.tif"
	same_as_gdaldem $m "radial hill (Int16)" "$WORK/hill16.tif" -az 30 -alt 20 -z 3
	close_to_gdaldem $m "radial hill" "$S"
	close_to_gdaldem $m "radial hill" "$S" -az 30 -alt 20 -z 3
done

if [ -d "$SHARED_DATA" ]; then
	D=$SHARED_DATA
	# GDAL's test suite (autotest/utilities/test_gdaldem.py) on n43.
	for f in n43.tif n43.dt0; do
		for m in multidirectional igor; do
			case $m in multidirectional) want=51784 ;; igor) want=48830 ;; esac
			run $m "$D/$f" -s 111120 -z 30 &&
			expect_sum "$m $f -s 111120 -z 30 (GDAL's test suite)" "$WORK/x.tif" $want &&
			expect_sum "gdaldem -compute_edges -$m $f" "$WORK/g.tif" $want
		done
		# -combined is tested without -compute_edges: compare with
		# exshade's output whose border is set to nodata.
		"$EXSHADE" -q -m combined -s 111120 -z 30 "$D/$f" "$WORK/x.tif" &&
		zero_border "$WORK/x.tif" "$WORK/xb.vrt" &&
		gdaldem hillshade -q -combined -s 111120 -z 30 "$D/$f" "$WORK/g.tif" &&
		expect_sum "combined $f -s 111120 -z 30, border 0 (GDAL's test suite)" "$WORK/xb.vrt" 43876 &&
		expect_sum "gdaldem -combined $f (no -compute_edges)" "$WORK/g.tif" 43876 &&
		check "combined, border 0 = gdaldem -combined without -compute_edges: $f" \
			"$TOOLS/rastercmp" -m -e 0 "$WORK/g.tif" "$WORK/xb.vrt"
	done
	for m in multidirectional combined igor; do
		same_as_gdaldem $m "n43" "$D/n43.tif" -s 111120 -z 30
		same_as_gdaldem $m "n43 (DTED)" "$D/n43.dt0" -s 111120 -z 30 -az 60 -alt 30
		same_as_gdaldem $m "luxembourg (nodata)" "$D/terra_elev_luxembourg.tif" -s 111120 -z 5
		same_as_gdaldem $m "olinda (UTM, Float32)" "$D/olinda_dem_utm25s.tif" -az 100 -alt 30
		same_as_gdaldem $m "fort worth" "$D/pysheds_dem_fortworth.tif" -s 111120 -z 10
		same_as_gdaldem $m "jacksboro" "$D/jacksboro_fault_dem.tif" -s 111120 -alt 60
		same_as_gdaldem $m "volcano (Float64, no CRS)" "$D/volcano_maunga_whau.tif" -az 200
		same_as_gdaldem $m "volcano (Float64, no CRS)" "$D/volcano_maunga_whau.tif" -z 4 -alt 15
		same_as_gdaldem $m "SRTM .hgt" "$D/N10W110.hgt" -s 111120 -z 50
	done
else
	echo "note: $SHARED_DATA absent, real-DEM cases skipped"
fi
finish
