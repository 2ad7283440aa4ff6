# mosaic.py - what a web map shows of an XYZ tile folder, computed from
# the tile files by the Web Mercator formulas, and compared pixel for
# pixel with a screenshot of the map (tests/cli_webmap.sh).
#
#   python3 mosaic.py place DEM Z W H [FX FY]
#       "LAT LON": a centre for a W x H map at zoom Z, at fractions FX, FY
#       (default 0.5 0.5) of DEM's extent from its top-left corner, moved
#       by less than a pixel so that the map's pixel origin is a quarter
#       pixel from a rounding step (Leaflet's rounding and this one's
#       cannot then disagree)
#   python3 mosaic.py compare FOLDER SHOT.png LAT LON Z [options]
#       --tile 256|512   tile size (512: the map's zoom Z shows zoom Z - 1)
#       --ext png|webp   tile file extension
#       --bg R,G,B       the map's background
#       --page JSON      what the page reported (webmapDone): its pixel
#                        origin and tile counts are checked too
#       --shift DX,DY    move the mosaic by DX, DY pixels first (to see
#                        the comparison fail)
#       --save FILE      write the mosaic as a PNG
#   python3 mosaic.py calibration FOLDER EXT
#       writes FOLDER/2/1/1.EXT, one tile whose pixel (x, y) has colour x
#       and alpha y, seen whole by a 256 x 256 map at zoom 2 centred on
#       global pixel (384.25, 384.25): `place` - 2 256 256 gives it
#   python3 mosaic.py composite SHOT.png R,G,B EXT
#       the screenshot of that map over background R,G,B against the
#       compositing formula, for all 65536 colour and alpha pairs
#
# The maths.  At zoom z the world is a square of 256 * 2^z pixels; a
# point at longitude lon and latitude lat lies at
#     px = 256 2^z (lon + 180) / 360
#     py = 256 2^z (1/2 - ln tan(pi/4 + lat/2) / (2 pi))
# (spherical Mercator, y down; latitude clamped to +-85.0511287798).  A map
# of W x H pixels centred on (lat, lon) has its top-left pixel at the
# global pixel origin = round(p - (W, H) / 2), halves rounded up as
# JavaScript's Math.round does.  Tiles of T pixels are at zoom
# zt = z - log2(T / 256); tile (x, y) covers global pixels
# [x T, (x + 1) T) x [y T, (y + 1) T) and sits at (x T - ox, y T - oy) on
# the screen.  The tiles a map asks for are those meeting the pixel
# bounds floor(p) -+ (W, H) / 2 (a tile touching them only at an edge is
# not asked for), x wrapped round the world, y within [0, 2^zt).
#
# A tile pixel of colour c (0-255 a channel) and alpha a goes over the
# background b as Chromium composites it in 8 bits: the decoder
# premultiplies, and source-over scales the background by 256 - a and
# drops the low byte (Skia's raster blend):
#     out = pm(c, a) + floor(b (256 - a) / 256)
# where PNG's decoder rounds, pm = floor((c a + 127) / 255), and WebP's
# (libwebp's premultiplying output) truncates, pm = floor(c a / 255).
# (The exact rounding of the background term, floor((b (255 - a) + 127)
# / 255), is 1 above the browser's on a third of the pairs over a grey
# 221.)  "composite" checks the formula on every c and a.
import json
import math
import os
import sys

import numpy as np
from osgeo import gdal

gdal.UseExceptions()

MAX_LAT = 85.0511287798


def world(z):
    return 256.0 * 2.0 ** z


def project(lat, lon, z):
    """Global pixel (px, py) of (lat, lon) at zoom z."""
    lat = max(-MAX_LAT, min(MAX_LAT, lat))
    px = world(z) * (lon + 180.0) / 360.0
    py = world(z) * (0.5 - math.log(math.tan(math.pi / 4 + math.radians(lat) / 2))
                     / (2 * math.pi))
    return px, py


def unproject(px, py, z):
    """(lat, lon) of global pixel (px, py) at zoom z: project's inverse."""
    lon = px / world(z) * 360.0 - 180.0
    lat = math.degrees(2 * math.atan(math.exp(math.pi * (1 - 2 * py / world(z))))
                       - math.pi / 2)
    return lat, lon


def js_round(v):
    return math.floor(v + 0.5)


def composite(c, a, b, ext="png"):
    """Channel c with alpha a (int arrays) over background value b, from
    a tile file of extension ext."""
    pm = (c * a) // 255 if ext == "webp" else (c * a + 127) // 255
    return pm + (b * (256 - a)) // 256


