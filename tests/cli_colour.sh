#!/bin/sh
# Colour: 1D and 2D colour maps, the second light, hypsometric tints,
# -alpha, --layers and EXR output, each checked against values computed
# another way: a Python reference (numpy and GDAL's bindings) of the
# man page's formulas, applied to exshade's own Float32 grey render, and
# OpenImageIO's reader for the EXR files.
. "$SRCDIR/tests/lib.sh"
DEM=$SAMPLES/radial-hill.tif

PY=
for p in python3 /usr/bin/python3; do
	if command -v "$p" > /dev/null 2>&1 &&
	   "$p" -c 'from osgeo import gdal, osr; import numpy' 2> /dev/null; then
		PY=$p
		break
	fi
done
if [ -z "$PY" ]; then
	echo "SKIP: no python3 with numpy and GDAL's Python bindings (osgeo)"
	exit 77
fi

# The reference: independent of exshade's code, from the man page.
cat > "$WORK/ref.py" <<'PYTHON'
# ref.py - independent reference computations for cli_colour.sh, with
# numpy and GDAL's Python bindings: each subcommand prints what it
# compared and exits 0 if it holds, 1 if not.
import re
import struct
import sys

import numpy as np
from osgeo import gdal, osr

gdal.UseExceptions()
gdal.PushErrorHandler("CPLQuietErrorHandler")
fails = []


def say(msg):
    print(msg)


def fail(msg):
    fails.append(msg)
    print("FAIL " + msg)


def read(path):
    """[(values float64, nodata or None, description)], geotransform, wkt"""
    ds = gdal.Open(path)
    out = []
    for i in range(ds.RasterCount):
        b = ds.GetRasterBand(i + 1)
        out.append((b.ReadAsArray().astype(np.float64), b.GetNoDataValue(),
                    b.GetDescription()))
    return out, ds.GetGeoTransform(can_return_null=True), ds.GetProjection()


def nodata_of(a, nd):
    m = np.isnan(a)
    if nd is not None and not np.isnan(nd):
        m |= a.astype(np.float32) == np.float32(nd)
    return m


def band(bands, spec):
    """band by 1-based index or by description"""
    if spec.isdigit():
        return bands[int(spec) - 1]
    for b in bands:
        if b[2] == spec:
            return b
    raise SystemExit("no band named %s (have %s)" %
                     (spec, [b[2] for b in bands]))


def compare(name, got, want, want_nd, tol):
    """got: (values, nodata, desc); want: values; want_nd: mask of nodata"""
    a, nd, _ = got
    g_nd = nodata_of(a, nd)
    if a.shape != want.shape:
        fail("%s: shape %s, expected %s" % (name, a.shape, want.shape))
        return
    diff = int(np.count_nonzero(g_nd != want_nd))
    if diff:
        fail("%s: nodata differs in %d pixels (got %d, expected %d)" %
             (name, diff, int(g_nd.sum()), int(want_nd.sum())))
    v = ~want_nd & ~g_nd
    err = np.abs(a[v] - want[v])
    mx = float(err.max()) if err.size else 0.0
    if not mx <= tol:
        i = np.unravel_index(np.argmax(np.where(v, np.abs(a - want), -1)),
                             a.shape)
        fail("%s: max difference %.3g > %g (at row %d col %d: got %.9g, "
             "expected %.9g)" % (name, mx, tol, i[0], i[1], a[i], want[i]))
    else:
        say("%s: %d valid pixels, max difference %.3g (tol %g), %d nodata" %
            (name, int(v.sum()), mx, tol, int(want_nd.sum())))


def grey(path):
    bands, _, _ = read(path)
    a, nd, _ = bands[0]
    m = nodata_of(a, nd)
    return np.clip(np.where(m, 0, a), 0, 1), m


# ---- gdaldem colour files, parsed here independently ----
NAMED = {"white": (255, 255, 255), "black": (0, 0, 0), "red": (255, 0, 0),
         "green": (0, 255, 0), "blue": (0, 0, 255)}


def parse_colours(path, lo, hi):
    entries, nv = [], None
    for line in open(path, encoding="utf-8"):
        f = [t for t in re.split(r"[ \t,:]+", line.strip()) if t]
        if not f or f[0].startswith("#"):
            continue
        if f[1].lower() in NAMED:
            rgb = NAMED[f[1].lower()]
            a = int(f[2]) if len(f) > 2 else 255
        else:
            rgb = tuple(int(x) for x in f[1:4])
            a = int(f[4]) if len(f) > 4 else 255
        col = rgb + (a,)
        if f[0].lower() == "nv":
            nv = nv or col
            continue
        if f[0].endswith("%"):
            v = lo + float(f[0][:-1]) / 100 * (hi - lo)
        else:
            v = float(f[0])
        entries.append((v, col))
    entries.sort(key=lambda e: e[0])
    xs = np.array([e[0] for e in entries])
    cs = np.array([e[1] for e in entries], dtype=np.float64)
    return xs, cs, np.array(nv or (0, 0, 0, 0), dtype=np.float64)


def lookup(xs, cs, v):
    """RGBA in 0..1: linear between entries, the end colours outside"""
    return np.stack([np.interp(v, xs, cs[:, k]) for k in range(4)]) / 255


def check_rgb(name, out, want, nd, tol, ot, nv=None, alpha=None):
    """out: bands of the output; want: 3 x H x W in 0..1; nd: nodata
    mask; integer types: round(full v), nodata pixels the colour nv."""
    full = {"Float32": None, "Byte": 255.0, "UInt16": 65535.0}[ot]
    for k, ch in enumerate("RGB"):
        if full is None:
            compare("%s %s" % (name, ch), out[k], want[k], nd, tol)
        else:
            w = np.round(full * want[k])
            if nv is not None:
                w = np.where(nd, nv[k], w)
            compare("%s %s" % (name, ch), (out[k][0], None, ""), w,
                    np.zeros_like(nd), tol)
    if alpha is not None:
        a = np.where(nd, 0, alpha)
        w = a if full is None else np.round((full) * a)
        compare("%s A" % name, (out[3][0], None, ""), w, np.zeros_like(nd),
                tol if full is None else 1)


# ---- 2D maps ----
def map2d_image(path):
    if path == "duotone":
        return np.array([[[0, 0, 0], [1, .5, 0]], [[0, .5, 1], [1, 1, 1]]],
                        dtype=np.float64)
    if path == "gray2d":
        return np.array([[[0], [.5]], [[.5], [1]]], dtype=np.float64)
    bands, _, _ = read(path)
    return np.stack([b[0] for b in bands], axis=-1) / 255.0


def bilinear(img, c, c2):
    h, w = img.shape[:2]

    def axis(v, n):
        x = np.clip(v, 0, 1) * (n - 1)
        i = np.minimum(np.floor(x).astype(int), n - 2)
        return i, x - i

    x0, fx = axis(c, w)
    y0, fy = axis(c2, h)
    fx, fy = fx[..., None], fy[..., None]
    top = (1 - fx) * img[y0, x0] + fx * img[y0, x0 + 1]
    bot = (1 - fx) * img[y0 + 1, x0] + fx * img[y0 + 1, x0 + 1]
    return np.moveaxis((1 - fy) * top + fy * bot, -1, 0)


