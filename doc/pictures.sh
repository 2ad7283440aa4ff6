#!/bin/sh
# Regenerate the README's pictures: gdaldem hillshade beside exshade on the
# same DEM, and the colour outputs.  Needs a built exshade, gdal-bin and ImageMagick; uses the real
# DEMs of ../shared/data when present, the shipped sample otherwise.
set -eu
top=$(cd "$(dirname "$0")/.." && pwd)
data=${SHARED_DATA:-$top/../shared/data}
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
dem=$data/jacksboro_fault_dem.tif
[ -f "$dem" ] || dem=$top/samples/radial-hill.tif
gdaldem hillshade -q -compute_edges -s 111120 "$dem" "$tmp/gdaldem.tif"
"$top/exshade" -q "$dem" "$tmp/exshade.tif"
for f in gdaldem exshade; do
	gdal_translate -q -of PNG "$tmp/$f.tif" "$tmp/$f.png"
done
convert "$tmp/gdaldem.png" "$tmp/exshade.png" +append "$top/doc/gdaldem-vs-exshade.png"
echo "wrote doc/gdaldem-vs-exshade.png from $dem"

# Colour: two lights (north-west, north-east) through a 2D colour map, and
# a hypsometric tint blended by soft light (the commands in the README).
"$top/exshade" -q --colormap2d duotone -az 315 -az2 45 "$dem" "$tmp/duotone.tif"
"$top/exshade" -q --tint "$top/doc/tint-jacksboro.txt" --blend soft "$dem" "$tmp/tint.tif"
for f in duotone tint; do
	gdal_translate -q -of PNG "$tmp/$f.tif" "$tmp/$f.png"
done
convert "$tmp/duotone.png" "$tmp/tint.png" +append "$top/doc/colour.png"
echo "wrote doc/colour.png from $dem"

# The paper's extensions: attention around a point (left) and the
# principal-direction light adjustment (right), with the README's commands.
if [ "$dem" != "$top/samples/radial-hill.tif" ]; then
	focus=-84.30,36.62
else
	focus=501280,5001280
fi
"$top/exshade" -q --focus "$focus" --focus-radius 3000 "$dem" "$tmp/focus.tif"
"$top/exshade" -q --principal 200 "$dem" "$tmp/principal.tif"
for f in focus principal; do
	gdal_translate -q -of PNG "$tmp/$f.tif" "$tmp/$f.png"
done
convert "$tmp/focus.png" "$tmp/principal.png" +append "$top/doc/extensions.png"
echo "wrote doc/extensions.png from $dem"

# Peer methods in one tool: gdaldem's multidirectional and igor, and
# mean-curvature shading (the paper's Figure 13).
for m in multidirectional igor curvature; do
	"$top/exshade" -q -m $m "$dem" "$tmp/$m.tif"
	gdal_translate -q -of PNG "$tmp/$m.tif" "$tmp/$m.png"
done
convert "$tmp/multidirectional.png" "$tmp/igor.png" "$tmp/curvature.png" +append \
	"$top/doc/peers.png"
echo "wrote doc/peers.png from $dem"

# Texture shading (-m texture, Leland Brown's) beside exaggerated
# shading on the same DEM.
"$top/exshade" -q -m texture "$dem" "$tmp/texture.tif"
gdal_translate -q -of PNG "$tmp/texture.tif" "$tmp/texture.png"
convert "$tmp/exshade.png" "$tmp/texture.png" +append "$top/doc/texture.png"
echo "wrote doc/texture.png from $dem"

# The tuning page (--tune), as tests/cli_tune.sh's headless Chromium
# shows it.
if command -v chromium > /dev/null && [ -f "$top/Makefile" ]; then
	(cd "$top" && TUNE_SCREENSHOT="$top/doc/tune.png" make check TESTS=tests/cli_tune.sh > /dev/null) &&
		echo "wrote doc/tune.png"
fi

# Round on the ground: the DEM's heights in degrees at 70 N,
# resampled to 3x its rows' spacing there so that its ground is what it
# was (a pixel about 74 m wide and 220 m tall); rendered before (smoothing
# in pixels: EXSHADE_BEFORE, an exshade built before round smoothing) and
# after, each shown at the ground's aspect (rows stretched 2.92 x).
# Skipped without EXSHADE_BEFORE.
if [ -n "${EXSHADE_BEFORE:-}" ] && [ "$dem" != "$top/samples/radial-hill.tif" ]; then
	gdal_translate -q -r average -outsize 403 145 "$dem" "$tmp/rows.tif"
	gdal_translate -q -a_srs EPSG:4326 -a_ullr 20 70.5 20.793507 70.214495 \
		"$tmp/rows.tif" "$tmp/n70.tif"
	"$EXSHADE_BEFORE" -q "$tmp/n70.tif" "$tmp/before.tif"
	"$top/exshade" -q "$tmp/n70.tif" "$tmp/after.tif"
	for f in before after; do
		gdal_translate -q -of PNG "$tmp/$f.tif" "$tmp/$f.png"
		convert "$tmp/$f.png" -filter Lanczos -resize '403x424!' "$tmp/$f-g.png"
	done
	convert "$tmp/before-g.png" "$tmp/after-g.png" +append "$top/doc/round-on-the-ground.png"
	echo "wrote doc/round-on-the-ground.png from $dem at 70 N"
