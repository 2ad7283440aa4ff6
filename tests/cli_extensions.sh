#!/bin/sh
# The paper's extensions (attention) and computing only what the picture
# needs: values checked against the definitions in the man page, from the
# layers of eq. 5 (--layers) rendered with and without the effect.
. "$SRCDIR/tests/lib.sh"

need_python
DEM=$SAMPLES/radial-hill.tif     # UTM, 256 x 256 pixels of 10 m, b = 9

# --- attention: the focus at the centre of pixel (100, 80), R = 300 m
FX=501005 FY=5001755
"$EXSHADE" -q -ot Float32 --layers "$DEM" "$WORK/plain.tif"
"$EXSHADE" -q -ot Float32 --layers --focus $FX,$FY --focus-radius 300 \
	"$DEM" "$WORK/att.tif"
cat > "$WORK/att.py" << 'EOF'
import sys, math
import numpy as np
from osgeo import gdal
plain, att = (gdal.Open(f).ReadAsArray().astype(np.float64) for f in sys.argv[1:3])
b = plain.shape[0] - 2                      # Y, base, detail00 .. detail(b-1)
fx, fy, R = 100.5, 80.5, 300.0
s0 = 1 / math.sqrt(2)
sig = [s0] + [2 ** ((i - 1) / 2) for i in range(1, b + 1)]
k = [float(v) for v in gdal.Open(sys.argv[1]).GetMetadataItem("weights").split()]
fails = []
def check(name, ok):
    print(("ok - " if ok else "FAIL - ") + name)
    if not ok: fails.append(name)
# 1. at the focus every layer is the unmodulated one
y, x = 80, 100
check("attention: at the focus every weight is the unmodulated one "
      "(layers equal within 1e-6)",
      np.allclose(att[:, y, x], plain[:, y, x], rtol=0, atol=1e-6))
# 2. weights, everywhere, from the formula
yy, xx = np.mgrid[0:256, 0:256]
d = np.hypot((xx + 0.5 - fx) * 10, (yy + 0.5 - fy) * 10)
f = []
for i in range(b):
    Ri = R * math.sqrt(sig[i] / sig[0])
    t = d / Ri
    f.append(np.where(t < 1, (1 - t * t) ** 2, 0.0) if i < b - 1 else np.ones_like(d))
K = sum(k)
s = K / (k[b] + sum(k[i] * f[i] for i in range(b)))
ok = True
for i in range(b):
    want = plain[2 + i] * f[i] * s
    ok &= np.allclose(att[2 + i], want, rtol=0, atol=2e-5)
check("attention: detail layer i = k_i c_i f_i(d) K / sum k_j f_j on every "
      "pixel (f_i, R_i as in the man page)", bool(ok))
check("attention: the base coat is scaled alike",
      np.allclose(att[1], plain[1] * s, rtol=0, atol=2e-6))
far = d > R * math.sqrt(sig[b - 2] / sig[0])
sf = K / (k[b] + k[b - 1])
check("attention: far away (%d pixels) only the base coat and the coarsest "
      "band are left, with the whole contrast" % far.sum(),
      far.sum() > 1000 and np.all(att[2:b + 1][:, far] == 0) and
      np.allclose(att[b + 1][far], plain[b + 1][far] * sf, atol=2e-5) and
      np.allclose(att[1][far], plain[1][far] * sf, atol=2e-5))
c = np.clip(0.5 + 0.5 * att[1:].sum(axis=0), 0, 1)
check("attention: c = clamp(1/2 + 1/2 (sum of layers))",
      np.allclose(att[0], c, atol=2e-6))
diff = np.abs(att[0] - plain[0])
check("attention: away from the focus the picture changes (max %.3f)" % diff.max(),
      diff.max() > 0.05)
sys.exit(1 if fails else 0)
EOF
if "$PYTHON" "$WORK/att.py" "$WORK/plain.tif" "$WORK/att.tif" > "$WORK/att.out"; then
	cat "$WORK/att.out"; ok "attention: all values as defined"
else
	cat "$WORK/att.out"; bad "attention: values"
fi

# a window of an attention render is the whole render's pixels there
"$EXSHADE" -q -ot Float32 --focus $FX,$FY --focus-radius 300 "$DEM" "$WORK/a-all.tif"
"$EXSHADE" -q -ot Float32 --focus $FX,$FY --focus-radius 300 -srcwin 37 101 150 90 \
	"$DEM" "$WORK/a-win.tif"
