#!/bin/sh
# exaggerated (exact smoothing) against an independent double-precision
# implementation (ref_exaggerated.c): 99.9 % of pixels equal, none off by
# more than one level.
. "$SRCDIR/tests/lib.sh"

against_reference() { # NAME DEM A B AZ ALT Z S SIGMA1 P K [ALG]
	local name=$1 dem=$2 a=$3 b=$4 az=$5 alt=$6 z=$7 s=$8 s1=$9; shift 9
	local p=$1 k=$2 alg=${3:-Horn} sopt=""
	[ "$s" != 0 ] && sopt="-s $s"
	"$TOOLS/ref_exaggerated" "$dem" "$WORK/ref.tif" $a $b $az $alt $z $s $s1 $p $k $alg &&
	"$EXSHADE" -q --smooth exact -a $a -n $b -az $az -alt $alt -z $z $sopt \
		--sigma $s1 -p $p --contrast $k -alg $alg "$dem" "$WORK/x.tif" &&
	check "exaggerated = reference: $name (a=$a b=$b az=$az alt=$alt z=$z s=$s sigma1=$s1 P=$p K=$k $alg)" \
		"$TOOLS/rastercmp" -g -m -e 1 -f 0:0.001 "$WORK/ref.tif" "$WORK/x.tif"
}

against_reference "radial hill" "$SAMPLES/radial-hill.tif" 30 6 315 45 1 0 1 -0.5 1
against_reference "radial hill, other light" "$SAMPLES/radial-hill.tif" 10 4 45 20 2 0 1.5 0 0.8
against_reference "radial hill" "$SAMPLES/radial-hill.tif" 30 6 315 45 1 0 1 -0.5 1 ZevenbergenThorne

if [ -d "$SHARED_DATA" ]; then
	D=$SHARED_DATA
	against_reference "n43 (geodesic)" "$D/n43.tif" 30 7 315 45 1 0 1 -0.5 1
	against_reference "luxembourg (nodata)" "$D/terra_elev_luxembourg.tif" 30 5 315 45 1 0 1 -0.5 1
	against_reference "olinda (UTM)" "$D/olinda_dem_utm25s.tif" 30 7 315 45 1 0 1 -0.5 1
	against_reference "fort worth" "$D/pysheds_dem_fortworth.tif" 40 9 300 40 1 0 1 -1 1
	against_reference "jacksboro (-s)" "$D/jacksboro_fault_dem.tif" 30 8 315 45 1 111120 1 -0.5 1
	against_reference "volcano (no CRS)" "$D/volcano_maunga_whau.tif" 25 4 315 45 1 0 1 -0.5 1
	against_reference "SRTM hgt (ocean flat)" "$D/N10W110.hgt" 30 6 315 45 1 0 1 -0.5 1
	# -alg ZevenbergenThorne: the finest slopes from the 4 neighbours
	against_reference "n43 (geodesic)" "$D/n43.tif" 30 7 315 45 1 0 1 -0.5 1 ZevenbergenThorne
	against_reference "luxembourg (nodata)" "$D/terra_elev_luxembourg.tif" 30 5 315 45 1 0 1 -0.5 1 ZevenbergenThorne
	against_reference "olinda (UTM)" "$D/olinda_dem_utm25s.tif" 30 7 315 45 1 0 1 -0.5 1 ZevenbergenThorne
	against_reference "fort worth" "$D/pysheds_dem_fortworth.tif" 40 9 300 40 1 0 1 -1 1 ZevenbergenThorne
	against_reference "jacksboro (-s)" "$D/jacksboro_fault_dem.tif" 30 8 315 45 1 111120 1 -0.5 1 ZevenbergenThorne
	against_reference "volcano (no CRS)" "$D/volcano_maunga_whau.tif" 25 4 315 45 1 0 1 -0.5 1 ZevenbergenThorne
else
	echo "note: $SHARED_DATA absent, real-DEM cases skipped"
fi
finish
