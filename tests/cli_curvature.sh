#!/bin/sh
# -m curvature (mean-curvature shading): against the mean curvature of
# analytic surfaces, and against an independent numpy implementation of
# the man page's formula (the same window, edge and nodata rules as
# Horn's slopes) on real and holed DEMs.
. "$SRCDIR/tests/lib.sh"

need_python

# --- analytic surfaces, 121 x 121 cells of 10 m, UTM
cat > "$WORK/surf.py" << 'EOF'
import sys
import numpy as np
from osgeo import gdal, osr
kind, out = sys.argv[1:3]
n, h, R = 121, 10.0, 2000.0
y, x = np.mgrid[0:n, 0:n].astype(np.float64)
x, y = (x - 60) * h, (60 - y) * h          # metres, y to the north
z = {"plane": 0.3 * x - 0.2 * y + 100,
     "sphere": np.sqrt(R * R - x * x - y * y),
     "bowl": (x * x + y * y) / (2 * R),
     "saddle": x * y / R}[kind]
ds = gdal.GetDriverByName("GTiff").Create(out, n, n, 1, gdal.GDT_Float64)
ds.SetGeoTransform([500000, h, 0, 5000000, 0, -h])
srs = osr.SpatialReference(); srs.ImportFromEPSG(32633)
ds.SetProjection(srs.ExportToWkt())
ds.GetRasterBand(1).WriteArray(z)
EOF
# The analytic mean curvature of each surface (y north), times a h, as c.
cat > "$WORK/analytic.py" << 'EOF'
import sys
import numpy as np
from osgeo import gdal
kind, path, a, tol = sys.argv[1], sys.argv[2], float(sys.argv[3]), float(sys.argv[4])
n, h, R = 121, 10.0, 2000.0
y, x = np.mgrid[0:n, 0:n].astype(np.float64)
x, y = (x - 60) * h, (60 - y) * h
if kind == "plane":
    H = 0 * x
elif kind == "sphere":
    H = -1 / R + 0 * x                       # convex everywhere
else:
    if kind == "bowl":
        fx, fy, fxx, fyy, fxy = x / R, y / R, 1 / R, 1 / R, 0.0
    else:                                  # saddle
        fx, fy, fxx, fyy, fxy = y / R, x / R, 0.0, 0.0, 1 / R
    g = 1 + fx ** 2 + fy ** 2
    H = ((1 + fy ** 2) * fxx - 2 * fx * fy * fxy + (1 + fx ** 2) * fyy) / (2 * g ** 1.5)
want = 0.5 - 0.5 * np.clip(a * H * h, -1, 1)
got = gdal.Open(path).ReadAsArray().astype(np.float64)
d = np.abs(got - want)[1:-1, 1:-1]          # the edge cells extrapolate
print("max |c - analytic| %.3g" % d.max(), end="")
sys.exit(0 if d.max() <= tol else 1)
EOF
# a = 50: the sphere's a H h = -0.25 gives c = 0.625; the bowl's centre
# 0.25 gives c = 0.375.  Horn's slopes and the second differences are
# exact on quadratics (plane, bowl, saddle), up to the heights' rounding
# to float (1e-5 m at 180 m, 1e-4 in c through a h / h^2 = 5 per metre);
# on the sphere the second differences are off by O(h^2 / R^2) more,
# most on its steep rim.
for kind in plane bowl saddle sphere; do
	"$PYTHON" "$WORK/surf.py" $kind "$WORK/$kind.tif"
	case $kind in sphere) tol=1e-3 ;; *) tol=1e-4 ;; esac
	if "$EXSHADE" -q -m curvature -a 50 -ot Float32 "$WORK/$kind.tif" "$WORK/c.tif" &&
	   msg=$("$PYTHON" "$WORK/analytic.py" $kind "$WORK/c.tif" 50 $tol); then
		ok "curvature on a $kind equals the analytic mean curvature ($msg)"
	else
		bad "curvature on a $kind: $msg"
	fi
