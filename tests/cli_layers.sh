#!/bin/sh
# Layers (method.md 11) and aerial perspective (12) through the CLI:
# every blend mode, layers of shadings and of analytic methods, --preset
# vat, --aerial, against tests/ref_relief (the same sections restated in
# double precision) on every pixel; --preset vat against RVT_py's own VAT
# when RVT_PY names a checkout of it; a multiscale bottom under layers;
# --layers' channels; tints over the layered tone; windows, tilings and
# threads bit for bit.
. "$SRCDIR/tests/lib.sh"

"$SAMPLES/make-sample" fractal "$WORK/f.tif" 120 || { bad "make-sample"; finish; }
F=$WORK/f.tif
VAT_REF="-zt -az 315 -alt 35 -layer slope:luminosity:0.5:0:50 -layer openness:overlay:1:68:93 -layer svf:multiply:0.25:0.7:1"

# stack_as_ref NAME DEM "EXSHADE OPTIONS" "REF OPTIONS" REF_METHOD
stack_as_ref() {
	# shellcheck disable=SC2086
	"$EXSHADE" -q -ot Float32 $3 "$2" "$WORK/x.tif" &&
	"$TOOLS/ref_relief" $4 $5 "$2" "$WORK/r.tif" &&
	check "$1: $3 = reference tone within 1e-5" \
		"$TOOLS/rastercmp" -g -m -e 1e-5 "$WORK/r.tif" "$WORK/x.tif"
}

for mode in normal multiply screen overlay soft luminosity; do
	stack_as_ref "fractal" "$F" "-m svf --layer openness:$mode:0.6" "-layer openness:$mode:0.6" svf
	stack_as_ref "fractal" "$F" "-m lambert --layer slope:$mode:1:10:40" "-layer slope:$mode:1:10:40" lambert
done
stack_as_ref "fractal" "$F" "-m slope --layer lambert:multiply:0.5 --layer openness-negative:screen:0.3 --layer svf:soft:0.8:0.8:1" \
	"-layer lambert:multiply:0.5 -layer openness-negative:screen:0.3 -layer svf:soft:0.8:0.8:1" slope
stack_as_ref "fractal" "$F" "--preset vat" "$VAT_REF" lambert
stack_as_ref "fractal" "$F" "--preset vat --radius 6 --directions 12 -z 3" "$VAT_REF -r 6 -d 12 -z 3" lambert
stack_as_ref "fractal" "$F" "-m svf --aerial 0.5" "-aerial 0.5" svf
stack_as_ref "fractal" "$F" "-m lambert -alt 30 --layer svf:multiply:0.5 --aerial 0.8" "-alt 30 -layer svf:multiply:0.5 -aerial 0.8" lambert
stack_as_ref "fractal" "$F" "--preset vat --aerial 1" "$VAT_REF -aerial 1" lambert

# --preset vat's Byte output: RVT's encoding, trunc(255.9999 c), at
# least 1 (0 is nodata).
"$EXSHADE" -q --preset vat "$F" "$WORK/v.tif"
"$TOOLS/ref_relief" -byte rvt $VAT_REF lambert "$F" "$WORK/rv.tif"
check "--preset vat Byte = reference in RVT's encoding within 1 level" \
	"$TOOLS/rastercmp" -g -m -e 1 "$WORK/rv.tif" "$WORK/v.tif"

if [ -d "$SHARED_DATA" ]; then
	D=$SHARED_DATA
	cp "$D/olinda_dem_utm25s.tif" "$D/terra_elev_luxembourg.tif" "$WORK/"
	stack_as_ref "olinda" "$WORK/olinda_dem_utm25s.tif" "--preset vat" "$VAT_REF" lambert
	stack_as_ref "luxembourg (nodata)" "$WORK/terra_elev_luxembourg.tif" \
		"--preset vat -s 111120" "$VAT_REF -s 111120" lambert
	stack_as_ref "luxembourg (nodata, degrees)" "$WORK/terra_elev_luxembourg.tif" \
		"-m svf --layer slope:multiply:0.7 --aerial 0.6" "-layer slope:multiply:0.7 -aerial 0.6" svf
fi

