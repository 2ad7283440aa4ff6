#!/bin/sh
# Every threaded path once, small enough for `make check-tsan` (where this
# runs under ThreadSanitizer): many tiles with the read-ahead thread on 2
# threads, against one tile on 1 thread, into every output format
# (tiled and striped GeoTIFF, DEFLATE, COG plain and DEFLATE, PNG, EXR,
# AAIGrid, standard output), averaged down, the single-scale methods
# (each tile written behind the next one's render), with layers, a 2-D
# colour map and attention, and the fall-back to exact at a spike in a
# late tile.
. "$SRCDIR/tests/lib.sh"

dem=$WORK/f.tif
"$TOOLS/../samples/make-sample" fractal "$dem" 700

# same NAME OPTIONS... -- EXT: OPTIONS into a file of type EXT rendered
# with many tiles on 2 threads and with one tile on 1 thread, same values.
same() {
	local name=$1; shift
	local args="" ext
	while [ "$1" != "--" ]; do args="$args $1"; shift; done
	ext=$2
	# shellcheck disable=SC2086
	if "$EXSHADE" -q $args --mem-limit 16M --threads 2 "$dem" "$WORK/many.$ext" 2> "$WORK/err" &&
	   "$EXSHADE" -q $args --mem-limit 4G --threads 1 "$dem" "$WORK/one.$ext" 2>> "$WORK/err"; then
		if [ "$ext" = exr ]; then  # GDAL 3.6 reads no EXR: the bytes
			check "$name: many tiles on 2 threads = one tile on 1 thread" \
				cmp "$WORK/one.$ext" "$WORK/many.$ext"
		else
			check "$name: many tiles on 2 threads = one tile on 1 thread" \
				"$TOOLS/rastercmp" -e 0 "$WORK/one.$ext" "$WORK/many.$ext"
		fi
	else
		bad "$name: $(cat "$WORK/err")"
	fi
}

same "GeoTIFF, b = 9" -n 9 -- tif
same "GeoTIFF, striped" -n 7 -co TILED=NO -- tif
same "GeoTIFF, DEFLATE" -n 7 -co COMPRESS=DEFLATE -- tif
same "COG" -n 7 -of COG -- tif
same "COG, DEFLATE" -n 7 -of COG -co COMPRESS=DEFLATE -- tif
same "PNG" -n 5 -of PNG -- png
same "EXR" -n 5 -of EXR -ot Float32 -- exr
same "AAIGrid" -n 5 -of AAIGrid -- asc
same "-outsize" -n 7 -outsize 300 300 -- tif
same "lambert" -m lambert -- tif
# single-scale methods write each tile behind the next one's render too
# (as side work of the team): striped, COG, averaged down, 3 lights
same "lambert, striped" -m lambert -co TILED=NO -- tif
same "lambert, COG" -m lambert -of COG -- tif
same "lambert, -outsize" -m lambert -outsize 300 0 -- tif
same "multidirectional, UInt16" -m multidirectional -ot UInt16 -- tif
same "igor, PNG" -m igor -of PNG -- png
same "layers" -n 4 --layers -ot Float32 -- tif
same "--colormap2d" -n 4 --colormap2d duotone -- tif
centre=$(gdalinfo "$dem" | sed -n 's/^Center *( *\([-0-9.]*\), *\([-0-9.]*\)).*/\1,\2/p')
same "--focus" -n 5 --focus "$centre" -- tif
same "--smooth exact" -n 5 --smooth exact -- tif

# a write error on the thread that writes behind the render (a file size
# limit, its signal ignored), single-scale and multiscale: reported, exit
# status 1, no file left.
# Not under ThreadSanitizer, whose runtime dies of the limit itself.
if [ -n "${TSAN_EXSHADE:-}" ]; then
	echo "# skipped under ThreadSanitizer: the write error under a file size limit"
else
	for m in "-m lambert" "-n 5"; do
		rc=0
		# shellcheck disable=SC2086
		( trap '' XFSZ; ulimit -f 100; GDAL_CACHEMAX=1 "$EXSHADE" -q \
			--threads 2 --mem-limit 16M $m "$dem" "$WORK/limit.tif" ) \
			2> "$WORK/err" || rc=$?
		if [ "$rc" = 1 ] && grep -q "limit.tif: write error" "$WORK/err" &&
		   [ ! -e "$WORK/limit.tif" ] &&
		   ! ls "$WORK"/.exshade-* > /dev/null 2>&1; then
			ok "$m: a write error behind the render: reported, status 1, no file left"
		else
			bad "$m: write error: status $rc, $(cat "$WORK/err"), $(ls -a "$WORK")"
		fi
	done
fi

# standard output, through the stage
if "$EXSHADE" -q -n 7 "$dem" - > "$WORK/out.tif" 2> "$WORK/err"; then
	check "standard output: a GeoTIFF" gdalinfo "$WORK/out.tif"
else
	bad "standard output: $(cat "$WORK/err")"
fi

# a spike in the last tiles: the render stops there and is made again
# with exact, on threads
awk 'BEGIN { printf "ncols 600\nnrows 600\nxllcorner 500000\nyllcorner 5000000\ncellsize 10\n"
	for (r = 0; r < 600; r++) { line = ""
		for (c = 0; c < 600; c++) line = line sprintf(" %.6g", (r == 560 && c == 570) ? 1e6 : 100 + 30 * sin(c / 17) * cos(r / 23))
		print line } }' > "$WORK/spike.asc"
gdal_translate -q -ot Float32 -a_srs EPSG:32633 "$WORK/spike.asc" "$WORK/copy.tif"
if "$EXSHADE" -q -n 5 --mem-limit 16M --threads 2 "$WORK/copy.tif" "$WORK/spike.tif" 2> "$WORK/err" &&
   grep -q 'rendering with --smooth exact' "$WORK/err" &&
   "$EXSHADE" -q -n 5 --smooth exact --threads 1 "$WORK/copy.tif" "$WORK/exact.tif" 2> /dev/null; then
	check "spike in a late tile: falls back to exact, on 2 threads" \
		"$TOOLS/rastercmp" -e 0 "$WORK/exact.tif" "$WORK/spike.tif"
else
	bad "spike: $(cat "$WORK/err")"
fi
finish
