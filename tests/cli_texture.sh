#!/bin/sh
# -m texture through the command line: against the independent double
# reference (texture_ref, method.md section 9) on synthetic and real
# DEMs, projected and in degrees, detail 0.5 to 1.5: Float32 (t) within
# 1e-4, Byte within 1 level, UInt16 within 8 of 65534; against Leland
# Brown's texture and texture_image when $TEXTURE_BROWN names their
# directory; holes; windows, tiles beyond --mem-limit, threads and
# output formats; the options that go with it and those that do not.
. "$SRCDIR/tests/lib.sh"
REF=$TOOLS/texture_ref
CMP=$TOOLS/rastercmp

# ref NAME DEM DETAIL [-z Z] [-s S]: ours (Float32, Byte, UInt16)
# against the reference at DETAIL (-z and -s given to both).
ref() {
	local name=$1 dem=$2 d=$3
	shift 3
	"$REF" -d "$d" "$@" "$dem" \
		"$WORK/ref.tif" "$WORK/ref8.tif" "$WORK/ref16.tif" 2> "$WORK/ref.err" ||
		{ bad "$name: the reference failed: $(cat "$WORK/ref.err")"; return; }
	for ot in Float32 Byte UInt16; do
		case $ot in
		Float32) r=$WORK/ref.tif e=1e-4 ;;
		Byte) r=$WORK/ref8.tif e=1 ;;
		UInt16) r=$WORK/ref16.tif e=8 ;;
		esac
		if ! "$EXSHADE" -q -m texture --detail "$d" -ot $ot "$@" "$dem" "$WORK/ours.tif" 2> "$WORK/err"; then
			bad "$name detail $d $ot: exshade failed: $(cat "$WORK/err")"
			continue
		fi
		"$CMP" -g -m -e $e "$WORK/ours.tif" "$r" > "$WORK/cmp" &&
			ok "$name detail $d $ot within $e: $(sed 's/cells [0-9]*, //' "$WORK/cmp")" ||
			{ bad "$name detail $d $ot"; sed 's/^/    /' "$WORK/cmp"; }
	done
}

# --- synthetic: 643 rows (a large prime), projected and in degrees
"$SAMPLES/make-sample" fractal "$WORK/f1024.tif" 1024
gdal_translate -q -srcwin 100 150 400 643 "$WORK/f1024.tif" "$WORK/syn.tif"
gdal_translate -q -a_srs EPSG:4326 -a_ullr 10 47.3 10.4 46.657 "$WORK/syn.tif" "$WORK/synll.tif"
for d in 0.5 0.6666667 1 1.5; do
	ref "400 x 643 UTM" "$WORK/syn.tif" $d
	ref "400 x 643 degrees (46.7-47.3 N)" "$WORK/synll.tif" $d
done
gdal_translate -q -srcwin 0 0 1 257 "$WORK/f1024.tif" "$WORK/col.tif"
gdal_translate -q -srcwin 0 0 211 1 "$WORK/f1024.tif" "$WORK/row.tif"
ref "1 x 257" "$WORK/col.tif" 1
ref "211 x 1" "$WORK/row.tif" 1
ref "-z 3" "$WORK/syn.tif" 0.6666667 -z 3
ref "-s 2" "$WORK/syn.tif" 1.5 -s 2

# --- real DEMs (skipped where absent)
if [ -d "$SHARED_DATA" ]; then
	for f in jacksboro_fault_dem olinda_dem_utm25s pysheds_dem_fortworth n43; do
		for d in 0.5 1.5; do
			ref "$f" "$SHARED_DATA/$f.tif" $d
		done
	done
	ref "volcano (no CRS)" "$SHARED_DATA/volcano_maunga_whau.tif" 0.6666667
else
	echo "# skip: real DEMs ($SHARED_DATA not found)"
fi