def soft(t, s):
    d = np.where(t <= 0.25, ((16 * t - 12) * t + 4) * t, np.sqrt(t))
    return np.where(s <= 0.5, t - (1 - 2 * s) * t * (1 - t),
                    t + (2 * s - 1) * (d - t))


def dem_heights(path):
    bands, _, _ = read(path)
    z, nd, _ = bands[0]
    m = nodata_of(z, nd) | ~np.isfinite(z)
    return z, m


# ---- EXR header, read here byte by byte ----
def exr_header(path):
    data = open(path, "rb").read()
    if data[:4] != b"\x76\x2f\x31\x01":
        raise SystemExit("%s: not an OpenEXR file" % path)
    p, attrs = 8, {}
    while data[p] != 0:
        e = data.index(b"\0", p)
        name = data[p:e].decode()
        e2 = data.index(b"\0", e + 1)
        typ = data[e + 1:e2].decode()
        size = struct.unpack("<i", data[e2 + 1:e2 + 5])[0]
        attrs[name] = (typ, data[e2 + 5:e2 + 5 + size])
        p = e2 + 5 + size
    return attrs


def exr_channels(attrs):
    raw, out, p = attrs["channels"][1], [], 0
    while raw[p] != 0:
        e = raw.index(b"\0", p)
        ptype = struct.unpack("<i", raw[e + 1:e + 5])[0]
        out.append((raw[p:e].decode(), ptype))
        p = e + 1 + 16
    return out


def same_crs(wkt_a, wkt_b):
    a, b = osr.SpatialReference(), osr.SpatialReference()
    a.ImportFromWkt(wkt_a)
    b.ImportFromWkt(wkt_b)
    return bool(a.IsSame(b))


def window_gt(dem, xoff, yoff):
    _, gt, wkt = read(dem)
    gt = list(gt)
    gt[0] += xoff * gt[1]
    gt[3] += yoff * gt[5]
    return gt, wkt


# ---- subcommands ----
def cmd_gamma(g, out, G, ot="Float32"):
    """the grey c^(1/G): itself in Float32, 1 + round(254 v) in Byte"""
    c, nd = grey(g)
    o, _, _ = read(out)
    want = c ** (1 / float(G))
    if len(o) != 1:
        fail("gamma: %d bands, expected 1" % len(o))
    if ot == "Float32":
        compare("gamma %s" % G, o[0], want, nd, 1e-6)
    else:
        full = 254.0 if ot == "Byte" else 65534.0
        compare("gamma %s %s" % (G, ot), (o[0][0], None, ""),
                np.where(nd, 0, 1 + np.round(full * want)),
                np.zeros_like(nd), 1)


def cmd_gooch(g, out, ot="Float32"):
    c, nd = grey(g)
    o, _, _ = read(out)
    cool, warm = np.array([.16, .16, .56]), np.array([.88, .88, .48])
    want = cool[:, None, None] + c * (warm - cool)[:, None, None]
    if len(o) != 3:
        fail("gooch: %d bands, expected 3" % len(o))
    check_rgb("gooch %s" % ot, o, want, nd, 1e-6 if ot == "Float32" else 1,
              ot, nv=np.zeros(3))


def cmd_cmap(g, out, path, ot, tol):
    c, nd = grey(g)
    o, _, _ = read(out)
    xs, cs, nv = parse_colours(path, 0.0, 1.0)
    want = lookup(xs, cs, c)
    alpha = want[3] if len(o) == 4 else None
    if len(o) not in (3, 4):
        fail("colour file: %d bands, expected 3 or 4" % len(o))
    check_rgb("colour file %s" % ot, o, want[:3], nd, float(tol), ot,
              nv=nv, alpha=alpha)


def cmd_map2d(g1, g2, img, out, tol):
    """the bilinear lookup of the map at (c, c'), its alpha with -alpha"""
    c, nd = grey(g1)
    c2, nd2 = grey(g2)
    o, _, _ = read(out)
    want = bilinear(map2d_image(img), c, c2)
    nd = nd | nd2
    if want.shape[0] == 1:
        if len(o) != 1:
            fail("grey 2D map: %d bands, expected 1" % len(o))
        compare("2D map %s" % img, o[0], want[0], nd, float(tol))
        return
    if len(o) not in (3, 4):
        fail("2D map: %d bands, expected 3 (RGB) or 4 (RGBA)" % len(o))
    alpha = None
    if len(o) == 4:
        alpha = want[3] if want.shape[0] == 4 else np.ones_like(c)
    check_rgb("2D map %s" % img, o, want[:3], nd, float(tol), "Float32",
              alpha=alpha)


def cmd_equal_grey(g, out, tol):
    """every colour band equals the grey render"""
    c, nd = grey(g)
    o, _, _ = read(out)
    for k in range(3):
        compare("band %d = c" % (k + 1), o[k], c, nd, float(tol))


def cmd_alpha(g_byte, out, ot):
    a = read(g_byte)[0][0][0]
    o, _, _ = read(out)
    full = 255.0 if ot == "Byte" else 65535.0 if ot == "UInt16" else 1.0
    want = np.where(a == 0, 0, full)
    got = o[-1][0]
    compare("alpha (%d of %d pixels nodata)" % (int((a == 0).sum()), a.size),
            (got, None, ""), want, np.zeros(want.shape, bool), 0)
    if not (a == 0).any():
        fail("alpha: the grey render has no nodata here, a weak test")


def cmd_tint(dem, shade, out, path, mode, tol, xoff="0", yoff="0"):
    z, znd = dem_heights(dem)
    lo, hi = z[~znd].min(), z[~znd].max()
    xs, cs, nv = parse_colours(path, lo, hi)
    sb, _, _ = read(shade)
    o, _, _ = read(out)
    h, w = o[0][0].shape
    x0, y0 = int(xoff), int(yoff)
    z, znd = z[y0:y0 + h, x0:x0 + w], znd[y0:y0 + h, x0:x0 + w]
    s = [np.clip(np.nan_to_num(b[0]), 0, 1) for b in sb]
    snd = nodata_of(sb[0][0], sb[0][1])
    if len(s) == 1:
        s = s * 3
    t = lookup(xs, cs, np.where(znd, lo, z))
    if (snd != znd).any():
        fail("tint: the shade's nodata is not the DEM's")
    want = np.stack([t[k] * s[k] if mode == "multiply" else soft(t[k], s[k])
                     for k in range(3)])
    alpha = None
    if len(o) == 4:  # the product of the maps' alphas
        alpha = t[3] * (s[3] if len(s) == 4 else 1)
    check_rgb("tint %s (heights %g..%g)" % (mode, lo, hi), o, want, znd,
              float(tol), "Float32", alpha=alpha)