# RVT_py's own VAT (general terrain), on float DEMs: within 1 Byte level
# on every pixel more than R = 10 pixels from the edge.
if [ -n "${RVT_PY:-}" ] && [ -n "$PYTHON" ]; then
	"$SAMPLES/make-sample" fractal "$WORK/f300.tif" 300
	set -- "$WORK/f300.tif"
	[ -d "$SHARED_DATA" ] && set -- "$@" "$WORK/olinda_dem_utm25s.tif"
	for dem in "$@"; do
		rm -rf "$WORK/rvt"
		if RVT_PY=$RVT_PY "$PYTHON" "$SRCDIR/tests/rvt_reference.py" "$dem" "$WORK/rvt" > "$WORK/rvt.log" 2>&1; then
			"$EXSHADE" -q --preset vat "$dem" "$WORK/vat.tif"
			w=$(gdalinfo "$dem" | sed -n 's/^Size is \([0-9]*\), \([0-9]*\)/\1/p')
			h=$(gdalinfo "$dem" | sed -n 's/^Size is \([0-9]*\), \([0-9]*\)/\2/p')
			gdal_translate -q -srcwin 11 11 $((w - 22)) $((h - 22)) "$WORK/vat.tif" "$WORK/a.tif"
			gdal_translate -q -srcwin 11 11 $((w - 22)) $((h - 22)) "$WORK/rvt/vat-8bit.tif" "$WORK/b.tif"
			check "--preset vat = RVT_py's VAT within 1 level, > 10 px from the edge: $(basename "$dem")" \
				"$TOOLS/rastercmp" -e 1 "$WORK/b.tif" "$WORK/a.tif"
		else
			bad "rvt_reference.py on $(basename "$dem")"; sed 's/^/    /' "$WORK/rvt.log"
		fi
	done
else
	echo "note: RVT_PY unset (a checkout of RVT_py) or no python3 with numpy and GDAL: the comparison with RVT_py's VAT skipped"
fi

# A multiscale bottom: exaggerated shading under an svf multiply layer at
# full opacity is the product of the two tones rendered alone.
if [ -n "$PYTHON" ]; then
	"$EXSHADE" -q -ot Float32 -m exaggerated "$F" "$WORK/ex.tif"
	"$EXSHADE" -q -ot Float32 -m svf --layers "$F" "$WORK/svf.tif"
	"$EXSHADE" -q -ot Float32 -m exaggerated --layer svf:multiply:1 "$F" "$WORK/exs.tif"
	check "exaggerated + svf multiply 1 = the tones' product" "$PYTHON" - "$WORK/ex.tif" "$WORK/svf.tif" "$WORK/exs.tif" <<'EOF'
import sys
import numpy as np
from osgeo import gdal
ex = gdal.Open(sys.argv[1]).ReadAsArray()
ds = gdal.Open(sys.argv[2])
svf = ds.GetRasterBand(2).ReadAsArray()
got = gdal.Open(sys.argv[3]).ReadAsArray()
d = np.abs(got - (ex * svf).astype(np.float32)).max()
print("max difference", d)
sys.exit(0 if d <= 1e-6 else 1)
EOF
	# aerial perspective over exaggerated shading: c_flat is what the
	# method gives level ground (a flat DEM rendered alike)
	"$PYTHON" -c "
from osgeo import gdal
s = gdal.Open('$F')
d = gdal.GetDriverByName('GTiff').CreateCopy('$WORK/flat.tif', s)
d.GetRasterBand(1).Fill(123.0)
d = None
" &&
	"$EXSHADE" -q -ot Float32 -m exaggerated -n 5 -alt 30 "$WORK/flat.tif" "$WORK/cf.tif" &&
	"$EXSHADE" -q -ot Float32 -m exaggerated -n 5 -alt 30 "$F" "$WORK/e0.tif" &&
	"$EXSHADE" -q -ot Float32 -m exaggerated -n 5 -alt 30 --aerial 0.7 "$F" "$WORK/e1.tif" &&
	check "aerial over exaggerated shading: c_flat + (c - c_flat) (0.3 + 0.7 u)" "$PYTHON" - "$WORK/cf.tif" "$WORK/e0.tif" "$WORK/e1.tif" "$F" <<'EOF'
import sys
import numpy as np
from osgeo import gdal
cf = float(gdal.Open(sys.argv[1]).ReadAsArray()[5, 5])
c = gdal.Open(sys.argv[2]).ReadAsArray().astype(float)
got = gdal.Open(sys.argv[3]).ReadAsArray().astype(float)
z = gdal.Open(sys.argv[4]).ReadAsArray().astype(float)
u = (z - z.min()) / (z.max() - z.min())
want = cf + (c - cf) * (0.3 + 0.7 * u)
d = np.abs(got - want).max()
print("c_flat", cf, "max difference", d)
sys.exit(0 if d <= 1e-6 else 1)
EOF
else
	echo "note: no python3 with numpy and GDAL: the multiscale product case skipped"
fi