# --- Brown's texture 1.3 itself: t within 1e-4, his tone within 1 Byte
# level and 2 UInt16 levels (he writes round(65535 c))
if [ -n "${TEXTURE_BROWN:-}" ]; then
	brown() { # NAME DEM DETAIL
		gdal_translate -q -ot Float32 -of EHdr "$2" "$WORK/b.flt" &&
		"$TEXTURE_BROWN/texture" "$3" "$WORK/b.flt" "$WORK/bt.flt" > /dev/null 2>&1 &&
		"$TEXTURE_BROWN/texture_image" 2 "$WORK/bt.flt" "$WORK/bc.tif" > /dev/null 2>&1 &&
		"$REF" -c "$WORK/bc.tif" "$WORK/bc8.tif" "$WORK/bc16.tif" ||
			{ bad "$1: Brown's programs failed"; return; }
		"$EXSHADE" -q -m texture --detail "$3" -ot Float32 "$2" "$WORK/o.tif"
		"$CMP" -e 1e-4 "$WORK/o.tif" "$WORK/bt.flt" > "$WORK/cmp" &&
			ok "$1 detail $3: t within 1e-4 of Brown's ($(sed 's/.*max/max/' "$WORK/cmp"))" ||
			{ bad "$1 detail $3: t"; cat "$WORK/cmp"; }
		"$EXSHADE" -q -m texture --detail "$3" "$2" "$WORK/o8.tif"
		"$CMP" -e 1 "$WORK/o8.tif" "$WORK/bc8.tif" > "$WORK/cmp" &&
			ok "$1 detail $3: Byte within 1 level of Brown's tone ($(sed 's/.*max/max/' "$WORK/cmp"))" ||
			{ bad "$1 detail $3: Byte tone"; cat "$WORK/cmp"; }
		"$EXSHADE" -q -m texture --detail "$3" -ot UInt16 "$2" "$WORK/o16.tif"
		"$CMP" -e 2 "$WORK/o16.tif" "$WORK/bc16.tif" > "$WORK/cmp" &&
			ok "$1 detail $3: UInt16 within 2 of Brown's tone ($(sed 's/.*max/max/' "$WORK/cmp"))" ||
			{ bad "$1 detail $3: UInt16 tone"; cat "$WORK/cmp"; }
	}
	for d in 0.5 0.6666667 1.5; do
		brown "400 x 643 UTM" "$WORK/syn.tif" $d
		brown "400 x 643 degrees" "$WORK/synll.tif" $d
	done
	if [ -d "$SHARED_DATA" ]; then
		brown jacksboro "$SHARED_DATA/jacksboro_fault_dem.tif" 1
		brown olinda "$SHARED_DATA/olinda_dem_utm25s.tif" 1
	fi
else
	echo "# skip: Brown's programs (set TEXTURE_BROWN to the directory of texture and texture_image)"
fi

