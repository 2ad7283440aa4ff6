#!/bin/sh
# --explain prints the plan, exits 0 and writes nothing.
. "$SRCDIR/tests/lib.sh"
DEM=$SAMPLES/radial-hill.tif
"$EXSHADE" --explain "$DEM" "$WORK/o.tif" > "$WORK/plan" 2> "$WORK/err"
rc=$?
[ $rc -eq 0 ] && ok "explain exits 0" || bad "explain exit $rc"
[ ! -e "$WORK/o.tif" ] && ok "explain writes no output" || bad "explain wrote output"
grep -q '^input .*256 x 256' "$WORK/plan" && ok "explain: input size" || bad "explain: no input size"
grep -q '^crs .*EPSG:32633' "$WORK/plan" && ok "explain: CRS" || bad "explain: no CRS"
grep -q 'dx *10 to 10' "$WORK/plan" && ok "explain: spacing 10 m" || bad "explain: spacing"
# 256 px: sigma_b = 16 = 2^((b-1)/2) -> b = 9
grep -q 'b = 9 (from the raster size)' "$WORK/plan" && ok "explain: b = 9 from the size" || bad "explain: b"
[ "$(grep -c 'detail c_i' "$WORK/plan")" -eq 9 ] && ok "explain: 9 detail bands" || bad "explain: detail bands"
grep -q 'memory *about' "$WORK/plan" && ok "explain: memory estimate" || bad "explain: memory"
# the weights printed sum to the contrast
"$EXSHADE" --explain --contrast 0.7 -n 5 "$DEM" > "$WORK/plan2"
sum=$(awk '/^ +[0-9]+ +[0-9.]+ +[0-9.]+ /{s+=$3} END{printf "%.4f", s}' "$WORK/plan2")
[ "$sum" = 0.7000 ] && ok "explain: weights sum to K" || bad "explain: weights sum $sum"
if [ -d "$SHARED_DATA" ]; then
	"$EXSHADE" --explain "$SHARED_DATA/n43.tif" > "$WORK/plan3"
	grep -q 'geodesic' "$WORK/plan3" && ok "explain: geodesic spacing for EPSG:4326" || bad "explain: geodesic"
	grep -q 'dx *668.3' "$WORK/plan3" && ok "explain: dx range at 43-44 N" || bad "explain: dx range"
fi
# no CRS: a plan, and one warning that pixel units are height units
grid=$WORK/nocrs.asc
printf 'ncols 4\nnrows 3\nxllcorner 0\nyllcorner 0\ncellsize 10\n1 2 3 4\n5 6 7 8\n9 10 11 12\n' > "$grid"
"$EXSHADE" --explain "$grid" > "$WORK/plan4" 2> "$WORK/err"
grep -q 'no CRS and no -s' "$WORK/plan4" && grep -q '^exshade: warning: .*has no CRS' "$WORK/err" &&
	ok "explain: no CRS gives scale 1 and a warning" || bad "explain: no-CRS plan or warning missing"
# the tiling stays within --mem-limit whenever a tiling can (wide halos
# included), and says so when none can
"$TOOLS/../samples/make-sample" fractal "$WORK/f.tif" 1600
mib() { sed -n 's/^memory *about \([0-9.]*\) MiB for tiles.*/\1/p' "$1"; }
for m in 96 192 512; do
	"$EXSHADE" --explain -n 13 --mem-limit ${m}M "$WORK/f.tif" > "$WORK/p"
	budget=$(awk -v m=$m 'BEGIN { b = m * 7 / 8 - 64; if (b < m / 2) b = m / 2; print b }')
	awk -v a="$(mib "$WORK/p")" -v b="$budget" 'BEGIN { exit !(a <= b) }' &&
		ok "explain: -n 13 --mem-limit ${m}M plans $(mib "$WORK/p") MiB of tiles (budget $budget)" ||
		bad "explain: -n 13 --mem-limit ${m}M plans $(mib "$WORK/p") MiB, over $budget"
done
"$TOOLS/../samples/make-sample" fractal "$WORK/f600.tif" 600
"$EXSHADE" -q -n 13 --mem-limit 16M "$WORK/f600.tif" "$WORK/o.tif" 2> "$WORK/err"
grep -q '^exshade: warning: --mem-limit 16 MiB is too small for tiles with a halo' "$WORK/err" &&
	ok "a --mem-limit no tiling fits: a warning with the memory used" ||
	bad "no warning for a --mem-limit too small: $(cat "$WORK/err")"
# the stack: the search, the layers, the halo, the preset
"$EXSHADE" --explain --preset vat --radius 300m --aerial 0.4 "$DEM" > "$WORK/plan5"
grep -q '^search  *R = 30 px of 10 m (300 m), 16 directions' "$WORK/plan5" && ok "explain: the search in pixels and metres" || bad "explain: search"
grep -q '^   3  svf  *multiply  *opacity 0.25  *tone 0.7..1' "$WORK/plan5" && ok "explain: the preset's layers" || bad "explain: layers"
grep -q '^tiles .*halo 30 px' "$WORK/plan5" && grep -q 'horizon search reaches 30 px' "$WORK/plan5" && ok "explain: the halo is the search's reach" || bad "explain: halo"
grep -q '^aerial  *S = 0.4' "$WORK/plan5" && ok "explain: aerial perspective" || bad "explain: aerial"
"$EXSHADE" --explain -m exaggerated -n 4 --layer svf:multiply:0.5 --radius 50 "$DEM" > "$WORK/plan6"
grep -q 'halo is the wider' "$WORK/plan6" && grep -q '^tiles .*halo 50 px' "$WORK/plan6" && ok "explain: exaggerated (-n 4) under a 50 px search: halo 50" || bad "explain: multiscale halo with a search"
finish