gdal_translate -q -srcwin 37 101 150 90 "$WORK/a-all.tif" "$WORK/a-crop.tif"
check "attention: a -srcwin window equals the whole render there" \
	"$TOOLS/rastercmp" -e 0 "$WORK/a-crop.tif" "$WORK/a-win.tif"
# geographic grids: great-circle distances; the render is finite
gdal_translate -q -a_srs EPSG:4326 -a_ullr 7 46.1 7.1 46 "$DEM" "$WORK/geo.tif"
"$EXSHADE" -q -ot Float32 --focus 7.05,46.05 --focus-radius 500 "$WORK/geo.tif" "$WORK/g.tif" &&
	"$EXSHADE" --explain --focus 7.05,46.05 --focus-radius 500 "$WORK/geo.tif" |
	grep -q 'great-circle distances' &&
	ok "attention on a geographic grid: great-circle distances" ||
	bad "attention on a geographic grid"

# --- principal-direction adjustment: zero where k1^2 = k2^2, finite on
# real relief, more contrast across a V-shaped valley
cat > "$WORK/surf.py" << 'EOF'
import sys
import numpy as np
from osgeo import gdal, osr
kind, out = sys.argv[1:3]
n = 120
y, x = np.mgrid[0:n, 0:n].astype(np.float64)
x -= 59.5; y -= 59.5
z = {"plane": 0.3 * x * 10 + 0.2 * y * 10,
     "bowl": 0.02 * (x * x + y * y),
     "saddle": 0.02 * (x * x - y * y),
     "valley": 20.0 * np.abs(x) + 0.5 * y}[kind]
ds = gdal.GetDriverByName("GTiff").Create(out, n, n, 1, gdal.GDT_Float32)
ds.SetGeoTransform([500000, 10, 0, 5000000, 0, -10])
srs = osr.SpatialReference(); srs.ImportFromEPSG(32633)
ds.SetProjection(srs.ExportToWkt())
ds.GetRasterBand(1).WriteArray(z.astype(np.float32))
EOF
cat > "$WORK/cmp.py" << 'EOF'
import sys
import numpy as np
from osgeo import gdal
a, b = (gdal.Open(f).ReadAsArray().astype(np.float64) for f in sys.argv[1:3])
m = 30                                 # away from the reflected borders
d = np.abs(a - b)[m:-m, m:-m]
print("max difference inside %.3g" % d.max())
sys.exit(0 if d.max() <= float(sys.argv[3]) else 1)
EOF
for kind in plane bowl saddle; do
	"$PYTHON" "$WORK/surf.py" $kind "$WORK/$kind.tif"
	# the adjustment itself is exactly 0: a strength 1e303 times larger
	# gives the same floats; and the per-cell-light path is the plain one
	# to within float rounding
	"$EXSHADE" -q -ot Float32 -n 5 "$WORK/$kind.tif" "$WORK/p.tif"
	"$EXSHADE" -q -ot Float32 -n 5 --principal 1e-300 "$WORK/$kind.tif" "$WORK/p0.tif"
	"$EXSHADE" -q -ot Float32 -n 5 --principal 1000 "$WORK/$kind.tif" "$WORK/p1.tif"
	if "$PYTHON" "$WORK/cmp.py" "$WORK/p0.tif" "$WORK/p1.tif" 0 > "$WORK/cmp.out" &&
	   "$PYTHON" "$WORK/cmp.py" "$WORK/p.tif" "$WORK/p1.tif" 2e-6 >> "$WORK/cmp.out"; then
		ok "--principal 1000 on a $kind (k1^2 = k2^2): no change ($(tr '\n' ' ' < "$WORK/cmp.out"))"
	else
		bad "--principal on a $kind changes the picture ($(tr '\n' ' ' < "$WORK/cmp.out"))"
	fi