def cmd_layers(tif, light, grey2=None):
    """clamp(0.5 + 0.5 (base + sum detailNN)) is the grey band (light 1)
    or the grey render of light 2 (GREY2), and detail / k_i in [-1, 1]"""
    ds = gdal.Open(tif)
    o, _, _ = read(tif)
    sfx = "" if light == "1" else "_az2"
    names = [b[2] for b in o]
    base = band(o, "base" + sfx)
    det = sorted(n for n in names if re.fullmatch("detail[0-9]{2}" + sfx, n))
    k = [float(x) for x in ds.GetMetadataItem("weights").split()]
    if len(det) + 1 != len(k):
        fail("layers: %d detail bands, %d weights" % (len(det), len(k)))
    nd_l = nodata_of(base[0], base[1])
    total = np.where(nd_l, np.nan, base[0])
    for i, n in enumerate(det):
        b = band(o, n)
        if (nodata_of(b[0], b[1]) != nd_l).any():
            fail("layers: nodata of %s differs from base's" % n)
        d = np.where(nd_l, np.nan, b[0])
        r = np.nanmax(np.abs(d)) / k[i]
        if not r <= 1 + 1e-6:
            fail("layers: |%s| / k_%d = %g > 1" % (n, i, r))
        total += d
    if abs(sum(k) - 1) > 1e-6:
        fail("layers: weights sum to %.9g, not the contrast 1" % sum(k))
    want = np.clip(0.5 + 0.5 * total, 0, 1)
    if grey2:
        ref, nd = grey(grey2)
        ref = np.where(nd, np.nan, ref)
    else:
        nd = nodata_of(o[0][0], o[0][1])
        ref = np.where(nd, np.nan, o[0][0])
    if (nd_l != nd).any():
        fail("layers: nodata of base differs from the grey band's")
    compare("layers of light %s (%d terms) add up" % (light, len(det) + 1),
            (ref, None, ""), np.where(nd, np.nan, want), nd, 2e-6)


def cmd_bits(a_path, a_band, b_path, b_band):
    """A's band equals B's bit for bit where B is valid, and is NaN where
    B is nodata (B may mark nodata with its nodata value)"""
    a = band(read(a_path)[0], a_band)
    b = band(read(b_path)[0], b_band)
    x = a[0].astype(np.float32)
    y = b[0].astype(np.float32)
    bnd = nodata_of(b[0], b[1])
    if x.shape != y.shape:
        fail("bits: shape %s vs %s" % (x.shape, y.shape))
        return
    nan_bad = int(np.count_nonzero(np.isnan(x) != bnd))
    v = ~bnd
    diff = int(np.count_nonzero(x[v].view(np.uint32) != y[v].view(np.uint32)))
    if nan_bad or diff:
        fail("%s %s vs %s %s: %d pixels differ in NaN-ness, %d valid "
             "pixels differ in bits" % (a_path, a_band, b_path, b_band,
                                        nan_bad, diff))
    else:
        say("%s vs %s: %d valid pixels bit for bit, NaN at the %d nodata "
            "pixels" % (a_band, b_band, int(v.sum()), int(bnd.sum())))


def cmd_same(a_path, b_path):
    """every band of A equals B's bit for bit, nodata at the same places"""
    a, b = read(a_path)[0], read(b_path)[0]
    if len(a) != len(b):
        fail("%d bands vs %d" % (len(a), len(b)))
        return
    for k in range(len(a)):
        x, y = a[k][0].astype(np.float32), b[k][0].astype(np.float32)
        xn, yn = nodata_of(a[k][0], a[k][1]), nodata_of(b[k][0], b[k][1])
        n = int(np.count_nonzero(xn != yn)) + int(np.count_nonzero(
            x[~xn & ~yn].view(np.uint32) != y[~xn & ~yn].view(np.uint32)))
        if n:
            fail("band %d: %d pixels differ" % (k + 1, n))
    if not fails:
        say("%d bands bit for bit" % len(a))


def cmd_near(a_path, a_band, b_path, b_band, rel):
    """A's band within REL (relative) of B's, NaN where B is nodata"""
    a = band(read(a_path)[0], a_band)[0]
    b = band(read(b_path)[0], b_band)
    bnd = nodata_of(b[0], b[1])
    if (np.isnan(a) != bnd).any():
        fail("NaN not where B is nodata")
    v = ~bnd
    r = np.abs(a[v] - b[0][v]) / np.maximum(np.abs(b[0][v]), 1e-30)
    if not r.max() <= float(rel):
        fail("relative difference %.3g > %s" % (r.max(), rel))
    else:
        say("relative difference %.3g (tol %s), %d pixels differ" %
            (r.max(), rel, int(np.count_nonzero(a[v] != b[0][v]))))


def cmd_maxdiff(a_path, b_path, tol):
    """every band of A within TOL of B's"""
    a, b = read(a_path)[0], read(b_path)[0]
    if len(a) != len(b):
        fail("%d bands vs %d" % (len(a), len(b)))
        return
    for k in range(len(a)):
        d = float(np.abs(a[k][0] - b[k][0]).max())
        (say if d <= float(tol) else fail)(
            "band %d: max difference %g (tol %s)" % (k + 1, d, tol))


def cmd_tint_gdaldem(gdt, g, out, tol):
    """a multiply tint T x c, with T from gdaldem color-relief -alpha
    (Byte) of the DEM, and the alpha T's"""
    t = np.stack([b[0] for b in read(gdt)[0]]) / 255
    c, nd = grey(g)
    o, _, _ = read(out)
    check_rgb("tint = gdaldem's T x c", o, t[:3] * c, nd, float(tol),
              "Float32", alpha=t[3])


def cmd_exr_header(exr, dem, channels, xoff="0", yoff="0"):
    """the EXR's own header: channel names and FLOAT type, gdal:
    geoTransform (m33d) equal to the input's, gdal:crsWkt the same CRS"""
    attrs = exr_header(exr)
    ch = exr_channels(attrs)
    names = sorted(n for n, _ in ch)
    if names != sorted(channels.split(",")):
        fail("channels %s, expected %s" % (names, sorted(channels.split(","))))
    if any(t != 2 for _, t in ch):
        fail("channel types %s, expected all FLOAT (2)" % ch)
    gt, wkt = window_gt(dem, int(xoff), int(yoff))
    typ, raw = attrs.get("gdal:geoTransform", (None, b""))
    if typ != "m33d":
        fail("gdal:geoTransform has type %s, expected m33d" % typ)
        return
    m = struct.unpack("<9d", raw)
    want = (gt[1], gt[2], gt[0], gt[4], gt[5], gt[3], 0, 0, 1)
    if m != want:
        fail("gdal:geoTransform %s, expected %s" % (m, want))
    typ, raw = attrs.get("gdal:crsWkt", (None, b""))
    if typ != "string" or not same_crs(raw.decode(), wkt):
        fail("gdal:crsWkt (%s) is not the input's CRS" % typ)
    if not fails:
        say("header: channels %s, geotransform %s, CRS kept" % (names, m))


def cmd_exr_compression(exr, name):
    """the header's compression attribute names NAME"""
    names = ["none", "rle", "zips", "zip", "piz", "pxr24", "b44", "b44a",
             "dwaa", "dwab"]
    typ, raw = exr_header(exr)["compression"]
    got = names[raw[0]] if raw[0] < len(names) else str(raw[0])
    if got != name:
        fail("compression %s, expected %s" % (got, name))
    else:
        say("compression %s" % got)