def read_tile(path):
    """(H x W x 3 colour, H x W alpha) as int arrays, or None when absent."""
    if not os.path.exists(path):
        return None
    ds = gdal.Open(path)
    bands = [ds.GetRasterBand(i + 1) for i in range(ds.RasterCount)]
    ct = bands[0].GetColorTable()
    if ct is not None:     # a palette: its entries' colour and alpha
        lut = np.array([ct.GetColorEntry(i) for i in range(ct.GetCount())],
                       dtype=np.int64)
        lut = np.vstack([lut, np.zeros((256 - len(lut), 4), np.int64)])
        idx = bands[0].ReadAsArray().astype(np.int64)
        return lut[idx][:, :, :3], lut[idx][:, :, 3]
    a = ds.ReadAsArray().astype(np.int64)
    a = a[None] if a.ndim == 2 else a
    n = a.shape[0]
    colour = np.repeat(a[0:1], 3, axis=0) if n <= 2 else a[0:3]
    alpha = a[n - 1] if n in (2, 4) else np.full(a.shape[1:], 255, np.int64)
    return np.moveaxis(colour, 0, 2), alpha


def view(folder, lat, lon, z, w, h, tile=256, ext="png", bg=(221, 221, 221)):
    """The mosaic (H x W x 3 uint8) and what it used: origin, tiles asked
    for, those present and those missing."""
    zt = z - int(round(math.log2(tile / 256)))
    n = 2 ** zt
    p = project(lat, lon, z)
    ox, oy = js_round(p[0] - w / 2), js_round(p[1] - h / 2)
    cx, cy = math.floor(p[0]), math.floor(p[1])
    x0, x1 = math.floor((cx - w / 2) / tile), math.ceil((cx + w / 2) / tile) - 1
    y0, y1 = math.floor((cy - h / 2) / tile), math.ceil((cy + h / 2) / tile) - 1
    out = np.empty((h, w, 3), np.int64)
    out[:, :] = np.array(bg, np.int64)
    present = missing = 0
    for ty in range(max(y0, 0), min(y1, n - 1) + 1):
        for tx in range(x0, x1 + 1):
            t = read_tile(os.path.join(folder, str(zt), str(tx % n),
                                       "%d.%s" % (ty, ext)))
            if t is None:
                missing += 1
                continue
            present += 1
            colour, alpha = t
            # the tile's part on the screen
            sx, sy = tx * tile - ox, ty * tile - oy
            a0, a1 = max(sx, 0), min(sx + tile, w)
            b0, b1 = max(sy, 0), min(sy + tile, h)
            if a0 >= a1 or b0 >= b1:
                continue
            c = colour[b0 - sy:b1 - sy, a0 - sx:a1 - sx]
            al = alpha[b0 - sy:b1 - sy, a0 - sx:a1 - sx, None]
            out[b0:b1, a0:a1] = composite(c, al, out[b0:b1, a0:a1], ext)
    return out.astype(np.uint8), {"origin": [ox, oy], "present": present,
                                  "missing": missing,
                                  "margin": min(abs(p[0] - w / 2 - ox - 0.5),
                                                abs(p[1] - h / 2 - oy - 0.5))}


def read_rgb(path):
    a = gdal.Open(path).ReadAsArray()
    a = a[None] if a.ndim == 2 else a
    a = np.repeat(a, 3, axis=0) if a.shape[0] < 3 else a[:3]
    return np.moveaxis(a, 0, 2)


def save_png(path, rgb):
    mem = gdal.GetDriverByName("MEM").Create("", rgb.shape[1], rgb.shape[0], 3)
    for i in range(3):
        mem.GetRasterBand(i + 1).WriteArray(rgb[:, :, i])
    gdal.GetDriverByName("PNG").CreateCopy(path, mem)


def differences(got, want):
    """'equal' or a description of where two RGB arrays differ."""
    if got.shape != want.shape:
        return "screenshot %s, mosaic %s: not the same size" % (got.shape, want.shape)
    d = np.abs(got.astype(np.int64) - want.astype(np.int64)).max(axis=2)
    bad = np.argwhere(d > 0)
    if len(bad) == 0:
        return "equal"
    y, x = bad[0]
    return ("%d of %d pixels differ (at most %d levels), the first at x %d y %d: "
            "screenshot %s, mosaic %s" % (len(bad), d.size, d.max(), x, y,
                                          got[y, x].tolist(), want[y, x].tolist()))


def cmd_compare(args):
    folder, shot, lat, lon, z = args[0], args[1], float(args[2]), float(args[3]), int(args[4])
    opt = {"--tile": "256", "--ext": "png", "--bg": "221,221,221", "--page": "",
           "--shift": "0,0", "--save": ""}
    rest = args[5:]
    while rest:
        if rest[0] not in opt or len(rest) < 2:
            sys.stderr.write("mosaic.py: bad option %s\n" % rest[0])
            return 2
        opt[rest[0]] = rest[1]
        rest = rest[2:]
    got = read_rgb(shot)
    h, w = got.shape[:2]
    bg = tuple(int(v) for v in opt["--bg"].split(","))
    want, used = view(folder, lat, lon, z, w, h, int(opt["--tile"]), opt["--ext"], bg)
    dx, dy = (int(v) for v in opt["--shift"].split(","))
    if dx or dy:
        want = np.roll(want, (dy, dx), axis=(0, 1))
    if opt["--save"]:
        save_png(opt["--save"], want)
    status = 0
    what = "%d x %d at z%d, %d tiles present, %d missing" % (
        w, h, z, used["present"], used["missing"])
    text = differences(got, want)
    if used["present"] == 0:   # equal backgrounds would prove nothing
        text = "no tile file in the view (%s)" % text
    print("%s - screenshot = mosaic, pixel for pixel (%s): %s" % (
        "ok" if text == "equal" else "FAIL", what, text))
    status |= text != "equal"
    if opt["--page"]:
        page = json.loads(opt["--page"])
        mine = [used["origin"], used["present"], used["missing"]]
        theirs = [page.get("origin"), page.get("loaded"), page.get("failed")]
        same = mine == theirs
        print("%s - the page's pixel origin and tiles loaded/failed %s, the "
              "formulas' %s (rounding margin %.3f px)" % (
                  "ok" if same else "FAIL", theirs, mine, used["margin"]))
        status |= not same
    return status