done
# convex is light, concave dark, whatever the light: the sphere's value
# does not change with the azimuth
"$EXSHADE" -q -m curvature -a 50 -ot Float32 -az 135 -alt 10 "$WORK/sphere.tif" "$WORK/c2.tif"
"$EXSHADE" -q -m curvature -a 50 -ot Float32 "$WORK/sphere.tif" "$WORK/c.tif"
check "curvature does not depend on the light" "$TOOLS/rastercmp" -e 0 "$WORK/c.tif" "$WORK/c2.tif"

# --- an independent implementation on DEMs, edges and holes included
cat > "$WORK/ref.py" << 'EOF'
import sys
import numpy as np
from osgeo import gdal
dem, out, a, s = sys.argv[1], sys.argv[2], float(sys.argv[3]), float(sys.argv[4])
ds = gdal.Open(dem)
b = ds.GetRasterBand(1)
z = b.ReadAsArray().astype(np.float64)
nd = b.GetNoDataValue()
if nd is not None:
    z[z == nd] = np.nan
gt = ds.GetGeoTransform()
dx, dy = abs(gt[1]) * s, abs(gt[5]) * s
H, W = z.shape
# gdaldem's edges: columns, then rows, extrapolated linearly (2a - b)
p = np.empty((H + 2, W + 2))
p[1:-1, 1:-1] = z
p[1:-1, 0] = 2 * z[:, 0] - z[:, 1]
p[1:-1, -1] = 2 * z[:, -1] - z[:, -2]
p[0] = 2 * p[1] - p[2]
p[-1] = 2 * p[-2] - p[-3]
want = np.full((H, W), np.nan)
for r in range(H):
    for c in range(W):
        e = z[r, c]
        if np.isnan(e):
            continue
        w = p[r:r + 3, c:c + 3].copy()
        if r == 0 or r == H - 1:           # the corner rule
            if c == 0: w[:, 0] = w[:, 1]
            if c == W - 1: w[:, 2] = w[:, 1]
        w[np.isnan(w)] = e
        (A, B, C), (D, E, F), (G, Hh, I) = w
        zx = ((C + 2 * F + I) - (A + 2 * D + G)) / (8 * dx)
        zy = ((A + 2 * B + C) - (G + 2 * Hh + I)) / (8 * dy)
        zxx = (D - 2 * E + F) / dx ** 2
        zyy = (B - 2 * E + Hh) / dy ** 2
        zxy = (C + G - A - I) / (4 * dx * dy)
        g = 1 + zx * zx + zy * zy
        Hm = ((1 + zy * zy) * zxx - 2 * zx * zy * zxy + (1 + zx * zx) * zyy) / (2 * g ** 1.5)
        want[r, c] = 0.5 - 0.5 * np.clip(a * Hm * np.sqrt(dx * dy), -1, 1)
ods = gdal.Open(out)
got = ods.ReadAsArray().astype(np.float64)
gb = ods.GetRasterBand(1).GetNoDataValue()
if gb is not None and not np.isnan(gb):
    got[got == gb] = np.nan
holes = np.isnan(want)
if not np.array_equal(holes, np.isnan(got)):
    print("nodata differs in %d cells" % (holes != np.isnan(got)).sum(), end="")
    sys.exit(1)