def cmd_iinfo_georef(txt, dem, xoff="0", yoff="0"):
    """iinfo -v's gdal:geoTransform (printed with 6 digits) and gdal:crsWkt
    against gdalinfo's view of the input"""
    s = open(txt).read()
    gt, wkt = window_gt(dem, int(xoff), int(yoff))
    m = re.search(r"gdal:geoTransform: (.*)", s)
    w = re.search(r'gdal:crsWkt: "(.*)"\s*$', s, re.M)
    if not m or not w:
        fail("iinfo -v lists no gdal:geoTransform or gdal:crsWkt")
        return
    got = [float(x) for x in m.group(1).split(",")]
    want = [gt[1], gt[2], gt[0], gt[4], gt[5], gt[3], 0, 0, 1]
    if len(got) != 9 or any(abs(a - b) > 1e-5 * max(abs(b), 1e-300)
                            for a, b in zip(got, want)):
        fail("iinfo gdal:geoTransform %s, expected %s" % (got, want))
    if not same_crs(w.group(1).replace('\\"', '"'), wkt):
        fail("iinfo gdal:crsWkt is not the input's CRS")
    if not fails:
        say("iinfo: geotransform %s and the CRS match" % got)


def cmd_make_holes(src, dst):
    """a copy of SRC with nodata -9999: a disc, a strip along the border,
    and scattered single pixels"""
    ds = gdal.Open(src)
    a = ds.GetRasterBand(1).ReadAsArray().astype(np.float32)
    h, w = a.shape
    yy, xx = np.mgrid[0:h, 0:w]
    # the summits and the lowest corners: the valid range is smaller
    a[(yy - (h - 1) / 2) ** 2 + (xx - (w - 1) / 2) ** 2 < (0.1 * w) ** 2] = -9999
    a[0:5, 0:40] = a[-6:, -6:] = a[:6, -6:] = a[-6:, :6] = -9999
    rng = np.random.default_rng(7)
    a[rng.integers(0, h, 40), rng.integers(0, w, 40)] = -9999
    out = gdal.GetDriverByName("GTiff").Create(dst, w, h, 1, gdal.GDT_Float32)
    out.SetGeoTransform(ds.GetGeoTransform())
    out.SetProjection(ds.GetProjection())
    out.GetRasterBand(1).SetNoDataValue(-9999)
    out.GetRasterBand(1).WriteArray(a)
    out = None


def cmd_make_png(dst, w, h, nb="3"):
    """a W x H PNG of random colours, NB bands (3 RGB, 4 RGBA)"""
    w, h, nb = int(w), int(h), int(nb)
    rng = np.random.default_rng(12345 + nb)
    a = rng.integers(0, 256, (nb, h, w), dtype=np.uint8)
    mem = gdal.GetDriverByName("MEM").Create("", w, h, nb, gdal.GDT_Byte)
    for k in range(nb):
        mem.GetRasterBand(k + 1).WriteArray(a[k])
    gdal.GetDriverByName("PNG").CreateCopy(dst, mem)


def cmd_batch(path):
    """run the checks listed in PATH, one a line: NAME, SUBCOMMAND and its
    arguments separated by tabs; print one line for each: ok or FAIL, the
    name and what was compared (lines joined by \\x1e)"""
    import contextlib
    import io
    import traceback
    for line in open(path):
        f = line.rstrip("\n").split("\t")
        fails.clear()
        buf = io.StringIO()
        try:
            with contextlib.redirect_stdout(buf):
                globals()["cmd_" + f[1]](*f[2:])
        except BaseException as e:  # SystemExit too: a check that stopped
            fails.append(repr(e))
            buf.write(traceback.format_exc())
        print("%s\t%s\t%s" % ("FAIL" if fails else "ok", f[0],
                              buf.getvalue().strip().replace("\n", "\x1e")),
              flush=True)
    fails.clear()


if __name__ == "__main__":
    globals()["cmd_" + sys.argv[1].replace("-", "_")](*sys.argv[2:])
    sys.exit(1 if fails else 0)
PYTHON

# Many short runs: threads that wait without spinning keep them fast on a
# loaded machine (make -j check); the output is the same for any threads.
export OMP_WAIT_POLICY=PASSIVE

# want NAME SUBCOMMAND ARGS...: queue a reference check; verify runs the
# queue in one Python (it starts slowly) and reports each as a case.
QUEUE=$WORK/queue
: > "$QUEUE"
want() {
	local IFS='	'
	printf '%s\n' "$*" >> "$QUEUE"
}
verify() {
	[ -s "$QUEUE" ] || return 0
	local queued ran verdict name detail
	queued=$(wc -l < "$QUEUE")
	"$PY" "$WORK/ref.py" batch "$QUEUE" > "$WORK/verdicts" 2> "$WORK/ref.err" ||
		{ bad "reference: Python failed"; sed 's/^/    /' "$WORK/ref.err"; }
	ran=0
	while IFS='	' read -r verdict name detail; do
		case $verdict in
		ok)   ok "$name" ;;
		FAIL) bad "$name" ;;
		*)    bad "reference: $verdict $name $detail"; continue ;;
		esac
		ran=$((ran + 1))
		printf '%s\n' "$detail" | tr '\036' '\n' | sed 's/^/    # /'
	done < "$WORK/verdicts"
	[ "$ran" -eq "$queued" ] || bad "reference: $((queued - ran)) of $queued checks did not run"
	: > "$QUEUE"
}
# render ARGS...: exshade -q ARGS, or a FAIL with its message
render() {
	"$EXSHADE" -q "$@" > "$WORK/render.out" 2>&1 && return 0
	bad "exshade $*: exit $?: $(cat "$WORK/render.out")"
	return 1
}
W=$WORK
have_data() { [ -d "$SHARED_DATA" ]; }
have_data || echo "note: $SHARED_DATA absent, the real-DEM cases are skipped"
LUX=$SHARED_DATA/terra_elev_luxembourg.tif
JACK=$SHARED_DATA/jacksboro_fault_dem.tif

# A copy of the sample with nodata -9999 over its summits, its lowest
# corners and scattered pixels; a 5 x 4 RGB and a 3 x 6 RGBA PNG of
# random colours, for 2D maps.
"$PY" "$W/ref.py" make_holes "$DEM" "$W/holes.tif"
"$PY" "$W/ref.py" make_png "$W/map.png" 5 4
"$PY" "$W/ref.py" make_png "$W/map4.png" 3 6 4
HOLES=$W/holes.tif

# The grey renders that the reference turns into colours: c (Float32)
# from light 1 (-az 315) and from light 2 (-az 45), and Byte.
render -ot Float32 "$DEM" "$W/g.tif"
render -ot Float32 -az 45 "$DEM" "$W/g45.tif"
render -ot Float32 "$HOLES" "$W/gh.tif"
render -ot Float32 -az 45 "$HOLES" "$W/gh45.tif"
render "$HOLES" "$W/ghb.tif"
if have_data; then
	render -ot Float32 "$LUX" "$W/gl.tif"
	render -ot Float32 -az 100 "$LUX" "$W/gl100.tif"
	render "$LUX" "$W/glb.tif"
	render -ot Float32 "$JACK" "$W/gj.tif"
fi

# ---- 1. gamma and gooch ----
render -ot Float32 --colormap gamma --gamma 1.7 "$DEM" "$W/gamma.tif" &&
	want "gamma 1.7, Float32: c^(1/1.7)" gamma "$W/g.tif" "$W/gamma.tif" 1.7