done
"$PYTHON" "$WORK/surf.py" valley "$WORK/valley.tif"
"$EXSHADE" -q -ot Float32 -n 5 "$WORK/valley.tif" "$WORK/v0.tif"
"$EXSHADE" -q -ot Float32 -n 5 --principal 200 "$WORK/valley.tif" "$WORK/v1.tif"
"$PYTHON" -c "
import sys, numpy as np
from osgeo import gdal
a, b = (gdal.Open(f).ReadAsArray().astype(np.float64)[30:-30, 50:70] for f in sys.argv[1:3])
ca, cb = a.max(axis=1) - a.min(axis=1), b.max(axis=1) - b.min(axis=1)
print('contrast across the valley %.4f without, %.4f with' % (ca.mean(), cb.mean()))
sys.exit(0 if cb.mean() > ca.mean() + 0.01 else 1)" "$WORK/v0.tif" "$WORK/v1.tif" > "$WORK/v.out" &&
	ok "--principal 200 on a V-shaped valley: $(cat "$WORK/v.out")" ||
	bad "--principal on a V-shaped valley: $(cat "$WORK/v.out")"
if [ -d "$SHARED_DATA" ]; then
	for f in "$SHARED_DATA"/*.tif "$SHARED_DATA"/*.hgt; do
		"$EXSHADE" -q -s 111120 "$f" "$WORK/r0.tif" 2> /dev/null
		"$EXSHADE" -q -s 111120 --principal 500 "$f" "$WORK/r1.tif" 2> /dev/null
		check "--principal 500 on $(basename "$f"): finite, the nodata mask kept" \
			"$TOOLS/rastercmp" -m "$WORK/r0.tif" "$WORK/r1.tif"
	done
fi
"$EXSHADE" --explain --principal 5 "$DEM" | grep -q 'principal directions' &&
	ok "--explain lists the curvature pass with --principal" ||
	bad "--explain: no curvature pass"
"$EXSHADE" --explain "$DEM" | grep -q 'principal' &&
	bad "curvature listed without --principal" || ok "no curvature pass without --principal"

# --- only what the picture needs: scales without weight are skipped
"$EXSHADE" --explain --contrast 0 -n 5 "$DEM" > "$WORK/explain"
n=$(grep -c 'skipped: the terms that use it have no weight' "$WORK/explain")
[ "$n" = 5 ] && grep -q 'smoothing: 0 scales' "$WORK/explain" &&
	ok "--contrast 0: --explain lists all 5 scales as skipped" ||
	bad "--contrast 0: $n scales skipped"
"$EXSHADE" -q -ot Float32 --contrast 0 -n 5 "$DEM" "$WORK/k0.tif"
"$PYTHON" -c "
import sys, numpy as np
from osgeo import gdal
a = gdal.Open(sys.argv[1]).ReadAsArray()
sys.exit(0 if np.all(a == 0.5) else 1)" "$WORK/k0.tif" &&
	ok "--contrast 0: every cell is 1/2 exactly" || bad "--contrast 0: not 1/2"
"$EXSHADE" --explain "$DEM" | grep -q 'skipped' &&
	bad "default weights: a scale is skipped" || ok "default weights: no scale skipped"
"$EXSHADE" --explain "$DEM" | grep -q 'attention' &&
	bad "attention listed without --focus" || ok "no attention pass without --focus"

# --- output resolution: -outsize and -tr average the full render down
cat > "$WORK/down.py" << 'EOF'
import sys
import numpy as np
from osgeo import gdal
full = gdal.Open(sys.argv[1]).ReadAsArray().astype(np.float64)
ds = gdal.Open(sys.argv[2]); got = ds.ReadAsArray().astype(np.float64)
H, W = full.shape; h, w = got.shape
def weights(n, m):            # m output cells over n input cells, by area
    s = n / m; A = np.zeros((m, n))
    for x in range(n):
        for j in range(m):
            A[j, x] = max(0.0, min(x + 1, (j + 1) * s) - max(x, j * s))
    return A
Wy, Wx = weights(H, h), weights(W, w)
ok = np.isfinite(full)
num = Wy @ np.where(ok, full, 0) @ Wx.T
den = Wy @ ok.astype(np.float64) @ Wx.T
want = np.where(den > 0, num / np.where(den > 0, den, 1), np.nan)
same_nan = np.array_equal(np.isnan(want), np.isnan(got))
err = np.nanmax(np.abs(want - got))
print("%d x %d from %d x %d, max difference %.2g, nodata %s" %
      (w, h, W, H, err, "the same" if same_nan else "DIFFERS"))
sys.exit(0 if same_nan and err <= 2e-6 else 1)
EOF
"$EXSHADE" -q -ot Float32 "$DEM" "$WORK/full.tif"
gdal_translate -q -a_nodata 0 "$DEM" "$WORK/holes.tif"
"$EXSHADE" -q -ot Float32 "$WORK/holes.tif" "$WORK/hfull.tif"
for args in "64 64" "100 0" "37 211"; do
	"$EXSHADE" -q -ot Float32 -outsize $args "$DEM" "$WORK/down.tif" &&
	"$PYTHON" "$WORK/down.py" "$WORK/full.tif" "$WORK/down.tif" > "$WORK/d.out" &&
		ok "-outsize $args: the full render averaged down by area ($(cat "$WORK/d.out"))" ||
		bad "-outsize $args: $(cat "$WORK/d.out" 2> /dev/null)"
done
"$EXSHADE" -q -ot Float32 -outsize 50 60 "$WORK/holes.tif" "$WORK/down.tif" &&
"$PYTHON" "$WORK/down.py" "$WORK/hfull.tif" "$WORK/down.tif" > "$WORK/d.out" &&
	ok "-outsize 50 60 with nodata: valid pixels only, nodata where none ($(cat "$WORK/d.out"))" ||
	bad "-outsize with nodata: $(cat "$WORK/d.out" 2> /dev/null)"
"$EXSHADE" -q -ot Float32 -tr 40 40 "$DEM" "$WORK/tr.tif"
"$EXSHADE" -q -ot Float32 -outsize 64 64 "$DEM" "$WORK/os.tif"
check "-tr 40 40 on 10 m pixels = -outsize 64 64" "$TOOLS/rastercmp" -e 0 "$WORK/os.tif" "$WORK/tr.tif"
gdalinfo "$WORK/tr.tif" | grep -q 'Pixel Size = (40.000000000000000,-40.000000000000000)' &&
	gdalinfo "$WORK/tr.tif" | grep -q 'Origin = (500000.000000000000000,5002560.000000000000000)' &&
	ok "-tr: the geotransform is the window's at the new pixel size" || bad "-tr: geotransform"
"$EXSHADE" -q -outsize 64 64 --colormap gooch -alpha -srcwin 0 0 128 128 "$WORK/holes.tif" "$WORK/c.tif" &&
	gdalinfo "$WORK/c.tif" | grep -q 'Size is 64, 64' && gdalinfo "$WORK/c.tif" | grep -q 'Pixel Size = (20.0' &&
	ok "-outsize with a colour map, alpha and -srcwin" || bad "-outsize with colour and -srcwin"
expect_error "-outsize larger than the window" 1 "larger than the 256 x 256 window" -- -outsize 300 300 "$DEM" "$WORK/e.tif"
expect_error "-outsize 0 0" 2 "-outsize: 0 0 is no size" -- -outsize 0 0 "$DEM" "$WORK/e.tif"
expect_error "-tr 0" 2 "-tr: the resolution must be greater than 0" -- -tr 0 5 "$DEM" "$WORK/e.tif"
expect_error "-outsize and -tr" 2 "choose one" -- -outsize 5 5 -tr 40 40 "$DEM" "$WORK/e.tif"
expect_error "-outsize 2.5" 2 "-outsize: 2.5 is not a whole number" -- -outsize 2.5 4 "$DEM" "$WORK/e.tif"

# --- errors
expect_error "--focus not X,Y" 2 "--focus: '12' is not X,Y" -- --focus 12 "$DEM" "$WORK/e.tif"
expect_error "--focus text" 2 "--focus: 'a' is not a number" -- --focus a,3 "$DEM" "$WORK/e.tif"
expect_error "--focus-radius 0" 2 "must be greater than 0" -- --focus 1,2 --focus-radius 0 "$DEM" "$WORK/e.tif"
expect_error "--focus-radius alone" 2 "needs --focus" -- --focus-radius 10 "$DEM" "$WORK/e.tif"
expect_error "--principal -1" 2 "--principal: -1 is out of range" -- --principal -1 "$DEM" "$WORK/e.tif"
expect_error "--principal with toon" 2 "needs a multiscale method" -- -m toon --principal 1 "$DEM" "$WORK/e.tif"
expect_error "--focus with lambert" 2 "attention needs a multiscale method" -- -m lambert --focus 1,2 "$DEM" "$WORK/e.tif"
no_leftovers "$WORK/e.tif" && ok "no output after the errors" || bad "output left"
finish