# --- holes: filled for the filter, nodata out; the pixels around a hole
# within a few levels of the same DEM without it
"$EXSHADE" -q -m texture "$WORK/syn.tif" "$WORK/whole.tif"
for h in "200,300,12 inside" "0,0,20 at a corner" "399,400,30 at an edge"; do
	set -- $h
	at=${h#* }
	n=$("$REF" -p "$1" "$WORK/syn.tif" "$WORK/holed.tif")
	"$EXSHADE" -q -m texture "$WORK/holed.tif" "$WORK/holed-out.tif" &&
	"$CMP" -e 6 "$WORK/holed-out.tif" "$WORK/whole.tif" > "$WORK/cmp" &&
	grep -q "mask differs $n," "$WORK/cmp" &&
		ok "a hole $at ($n pixels): nodata there, the rest within 6 levels ($(sed 's/.*differ /differ /' "$WORK/cmp"))" ||
		{ bad "a hole $at ($n pixels)"; cat "$WORK/cmp"; }
done
if [ -d "$SHARED_DATA" ]; then
	lux=$SHARED_DATA/terra_elev_luxembourg.tif
	"$EXSHADE" -q -m texture -ot Float32 "$lux" "$WORK/lux.tif" &&
	gdal_translate -q -ot Float32 "$lux" "$WORK/luxf.tif" &&
	"$CMP" -m -e 1e9 "$WORK/lux.tif" "$WORK/luxf.tif" > "$WORK/cmp" &&
		ok "Luxembourg: nodata exactly where the input's" ||
		{ bad "Luxembourg nodata"; cat "$WORK/cmp"; }
fi

# --- windows, tiles and threads: 2048^2 fits 512M (the exact global
# transform) but not 16M (tiles)
"$SAMPLES/make-sample" fractal "$WORK/f2048.tif" 2048
big=$WORK/f2048.tif
"$EXSHADE" -q -m texture "$big" "$WORK/g.tif"
"$EXSHADE" -q -m texture -ot Float32 "$big" "$WORK/gf.tif"
"$EXSHADE" -q -m texture --mem-limit 16M "$big" "$WORK/t.tif"
"$EXSHADE" --explain -m texture --mem-limit 16M "$big" | grep -q '^texture .*tiles' &&
	ok "--mem-limit 16M: tiles" || bad "--mem-limit 16M is not tiled"
"$EXSHADE" --explain -m texture "$big" | grep -q '^texture .*exact' &&
	ok "--mem-limit 512M: the exact transform" || bad "512M is not the exact transform"
check "tiles within 1 level of the exact transform on 99.9 %, never 2" \
	"$CMP" -m -e 2 -f 1:0.001 "$WORK/t.tif" "$WORK/g.tif"
for lim in 16M 512M; do
	f=$WORK/t.tif; [ $lim = 512M ] && f=$WORK/g.tif
	for w in "0 0 300 200" "700 900 800 611" "1500 1800 548 248"; do
		"$EXSHADE" -q -m texture --mem-limit $lim -srcwin $w "$big" "$WORK/w.tif" &&
		gdal_translate -q -srcwin $w "$f" "$WORK/crop.tif" &&
			check "--mem-limit $lim -srcwin $w: the whole render's pixels" \
				"$CMP" -g -m -e 0 "$WORK/w.tif" "$WORK/crop.tif"
	done
done
# the same window by -projwin: its corners from the geotransform
pw=$(gdalinfo "$big" | awk -F'[(),]' '/^Origin/ { x = $2; y = $3 } /^Pixel Size/ { p = $2 }
	END { printf "%.6f %.6f %.6f %.6f", x + 700 * p, y - 900 * p, x + 1500 * p, y - 1511 * p }')
"$EXSHADE" -q -m texture -projwin $pw "$big" "$WORK/pw.tif" &&
gdal_translate -q -srcwin 700 900 800 611 "$WORK/g.tif" "$WORK/crop.tif" &&
	check "-projwin: the whole render's pixels" "$CMP" -g -m -e 0 "$WORK/pw.tif" "$WORK/crop.tif"
for lim in 16M 512M; do
	"$EXSHADE" -q -m texture -j 1 --mem-limit $lim "$big" "$WORK/j1.tif"
	"$EXSHADE" -q -m texture -j 2 --mem-limit $lim "$big" "$WORK/j2.tif"
	"$EXSHADE" -q -m texture -j 3 --mem-limit $lim "$big" "$WORK/j3.tif"
	check "--mem-limit $lim: -j 1 = -j 2 = -j 3" sh -c \
		"'$CMP' -e 0 '$WORK/j1.tif' '$WORK/j2.tif' && '$CMP' -e 0 '$WORK/j1.tif' '$WORK/j3.tif'"
done
# every output way: strips, COG, PNG, EXR, standard output, a tint, -alpha
for lim in 16M 512M; do
	f=$WORK/t.tif; [ $lim = 512M ] && f=$WORK/g.tif
	"$EXSHADE" -q -m texture --mem-limit $lim -co TILED=NO "$big" "$WORK/s.tif" &&
		check "--mem-limit $lim strips = tiled" "$CMP" -g -m -e 0 "$WORK/s.tif" "$f"
	"$EXSHADE" -q -m texture --mem-limit $lim -of COG "$big" "$WORK/c.tif" &&
		check "--mem-limit $lim COG = GTiff" "$CMP" -g -m -e 0 "$WORK/c.tif" "$f"
	"$EXSHADE" -q -m texture --mem-limit $lim "$big" - > "$WORK/so.tif" &&
		check "--mem-limit $lim standard output = file" "$CMP" -g -m -e 0 "$WORK/so.tif" "$f"
	"$EXSHADE" -q -m texture --mem-limit $lim -alpha "$big" "$WORK/a.tif" &&
		check "--mem-limit $lim -alpha: grey band unchanged" "$CMP" -m -e 0 "$WORK/a.tif" "$f"
done
"$EXSHADE" -q -m texture -of PNG "$WORK/syn.tif" "$WORK/p.png" &&
	"$EXSHADE" -q -m texture "$WORK/syn.tif" "$WORK/p.tif" &&
	check "PNG = GTiff" "$CMP" -e 0 "$WORK/p.png" "$WORK/p.tif"
if command -v oiiotool > /dev/null; then
	"$EXSHADE" -q -m texture "$big" "$WORK/x.exr" &&
	oiiotool "$WORK/x.exr" --ch Y -d float -o "$WORK/x.tif" &&
		check "EXR holds t (= -ot Float32; read by oiiotool)" "$CMP" -e 0 "$WORK/x.tif" "$WORK/gf.tif"
else
	echo "# skip: EXR (oiiotool, Debian's openimageio-tools, reads it)"
fi
"$EXSHADE" -q -m texture --mem-limit 16M -ot Float32 "$big" "$WORK/tf.tif" &&
	check "tiles, Float32: t within 1e-3 of the exact transform's" \
		"$CMP" -m -e 1e-3 "$WORK/tf.tif" "$WORK/gf.tif"
printf '0 0 0 255\n1000 255 255 255\n3000 200 100 50\nnv 0 0 0\n' > "$WORK/tint.txt"
for lim in 16M 512M; do
	"$EXSHADE" -q -m texture --mem-limit $lim --tint "$WORK/tint.txt" "$big" "$WORK/tint-$lim.tif" ||
		bad "--tint --mem-limit $lim failed"
done
check "--tint: tiles = exact transform within 2 levels" \
	"$CMP" -m -e 2 "$WORK/tint-16M.tif" "$WORK/tint-512M.tif"
[ "$(gdalinfo "$WORK/tint-512M.tif" | grep -c '^Band ')" -eq 3 ] &&
	ok "--tint: RGB" || bad "--tint: not 3 bands"
"$EXSHADE" -q -m texture --colormap gooch "$WORK/syn.tif" "$WORK/gooch.tif" &&
	ok "--colormap gooch" || bad "--colormap gooch"
# averaged down: the full Float32 render's 4 x 4 means
"$EXSHADE" -q -m texture -ot Float32 -outsize 512 512 "$big" "$WORK/down.tif" &&
	gdal_translate -q -r average -outsize 512 512 "$WORK/gf.tif" "$WORK/gdown.tif" &&
	check "-outsize 512 512: the full render averaged down" "$CMP" -e 2e-6 "$WORK/down.tif" "$WORK/gdown.tif"
"$EXSHADE" -q -m texture --mem-limit 16M -outsize 512 512 "$big" "$WORK/tdown.tif" &&
	"$EXSHADE" -q -m texture -outsize 512 512 "$big" "$WORK/gdown8.tif" &&
	check "-outsize with tiles within 1 level of the exact transform's" "$CMP" -e 1 "$WORK/tdown.tif" "$WORK/gdown8.tif"
# progress, GDAL's style, to the end
"$EXSHADE" -m texture --mem-limit 16M "$big" "$WORK/pr.tif" 2> "$WORK/pr.err" &&
	grep -q '^0\.\.\.10\.\.\.20\.\.\.30\.\.\.40\.\.\.50\.\.\.60\.\.\.70\.\.\.80\.\.\.90\.\.\.100 - done\.$' "$WORK/pr.err" &&
	ok "progress: $(cat "$WORK/pr.err")" || { bad "progress"; cat "$WORK/pr.err"; }

# --- options: the ranges, and what does not go with texture
expect_error "--detail 2.5" 2 'detail.*out of range' -- -m texture --detail 2.5 "$WORK/syn.tif" "$WORK/e.tif"
expect_error "--detail -1" 2 'detail.*out of range' -- -m texture --detail -1 "$WORK/syn.tif" "$WORK/e.tif"
expect_error "--enhance 21" 2 'enhance.*out of range' -- -m texture --enhance 21 "$WORK/syn.tif" "$WORK/e.tif"
expect_error "--detail x" 2 'detail.*not a number' -- -m texture --detail x "$WORK/syn.tif" "$WORK/e.tif"
expect_error "--detail 1/0" 2 'detail.*not a number or a fraction' -- -m texture --detail 1/0 "$WORK/syn.tif" "$WORK/e.tif"
expect_error "--detail 5/2" 2 'detail: 5/2 is out of range' -- -m texture --detail 5/2 "$WORK/syn.tif" "$WORK/e.tif"
"$EXSHADE" -q -m texture --detail 2/3 "$WORK/syn.tif" "$WORK/frac.tif" &&
	check "--detail 2/3 is the default, bit for bit" cmp "$WORK/frac.tif" "$WORK/whole.tif"
expect_error "--detail without texture" 2 'detail: applies only to -m texture' -- --detail 1 "$WORK/syn.tif" "$WORK/e.tif"
expect_error "--enhance without texture" 2 'enhance: applies only to -m texture' -- -m lambert --enhance 1 "$WORK/syn.tif" "$WORK/e.tif"
expect_error "--colormap2d" 2 'colormap2d: -m texture has no light' -- -m texture --colormap2d duotone "$WORK/syn.tif" "$WORK/e.tif"
expect_error "--layers" 2 'layers: -m texture' -- -m texture --layers -ot Float32 "$WORK/syn.tif" "$WORK/e.tif"
expect_error "--principal" 2 'principal: -m texture' -- -m texture --principal 1 "$WORK/syn.tif" "$WORK/e.tif"
expect_error "--focus" 2 'focus: -m texture' -- -m texture --focus 1,1 "$WORK/syn.tif" "$WORK/e.tif"
expect_error "-igor" 2 'igor' -- -m texture -igor "$WORK/syn.tif" "$WORK/e.tif"
# the light, the slopes and the scales are not used: the same pixels
"$EXSHADE" -q -m texture -az 10 -alt 80 -a 3 -n 4 --sigma 2 -p 1 --contrast 2 \
	--smooth exact -alg ZevenbergenThorne "$WORK/syn.tif" "$WORK/same.tif" &&
	check "-az -alt -a -n --sigma -p --contrast --smooth -alg: not used" \
		"$CMP" -e 0 "$WORK/same.tif" "$WORK/whole.tif"
"$EXSHADE" -q -m texture --enhance 4 -ot Float32 "$WORK/syn.tif" "$WORK/e4.tif" &&
	"$EXSHADE" -q -m texture -ot Float32 "$WORK/syn.tif" "$WORK/e2.tif" &&
	check "--enhance does not change t" "$CMP" -e 0 "$WORK/e4.tif" "$WORK/e2.tif"
"$REF" -E 4 -d 0.6666667 "$WORK/syn.tif" "$WORK/r.tif" "$WORK/r8.tif" &&
	"$EXSHADE" -q -m texture --enhance 4 "$WORK/syn.tif" "$WORK/e4.tif" &&
	check "--enhance 4: the tone within 1 level" "$CMP" -e 1 "$WORK/e4.tif" "$WORK/r8.tif"
"$REF" -E -3 -d 0.6666667 "$WORK/syn.tif" "$WORK/r.tif" "$WORK/r8.tif" &&
	"$EXSHADE" -q -m texture --enhance -3 "$WORK/syn.tif" "$WORK/em3.tif" &&
	check "--enhance -3: the tone within 1 level" "$CMP" -e 1 "$WORK/em3.tif" "$WORK/r8.tif"
finish
