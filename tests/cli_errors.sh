#!/bin/sh
# Every error gets its own clear message, exit status 1 (2 for the command
# line), and leaves no OUTPUT behind.
. "$SRCDIR/tests/lib.sh"
DEM=$SAMPLES/radial-hill.tif
O=$WORK/out.tif
# every input given to a failing run is checked unchanged at the end
inputs_sum() { md5sum "$DEM" "$WORK"/in.tif "$WORK"/half.tif "$WORK"/random.tif 2> /dev/null; }
dem_before=$(md5sum < "$DEM")

expect_error "missing input" 1 "nope.tif: no such file" -- -q "$WORK/nope.tif" "$O"
no_leftovers "$O" && ok "missing input: no output" || bad "missing input left output"
mkdir "$WORK/dir"
expect_error "directory as input" 1 "is a directory" -- -q "$WORK/dir" "$O"
: > "$WORK/empty.tif"
expect_error "empty file" 1 "empty.tif: cannot read as a raster" -- -q "$WORK/empty.tif" "$O"
head -c 4096 /dev/urandom > "$WORK/random.tif"
expect_error "random bytes" 1 "random.tif: cannot read as a raster" -- -q "$WORK/random.tif" "$O"
# a rotated geotransform, through a VRT over the sample
gdal_translate -q -of VRT "$DEM" "$WORK/rot.vrt"
sed -i 's|<GeoTransform>.*</GeoTransform>|<GeoTransform>500000, 10, 2, 5002560, 1, -10</GeoTransform>|' "$WORK/rot.vrt"
expect_error "rotated geotransform" 1 "rotated or sheared" -- -q "$WORK/rot.vrt" "$O"
gdal_translate -q -ot CFloat32 "$DEM" "$WORK/complex.tif"
expect_error "complex band" 1 "data type CFloat32" -- -q "$WORK/complex.tif" "$O"
# a raster with no bands: a netCDF of two variables (subdatasets)
if [ -n "$PYTHON" ] && "$PYTHON" - "$WORK/two.nc" <<'EOF_PY' 2> /dev/null
import sys
import numpy as np
from osgeo import gdal
ds = gdal.GetDriverByName('netCDF').CreateMultiDimensional(sys.argv[1])
rg = ds.GetRootGroup()
dims = [rg.CreateDimension('y', None, None, 4), rg.CreateDimension('x', None, None, 5)]
for name in ('a', 'b'):
    rg.CreateMDArray(name, dims, gdal.ExtendedDataType.Create(gdal.GDT_Float32)).Write(
        np.zeros((4, 5), dtype=np.float32))
EOF_PY
then
	expect_error "raster with no bands" 1 "two.nc: the raster has no bands" -- -q "$WORK/two.nc" "$O"
else
	echo "note: no Python with GDAL's netCDF driver, no-bands case skipped"
fi
expect_error "band out of range" 1 "band 2 requested, the raster has 1" -- -q -b 2 "$DEM" "$O"
expect_error "output in a missing folder" 1 "nodir/out.tif: cannot create" -- -q "$DEM" "$WORK/nodir/out.tif"
expect_error "output is input" 1 "OUTPUT is the INPUT" -- -q "$DEM" "$DEM"
cp "$DEM" "$WORK/in.tif"
ln -s "$WORK/in.tif" "$WORK/link.tif"
expect_error "output is input through a link" 1 "OUTPUT is the INPUT" -- -q "$WORK/in.tif" "$WORK/link.tif"
cmp -s "$DEM" "$WORK/in.tif" && ok "input unchanged" || bad "input was modified"
expect_error "unknown format" 1 "-of NOPE: no such GDAL raster format" -- -q -of NOPE "$DEM" "$O"
no_leftovers "$O" && ok "no output after errors" || bad "output left behind"
# a TIFF cut in half: the header reads, the pixels do not
size=$(stat -c %s "$DEM")
head -c $((size / 2)) "$DEM" > "$WORK/half.tif"
inputs_before=$(inputs_sum)
expect_error "TIFF cut in half" 1 "half.tif: (read error|cannot read)" -- -q "$WORK/half.tif" "$O"
no_leftovers "$O" && ok "TIFF cut in half: no output left" || bad "TIFF cut in half left output"
# the same in a render of many tiles, whose next tile is read on a thread
# of its own: the error is still the read's, and nothing is left
"$TOOLS/../samples/make-sample" fractal "$WORK/f1500.tif" 1500
head -c $(( $(stat -c %s "$WORK/f1500.tif") * 2 / 3 )) "$WORK/f1500.tif" > "$WORK/cut.tif"
expect_error "TIFF cut at 2/3, many tiles" 1 "cut.tif: read error at rows" -- -q --mem-limit 16M "$WORK/cut.tif" "$O"
no_leftovers "$O" && ok "TIFF cut at 2/3, many tiles: no output left" || bad "cut TIFF, tiles: output left"
expect_error "output is a device" 1 "/dev/full: exists and is not a regular file" -- -q "$DEM" /dev/full
[ -c /dev/full ] && ok "/dev/full still a device" || bad "/dev/full was replaced"
expect_error "output is a folder" 1 "dir: exists and is not a regular file" -- -q "$DEM" "$WORK/dir"
# a full disk: a 200 KiB tmpfs where the machine lets us mount one
mkdir "$WORK/small"
if mount -t tmpfs -o size=200k tmpfs "$WORK/small" 2> /dev/null; then
	expect_error "full disk" 1 "small/big.tif: .*(write|No space|cannot)" -- -q -ot Float32 "$DEM" "$WORK/small/big.tif"
	[ -z "$(ls -A "$WORK/small")" ] && ok "full disk: nothing left on it" || { bad "full disk: files left"; ls -la "$WORK/small"; }
	umount "$WORK/small"
