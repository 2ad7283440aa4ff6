#!/bin/sh
# The man page's GNU parallel recipe (TILES AND PIPELINES), run as
# written with parallel(1) on a real DEM cut into uneven tiles: the mosaic
# of shaded tiles equals the one-shot render bit for bit; again with
# --sshloginfile naming only the local machine (":") and --wd ., as the
# man page says to spread the tiles over machines.  The recipe is taken
# from the man page itself (and must be the README's).
. "$SRCDIR/tests/lib.sh"
need_shared_data
if ! command -v parallel > /dev/null 2>&1 || ! parallel --version 2> /dev/null | grep -q 'GNU parallel'; then
	echo "SKIP: GNU parallel is not installed (Debian: parallel)"
	exit 77
fi

# The recipe: the .nf block after "With GNU parallel" in the man page,
# roff escapes undone; the README's indented block after the same words.
awk '/^With GNU$/ {f = 1} f && /^\.nf$/ {p = 1; next} p && /^\.fi$/ {exit} p' \
	"$SRCDIR/man/exshade.1" |
	sed -e 's/\\-/-/g' -e "s/\\\\(aq/'/g" -e 's/\\(ha/^/g' -e 's/\\e/\\/g' > "$WORK/recipe.sh"
awk '/two at a time with GNU parallel/ {f = 1; next}
	f && /^    / {p = 1; sub(/^    /, ""); print; next} p {exit}' \
	"$SRCDIR/README.md" > "$WORK/recipe-readme.sh"
if grep -q '^parallel -j 2 ' "$WORK/recipe.sh" && cmp -s "$WORK/recipe.sh" "$WORK/recipe-readme.sh"; then
	ok "the recipe taken from the man page ($(wc -l < "$WORK/recipe.sh") lines), the same as the README's"
else
	bad "the man page's recipe and the README's differ, or none was found:"
	diff "$WORK/recipe.sh" "$WORK/recipe-readme.sh" | sed 's/^/    /'
fi

# "exshade" on PATH is the one under test; parallel's citation notice
# silenced in a HOME of our own.
mkdir -p "$WORK/bin" "$WORK/home/.parallel"
ln -s "$EXSHADE" "$WORK/bin/exshade"
touch "$WORK/home/.parallel/will-cite"
export PATH="$WORK/bin:$PATH" HOME="$WORK/home"

# tiles NAME DEM COLS ROWS: DEM cut into tiles/ at the given column and
# row offsets (uneven, off any power of two) in the folder NAME.
tiles() {
	local dir=$1 dem=$2 cols=$3 rows=$4 w h x0 x1 y0 y1 i j
	w=$(gdalinfo "$dem" | sed -n 's/^Size is \([0-9]*\), \([0-9]*\)/\1/p')
	h=$(gdalinfo "$dem" | sed -n 's/^Size is \([0-9]*\), \([0-9]*\)/\2/p')
	mkdir -p "$dir/tiles"
	set -- $cols $w; i=0; x0=0
	for x1 in "$@"; do
		j=0; y0=0
		for y1 in $rows $h; do
			gdal_translate -q -srcwin $x0 $y0 $((x1 - x0)) $((y1 - y0)) "$dem" \
				"$dir/tiles/t$i$j.tif"
			j=$((j + 1)); y0=$y1
		done
		i=$((i + 1)); x0=$x1
	done
}

# recipe NAME DEM COLS ROWS [PARALLEL OPTIONS]: the recipe in a folder
# of tiles; shaded.tif against exshade on the whole DEM.
recipe() {
	local name=$1 dem=$2 cols=$3 rows=$4 extra=${5:-} dir
	dir=$(mktemp -d "$WORK/run.XXXX")
	tiles "$dir" "$dem" "$cols" "$rows"
	sed "s|^parallel -j 2 |parallel -j 2 $extra|" "$WORK/recipe.sh" > "$dir/recipe.sh"
	if ! (cd "$dir" && sh -e ./recipe.sh) > "$dir/out" 2>&1; then
		bad "$name: the recipe failed"; sed 's/^/    /' "$dir/out"; return
	fi
	local n; n=$(ls "$dir/shaded" | wc -l)
	"$EXSHADE" -q "$dem" "$dir/whole.tif"
	"$EXSHADE" -q "$dir/dem.vrt" "$dir/whole-vrt.tif"
	check "$name: $n shaded tiles, mosaicked to a COG = exshade on the whole DEM, bit for bit" \
		"$TOOLS/rastercmp" -g -m -e 0 "$dir/whole.tif" "$dir/shaded.tif"
	check "$name: = exshade on the tiles' dem.vrt, bit for bit" \
		"$TOOLS/rastercmp" -g -m -e 0 "$dir/whole-vrt.tif" "$dir/shaded.tif"
	if [ -n "$PYTHON" ]; then
		check "$name: same bytes of every pixel, band count and georeferencing" \
			"$PYTHON" "$SRCDIR/qgis/tests/samepixels.py" "$dir/whole.tif" "$dir/shaded.tif"
	fi
}

JB="$SHARED_DATA/jacksboro_fault_dem.tif"     # 403 x 344, 3", no nodata
LUX="$SHARED_DATA/terra_elev_luxembourg.tif"  # 95 x 90, 30", nodata
recipe "Jacksboro 3 x 2 tiles" "$JB" "131 270" "157"
recipe "Luxembourg (nodata) 2 x 3 tiles" "$LUX" "41" "29 61"
echo : > "$WORK/sshlogins"
recipe "Jacksboro 2 x 2 tiles, --sshloginfile (only ':', the local machine) --wd ." \
	"$JB" "200" "171" "--sshloginfile $WORK/sshlogins --wd . "
finish