d = np.abs(got - want)[~holes]
print("%d cells, %d holes, max |c - reference| %.3g" % (H * W, holes.sum(), d.max()), end="")
sys.exit(0 if d.max() <= 2e-6 else 1)
EOF
cat > "$WORK/holes.py" << 'EOF'
import sys
import numpy as np
from osgeo import gdal
src = gdal.Open(sys.argv[1])
z = src.GetRasterBand(1).ReadAsArray().astype(np.float32)
z = z[:60, :80].copy()
z[20:26, 30:41] = -9999                    # a hole inside
z[0, 5:9] = -9999                          # and on the edges
z[:, -1] = -9999
z[37, 0] = -9999
ds = gdal.GetDriverByName("GTiff").Create(sys.argv[2], 80, 60, 1, gdal.GDT_Float32)
ds.SetGeoTransform(src.GetGeoTransform())
ds.SetProjection(src.GetProjection())
ds.GetRasterBand(1).SetNoDataValue(-9999)
ds.GetRasterBand(1).WriteArray(z)
EOF
reference() { # NAME DEM A SCALE OPTIONS...
	local name=$1 dem=$2 a=$3 s=$4 msg; shift 4
	if "$EXSHADE" -q -m curvature -a "$a" -s "$s" -ot Float32 "$@" "$dem" "$WORK/r.tif" &&
	   msg=$("$PYTHON" "$WORK/ref.py" "$dem" "$WORK/r.tif" "$a" "$s"); then
		ok "curvature = numpy reference: $name -a $a ($msg)"
	else
		bad "curvature != numpy reference: $name -a $a ($msg)"
	fi
}
reference "radial-hill sample" "$SAMPLES/radial-hill.tif" 30 1
if [ -d "$SHARED_DATA" ]; then
	reference n43 "$SHARED_DATA/n43.tif" 30 111120
	reference "n43, gentle" "$SHARED_DATA/n43.tif" 3 111120
	reference "olinda (UTM)" "$SHARED_DATA/olinda_dem_utm25s.tif" 30 1
	"$PYTHON" "$WORK/holes.py" "$SHARED_DATA/olinda_dem_utm25s.tif" "$WORK/holed.tif"
	reference "olinda with holes on the edges and inside" "$WORK/holed.tif" 30 1
	# Byte: nodata 0 exactly where the DEM has none, 1..255 elsewhere
	"$EXSHADE" -q -m curvature "$WORK/holed.tif" "$WORK/b.tif"
	if "$PYTHON" -c "
import sys, numpy as np
from osgeo import gdal
z = gdal.Open(sys.argv[1]).ReadAsArray(); b = gdal.Open(sys.argv[2]).ReadAsArray()
sys.exit(0 if np.array_equal(z == -9999, b == 0) else 1)" "$WORK/holed.tif" "$WORK/b.tif"; then
		ok "curvature Byte: 0 exactly at the holes"
	else
		bad "curvature Byte: the holes moved"
	fi
else
	echo "# skipping the real DEMs: $SHARED_DATA is absent"
fi

# --- the default gain is 3 for curvature (30 for the others)
"$EXSHADE" -q -m curvature "$SAMPLES/radial-hill.tif" "$WORK/d.tif"
"$EXSHADE" -q -m curvature -a 3 "$SAMPLES/radial-hill.tif" "$WORK/d3.tif"
"$EXSHADE" -q -m curvature -a 30 "$SAMPLES/radial-hill.tif" "$WORK/d30.tif"
if "$TOOLS/rastercmp" -e 0 "$WORK/d3.tif" "$WORK/d.tif" > /dev/null &&
   ! "$TOOLS/rastercmp" -e 0 "$WORK/d30.tif" "$WORK/d.tif" > /dev/null 2>&1; then
	ok "curvature's default gain is 3"
else
	bad "curvature's default gain is not 3"
fi

# --explain: the gain, no light, the second differences
"$EXSHADE" --explain -m curvature "$SAMPLES/radial-hill.tif" > "$WORK/explain" 2>&1
if grep -q '^gain       a = 3 (the light is not used)$' "$WORK/explain" &&
   grep -q '^passes     slopes (Horn) and second differences once$' "$WORK/explain" &&
   ! grep -q '^light' "$WORK/explain"; then
	ok "--explain -m curvature: gain 3, no light, second differences"
else
	bad "--explain -m curvature:"; sed 's/^/    /' "$WORK/explain"
fi

# --- the options that do not apply are refused
expect_error "curvature --principal" 2 "multiscale" -- -m curvature --principal 1 "$SAMPLES/radial-hill.tif" "$WORK/e.tif"

finish