else
	echo "note: cannot mount a small tmpfs here, full-disk case skipped"
fi
# a read-only folder: by its mode, or (root writes anywhere) a read-only
# tmpfs where the machine lets us mount one
mkdir "$WORK/ro"
if [ "$(id -u)" -ne 0 ]; then
	chmod 555 "$WORK/ro"
	expect_error "read-only folder" 1 "ro/out.tif: cannot create" -- -q "$DEM" "$WORK/ro/out.tif"
elif mount -t tmpfs -o ro,size=64k tmpfs "$WORK/ro" 2> /dev/null; then
	expect_error "read-only file system" 1 "ro/out.tif: cannot create: .*Read-only" -- -q "$DEM" "$WORK/ro/out.tif"
	umount "$WORK/ro"
else
	echo "note: root and no read-only mount here, read-only folder case skipped"
fi

# an existing OUTPUT is untouched by a failed run, whatever failed
echo "precious" > "$WORK/keep.tif"
expect_error "failed run keeps OUTPUT" 1 "band 5 requested" -- -q -b 5 "$DEM" "$WORK/keep.tif"
[ "$(cat "$WORK/keep.tif")" = precious ] && ok "existing OUTPUT untouched" || bad "existing OUTPUT changed"
expect_error "truncated input keeps OUTPUT" 1 "half.tif: (read error|cannot read)" -- -q "$WORK/half.tif" "$WORK/keep.tif"
expect_error "corrupt input keeps OUTPUT" 1 "random.tif: cannot read" -- -q "$WORK/random.tif" "$WORK/keep.tif"
[ "$(cat "$WORK/keep.tif")" = precious ] && ok "existing OUTPUT untouched by truncated and corrupt inputs" \
	|| bad "existing OUTPUT changed by a bad input"
if mount -t tmpfs -o size=200k tmpfs "$WORK/small" 2> /dev/null; then
	echo "precious" > "$WORK/small/keep.tif"
	expect_error "full disk keeps OUTPUT" 1 "small/keep.tif: .*(write|No space|cannot)" -- -q -ot Float32 "$DEM" "$WORK/small/keep.tif"
	[ "$(cat "$WORK/small/keep.tif")" = precious ] && [ "$(ls -A "$WORK/small")" = keep.tif ] &&
		ok "full disk: existing OUTPUT untouched, nothing else left" || { bad "full disk: OUTPUT changed or files left"; ls -la "$WORK/small"; }
	umount "$WORK/small"
fi

# interrupted: no temporary file left beside OUTPUT
"$TOOLS/../samples/make-sample" fractal "$WORK/big.tif" 3000
mkdir -p "$WORK/int"
"$EXSHADE" -q -n 13 --smooth exact "$WORK/big.tif" "$WORK/int/out.tif" &
pid=$!
# wait (up to 60 s: under valgrind start-up is slow) for the temporary
seen=0
for i in $(seq 120); do
	if ls -a "$WORK/int" | grep -q '\.exshade-'; then seen=1; break; fi
	sleep 0.5
done
[ $seen = 1 ] && ok "running: the output is a temporary file" || bad "running: no temporary file seen"
kill -TERM $pid 2> /dev/null
wait $pid 2> /dev/null || true
if ls -a "$WORK/int" | grep -q '\.exshade-'; then bad "interrupted: temporary file left"; ls -la "$WORK/int"
else ok "interrupted by SIGTERM: no temporary file left"; fi

