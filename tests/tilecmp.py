# tilecmp.py - the tiles of one zoom of a pyramid against a raster render
# of the same pixels (tests/cli_pyramid.sh).
#
#   python3 tilecmp.py FOLDER Z TX0 TY0 NTX NTY T EXT REF.tif [MAXDIFF FRAC]
#
# FOLDER/{z}/{x}/{y}.EXT, tiles TX0 .. TX0 + NTX - 1 by TY0 .. TY0 + NTY - 1
# of T pixels, are put side by side (a missing tile is transparent) and
# compared with REF.tif, the render of those NTX T x NTY T pixels: a grey
# Byte band whose 0 is nodata (and a Byte alpha, ignored), or R, G, B
# with alpha.  The tiles' alpha must be 0 exactly where REF is nodata
# (grey 0, or alpha 0) and 255 elsewhere; their colour components (grey,
# or R, G, B; a grey tile in WebP is R = G = B) differ from REF's by at
# most MAXDIFF (default 2) levels, by more than 1 on at most FRAC
# (default 0.001) of the valid pixels.  Prints "ok - ..." or "FAIL - ...".
import os
import sys

import numpy as np
from osgeo import gdal


def mosaic(folder, z, tx0, ty0, ntx, nty, t, ext):
    out = None
    for ty in range(ty0, ty0 + nty):
        for tx in range(tx0, tx0 + ntx):
            p = os.path.join(folder, str(z), str(tx), "%d.%s" % (ty, ext))
            if not os.path.exists(p):
                continue
            a = gdal.Open(p).ReadAsArray()
            if out is None:
                out = np.zeros((a.shape[0], nty * t, ntx * t), np.uint8)
            y, x = (ty - ty0) * t, (tx - tx0) * t
            out[:, y:y + t, x:x + t] = a
    return out


def main():
    a = sys.argv[1:]
    folder, z, tx0, ty0, ntx, nty, t, ext, ref = a[:9]
    z, tx0, ty0, ntx, nty, t = map(int, (z, tx0, ty0, ntx, nty, t))
    maxdiff = int(a[9]) if len(a) > 9 else 2
    frac = float(a[10]) if len(a) > 10 else 0.001
    m = mosaic(folder, z, tx0, ty0, ntx, nty, t, ext)
    r = gdal.Open(ref).ReadAsArray()
    if r.ndim == 2:
        r = r[None]
    if m is None:
        print("FAIL - no tile file of zoom %d in %s" % (z, folder))
        return
    if m.shape[1:] != r.shape[1:]:
        print("FAIL - tiles %s, reference %s" % (m.shape, r.shape))
        return
    # the reference's colour and validity
    if r.shape[0] in (1, 2):
        rc, rvalid = r[:1].astype(int), r[0] > 0
    else:
        rc = r[:3].astype(int)
        rvalid = r[3] > 0 if r.shape[0] == 4 else np.ones(r.shape[1:], bool)
    # the tiles' (alpha always last)
    alpha = m[-1]
    mc = m[:-1].astype(int)
    if rc.shape[0] == 1 and mc.shape[0] == 3:      # grey spread to RGB
        if not (np.array_equal(mc[0], mc[1]) and np.array_equal(mc[0], mc[2])):
            print("FAIL - a grey pyramid's RGB tiles are not grey")
            return
        mc = mc[:1]
    if mc.shape[0] != rc.shape[0]:
        print("FAIL - %d colour bands in the tiles, %d in the reference"
              % (mc.shape[0], rc.shape[0]))
        return
    bad_alpha = int(((alpha != 0) & (alpha != 255)).sum())
    mask = int(((alpha > 0) != rvalid).sum())
    v = rvalid & (alpha > 0)
    n = int(v.sum())
    if n == 0:
        print("FAIL - no valid pixel")
        return
    d = np.abs(mc - rc).max(axis=0)[v]
    over = int((d > 1).sum())
    worst = int(d.max())
    msg = ("zoom %d, %d x %d tiles, %d valid pixels: masks differ at %d, "
           "alpha neither 0 nor 255 at %d; %.4f %% equal, %d (%.4f %%) off "
           "by more than 1, at most %d" % (z, ntx, nty, n, mask, bad_alpha,
                                           100.0 * (d == 0).mean(), over,
                                           100.0 * over / n, worst))
    good = mask == 0 and bad_alpha == 0 and worst <= maxdiff and \
        over <= frac * n
    print(("ok - " if good else "FAIL - ") + msg)


main()