fi

# Sky-view factor and layers: the same DEM as exaggerated shading, as
# the sky-view factor, as RVT's VAT (--preset vat), and as exaggerated
# shading under an svf multiply layer with aerial perspective (the
# README's commands), in a 2 x 2 grid.
"$top/exshade" -q "$dem" "$tmp/ex.tif"
"$top/exshade" -q -m svf "$dem" "$tmp/svf.tif"
"$top/exshade" -q --preset vat "$dem" "$tmp/vat.tif"
"$top/exshade" -q --layer svf:multiply:0.5 --aerial 0.5 "$dem" "$tmp/exsvf.tif"
for f in ex svf vat exsvf; do
	gdal_translate -q -of PNG "$tmp/$f.tif" "$tmp/$f.png"
done
convert "$tmp/ex.png" "$tmp/svf.png" +append "$tmp/row1.png"
convert "$tmp/vat.png" "$tmp/exsvf.png" +append "$tmp/row2.png"
convert "$tmp/row1.png" "$tmp/row2.png" -append "$top/doc/svf-layers.png"
echo "wrote doc/svf-layers.png from $dem"

# Web map tiles (--tiles): zooms 8 and 11 of a 4096^2 fractal DEM (30 m,
# UTM 33N, native zoom 11), `gdaldem hillshade` then `gdal2tiles.py --xyz`
# (left) beside exshade --tiles (right), over white: at zoom 8 the whole
# DEM, at zoom 11 a 512 x 512 window of its middle (the same pixels of
# the zoom's grid in both).  Skipped without gdal2tiles.py (python3-gdal).
if command -v gdal2tiles.py > /dev/null; then
	"$top/samples/make-sample" fractal "$tmp/fractal.tif" 4096
	gdaldem hillshade -q "$tmp/fractal.tif" "$tmp/fractal-hs.tif"
	gdal2tiles.py -q --xyz -w none --processes 2 -z 8-11 "$tmp/fractal-hs.tif" "$tmp/g2t"
	"$top/exshade" -q --tiles --zoom 8-11 "$tmp/fractal.tif" "$tmp/xs"
	/usr/bin/python3 - "$tmp" << 'PY'
import os, sys
import numpy as np
from osgeo import gdal
tmp = sys.argv[1]

def tiles(folder, z):
    d = os.path.join(folder, str(z))
    return {(int(x), int(os.path.splitext(y)[0])): os.path.join(d, x, y)
            for x in os.listdir(d) for y in os.listdir(os.path.join(d, x))}

def mosaic(folder, z, x0, y0, nx, ny):
    """Tiles x0.., y0.. of zoom z over white, grey."""
    out = np.full((ny * 256, nx * 256), 255.0)
    for (x, y), p in tiles(folder, z).items():
        if not (x0 <= x < x0 + nx and y0 <= y < y0 + ny):
            continue
        a = gdal.Open(p).ReadAsArray().astype(float)
        g, al = a[0], a[-1] / 255.0
        out[(y - y0) * 256:(y - y0 + 1) * 256, (x - x0) * 256:(x - x0 + 1) * 256] = \
            g * al + 255.0 * (1 - al)
    return out

def save(a, name):
    d = gdal.GetDriverByName("MEM").Create("", a.shape[1], a.shape[0], 1, gdal.GDT_Byte)
    d.GetRasterBand(1).WriteArray(np.clip(a + 0.5, 0, 255).astype(np.uint8))
    gdal.GetDriverByName("PNG").CreateCopy(os.path.join(tmp, name), d)

for z, crop in ((8, None), (11, 512)):
    k = sorted(tiles(os.path.join(tmp, "xs"), z))
    x0, x1 = min(x for x, _ in k), max(x for x, _ in k)
    y0, y1 = min(y for _, y in k), max(y for _, y in k)
    for f in ("g2t", "xs"):
        m = mosaic(os.path.join(tmp, f), z, x0, y0, x1 - x0 + 1, y1 - y0 + 1)
        if crop:
            cy, cx = m.shape[0] // 2, m.shape[1] // 2
            m = m[cy - crop // 2:cy + crop // 2, cx - crop // 2:cx + crop // 2]
        save(m, "%s%d.png" % (f, z))
PY
	convert \( "$tmp/g2t8.png" "$tmp/xs8.png" +append \) \
		\( "$tmp/g2t11.png" "$tmp/xs11.png" +append \) -append "$top/doc/web-tiles.png"
	echo "wrote doc/web-tiles.png from a 4096^2 fractal, zooms 8 and 11"
fi