# --layers: the composite, then each level's tone (bottom first), named.
"$EXSHADE" -q -ot Float32 -m lambert --layer svf:multiply:0.5 --layer slope:screen:0.2 --layers "$F" "$WORK/l.tif"
n=$(gdalinfo "$WORK/l.tif" | grep -c '^Band ')
[ "$n" = 4 ] && ok "--layers: 4 bands (composite, lambert, svf, slope)" || bad "--layers: $n bands"
gdalinfo "$WORK/l.tif" | grep -q 'Description = layer02_slope' && ok "--layers: band names" || bad "--layers: band names"
"$EXSHADE" -q -ot Float32 -m lambert "$F" "$WORK/lam.tif"
gdal_translate -q -b 2 "$WORK/l.tif" "$WORK/l2.tif"
check "--layers band 2 = -m lambert" "$TOOLS/rastercmp" -e 0 "$WORK/lam.tif" "$WORK/l2.tif"
"$EXSHADE" -q -ot Float32 -m svf --layers "$F" "$WORK/s.tif"
gdal_translate -q -b 2 "$WORK/s.tif" "$WORK/s2.tif"
gdal_translate -q -b 3 "$WORK/l.tif" "$WORK/l3.tif"
check "--layers band 3 = the svf tone" "$TOOLS/rastercmp" -e 0 "$WORK/s2.tif" "$WORK/l3.tif"
"$EXSHADE" -q -ot Float32 -m exaggerated --layer svf:multiply:0.5 --layers "$F" "$WORK/el.tif"
gdalinfo "$WORK/el.tif" | grep -q 'Description = layer01_svf' && gdalinfo "$WORK/el.tif" | grep -q 'Description = base' &&
	ok "--layers with exaggerated: eq. 5's terms and the tones" || bad "--layers with exaggerated"

# Tints combine with layers: the tint is applied to the layered tone.
cat > "$WORK/tint.txt" <<'EOF'
0 40 90 200
300 200 220 120
600 255 255 255
EOF
"$EXSHADE" -q -m lambert --layer svf:multiply:0.6 --tint "$WORK/tint.txt" "$F" "$WORK/t.tif"
"$EXSHADE" -q -ot Float32 -m lambert --layer svf:multiply:0.6 "$F" "$WORK/c.tif"
gdaldem color-relief -q "$F" "$WORK/tint.txt" "$WORK/tc.tif"
if [ -n "$PYTHON" ]; then
	check "--tint over layers: round(255 tint c) within 1" "$PYTHON" - "$WORK/t.tif" "$WORK/c.tif" "$WORK/tc.tif" <<'EOF'
import sys
import numpy as np
from osgeo import gdal
got = gdal.Open(sys.argv[1]).ReadAsArray().astype(float)
c = gdal.Open(sys.argv[2]).ReadAsArray().astype(float)
t = gdal.Open(sys.argv[3]).ReadAsArray().astype(float) / 255
d = np.abs(got - np.floor(255 * t * c + 0.5)).max()
print("max difference", d)
sys.exit(0 if d <= 1 else 1)
EOF
fi

# Windows, tilings and threads.
"$SAMPLES/make-sample" fractal "$WORK/big.tif" 900
for opts in "--preset vat" "-m exaggerated --layer svf:multiply:0.5 --layer openness:overlay:0.3 --aerial 0.6" "-m svf --layer slope:multiply:0.5 -ot Float32"; do
	# shellcheck disable=SC2086
	"$EXSHADE" -q $opts --mem-limit 4G -j 1 "$WORK/big.tif" "$WORK/one.tif"
	# shellcheck disable=SC2086
	"$EXSHADE" -q $opts --mem-limit 16M -j 2 "$WORK/big.tif" "$WORK/many.tif"
	check "$opts: 16M tiles -j 2 = one tile -j 1" "$TOOLS/rastercmp" -e 0 "$WORK/one.tif" "$WORK/many.tif"
	# shellcheck disable=SC2086
	"$EXSHADE" -q $opts -srcwin 0 333 517 290 "$WORK/big.tif" "$WORK/win.tif"
	gdal_translate -q -srcwin 0 333 517 290 "$WORK/one.tif" "$WORK/cut.tif"
	check "$opts: -srcwin = the whole render's pixels" "$TOOLS/rastercmp" -g -e 0 "$WORK/cut.tif" "$WORK/win.tif"
done

expect_error "--layer: unknown method" 2 'unknown method' -- --layer nope:multiply:1 "$F" "$WORK/e.tif"
expect_error "--layer: multiscale" 2 'multiscale' -- -m svf --layer exaggerated:multiply:1 "$F" "$WORK/e.tif"
expect_error "--layer: mode" 2 'blend mode' -- --layer svf:darken:1 "$F" "$WORK/e.tif"
expect_error "--layer: opacity" 2 'opacity' -- --layer svf:multiply:1.5 "$F" "$WORK/e.tif"
expect_error "--layer: form" 2 'METHOD:MODE:OPACITY' -- --layer svf:multiply "$F" "$WORK/e.tif"
expect_error "--preset: name" 2 'preset' -- --preset rrim "$F" "$WORK/e.tif"
expect_error "--aerial: range" 2 'aerial' -- --aerial 2 "$F" "$WORK/e.tif"
expect_error "--tune has no layers" 2 'tune: --preset' -- --tune --preset vat "$F" "$WORK/e.html"
expect_error "--colormap2d and --layer" 2 'colormap2d' -- --colormap2d duotone --layer svf:multiply:1 "$F" "$WORK/e.tif"
finish