render --colormap gamma --gamma 1.7 "$HOLES" "$W/gammab.tif" &&
	want "gamma 1.7, Byte, holes: 1 + round(254 c^(1/1.7)), 0 at nodata" \
		gamma "$W/gh.tif" "$W/gammab.tif" 1.7 Byte
render -ot Float32 --colormap gamma "$HOLES" "$W/gamma22.tif" &&
	want "gamma without --gamma: 2.2" gamma "$W/gh.tif" "$W/gamma22.tif" 2.2
render -ot Float32 --colormap gooch "$DEM" "$W/gooch.tif" &&
	want "gooch, Float32: cool + c (warm - cool) per component" \
		gooch "$W/g.tif" "$W/gooch.tif"
render --colormap gray "$HOLES" "$W/gray.tif" &&
	check "--colormap gray is the default grey band" \
		"$TOOLS/rastercmp" -e 0 -m -g "$W/ghb.tif" "$W/gray.tif"

# ---- 2. a colour file of shading levels ----
cat > "$W/levels.txt" <<'TXT'
# shading levels to colours, gdaldem color-relief syntax
nv 255 0 255 255

0%    20  30 120
0.25,60,90,200,200
50%	200	180	40
0.8:250:120:20:255
0.9 white 128
100% 255 255 255 64
TXT
for ot in Float32 Byte UInt16; do
	tol=1; [ $ot = Float32 ] && tol=1e-6
	render -ot $ot --colormap "$W/levels.txt" "$DEM" "$W/lv$ot.tif" &&
		want "colour file, $ot: linear between the entries (tol $tol)" \
			cmap "$W/g.tif" "$W/lv$ot.tif" "$W/levels.txt" $ot $tol
done
render -alpha --colormap "$W/levels.txt" "$HOLES" "$W/lva.tif" &&
	want "colour file, Byte -alpha, holes: the entries' alpha, nv at nodata" \
		cmap "$W/gh.tif" "$W/lva.tif" "$W/levels.txt" Byte 1
if have_data; then
	render -ot Float32 --colormap "$W/levels.txt" "$LUX" "$W/lvl.tif" &&
		want "colour file, Float32, luxembourg: the input's nodata in R, G, B" \
			cmap "$W/gl.tif" "$W/lvl.tif" "$W/levels.txt" Float32 1e-6
fi
# gdaldem color-relief reads the same file (without % entries: gdaldem
# takes them of the raster's range) the same way
if command -v gdaldem > /dev/null; then
	grep -v % "$W/levels.txt" > "$W/levels-abs.txt"
	gdaldem color-relief -q -alpha "$W/g.tif" "$W/levels-abs.txt" "$W/gdaldem.tif" &&
		render -alpha --colormap "$W/levels-abs.txt" "$DEM" "$W/lvabs.tif" &&
		want "colour file, Byte -alpha = gdaldem color-relief -alpha of c, within 1" \
			maxdiff "$W/gdaldem.tif" "$W/lvabs.tif" 1
fi
# a file named like a built-in is read as a file when given a folder
mkdir "$W/named"
printf '0 255 0 0\n1 255 0 0\n' > "$W/named/gray"
if (cd "$W/named" && exec "$EXSHADE" -q --colormap ./gray "$DEM" "$W/red.tif"); then
	want "--colormap ./gray reads the file gray" cmap "$W/g.tif" "$W/red.tif" "$W/named/gray" Byte 0
else bad "--colormap ./gray failed"; fi

# ---- 3. 2D maps and the second light ----
render -ot Float32 --colormap2d "$W/map.png" -az2 315 "$DEM" "$W/m315.tif" &&
	want "2D map, -az2 = -az: the map at (c, c), bilinear" \
		map2d "$W/g.tif" "$W/g.tif" "$W/map.png" "$W/m315.tif" 1e-6
render -ot Float32 --colormap2d "$W/map.png" -az2 45 "$DEM" "$W/m45.tif" &&
	want "2D map, -az2 45: the map at (c, c'), c' the grey render with -az 45" \
		map2d "$W/g.tif" "$W/g45.tif" "$W/map.png" "$W/m45.tif" 1e-6
render -ot Float32 --colormap2d duotone -az2 315 "$DEM" "$W/duo.tif" &&
	want "duotone, -az2 = -az: R = G = B = c" equal_grey "$W/g.tif" "$W/duo.tif" 1e-6
render -ot Float32 --colormap2d duotone "$DEM" "$W/duo45.tif" &&
	want "duotone, -az2 45 by default: black, orange, blue, white corners" \
		map2d "$W/g.tif" "$W/g45.tif" duotone "$W/duo45.tif" 1e-6
render -ot Float32 --colormap2d gray2d "$HOLES" "$W/g2d.tif" &&
	want "gray2d, holes: one band, (c + c')/2" map2d "$W/gh.tif" "$W/gh45.tif" gray2d "$W/g2d.tif" 1e-6
render -ot Float32 -alpha --colormap2d "$W/map4.png" "$HOLES" "$W/m4.tif" &&
	want "RGBA 2D map, -alpha, holes: colour and alpha bilinear, nodata kept" \
		map2d "$W/gh.tif" "$W/gh45.tif" "$W/map4.png" "$W/m4.tif" 1e-6
if have_data; then
	render -ot Float32 --colormap2d "$W/map.png" -az2 100 "$LUX" "$W/ml.tif" &&
		want "2D map, luxembourg, -az2 100" \
			map2d "$W/gl.tif" "$W/gl100.tif" "$W/map.png" "$W/ml.tif" 1e-6
fi

# ---- 4. -alpha: 0 exactly at nodata ----
render -alpha --colormap gooch "$HOLES" "$W/rgba.tif" &&
	want "-alpha, RGBA Byte gooch, holes: 0 at nodata, 255 elsewhere" alpha "$W/ghb.tif" "$W/rgba.tif" Byte
render -alpha -ot UInt16 --colormap2d duotone "$HOLES" "$W/rgba16.tif" &&
	want "-alpha, RGBA UInt16 duotone, holes: 0 at nodata, 65535 elsewhere" alpha "$W/ghb.tif" "$W/rgba16.tif" UInt16
render -alpha -ot Float32 "$HOLES" "$W/ya.tif" &&
	want "-alpha, grey + alpha Float32, holes: 0 at nodata, 1 elsewhere" alpha "$W/ghb.tif" "$W/ya.tif" Float32
if have_data; then
	render -alpha --colormap gooch "$LUX" "$W/rgbal.tif" &&
		want "-alpha, RGBA Byte gooch, luxembourg: 0 at nodata, 255 elsewhere" alpha "$W/glb.tif" "$W/rgbal.tif" Byte
	render -alpha "$LUX" "$W/yal.tif" &&
		want "-alpha, grey + alpha Byte, luxembourg: 0 at nodata, 255 elsewhere" alpha "$W/glb.tif" "$W/yal.tif" Byte
fi
verify