# command line errors: exit 2
expect_error "no arguments" 2 "INPUT and OUTPUT are required" --
expect_error "too many arguments" 2 "too many arguments" -- a b c
expect_error "unknown option" 2 "unknown option '--frobnicate'; try 'exshade --help'" -- --frobnicate "$DEM" "$O"
expect_error "missing value" 2 "needs a value" -- "$DEM" "$O" -az
expect_error "text for a number" 2 "-az: 'north' is not a number" -- -az north "$DEM" "$O"
expect_error "empty number" 2 "-alt: '' is not a number" -- -alt "" "$DEM" "$O"
expect_error "NaN" 2 "-z: 'nan' is not a finite number" -- -z nan "$DEM" "$O"
expect_error "inf" 2 "-s: 'inf' is not a finite number" -- -s inf "$DEM" "$O"
expect_error "altitude out of range" 2 "-alt: 91 is out of range" -- -alt 91 "$DEM" "$O"
expect_error "zero z factor" 2 "-z: must be greater than 0" -- -z 0 "$DEM" "$O"
expect_error "negative gain" 2 "-a: -1 is out of range" -- -a -1 "$DEM" "$O"
expect_error "scales out of range" 2 "-n: 0 is out of range" -- -n 0 "$DEM" "$O"
expect_error "scales not whole" 2 "-n: '2.5' is not a whole number" -- -n 2.5 "$DEM" "$O"
expect_error "sigma zero" 2 "--sigma: must be greater than 0" -- --sigma 0 "$DEM" "$O"
expect_error "power out of range" 2 "-p: 11 is out of range" -- -p 11 "$DEM" "$O"
expect_error "unknown method" 2 "-m: unknown method 'phong'" -- -m phong "$DEM" "$O"
expect_error "unknown type" 2 "-ot: 'Int8' is not Byte, UInt16 or Float32" -- -ot Int8 "$DEM" "$O"
expect_error "bad creation option" 2 "-co: 'TILED' is not NAME=VALUE" -- -co TILED "$DEM" "$O"
# every numeric option: text, empty, NaN, inf and out of range, each a
# usage error naming the option (options that apply only with another
# come with it)
for spec in "-az||" "-alt||91" "-a||-1" "-n||17" "--sigma||0" "-p||-11" \
            "--contrast||-1" "-z||0" "-s||-2" "-b||0" "--mem-limit||1M" \
            "--threads||0" "--gamma|--colormap gamma|0" "-az2|--colormap2d duotone|" \
            "--principal||-1" "--focus-radius|--focus 1,2|0"; do
	opt=${spec%%|*}; rest=${spec#*|}; with=${rest%%|*}; range=${rest#*|}
	for v in north "" nan inf $range; do
		case $v in
		north|"") re="^exshade: $opt: '$v' is not a (number|whole number|size)" ;;
		nan|inf) re="^exshade: $opt: '$v' is not a (finite number|whole number|size)" ;;
		*) re="^exshade: $opt: ($v is out of range|must be greater than 0|$v is too small)" ;;
		esac
		# shellcheck disable=SC2086
		expect_error "$opt '$v'" 2 "$re" -- $with $opt "$v" "$DEM" "$O"
	done
done
# numbers too large, too small to represent, hexadecimal; sizes too large
expect_error "-a huge" 2 "-a: 1e10 is out of range" -- -a 1e10 "$DEM" "$O"
expect_error "--contrast huge" 2 "--contrast: 1e40 is out of range" -- --contrast 1e40 "$DEM" "$O"
expect_error "-z underflow" 2 "-z: 1e-320 is out of range \(a value other than 0 must be at least" -- -z 1e-320 "$DEM" "$O"
expect_error "--sigma underflow" 2 "--sigma: 1e-308 is out of range" -- --sigma 1e-308 "$DEM" "$O"
expect_error "hexadecimal" 2 "-az: '0x10' is not a number" -- -az 0x10 "$DEM" "$O"
expect_error "--mem-limit huge" 2 "--mem-limit: 1e300T is too large" -- --mem-limit 1e300T "$DEM" "$O"
# options of several values: text, NaN, inf and empty in any place
# multi NAME REGEX OPT V VALUES...: OPT with VALUES, X replaced by V
multi() {
	local name=$1 re=$2 opt=$3 v=$4; shift 4
	local n=$# a
	for a in "$@"; do
		if [ "$a" = X ]; then set -- "$@" "$v"; else set -- "$@" "$a"; fi
	done
	shift $n
	expect_error "$name" 2 "$re" -- "$opt" "$@" "$DEM" "$O"
}
for spec in "-srcwin|0 0 X 10" "-srcwin|X 0 10 10" "-projwin|X 0 1 2" "-projwin|0 0 1 X" \
            "-outsize|X 10" "-outsize|10 X" "-tr|X 10" "-tr|10 X"; do
	opt=${spec%%|*}; vals=${spec#*|}
	for v in north nan inf ""; do
		case $v in
		north|"") re="^exshade: $opt: '$v' is not a number" ;;
		nan|inf) re="^exshade: $opt: '$v' is not a finite number" ;;
		esac
		# shellcheck disable=SC2086
		multi "$opt with '$v' ($vals)" "$re" "$opt" "$v" $vals
	done
done
for v in "" 1 "a,2" "1,b" "1,nan" "inf,2"; do
	expect_error "--focus '$v'" 2 "^exshade: --focus: " -- --focus "$v" "$DEM" "$O"
done
no_leftovers "$O" && ok "no output after usage errors" || bad "output left behind"
[ "$(inputs_sum)" = "$inputs_before" ] && [ "$(md5sum < "$DEM")" = "$dem_before" ] && ok "every input of a failed run unchanged ($(inputs_sum | wc -l) files)" \
	|| bad "an input changed: $(inputs_sum)"
finish