def place(dem, z, w, h, fx=0.5, fy=0.5):
    """(lat, lon) of a map centre at fractions fx, fy of dem's extent,
    whose pixel origin is a quarter pixel from a rounding step."""
    from osgeo import osr
    ds = gdal.Open(dem)
    g = ds.GetGeoTransform()
    x = g[0] + fx * ds.RasterXSize * g[1] + fy * ds.RasterYSize * g[2]
    y = g[3] + fx * ds.RasterXSize * g[4] + fy * ds.RasterYSize * g[5]
    src = osr.SpatialReference(wkt=ds.GetProjection())
    dst = osr.SpatialReference()
    dst.ImportFromEPSG(4326)
    for r in (src, dst):
        r.SetAxisMappingStrategy(osr.OAMS_TRADITIONAL_GIS_ORDER)
    lon, lat = osr.CoordinateTransformation(src, dst).TransformPoint(x, y)[:2]
    px, py = project(lat, lon, z)
    # origin = p - size/2 made k + 1/4: p = k + 1/4 + size/2
    px = math.floor(px - w / 2) + 0.25 + w / 2
    py = math.floor(py - h / 2) + 0.25 + h / 2
    return unproject(px, py, z)


def cmd_calibration(folder, ext):
    c, a = np.meshgrid(np.arange(256), np.arange(256))
    os.makedirs(os.path.join(folder, "2", "1"), exist_ok=True)
    path = os.path.join(folder, "2", "1", "1." + ext)
    if ext == "webp":   # 3 or 4 bands; lossless, so the file is the tile
        bands, drv, co = [c, c, c, a], "WEBP", ["LOSSLESS=YES"]
    else:
        bands, drv, co = [c, a], "PNG", []
    mem = gdal.GetDriverByName("MEM").Create("", 256, 256, len(bands))
    for i, b in enumerate(bands):
        mem.GetRasterBand(i + 1).WriteArray(b)
    gdal.GetDriverByName(drv).CreateCopy(path, mem, options=co)
    return 0


def cmd_composite(args):
    got = read_rgb(args[0]).astype(np.int64)
    bg = [int(v) for v in args[1].split(",")]
    ext = args[2]
    # (colour under alpha 0, which lossless WebP need not keep, adds 0)
    c, a = np.meshgrid(np.arange(256), np.arange(256))
    want = np.stack([composite(c, a, b, ext) for b in bg], axis=2)
    d = np.abs(got - want).max(axis=2)
    if d.max() == 0:
        print("ok - the compositing formula (%s) holds for all 65536 colour/alpha "
              "pairs over %s" % (ext, args[1]))
        return 0
    y, x = np.argwhere(d > 0)[0]
    print("FAIL - the compositing formula (%s) is off for %d of 65536 colour/alpha "
          "pairs over %s (at most %d), first c %d a %d: browser %s, formula %s"
          % (ext, (d > 0).sum(), args[1], d.max(), x, y, got[y, x].tolist(),
             want[y, x].tolist()))
    return 1


def main(argv):
    if len(argv) in (6, 8) and argv[1] == "place":
        if argv[2] == "-":     # the calibration tile's map
            lat, lon = unproject(384.25, 384.25, 2)
        else:
            f = [float(v) for v in argv[6:8]] or [0.5, 0.5]
            lat, lon = place(argv[2], int(argv[3]), int(argv[4]), int(argv[5]), *f)
        print("%.15f %.15f" % (lat, lon))
        return 0
    if len(argv) == 4 and argv[1] == "calibration":
        return cmd_calibration(argv[2], argv[3])
    if len(argv) >= 7 and argv[1] == "compare":
        return cmd_compare(argv[2:])
    if len(argv) == 5 and argv[1] == "composite":
        return cmd_composite(argv[2:])
    sys.stderr.write("usage: mosaic.py place DEM|- Z W H [FX FY] | compare FOLDER "
                     "SHOT.png LAT LON Z [options] | calibration FOLDER EXT | "
                     "composite SHOT.png R,G,B EXT\n")
    return 2


if __name__ == "__main__":
    sys.exit(main(sys.argv))