# ---- 5. tints ----
cat > "$W/tint.txt" <<'TXT'
# heights: percentages of the band's range, and one height in metres
nv 0 0 0 0
0%   40 110  50
25%  150 190  90
400  200 170 100
60%  190 150  80
85%  240 240 230 200
100% 255 255 255
TXT
# by default multiply
render -ot Float32 --tint "$W/tint.txt" "$HOLES" "$W/th_m.tif" &&
	want "tint, multiply (the default), holes: % of the valid heights' range" \
		tint "$HOLES" "$W/gh.tif" "$W/th_m.tif" "$W/tint.txt" multiply 1e-5
render -ot Float32 --tint "$W/tint.txt" --blend soft "$HOLES" "$W/th_s.tif" &&
	want "tint, soft light, holes" tint "$HOLES" "$W/gh.tif" "$W/th_s.tif" "$W/tint.txt" soft 1e-5
if have_data && command -v gdaldem > /dev/null; then
	gdaldem color-relief -q -alpha "$LUX" "$W/tint.txt" "$W/gdaldem-tint.tif" &&
		render -ot Float32 -alpha --tint "$W/tint.txt" "$LUX" "$W/tl_a.tif" &&
		want "tint, luxembourg: gdaldem color-relief's T (Byte) x c, within 1/255" \
			tint_gdaldem "$W/gdaldem-tint.tif" "$W/gl.tif" "$W/tl_a.tif" 0.004
fi
render -ot Float32 -z 3 "$HOLES" "$W/ghz.tif"
render -ot Float32 -z 3 -alpha --tint "$W/tint.txt" --blend multiply "$HOLES" "$W/thz.tif" &&
	want "tint, -z 3 -alpha: the heights before -z, the tint's alpha" \
		tint "$HOLES" "$W/ghz.tif" "$W/thz.tif" "$W/tint.txt" multiply 1e-5
if have_data; then
	for m in multiply soft; do
		render -ot Float32 --tint "$W/tint.txt" --blend $m "$JACK" "$W/tj_$m.tif" &&
			want "tint, $m, jacksboro" tint "$JACK" "$W/gj.tif" "$W/tj_$m.tif" "$W/tint.txt" $m 1e-5
		render -ot Float32 --tint "$W/tint.txt" --blend $m "$LUX" "$W/tl_$m.tif" &&
			want "tint, $m, luxembourg (nodata)" tint "$LUX" "$W/gl.tif" "$W/tl_$m.tif" "$W/tint.txt" $m 1e-5
	done
	render -ot Float32 --colormap gooch "$JACK" "$W/jg.tif"
	render -ot Float32 --colormap gooch --tint "$W/tint.txt" --blend soft "$JACK" "$W/jgt.tif" &&
		want "tint, soft, over the gooch colours, jacksboro" \
			tint "$JACK" "$W/jg.tif" "$W/jgt.tif" "$W/tint.txt" soft 1e-5
	render -ot Float32 -srcwin 100 50 120 90 "$JACK" "$W/jw.tif"
	render -ot Float32 -srcwin 100 50 120 90 --tint "$W/tint.txt" "$JACK" "$W/jwt.tif" &&
		want "tint of a -srcwin window: % of the whole band's range" \
			tint "$JACK" "$W/jw.tif" "$W/jwt.tif" "$W/tint.txt" multiply 1e-5 100 50
	set -- -ot Float32 -n 4 -alpha --colormap2d "$W/map4.png" --tint "$W/tint.txt" --blend soft "$JACK"
	render --mem-limit 16M "$@" "$W/tiled.tif" && render "$@" "$W/whole.tif" &&
		want "tint over an RGBA 2D map, -alpha: 16 tiles (--mem-limit 16M) = one" \
			same "$W/tiled.tif" "$W/whole.tif"
	set --
	render -ot Float32 -n 4 -alpha --colormap2d "$W/map4.png" "$JACK" "$W/jm4.tif" &&
		want "tint, soft, over an RGBA 2D map: alpha = map alpha x tint alpha" \
			tint "$JACK" "$W/jm4.tif" "$W/whole.tif" "$W/tint.txt" soft 1e-5
fi

# ---- 6. georeferencing in every output type ----
# the GDAL outputs above, then COG, PNG and EXR
georef() { # NAME INPUT OUTPUT
	[ -e "$3" ] && check "georef, $1" "$TOOLS/rastercmp" -g "$2" "$3"
}
georef "RGB Byte colour file" "$DEM" "$W/lvByte.tif"
georef "RGB UInt16 colour file" "$DEM" "$W/lvUInt16.tif"
georef "RGB Float32 tint, holes" "$HOLES" "$W/th_s.tif"
georef "RGBA Byte, holes" "$HOLES" "$W/rgba.tif"
georef "RGBA UInt16, holes" "$HOLES" "$W/rgba16.tif"
georef "grey + alpha Float32, holes" "$HOLES" "$W/ya.tif"
GEO_DEMS=$HOLES
if have_data; then
	GEO_DEMS="$HOLES $LUX"
	georef "RGB Float32 colour file, luxembourg" "$LUX" "$W/lvl.tif"
	georef "RGBA Byte, luxembourg" "$LUX" "$W/rgbal.tif"
	georef "grey + alpha Byte, luxembourg" "$LUX" "$W/yal.tif"
	georef "RGBA Float32 tiled, jacksboro" "$JACK" "$W/tiled.tif"
fi
for dem in $GEO_DEMS; do
	n=$(basename "$dem" .tif)
	render -of COG -alpha --colormap2d duotone "$dem" "$W/geo_$n.cog.tif" &&
		georef "RGBA COG, $n" "$dem" "$W/geo_$n.cog.tif"
	render -of PNG --colormap gooch "$dem" "$W/geo_$n.png" &&
		georef "RGB PNG, $n" "$dem" "$W/geo_$n.png"
	render -of EXR "$dem" "$W/y_$n.exr" &&
		want "georef, EXR header (parsed here): m33d and WKT, $n" \
			exr_header "$W/y_$n.exr" "$dem" Y
done
# PNG holds Byte or UInt16: -ot Float32 is refused before any work
rm -f "$W/f32.png"
if "$EXSHADE" -q -of PNG -ot Float32 --colormap gooch "$DEM" "$W/f32.png" 2> "$W/f32.err"; then
	bad "-of PNG -ot Float32: exit 0 ($(cat "$W/f32.err"))"
else
	grep -q 'exshade: -of PNG cannot hold Float32 data' "$W/f32.err" &&
	no_leftovers "$W/f32.png" && ok "-of PNG -ot Float32 refused: $(cat "$W/f32.err")" ||
		bad "-of PNG -ot Float32: $(cat "$W/f32.err"), or a file left"
fi
if have_data; then
	render -of PNG -ot UInt16 -alpha --tint "$W/tint.txt" "$LUX" "$W/geo16.png" &&
		georef "RGBA UInt16 PNG, luxembourg" "$LUX" "$W/geo16.png"
	render -of EXR -srcwin 10 20 50 40 -alpha --colormap gooch "$LUX" "$W/win.exr" &&
		want "georef, EXR of a -srcwin window: moved to the window's corner" \
			exr_header "$W/win.exr" "$LUX" R,G,B,A 10 20
fi
ls -a "$W" | grep -q '\.exshade-' && bad "temporary files left" || ok "no temporary files left"
verify

# ---- 7. EXR read by OpenImageIO ----
if command -v iinfo > /dev/null && command -v oiiotool > /dev/null; then
	# oiio EXR CHANNELS OUT: queue oiiotool's reading of the channels
	# (comma-separated) into the float TIFF OUT; oiio_run runs the queue
	# in one oiiotool (it starts slowly)
	: > "$W/oiio.args"
	oiio() { printf '%s\n' -i "$1" --ch "$2" -d float -o "$3" >> "$W/oiio.args"; }
	oiio_run() {
		xargs -d '\n' oiiotool < "$W/oiio.args" > "$W/oiio.out" 2>&1 ||
			{ bad "oiiotool failed:"; sed 's/^/    /' "$W/oiio.out"; }
	}
	lists() { # EXR LIST: iinfo -v lists the channels LIST ("Y, base")
		iinfo -v "$1" > "$W/iinfo.txt" 2>&1
		grep -q "channel list: $2\$" "$W/iinfo.txt" ||
			{ grep 'channel list' "$W/iinfo.txt"; return 1; }
	}
	for dem in $GEO_DEMS; do
		n=$(basename "$dem" .tif)
		g=$W/gh.tif; [ "$dem" = "$HOLES" ] || g=$W/gl.tif
		[ -e "$W/y_$n.exr" ] || continue
		check "EXR, $n: iinfo lists Y" lists "$W/y_$n.exr" "Y"
		cp "$W/iinfo.txt" "$W/iinfo_$n.txt"
		want "EXR, $n: iinfo's geotransform and CRS are gdalinfo's of INPUT" \
			iinfo_georef "$W/iinfo_$n.txt" "$dem"
		oiio "$W/y_$n.exr" Y "$W/y_$n.oiio.tif"
		want "EXR, $n: Y (oiiotool) = the Float32 GeoTIFF bit for bit, NaN at nodata" \
			bits "$W/y_$n.oiio.tif" 1 "$g" 1
	done
	# the layers, on the sample with holes
	LAYERS="Y base detail00 detail01 detail02 detail03"
	if render -of EXR -n 4 --layers "$HOLES" "$W/l.exr" &&
	   render -ot Float32 -n 4 --layers "$HOLES" "$W/l.tif"; then
		check "EXR --layers: iinfo lists Y, base, detail00..03" \
			lists "$W/l.exr" "$(echo $LAYERS | sed 's/ /, /g')"
		grep -q 'exshade:weights: "[0-9.]* [0-9.]* [0-9.]* [0-9.]* [0-9.]*"' "$W/iinfo.txt" &&
			ok "EXR --layers: exshade:weights lists k_0..k_4" ||
			bad "EXR --layers: no exshade:weights with 5 weights"
		oiio "$W/l.exr" "$(echo $LAYERS | tr ' ' ,)" "$W/l.oiio.tif"
		k=1
		for ch in $LAYERS; do
			b=$ch; [ $ch = Y ] && b=1
			want "EXR --layers: $ch (oiiotool) = the GeoTIFF's band $ch bit for bit" \
				bits "$W/l.oiio.tif" $k "$W/l.tif" $b
			k=$((k + 1))
		done
		want "--layers: clamp(0.5 + 0.5 sum of the layers) = Y within 2e-6" \
			layers "$W/l.tif" 1
	fi
	# colour and alpha, on luxembourg if present
	dem=$HOLES; have_data && dem=$LUX
	if render -of EXR -alpha --tint "$W/tint.txt" "$dem" "$W/c.exr" &&
	   render -ot Float32 -alpha --tint "$W/tint.txt" "$dem" "$W/c.tif"; then
		check "EXR tint -alpha: iinfo lists R, G, B, A" lists "$W/c.exr" "R, G, B, A"
		oiio "$W/c.exr" R,G,B,A "$W/c.oiio.tif"
		for k in 1:R 2:G 3:B 4:A; do
			want "EXR tint -alpha: ${k#*:} (oiiotool) = band ${k%:*} bit for bit" \
				bits "$W/c.oiio.tif" ${k%:*} "$W/c.tif" ${k%:*}
		done
	fi
	# two lights: each light's layers add up to its own grey render
	if render -of EXR --layers --colormap2d duotone "$HOLES" "$W/l2.exr" &&
	   render -ot Float32 --layers --colormap2d duotone "$HOLES" "$W/l2.tif"; then
		check "EXR 2D map --layers: iinfo lists R, G, B and both lights' layers" \
			lists "$W/l2.exr" "R, G, B, base, base_az2, detail00, detail00_az2, .*, detail08, detail08_az2"
		oiio "$W/l2.exr" detail03_az2,base_az2 "$W/l2.oiio.tif"
		want "EXR 2D map --layers: detail03_az2 (oiiotool) = the GeoTIFF's" \
			bits "$W/l2.oiio.tif" 1 "$W/l2.tif" detail03_az2
		want "EXR 2D map --layers: base_az2 (oiiotool) = the GeoTIFF's" \
			bits "$W/l2.oiio.tif" 2 "$W/l2.tif" base_az2
		want "--layers, 2D map: light 1's layers add up to the -az 315 grey" \
			layers "$W/l2.tif" 1 "$W/gh.tif"
		want "--layers, 2D map: light 2's layers (_az2) add up to the -az 45 grey" \
			layers "$W/l2.tif" 2 "$W/gh45.tif"
	fi
	# the compressions keep the floats (pxr24 to 24 bits); zip, the
	# default, is in every case above
	render -ot Float32 --colormap gooch "$dem" "$W/gooch_c.tif"
	for z in none rle zips piz b44 b44a pxr24; do
		render -of EXR -co COMPRESS=$z --colormap gooch "$dem" "$W/z_$z.exr" || continue
		oiio "$W/z_$z.exr" G "$W/z_$z.oiio.tif"
		[ $z = none ] && check "EXR gooch: iinfo lists R, G, B" lists "$W/z_$z.exr" "R, G, B"
		want "EXR -co COMPRESS=$z: the header says $z" exr_compression "$W/z_$z.exr" $z
		if [ $z = pxr24 ]; then
			want "EXR -co COMPRESS=pxr24: G within 2^-15 relative (lossy)" \
				near "$W/z_$z.oiio.tif" 1 "$W/gooch_c.tif" 2 3.1e-5
		else
			want "EXR -co COMPRESS=$z: G bit for bit" bits "$W/z_$z.oiio.tif" 1 "$W/gooch_c.tif" 2
		fi
	done
	oiio_run
else
	echo "note: iinfo or oiiotool (OpenImageIO) not found, the EXR reader cases are skipped"
fi
verify

# ---- 8. --explain with two lights ----
"$EXSHADE" --explain --colormap2d duotone "$DEM" > "$W/plan" 2> "$W/plan.err"
[ "$(grep -c '^ *smoothing:' "$W/plan")" -eq 1 ] &&
	ok "explain 2D map: one smoothing pass" ||
	{ bad "explain 2D map: not one smoothing pass"; grep smoothing "$W/plan"; }
[ "$(grep -c 'shading light 1' "$W/plan")" -eq 1 ] &&
	[ "$(grep -c 'shading light 2' "$W/plan")" -eq 1 ] &&
	ok "explain 2D map: one line 'shading light 1', one 'shading light 2'" ||
	{ bad "explain 2D map: not one shading line per light"; grep shading "$W/plan"; }
grep -q '^light 2 *azimuth 45, altitude 45' "$W/plan" &&
	ok "explain 2D map: light 2 at azimuth 45" || bad "explain 2D map: no light 2 line"
"$EXSHADE" --explain "$DEM" > "$W/plan1"
[ "$(grep -c 'shading light' "$W/plan1")" -eq 1 ] &&
	ok "explain without a 2D map: one shading line" || bad "explain: one light expected"

# ---- 9. bad input ----
mkdir "$W/e"
O=$W/e/out.tif
OX=$W/e/out.exr
# fails_cleanly NAME STATUS REGEX OUT ARGS...: the error, with no OUT
# nor temporary left; then again onto an existing OUT, left untouched
fails_cleanly() {
	local name=$1 st=$2 re=$3 out=$4; shift 4
	rm -f "$out"
	expect_error "$name" "$st" "$re" -- "$@"
	no_leftovers "$out" && ok "$name: no output left" ||
		{ bad "$name: output left"; ls -la "$(dirname "$out")"; }
	echo precious > "$out"
	"$EXSHADE" "$@" > /dev/null 2>&1
	[ "$(cat "$out")" = precious ] && ! ls -a "$(dirname "$out")" | grep -q '\.exshade-' &&
		ok "$name: existing OUTPUT untouched" || bad "$name: existing OUTPUT changed"
	rm -f "$out"
}
printf '# a comment\n0 0 0 0\n\n0.5 10 20\n1 255 255 255\n' > "$W/bad.txt"
fails_cleanly "colour file with a short line" 1 "bad\.txt:4: 3 fields" "$O" -q --colormap "$W/bad.txt" "$DEM" "$O"
printf '# a comment\r\n0 0 0 0\r\n\r\n0.5 10 20 300\r\n' > "$W/badcr.txt"
fails_cleanly "colour file, CRLF, component 300" 1 "badcr\.txt:4: .*'300'" "$O" -q --colormap "$W/badcr.txt" "$DEM" "$O"
printf '0 0 0 0\n120%% 1 2 3\n' > "$W/pct.txt"
fails_cleanly "tint file with 120%" 1 "pct\.txt:2: .*120%" "$O" -q --tint "$W/pct.txt" "$DEM" "$O"
printf '0 0 0 0\n0.5 mauve\n' > "$W/name.txt"
fails_cleanly "colour file, unknown colour name" 1 "name\.txt:2: unknown colour name 'mauve'" "$O" -q --colormap "$W/name.txt" "$DEM" "$O"
fails_cleanly "missing colour file" 1 "--colormap .*nope\.txt: no such file, nor a built-in map" "$O" -q --colormap "$W/nope.txt" "$DEM" "$O"
fails_cleanly "missing tint file" 1 "nope\.txt: cannot open: No such file" "$O" -q --tint "$W/nope.txt" "$DEM" "$O"
: > "$W/empty.txt"
fails_cleanly "empty colour file" 1 "empty\.txt: no colour entries" "$O" -q --colormap "$W/empty.txt" "$DEM" "$O"
printf 'nv 0 0 0\n# nothing else\n' > "$W/nvonly.txt"
fails_cleanly "tint file with only nv" 1 "nvonly\.txt: no colour entries" "$O" -q --tint "$W/nvonly.txt" "$DEM" "$O"
echo "not an image" > "$W/notimage.png"
fails_cleanly "2D map that is not an image" 1 "notimage\.png: cannot read as an image" "$O" -q --colormap2d "$W/notimage.png" "$DEM" "$O"
fails_cleanly "missing 2D map" 1 "--colormap2d .*nope\.png: no such file, nor a built-in map" "$O" -q --colormap2d "$W/nope.png" "$DEM" "$O"
fails_cleanly "--gamma without --colormap gamma" 2 "--gamma: applies only to --colormap gamma" "$O" -q --gamma 2 "$DEM" "$O"
fails_cleanly "--gamma with gooch" 2 "--gamma: applies only to --colormap gamma" "$O" -q --colormap gooch --gamma 2 "$DEM" "$O"
fails_cleanly "--gamma 0" 2 "--gamma: must be greater than 0" "$O" -q --colormap gamma --gamma 0 "$DEM" "$O"
fails_cleanly "-az2 without --colormap2d" 2 "-az2: .*only by --colormap2d" "$O" -q -az2 30 "$DEM" "$O"
fails_cleanly "--colormap with --colormap2d" 2 "--colormap and --colormap2d: choose one" "$O" -q --colormap gooch --colormap2d duotone "$DEM" "$O"
fails_cleanly "--blend without --tint" 2 "--blend: applies only with --tint" "$O" -q --blend soft "$DEM" "$O"
fails_cleanly "--blend bad" 2 "--blend: 'bad' is not multiply or soft" "$O" -q --tint "$W/tint.txt" --blend bad "$DEM" "$O"
fails_cleanly "--layers with -ot Byte" 2 "--layers: .*-of EXR or -ot Float32" "$O" -q --layers -ot Byte "$DEM" "$O"
fails_cleanly "--layers with -m lambert" 2 "--layers: -m lambert has a single term" "$O" -q --layers -ot Float32 -m lambert "$DEM" "$O"
fails_cleanly "-of EXR with -ot Byte" 2 "-of EXR: EXR output is Float32" "$OX" -q -of EXR -ot Byte "$DEM" "$OX"
expect_error "-of EXR to standard output" 1 "EXR cannot be written to standard output" -- -q -of EXR "$DEM" -
fails_cleanly "-co FOO=1 with EXR" 1 "-co FOO=1: EXR output takes only COMPRESS=NAME" "$OX" -q -of EXR -co FOO=1 "$DEM" "$OX"
fails_cleanly "-co COMPRESS=dwaa with EXR" 1 "^exshade: -co COMPRESS=dwaa: OpenEXR's C core \(3.1\) has no DWA encoder" "$OX" -q -of EXR -co COMPRESS=dwaa "$DEM" "$OX"
fails_cleanly "-co COMPRESS=nope with EXR" 1 "^exshade: -co COMPRESS=nope: not an EXR compression \(none, rle, zips, zip, piz, pxr24, b44, b44a\)$" "$OX" -q -of EXR -co COMPRESS=nope "$DEM" "$OX"
# the messages name what the user wrote, not exshade's temporary file
for z in dwaa nope; do
	"$EXSHADE" -q -of EXR -co COMPRESS=$z "$DEM" "$OX" 2> "$W/zerr"
	if grep -q '\.exshade-' "$W/zerr"; then
		bad "-co COMPRESS=$z: the message names the temporary file: $(cat "$W/zerr")"
	else ok "-co COMPRESS=$z: the message names no temporary file"; fi
done
if grep -q 'valid:.*dwa' "$W/zerr"; then
	bad "-co COMPRESS=nope: dwaa and dwab listed as valid, but they are refused: $(cat "$W/zerr")"
else ok "-co COMPRESS=nope: lists only the compressions that work"; fi
[ -z "$(ls -A "$W/e")" ] && ok "bad input: nothing left in the output folder" ||
	{ bad "bad input: files left"; ls -la "$W/e"; }
finish
